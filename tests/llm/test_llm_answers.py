"""Answer shapes (issue 28, item 2): JSON in Markdown fences with prose, flat spec lists with
id/category/regime/signals/parameters, YAML, plain lists of formulas with regime labels; field names
through one documented table. No JAX here."""

from __future__ import annotations

import json

import pytest

from specloco.llm.answers import decode_answer, latex_safe_json
from specloco.llm.errors import ImportFormatError
from specloco.llm.fields import FIELDS, fields_table_markdown
from specloco.llm.importers import import_llm_output
from specloco.llm.regimes import read_regimes, split_tag


def _formulas(result):
    return {s.name: (s.mode, s.group, s.formula) for s in result.spec_set.specs}


def _why(result):
    return {p.name: p.reason for p in result.report.unmapped}


FLAT = [
    {"id": "S1", "category": "safety", "regime": "all", "stl": "G[0,H](base_height >= h_min)",
     "parameters": {"h_min": "lowest trunk height [m/s]"}},
    {"id": "S2", "category": "tracking", "regime": ["trot", "bound"], "formula": "G[0,H](vx_error <= eps_vx)"},
    {"id": "S3", "category": "gait", "regime": ["walking_trot", "trot", "bound"], "stl": "G(p_flight <= pf_max)"},
    {"id": "S4", "category": "pattern", "regime": "walking-trot, trot", "stl": "G(p_3plus >= p3_min)"},
    {"id": "S5", "category": "pattern", "regime": ["trot", "gallop"], "stl": "G(p_diag2 >= pd_min)"},
    {"id": "S6", "category": "safety", "regime": "every regime", "stl": "G(tilt <= tilt_max)"},
]


def test_a_flat_spec_list_with_regime_lists():
    r = import_llm_output(json.dumps(FLAT), "mg")
    assert _formulas(r) == {
        "s1": (None, "safety", "G[0,H](base_height >= h_min)"),
        "s2_trot": ("trot", "tracking", "G[0,H](vx_error <= eps_vx)"),
        "s2_bound": ("bound", "tracking", "G[0,H](vx_error <= eps_vx)"),
        "s3": (None, "pattern", "G[0,H](p_flight <= pf_max)"),  # every regime named: one shared spec
        "s4_walking_trot": ("walking_trot", "pattern", "G[0,H](p_3plus >= p3_min)"),
        "s4_trot": ("trot", "pattern", "G[0,H](p_3plus >= p3_min)"),
        "s6": (None, "safety", "G[0,H](tilt <= tilt_max)"),
    }
    why = _why(r)["s5"]
    assert "'gallop'" in why and "item 2" in why and "[4].regime" in why  # the text and where it was given
    # the parameter's description is not a definition (it has a '/'): h_min stays a parameter
    assert "h_min" in r.spec_set.spec("s1").params


def test_regime_lists_in_the_gait_agnostic_setting_are_gait_specific():
    r = import_llm_output(json.dumps(FLAT), "ga")
    why = _why(r)
    assert "gait-agnostic" in why["s2"] and "s1" in _formulas(r) and "s3" in _formulas(r)


@pytest.mark.parametrize(("value", "modes", "problem"), [
    ("trot", ("trot",), None), ("walk-like", ("walking_trot",), None), ("all", None, None),
    ("all regimes", None, None), (["trot", "bound"], ("trot", "bound"), None), ("trot, bound", ("trot", "bound"), None),
    (["walking_trot", "trot", "bound"], None, None), ("wt", ("walking_trot",), None), ("gallop", None, "gallop"),
    (["bound", "pace"], None, "item 2"), (3, None, "3"),
])
def test_read_regimes(value, modes, problem):
    got = read_regimes(value)
    assert got.modes == modes
    assert (got.problem is None) == (problem is None) and (problem is None or problem in got.problem)


@pytest.mark.parametrize(("name", "base", "regime"), [
    ("eps_vx_wt", "eps_vx", "walking_trot"), ("delta_sync_trot", "delta_sync", "trot"), ("eps_bd", "eps", "bound"),
    ("eps_walking_trot", "eps", "walking_trot"), ("eps_gallop", "eps", None),
])
def test_regime_tags_end_a_name(name, base, regime):
    tag = split_tag(name)
    assert tag is not None and tag.base == base and tag.regime == regime
    assert split_tag("df_walk_min") is None and split_tag("trot") is None and split_tag("eps_t") is None


YAML_ANSWER = """Here is my answer in YAML.

```yaml
specs:
  - id: roll_ok
    category: safety
    regime: all
    stl: '\\square_{[0,H]} ( |\\phi| \\le \\phi_{\\max} )'
  - id: vx_track
    category: tracking
    regime: [walking_trot, trot, bound]
    stl: always[0,H](abs(vx - vx_cmd) <= eps_vx)
  - id: flight
    category: gait
    regime: trot and bound
    stl: G(p_flight <= p_fl_max)
```
"""


def test_a_yaml_answer_in_a_fence():
    r = import_llm_output(YAML_ANSWER, "mg")
    assert _formulas(r) == {
        "roll_ok": (None, "safety", "G[0,H](abs(roll) <= phi_max)"),
        "vx_track": (None, "tracking", "G[0,H](vx_error <= eps_vx)"),
        "flight_trot": ("trot", "pattern", "G[0,H](p_flight <= p_fl_max)"),
        "flight_bound": ("bound", "pattern", "G[0,H](p_flight <= p_fl_max)"),
    }
    assert "YAML" in r.report.to_markdown().splitlines()[4]


def test_a_whole_yaml_file(tmp_path):
    path = tmp_path / "answer.yaml"
    path.write_text("safety_specification:\n  predicates:\n    - name: roll\n      symbolic_form: Roll <= r_max\n")
    r = import_llm_output(path, "ga")
    assert _formulas(r) == {"roll": (None, "safety", "G[0,H](abs(roll) <= r_max)")}
    assert r.report.answer_notes == ("answer read as YAML",)


LIST_ANSWER = r"""Here are STL specifications for the three gait regimes.

## Shared (all regimes)

1. **Torque limit**: $\square_{[0,H]}\left(\bigwedge_{j=1}^{12} |\tau_j| \le \tau^{\max}\right)$ — below the peak.
2. Upright: $\Box (\lvert\phi\rvert \le \phi_{\max} \wedge \lvert\theta\rvert \le \theta_{\max})$
3. (all regimes) Forward tracking: `G[0,H](|v_x - v_x^{cmd}| <= eps_vx)`

## Walking-trot (0 ≤ v ≤ 0.7 m/s)

4. Three feet down: $\square_{[0,H]}(p_{3+} \ge p_{3}^{\min})$
5. (trot, bound) Diagonal sync: $\square(e_{\mathrm{diag}} \le e^{\max})$
6. Flight: $\lozenge_{[0,H]} (p_{\mathrm{flight}} \ge p^{\min}_{f})$ (regime: gallop)
7. Swing: G(swing_clearance >= c_min)

Note that all thresholds are fitted later.
"""


def test_a_numbered_list_of_formulas_with_regime_labels():
    r = import_llm_output(LIST_ANSWER, "mg")
    got = _formulas(r)
    assert got == {
        "torque_limit": (None, "safety", "G[0,H](abs(joint_torque) <= tau_max)"),
        "upright_1": (None, "safety", "G[0,H](abs(roll) <= phi_max)"),
        "upright_2": (None, "safety", "G[0,H](abs(pitch) <= theta_max)"),
        "forward_tracking": (None, "tracking", "G[0,H](vx_error <= eps_vx)"),
        "three_feet_down": ("walking_trot", "pattern", "G[0,H](p_3plus >= p_3_min)"),
        "diagonal_sync_trot": ("trot", "pattern", "G[0,H](diag_sync_error <= e_max)"),
        "diagonal_sync_bound": ("bound", "pattern", "G[0,H](diag_sync_error <= e_max)"),
        "swing": ("walking_trot", "safety", "G[0,H](swing_clearance >= c_min)"),
    }
    why = _why(r)
    assert "'gallop'" in why["flight"] and "line 13" in why["flight"]
    rows = {p.name: p for p in r.report.predicates}
    assert rows["torque_limit"].source == "formula_list.line 5.formula"
    assert r.report.answer_notes[0] == "answer read as a list of formulas (7 items)"


def test_latex_with_single_backslashes_in_json():
    # invalid JSON escapes (\s, \l) and valid ones that would turn \tau into a TAB and \frac into a form feed
    text = '{"specs": [{"name": "a", "formula": "\\square(\\tau_j \\le \\frac{1}{2})"}]}'.replace("\\\\", "\\")
    assert "\\square" in text and "\\\\" not in text
    with pytest.raises(ValueError):
        json.loads(text)
    assert json.loads(latex_safe_json(text))["specs"][0]["formula"] == "\\square(\\tau_j \\le \\frac{1}{2})"
    r = import_llm_output("Answer:\n```json\n" + text + "\n```\n", "ga")
    assert _formulas(r) == {"a": (None, "safety", "G[0,H](max_abs_torque <= 1 / 2)")}
    assert any("LaTeX backslashes" in n for n in r.report.answer_notes)
    # "\u2227" (∧) and "\n" stay JSON escapes
    assert json.loads(latex_safe_json('["a \\u2227 b\\n"]')) == ["a ∧ b\n"]


def test_text_that_no_shape_reads_is_a_typed_error(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("I cannot help with that.")
    with pytest.raises(ImportFormatError, match="not JSON, YAML or a list of formulas"):
        import_llm_output(bad, "mg")
    got = decode_answer('{"hello": 1}', has_specs=lambda d: False)
    assert got.data == {"hello": 1} and got.shape == "json"


def test_the_field_table_is_the_one_the_importer_reads():
    from specloco.llm.importers import formats

    assert formats._NAME_KEYS == FIELDS["name"][0] and formats._MODE_KEYS == FIELDS["regime"][0]
    assert formats._FORM_KEYS[:11] == ("symbolic_form", "form", "expression", "predicate", "condition", "constraint",
                                       "stl", "formula", "stl_formula", "symbolic", "inequality")  # the paper's first
    table = fields_table_markdown()
    for role, (names, _what) in FIELDS.items():
        assert role in table and all(f"`{n}`" in table for n in names)


def test_the_notation_docs_hold_the_tables_the_code_reads():
    """docs/llm-notations.md carries the field, LaTeX and notation tables as the code renders them."""
    from pathlib import Path

    from specloco.llm.latex import notation_table_markdown as latex_table
    from specloco.llm.notation import notation_table_markdown as names_table

    docs = Path(__file__).resolve().parents[2] / "docs"
    text = (docs / "llm-notations.md").read_text()
    for table in (fields_table_markdown(), latex_table(), names_table()):
        assert table in text
    assert "(llm-notations.md)" in (docs / "spec-language.md").read_text()
