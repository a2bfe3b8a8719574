"""``train --init``: what a policy may start, and what it is refused."""

from __future__ import annotations

import dataclasses

import pytest

from specloco.env.config import config_dict, default_config
from specloco.train.config import TrainConfigError
from specloco.train.init import check_interface, interface_hash, load_init_params, policy_interface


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
