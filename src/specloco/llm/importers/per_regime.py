"""Regimes of the candidates: regime lists (one spec per regime), and per-regime parameters.

A spec's regime field may name several regimes (``[trot, bound]``, ``"walking_trot, trot"``) or all
of them (``all``, ``all regimes``); :func:`expand_regime_lists` makes one candidate per named regime
(a gait-agnostic import reports such a spec as gait-specific), one shared candidate when every regime
is named, and reports a name that is not one of ours with the place it was given.
"""

from __future__ import annotations

import copy
import re
from typing import Any

from specloco.llm.importers.candidates import ImportCandidate
from specloco.llm.regimes import read_regimes
from specloco.llm.schema import normalize_mode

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
        if setting == "ga":
            c.problem = c.problem or (f"gait-specific ({', '.join(read.modes)}) predicate; the gait-agnostic "
                                      "setting has no gait modes")
            c.mode_raw = None
            out.append(c)
            continue
        for mode in read.modes:
            one = copy.copy(c)
            one.notes, one.approx, one.params = list(c.notes), list(c.approx), set(c.params)
            one.name, one.mode_raw = f"{c.name}_{mode}", mode
            one.notes.append(f"regime list {raw!r}: one spec per regime ({', '.join(read.modes)})")
            out.append(one)
    return out
