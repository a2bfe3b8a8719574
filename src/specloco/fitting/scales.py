"""Spec scales: the unit in which the reward reads each spec's robustness.

Robustness is a margin in the units of the spec's signals: N·m for a torque limit (margins ~9),
rad for a tilt bound (~0.1), m for a height (~0.01), shares and contact counts. A soft-min over a
group's specs in raw units lets the smallest number win whatever it means. So every spec gets a
scale fitted from the expert data, and the reward divides the spec's robustness by it
(:class:`specloco.rewards.stl.STLReward`, ``spec_scale: fitted``).

The scale is the interquartile range (q75 − q25, NumPy linear quantiles) of the spec's exact
robustness on the expert data of **every** regime in the dataset — a mode-specific spec too, and each
regime scored with its own parameter values — at the steps that count (alive, ``t >= max(warmup,
lookback)``). Every regime, because a spec's own expert often sits at a constant (a walk's flight
share is 0, so is the spread of ``p_flight <= 0`` on walking data), while across the experts the
quantity varies as much as the behaviours a policy may show. The interquartile range rather than
the standard deviation, because a few falls or a bound's flight phases would otherwise set the unit.

Where the interquartile range is degenerate (≤ 1e-6, e.g. an integer signal constant at half the
samples) the scale is the 5–95 % range; where that is degenerate too, the largest magnitude of the
spec's parameter values; failing that, 1. The rule used is recorded in the scale's provenance.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt

import numpy as np

from specloco.data.dataset import Dataset
from specloco.fitting.expert_data import FitError, spec_robustness, spec_warmup
from specloco.stl.specset import Spec, SpecSet

TINY = 1e-6
"""A spread at or below this is degenerate (see the module docstring)."""


def scale_of(robustness: np.ndarray, param_values: list[float]) -> tuple[float, str]:
    """(scale, rule) from a spec's pooled expert robustness [K] and its parameter values."""
    q05, q25, q75, q95 = np.quantile(robustness, (0.05, 0.25, 0.75, 0.95))
    if q75 - q25 > TINY:
        return float(q75 - q25), "iqr"
    if q95 - q05 > TINY:
        return float(q95 - q05), "q05-q95"
    magnitude = max((abs(v) for v in param_values), default=0.0)
    if magnitude > TINY:
        return float(magnitude), "parameter magnitude"
    return 1.0, "none (no spread, no parameter)"


def fit_spec_scale(spec: Spec, dataset: Dataset, horizon: int, warmup: int) -> Spec:
    """``spec`` with its ``scale`` fitted (unchanged where its parameters are not fitted)."""
    if any(r.value is None for r in spec.params.values()):
        return spec
    try:
        per_regime = spec_robustness(spec, dataset, horizon, warmup, regimes=tuple(dataset.regimes))
    except FitError:
        return spec  # no valid sample anywhere: the filter reports why
    pooled = np.concatenate(list(per_regime.values()))
    values = [v for r in spec.params.values() for v in ([r.value] + list((r.values or {}).values()))]
    scale, rule = scale_of(pooled, values)
    provenance = {
        "rule": rule,
        "statistic": "q75 - q25 of the exact robustness on every regime's expert data",
        "regimes": list(per_regime),
        "samples": int(pooled.size),
        "data": dataset.data_hash,
        "horizon": horizon,
        "warmup": warmup,
        "date": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
    }
    return dataclasses.replace(spec, scale=scale, scale_provenance=provenance)


def fit_scales(spec_set: SpecSet, dataset: Dataset, horizon: int, warmup: int,
               tracking_warmup: int | None = None) -> SpecSet:
    """Every spec of ``spec_set`` (fitted parameters) with its robustness scale, each at the steps its
    fit used (:func:`~specloco.fitting.expert_data.spec_warmup`)."""
    return dataclasses.replace(spec_set, specs=tuple(
        fit_spec_scale(s, dataset, horizon, spec_warmup(s, warmup, tracking_warmup)) for s in spec_set.specs))
