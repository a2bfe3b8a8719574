r"""Answer shapes: how the text of an LLM answer becomes the data the importer reads.

Tried in order, the first that holds a spec (a predicate list or a formula) wins:

1. the whole text as JSON;
2. JSON inside a Markdown fence or prose (:func:`specloco.llm.extract.extract_json`: fences, balanced
   ``{…}``/``[…]`` spans, repairs), a bare list of specs read as ``{"specs": [...]}``;
3. YAML: a fenced ``yaml`` block, or the whole text;
4. a plain list of formulas, numbered (``1.``, ``2)``) or bulleted, with a regime label per item
   (``(trot)``, ``[all regimes]``, ``regime: bound``) or per heading (``## Trot``), a name before a
   colon (``Torque limit: …``) and the formula in ``$…$``, backticks or the rest of the item.

JSON answers that write LaTeX with single backslashes (``"\square"``, invalid JSON, or ``"\tau"``,
valid JSON for a TAB) are read with each LaTeX macro's backslash kept (and said so).

:func:`decode_answer` returns the data and the notes that say which shape was read.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from typing import Any, Callable

import yaml

from specloco.llm.errors import LLMResponseError
from specloco.llm.extract import extract_json, strip_reasoning
from specloco.llm.latex import known_macros
from specloco.llm.regimes import FOREIGN_GAITS, REGIME_TAGS


@dataclass(frozen=True)
class Decoded:
    """The answer's data, and notes on how it was read (``shape``: json, markdown-json, yaml, list)."""

    data: Any
    shape: str
    notes: tuple[str, ...] = ()


class AnswerShapeError(LLMResponseError):
    """No shape reads the answer; the message says what each attempt found."""


def decode_answer(text: str, has_specs: Callable[[Any], bool]) -> Decoded:
    """The first reading of ``text`` (module docstring) whose data ``has_specs``.

    When none holds a spec, the first value that decoded at all is returned (so that the caller can
    say what it holds), else :class:`AnswerShapeError` is raised.
    """
    body = strip_reasoning(str(text)).strip()
    first: Decoded | None = None
    errors: list[str] = []
    for attempt in (_whole_json, _embedded_json, _yaml, _formula_list):
        try:
            got = attempt(body)
        except (ValueError, LLMResponseError, yaml.YAMLError) as err:
            errors.append(f"{attempt.__name__.strip('_').replace('_', ' ')}: {_short(err)}")
            continue
        if got is None:
            continue
        if has_specs(got.data):
            return got
        first = first or got
    if first is not None:
        return first
    raise AnswerShapeError("not JSON, YAML or a list of formulas (" + "; ".join(errors) + ")")


def _short(err: Exception) -> str:
    return " ".join(str(err).split())[:160]


# --------------------------------------------------------------------------------------------------
# JSON, with LaTeX backslashes kept

_MACROS = known_macros()


def latex_safe_json(text: str) -> str:
    """``text`` with the backslash of every LaTeX macro (and of every invalid JSON escape) doubled, so
    that ``"\\square"`` and ``"\\tau"`` decode to the macro instead of failing or becoming a TAB."""
    out: list[str] = []
    i, n = 0, len(text)
    while i < n:
        if text[i] != "\\":
            out.append(text[i])
            i += 1
            continue
        j = i
        while j < n and text[j] == "\\":
            j += 1
        run = j - i
        if run % 2 == 1:
            word = re.match(r"[A-Za-z]*", text[j:]).group()
            nxt = text[j:j + 1]
            valid = nxt in ('"', "/", "b", "f", "n", "r", "t") or (nxt == "u" and re.match(r"u[0-9a-fA-F]{4}", text[j:]))
            if word in _MACROS or not valid:
                run += 1
        out.append("\\" * run)
        i = j
    return "".join(out)


def _has_latex_accident(data: Any) -> bool:
    """A decoded string with a control character where a LaTeX macro's backslash was (``\\tau`` → TAB au)."""
    if isinstance(data, str):
        return any(_ESC[m.group(1)] + m.group(2) in _MACROS for m in re.finditer("([\t\b\f\r])([A-Za-z]+)", data))
    if isinstance(data, dict):
        return any(_has_latex_accident(k) or _has_latex_accident(v) for k, v in data.items())
    if isinstance(data, list):
        return any(_has_latex_accident(v) for v in data)
    return False


_ESC = {"\t": "t", "\b": "b", "\f": "f", "\r": "r"}
_LATEX_NOTE = "JSON read with its LaTeX backslashes kept (the answer did not escape them: \\square, \\tau ...)"


def _whole_json(body: str) -> Decoded | None:
    try:
        data = json.loads(body)
    except ValueError:
        if "\\" not in body:
            raise
        data = json.loads(latex_safe_json(body))
        return Decoded(data, "json", (_LATEX_NOTE,))
    if _has_latex_accident(data):
        try:
            return Decoded(json.loads(latex_safe_json(body)), "json", (_LATEX_NOTE,))
        except ValueError:
            pass
    return Decoded(data, "json")


def _embedded_json(body: str) -> Decoded | None:
    where = "a fenced block" if "```" in body else "the prose"
    note = f"JSON found in {where} of the answer (the text around it ignored)"
    try:
        data = extract_json(body, want=dict)
        if not _has_latex_accident(data):
            return Decoded(data, "markdown-json", (note,))
    except LLMResponseError:
        if "\\" not in body:
            raise
    data = extract_json(latex_safe_json(body), want=dict)
    return Decoded(data, "markdown-json", (note, _LATEX_NOTE))


# --------------------------------------------------------------------------------------------------
# YAML

_YAML_FENCE = re.compile(r"```[ \t]*(?:ya?ml)[^\n]*\n(.*?)(?:```|\Z)", re.DOTALL | re.IGNORECASE)


def _yaml(body: str) -> Decoded | None:
    fences = _YAML_FENCE.findall(body)
    for block in fences:
        data = yaml.safe_load(block)
        if isinstance(data, (dict, list)):
            return Decoded(_wrap_list(data), "yaml", ("YAML found in a fenced block of the answer",))
    data = yaml.safe_load(_strip_fence(body))
    if isinstance(data, (dict, list)):
        return Decoded(_wrap_list(data), "yaml", ("answer read as YAML",))
    return None


def _strip_fence(body: str) -> str:
    m = re.fullmatch(r"```[^\n]*\n(.*?)```\s*", body, re.DOTALL)
    return m.group(1) if m else body


def _wrap_list(data: Any) -> Any:
    if isinstance(data, list) and data and all(isinstance(x, dict) for x in data):
        return {"specs": data}
    return data


# --------------------------------------------------------------------------------------------------
# Plain lists of formulas

_ITEM = re.compile(r"^\s{0,3}(?:(\d{1,3})\s*[.):]|[-*•+])\s+(.*)$")
_MATH = re.compile(r"\$\$(.+?)\$\$|\$(.+?)\$|\\\((.+?)\\\)|\\\[(.+?)\\\]|`([^`]+)`", re.DOTALL)
_FORMULA_HINT = re.compile(r"<=|>=|[<>≤≥∧∨¬□◇]|\\(?:le|ge|leq|geq|lt|gt|square|Box|lozenge|Diamond|wedge|vee)\b"
                           r"|\b(?:G|F|always|eventually)\s*[_\[(]")
_REGIME_FIELD = re.compile(r"[\[(]?\s*\b(?:regimes?|modes?|gaits?)\s*[:=—]\s*([^\])\n;]+?)\s*(?:[\])]|$|;)",
                           re.IGNORECASE)
_ALL = frozenset({"all", "shared", "every", "common", "any"})
_LABEL_FILLERS = frozenset({"regimes", "regime", "modes", "mode", "gaits", "gait", "only", "like", "and", "the",
                            "three", "speeds", "speed", "m", "s", "v", "x", "cmd", "to", "from", "for", "in", "of",
                            "each", "applies", "apply", "or"})
_CATEGORY_WORDS = {"safety": "safety", "safe": "safety", "stability": "safety", "tracking": "tracking",
                   "track": "tracking", "task": "tracking", "command": "tracking", "gait": "pattern",
                   "pattern": "pattern", "contact": "pattern", "style": "pattern"}


def _regime_label(text: str, strict: bool) -> str | None:
    """The regimes a label names, as a regime field value (``trot``, ``walking_trot, trot``, ``all``):
    ``strict`` (an item's bracketed label) when every word is a regime word, a filler or a number;
    otherwise (a heading) when any regime word is there."""
    words = [w for w in re.split(r"[^a-z0-9]+", text.lower()) if w]
    merged: list[str] = []
    for w in words:
        if w == "trot" and merged and merged[-1] in ("walking", "walk"):
            merged[-1] = "walking_trot"
        else:
            merged.append(w)
    named = [w for w in merged if w in REGIME_TAGS or w in FOREIGN_GAITS]
    every = any(w in _ALL for w in merged)
    if not named and not every:
        return None
    if strict and not all(w in REGIME_TAGS or w in FOREIGN_GAITS or w in _ALL or w in _LABEL_FILLERS
                          or re.fullmatch(r"\d+", w) for w in merged):
        return None
    return ", ".join(dict.fromkeys(named)) if named else "all"


def _category(text: str) -> str | None:
    for w in re.split(r"[^a-z]+", text.lower()):
        if w in _CATEGORY_WORDS:
            return _CATEGORY_WORDS[w]
    return None


def _heading(line: str) -> tuple[int, str] | None:
    """``(level, text)`` of a Markdown heading (``#``…), a bold line or a ``Label:`` line."""
    m = re.match(r"^\s{0,3}(#{1,6})\s+(.+?)\s*#*\s*$", line)
    if m:
        return len(m.group(1)), m.group(2)
    m = re.match(r"^\s{0,3}(?:\*\*([^*]+)\*\*|__([^_]+)__):?\s*$", line)
    if m:
        return 7, m.group(1) or m.group(2)
    m = re.match(r"^\s{0,3}([A-Z][^$`|<>=≤≥\\]{0,70}):\s*$", line)
    if m:
        return 8, m.group(1)
    return None


def _formula_list(body: str) -> Decoded | None:
    items: list[list[Any]] = []  # [line number, item text, heading regime, heading category]
    regime: tuple[int, str] | None = None  # (heading level, regime label) in force
    category: tuple[int, str] | None = None
    open_item: list[Any] | None = None
    in_display = False
    for no, line in enumerate(body.splitlines(), 1):
        m = None if in_display else _ITEM.match(line)
        h = None if m or in_display else _heading(line)
        if h is not None:
            level, head = h
            reg, cat = _regime_label(head, strict=False), _category(head)
            if reg is not None:
                regime = (level, reg)
            elif regime is not None and level <= regime[0]:
                regime = None
            if cat is not None:
                category = (level, cat)
            elif category is not None and level <= category[0]:
                category = None
            open_item = None
            continue
        if m is not None:
            open_item = [no, m.group(2), regime[1] if regime else None, category[1] if category else None]
            items.append(open_item)
        elif open_item is not None and line.strip() == "" and not in_display:
            open_item = None
        elif open_item is not None:
            open_item[1] += "\n" + line
        if line.count("$$") % 2 == 1:
            in_display = not in_display
    if not items:
        return None
    specs: dict[str, dict[str, Any]] = {}
    skipped: list[str] = []
    for no, text, head_regime, head_category in items:
        spec = _list_item(text, head_regime, head_category)
        if spec is None:
            skipped.append(f"line {no}")
            continue
        specs[f"line {no}"] = spec
    if not specs:
        return None
    notes = [f"answer read as a list of formulas ({len(specs)} items)"]
    if skipped:
        notes.append(f"list items without a formula skipped (prose): {', '.join(skipped)}")
    return Decoded({"formula_list": specs}, "list", tuple(notes))


def _list_item(text: str, head_regime: str | None, head_category: str | None) -> dict[str, Any] | None:
    """One list item → ``{name, formula, regime, category, description}``, or ``None`` (no formula)."""
    text = text.strip()
    spans = [next(g for g in m.groups() if g) for m in _MATH.finditer(text)]
    formula = next((s for s in spans if _FORMULA_HINT.search(s)), None)
    rest = _MATH.sub(" ", text) if formula is not None else text
    regime = None
    rf = _REGIME_FIELD.search(rest)
    if rf:
        regime = rf.group(1).strip()
        rest = rest[:rf.start()] + " " + rest[rf.end():]
    for lab in re.finditer(r"[(\[]([^()\[\]]{1,60})[)\]]", rest):
        label = _regime_label(lab.group(1), strict=True)
        if regime is None and label is not None:
            regime = label
            rest = rest[:lab.start()] + " " + rest[lab.end():]
            break
    name = None
    bold = re.match(r"\s*\*\*([^*]+)\*\*\s*[:—–-]?\s*", rest)
    if bold:
        name, rest = bold.group(1).strip(), rest[bold.end():]
    else:
        lead = re.match(r"\s*([A-Za-z][A-Za-z0-9 _'/-]{0,60}?)\s*(?::|—|–| - )\s*", rest)
        if lead and not _FORMULA_HINT.search(lead.group(1)):
            name, rest = lead.group(1).strip(), rest[lead.end():]
    if name and regime is None and _regime_label(name, strict=True):
        regime, name = _regime_label(name, strict=True), None
    if formula is None:
        candidate = re.split(r"\s+(?:—|–|--)\s+|\s+(?:where|with|for all)\s+", rest.strip(), maxsplit=1)[0]
        candidate = candidate.strip().rstrip(".;")
        if not _FORMULA_HINT.search(candidate):
            return None
        formula, rest = candidate, rest.replace(candidate, " ", 1)
    spec: dict[str, Any] = {"formula": formula.strip()}
    if name:
        spec["name"] = name
    reg = regime if regime is not None else head_regime
    if reg is not None:
        spec["regime"] = reg
    cat = head_category or _category(name or "")
    if cat is not None:
        spec["category"] = cat
    description = " ".join(rest.replace("**", "").split()).strip(" .:;—–-")
    if description:
        spec["description"] = description
    return spec
