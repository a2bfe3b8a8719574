"""Joystick env: config, commands, gait modes, standing, Brax wrappers (DR + auto-reset), NaN guard."""

from __future__ import annotations

import dataclasses
import functools

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from brax.envs.wrappers import training as brax_training

from specloco.env import EnvConfigError, gaits
from specloco.env.config import default_config, override_config
from specloco.env.joystick import BarkourJoystick, rollout
from specloco.env.randomize import make_randomization_fn
from specloco.rewards import HeuristicReward


@pytest.fixture(scope="module")
def env_mg():
    return BarkourJoystick(default_config("mg"), reward=HeuristicReward())


@pytest.fixture(scope="module")
def env_ga():
    return BarkourJoystick(default_config("ga"), reward=HeuristicReward())


def test_config_settings_and_overrides():
    assert default_config("mg") == default_config("gait_aware")
    assert default_config("ga").setting == "gait_agnostic" and default_config("ga").curriculum.enabled
    assert default_config("mg").curriculum.enabled  # 3 stages, see test_schedule.py
    cfg = override_config(default_config("ga"), {"command.vx_max": 1, "noise.obs": 0.0, "curriculum.vx_max_stages": [0.5, 1.0]})
    assert cfg.command.vx_max == 1.0 and isinstance(cfg.command.vx_max, float)
    assert cfg.curriculum.vx_max_stages == (0.5, 1.0)
    assert override_config(cfg, {"setting": "mg"}).setting == "gait_aware"
    with pytest.raises(EnvConfigError, match="command has no 'vxmax'.*vx_max"):
        override_config(cfg, {"command.vxmax": 1.0})
    with pytest.raises(EnvConfigError, match="expects true/false"):
        override_config(cfg, {"dr.enabled": "yes"})
    with pytest.raises(EnvConfigError, match="section"):
        override_config(cfg, {"command": 1.0})
    with pytest.raises(EnvConfigError, match="multiple of sim_dt"):
        override_config(cfg, {"ctrl_dt": 0.021})
    with pytest.raises(EnvConfigError, match="unknown setting"):
        default_config("walking")
    assert make_randomization_fn(override_config(cfg, {"dr.enabled": False})) is None


def test_sizes(env_mg, env_ga):
    assert env_mg.observation_size == 15 * 34 == 510
    assert env_ga.observation_size == 15 * 31 == 465
    assert env_mg.action_size == env_ga.action_size == 12
    assert env_mg.dt == pytest.approx(0.02)


def test_gait_modes():
    vx = jnp.array([0.0, 0.7, 0.71, 1.7, 1.71, -2.0])
    np.testing.assert_array_equal(gaits.gait_mode(vx), [0, 0, 1, 1, 2, 2])
    # hysteresis 0.05: staying in trot at 0.68 (within 0.05 of 0.7), leaving it at 0.6
    np.testing.assert_array_equal(gaits.gait_mode(jnp.array([0.68, 0.6, 1.74, 1.8]), jnp.array([1, 1, 1, 1]), hysteresis=0.05),
                                  [1, 0, 1, 2])
    share = gaits.pattern_shares(np.array([[1, 0, 0, 1], [0, 1, 1, 0], [1, 1, 1, 1], [0, 0, 0, 0]]))
    assert share["diagonal_pair"] == 0.5 and share["four_feet"] == 0.25 and share["flight"] == 0.25
    assert sum(share.values()) == pytest.approx(1.0)


def test_command_sampling_and_curriculum(env_ga):
    keys = jax.random.split(jax.random.PRNGKey(0), 4000)
    sample = jax.jit(jax.vmap(env_ga._sample_command, in_axes=(0, None)))
    low = np.asarray(sample(keys, jnp.int32(0)))  # stage 0: vmax 0.5 -> walking-trot only
    assert low[:, 0].min() >= 0.0 and low[:, 0].max() <= 0.5
    assert np.abs(low[:, 1]).max() <= 0.2 and np.abs(low[:, 2]).max() <= 0.2
    top = np.asarray(sample(keys, jnp.int32(7)))  # stage 7: vmax 1.9, all regimes
    mode = np.asarray(gaits.gait_mode(jnp.asarray(top[:, 0])))
    shares = np.bincount(mode, minlength=3) / len(mode)
    np.testing.assert_allclose(shares, [0.25, 0.35, 0.40], atol=0.03)
    assert top[:, 0].max() <= 1.9
    bound = top[mode == 2]
    assert np.all(bound[:, 1:] == 0.0)  # bound commands are straight
    level = jax.jit(env_ga._level)
    spc = env_ga.config.curriculum.steps_per_stage
    assert [int(level(jnp.int32(s))) for s in (0, spc - 1, spc, 3 * spc, 100 * spc)] == [0, 0, 1, 3, 7]


@pytest.mark.slow  # 16 envs x 500 MJX steps: ~50 s on 2 cores
def test_zero_action_stands_with_dr(env_mg):
    """500 steps of zero action (hold home) over 16 envs with friction and kp randomised."""
    res = rollout(env_mg, "zero", num_envs=16, steps=500, seed=0, dr=True)
    s = res.summary()
    assert s["survival_rate"] == 1.0
    h = res.signals["base_height"]
    assert s["mean_base_height"] >= 0.22  # measured 0.224 (kp 35 nominal settles at 0.2268)
    assert h.min() >= 0.19  # kp 30 envs sag to ~0.20
    assert s["contact_pattern_share"]["four_feet"] == 1.0
    for k, v in res.signals.items():
        assert np.all(np.isfinite(v)), k
    assert np.all(np.isfinite(res.reward)) and res.reward.shape == (16, 500)
    assert res.signals["joint_torque"].shape == (16, 500, 12)
    np.testing.assert_array_equal(res.gait_mode, np.asarray(gaits.gait_mode(jnp.asarray(res.command[..., 0]))))


def test_brax_wrappers_autoreset_dr_nan(monkeypatch, tmp_path):
    """Brax's training wrappers (DR vmap, 25-step episodes, auto-reset); fixed commands; a NaN state.
    On MuJoCo C physics (what is tested is the env around the physics; MJX would add ~25 s of compiling),
    which logs the NaN state's warning to MUJOCO_LOG.TXT in the working directory: a temporary one."""
    monkeypatch.chdir(tmp_path)
    env_ga = BarkourJoystick(dataclasses.replace(default_config("ga"), physics="mujoco_c"), reward=HeuristicReward())
    n, ep, steps = 6, 25, 60
    cfg = env_ga.config
    rand = functools.partial(make_randomization_fn(cfg), rng=jax.random.split(jax.random.PRNGKey(3), n))
    wrapped = brax_training.wrap(env_ga, episode_length=ep, randomization_fn=rand)

    @jax.jit
    def run(key):
        state = wrapped.reset(jax.random.split(key, n))
        state = state.replace(info=dict(state.info))
        fixed = jax.vmap(env_ga.with_command)(state, jnp.tile(jnp.array([[0.3, 0.0, 0.0]]), (n, 1)))
        take = jnp.arange(n) < 2  # envs 0, 1: fixed command 0.3 m/s
        state = jax.tree_util.tree_map(lambda a, b: jnp.where(take.reshape((-1,) + (1,) * (a.ndim - 1)), a, b), fixed, state)
        # env 5 becomes non-finite
        ps = state.pipeline_state
        state = state.replace(pipeline_state=ps.replace(qvel=ps.qvel.at[5].set(jnp.nan)))

        def body(s, k):
            a = 0.3 * jax.random.uniform(k, (n, 12), minval=-1, maxval=1)
            s = wrapped.step(s, a)
            return s, (s.obs, s.reward, s.done, s.info["step"], s.info["steps"], s.info["command"],
                       s.info["window"].count, s.metrics, s.info["signals"]["vx_cmd"], s.info["total_steps"])

        return jax.lax.scan(body, state, jax.random.split(key, steps))[1]

    obs, rew, done, step, bsteps, cmd, wcount, metrics, vx_cmd, total = jax.device_get(run(jax.random.PRNGKey(0)))
    assert obs.shape == (steps, n, 465) and rew.shape == (steps, n)
    assert np.all(np.isfinite(obs)) and np.all(np.isfinite(rew))
    assert set(metrics) == set(HeuristicReward.metric_names)
    assert all(np.all(np.isfinite(v)) for v in metrics.values())
    assert done[0, 5] == 1.0  # the NaN env terminates at once ...
    assert np.all(np.isfinite(obs[:, 5]))  # ... and never shows NaN
    # our per-episode counter agrees with Brax's EpisodeWrapper counter through resets and truncations
    np.testing.assert_array_equal(step, bsteps.astype(np.int32))
    assert np.all(step <= ep) and np.any(step[ep:] < ep)  # episodes restarted after the time limit
    assert np.all(wcount <= np.minimum(step + 1, env_ga.config.window))
    np.testing.assert_array_equal(total[:, 0], np.arange(1, steps + 1))  # survives resets
    # fixed commands stay fixed across episodes; others are resampled at episode starts
    np.testing.assert_allclose(cmd[:, :2, 0], 0.3)
    np.testing.assert_allclose(vx_cmd[:, :2], 0.3)
    first_ep, later = cmd[0, 2:, 0], cmd[ep + 2, 2:, 0]
    assert np.any(np.abs(first_ep - later) > 1e-6)
    assert np.all(np.abs(cmd[..., 0]) <= cfg.curriculum.vx_max_stages[0] + 1e-6)  # stage 0


class _BrokenReward:
    """The heuristic reward, but NaN every other step, with one metric +inf and one NaN."""

    def __init__(self):
        self.inner = HeuristicReward()
        self.name = "broken"
        self.metric_names = self.inner.metric_names + ("reward/inf", "reward/nan")

    def init(self, signals):
        return self.inner.init(signals)

    def __call__(self, state, signals, info):
        state, r, m = self.inner(state, signals, info)
        r = jnp.where(info["step"] % 2 == 0, jnp.nan, r)
        return state, r, {**m, "reward/inf": jnp.inf, "reward/nan": jnp.nan}


def test_a_non_finite_reward_source_never_leaves_the_env():
    """A reward source's NaN reward is 0 and its non-finite metrics are finite (inf -> float32 max) in the
    env's state, before any wrapper; on the other steps the source's reward passes. The C physics
    backend keeps MJX out of the compiled step (seconds, not a minute); the guard does not depend on it."""
    import dataclasses

    env = BarkourJoystick(dataclasses.replace(default_config("mg"), physics="mujoco_c"), reward=_BrokenReward())
    step = jax.jit(env.step)
    state = jax.jit(env.reset)(jax.random.PRNGKey(0))
    rewards = []
    for _ in range(2):  # steps 1 (the source's reward) and 2 (NaN)
        state = step(state, jnp.zeros(12))
        rewards.append(float(state.reward))
        assert float(state.metrics["reward/inf"]) == float(np.finfo(np.float32).max)
        assert float(state.metrics["reward/nan"]) == 0.0
    assert np.isfinite(rewards[0]) and rewards[0] != 0.0 and rewards[1] == 0.0
