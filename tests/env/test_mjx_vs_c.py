"""MJX (float32) against MuJoCo C (float64) on the bundled model, with the env's solver settings."""

from __future__ import annotations

import jax.numpy as jnp
import mujoco
import numpy as np
import pytest
from mujoco import mjx

from specloco.robot import constants as C


@pytest.fixture(scope="module")
def model(env_model):
    return env_model


def _states(m):
    """Named (qpos, qvel, ctrl) states: airborne, touching, settled stance, tilted with joint motion."""
    rng = np.random.default_rng(0)
    d = mujoco.MjData(m)
    out = {}
    mujoco.mj_resetDataKeyframe(m, d, 0)
    out["home"] = (d.qpos.copy(), d.qvel.copy(), d.ctrl.copy())
    q = d.qpos.copy()
    q[2] = 0.35
    out["airborne_moving"] = (q, rng.normal(0, 0.3, m.nv), C.HOME_CTRL + rng.uniform(-0.2, 0.2, 12))
    for _ in range(60):  # 0.24 s: landing, feet in contact, still moving
        mujoco.mj_step(m, d)
    out["landing"] = (d.qpos.copy(), d.qvel.copy(), d.ctrl.copy())
    for _ in range(300):
        mujoco.mj_step(m, d)
    out["stance"] = (d.qpos.copy(), d.qvel.copy(), d.ctrl.copy())
    q = d.qpos.copy()
    quat = np.zeros(4)
    mujoco.mju_axisAngle2Quat(quat, np.array([1.0, 0.3, 0.0]) / np.linalg.norm([1.0, 0.3, 0.0]), 0.15)
    q[3:7] = quat
    qd = d.qvel.copy()
    qd[6:] = rng.normal(0, 1.0, 12)
    out["tilted"] = (q, qd, C.HOME_CTRL + rng.uniform(-0.3, 0.3, 12))
    return out


def test_one_step_matches(model, physics_steps):
    for name, (qpos, qvel, ctrl) in _states(model).items():
        d = mujoco.MjData(model)
        d.qpos[:], d.qvel[:], d.ctrl[:] = qpos, qvel, ctrl
        mujoco.mj_forward(model, d)
        dx = mjx.put_data(model, d)
        mujoco.mj_step(model, d)
        _, (qs, vs) = physics_steps.run(dx, jnp.tile(jnp.asarray(ctrl, jnp.float32), (physics_steps.count, 1)))
        err_q = np.max(np.abs(np.asarray(qs[0]) - d.qpos))
        err_v = np.max(np.abs(np.asarray(vs[0]) - d.qvel))
        assert err_q < 1e-4, (name, err_q)
        assert err_v < 1e-4, (name, err_v)  # measured <= 6e-6 (qpos <= 6e-8)


def test_open_loop_rollout_matches(model, physics_steps):
    """25 control steps (125 physics steps) of a sinusoidal joint-target pattern from home."""
    sub = int(round(C.CTRL_DT / model.opt.timestep))
    steps = physics_steps.count // sub
    t = np.arange(steps) * C.CTRL_DT
    targets = C.HOME_CTRL[None] + 0.25 * np.sin(2 * np.pi * 2.0 * t[:, None] + np.arange(12)[None])
    targets = np.clip(targets, C.ENV_JOINT_LOWER, C.ENV_JOINT_UPPER)

    d = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, d, 0)
    mujoco.mj_forward(model, d)
    dx = mjx.put_data(model, d)
    ref = []
    for k in range(steps):
        d.ctrl[:] = targets[k]
        for _ in range(sub):
            mujoco.mj_step(model, d)
        ref.append(d.qpos.copy())

    _, (qs, _) = physics_steps.run(dx, jnp.asarray(np.repeat(targets, sub, axis=0), jnp.float32))
    out = np.asarray(qs)[sub - 1::sub]  # after each control step's last physics step
    err = np.max(np.abs(out - np.array(ref)))
    assert err < 1e-2, err
