"""Predicates → candidate specs, one group at a time.

``G[0,H](a ∧ b ∧ c)`` equals ``G[0,H](a) ∧ G[0,H](b) ∧ G[0,H](c)``, so a group formula is split into
one candidate per conjunct; each can then be fitted and filtered on its own (as the paper's code
filtered per predicate). A conjunct that repeats a listed predicate (by name or by mapped formula)
gives that predicate its window; a conjunct that adds something becomes a candidate of its own. A
formula that does not split (``or``, nested temporal operators) becomes one candidate. Predicate
names used as atoms inside a formula are replaced by their predicate.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from typing import Any

from specloco.llm.aliases import norm_key
from specloco.llm.importers.formats import RawGroup, RawPredicate
from specloco.llm.importers.normalise import has_temporal, node_text, orig_key, split_units, strip_temporal
from specloco.llm.importers.resolve import Scope, Unmappable, map_bound, map_formula
from specloco.llm.lenient import LenientParseError, PredRef, definition_of, parse_lenient, split_definition
from specloco.llm.latex import looks_like_latex
from specloco.llm.notation import symbol_name
from specloco.llm.schema import snake_name
from specloco.stl import ast, format_node


@dataclass
class ImportCandidate:
    """One would-be spec; mutable because its group's formula can still give it a window and notes.

    ``atom`` is the mapped formula without its temporal wrapper, ``wrapped`` the final formula (both
    ``None`` while unmapped), ``problem`` why it cannot be imported, ``orig_key`` the canonical text of
    what the model wrote (to recognise repetitions).
    """

    name: str
    path: str
    original: str
    group_hint: str | None
    mode_raw: Any
    combined: bool
    reason: str
    atom: Any = None
    wrapped: Any = None
    notes: list[str] = field(default_factory=list)
    approx: list[str] = field(default_factory=list)
    params: set[str] = field(default_factory=set)
    problem: str | None = None
    orig_key: str | None = None
    category: str | None = None
    repeats: str | None = None  # what this conjunct only repeats ("unmapped predicate x"): a duplicate
    mode_path: str | None = None  # where the gait mode was read (a regime field, or the key naming the gait)
    per_regime: dict[str, dict[str, tuple[str, float | None]]] = field(default_factory=dict)  # declared per regime
    param_provenance: dict[str, dict[str, Any]] = field(default_factory=dict)  # parameter -> what the answer said
    merged: bool = False  # a per-regime variant folded into another candidate (reported as a duplicate)
    source_text: str = ""  # the predicate's form or the group formula, as written (positions point into it)


def _form_from_fields(p: RawPredicate) -> tuple[str | None, list[str]]:
    """Rebuild a predicate from signal/operator/parameters when no symbolic form is given."""
    if not p.signal or not p.operator:
        return None, []
    sig = p.signal.strip()
    names = [x.split("=")[0].strip() for x in p.params if x.split("=")[0].strip() != sig]
    op = norm_key(p.operator)
    notes = [f"rebuilt from signal {sig!r}, operator {p.operator!r} and parameters"]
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


def _operator_note(p: RawPredicate, node) -> list[str]:
    if not p.operator or not isinstance(node, ast.Compare):
        return []
    op = p.operator.strip()
    two_sided = len(node.ops) == 2
    if two_sided and op in ("<=", ">=", "<", ">", "≤", "≥", "leq", "geq"):
        return [f"operator field {op!r} disagrees with the two-sided form; the form was used"]
    return []


def file_candidates(groups: list[RawGroup], signals: frozenset[str], file_defs: dict[str, str],
                    described: dict[str, str] | None = None) -> list[ImportCandidate]:
    """Candidates of every group: its predicates, then the atoms its formula adds. The predicates of the
    whole file are read first, so that a formula may name a predicate of another group (a combined
    formula naming the shared ones)."""
    known: dict[str, Any] = {}  # normalised predicate name -> mapped node or why unmapped, file-wide
    readers = [_GroupReader(g, signals, file_defs, known, described or {}) for g in groups]
    for reader in readers:
        for i, p in enumerate(reader.g.preds):
            c = reader.read_predicate(i, p)
            reader.mapped_by_name[norm_key(c.name)] = c.atom if c.problem is None else c.problem
            known.setdefault(norm_key(c.name), reader.mapped_by_name[norm_key(c.name)])
            reader.pred_cands.append(c)
    for reader in readers:
        if reader.g.formula:
            reader.read_formula(reader.g.formula)
    out = []
    for reader in readers:
        by_path = {p.path: p for p in reader.g.preds}
        for c in reader.finish():
            c.mode_path = reader.g.mode_path
            pred = by_path.get(c.path)
            c.per_regime = {**reader.g.per_regime, **(pred.per_regime if pred is not None else {})}
            c.source_text = (pred.form if pred is not None else reader.g.formula) or c.original
            out.append(c)
    return out


class _GroupReader:
    """The state of one group while it is read: predicates mapped so far (by normalised name, the
    mapped node or the reason it is unmapped), their candidates, and the formula's own candidates.
    ``known`` holds the predicates of the whole file, by the same key (the group's own come first)."""

    def __init__(self, g: RawGroup, signals: frozenset[str], file_defs: dict[str, str], known: dict[str, Any],
                 described: dict[str, str]):
        self.g = g
        self.signals = signals
        self.file_defs = file_defs
        self.known = known
        self.described = described
        self.name = snake_name(g.explicit_name or g.key or "group", fallback="group")
        self.mapped_by_name: dict[str, Any] = {}
        self.pred_cands: list[ImportCandidate] = []
        self.formula_cands: list[ImportCandidate] = []
        self.consumed: set[int] = set()  # predicates the group formula repeats

    def scope(self, p: RawPredicate | None, notes: list[str], approx: list[str], params: set[str]) -> Scope:
        """The names in scope: the file's definitions, plus the predicate's own definitions, declared
        parameters and signal hint."""
        defs = dict(self.file_defs)
        declared: set[str] = set()
        hint = None
        described = {**self.described, **self.g.described, **(p.described if p is not None else {})}
        for item in [*self.g.params, *(p.params if p is not None else [])]:
            sd = definition_of(item)
            if sd:
                defs[sd[0]] = sd[1]
            elif re.fullmatch(r"\s*[A-Za-z_][A-Za-z0-9_]*\s*", item or ""):
                declared.add(item.strip())
            else:  # a name in LaTeX (``\tau^{\max}``), or a name with its description (``h_min = lowest height``)
                sd = split_definition(item)
                name = symbol_name(sd[0] if sd else item)
                if name:
                    declared.add(name)
        if p is not None and p.signal and re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", p.signal.strip()):
            hint = p.signal.strip()
        for name in declared:
            described.pop(name, None)  # a listed parameter is not a signal, whatever the signals field says
        return Scope(self.signals, defs, declared, hint, notes, approx, params, {**self.known, **self.mapped_by_name},
                     signal_field=p.signal if p is not None else None, reason=p.reason if p is not None else "",
                     listed=frozenset(declared), described=described)

    def read_predicate(self, i: int, p: RawPredicate) -> ImportCandidate:
        g = self.g
        c = ImportCandidate(p.name or f"{self.name}_{i + 1}", p.path, p.form or "", g.group, g.mode_raw, g.combined,
                            p.reason, category=p.signal)
        form = p.form
        if not form:
            form, notes = _form_from_fields(p)
            c.notes += [f"no symbolic form; {n}" for n in notes]
            c.original = form or json.dumps(p.raw)[:200]
        if not form:
            c.problem = "no symbolic form, and signal/operator/parameters do not define a comparison"
            return c
        try:
            parsed = parse_lenient(form)
        except LenientParseError as err:
            # the declared fields often still say what the prose form meant ("x ≈ π (mod 2π) ...")
            rebuilt, notes = _form_from_fields(p)
            if rebuilt is None:
                c.problem = f"cannot be read: {err}"
                return c
            c.notes += [f"symbolic form cannot be read ({err}); {n}: {rebuilt}" for n in notes]
            try:
                parsed = parse_lenient(rebuilt)
            except LenientParseError as err2:
                c.problem = f"cannot be read: {err}; nor the form rebuilt from its fields: {err2}"
                return c
        c.notes += list(parsed.notes)
        c.orig_key = orig_key(strip_temporal(parsed.node))
        try:
            node = map_formula(parsed.node, self.scope(p, c.notes, c.approx, c.params))
        except Unmappable as err:
            c.problem = str(err)
            return c
        c.notes += _operator_note(p, node)
        c.atom = node
        return c

    def read_formula(self, formula: str) -> None:
        g = self.g
        try:
            parsed = parse_lenient(formula)
        except LenientParseError as err:
            self.formula_cands.append(
                ImportCandidate(f"{self.name}_formula", g.formula_path, formula, g.group, g.mode_raw, g.combined,
                                g.description, problem=f"group formula cannot be read: {err}")
            )
            return
        units = split_units(parsed.node)
        by_text: dict[str, ImportCandidate] = {}  # predicate atoms by canonical text, to match conjuncts
        for pc in self.pred_cands:
            if pc.atom is not None:
                by_text.setdefault(format_node(strip_temporal(pc.atom)), pc)
        for k, unit in enumerate(units):
            self.read_unit(k, unit, len(units), list(parsed.notes), by_text)

    def read_unit(self, k: int, unit, n_units: int, fnotes: list[str], by_text: dict[str, ImportCandidate]) -> None:
        """One conjunct ``(temporal type, lo, hi, atom)`` of the group formula."""
        kind, lo, hi, atom = unit
        if kind is not None and has_temporal(atom):
            self.read_nested_unit(k, unit, n_units, fnotes, by_text)
            return
        notes, approx, params = list(fnotes), [], set()
        matched = None
        if isinstance(atom, PredRef):
            matched = next((pc for pc in self.pred_cands if norm_key(pc.name) == norm_key(atom.name)), None)
        okey = orig_key(atom)
        if matched is None and okey:  # written as a listed predicate is: that predicate, however it mapped
            matched = next((pc for pc in self.pred_cands if pc.orig_key == okey), None)
        scope = self.scope(None, notes, approx, params)
        if matched is None:
            try:
                mapped = map_formula(atom, scope)
            except Unmappable as err:
                self.add_unmappable(k, atom, notes, str(err))
                return
            matched = by_text.get(format_node(strip_temporal(mapped)))
            if matched is not None:
                matched.approx += [a for a in approx if a not in matched.approx]
            if matched is None:
                g = self.g
                name = self.name if n_units == 1 and not g.preds else f"{self.name}_{k + 1}"
                written = g.formula.strip() if n_units == 1 and looks_like_latex(g.formula) else okey or g.formula
                c = ImportCandidate(name, g.formula_path, written, g.group, g.mode_raw, g.combined,
                                    g.description, atom=mapped, notes=notes, approx=approx, params=params, orig_key=okey)
                if g.preds:
                    c.notes.append("appears only in the group formula")
                c.wrapped = _wrap(mapped, kind, lo, hi, scope)
                self.formula_cands.append(c)
                return
        self.consumed.add(self.pred_cands.index(matched))
        if matched.atom is not None and matched.wrapped is None:
            matched.wrapped = _wrap(matched.atom, kind, lo, hi, self.scope(None, matched.notes, matched.approx,
                                                                            matched.params))
            matched.notes += [n for n in fnotes if n not in matched.notes]

    def read_nested_unit(self, k: int, unit, n_units: int, fnotes: list[str],
                         by_text: dict[str, ImportCandidate]) -> None:
        """A conjunct with a temporal operator inside (``G[0,H](F[0,h](contact_FL))``): the predicate it
        holds, if any, takes the whole nesting as its formula (it is not imported as ``G[0,H](predicate)``
        besides); otherwise it is a spec of its own."""
        kind, lo, hi, atom = unit
        notes, approx, params = list(fnotes), [], set()
        scope = self.scope(None, notes, approx, params)
        try:
            mapped = map_formula(atom, scope)
        except Unmappable as err:
            self.add_unmappable(k, atom, notes, str(err))
            return
        wrapped = _wrap_outer(mapped, kind, lo, hi, scope)
        matched = by_text.get(format_node(strip_temporal(mapped)))
        if matched is not None and matched.wrapped is None:
            self.consumed.add(self.pred_cands.index(matched))
            matched.wrapped = wrapped
            matched.approx += [a for a in approx if a not in matched.approx]
            matched.notes += [n for n in notes if n not in matched.notes]
            matched.notes.append(f"the group formula holds it as {format_node(wrapped)}")
            return
        g = self.g
        okey = orig_key(atom)
        name = self.name if n_units == 1 and not g.preds else f"{self.name}_{k + 1}"
        c = ImportCandidate(name, g.formula_path, okey or g.formula, g.group, g.mode_raw, g.combined, g.description,
                            atom=mapped, notes=notes, approx=approx, params=params, orig_key=okey)
        if g.preds:
            c.notes.append("appears only in the group formula")
        c.wrapped = wrapped
        self.formula_cands.append(c)

    def add_unmappable(self, k: int, atom, notes: list[str], problem: str) -> None:
        g = self.g
        okey = orig_key(atom)
        if okey and any(pc.orig_key == okey for pc in self.pred_cands):
            # an unmappable conjunct that is also a listed predicate is reported once, there
            self.consumed.update(i for i, pc in enumerate(self.pred_cands) if pc.orig_key == okey)
            return
        repeats = None
        if isinstance(atom, PredRef) and isinstance(self.known.get(norm_key(atom.name)), str):
            repeats = f"unmapped predicate {atom.name}"  # reported as unmapped where it is defined
        self.formula_cands.append(
            ImportCandidate(f"{self.name}_{k + 1}", g.formula_path, okey or node_text(atom), g.group, g.mode_raw,
                            g.combined, g.description, notes=notes, problem=problem, orig_key=okey, repeats=repeats)
        )

    def finish(self) -> list[ImportCandidate]:
        """Every mapped predicate the formula did not wrap is imported as ``G[0,H](predicate)``."""
        for idx, pc in enumerate(self.pred_cands):
            if pc.atom is not None and pc.wrapped is None:
                pc.wrapped = _wrap(pc.atom, None, None, None, self.scope(None, pc.notes, pc.approx, pc.params))
                if self.g.formula and idx not in self.consumed:
                    pc.notes.append("not used in the group formula; imported as G[0,H](predicate)")
        return self.pred_cands + self.formula_cands


def _wrap_outer(node, kind, lo, hi, scope: Scope):
    """``kind[lo,hi](node)`` whatever ``node`` holds (its window symbols mapped as :func:`_wrap` does)."""
    lo2, hi2 = map_bound(lo, scope), map_bound(hi, scope)
    return kind(0 if isinstance(lo2, str) else lo2, hi2, node)


def _wrap(atom, kind, lo, hi, scope: Scope):
    if has_temporal(atom):
        return atom
    if kind is None:
        return ast.Always(0, "H", atom)
    lo2, hi2 = map_bound(lo, scope), map_bound(hi, scope)
    if isinstance(lo2, str):
        lo2 = 0
    return kind(lo2, hi2, atom)
