"""Pull the JSON object (or the Python code) out of a model's free-form answer.

Models wrap JSON in code fences, add prose before and after, put reasoning in ``<think>`` blocks,
leave trailing commas and ``//`` comments, use smart quotes, or answer with a Python dict literal. The
extraction tries, in order: the whole text; each fenced block; every balanced ``{...}``/``[...]``
span (longest first); each as it is, then repaired by ``json_repair`` (comments, trailing commas,
quotes, Python literals).
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from typing import Any

import json_repair

from specloco.llm.errors import LLMResponseError

_THINK = re.compile(r"<(think|thinking|reasoning)>.*?</\1>", re.DOTALL | re.IGNORECASE)
_FENCE = re.compile(r"```[ \t]*([A-Za-z0-9_+-]*)[^\n]*\n(.*?)(?:```|\Z)", re.DOTALL)
_SMART = str.maketrans({"\u201c": '"', "\u201d": '"', "\u2018": "'", "\u2019": "'", "\u00a0": " "})


def strip_reasoning(text: str) -> str:
    """Remove ``<think>...</think>`` style blocks (and an unterminated leading one)."""
    text = _THINK.sub("", text)
    m = re.match(r"\s*<think>", text, re.IGNORECASE)
    if m and "</think>" not in text.lower():
        return ""
    return text


def _balanced_spans(text: str) -> list[str]:
    """Every top-level balanced ``{...}`` or ``[...]`` span, string-aware, in order of appearance."""
    spans: list[str] = []
    i, n = 0, len(text)
    while i < n:
        if text[i] not in "{[":
            i += 1
            continue
        depth = 0
        in_str: str | None = None
        j = i
        while j < n:
            c = text[j]
            if in_str:
                if c == "\\":
                    j += 2
                    continue
                if c == in_str:
                    in_str = None
            elif c in "\"'":
                # single quotes only delimit strings in Python-literal answers; apostrophes in prose
                # outside the span are never reached here because we start at a bracket
                in_str = c if c == '"' else None
            elif c in "{[":
                depth += 1
            elif c in "}]":
                depth -= 1
                if depth == 0:
                    spans.append(text[i : j + 1])
                    break
            j += 1
        i = j + 1 if depth == 0 and j < n else i + 1
    return spans


def _try_parse(candidate: str) -> Any:
    """The JSON value of one candidate: as it is, else with smart quotes straightened and repaired by
    ``json_repair`` when the candidate is one bracketed value, the repair gives one value of that
    bracket's type, and every string of it was quoted in the candidate (so that prose such as
    ``{not: json}`` is not taken for an object)."""
    text = candidate.strip()
    if not text:
        raise ValueError("empty")
    try:
        return json.loads(text)
    except ValueError:
        pass
    if (text[0], text[-1]) not in (("{", "}"), ("[", "]")):
        raise ValueError("not one JSON value")
    text = text.translate(_SMART)
    value = json_repair.loads(text, skip_json_loads=True)
    if not isinstance(value, dict if text[0] == "{" else list) or not all(_quoted(s, text) for s in _strings(value)):
        raise ValueError("not JSON")
    return value


def _strings(value: Any) -> Iterator[str]:
    """Every key and string value in a decoded JSON value."""
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for k, v in value.items():
            yield k
            yield from _strings(v)
    elif isinstance(value, list):
        for v in value:
            yield from _strings(v)


def _quoted(s: str, text: str) -> bool:
    return json.dumps(s) in text or f'"{s}"' in text or f"'{s}'" in text


def extract_json(text: str, *, want: type = dict) -> Any:
    """The first JSON value of type ``want`` (``dict`` or ``list``) found in ``text``.

    Raises:
        LLMResponseError: when nothing in the text parses, with a short description of the text.
    """
    if text is None:
        raise LLMResponseError("the answer is empty")
    body = strip_reasoning(str(text)).strip()
    if not body:
        raise LLMResponseError("the answer is empty (or only reasoning)")
    candidates: list[str] = [body]
    candidates += [m.group(2) for m in _FENCE.finditer(body)]
    spans = _balanced_spans(body)
    candidates += sorted(spans, key=len, reverse=True)
    for cand in candidates:
        try:
            value = _try_parse(cand)
        except ValueError:
            continue
        if isinstance(value, want):
            return value
        if want is dict and isinstance(value, list) and value and all(isinstance(v, dict) for v in value):
            if len(value) == 1 and not ({"formula", "name", "group"} & set(value[0])):
                return value[0]  # a wrapper object inside a one-element list
            return {"specs": value}  # a bare list of spec objects
    preview = body[:160].replace("\n", " ")
    raise LLMResponseError(f"no JSON object found in the answer (it starts: {preview!r})")


def extract_code(text: str) -> str:
    """The Python source in an answer: the fenced block defining ``compute_dense_reward`` if any,
    else the first ``python`` block, else the first fenced block, else the whole text."""
    if text is None:
        raise LLMResponseError("the answer is empty")
    body = strip_reasoning(str(text)).strip()
    if not body:
        raise LLMResponseError("the answer is empty (or only reasoning)")
    blocks = [(m.group(1).lower(), m.group(2)) for m in _FENCE.finditer(body)]
    for _, code in blocks:
        if "def compute_dense_reward" in code:
            return code.strip() + "\n"
    for lang, code in blocks:
        if lang in ("python", "py", "python3"):
            return code.strip() + "\n"
    if blocks:
        return blocks[0][1].strip() + "\n"
    return body + "\n"
