"""Seed statistics: means over *training seeds* with stratified-bootstrap confidence intervals, and the
interquartile mean (IQM) across speeds.

The estimators are those of Agarwal et al., "Deep RL at the Edge of the Statistical Precipice" (the
``rliable`` library), written here in NumPy. rliable itself is only in the test extra, where
``tests/eval/test_stats.py`` checks these against it: it needs pandas < 3, arch and statsmodels, too
much for an install that only reports a few intervals, and its IQM and mean are NaN as soon as one
entry is (see NaN entries below).

- a *score matrix* has shape (n_seeds, n_speeds): one number per training seed and commanded speed
  (the seed's own per-speed metric over its rollouts); speeds play the role of rliable's tasks;
- **mean** of a speed: the mean over its seeds; **IQM**: the mean of the middle 50 % of all entries
  (the lowest and highest ``floor(0.25 · n)`` cut, as ``scipy.stats.trim_mean(x, 0.25)``);
- **stratified bootstrap**: each replicate resamples, independently for every speed, n_seeds seeds with
  replacement; the interval is the percentile interval of the statistic over the replicates.

NaN entries (a seed with no valid CoT at a speed) are left out of the statistic of the replicate
they fall in. With one seed there is no spread to resample: the interval is reported as "1 seed".
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping, Sequence

import numpy as np

from specloco.eval.errors import EvalError
from specloco.eval.metrics import EvalResult, RolloutMetrics, cot_summary

DEFAULT_REPS = 10_000
DEFAULT_CONFIDENCE = 0.95
DEFAULT_SEED = 0

METRICS: tuple[str, ...] = ("cot", "survival", "success")
"""The metrics given seed statistics: CoT (mean of the valid ones), survival rate, success rate."""


class StatsError(EvalError):
    """Bad input to the seed statistics (score matrix shape, reps, confidence, rollouts per seed)."""


@dataclasses.dataclass(frozen=True)
class Interval:
    """A point estimate with its bootstrap confidence interval.

    Attributes:
      estimate: the statistic on the data (NaN when no finite value entered it).
      low, high: the interval's bounds; NaN with one seed (no interval).
      n_seeds: training seeds the statistic is over.
      confidence: the interval's coverage (0.95).
    """

    estimate: float
    low: float
    high: float
    n_seeds: int
    confidence: float = DEFAULT_CONFIDENCE

    @property
    def has_interval(self) -> bool:
        return self.n_seeds > 1 and math.isfinite(self.low) and math.isfinite(self.high)

    def format(self, value: Callable[[float], str] = lambda v: f"{v:.2f}") -> str:
        """``"mean [low, high]"``, ``"mean (1 seed)"`` with one seed, ``"—"`` when undefined."""
        if not math.isfinite(self.estimate):
            return "—"
        if self.n_seeds <= 1:
            return f"{value(self.estimate)} (1 seed)"
        if not self.has_interval:
            return value(self.estimate)
        return f"{value(self.estimate)} [{value(self.low)}, {value(self.high)}]"

    def to_dict(self) -> dict[str, float | int | None]:
        f = lambda v: v if math.isfinite(v) else None  # noqa: E731
        return {"estimate": f(self.estimate), "low": f(self.low), "high": f(self.high), "n_seeds": self.n_seeds,
                "confidence": self.confidence}


def _check_scores(scores) -> np.ndarray:
    a = np.asarray(scores, dtype=np.float64)
    if a.ndim != 2 or a.shape[0] < 1 or a.shape[1] < 1:
        raise StatsError(f"a score matrix must have shape (n_seeds >= 1, n_speeds >= 1), got {a.shape}")
    return a


def mean_rows(samples: np.ndarray) -> np.ndarray:
    """Mean of the finite entries of each sample: (reps, n_seeds, n_speeds) -> (reps,) (NaN if none)."""
    x = samples.reshape(samples.shape[0], -1)
    ok = np.isfinite(x)
    n = ok.sum(axis=1)
    total = np.where(ok, x, 0.0).sum(axis=1)
    return np.where(n > 0, total / np.maximum(n, 1), np.nan)


def iqm_rows(samples: np.ndarray) -> np.ndarray:
    """Interquartile mean of the finite entries of each sample: (reps, n_seeds, n_speeds) -> (reps,)."""
    x = np.sort(samples.reshape(samples.shape[0], -1), axis=1)  # NaN sorts last
    n = np.isfinite(x).sum(axis=1)
    cut = np.floor(0.25 * n).astype(int)
    pos = np.arange(x.shape[1])[None, :]
    keep = (pos >= cut[:, None]) & (pos < (n - cut)[:, None])
    k = keep.sum(axis=1)
    return np.where(k > 0, np.where(keep, x, 0.0).sum(axis=1) / np.maximum(k, 1), np.nan)


def iqm(scores) -> float:
    """IQM of a score matrix (n_seeds, n_speeds): the mean of its middle 50 % of finite entries."""
    return float(iqm_rows(_check_scores(scores)[None])[0])


def stratified_indices(rng: np.random.Generator, n_seeds: int, n_speeds: int, reps: int) -> np.ndarray:
    """Seed indices of ``reps`` stratified resamples, shape (reps, n_seeds, n_speeds): column j of a
    replicate lists the seeds drawn (with replacement) for speed j, independently of the other speeds."""
    return rng.integers(0, n_seeds, size=(reps, n_seeds, n_speeds))


def stratified_bootstrap(scores, statistic: Callable[[np.ndarray], np.ndarray], *, reps: int = DEFAULT_REPS,
                         confidence: float = DEFAULT_CONFIDENCE, seed: int = DEFAULT_SEED) -> Interval:
    """The statistic of a score matrix with its percentile stratified-bootstrap interval.

    Args:
      scores: (n_seeds, n_speeds) array.
      statistic: maps samples (reps, n_seeds, n_speeds) to (reps,), e.g. :func:`mean_rows`, :func:`iqm_rows`.
      reps: bootstrap replicates.
      confidence: coverage of the interval, in (0, 1).
      seed: seed of the NumPy generator drawing the resamples (fixed: reports are reproducible).

    Returns:
      An :class:`Interval` (bounds NaN with one seed).
    """
    a = _check_scores(scores)
    if isinstance(reps, bool) or not isinstance(reps, int) or reps < 1:
        raise StatsError(f"bootstrap reps must be an integer >= 1, got {reps!r}")
    if not 0.0 < confidence < 1.0:
        raise StatsError(f"confidence must be in (0, 1), got {confidence!r}")
    n, m = a.shape
    estimate = float(statistic(a[None])[0])
    if n == 1:
        return Interval(estimate, math.nan, math.nan, 1, confidence)
    idx = stratified_indices(np.random.default_rng(seed), n, m, reps)
    stats = statistic(a[idx, np.arange(m)[None, None, :]])
    stats = stats[np.isfinite(stats)]
    if stats.size == 0:
        return Interval(estimate, math.nan, math.nan, n, confidence)
    alpha = 1.0 - confidence
    low, high = np.quantile(stats, [alpha / 2, 1.0 - alpha / 2])
    return Interval(estimate, float(low), float(high), n, confidence)


def mean_interval(values: Sequence[float], **kw) -> Interval:
    """Mean over seeds of one speed's scores (n_seeds,) with its bootstrap interval (:func:`stratified_bootstrap`)."""
    return stratified_bootstrap(np.asarray(values, dtype=np.float64).reshape(-1, 1), mean_rows, **kw)


def iqm_interval(scores, **kw) -> Interval:
    """IQM of a score matrix (n_seeds, n_speeds) with its stratified-bootstrap interval."""
    return stratified_bootstrap(scores, iqm_rows, **kw)


def _seed_value(metric: str, rollouts: Sequence[RolloutMetrics]) -> float:
    if metric == "cot":
        return cot_summary(rollouts)[0]  # the same rule as a speed's CoT (flagged rollouts)
    if metric == "survival":
        return float(np.mean([r.survived for r in rollouts]))
    if metric == "success":
        return float(np.mean([r.success for r in rollouts]))
    raise StatsError(f"unknown metric {metric!r}; use one of {', '.join(METRICS)}")


def seed_scores(result: EvalResult, metric: str) -> np.ndarray:
    """The score matrix (n_seeds, n_speeds) of ``metric`` for an evaluation that pooled its seeds.

    An evaluation of several controllers (``protocol.pooled_controllers``, the training seeds of one
    method) stores each controller's ``protocol.rollouts`` rollouts per speed one after another, in
    controller order; each seed's score is its own rollouts' metric.

    Raises:
      StatsError: an unknown metric, or a speed whose stored rollouts do not split into the seeds.
    """
    if metric not in METRICS:
        raise StatsError(f"unknown metric {metric!r}; use one of {', '.join(METRICS)}")
    n = int(result.protocol.get("pooled_controllers", 1) or 1)
    cols = []
    for s in result.speeds:
        rolls = s.rollouts
        if not rolls and n == 1:  # only the aggregate was stored: it is the single seed's score
            cols.append([{"cot": s.cot_mean, "survival": s.survival_rate, "success": s.success_rate}[metric]])
            continue
        if len(rolls) == 0 or len(rolls) % n:
            raise StatsError(f"{result.method} ({result.setting}) vx={s.cmd_vx:g}: {len(rolls)} stored rollouts do "
                             f"not split into {n} seeds (re-evaluate with per-rollout metrics kept)")
        k = len(rolls) // n
        cols.append([_seed_value(metric, rolls[i * k:(i + 1) * k]) for i in range(n)])
    if not cols:
        raise StatsError(f"{result.method} ({result.setting}): no speeds evaluated")
    return np.asarray(cols, dtype=np.float64).T


@dataclasses.dataclass(frozen=True)
class SeedStats:
    """Seed statistics of one evaluation (one method, one H).

    Attributes:
      method, setting, horizon: as the evaluation's.
      n_seeds: training seeds pooled in it.
      speeds: the commanded speeds, (n_speeds,).
      per_speed: metric -> one :class:`Interval` per speed (mean over seeds).
      iqm: metric -> IQM over seeds × speeds with its stratified-bootstrap interval.
    """

    method: str
    setting: str
    horizon: int | None
    n_seeds: int
    speeds: tuple[float, ...]
    per_speed: Mapping[str, tuple[Interval, ...]]
    iqm: Mapping[str, Interval]

    def to_dict(self) -> dict:
        return {"method": self.method, "setting": self.setting, "horizon": self.horizon, "n_seeds": self.n_seeds,
                "speeds": list(self.speeds),
                "per_speed": {k: [i.to_dict() for i in v] for k, v in self.per_speed.items()},
                "iqm": {k: v.to_dict() for k, v in self.iqm.items()}}


def seed_stats(result: EvalResult, *, reps: int = DEFAULT_REPS, confidence: float = DEFAULT_CONFIDENCE,
               seed: int = DEFAULT_SEED) -> SeedStats:
    """Per-speed means over seeds and IQMs across speeds, with intervals, of every metric in :data:`METRICS`."""
    per_speed, iqms = {}, {}
    n = 1
    for metric in METRICS:
        scores = seed_scores(result, metric)
        n = scores.shape[0]
        per_speed[metric] = tuple(mean_interval(scores[:, j], reps=reps, confidence=confidence, seed=seed)
                                  for j in range(scores.shape[1]))
        iqms[metric] = iqm_interval(scores, reps=reps, confidence=confidence, seed=seed)
    return SeedStats(result.method, result.setting, result.horizon, n, tuple(s.cmd_vx for s in result.speeds),
                     per_speed, iqms)
