"""Leg kinematics of the Barkour vB: forward kinematics against MuJoCo's foot sites, the inverse, the
home pose and the leg Jacobian against finite differences."""

from __future__ import annotations

import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from specloco.robot import constants as C
from specloco.robot import load_model
from specloco.robot.kinematics import foot_positions_body, leg_fk, leg_ik, leg_jacobians


@pytest.fixture(scope="module")
def model():
    return load_model()


def test_fk_matches_mujoco_sites(model):
    data = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    for _ in range(5):
        q = rng.uniform(np.tile([-0.4, 0.0, 0.4], 4), np.tile([0.4, 1.5, 2.0], 4))
        data.qpos[:] = 0.0
        data.qpos[3] = 1.0
        data.qpos[7:] = q
        mujoco.mj_kinematics(model, data)
        ref = np.stack([data.site_xpos[model.site(f"foot_{leg}").id] for leg in C.LEGS])
        fk = np.asarray(foot_positions_body(jnp.asarray(q.reshape(4, 3))))
        np.testing.assert_allclose(fk, ref, atol=1e-6)


def test_ik_inverts_fk():
    rng = np.random.default_rng(1)
    q = rng.uniform([-0.3, 0.1, 0.5], [0.3, 1.4, 1.9], size=(4, 3)).astype(np.float32)
    p = leg_fk(jnp.asarray(q))
    np.testing.assert_allclose(np.asarray(leg_ik(p)), q, atol=1e-4)


def test_home_pose_foot_below_hip():
    # home (0, 0.5, 1.0): foot 0.26225 m below the abduction axis, 0.0161 m behind the hip axis
    # (numbers from MuJoCo's site positions at home, the FK check above).
    p = np.asarray(leg_fk(jnp.tile(jnp.asarray([0.0, 0.5, 1.0]), (4, 1))))
    np.testing.assert_allclose(p[:, 2], -0.26225, atol=1e-4)
    np.testing.assert_allclose(p[0, 0] - 0.065, 0.22057 - 0.23667, atol=1e-4)


def test_leg_jacobians_match_finite_differences():
    q = np.tile([0.1, 0.6, 1.1], (4, 1))
    J = np.asarray(leg_jacobians(jnp.asarray(q)))
    eps = 1e-4
    for j in range(3):
        dq = np.zeros((4, 3))
        dq[:, j] = eps
        fd = (np.asarray(leg_fk(jnp.asarray(q + dq))) - np.asarray(leg_fk(jnp.asarray(q - dq)))) / (2 * eps)
        np.testing.assert_allclose(J[:, :, j], fd, atol=2e-3)
