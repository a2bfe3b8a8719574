"""Text2Reward reward code, checks 2 and 3: the sandboxed trial and its verdict.

:func:`run_trial` starts a child Python process under ``RLIMIT_AS`` (memory), ``RLIMIT_CPU`` and a
wall-clock timeout; the child executes the code with only ``jnp`` and the safe builtins in scope and
runs ``jax.jit(jax.vmap(compute_dense_reward))`` on :func:`sample_contexts`
(:func:`specloco.rewards.code.trial_in_process`). :func:`check_reward_code` runs the static check and
the trial and says why code is rejected; it runs no JAX code in this process.
"""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from specloco.catalog import SIGNALS
from specloco.rewards.code_check import RewardCodeError, context_fields, static_check


@dataclass(frozen=True)
class TrialLimits:
    """Resource limits of the trial process.

    Attributes:
        memory_mib: address-space limit (``RLIMIT_AS``); JAX itself needs about 1 GiB of it.
        cpu_s: CPU-time limit (``RLIMIT_CPU``).
        wall_s: wall-clock limit (the child is killed after it).
        batch: sample contexts per trial (vmapped).
    """

    memory_mib: int = 3072
    cpu_s: int = 60
    wall_s: float = 90.0
    batch: int = 8


@dataclass(frozen=True)
class CodeCheck:
    """Outcome of :func:`check_reward_code`.

    Attributes:
        accepted: True when every check passed.
        stage: ``static``, ``trial`` or ``accepted``.
        reason: why it was rejected (``None`` when accepted).
        summary: trial statistics (reward range, terms, timings) when it ran.
    """

    accepted: bool
    stage: str
    reason: str | None
    summary: Mapping[str, Any] = dataclasses.field(default_factory=dict)


def sample_contexts(batch: int = 8, seed: int = 0) -> dict[str, Any]:
    """Batched sample values (numpy, ``[batch, *shape]``) for every ctx field.

    Row 0 is all zeros (zero command, robot at rest: catches unguarded divisions); row 1 holds large
    values; the rest are random within plausible ranges per unit.
    """
    rng = np.random.default_rng(seed)
    out: dict[str, Any] = {}
    for name, shape in context_fields():
        full = (batch, *shape)
        sig = SIGNALS.get(name)
        unit = sig.unit if sig is not None else ""
        if name == "dt":
            v = np.full(full, 0.02)
        elif name == "done":
            v = (rng.random(full) < 0.3).astype(float)
        elif name == "gait_mode":
            v = rng.integers(0, 3, full).astype(float)
        elif name.startswith("contact_") and name != "contact_count":
            v = (rng.random(full) < 0.5).astype(float)
        elif name == "contact_count":
            v = rng.integers(0, 5, full).astype(float)
        elif sig is not None and sig.kind == "window":
            v = rng.random(full)
        elif unit == "m":
            v = rng.uniform(0.0, 0.4, full)
        elif unit == "rad":
            v = rng.uniform(-0.6, 0.6, full)
        elif unit in ("m/s", "rad/s"):
            v = rng.uniform(-2.5, 2.5, full)
        elif unit.startswith("N"):
            v = rng.uniform(-18.0, 18.0, full)
        elif unit == "W":
            v = rng.uniform(0.0, 400.0, full)
        else:
            v = rng.uniform(0.0, 1.0, full)
        v = v.astype(np.float32)
        if batch > 0 and name != "dt":
            v[0] = 0.0
        if batch > 1 and name not in ("dt", "done", "gait_mode") and not name.startswith("contact_"):
            v[1] = v[1] * 4.0
        out[name] = v
    return out


def _child_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("JAX_COMPILATION_CACHE", "XLA_PYTHON_CLIENT"))}
    env["JAX_PLATFORMS"] = "cpu"
    env["JAX_ENABLE_COMPILATION_CACHE"] = "false"
    env["XLA_FLAGS"] = "--xla_force_host_platform_device_count=1"
    env["OMP_NUM_THREADS"] = "1"
    env["PYTHONHASHSEED"] = "0"
    src = str(Path(__file__).resolve().parents[2])
    env["PYTHONPATH"] = src + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


def run_trial(source: str, limits: TrialLimits = TrialLimits(), *, skip_static: bool = False) -> dict[str, Any]:
    """Run :func:`trial_in_process` in a child process under the resource limits.

    Args:
        source: reward code.
        limits: memory / CPU / wall-clock limits.
        skip_static: do not repeat the static check in the child (only for testing the limits).

    Returns:
        the child's result dict, or ``{"ok": False, "reason": ...}`` when it was killed or timed out.
    """
    payload = json.dumps({"source": source, "batch": limits.batch, "skip_static": skip_static,
                          "memory_mib": limits.memory_mib, "cpu_s": limits.cpu_s})
    cmd = [sys.executable, "-I", "-c", _CHILD_BOOT]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(
            cmd, input=payload, capture_output=True, text=True, timeout=limits.wall_s, env=_child_env(),
            cwd=tempfile.gettempdir(),
        )
    except subprocess.TimeoutExpired:
        return {"ok": False, "stage": "trial", "reason": f"the trial did not finish within {limits.wall_s:g} s "
                "(an endless loop or a very long compilation?)"}
    elapsed = time.perf_counter() - t0
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    if lines:
        try:
            result = json.loads(lines[-1])
            result["wall_s"] = round(elapsed, 3)
            return result
        except ValueError:
            pass
    err = proc.stderr or ""
    if proc.returncode in (-24, 152) or "SIGXCPU" in err or "CPU time limit" in err:
        reason = f"the trial exceeded the CPU-time limit of {limits.cpu_s} s (an endless loop?)"
    elif "MemoryError" in err or "bad_alloc" in err or "RESOURCE_EXHAUSTED" in err or "Cannot allocate" in err \
            or "out of memory" in err.lower() or proc.returncode in (-9, 137):
        reason = f"the trial exceeded the memory limit of {limits.memory_mib} MiB (a huge allocation?)"
    else:
        tail = err.strip().splitlines()[-1][:300] if err.strip() else f"exit code {proc.returncode}"
        reason = f"the trial process failed: {tail}"
    return {"ok": False, "stage": "trial", "reason": reason, "returncode": proc.returncode}


# The child: set limits first, then import JAX and run the trial. ``-I`` (isolated) ignores user
# site-packages and PYTHON* variables, so we add our source folder to sys.path explicitly.
_CHILD_BOOT = r"""
import json, resource, sys
cfg = json.loads(sys.stdin.read())
mem = int(cfg["memory_mib"]) * 2**20
resource.setrlimit(resource.RLIMIT_AS, (mem, mem))
resource.setrlimit(resource.RLIMIT_CPU, (int(cfg["cpu_s"]), int(cfg["cpu_s"]) + 1))
resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
import os
for p in os.environ.get("PYTHONPATH", "").split(os.pathsep):
    if p and p not in sys.path:
        sys.path.insert(0, p)
from specloco.rewards import code as _code
if cfg.get("skip_static"):
    _code.static_check = lambda source, fields=None: __import__("ast").parse(source)
try:
    result = _code.trial_in_process(cfg["source"], batch=int(cfg["batch"]))
except MemoryError:
    result = {"ok": False, "stage": "trial", "reason": "the code ran out of memory (memory limit %d MiB)" % (mem >> 20)}
except RecursionError:
    result = {"ok": False, "stage": "trial", "reason": "recursion limit reached"}
sys.stdout.write("\n" + json.dumps(result) + "\n")
sys.stdout.flush()
"""


def check_reward_code(source: str, *, trial: bool = True, limits: TrialLimits = TrialLimits()) -> CodeCheck:
    """Run every check on ``source``; never raises for bad code (the reason is in the result)."""
    try:
        static_check(source)
    except RewardCodeError as err:
        return CodeCheck(False, "static", str(err))
    if not trial:
        return CodeCheck(True, "accepted", None, {"trial": "skipped"})
    result = run_trial(source, limits)
    if not result.get("ok"):
        return CodeCheck(False, result.get("stage", "trial"), result.get("reason", "the trial failed"), result)
    return CodeCheck(True, "accepted", None, result)


def accept_reward_code(source: str, *, limits: TrialLimits = TrialLimits()) -> CodeCheck:
    """Like :func:`check_reward_code` but raises :class:`RewardCodeError` when rejected."""
    check = check_reward_code(source, limits=limits)
    if not check.accepted:
        raise RewardCodeError(f"reward code rejected ({check.stage} check): {check.reason}")
    return check
