"""The evidence ``specloco refine`` gives the LLM: readers of the filter's statistics, a training run's
``metrics.csv`` and an evaluation's ``metrics.json``, gathered per spec by :func:`gather_evidence`.

Each part is optional; what is missing is said so (:attr:`Evidence.missing`). See :mod:`specloco.llm.refine`
for what each part holds and how the prompt uses it.
"""

from __future__ import annotations

import csv
import dataclasses
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from specloco._io import sha256_file
from specloco.llm.errors import LLMConfigError
from specloco.stl import SpecSet

_TRAIN_METRICS = "metrics.csv"
_EVAL_METRICS = "metrics.json"


class RefineEvidenceError(LLMConfigError):
    """An evidence path given to ``specloco refine`` is missing or holds something unreadable; the
    message names the path."""


@dataclass(frozen=True)
class ExpertStats:
    """The filter's judgement of one spec on the expert data."""

    decision: str  # kept | dropped
    median: float | None
    q05: float | None
    satisfaction: float | None  # fraction of the expert's valid steps with robustness >= 0
    flags: tuple[str, ...] = ()
    reason: str = ""
    regimes: Mapping[str, Mapping[str, float | None]] = dataclasses.field(default_factory=dict)


@dataclass(frozen=True)
class SpecEvidence:
    """Everything measured about one spec."""

    name: str
    group: str
    mode: str | None
    formula: str
    expert: ExpertStats | None = None
    train_rho: float | None = None  # mean per-step robustness at the training run's last evaluation
    eval_rho: Mapping[float, float] = dataclasses.field(default_factory=dict)  # speed -> mean robustness
    eval_satisfied: tuple[int, int] | None = None  # (rollouts with mean robustness >= 0, rollouts judged)
    active_modes: tuple[str, ...] | None = None  # a shared spec's modes kept by the filter (None: all)


@dataclass(frozen=True)
class SpeedOutcome:
    """The evaluated policy at one commanded speed."""

    cmd_vx: float
    survival: float
    success: float
    prescribed_gait: str | None
    dominant_gait: str | None
    gait_match: str

    @property
    def gait_failed(self) -> bool:
        return self.prescribed_gait is not None and self.gait_match not in ("Success", "NA", "—")


@dataclass(frozen=True)
class Evidence:
    """The evidence of one refinement.

    Attributes:
        specs: per spec of the old set, in its order.
        speeds: the evaluation per commanded speed (empty without an evaluation).
        sources: kind -> (path as given, sha256 of the file read) for each part given.
        missing: one sentence per kind of evidence that is not available, and why.
        train_step: env step of the training evaluation the robustness comes from.
    """

    specs: tuple[SpecEvidence, ...]
    speeds: tuple[SpeedOutcome, ...] = ()
    sources: Mapping[str, tuple[str, str]] = dataclasses.field(default_factory=dict)
    missing: tuple[str, ...] = ()
    train_step: int | None = None


def _float(x: Any) -> float | None:
    try:
        v = float(x)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def _expert_from_record(rec: Mapping[str, Any]) -> ExpertStats | None:
    if not rec or "decision" not in rec:
        return None
    regimes = {str(r): {"median": _float(v.get("median")), "q05": _float(v.get("q05")),
                        "satisfaction": _float(v.get("satisfaction"))}
               for r, v in (rec.get("regimes") or {}).items() if isinstance(v, Mapping)}
    return ExpertStats(str(rec["decision"]), _float(rec.get("median")), _float(rec.get("q05")),
                       _float(rec.get("satisfaction")), tuple(rec.get("flags") or ()), str(rec.get("reason", "")),
                       regimes)


def _cells(line: str) -> list[str]:
    inner = line.strip()
    inner = inner[1:] if inner.startswith("|") else inner
    inner = inner[:-1] if inner.endswith("|") else inner
    return [c.strip() for c in inner.split("|")]


def read_filter_report(path: str | Path) -> dict[str, ExpertStats]:
    """Spec name -> :class:`ExpertStats` from a filter report's statistics.

    Filtering writes its statistics as data, in the JSON beside the Markdown report
    (:mod:`specloco.fitting.filter_report`: ``REPORT.md`` -> ``REPORT.json``); ``path`` may name the
    Markdown report or the JSON, and the JSON is what is read (with the per-regime statistics). Only a
    report written before filtering wrote the JSON (no JSON beside it) falls back to parsing the
    Markdown report's main table (:func:`_read_markdown_filter_report`; no per-regime statistics there).

    Raises:
        RefineEvidenceError: the file is unreadable, not a filter report, or has no specs.
    """
    path = Path(path)
    source = _filter_report_file(path)
    if source.suffix.lower() == ".json":
        return _read_json_filter_report(source, path)
    return _read_markdown_filter_report(path)


def _filter_report_file(path: Path) -> Path:
    """The file :func:`read_filter_report` reads for ``path``: the JSON beside a Markdown report when
    there is one, else ``path`` itself."""
    from specloco.fitting.filter_report import json_path

    if path.suffix.lower() == ".json":
        return path
    js = json_path(path)
    return js if js.is_file() else path


def _read_json_filter_report(path: Path, given: Path) -> dict[str, ExpertStats]:
    """Spec name -> :class:`ExpertStats` from a filter report's JSON (:mod:`specloco.fitting.filter_report`)."""
    import json

    from specloco.fitting.filter_report import FORMAT

    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, ValueError) as err:
        raise RefineEvidenceError(f"--filter-report {given}: cannot read {path.name}: {err}") from None
    if not isinstance(doc, Mapping) or doc.get("format") != FORMAT or not isinstance(doc.get("specs"), list):
        raise RefineEvidenceError(f"--filter-report {given}: {path.name} is not a filter report's JSON "
                                  f"(format {FORMAT!r}, as `specloco filter` writes beside its report)")
    out = {str(rec["name"]): stats for rec in doc["specs"]
           if isinstance(rec, Mapping) and "name" in rec and (stats := _expert_from_record(rec)) is not None}
    if not out:
        raise RefineEvidenceError(f"--filter-report {given}: {path.name} lists no filtered specs")
    return out


def _read_markdown_filter_report(path: Path) -> dict[str, ExpertStats]:
    """Spec name -> :class:`ExpertStats` from the main table of a Markdown filter report: only for a
    report written before filtering wrote its JSON (:func:`read_filter_report`)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise RefineEvidenceError(f"--filter-report {path}: cannot read: {err}") from None
    lines = text.splitlines()
    head = next((i for i, ln in enumerate(lines) if ln.startswith("| Spec |") and "Median" in ln), None)
    if head is None:
        raise RefineEvidenceError(f"--filter-report {path}: no filter table (the '| Spec | Group | Mode | ... |' "
                                  "table that `specloco filter` writes)")
    cols = [c.lower() for c in _cells(lines[head])]

    def col(word: str) -> int:
        return next(i for i, c in enumerate(cols) if c.startswith(word))

    try:
        i_spec, i_med, i_q05, i_sat, i_dec = col("spec"), col("median"), col("5 %"), col("satisfied"), col("decision")
    except StopIteration:
        raise RefineEvidenceError(f"--filter-report {path}: the filter table lacks one of the columns Spec, "
                                  f"Median ρ, 5 % quantile ρ, Satisfied, Decision (has: {', '.join(cols)})") from None
    out: dict[str, ExpertStats] = {}
    for ln in lines[head + 2:]:
        if not ln.startswith("|"):
            break
        c = _cells(ln)
        if len(c) < len(cols):
            continue
        reason = " | ".join(c[len(cols) - 1:]) if i_dec < len(cols) - 1 else ""
        decision = c[i_dec]
        flags = re.search(r"\(([^)]*)\)", decision)
        sat = c[i_sat].replace("%", "").strip()
        out[c[i_spec].strip("`")] = ExpertStats(
            decision="kept" if "kept" in decision else "dropped",
            median=_float(c[i_med]), q05=_float(c[i_q05]),
            satisfaction=None if _float(sat) is None else _float(sat) / 100.0,
            flags=tuple(f.strip() for f in flags.group(1).split(",")) if flags else (),
            reason=reason)
    if not out:
        raise RefineEvidenceError(f"--filter-report {path}: the filter table has no rows")
    return out


def read_train_robustness(run_dir: str | Path) -> tuple[dict[str, float], int | None, Path]:
    """``(spec -> mean per-step robustness, step, metrics file)`` at a training run's last evaluation
    that logged per-spec robustness; ``({}, None, file)`` when the run logged none.

    Raises:
        RefineEvidenceError: the folder or its ``metrics.csv`` is missing or unreadable.
    """
    run_dir = Path(run_dir)
    path = run_dir / _TRAIN_METRICS
    if not run_dir.is_dir():
        raise RefineEvidenceError(f"--train-run {run_dir}: no such training run directory")
    try:
        with open(path, encoding="utf-8", newline="") as fh:
            rows = list(csv.DictReader(fh))
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise RefineEvidenceError(f"--train-run {run_dir}: cannot read {path.name}: {err}") from None
    prefix = "eval/episode_stl/"
    for row in reversed(rows):
        length = _float(row.get("eval/avg_episode_length"))
        values = {k[len(prefix):]: _float(v) for k, v in row.items() if k and k.startswith(prefix)}
        values = {k: v for k, v in values.items() if v is not None}
        if values and length and length > 0:
            return {k: v / length for k, v in values.items()}, int(float(row.get("step") or 0)), path
    return {}, None, path


def read_evaluation(eval_dir: str | Path):
    """The :class:`specloco.eval.metrics.EvalResult` of an evaluation folder (or its ``metrics.json``).

    Raises:
        RefineEvidenceError: missing or not a specloco evaluation.
    """
    from specloco.errors import SpeclocoError
    from specloco.eval.metrics import EvalResult

    p = Path(eval_dir)
    path = p / _EVAL_METRICS if p.is_dir() else p
    if not path.is_file():
        raise RefineEvidenceError(f"--eval {eval_dir}: no evaluation there (expected {path})")
    try:
        return EvalResult.read_json(path), path
    except SpeclocoError as err:
        raise RefineEvidenceError(f"--eval {eval_dir}: {err}") from None


def gather_evidence(spec_set: SpecSet, *, filter_report: str | Path | None = None,
                    train_run: str | Path | None = None, eval_dir: str | Path | None = None) -> Evidence:
    """Collect the evidence about ``spec_set`` (see the module docstring); any part may be ``None``.

    Filter statistics come from ``filter_report`` when given, else from the specs' own ``filter``
    records (a filtered set carries them).
    """
    sources: dict[str, tuple[str, str]] = {}
    missing: list[str] = []
    expert: dict[str, ExpertStats] = {}
    if filter_report is not None:
        expert = read_filter_report(filter_report)
        read = _filter_report_file(Path(filter_report))  # the JSON beside the report, when there is one
        sources["filter report"] = (str(read), sha256_file(read))
    else:
        expert = {s.name: e for s in spec_set.specs if (e := _expert_from_record(s.filter)) is not None}
        if expert:
            sources["filter report"] = ("the spec set's own filter records", "")
    if not expert:
        missing.append("expert robustness: no filter report was given and the spec set carries no filter records")
    train: dict[str, float] = {}
    step = None
    if train_run is not None:
        train, step, path = read_train_robustness(train_run)
        sources["training run"] = (str(train_run), sha256_file(path))
        if not train:
            missing.append("robustness during training: the training run logged no per-spec robustness (its "
                           "metrics.csv has no eval/episode_stl/* columns: training evaluations were off)")
    else:
        missing.append("robustness during training: no training run was given")
    speeds: tuple[SpeedOutcome, ...] = ()
    eval_rho: dict[str, dict[float, float]] = {}
    eval_sat: dict[str, tuple[int, int]] = {}
    if eval_dir is not None:
        result, path = read_evaluation(eval_dir)
        sources["evaluation"] = (str(eval_dir), sha256_file(path))
        speeds = tuple(SpeedOutcome(s.cmd_vx, s.survival_rate, s.success_rate, s.prescribed_gait, s.dominant_gait,
                                    s.gait_match) for s in result.speeds)
        for s in result.speeds:
            for name, rho in s.robustness.items():
                if math.isfinite(rho):
                    eval_rho.setdefault(name, {})[s.cmd_vx] = rho
            for r in s.rollouts:
                for name, rho in r.robustness.items():
                    if math.isfinite(rho):
                        k, n = eval_sat.get(name, (0, 0))
                        eval_sat[name] = (k + (rho >= 0), n + 1)
        if not eval_rho:
            missing.append("robustness during evaluation: the evaluation reports no per-spec robustness")
    else:
        missing.append("evaluation: no evaluation folder was given (no per-speed survival, success or gait)")
    specs = tuple(SpecEvidence(s.name, s.group, s.mode, s.formula, expert.get(s.name), train.get(s.name),
                               dict(sorted(eval_rho.get(s.name, {}).items())), eval_sat.get(s.name),
                               s.active_modes if s.mode is None else None)
                  for s in spec_set.specs)
    return Evidence(specs, speeds, sources, tuple(missing), step)


__all__ = [
    "Evidence", "ExpertStats", "RefineEvidenceError", "SpecEvidence", "SpeedOutcome", "gather_evidence",
    "read_evaluation", "read_filter_report", "read_train_robustness",
]
