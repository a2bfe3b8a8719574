"""The command-relative tracking errors (vx_rel_error, vy_rel_error, wz_rel_error) in the LLM layer:
the names models write for them, the importer's mapping, the prompts and the reward-code context."""

from __future__ import annotations

from pathlib import Path

import pytest

from specloco.catalog import SIGNALS, VX_REL_FLOOR
from specloco.llm.aliases import alias_table_markdown, lookup_alias
from specloco.llm.importers import import_llm_output
from specloco.llm.prompts import reward_prompt, spec_prompt

REL = ("vx_rel_error", "vy_rel_error", "wz_rel_error")
SHARED = Path(__file__).resolve().parents[2] / ".." / "shared" / "reference" / "llm-outputs"
needs_shared = pytest.mark.skipif(not SHARED.is_dir(), reason="../shared (paper reference outputs) not present")


@pytest.mark.parametrize(("name", "expr", "kind"), [
    ("normalized_vx_error", "vx_rel_error", "exact"),
    ("Normalised_VX_Error", "vx_rel_error", "exact"),
    ("vx_err_rel", "vx_rel_error", "exact"),
    ("e_vx_rel", "vx_rel_error", "exact"),
    ("vxRelError", "vx_rel_error", "exact"),
    ("relative forward velocity error", "vx_rel_error", "exact"),
    ("forward velocity error relative to the command", "vx_rel_error", "exact"),  # by the word rule
    ("relErrVy", "vy_rel_error", "exact"),
    ("lateral velocity error relative to the command", "vy_rel_error", "exact"),
    ("normalizedYawRateError", "wz_rel_error", "exact"),
    ("yaw rate error relative to the command", "wz_rel_error", "exact"),
    ("wz_error_normalised", "wz_rel_error", "exact"),
    # no axis named: the forward one, as the paper's code normalised only the forward error
    ("normalised velocity error", "vx_rel_error", "approximate"),
    ("relative velocity error", "vx_rel_error", "approximate"),
    ("velocity error relative to the command", "vx_rel_error", "approximate"),
    ("Relative_Tracking_Error", "vx_rel_error", "approximate"),
    ("command-relative velocity error", "vx_rel_error", "approximate"),  # by the word rule
])
def test_relative_error_names_map_to_the_relative_signals(name, expr, kind):
    alias = lookup_alias(name)
    assert alias is not None, name
    assert (alias.expr, alias.kind) == (expr, kind)
    if kind == "approximate":
        assert "forward" in alias.note and "vy_rel_error" in alias.note and "wz_rel_error" in alias.note


@pytest.mark.parametrize(("name", "expr"), [
    ("velocity_tracking_error", "vel_error_norm"),  # names no normalisation: the planar absolute error
    ("vel_err_x", "vx_error"),
    ("e_vy", "vy_error"),
    ("yawRateErr", "wz_error"),
    ("relative_error", None),  # no velocity word: could be any error
    ("err_relative_x", None),  # a plain axis word needs a velocity word (x may be a position)
    ("vx_error_norm", None),  # "norm" is not read as "normalised"
])
def test_absolute_and_ambiguous_names_are_unchanged(name, expr):
    alias = lookup_alias(name)
    assert (alias.expr if alias else None) == expr


def test_importer_maps_relative_names_forms_and_declared_fields():
    data = {"rules": {"predicates": [
        {"name": "a", "symbolic_form": "normalized_vx_error <= eps_a"},
        {"name": "b", "symbolic_form": "vy_err_rel ≤ ε_b"},
        {"name": "c", "symbolic_form": "Relative_velocity_error <= eps_c"},
        # a short symbol whose declared signal field says what it is
        {"name": "d", "symbolic_form": "trk <= eps_d", "signal": "yaw rate error relative to the command"},
        # the relative error written out: arithmetic over registry signals, kept as written
        {"name": "e", "symbolic_form": "|vx - vx_cmd| / max(|vx_cmd|, 0.1) <= eps_e"},
        # the field names both errors; the reason says which one
        {"name": "f", "symbolic_form": "e_f <= tol_f", "signal": "vx_error, vx_rel_error",
         "symbolic_parameters": ["tol_f"], "reason": "error normalised by the commanded speed"},
    ]}}
    r = import_llm_output(data, "ga")
    specs = {s.name: s for s in r.spec_set.specs}
    assert {n: s.formula for n, s in specs.items()} == {
        "a": "G[0,H](vx_rel_error <= eps_a)",
        "b": "G[0,H](vy_rel_error <= eps_b)",
        "c": "G[0,H](vx_rel_error <= eps_c)",
        "d": "G[0,H](wz_rel_error <= eps_d)",
        "e": "G[0,H](vx_error / max(abs(vx_cmd), 0.1) <= eps_e)",
        "f": "G[0,H](vx_rel_error <= tol_f)",
    }
    assert all(s.group == "tracking" for s in specs.values())
    status = {p.name: p.status for p in r.report.predicates}
    assert status == {"a": "mapped", "b": "mapped", "c": "approximate", "d": "mapped", "e": "mapped", "f": "mapped"}


def test_relative_error_name_beside_absolute_form_is_not_silently_relative():
    # |vx - vx_cmd| is the absolute error whatever the field says, unless the reason names the relative one
    data = {"rules": {"predicates": [
        {"name": "g", "symbolic_form": "|vx - vx_cmd| <= eps_g", "signal": "vx_rel_error", "reason": "track vx"},
    ]}}
    r = import_llm_output(data, "ga")
    assert r.spec_set.specs[0].formula == "G[0,H](vx_error <= eps_g)"


@pytest.mark.parametrize("setting", ["ga", "mg"])
def test_prompts_list_the_relative_signals_with_their_descriptions(setting):
    specs = "\n".join(m["content"] for m in spec_prompt(setting).messages)
    reward = "\n".join(m["content"] for m in reward_prompt(setting).messages)
    for name in REL:
        desc = SIGNALS[name].description
        assert f"\n{name} | 1 | scalar | step | {desc}\n" in specs
        assert f"\nctx.{name} | 1 | scalar | {desc}\n" in reward
    assert f"max(|vx_cmd|, {VX_REL_FLOOR:g} m/s)" in specs  # the floor is stated where the model reads it


def test_reward_code_context_and_alias_docs_carry_the_relative_signals():
    from specloco.rewards.code_check import context_fields
    from specloco.rewards.code_trial import sample_contexts

    fields = dict(context_fields())
    sample = sample_contexts(batch=4)
    table = alias_table_markdown()
    for name in REL:
        assert fields[name] == ()
        assert sample[name].shape == (4,) and (sample[name] >= 0).all()
        assert f"`{name}`" in table


@needs_shared
@pytest.mark.parametrize(("file", "setting"), [
    ("gpt55_gait_agnostic.json", "ga"), ("gpt55_multi_gait.json", "mg"), ("qwen36_multi_gait.json", "mg"),
])
def test_the_recorded_paper_answers_name_no_relative_error(file, setting):
    """The recorded answers ask for absolute errors (e_vx = |v_x - v_x_cmd|) or a bare
    ``Velocity_tracking_error``; the importer keeps them absolute (the paper's code normalised the
    latter, but the answer does not say so), so the bundled imports do not change."""
    r = import_llm_output(SHARED / file, setting)
    assert not any(n in s.formula for s in r.spec_set.specs for n in REL)
