"""MJX (float32) against MuJoCo C (float64) on the bundled model, with the env's solver settings."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest
from mujoco import mjx

from specloco.robot import constants as C
from specloco.robot import load_model


@pytest.fixture(scope="module")
def model():
    m = load_model()
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_SENSOR  # as in the env
    return m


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


def test_one_step_matches(model):
    mx = mjx.put_model(model)
    step = jax.jit(mjx.step)
    for name, (qpos, qvel, ctrl) in _states(model).items():
        d = mujoco.MjData(model)
        d.qpos[:], d.qvel[:], d.ctrl[:] = qpos, qvel, ctrl
        mujoco.mj_forward(model, d)
        dx = mjx.put_data(model, d)
        mujoco.mj_step(model, d)
        dx = step(mx, dx)
        err_q = np.max(np.abs(np.asarray(dx.qpos) - d.qpos))
        err_v = np.max(np.abs(np.asarray(dx.qvel) - d.qvel))
        assert err_q < 1e-4, (name, err_q)
        assert err_v < 1e-4, (name, err_v)  # measured <= 6e-6 (qpos <= 6e-8)


def test_open_loop_rollout_matches(model):
    """25 control steps (125 physics steps) of a sinusoidal joint-target pattern from home."""
    steps, sub = 25, int(round(C.CTRL_DT / model.opt.timestep))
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

    mx = mjx.put_model(model)

    @jax.jit
    def run(dx, targets):
        def ctrl_step(dx, tgt):
            dx = dx.replace(ctrl=tgt)
            dx = jax.lax.fori_loop(0, sub, lambda _, x: mjx.step(mx, x), dx)
            return dx, dx.qpos

        return jax.lax.scan(ctrl_step, dx, targets)[1]

    out = np.asarray(run(dx, jnp.asarray(targets, jnp.float32)))
    err = np.max(np.abs(out - np.array(ref)))
    assert err < 1e-2, err
