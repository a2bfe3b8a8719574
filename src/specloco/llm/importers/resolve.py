"""Signal resolution: each identifier of a predicate becomes a registry signal, an expression the model
defined (simplified back to a signal), an alias, or a parameter; otherwise the predicate is unmapped
with the reason.

Order: an exact registry signal name; a definition the model gave (``e_vx = |v_x - v_x_cmd|``); the
alias table (:mod:`specloco.llm.aliases`); a quantity known not to be measured (→ unmapped); a
parameter when declared or named like one (``*_min``, ``eps_*``, ``theta_*`` ...); otherwise the
comparison decides (a parameter beside a signal, else an unknown signal, with the closest names). A
one-sided upper bound on a signed attitude/effort signal (``Roll <= theta``) bounds its magnitude.
"""

from __future__ import annotations

import dataclasses
import difflib
import re
from collections.abc import Collection
from dataclasses import dataclass
from typing import Any

from specloco.llm.aliases import MAGNITUDE_OF, alias_table, lookup_alias, lookup_unmeasured, norm_key
from specloco.llm.importers.normalise import has_signal, simplify, var_names
from specloco.llm.lenient import LenientParseError, PredRef, parse_lenient
from specloco.stl import ast, format_node, parse_formula

_PARAM_TOKENS = {
    "min", "max", "eps", "epsilon", "thr", "thresh", "threshold", "tol", "tolerance", "lim", "limit", "lo",
    "hi", "low", "high", "lower", "upper", "ref", "nominal", "nom", "target", "bound", "cap", "floor", "ceil",
    "margin", "des", "desired", "lb", "ub", "star", "offset0", "center", "centre", "width", "mid",
}
_GREEK_PARAM = {
    "theta", "phi", "tau", "eps", "epsilon", "delta", "alpha", "beta", "gamma", "sigma", "kappa", "lambda",
    "mu", "rho", "psi", "xi", "eta", "zeta", "nu", "chi", "iota", "upsilon",
}


class Unmappable(Exception):
    """A predicate cannot be mapped; the message is the reason shown in the report (never leaves the package)."""


@dataclass(frozen=True)
class Scope:
    """The names in scope while one predicate is mapped, and where its notes, approximations and
    parameters are collected (shared lists and sets, filled in place)."""

    signals: frozenset[str]
    defs: dict[str, str]
    declared: set[str]
    signal_hint: str | None
    notes: list[str]
    approx: list[str]
    params: set[str]
    preds: dict[str, Any]  # normalised predicate name -> mapped formula node (or Unmappable reason str)
    resolving: tuple[str, ...] = ()


def _looks_like_parameter(name: str) -> bool:
    toks = [t for t in norm_key(name).split("_") if t]
    if not toks:
        return False
    if toks[0] in _GREEK_PARAM or toks[-1] in _PARAM_TOKENS:
        return True
    return any(t in _PARAM_TOKENS for t in toks) or bool(re.fullmatch(r"[a-z]\d*", toks[0]) and len(toks) > 1)


def _param_name(name: str, signals: Collection[str]) -> str:
    n = re.sub(r"\W", "_", name)
    if not re.match(r"[A-Za-z_]", n):
        n = "p_" + n
    if n in signals or n == "H":
        n = f"{n}_param"
    return n


def _suggest(name: str, signals: Collection[str]) -> str:
    pool = {s: s for s in signals}
    for target, _kind, names, _note in alias_table():
        for n in names:
            pool[n] = target
    close = difflib.get_close_matches(norm_key(name), list(pool), n=3, cutoff=0.6)
    targets = list(dict.fromkeys(pool[c] for c in close))
    return f"; closest registry signals: {', '.join(targets)}" if targets else ""


def _parse_canon(text: str):
    # canonical alias expressions are expressions; wrap in a dummy comparison to reuse the parser
    node = parse_formula(f"{text} <= 0")
    return node.terms[0]


@dataclass(frozen=True)
class _Resolved:
    """A name resolved to an expression; ``signal`` is False for parameters."""

    expr: ast.Expr
    signal: bool


def resolve_name(name: str, scope: Scope):
    """Resolve one identifier to an expression, recording notes; raise Unmappable with the reason."""
    if name in scope.signals:
        return _Resolved(ast.Var(name), True)
    if name in scope.defs and name not in scope.resolving and len(scope.resolving) < 6:
        rhs = scope.defs[name]
        try:
            parsed = parse_lenient(rhs)
        except LenientParseError as err:
            raise Unmappable(f"definition of {name!r} ({rhs!r}) cannot be read: {err}") from None
        if isinstance(parsed.node, (ast.FORMULA_TYPES, PredRef)):
            raise Unmappable(f"definition of {name!r} ({rhs!r}) is a condition, not a quantity")
        sub = dataclasses.replace(scope, resolving=scope.resolving + (name,))
        expr = simplify(map_expr(parsed.node, sub))
        if not has_signal(expr, scope.signals):
            raise Unmappable(f"definition of {name!r} ({rhs!r}) uses no registry signal")
        scope.notes.append(f"{name} defined by the model as {rhs.strip()} → {format_node(expr)}")
        return _Resolved(expr, True)
    alias = lookup_alias(name)
    if alias is not None and all(s in scope.signals for s in var_names(_parse_canon(alias.expr))):
        expr = _parse_canon(alias.expr)
        if alias.expr != name:
            scope.notes.append(f"{name} → {alias.expr} (alias)")
        if alias.kind == "approximate":
            scope.approx.append(f"{name} → {alias.expr}: {alias.note}")
        return _Resolved(expr, True)
    unmeasured = lookup_unmeasured(name)
    if unmeasured is not None:
        reason, closest = unmeasured
        hint = f" (closest registry signal: {closest})" if closest else ""
        raise Unmappable(f"signal {name!r}: {reason}{hint}")
    is_hinted_signal = scope.signal_hint is not None and norm_key(scope.signal_hint) == norm_key(name)
    if not is_hinted_signal and (name in scope.declared or _looks_like_parameter(name)):
        p = _param_name(name, scope.signals)
        scope.params.add(p)
        return _Resolved(ast.Var(p), False)
    return None  # undecided: the comparison decides (parameter beside a signal, else unknown signal)


def map_expr(node, scope: Scope):
    """Map every identifier of an expression; undecided names become parameters only if allowed."""
    if isinstance(node, ast.Num):
        return node
    if isinstance(node, ast.Var):
        r = resolve_name(node.name, scope)
        if r is None:
            raise _Undecided(node.name)
        return r.expr
    if isinstance(node, ast.Neg):
        return ast.Neg(map_expr(node.operand, scope))
    if isinstance(node, ast.BinOp):
        return ast.BinOp(node.op, map_expr(node.left, scope), map_expr(node.right, scope))
    if isinstance(node, ast.Call):
        return ast.Call(node.fn, tuple(map_expr(a, scope) for a in node.args))
    raise Unmappable(f"unexpected expression {node!r}")


class _Undecided(Exception):
    """A name that is neither signal nor parameter yet; its comparison decides."""

    def __init__(self, name: str):
        super().__init__(name)
        self.name = name


def _map_terms(terms, scope: Scope):
    """Map the terms of one comparison; names still undecided become parameters if a signal is there."""
    undecided: set[str] = set()
    for _ in range(8):
        try:
            return tuple(map_expr(t, scope) for t in terms)
        except _Undecided as u:
            if u.name in undecided:
                raise Unmappable(
                    f"unknown signal {u.name!r} (not a registry signal, alias or definition)"
                    f"{_suggest(u.name, scope.signals)}"
                ) from None
            undecided.add(u.name)
            scope.declared.add(u.name)  # provisionally a parameter; checked by the caller
    raise Unmappable("too many unresolved names")


def _map_compare(node: ast.Compare, scope: Scope) -> ast.Compare:
    before = set(scope.declared)
    terms = tuple(simplify(t) for t in _map_terms(node.terms, scope))
    provisional = scope.declared - before
    if not any(has_signal(t, scope.signals) for t in terms):
        names = sorted(var_names(node))
        if provisional:
            unknown = sorted(provisional)
            raise Unmappable(
                f"unknown signal {unknown[0]!r} (not a registry signal, alias or definition)"
                f"{_suggest(unknown[0], scope.signals)}"
            )
        raise Unmappable(f"'{format_node(node)}' compares no registry signal (names: {', '.join(names)})")
    for n in sorted(provisional):
        scope.notes.append(f"{n} is not a signal; treated as a parameter")
        scope.params.add(_param_name(n, scope.signals))
    # a one-sided upper bound on a signed attitude/effort signal bounds its magnitude
    if len(terms) == 2:
        ops = node.ops
        sig_i = 0 if ops[0] == "<=" else 1  # the side that must be small
        other = terms[1 - sig_i]
        t = terms[sig_i]
        if isinstance(t, ast.Var) and t.name in MAGNITUDE_OF and not has_signal(other, scope.signals):
            repl = _parse_canon(MAGNITUDE_OF[t.name])
            scope.notes.append(f"upper bound on signed {t.name} read as a bound on {MAGNITUDE_OF[t.name]}")
            terms = tuple(repl if i == sig_i else x for i, x in enumerate(terms))
    return ast.Compare(terms, node.ops)


def map_formula(node, scope: Scope):
    """The formula with every name mapped (signals, definitions, aliases, parameters, predicate names).

    Raises:
        Unmappable: with the reason.
    """
    if isinstance(node, PredRef):
        key = norm_key(node.name)
        if key in scope.preds:
            target = scope.preds[key]
            if isinstance(target, str):
                raise Unmappable(f"uses predicate {node.name!r}, which is not mapped: {target}")
            scope.notes.append(f"predicate name {node.name!r} used as an atom replaced by its predicate")
            return target
        r = None
        try:
            r = resolve_name(node.name, scope)
        except Unmappable:
            pass
        if r is not None and r.signal:
            raise Unmappable(f"signal {node.name!r} is used as a condition without a comparison")
        raise Unmappable(f"{node.name!r} is used as a condition but is neither a predicate name nor a comparison")
    if isinstance(node, ast.Compare):
        return _map_compare(node, scope)
    if isinstance(node, ast.Not):
        return ast.Not(map_formula(node.operand, scope))
    if isinstance(node, ast.And):
        return ast.And(tuple(map_formula(o, scope) for o in node.operands))
    if isinstance(node, ast.Or):
        return ast.Or(tuple(map_formula(o, scope) for o in node.operands))
    if isinstance(node, ast.Implies):
        return ast.Implies(map_formula(node.left, scope), map_formula(node.right, scope))
    if isinstance(node, (ast.Always, ast.Eventually)):
        lo, hi = map_bound(node.lo, scope), map_bound(node.hi, scope)
        if isinstance(lo, str):
            scope.notes.append(f"window lower bound {node.lo!r} set to 0")
            lo = 0
        return type(node)(lo, hi, map_formula(node.operand, scope))
    if isinstance(node, ast.EXPR_TYPES):
        raise Unmappable("an arithmetic expression is used as a condition")
    raise Unmappable(f"unsupported construct {type(node).__name__}")


def map_bound(b, scope: Scope):
    """A window bound: an integer or ``H``; any other symbol becomes ``H`` (with a note)."""
    if isinstance(b, int) or b == "H":
        return b
    scope.notes.append(f"window symbol {b} → H (one robustness horizon per run)")
    return "H"
