"""The filter report's statistics as data: the JSON written beside the Markdown filter report.

``specloco filter``, the pipeline's filter stage and ``scripts/fit_bundled.py`` write two files side by
side: the Markdown report for people (:func:`specloco.fitting.filtering.render_report`) and this JSON for
the stages that read the statistics (``specloco refine``: :func:`specloco.llm.evidence.read_filter_report`).
The JSON has the Markdown's name with ``.json`` for ``.md`` (:func:`json_path`):
``<name>.filter-report.md`` -> ``<name>.filter-report.json``, the pipeline's ``<method>.H<h>.filtered.md`` ->
``<method>.H<h>.filtered.json``.

Its content is made from the filtered spec set alone (:func:`report_data`): the set's
``metadata.filter`` and, per spec, its ``filter`` record (decision, reason, median, 5 % quantile,
satisfaction, samples, per-regime statistics, flags) with the parameter values and scale the filter
judged. So a report can be rewritten from a filtered spec-set file without the expert data, with the same
numbers. The fitting statistics (quantile, side, samples per parameter) are in the fitted spec file's
parameter ``provenance`` and ``metadata.fit``.

This module imports no numpy or JAX (the LLM stage reads its format)::

    {"format": "specloco-filter-report", "version": 1, "spec_set": "human-mg", "setting": "mg",
     "filter": {"rule": "median >= 0", "data": "<hash>", "horizon": 10, ...},
     "specs": [{"name": "roll_limit", "group": "safety", "mode": null, "active_modes": null,
                "status": "active", "params": {"roll_max": {"walking_trot": 0.168, ...}}, "scale": 0.052,
                "decision": "kept", "reason": "...", "median": 0.030, "q05": 0.0, "satisfaction": 0.95,
                "samples": 67500, "regimes": {"walking_trot": {"median": ..., ...}, ...}, ...}, ...]}
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from specloco._io import atomic_write_text
from specloco.stl.specset import Spec, SpecSet

FORMAT = "specloco-filter-report"
VERSION = 1


def json_path(report: str | Path) -> Path:
    """The JSON beside a Markdown filter report: the same name with ``.json`` for its suffix (a report
    named ``*.json`` gets ``.json`` appended, so the two never collide)."""
    report = Path(report)
    return report.with_name(report.name + ".json") if report.suffix.lower() == ".json" else report.with_suffix(".json")


def _plain(value: Any) -> Any:
    """Numbers as Python floats/ints (numpy scalars included; NaN/inf as None), mappings and sequences
    as dicts and lists, so that ``json.dumps(allow_nan=False)`` takes the record."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if hasattr(value, "item") and callable(value.item):  # numpy scalars
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    return value


def param_values(spec: Spec) -> dict[str, float | dict[str, float]]:
    """The parameter values a spec was judged with: a number, or regime -> value for a per-regime one."""
    return {n: dict(r.values) if r.values else float(r.value) for n, r in spec.params.items()}


def report_data(spec_set: SpecSet) -> dict[str, Any]:
    """The filter report of a filtered spec set as JSON-ready data (module docstring); the specs that
    carry a ``filter`` record, in the set's order."""
    specs = []
    for s in spec_set.specs:
        if not s.filter:
            continue
        params = param_values(s) if all(r.value is not None for r in s.params.values()) else {}
        specs.append({"name": s.name, "group": s.group, "mode": s.mode,
                      "active_modes": list(s.active_modes) if s.active_modes is not None else None,
                      "status": s.status, "params": params, "scale": s.scale, **dict(s.filter)})
    return _plain({"format": FORMAT, "version": VERSION, "spec_set": spec_set.name, "setting": str(spec_set.setting),
                   "filter": dict(spec_set.metadata.get("filter") or {}), "specs": specs})


def report_json(spec_set: SpecSet) -> str:
    """:func:`report_data` as the text of the JSON file."""
    return json.dumps(report_data(spec_set), indent=1, ensure_ascii=False, allow_nan=False) + "\n"


def write_report(report: str | Path, markdown: str, spec_set: SpecSet) -> tuple[Path, Path]:
    """Write the Markdown filter report to ``report`` and its JSON beside it (:func:`json_path`), each
    atomically (:func:`specloco._io.atomic_write_text`); returns both paths."""
    report = Path(report)
    js = json_path(report)
    atomic_write_text(js, report_json(spec_set))
    atomic_write_text(report, markdown)
    return report, js


__all__ = ["FORMAT", "VERSION", "json_path", "param_values", "report_data", "report_json", "write_report"]
