"""Import recorded LLM outputs (the paper's JSON format and look-alikes) into a specloco spec set.

What is read
    Any JSON (also fenced or inside prose) holding *groups*: objects with a ``predicates`` list
    and/or a formula string. The paper's gait-agnostic file (``stl_specifications`` →
    ``specification_group_N``) and gait-aware file (``shared_specifications`` + ``gait_templates``)
    are two instances; specloco's own answer format (``{"specs": [...]}``) is another. A group's
    safety/tracking/pattern role comes from its key (``safety_specification``, ``gait_specification``,
    ``mode_specific_safety``), else from the predicate's category (``"signal": "Velocity tracking"``),
    else from the signals used. Its gait mode comes from a ``gait_family``/``mode``/``gait`` field or
    key (``walk-like`` → ``walking_trot``). ``combined_*`` formulas only repeat the groups: what they
    add is imported, what they repeat is counted as a duplicate.

One spec per predicate
    ``G[0,H](a ∧ b ∧ c)`` equals ``G[0,H](a) ∧ G[0,H](b) ∧ G[0,H](c)``, so a group formula is split
    into one spec per conjunct; each can then be fitted and filtered on its own (as the paper's code
    filtered per predicate). A formula that does not split (``or``, nested temporal operators) becomes
    one spec. Window symbols other than ``H`` (``H_safety``, ``H_walk``) become ``H``: the robustness
    horizon is one number per run (the paper chose it from {1, 5, 10, 20, 30}).

Names
    Each identifier is resolved in this order: an exact registry signal name; a definition the model
    gave (``e_vx = |v_x - v_x_cmd|``, simplified back to ``vx_error``); the alias table
    (:mod:`specloco.llm.aliases`); a quantity known not to be measured (→ unmapped, with the reason);
    otherwise a parameter when declared or named like one (``*_min``, ``eps_*``, ``theta_*`` ...), else
    an unknown signal (→ unmapped, with the closest names). Predicate names used as atoms inside a
    formula are replaced by their predicate. A one-sided upper bound on a signed attitude/effort signal
    (``Roll <= theta``) bounds its magnitude.

Everything that cannot be mapped is listed per predicate, with the reason, in the report; the rest is
imported. Nothing here raises on messy content: only a file that is not JSON, or holds no predicate
and no formula at all, raises :class:`ImportFormatError`.
"""

from __future__ import annotations

import dataclasses
import difflib
import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Collection, Iterable

from specloco.llm.aliases import MAGNITUDE_OF, alias_table, lookup_alias, lookup_unmeasured, norm_key
from specloco.llm.errors import ImportFormatError, LLMConfigError, LLMResponseError
from specloco.llm.extract import extract_json
from specloco.llm.lenient import LenientParseError, PredRef, parse_lenient, split_definition
from specloco.llm.schema import normalize_group, normalize_mode, snake_name
from specloco.stl import ast

STATUSES = ("mapped", "approximate", "unmapped", "duplicate")

_PARAM_TOKENS = {
    "min", "max", "eps", "epsilon", "thr", "thresh", "threshold", "tol", "tolerance", "lim", "limit", "lo",
    "hi", "low", "high", "lower", "upper", "ref", "nominal", "nom", "target", "bound", "cap", "floor", "ceil",
    "margin", "des", "desired", "lb", "ub", "star", "offset0", "center", "centre", "width", "mid",
}
_GREEK_PARAM = {
    "theta", "phi", "tau", "eps", "epsilon", "delta", "alpha", "beta", "gamma", "sigma", "kappa", "lambda",
    "mu", "rho", "psi", "xi", "eta", "zeta", "nu", "chi", "iota", "upsilon",
}
_TRACKING_SIGNALS = {"vx", "vy", "wz", "vx_cmd", "vy_cmd", "wz_cmd", "vx_error", "vy_error", "wz_error", "vel_error_norm"}
_COMBINED_WORDS = ("combined", "overall", "full_formula", "complete")


# --------------------------------------------------------------------------------------------------
# Report


@dataclass(frozen=True)
class PredicateReport:
    """What happened to one predicate (or formula conjunct) of the source file.

    Attributes:
        name: the predicate's name in the file (or a made-up ``<group>_<k>`` for formula-only atoms).
        source: JSON path of the predicate in the file.
        original: the text as the model wrote it.
        status: ``mapped`` | ``approximate`` (mapped, but a name or form was approximated) |
            ``unmapped`` | ``duplicate``.
        spec: the spec it became (``None`` when unmapped).
        formula: the canonical formula (``None`` when unmapped).
        group, mode: where it went.
        notes: every rewrite applied (aliases, definitions, window renames, operator spellings).
        reason: why it was not imported (unmapped) or what it duplicates.
    """

    name: str
    source: str
    original: str
    status: str
    spec: str | None = None
    formula: str | None = None
    group: str | None = None
    mode: str | None = None
    notes: tuple[str, ...] = ()
    reason: str | None = None


@dataclass(frozen=True)
class ImportReport:
    source_file: str
    source_sha256: str
    setting: str
    spec_set_name: str
    predicates: tuple[PredicateReport, ...]
    llm_warnings: tuple[str, ...] = ()

    def counts(self) -> dict[str, int]:
        return {s: sum(1 for p in self.predicates if p.status == s) for s in STATUSES}

    @property
    def unmapped(self) -> tuple[PredicateReport, ...]:
        return tuple(p for p in self.predicates if p.status == "unmapped")

    def to_dict(self) -> dict[str, Any]:
        return {
            "source_file": self.source_file,
            "source_sha256": self.source_sha256,
            "setting": self.setting,
            "spec_set": self.spec_set_name,
            "counts": self.counts(),
            "predicates": [dataclasses.asdict(p) for p in self.predicates],
            "llm_warnings": list(self.llm_warnings),
        }

    def to_markdown(self) -> str:
        c = self.counts()
        lines = [
            f"# Import report: {self.spec_set_name}",
            "",
            f"- source: `{self.source_file}` (sha256 `{self.source_sha256[:16]}…`)",
            f"- setting: {self.setting}",
            f"- predicates: {c['mapped']} mapped, {c['approximate']} mapped approximately, "
            f"{c['unmapped']} not mapped, {c['duplicate']} duplicates skipped",
            "",
        ]
        if self.unmapped:
            lines += ["## Not mapped", "", "| Predicate | Where | As written | Reason |", "|---|---|---|---|"]
            for p in self.unmapped:
                lines.append(f"| {p.name} | `{p.source}` | `{_md(p.original)}` | {_md(p.reason or '')} |")
            lines.append("")
        lines += ["## Imported", "", "| Spec | Group | Mode | Formula | As written | Notes |", "|---|---|---|---|---|---|"]
        for p in self.predicates:
            if p.status in ("mapped", "approximate"):
                approx = "**approximate**: " if p.status == "approximate" else ""
                lines.append(
                    f"| {p.spec} | {p.group} | {p.mode or '-'} | `{_md(p.formula or '')}` | `{_md(p.original)}` | "
                    f"{approx}{_md('; '.join(p.notes))} |"
                )
        dups = [p for p in self.predicates if p.status == "duplicate"]
        if dups:
            lines += ["", "## Duplicates skipped", ""]
            by_source: dict[str, list[PredicateReport]] = {}
            for p in dups:
                by_source.setdefault(p.source, []).append(p)
            for src, items in by_source.items():
                what = ", ".join(sorted({(p.reason or "").replace("repeats ", "") for p in items}))
                lines.append(f"- `{src}`: {len(items)} conjunct(s) repeating {_md(what)}")
        if self.llm_warnings:
            lines += ["", "## Warnings written by the model", ""]
            lines += [f"- {_md(w)}" for w in self.llm_warnings]
        return "\n".join(lines) + "\n"


def _md(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


@dataclass(frozen=True)
class ImportResult:
    """The imported spec set (``None`` when nothing could be mapped) and the report."""

    spec_set: Any
    report: ImportReport


# --------------------------------------------------------------------------------------------------
# Reading the file into groups


@dataclass
class _Pred:
    path: str
    name: str | None
    form: str | None
    signal: str | None
    operator: str | None
    params: list[str]
    reason: str
    raw: Any


@dataclass
class _Group:
    path: str
    key: str
    group: str | None
    mode_raw: Any
    combined: bool
    formula: str | None
    formula_path: str
    preds: list[_Pred] = field(default_factory=list)
    explicit_name: str | None = None
    description: str = ""


def _nget(d: dict[str, Any], names: Iterable[str]) -> tuple[str | None, Any]:
    lowered = {norm_key(k): k for k in d}
    for n in names:
        if n in lowered:
            return lowered[n], d[lowered[n]]
    return None, None


_NAME_KEYS = ("name", "predicate_name", "id", "spec_name", "label", "title")
_FORM_KEYS = ("symbolic_form", "form", "expression", "predicate", "condition", "constraint", "stl", "formula",
              "stl_formula", "symbolic", "inequality")
_GROUP_FORMULA_KEYS = ("formula", "stl_formula", "stl", "symbolic_stl", "specification", "expression")
_PRED_LIST_KEYS = ("predicates", "atomic_predicates", "atoms", "predicate_list", "constraints")
_MODE_KEYS = ("gait_family", "gait", "mode", "gait_mode", "regime", "speed_regime", "gait_name")
_GROUP_KEYS = ("group", "category", "spec_group", "type", "role", "kind")


def _pred_name(d: dict[str, Any]) -> str | None:
    for k, v in d.items():
        nk = norm_key(k)
        if isinstance(v, str) and (nk in _NAME_KEYS or re.fullmatch(r"predicate_?\d*_name|name_?\d*", nk)):
            return v
    return None


def _as_str_list(value: Any) -> list[str]:
    if value is None:
        return []
    if isinstance(value, str):
        return [value]
    if isinstance(value, dict):
        out = []
        for k, v in value.items():
            out.append(f"{k} = {v}" if isinstance(v, str) and re.search(r"[|()+\-*/]", v) else str(k))
        return out
    if isinstance(value, list):
        out = []
        for v in value:
            if isinstance(v, str):
                out.append(v)
            elif isinstance(v, dict):
                n = _nget(v, ("name", "symbol", "parameter"))[1]
                d = _nget(v, ("definition", "expression", "formula", "value"))[1]
                if n and isinstance(d, str):
                    out.append(f"{n} = {d}")
                elif n:
                    out.append(str(n))
        return out
    return [str(value)]


def _read_pred(d: Any, path: str) -> _Pred:
    if isinstance(d, str):
        return _Pred(path, None, d, None, None, [], "", d)
    if not isinstance(d, dict):
        return _Pred(path, None, None, None, None, [], "", d)
    form = None
    for k in _FORM_KEYS:
        _, v = _nget(d, (k,))
        if isinstance(v, str) and v.strip():
            form = v
            break
    signal = _nget(d, ("signal", "signals", "variable", "quantity", "category"))[1]
    operator = _nget(d, ("operator", "op", "relation", "comparison", "comparator"))[1]
    params = _as_str_list(_nget(d, ("symbolic_parameters", "parameters", "params", "thresholds", "symbols"))[1])
    reason = _nget(d, ("reason", "rationale", "description", "explanation", "why", "justification"))[1]
    return _Pred(
        path=path,
        name=_pred_name(d),
        form=form,
        signal=signal if isinstance(signal, str) else (", ".join(map(str, signal)) if isinstance(signal, list) else None),
        operator=operator if isinstance(operator, str) else None,
        params=params,
        reason=str(reason or ""),
        raw=d,
    )


_STRUCTURAL = ("predicate", "spec", "formula", "safety", "track", "pattern", "constraint", "template", "warning",
               "note", "shared", "common", "global", "combined", "definition", "derived", "signal", "param")


def _is_structural(nk: str) -> bool:
    return any(w in nk for w in _STRUCTURAL)


def _collect(data: Any) -> tuple[list[_Group], list[str], dict[str, str]]:
    """Groups, the model's warnings/recommendations, and file-level definitions."""
    groups: list[_Group] = []
    warnings: list[str] = []
    defs: dict[str, str] = {}

    def visit(node: Any, path: str, key: str, group: str | None, mode_raw: Any, combined: bool,
              in_gaits: bool = False) -> None:
        if isinstance(node, list):
            for i, item in enumerate(node):
                visit(item, f"{path}[{i}]", key, group, mode_raw, combined)
            return
        if not isinstance(node, dict):
            return
        nk = norm_key(key)
        g = normalize_group(key) if key and normalize_group(key) else group
        if nk in ("gait_templates", "templates", "gaits", "modes", "gait_specific", "shared_specifications"):
            g = group  # container names, not roles
        ok, mode_from_key = normalize_mode(key) if key else (False, None)
        m = key if (ok and mode_from_key and nk not in ("gait_templates",) and normalize_group(key) is None) else mode_raw
        if in_gaits and key and not ok and normalize_group(key) is None and not _is_structural(nk):
            m = key  # a key inside a gait container names a gait, even one we do not know ("gallop")
        comb = combined or any(w in nk for w in _COMBINED_WORDS)
        _, mv = _nget(node, _MODE_KEYS)
        if isinstance(mv, str):
            m = mv
        _, gv = _nget(node, _GROUP_KEYS)
        if isinstance(gv, str) and normalize_group(gv):
            g = normalize_group(gv)
        for k, v in node.items():
            k2 = norm_key(k)
            if "warning" in k2 or "recommendation" in k2 or k2 in ("notes", "parameter_fitting_notes", "assumptions"):
                warnings.extend(_as_str_list(v) if not isinstance(v, dict) else [json.dumps(v)])
            if ("defin" in k2 or "derived" in k2) and isinstance(v, (dict, list)):
                for item in _as_str_list(v):
                    sd = split_definition(item)
                    if sd:
                        defs.setdefault(sd[0], sd[1])
        # the children of a dict such as "gait_specs" / "modes" are keyed by gait name
        gait_container = m is None and any(w in nk for w in ("gait", "mode", "regime"))
        pk, preds = _nget(node, _PRED_LIST_KEYS)
        fk, formula = None, None
        for name in _GROUP_FORMULA_KEYS:
            k0, v0 = _nget(node, (name,))
            if isinstance(v0, str) and v0.strip():
                fk, formula = k0, v0
                break
        is_pred_list = isinstance(preds, list) and any(isinstance(p, (dict, str)) for p in preds)
        if is_pred_list or formula is not None:
            grp = _Group(
                path=path or "$", key=key, group=g, mode_raw=m, combined=comb, formula=formula,
                formula_path=f"{path}.{fk}" if fk else path, explicit_name=_pred_name(node),
                description=str(_nget(node, ("reason", "rationale", "description"))[1] or ""),
            )
            if is_pred_list:
                for i, p in enumerate(preds):
                    pr = _read_pred(p, f"{path}.{pk}[{i}]")
                    grp.preds.append(pr)
                    for item in pr.params:
                        sd = split_definition(item)
                        if sd:
                            defs.setdefault(sd[0], sd[1])
            groups.append(grp)
        for k, v in node.items():
            if (pk is not None and k == pk) or (fk is not None and k == fk):
                continue
            if isinstance(v, (dict, list)):
                visit(v, f"{path}.{k}" if path else k, k, g, m, comb, gait_container)

    visit(data, "", "", None, None, False)
    return groups, list(dict.fromkeys(w for w in warnings if w.strip())), defs


# --------------------------------------------------------------------------------------------------
# Mapping names and formulas


class _Unmappable(Exception):
    pass


@dataclass
class _Env:
    signals: frozenset[str]
    defs: dict[str, str]
    declared: set[str]
    signal_hint: str | None
    notes: list[str]
    approx: list[str]
    params: set[str]
    preds: dict[str, Any]  # normalised predicate name -> mapped formula node (or _Unmappable reason str)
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
    from specloco.stl import parse_formula

    # canonical alias expressions are expressions; wrap in a dummy comparison to reuse the parser
    node = parse_formula(f"{text} <= 0")
    return node.terms[0]


class _Resolved:
    """A name resolved to an expression; ``signal`` is False for parameters."""

    def __init__(self, expr, signal: bool):
        self.expr = expr
        self.signal = signal


def _resolve(name: str, env: _Env):
    """Resolve one identifier to an expression, recording notes; raise _Unmappable with the reason."""
    if name in env.signals:
        return _Resolved(ast.Var(name), True)
    if name in env.defs and name not in env.resolving and len(env.resolving) < 6:
        rhs = env.defs[name]
        try:
            parsed = parse_lenient(rhs)
        except LenientParseError as err:
            raise _Unmappable(f"definition of {name!r} ({rhs!r}) cannot be read: {err}") from None
        if isinstance(parsed.node, (ast.FORMULA_TYPES, PredRef)):
            raise _Unmappable(f"definition of {name!r} ({rhs!r}) is a condition, not a quantity")
        sub = dataclasses.replace(env, resolving=env.resolving + (name,))
        expr = _simplify(_map_expr(parsed.node, sub, top_signal=True))
        if not _has_signal(expr, env.signals):
            raise _Unmappable(f"definition of {name!r} ({rhs!r}) uses no registry signal")
        from specloco.stl.printer import format_node

        env.notes.append(f"{name} defined by the model as {rhs.strip()} → {format_node(expr)}")
        return _Resolved(expr, True)
    alias = lookup_alias(name)
    if alias is not None and all(s in env.signals for s in _names(_parse_canon(alias.expr))):
        expr = _parse_canon(alias.expr)
        if alias.expr != name:
            env.notes.append(f"{name} → {alias.expr} (alias)")
        if alias.kind == "approximate":
            env.approx.append(f"{name} → {alias.expr}: {alias.note}")
        return _Resolved(expr, True)
    unmeasured = lookup_unmeasured(name)
    if unmeasured is not None:
        reason, closest = unmeasured
        hint = f" (closest registry signal: {closest})" if closest else ""
        raise _Unmappable(f"signal {name!r}: {reason}{hint}")
    is_hinted_signal = env.signal_hint is not None and norm_key(env.signal_hint) == norm_key(name)
    if not is_hinted_signal and (name in env.declared or _looks_like_parameter(name)):
        p = _param_name(name, env.signals)
        env.params.add(p)
        return _Resolved(ast.Var(p), False)
    return None  # undecided: the comparison decides (parameter beside a signal, else unknown signal)


def _walk(node):
    """Pre-order walk of an STL AST that may contain :class:`PredRef` leaves."""
    stack = [node]
    while stack:
        n = stack.pop()
        yield n
        if not isinstance(n, PredRef):
            stack.extend(reversed(ast.children(n)))


def _names(node) -> set[str]:
    return {n.name for n in _walk(node) if isinstance(n, ast.Var)}


def _has_signal(node, signals: Collection[str]) -> bool:
    return any(n in signals for n in _names(node))


def _map_expr(node, env: _Env, *, top_signal: bool = False):
    """Map every identifier of an expression; undecided names become parameters only if allowed."""
    if isinstance(node, ast.Num):
        return node
    if isinstance(node, ast.Var):
        r = _resolve(node.name, env)
        if r is None:
            raise _Undecided(node.name)
        return r.expr
    if isinstance(node, ast.Neg):
        return ast.Neg(_map_expr(node.operand, env))
    if isinstance(node, ast.BinOp):
        return ast.BinOp(node.op, _map_expr(node.left, env), _map_expr(node.right, env))
    if isinstance(node, ast.Call):
        return ast.Call(node.fn, tuple(_map_expr(a, env) for a in node.args))
    raise _Unmappable(f"unexpected expression {node!r}")


class _Undecided(Exception):
    def __init__(self, name: str):
        super().__init__(name)
        self.name = name


def _map_terms(terms, env: _Env):
    """Map the terms of one comparison; names still undecided become parameters if a signal is there."""
    undecided: set[str] = set()
    for _ in range(8):
        try:
            return tuple(_map_expr(t, env) for t in terms)
        except _Undecided as u:
            if u.name in undecided:
                raise _Unmappable(
                    f"unknown signal {u.name!r} (not a registry signal, alias or definition)"
                    f"{_suggest(u.name, env.signals)}"
                ) from None
            undecided.add(u.name)
            env.declared.add(u.name)  # provisionally a parameter; checked by the caller
    raise _Unmappable("too many unresolved names")


def _simplify(node):
    """abs(abs(x)) → abs(x); |vx - vx_cmd| → vx_error (and vy, wz); max(|roll|, |pitch|) → tilt; the
    sum of the four foot contacts → contact_count."""
    if isinstance(node, ast.Call):
        args = tuple(_simplify(a) for a in node.args)
        node = ast.Call(node.fn, args)
        if node.fn == "abs" and isinstance(args[0], ast.Call) and args[0].fn == "abs":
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
        return node
    if isinstance(node, ast.BinOp):
        node = ast.BinOp(node.op, _simplify(node.left), _simplify(node.right))
        leaves = _sum_leaves(node)
        if leaves is not None and sorted(leaves) == ["contact_fl", "contact_fr", "contact_hl", "contact_hr"]:
            return ast.Var("contact_count")
        return node
    if isinstance(node, ast.Neg):
        return ast.Neg(_simplify(node.operand))
    return node


def _sum_leaves(node) -> list[str] | None:
    if isinstance(node, ast.Var):
        return [node.name]
    if isinstance(node, ast.BinOp) and node.op == "+":
        a, b = _sum_leaves(node.left), _sum_leaves(node.right)
        return a + b if a is not None and b is not None else None
    return None


def _map_compare(node: ast.Compare, env: _Env) -> ast.Compare:
    before = set(env.declared)
    terms = tuple(_simplify(t) for t in _map_terms(node.terms, env))
    provisional = env.declared - before
    if not any(_has_signal(t, env.signals) for t in terms):
        from specloco.stl.printer import format_node

        names = sorted(_names(node))
        if provisional:
            unknown = sorted(provisional)
            raise _Unmappable(
                f"unknown signal {unknown[0]!r} (not a registry signal, alias or definition)"
                f"{_suggest(unknown[0], env.signals)}"
            )
        raise _Unmappable(f"'{format_node(node)}' compares no registry signal (names: {', '.join(names)})")
    for n in sorted(provisional):
        env.notes.append(f"{n} is not a signal; treated as a parameter")
        env.params.add(_param_name(n, env.signals))
    # a one-sided upper bound on a signed attitude/effort signal bounds its magnitude
    if len(terms) == 2:
        ops = node.ops
        sig_i = 0 if ops[0] == "<=" else 1  # the side that must be small
        other = terms[1 - sig_i]
        t = terms[sig_i]
        if isinstance(t, ast.Var) and t.name in MAGNITUDE_OF and not _has_signal(other, env.signals):
            repl = _parse_canon(MAGNITUDE_OF[t.name])
            env.notes.append(f"upper bound on signed {t.name} read as a bound on {MAGNITUDE_OF[t.name]}")
            terms = tuple(repl if i == sig_i else x for i, x in enumerate(terms))
    return ast.Compare(terms, node.ops)


def _map_formula(node, env: _Env):
    if isinstance(node, PredRef):
        key = norm_key(node.name)
        if key in env.preds:
            target = env.preds[key]
            if isinstance(target, str):
                raise _Unmappable(f"uses predicate {node.name!r}, which is not mapped: {target}")
            env.notes.append(f"predicate name {node.name!r} used as an atom replaced by its predicate")
            return target
        r = None
        try:
            r = _resolve(node.name, env)
        except _Unmappable:
            pass
        if r is not None and r.signal:
            raise _Unmappable(f"signal {node.name!r} is used as a condition without a comparison")
        raise _Unmappable(f"{node.name!r} is used as a condition but is neither a predicate name nor a comparison")
    if isinstance(node, ast.Compare):
        return _map_compare(node, env)
    if isinstance(node, ast.Not):
        return ast.Not(_map_formula(node.operand, env))
    if isinstance(node, ast.And):
        return ast.And(tuple(_map_formula(o, env) for o in node.operands))
    if isinstance(node, ast.Or):
        return ast.Or(tuple(_map_formula(o, env) for o in node.operands))
    if isinstance(node, ast.Implies):
        return ast.Implies(_map_formula(node.left, env), _map_formula(node.right, env))
    if isinstance(node, (ast.Always, ast.Eventually)):
        lo, hi = _map_bound(node.lo, env), _map_bound(node.hi, env)
        if isinstance(lo, str):
            env.notes.append(f"window lower bound {node.lo!r} set to 0")
            lo = 0
        return type(node)(lo, hi, _map_formula(node.operand, env))
    if isinstance(node, ast.EXPR_TYPES):
        raise _Unmappable("an arithmetic expression is used as a condition")
    raise _Unmappable(f"unsupported construct {type(node).__name__}")


def _map_bound(b, env: _Env):
    if isinstance(b, int) or b == "H":
        return b
    env.notes.append(f"window symbol {b} → H (one robustness horizon per run)")
    return "H"


def _has_temporal(node) -> bool:
    return any(isinstance(n, (ast.Always, ast.Eventually)) for n in _walk(node))


def _split_units(node) -> list[tuple[type | None, Any, Any, Any]]:
    """Split a group formula into conjunct units ``(temporal type, lo, hi, atom)``."""
    if isinstance(node, ast.And):
        out = []
        for o in node.operands:
            out += _split_units(o)
        return out
    if isinstance(node, (ast.Always,)) and isinstance(node.operand, ast.And) and not any(
        _has_temporal(o) for o in node.operand.operands
    ):
        return [(ast.Always, node.lo, node.hi, o) for o in node.operand.operands]
    if isinstance(node, (ast.Always, ast.Eventually)) and not _has_temporal(node.operand):
        return [(type(node), node.lo, node.hi, node.operand)]
    return [(None, None, None, node)]


# --------------------------------------------------------------------------------------------------
# Predicates → candidate specs


@dataclass
class _Cand:
    name: str
    path: str
    original: str
    group_hint: str | None
    mode_raw: Any
    combined: bool
    reason: str
    atom: Any = None  # mapped formula node without the temporal wrapper (None if unmapped)
    wrapped: Any = None  # the final formula node
    notes: list[str] = field(default_factory=list)
    approx: list[str] = field(default_factory=list)
    params: set[str] = field(default_factory=set)
    problem: str | None = None
    orig_key: str | None = None
    category: str | None = None


def _form_from_fields(p: _Pred) -> tuple[str | None, list[str]]:
    """Rebuild a predicate from signal/operator/parameters when no symbolic form is given."""
    if not p.signal or not p.operator:
        return None, []
    sig = p.signal.strip()
    names = [x.split("=")[0].strip() for x in p.params if x.split("=")[0].strip() != sig]
    op = norm_key(p.operator)
    notes = [f"no symbolic form; rebuilt from signal {sig!r}, operator {p.operator!r} and parameters"]
    if op in ("between", "range", "in", "in_range", "within", "bounded", "two_sided", "interval") or (
        len(names) == 2 and op in ("", "le_le", "leq_leq")
    ):
        if len(names) == 2:
            return f"{names[0]} <= {sig} <= {names[1]}", notes
        return None, []
    if len(names) != 1:
        return None, []
    if op in ("le", "leq", "lt", "max", "upper", "at_most", "less", "less_than", "below") or p.operator.strip() in ("<=", "<", "≤"):
        return f"{sig} <= {names[0]}", notes
    if op in ("ge", "geq", "gt", "min", "lower", "at_least", "greater", "greater_than", "above") or p.operator.strip() in (">=", ">", "≥"):
        return f"{sig} >= {names[0]}", notes
    return None, []


def _operator_note(p: _Pred, node) -> list[str]:
    if not p.operator or not isinstance(node, ast.Compare):
        return []
    op = p.operator.strip()
    two_sided = len(node.ops) == 2
    if two_sided and op in ("<=", ">=", "<", ">", "≤", "≥", "leq", "geq"):
        return [f"operator field {op!r} disagrees with the two-sided form; the form was used"]
    return []


def _group_by_signals(node, signals_kind: dict[str, str]) -> str:
    names = _names(node)
    if names & _TRACKING_SIGNALS:
        return "tracking"
    if any(signals_kind.get(n) == "window" for n in names):
        return "pattern"
    return "safety"


def import_llm_output(
    source: str | Path | dict | list,
    setting: str,
    *,
    name: str | None = None,
    signals: Collection[str] | None = None,
    metadata: dict[str, Any] | None = None,
) -> ImportResult:
    """Import a recorded LLM output.

    Args:
        source: a JSON file path, JSON text (fences/prose tolerated) or the decoded data.
        setting: ``ga`` (gait-agnostic: gait-specific predicates are not imported) or ``mg``.
        name: spec-set name (default: the file stem, or ``imported-<setting>``).
        signals: allowed signal names (default: the registry).
        metadata: extra provenance merged into the spec set's metadata (model, origin ...).

    Returns:
        :class:`ImportResult`; ``spec_set`` is ``None`` when no predicate could be mapped.

    Raises:
        ImportFormatError: not JSON, or no predicate/formula anywhere in it.
    """
    from specloco.stl import SpecSet, format_formula, parse_formula
    from specloco.stl.errors import SpecError
    from specloco.vocab import SettingError, normalize_setting

    try:
        setting = normalize_setting(setting)
    except SettingError as err:
        raise LLMConfigError(str(err)) from None
    data, label, digest = _load_source(source)
    if signals is None:
        from specloco.env.signals import SIGNALS

        signals_kind = {n: s.kind for n, s in SIGNALS.items()}
    else:
        signals_kind = {n: "step" for n in signals}
        try:
            from specloco.env.signals import SIGNALS

            signals_kind.update({n: s.kind for n, s in SIGNALS.items() if n in signals_kind})
        except ImportError:
            pass
    sigset = frozenset(signals_kind)
    groups, warnings, file_defs = _collect(data)
    if not groups:
        raise ImportFormatError(
            f"{label}: no predicates or formulas found (top-level keys: "
            f"{', '.join(map(str, data)) if isinstance(data, dict) else type(data).__name__})"
        )
    set_name = name or (snake_name(Path(label).stem).replace("_", "-") if not label.startswith("<") else f"imported-{setting}")

    cands: list[_Cand] = []
    for g in groups:
        cands += _group_candidates(g, setting, sigset, file_defs)

    # decide group/mode, dedupe, name, build specs
    from specloco.stl import ParamRule, Spec

    reports: list[PredicateReport] = []
    specs: list[Any] = []
    seen_formula: dict[tuple[str, str | None], str] = {}
    seen_orig: dict[str, str] = {}
    used_names: set[str] = set()
    ordered = [c for c in cands if not c.combined] + [c for c in cands if c.combined]
    for c in ordered:
        ok, mode = normalize_mode(c.mode_raw)
        problem = c.problem
        if problem is None and not ok:
            problem = f"gait family {c.mode_raw!r} is not one of walking_trot, trot, bound"
        if problem is None and setting == "ga" and mode is not None:
            problem = f"gait-specific ({c.mode_raw}) predicate; the gait-agnostic setting has no gait modes"
        if setting == "ga":
            mode = None
        text = format_formula(c.wrapped) if c.wrapped is not None and problem is None else None
        if c.combined:
            key_f = (text, mode) if text else None
            dup_of = (seen_formula.get((text, mode)) or seen_formula.get((text, None))) if key_f else None
            if dup_of is None and c.orig_key:
                dup_of = seen_orig.get(c.orig_key)
            if dup_of is not None:
                reports.append(PredicateReport(c.name, c.path, c.original, "duplicate", reason=f"repeats {dup_of}"))
                continue
        elif text is not None and ((text, mode) in seen_formula or (text, None) in seen_formula):
            dup = seen_formula.get((text, mode)) or seen_formula[(text, None)]
            reports.append(PredicateReport(c.name, c.path, c.original, "duplicate", reason=f"same formula as spec {dup}"))
            continue
        if problem is not None or text is None:
            reports.append(
                PredicateReport(c.name, c.path, c.original, "unmapped", mode=mode, notes=tuple(c.notes),
                                reason=problem or "could not be mapped")
            )
            if c.orig_key:
                seen_orig.setdefault(c.orig_key, f"unmapped predicate {c.name}")
            continue
        group = c.group_hint or _category_group(c.category) or _group_by_signals(c.wrapped, signals_kind)
        spec_name = _unique(snake_name(c.name), mode, used_names)
        used_names.add(spec_name)
        params = sorted(p for p in (_names(c.wrapped) - sigset))
        description = c.reason.strip()
        where = f"[imported from {c.path}: {c.original.strip()}]"
        description = f"{description} {where}".strip()
        try:
            parse_formula(text)
        except SpecError as err:  # pragma: no cover - the printer's output always parses
            reports.append(PredicateReport(c.name, c.path, c.original, "unmapped", reason=f"internal: {err}"))
            continue
        specs.append(Spec(spec_name, group, text, mode, {p: ParamRule() for p in params}, description))
        status = "approximate" if c.approx else "mapped"
        reports.append(
            PredicateReport(c.name, c.path, c.original, status, spec_name, text, group, mode,
                            tuple(dict.fromkeys(c.notes + [f"approximate: {a}" for a in c.approx])))
        )
        seen_formula[(text, mode)] = spec_name
        if c.orig_key:
            seen_orig.setdefault(c.orig_key, f"spec {spec_name}")

    report = ImportReport(label, digest, setting, set_name, tuple(reports), tuple(warnings))
    if not specs:
        return ImportResult(None, report)
    counts = report.counts()
    meta = {
        "source": "llm-import",
        "source_file": Path(label).name,
        "source_sha256": digest,
        "import_counts": counts,
        "unmapped": [f"{p.name}: {p.reason}" for p in report.unmapped],
        "llm_warnings": list(warnings),
    }
    meta.update(metadata or {})
    from specloco import __version__

    meta.setdefault("importer", f"specloco {__version__} (specloco llm import)")
    spec_set = SpecSet(
        name=set_name,
        setting=setting,
        specs=tuple(specs),
        horizon=None,
        description=f"Imported from {Path(label).name}: {counts['mapped'] + counts['approximate']} specs, "
        f"{counts['unmapped']} predicates not mapped (see the import report).",
        metadata=meta,
    )
    return ImportResult(spec_set, report)


def _category_group(category: str | None) -> str | None:
    if not category:
        return None
    key = norm_key(category)
    for word, grp in (("safe", "safety"), ("track", "tracking"), ("gait", "pattern"), ("pattern", "pattern")):
        if word in key:
            return grp
    return None


def _unique(base: str, mode: str | None, used: set[str]) -> str:
    if base not in used:
        return base
    if mode and f"{base}_{mode}" not in used:
        return f"{base}_{mode}"
    k = 2
    while f"{base}_{k}" in used:
        k += 1
    return f"{base}_{k}"


def _orig_key(node) -> str | None:
    from specloco.stl.printer import format_node

    try:
        return format_node(node)
    except Exception:  # PredRef inside
        return None


def _group_candidates(g: _Group, setting: str, signals: frozenset[str], file_defs: dict[str, str]) -> list[_Cand]:
    """Candidates of one group: its predicates, then the atoms its formula adds."""
    out: list[_Cand] = []
    mapped_by_name: dict[str, Any] = {}
    cand_by_text: dict[str, _Cand] = {}
    pred_cands: list[_Cand] = []
    group_name = snake_name(g.explicit_name or g.key or "group", fallback="group")

    def new_env(p: _Pred | None, notes: list[str], approx: list[str], params: set[str]) -> _Env:
        defs = dict(file_defs)
        declared: set[str] = set()
        hint = None
        if p is not None:
            for item in p.params:
                sd = split_definition(item)
                if sd:
                    defs[sd[0]] = sd[1]
                elif re.fullmatch(r"\s*[A-Za-z_][A-Za-z0-9_]*\s*", item or ""):
                    declared.add(item.strip())
            if p.signal and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", p.signal.strip()):
                hint = p.signal.strip()
        return _Env(signals, defs, declared, hint, notes, approx, params, mapped_by_name)

    for i, p in enumerate(g.preds):
        name = p.name or f"{group_name}_{i + 1}"
        c = _Cand(name, p.path, p.form or "", g.group, g.mode_raw, g.combined, p.reason, category=p.signal)
        form = p.form
        if not form:
            form, notes = _form_from_fields(p)
            c.notes += notes
            c.original = form or json.dumps(p.raw)[:200]
        if not form:
            c.problem = "no symbolic form, and signal/operator/parameters do not define a comparison"
            mapped_by_name[norm_key(name)] = c.problem
            pred_cands.append(c)
            continue
        try:
            parsed = parse_lenient(form)
        except LenientParseError as err:
            c.problem = f"cannot be read: {err}"
            mapped_by_name[norm_key(name)] = c.problem
            pred_cands.append(c)
            continue
        c.notes += list(parsed.notes)
        c.orig_key = _orig_key(_strip_temporal(parsed.node))
        env = new_env(p, c.notes, c.approx, c.params)
        try:
            node = _map_formula(parsed.node, env)
        except _Unmappable as err:
            c.problem = str(err)
            mapped_by_name[norm_key(name)] = c.problem
            pred_cands.append(c)
            continue
        c.notes += _operator_note(p, node)
        c.atom = node
        mapped_by_name[norm_key(name)] = node
        pred_cands.append(c)

    consumed: set[int] = set()
    formula_cands: list[_Cand] = []
    if g.formula:
        try:
            parsed = parse_lenient(g.formula)
            units = _split_units(parsed.node)
            fnotes = list(parsed.notes)
        except LenientParseError as err:
            units, fnotes = [], []
            c = _Cand(f"{group_name}_formula", g.formula_path, g.formula, g.group, g.mode_raw, g.combined,
                      g.description, problem=f"group formula cannot be read: {err}")
            formula_cands.append(c)
        # index predicate atoms by canonical text for matching formula conjuncts
        for idx, pc in enumerate(pred_cands):
            if pc.atom is not None:
                from specloco.stl.printer import format_node

                cand_by_text.setdefault(format_node(_strip_temporal(pc.atom)), pc)
        for k, (kind, lo, hi, atom) in enumerate(units):
            notes: list[str] = list(fnotes)
            approx: list[str] = []
            params: set[str] = set()
            matched: _Cand | None = None
            if isinstance(atom, PredRef):
                for pc in pred_cands:
                    if norm_key(pc.name) == norm_key(atom.name):
                        matched = pc
                        break
            env = new_env(None, notes, approx, params)
            if matched is None:
                try:
                    mapped_atom = _map_formula(atom, env)
                except _Unmappable as err:
                    okey = _orig_key(atom)
                    # an unmappable conjunct that is also a listed predicate is reported once, there
                    if any(pc.orig_key == okey and okey for pc in pred_cands):
                        for idx, pc in enumerate(pred_cands):
                            if pc.orig_key == okey:
                                consumed.add(idx)
                        continue
                    formula_cands.append(
                        _Cand(f"{group_name}_{k + 1}", g.formula_path, _orig_key(atom) or g.formula, g.group,
                              g.mode_raw, g.combined, g.description, notes=notes, problem=str(err), orig_key=okey)
                    )
                    continue
                from specloco.stl.printer import format_node

                matched = cand_by_text.get(format_node(_strip_temporal(mapped_atom)))
                if matched is None:
                    cname = group_name if len(units) == 1 and not g.preds else f"{group_name}_{k + 1}"
                    c = _Cand(cname, g.formula_path, _orig_key(atom) or g.formula, g.group,
                              g.mode_raw, g.combined, g.description, atom=mapped_atom, notes=notes, approx=approx,
                              params=params, orig_key=_orig_key(atom))
                    if g.preds:
                        c.notes.append("appears only in the group formula")
                    c.wrapped = _wrap(mapped_atom, kind, lo, hi, env)
                    formula_cands.append(c)
                    continue
            idx = pred_cands.index(matched)
            consumed.add(idx)
            if matched.atom is not None and matched.wrapped is None:
                wenv = new_env(None, matched.notes, matched.approx, matched.params)
                matched.wrapped = _wrap(matched.atom, kind, lo, hi, wenv)
                matched.notes += [n for n in fnotes if n not in matched.notes]
    for idx, pc in enumerate(pred_cands):
        if pc.atom is not None and pc.wrapped is None:
            env = new_env(None, pc.notes, pc.approx, pc.params)
            pc.wrapped = _wrap(pc.atom, None, None, None, env)
            if g.formula and idx not in consumed:
                pc.notes.append("not used in the group formula; imported as G[0,H](predicate)")
        out.append(pc)
    return out + formula_cands


def _strip_temporal(node):
    while isinstance(node, (ast.Always, ast.Eventually)) and not _has_temporal(node.operand):
        node = node.operand
    return node


def _wrap(atom, kind, lo, hi, env: _Env):
    if _has_temporal(atom):
        return atom
    if kind is None:
        return ast.Always(0, "H", atom)
    lo2, hi2 = _map_bound(lo, env), _map_bound(hi, env)
    if isinstance(lo2, str):
        lo2 = 0
    return kind(lo2, hi2, atom)


def _load_source(source: Any) -> tuple[Any, str, str]:
    if isinstance(source, (dict, list)):
        text = json.dumps(source, sort_keys=True)
        return source, "<data>", hashlib.sha256(text.encode()).hexdigest()
    is_text = isinstance(source, str) and ("\n" in source or source.lstrip()[:1] in "{[`" or len(source) > 1024)
    path = None if is_text else Path(str(source))
    if path is not None:
        try:
            raw = path.read_bytes()
        except OSError as err:
            raise ImportFormatError(f"cannot read {path}: {err.strerror or err}") from None
        label = str(path)
    else:
        raw = str(source).encode("utf-8")
        label = "<text>"
    digest = hashlib.sha256(raw).hexdigest()
    text = raw.decode("utf-8", errors="replace").lstrip("\ufeff")
    try:
        data = json.loads(text)
    except ValueError:
        try:
            data = extract_json(text, want=dict)
        except LLMResponseError as err:
            raise ImportFormatError(f"{label}: not JSON ({err})") from None
    return data, label, digest


def write_import(result: ImportResult, out: str | Path) -> tuple[Path | None, Path, Path]:
    """Write the spec set (if any) to ``out`` and the report beside it (``<stem>.import-report.md``
    and ``.json``); returns the three paths (the first is ``None`` when nothing was imported)."""
    from specloco._io import atomic_write_text
    from specloco.stl import save_spec_set

    out = Path(out)
    stem = out.name[: -len(out.suffix)] if out.suffix else out.name
    md = out.with_name(f"{stem}.import-report.md")
    js = out.with_name(f"{stem}.import-report.json")
    atomic_write_text(md, result.report.to_markdown())
    atomic_write_text(js, json.dumps(result.report.to_dict(), indent=1, ensure_ascii=False) + "\n")
    yaml_path = None
    if result.spec_set is not None:
        yaml_path = save_spec_set(result.spec_set, out)
    return yaml_path, md, js
