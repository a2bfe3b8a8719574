"""What a ledger entry records of where it was made: device, driver / CUDA, packages, code, timings.

Everything is read best-effort: a value that cannot be read is ``None``, never an error (a GPU image
may lack ``nvidia-smi``; a tree copied to an offline node may have no ``.git``).
"""

from __future__ import annotations

import hashlib
import importlib.metadata as md
import os
import platform
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

PACKAGES: tuple[str, ...] = (
    "specloco", "jax", "jaxlib", "jax-cuda12-plugin", "jax-cuda12-pjrt", "jax-cuda13-plugin", "jax-cuda13-pjrt",
    "brax", "mujoco", "mujoco-core", "mujoco-mjx", "flax", "optax", "orbax-checkpoint", "numpy", "scipy",
)


def package_versions(names: tuple[str, ...] = PACKAGES) -> dict[str, str]:
    """Installed versions of ``names`` (those not installed are left out)."""
    out = {}
    for n in names:
        try:
            out[n] = md.version(n)
        except md.PackageNotFoundError:
            pass
    return out


def _run(cmd: list[str]) -> str | None:
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.SubprocessError):
        return None
    return proc.stdout if proc.returncode == 0 else None


def nvidia_smi() -> dict[str, Any]:
    """GPU name, driver version, memory and the driver's CUDA version from ``nvidia-smi`` (None each if unreadable)."""
    out: dict[str, Any] = {"gpu_name": None, "driver_version": None, "gpu_memory_total_mib": None, "cuda_version": None}
    q = _run(["nvidia-smi", "--query-gpu=name,driver_version,memory.total", "--format=csv,noheader,nounits"])
    if q and q.strip():
        parts = [p.strip() for p in q.strip().splitlines()[0].split(",")]
        if len(parts) >= 3:
            out.update(gpu_name=parts[0], driver_version=parts[1],
                       gpu_memory_total_mib=int(parts[2]) if parts[2].isdigit() else parts[2])
    head = _run(["nvidia-smi"])
    m = re.search(r"CUDA Version:\s*([0-9.]+)", head or "")
    if m:
        out["cuda_version"] = m.group(1)
    return out


def commit(repo_root: str | os.PathLike = ".") -> str | None:
    """``$SPECLOCO_COMMIT`` if set (for a copied tree without .git), else ``git rev-parse HEAD``."""
    env = os.environ.get("SPECLOCO_COMMIT", "").strip()
    if env:
        return env
    out = _run(["git", "-C", str(repo_root), "rev-parse", "HEAD"])
    return out.strip() if out else None


def source_sha256(repo_root: str | os.PathLike = ".") -> str:
    """SHA-256 over ``src/specloco``'s Python files (paths and bytes, sorted): identifies the code that
    ran even where no commit can be read, or the tree had uncommitted changes."""
    root = Path(repo_root)
    h = hashlib.sha256()
    for p in sorted((root / "src" / "specloco").rglob("*.py")):
        h.update(p.relative_to(root).as_posix().encode())
        h.update(b"\0")
        h.update(p.read_bytes())
    return h.hexdigest()


def jax_device() -> dict[str, Any]:
    """jax's backend, its first device's kind, the device count, and its memory statistics."""
    import jax

    devs = jax.devices()
    d = devs[0]
    stats = {}
    try:
        stats = d.memory_stats() or {}
    except Exception:  # noqa: BLE001 - not every backend has memory statistics
        stats = {}
    return {"backend": jax.default_backend(), "device_kind": getattr(d, "device_kind", str(d)),
            "device_count": len(devs), "peak_bytes_in_use": stats.get("peak_bytes_in_use"),
            "bytes_limit": stats.get("bytes_limit")}


def host() -> dict[str, Any]:
    """Python version, platform and CPU count."""
    return {"python": sys.version.split()[0], "platform": platform.platform(), "cpus": os.cpu_count()}


def cpu_model(cpuinfo: str | os.PathLike = "/proc/cpuinfo") -> str | None:
    """The CPU's ``model name`` from ``cpuinfo`` (Linux), else :func:`platform.processor` (None if empty)."""
    try:
        text = Path(cpuinfo).read_text(encoding="utf-8", errors="replace")
    except OSError:
        text = ""
    m = re.search(r"^model name\s*:\s*(.+?)\s*$", text, flags=re.M)
    return m.group(1) if m else (platform.processor() or None)


def cpu() -> dict[str, Any]:
    """The CPU a job ran on: its model, the machine's core count (``os.cpu_count``) and the cores this
    process may use (its affinity; fewer in a container or under ``taskset``)."""
    try:
        usable = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        usable = os.cpu_count()
    return {"cpu_model": cpu_model(), "cores": os.cpu_count(), "usable_cores": usable}
