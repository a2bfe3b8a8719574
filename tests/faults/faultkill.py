"""Helpers of the fault-injection suite (issue 30 item 1): start a real ``specloco`` subprocess, stop it
inside a chosen atomic write (the test-only pause of :data:`specloco._io.FAULT_HOOK_ENV`) or at a
wall-clock offset, SIGKILL it, and compare what is left with an uninterrupted run."""

from __future__ import annotations

import dataclasses
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from specloco._io import FAULT_HOOK_ENV, FAULT_MARKER_SUFFIX
from synthetic_datasets import TWO_REGIME_SPEC_SET, regime_data

CLOCK_KEYS = {"created", "date", "time", "started", "wall_s", "self_sha256", "params_sha256"}
"""Keys of wall-clock values (and of hashes over content holding them), left out of comparisons (the
same set as tests/pipeline/test_ray_smoke.py)."""


def env(**extra: str) -> dict[str, str]:
    out = {k: v for k, v in os.environ.items() if k != FAULT_HOOK_ENV}
    out.update(JAX_PLATFORMS="cpu", PYTHONDONTWRITEBYTECODE="1", **extra)
    return out


def cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "specloco", *args]


def run(cmd: list[str], cwd: Path, timeout: float = 300) -> subprocess.CompletedProcess:
    """Run ``cmd`` to completion (no hook); asserts exit 0."""
    out = subprocess.run(cmd, cwd=cwd, env=env(), capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, f"{cmd} exited {out.returncode}:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    return out


def markers(root: Path) -> list[Path]:
    """The hook's marker files under ``root`` (os.walk: a temp folder renamed or removed while it is
    scanned is skipped, where rglob would raise)."""
    return sorted(Path(d) / f for d, _, files in os.walk(root) for f in files
                  if f.startswith(".") and f.endswith(FAULT_MARKER_SUFFIX))


@dataclasses.dataclass
class Paused:
    """A process stopped inside an atomic write: the target, the complete temp file (or folder) about to be
    renamed onto it, and the marker the hook wrote."""

    proc: subprocess.Popen
    target: Path
    tmp: Path
    marker: Path
    log: Path

    def output(self) -> str:
        return self.log.read_text()

    def kill(self) -> None:
        self.proc.send_signal(signal.SIGKILL)
        assert self.proc.wait(timeout=30) == -signal.SIGKILL
        self.marker.unlink()  # the test's own file, not the command's


def pause_in_write(cmd: list[str], cwd: Path, match: str, n: int = 1, timeout: float = 300) -> Paused:
    """Start ``cmd`` with the hook set to ``match:n`` and wait until it stops inside that write."""
    log = open(cwd / f"killed-{time.monotonic_ns()}.log", "w")  # noqa: SIM115  (closed with the process)
    proc = subprocess.Popen(cmd, cwd=cwd, env=env(**{FAULT_HOOK_ENV: f"{match}:{n}"}), stdout=log,
                            stderr=subprocess.STDOUT, text=True)
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            found = markers(cwd)
            if found:
                assert len(found) == 1, found
                marker = found[0]
                tmp = Path(marker.read_text().strip())
                target = marker.parent / marker.name[1:-len(FAULT_MARKER_SUFFIX)]
                assert proc.poll() is None, "the hook did not hold the process"
                return Paused(proc, target, tmp, marker, Path(log.name))
            if proc.poll() is not None:
                raise AssertionError(f"{cmd} ended (exit {proc.returncode}) before write {n} of {match!r}:\n"
                                     + Path(log.name).read_text()[-3000:])
            time.sleep(0.02)
        raise AssertionError(f"{cmd} did not reach write {n} of {match!r} in {timeout} s")
    except BaseException:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        raise
    finally:
        log.close()


def kill_at(cmd: list[str], cwd: Path, offset: float) -> bool:
    """Start ``cmd`` and SIGKILL it ``offset`` seconds later; True if it was killed, False if it had
    already finished (exit 0: a valid case too, the re-run then starts from a complete output)."""
    log = cwd / f"killed-{time.monotonic_ns()}.log"
    with open(log, "w") as fh:  # a file, not a pipe: a full pipe would stall the child
        proc = subprocess.Popen(cmd, cwd=cwd, env=env(), stdout=fh, stderr=subprocess.STDOUT, text=True)
    try:
        proc.wait(timeout=offset)
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGKILL)
        if proc.wait(timeout=30) == -signal.SIGKILL:
            return True
        # it ended on its own between the timeout and the signal: a finished run, checked below
    assert proc.returncode == 0, log.read_text()[-3000:]
    return False


def drop_clock(x: Any) -> Any:
    """``x`` (a parsed JSON/YAML document) without :data:`CLOCK_KEYS`."""
    if isinstance(x, dict):
        return {k: drop_clock(v) for k, v in x.items() if k not in CLOCK_KEYS}
    if isinstance(x, list):
        return [drop_clock(v) for v in x]
    return x


_CLOCK_LINE = re.compile(r"^(\s*-?\s*['\"]?(?:%s)['\"]?\s*:\s*).*$" % "|".join(sorted(CLOCK_KEYS)), re.M)


def mask_clock(text: str) -> str:
    """``text`` (YAML or indented JSON) with the values of :data:`CLOCK_KEYS` lines blanked: the rest is
    compared byte for byte."""
    return _CLOCK_LINE.sub(r"\1<clock>", text)


def tree(root: Path, *, skip: tuple[str, ...] = ()) -> dict[str, bytes]:
    """Relative path -> bytes of the visible files under ``root`` (hidden ones, such as temp files left
    by a kill, and ``skip`` names left out)."""
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and not any(part.startswith(".") or part in skip for part in p.relative_to(root).parts)}


def make_inputs(root: Path) -> tuple[Path, Path]:
    """A two-regime synthetic dataset and a spec set with three free parameters, under ``root``."""
    from specloco.data import SignalInfo, build_meta, write_dataset

    rng = np.random.default_rng(0)
    data = {"walking_trot": regime_data("walking_trot", {"x": rng.normal(0, 1, (3, 80))}),
            "trot": regime_data("trot", {"x": rng.normal(5, 1, (3, 80))})}
    dataset = write_dataset(root / "data", data, build_meta({"x": SignalInfo("x", "1")}, data,
                                                             expert={"id": "synthetic"}))
    spec = root / "spec.yaml"
    spec.write_text(yaml.safe_dump(TWO_REGIME_SPEC_SET, sort_keys=False))
    return dataset, spec
