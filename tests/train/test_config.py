"""TrainConfig, presets, YAML form, step arithmetic and CLI argument handling (no JAX compilation)."""

from __future__ import annotations

import json

import pytest

from specloco.cli import main
from specloco.stl import load_spec_set
from specloco.train import PRESETS, TrainConfig, TrainConfigError, preset
from specloco.train.config import from_dict, resolved_stage_steps, to_dict
from specloco.train.brax_call import num_evals_for, realised_steps


def test_paper_preset_matches_the_paper_code():
    p = PRESETS["paper"]
    assert (p.num_envs, p.batch_size, p.num_minibatches, p.num_updates_per_batch, p.unroll_length) == (8192, 256, 32, 4, 30)
    assert (p.discounting, p.learning_rate, p.entropy_cost) == (0.955, 1.5e-4, 0.004)
    assert p.policy_hidden_layer_sizes == (128,) * 4 and p.normalize_observations and p.episode_length == 1000
    assert p.reward_scaling == 1.0
    # 256 * 32 * 30 = 245 760 env steps per PPO batch (paper-code-facts §f)
    assert p.steps_per_batch == 245_760


def test_smoke_preset_is_small():
    s = PRESETS["smoke"]
    assert 16 <= s.num_envs <= 64 and s.steps_per_batch <= 2000 and s.episode_length <= 250


def test_realised_steps_hand_computed():
    s = preset("smoke")
    # 20 000 steps, an eval every 10 000: 3 evals, 2 epochs of ceil(20000 / (2*1280)) = 8 batches of 1280
    assert num_evals_for(s, 20_000) == 3
    assert realised_steps(s, 20_000) == 2 * 8 * 1280 == 20_480
    # resuming to 40 000 leaves 19 520: 2 epochs of ceil(19520 / 2560) = 8 batches -> 20 480 more = 40 960
    assert realised_steps(s, 40_000 - 20_480) == 20_480
    p = preset("paper")
    # 400 M, eval every 40 M: 10 epochs of ceil(4e8 / (10 * 245760)) = 163 batches
    assert realised_steps(p, 400_000_000) == 10 * 163 * 245_760


def test_stage_steps_follow_the_budget():
    s = preset("smoke", num_timesteps=80_000)
    assert resolved_stage_steps(s, 8) == 10_000
    assert resolved_stage_steps(s.replace(curriculum_stage_steps=123), 8) == 123


@pytest.mark.parametrize("changes, field", [
    ({"num_envs": 24}, "num_envs"),              # 32*4 = 128 is not a multiple of 24
    ({"reward": "stl:"}, "reward"),
    ({"reward": "bogus"}, "reward"),
    ({"learning_rate": 0.0}, "learning_rate"),
    ({"policy_hidden_layer_sizes": ()}, "policy_hidden_layer_sizes"),
    ({"horizon": 0}, "horizon"),
    ({"setting": "quadruped"}, "setting"),
])
def test_bad_values_name_the_field(changes, field):
    with pytest.raises(TrainConfigError) as err:
        preset("smoke", **changes)
    assert field in str(err.value) or "setting" in str(err.value)


def test_unknown_preset_and_field():
    with pytest.raises(TrainConfigError, match="valid: smoke, cpu, paper"):
        preset("huge")
    with pytest.raises(TrainConfigError, match="unknown training config field"):
        preset("smoke", nonsense=1)


def test_yaml_round_trip():
    import yaml

    cfg = preset("paper", reward="stl:human-mg-fitted", horizon=30, env_overrides={"noise.obs": 0.001})
    back = from_dict(yaml.safe_load(yaml.safe_dump(to_dict(cfg))))
    assert back == cfg and isinstance(back.policy_hidden_layer_sizes, tuple)


def test_from_dict_rejects_unknown_and_mistyped():
    with pytest.raises(TrainConfigError, match="unknown field"):
        from_dict({"num_envz": 3})
    with pytest.raises(TrainConfigError, match="num_envs"):
        from_dict({"num_envs": "many"})
    with pytest.raises(TrainConfigError, match="normalize_observations"):
        from_dict({"normalize_observations": 1})


def test_every_field_has_a_docstring_entry():
    import dataclasses

    doc = TrainConfig.__doc__
    for f in dataclasses.fields(TrainConfig):
        assert f"{f.name}:" in doc, f.name


def test_cli_dry_run_prints_resolved_config(capsys):
    assert main(["train", "--preset", "paper", "--steps", "1000000", "--setting", "gait_agnostic", "--horizon", "30",
                 "--set", "learning_rate=1e-4", "--env-set", "noise.obs=0.001", "--out", "unused", "--dry-run"]) == 0
    cfg = json.loads(capsys.readouterr().out)["train"]
    assert cfg["num_timesteps"] == 1_000_000 and cfg["setting"] == "ga" and cfg["horizon"] == 30
    assert cfg["learning_rate"] == 1e-4 and cfg["env_overrides"] == {"noise.obs": 0.001} and cfg["num_envs"] == 8192


@pytest.mark.parametrize("bad, named", [("physics=bullet", "physics"), ("command.nope=1", "nope")])
def test_cli_dry_run_refuses_a_bad_env_override_as_the_run_would(bad, named, capsys):
    assert main(["train", "--env-set", bad, "--out", "unused", "--dry-run"]) == 2
    assert named in capsys.readouterr().err


def test_cli_dry_run_prints_the_resolved_stl_reward_config(capsys):
    assert main(["train", "--reward", "stl:human-mg-fitted", "--reward-set", "termination_penalty=2.5",
                 "--reward-set", "weights.pattern=0.5", "--reward-set", "reward_clip=[-10, 10]", "--horizon", "20",
                 "--out", "unused", "--dry-run"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["train"]["reward_overrides"] == {"termination_penalty": 2.5, "weights.pattern": 0.5,
                                                "reward_clip": [-10, 10]}
    rc = doc["reward"]["config"]
    # the paper code's defaults where not overridden: step scale 0.02, weights 1; alphas 1 but the
    # tracking group's 10, the human set's own choice (metadata.reward_defaults)
    assert rc["step_scale"] == 0.02 and rc["termination_penalty"] == 2.5 and rc["reward_clip"] == [-10.0, 10.0]
    assert rc["weights"] == {"safety": 1.0, "tracking": 1.0, "pattern": 0.5} and rc["horizon"] == 20
    assert rc["group_semantics"] == "softmin:5" and rc["spec_scale"] == "fitted"
    assert rc["alphas"] == {"safety": 1.0, "tracking": 10.0, "pattern": 1.0}
    # what the reward uses per spec: the resolved horizon, each scale and the per-regime values
    assert doc["reward"]["horizon"] == 20
    spec = {s["spec"]: s for s in doc["reward"]["specs"]}["vx_tracking"]
    fitted = load_spec_set("human-mg-fitted").spec("vx_tracking")
    assert spec["scale"] == pytest.approx(fitted.scale) and spec["group"] == "tracking"
    assert spec["params"]["eps_vx"] == pytest.approx(dict(fitted.params["eps_vx"].values))


@pytest.mark.parametrize("overrides, message", [
    ({"signal_window": "loose"}, "signal_window='loose'"),
    ({"signal_window": 0}, "signal_window=0"),
    ({"signal_window": "tied", "env_overrides": {"window": 5}}, "conflicts with env_overrides"),
])
def test_bad_signal_window_is_a_typed_error(overrides, message):

    with pytest.raises(TrainConfigError, match=message):
        preset("smoke", **overrides)


@pytest.mark.parametrize("reward", ["heuristic", "stl:human-mg-fitted"])
def test_cli_dry_run_shows_the_horizon_used_not_null(capsys, reward):
    assert main(["train", "--reward", reward, "--out", "unused", "--dry-run"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["train"]["horizon"] == 10  # the spec set's H (human-mg-fitted: 10), else the default 10
    if reward.startswith("stl:"):
        assert doc["reward"]["config"]["horizon"] == doc["reward"]["horizon"] == 10


def test_cli_signal_window_reaches_the_config(capsys):
    assert main(["train", "--signal-window", "tied", "--horizon", "5", "--out", "unused", "--dry-run"]) == 0
    assert json.loads(capsys.readouterr().out)["train"]["signal_window"] == "tied"
    assert main(["train", "--signal-window", "14", "--out", "unused", "--dry-run"]) == 0
    assert json.loads(capsys.readouterr().out)["train"]["signal_window"] == 14


@pytest.mark.parametrize("option, message", [
    ("weights.gait=1", "'gait' is not one of safety, tracking, pattern"),
    ("beta=5", "unknown reward option 'beta'"),
    ("step_scale=fast", "expects a number"),
])
def test_cli_bad_reward_options_are_typed_errors(option, message, capsys):
    assert main(["train", "--reward", "stl:human-mg-fitted", "--reward-set", option, "--out", "unused",
                 "--dry-run"]) == 2
    assert message in capsys.readouterr().err


@pytest.mark.parametrize("argv, message", [
    (["train", "--preset", "smoke"], "--out RUN_DIR is required"),
    (["train", "--preset", "tiny", "--out", "x"], "unknown preset"),
    (["train", "--envs", "7", "--out", "x"], "--envs 7: must divide"),  # the flag, not the field num_envs
    (["train", "--set", "learning_rate", "--out", "x"], "--set expects KEY=VALUE"),
    (["train", "--reward", "magic", "--out", "x"], "reward"),
    (["train", "--coordinator", "10.0.0.1", "--num-processes", "2", "--process-id", "0", "--out", "x"],
     "expected HOST:PORT"),
    (["train", "--coordinator", "10.0.0.1:1234", "--num-processes", "2", "--process-id", "5", "--out", "x"],
     "--process-id 5: must be in 0 .. 1"),
    (["train", "--resume", "x", "--coordinator", "10.0.0.1:1234", "--num-processes", "2", "--process-id", "0"],
     "--resume of a multi-process run is not supported yet"),
])
def test_cli_errors_are_typed(argv, message, capsys):
    assert main(argv) == 2
    assert message in capsys.readouterr().err


def test_cli_broken_reward_fails_before_compiling(tmp_path, capsys):
    # an unknown spec set and a missing code file are reported by the reward registry, nothing is written
    assert main(["train", "--reward", "stl:no-such-spec-set", "--out", str(tmp_path / "a")]) == 2
    assert "no-such-spec-set" in capsys.readouterr().err
    assert main(["train", "--reward", f"code:{tmp_path / 'missing.py'}", "--out", str(tmp_path / "b")]) == 2
    assert "missing.py" in capsys.readouterr().err
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_cli_unfitted_spec_set_is_rejected_with_the_spec_name(tmp_path, capsys):
    # the bundled human-mg is unfitted (symbolic thresholds): the first unfitted spec is named
    assert main(["train", "--reward", "stl:human-mg", "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert "not fitted" in err and "spec" in err


def test_cpu_preset_is_smoke_with_more_envs_and_the_same_shape_per_env():
    s, c = PRESETS["smoke"], PRESETS["cpu"]
    assert c.num_envs == 128 and c.steps_per_batch == 128 * 4 * 10
    # every env contributes the same unrolls per batch as in smoke
    assert c.batch_size * c.num_minibatches // c.num_envs == s.batch_size * s.num_minibatches // s.num_envs
    same = ("unroll_length", "num_minibatches", "num_updates_per_batch", "learning_rate", "entropy_cost", "discounting",
            "episode_length", "policy_hidden_layer_sizes", "value_hidden_layer_sizes", "normalize_observations")
    assert all(getattr(c, f) == getattr(s, f) for f in same)
    preset("cpu")  # validates
