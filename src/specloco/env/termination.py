"""The termination rule of an episode, written once: the env (:mod:`specloco.env.joystick`) and the
scripted expert's closed-loop rollouts (:mod:`specloco.experts.tuning`) both end a rollout by it.

A rollout terminates when the torso is upside down (its z axis points below the horizon), a joint
leaves the env's joint window (:data:`specloco.robot.constants.ENV_JOINT_LOWER` .. ``ENV_JOINT_UPPER``),
the torso is lower than ``termination.min_height`` (``min_height_bound`` in bound mode, if set), or the
state (qpos or qvel) is not finite.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np

from specloco.env.config import TerminationConfig
from specloco.env.gaits import BOUND
from specloco.robot import constants as C

_DEFAULT = TerminationConfig()


def terminated(qpos: Any, qvel: Any, up_z: Any, mode: Any = None, config: TerminationConfig = _DEFAULT) -> Any:
    """Whether each state ends its rollout (a pure function; NumPy in, NumPy out; JAX in, JAX out).

    Args:
      qpos: (..., 19) generalized positions (free joint, then the 12 joints).
      qvel: (..., 18) generalized velocities.
      up_z: (...) z component of the torso's z axis in the world frame (``R[2, 2]``; below 0: upside
        down). The caller computes it, from the quaternion (the env) or MuJoCo's ``xmat`` (tuning).
      mode: (...) gait-mode index, used only when ``config.min_height_bound`` is set (None: not bound).
      config: the thresholds (:class:`~specloco.env.config.TerminationConfig`; default: the env's).

    Returns:
      (...) bool array.
    """
    xp = np if isinstance(qpos, np.ndarray) else jnp
    joints = qpos[..., 7:19]
    out_of_window = xp.any(joints < C.ENV_JOINT_LOWER, axis=-1) | xp.any(joints > C.ENV_JOINT_UPPER, axis=-1)
    min_h = config.min_height
    if config.min_height_bound is not None and mode is not None:
        min_h = xp.where(mode == BOUND, config.min_height_bound, config.min_height)
    low = qpos[..., 2] < min_h
    nonfinite = ~(xp.all(xp.isfinite(qpos), axis=-1) & xp.all(xp.isfinite(qvel), axis=-1))
    return (up_z < 0.0) | out_of_window | low | nonfinite
