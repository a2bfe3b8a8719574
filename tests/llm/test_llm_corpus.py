"""Our own corpus of answer styles (issue 28, item 4): answers we wrote in different notations and
shapes (tests/llm/corpus/, MG and GA), each with its expected import; and property tests: every formula
of every answer either imports or is listed with a reason, never a traceback, never silently dropped.
No JAX here."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from specloco.catalog import SIGNALS, signal_names
from specloco.llm.errors import ImportFormatError
from specloco.llm.importers import STATUSES, import_llm_output
from specloco.llm.importers.formats import collect_groups, load_source
from specloco.stl import format_formula, parse_formula, validate_spec_set

CORPUS = Path(__file__).resolve().parent / "corpus"
ANSWERS = sorted(p for p in CORPUS.iterdir() if not p.name.endswith(".expected.yaml") and p.name != "README.md")


def _expected(answer: Path) -> dict:
    return yaml.safe_load((CORPUS / (answer.name.split(".")[0] + ".expected.yaml")).read_text())


def test_the_corpus_has_six_or_more_answers_in_both_settings_and_several_shapes():
    assert len(ANSWERS) >= 6
    settings = {_expected(a)["setting"] for a in ANSWERS}
    shapes = {a.suffix for a in ANSWERS}
    assert settings == {"ga", "mg"} and {".md", ".json", ".yaml"} <= shapes
    assert all((CORPUS / (a.name.split(".")[0] + ".expected.yaml")).is_file() for a in ANSWERS)


@pytest.mark.parametrize("answer", ANSWERS, ids=[a.name for a in ANSWERS])
def test_each_answer_imports_as_expected(answer):
    want = _expected(answer)
    r = import_llm_output(answer, want["setting"])
    got_specs = {s.name: {"group": s.group, "mode": s.mode, "formula": s.formula, "params": sorted(s.params)}
                 for s in (r.spec_set.specs if r.spec_set else ())}
    assert got_specs == want["specs"]
    why = {p.name: p.reason for p in r.report.unmapped}
    assert set(why) == set(want["unmapped"]), r.report.to_markdown()
    for name, parts in want["unmapped"].items():
        for part in parts:
            assert part in why[name], (name, part, why[name])
    dups = {p.name: p.reason for p in r.report.predicates if p.status == "duplicate"}
    assert dups == want["duplicates"]
    assert list(r.report.answer_notes) == want["answer_notes"]
    if r.spec_set is not None:
        validate_spec_set(r.spec_set, signal_names())


def test_every_latex_formula_lists_its_rewrites():
    for answer in ANSWERS:
        r = import_llm_output(answer, _expected(answer)["setting"])
        for p in r.report.predicates:
            if p.status in ("mapped", "approximate") and "\\" in p.original:
                assert any(n.startswith("LaTeX") for n in p.notes), (answer.name, p.name)


# -- accounting: nothing is silently dropped -----------------------------------------------------------


def _accounted(source, setting: str) -> None:
    """Import ``source`` and check that every predicate and every formula of the answer has a report row,
    that every row has a status and (unless imported) a reason, and that every imported row is a spec."""
    try:
        r = import_llm_output(source, setting)
    except ImportFormatError as err:
        assert str(err)  # a typed error with its message: the whole answer is unreadable, nothing imported
        return
    data = load_source(source)[0]
    groups = collect_groups(data)[0]
    sources = [p.source for p in r.report.predicates]
    for g in groups:
        for pred in g.preds:
            assert any(s == pred.path for s in sources), f"predicate {pred.path} has no report row"
        if g.formula is not None and not g.preds:
            assert any(s == g.formula_path for s in sources), f"formula {g.formula_path} has no report row"
    specs = {s.name: s for s in (r.spec_set.specs if r.spec_set else ())}
    imported = [p for p in r.report.predicates if p.status in ("mapped", "approximate")]
    assert sorted(p.spec for p in imported) == sorted(specs)
    for p in r.report.predicates:
        assert p.status in STATUSES
        if p.status in ("unmapped", "duplicate"):
            assert p.reason and p.reason.strip(), p
        else:
            assert specs[p.spec].formula == p.formula
            assert format_formula(parse_formula(p.formula)) == p.formula
    r.report.to_markdown()


@pytest.mark.parametrize("answer", ANSWERS, ids=[a.name for a in ANSWERS])
def test_every_formula_of_the_corpus_is_accounted_for(answer):
    _accounted(answer, _expected(answer)["setting"])


def test_mutated_corpus_answers_never_crash_and_drop_nothing():
    """Each answer of the corpus with random damage (an unknown macro, a lost \\right), a foreign gait, a
    deleted or doubled character): an import with every formula accounted for, or a typed error."""
    pytest.importorskip("hypothesis")
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    texts = [(a.read_text(), _expected(a)["setting"]) for a in ANSWERS]
    edits = st.sampled_from(["macro", "right", "gallop", "delete", "double", "brace", "dollar"])

    @settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(st.integers(0, len(texts) - 1), st.lists(st.tuples(edits, st.integers(0, 10_000)), min_size=1, max_size=3))
    def run(which, damage):
        text, setting = texts[which]
        for kind, at in damage:
            text = _damage(text, kind, at)
        _accounted(text if "\n" in text else text + "\n", setting)

    run()


def _damage(text: str, kind: str, at: int) -> str:
    if kind == "right":
        hits = [m.start() for m in re.finditer(r"\\right", text)]
        return text if not hits else text[:hits[at % len(hits)]] + text[hits[at % len(hits)] + 6:]
    if kind == "gallop":
        hits = [m.start() for m in re.finditer(r"walking_trot|trot|bound", text)]
        if not hits:
            return text
        k = hits[at % len(hits)]
        word = re.match(r"walking_trot|trot|bound", text[k:]).group()
        return text[:k] + "gallop" + text[k + len(word):]
    k = at % (len(text) + 1)
    if kind == "macro":
        return text[:k] + "\\zork" + text[k:]
    if kind == "delete":
        return text[:k] + text[k + 1:]
    if kind == "double":
        return text[:k] + text[k:k + 1] * 2 + text[k + 1:]
    if kind == "brace":
        return text[:k] + "{" + text[k:]
    return text[:k] + "$" + text[k:]


# -- generated answers: every spec imports as expected or is listed with its reason ---------------------

_SIGNALS = [  # (registry signal, plain spellings, LaTeX spellings)
    ("base_height", ["base_height", "z_base", "Base_height"], [r"z_{\mathrm{base}}", r"h_{\text{base}}"]),
    ("p_flight", ["p_flight", "P_flight"], [r"p_{\mathrm{flight}}"]),
    ("duty_factor", ["duty_factor", "Duty_factor"], [r"\mathrm{duty\_factor}"]),
    ("swing_clearance", ["swing_clearance", "foot_clearance"], [r"\text{swing\_clearance}"]),
    ("contact_count", ["contact_count", "n_contacts"], [r"n_c", r"n_{\mathrm{contact}}"]),
    ("vx_error", ["vx_error", "|v_x - v_x_cmd|", "e_vx"],
     [r"\left| v_x - v_x^{\mathrm{cmd}} \right|", r"\lvert v_x - v_x^{cmd} \rvert"]),
    ("com_height", ["com_height", "z_com"], [r"z_{\mathrm{com}}"]),
]
_OPS = {"<=": (["<=", "≤"], [r"\le", r"\leq"]), ">=": ([">=", "≥"], [r"\ge", r"\geq"])}
_TEMPORAL = {  # notation -> [(kind, template)]
    "plain": [("G", "G[0,H]({b})"), ("G", "G_[0,H]({b})"), ("G", "always[0,H]({b})"), ("F", "F[0,H]({b})"),
              ("F", "eventually[0,H]({b})")],
    "unicode": [("G", "□_[0,H]({b})"), ("F", "◇_[0,H]({b})")],
    "latex": [("G", r"\square_{[0,H]} \left( {b} \right)"), ("G", r"\mathbf{G}_{\mathcal{W}} \left( {b} \right)"),
              ("G", r"\Box ({b})"), ("F", r"\lozenge_{[0,H]} ({b})"), ("F", r"\Diamond_{[0,H]} \left( {b} \right)"),
              ("F", r"\mathbf{F}_{[0,H]} ({b})")],
}
_SHAPES = ["json", "json-list", "markdown-json", "yaml", "list"]


def _spec_strategy(st, setting: str):
    regimes = [None, "all"] if setting == "ga" else [None, "all", "walking_trot", "trot", "bound", ["trot", "bound"],
                                                      ["walking_trot", "trot"]]
    return st.fixed_dictionaries({
        "signal": st.integers(0, len(_SIGNALS) - 1), "spelling": st.integers(0, 5), "op": st.sampled_from(["<=", ">="]),
        "notation": st.sampled_from(["plain", "unicode", "latex"]), "temporal": st.integers(0, 9),
        "regime": st.sampled_from(regimes), "category": st.sampled_from([None, "safety", "tracking", "gait", "pattern"]),
        "damage": st.sampled_from([None, None, None, "macro", "unbalanced", "gallop"]),
    })


def _write(k: int, s: dict) -> tuple[dict, dict]:
    """One generated spec as the answer writes it, and what its import must be."""
    signal, plain, latex = _SIGNALS[s["signal"]]
    notation = s["notation"]
    names = latex if notation == "latex" else plain
    name = names[s["spelling"] % len(names)]
    ops = _OPS[s["op"]][1 if notation == "latex" else 0]
    op = ops[s["spelling"] % len(ops)]
    kind, template = _TEMPORAL[notation][s["temporal"] % len(_TEMPORAL[notation])]
    threshold = f"lim{k}"
    damage = s["damage"]
    if damage == "macro" and notation != "latex":
        damage = None
    if damage == "unbalanced" and r"\right" not in template:
        damage = None
    zork = "\\zork " if damage == "macro" else ""
    body = f"{name} {op} {zork}{threshold}"
    formula = template.replace("{b}", body)
    if damage == "unbalanced":
        formula = formula.replace(r"\right)", "")
    regime = "gallop" if damage == "gallop" else s["regime"]
    written = {"name": f"spec_{k}", "formula": formula}
    if regime is not None:
        written["regime"] = regime
    if s["category"] is not None:
        written["category"] = s["category"]
    return written, {"signal": signal, "kind": kind, "op": s["op"], "threshold": threshold, "damage": damage,
                     "regime": regime, "category": s["category"], "formula": formula}


def _answer(shape: str, specs: list[dict]) -> str:
    if shape == "json":
        return json.dumps({"specs": specs}, ensure_ascii=False, indent=1)
    if shape == "json-list":
        return json.dumps(specs, ensure_ascii=False, indent=1)
    if shape == "markdown-json":
        return "Here are the specifications.\n\n```json\n" + json.dumps({"specs": specs}, ensure_ascii=False) + "\n```\n"
    if shape == "yaml":
        return yaml.safe_dump({"specs": specs}, allow_unicode=True, sort_keys=False)
    lines = ["The specifications:", ""]
    for i, s in enumerate(specs, 1):
        formula = f"${s['formula']}$" if "\\" in s["formula"] else f"`{s['formula']}`"
        label = ""
        if "regime" in s:
            reg = s["regime"]
            label = f" ({', '.join(reg) if isinstance(reg, list) else reg}{' regimes' if reg == 'all' else ''})"
        lines.append(f"{i}. {s['name']}:{label} {formula}")
    return "\n".join(lines) + "\n"


def _group_of(expect: dict, shape: str) -> str:
    given = expect["category"] if shape != "list" else None
    if given is not None:
        return {"gait": "pattern"}.get(given, given)
    if expect["signal"] == "vx_error":
        return "tracking"
    return "pattern" if SIGNALS[expect["signal"]].kind == "window" else "safety"


@pytest.mark.parametrize("setting", ["mg", "ga"])
def test_generated_answers_import_every_spec_or_say_why(setting):
    pytest.importorskip("hypothesis")
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    @settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(st.sampled_from(_SHAPES), st.lists(_spec_strategy(st, setting), min_size=1, max_size=6))
    def run(shape, drawn):
        pairs = [_write(k, s) for k, s in enumerate(drawn)]
        text = _answer(shape, [w for w, _ in pairs])
        r = import_llm_output(text, setting)
        rows = list(r.report.predicates)
        specs = {s.name: s for s in (r.spec_set.specs if r.spec_set else ())}
        seen: set[int] = set()
        for k, (_w, e) in enumerate(pairs):
            mine = [p for p in rows if re.fullmatch(rf"spec_{k}(_[a-z_]+)?", p.name)]
            seen |= {id(p) for p in mine}
            assert mine, (k, text, r.report.to_markdown())
            reg = e["regime"]
            specific = reg not in (None, "all") and reg != "gallop"
            if e["damage"] is not None:
                assert [p.status for p in mine] == ["unmapped"], r.report.to_markdown()
                why = mine[0].reason
                if e["damage"] == "macro":
                    pos = e["formula"].index("\\zork") + 1
                    assert f"'\\zork' at position {pos}" in why, why
                elif e["damage"] == "unbalanced":
                    assert "unbalanced \\left(" in why, why
                else:
                    assert "'gallop'" in why, why
                continue
            if setting == "ga" and specific:
                assert [p.status for p in mine] == ["unmapped"] and "gait-agnostic" in mine[0].reason
                continue
            modes = [None] if not specific else (reg if isinstance(reg, list) else [reg])
            want = f"{e['kind']}[0,H]({e['signal']} {e['op']} {e['threshold']})"
            assert sorted((p.status, p.mode or None, p.formula) for p in mine) == sorted(
                ("mapped", m, want) for m in modes), r.report.to_markdown()
            for p in mine:
                assert specs[p.spec].group == _group_of(e, shape) and specs[p.spec].mode == p.mode
                if "\\" in e["formula"]:
                    assert any(n.startswith("LaTeX") for n in p.notes)
        assert len(seen) == len(rows), "a report row belongs to no generated spec"

    run()
