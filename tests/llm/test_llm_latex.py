"""LaTeX STL (issue 28, item 1): the LaTeX front end on top of the lenient reader, notation names, the
paper's Greek letters, and signals described in words. No JAX here."""

from __future__ import annotations

import pytest

from specloco.catalog import signal_names
from specloco.llm.importers import import_llm_output
from specloco.llm.latex import LatexError, looks_like_latex, to_plain
from specloco.llm.lenient import LenientParseError, parse_lenient
from specloco.llm.notation import match_description
from specloco.stl import format_formula

# what the model wrote -> the canonical formula it reads as (before names are mapped to signals)
READS = [
    (r"\square_{[0,H]} \left( |v_x - v_x^{\mathrm{cmd}}| \leq \epsilon_{v} \right)", "G[0,H](abs(v_x - v_x_cmd) <= eps_v)"),
    (r"\Box_{[0,H]} (a \le b)", "G[0,H](a <= b)"),
    (r"\mathbf{G}_{[0,H]} (a \geq b)", "G[0,H](a >= b)"),
    (r"\lozenge_{[0,H]} (a \ge b)", "F[0,H](a >= b)"),
    (r"\Diamond_{[0,H]} (a \ge b)", "F[0,H](a >= b)"),
    (r"\mathbf{F}_{[0,H]} (a \ge b)", "F[0,H](a >= b)"),
    (r"\square (a \le b \wedge c \le d)", "G[0,H](a <= b and c <= d)"),
    (r"\square (a \le b \land c \le d)", "G[0,H](a <= b and c <= d)"),
    (r"\square (a \le b \vee c \le d)", "G[0,H](a <= b or c <= d)"),
    (r"\square (a \le b \lor c \le d)", "G[0,H](a <= b or c <= d)"),
    (r"\square (\neg (a \le b))", "G[0,H](not (a <= b))"),
    (r"\square (\lnot (a \le b))", "G[0,H](not (a <= b))"),
    (r"\square (a \le b \rightarrow c \le d)", "G[0,H](a <= b -> c <= d)"),
    (r"\square (a \le b \Rightarrow c \le d)", "G[0,H](a <= b -> c <= d)"),
    (r"\square (\lvert a \rvert \le b)", "G[0,H](abs(a) <= b)"),
    (r"\square \left( \left| a - b \right| \le c \right)", "G[0,H](abs(a - b) <= c)"),
    (r"\square_{[t-H,t]} (a \le b)", "G[0,H](a <= b)"),
    (r"\mathbf{G}_{\mathcal{W}} (a \le b)", "G[0,H](a <= b)"),
    (r"\mathbf{G}_{\mathcal{W}_t} \mu \le c", "G[0,H](mu <= c)"),
    (r"$\square_{[0,H]}(\psi \le \tau^{\max})$", "G[0,H](psi <= tau_max)"),
    (r"\square (\dot{q}_j \le v^{\mathrm{ref}}_{y} + h_{\text{body}})", "G[0,H](q_dot_j <= v_y_ref + h_body)"),
    (r"\square (x \le \delta_{\mathrm{sync}}^{\mathrm{trot}})", "G[0,H](x <= delta_sync_trot)"),
    (r"\square (x \le \delta^{\mathrm{trot}}_{\mathrm{sync}})", "G[0,H](x <= delta_sync_trot)"),  # a tag goes last
    (r"\mathbf{G}_{\mathcal{W}} \left( \bigwedge_{j=1}^{12} |\tau_j| \leq \tau^{\max} \right)",
     "G[0,H](abs(tau_j) <= tau_max)"),
    (r"\square \left( \bigvee_{i \in \{FL, FR\}} c_{i} \ge 1 \right)", "G[0,H](c_FL >= 1 or c_FR >= 1)"),
    (r"\square \left( \bigwedge_{i \in \{FL, FR\}} (c_{i} \ge 1) \right)", "G[0,H](c_FL >= 1 and c_FR >= 1)"),
    (r"\square (\frac{|v_x - v_x^{cmd}|}{v_0} \le \epsilon)", "G[0,H](abs(v_x - v_x_cmd) / v_0 <= eps)"),
    (r"\varphi_{\tau} = \mathbf{G}_{[0,H]} (a \le b)", "G[0,H](a <= b)"),  # the formula's own name
    (r"\[ \square_{[0,H]} \, (a \;\le\; b) \]", "G[0,H](a <= b)"),
    (r"\square_{[0,H]} (F_z \ge f_{\min})", "G[0,H](F_z >= f_min)"),  # F_z is a name, not eventually
    (r"\square (x^2 \le c)", "G[0,H](x * x <= c)"),
    # plain spellings inside LaTeX text
    (r"$G[0,H](x <= y \wedge z >= 1)$", "G[0,H](x <= y and z >= 1)"),
    (r"$\square_[0,H](x <= 1 -> y >= 2)$", "G[0,H](x <= 1 -> y >= 2)"),
    (r"G_[0,H](a <= b /\ c >= d \/ e <= f)", "G[0,H](a <= b and c >= d or e <= f)"),
    (r"\square(a/\lambda <= 1)", "G[0,H](a / lambda <= 1)"),
]


@pytest.mark.parametrize(("latex", "canonical"), READS, ids=[r[0][:40] for r in READS])
def test_latex_reads_as_the_canonical_formula(latex, canonical):
    parsed = parse_lenient(latex)
    assert format_formula(parsed.node) == canonical
    assert any(n.startswith("LaTeX") for n in parsed.notes), parsed.notes


def test_each_rewrite_is_noted():
    notes = parse_lenient(r"\mathbf{G}_{\mathcal{W}} \left( \bigwedge_{j=1}^{12} |\tau_j| \leq \tau^{\max} \right)").notes
    text = "; ".join(notes)
    for part in (r"\mathbf{G}_{\mathcal{W}} → G[0,H]", r"\bigwedge_{j=1}^{12}", "every component", r"\tau^{\max} → tau_max",
                 r"\leq → <=", r"\left( … \right) → ( … )", "trailing window"):
        assert part in text, (part, notes)


def test_plain_text_does_not_pass_through_the_latex_front_end():
    assert not looks_like_latex("G_[0,H](Roll <= theta_max ∧ |v_x - v_x^{cmd}| <= eps)")
    assert not any(n.startswith("LaTeX") for n in parse_lenient("G_[0,H](Roll <= theta_max)").notes)


@pytest.mark.parametrize(("latex", "why", "fragment", "position"), [
    (r"\square ( \foo{x} \le 1 )", "unknown LaTeX macro", r"\foo", 11),
    (r"\square \left( x \le 1 ", r"unbalanced \left(", r"\left(", 9),
    (r"\square ( x \le 1 \right) )", r"unbalanced \right", r"\right)", 19),
    (r"\square ( \lvert x \le 1 )", r"unbalanced \lvert", r"\lvert", 11),
    (r"\square { x \le 1", "unbalanced '{'", "{", 9),
    (r"\square \left( \bigvee_{j=1}^{4} c_j \ge 1 \right)", "not expressible", r"\bigvee", 16),
    (r"\square ( \forall j : x_j \le 1 )", "not expressible", r"\forall", 11),
    (r"\square ( x_{t-1} \le 1 )", "not a name", "_{t-1}", 12),
])
def test_bad_latex_names_the_text_and_position(latex, why, fragment, position):
    with pytest.raises(LatexError) as info:
        to_plain(latex)
    err = info.value
    assert why in str(err) and err.fragment == fragment and err.position == position
    assert latex[position - 1:].startswith(fragment)
    with pytest.raises(LenientParseError, match="position"):
        parse_lenient(latex)


def test_a_json_escape_accident_is_read_back():
    # "\tau" and "\frac" in a JSON string the model did not escape: a TAB and a form feed
    rw = to_plain("\\square(\tau_j \\le \frac{a}{b})")
    assert rw.text.replace(" ", "") == "G[0,H](tau_j<=((a)/(b)))"
    assert any("JSON escape" in n for n in rw.notes)


@pytest.mark.parametrize(("description", "signal"), [
    ("trunk height above ground [m]", "base_height"),
    ("height of the centre of mass above the floor", "com_height"),
    ("commanded forward velocity [m/s]", "vx_cmd"),
    ("roll angle of the torso [rad]", "roll"),
    ("joint torques [Nm]", "joint_torque"),
    ("number of feet in contact with the ground", "contact_count"),
    ("yaw rate of the base [rad/s]", "wz"),
    ("fraction of the window with no foot in contact", "p_flight"),
    ("share of steps with a diagonal pair in contact", "p_diag2"),
    ("normal force on the front-left foot [N]", "foot_force_fl"),
    ("height of each foot above the floor [m]", "foot_height"),
    ("tilt of the torso [rad]", "tilt"),
])
def test_signals_described_in_words_match_the_registry(description, signal):
    match = match_description("s", description, signal_names())
    assert match.signal == signal, match.text


@pytest.mark.parametrize(("description", "why"), [
    ("energy per meter", "energy efficiency"),
    ("heading angle [rad]", "headings"),
    ("the thing", "matches no registry signal"),
    ("height [m]", "does not name one registry signal"),
])
def test_descriptions_that_name_no_one_signal_say_why(description, why):
    match = match_description("s", description, signal_names())
    assert match.signal is None and why in match.text and description in match.text


def test_a_latex_markdown_answer_imports_every_spec_or_says_why():
    """The issue's repro: a Markdown reply, a fenced JSON block, STL in LaTeX; before, every formula
    failed at its first backslash."""
    answer = r"""Sure, here are the specifications (thresholds symbolic).

```json
{"specs": [
 {"name": "torque_limit", "group": "safety", "mode": null,
  "formula": "\\mathbf{G}_{\\mathcal{W}} \\left( \\bigwedge_{j=1}^{12} |\\tau_j| \\leq \\tau^{\\max} \\right)"},
 {"name": "roll_limit", "group": "safety", "mode": null, "formula": "\\mathbf{G}_{\\mathcal{W}} \\left( |\\phi| \\leq \\phi_{\\max} \\right)"},
 {"name": "height", "group": "safety", "mode": null,
  "formula": "$\\square_{[0,H]} \\left( h_{\\text{tr}} \\geq h_{\\min} \\right)$",
  "signals": {"h_{\\text{tr}}": "trunk height above ground [m]"}},
 {"name": "yaw_tracking", "group": "tracking", "mode": null,
  "formula": "\\Box ( \\lvert \\dot{\\psi} - \\dot{\\psi}^{\\mathrm{cmd}} \\rvert \\le \\epsilon_{\\psi} )"},
 {"name": "bad_macro", "group": "safety", "mode": null, "formula": "\\square ( \\foo{x} \\le 1 )"},
 {"name": "bad_left", "group": "safety", "mode": null, "formula": "\\square \\left( h \\le 1 "}
]}
```
Hope this helps."""
    r = import_llm_output(answer, "mg")
    got = {s.name: s.formula for s in r.spec_set.specs}
    assert got == {
        "torque_limit": "G[0,H](abs(joint_torque) <= tau_max)",
        "roll_limit": "G[0,H](abs(roll) <= phi_max)",
        "height": "G[0,H](base_height >= h_min)",
        "yaw_tracking": "G[0,H](wz_error <= eps_psi)",
    }
    why = {p.name: p.reason for p in r.report.unmapped}
    assert r"'\foo' at position 11" in why["bad_macro_formula"]
    assert r"unbalanced \left(" in why["bad_left_formula"] and "position 9" in why["bad_left_formula"]
    md = r.report.to_markdown()
    assert r"LaTeX \mathbf{G}_{\mathcal{W}} → G[0,H]" in md and "matched by its description" in md
    assert "the paper's φ: the torso's roll" in md and r"\dot{\psi}" in md  # the spec as written, not as rewritten


def test_latex_front_end_never_crashes_on_garbage():
    """Any mix of LaTeX tokens: a formula, or a typed error naming a position; never another exception."""
    pytest.importorskip("hypothesis")
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from specloco.stl import ast

    pieces = st.sampled_from([
        r"\square", r"\Box", r"\lozenge", r"\mathbf{G}", r"\mathbf{F}", "_{[0,H]}", "_{\\mathcal{W}}", r"\left(",
        r"\right)", r"\left|", r"\right|", r"\lvert", r"\rvert", r"\le", r"\geq", r"\wedge", r"\vee", r"\neg",
        r"\rightarrow", r"\tau", r"\phi", "^{\\max}", "_{\\min}", "_j", "^{wt}", r"\bigwedge_{j=1}^{12}",
        r"\bigvee_{i \in \{FL, FR\}}", r"\frac{a}{b}", r"\dot{q}", r"\text{body}", "$", "{", "}", "(", ")", "|",
        "x", "v_x", "0.5", " ", r"\foo", r"\max_j", "^2", "_", "^", r"\,", "\t", "\f", "<=", ">=", "G[0,H]",
        "G_[0,H]", "/\\", "\\/", "[", "]", "->",
    ])

    @settings(max_examples=300, deadline=None)
    @given(st.lists(pieces, max_size=25).map("".join))
    def run(s):
        try:
            parsed = parse_lenient(s)
        except LenientParseError as err:
            assert str(err)
            return
        assert isinstance(parsed.node, (*ast.FORMULA_TYPES, *ast.EXPR_TYPES))

    run()


def test_a_temporal_letter_before_a_power_is_a_typed_error():
    # found by the fuzz above: 'F' read as a name, then '0.5^2' expanded into a bracket after it
    with pytest.raises(LenientParseError, match="used as a formula"):
        parse_lenient("\\mathbf{F}\f0.5^2$")
    with pytest.raises(LenientParseError):
        parse_lenient("F 0.5 ^2")
