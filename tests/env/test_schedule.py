"""Training schedule: the gait-aware forward-speed curriculum and command resampling restarting the windows."""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from specloco.env import gaits
from specloco.env.config import default_config, override_config
from specloco.env.joystick import BarkourJoystick
from specloco.env.reward import ZeroReward


def _reset_batch(cfg, n=512, seed=0):
    # MuJoCo C physics: the commands and the observation do not depend on the backend, and MJX's
    # reset compiles for ~15 s per config
    env = BarkourJoystick(dataclasses.replace(cfg, physics="mujoco_c"), reward=ZeroReward())
    state = jax.jit(jax.vmap(env.reset))(jax.random.split(jax.random.PRNGKey(seed), n))
    return env, jax.device_get(state)


def test_gait_aware_curriculum_config():
    cu = default_config("mg").curriculum
    assert cu.enabled and cu.vx_max_stages == (0.7, 1.7, 1.9) and cu.steps_per_stage == 16276
    assert cu.start_level == 0
    assert not override_config(default_config("mg"), {"curriculum.enabled": False}).curriculum.enabled
    assert override_config(default_config("mg"), {"curriculum.steps_per_stage": 100}).curriculum.steps_per_stage == 100
    assert default_config("mg").command.clear_windows_on_resample and default_config("ga").command.clear_windows_on_resample
    assert not override_config(default_config("mg"), {"command.clear_windows_on_resample": False}).command.clear_windows_on_resample
    env = BarkourJoystick(default_config("mg"), reward=ZeroReward())
    level = jax.jit(env._level)
    spc = cu.steps_per_stage
    assert [int(level(jnp.int32(s))) for s in (0, spc - 1, spc, 2 * spc, 100 * spc)] == [0, 0, 1, 2, 2]


def test_gait_aware_stages_sample_easier_gaits_first():
    keys = jax.random.split(jax.random.PRNGKey(1), 4000)
    env = BarkourJoystick(default_config("mg"), reward=ZeroReward())
    sample = jax.jit(jax.vmap(env._sample_command, in_axes=(0, None)))
    # the regime probabilities (0.25, 0.35, 0.40) renormalised over the regimes each stage reaches
    expected = {0: [1.0, 0.0, 0.0], 1: [0.25 / 0.6, 0.35 / 0.6, 0.0], 2: [0.25, 0.35, 0.40]}
    for lvl, shares in expected.items():
        cmd = np.asarray(sample(keys, jnp.int32(lvl)))
        mode = np.asarray(gaits.gait_mode(jnp.asarray(cmd[:, 0])))
        np.testing.assert_allclose(np.bincount(mode, minlength=3) / len(mode), shares, atol=0.03)
        assert cmd[:, 0].min() >= 0.0 and cmd[:, 0].max() <= env.config.curriculum.vx_max_stages[lvl]


@pytest.mark.parametrize("overrides", [{"curriculum.start_level": 0}, {"curriculum.enabled": False}],
                         ids=["stage0", "curriculum_off"])
def test_gait_aware_reset_commands_and_one_hot_follow_the_stage(overrides):
    # Stage 2 (every regime) is the stage sampler's test above; the reset cases are the first stage
    # and no curriculum (every regime at once).
    env, s = _reset_batch(override_config(default_config("mg"), overrides))
    cmd, mode, obs = s.info["command"], s.info["gait_mode"], s.obs
    np.testing.assert_array_equal(s.info["curriculum_level"], env.config.curriculum.start_level)
    np.testing.assert_array_equal(mode, np.asarray(gaits.gait_mode(jnp.asarray(cmd[:, 0]))))
    np.testing.assert_array_equal(obs[:, 31:34], np.eye(3, dtype=np.float32)[mode])  # newest frame's one-hot
    if env.config.curriculum.enabled:
        assert np.all(mode == gaits.WALKING_TROT) and cmd[:, 0].max() <= 0.7
    else:
        assert set(np.unique(mode)) == {gaits.WALKING_TROT, gaits.TROT, gaits.BOUND}


# ------------------------------------------------------------------------------------------------
# command resampling clears the signal window and the reward state


class _StepsSinceInit:
    """Reward state: transitions since ``init``; the reward is the state the step was handed."""

    name = "steps_since_init"
    metric_names = ("seen",)

    def init(self, signals):
        return jnp.zeros((), jnp.int32)

    def __call__(self, state, signals, info):
        seen = state.astype(jnp.float32)
        return state + 1, seen, {"seen": seen}


RESAMPLE, STEPS = 5, 12


def _run(clear: bool | None):
    """2 vmapped envs (env 1 with a fixed command) for STEPS zero-action steps; per-step (STEPS, 2) arrays."""
    cfg = default_config("ga")
    command = dataclasses.replace(cfg.command, resample_steps=RESAMPLE)
    if clear is not None:  # None: the default
        command = dataclasses.replace(command, clear_windows_on_resample=clear)
    cfg = dataclasses.replace(cfg, command=command, noise=dataclasses.replace(cfg.noise, obs=0.0))
    env = BarkourJoystick(cfg, reward=_StepsSinceInit())

    @jax.jit
    def run(key):
        state = jax.vmap(env.reset)(jax.random.split(key, 2))
        fixed = jax.vmap(env.with_command)(state, jnp.array([[0.3, 0.0, 0.0]] * 2))
        state = jax.tree_util.tree_map(lambda a, b: jnp.stack([a[0], b[1]]), state, fixed)

        def body(s, _):
            s = jax.vmap(env.step)(s, jnp.zeros((2, 12)))
            w = s.info["window"]
            return s, (s.info["step"], s.info["reward_state"], s.reward, w.count, w.buf, s.info["command"])

        return jax.lax.scan(body, state, None, length=STEPS)[1]

    return jax.device_get(run(jax.random.PRNGKey(0)))


@pytest.mark.slow  # a stepping program per case: ~25 s each on 2 cores
@pytest.mark.parametrize("clear", [None, False])
def test_resample_restarts_window_and_reward_state(clear):
    step, rstate, reward, count, buf, cmd = _run(clear)
    k = np.arange(1, STEPS + 1)
    np.testing.assert_array_equal(step, np.stack([k, k], 1))
    # env 1 (fixed command) never resamples: nothing restarts
    np.testing.assert_array_equal(rstate[:, 1], k)
    np.testing.assert_array_equal(count[:, 1], np.minimum(k + 1, 20))
    resampled = k % RESAMPLE == 0
    assert np.all(np.abs(cmd[resampled, 0, 0] - cmd[np.roll(resampled, -1), 0, 0]) > 0)  # new commands
    if clear is False:
        np.testing.assert_array_equal(rstate[:, 0], k)
        np.testing.assert_array_equal(count[:, 0], np.minimum(k + 1, 20))
        return
    # steps since the last (re)start: the reward state is re-initialised at the resample step itself,
    # so that step's reward is computed from the init state, as an episode's first step is
    since = np.where(k < RESAMPLE, k, k % RESAMPLE + 1)
    np.testing.assert_array_equal(rstate[:, 0], since)
    np.testing.assert_array_equal(reward[:, 0], since - 1)
    # the window restarts as at an episode start: the start state's contacts, then this step's
    np.testing.assert_array_equal(count[:, 0], since + 1)
    for i in np.flatnonzero(resampled):
        assert np.all(buf[i, 0, :-2] == 0.0) and np.all(buf[i, 0, -2:] == 1.0)  # standing: all feet down
