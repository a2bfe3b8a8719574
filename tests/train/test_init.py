"""``train --init``: what a policy may start, what it is refused, and the fine-tuning knobs that act on the
starting policy (its observation statistics kept, its exploration std set)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from specloco.env.config import config_dict, default_config
from specloco.train.config import TrainConfigError
from specloco.train import preset
from specloco.train.init import check_interface, interface_hash, load_init_params, policy_interface
from specloco.train.networks import initial_params
from train_toy import toy_factory


def _env(setting="gait_aware", **changes):
    return config_dict(dataclasses.replace(default_config(setting), **changes))


def test_fine_tuning_knobs_are_not_part_of_the_interface():
    a = _env()
    b = _env(window=30)
    b["command"] = {**b["command"], "vx_max": 2.5}
    b["curriculum"] = {**b["curriculum"], "enabled": False}
    b["dr"] = {**b["dr"], "enabled": False}
    b["noise"] = {"obs": 0.0}
    b["window"] = a["window"]
    check_interface(a, b, "here")  # no error
    assert interface_hash(a) == interface_hash(b)
    assert set(policy_interface(a)) == {"setting", "ctrl_dt", "sim_dt", "action_scale", "history", "sensors", "gait"}


def test_another_setting_or_action_scale_is_refused_with_both_values():
    with pytest.raises(TrainConfigError, match=r"setting: 'gait_aware' \(policy\) vs 'gait_agnostic' \(this run\)"):
        check_interface(_env("gait_aware"), _env("gait_agnostic"), "--init runs/x")
    with pytest.raises(TrainConfigError, match=r"action_scale: 0.3 \(policy\) vs 0.5"):
        check_interface(_env(), _env(action_scale=0.5), "--init runs/x")
    assert interface_hash(_env()) != interface_hash(_env(action_scale=0.5))
    with pytest.raises(TrainConfigError, match="records no env config"):
        check_interface(None, _env(), "--init runs/x")


def test_a_policy_file_of_another_setting_is_refused(tmp_path):
    from specloco.train import presets
    from specloco.train.checkpoints import save_policy_file
    from specloco.train.policy import network_meta
    from specloco.train.networks import initial_params

    cfg = presets.preset("smoke", setting="gait_agnostic")
    env = _env("gait_agnostic")
    norm, policy, _ = initial_params(cfg, 465, 12, 0)
    meta = {"network": network_meta(465, 12, cfg.policy_hidden_layer_sizes, cfg.value_hidden_layer_sizes, True),
            "env_config": env, "setting": "gait_agnostic", "step": 0}
    save_policy_file(tmp_path / "policy.msgpack", (norm, policy), meta)
    with pytest.raises(TrainConfigError, match="made for another env: setting"):
        load_init_params(tmp_path, cfg, _env("gait_aware"))
    n, p, v = load_init_params(tmp_path, cfg, env)
    assert v is None  # a policy file holds no value network
    bigger = cfg.replace(policy_hidden_layer_sizes=(64, 64))
    with pytest.raises(TrainConfigError, match=r"layers \[128, 128, 128, 128\], this run's \[64, 64\]"):
        load_init_params(tmp_path, bigger, env)


def test_freeze_normalizer_rules():
    assert preset("smoke").freeze_normalizer is False
    with pytest.raises(TrainConfigError, match="freeze_normalizer=True.*set init too"):
        preset("smoke", freeze_normalizer=True)
    with pytest.raises(TrainConfigError, match="freeze_normalizer=True.*needs normalize_observations"):
        preset("smoke", init="runs/x", freeze_normalizer=True, normalize_observations=False)
    with pytest.raises(TrainConfigError, match="'freeze_normalizer' expects true/false, got 'yes'"):
        preset("smoke", init="runs/x", freeze_normalizer="yes")


def test_a_frozen_normaliser_is_the_starting_policys_to_the_bit(tmp_path):
    """Fine-tuned with ``freeze_normalizer``, the run's normaliser is its start's, bit for bit, while the
    policy moves; without it PPO's rollouts move the statistics."""
    import jax

    from specloco.train.checkpoints import list_checkpoints, load_checkpoint_params
    from specloco.train.ppo import train

    tiny = dict(num_envs=8, batch_size=8, num_minibatches=2, unroll_length=5, num_timesteps=80, eval_every=80,
                episode_length=20, num_eval_envs=4, policy_hidden_layer_sizes=(16, 16), value_hidden_layer_sizes=(16,))
    train(preset("smoke", **tiny), tmp_path / "start", env_factory=toy_factory(), progress=False)
    start = load_checkpoint_params(list_checkpoints(tmp_path / "start")[-1])

    def tuned(name, freeze):
        cfg = preset("smoke", **tiny, init=str(tmp_path / "start"), freeze_normalizer=freeze)
        train(cfg, tmp_path / name, env_factory=toy_factory(), progress=False)
        return load_checkpoint_params(list_checkpoints(tmp_path / name)[-1])

    frozen, free = tuned("frozen", True), tuned("free", False)
    leaves = lambda tree: [np.asarray(x) for x in jax.tree_util.tree_leaves(tree)]  # noqa: E731
    for a, b in zip(leaves(start[0]), leaves(frozen[0])):
        np.testing.assert_array_equal(a, b)
    assert not np.array_equal(np.asarray(start[0].mean), np.asarray(free[0].mean))
    assert any(not np.array_equal(a, b) for a, b in zip(leaves(start[1]), leaves(frozen[1])))  # the policy trained


def test_init_action_std_rules():
    assert preset("smoke").init_action_std is None
    with pytest.raises(TrainConfigError, match="init_action_std=0.1.*set init too"):
        preset("smoke", init_action_std=0.1)
    for bad in (0.0, -0.1, float("nan")):
        with pytest.raises(TrainConfigError, match="init_action_std=.*must be a number > 0"):
            preset("smoke", init="runs/x", init_action_std=bad)


def test_with_action_std_sets_the_std_at_the_mean_observation_and_keeps_the_means():
    import jax
    import jax.numpy as jnp
    from brax.training.acme import running_statistics

    from specloco.train.init import with_action_std
    from specloco.train.networks import network_factory

    cfg = preset("smoke", policy_hidden_layer_sizes=(16, 16), value_hidden_layer_sizes=(16,))
    norm, policy, _ = initial_params(cfg, 4, 2, 0)
    obs = jax.random.normal(jax.random.PRNGKey(1), (64, 4)) * 2.0 + 1.0
    norm = running_statistics.update(norm, obs)  # a normaliser with a mean of its own
    net = network_factory(cfg)(4, 2)
    dist = net.parametric_action_distribution

    def loc_std(p, x):
        d = dist.create_dist(net.policy_network.apply(norm, p, x))
        return np.asarray(d.loc), np.asarray(d.scale)

    shifted = with_action_std(norm, policy, cfg, 4, 2, 0.1)
    _, std_at_mean = loc_std(shifted, jnp.asarray(norm.mean)[None])
    np.testing.assert_allclose(std_at_mean, 0.1, rtol=1e-5)
    loc0, std0 = loc_std(policy, obs)
    loc1, std1 = loc_std(shifted, obs)
    np.testing.assert_array_equal(loc0, loc1)  # the mean actions are the policy's
    assert not np.allclose(std0, std1)
    with pytest.raises(TrainConfigError, match="must exceed the policy's minimum std 0.001"):
        with_action_std(norm, policy, cfg, 4, 2, 0.0005)
