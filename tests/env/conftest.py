"""Fixtures shared by the env tests."""

from __future__ import annotations

import types

import jax
import mujoco
import pytest
from mujoco import mjx

from specloco.robot import load_model

PHYSICS_STEPS = 125
"""Steps of :func:`physics_steps`'s program: 25 control steps of 5 physics steps (0.5 s)."""


@pytest.fixture(scope="session")
def env_model():
    """The bundled model with the env's settings (sensors off, as in the env)."""
    m = load_model()
    m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_SENSOR
    return m


@pytest.fixture(scope="session")
def physics_steps(env_model):
    """``.run(dx, ctrls [.count, 12]) -> (final dx, (qpos, qvel) after each step)``: PHYSICS_STEPS
    MJX steps of the bundled model in one compiled program, which the MJX-vs-C and signal tests share
    (each program of the model's step costs ~12 s to compile on 2 cores; conftest's SHARED_WORKER
    keeps those modules in one worker)."""
    mx = mjx.put_model(env_model)

    @jax.jit
    def run(dx, ctrls):
        def one(dx, ctrl):
            dx = mjx.step(mx, dx.replace(ctrl=ctrl))
            return dx, (dx.qpos, dx.qvel)

        return jax.lax.scan(one, dx, ctrls)

    return types.SimpleNamespace(run=run, count=PHYSICS_STEPS)
