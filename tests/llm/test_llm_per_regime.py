"""Per-regime parameters from the answer (issue 28, item 3): a parameter tagged with a regime (``^{wt}``,
``_trot``) becomes that regime's value of one spec's parameter, or a regime-specific spec; reported
either way. No JAX here."""

from __future__ import annotations

import json

import pytest

from specloco.catalog import signal_names
from specloco.llm.importers import import_llm_output, write_import
from specloco.stl import load_spec_set, validate_spec_set

TAGGED = {"specs": [
    {"id": "vx_track_wt", "category": "tracking", "regime": "walking_trot",
     "stl": "\\square_{[0,H]}(|v_x - v_x^{cmd}| \\le \\epsilon_{v}^{wt})"},
    {"id": "vx_track_tr", "category": "tracking", "regime": "trot",
     "stl": "\\square_{[0,H]}(|v_x - v_x^{cmd}| \\le \\epsilon_{v}^{tr})"},
    {"id": "vx_track_bd", "category": "tracking", "regime": "bound",
     "stl": "\\square_{[0,H]}(|v_x - v_x^{cmd}| \\le \\epsilon_{v}^{\\mathrm{bound}})"},
    {"id": "sync", "category": "gait", "regime": "all",
     "stl": "\\square(e_{diag} \\le \\delta_{\\mathrm{sync}}^{\\mathrm{trot}})"},
    {"id": "flight_a", "category": "gait", "stl": "G(p_flight <= pf_max_walk)"},
    {"id": "flight_b", "category": "gait", "stl": "G(p_flight <= pf_max_trot)"},
    {"id": "wrong_regime", "category": "gait", "regime": "trot", "stl": "G(p_flight >= pf^{bd})"},
    {"id": "two_regimes", "category": "gait", "stl": "G(p_flight >= pf_trot or p_3plus >= p3_walk)"},
    {"id": "foreign", "category": "gait", "stl": "\\square(p_{flight} \\ge p^{gallop})"},
    {"id": "height", "category": "safety", "regime": "all", "stl": "G(base_height >= h_min)",
     "parameters": {"h_min": {"walking_trot": 0.2, "trot": 0.22, "bound": 0.25}}},
    {"id": "roll", "category": "safety", "stl": "G(abs(roll) <= r_max)",
     "parameters": ["r_max^{wt}", "r_max^{tr}", "r_max^{bd} = 0.3"]},
]}


@pytest.fixture(scope="module")
def mg():
    return import_llm_output(TAGGED, "mg")


def _rows(result):
    return {p.name: p for p in result.report.predicates}


def test_a_family_tagged_for_every_regime_is_one_spec_fitted_per_regime(mg):
    spec = mg.spec_set.spec("vx_track")
    assert spec.mode is None and spec.formula == "G[0,H](vx_error <= eps_v)" and set(spec.params) == {"eps_v"}
    assert spec.params["eps_v"].provenance == {
        "per_regime_in_answer": {"walking_trot": "eps_v_wt", "trot": "eps_v_tr", "bound": "eps_v_bound"}}
    rows = _rows(mg)
    assert any("one value per regime" in n and "eps_v_wt (walking_trot)" in n for n in rows["vx_track"].notes)
    assert rows["vx_track_tr"].status == rows["vx_track_bd"].status == "duplicate"
    assert "vx_track" in rows["vx_track_tr"].reason and "trot" in rows["vx_track_tr"].reason


def test_a_tag_makes_a_shared_spec_regime_specific(mg):
    sync = mg.spec_set.spec("sync")
    assert sync.mode == "trot" and sync.formula == "G[0,H](diag_sync_error <= delta_sync_trot)"
    assert any("tagged trot: the spec applies in trot" in n for n in _rows(mg)["sync"].notes)
    # tags of some regimes only: regime-specific specs, as written
    a, b = mg.spec_set.spec("flight_a"), mg.spec_set.spec("flight_b")
    assert (a.mode, b.mode) == ("walking_trot", "trot") and "pf_max_walk" in a.params
    assert any("not every regime" in n for n in _rows(mg)["flight_a"].notes)


def test_bad_tags_give_the_reason_with_the_text_and_position(mg):
    why = {p.name: p.reason for p in mg.report.unmapped}
    assert set(why) == {"wrong_regime", "two_regimes", "foreign"}
    assert "tagged bound" in why["wrong_regime"] and "position 19 in 'G(p_flight >= pf^{bd})'" in why["wrong_regime"]
    assert "the spec is for trot" in why["wrong_regime"]
    assert "several regimes" in why["two_regimes"]
    assert "'gallop' at position 27" in why["foreign"] and "not one of walking_trot, trot, bound" in why["foreign"]


def test_a_parameter_given_per_regime_in_the_parameters_field(mg):
    height = mg.spec_set.spec("height")
    assert height.mode is None and height.params["h_min"].value is None  # fitted, not taken from the answer
    assert height.params["h_min"].provenance["answer_values"] == {"walking_trot": 0.2, "trot": 0.22, "bound": 0.25}
    notes = _rows(mg)["roll"].notes
    assert any("r_max^{wt}, r_max^{tr}, r_max^{bd}" in n and "one value per regime" in n for n in notes)


def test_the_gait_agnostic_import_has_one_value(tmp_path):
    ga = import_llm_output(TAGGED, "ga")
    assert ga.spec_set.spec("vx_track").formula == "G[0,H](vx_error <= eps_v)"
    assert any("fits one value" in n for n in _rows(ga)["vx_track"].notes)
    assert "gait-agnostic" in _rows(ga)["sync"].reason  # tagged trot: gait-specific


def test_the_imported_set_with_provenance_saves_loads_and_validates(mg, tmp_path):
    yaml_path, md, js = write_import(mg, tmp_path / "tagged.yaml")
    loaded = load_spec_set(yaml_path)
    validate_spec_set(loaded, signal_names())
    assert loaded.spec("vx_track").params["eps_v"].provenance["per_regime_in_answer"]["bound"] == "eps_v_bound"
    assert "one value per regime" in md.read_text() and json.loads(js.read_text())["counts"]["duplicate"] == 2


def test_names_with_a_regime_word_inside_are_not_tags():
    """The recorded GPT-5.5 answer's df_walk_min, df_trot_min, df_bound_min stay three regime-specific specs."""
    data = {"gait_templates": [
        {"gait_family": fam, "gait_specification": {"predicates": [
            {"predicate_name": f"df_{g}", "symbolic_form": f"df_{g}_min <= Duty_factor <= df_{g}_max"}]}}
        for fam, g in (("walk-like", "walk"), ("trot-like", "trot"), ("bound-like", "bound"))]}
    r = import_llm_output(data, "mg")
    assert sorted((s.mode, s.formula) for s in r.spec_set.specs) == [
        ("bound", "G[0,H](df_bound_min <= duty_factor <= df_bound_max)"),
        ("trot", "G[0,H](df_trot_min <= duty_factor <= df_trot_max)"),
        ("walking_trot", "G[0,H](df_walk_min <= duty_factor <= df_walk_max)"),
    ]
