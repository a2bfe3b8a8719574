"""Normalisation of formula trees (which may hold :class:`PredRef` leaves): walking them, simplifying
mapped expressions back to registry signals, and splitting a group formula into one unit per conjunct.
"""

from __future__ import annotations

from collections.abc import Collection
from typing import Any

from specloco.catalog import NONNEGATIVE
from specloco.llm.lenient import PredRef
from specloco.stl import ast, format_node


def walk(node):
    """Pre-order walk of an STL AST that may contain :class:`PredRef` leaves."""
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        if not isinstance(n, PredRef):
            stack.extend(reversed(ast.children(n)))


def var_names(node) -> set[str]:
    """Every variable name in the node."""
    return {n.name for n in walk(node) if isinstance(n, ast.Var)}


def node_text(node) -> str:
    """A node as text for the report: a predicate name, or the formula as read."""
    if isinstance(node, PredRef):
        return node.name
    try:
        return format_node(node)
    except TypeError:  # a PredRef deeper inside: the printer knows only STL nodes
        return type(node).__name__


def has_signal(node, signals: Collection[str]) -> bool:
    return any(n in signals for n in var_names(node))


def simplify(node):
    """abs(abs(x)) → abs(x); abs of a never-negative signal → the signal; |vx - vx_cmd| → vx_error (and vy, wz); max(|roll|, |pitch|) → tilt; the
    sum of the four foot contacts → contact_count."""
    if not isinstance(node, (ast.Call, ast.BinOp, ast.Neg)):
        return node
    node = ast.map_children(node, simplify)
    if isinstance(node, ast.Call):
        args = node.args
        if node.fn == "abs" and isinstance(args[0], ast.Call) and args[0].fn == "abs":
            return args[0]
        if node.fn == "abs" and isinstance(args[0], ast.Var) and args[0].name in NONNEGATIVE:
            return args[0]
        if node.fn == "abs" and isinstance(args[0], ast.BinOp) and args[0].op == "-":
            a, b = args[0].left, args[0].right
            if isinstance(a, ast.Var) and isinstance(b, ast.Var):
                for s in ("vx", "vy", "wz"):
                    if {a.name, b.name} == {s, f"{s}_cmd"}:
                        return ast.Var(f"{s}_error")
        if node.fn == "max" and len(args) == 2:
            names = {a.args[0].name for a in args if isinstance(a, ast.Call) and a.fn == "abs" and isinstance(a.args[0], ast.Var)}
            if names == {"roll", "pitch"}:
                return ast.Var("tilt")
    if isinstance(node, ast.BinOp):
        leaves = _sum_leaves(node)
        if leaves is not None and sorted(leaves) == ["contact_fl", "contact_fr", "contact_hl", "contact_hr"]:
            return ast.Var("contact_count")
    return node


def _sum_leaves(node) -> list[str] | None:
    if isinstance(node, ast.Var):
        return [node.name]
    if isinstance(node, ast.BinOp) and node.op == "+":
        a, b = _sum_leaves(node.left), _sum_leaves(node.right)
        return a + b if a is not None and b is not None else None
    return None


def has_temporal(node) -> bool:
    """True if a temporal operator occurs anywhere in the node."""
    return any(isinstance(n, (ast.Always, ast.Eventually)) for n in walk(node))


def split_units(node) -> list[tuple[type | None, Any, Any, Any]]:
    """Split a group formula into conjunct units ``(temporal type, lo, hi, atom)``. ``G`` distributes
    over ``and`` whatever the conjuncts hold: ``G(a ∧ F(b))`` is ``G(a) ∧ G(F(b))``, whose second unit
    keeps its inner ``F``."""
    if isinstance(node, ast.And):
        out = []
        for o in node.operands:
            out += split_units(o)
        return out
    if isinstance(node, (ast.Always,)) and isinstance(node.operand, ast.And):
        return [(ast.Always, node.lo, node.hi, o) for o in node.operand.operands]
    if isinstance(node, (ast.Always, ast.Eventually)) and not has_temporal(node.operand):
        return [(type(node), node.lo, node.hi, node.operand)]
    return [(None, None, None, node)]


def orig_key(node) -> str | None:
    """The canonical text of a node as the model wrote it (before mapping); ``None`` with a PredRef inside."""
    if any(isinstance(n, PredRef) for n in walk(node)):
        return None
    return format_node(node)


def strip_temporal(node):
    """The node without its outer temporal operators (those with no temporal operator inside)."""
    while isinstance(node, (ast.Always, ast.Eventually)) and not has_temporal(node.operand):
        node = node.operand
    return node
