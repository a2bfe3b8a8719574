"""``specloco evaluate`` and ``specloco report``: exit codes, typed errors, written files."""

from __future__ import annotations

import json

import numpy as np
import pytest

from specloco.cli import main
from specloco.eval.metrics import EvalResult, RolloutMetrics, RolloutTrace, aggregate_speed

EVAL = ["evaluate", "--setting", "mg", "--speeds", "0.5,1.9", "--rollouts", "2", "--steps", "60", "--warmup", "10",
        "--seed", "3"]


@pytest.mark.parametrize("extra, match", [
    (["--policy", "expert:scripted", "--speeds", "0.5,fast"], "'fast' is not a number"),
    (["--policy", "expert:nope"], "unknown expert 'nope'"),
    (["--policy", "/no/such/run"], "not a directory"),
    (["--policy", "expert:scripted", "--stochastic"], "scripted expert is deterministic"),
    (["--policy", "expert:scripted", "--steps", "40", "--warmup", "50"], "must exceed the warm-up"),
    (["--policy", "expert:scripted", "--spec-set", "human-mg"], "not fitted"),
    (["--policy", "expert:scripted", "--spec-set", "human-ga"], "setting 'ga'"),
    (["--policy", "oracle", "--oracle-experts", "gallop=x"], "unknown regime 'gallop'"),
    (["--policy", "oracle", "--oracle-experts", "trot"], "REGIME=scripted"),
    (["--policy", "expert:scripted", "--oracle-experts", "trot=scripted"], "only used with --policy oracle"),
    (["--policy", "expert:scripted", "--policy", "oracle"], "run directories only"),
])
def test_evaluate_user_errors_exit_2(tmp_path, capsys, extra, match):
    code = main(EVAL + extra + ["--out", str(tmp_path / "ev")])
    assert code == 2
    assert match in capsys.readouterr().err
    assert not (tmp_path / "ev" / "metrics.json").exists()


def test_evaluate_needs_a_setting_for_experts(tmp_path, capsys):
    code = main(["evaluate", "--policy", "expert:scripted", "--out", str(tmp_path / "ev")])
    assert code == 2 and "--setting is needed" in capsys.readouterr().err


@pytest.mark.slow  # the scripted expert's evaluation at two speeds compiles for ~50 s on 2 cores
def test_evaluate_scripted_writes_the_eval_dir(tmp_path, capsys):
    out = tmp_path / "ev"
    assert main(EVAL + ["--policy", "expert:scripted", "--method", "Scripted", "--out", str(out)]) == 0
    res = EvalResult.read_json(out / "metrics.json")
    assert res.method == "Scripted" and res.setting == "mg" and [s.cmd_vx for s in res.speeds] == [0.5, 1.9]
    assert res.protocol["seed"] == 3 and res.protocol["deterministic"] is True
    assert res.protocol["domain_randomization"] is False
    for tag in ("vx0.50", "vx1.90"):
        assert (out / "traces" / f"{tag}.npz").is_file() and (out / "traces" / f"{tag}.qpos.npy").is_file()
    assert "wrote" in capsys.readouterr().out


def _fake_eval_dir(path, method="Fake-MG", horizon=None, setting="mg"):
    """An evaluation directory with hand-made metrics and one saved trace per speed (trot-like contacts)."""
    speeds = []
    for vx in (0.5, 1.0):
        rolls = [RolloutMetrics(energy=20.0, distance=4.0, cot=0.5, cot_valid=True, survived=True, steps=120,
                                mean_vx=vx, success=True) for _ in range(2)]
        speeds.append(aggregate_speed(vx, rolls, setting=setting))
        t = np.arange(120)
        phase = (t % 20) < 10
        contacts = np.stack([phase, ~phase, ~phase, phase], -1)
        tr = RolloutTrace(torque=np.ones((120, 12)), joint_vel=np.ones((120, 12)), torso_xy=np.zeros((120, 2)),
                          vx_body=np.full(120, vx), contacts=contacts, done=np.zeros(120, bool),
                          robustness={"track": np.linspace(-1, 1, 120)})
        tr.save_npz(path / "traces" / f"vx{vx:.2f}.npz")
    EvalResult(method=method, setting=setting, speeds=tuple(speeds), horizon=horizon,
               protocol={"rollouts": 2, "steps": 120, "warmup": 10, "seed": 0}).write_json(path / "metrics.json")
    return path


def test_metrics_json_holds_a_parsed_setting_as_its_plain_spelling(tmp_path):
    from specloco.vocab import Setting

    path = _fake_eval_dir(tmp_path / "ev", setting=Setting.GA)
    assert json.loads((path / "metrics.json").read_text())["setting"] == "ga"
    assert EvalResult.read_json(path / "metrics.json").setting == "ga"


def test_report_from_eval_dirs(tmp_path, capsys):
    a = _fake_eval_dir(tmp_path / "a", "Fake-MG", horizon=1)
    b = _fake_eval_dir(tmp_path / "b", "Fake-MG", horizon=5)
    c = _fake_eval_dir(tmp_path / "c", "Other-GA", setting="ga")
    run = tmp_path / "run"
    run.mkdir()
    (run / "metrics.csv").write_text("step,eval/episode_reward\n0,0.1\n100,0.4\n")
    (run / "config.yaml").write_text("reward:\n  ref: stl:human-mg-fitted\n  config: {step_scale: 0.02, "
                                     "termination_penalty: 1.6}\n  horizon: 10\n  specs:\n"
                                     "  - {spec: vx_tracking, group: tracking, modes: [walking_trot, trot, bound], "
                                     "scale: 0.25, params: {eps_vx: {walking_trot: 0.3, trot: 0.2, bound: 0.5}}}\n")
    out = tmp_path / "rep"
    assert main(["report", str(a), str(b), str(c), "--runs", str(run), "--no-video", "--out", str(out)]) == 0
    text = (out / "report.md").read_text()
    for f in ("table2_mg.md", "table2_mg.tex", "table2_mg.csv", "table1_ga.md", "table4_mg_horizons.md"):
        assert (out / "tables" / f).is_file(), f
    assert "Fake-MG (H=1)" in (out / "tables" / "table2_mg.md").read_text()
    pngs = sorted(p.name for p in (out / "plots").glob("*.png"))
    assert {"cot_vs_speed_mg.png", "rates_vs_speed_mg.png", "cot_vs_speed_ga.png", "training_run.png"} <= set(pngs)
    assert any(p.startswith("gait_mg-fake-mg") for p in pngs) and any(p.startswith("robustness_") for p in pngs)
    assert "plots/cot_vs_speed_mg.png" in text and "trot" in text  # the classified gait of the saved rollout
    assert "--no-video" in text
    assert "Reward of `run`: `stl:human-mg-fitted` (step_scale = 0.02, termination_penalty = 1.6)" in text
    assert ("| `vx_tracking` | tracking | walking_trot, trot, bound | 0.25 | eps_vx = walking_trot 0.3 / trot 0.2 / "
            "bound 0.5 |") in text  # the scale and per-regime values the reward used
    assert "plots" in capsys.readouterr().out


def test_report_errors(tmp_path, capsys):
    assert main(["report", "--out", str(tmp_path / "r")]) == 2
    assert "at least one EVAL_DIR" in capsys.readouterr().err
    (tmp_path / "empty").mkdir()
    assert main(["report", str(tmp_path / "empty"), "--out", str(tmp_path / "r")]) == 2
    assert "no metrics.json" in capsys.readouterr().err
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "metrics.json").write_text(json.dumps({"schema": "other"}))
    assert main(["report", str(bad), "--out", str(tmp_path / "r")]) == 2
    assert "not a specloco evaluation result" in capsys.readouterr().err
    ok = _fake_eval_dir(tmp_path / "ok")
    assert main(["report", str(ok), "--gait-speeds", "x", "--out", str(tmp_path / "r")]) == 2
    assert "--gait-speeds" in capsys.readouterr().err
