"""AST -> canonical formula text. ``parse_formula(format_formula(f)) == f`` for every parsed ``f``."""

from __future__ import annotations

from specloco.stl import ast

# Precedence levels; a child is parenthesised when its level is below what its parent requires.
_IMPLIES, _OR, _AND, _UNARY, _CMP = 1, 2, 3, 4, 5
_SUM, _PRODUCT, _SIGNED, _ATOM = 1, 2, 3, 4


def _num(value: float) -> str:
    if value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(float(value))


def _bound(b: ast.Bound) -> str:
    return str(b)


def _expr_level(e: ast.Expr) -> int:
    if isinstance(e, ast.BinOp):
        return _SUM if e.op in "+-" else _PRODUCT
    if isinstance(e, ast.Neg) or (isinstance(e, ast.Num) and e.value < 0):
        return _SIGNED
    return _ATOM


def _expr_text(e: ast.Expr) -> str:
    if isinstance(e, ast.Num):
        return _num(e.value)
    if isinstance(e, ast.Var):
        return e.name
    if isinstance(e, ast.Neg):
        return "-" + _child(e.operand, _ATOM)
    if isinstance(e, ast.Call):
        return f"{e.fn}({', '.join(_child(a, _SUM) for a in e.args)})"
    if isinstance(e, ast.BinOp):
        level = _expr_level(e)
        return f"{_child(e.left, level)} {e.op} {_child(e.right, level + 1)}"
    raise TypeError(f"not an expression: {e!r}")


def _level(f: ast.Formula) -> int:
    if isinstance(f, ast.Implies):
        return _IMPLIES
    if isinstance(f, ast.Or):
        return _OR
    if isinstance(f, ast.And):
        return _AND
    if isinstance(f, (ast.Not, ast.Always, ast.Eventually)):
        return _UNARY
    return _CMP


def _formula_text(f: ast.Formula) -> str:
    if isinstance(f, ast.Compare):
        parts = [_child(f.terms[0], _SUM)]
        for op, term in zip(f.ops, f.terms[1:]):
            parts += [op, _child(term, _SUM)]
        return " ".join(parts)
    if isinstance(f, ast.Not):
        return f"not {_child(f.operand, _CMP + 1)}"
    if isinstance(f, (ast.Always, ast.Eventually)):
        op = "G" if isinstance(f, ast.Always) else "F"
        return f"{op}[{_bound(f.lo)},{_bound(f.hi)}]({_formula_text(f.operand)})"
    if isinstance(f, ast.And):
        return " and ".join(_child(o, _AND + 1) for o in f.operands)
    if isinstance(f, ast.Or):
        return " or ".join(_child(o, _OR + 1) for o in f.operands)
    if isinstance(f, ast.Implies):
        return f"{_child(f.left, _IMPLIES + 1)} -> {_child(f.right, _IMPLIES)}"
    raise TypeError(f"not a formula: {f!r}")


def _child(node: ast.Node, need: int) -> str:
    """``node``'s text, parenthesised when its level is below ``need`` (expressions and formulas each
    on their own scale: an expression's level is compared only with expression levels)."""
    if isinstance(node, ast.EXPR_TYPES):
        text, level = _expr_text(node), _expr_level(node)
    else:
        text, level = _formula_text(node), _level(node)
    return f"({text})" if level < need else text


def format_node(node: ast.Node) -> str:
    """Canonical text of any AST node (expression or formula)."""
    if isinstance(node, ast.EXPR_TYPES):
        return _expr_text(node)
    return _formula_text(node)


def format_formula(formula: ast.Formula) -> str:
    """Canonical text of a formula: ``G[a,b](...)``, ``and``/``or``/``not``/``->``, minimal parentheses."""
    return _formula_text(formula)
