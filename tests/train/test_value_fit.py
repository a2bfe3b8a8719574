"""Value warm-up of a fine-tuning run: the returns it regresses on, its config rules, and a fit on the toy env."""

from __future__ import annotations

import numpy as np
import pytest

from specloco.train import preset
from specloco.train.config import TrainConfigError
from specloco.train.networks import initial_params
from specloco.train.value_fit import fit_value, returns_to_go, tail_steps
from train_toy import toy_factory


def test_returns_to_go_by_hand():
    rewards = np.array([[1.0, 1.0], [2.0, 1.0], [3.0, 1.0]])  # [T=3, B=2]
    alive = np.array([[1, 1], [1, 1], [1, 0]])  # env 1 terminated at step 1 (its reward counts, step 2's not)
    # gamma 0.5. env 0: G2 = 3, G1 = 2 + 1.5 = 3.5, G0 = 1 + 1.75 = 2.75; env 1: G2 = 0, G1 = 1, G0 = 1.5
    np.testing.assert_allclose(returns_to_go(rewards, alive, 0.5), [[2.75, 1.5], [3.5, 1.0], [3.0, 0.0]])


def test_tail_is_where_the_discount_falls_to_one_percent():
    assert tail_steps(0.955) == 101  # log 0.01 / log 0.955 = 100.02
    assert 0.955 ** tail_steps(0.955) <= 0.01 < 0.955 ** (tail_steps(0.955) - 1)
    with pytest.raises(ValueError, match="discount in"):
        tail_steps(1.0)


def test_config_rules():
    assert preset("smoke").value_warmup_steps == 0
    with pytest.raises(TrainConfigError, match="value_warmup_steps=100.*set init too"):
        preset("smoke", value_warmup_steps=100)
    with pytest.raises(TrainConfigError, match="value_warmup_steps=-1.*integer >= 0"):
        preset("smoke", init="runs/x", value_warmup_steps=-1)
    assert preset("smoke", init="runs/x", value_warmup_steps=10).value_warmup_steps == 10


def test_fit_on_the_toy_env_explains_the_returns():
    cfg = preset("smoke", num_envs=8, episode_length=20, discounting=0.8, domain_randomization=False,
                 policy_hidden_layer_sizes=(16, 16), value_hidden_layer_sizes=(32, 32))
    bundle = toy_factory()(cfg, 0)
    params = initial_params(cfg, bundle.env.observation_size, bundle.env.action_size, 0)
    value, report = fit_value(cfg, bundle, params, steps=1000, seed=0, gradient_steps=300)
    tail = tail_steps(0.8)  # 21
    length = 20 + tail
    assert report.tail == tail and report.env_steps == 8 * length * 4  # ceil(1000 / (8 * 41)) = 4 batches
    assert 0 < report.samples <= 4 * 8 * 20
    assert report.return_mean < 0  # reward -|x|^2
    assert report.loss_end < 0.2 * report.loss_start and report.explained_variance > 0.5
    import jax

    assert jax.tree.structure(value) == jax.tree.structure(params[2])  # the same network, refitted


def test_a_run_started_from_a_policy_file_fits_its_value_first_and_records_it(tmp_path, capsys):
    import json

    from specloco.train.ppo import train

    tiny = dict(num_envs=8, batch_size=8, num_minibatches=2, unroll_length=5, num_timesteps=80, eval_every=80,
                episode_length=20, num_eval_envs=4, policy_hidden_layer_sizes=(16, 16), value_hidden_layer_sizes=(16,))
    train(preset("smoke", **tiny), tmp_path / "start", env_factory=toy_factory(), progress=False)
    # a policy file holds no value network: the warm-up fits the fresh one
    cfg = preset("smoke", **tiny, init=str(tmp_path / "start" / "policy.msgpack"), value_warmup_steps=300)
    train(cfg, tmp_path / "tuned", env_factory=toy_factory(), progress=False)
    fit = json.loads((tmp_path / "tuned" / "run.json").read_text())["value_warmup"]
    assert fit["env_steps"] >= 300 and fit["samples"] > 0 and fit["loss_end"] < fit["loss_start"]
    assert "value warm-up: " in capsys.readouterr().err
    # a run directory brings its checkpoint's value network: nothing to warm up
    cfg = cfg.replace(init=str(tmp_path / "start"))
    train(cfg, tmp_path / "again", env_factory=toy_factory(), progress=False)
    assert "value_warmup" not in json.loads((tmp_path / "again" / "run.json").read_text())
    assert "value warm-up skipped" in capsys.readouterr().err

