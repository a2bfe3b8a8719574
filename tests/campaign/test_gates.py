"""Gates read their verdict from a raw output (specloco.campaign.gates), never from a typed boolean."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from specloco.campaign.errors import CampaignError
from specloco.campaign.gates import parse_gate
from specloco.campaign.plan import load_plan, parse_plan, unmet_needs

REPO = Path(__file__).resolve().parents[2]
GATE = {"measured": "bench/ft.json", "rewards": ["stl:a", "stl:b"], "min_survival": 0.9}


def _figures(*survival: float) -> dict:
    return {str(v): {"survival": s, "success": 1.0, "vx": v, "abs_vx_error": 0.0}
            for v, s in zip((0.5, 1.0, 1.6), survival)}


def _write(root: Path, figures: dict, rel: str = "bench/ft.json") -> None:
    (root / rel).parent.mkdir(parents=True, exist_ok=True)
    (root / rel).write_text(json.dumps({"provenance": {"commit": "abc1234", "date": "2026-12-25T00:00:00+00:00"},
                                        "figures": figures}))


def test_finetune_figures_hold_when_every_reward_survives_at_every_speed(tmp_path):
    gate = parse_gate("g", GATE, "plan")
    _write(tmp_path, {"stl:a": _figures(1.0, 1.0, 0.9), "stl:b": _figures(1.0, 0.95, 1.0)})
    v = gate.verdict(tmp_path)
    assert v.holds
    assert "abc1234, 2026-12-25" in v.why and "stl:a 90%" in v.why and "stl:b 95%" in v.why
    # one speed of one reward at 0.6 < 0.9: the least survival decides
    _write(tmp_path, {"stl:a": _figures(1.0, 1.0, 1.0), "stl:b": _figures(1.0, 0.6, 1.0)})
    v = gate.verdict(tmp_path)
    assert not v.holds and "stl:b 60%" in v.why


def test_scratch_figures_are_judged_at_the_last_checkpoint(tmp_path):
    gate = parse_gate("g", dict(GATE, rewards=["stl:a"]), "plan")
    # checkpoint keys are step counts as strings: "1003520" is later than "501760" by number, not text
    _write(tmp_path, {"stl:a": {"0": _figures(1.0, 1.0, 1.0), "501760": _figures(0.0, 0.0, 0.0),
                                "1003520": _figures(1.0, 1.0, 1.0)}})
    assert gate.verdict(tmp_path).holds
    _write(tmp_path, {"stl:a": {"0": _figures(1.0, 1.0, 1.0), "1003520": _figures(1.0, 0.5, 1.0)}})
    assert not gate.verdict(tmp_path).holds


def test_a_missing_file_or_reward_does_not_hold_and_says_why(tmp_path):
    gate = parse_gate("g", GATE, "plan")
    v = gate.verdict(tmp_path)
    assert not v.holds and "no raw output at bench/ft.json" in v.why
    _write(tmp_path, {"stl:a": _figures(1.0, 1.0, 1.0)})
    v = gate.verdict(tmp_path)
    assert not v.holds and "no survival figures for stl:b" in v.why
    (tmp_path / "bench" / "ft.json").write_text("{not json")
    assert "unreadable" in gate.verdict(tmp_path).why


@pytest.mark.parametrize("raw, field", [
    ({"holds": True, "evidence": "typed"}, "typed 'holds'"),
    (dict(GATE, min_survival=1.5), "min_survival"),
    (dict(GATE, min_survival=True), "min_survival"),
    (dict(GATE, rewards=[]), "rewards"),
    (dict(GATE, rewards="stl:a"), "rewards"),
    (dict(GATE, measured="/abs/path.json"), "measured"),
    (dict(GATE, colour="red"), "unknown field"),
    ("yes", "expected a mapping"),
])
def test_bad_gates_are_typed_errors_naming_the_gate_and_field(raw, field):
    doc = {"gates": {"my-gate": raw}, "jobs": [{"setting": "mg", "method": "h", "reward": "heuristic"}]}
    with pytest.raises(CampaignError, match=f"gate 'my-gate'.*{field}"):
        parse_plan(doc)


def test_a_job_is_blocked_exactly_while_its_gate_does_not_hold(tmp_path):
    doc = {"gates": {"g": GATE}, "jobs": [{"setting": "mg", "method": "h", "reward": "stl:a", "needs": ["gate:g"]}]}
    plan = parse_plan(doc)
    assert unmet_needs(plan.jobs[0], plan, tmp_path) == ("gate:g",)
    _write(tmp_path, {"stl:a": _figures(1.0, 1.0, 1.0), "stl:b": _figures(1.0, 1.0, 1.0)})
    assert unmet_needs(plan.jobs[0], plan, tmp_path) == ()


def test_the_committed_plan_reads_its_gates_from_committed_raw_outputs():
    plan = load_plan(REPO / "results" / "plan.yaml")
    for gate in plan.gates.values():
        assert gate.measured.startswith("results/bench/"), gate
        v = gate.verdict(REPO)
        # a gate either holds from its file or says what is missing or short; never silently
        assert v.why and (v.holds or "not all" in v.why or "no raw output" in v.why), (gate.name, v)
