"""Regime labels in LLM answers: the regime field of a spec, and regime tags on parameters.

The regime field (``regime``, ``mode``, ``gait`` ... see :mod:`specloco.llm.fields`) may hold one
name (``trot``, ``walk-like``), a list of names (``[trot, bound]``, ``"walking_trot, trot"``) or a word
for every regime (``all``, ``all regimes``, ``shared``). :func:`read_regimes` reads it.

A parameter *tagged* with a regime is a threshold the answer gives per regime: a superscript or
subscript (``\\epsilon_v^{wt}``, ``\\delta_{\\mathrm{sync}}^{\\mathrm{trot}}``, ``eps^{bd}``) or a trailing
suffix (``eps_vx_trot``). The LaTeX front end moves a regime tag to the end of the name it builds, so
that a tag is always the last word of a parameter name. A regime word elsewhere in a name
(``df_walk_min``) is part of the name, not a tag. :func:`split_tag` reads the tag; the importer
(:func:`specloco.llm.importers.build.import_llm_output`) turns a spec family that differs only in
its tagged parameters into one spec whose parameter has one value per regime.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from specloco.vocab import GAITS

#: Regime tags and names → specloco regime. Single letters (``w``, ``t``, ``b``) are not tags: answers
#: use them as indices and names.
REGIME_TAGS: dict[str, str] = {
    "wt": "walking_trot", "walk": "walking_trot", "walking": "walking_trot", "walking_trot": "walking_trot",
    "walk_trot": "walking_trot", "walktrot": "walking_trot", "walkingtrot": "walking_trot",
    "tr": "trot", "trot": "trot", "trotting": "trot",
    "bd": "bound", "bnd": "bound", "bound": "bound", "bounding": "bound",
}

#: Gaits that are not specloco regimes: a tag or regime field naming one is reported, not guessed.
FOREIGN_GAITS: frozenset[str] = frozenset({
    "gallop", "galloping", "pace", "pacing", "canter", "cantering", "pronk", "pronking", "amble", "ambling",
    "crawl", "crawling", "tolt", "rotary_gallop", "transverse_gallop", "stot", "stotting",
})

_ALL_WORDS = frozenset({"all", "any", "every", "each", "shared", "common", "global", "regimes", "regime", "modes",
                        "mode", "gaits", "gait", "speeds", "speed", "the", "three", "of", "null", "none"})
_SPLIT = re.compile(r"\s*(?:,|;|&|\+|\band\b)\s*", re.IGNORECASE)


def _norm(text: Any) -> str:
    return re.sub(r"[^a-z0-9]+", "_", str(text).strip().lower()).strip("_")


def regime_of_word(word: str) -> str | None:
    """The specloco regime a single regime word or tag names (``wt``, ``trotting``), else ``None``."""
    return REGIME_TAGS.get(_norm(word))


def is_regime_part(part: str) -> bool:
    """``part`` (a sub- or superscript) is a regime tag, ours or a foreign gait's."""
    key = _norm(part)
    return key in REGIME_TAGS or key in FOREIGN_GAITS


@dataclass(frozen=True)
class Regimes:
    """What a regime field says: ``modes`` (``None``: every regime), or ``problem`` (why it cannot be read)."""

    modes: tuple[str, ...] | None
    problem: str | None = None
    note: str | None = None


def _one(item: Any) -> tuple[str | None, bool]:
    """``(mode or None for all, ok)`` for one regime name."""
    from specloco.llm.schema import normalize_mode

    ok, mode = normalize_mode(item)
    if ok:
        return mode, True
    key = _norm(item)
    if key in REGIME_TAGS:
        return REGIME_TAGS[key], True
    words = set(key.split("_"))
    if words and words <= _ALL_WORDS:
        return None, True
    return None, False


def regime_name(item: Any) -> str | None:
    """The one regime ``item`` names (``trot``, ``wt``, ``walking-trot``), else None (not a regime, or all)."""
    mode, ok = _one(item)
    return mode if ok else None


def read_regimes(value: Any) -> Regimes:
    """Read a regime field: a name, a list of names, or ``all``.

    A single name is read as before (:func:`specloco.llm.schema.normalize_mode`), so that the paper's
    ``gait_family`` labels keep their meaning; a list (or a string with ``,`` ``;`` ``and``) names
    several regimes; one naming every regime (or ``all``) is every regime. A name that is not one of
    ours gives ``problem``, naming it (and its place in a list).
    """
    if value is None:
        return Regimes(None)
    if isinstance(value, str):
        items: list[Any] = [p for p in _SPLIT.split(value) if p.strip()]
        if len(items) < 2:
            mode, ok = _one(value)
            if ok:
                return Regimes(None if mode is None else (mode,))
            return Regimes(None, problem=_unknown(value, None, None))
    elif isinstance(value, (list, tuple)):
        items = list(value)
        if not items:
            return Regimes(None)
    else:
        return Regimes(None, problem=f"regime {value!r} is not one of {', '.join(GAITS)} (or all)")
    modes: list[str] = []
    for k, item in enumerate(items):
        if not isinstance(item, str):
            return Regimes(None, problem=_unknown(item, k, value))
        mode, ok = _one(item)
        if not ok:
            return Regimes(None, problem=_unknown(item, k, value))
        if mode is None:
            return Regimes(None, note=f"regime list {value!r} names every regime")
        if mode not in modes:
            modes.append(mode)
    if set(modes) == set(GAITS):
        return Regimes(None, note=f"regime list {value!r} names every regime: one shared spec")
    return Regimes(tuple(m for m in GAITS if m in modes))


def _unknown(item: Any, k: int | None, whole: Any) -> str:
    where = f" (item {k + 1} of the regime list {whole!r})" if k is not None else ""
    foreign = " (a gait specloco has no regime for)" if _norm(item) in FOREIGN_GAITS else ""
    return f"regime {item!r}{where} is not one of {', '.join(GAITS)}{foreign}"


@dataclass(frozen=True)
class Tag:
    """A regime tag at the end of a parameter name: ``base`` without it, ``regime`` (``None`` for a foreign gait)."""

    name: str
    base: str
    tag: str
    regime: str | None


def split_tag(name: str) -> Tag | None:
    """The regime tag ending ``name`` (``eps_vx_wt`` → base ``eps_vx``, walking_trot), else ``None``.

    A name made only of a tag (``trot``), or whose base would be empty, has none."""
    parts = name.split("_")
    for width in (2, 1):
        if len(parts) <= width:
            continue
        tag = "_".join(parts[-width:])
        key = tag.lower()
        if key in REGIME_TAGS or key in FOREIGN_GAITS:
            base = "_".join(parts[:-width])
            if not base or not re.match(r"[A-Za-z]", base):
                return None
            return Tag(name, base, tag, REGIME_TAGS.get(key))
    return None
