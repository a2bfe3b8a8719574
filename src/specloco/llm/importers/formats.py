"""Reading a recorded LLM output: a file, JSON text (fenced or inside prose) or decoded data → groups.

A *group* is any object holding a ``predicates`` list and/or a formula string (the paper's
``specification_group_N``, ``shared_specifications``, ``gait_templates`` entries, specloco's own
``{"specs": [...]}``). Each group keeps the role its key names (safety/tracking/pattern), its gait
mode (from a ``gait_family``/``mode`` field or key) and whether it only repeats the others
(``combined_*``). Definitions the model gave (``e_vx = |v_x - v_x_cmd|``) and its warnings are
collected file-wide.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable

from specloco.llm.aliases import norm_key
from specloco.llm.errors import ImportFormatError, LLMResponseError
from specloco.llm.answers import decode_answer
from specloco.llm.fields import names as field_names
from specloco.llm.lenient import definition_of
from specloco.llm.notation import declared_per_regime, described_symbols
from specloco.llm.schema import normalize_group, normalize_mode

_COMBINED_WORDS = ("combined", "overall", "full_formula", "complete")


@dataclass(frozen=True)
class RawPredicate:
    """One predicate as found in the file: its JSON path, the fields that were recognised, the raw value."""

    path: str
    name: str | None
    form: str | None
    signal: str | None
    operator: str | None
    params: list[str]
    reason: str
    raw: Any
    described: dict[str, str] = field(default_factory=dict)  # symbol -> the answer's description (a signal)
    per_regime: dict[str, dict[str, tuple[str, float | None]]] = field(default_factory=dict)  # declared per regime


@dataclass(frozen=True)
class RawGroup:
    """One group as found in the file; ``preds`` is filled while the group is read."""

    path: str
    key: str
    group: str | None
    mode_raw: Any
    combined: bool
    formula: str | None
    formula_path: str
    preds: list[RawPredicate] = field(default_factory=list)
    explicit_name: str | None = None
    description: str = ""
    params: list[str] = field(default_factory=list)  # the group's own parameters field (a spec's)
    described: dict[str, str] = field(default_factory=dict)  # the group's own signals field, described
    mode_path: str | None = None  # where the gait mode was read: a regime field, or the key naming the gait
    per_regime: dict[str, dict[str, tuple[str, float | None]]] = field(default_factory=dict)  # declared per regime


def _nget(d: dict[str, Any], names: Iterable[str]) -> tuple[str | None, Any]:
    lowered = {norm_key(k): k for k in d}
    for n in names:
        if n in lowered:
            return lowered[n], d[lowered[n]]
    return None, None


# the field names of each role: the documented table in specloco.llm.fields
_NAME_KEYS = field_names("name")
_FORM_KEYS = field_names("predicate_form")
_GROUP_FORMULA_KEYS = field_names("formula")
_PRED_LIST_KEYS = field_names("predicates")
_MODE_KEYS = field_names("regime")
_GROUP_KEYS = field_names("category")
_PARAM_KEYS = field_names("parameters")
_SIGNALS_KEYS = field_names("signals")  # the answer's signals described in words (not its parameters)
_SIGNAL_KEYS = field_names("signal")
_OPERATOR_KEYS = field_names("operator")
_REASON_KEYS = field_names("reason")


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


def _read_pred(d: Any, path: str) -> RawPredicate:
    if isinstance(d, str):
        return RawPredicate(path, None, d, None, None, [], "", d)
    if not isinstance(d, dict):
        return RawPredicate(path, None, None, None, None, [], "", d)
    form = None
    for k in _FORM_KEYS:
        _, v = _nget(d, (k,))
        if isinstance(v, str) and v.strip():
            form = v
            break
    signal = _nget(d, _SIGNAL_KEYS)[1]
    operator = _nget(d, _OPERATOR_KEYS)[1]
    params_field = _nget(d, _PARAM_KEYS)[1]
    params = _as_str_list(params_field)
    reason = _nget(d, _REASON_KEYS)[1]
    _, sig_field = _nget(d, _SIGNALS_KEYS)
    return RawPredicate(
        path=path,
        name=_pred_name(d),
        form=form,
        signal=signal if isinstance(signal, str) else (", ".join(map(str, signal)) if isinstance(signal, list) else None),
        operator=operator if isinstance(operator, str) else None,
        params=params,
        reason=str(reason or ""),
        raw=d,
        described=described_symbols(sig_field) if isinstance(sig_field, (dict, list)) else {},
        per_regime=declared_per_regime(params_field),
    )


_STRUCTURAL = ("predicate", "spec", "formula", "safety", "track", "pattern", "constraint", "template", "warning",
               "note", "shared", "common", "global", "combined", "definition", "derived", "signal", "param")


def _is_structural(nk: str) -> bool:
    return any(w in nk for w in _STRUCTURAL)


def _key_group(key: str) -> str | None:
    """The group a key names (``safety_specification`` → safety), or ``None``; a key whose words name two
    groups (``task_and_safety``: tracking and safety) names none, so each predicate's own category or
    signals decide."""
    if not key or normalize_group(key) is None:
        return None
    named = {normalize_group(w) for w in norm_key(key).split("_")} - {None}
    return None if len(named) > 1 else normalize_group(key)


def collect_groups(data: Any) -> tuple[list[RawGroup], list[str], dict[str, str], dict[str, str]]:
    """Groups, the model's warnings/recommendations, file-level definitions, and the signals the file
    describes in words (symbol -> description)."""
    groups: list[RawGroup] = []
    warnings: list[str] = []
    defs: dict[str, str] = {}
    described: dict[str, str] = {}

    def visit(node: Any, path: str, key: str, group: str | None, mode_raw: Any, combined: bool,
              in_gaits: bool = False, mode_path: str | None = None) -> None:
        if isinstance(node, list):
            for i, item in enumerate(node):
                visit(item, f"{path}[{i}]", key, group, mode_raw, combined, mode_path=mode_path)
            return
        if not isinstance(node, dict):
            return
        nk = norm_key(key)
        g = _key_group(key) or group
        if nk in ("gait_templates", "templates", "gaits", "modes", "gait_specific", "shared_specifications"):
            g = group  # container names, not roles
        ok, mode_from_key = normalize_mode(key) if key else (False, None)
        from_key = bool(ok and mode_from_key and nk not in ("gait_templates",) and normalize_group(key) is None)
        m = key if from_key else mode_raw
        if from_key:
            mode_path = path
        if in_gaits and key and not ok and normalize_group(key) is None and not _is_structural(nk):
            m = key  # a key inside a gait container names a gait, even one we do not know ("gallop")
            mode_path = path
        comb = combined or any(w in nk for w in _COMBINED_WORDS)
        mk, mv = _nget(node, _MODE_KEYS)
        if isinstance(mv, str):
            m = mv
            mode_path = f"{path}.{mk}" if path else mk
        _, gv = _nget(node, _GROUP_KEYS)
        if isinstance(gv, str) and normalize_group(gv):
            g = normalize_group(gv)
        for k, v in node.items():
            k2 = norm_key(k)
            if "warning" in k2 or "recommendation" in k2 or k2 in ("notes", "parameter_fitting_notes", "assumptions"):
                warnings.extend(_as_str_list(v) if not isinstance(v, dict) else [json.dumps(v)])
            if k2 in _SIGNALS_KEYS and isinstance(v, (dict, list)):
                for sym, text in described_symbols(v).items():
                    described.setdefault(sym, text)
            elif ("defin" in k2 or "derived" in k2) and isinstance(v, (dict, list)):
                for item in _as_str_list(v):
                    sd = definition_of(item)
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
        if (is_pred_list or formula is not None) and isinstance(mv, list) and mv:
            m = tuple(mv)  # a spec's list of regimes ([trot, bound]): one spec per regime, decided later
            mode_path = f"{path}.{mk}" if path else mk
        if is_pred_list or formula is not None:
            _, own_params = _nget(node, _PARAM_KEYS)
            _, own_signals = _nget(node, _SIGNALS_KEYS)
            grp = RawGroup(
                path=path or "$", key=key, group=g, mode_raw=m, combined=comb, formula=formula,
                formula_path=f"{path}.{fk}" if fk else path, explicit_name=_pred_name(node),
                description=str(_nget(node, ("reason", "rationale", "description"))[1] or ""),
                params=_as_str_list(own_params) if formula is not None and not is_pred_list else [],
                described=described_symbols(own_signals) if isinstance(own_signals, (dict, list)) else {},
                mode_path=mode_path,
                per_regime=declared_per_regime(own_params) if formula is not None and not is_pred_list else {},
            )
            if is_pred_list:
                for i, p in enumerate(preds):
                    pr = _read_pred(p, f"{path}.{pk}[{i}]")
                    grp.preds.append(pr)
                    for item in pr.params:
                        sd = definition_of(item)
                        if sd:
                            defs.setdefault(sd[0], sd[1])
            for item in grp.params:
                sd = definition_of(item)
                if sd:
                    defs.setdefault(sd[0], sd[1])
            groups.append(grp)
        for k, v in node.items():
            if (pk is not None and k == pk) or (fk is not None and k == fk):
                continue
            if isinstance(v, (dict, list)):
                visit(v, f"{path}.{k}" if path else k, k, g, m, comb, gait_container, mode_path)

    visit(data, "", "", None, None, False)
    return groups, list(dict.fromkeys(w for w in warnings if w.strip())), defs, described


def load_source(source: Any) -> tuple[Any, str, str, tuple[str, ...]]:
    """``(data, label, sha256 of the bytes read, notes on the answer's shape)`` of a file path, answer
    text or decoded data. Text is read by :func:`specloco.llm.answers.decode_answer`: JSON, JSON in a
    Markdown fence or prose, YAML, or a list of formulas.

    Raises:
        ImportFormatError: the file cannot be read, or no shape reads it.
    """
    if isinstance(source, (dict, list)):
        text = json.dumps(source, sort_keys=True)
        return source, "<data>", hashlib.sha256(text.encode()).hexdigest(), ()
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
        decoded = decode_answer(text, has_specs=lambda data: bool(collect_groups(data)[0]))
    except LLMResponseError as err:
        raise ImportFormatError(f"{label}: {err}") from None
    return decoded.data, label, digest, decoded.notes
