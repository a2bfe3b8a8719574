"""``specloco run`` orchestration: manifest, up-to-date skipping, resume after a killed training stage,
failure isolation, skipped methods, horizon selection, T2R labels and supplied code, the reward audit
before training (``--strict-audit``), CLI errors.

Collection, fitting, filtering, the reward audit and evaluation are replaced by fast fakes (they have
their own tests);
training runs as a real child process (``tests/pipeline/fake_worker.py`` speaks the worker's
command line), so a crash is a real SIGKILL of the child.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

from specloco.cli import main
from specloco.errors import SpeclocoError
from specloco.eval.audit import AuditResult, Score, audit_files, judge
from specloco.eval.metrics import EvalResult, RolloutMetrics, aggregate_speed
from specloco.pipeline import RunConfig, Stages, display_name, run_pipeline
from specloco.pipeline.run import PipelineError
from specloco.stl import load_spec_set, save_spec_set

WORKER = (sys.executable, str(Path(__file__).with_name("fake_worker.py")))


class FakeStages(Stages):
    """Fast stand-ins; ``calls`` counts invocations per stage kind."""

    def __init__(self, success=None, fail_fit=(), fail_audit=()):
        super().__init__()
        self.calls: Counter = Counter()
        self.success = success or {}  # (method tag, seed kind) -> success rate
        self.fail_fit = set(fail_fit)
        self.fail_audit = set(fail_audit)  # methods whose audit ranks standing above the expert at one speed
        self.audited: list[tuple[dict, dict]] = []  # (training config, protocol) of each audit

    def collect(self, setting, out, *, trajectories, steps, seed, window=20):
        self.calls["collect"] += 1
        self.windows_collected = getattr(self, "windows_collected", []) + [window]
        out.mkdir(parents=True, exist_ok=True)
        (out / "meta.json").write_text(json.dumps({"n": trajectories, "steps": steps, "window": window}))

    def fit(self, spec, data, out, *, horizon, warmup, shared_params):
        self.calls["fit"] += 1
        self.shared_params = getattr(self, "shared_params", set()) | {shared_params}
        if spec.stem in self.fail_fit:
            raise PipelineError(f"fake fit failure for {spec.stem}")
        out.write_text(f"fitted {spec.name} H={horizon}\n")

    def filter(self, fitted, data, out, report, *, horizon, warmup):
        self.calls["filter"] += 1
        out.write_text(f"filtered {fitted.name}\n")
        report.write_text("report\n")
        return 1

    def audit(self, train_config, out, *, config):
        """A real audit.json (expert vs stand per speed), a stand-in heat map and the Markdown."""
        self.calls["audit"] += 1
        self.audited.append((dict(train_config), dict(config)))
        method = out.name.split(".")[0]
        bad = method in self.fail_audit
        table = {v: {"expert": 0.01, "stand": 0.02 if bad and i == 0 else -0.01}
                 for i, v in enumerate(config["speeds"])}
        verdicts, passed, summary = judge(table)
        scores = tuple(Score(b, v, None, None, r, 0.0, {}, 1.0, 0.0, None, v, 1.0, r, value=r)
                       for v, row in table.items() for b, r in row.items())
        res = AuditResult(reward=train_config["reward"], reward_name=method, setting=train_config["setting"],
                          behaviours=("expert", "stand"), speeds=tuple(table), scores=scores, verdicts=verdicts,
                          passed=passed, summary=summary, protocol=dict(config))
        paths = audit_files(out)
        res.write_json(paths["json"])
        paths["plot"].write_bytes(b"\x89PNG fake heat map")
        paths["markdown"].write_text(res.to_markdown(level=1))
        return passed

    def evaluate(self, refs, setting, out, *, method, speeds, rollouts, steps, warmup, seed, spec_set, horizon):
        self.calls["evaluate"] += 1
        kind = "val" if seed >= 1000 else "test"
        rate = self.success.get((method, horizon, kind), 0.5)
        speeds_res = []
        for vx in speeds:
            n_ok = round(rate * rollouts)
            rolls = [RolloutMetrics(energy=10.0, distance=2.0, cot=1.0 + 0.1 * (horizon or 0), cot_valid=True,
                                    survived=True, steps=steps, mean_vx=vx, success=i < n_ok) for i in range(rollouts)]
            speeds_res.append(aggregate_speed(vx, rolls, setting=setting))
        out.mkdir(parents=True, exist_ok=True)
        EvalResult(method=method, setting=setting, speeds=tuple(speeds_res), horizon=horizon,
                   protocol={"rollouts": rollouts, "steps": steps, "warmup": warmup, "seed": seed},
                   meta={"refs": [str(r) for r in refs]}).write_json(out / "metrics.json")


def _cfg(tmp_path, **kw):
    base = dict(out=str(tmp_path / "run"), preset="smoke", settings=("mg",), methods=("gpt55", "qwen", "oracle"),
                train_steps=1000, video=False, train_command=WORKER)
    base.update(kw)
    return RunConfig(**base)


def _calls(run: Path, setting="mg"):
    p = run / setting / "train" / "calls.jsonl"
    return [json.loads(x) for x in p.read_text().splitlines()] if p.exists() else []


def _status(outcomes):
    return {o.key: o.status for o in outcomes}


def test_killed_training_resumes_and_finished_stages_are_not_redone(tmp_path):
    cfg = _cfg(tmp_path)
    run = Path(cfg.out)
    (run / "mg" / "train").mkdir(parents=True)
    (run / "mg" / "train" / "KILL_ONCE").write_text("")
    st = FakeStages()
    report, outcomes = run_pipeline(cfg, stages=st)
    assert not (run / ".lock").exists()  # released: a run acquired it twice and released it once
    s = _status(outcomes)
    assert s["mg/train/gpt55/H10/s0"] == "failed"
    reason = next(o.reason for o in outcomes if o.key == "mg/train/gpt55/H10/s0")
    assert "killed by signal 9" in reason
    assert s["mg/eval/gpt55/H10"] == "skipped"
    assert s["mg/specs/qwen"] == "done"  # the bundled paper-qwen36-mg
    assert s["mg/eval/qwen/H10"] == "done" and s["mg/eval/oracle"] == "done"  # the other methods went on
    assert report is not None and report.is_file()
    text = report.read_text()
    assert "killed by signal 9" in text and "Qwen" in text and "Expert Oracle" in text
    first = dict(st.calls)
    assert first["collect"] == 1 and first["fit"] == 2 and first["filter"] == 2  # GPT and Qwen, one dataset
    manifest = json.loads((run / "manifest.json").read_text())["stages"]
    assert manifest["mg/train/gpt55/H10/s0"]["status"] == "failed"

    # second invocation: the same command resumes the killed training from its checkpoint
    st2 = FakeStages()
    report2, outcomes2 = run_pipeline(cfg, stages=st2)
    s2 = _status(outcomes2)
    assert s2["mg/collect"] == "cached" and s2["mg/fit/gpt55/H10"] == "cached" and s2["mg/filter/gpt55/H10"] == "cached"
    assert s2["mg/train/gpt55/H10/s0"] == "done"
    assert s2["mg/eval/oracle"] == "cached"
    assert s2["mg/eval/gpt55/H10"] == "done"
    assert st2.calls["collect"] == 0 and st2.calls["fit"] == 0 and st2.calls["filter"] == 0
    assert st2.calls["evaluate"] == 1  # only GPT's evaluation; the oracle's is up to date
    calls = [c for c in _calls(run) if c["run_dir"] == "gpt55-H10-s0"]
    assert [c["resume"] for c in calls] == [False, True]  # resumed, not retrained
    state = json.loads((run / "mg" / "train" / "gpt55-H10-s0" / "run.json").read_text())
    assert state["status"] == "complete" and state["segments"][-1]["start_step"] == 500
    assert "resumed from the checkpoint at step 500" in report2.read_text()
    assert "GPT-MG" in (run / "report" / "tables" / "table2_mg.md").read_text()

    # third invocation: everything is up to date, nothing runs
    st3 = FakeStages()
    _, outcomes3 = run_pipeline(cfg, stages=st3)
    assert all(o.status in ("cached", "skipped") for o in outcomes3), _status(outcomes3)
    assert sum(st3.calls.values()) == 0 and len(_calls(run)) == 3  # GPT killed + resumed, Qwen once


def test_changed_inputs_rerun_only_what_depends_on_them(tmp_path):
    st = FakeStages()
    run_pipeline(_cfg(tmp_path), stages=st)
    st2 = FakeStages()
    _, outcomes = run_pipeline(_cfg(tmp_path, train_steps=2000), stages=st2)
    s = _status(outcomes)
    assert s["mg/fit/gpt55/H10"] == "cached" and s["mg/train/gpt55/H10/s0"] == "done"
    last = _calls(Path(_cfg(tmp_path).out))[-1]
    assert (last["resume"], last["horizon"], last["steps"]) == (False, 10, 2000)  # retrained, not resumed
    # an edited output is detected through its content hash
    fitted = Path(_cfg(tmp_path).out) / "mg" / "specs" / "gpt55.H10.fitted.yaml"
    fitted.write_text("edited by hand\n")
    st3 = FakeStages()
    _, outcomes3 = run_pipeline(_cfg(tmp_path, train_steps=2000), stages=st3)
    assert _status(outcomes3)["mg/fit/gpt55/H10"] == "done" and st3.calls["fit"] == 1


def test_failure_of_one_method_does_not_stop_the_others(tmp_path):
    st = FakeStages(fail_fit={"human"})
    report, outcomes = run_pipeline(_cfg(tmp_path, methods=("human", "gpt55", "heuristic")), stages=st)
    s = _status(outcomes)
    assert s["mg/fit/human/H10"] == "failed"
    assert s["mg/filter/human/H10"] == "skipped" and s["mg/train/human/H10/s0"] == "skipped"
    assert s["mg/eval/gpt55/H10"] == "done" and s["mg/eval/heuristic"] == "done"
    text = report.read_text()
    assert "fake fit failure for human" in text
    table = (Path(_cfg(tmp_path).out) / "report" / "tables" / "table2_mg.md").read_text()
    assert "GPT-MG" in table and "Heuristic" in table and "Human-MG" not in table
    calls = _calls(Path(_cfg(tmp_path).out))
    assert {c["reward"].split(":")[0] for c in calls} == {"stl", "heuristic"}


def test_horizon_selection_on_validation_seeds(tmp_path):
    success = {("GPT-MG", 1, "val"): 0.5, ("GPT-MG", 5, "val"): 1.0, ("GPT-MG", 10, "val"): 1.0,
               ("GPT-MG", 1, "test"): 1.0, ("GPT-MG", 5, "test"): 0.25, ("GPT-MG", 10, "test"): 0.0}
    st = FakeStages(success=success)
    cfg = _cfg(tmp_path, methods=("gpt55",), horizons=(1, 5, 10), seeds=2)
    report, outcomes = run_pipeline(cfg, stages=st)
    run = Path(cfg.out)
    sel = json.loads((run / "mg" / "selection" / "gpt55.json").read_text())
    # H=5 and H=10 tie on success and survival; H=5 has the lower CoT (fake CoT grows with H)
    assert sel["chosen_horizon"] == 5 and sel["validation_seed"] == 1000
    assert len(_calls(run)) == 6  # 3 horizons x 2 seeds
    main = (run / "report" / "tables" / "table2_mg.md").read_text()
    assert "25%" in main  # the test result of the chosen H=5, not the better test result of H=1
    horizons = (run / "report" / "tables" / "table4_mg_horizons.md").read_text()
    assert "| GPT-MG | 1 |" in horizons and "|  | 10 |" in horizons
    assert "H = 5 chosen on validation seeds" in report.read_text()


def test_tied_signal_windows_collect_fit_and_train_with_w_equal_h_plus_1(tmp_path):
    st = FakeStages()
    cfg = _cfg(tmp_path, methods=("gpt55", "heuristic"), horizons=(1, 5), signal_window="tied")
    report, outcomes = run_pipeline(cfg, stages=st)
    run = Path(cfg.out)
    assert sorted(st.windows_collected) == [2, 6]  # one dataset per W = H + 1
    assert {"mg/collect/W2", "mg/collect/W6"} <= set(_status(outcomes))
    assert json.loads((run / "mg" / "data-W6" / "meta.json").read_text())["window"] == 6
    calls = {(c["reward"].split(":")[0], c["horizon"]): c["signal_window"] for c in _calls(run)}
    assert calls[("stl", 1)] == calls[("stl", 5)] == "tied"
    assert calls[("heuristic", None)] == "fixed"  # the baseline reads no window statistics of ours
    assert "tied to the robustness horizon, W = H + 1" in report.read_text()
    with pytest.raises(PipelineError, match="signal window"):
        _cfg(tmp_path, signal_window="loose")


def test_qwen_with_a_given_spec_source(tmp_path):
    src = tmp_path / "qwen-mg.yaml"
    ss = load_spec_set("human-mg")
    save_spec_set(ss, src)
    st = FakeStages()
    _, outcomes = run_pipeline(_cfg(tmp_path, methods=("qwen",), specs={"qwen": str(src)}), stages=st)
    assert _status(outcomes)["mg/eval/qwen/H10"] == "done"


def test_qwen_uses_its_bundled_sets_in_both_settings(tmp_path):
    """paper-qwen36-mg and paper-qwen36-ga (the released gait-agnostic output, issue 28) are bundled."""
    st = FakeStages()
    _, outcomes = run_pipeline(_cfg(tmp_path, settings=("mg", "ga"), methods=("qwen",)), stages=st)
    s = _status(outcomes)
    for setting in ("mg", "ga"):
        assert s[f"{setting}/specs/qwen"] == "done" and s[f"{setting}/eval/qwen/H10"] == "done"
        imported = load_spec_set(tmp_path / "run" / setting / "specs" / "qwen.yaml")
        assert imported.name == f"paper-qwen36-{setting}" and imported.setting == setting


def test_a_method_without_a_bundled_set_for_a_setting_is_skipped_with_the_reason(tmp_path, monkeypatch):
    from specloco.pipeline import config

    bundled = config.bundled_spec_sets()
    monkeypatch.setattr(config, "bundled_spec_sets", lambda: tuple(n for n in bundled if n != "paper-qwen36-ga"))
    st = FakeStages()
    _, outcomes = run_pipeline(_cfg(tmp_path, settings=("mg", "ga"), methods=("qwen",)), stages=st)
    s = _status(outcomes)
    assert s["mg/specs/qwen"] == "done" and s["ga/specs/qwen"] == "skipped"
    reason = next(o.reason for o in outcomes if o.key == "ga/specs/qwen")
    assert "paper-qwen36-ga" in reason and "paper-qwen36-mg" in reason and "--spec qwen=FILE" in reason


def test_t2r_label_says_when_the_code_is_the_hand_written_stand_in():
    assert display_name("t2r", "mg") == "T2R-MG (hand-written stand-in)"
    assert display_name("t2r", "ga", supplied=True) == "T2R-GA"
    assert display_name("qwen", "mg", supplied=True) == display_name("qwen", "mg") == "Qwen-MG"


def test_t2r_bundled_stand_in_is_labelled_in_table_and_report(tmp_path):
    cfg = _cfg(tmp_path, methods=("t2r",))
    report, outcomes = run_pipeline(cfg, stages=FakeStages())
    assert _status(outcomes)["mg/eval/t2r"] == "done"
    table = (Path(cfg.out) / "report" / "tables" / "table2_mg.md").read_text()
    assert "| **T2R-MG (hand-written stand-in)** |" in table
    text = report.read_text()
    assert "T2R-MG (hand-written stand-in)" in text and "not generated by an LLM" in text
    rec = json.loads((Path(cfg.out) / "manifest.json").read_text())["stages"]["mg/train/t2r/s0"]
    assert rec["reward_code"]["origin"] == "bundled hand-written stand-in"
    assert rec["reward_code"]["path"].endswith("t2r_example_mg.py")


def test_t2r_with_supplied_code(tmp_path, monkeypatch):
    src = tmp_path / "gen" / "reward.py"
    src.parent.mkdir()
    src.write_text("def compute_dense_reward(ctx):\n    return -ctx.done\n")
    monkeypatch.chdir(tmp_path)
    cfg = _cfg(tmp_path, methods=("t2r",), specs={"t2r": "gen/reward.py"})  # relative, as typed
    report, outcomes = run_pipeline(cfg, stages=FakeStages())
    assert _status(outcomes)["mg/eval/t2r"] == "done"
    table = (Path(cfg.out) / "report" / "tables" / "table2_mg.md").read_text()
    assert "| **T2R-MG** |" in table and "stand-in" not in table
    rec = json.loads((Path(cfg.out) / "manifest.json").read_text())["stages"]["mg/train/t2r/s0"]
    assert rec["reward_code"] == {"path": "gen/reward.py", "sha256": hashlib.sha256(src.read_bytes()).hexdigest(),
                                  "origin": "supplied"}
    assert _calls(Path(cfg.out))[0]["reward"] == f"code:{src.resolve()}"
    assert "`gen/reward.py` given with `--spec t2r`" in report.read_text()
    with pytest.raises(PipelineError, match="no such file"):
        _cfg(tmp_path, methods=("t2r",), specs={"t2r": "gen/missing.py"})


@pytest.mark.parametrize("kw, match", [
    ({"methods": ("gpt55", "nope")}, "unknown method"),
    ({"preset": "huge"}, "unknown preset"),
    ({"horizons": (0, 5)}, "horizons"),
    ({"settings": ("xx",)}, "setting"),
    ({"seeds": 0}, "seeds"),
    ({"specs": {"heuristic": "x.yaml"}}, "STL methods"),
])
def test_config_errors(tmp_path, kw, match):
    with pytest.raises(PipelineError, match=match):
        _cfg(tmp_path, **kw)


def test_cli_errors_exit_2(tmp_path, capsys):
    assert main(["run", "--methods", "gpt55,bogus", "--out", str(tmp_path / "r")]) == 2
    assert "unknown method" in capsys.readouterr().err
    assert main(["run", "--horizons", "1,x", "--out", str(tmp_path / "r")]) == 2
    assert "not an integer" in capsys.readouterr().err
    assert main(["run", "--spec", "qwen", "--out", str(tmp_path / "r")]) == 2
    assert "METHOD=FILE" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_pipeline_error_is_a_specloco_error():
    assert issubclass(PipelineError, SpeclocoError)


def test_worker_reports_bad_training_config(tmp_path):
    cfg = tmp_path / "c.json"
    cfg.write_text(json.dumps({"reward": "nonsense", "num_envs": 3}))
    proc = subprocess.run([sys.executable, "-m", "specloco.pipeline.worker", "train", "--run-dir",
                           str(tmp_path / "run"), "--config", str(cfg)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2
    assert "error:" in proc.stderr and "reward" in proc.stderr
    assert not (tmp_path / "run").exists()


def test_shared_params_choice_reaches_the_fit_stage_and_refits(tmp_path):
    cfg = dataclasses.replace(_cfg(tmp_path), methods=("gpt55",))
    st = FakeStages()
    run_pipeline(cfg, stages=st)
    assert st.shared_params == {"per-regime"}  # the default
    st2 = FakeStages()
    _, outcomes = run_pipeline(dataclasses.replace(cfg, shared_params="loosest"), stages=st2)
    assert st2.shared_params == {"loosest"} and _status(outcomes)["mg/fit/gpt55/H10"] == "done"  # refitted
    with pytest.raises(PipelineError, match="--shared-params must be one of per-regime, loosest, got 'pooled'"):
        dataclasses.replace(cfg, shared_params="pooled")


# ------------------------------------------------------------------------------------------------
# the reward audit before training


def test_audit_runs_once_per_stl_set_before_training_and_is_cached(tmp_path):
    cfg = _cfg(tmp_path, methods=("gpt55", "heuristic"))
    run = Path(cfg.out)
    st = FakeStages()
    report, outcomes = run_pipeline(cfg, stages=st)
    s = _status(outcomes)
    assert s["mg/audit/gpt55/H10"] == "done" and st.calls["audit"] == 1
    assert not any("/audit/heuristic" in k for k in s)  # only STL spec sets are audited
    keys = [o.key for o in outcomes]
    assert keys.index("mg/filter/gpt55/H10") < keys.index("mg/audit/gpt55/H10") < keys.index("mg/train/gpt55/H10/s0")
    [(tcfg, protocol)] = st.audited
    # the reward as the method's training builds it, at the smoke preset's audit protocol
    trained = next(c for c in _calls(run) if c["reward"].startswith("stl:"))
    assert tcfg["reward"] == trained["reward"] == f"stl:{run / 'mg' / 'specs' / 'gpt55.H10.filtered.yaml'}"
    assert (tcfg["horizon"], tcfg["signal_window"], tcfg["setting"]) == (10, "fixed", "mg")
    assert protocol == {"speeds": [1.0], "rollouts": 2, "steps": 150, "warmup": 50, "seed": 0,
                        "behaviours": ["stand", "slow_0.5x", "fast_1.5x"]}
    for ext in ("json", "md", "png"):
        assert (run / "mg" / "specs" / f"gpt55.H10.audit.{ext}").is_file()
    text = report.read_text()
    assert "## Reward audit" in text and "### GPT-MG (mg, H = 10)" in text and "**PASS:" in text
    assert "| expert | **+0.0100** |" in text  # the value table (ranks: bold)
    assert "![reward audit GPT-MG (mg, H = 10)](plots/audit_" in text
    assert len(list((run / "report" / "plots").glob("audit_*.png"))) == 1
    assert "Reward audit" in (run / "report" / "report.html").read_text()

    # the re-run finds it up to date; a longer training retrains but does not re-audit
    st2 = FakeStages()
    _, outcomes2 = run_pipeline(cfg, stages=st2)
    assert _status(outcomes2)["mg/audit/gpt55/H10"] == "cached" and sum(st2.calls.values()) == 0
    st3 = FakeStages()
    _, outcomes3 = run_pipeline(dataclasses.replace(cfg, train_steps=2000), stages=st3)
    s3 = _status(outcomes3)
    assert s3["mg/audit/gpt55/H10"] == "cached" and s3["mg/train/gpt55/H10/s0"] == "done" and st3.calls["audit"] == 0
    # a different audit protocol (its seed) audits again
    st4 = FakeStages()
    _, outcomes4 = run_pipeline(dataclasses.replace(cfg, train_steps=2000, seed=1), stages=st4)
    assert _status(outcomes4)["mg/audit/gpt55/H10"] == "done" and st4.audited[0][1]["seed"] == 1


def test_strict_audit_refuses_a_failing_set_and_trains_a_passing_one(tmp_path):
    import io

    from rich.console import Console

    cfg = _cfg(tmp_path, methods=("gpt55", "qwen"), strict_audit=True)
    run = Path(cfg.out)
    log = io.StringIO()
    report, outcomes = run_pipeline(cfg, stages=FakeStages(fail_audit={"gpt55"}),
                                    console=Console(file=log, width=400, highlight=False))
    by_key = {o.key: o for o in outcomes}
    assert by_key["mg/audit/gpt55/H10"].status == "done"  # the audit ran; its verdict refuses the set
    train = by_key["mg/train/gpt55/H10/s0"]
    assert train.status == "skipped"
    assert train.reason.startswith("audit failed: FAIL at 1 of 1 tracked speeds (1 m/s)")
    assert "stand scores 0.01 above the expert" in train.reason and "mg/specs/gpt55.H10.audit.md" in train.reason
    ev = by_key["mg/eval/gpt55/H10"]
    assert ev.status == "skipped" and "audit failed" in ev.reason
    assert by_key["mg/eval/qwen/H10"].status == "done"  # the passing set trained
    assert {c["run_dir"] for c in _calls(run)} == {"qwen-H10-s0"}
    console = log.getvalue()
    assert "⚠ GPT-MG (H=10): reward audit failed: FAIL at 1 of 1" in console
    assert "not trained (--strict-audit)" in console
    text = report.read_text()
    assert "`mg/train/gpt55/H10/s0` skipped: audit failed: FAIL at 1 of 1 tracked speeds" in text
    assert "### ⚠ GPT-MG (mg, H = 10)" in text and "### Qwen-MG (mg, H = 10)" in text  # both audits reported
    assert "| 1 | fail | +0.0100 | stand +0.0200 | -0.0100 |" in text
    table = (run / "report" / "tables" / "table2_mg.md").read_text()
    assert "Qwen-MG" in table and "GPT-MG" not in table

    # the same run without --strict-audit trains the flagged set (warning, note), auditing nothing again
    st = FakeStages(fail_audit={"gpt55"})
    log2 = io.StringIO()
    report2, outcomes2 = run_pipeline(dataclasses.replace(cfg, strict_audit=False), stages=st,
                                      console=Console(file=log2, width=400, highlight=False))
    s2 = _status(outcomes2)
    assert s2["mg/audit/gpt55/H10"] == "cached" and st.calls["audit"] == 0
    assert s2["mg/train/gpt55/H10/s0"] == "done" and s2["mg/eval/gpt55/H10"] == "done"
    assert "trained anyway (--strict-audit refuses such a set)" in log2.getvalue()
    assert "the reward audit failed: FAIL at 1 of 1" in report2.read_text()


def test_strict_audit_flag_and_the_audit_protocol_of_each_preset(tmp_path, monkeypatch):
    from specloco.eval.audit import AuditConfig
    from specloco.pipeline import run as run_module

    seen = {}

    def fake_run(cfg, **kw):
        seen["cfg"] = cfg
        return None, []

    monkeypatch.setattr(run_module, "run_pipeline", fake_run)
    assert main(["run", "--strict-audit", "--methods", "human", "--out", str(tmp_path / "r")]) == 1  # no report
    assert seen["cfg"].strict_audit is True and RunConfig(out="x").strict_audit is False
    default = AuditConfig()  # the paper preset audits at specloco audit's defaults
    paper = RunConfig(out="x", preset="paper").audit_protocol()
    assert (tuple(paper["speeds"]), paper["rollouts"], paper["steps"], paper["warmup"]) == (
        default.speeds, default.rollouts, default.steps, default.warmup)
    assert RunConfig(out="x", speeds=(0.7,)).audit_protocol()["speeds"] == [1.0]  # smoke: one speed, always
    # smoke: three counterfactuals beside the expert; paper: every behaviour (the key is absent)
    assert RunConfig(out="x").audit_protocol()["behaviours"] == ["stand", "slow_0.5x", "fast_1.5x"]
    assert "behaviours" not in paper and AuditConfig(**{**RunConfig(out="x").audit_protocol(),
                                                         "behaviours": ("stand",)}).behaviours == ("stand",)


def test_the_audit_stage_asks_for_the_accelerator_as_evaluation_does(tmp_path):
    from specloco.pipeline.executor import LocalExecutor

    class Recording(LocalExecutor):
        seen: dict = {}

        def run(self, call, key):
            self.seen[key] = call.accelerator
            return super().run(call, key)

    st = FakeStages()
    ex = Recording(st)
    run_pipeline(_cfg(tmp_path, methods=("gpt55",)), stages=st, executor=ex)
    assert ex.seen["mg/audit/gpt55/H10"] is True and ex.seen["mg/eval/gpt55/H10"] is True
    assert ex.seen["mg/filter/gpt55/H10"] is False
