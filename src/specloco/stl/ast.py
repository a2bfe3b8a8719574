"""The formula AST: frozen dataclasses, hashable and comparable by value.

Expressions (real-valued): :class:`Num`, :class:`Var`, :class:`Neg`, :class:`BinOp`, :class:`Call`.
Formulas (robustness-valued): :class:`Compare`, :class:`Not`, :class:`And`, :class:`Or`,
:class:`Implies`, :class:`Always`, :class:`Eventually`.

Temporal operators are past-time trailing windows in control steps: ``Always(lo, hi, phi)`` at step t
ranges over the samples t-hi .. t-lo that exist. A bound is an ``int`` or a symbol (``str``) such as
``"H"`` that is resolved when the formula is compiled.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterator
from typing import Union

Bound = Union[int, str]


@dataclasses.dataclass(frozen=True)
class Num:
    value: float


@dataclasses.dataclass(frozen=True)
class Var:
    name: str


@dataclasses.dataclass(frozen=True)
class Neg:
    operand: "Expr"


@dataclasses.dataclass(frozen=True)
class BinOp:
    op: str  # one of + - * /
    left: "Expr"
    right: "Expr"


@dataclasses.dataclass(frozen=True)
class Call:
    fn: str  # abs, min, max
    args: tuple["Expr", ...]


Expr = Union[Num, Var, Neg, BinOp, Call]


@dataclasses.dataclass(frozen=True)
class Compare:
    """``terms[0] ops[0] terms[1] ops[1] terms[2] ...``; all ops point the same way (<, <= or >, >=)."""

    terms: tuple[Expr, ...]
    ops: tuple[str, ...]


@dataclasses.dataclass(frozen=True)
class Not:
    operand: "Formula"


@dataclasses.dataclass(frozen=True)
class And:
    operands: tuple["Formula", ...]


@dataclasses.dataclass(frozen=True)
class Or:
    operands: tuple["Formula", ...]


@dataclasses.dataclass(frozen=True)
class Implies:
    left: "Formula"
    right: "Formula"


@dataclasses.dataclass(frozen=True)
class Always:
    lo: Bound
    hi: Bound
    operand: "Formula"


@dataclasses.dataclass(frozen=True)
class Eventually:
    lo: Bound
    hi: Bound
    operand: "Formula"


Formula = Union[Compare, Not, And, Or, Implies, Always, Eventually]
Node = Union[Expr, Formula]

EXPR_TYPES = (Num, Var, Neg, BinOp, Call)
FORMULA_TYPES = (Compare, Not, And, Or, Implies, Always, Eventually)
FUNCTIONS = {"abs": (1, 1), "min": (2, None), "max": (2, None)}


def children(node: Node) -> tuple[Node, ...]:
    """The direct sub-nodes of ``node`` (expressions and formulas alike)."""
    if isinstance(node, (Num, Var)):
        return ()
    if isinstance(node, (Neg, Not, Always, Eventually)):
        return (node.operand,)
    if isinstance(node, (BinOp, Implies)):
        return (node.left, node.right)
    if isinstance(node, Call):
        return node.args
    if isinstance(node, Compare):
        return node.terms
    if isinstance(node, (And, Or)):
        return node.operands
    raise TypeError(f"not an STL AST node: {node!r}")


def map_children(node: Node, fn: Callable[[Node], Node]) -> Node:
    """``node`` with each direct sub-node ``c`` replaced by ``fn(c)`` (leaves come back unchanged); the
    one place that knows how to rebuild each node type, for rewrites such as renaming variables."""
    if isinstance(node, (Num, Var)):
        return node
    if isinstance(node, (Neg, Not)):
        return type(node)(fn(node.operand))
    if isinstance(node, (Always, Eventually)):
        return type(node)(node.lo, node.hi, fn(node.operand))
    if isinstance(node, BinOp):
        return BinOp(node.op, fn(node.left), fn(node.right))
    if isinstance(node, Implies):
        return Implies(fn(node.left), fn(node.right))
    if isinstance(node, Call):
        return Call(node.fn, tuple(fn(a) for a in node.args))
    if isinstance(node, Compare):
        return Compare(tuple(fn(t) for t in node.terms), node.ops)
    if isinstance(node, (And, Or)):
        return type(node)(tuple(fn(o) for o in node.operands))
    raise TypeError(f"not an STL AST node: {node!r}")


def walk(node: Node) -> Iterator[Node]:
    """Pre-order traversal of ``node`` and all its sub-nodes (iterative: deep formulas are fine)."""
    stack = [node]
    while stack:
        current = stack.pop()
        yield current
        stack.extend(reversed(children(current)))


def names_in(node: Node) -> set[str]:
    """Every identifier used in ``node``: signals, parameters and symbolic window bounds."""
    names = {n.name for n in walk(node) if isinstance(n, Var)}
    return names | window_symbols(node)


def window_symbols(node: Node) -> set[str]:
    """Symbolic window bounds (such as ``H``) used in ``node``."""
    out: set[str] = set()
    for n in walk(node):
        if isinstance(n, (Always, Eventually)):
            out.update(b for b in (n.lo, n.hi) if isinstance(b, str))
    return out


def variables_in(node: Node) -> set[str]:
    """Identifiers used inside predicates (signals and threshold parameters), not window symbols."""
    return {n.name for n in walk(node) if isinstance(n, Var)}


def depth(node: Node) -> int:
    """Nesting depth of formula operators (a bare comparison has depth 1)."""
    if isinstance(node, Compare):
        return 1
    if isinstance(node, EXPR_TYPES):
        return 0
    return 1 + max(depth(c) for c in children(node))
