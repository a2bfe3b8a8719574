"""The fault-injection suite's slow part (issue 30 item 1): ``fit``, ``filter``, ``collect``, ``evaluate``
and a toy ``train`` as real subprocesses, SIGKILLed inside chosen atomic writes (the test-only pause of
``SPECLOCO_TEST_FAULT_PAUSE``) and at seeded random wall-clock offsets, then the same command re-run.
One uninterrupted reference per command (module fixtures); each kill point costs one killed start and
one re-run (training: a chain, each resumption is the next kill point's killed start).

Checked: the re-run succeeds without cleanup; deterministic outputs equal the reference byte for byte
(YAML spec sets: but for their ``date`` lines); training resumes from the last complete checkpoint with
the step count continuing, every checkpoint of the budget ends up complete, and the stale lock of each
killed process is taken over."""

from __future__ import annotations

import csv
import json
import random
import sys
import time
from pathlib import Path

import pytest

from faultkill import cli, drop_clock, kill_at, make_inputs, mask_clock, pause_in_write, run, tree

pytestmark = pytest.mark.slow

SEED = 30  # the number: the random offsets below are drawn from it
TOY_MAIN = Path(__file__).resolve().parent / "train_fault_main.py"


def _fresh(root: Path, name: str) -> Path:
    d = root / name
    d.mkdir()
    return d


# ------------------------------------------------------------------------------------------------
# fit and filter (no JAX compile: ~3 s a process)


@pytest.fixture(scope="module")
def fitting(tmp_path_factory):
    """Inputs, commands and the uninterrupted reference outputs of fit and filter."""
    root = tmp_path_factory.mktemp("fitting")
    dataset, spec = make_inputs(root)
    fit = cli("fit", str(spec), "--data", str(dataset), "--out", "fitted.yaml", "--warmup", "10")
    ref = _fresh(root, "ref")
    t0 = time.monotonic()
    run(fit, ref)
    fit_s = time.monotonic() - t0
    filt = cli("filter", str(ref / "fitted.yaml"), "--data", str(dataset), "--out", "filtered.yaml", "--warmup", "10")
    t0 = time.monotonic()
    run(filt, ref)
    return {"root": root, "fit": fit, "filter": filt, "ref": ref, "fit_s": fit_s, "filter_s": time.monotonic() - t0}


def _same_fitting_outputs(got: Path, ref: Path, names: tuple[str, ...]) -> None:
    for name in names:
        a, b = (got / name).read_text(), (ref / name).read_text()
        if name.endswith((".yaml", ".json")):  # byte for byte but for the values of their date lines
            assert mask_clock(a) == mask_clock(b), name
        else:
            assert a == b, name


@pytest.mark.parametrize("k", range(1))
def test_fit_killed_at_a_random_moment(fitting, k, tmp_path):
    offset = random.Random(f"{SEED}-fit-{k}").uniform(0.3, 1.3 * fitting["fit_s"])
    kill_at(fitting["fit"], tmp_path, offset)
    if (tmp_path / "fitted.yaml").exists():  # killed after its rename (or finished): the whole file, never a part
        _same_fitting_outputs(tmp_path, fitting["ref"], ("fitted.yaml",))
    run(fitting["fit"], tmp_path)
    _same_fitting_outputs(tmp_path, fitting["ref"], ("fitted.yaml",))


def test_filter_killed_inside_its_spec_set_write(fitting, tmp_path):
    paused = pause_in_write(fitting["filter"], tmp_path, "filtered.yaml")
    assert paused.target == tmp_path / "filtered.yaml" and not paused.target.exists()
    assert mask_clock(paused.tmp.read_text()) == mask_clock((fitting["ref"] / "filtered.yaml").read_text())
    # the report and its JSON are published only after the spec set: none of the three is there yet
    assert not (tmp_path / "filtered.md").exists() and not (tmp_path / "filtered.json").exists()
    paused.kill()
    assert tree(tmp_path, skip=tuple(p.name for p in tmp_path.glob("killed-*.log"))) == {}
    run(fitting["filter"], tmp_path)
    _same_fitting_outputs(tmp_path, fitting["ref"], ("filtered.yaml", "filtered.md", "filtered.json"))


@pytest.mark.parametrize("k", range(1))
def test_filter_killed_at_a_random_moment(fitting, k, tmp_path):
    offset = random.Random(f"{SEED}-filter-{k}").uniform(0.3, 1.3 * fitting["filter_s"])
    kill_at(fitting["filter"], tmp_path, offset)
    run(fitting["filter"], tmp_path)
    _same_fitting_outputs(tmp_path, fitting["ref"], ("filtered.yaml", "filtered.md", "filtered.json"))


# ------------------------------------------------------------------------------------------------
# collect and evaluate (MJX: one compile each, cached after the reference run)

COLLECT = ("collect", "--setting", "mg", "--regime", "trot", "--trajectories", "2", "--steps", "30", "--out", "data",
           "--force")
EVALUATE = ("evaluate", "--policy", "expert:scripted", "--setting", "mg", "--speeds", "0.5", "--rollouts", "2",
            "--steps", "30", "--warmup", "5", "--out", "ev")


@pytest.fixture(scope="module")
def collected(tmp_path_factory):
    ref = tmp_path_factory.mktemp("collect-ref")
    t0 = time.monotonic()
    run(cli(*COLLECT), ref)
    return ref, time.monotonic() - t0


def _same_dataset(got: Path, ref: Path) -> None:
    a, b = tree(got), tree(ref)
    assert sorted(a) == sorted(b) == ["meta.json", "trot.npz"]
    assert a["trot.npz"] == b["trot.npz"]  # the arrays, byte for byte
    assert drop_clock(json.loads(a["meta.json"])) == drop_clock(json.loads(b["meta.json"]))


def test_collect_killed_at_a_random_moment(collected, tmp_path):
    ref, took = collected
    offset = random.Random(f"{SEED}-collect").uniform(1.0, 1.2 * took)
    kill_at(cli(*COLLECT), tmp_path, offset)
    assert not (tmp_path / "data").exists() or sorted(tree(tmp_path / "data")) == ["meta.json", "trot.npz"]
    run(cli(*COLLECT), tmp_path)  # --force: the same command also goes on after a finished run
    _same_dataset(tmp_path / "data", ref / "data")


@pytest.fixture(scope="module")
def evaluated(tmp_path_factory):
    ref = tmp_path_factory.mktemp("evaluate-ref")
    run(cli(*EVALUATE), ref)
    return ref


def test_evaluate_killed_inside_its_metrics_write(evaluated, tmp_path):
    cmd = cli(*EVALUATE)
    paused = pause_in_write(cmd, tmp_path, "ev/metrics.json", n=1)
    assert not paused.target.exists() and json.loads(paused.tmp.read_text())  # the temp file is whole
    assert tree(tmp_path / "ev") == {}  # the metrics are its first output
    paused.kill()
    run(cmd, tmp_path)
    got, want = tree(tmp_path / "ev"), tree(evaluated / "ev")
    assert sorted(got) == sorted(want)
    for name in want:
        if name.endswith(".json"):
            assert drop_clock(json.loads(got[name])) == drop_clock(json.loads(want[name])), name
        else:
            assert got[name] == want[name], name


# ------------------------------------------------------------------------------------------------
# training (the toy env of tests/train: compiles in seconds; 8 evaluations of 80 env steps)


def _complete_steps(run_dir: Path) -> list[int]:
    from specloco.train.rundir import list_checkpoints

    return [c.step for c in list_checkpoints(run_dir)]


TRAIN_CHAIN = [  # (what the hook matches, the n-th such write of that process) or a random offset
    ("checkpoints/000000000160", 1),  # fresh run: inside the rename of its third checkpoint folder (0, 80 complete)
    "offset",                          # the resumption from 80, at a seeded random moment of its first 5 s
    ("metrics.csv", 1),               # from 80 again: checkpoint 160 complete, inside the write of its metrics row
    (".tmp/meta.json", 1),            # from 160: inside checkpoint 240's meta.json, in its hidden folder
    ("run.json", 2),                  # from 160: checkpoint 320 complete, inside the run.json that records it
    ("policy.msgpack", 1),            # from 320: checkpoint 400 complete, inside its policy file
]
"""The kill points of the training chain, in order; each start after the first resumes the run. The
offset stays in the first 5 s of a resumption: it compiles for longer, so the kill lands before the
next checkpoint. No point reaches the last checkpoint (640): a kill after it is
test_train_killed_after_its_last_checkpoint's case."""


def test_train_killed_again_and_again_resumes_from_the_last_complete_checkpoint(tmp_path):
    from specloco.train.checkpoints import list_checkpoints, load_checkpoint_params

    cmd = [sys.executable, str(TOY_MAIN), "run"]
    run_dir = tmp_path / "run"
    before: list[list[int]] = []  # the complete checkpoints when each start began
    for i, point in enumerate(TRAIN_CHAIN):
        before.append(_complete_steps(run_dir) if run_dir.exists() else [])
        if point == "offset":
            kill_at(cmd, tmp_path, random.Random(f"{SEED}-train").uniform(0.5, 5.0))
            continue
        match, n = point
        paused = pause_in_write(cmd, tmp_path, match, n=n)
        complete = _complete_steps(run_dir)
        if match.startswith("checkpoints/"):
            assert not paused.target.exists() and (paused.tmp / "meta.json").is_file()
            assert complete == [0, 80]
        else:
            assert paused.tmp.is_file() and paused.tmp.stat().st_size > 0
        if i > 0:  # a resumption: it took over the killed one's stale lock, and went on from its checkpoints
            assert "stale" in paused.output(), paused.output()
            assert complete and complete[-1] >= before[-1][-1]
        paused.kill()
        assert (run_dir / ".lock").exists()  # a killed holder leaves its lock file: stale from now on
    before.append(_complete_steps(run_dir))
    out = run(cmd, tmp_path, timeout=300)
    assert "RESULT status=complete steps=640" in out.stdout
    # every kill but a late-landing offset left a stale lock, reported and taken over
    assert "stale" in (out.stdout + out.stderr) or not (run_dir / ".lock").exists()
    assert not (run_dir / ".lock").exists()

    steps = _complete_steps(run_dir)
    assert steps == list(range(0, 641, 80))
    for ck in list_checkpoints(run_dir):
        load_checkpoint_params(ck)  # each one intact (its meta's params_sha256 checked)
    state = json.loads((run_dir / "run.json").read_text())
    assert state["status"] == "complete" and state["steps"] == 640
    segs = state["segments"]
    # each resumption started at the newest checkpoint that was complete when it began: the step count
    # goes on from there, losing at most the evaluation interval in flight
    starts = [s["start_step"] for s in segs]
    assert starts[0] == 0 and starts == sorted(starts)
    assert set(starts[1:]) <= {b[-1] for b in before[1:] if b}
    assert segs[-1]["end_step"] == 640
    # metrics.csv: one row per evaluation, in order, none twice; the only rows missing are those of a
    # checkpoint a resumption started from, when the kill came between that checkpoint and its row (a
    # resumption does not log its starting step): here 160, 320 and 400 (the metrics.csv, run.json and
    # policy.msgpack kill points)
    with open(run_dir / "metrics.csv", newline="") as fh:
        logged = [int(r["step"]) for r in csv.DictReader(fh)]
    assert logged == sorted(set(logged))
    resumed_from = {b[-1] for b in before[1:] if b}
    assert set(range(0, 641, 80)) - set(logged) <= resumed_from and 160 not in logged


# Two kill points that lost a run until this suite found them (the same command could not go on without
# removing or editing files by hand): --resume now trains a run with no complete checkpoint again from
# step 0, and records a run whose last checkpoint completes its budget as complete.


def test_train_killed_before_its_first_checkpoint(tmp_path):
    cmd = [sys.executable, str(TOY_MAIN), "run"]
    paused = pause_in_write(cmd, tmp_path, "checkpoints/000000000000", n=1)
    assert _complete_steps(tmp_path / "run") == [] and (tmp_path / "run" / "run.json").exists()
    paused.kill()
    out = run(cmd, tmp_path)  # --resume trains it again from step 0 (it raised "no complete checkpoint")
    assert "RESULT status=complete steps=640" in out.stdout


def test_train_killed_after_its_last_checkpoint(tmp_path):
    cmd = [sys.executable, str(TOY_MAIN), "run"]
    # the final in-place rewrite of the last checkpoint's meta.json (reason "final"), before the final
    # policy file and run.json
    paused = pause_in_write(cmd, tmp_path, "checkpoints/000000000640/meta.json", n=1)
    assert _complete_steps(tmp_path / "run") == list(range(0, 641, 80))
    assert json.loads((tmp_path / "run" / "run.json").read_text())["status"] == "running"
    paused.kill()
    out = run(cmd, tmp_path)  # --resume records it complete (it raised "already reached 640 env steps")
    assert "RESULT status=complete steps=640" in out.stdout
    assert json.loads((tmp_path / "run" / "run.json").read_text())["status"] == "complete"
