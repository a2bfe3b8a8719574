"""The one termination rule (:func:`specloco.env.termination.terminated`): NumPy and JAX agree, and
each clause ends a rollout."""

from __future__ import annotations

import dataclasses

import jax.numpy as jnp
import numpy as np

from specloco.env.config import TerminationConfig
from specloco.env.gaits import BOUND, TROT
from specloco.env.termination import terminated
from specloco.robot import constants as C


def _standing(n: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    qpos = np.zeros((n, 19))
    qpos[:, 2], qpos[:, 3], qpos[:, 7:] = C.HOME_TORSO_Z, 1.0, C.HOME_JOINTS
    return qpos, np.zeros((n, 18)), np.ones(n)


def test_each_clause_terminates_and_numpy_matches_jax():
    qpos, qvel, up = _standing(6)
    up[1] = -0.1                               # upside down
    qpos[2, 7] = C.ENV_JOINT_UPPER[0] + 0.01   # a joint outside the window
    qpos[3, 2] = 0.17                          # torso below min_height 0.18
    qpos[4, 0] = np.nan                        # non-finite qpos
    qvel[5, 3] = np.inf                        # non-finite qvel
    want = [False, True, True, True, True, True]
    assert terminated(qpos, qvel, up).tolist() == want
    got = terminated(jnp.asarray(qpos, jnp.float32), jnp.asarray(qvel, jnp.float32), jnp.asarray(up))
    assert np.asarray(got).tolist() == want
    assert not terminated(qpos[0], qvel[0], up[0])  # one unbatched state


def test_bound_mode_height_applies_only_in_bound_mode():
    qpos, qvel, up = _standing(2)
    qpos[:, 2] = 0.2
    cfg = dataclasses.replace(TerminationConfig(), min_height_bound=0.22)
    assert terminated(qpos, qvel, up, np.array([TROT, BOUND]), cfg).tolist() == [False, True]
    assert terminated(qpos, qvel, up, None, cfg).tolist() == [False, False]  # no mode: never bound
