"""``specloco run --refine 1`` on the smoke preset: the LLM method gets a second round in
``<setting>/refine-1/`` (refine -> fit -> filter -> train -> evaluate), other methods are unaffected,
the report compares the rounds, a re-run does nothing, and an offline replay writes the same bytes.

Collection, fitting, filtering and evaluation are the fast fakes of ``test_run.py`` (the filter writes a
real filtered set and report, which the refine stage reads); training is the fake worker's child
process; the refine stage is the real one, against the scripted OpenAI-compatible server.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "llm"))

from llm_testkit import fake_server  # noqa: E402,F401  (a fixture)
from test_run import WORKER, FakeStages  # noqa: E402  (its fast fakes)

from specloco.pipeline import RunConfig, run_pipeline  # noqa: E402
from specloco.pipeline.config import PipelineError  # noqa: E402
from specloco.stl import load_spec_set, save_spec_set  # noqa: E402

REVISED = json.dumps({
    "specs": [
        {"name": "bounded_roll", "group": "safety", "mode": None, "formula": "G[0,H](abs(roll) <= theta_roll_max)",
         "parameters": [{"name": "theta_roll_max", "meaning": "rad"}], "rationale": "upright"},
        {"name": "bounded_tilt", "group": "safety", "mode": None, "formula": "G[0,H](tilt <= tilt_max)",
         "parameters": [{"name": "tilt_max", "meaning": "rad"}], "rationale": "upright"},
    ],
    "changes": [{"spec": "bounded_tilt", "action": "revise", "replaces": "bounded_pitch", "reason": "pitch failed"}],
    "notes": [],
})


class FilteringStages(FakeStages):
    """FakeStages whose fit copies the structure and whose filter writes a real filtered set and report."""

    def fit(self, spec, data, out, *, horizon, warmup, shared_params):
        self.calls["fit"] += 1
        save_spec_set(load_spec_set(spec), out)

    def filter(self, fitted, data, out, report, *, horizon, warmup):
        self.calls["filter"] += 1
        ss = load_spec_set(fitted)
        rec = {"decision": "kept", "reason": "fake", "median": 0.1, "q05": -0.01, "satisfaction": 0.9}
        save_spec_set(ss.__class__(**{**ss.__dict__, "specs": tuple(s.__class__(**{**s.__dict__, "filter": rec})
                                                                       for s in ss.specs)}), out)
        rows = "\n".join(f"| `{s.name}` | {s.group} | all | — | 10 | 0.1 | -0.01 | 90.0 % | **kept** | fake |"
                         for s in ss.specs)
        report.write_text("| Spec | Group | Mode | Parameters | Samples | Median ρ | 5 % quantile ρ | Satisfied | "
                          "Decision | Reason |\n|---|---|---|---|---:|---:|---:|---:|---|---|\n" + rows + "\n")
        return len(ss.specs)


def _cfg(tmp_path, fake_server, **kw):
    base = dict(out=str(tmp_path / "run"), preset="smoke", settings=("mg",), methods=("gpt55", "heuristic"),
                train_steps=1000, video=False, train_command=WORKER, refine=1, llm_model="test-model",
                llm_base_url=fake_server.base_url, llm_cache_dir=str(tmp_path / "cache"))
    base.update(kw)
    return RunConfig(**base)


def test_run_refine_1_adds_a_round_the_manifest_keeps_and_a_replay_repeats(tmp_path, fake_server):
    fake_server.push("{not json at all", REVISED)  # the first answer is malformed and repaired
    cfg = _cfg(tmp_path, fake_server)
    run = Path(cfg.out)
    report, outcomes = run_pipeline(cfg, stages=FilteringStages())
    status = {o.key: o.status for o in outcomes}
    for key in ("mg/specs/gpt55/refine-1", "mg/fit/gpt55/refine-1/H10", "mg/filter/gpt55/refine-1/H10",
                "mg/train/gpt55/refine-1/H10/s0", "mg/eval/gpt55/refine-1/H10", "mg/eval/gpt55/H10", "report"):
        assert status[key] == "done", (key, status)
    assert not any("heuristic/refine" in k for k in status)  # only LLM methods are refined
    assert len(fake_server.chat_requests) == 2

    r1 = run / "mg" / "refine-1"
    spec = r1 / "specs" / "gpt55.yaml"
    assert [s.name for s in load_spec_set(spec).specs] == ["bounded_roll", "bounded_tilt"]
    assert "| revised | `bounded_pitch` | `bounded_tilt` |" in (r1 / "specs" / "gpt55.refine-report.md").read_text()
    prompt = fake_server.chat_requests[0]["messages"][1]["content"]
    assert "median robustness 0.1" in prompt and "fell short at" in prompt  # round 0's filter report and eval
    assert (r1 / "train" / "gpt55-H10-s0" / "policy.msgpack").is_file()
    eval1 = json.loads((r1 / "eval" / "gpt55-H10" / "metrics.json").read_text())
    assert eval1["method"] == "GPT-MG (refine round 1)"

    rounds = (run / "report" / "refine-rounds.md").read_text()
    assert "## GPT-MG (mg)" in rounds and "\n| 0 | 28 / 28 | — | — | — |" in rounds
    assert "\n| 1 | 2 / 2 | 1 | 0 | 26 |" in rounds
    text = report.read_text()
    assert "GPT-MG (refine round 1)" in text and "refine-rounds.md" in text

    # a re-run does nothing: every stage is up to date, the server is not asked again
    st = FilteringStages()
    _, outcomes2 = run_pipeline(cfg, stages=st)
    assert {o.status for o in outcomes2} == {"cached"}
    assert sum(st.calls.values()) == 0 and len(fake_server.chat_requests) == 2

    # offline replay of the refine stage from the cache: the same bytes, so nothing after it re-runs
    saved = {p.name: p.read_bytes() for p in (spec, spec.with_name("gpt55.refine-report.md"))}
    for p in r1.joinpath("specs").glob("gpt55.*"):
        if not p.name.startswith("gpt55.H"):
            p.unlink()
    fake_server.stop()
    _, outcomes3 = run_pipeline(_cfg(tmp_path, fake_server, llm_offline=True), stages=FilteringStages())
    s3 = {o.key: o.status for o in outcomes3}
    assert s3["mg/specs/gpt55/refine-1"] == "done" and s3["mg/fit/gpt55/refine-1/H10"] == "cached"
    for name, data in saved.items():
        assert (r1 / "specs" / name).read_bytes() == data, name


def test_refine_needs_an_llm_method_and_a_count(tmp_path, fake_server):
    with pytest.raises(PipelineError, match="none of the methods \\(heuristic\\) is LLM-backed"):
        _cfg(tmp_path, fake_server, methods=("heuristic",))
    with pytest.raises(PipelineError, match="--refine must be an integer >= 0"):
        _cfg(tmp_path, fake_server, refine=-1)


def test_a_failed_round_skips_the_next_with_the_reason(tmp_path, fake_server):
    from llm_testkit import Planned

    fake_server.default = Planned(status=400, content="no")  # the fake_server refuses the refine request
    cfg = _cfg(tmp_path, fake_server, methods=("gpt55",), refine=2)
    _, outcomes = run_pipeline(cfg, stages=FilteringStages())
    status = {o.key: (o.status, o.reason) for o in outcomes}
    state, reason = status["mg/specs/gpt55/refine-1"]
    assert state == "failed" and "refused the request" in reason
    assert status["mg/eval/gpt55/H10"][0] == "done"  # round 0 stands
    assert status["mg/specs/gpt55/refine-2"][0] == "skipped"
    assert "round 1" in status["mg/specs/gpt55/refine-2"][1]
