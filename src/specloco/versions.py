"""Which versions of the physics and learning stack this release supports, checked before use.

MuJoCo, MJX, JAX and Brax move fast and break each other across releases: ``mujoco 4.1`` beside
``mujoco-mjx 3.17`` fails deep inside ``mjx.put_model`` with an ``AttributeError``. This module turns
such an install into one clear error at import of the env, naming the installed versions and the fix.

The supported ranges are not retyped here: they are the ranges ``pyproject.toml`` declares, read
back from the installed distribution's metadata. On top of them, packages released in lockstep must
agree on ``major.minor`` (:data:`LOCKSTEP`), which also holds when a user widens a range by hand.

Set ``SPECLOCO_ALLOW_UNSUPPORTED=1`` to turn the error into a warning, e.g. on a GPU machine whose
preinstalled CUDA jax is newer than the lock (see ``docs/gpu.md``).
"""

from __future__ import annotations

import contextlib
import functools
import importlib.metadata as metadata
import io
import os
import sys
import warnings
from dataclasses import dataclass

from packaging.requirements import Requirement
from packaging.version import InvalidVersion, Version

from specloco.errors import SpeclocoError

CHECKED = ("mujoco", "mujoco-mjx", "jax", "jaxlib", "brax")
"""The distributions whose versions decide whether the env and PPO run."""

LOCKSTEP = (("mujoco", "mujoco-mjx"), ("jax", "jaxlib"))
"""Pairs released together: both members must share ``major.minor``."""

ALLOW_ENV = "SPECLOCO_ALLOW_UNSUPPORTED"
LOCK_FILE = "requirements.txt"
FIX = (
    f"Fix: install the locked set — `rm -rf .venv && make test` in a checkout, or "
    f"`pip install -r {LOCK_FILE} && pip install --no-deps -e .`; or pip install the supported "
    "ranges shown above. To run anyway, set " + ALLOW_ENV + "=1."
)


class UnsupportedVersionsError(SpeclocoError):
    """The installed mujoco / mujoco-mjx / jax / jaxlib / brax are not a combination we support."""


@dataclass(frozen=True)
class VersionReport:
    """What is installed, what is declared, and what is wrong with it.

    Attributes:
      installed: distribution name -> installed version (``None`` when not installed).
      declared: distribution name -> the specifier ``pyproject.toml`` declares (``""`` when unknown,
        e.g. running from a source tree that was never installed).
      problems: one human-readable line per violated rule; empty when the combination is supported.
    """

    installed: dict[str, str | None]
    declared: dict[str, str]
    problems: tuple[str, ...]

    @property
    def ok(self) -> bool:
        return not self.problems

    def message(self) -> str:
        have = ", ".join(f"{n} {v or '(missing)'}" for n, v in self.installed.items())
        lines = [f"unsupported versions of the physics/learning stack (installed: {have}):"]
        lines += [f"  - {p}" for p in self.problems]
        lines.append(FIX)
        return "\n".join(lines)


def installed_versions(names: tuple[str, ...] = CHECKED) -> dict[str, str | None]:
    """Installed version of each distribution, ``None`` where it is not installed."""
    out: dict[str, str | None] = {}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = None
    return out


def declared_ranges(names: tuple[str, ...] = CHECKED) -> dict[str, str]:
    """The specifier of each distribution in specloco's own install requirements."""
    try:
        requires = metadata.requires("specloco") or []
    except metadata.PackageNotFoundError:
        requires = []
    found: dict[str, str] = {}
    for line in requires:
        req = Requirement(line)
        if req.marker is None and req.name in names:
            found[req.name] = str(req.specifier)
    return {n: found.get(n, "") for n in names}


def _major_minor(version: str) -> tuple[int, ...] | None:
    try:
        return Version(version).release[:2]
    except InvalidVersion:
        return None


def check(installed: dict[str, str | None], declared: dict[str, str]) -> VersionReport:
    """Apply the rules to given versions (pure: tests pass fake versions here).

    Args:
      installed: name -> version or ``None`` (missing), e.g. from :func:`installed_versions`.
      declared: name -> PEP 440 specifier (``""`` = no constraint), e.g. from :func:`declared_ranges`.
    """
    problems: list[str] = []
    for name, version in installed.items():
        spec = declared.get(name, "")
        if version is None:
            problems.append(f"{name} is not installed (supported: {spec or 'any'})")
        elif spec and not Requirement(f"{name}{spec}").specifier.contains(version, prereleases=True):
            problems.append(f"{name} {version} is outside the supported range {name}{spec}")
    for a, b in LOCKSTEP:
        va, vb = installed.get(a), installed.get(b)
        if va and vb and _major_minor(va) != _major_minor(vb):
            problems.append(f"{a} {va} and {b} {vb} must share major.minor (they are released together)")
    return VersionReport(installed=dict(installed), declared=dict(declared), problems=tuple(problems))


@functools.cache
def require_supported() -> VersionReport:
    """Check the installed stack once per process; raise :class:`UnsupportedVersionsError` if broken.

    With ``SPECLOCO_ALLOW_UNSUPPORTED=1`` a broken combination gives a ``RuntimeWarning`` instead.
    """
    report = check(installed_versions(), declared_ranges())
    if not report.ok:
        if os.environ.get(ALLOW_ENV, "") not in ("", "0"):
            warnings.warn(report.message(), RuntimeWarning, stacklevel=2)
        else:
            raise UnsupportedVersionsError(report.message())
    return report


def read_lock(path: str | os.PathLike, environment: dict[str, str] | None = None) -> dict[str, str]:
    """Canonical name -> pinned version of a ``uv pip compile --universal`` lock, for one environment.

    Args:
      path: the lock (``requirements.txt``).
      environment: PEP 508 marker values (default: the running interpreter's), so that of the lines a
        universal lock holds per Python version only the ones that apply are kept.
    """
    from packaging.utils import canonicalize_name

    out: dict[str, str] = {}
    for line in open(path, encoding="utf-8").read().splitlines():
        if not line or line.startswith((" ", "#", "-")):
            continue
        req = Requirement(line)
        if req.marker is None or req.marker.evaluate(environment):
            (pin,) = req.specifier
            out[canonicalize_name(req.name)] = pin.version
    return out


def lock_differences(path: str | os.PathLike) -> list[str]:
    """How the running environment differs from the lock: one line per package that differs."""
    from packaging.utils import canonicalize_name

    locked = read_lock(path)
    have = {canonicalize_name(d.metadata["Name"]): d.version for d in metadata.distributions()}
    for own in ("specloco", "pip"):  # the project itself and the installer are not locked
        have.pop(own, None)
    lines = []
    for name in sorted(set(locked) | set(have)):
        a, b = locked.get(name), have.get(name)
        if a != b:
            lines.append(f"{name}: locked {a or '-'}, installed {b or '-'}")
    return lines


_WARP_NOTICES = ("Failed to import warp:", "Failed to import mujoco_warp:")


def import_mjx_quietly() -> None:
    """Import ``mujoco.mjx`` without its notices that the optional Warp backend is absent.

    MJX 4.1 ``print``s two such lines to stdout at import when ``warp`` is not installed (we use
    the JAX backend only), which corrupts every ``--json`` output of the CLI. Other output passes.
    """
    if "mujoco.mjx" in sys.modules:
        return
    captured = io.StringIO()
    with contextlib.redirect_stdout(captured):
        import mujoco.mjx  # noqa: F401
    for line in captured.getvalue().splitlines():
        if not line.startswith(_WARP_NOTICES):
            print(line)


__all__ = [
    "CHECKED",
    "LOCKSTEP",
    "UnsupportedVersionsError",
    "VersionReport",
    "check",
    "declared_ranges",
    "import_mjx_quietly",
    "installed_versions",
    "lock_differences",
    "read_lock",
    "require_supported",
]
