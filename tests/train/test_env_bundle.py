"""How a TrainConfig becomes the env brax trains on: curriculum from the budget, resume offsets, DR keys."""

from __future__ import annotations

import jax
import numpy as np

from specloco.env.reward import ZeroReward
from specloco.train import preset
from specloco.train.envs import make_env
from specloco.train.brax_call import _fixed_key_randomization


def test_gait_agnostic_curriculum_follows_the_budget():
    cfg = preset("smoke", setting="ga", num_timesteps=80_000, curriculum_stage_steps=10_000)
    b = make_env(cfg, 0, reward=ZeroReward())
    cu = b.env.config.curriculum
    # 10 000 env steps per stage over 32 envs = 312 per-env steps per stage
    assert cu.enabled and cu.steps_per_stage == 10_000 // 32 == 312 and cu.start_level == 0
    assert b.total_steps_offset == 0
    # evaluation: curriculum off, the last stage's top speed
    assert not b.eval_env.config.curriculum.enabled
    assert b.eval_env.config.command.vx_max == cu.vx_max_stages[-1] == 1.9


def test_resume_places_the_curriculum_where_the_run_stands():
    cfg = preset("smoke", setting="ga", num_timesteps=80_000, curriculum_stage_steps=10_000)
    b = make_env(cfg, 25_600, reward=ZeroReward())
    # 25 600 env steps / 32 envs = 800 per-env steps: level 800 // 312 = 2 once the envs step
    assert b.total_steps_offset == 800 and b.env.config.curriculum.steps_per_stage == 312
    assert b.env.config.curriculum.start_level == 0
    assert int(b.env._level(np.int32(b.total_steps_offset + 1))) == 2


def test_gait_aware_curriculum_adds_one_regime_per_stage():
    # as the paper's multi-gait code: easier gaits first (walking-trot, + trot, + bound)
    b = make_env(preset("smoke", setting="mg", num_timesteps=96_000), 32_000, reward=ZeroReward())
    cu = b.env.config.curriculum
    assert cu.enabled and cu.vx_max_stages == (0.7, 1.7, 1.9)
    # 96 000 / 3 stages = 32 000 env steps per stage / 32 envs = 1000 per-env steps; 32 000 steps in: 1000
    assert cu.steps_per_stage == 1000 and b.total_steps_offset == 1000
    assert not b.eval_env.config.curriculum.enabled and b.eval_env.config.command.vx_max == 1.9
    assert b.env.observation_size == 510 and b.randomization_fn is not None


def test_env_overrides_and_dr_switch():
    cfg = preset("smoke", env_overrides={"noise.obs": 0.001, "push.kick_vel": 0.001}, domain_randomization=False)
    b = make_env(cfg, 0, reward=ZeroReward())
    assert b.env.config.noise.obs == 0.001 and b.env.config.push.kick_vel == 0.001
    assert b.randomization_fn is None


def test_domain_randomisation_keys_come_from_the_run_seed():
    seen = []

    def fake(sys, rng):
        seen.append(np.asarray(rng))
        return sys, None

    brax_keys_a = jax.random.split(jax.random.PRNGKey(1), 4)
    brax_keys_b = jax.random.split(jax.random.PRNGKey(2), 4)
    _fixed_key_randomization(fake, None, brax_keys_a, seed=7)
    _fixed_key_randomization(fake, None, brax_keys_b, seed=7)
    _fixed_key_randomization(fake, None, brax_keys_a, seed=8)
    np.testing.assert_array_equal(seen[0], seen[1])  # brax's per-call key does not matter
    assert seen[0].shape == (4, 2) and not np.array_equal(seen[0], seen[2])  # the run's seed does


def test_signal_window_tied_to_the_horizon_or_given():
    tied = make_env(preset("smoke", horizon=7, signal_window="tied"), 0, reward=ZeroReward())
    assert tied.env.config.window == 8  # H + 1
    fixed = make_env(preset("smoke", horizon=7), 0, reward=ZeroReward())
    assert fixed.env.config.window == 20
    given = make_env(preset("smoke", signal_window=12), 0, reward=ZeroReward())
    assert given.env.config.window == given.eval_env.config.window == 12


def test_window_warning_when_the_spec_set_was_fitted_with_another_window():
    from specloco.rewards.registry import make_reward
    from specloco.train.envs import window_warning

    reward = make_reward("stl:human-mg-fitted", "mg", horizon=10)
    assert reward.spec_set.metadata["fit"]["signal_window"] == 20
    assert window_warning(reward, 20) is None
    msg = window_warning(reward, 11)
    assert "W = 20" in msg and "W = 11" in msg and "duty_factor" in msg and "--signal-window 11" in msg
