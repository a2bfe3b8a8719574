"""Collection: command sampling, settings checks, a short MJX collection, and the end-to-end pipeline."""

from __future__ import annotations

import time

import numpy as np
import pytest

from specloco.catalog import SIGNALS
from specloco.cli import main
from specloco.data.collect import (
    DEFAULT_BANDS,
    CollectConfig,
    CollectError,
    _env_config,
    collect_arrays,
    expert_meta,
    parse_bands,
    sample_commands,
)
from specloco.env.joystick import BarkourJoystick
from specloco.experts import parse_actor_ref, scripted_actor
from specloco.experts.scripted import PARAMS_PATH
from specloco.stl import load_spec_set

# --------------------------------------------------------------------------------------------
# No simulation


def test_commands_are_uniform_in_the_band_and_reproducible():
    for regime, (lo, hi) in DEFAULT_BANDS.items():
        cmd, seeds = sample_commands(regime, 200, seed=3, band=(lo, hi))
        vx = cmd[:, 0]
        assert cmd.shape == (200, 3) and np.all(cmd[:, 1:] == 0)
        assert vx.min() >= lo and vx.max() <= hi
        if regime != "walking_trot":
            assert vx.min() > lo  # trot and bound bands are open at the bottom (0.7, 1.7 belong to the slower regime)
        assert vx.std() > 0.2 * (hi - lo)
        again, seeds2 = sample_commands(regime, 200, seed=3, band=(lo, hi))
        np.testing.assert_array_equal(cmd, again)
        np.testing.assert_array_equal(seeds, seeds2)
        assert len(set(seeds.tolist())) == 200
    other, _ = sample_commands("trot", 200, seed=4, band=DEFAULT_BANDS["trot"])
    assert not np.allclose(other, sample_commands("trot", 200, seed=3, band=DEFAULT_BANDS["trot"])[0])


def test_settings_are_checked():
    assert parse_bands(["trot=0.8,1.4"]) == {"trot": (0.8, 1.4)}
    with pytest.raises(CollectError, match="expected REGIME=LO,HI"):
        parse_bands(["trot:0.8"])
    with pytest.raises(CollectError, match="inside the bound regime's speed range"):
        CollectConfig(bands={"bound": (0.2, 0.4)}).check()
    with pytest.raises(CollectError, match="unknown regime 'gallop'"):
        CollectConfig(regime="gallop").check()
    with pytest.raises(CollectError, match="--trajectories must be an integer >= 1"):
        CollectConfig(trajectories=0).check()
    with pytest.raises(CollectError, match="unknown expert 'ppo'"):
        CollectConfig(expert="ppo").check()
    with pytest.raises(CollectError, match="needs a training run directory"):
        CollectConfig(expert="policy:").check()
    for ref in ("scripted", "scripted:trot", "oracle", "policy:runs/x"):
        CollectConfig(expert=ref).check()


def test_expert_meta_of_the_scripted_expert():
    meta = expert_meta(parse_actor_ref("scripted"), scripted_actor())
    assert meta["id"] == "scripted" and meta["params_file"] == PARAMS_PATH.name
    assert meta["gait"] == "from |vx_cmd| (0.7 / 1.7 m/s)" and len(meta["params_sha256"]) == 64


def test_cli_rejects_an_existing_folder(tmp_path, capsys):
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / "x").write_text("keep me")
    assert main(["collect", "--out", str(tmp_path / "d"), "--trajectories", "1", "--steps", "5"]) == 2
    assert "already exists" in capsys.readouterr().err
    assert (tmp_path / "d" / "x").read_text() == "keep me"


# --------------------------------------------------------------------------------------------
# MJX collection (one compile: 24 trajectories, chunks of 50 steps, shared with the end-to-end test)


@pytest.fixture(scope="module")
def short_collection():
    env = BarkourJoystick(_env_config("mg"))
    config = CollectConfig(trajectories=8, steps=50, seed=1)
    regimes, info = collect_arrays(config, env=env)
    again, _ = collect_arrays(config, env=env, actor=info["actor"])
    return config, regimes, again, env


@pytest.mark.slow  # its fixture collects 3 regimes x 8 x 50 steps twice: ~60 s of compiling on 2 cores
def test_short_collection_content(short_collection):
    config, regimes, again, _ = short_collection
    assert list(regimes) == ["walking_trot", "trot", "bound"]
    for r, d in regimes.items():
        assert d.num_trajectories == 8 and d.steps == 50
        assert set(d.signals) == set(SIGNALS)
        for name, s in SIGNALS.items():
            assert d.signals[name].shape == (8, 50, *s.shape), name
            assert np.all(np.isfinite(d.signals[name])), name
        lo, hi = config.band(r)
        vx = d.command[..., 0]
        assert np.all((vx >= lo) & (vx <= hi)) and np.all(d.command[..., 1:] == 0)
        np.testing.assert_allclose(d.signals["vx_cmd"], vx)
        np.testing.assert_array_equal(
            d.contacts, np.stack([d.signals[f"contact_{f}"] for f in ("fl", "fr", "hl", "hr")], -1))
        # at most one done per trajectory; a terminated trajectory is frozen afterwards
        assert np.all(d.done.sum(1) <= 1)
        for i in np.flatnonzero(d.done.any(1)):
            t = int(d.done[i].argmax())
            for name in ("vx", "base_height", "joint_torque"):
                np.testing.assert_array_equal(d.signals[name][i, t + 1:], np.broadcast_to(
                    d.signals[name][i, t], d.signals[name][i, t + 1:].shape))
        # same seed, same data
        for name in d.signals:
            np.testing.assert_array_equal(d.signals[name], again[r].signals[name])
    # the walking-trot and trot experts stand and move forward in 1 s
    for r in ("walking_trot", "trot"):
        d = regimes[r]
        assert not d.done.any()
        assert np.all(d.signals["base_height"][:, -10:] > 0.18)
        assert np.mean(d.signals["vx"][:, 25:]) > 0.2


@pytest.mark.slow
def test_end_to_end_collect_fit_filter(tmp_path, capsys):
    """8 trajectories per regime x 500 steps with the scripted expert, fit and filter human-mg (< 3 min)."""
    start = time.perf_counter()
    data, fitted, filtered, report = (tmp_path / n for n in ("data", "fitted.yaml", "filtered.yaml", "report.md"))
    assert main(["collect", "--expert", "scripted", "--setting", "mg", "--regime", "all", "--trajectories", "8",
                 "--steps", "500", "--seed", "1", "--out", str(data)]) == 0
    t_collect = time.perf_counter() - start
    assert main(["data", "validate", str(data)]) == 0
    # bound specs may have no valid samples if the scripted bound falls early: they are then dropped
    # with the reason, never silently lost
    assert main(["fit", "human-mg", "--data", str(data), "--out", str(fitted), "--skip-unfittable"]) == 0
    assert main(["filter", str(fitted), "--data", str(data), "--out", str(filtered), "--report", str(report)]) == 0
    elapsed = time.perf_counter() - start
    text = report.read_text()
    out = load_spec_set(filtered)
    assert len(out.specs) == 17
    for spec in out.specs:
        decision = "**kept**" if spec.status == "active" else "**dropped**"
        row = next(line for line in text.splitlines() if line.startswith(f"| `{spec.name}` |") and "**" in line)
        assert decision in row and spec.filter["reason"]
    # the shared safety/tracking specs are grounded on walking-trot and trot data at least
    for name in ("roll_limit", "pitch_limit", "vx_tracking"):
        assert set(out.spec(name).filter["regimes"]) >= {"walking_trot", "trot"}
    with capsys.disabled():
        print(f"\n[e2e] collect {t_collect:.1f} s, collect+validate+fit+filter {elapsed:.1f} s")
    assert elapsed < 180
