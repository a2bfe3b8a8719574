"""Which identifiers of a formula are signals and which are parameters, and which look like a misspelled signal.

In a formula every identifier that is not a known signal is a threshold parameter, so a misspelled
signal (``vxx`` for ``vx``) silently becomes a parameter. :func:`near_signals` finds the signals a
parameter name is a few edits away from, for ``specloco stl check`` to warn and for error messages to
suggest. The distance is Levenshtein's (one insertion, deletion or substitution per edit).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from specloco.stl import ast

MAX_EDITS = 2
"""A parameter this many edits or fewer from a signal name is reported as a likely misspelling."""


@dataclass(frozen=True)
class Identifiers:
    """The identifiers of a formula, by role (each tuple sorted).

    Attributes:
      signals: identifiers that name a known signal.
      parameters: the other identifiers inside predicates (threshold parameters).
      windows: symbolic window bounds (``H``, ``h``).
    """

    signals: tuple[str, ...]
    parameters: tuple[str, ...]
    windows: tuple[str, ...]


def classify(formula: ast.Formula, signals: Iterable[str]) -> Identifiers:
    """Split the identifiers of ``formula`` into signals (those in ``signals``), parameters and window symbols."""
    known = set(signals)
    names = ast.variables_in(formula)
    return Identifiers(signals=tuple(sorted(names & known)), parameters=tuple(sorted(names - known)),
                       windows=tuple(sorted(ast.window_symbols(formula))))


def edit_distance(a: str, b: str) -> int:
    """Levenshtein distance: the fewest single-character insertions, deletions and substitutions
    that turn ``a`` into ``b``."""
    if len(a) < len(b):
        a, b = b, a
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, start=1):
        current = [i]
        for j, cb in enumerate(b, start=1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def near_signals(name: str, signals: Iterable[str], max_edits: int = MAX_EDITS) -> tuple[str, ...]:
    """The signals nearest to ``name`` when they are at most ``max_edits`` edits away, else ``()``.

    Only the nearest ones are returned (``vxx`` -> ``("vx",)``, not also ``wx`` two edits away), in
    the order of ``signals``. A name is compared only with fewer edits than it has characters, so a
    one- or two-letter parameter (``k``, ``a0``) is never taken for a signal it could be rewritten into
    entirely. A name that is a signal itself has no near signals.
    """
    known = list(dict.fromkeys(signals))
    if name in known:
        return ()
    limit = min(max_edits, len(name) - 1)
    scored = [(edit_distance(name, s), s) for s in known if abs(len(s) - len(name)) <= limit]
    scored = [(d, s) for d, s in scored if d <= limit]
    if not scored:
        return ()
    best = min(d for d, _ in scored)
    return tuple(s for d, s in scored if d == best)


def misspelling_note(name: str, signals: Iterable[str]) -> str | None:
    """``"vxx: not a signal; did you mean vx?"`` when ``name`` is near a signal, else None."""
    near = near_signals(name, signals)
    if not near:
        return None
    choices = near[0] if len(near) == 1 else ", ".join(near[:-1]) + " or " + near[-1]
    return f"{name}: not a signal; did you mean {choices}?"


__all__ = ["MAX_EDITS", "Identifiers", "classify", "edit_distance", "near_signals", "misspelling_note"]
