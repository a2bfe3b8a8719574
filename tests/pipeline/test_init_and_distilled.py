"""`specloco run --init` labels and the `distilled` method's reference."""

from __future__ import annotations

import json

import pytest

from specloco.experts import reference
from specloco.experts.errors import ExpertError
from specloco.pipeline.config import PipelineError, RunConfig, display_name


def test_fine_tuned_rows_say_what_they_started_from(tmp_path):
    assert display_name("gpt55", "mg", init="distilled") == "GPT-MG (fine-tuned from distilled experts)"
    assert display_name("t2r", "ga", init=str(tmp_path / "my-run")) == \
        "T2R-GA (hand-written stand-in) (fine-tuned from my-run)"
    assert display_name("oracle", "mg", init="distilled") == "Expert Oracle"  # never trained
    assert display_name("distilled", "mg", init="distilled") == "Distilled experts (bundled policy)"
    assert display_name("gpt55", "mg") == "GPT-MG"
    with pytest.raises(PipelineError, match="--init nowhere: use 'distilled' or a run directory"):
        RunConfig(out=str(tmp_path / "r"), init="nowhere")


def test_distilled_reference_parses_and_checks_the_bundle(tmp_path, monkeypatch):
    assert str(reference.parse_actor_ref("distilled")) == "distilled:mg"
    assert str(reference.parse_actor_ref("distilled:gait_agnostic")) == "distilled:ga"
    with pytest.raises(ExpertError, match="unknown setting"):
        reference.parse_actor_ref("distilled:fast")
    monkeypatch.setattr(reference, "DISTILLED_DIR", tmp_path)
    with pytest.raises(ExpertError, match="no distilled policy is bundled for the ga setting"):
        reference.distilled_policy("ga")
    (tmp_path / "mg").mkdir()
    (tmp_path / "mg" / "provenance.json").write_text(json.dumps({"interface_sha256": "0" * 64,
                                                                "command": "specloco distill --setting mg"}))
    with pytest.raises(ExpertError, match="was made for env interface 000000000000.*re-make it with: "
                                          "specloco distill --setting mg"):
        reference.distilled_policy("mg")
