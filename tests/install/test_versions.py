"""The version check of the physics/learning stack, on faked versions and on the real install."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
import tomllib
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from specloco import versions
from specloco.versions import UnsupportedVersionsError, check

DECLARED = {"mujoco": "==4.1.*", "mujoco-mjx": "==4.1.*", "jax": "<0.11,>=0.10.1", "jaxlib": "<0.11,>=0.10.1",
            "brax": "==0.14.2"}
GOOD = {"mujoco": "4.1.0", "mujoco-mjx": "4.1.0", "jax": "0.10.2", "jaxlib": "0.10.2", "brax": "0.14.2"}


def test_supported_set_passes():
    assert check(GOOD, DECLARED).ok


def test_the_pair_that_broke_fresh_clones_is_named_with_both_versions():
    # 2026-12-16: the resolver paired mujoco 4.1.0 with mujoco-mjx 3.17.0 (allowed by mujoco-mjx<4)
    report = check({**GOOD, "mujoco-mjx": "3.17.0"}, {**DECLARED, "mujoco-mjx": ">=3.3.5,<4"})
    assert not report.ok
    msg = report.message()
    assert "mujoco 4.1.0" in msg and "mujoco-mjx 3.17.0" in msg
    assert "must share major.minor" in msg
    assert "make test" in msg and "requirements.txt" in msg


def test_outside_declared_range_is_reported():
    report = check({**GOOD, "jax": "0.11.0", "jaxlib": "0.11.0"}, DECLARED)
    assert [p for p in report.problems if p.startswith("jax 0.11.0 is outside")]
    assert [p for p in report.problems if p.startswith("jaxlib 0.11.0 is outside")]


def test_jax_jaxlib_lockstep_without_declared_ranges():
    report = check({**GOOD, "jaxlib": "0.9.2"}, {})
    assert report.problems == ("jax 0.10.2 and jaxlib 0.9.2 must share major.minor (they are released together)",)


def test_missing_package_is_a_problem():
    report = check({**GOOD, "brax": None}, DECLARED)
    assert report.problems == ("brax is not installed (supported: ==0.14.2)",)


def test_declared_ranges_come_from_the_installed_metadata():
    declared = versions.declared_ranges()
    assert set(declared) == set(versions.CHECKED)
    assert all(declared.values()), declared  # pyproject constrains every checked package


def test_installed_stack_is_supported():
    assert versions.require_supported().ok


def _run_env_rollout_with(fake: dict[str, str]) -> subprocess.CompletedProcess:
    # a child process, so the real import of the env runs the check against the faked versions
    code = textwrap.dedent(f"""
        import importlib.metadata as md, sys
        real = md.version
        fake = {fake!r}
        md.version = lambda name: fake.get(name) or real(name)
        from specloco.cli import main
        sys.exit(main(["env", "rollout", "--steps", "1", "--envs", "1"]))
    """)
    env = {k: v for k, v in os.environ.items() if k != versions.ALLOW_ENV}
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)


def test_cli_exits_2_naming_both_versions_on_a_mismatched_pair():
    res = _run_env_rollout_with({"mujoco-mjx": "3.17.0"})
    assert res.returncode == 2, res.stderr
    assert "Traceback" not in res.stderr
    installed_mujoco = versions.installed_versions()["mujoco"]
    assert f"mujoco {installed_mujoco}" in res.stderr and "mujoco-mjx 3.17.0" in res.stderr


def test_require_supported_raises_on_fakes(monkeypatch):
    monkeypatch.setattr(versions, "installed_versions", lambda: {**GOOD, "mujoco-mjx": "3.17.0"})
    versions.require_supported.cache_clear()
    try:
        with pytest.raises(UnsupportedVersionsError, match="mujoco-mjx 3.17.0"):
            versions.require_supported()
        monkeypatch.setenv(versions.ALLOW_ENV, "1")
        versions.require_supported.cache_clear()
        with pytest.warns(RuntimeWarning, match="mujoco-mjx 3.17.0"):
            versions.require_supported()
    finally:
        versions.require_supported.cache_clear()


# ------------------------------------------------------------------------------------------------
# the lock and pyproject agree

_REPO = Path(__file__).resolve().parents[2]


def _pyproject() -> dict:
    return tomllib.loads((_REPO / "pyproject.toml").read_text())


def _locked(lock: Path) -> dict[str, str]:
    """name -> version of the lines that apply to Python 3.11 on Linux (the lock is universal)."""
    return versions.read_lock(lock, {"python_full_version": "3.11.7", "python_version": "3.11",
                                     "sys_platform": "linux", "platform_system": "Linux"})


def test_lock_differences_lists_what_the_environment_does_not_match(tmp_path):
    lock = tmp_path / "lock.txt"
    installed = versions.installed_versions(("jax", "numpy"))
    lock.write_text(f"jax=={installed['jax']}\n    # via specloco\nnumpy==0.0.1 ; python_full_version >= '3.0'\n"
                    "numpy==0.0.2 ; python_full_version < '3.0'\nno-such-package==1.0\n")
    diff = versions.lock_differences(lock)
    assert f"numpy: locked 0.0.1, installed {installed['numpy']}" in diff
    assert "no-such-package: locked 1.0, installed -" in diff
    assert not [line for line in diff if line.startswith("jax:")]


def test_the_lock_satisfies_pyproject_and_the_lockstep_rules():
    deps = [Requirement(d) for d in _pyproject()["project"]["dependencies"]]
    declared = {d.name: str(d.specifier) for d in deps if d.name in versions.CHECKED}
    locked = _locked(_REPO / "requirements.txt")
    report = check({n: locked.get(n) for n in versions.CHECKED}, declared)
    assert report.ok, report.message()
    for d in deps:  # every runtime dependency is locked, inside its range
        assert d.specifier.contains(locked[canonicalize_name(d.name)], prereleases=True), (d, locked.get(d.name))


def test_build_requirements_are_locked_as_declared():
    build_in = [Requirement(line) for line in (_REPO / "requirements" / "build.in").read_text().splitlines()
                if line.strip() and not line.startswith("#")]
    declared = [Requirement(r) for r in _pyproject()["build-system"]["requires"]]
    assert sorted(map(str, build_in)) == sorted(map(str, declared))
    locked = _locked(_REPO / "requirements.txt")
    assert all(r.specifier.contains(locked[canonicalize_name(r.name)]) for r in declared)


def test_mjx_imports_without_printing_its_warp_notices():
    code = "from specloco.versions import import_mjx_quietly; import_mjx_quietly(); import mujoco.mjx"
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert "warp" not in res.stdout
