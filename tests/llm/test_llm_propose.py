"""generate → validate → repair against a real local server speaking the chat-completions protocol."""

from __future__ import annotations

import json

import pytest
from llm_testkit import Planned

from specloco.llm.errors import SpecGenerationError
from specloco.llm.propose import ProposeConfig, propose_spec_set, validate_answer, write_proposal

GOOD = {
    "specs": [
        {"name": "roll_limit", "group": "safety", "mode": None, "formula": "G[0,H](abs(roll) <= roll_max)",
         "parameters": [{"name": "roll_max", "meaning": "rad"}], "rationale": "stay upright"},
        {"name": "track_vx", "group": "tracking", "mode": None, "formula": "G[0,H](vx_error <= eps_vx)",
         "parameters": [{"name": "eps_vx", "meaning": "m/s"}], "rationale": "follow the command"},
        {"name": "trot_diag", "group": "pattern", "mode": "trot", "formula": "G[0,H](p_diag2 >= p_diag2_min)",
         "parameters": [{"name": "p_diag2_min", "meaning": "share"}], "rationale": "diagonal support"},
    ],
    "notes": ["fit per regime"],
}
BAD_FORMULA = {
    "specs": [
        {"name": "roll_limit", "group": "safety", "mode": None, "formula": "G[0,H](abs(roll) <= roll_max",
         "parameters": [], "rationale": ""},
        {"name": "height", "group": "safety", "mode": None, "formula": "G[0,H](Base_height >= 0.18)",
         "parameters": [], "rationale": ""},
    ],
    "notes": [],
}


def _run(client, setting="mg", **kw):
    return propose_spec_set(ProposeConfig(setting=setting, **kw), client)


def test_well_formed_answer(client_factory, fake_server, tmp_path):
    fake_server.push(json.dumps(GOOD))
    result = _run(client_factory(), temperature=0.3, seed=7)
    names = [s.name for s in result.spec_set.specs]
    assert names == ["roll_limit", "track_vx", "trot_diag"]
    assert result.spec_set.spec("trot_diag").mode == "trot"
    req = fake_server.chat_requests[0]
    assert req["response_format"]["type"] == "json_schema" and req["seed"] == 7
    meta = result.spec_set.metadata
    assert meta["model"] == "test-model" and len(meta["prompt_sha256"]) == 64 and len(meta["response_sha256"]) == 1
    out, log = write_proposal(result, tmp_path / "gen.yaml")
    from specloco.stl import load_spec_set

    loaded = load_spec_set(out)
    assert [s.name for s in loaded.specs] == names and loaded.metadata["attempt_log"] == log.name
    record = json.loads(log.read_text())
    assert record["attempts"][0]["response"] == json.dumps(GOOD) and record["attempts"][0]["usage"]["total_tokens"] == 18


@pytest.mark.parametrize(
    "wrap",
    [
        lambda s: f"```json\n{s}\n```",
        lambda s: f"Here are the specifications you asked for:\n\n{s}\n\nLet me know if you need more.",
        lambda s: f"<think>the user wants specs {{not json}}</think>\n```\n{s}\n```\nDone.",
    ],
    ids=["fenced", "prose", "think+fence"],
)
def test_tolerant_extraction(client_factory, fake_server, wrap):
    fake_server.push(wrap(json.dumps(GOOD, indent=2)))
    result = _run(client_factory())
    assert len(result.spec_set.specs) == 3 and len(result.attempts) == 1


def test_invalid_formulas_repaired_on_second_attempt(client_factory, fake_server):
    fake_server.push(json.dumps(BAD_FORMULA), json.dumps(GOOD))
    result = _run(client_factory(), max_repairs=2)
    assert len(result.attempts) == 2 and [s.name for s in result.spec_set.specs][:3] == ["roll_limit", "track_vx", "trot_diag"]
    first_errors = " ".join(result.attempts[0].errors)
    assert "does not parse" in first_errors and "column" in first_errors  # the parser's position is passed on
    assert "'Base_height' is not a signal" in first_errors and "base_height" in first_errors
    assert "threshold 0.18 is a number" in first_errors
    # the repair request carries the previous answer and the precise errors
    repair = fake_server.chat_requests[1]["messages"]
    assert repair[-2]["role"] == "assistant" and repair[-2]["content"] == json.dumps(BAD_FORMULA)
    assert "Base_height" in repair[-1]["content"] and repair[-1]["role"] == "user"


def test_never_valid_fails_after_k_attempts(client_factory, fake_server):
    fake_server.default = Planned(content="I cannot produce JSON today.")
    with pytest.raises(SpecGenerationError) as err:
        _run(client_factory(), max_repairs=2)
    assert len(fake_server.chat_requests) == 3
    assert len(err.value.errors) == 3 and all("no JSON object" in e for e in err.value.errors)
    assert "attempt 3" in str(err.value)


def test_partial_validity_keeps_valid_specs_unless_strict(client_factory, fake_server):
    mixed = {"specs": GOOD["specs"][:2] + BAD_FORMULA["specs"][1:], "notes": []}
    fake_server.default = Planned(content=json.dumps(mixed))
    result = _run(client_factory(), max_repairs=1)
    assert [s.name for s in result.spec_set.specs] == ["roll_limit", "track_vx"]
    assert result.dropped == ("sample 0: height",)
    with pytest.raises(SpecGenerationError, match="strict"):
        _run(client_factory(cache=False), max_repairs=0, strict=True)


def test_samples_merge_and_cache_replay(client_factory, fake_server):
    other = {"specs": [GOOD["specs"][1], {"name": "roll_limit", "group": "safety", "mode": None,
                                          "formula": "G[0,H](abs(pitch) <= pitch_max)", "parameters": [],
                                          "rationale": ""}], "notes": []}
    fake_server.push(json.dumps(GOOD), json.dumps(other))
    result = _run(client_factory(), samples=2, temperature=0.8, seed=1)
    names = [s.name for s in result.spec_set.specs]
    assert names == ["roll_limit", "track_vx", "trot_diag", "roll_limit_s1"]  # duplicate formula dropped, name kept unique
    assert [r["seed"] for r in fake_server.chat_requests] == [1, 2]
    fake_server.stop()
    replay = client_factory(offline=True)
    again = _run(replay, samples=2, temperature=0.8, seed=1)
    assert [s.name for s in again.spec_set.specs] == names and all(a.cached for a in again.attempts)
    assert replay.network_calls == 0


def test_validate_answer_rules():
    sig = ("roll", "vx", "vx_cmd", "vx_error", "p_flight")
    ans = {"specs": [
        {"name": "a", "group": "safety", "mode": None, "formula": "G[0,H_safe](abs(roll) <= r_max)"},
        {"name": "b", "group": "safety", "mode": None, "formula": "G[0,20](abs(roll) <= r_max)"},
        {"name": "c", "group": "safety", "mode": None, "formula": "G[0,H](r_min <= r_max)"},
        {"name": "d", "group": "pattern", "mode": None, "formula": "G[0,H](p_flight <= pf_max)"},
        {"name": "e", "group": "gait", "mode": "walk", "formula": "G[0,H](p_flight <= pf_max)"},
        {"name": "f", "group": "tracking", "mode": None, "formula": "G[0,H](e_vx <= eps)"},
    ]}
    specs, errors, _ = validate_answer(json.dumps(ans), "mg", sig)
    text = "\n".join(errors)
    assert "window bound 'H_safe'" in text and "numeric horizon 20" in text
    assert "compares no signal" in text and "pattern spec needs a gait mode" in text
    assert "'e_vx' is not a signal of the table; did you mean vx_error" in text
    assert [s.name for s in specs] == ["e"] and specs[0].mode == "walking_trot" and specs[0].group == "pattern"
    _, errors, _ = validate_answer(json.dumps({"specs": [ans["specs"][4]]}), "ga", sig)
    assert any("no gait modes" in e for e in errors)
