"""Signal resolution: each identifier of a predicate becomes a registry signal, an expression the model
defined (simplified back to a signal), an alias, or a parameter; otherwise the predicate is unmapped
with the reason.

Order: an exact registry signal name; a definition the model gave (``e_vx = |v_x - v_x_cmd|``); the
alias table and its name rules (:mod:`specloco.llm.aliases`); a quantity known not to be measured (→
unmapped); a parameter when declared or named like one (``*_min``, ``eps_*``, ``theta_*`` ...); otherwise
the comparison decides (a parameter beside a signal, else an unknown signal, with the closest names).

The predicate's declared ``signal`` field (``"signal": "velocity_error_x"`` beside ``vel_err_x <= eps``)
names what a comparison's one unresolved symbol is; when it names several signals, or disagrees with
a symbol that resolves by itself, the predicate's reason text breaks the tie (:func:`reason_pick`); a
tie the reason does not break keeps the symbolic form (or, for an unresolved symbol, leaves the
predicate unmapped with the candidates). Rewrites of the comparison itself: a one-sided upper bound on
a signed attitude/effort signal (``Roll <= theta``) bounds its magnitude; a symmetric range
``-eps <= e <= eps`` is ``abs(e) <= eps`` (the same robustness, ``eps - |e|``, with one threshold to fit).
Inside a formula, a conjunction in a positive position keeps its mapped conjuncts when others cannot be
mapped (a weaker condition than written, reported as approximate).
"""

from __future__ import annotations

import dataclasses
import difflib
import re
from collections.abc import Collection
from dataclasses import dataclass, field
from typing import Any

from specloco.catalog import SIGNALS
from specloco.llm.aliases import MAGNITUDE_OF, alias_table, lookup_unmeasured, name_tokens, norm_key
from specloco.llm.importers.normalise import has_signal, node_text, simplify, var_names
from specloco.llm.lenient import LenientParseError, PredRef, parse_lenient
from specloco.llm.notation import greek_reading, greek_unmeasured, lookup, match_description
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
    signal_field: str | None = None  # the predicate's declared signal field, as written
    reason: str = ""  # the predicate's reason text (a tie-break hint only)
    listed: frozenset[str] = frozenset()  # the parameters the predicate lists
    readings: dict[str, ast.Expr] = field(default_factory=dict)  # symbol -> the declared signal it stands for
    described: dict[str, str] = field(default_factory=dict)  # symbol -> the answer's description of it (a signal)


class _Saved:
    """What mapping one comparison adds to a scope, so that a second reading can start afresh."""

    def __init__(self, scope: Scope):
        self.declared = set(scope.declared)
        self.params = set(scope.params)
        self.n_notes, self.n_approx = len(scope.notes), len(scope.approx)

    def restore(self, scope: Scope) -> None:
        scope.declared.clear()
        scope.declared.update(self.declared)
        scope.params.clear()
        scope.params.update(self.params)
        del scope.notes[self.n_notes:]
        del scope.approx[self.n_approx:]


def _threshold_like(name: str) -> bool:
    """Named like a threshold (``*_max``, ``eps_*``, ``theta_*``), not merely like a symbol (``q_err``)."""
    toks = [t for t in norm_key(name).split("_") if t]
    return bool(toks) and (toks[0] in _GREEK_PARAM or any(t in _PARAM_TOKENS for t in toks))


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
    if name in scope.readings:
        return _Resolved(scope.readings[name], True)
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
    found = lookup(name)
    alias, table = found if found is not None else (None, "")
    if alias is not None and all(s in scope.signals for s in var_names(_parse_canon(alias.expr))):
        expr = _parse_canon(alias.expr)
        if alias.expr != name:
            scope.notes.append(f"{name} → {alias.expr} ({table})")
        if alias.kind == "approximate":
            scope.approx.append(f"{name} → {alias.expr}: {alias.note}")
        return _Resolved(expr, True)
    if name in scope.described:
        match = match_description(name, scope.described[name], scope.signals)
        if match.signal is None:
            raise Unmappable(f"signal {match.text}")
        scope.notes.append(match.text)
        return _Resolved(ast.Var(match.signal), True)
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
    if isinstance(node, ast.EXPR_TYPES):
        return ast.map_children(node, lambda child: map_expr(child, scope))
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
    """One comparison, read with the predicate's declared signal field where it decides a symbol."""
    saved = _Saved(scope)
    try:
        out = _map_compare_plain(node, scope)
    except Unmappable as err:
        greek = _greek_reading(node, scope, saved)
        if greek is not None:
            return greek
        reading = _declared_reading(node, scope, saved)
        if reading is None:
            raise
        if isinstance(reading, str):
            raise Unmappable(f"{err}; {reading}") from None
        saved.restore(scope)
        return _read_as(node, scope, *reading)
    return _check_declared(node, out, scope, saved)


def _greek_reading(node: ast.Compare, scope: Scope, saved: _Saved) -> ast.Compare | None:
    """The paper's notation (:data:`specloco.llm.notation.GREEK_SIGNALS`): ``|phi| <= phi_max`` with
    ``phi`` neither a signal, a definition, an alias nor described, read as roll; ``None`` otherwise."""
    names = var_names(node)
    bare = {n for n in names if n not in scope.defs and n not in scope.described and lookup(n) is None}
    why = greek_unmeasured(bare)
    if why is not None:
        raise Unmappable(f"signal {why}")
    found = greek_reading(bare, scope.signals)
    if not found:
        return None
    saved.restore(scope)
    for letter, (signal, note) in found.items():
        scope.readings[letter] = ast.Var(signal)
        scope.notes.append(note)
    try:
        return _map_compare_plain(node, scope)
    except Unmappable:
        for letter in found:
            del scope.readings[letter]
        saved.restore(scope)
        return None


def _read_as(node: ast.Compare, scope: Scope, symbol: str, target: "_Target", note: str) -> ast.Compare:
    scope.readings[symbol] = _parse_canon(target.expr)
    scope.notes.append(note)
    if target.kind == "approximate":
        scope.approx.append(f"{target.name} → {target.expr}: {target.note}")
    return _map_compare_plain(node, scope)


@dataclass(frozen=True)
class _Target:
    """A registry expression the declared signal field names (``name`` as written there)."""

    name: str
    expr: str
    kind: str = "exact"
    note: str = ""


def declared_targets(text: str | None, signals: Collection[str]) -> list[_Target]:
    """The registry expressions a declared signal field names: each part (``,``, ``/``, ``;``, ``and``)
    that is a registry signal or an alias; categories such as ``"Safety"`` name none."""
    out: dict[str, _Target] = {}
    for part in re.split(r"\s*(?:[,/;&]|\band\b)\s*", text or ""):
        part = part.strip()
        if not part:
            continue
        if part in signals:
            out.setdefault(part, _Target(part, part))
            continue
        found = lookup(part)
        alias = found[0] if found is not None else None
        if alias is not None and all(v in signals for v in var_names(_parse_canon(alias.expr))):
            out.setdefault(alias.expr, _Target(part, alias.expr, alias.kind, alias.note))
    return list(out.values())


_STOP_WORDS = frozenset({"the", "and", "for", "with", "from", "that", "this", "its", "each", "all", "any",
                         "abs", "absolute", "error", "err", "value", "signal", "body", "base", "torso",
                         "frame", "step", "robot", "max", "min", "sum", "over", "not", "than"})


def _words(text: str) -> set[str]:
    return {w for w in re.findall(r"[a-z0-9]+", text.lower()) if len(w) >= 3 and w not in _STOP_WORDS}


def _signal_words(expr: str) -> tuple[set[str], set[str]]:
    """``(name words, descriptive words)`` of a registry expression: the words of its signal names, and
    those of its alias names and catalogue descriptions."""
    names = var_names(_parse_canon(expr))
    own = {w for n in names for w in name_tokens(n) if len(w) >= 2 and w not in _STOP_WORDS}
    more = set(own)
    for target, _kind, aliases, _note in alias_table():
        if target == expr:
            more |= {w for a in aliases for w in _words(a.replace("_", " "))}
    for n in names:
        if n in SIGNALS:
            more |= _words(SIGNALS[n].description)
    return own, more


def reason_pick(reason: str, exprs: list[str]) -> str | None:
    """The one expression the reason text names, or ``None``: first by the words of the signal names
    (``pitch`` vs ``tilt``), then by the words only one candidate's aliases and description use
    (``yaw``, ``rate`` for ``wz_error`` against ``vx_error``)."""
    said = {w for w in re.findall(r"[a-z0-9]+", (reason or "").lower())}
    if not said or len(exprs) < 2:
        return None
    words = {e: _signal_words(e) for e in exprs}
    for level in (0, 1):
        scores = {}
        for e in exprs:
            others = set().union(*(words[o][level] for o in exprs if o != e))
            scores[e] = len((words[e][level] - others) & said)
        best = max(scores.values())
        winners = [e for e, v in scores.items() if v == best]
        if best > 0 and len(winners) == 1:
            return winners[0]
    return None


def _scratch(scope: Scope, declared: set[str]) -> Scope:
    return dataclasses.replace(scope, notes=[], approx=[], params=set(), declared=set(declared))


def _declared_reading(node: ast.Compare, scope: Scope, saved: _Saved):
    """``(symbol, target, note)`` when the declared signal field says what the comparison's one
    unresolved symbol is; a ``str`` (why not) when it names several and the reason picks none; else
    ``None``."""
    targets = declared_targets(scope.signal_field, scope.signals)
    if not targets:
        return None
    names = sorted(var_names(node))

    def undecided(n: str) -> bool:
        try:
            return resolve_name(n, _scratch(scope, saved.declared)) is None
        except Unmappable:
            return False

    symbols = [n for n in names if n not in scope.listed and undecided(n)]
    if not symbols:  # every name reads as a parameter: the symbol is the one not named like a threshold
        symbols = [n for n in names if n not in scope.listed and n not in scope.readings
                   and not _threshold_like(n) and _looks_like_parameter(n)]
    if len(symbols) != 1:
        return None
    symbol = symbols[0]
    field_text = scope.signal_field
    if len(targets) == 1:
        t = targets[0]
        return symbol, t, f"{symbol} read as the declared signal {field_text!r} → {t.expr}"
    exprs = [t.expr for t in targets]
    pick = reason_pick(scope.reason, exprs)
    if pick is None:
        return (f"the declared signal field {field_text!r} names {', '.join(exprs)} and the reason does not "
                f"say which one {symbol!r} is")
    t = next(t for t in targets if t.expr == pick)
    return symbol, t, (f"{symbol} read as {pick}: the declared signal field {field_text!r} names "
                       f"{', '.join(exprs)}; the reason text picks {pick}")


def _check_declared(node: ast.Compare, out: ast.Compare, scope: Scope, saved: _Saved) -> ast.Compare:
    """A comparison that mapped by itself, against a declared signal field naming one other signal:
    the reason text breaks the tie, else the symbolic form is kept (with a note either way)."""
    targets = declared_targets(scope.signal_field, scope.signals)
    if len(targets) != 1:
        return out
    t = targets[0]
    resolved = {}  # the names of the form that are signals by themselves -> what they resolve to
    for n in sorted(var_names(node)):
        try:
            r = resolve_name(n, _scratch(scope, saved.declared))
        except Unmappable:
            continue
        if r is not None and r.signal:
            resolved[n] = r.expr
    if len(resolved) != 1 or any(var_names(e) & var_names(_parse_canon(t.expr)) for e in resolved.values()):
        return out
    resolved = {n: format_node(e) for n, e in resolved.items()}
    symbol, own = next(iter(resolved.items()))
    if reason_pick(scope.reason, [own, t.expr]) == t.expr:
        saved.restore(scope)
        return _read_as(node, scope, symbol, t, (
            f"{symbol} read as the declared signal {scope.signal_field!r} → {t.expr}, not as {own}: the two "
            f"disagree and the reason text names {t.expr}"))
    scope.notes.append(f"the declared signal field {scope.signal_field!r} (→ {t.expr}) disagrees with the symbolic "
                       f"form ({symbol} → {own}); the form was used")
    return out


def _map_compare_plain(node: ast.Compare, scope: Scope) -> ast.Compare:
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
    if len(terms) == 3 and node.ops[0] == node.ops[1]:
        lo, mid, hi = terms if node.ops[0] in ("<=", "<") else terms[::-1]
        if (has_signal(mid, scope.signals) and not has_signal(lo, scope.signals)
                and not has_signal(hi, scope.signals) and _negation_of(lo, hi)):
            magnitude = simplify(ast.Call("abs", (mid,)))
            scope.notes.append(f"symmetric range {format_node(lo)} <= {format_node(mid)} <= {format_node(hi)} "
                               f"read as {format_node(magnitude)} <= {format_node(hi)}")
            return ast.Compare((magnitude, hi), ("<=",))
    return ast.Compare(terms, node.ops)


def _negation_of(lo, hi) -> bool:
    """``lo`` is ``-hi`` (``-eps`` and ``eps``, or ``-0.1`` and ``0.1`` with ``hi > 0``)."""
    if isinstance(lo, ast.Neg):
        return format_node(lo.operand) == format_node(hi) and not (isinstance(hi, ast.Num) and hi.value <= 0)
    if isinstance(lo, ast.Num) and isinstance(hi, ast.Num):
        return hi.value > 0 and lo.value == -hi.value
    return False


def map_formula(node, scope: Scope, *, positive: bool = True):
    """The formula with every name mapped (signals, definitions, aliases, parameters, predicate names).

    ``positive``: the node is not under a negation or an implication's antecedent, so dropping one of
    its conjuncts only weakens the formula; there, a conjunction keeps the conjuncts that map.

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
        return ast.Not(map_formula(node.operand, scope, positive=not positive))
    if isinstance(node, ast.And):
        return _map_conjunction(node, scope, positive)
    if isinstance(node, ast.Or):
        return ast.Or(tuple(map_formula(o, scope, positive=positive) for o in node.operands))
    if isinstance(node, ast.Implies):
        return ast.Implies(map_formula(node.left, scope, positive=not positive),
                           map_formula(node.right, scope, positive=positive))
    if isinstance(node, (ast.Always, ast.Eventually)):
        lo, hi = map_bound(node.lo, scope), map_bound(node.hi, scope)
        if isinstance(lo, str):
            scope.notes.append(f"window lower bound {node.lo!r} set to 0")
            lo = 0
        return type(node)(lo, hi, map_formula(node.operand, scope, positive=positive))
    if isinstance(node, ast.EXPR_TYPES):
        raise Unmappable("an arithmetic expression is used as a condition")
    raise Unmappable(f"unsupported construct {type(node).__name__}")


def _map_conjunction(node: ast.And, scope: Scope, positive: bool):
    kept, dropped, errors = [], [], []
    for o in node.operands:
        saved = _Saved(scope)
        try:
            kept.append(map_formula(o, scope, positive=positive))
        except Unmappable as err:
            if not positive:
                raise
            saved.restore(scope)
            errors.append(str(err))
            dropped.append(f"{node_text(o)} not mapped ({err})")
    if not kept:
        raise Unmappable("; ".join(errors))
    if dropped:
        scope.approx.append(f"partial conjunction: {'; '.join(dropped)}; the mapped conjuncts are kept "
                            "(a weaker condition than written)")
    return kept[0] if len(kept) == 1 else ast.And(tuple(kept))


def map_bound(b, scope: Scope):
    """A window bound: an integer or ``H``; any other symbol becomes ``H`` (with a note)."""
    if isinstance(b, int) or b == "H":
        return b
    scope.notes.append(f"window symbol {b} → H (one robustness horizon per run)")
    return "H"
