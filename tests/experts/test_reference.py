"""The one actor reference syntax (collect, evaluate, run): parsing, canonical text, errors, and the
setting a run directory records."""

from __future__ import annotations

import pytest
import yaml

from specloco.experts import ActorRef, ExpertError, parse_actor_ref, reference_setting


def test_each_syntax_parses_and_prints_canonically(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    cases = {
        "scripted": ActorRef("scripted"),
        "expert:scripted": ActorRef("scripted"),
        "scripted:bound": ActorRef("scripted", gait="bound"),
        f"policy:{run}": ActorRef("policy", run_dir=str(run)),
        str(run): ActorRef("policy", run_dir=str(run)),
        "oracle": ActorRef("oracle", experts=(("walking_trot", "scripted"), ("trot", "scripted"),
                                              ("bound", "scripted"))),
        f"oracle:trot={run}": ActorRef("oracle", experts=(("walking_trot", "scripted"), ("trot", str(run)),
                                                          ("bound", "scripted"))),
    }
    for text, ref in cases.items():
        assert parse_actor_ref(text) == ref, text
    assert [str(parse_actor_ref(t)) for t in cases] == [
        "scripted", "scripted", "scripted:bound", f"policy:{run}", f"policy:{run}", "oracle", f"oracle:trot={run}"]
    for text in cases:  # the canonical text names the same actor
        assert parse_actor_ref(str(parse_actor_ref(text))) == parse_actor_ref(text)


@pytest.mark.parametrize("text, match", [
    ("ppo", "unknown expert 'ppo'"),
    ("/no/such/run", "not a directory"),
    ("expert:nope", "unknown expert 'nope'"),
    ("scripted:gallop", "unknown gait 'gallop'"),
    ("policy:", "needs a training run directory"),
    ("oracle:gallop=scripted", "unknown regime 'gallop'"),
    ("oracle:trot", "REGIME=scripted"),
    ("oracle:trot=scripted,trot=scripted", "given twice"),
])
def test_bad_references_raise_expert_error(text, match):
    with pytest.raises(ExpertError, match=match):
        parse_actor_ref(text)


def test_reference_setting_reads_the_first_policy_run(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.yaml").write_text(yaml.safe_dump({"train": {"setting": "gait_agnostic"}}))
    assert reference_setting(["scripted", "oracle", f"policy:{run}"]) == "ga"
    assert reference_setting(["scripted", f"policy:{tmp_path / 'missing'}"]) is None
