"""specloco's own JSON answer format for spec proposals, and its tolerant reader.

The model is asked for::

    {
      "specs": [
        {
          "name": "roll_bounded",                 # snake_case, unique
          "group": "safety",                      # safety | tracking | pattern
          "mode": null,                           # gait-aware: walking_trot | trot | bound | null (all)
          "formula": "G[0,H](abs(roll) <= roll_max)",
          "parameters": [{"name": "roll_max", "meaning": "largest tolerated |roll|"}],
          "rationale": "why this spec describes good locomotion"
        }
      ],
      "notes": ["anything the fitter or the user should know"]
    }

:func:`response_schema` is the JSON schema sent for structured output (strict-mode compatible: every
property required, no extra properties). :func:`read_candidates` reads an answer leniently (other key
spellings, group and mode synonyms, a bare list of specs) and reports what it could not read.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from specloco.vocab import GAITS, GROUPS

SCHEMA_VERSION = "specloco-spec-proposal/1"

_GROUP_SYNONYMS = {
    "safety": "safety",
    "safe": "safety",
    "stability": "safety",
    "constraint": "safety",
    "constraints": "safety",
    "tracking": "tracking",
    "track": "tracking",
    "command": "tracking",
    "command_tracking": "tracking",
    "velocity_tracking": "tracking",
    "task": "tracking",
    "pattern": "pattern",
    "gait": "pattern",
    "gait_pattern": "pattern",
    "contact": "pattern",
    "contact_pattern": "pattern",
    "style": "pattern",
}

_MODE_SYNONYMS = {
    "walking_trot": "walking_trot",
    "walk_trot": "walking_trot",
    "walking": "walking_trot",
    "walk": "walking_trot",
    "walk_like": "walking_trot",
    "walking_like": "walking_trot",
    "slow": "walking_trot",
    "low": "walking_trot",
    "low_speed": "walking_trot",
    "trot": "trot",
    "trotting": "trot",
    "trot_like": "trot",
    "mid": "trot",
    "medium": "trot",
    "mid_speed": "trot",
    "bound": "bound",
    "bounding": "bound",
    "bound_like": "bound",
    "fast": "bound",
    "high": "bound",
    "high_speed": "bound",
}

_ALL_MODES = {"", "none", "null", "all", "any", "shared", "common", "global", "every", "all_modes"}


def _norm(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", str(text).strip().lower()).strip("_")


def normalize_group(value: Any) -> str | None:
    """``safety``/``tracking``/``pattern`` for a group label (synonyms accepted), else ``None``."""
    if value is None:
        return None
    key = _norm(value)
    if key in _GROUP_SYNONYMS:
        return _GROUP_SYNONYMS[key]
    for word, group in (("safe", "safety"), ("track", "tracking"), ("gait", "pattern"), ("pattern", "pattern")):
        if word in key:
            return group
    return None


def normalize_mode(value: Any) -> tuple[bool, str | None]:
    """``(ok, mode)`` for a gait-mode label; ``mode`` is ``None`` for "all modes"."""
    if value is None:
        return True, None
    key = _norm(value)
    if key in _ALL_MODES:
        return True, None
    if key in _MODE_SYNONYMS:
        return True, _MODE_SYNONYMS[key]
    for word in ("walk", "trot", "bound"):
        if key.startswith(word) or key.endswith(word):
            return True, _MODE_SYNONYMS[word]
    return False, None


def snake_name(text: Any, fallback: str = "spec") -> str:
    """A snake_case identifier made from ``text`` (``"Bounded Roll!"`` → ``bounded_roll``)."""
    name = _norm(text) if text is not None else ""
    if not name:
        name = fallback
    if name[0].isdigit():
        name = f"{fallback}_{name}"
    return name[:64]


def response_schema(setting: str) -> dict[str, Any]:
    """The JSON schema of a proposal answer for ``setting`` (``ga`` or ``mg``)."""
    if setting == "mg":
        mode: dict[str, Any] = {
            "type": ["string", "null"],
            "enum": [*GAITS, None],
            "description": "gait mode the spec applies in; null = every mode",
        }
    else:
        mode = {"type": "null", "description": "always null: no gait is prescribed"}
    parameter = {
        "type": "object",
        "additionalProperties": False,
        "required": ["name", "meaning"],
        "properties": {"name": {"type": "string"}, "meaning": {"type": "string"}},
    }
    spec = {
        "type": "object",
        "additionalProperties": False,
        "required": ["name", "group", "mode", "formula", "parameters", "rationale"],
        "properties": {
            "name": {"type": "string", "description": "unique snake_case name"},
            "group": {"type": "string", "enum": list(GROUPS)},
            "mode": mode,
            "formula": {"type": "string", "description": "one formula in the allowed grammar"},
            "parameters": {"type": "array", "items": parameter},
            "rationale": {"type": "string"},
        },
    }
    return {
        "type": "object",
        "additionalProperties": False,
        "required": ["specs", "notes"],
        "properties": {
            "specs": {"type": "array", "items": spec},
            "notes": {"type": "array", "items": {"type": "string"}},
        },
    }


@dataclass(frozen=True)
class Candidate:
    """One spec as the model wrote it, after lenient reading (not validated yet).

    Attributes:
        index: position in the answer's spec list.
        name: snake_case name (made up from the index when missing).
        group: a member of :data:`specloco.vocab.GROUPS`, or ``None`` when missing/unknown (``raw_group`` says what).
        mode: a member of :data:`specloco.vocab.GAITS` or ``None`` (all modes).
        formula: the formula text, unchanged.
        parameters: parameter name → meaning, as declared by the model.
        rationale: the model's reason.
        problems: what could not be read (each becomes a repair message).
    """

    index: int
    name: str
    group: str | None
    mode: str | None
    formula: str
    parameters: dict[str, str] = field(default_factory=dict)
    rationale: str = ""
    raw_group: Any = None
    problems: tuple[str, ...] = ()


def _get(d: dict[str, Any], *names: str) -> Any:
    lowered = {_norm(k): v for k, v in d.items()}
    for n in names:
        if n in lowered:
            return lowered[n]
    return None


def _params(value: Any) -> dict[str, str]:
    out: dict[str, str] = {}
    if isinstance(value, dict):
        for k, v in value.items():
            out[str(k)] = v if isinstance(v, str) else str(v.get("meaning", "")) if isinstance(v, dict) else ""
    elif isinstance(value, list):
        for item in value:
            if isinstance(item, str):
                out[item.split("=")[0].strip()] = item
            elif isinstance(item, dict):
                n = _get(item, "name", "parameter", "symbol")
                if n:
                    out[str(n)] = str(_get(item, "meaning", "description", "desc") or "")
    return out


def spec_list(data: Any) -> list[Any] | None:
    """The list of spec objects in an answer in our format, or ``None`` if it is not our format."""
    if isinstance(data, list):
        return data
    if not isinstance(data, dict):
        return None
    value = _get(data, "specs", "specifications", "spec_set", "stl_specs")
    if isinstance(value, list):
        return value
    if isinstance(value, dict) and value and all(isinstance(v, dict) for v in value.values()):
        return [{"name": k, **v} for k, v in value.items()]
    return None


def read_candidates(items: list[Any], setting: str) -> list[Candidate]:
    """Read each spec object leniently; anything unreadable is recorded in ``Candidate.problems``."""
    out: list[Candidate] = []
    for i, item in enumerate(items):
        if not isinstance(item, dict):
            out.append(
                Candidate(i, f"spec_{i + 1}", None, None, "", problems=(f"spec #{i + 1} is not a JSON object",))
            )
            continue
        problems: list[str] = []
        name = snake_name(_get(item, "name", "id", "spec_name", "predicate_name"), fallback=f"spec_{i + 1}")
        formula = _get(item, "formula", "stl", "stl_formula", "specification", "expression")
        if not isinstance(formula, str) or not formula.strip():
            problems.append("the 'formula' field is missing or empty")
            formula = ""
        raw_group = _get(item, "group", "category", "type", "kind")
        group = normalize_group(raw_group)
        if group is None:
            problems.append(f"group {raw_group!r} is not one of {', '.join(GROUPS)}")
        raw_mode = _get(item, "mode", "gait_mode", "gait", "regime")
        ok, mode = normalize_mode(raw_mode)
        if not ok:
            problems.append(f"mode {raw_mode!r} is not one of {', '.join(GAITS)} or null")
        if setting == "ga" and mode is not None:
            problems.append(f"mode {raw_mode!r} given, but the gait-agnostic setting has no gait modes; use null")
        if setting == "mg" and group == "pattern" and mode is None and ok:
            problems.append("a pattern spec needs a gait mode (walking_trot, trot or bound)")
        out.append(
            Candidate(
                index=i,
                name=name,
                group=group,
                mode=mode if setting == "mg" else None,
                formula=formula,
                parameters=_params(_get(item, "parameters", "params", "symbolic_parameters")),
                rationale=str(_get(item, "rationale", "reason", "description", "why") or ""),
                raw_group=raw_group,
                problems=tuple(problems),
            )
        )
    return out
