"""Corrupt files (issue 30 item 2): a truncated or bit-flipped checkpoint, dataset, meta.json, run.json,
manifest, LLM cache entry or DAgger aggregate gives a typed error naming the file and what to do (exit
2 from the CLI), or, for the checkpoints of ``--resume``, a fall-back to the previous complete one that
the log says. Real files, damaged on disk; no training."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from specloco._io import SEAL
from specloco.errors import SpeclocoError

from synthetic_datasets import regime_data


def truncate(path: Path) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def flip(path: Path, at: int | None = None) -> None:
    """Flip the lowest bit of one byte (the middle one by default)."""
    data = bytearray(path.read_bytes())
    i = len(data) // 2 if at is None else at
    data[i] ^= 0x01
    path.write_bytes(bytes(data))


def flip_digit(path: Path, key: str) -> None:
    """Flip one bit in the last digit of ``"key": <number>`` (0x30 '0' <-> 0x31 '1'): still valid JSON."""
    text = path.read_text()
    i = text.index(f'"{key}": ') + len(f'"{key}": ')
    while text[i].isdigit():
        i += 1
    flip(path, at=len(text[: i - 1].encode()))
    json.loads(path.read_text())  # still parses: only the hash can tell


# ------------------------------------------------------------------------------------------------
# training checkpoints, run.json


def _params():
    import jax.numpy as jnp
    from brax.training.acme import running_statistics, specs

    norm = running_statistics.init_state(specs.Array((4,), jnp.float32))
    return norm, {"params": {"w": np.ones((4, 2), np.float32)}}, {"params": {"v": np.zeros((4,), np.float32)}}


@pytest.fixture
def run(tmp_path):
    """A run directory with a config, a run.json and checkpoints at steps 100 and 200 (written by the
    real checkpoint writer: orbax params, sealed meta.json)."""
    from specloco.train import preset
    from specloco.train.checkpoints import save_checkpoint, write_json
    from specloco.train.config import to_dict

    run = tmp_path / "run"
    cfg = preset("smoke", num_timesteps=10_000)
    (run).mkdir()
    (run / "config.yaml").write_text(yaml.safe_dump({"train": to_dict(cfg), "env": {}, "reward": {"ref": "heuristic"},
                                                     "versions": {}}, sort_keys=False))
    for step in (100, 200):
        save_checkpoint(run, step, _params(), {"segment": 0, "reason": "eval"})
    write_json(run / "run.json", {"format": "specloco-run", "version": 1, "status": "interrupted", "steps": 200,
                                  "num_timesteps": 10_000, "segments": [{"steps": 200}]})
    return run


def _largest_params_file(run: Path, step: int) -> Path:
    return max((f for f in (run / "checkpoints" / f"{step:012d}" / "params").rglob("*") if f.is_file()),
               key=lambda f: f.stat().st_size)


DAMAGE = {
    "params truncated": lambda run: truncate(_largest_params_file(run, 200)),
    "params bit-flipped": lambda run: flip(_largest_params_file(run, 200)),
    "meta.json truncated": lambda run: truncate(run / "checkpoints/000000000200/meta.json"),
    "meta.json bit-flipped": lambda run: flip_digit(run / "checkpoints/000000000200/meta.json", "step"),
}


@pytest.mark.parametrize("damage", list(DAMAGE))
def test_resume_falls_back_to_the_previous_complete_checkpoint_and_says_so(run, damage, capsys):
    from specloco.train.checkpoints import load_latest_intact, list_checkpoints
    from specloco.train.ppo import resume

    DAMAGE[damage](run)

    class Started(Exception):
        pass

    def env_factory(cfg, step_offset):  # resume has loaded its parameters: stop before any training
        raise Started(step_offset)

    with pytest.raises(Started) as started:
        resume(run, env_factory=env_factory, progress=False)
    assert started.value.args == (100,)
    err = capsys.readouterr().err
    assert "checkpoint" in err and "000000000200" in err and "is damaged" in err
    assert "resuming from the previous complete checkpoint" in err and "000000000100" in err
    assert [c.step for c in list_checkpoints(run)] == [100]  # the damaged one set aside (kept, hidden)
    assert any(p.name.startswith(".000000000200.damaged-") for p in (run / "checkpoints").iterdir())
    assert load_latest_intact(run)[0].step == 100


@pytest.mark.parametrize("damage", ["params bit-flipped", "meta.json truncated"])
def test_a_damaged_checkpoint_loaded_directly_is_a_typed_error_naming_it(run, damage):
    from specloco.train.checkpoints import load_checkpoint_params
    from specloco.train.rundir import Checkpoint, CheckpointError

    DAMAGE[damage](run)
    folder = run / "checkpoints" / "000000000200"
    with pytest.raises(CheckpointError) as err:
        load_checkpoint_params(Checkpoint(folder, 200, {}))
    assert str(folder) in str(err.value) and "falls back to the previous complete checkpoint" in str(err.value)


def test_resume_with_every_checkpoint_damaged_exits_2_naming_them(run, capsys):
    from specloco.cli import main

    for step in (100, 200):
        flip(_largest_params_file(run, step))
    assert main(["train", "--resume", str(run), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "no intact checkpoint" in err and "000000000100" in err and "000000000200" in err
    assert "Traceback" not in err


@pytest.mark.parametrize("damage", ["truncated", "bit-flipped"])
def test_a_damaged_run_json_exits_2_naming_it_and_the_way_on(run, damage, capsys):
    from specloco.cli import main
    from specloco.train import RunDirError
    from specloco.train.rundir import read_run_state

    (truncate if damage == "truncated" else lambda p: flip_digit(p, "steps"))(run / "run.json")
    with pytest.raises(RunDirError, match="run.json"):
        read_run_state(run)
    assert main(["train", "--resume", str(run), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert str(run / "run.json") in err and "--init" in err and "Traceback" not in err


def test_old_unsealed_files_still_load(run):
    from specloco.train.checkpoints import load_checkpoint_params
    from specloco.train.rundir import latest_checkpoint, read_run_state

    meta_path = run / "checkpoints/000000000200/meta.json"
    meta = json.loads(meta_path.read_text())
    for key in (SEAL, "params_sha256"):
        meta.pop(key)
    meta_path.write_text(json.dumps(meta))
    state = json.loads((run / "run.json").read_text())
    state.pop(SEAL)
    (run / "run.json").write_text(json.dumps(state))
    assert read_run_state(run)["steps"] == 200
    assert len(load_checkpoint_params(latest_checkpoint(run))) == 3


# ------------------------------------------------------------------------------------------------
# datasets


@pytest.fixture
def dataset(tmp_path):
    from specloco.data import SignalInfo, build_meta, write_dataset

    rng = np.random.default_rng(0)
    data = {"trot": regime_data("trot", {"vx": rng.normal(size=(3, 20))})}
    path = tmp_path / "data"
    write_dataset(path, data, build_meta({"vx": SignalInfo("vx", "m/s")}, data, expert={"id": "synthetic"}))
    return path


@pytest.mark.parametrize("damage,target", [
    ("truncate", "trot.npz"), ("flip", "trot.npz"), ("truncate", "meta.json"), ("flip-digit", "meta.json"),
])
def test_a_damaged_dataset_is_a_typed_error_naming_the_file_and_exit_2(dataset, damage, target, tmp_path, capsys):
    from specloco.cli import main
    from specloco.data import DatasetError, load_dataset

    file = dataset / target
    if damage == "truncate":
        truncate(file)
    elif damage == "flip":
        flip(file)
    else:
        flip_digit(file, "trajectories")
    with pytest.raises(DatasetError) as err:
        load_dataset(dataset)
    assert str(file) in str(err.value) or (target == "meta.json" and str(dataset) in str(err.value))
    code = main(["fit", "human-mg", "--data", str(dataset), "--out", str(tmp_path / "fitted.yaml")])
    out = capsys.readouterr().err
    assert code == 2 and target in out and "Traceback" not in out


# ------------------------------------------------------------------------------------------------
# the manifest of specloco run


def _manifest(tmp_path) -> Path:
    from specloco.pipeline.manifest import Manifest

    m = Manifest(tmp_path / "grid")
    m.record("mg/collect", status="done", inputs="abc", outputs={"mg/data": "123"})
    return m.path


@pytest.mark.parametrize("damage", ["truncated", "bit-flipped"])
def test_a_damaged_manifest_is_a_typed_error_and_specloco_run_exits_2(tmp_path, damage, capsys):
    from specloco.cli import main
    from specloco.pipeline.manifest import Manifest, ManifestError

    path = _manifest(tmp_path)
    if damage == "truncated":
        truncate(path)
    else:  # "done" -> "dnne": one bit (o 0x6f, n 0x6e); still valid JSON
        text = path.read_text()
        flip(path, at=text.index('"done"') + 2)
        json.loads(path.read_text())
    with pytest.raises(ManifestError) as err:
        Manifest(path.parent)
    assert str(path) in str(err.value) and "move it away" in str(err.value)
    code = main(["run", "--preset", "smoke", "--setting", "mg", "--methods", "heuristic", "--out", str(path.parent)])
    out = capsys.readouterr().err
    assert code == 2 and str(path) in out and "Traceback" not in out


def test_a_manifest_without_a_seal_still_loads(tmp_path):
    from specloco.pipeline.manifest import Manifest

    path = _manifest(tmp_path)
    doc = json.loads(path.read_text())
    doc.pop(SEAL)
    path.write_text(json.dumps(doc))
    assert Manifest(path.parent).get("mg/collect")["status"] == "done"


# ------------------------------------------------------------------------------------------------
# LLM cache entries


@pytest.mark.parametrize("damage", ["truncated", "bit-flipped"])
def test_a_damaged_llm_cache_entry_is_a_typed_error_naming_it(tmp_path, damage):
    from specloco.llm.cache import LLMCacheError, ResponseCache

    cache = ResponseCache(tmp_path)
    key = "ab" + "0" * 62
    path = cache.put(key, {"response": {"text": "G[0,H](vx >= 0.5)", "model": "m"}})
    assert cache.get(key)["response"]["text"] == "G[0,H](vx >= 0.5)"
    if damage == "truncated":
        truncate(path)
    else:  # 0.5 -> 0.4: one bit ('5' 0x35, '4' 0x34); the entry still parses
        flip(path, at=path.read_text().index("0.5") + 2)
    with pytest.raises(LLMCacheError) as err:
        cache.get(key)
    assert isinstance(err.value, SpeclocoError) and str(path) in str(err.value) and "delete it" in str(err.value)


def test_an_llm_cache_entry_without_a_hash_still_loads(tmp_path):
    from specloco.llm.cache import ResponseCache

    cache = ResponseCache(tmp_path)
    key = "cd" + "1" * 62
    path = cache.path_for(key)
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps({"key": key, "response": {"text": "old"}}))
    assert cache.get(key)["response"]["text"] == "old"


# ------------------------------------------------------------------------------------------------
# the DAgger aggregate of specloco distill


@pytest.mark.parametrize("damage", [truncate, flip], ids=["truncated", "bit-flipped"])
def test_a_damaged_dagger_aggregate_is_a_typed_error_naming_it(tmp_path, damage):
    from specloco.distill.run import _data_path, _load_data, _save_data
    from specloco.train import RunDirError

    _save_data(tmp_path, 0, np.ones((50, 8), np.float32), np.zeros((50, 2), np.float32))
    damage(_data_path(tmp_path, 0))
    with pytest.raises(RunDirError) as err:
        _load_data(tmp_path, 1)
    assert str(_data_path(tmp_path, 0)) in str(err.value) and "new --out" in str(err.value)
