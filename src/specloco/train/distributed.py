"""Training across hosts: one process per host joins a JAX distributed runtime before training.

brax's PPO already spreads a run over every device JAX sees: each process steps ``num_envs /
processes`` environments on its local devices, gradients are averaged over all devices of all
processes, and only process 0 evaluates and reports. What a multi-host run needs on top is that
every process calls :func:`initialize` with the same coordinator before its first JAX computation,
and that only process 0 writes the run directory (:func:`is_primary`).

The coordinator and process ids come from the command line (``specloco train --coordinator
HOST:PORT --num-processes N --process-id I``), or from JAX's own environment variables
(``JAX_COORDINATOR_ADDRESS``, ``JAX_NUM_PROCESSES``, ``JAX_PROCESS_ID``), or, with
``--coordinator auto``, from the cluster (JAX detects SLURM, Open MPI and others). On the CPU the
cross-process collectives are JAX's gloo implementation.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass

from specloco.train.config import TrainConfigError

AUTO = "auto"
_ADDRESS = re.compile(r"^(\[[0-9a-fA-F:]+\]|[A-Za-z0-9.\-]+):(\d{1,5})$")


@dataclass(frozen=True)
class DistributedConfig:
    """How this process joins a multi-process run.

    Attributes:
      coordinator: ``HOST:PORT`` of process 0's coordination service, ``"auto"`` (the cluster's
        environment tells JAX), or None: a single-process run unless JAX's environment variables say
        otherwise.
      num_processes: processes in the run (all hosts together).
      process_id: this process's index, 0 .. num_processes - 1; process 0 writes the run directory.
    """

    coordinator: str | None = None
    num_processes: int | None = None
    process_id: int | None = None

    @property
    def requested(self) -> bool:
        return self.coordinator is not None or self.num_processes is not None or self.process_id is not None


def from_environment(cfg: DistributedConfig) -> DistributedConfig:
    """``cfg`` with unset fields taken from ``JAX_COORDINATOR_ADDRESS``, ``JAX_NUM_PROCESSES``, ``JAX_PROCESS_ID``."""

    def env_int(name: str) -> int | None:
        text = os.environ.get(name)
        if text in (None, ""):
            return None
        try:
            return int(text)
        except ValueError:
            raise TrainConfigError(f"environment variable {name}={text!r} is not an integer") from None

    return DistributedConfig(
        coordinator=cfg.coordinator or os.environ.get("JAX_COORDINATOR_ADDRESS") or None,
        num_processes=cfg.num_processes if cfg.num_processes is not None else env_int("JAX_NUM_PROCESSES"),
        process_id=cfg.process_id if cfg.process_id is not None else env_int("JAX_PROCESS_ID"),
    )


def validate(cfg: DistributedConfig) -> None:
    """Raise :class:`TrainConfigError` naming the bad value."""
    if not cfg.requested or cfg.coordinator == AUTO:
        if cfg.coordinator == AUTO and (cfg.num_processes is not None or cfg.process_id is not None):
            raise TrainConfigError("--coordinator auto takes the process count and id from the cluster; "
                                   "drop --num-processes / --process-id")
        return
    if cfg.coordinator is None:
        raise TrainConfigError("--num-processes / --process-id need --coordinator HOST:PORT (process 0's address)")
    match = _ADDRESS.match(cfg.coordinator)
    if not match or not 0 < int(match.group(2)) < 65536:
        raise TrainConfigError(f"--coordinator {cfg.coordinator!r}: expected HOST:PORT (e.g. 10.0.0.1:1234) or 'auto'")
    if cfg.num_processes is None or cfg.process_id is None:
        raise TrainConfigError(f"--coordinator {cfg.coordinator}: also give --num-processes N and --process-id I")
    if cfg.num_processes < 1:
        raise TrainConfigError(f"--num-processes {cfg.num_processes}: must be at least 1")
    if not 0 <= cfg.process_id < cfg.num_processes:
        raise TrainConfigError(f"--process-id {cfg.process_id}: must be in 0 .. {cfg.num_processes - 1} "
                               f"(--num-processes {cfg.num_processes})")


def initialize(cfg: DistributedConfig) -> bool:
    """Join the distributed runtime if ``cfg`` (or JAX's environment) asks for it; before any JAX work.

    Returns:
      True when this process is part of a multi-process run.
    """
    cfg = from_environment(cfg)
    validate(cfg)
    if not cfg.requested:
        return False
    import jax

    # The CPU backend has no cross-process collectives unless told which implementation to use (GPUs
    # use NCCL whatever this says).
    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    if cfg.coordinator == AUTO:
        jax.distributed.initialize()
    else:
        jax.distributed.initialize(coordinator_address=cfg.coordinator, num_processes=cfg.num_processes,
                                   process_id=cfg.process_id)
    return True


def process_count() -> int:
    """Processes in this run (1 unless :func:`initialize` joined a multi-process one)."""
    import jax

    return jax.process_count()


def is_primary() -> bool:
    """Whether this process writes the run directory (process 0, or the only process)."""
    import jax

    return jax.process_index() == 0


def params_digest(params) -> str:
    """SHA-256 of a parameter tree's leaves (shapes, dtypes and bytes): equal on every process of a
    run whose gradients were averaged across processes."""
    import hashlib

    import jax
    import numpy as np

    h = hashlib.sha256()
    for leaf in jax.tree.leaves(params):
        a = np.ascontiguousarray(np.asarray(leaf))
        h.update(f"{a.dtype}{a.shape}".encode())
        h.update(a.tobytes())
    return h.hexdigest()[:16]
