"""Parser, printer and typed errors."""

from __future__ import annotations

import pytest
from hypothesis import given, settings

from specloco.stl import SpecSyntaxError, WindowError, ast, format_formula, parse_formula
from specloco.stl.errors import SpecError

from .strategies import any_formula

X_LE_1 = ast.Compare((ast.Var("x"), ast.Num(1.0)), ("<=",))


@pytest.mark.parametrize(
    "text",
    [
        "G[0,H](x <= 1)", "G_[0,H](x <= 1)", "G_{[0,H]}(x <= 1)", "G_{0,H}(x <= 1)", "G[0:H](x <= 1)",
        "always[0,H](x <= 1)", "historically[0,H](x <= 1)", "ALWAYS [0, H] (x <= 1)", "□[0,H](x <= 1)",
        "G(x <= 1)", "G[0,H] x <= 1", "((G[0,H](((x)) <= (1))))", "G[0,H](x ≤ 1)", "alw[0,H](x<=1)",
    ],
)
def test_always_spellings(text):
    assert parse_formula(text) == ast.Always(0, "H", X_LE_1)


@pytest.mark.parametrize("text", ["F[0,H](x <= 1)", "eventually[0,H](x<=1)", "once[0,H](x<=1)", "◇[0,H](x<=1)"])
def test_eventually_spellings(text):
    assert parse_formula(text) == ast.Eventually(0, "H", X_LE_1)


@pytest.mark.parametrize(
    "text, kind",
    [
        ("x <= 1 and y >= 2", ast.And), ("x <= 1 & y >= 2", ast.And), ("x <= 1 && y >= 2", ast.And),
        ("x <= 1 ∧ y >= 2", ast.And), ("x <= 1 AND y >= 2", ast.And), ("x <= 1 or y >= 2", ast.Or),
        ("x <= 1 | y >= 2", ast.Or), ("x <= 1 || y >= 2", ast.Or), ("x <= 1 ∨ y >= 2", ast.Or),
        ("x <= 1 -> y >= 2", ast.Implies), ("x <= 1 => y >= 2", ast.Implies), ("x <= 1 ⇒ y >= 2", ast.Implies),
        ("x <= 1 implies y >= 2", ast.Implies), ("not x <= 1", ast.Not), ("!(x <= 1)", ast.Not),
        ("¬(x <= 1)", ast.Not), ("~ x <= 1", ast.Not),
    ],
)
def test_boolean_spellings(text, kind):
    assert isinstance(parse_formula(text), kind)


def test_precedence_and_structure():
    f = parse_formula("a <= 1 or b <= 2 and not c <= 3 -> G[0,5](d >= 0)")
    assert isinstance(f, ast.Implies)
    assert isinstance(f.left, ast.Or) and isinstance(f.left.operands[1], ast.And)
    assert isinstance(f.left.operands[1].operands[1], ast.Not)
    # implication is right-associative
    g = parse_formula("a <= 1 -> b <= 1 -> c <= 1")
    assert isinstance(g.right, ast.Implies)
    # arithmetic: * binds tighter than -, unary minus tighter than *
    e = parse_formula("-a * 2 - b / c <= min(x, y, z)").terms[0]
    assert e == ast.BinOp("-", ast.BinOp("*", ast.Neg(ast.Var("a")), ast.Num(2.0)), ast.BinOp("/", ast.Var("b"), ast.Var("c")))


def test_nested_temporal_and_chained_predicates():
    f = parse_formula("G[0,H](F[0,h](c_fl >= 0.5))")
    assert f == ast.Always(0, "H", ast.Eventually(0, "h", ast.Compare((ast.Var("c_fl"), ast.Num(0.5)), (">=",))))
    g = parse_formula("p_min <= duty_factor <= p_max")
    assert g.ops == ("<=", "<=") and [t.name for t in g.terms] == ["p_min", "duty_factor", "p_max"]


def test_identifiers_that_look_like_operators_stay_identifiers():
    f = parse_formula("G_max + F_z + order + android + notable <= H")
    assert ast.variables_in(f) == {"G_max", "F_z", "order", "android", "notable", "H"}


@settings(max_examples=200, deadline=None)
@given(any_formula())
def test_print_parse_round_trip(formula):
    text = format_formula(formula)
    assert parse_formula(text) == formula, text


def test_canonical_text():
    f = parse_formula("always_[0, H] ( |vx| placeholder )".replace("|vx| placeholder", "abs(vx-vx_cmd)<=eps ∧ ¬(roll>r)"))
    assert format_formula(f) == "G[0,H](abs(vx - vx_cmd) <= eps and not (roll > r))"


# At least 15 malformed or hostile inputs: each gives a typed error with a position where one exists.
MALFORMED = [
    ("(x <= 1", SpecSyntaxError, "expected ')'"),
    ("x <= 1)", SpecSyntaxError, "unexpected ')'"),
    ("x <=> 1", SpecSyntaxError, "unexpected"),
    ("x ~= 1", SpecSyntaxError, "unexpected"),
    ("G[](x <= 1)", SpecSyntaxError, "unexpected ']'"),
    ("G[5,2](x <= 1)", WindowError, "empty"),
    ("G[0.5,2](x <= 1)", WindowError, "integer"),
    ("G[-1,2](x <= 1)", SpecSyntaxError, "unexpected '-'"),
    ("x <= 1 ☃ y", SpecSyntaxError, "unexpected character '☃'"),
    ("\x00\x01 garbage", SpecSyntaxError, "unexpected character"),
    ("x + 1", SpecSyntaxError, "is an expression, not a formula"),
    ("x <= 1 and y", SpecSyntaxError, "needs a formula"),
    ("abs(x <= 1) <= 2", SpecSyntaxError, "needs an arithmetic expression"),
    ("x == 1", SpecSyntaxError, "no useful robustness"),
    ("x <= y >= z", SpecSyntaxError, "one way"),
    ("sqrt(x) <= 1", SpecSyntaxError, "unknown function 'sqrt'"),
    ("max(x) <= 1", SpecSyntaxError, "at least 2"),
    ("x <= 1 and", SpecSyntaxError, "ends too early"),
    ("", SpecSyntaxError, "empty formula"),
    ("(" * 5000 + "x <= 1" + ")" * 5000, SpecSyntaxError, "nests deeper"),
    ("x <= 1 and " * 100_000 + "x <= 1", SpecSyntaxError, "too long"),
    ("G[0,H]", SpecSyntaxError, "ends too early"),
]


@pytest.mark.parametrize("text, error, fragment", MALFORMED, ids=[m[2] + str(i) for i, m in enumerate(MALFORMED)])
def test_malformed_inputs_give_typed_errors(text, error, fragment):
    with pytest.raises(error) as info:
        parse_formula(text)
    assert isinstance(info.value, SpecError)
    assert fragment in str(info.value)
    if "too long" not in fragment and "empty formula" not in fragment:
        assert "line 1, column" in str(info.value) and "^" in str(info.value)


def test_caret_points_at_the_bad_token():
    with pytest.raises(SpecSyntaxError) as info:
        parse_formula("G[0,H](roll <= r and and pitch <= p)")
    err = info.value
    assert (err.line, err.column) == (1, 22)
    snippet, caret = str(err).splitlines()[1:]
    assert snippet.strip().startswith("G[0,H]") and caret.index("^") == snippet.index("and and") + 4


def test_multiline_positions():
    with pytest.raises(SpecSyntaxError) as info:
        parse_formula("G[0,H](\n  roll <= r and\n  pitch <=)")
    assert info.value.line == 3


@given(any_formula())
def test_map_children_rebuilds_every_node_type(formula):
    # Identity: a rebuilt tree equals the original; renaming every variable through map_children
    # reaches each Var exactly where walk() finds one.
    def same(node):
        return ast.map_children(node, same)

    def upper(node):
        return ast.Var(node.name.upper()) if isinstance(node, ast.Var) else ast.map_children(node, upper)

    assert same(formula) == formula
    renamed = upper(formula)
    assert sorted(n.name for n in ast.walk(renamed) if isinstance(n, ast.Var)) == sorted(
        n.name.upper() for n in ast.walk(formula) if isinstance(n, ast.Var))


def test_map_children_rejects_a_foreign_object():
    with pytest.raises(TypeError, match="not an STL AST node"):
        ast.map_children("x <= 1", lambda n: n)
