"""PPO training of the joystick env (brax PPO through one config object), checkpoints and policies.

Public API:

* :class:`TrainConfig` (one field per setting), :func:`preset` / :data:`PRESETS` (``smoke``, ``paper``);
* :func:`train` (fresh run into a run directory) and :func:`resume` (continue from the last checkpoint);
* :func:`load_policy` (``run_dir -> fn(obs) -> action``, deterministic, jittable) and
  :func:`read_policy_meta`;
* :func:`specloco.train.compat.install` (the jax/brax compatibility fixes, applied automatically);
* :mod:`specloco.train.rundir`: the run directory's file names, config, state and checkpoints (no JAX).

Submodules import JAX and brax lazily, so ``import specloco.train`` stays cheap.
"""

from __future__ import annotations

from specloco.train.config import RunDirError, TrainConfig, TrainConfigError, TrainError
from specloco.train.presets import PRESETS, preset


def train(*args, **kwargs):
    """See :func:`specloco.train.ppo.train`."""
    from specloco.train.ppo import train as _train

    return _train(*args, **kwargs)


def resume(*args, **kwargs):
    """See :func:`specloco.train.ppo.resume`."""
    from specloco.train.ppo import resume as _resume

    return _resume(*args, **kwargs)


def load_policy(path, deterministic: bool = True):
    """See :func:`specloco.train.policy.load_policy`."""
    from specloco.train.policy import load_policy as _load

    return _load(path, deterministic=deterministic)


def read_policy_meta(path):
    """See :func:`specloco.train.policy.read_policy_meta`."""
    from specloco.train.policy import read_policy_meta as _read

    return _read(path)


__all__ = ["PRESETS", "RunDirError", "TrainConfig", "TrainConfigError", "TrainError", "load_policy", "preset",
           "read_policy_meta", "resume", "train"]
