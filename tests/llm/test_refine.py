"""``specloco refine`` end to end against the scripted OpenAI-compatible server on 127.0.0.1: the
feedback prompt holds the evidence, a malformed answer is repaired, numbers for parameters are
discarded, the diff carries the reasons, and an offline replay from the cache writes the same bytes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from specloco.cli import main
from specloco.eval.metrics import EvalResult, RolloutMetrics, aggregate_speed
from specloco.llm.refine import (
    RefineEvidenceError, gather_evidence, read_filter_report, refine_prompt, structural_diff,
)
from specloco.stl import SpecSet, load_spec_set, resolve_spec_set_path

FITTED = "paper-gpt55-mg-fitted"
REPORT = resolve_spec_set_path(FITTED).with_name(f"{FITTED}.filter-report.md")

MALFORMED = "Here is the revision:\n{\"specs\": [{\"name\": \"bounded_roll\", \"formula\": \"G[0,H](abs(roll) <= 0.2\""

REVISED = json.dumps({
    "specs": [
        {"name": "bounded_roll", "group": "safety", "mode": None, "formula": "G[0,H](abs(roll) <= theta_roll_max)",
         "parameters": [{"name": "theta_roll_max", "meaning": "rad", "value": 0.2}], "rationale": "upright"},
        {"name": "bounded_tilt", "group": "safety", "mode": None, "formula": "G[0,H](tilt <= tilt_max)",
         "parameters": [{"name": "tilt_max", "meaning": "rad"}], "rationale": "one tilt bound for roll and pitch"},
        {"name": "bound_front_pair_landing", "group": "pattern", "mode": "bound",
         "formula": "G[0,H](front_sync_error <= e_front_max)",
         "parameters": {"e_front_max": 0.05}, "rationale": "front legs land together"},
    ],
    "changes": [
        {"spec": "bounded_tilt", "action": "revise", "replaces": "bounded_pitch",
         "reason": "pitch was violated at 1.9 m/s where the policy fell"},
        {"spec": "bound_front_pair_landing", "action": "add", "replaces": None, "reason": "no bound spec held"},
        {"spec": "bounded_slip", "action": "remove", "replaces": None, "reason": "degenerate on the experts"},
    ],
    "notes": ["refit every threshold"],
})


def _eval_dir(tmp_path: Path) -> Path:
    """An evaluation at 0.5 and 1.9 m/s: the policy falls at 1.9, where bounded_pitch is violated."""
    speeds = []
    for vx, survived, pitch in ((0.5, True, 0.05), (1.9, False, -0.2)):
        rolls = [RolloutMetrics(energy=1.0, distance=1.0, cot=1.0, cot_valid=True, survived=survived, steps=100,
                                mean_vx=vx, success=survived, robustness={"bounded_pitch": pitch, "bounded_roll": 0.1})
                 for _ in range(2)]
        speeds.append(aggregate_speed(vx, rolls, setting="mg"))
    out = tmp_path / "eval"
    out.mkdir()
    EvalResult(method="GPT-MG", setting="mg", speeds=tuple(speeds)).write_json(out / "metrics.json")
    return out


def _train_run(tmp_path: Path) -> Path:
    rd = tmp_path / "train"
    rd.mkdir()
    (rd / "metrics.csv").write_text("step,eval/avg_episode_length,eval/episode_stl/bounded_pitch,"
                                    "eval/episode_stl/bounded_roll\n100,10,1.0,2.0\n200,20,-4.0,2.0\n")
    return rd


def _args(fake_server, tmp_path, out, *extra):
    return ["refine", "--specs", FITTED, "--filter-report", str(REPORT), "--eval", str(tmp_path / "eval"),
            "--train-run", str(tmp_path / "train"), "--model", "test-model", "--base-url", fake_server.base_url,
            "--cache-dir", str(tmp_path / "cache"), "--timeout", "2", "--retries", "0", "--seed", "1",
            "--out", str(out), *extra]


def test_refine_end_to_end_repairs_and_replays_offline_byte_identically(fake_server, tmp_path, capsys):
    _eval_dir(tmp_path)
    _train_run(tmp_path)
    fake_server.push(MALFORMED, REVISED)
    out = tmp_path / "a" / "new.yaml"
    assert main(_args(fake_server, tmp_path, out)) == 0
    printed = capsys.readouterr().out
    assert "1 revised, 1 added, 26 removed, 1 unchanged; 2 attempt(s) (0 from cache, 2 network call(s))" in printed

    # the feedback prompt: evidence per spec, failed speeds, the changes list in the schema
    first, repair = fake_server.chat_requests
    prompt = first["messages"][1]["content"]
    assert "- bounded_pitch (group safety, mode all): G[0,H](abs(pitch) <= theta_pitch_max)" in prompt
    # the bundled filter report's bounded_pitch row
    assert "experts: kept; median robustness 0.01991, 5 % quantile 0, satisfied at 95 %" in prompt
    assert "training: mean robustness per step -0.2 (violated on average)" in prompt  # -4 / 20 at the last row
    assert "violated at 1.9 m/s" in prompt and "survival fell short at: 1.9 m/s" in prompt
    assert "flagged degenerate" in prompt and "Evidence not available" not in prompt
    assert first["response_format"]["json_schema"]["schema"]["required"] == ["specs", "changes", "notes"]
    # the malformed answer went back with the parse error
    assert repair["messages"][-2] == {"role": "assistant", "content": MALFORMED}
    assert "could not be used" in repair["messages"][-1]["content"]

    new = load_spec_set(out)
    assert [s.name for s in new.specs] == ["bounded_roll", "bounded_tilt", "bound_front_pair_landing"]
    assert all(r.value is None for s in new.specs for r in s.params.values())  # thresholds are fitted again
    assert new.metadata["source"] == "llm-refine" and new.metadata["changes"]["removed"] == 26
    assert new.metadata["ignored_parameter_numbers"] == ["bound_front_pair_landing.e_front_max = 0.05",
                                                         "bounded_roll.theta_roll_max = 0.2"]
    report = out.with_name("new.refine-report.md").read_text()
    assert ("| revised | `bounded_pitch` | `bounded_tilt` | `G[0,H](abs(pitch) <= theta_pitch_max)` | "
            "`G[0,H](tilt <= tilt_max)` | pitch was violated at 1.9 m/s where the policy fell |") in report
    assert "| removed | `bounded_slip` |" in report and "degenerate on the experts" in report
    assert "| added | — | `bound_front_pair_landing` |" in report and "no bound spec held" in report
    assert "discarded: `bound_front_pair_landing.e_front_max = 0.05`" in report
    log = json.loads(out.with_name("new.llm-log.json").read_text())
    assert [bool(a["errors"]) for a in log["attempts"]] == [True, False]

    # offline replay: no server, same bytes
    fake_server.stop()
    out2 = tmp_path / "b" / "new.yaml"
    assert main(_args(fake_server, tmp_path, out2, "--offline")) == 0
    assert "2 from cache, 0 network call(s)" in capsys.readouterr().out
    for name in ("new.yaml", "new.refine-report.md"):
        assert (tmp_path / "b" / name).read_bytes() == (tmp_path / "a" / name).read_bytes(), name


def test_missing_evidence_is_said_in_the_prompt_and_report(fake_server, tmp_path, capsys):
    fake_server.push(REVISED)
    out = tmp_path / "new.yaml"
    args = ["refine", "--specs", "paper-gpt55-mg", "--model", "test-model", "--base-url", fake_server.base_url,
            "--cache-dir", str(tmp_path / "cache"), "--out", str(out)]
    assert main(args) == 0
    prompt = fake_server.chat_requests[0]["messages"][1]["content"]
    assert "Evidence not available" in prompt and "experts: no filter statistics" in prompt
    assert "no training run was given" in prompt and "no evaluation folder was given" in prompt
    report = out.with_name("new.refine-report.md").read_text()
    assert "not available: expert robustness" in report
    assert "evidence not available" in capsys.readouterr().out


@pytest.mark.parametrize("flag, make, match", [
    ("--eval", lambda p: p / "nowhere", "--eval {p}/nowhere: no evaluation there"),
    ("--train-run", lambda p: p / "nowhere", "--train-run {p}/nowhere: no such training run directory"),
    ("--train-run", lambda p: p, "--train-run {p}: cannot read metrics.csv"),
    ("--filter-report", lambda p: (p / "r.md", (p / "r.md").write_text("# nothing\n"))[0],
     "--filter-report {p}/r.md: no filter table"),
    ("--specs", lambda p: p / "none.yaml", "--specs {p}/none.yaml:"),
])
def test_bad_evidence_paths_are_typed_errors_naming_the_path(fake_server, tmp_path, capsys, flag, make, match):
    path = make(tmp_path)
    args = ["refine", "--specs", FITTED, "--model", "test-model", "--base-url", fake_server.base_url,
            "--cache-dir", str(tmp_path / "cache"), "--out", str(tmp_path / "o.yaml")]
    if flag == "--specs":
        args[2] = str(path)
    else:
        args += [flag, str(path)]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert match.format(p=tmp_path) in err and "Traceback" not in err
    assert not fake_server.chat_requests and not (tmp_path / "o.yaml").exists()


def test_filter_report_reads_as_the_fitted_sets_own_records():
    from_report = read_filter_report(REPORT)
    ss = load_spec_set(FITTED)
    from_set = gather_evidence(ss)
    assert set(from_report) == {s.name for s in ss.specs}
    for e in from_set.specs:
        r = from_report[e.name]
        assert r.decision == e.expert.decision and r.flags == e.expert.flags
        assert r.median == pytest.approx(e.expert.median, rel=1e-3, abs=1e-6)
        assert r.satisfaction == pytest.approx(e.expert.satisfaction, abs=1e-3)
    with pytest.raises(RefineEvidenceError, match="no filter table"):
        read_filter_report(Path(__file__))
    # the report's statistics reach the prompt
    prompt = refine_prompt(ss, gather_evidence(ss, filter_report=REPORT)).messages[1]["content"]
    assert "median robustness 0.01991, 5 % quantile 0, satisfied at 95 % of the expert steps" in prompt


def test_the_filter_reports_json_is_read_and_an_old_markdown_only_report_still_parses(tmp_path):
    ss = load_spec_set(FITTED)
    from_json = read_filter_report(REPORT)  # the bundled report has its JSON beside it: that is what is read
    assert from_json == read_filter_report(REPORT.with_suffix(".json"))
    for s in ss.specs:
        e = from_json[s.name]
        assert (e.decision, e.median, e.q05, e.satisfaction) == (s.filter["decision"], s.filter["median"],
                                                                 s.filter["q05"], s.filter["satisfaction"])
        assert set(e.regimes) == set(s.filter["regimes"]) and e.reason == s.filter["reason"]
    found = gather_evidence(ss, filter_report=REPORT)
    assert found.sources["filter report"][0] == str(REPORT.with_suffix(".json"))
    # a report written before filtering wrote JSON: the Markdown table is parsed
    old = tmp_path / "old.filter-report.md"
    old.write_text(REPORT.read_text(encoding="utf-8"), encoding="utf-8")
    from_md = read_filter_report(old)
    assert set(from_md) == set(from_json)
    for name, e in from_md.items():
        j = from_json[name]
        assert (e.decision, e.flags) == (j.decision, j.flags) and e.regimes == {}
        assert e.median == pytest.approx(j.median, rel=1e-3, abs=1e-6)
    assert gather_evidence(ss, filter_report=old).sources["filter report"][0] == str(old)
    # a JSON beside the report that is not a filter report's
    (tmp_path / "old.filter-report.json").write_text(json.dumps({"specs": []}))
    with pytest.raises(RefineEvidenceError, match="old.filter-report.json is not a filter report's JSON"):
        read_filter_report(old)


def test_structural_diff_matches_by_name_or_by_what_a_spec_replaces():
    old = load_spec_set("paper-gpt55-mg")
    keep, pitch = old.spec("bounded_roll"), old.spec("bounded_pitch")
    import dataclasses

    tilt = dataclasses.replace(pitch, name="bounded_tilt", formula="G[0,H](tilt <= tilt_max)")
    new = SpecSet("n", "mg", (keep, tilt))
    diff = structural_diff(old, new, {"bounded_tilt": {"replaces": "bounded_pitch", "reason": "r"}})
    kinds = {(c.kind, c.old, c.new) for c in diff}
    assert ("unchanged", "bounded_roll", "bounded_roll") in kinds
    assert ("revised", "bounded_pitch", "bounded_tilt") in kinds
    assert sum(c.kind == "removed" for c in diff) == len(old.specs) - 2
