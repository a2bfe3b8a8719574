"""Regimes of the candidates: regime lists (one spec per regime), and per-regime parameters.

A spec's regime field may name several regimes (``[trot, bound]``, ``"walking_trot, trot"``) or all
of them (``all``, ``all regimes``); :func:`expand_regime_lists` makes one candidate per named regime
(a gait-agnostic import reports such a spec as gait-specific), one shared candidate when every regime
is named, and reports a name that is not one of ours with the place it was given.

:func:`apply_regime_tags` reads parameters tagged with a regime (:func:`specloco.llm.regimes.split_tag`:
``eps_v^{wt}`` → ``eps_v_wt``, ``eps_vx_trot``):

* a spec whose tagged parameters name one regime applies in that regime (a spec given for all regimes
  becomes that regime's spec; one given for another regime, or with tags of several regimes, or a tag
  of a gait that is not ours, is not imported, with the tag and its position in the formula);
* specs that differ only in their tags and cover every regime become **one** shared spec whose
  parameter (the tag removed) has one value per regime: ``specloco fit`` fits a shared spec of a
  gait-aware set per regime (the spec file's ``values``); in a gait-agnostic import, one value. The
  others are reported as duplicates of it. Specs covering some regimes only stay regime-specific;
* a shared spec's parameter that the parameters field gives per regime (``eps_v^{wt}``, ``eps_v^{tr}``,
  ``eps_v^{bd}``, or ``eps_v: {walking_trot: 0.2, ...}``) is noted: it is fitted per regime, and the
  answer's numbers, if any, are kept in the parameter's provenance (thresholds are fitted, not taken
  from the answer).

Every such decision is a note (or the reason) in the import report.
"""

from __future__ import annotations

import copy
import re
from typing import Any

from specloco.llm.importers.candidates import ImportCandidate
from specloco.llm.importers.normalise import var_names
from specloco.llm.regimes import Tag, read_regimes, split_tag
from specloco.llm.schema import normalize_mode
from specloco.stl import ast, format_formula
from specloco.vocab import GAITS

_SEPARATORS = re.compile(r"[,;&+]|\band\b", re.IGNORECASE)


def _needs_reading(raw: Any) -> bool:
    if isinstance(raw, (list, tuple)):
        return True
    if isinstance(raw, str):
        return bool(_SEPARATORS.search(raw)) or not normalize_mode(raw)[0]
    return False


def expand_regime_lists(cands: list[ImportCandidate], setting: str) -> list[ImportCandidate]:
    """The candidates with every regime list read (see the module docstring)."""
    out: list[ImportCandidate] = []
    for c in cands:
        if not _needs_reading(c.mode_raw):
            out.append(c)
            continue
        raw = list(c.mode_raw) if isinstance(c.mode_raw, tuple) else c.mode_raw
        read = read_regimes(raw)
        if read.problem is not None:
            if isinstance(raw, str) and not _SEPARATORS.search(raw):
                out.append(c)  # one unknown name: reported as before ("gait family ... is not one of ...")
                continue
            where = f" (the regime given at {c.mode_path})" if c.mode_path else ""
            c.problem = c.problem or f"{read.problem}{where}"
            c.mode_raw = None
            out.append(c)
            continue
        if read.note:
            c.notes.append(read.note)
        if read.modes is None or len(read.modes) == 1:
            c.mode_raw = None if read.modes is None else read.modes[0]
            out.append(c)
            continue
        if setting == "ga" or c.problem is not None:  # one row: gait-specific, or not imported anyway
            c.problem = c.problem or (f"gait-specific ({', '.join(read.modes)}) predicate; the gait-agnostic "
                                      "setting has no gait modes")
            c.mode_raw = None
            out.append(c)
            continue
        for mode in read.modes:
            one = copy.copy(c)
            one.notes, one.approx, one.params = list(c.notes), list(c.approx), set(c.params)
            one.param_provenance = dict(c.param_provenance)
            one.name, one.mode_raw = f"{c.name}_{mode}", mode
            one.notes.append(f"regime list {raw!r}: one spec per regime ({', '.join(read.modes)})")
            out.append(one)
    return out


def _position(tag: Tag, written: str) -> str:
    """Where the tag stands in the formula as written (``trot`` in ``\\epsilon^{\\mathrm{trot}}``)."""
    m = re.search(r"(?<![A-Za-z])" + re.escape(tag.tag) + r"(?![A-Za-z])", written, re.IGNORECASE)
    return f"{tag.tag!r} at position {m.start() + 1} in {written!r}" if m else f"{tag.tag!r} in {written!r}"


def _rename(node, names: dict[str, str]):
    """``node`` with the variables in ``names`` renamed."""
    if isinstance(node, ast.Var):
        return ast.Var(names.get(node.name, node.name))
    return ast.map_children(node, lambda child: _rename(child, names))


def apply_regime_tags(cands: list[ImportCandidate], setting: str, signals) -> list[ImportCandidate]:
    """Read the regime tags of each candidate's parameters, then fold per-regime families (module docstring)."""
    tagged: dict[int, dict[str, Tag]] = {}
    for c in cands:
        if c.problem is not None or c.wrapped is None or c.combined:
            continue
        tags = {t.name: t for t in (split_tag(p) for p in sorted(var_names(c.wrapped) - set(signals))) if t}
        if tags:
            _one_regime(c, tags)
            ok, mode = normalize_mode(c.mode_raw)
            if c.problem is None and ok and mode is not None:  # an unknown regime field is reported later
                tagged[id(c)] = tags
        if c.problem is None:
            _declared(c, setting)
    _fold_families([c for c in cands if id(c) in tagged], tagged, setting)
    return cands


def _one_regime(c: ImportCandidate, tags: dict[str, Tag]) -> None:
    """Check that the tags name one of our regimes, and the spec's own; a shared spec becomes that regime's."""
    foreign = [t for t in tags.values() if t.regime is None]
    if foreign:
        t = foreign[0]
        c.problem = (f"parameter {t.name!r} is tagged with the regime {_position(t, c.source_text or c.original)}, which is not one "
                     f"of {', '.join(GAITS)}")
        return
    regimes = sorted({t.regime for t in tags.values()})
    if len(regimes) > 1:
        c.problem = (f"parameters tagged with several regimes in one formula ({', '.join(sorted(tags))}: "
                     f"{', '.join(regimes)}); write one spec per regime")
        return
    regime = regimes[0]
    ok, mode = normalize_mode(c.mode_raw)
    if ok and mode is None:
        c.mode_raw = regime
        c.notes.append(f"parameter {', '.join(sorted(tags))} tagged {regime}: the spec applies in {regime}")
    elif ok and mode != regime:
        t = next(iter(tags.values()))
        c.problem = (f"parameter {t.name!r} is tagged {regime} ({_position(t, c.source_text or c.original)}) but the spec is for "
                     f"{mode}")


def _declared(c: ImportCandidate, setting: str) -> None:
    """A parameter the answer's parameters field gives per regime (a note, and its provenance)."""
    if not c.per_regime:
        return
    ok, mode = normalize_mode(c.mode_raw)
    for p in sorted(var_names(c.wrapped)):
        given = c.per_regime.get(p)
        if not given:
            continue
        order = sorted(given, key=GAITS.index)
        numbers = {r: given[r][1] for r in order if given[r][1] is not None}
        names = [given[r][0] for r in order]
        written = (f"as {', '.join(names)}" if len(set(names)) == len(names) else f"for {', '.join(order)}")
        if numbers:
            written += f"; the answer's values {', '.join(f'{r} {v:g}' for r, v in numbers.items())} are kept in its provenance"
        if not (ok and mode is None):
            c.notes.append(f"parameter {p} is given per regime ({written}); this spec is for {mode}")
        elif setting == "ga":
            c.notes.append(f"parameter {p} is given per regime ({written}); the gait-agnostic setting fits one value")
        else:
            c.notes.append(f"parameter {p} is given per regime ({written}): one value per regime (specloco fit "
                           "fits a shared spec of a gait-aware set per regime)")
        c.param_provenance[p] = {"per_regime_in_answer": {r: w for r, (w, _v) in given.items()},
                                 **({"answer_values": numbers} if numbers else {})}


def _fold_families(cands: list[ImportCandidate], tagged: dict[int, dict[str, Tag]], setting: str) -> None:
    """Specs equal once their tags are removed, one per regime for every regime → one shared spec."""
    families: dict[tuple[str, str | None], list[ImportCandidate]] = {}
    for c in cands:
        names = {n: t.base for n, t in tagged[id(c)].items()}
        key = (format_formula(_rename(c.wrapped, names)), c.group_hint)
        families.setdefault(key, []).append(c)
    for (_text, _grp), members in families.items():
        modes = [normalize_mode(c.mode_raw)[1] for c in members]
        if sorted(modes, key=GAITS.index) != list(GAITS):
            if len(members) > 1:  # one spec whose tag agrees with its regime (duty_factor_min_walk): nothing to say
                covered = ", ".join(m for m in GAITS if m in modes)
                for c in members:
                    c.notes.append(f"tagged for {covered} only (not every regime): kept as a regime-specific spec")
            continue
        members.sort(key=lambda c: cands.index(c))
        keep = members[0]
        renames = {n: t.base for n, t in tagged[id(keep)].items()}
        per_param: dict[str, dict[str, str]] = {}
        for c in members:
            mode = normalize_mode(c.mode_raw)[1]
            for n, t in tagged[id(c)].items():
                per_param.setdefault(t.base, {})[mode] = n
        keep.wrapped = _rename(keep.wrapped, renames)
        keep.atom = _rename(keep.atom, renames) if keep.atom is not None else None
        base = split_tag(keep.name)
        keep.name = base.base if base is not None and base.regime is not None else keep.name
        keep.mode_raw = None
        for p, by_mode in per_param.items():
            written = ", ".join(f"{by_mode[m]} ({m})" for m in GAITS)
            if setting == "ga":
                keep.notes.append(f"one spec for every regime: {written} → {p} (the gait-agnostic setting fits one "
                                  "value)")
            else:
                keep.notes.append(f"one spec for every regime: {written} → {p}, one value per regime (specloco fit "
                                  "fits a shared spec of a gait-aware set per regime)")
            keep.param_provenance[p] = {"per_regime_in_answer": {m: by_mode[m] for m in GAITS}}
        for c in members[1:]:
            mode = normalize_mode(c.mode_raw)[1]
            c.repeats = f"{keep.name} (its {mode} values: one spec with per-regime parameters)"
            c.merged = True
