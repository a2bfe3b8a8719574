"""The run-directory module on a hand-made run directory (no training, no JAX)."""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
import sys

import pytest
import yaml

from specloco._io import sha256_file
from specloco.train import RunDirError, TrainConfig
from specloco.train import rundir
from specloco.train.config import to_dict


def _checkpoint(run, step, *, meta=True, params=True, name=None):
    d = run / rundir.CHECKPOINT_DIR / (name or f"{step:012d}")
    d.mkdir(parents=True)
    if params:
        (d / rundir.CHECKPOINT_PARAMS).mkdir()
    if meta:
        (d / rundir.CHECKPOINT_META).write_text(json.dumps({"step": step}))
    return d


@pytest.fixture
def run(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    cfg = TrainConfig(num_timesteps=1234, seed=7)
    doc = {"train": to_dict(cfg), "env": {"dt": 0.02}, "reward": {"ref": "heuristic"}, "versions": {"specloco": "x"}}
    (run / rundir.CONFIG_FILE).write_text(yaml.safe_dump(doc, sort_keys=False))
    (run / rundir.RUN_FILE).write_text(json.dumps({"status": "running", "steps": 480, "segments": []}))
    return run


def test_reads_config_and_state(run):
    doc = rundir.read_config(run)
    assert list(doc) == ["train", "env", "reward", "versions"]
    assert doc["reward"] == {"ref": "heuristic"}
    cfg = rundir.read_run_config(run)
    assert isinstance(cfg, TrainConfig) and cfg.num_timesteps == 1234 and cfg.seed == 7
    assert rundir.read_run_state(run)["steps"] == 480


def test_write_config_round_trips(run):
    doc = rundir.read_config(run)
    rundir.write_config(run, {**doc, "train": {**doc["train"], "num_timesteps": 99}})
    assert list(rundir.read_config(run)) == ["train", "env", "reward", "versions"]
    assert rundir.read_run_config(run).num_timesteps == 99


def test_missing_config_is_a_typed_error_naming_the_path(tmp_path):
    with pytest.raises(RunDirError, match=f"{re.escape(str(tmp_path))}.*{rundir.CONFIG_FILE} is missing"):
        rundir.read_config(tmp_path)
    with pytest.raises(RunDirError, match=f"{re.escape(str(tmp_path))}.*{rundir.CONFIG_FILE} is missing"):
        rundir.read_run_config(tmp_path)
    with pytest.raises(RunDirError, match=f"{re.escape(str(tmp_path))}.*{rundir.RUN_FILE} is missing"):
        rundir.read_run_state(tmp_path)
    assert rundir.read_config(tmp_path, required=False) == {}


def test_bad_config(tmp_path):
    path = tmp_path / rundir.CONFIG_FILE
    path.write_text("train: [unclosed\n")
    with pytest.raises(RunDirError, match=f"cannot read {re.escape(str(path))}"):
        rundir.read_config(tmp_path)
    assert rundir.read_config(tmp_path, required=False) == {}
    path.write_text("- a list\n")
    with pytest.raises(RunDirError, match="expected a mapping"):
        rundir.read_config(tmp_path)
    assert rundir.read_config(tmp_path, required=False) == {}
    path.write_text("env: {}\n")
    with pytest.raises(RunDirError, match="'train' section"):
        rundir.read_run_config(tmp_path)


def test_checkpoints_ordered_by_step(run):
    assert rundir.list_checkpoints(run) == []
    with pytest.raises(RunDirError, match="no complete checkpoint"):
        rundir.latest_checkpoint(run)
    # created out of order; 10**12 has 13 digits, so it sorts before the others by name
    for step in (240, 10**12, 0, 4800):
        _checkpoint(run, step)
    _checkpoint(run, 9000, meta=False)  # incomplete: meta.json is written last
    _checkpoint(run, 9100, params=False)
    _checkpoint(run, 9200, name=".000000009200.abc.tmp")  # a save in progress
    found = rundir.list_checkpoints(run)
    assert [c.step for c in found] == [0, 240, 4800, 10**12]
    latest = rundir.latest_checkpoint(run)
    assert latest.step == 10**12 and latest.path == run / rundir.CHECKPOINT_DIR / "1000000000000"
    assert latest.meta == {"step": 10**12} and latest.params_path.is_dir() and latest.meta_path.is_file()
    assert rundir.checkpoint_path(run, 240) == found[1].path
    assert rundir.is_checkpoint(found[0].path) and not rundir.is_checkpoint(run)


def test_policy_path(run):
    assert rundir.policy_path(run) == run / "policy.msgpack"


def test_sha256_file_equals_hashlib(tmp_path):
    data = bytes(range(256)) * 9000  # more than one 1 MiB block
    p = tmp_path / "blob"
    p.write_bytes(data)
    assert sha256_file(p) == hashlib.sha256(data).hexdigest()
    (tmp_path / "empty").write_bytes(b"")
    assert sha256_file(tmp_path / "empty") == hashlib.sha256(b"").hexdigest()


def test_import_is_light():
    code = ("import sys, specloco.train.rundir; "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('jax', 'brax', 'numpy', 'flax')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
