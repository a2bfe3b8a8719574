"""From the candidates of every group to one spec set and its report: gait modes checked against the
setting, duplicates counted (``combined_*`` formulas only repeat the groups), names made unique, groups
decided (the group's key, else the predicate's category, else the signals used)."""

from __future__ import annotations

import json
from collections.abc import Collection
from pathlib import Path
from typing import Any

from specloco import __version__
from specloco._io import atomic_write_text
from specloco.catalog import SIGNALS
from specloco.llm.aliases import norm_key
from specloco.llm.errors import ImportFormatError, LLMConfigError
from specloco.llm.importers.candidates import ImportCandidate, file_candidates
from specloco.llm.importers.formats import collect_groups, load_source
from specloco.llm.importers.per_regime import apply_regime_tags, expand_regime_lists
from specloco.llm.importers.normalise import var_names
from specloco.llm.importers.report import ImportReport, ImportResult, PredicateReport
from specloco.llm.schema import normalize_mode, snake_name
from specloco.stl import ParamRule, Spec, SpecError, SpecSet, format_formula, parse_formula, save_spec_set
from specloco.vocab import SettingError, normalize_setting

_TRACKING_SIGNALS = {"vx", "vy", "wz", "vx_cmd", "vy_cmd", "wz_cmd", "vx_error", "vy_error", "wz_error", "vel_error_norm",
                     "vx_rel_error", "vy_rel_error", "wz_rel_error"}


def _group_by_signals(node, signals_kind: dict[str, str]) -> str:
    names = var_names(node)
    if names & _TRACKING_SIGNALS:
        return "tracking"
    if any(signals_kind.get(n) == "window" for n in names):
        return "pattern"
    return "safety"


def import_llm_output(
    source: str | Path | dict | list,
    setting: str,
    *,
    name: str | None = None,
    signals: Collection[str] | None = None,
    metadata: dict[str, Any] | None = None,
) -> ImportResult:
    """Import a recorded LLM output.

    Args:
        source: a JSON file path, JSON text (fences/prose tolerated) or the decoded data.
        setting: ``ga`` (gait-agnostic: gait-specific predicates are not imported) or ``mg``.
        name: spec-set name (default: the file stem, or ``imported-<setting>``).
        signals: allowed signal names (default: the catalogue).
        metadata: extra provenance merged into the spec set's metadata (model, origin ...).

    Returns:
        :class:`ImportResult`; ``spec_set`` is ``None`` when no predicate could be mapped.

    Raises:
        ImportFormatError: not JSON, or no predicate/formula anywhere in it.
    """
    try:
        setting = normalize_setting(setting)
    except SettingError as err:
        raise LLMConfigError(str(err)) from None
    data, label, digest, answer_notes = load_source(source)
    kinds = _signal_kinds(signals)
    groups, warnings, file_defs, described = collect_groups(data)
    if not groups:
        raise ImportFormatError(
            f"{label}: no predicates or formulas found (top-level keys: "
            f"{', '.join(map(str, data)) if isinstance(data, dict) else type(data).__name__})"
        )
    set_name = name or (snake_name(Path(label).stem).replace("_", "-") if not label.startswith("<") else f"imported-{setting}")
    cands = file_candidates(groups, frozenset(kinds), file_defs, described)
    cands = apply_regime_tags(expand_regime_lists(cands, setting), setting, frozenset(kinds))
    decide = _Decisions(setting, kinds)
    for c in [c for c in cands if not c.combined] + [c for c in cands if c.combined]:
        decide(c)
    report = ImportReport(label, digest, setting, set_name, tuple(decide.reports), tuple(warnings), answer_notes)
    if not decide.specs:
        return ImportResult(None, report)
    return ImportResult(_spec_set(report, tuple(decide.specs), metadata), report)


def _signal_kinds(signals: Collection[str] | None) -> dict[str, str]:
    """Allowed signal name -> kind ("step"/"window"); names outside the catalogue count as "step"."""
    if signals is None:
        return {n: s.kind for n, s in SIGNALS.items()}
    return {n: SIGNALS[n].kind if n in SIGNALS else "step" for n in signals}


class _Decisions:
    """Decides each candidate in turn (``self(c)``): duplicate, unmapped or a spec; keeps the report rows."""

    def __init__(self, setting: str, kinds: dict[str, str]):
        self.setting = setting
        self.kinds = kinds
        self.signals = frozenset(kinds)
        self.reports: list[PredicateReport] = []
        self.specs: list[Spec] = []
        self.seen_formula: dict[tuple[str, str | None], str] = {}  # (formula, mode) -> spec name
        self.seen_orig: dict[str, str] = {}  # what the model wrote -> what became of it
        self.used_names: set[str] = set()

    def __call__(self, c: ImportCandidate) -> None:
        mode, problem = self.mode_of(c)
        text = format_formula(c.wrapped) if c.wrapped is not None and problem is None else None
        duplicate = f"repeats {c.repeats}" if c.repeats else self.duplicate_of(c, text, mode)
        if duplicate is not None:
            self.reports.append(PredicateReport(c.name, c.path, c.original, "duplicate", reason=duplicate))
            if c.merged and c.orig_key:  # a per-regime variant: what repeats it later repeats the merged spec
                self.seen_orig.setdefault(c.orig_key, c.repeats or "")
        elif problem is not None or text is None:
            self.reports.append(
                PredicateReport(c.name, c.path, c.original, "unmapped", mode=mode, notes=tuple(c.notes),
                                reason=problem or "could not be mapped")
            )
            if c.orig_key:
                self.seen_orig.setdefault(c.orig_key, f"unmapped predicate {c.name}")
        else:
            self.accept(c, text, mode)

    def mode_of(self, c: ImportCandidate) -> tuple[str | None, str | None]:
        """``(mode, problem)``: the gait mode in this setting, and why the candidate cannot be imported."""
        ok, mode = normalize_mode(c.mode_raw)
        problem = c.problem
        if problem is None and not ok:
            where = f" (the regime given at {c.mode_path})" if c.mode_path else ""
            problem = f"gait family {c.mode_raw!r} is not one of walking_trot, trot, bound{where}"
        if problem is None and self.setting == "ga" and mode is not None:
            problem = f"gait-specific ({c.mode_raw}) predicate; the gait-agnostic setting has no gait modes"
        return (None if self.setting == "ga" else mode), problem

    def duplicate_of(self, c: ImportCandidate, text: str | None, mode: str | None) -> str | None:
        same = (self.seen_formula.get((text, mode)) or self.seen_formula.get((text, None))) if text else None
        if not c.combined:
            return f"same formula as spec {same}" if same else None
        if same is None and c.orig_key:
            same = self.seen_orig.get(c.orig_key)
        return f"repeats {same}" if same is not None else None

    def accept(self, c: ImportCandidate, text: str, mode: str | None) -> None:
        group = c.group_hint or _category_group(c.category) or _group_by_signals(c.wrapped, self.kinds)
        spec_name = _unique(snake_name(c.name), mode, self.used_names)
        self.used_names.add(spec_name)
        params = sorted(var_names(c.wrapped) - self.signals)
        description = f"{c.reason.strip()} [imported from {c.path}: {c.original.strip()}]".strip()
        try:
            parse_formula(text)
        except SpecError as err:  # pragma: no cover - the printer's output always parses
            self.reports.append(PredicateReport(c.name, c.path, c.original, "unmapped", reason=f"internal: {err}"))
            return
        rules = {p: ParamRule(provenance=c.param_provenance[p]) if p in c.param_provenance else ParamRule()
                 for p in params}
        self.specs.append(Spec(spec_name, group, text, mode, rules, description))
        status = "approximate" if c.approx else "mapped"
        self.reports.append(
            PredicateReport(c.name, c.path, c.original, status, spec_name, text, group, mode,
                            tuple(dict.fromkeys(c.notes + [f"approximate: {a}" for a in c.approx])))
        )
        self.seen_formula[(text, mode)] = spec_name
        if c.orig_key:
            self.seen_orig.setdefault(c.orig_key, f"spec {spec_name}")


def _spec_set(report: ImportReport, specs: tuple[Spec, ...], metadata: dict[str, Any] | None) -> SpecSet:
    counts = report.counts()
    source = Path(report.source_file).name
    meta = {
        "source": "llm-import",
        "source_file": source,
        "source_sha256": report.source_sha256,
        "import_counts": counts,
        "unmapped": [f"{p.name}: {p.reason}" for p in report.unmapped],
        "llm_warnings": list(report.llm_warnings),
    }
    meta.update(metadata or {})
    meta.setdefault("importer", f"specloco {__version__} (specloco llm import)")
    return SpecSet(
        name=report.spec_set_name,
        setting=report.setting,
        specs=specs,
        horizon=None,
        description=f"Imported from {source}: {counts['mapped'] + counts['approximate']} specs, "
        f"{counts['unmapped']} predicates not mapped (see the import report).",
        metadata=meta,
    )


def _category_group(category: str | None) -> str | None:
    if not category:
        return None
    key = norm_key(category)
    for word, grp in (("safe", "safety"), ("track", "tracking"), ("gait", "pattern"), ("pattern", "pattern")):
        if word in key:
            return grp
    return None


def _unique(base: str, mode: str | None, used: set[str]) -> str:
    if base not in used:
        return base
    if mode and f"{base}_{mode}" not in used:
        return f"{base}_{mode}"
    k = 2
    while f"{base}_{k}" in used:
        k += 1
    return f"{base}_{k}"


def write_import(result: ImportResult, out: str | Path) -> tuple[Path | None, Path, Path]:
    """Write the spec set (if any) to ``out`` and the report beside it (``<stem>.import-report.md``
    and ``.json``); returns the three paths (the first is ``None`` when nothing was imported)."""
    out = Path(out)
    stem = out.name[: -len(out.suffix)] if out.suffix else out.name
    md = out.with_name(f"{stem}.import-report.md")
    js = out.with_name(f"{stem}.import-report.json")
    atomic_write_text(md, result.report.to_markdown())
    atomic_write_text(js, json.dumps(result.report.to_dict(), indent=1, ensure_ascii=False) + "\n")
    yaml_path = None
    if result.spec_set is not None:
        yaml_path = save_spec_set(result.spec_set, out)
    return yaml_path, md, js
