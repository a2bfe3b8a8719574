"""The ``mujoco_c`` physics backend (:mod:`specloco.env.physics_c`) against MJX and plain MuJoCo C.

The fast tests step the open-loop joint-target pattern of ``test_mjx_vs_c.py`` through the env's
``physics_step`` with ``mujoco_c``, through MJX (the same jitted ``mjx.step`` on the same model as
``test_mjx_vs_c.py``, so it shares that test's compiled program) and through a plain MuJoCo C loop,
and hold them to that file's tolerances; the signals and the heuristic reward computed from each
backend's states agree. The slow test runs whole env rollouts (STL reward, domain randomisation)
through both backends.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest
from mujoco import mjx

from specloco.env import EnvConfigError, PhysicsBackendError, physics_c
from specloco.env.config import default_config, override_config
from specloco.env.joystick import BarkourJoystick, rollout
from specloco.env.randomize import randomization_fn
from specloco.env.rollout import on_model
from specloco.rewards import HeuristicReward
from specloco.robot import constants as C

STEPS = 25
COMMAND = (0.5, 0.0, 0.0)
# how far each signal may differ between the backends: atol + rtol * (largest |value| of the signal)
SIGNAL_RTOL = 0.02
SIGNAL_ATOL = 1e-3


def _c_env(**over) -> BarkourJoystick:
    return BarkourJoystick(dataclasses.replace(default_config("mg"), physics="mujoco_c", **over),
                           reward=HeuristicReward())


def _targets() -> np.ndarray:
    """test_mjx_vs_c.py's open-loop pattern: (STEPS, 12) joint targets."""
    t = np.arange(STEPS) * C.CTRL_DT
    targets = C.HOME_CTRL[None] + 0.25 * np.sin(2 * np.pi * 2.0 * t[:, None] + np.arange(12)[None])
    return np.clip(targets, C.ENV_JOINT_LOWER, C.ENV_JOINT_UPPER)


@pytest.fixture(scope="module")
def traj():
    """Per backend the states after each control step: {"c": CData (STEPS, ...), "mjx": mjx.Data
    (STEPS, ...), "ref": qpos (STEPS, 19) of plain MuJoCo C in float64}."""
    env = _c_env()
    model = env.mj_model  # sensors off, timestep = sim_dt: the model test_mjx_vs_c.py steps
    sub = env._n_substeps
    targets = _targets()
    d = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, d, 0)
    mujoco.mj_forward(model, d)
    q0, v0, c0 = (jnp.asarray(x, jnp.float32) for x in (d.qpos, d.qvel, d.ctrl))
    dx = mjx.put_data(model, d)

    ref = []
    for k in range(STEPS):
        d.ctrl[:] = targets[k]
        mujoco.mj_step(model, d, sub)
        ref.append(d.qpos.copy())

    mx = mjx.put_model(model)
    step = jax.jit(mjx.step)
    out_mjx = []
    for k in range(STEPS):
        dx = dx.replace(ctrl=jnp.asarray(targets[k], jnp.float32))
        for _ in range(sub):
            dx = step(mx, dx)
        out_mjx.append(dx)

    @jax.jit
    def run_c(q, v, c, targets):
        data = physics_c.init_data(env._c, env.sys, q, v, c)
        return jax.lax.scan(lambda dc, tg: (env.physics_step(dc, tg),) * 2, data, targets)[1]

    out_c = run_c(q0, v0, c0, jnp.asarray(targets, jnp.float32))
    stack = lambda xs: jax.tree_util.tree_map(lambda *a: jnp.stack(a), *xs)  # noqa: E731
    return {"env": env, "targets": targets, "c": out_c, "mjx": stack(out_mjx), "ref": np.array(ref)}


def test_trajectory_matches_mjx_and_c(traj):
    q_c, q_mjx = np.asarray(traj["c"].qpos), np.asarray(traj["mjx"].qpos)
    # test_mjx_vs_c.py's tolerances: one step 1e-4, the 25-step open-loop rollout 1e-2
    assert np.max(np.abs(q_c[0] - q_mjx[0])) < 1e-4
    err = np.max(np.abs(q_c - q_mjx))
    assert err < 1e-2, err  # measured 8e-7 (test_mjx_vs_c.py: 1e-2); without the warm start: 2e-2
    np.testing.assert_allclose(traj["c"].qvel[0], traj["mjx"].qvel[0], atol=1e-4)
    # against plain MuJoCo C the only difference is the float32 state between control steps
    err_ref = np.max(np.abs(q_c - traj["ref"]))
    assert err_ref < 1e-5, err_ref  # measured 1.5e-7; without the warm start carried: 2e-2
    assert np.all(np.isfinite(q_c)) and q_c.shape == (STEPS, 19)


def test_derived_fields_match_mjx(traj):
    """What the signals read besides qpos/qvel: the last substep's kinematics, forces and contacts."""
    c, x = traj["c"], traj["mjx"]
    for f in ("site_xpos", "subtree_com", "cvel", "actuator_force"):
        a, b = np.asarray(getattr(c, f)), np.asarray(getattr(x, f))
        assert a.shape == b.shape, f
        assert np.max(np.abs(a - b)) < 1e-2 + 0.02 * np.max(np.abs(b)), (f, np.max(np.abs(a - b)))


def _signals_and_rewards(env, data, targets):
    """(signals name -> (STEPS, ...), rewards (STEPS,)) of ``data`` (stacked states) with the env's
    signal window and reward state carried along, the command fixed."""
    cmd = jnp.asarray(COMMAND, jnp.float32)
    actions = jax.vmap(env.targets_to_action)(jnp.asarray(targets, jnp.float32))

    def body(carry, xs):
        window, rstate, last = carry
        d, action, k = xs
        signals, window = env.step_signals(d, cmd, action, last, window)
        info = {"command": cmd, "gait_mode": env._mode(cmd, None), "step": k + 1, "done": jnp.zeros(()),
                "first": (k == 0).astype(jnp.float32), "action": action, "last_action": last,
                "dt": env.config.ctrl_dt, "setting": env.config.setting}
        rstate, reward, _ = env.reward(rstate, signals, info)
        return (window, rstate, action), (signals, reward)

    from specloco.env import signals as sig

    window = sig.SignalWindow.empty(env.config.window)
    rstate = env.reward.init(sig.zero_signals())
    steps = jnp.arange(targets.shape[0], dtype=jnp.int32)
    return jax.jit(lambda d: jax.lax.scan(body, (window, rstate, jnp.zeros(12)), (d, actions, steps))[1])(data)


def test_signals_and_reward_match(traj):
    env = traj["env"]
    s_c, r_c = _signals_and_rewards(env, traj["c"], traj["targets"])
    s_x, r_x = _signals_and_rewards(env, traj["mjx"], traj["targets"])
    assert set(s_c) == set(s_x)
    bad = {}
    for name in s_c:
        a, b = np.asarray(s_c[name]), np.asarray(s_x[name])
        tol = SIGNAL_ATOL + SIGNAL_RTOL * max(1.0, float(np.max(np.abs(b))))
        if np.max(np.abs(a - b)) > tol:
            bad[name] = float(np.max(np.abs(a - b)))
    assert not bad, bad
    # the foot forces are those of the contacts (not all zero), assigned to the same feet
    f_c = np.stack([np.asarray(s_c[f"foot_force_{k}"]) for k in ("fl", "fr", "hl", "hr")], -1)
    assert np.max(f_c) > 10.0
    r_c, r_x = np.asarray(r_c), np.asarray(r_x)
    assert np.max(np.abs(r_c - r_x)) < 1e-2 * max(1.0, np.max(np.abs(r_x))), (r_c, r_x)


def test_batched_with_domain_randomisation():
    """vmapped over envs with one friction and kp each (as brax's DR wrapper does): each env matches
    MuJoCo C stepped on a model with that env's values; the values do change the trajectory."""
    env = _c_env(physics_threads=2)
    b, steps = 3, 8
    sys_v, in_axes = randomization_fn(env.sys, jax.random.split(jax.random.PRNGKey(3), b), env.config.dr)
    targets = np.broadcast_to(_targets()[:steps, None], (steps, b, 12)).copy()
    targets[:, 1] += 0.05  # envs differ in their actions too

    reset = jax.vmap(on_model(env, env.reset), in_axes=(in_axes, 0))
    step = jax.vmap(on_model(env, env.physics_step), in_axes=(in_axes, 0, 0))

    @jax.jit
    def run(keys, targets):
        data = reset(sys_v, keys).pipeline_state
        return jax.lax.scan(lambda d, tg: (step(sys_v, d, tg),) * 2, data, targets)[1]

    out = np.asarray(run(jax.random.split(jax.random.PRNGKey(0), b), jnp.asarray(targets, jnp.float32)).qpos)
    assert out.shape == (steps, b, 19)
    home = env._home_qpos.astype(np.float64)
    for i in range(b):
        m = env.mj_model.__copy__()
        for f in physics_c.RANDOMIZED_FIELDS:
            getattr(m, f)[:] = np.asarray(getattr(sys_v, f)[i])
        runs = {}
        for name, model in (("dr", m), ("plain", env.mj_model)):
            d = mujoco.MjData(model)
            d.qpos[:], d.ctrl[:] = home, home[7:]
            qs = []
            for k in range(steps):
                d.ctrl[:] = targets[k, i]
                mujoco.mj_step(model, d, env._n_substeps)
                qs.append(d.qpos.copy())
            runs[name] = np.max(np.abs(out[:, i] - np.array(qs)))
        assert runs["dr"] < 1e-4, (i, runs)
        assert runs["plain"] > 10 * runs["dr"], (i, runs)  # the test sees whether DR was applied


def test_randomised_fields_are_the_ones_passed():
    """The fields randomize.py swaps per env are exactly those the C backend sets on its models."""
    env = _c_env(physics_threads=1)
    _, in_axes = randomization_fn(env.sys, jax.random.split(jax.random.PRNGKey(0), 2), env.config.dr)
    paths = jax.tree_util.tree_flatten_with_path(in_axes)[0]  # the leaves that are not None: axis 0
    batched = {jax.tree_util.keystr(path).lstrip(".") for path, axis in paths if axis == 0}
    assert batched == set(physics_c.RANDOMIZED_FIELDS)


def test_bad_configuration_is_refused(monkeypatch):
    cfg = default_config("mg")
    assert cfg.physics == "mjx"
    assert override_config(cfg, {"physics": "mujoco_c"}).physics == "mujoco_c"
    with pytest.raises(PhysicsBackendError, match="one of mjx, mujoco_c, got 'bullet'"):
        override_config(cfg, {"physics": "bullet"})
    with pytest.raises(EnvConfigError, match="physics_threads must be >= 0.*-1"):
        override_config(cfg, {"physics_threads": -1})
    monkeypatch.setattr(jax, "default_backend", lambda: "gpu")
    with pytest.raises(PhysicsBackendError, match="physics=mujoco_c.*'gpu'.*physics=mjx"):
        _c_env()
    monkeypatch.setattr(jax, "default_backend", lambda: "cpu")
    monkeypatch.setattr(jax, "local_device_count", lambda: 2)
    with pytest.raises(PhysicsBackendError, match="one local device.*2"):
        _c_env()


def test_host_step_shapes_and_errors():
    env = _c_env(physics_threads=2)
    pool, m = env._c, env.mj_model
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    state = {"qpos": np.tile(d.qpos, (5, 1)), "qvel": np.zeros((1, m.nv)), "ctrl": d.qpos[7:],
             "qacc_warmstart": np.zeros((5, m.nv))}
    out = pool.step(state)
    assert out["qpos"].shape == (5, m.nq) and out["qpos"].dtype == np.float32
    assert out["contact_force"].shape == (5, pool.config.max_contacts)
    np.testing.assert_array_equal(out["qpos"][0], out["qpos"][4])  # same inputs, same result on either thread
    with pytest.raises(EnvConfigError, match="qvel has 3 rows, the batch 5"):
        pool.step({**state, "qvel": np.zeros((3, m.nv))})
    with pytest.raises(EnvConfigError, match=r"expected \(B, 19\)"):
        pool.step({**state, "qpos": np.zeros((5, 7))})


@pytest.mark.slow
def test_env_rollouts_agree():
    """Whole env rollouts (STL reward, DR, commands, resets) through both backends, the same actions."""
    from specloco.rewards.registry import make_reward

    reward = make_reward("stl:human-mg-fitted", "mg", horizon=10)
    out = {}
    for phys in ("mjx", "mujoco_c"):
        env = BarkourJoystick(dataclasses.replace(default_config("mg"), physics=phys), reward=reward)
        policy = lambda obs, key: 0.3 * jax.random.uniform(key, (obs.shape[0], 12), minval=-1.0, maxval=1.0)  # noqa: E731
        out[phys] = rollout(env, policy, num_envs=4, steps=40, seed=1, dr=True, command=(0.6, 0.0, 0.0))
    a, b = out["mjx"], out["mujoco_c"]
    assert np.max(np.abs(a.qpos - b.qpos)) < 2e-2
    np.testing.assert_array_equal(a.done, b.done)
    for name in a.signals:
        x, y = a.signals[name], b.signals[name]
        tol = SIGNAL_ATOL + SIGNAL_RTOL * max(1.0, float(np.max(np.abs(x))))
        assert np.max(np.abs(x - y)) <= tol, (name, float(np.max(np.abs(x - y))))
    assert np.max(np.abs(a.reward - b.reward)) < 2e-2 * max(1.0, float(np.max(np.abs(a.reward))))


def test_nested_vmap_matches_flat_batch(traj):
    """Under two vmaps (the callback's inputs then carry two batch axes, some of size 1) the result
    equals one vmap over the flattened batch."""
    env = traj["env"]
    data = jax.tree_util.tree_map(lambda x: x[:6].reshape(2, 3, *x.shape[1:]), traj["c"])
    targets = jnp.asarray(traj["targets"][:6].reshape(2, 3, 12), jnp.float32)
    nested = jax.jit(jax.vmap(jax.vmap(env.physics_step)))(data, targets)
    flat_in = jax.tree_util.tree_map(lambda x: x.reshape(6, *x.shape[2:]), data)
    flat = jax.jit(jax.vmap(env.physics_step))(flat_in, targets.reshape(6, 12))
    np.testing.assert_array_equal(np.asarray(nested.qpos).reshape(6, -1), np.asarray(flat.qpos))
    # one target for every env of the inner axis (that input unbatched there)
    one = jax.jit(jax.vmap(jax.vmap(env.physics_step, in_axes=(0, None))))(data, targets[:, 0])
    ref = jax.jit(jax.vmap(env.physics_step))(flat_in, jnp.repeat(targets[:, 0], 3, axis=0))
    np.testing.assert_array_equal(np.asarray(one.qpos).reshape(6, -1), np.asarray(ref.qpos))
