"""`specloco distill` on the Barkour env, its run directory, and `specloco train --init` from it (slow:
each compiles the MJX env into a rollout or a training program)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from specloco.cli import main

pytestmark = pytest.mark.slow

TINY = ["--iterations", "2", "--envs", "4", "--steps-per-iter", "20", "--eval-steps", "10",
        "--updates-per-iter", "20", "--minibatch", "32", "--no-progress"]


@pytest.fixture(scope="module")
def distilled(tmp_path_factory):
    run = tmp_path_factory.mktemp("distill") / "d"
    assert main(["distill", "--expert", "scripted", "--setting", "mg", *TINY, "--out", str(run)]) == 0
    return run


def test_distill_writes_a_training_run_directory(distilled, capsys):
    from specloco.distill.run import make_env, _student, _train_config
    from specloco.distill.config import DistillConfig
    from specloco.train import load_policy
    from specloco.train.checkpoints import load_checkpoint_params
    from specloco.train.rundir import latest_checkpoint, read_config

    for name in ("config.yaml", "run.json", "metrics.csv", "policy.msgpack", "dagger/iter_000.npz", "dagger/iter_001.npz"):
        assert (distilled / name).is_file(), name
    state = json.loads((distilled / "run.json").read_text())
    assert state["status"] == "complete" and state["iteration"] == 2
    assert state["steps"] == 2 * 4 * (20 + 10)  # rollouts + student-only evaluations
    doc = read_config(distilled)
    assert doc["reward"]["ref"] == "distill:scripted" and doc["distill"]["dagger"]["iterations"] == 2
    # the policy file and the checkpoint hold the student the loop trained: same actions
    cfg = DistillConfig()
    student, _, _ = _student(_train_config(cfg), make_env(cfg), 0)
    full = load_checkpoint_params(latest_checkpoint(distilled))
    with np.load(distilled / "dagger" / "iter_001.npz") as f:
        obs, label = f["obs"], f["label"]
    assert obs.shape == (80, 510) and label.shape == (80, 12) and np.all(np.abs(label) <= 1.0)
    np.testing.assert_allclose(np.asarray(load_policy(distilled)(obs)),
                               np.asarray(student.act((full[0], full[1]), obs)), atol=1e-5)
    # resuming a complete run has nothing to do
    assert main(["distill", "--resume", str(distilled), "--no-progress"]) == 0


def test_train_init_starts_from_the_exact_policy_and_refuses_another_setting(distilled, tmp_path, capsys):
    from specloco.train import load_policy
    from specloco.train.rundir import list_checkpoints

    # the smoke preset's training (test_smoke_cli.py runs it too, so its programs come from the persistent
    # cache: 46 s on a loaded 2-core machine, against 157 s for a small config of its own), stopped by the
    # time budget after its first epoch: the one check of --time-budget on the Barkour env by the CLI
    small = ["--preset", "smoke", "--steps", "20000", "--time-budget", "0.001", "--no-progress"]
    run = tmp_path / "ft"
    capsys.readouterr()
    assert main(["train", "--init", str(distilled), "--reward", "heuristic", "--setting", "mg", *small,
                 "--out", str(run), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "budget" and out["steps"] == 10_240  # the first of two 10 240-step epochs
    assert (run / "policy.msgpack").is_file()
    first = list_checkpoints(run)[0]
    assert first.step == 0
    obs = np.random.default_rng(0).normal(size=(16, 510)).astype(np.float32)
    # before the first update the run's policy is the distilled one, to the bit
    np.testing.assert_array_equal(np.asarray(load_policy(first.path)(obs)), np.asarray(load_policy(distilled)(obs)))
    capsys.readouterr()
    refused = tmp_path / "ga"
    assert main(["train", "--init", str(distilled), "--setting", "ga", *small, "--out", str(refused)]) == 2
    err = capsys.readouterr().err
    assert "was made for another env: setting: 'gait_aware' (policy) vs 'gait_agnostic' (this run)" in err, err
    assert not refused.exists()


def test_an_interrupted_distillation_resumes_from_its_last_iteration(distilled, tmp_path):
    import shutil

    from specloco._io import seal
    from specloco.train.rundir import list_checkpoints

    run = tmp_path / "cut"
    shutil.copytree(distilled, run)
    # as if stopped after iteration 0: its checkpoint and data are there, iteration 1's are not
    state = json.loads((run / "run.json").read_text())
    last = list_checkpoints(run)[-1]
    shutil.rmtree(last.path)
    (run / "dagger" / "iter_001.npz").unlink()
    state.update(status="interrupted", iteration=1, steps=4 * (20 + 10),
                 last_checkpoint=str(list_checkpoints(run)[-1].path.relative_to(run)))
    (run / "run.json").write_text(json.dumps(seal(state)))  # sealed, as distillation writes it
    assert main(["distill", "--resume", str(run), "--no-progress"]) == 0
    state = json.loads((run / "run.json").read_text())
    assert state["status"] == "complete" and state["iteration"] == 2 and state["steps"] == 2 * 4 * (20 + 10)
    assert (run / "dagger" / "iter_001.npz").is_file()
    with np.load(run / "dagger" / "iter_001.npz") as f:
        assert f["obs"].shape == (80, 510)
    assert [c.step for c in list_checkpoints(run)] == [120, 240]
