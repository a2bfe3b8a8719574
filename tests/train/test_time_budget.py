"""``--time-budget``: the config field, the flag, and training stopping at the next evaluation.

The stop itself is checked on the toy env (compiles in seconds); on the smoke preset's Barkour
training, by ``tests/distill/test_distill_run.py`` (``train --init ... --time-budget``, slow) and the
campaign's CPU rehearsal.
"""

from __future__ import annotations

import json

import pytest

from specloco.cli import main
from specloco.train.config import TrainConfigError
from specloco.train.presets import preset


@pytest.mark.parametrize("bad", [0, -1.0, float("nan"), float("inf"), True, "soon"])
def test_bad_time_budget_is_a_typed_error_naming_the_value(bad):
    with pytest.raises(TrainConfigError, match="time_budget"):
        preset("smoke", time_budget=bad)


def test_time_budget_flag_reaches_the_config(capsys):
    assert main(["train", "--preset", "smoke", "--time-budget", "90", "--out", "unused", "--dry-run"]) == 0
    assert json.loads(capsys.readouterr().out)["train"]["time_budget"] == 90.0
    assert preset("smoke").time_budget is None


def test_budget_stops_at_the_first_evaluation_after_it(tmp_path):
    from train_toy import toy_factory

    from specloco.train.ppo import resume, train
    from specloco.train.rundir import read_run_state
    from specloco.train.rundir import policy_path

    # one batch = 80 env steps; 2 epochs of 3 batches (240 each); a tiny budget stops after the first
    cfg = preset("smoke", num_envs=8, batch_size=8, num_minibatches=2, unroll_length=5, num_timesteps=400,
                 eval_every=200, episode_length=20, num_eval_envs=4, policy_hidden_layer_sizes=(16, 16),
                 value_hidden_layer_sizes=(16,), time_budget=1e-3)
    run = tmp_path / "run"
    res = train(cfg, run, env_factory=toy_factory(), progress=False)
    assert res.status == "budget" and res.steps == 240
    state = read_run_state(run)
    assert state["status"] == "budget" and state["steps"] == 240
    assert state["segments"][0]["time_budget_s"] == 1e-3
    meta = json.loads((run / state["last_checkpoint"] / "meta.json").read_text())
    assert meta["reason"] == "budget"
    assert policy_path(run).is_file()
    # a resume without a budget finishes the run
    more = resume(run, env_factory=toy_factory(), progress=False, time_budget=3600)
    assert more.status == "complete" and more.steps >= 400
