"""The expert-consistency filter (paper §III-C): drop specs the expert itself violates.

For each spec, its exact (min/max) robustness is evaluated on every expert trajectory of the regimes
that judge it (its mode for a mode-specific spec, all regimes for a shared one). The values at the
valid times — alive steps (up to and including ``done``) with ``t >= max(warmup, lookback)``, where
``lookback >= H`` is the history the formula reads — form the set ``R``. The spec is kept iff
``median(R) >= 0`` (rule ``ge0``, the paper's) or ``median(R) > 0`` (rule ``gt0``, one of the paper
code's variants). Dropped specs stay in the output with ``status: dropped``; every spec gets a
``filter`` mapping with its statistics and the reason of the decision.

In a gait-aware (mg) set a shared spec is judged per regime, as the paper's R_φ runs over one
regime's trajectories: it is active in the modes whose regime passes the rule (recorded as the
spec's ``active_modes``) and dropped only if none does. Gait-agnostic sets pool every regime.

A kept spec whose robustness is ≤ 0 at 95 % of the expert's steps is flagged ``degenerate``: the
expert meets it only at its threshold (e.g. a flight share ≤ 0 for a walk that never flies), so it
gives tanh(0) = 0 at best and can only penalise. A kept spec with a fitted threshold equal to the
most extreme value the expert showed is flagged ``at_extreme``: the quantile sits on the data's edge
(e.g. a support-contact floor of 0 taken from a bound's flight phases), so it may never bind.

Statistics per spec: sample count, median, 5 % quantile (NumPy linear), satisfaction rate (share of
samples with ``ρ >= 0`` for rule ``ge0``, ``ρ > 0`` for ``gt0``), and the same per regime.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
from collections.abc import Mapping
from typing import Any

import numpy as np

from specloco.data.dataset import Dataset
from specloco.fitting.expert_data import (
    DEFAULT_WARMUP,
    FitError,
    check_against_data,
    check_warmups,
    spec_robustness,
    spec_warmup,
)
from specloco.fitting.filter_report import param_values
from specloco.stl.specset import Spec, SpecSet, resolved_horizon
from specloco.vocab import GAITS

RULES = {"ge0": "median >= 0", "gt0": "median > 0"}


@dataclasses.dataclass(frozen=True)
class FilterConfig:
    """Settings of ``specloco filter``.

    Attributes:
        rule: ``ge0`` (keep iff median ρ >= 0, the paper) or ``gt0`` (keep iff median ρ > 0).
        horizon: robustness horizon H; None uses the spec set's (or 10).
        warmup: steps dropped at the start of each trajectory.
        tracking_warmup: steps dropped at the start of each trajectory for the specs of the tracking
            group, if more than ``warmup`` (None: ``warmup``; ours): the experts start standing and
            need seconds to reach their speed (:data:`~specloco.fitting.expert_data.BUNDLED_TRACKING_WARMUP`).
        data_label: how the outputs name the dataset (e.g. its path relative to them); default its path.
    """

    rule: str = "ge0"
    horizon: int | None = None
    warmup: int = DEFAULT_WARMUP
    tracking_warmup: int | None = None
    data_label: str | None = None

    def __post_init__(self):
        if self.rule not in RULES:
            raise FitError(f"unknown filter rule {self.rule!r}; use 'ge0' (median >= 0) or 'gt0' (median > 0)")
        if self.horizon is not None and (not isinstance(self.horizon, int) or self.horizon < 0):
            raise FitError(f"horizon must be a non-negative integer, got {self.horizon!r}")
        check_warmups(self.warmup, self.tracking_warmup)


@dataclasses.dataclass(frozen=True)
class RegimeStats:
    samples: int
    median: float
    q05: float
    satisfaction: float


@dataclasses.dataclass(frozen=True)
class SpecStats:
    """The filter's findings for one spec.

    Attributes:
        name, group, mode: from the spec.
        regimes: the regimes that judged it.
        samples: number of robustness values in ``R``.
        median, q05: median and 5 % quantile of ``R`` (None for a spec the fitter skipped).
        satisfaction: share of ``R`` that satisfies the rule's sign test (None if skipped).
        per_regime: regime -> :class:`RegimeStats`.
        kept: the decision.
        reason: one line explaining it.
        params: the parameter values used: a number, or regime -> value for a per-regime parameter.
        active_modes: for a shared spec of a gait-aware set, the modes whose regime passed (else None).
        flags: warnings about a kept spec (``degenerate``, see the module docstring).
    """

    name: str
    group: str
    mode: str | None
    regimes: tuple[str, ...]
    samples: int
    median: float | None
    q05: float | None
    satisfaction: float | None
    per_regime: Mapping[str, RegimeStats]
    kept: bool
    reason: str
    params: Mapping[str, float | Mapping[str, float]]
    active_modes: tuple[str, ...] | None = None
    flags: tuple[str, ...] = ()
    scale: float | None = None


@dataclasses.dataclass(frozen=True)
class FilterResult:
    spec_set: SpecSet
    stats: tuple[SpecStats, ...]
    rule: str
    horizon: int
    warmup: int
    data_hash: str
    data_path: str
    tracking_warmup: int | None = None


def _satisfied(rho: np.ndarray, rule: str) -> np.ndarray:
    return rho >= 0 if rule == "ge0" else rho > 0


def _stats(rho: np.ndarray, rule: str) -> RegimeStats:
    return RegimeStats(
        samples=int(rho.size),
        median=float(np.median(rho)),
        q05=float(np.quantile(rho, 0.05)),
        satisfaction=float(np.mean(_satisfied(rho, rule))),
    )


DEGENERATE = "degenerate"
AT_EXTREME = "at_extreme"
FLAG_TEXT = {
    DEGENERATE: "robustness ≤ 0 at 95 % of the expert's steps: met only at the threshold, so it can only penalise",
    AT_EXTREME: "a fitted threshold is the expert's most extreme value: it may never bind",
}


def _passes(median: float, rule: str) -> bool:
    return median >= 0 if rule == "ge0" else median > 0


def judge(spec: Spec, per_regime: Mapping[str, np.ndarray], rule: str, setting: str = "ga") -> SpecStats:
    """Decide on one spec from its robustness values per regime.

    ``setting`` ``mg``: a shared spec is decided per regime (module docstring); ``ga``: pooled.
    """
    pooled = np.concatenate([v for v in per_regime.values()])
    total = _stats(pooled, rule)
    stats = {r: _stats(v, rule) for r, v in per_regime.items() if v.size}
    ok, bad = (">=", "<") if rule == "ge0" else (">", "<=")
    scope = ", ".join(per_regime)
    active_modes = None
    if setting == "mg" and spec.mode is None and len(stats) > 1:
        passing = [r for r, st in stats.items() if _passes(st.median, rule)]
        failing = [r for r in stats if r not in passing]
        kept = bool(passing)
        active_modes = tuple(passing) if kept and failing else None  # None: every mode
        why_not = "; ".join(
            f"{r}: median {stats[r].median:.4g} {bad} 0, {100 * stats[r].satisfaction:.0f} % satisfied" for r in failing)
        if kept and not failing:
            reason = f"kept in every mode: median robustness {ok} 0 on each regime's expert data ({scope})"
        elif kept:
            reason = f"kept in {', '.join(passing)}; inactive in {', '.join(failing)} ({why_not})"
        else:
            reason = f"dropped: inconsistent with every regime's expert ({why_not})"
    else:
        kept = _passes(total.median, rule)
        if kept:
            reason = f"kept: median robustness {total.median:.4g} {ok} 0 on {total.samples} expert samples ({scope})"
        else:
            reason = (
                f"dropped: median robustness {total.median:.4g} {bad} 0 on {total.samples} expert samples ({scope}); "
                f"the expert satisfies it at only {100 * total.satisfaction:.1f} % of the valid steps"
            )
    judged = np.concatenate([per_regime[r] for r in (active_modes or per_regime)])
    flags = ()
    if kept and np.quantile(judged, 0.95) <= 0:
        flags += (DEGENERATE,)
    if kept and any(r.provenance.get("at_data_extreme") for r in spec.params.values()):
        flags += (AT_EXTREME,)
    return SpecStats(
        spec.name, spec.group, spec.mode, tuple(per_regime), total.samples, total.median, total.q05,
        total.satisfaction, stats, kept, reason, param_values(spec), active_modes, flags, spec.scale,
    )


def _skipped_reason(spec: Spec) -> str:
    """The fitter's reason when it left this spec's parameters unfitted (``--skip-unfittable``)."""
    reasons = [r.provenance.get("skipped") for r in spec.params.values() if r.value is None]
    if reasons and all(reasons):
        text = str(reasons[0])
        return text.split(": ", 1)[1] if text.startswith("spec ") and ": " in text else text
    return ""


def filter_spec_set(spec_set: SpecSet, dataset: Dataset, config: FilterConfig = FilterConfig()) -> FilterResult:
    """Judge every spec (previous decisions are re-evaluated) and mark each active or dropped.

    Returns:
        :class:`FilterResult`: the spec set with ``status``/``filter`` per spec and
        ``metadata.filter``, and the statistics per spec.

    Raises:
        FitError: a spec is not fitted, its regime is missing from the data, or its robustness is NaN.
    """
    horizon = resolved_horizon(config.horizon, spec_set)
    check_against_data(spec_set, dataset)
    date = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    all_stats, specs = [], []
    for spec in spec_set.specs:
        skipped = _skipped_reason(spec)
        if skipped:
            stats = SpecStats(
                spec.name, spec.group, spec.mode, (), 0, None, None, None, {}, False,
                f"dropped: not fitted, {skipped}", {},
            )
        else:
            warmup = spec_warmup(spec, config.warmup, config.tracking_warmup)
            stats = judge(spec, spec_robustness(spec, dataset, horizon, warmup), config.rule, spec_set.setting)
        all_stats.append(stats)
        record: dict[str, Any] = {
            "decision": "kept" if stats.kept else "dropped",
            "reason": stats.reason,
            "rule": RULES[config.rule],
            "median": stats.median,
            "q05": stats.q05,
            "satisfaction": stats.satisfaction,
            "samples": stats.samples,
            "regimes": {
                r: {"median": s.median, "q05": s.q05, "satisfaction": s.satisfaction, "samples": s.samples}
                for r, s in stats.per_regime.items()
            },
            "data": dataset.data_hash,
            "horizon": horizon,
            "warmup": spec_warmup(spec, config.warmup, config.tracking_warmup),
            "date": date,
        }
        if stats.flags:
            record["flags"] = list(stats.flags)
        specs.append(dataclasses.replace(spec, status="active" if stats.kept else "dropped", filter=record,
                                         active_modes=stats.active_modes))
    metadata = dict(spec_set.metadata)
    metadata["filter"] = {
        "rule": RULES[config.rule],
        "data": dataset.data_hash,
        "data_path": config.data_label or str(dataset.path),
        "horizon": horizon,
        "warmup": config.warmup,
        **({"tracking_warmup": config.tracking_warmup} if config.tracking_warmup is not None else {}),
        "kept": [s.name for s in all_stats if s.kept],
        "dropped": [s.name for s in all_stats if not s.kept],
        "date": date,
    }
    out = dataclasses.replace(spec_set, specs=tuple(specs), horizon=horizon, metadata=metadata)
    return FilterResult(
        out, tuple(all_stats), config.rule, horizon, config.warmup, dataset.data_hash,
        config.data_label or str(dataset.path), config.tracking_warmup,
    )


# ------------------------------------------------------------------------------------------
# The Markdown report.


def _num(x: float | None) -> str:
    return "—" if x is None else f"{x:.4g}"


def _param_text(value: float | Mapping[str, float]) -> str:
    """``0.2`` or, per regime, ``walking_trot 0.08 / trot 0.22 / bound 0.69``."""
    if isinstance(value, Mapping):
        return " / ".join(f"{r} {_num(v)}" for r, v in value.items())
    return _num(value)


def _pct(x: float | None) -> str:
    return "—" if x is None else f"{100 * x:.1f} %"


def render_report(result: FilterResult, dataset: Dataset | None = None) -> str:
    """The filter report: one table row per spec, then per-regime medians."""
    ss = result.spec_set
    kept = [s for s in result.stats if s.kept]
    dropped = [s for s in result.stats if not s.kept]
    lines = [
        f"# Expert-consistency filter: `{ss.name}` ({ss.setting})",
        "",
        f"- Data: `{result.data_path}` (hash `{result.data_hash[:16]}`)",
    ]
    if dataset is not None:
        counts = ", ".join(
            f"{r} {d.num_trajectories}×{d.steps} ({d.terminated()} terminated early)"
            for r, d in dataset.regimes.items()
        )
        expert = (dataset.meta.get("expert") or {}).get("id", "unknown")
        lines.append(f"- Expert: `{expert}`; trajectories × steps per regime: {counts}")
    lines += [
        f"- Rule: keep a spec iff its {RULES[result.rule].replace('>=', '≥')} (exact robustness, horizon H = "
        f"{result.horizon}, steps before max({result.warmup}, lookback) and after termination excluded"
        + (f"; for the tracking specs, steps before max({max(result.warmup, result.tracking_warmup)}, lookback))"
           if result.tracking_warmup is not None and result.tracking_warmup > result.warmup else ")"),
        f"- Kept {len(kept)} of {len(result.stats)} specs"
        + (f"; dropped: {', '.join(f'`{s.name}`' for s in dropped)}" if dropped else "; none dropped"),
        "- Scale: the unit of the spec's robustness in the reward (the interquartile range of its robustness on "
        "every regime's expert data; `specloco.fitting.scales`)",
        "",
        "| Spec | Group | Mode | Parameters | Scale | Samples | Median ρ | 5 % quantile ρ | Satisfied | Decision "
        "| Reason |",
        "|---|---|---|---|---:|---:|---:|---:|---:|---|---|",
    ]
    for s in result.stats:
        params = ", ".join(f"{k}={_param_text(v)}" for k, v in s.params.items()) or "—"
        decision = "**kept**" if s.kept else "**dropped**"
        if s.flags:
            decision += f" ({', '.join(s.flags)})"
        reason = s.reason.split(": ", 1)[1] if s.reason.startswith(("kept: ", "dropped: ")) else s.reason
        mode = s.mode or ("all" if s.active_modes is None else ", ".join(s.active_modes))
        lines.append(
            f"| `{s.name}` | {s.group} | {mode} | {params} | {_num(s.scale)} | {s.samples} | {_num(s.median)} | "
            f"{_num(s.q05)} | {_pct(s.satisfaction)} | {decision} | {reason} |"
        )
    for flag, text in FLAG_TEXT.items():
        names = [s.name for s in result.stats if flag in s.flags]
        if names:
            lines += ["", f"Flagged `{flag}` ({text}): {', '.join(f'`{n}`' for n in names)}."]
    regimes = [r for r in GAITS if any(r in s.per_regime for s in result.stats)]
    lines += ["", "## Per regime", "", "Median robustness (satisfaction rate) on each regime's expert data"
              + ("; a shared spec is active in the modes whose regime passes the rule (inactive: ✗)."
                 if ss.setting == "mg" else "."), ""]
    lines.append("| Spec | " + " | ".join(regimes) + " |")
    lines.append("|---|" + "---:|" * len(regimes))
    for s in result.stats:
        cells = []
        for r in regimes:
            st = s.per_regime.get(r)
            off = s.active_modes is not None and r not in s.active_modes
            cells.append("—" if st is None else f"{_num(st.median)} ({100 * st.satisfaction:.0f} %)" + (" ✗" if off else ""))
        lines.append(f"| `{s.name}` | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
