"""Hypothesis strategies for formulas and traces (shared by the STL tests)."""

from __future__ import annotations

from hypothesis import strategies as st

from specloco.stl import ast

SIGNALS = ("x", "y", "z")


def numbers(min_value=-3.0, max_value=3.0):
    return st.floats(min_value, max_value, allow_nan=False, allow_infinity=False, allow_subnormal=False).map(
        lambda v: round(float(v), 3)
    )


@st.composite
def linear_predicates(draw) -> ast.Compare:
    """Predicates RTAMT can also evaluate: c1*s1 (+ s2) op c, abs(s) op c, and chained ranges."""
    s1, s2 = draw(st.sampled_from(SIGNALS)), draw(st.sampled_from(SIGNALS))
    kind = draw(st.sampled_from(["single", "scaled", "sum", "abs", "range"]))
    if kind == "single":
        lhs: ast.Expr = ast.Var(s1)
    elif kind == "scaled":
        lhs = ast.BinOp("*", ast.Num(abs(draw(numbers(0.1, 2.0))) or 0.5), ast.Var(s1))
    elif kind == "sum":
        lhs = ast.BinOp(draw(st.sampled_from("+-")), ast.Var(s1), ast.Var(s2))
    else:
        lhs = ast.Call("abs", (ast.Var(s1),)) if kind == "abs" else ast.Var(s1)
    c = ast.Num(draw(numbers()))
    if kind == "range":
        lo = draw(numbers(-3.0, 0.0))
        return ast.Compare((ast.Num(lo), lhs, ast.Num(lo + draw(numbers(0.0, 3.0)))), ("<=", "<="))
    op = draw(st.sampled_from(["<=", ">=", "<", ">"]))
    return ast.Compare((lhs, c), (op,))


@st.composite
def formulas(draw, depth: int, max_window: int = 50, predicates=linear_predicates) -> ast.Formula:
    """A random formula of exactly ``depth`` levels of operators (1 = a bare predicate)."""
    if depth <= 1:
        return draw(predicates())
    op = draw(st.sampled_from(["not", "and", "or", "implies", "G", "F", "G", "F"]))
    child = draw(formulas(depth - 1, max_window, predicates))
    if op == "not":
        return ast.Not(child)
    if op in ("G", "F"):
        lo = draw(st.integers(0, 5))
        hi = draw(st.integers(lo, max_window))
        return (ast.Always if op == "G" else ast.Eventually)(lo, hi, child)
    other = draw(formulas(draw(st.integers(1, depth - 1)), max_window, predicates))
    pair = draw(st.permutations([child, other]))
    if op == "and":
        return ast.And(tuple(pair))
    if op == "or":
        return ast.Or(tuple(pair))
    return ast.Implies(pair[0], pair[1])


@st.composite
def any_expr(draw, depth: int = 3) -> ast.Expr:
    """Arbitrary arithmetic expressions (for printer round trips)."""
    if depth <= 0 or draw(st.booleans()):
        if draw(st.booleans()):
            return ast.Num(draw(numbers(-100.0, 100.0)))
        return ast.Var(draw(st.sampled_from(["vx", "eps", "G_max", "F_z", "h1"])))
    kind = draw(st.sampled_from(["neg", "bin", "abs", "min", "max"]))
    if kind == "neg":
        inner = draw(any_expr(depth - 1))
        if isinstance(inner, ast.Num) and inner.value >= 0:
            inner = ast.Var("vx")
        return ast.Neg(inner)
    if kind == "bin":
        return ast.BinOp(draw(st.sampled_from("+-*/")), draw(any_expr(depth - 1)), draw(any_expr(depth - 1)))
    if kind == "abs":
        return ast.Call("abs", (draw(any_expr(depth - 1)),))
    n = draw(st.integers(2, 3))
    return ast.Call(kind, tuple(draw(any_expr(depth - 1)) for _ in range(n)))


@st.composite
def any_predicate(draw) -> ast.Compare:
    n = draw(st.integers(2, 3))
    direction = draw(st.sampled_from([("<=", "<"), (">=", ">")]))
    ops = tuple(draw(st.sampled_from(direction)) for _ in range(n - 1))
    return ast.Compare(tuple(draw(any_expr()) for _ in range(n)), ops)


@st.composite
def any_formula(draw, depth: int = 4) -> ast.Formula:
    """Arbitrary formulas including nested and/or, symbolic windows and n-ary operands."""
    if depth <= 1:
        return draw(any_predicate())
    op = draw(st.sampled_from(["not", "and", "or", "implies", "G", "F", "leaf"]))
    if op == "leaf":
        return draw(any_predicate())
    sub = any_formula(depth - 1)
    if op == "not":
        return ast.Not(draw(sub))
    if op in ("G", "F"):
        lo = draw(st.one_of(st.integers(0, 5), st.just("h")))
        hi = draw(st.one_of(st.integers(5, 40), st.just("H")))
        return (ast.Always if op == "G" else ast.Eventually)(lo, hi, draw(sub))
    if op == "implies":
        return ast.Implies(draw(sub), draw(sub))
    operands = tuple(draw(sub) for _ in range(draw(st.integers(2, 3))))
    return ast.And(operands) if op == "and" else ast.Or(operands)
