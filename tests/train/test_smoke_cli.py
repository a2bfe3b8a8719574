"""`specloco train --preset smoke` on the Barkour env with the heuristic and a code reward, and --resume
(slow).

Each run compiles the MJX env step into brax's training and evaluation programs (minutes on a 2-core
CPU when the persistent compilation cache is cold; a resume of the same run is served from it). An STL
reward's training is the README tour's (``tests/test_readme_tour.py`` checks its run folder); a reward
source's NaN and inf, the env's guard, are ``tests/env/test_env.py``'s (fast), and PPO on NaN rewards
the toy env's (``tests/train/test_adapter.py``).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from specloco.cli import main

pytestmark = pytest.mark.slow

RUN_FILES = ("config.yaml", "run.json", "metrics.csv", "policy.msgpack")


def _rows(run: Path) -> list[dict[str, str]]:
    with (run / "metrics.csv").open(newline="") as fh:
        return list(csv.DictReader(fh))


def _check_run_dir(run: Path, steps: int) -> list[dict[str, str]]:
    for name in RUN_FILES:
        assert (run / name).is_file(), name
    assert any((run / "tb").iterdir()), "no TensorBoard events"
    state = json.loads((run / "run.json").read_text())
    assert state["status"] == "complete" and state["steps"] == steps
    assert (run / state["last_checkpoint"] / "meta.json").is_file()
    rows = _rows(run)
    assert int(rows[-1]["step"]) == steps
    for r in rows:
        for k, v in r.items():
            if v:
                assert np.isfinite(float(v)), (k, v)
    return rows


def test_heuristic_smoke_then_resume(tmp_path, capsys):
    run = tmp_path / "heur"
    # one epoch, then resumed for one more (each epoch of the smoke preset is 10 240 env steps)
    assert main(["train", "--reward", "heuristic", "--setting", "mg", "--preset", "smoke", "--steps", "10000",
                 "--out", str(run), "--no-progress"]) == 0
    rows = _check_run_dir(run, 10_240)
    assert [int(r["step"]) for r in rows] == [0, 10_240]
    assert any(c.startswith("eval/episode_reward/") for c in rows[0])  # heuristic terms, reward/*
    assert main(["train", "--resume", str(run), "--steps", "20000", "--no-progress"]) == 0
    rows = _check_run_dir(run, 20_480)
    assert [int(r["step"]) for r in rows] == [0, 10_240, 20_480]
    state = json.loads((run / "run.json").read_text())
    assert [(s["start_step"], s["end_step"]) for s in state["segments"]] == [(0, 10_240), (10_240, 20_480)]

    import jax
    from specloco.env.config import default_config
    from specloco.env.joystick import BarkourJoystick
    from specloco.train import load_policy

    act = jax.jit(load_policy(run))
    env = BarkourJoystick(default_config("mg"))
    obs = jax.jit(env.reset)(jax.random.PRNGKey(0)).obs
    a = np.asarray(act(obs))
    assert a.shape == (12,) and np.all(np.abs(a) <= 1.0)
    np.testing.assert_array_equal(a, np.asarray(act(obs)))

    # the trained run as the expert of a data collection (the policy-checkpoint expert)
    from specloco.data.dataset import load_dataset

    data = tmp_path / "policy-data"
    assert main(["collect", "--expert", f"policy:{run}", "--regime", "walking_trot", "--trajectories", "2",
                 "--steps", "30", "--out", str(data)]) == 0
    ds = load_dataset(data)
    assert ds.meta["expert"]["id"] == f"policy:{run}"
    walk = ds.regimes["walking_trot"]
    assert walk.signals["vx"].shape == (2, 30) and walk.command.shape == (2, 30, 3)
    assert np.all((walk.command[..., 0] >= 0.0) & (walk.command[..., 0] <= 0.7))


def test_code_smoke(tmp_path):
    from importlib import resources

    example = Path(str(resources.files("specloco").joinpath("rewards", "examples", "t2r_example_mg.py")))
    run = tmp_path / "code"
    assert main(["train", "--reward", f"code:{example}", "--setting", "mg", "--preset", "smoke", "--steps", "10000",
                 "--out", str(run), "--no-progress"]) == 0
    rows = _check_run_dir(run, 10_240)
    assert "eval/episode_t2r/reward" in rows[0]
