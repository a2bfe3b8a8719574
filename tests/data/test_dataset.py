"""Dataset format: round trip, atomic writes, precise errors on corrupted or mismatched data."""

from __future__ import annotations

import json

import numpy as np
import pytest

from specloco._io import sha256_file
from specloco.cli import main
from specloco.data import (
    DatasetError,
    RegimeData,
    SignalInfo,
    build_meta,
    content_sha256,
    load_dataset,
    validate_dataset,
    write_dataset,
)

INFO = {
    "vx": SignalInfo("vx", "m/s", (), "step", "forward velocity"),
    "joint_torque": SignalInfo("joint_torque", "N·m", (12,), "step", "torques"),
}


def _regime(regime="trot", n=3, t=20, seed=0, vx_cmd=1.0):
    rng = np.random.default_rng(seed)
    cmd = np.zeros((n, t, 3), np.float32)
    cmd[..., 0] = vx_cmd
    done = np.zeros((n, t), bool)
    done[1, 12] = True
    return RegimeData(
        regime=regime,
        signals={"vx": rng.normal(size=(n, t)).astype(np.float32),
                 "joint_torque": rng.normal(size=(n, t, 12)).astype(np.float32)},
        command=cmd,
        contacts=rng.integers(0, 2, (n, t, 4)).astype(np.float32),
        done=done,
        seed=np.arange(n, dtype=np.int64) + 100 * seed,
    )


def _write(path, **regimes):
    regimes = regimes or {"trot": _regime("trot"), "walking_trot": _regime("walking_trot", seed=1, vx_cmd=0.5)}
    bands = {"walking_trot": (0.3, 0.7), "trot": (0.7, 1.6), "bound": (1.7, 1.9)}
    meta = build_meta(INFO, regimes, expert={"id": "test"}, setting="mg", bands=bands, model={"sha256": "abc"})
    return write_dataset(path, regimes, meta)


def _only_problem(path) -> str:
    with pytest.raises(DatasetError) as err:
        validate_dataset(path)
    return str(err.value)


def _rewrite_npz(path, regime, edit, fix_hash=True):
    """Load <regime>.npz, apply edit(dict) -> dict, save it back (fixing meta's sha256 so only `edit` is wrong)."""
    file = path / f"{regime}.npz"
    with np.load(file) as z:
        arrays = {k: z[k] for k in z.files}
    arrays = edit(arrays)
    with open(file, "wb") as fh:
        np.savez_compressed(fh, **arrays)
    if fix_hash:
        meta = json.loads((path / "meta.json").read_text())
        meta["regimes"][regime]["sha256"] = sha256_file(file)
        meta["regimes"][regime]["content_sha256"] = content_sha256(arrays)
        (path / "meta.json").write_text(json.dumps(meta))


def test_round_trip(tmp_path):
    path = _write(tmp_path / "ds")
    assert sorted(p.name for p in path.iterdir()) == ["meta.json", "trot.npz", "walking_trot.npz"]
    ds = load_dataset(path)
    assert list(ds.regimes) == ["walking_trot", "trot"]  # canonical order
    trot = ds.regimes["trot"]
    ref = _regime("trot")
    np.testing.assert_array_equal(trot.signals["joint_torque"], ref.signals["joint_torque"])
    np.testing.assert_array_equal(trot.done, ref.done)
    assert trot.num_trajectories == 3 and trot.steps == 20 and trot.terminated() == 1
    alive = trot.alive()
    assert alive[1, 12] and not alive[1, 13] and alive[0].all()  # the done step itself is alive
    assert trot.valid(5)[:, :5].sum() == 0 and trot.valid(5)[0, 5:].all()
    assert ds.signal_shapes() == {"vx": (), "joint_torque": (12,)}
    meta = ds.meta
    assert meta["format"] == "specloco-expert-data" and meta["format_version"] == 1
    assert meta["signals"]["joint_torque"] == {"unit": "N·m", "shape": [12], "kind": "step", "description": "torques"}
    assert meta["regimes"]["trot"]["trajectories"] == 3 and meta["regimes"]["trot"]["band"] == [0.7, 1.6]
    assert meta["regimes"]["trot"]["commands"][0] == [1.0, 0.0, 0.0]
    assert meta["expert"] == {"id": "test"} and meta["model"] == {"sha256": "abc"} and "specloco_version" in meta
    # the identity hash is stable and changes with the data
    assert load_dataset(path).data_hash == ds.data_hash
    # ... and depends on the arrays only (not on zip timestamps or where the folder is)
    again = _write(tmp_path / "same")
    assert load_dataset(again).data_hash == ds.data_hash
    assert load_dataset(path, signals=["vx"]).data_hash == ds.data_hash
    other = _write(tmp_path / "ds2", trot=_regime("trot", seed=5))
    assert load_dataset(other).data_hash != ds.data_hash
    # a subset of signals
    sub = load_dataset(path, signals=["vx"])
    assert list(sub.regimes["trot"].signals) == ["vx"]
    with pytest.raises(DatasetError, match=r"signal\(s\) \['roll'\] are not in this dataset"):
        load_dataset(path, signals=["roll"])


def test_command_per_trajectory_is_broadcast(tmp_path):
    path = _write(tmp_path / "ds")
    _rewrite_npz(path, "trot", lambda a: {**a, "command": a["command"][:, 0, :]})
    cmd = load_dataset(path).regimes["trot"].command
    assert cmd.shape == (3, 20, 3) and np.all(cmd[..., 0] == 1.0)


def test_missing_signal(tmp_path):
    path = _write(tmp_path / "ds")
    _rewrite_npz(path, "trot", lambda a: {k: v for k, v in a.items() if k != "signals/vx"})
    msg = _only_problem(path)
    assert "trot.npz: signal 'vx' is missing" in msg and "walking_trot" not in msg


def test_nan_rows_are_located(tmp_path):
    path = _write(tmp_path / "ds")

    def poison(a):
        a["signals/joint_torque"] = a["signals/joint_torque"].copy()
        a["signals/joint_torque"][2, 17, 4] = np.nan
        a["signals/joint_torque"][0, 3:5, :] = np.inf
        return a

    _rewrite_npz(path, "trot", poison)
    msg = _only_problem(path)
    assert "trot.npz: signal 'joint_torque' has 25 NaN/inf value(s), first at trajectory 0, step 3, component 0" in msg
    assert "(trajectories: 0, 2)" in msg


def test_wrong_regime_and_command_band(tmp_path):
    path = _write(tmp_path / "ds")
    _rewrite_npz(path, "trot", lambda a: {**a, "regime": np.array(["trot", "bound", "trot"])})
    msg = _only_problem(path)
    assert "'regime' is ['bound'] for trajectory(ies) 1, but the file holds regime 'trot'" in msg
    path = _write(tmp_path / "ds2")

    def fast(a):
        a["command"] = a["command"].copy()
        a["command"][2, :, 0] = 2.1
        return a

    _rewrite_npz(path, "trot", fast)
    assert "commanded |vx| of trajectory(ies) 2 lies outside the regime's band [0.7, 1.6]" in _only_problem(path)


def test_shape_mismatch(tmp_path):
    path = _write(tmp_path / "ds")
    _rewrite_npz(path, "walking_trot", lambda a: {**a, "signals/joint_torque": a["signals/joint_torque"][..., :11]})
    msg = _only_problem(path)
    assert "walking_trot.npz: signal 'joint_torque' has shape (3, 20, 11); expected (3, 20, 12)" in msg
    path = _write(tmp_path / "ds2")
    _rewrite_npz(path, "trot", lambda a: {**a, "done": a["done"][:2]})
    msg = _only_problem(path)
    assert "trot.npz: 2 trajectories, but meta.json says 3" in msg


def test_edited_arrays_with_a_fixed_file_hash_are_caught(tmp_path):
    path = _write(tmp_path / "ds")
    meta = json.loads((path / "meta.json").read_text())
    old = meta["regimes"]["trot"]["content_sha256"]

    def edit(a):
        a["signals/vx"] = a["signals/vx"] + 1.0
        return a

    _rewrite_npz(path, "trot", edit)
    meta = json.loads((path / "meta.json").read_text())
    meta["regimes"]["trot"]["content_sha256"] = old
    (path / "meta.json").write_text(json.dumps(meta))
    assert "trot.npz: the arrays' content_sha256 differs from meta.json's" in _only_problem(path)


def test_truncated_file(tmp_path):
    path = _write(tmp_path / "ds")
    file = path / "trot.npz"
    data = file.read_bytes()
    file.write_bytes(data[: len(data) // 2])
    msg = _only_problem(path)
    assert "trot.npz: sha256" in msg and "changed or truncated" in msg
    assert "trot.npz: cannot be read (truncated or not a .npz file)" in msg


def test_metadata_problems(tmp_path):
    path = _write(tmp_path / "ds")
    meta_file = path / "meta.json"
    good = meta_file.read_text()
    meta_file.write_text(good[:-20])
    assert "meta.json: not valid JSON (line" in _only_problem(path)
    meta = json.loads(good)
    meta_file.write_text(json.dumps({**meta, "format_version": 7}))
    assert "unsupported format_version 7" in _only_problem(path)
    meta_file.write_text(json.dumps({**meta, "regimes": {**meta["regimes"], "gallop": {"file": "g.npz"}}}))
    assert "unknown regime 'gallop'" in _only_problem(path)
    del meta["signals"]["vx"]
    meta_file.write_text(json.dumps(meta))
    assert "signal(s) ['vx'] are stored but not described in meta.json['signals']" in _only_problem(path)
    (path / "trot.npz").unlink()
    assert "trot.npz: file is missing" in _only_problem(path)
    meta_file.unlink()
    assert "meta.json is missing" in _only_problem(path)
    assert "not a dataset folder" in _only_problem(tmp_path / "nothing")


def test_invalid_data_is_never_written(tmp_path):
    bad = _regime("trot")
    bad.signals["vx"][0, 0] = np.nan
    with pytest.raises(DatasetError, match=r"nothing was written[\s\S]*signal 'vx' has 1 NaN"):
        _write(tmp_path / "ds", trot=bad)
    assert list(tmp_path.iterdir()) == []  # no folder, no temp files
    mislabeled = _regime("trot")
    with pytest.raises(DatasetError, match="must be one of"):
        _write(tmp_path / "ds", bound=mislabeled)
    assert list(tmp_path.iterdir()) == []


def test_existing_folder_needs_overwrite(tmp_path):
    path = _write(tmp_path / "ds")
    before = load_dataset(path).data_hash
    with pytest.raises(DatasetError, match="already exists"):
        _write(path, trot=_regime("trot", seed=3))
    assert load_dataset(path).data_hash == before
    regimes = {"trot": _regime("trot", seed=3)}
    write_dataset(path, regimes, build_meta(INFO, regimes, expert={"id": "x"}), overwrite=True)
    assert list(load_dataset(path).regimes) == ["trot"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ds"]  # no leftovers


def test_cli_validate(tmp_path, capsys):
    path = _write(tmp_path / "ds")
    assert main(["data", "validate", str(path)]) == 0
    out = capsys.readouterr().out
    assert "ok" in out and "trot" in out and "walking_trot" in out
    _rewrite_npz(path, "trot", lambda a: {k: v for k, v in a.items() if k != "signals/vx"})
    assert main(["data", "validate", str(path)]) == 2
    assert "signal 'vx' is missing" in capsys.readouterr().err
