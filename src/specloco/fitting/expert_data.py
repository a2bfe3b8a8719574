"""What fitting, filtering and spec scales read off an expert dataset: which regimes judge a spec,
the steps that count, and a spec's exact robustness on the expert's trajectories."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from specloco.data.dataset import Dataset
from specloco.stl import compile_spec
from specloco.stl.errors import SpecError, UnboundParameterError, UnknownSignalError
from specloco.stl.specset import Spec, SpecSet, validate_spec_set
from specloco.vocab import GROUPS

DEFAULT_WARMUP = 50
"""Control steps dropped at the start of every trajectory (the paper drops the first 50 of 500)."""


class FitError(SpecError):
    """A spec whose parameters cannot be fitted (not monotone, no data, ...); names spec and parameter."""


TRACKING = GROUPS[1]  # (safety, tracking, pattern)

BUNDLED_TRACKING_WARMUP = 150
"""The tracking warm-up the bundled fitted sets use (``scripts/fit_bundled.py``; ours): every expert
trajectory starts standing, and the scripted experts take 1–3 s to reach their commanded speed.
Measured on 8 trajectories per regime (seed 5): the window-mean speed error at steps 50 / 100 / 200 was
0.03–0.23 / 0–0.14 / 0–0.06 of the command in walking trot, 0.40–0.53 / 0–0.14 / 0–0.10 in trot and
0.71–0.73 / 0.19–0.21 / 0.01–0.05 in bound. Fitted from step 50, a tracking threshold measures the
start-up, not how well the expert keeps its speed (the 95 % quantile of the bound's error was 0.53
from step 50, 0.12 from step 100)."""


def spec_warmup(spec: Spec, warmup: int, tracking_warmup: int | None) -> int:
    """The steps dropped at the start of each trajectory for ``spec``: ``warmup``, or for a spec of
    the tracking group the larger of it and ``tracking_warmup`` (None: no separate tracking warm-up)."""
    if spec.group == TRACKING and tracking_warmup is not None:
        return max(int(warmup), int(tracking_warmup))
    return int(warmup)


def check_warmups(warmup, tracking_warmup) -> None:
    """Both warm-ups are non-negative integers (``tracking_warmup`` may be None), else FitError."""
    for name, value, optional in (("warmup", warmup, False), ("tracking-warmup", tracking_warmup, True)):
        if optional and value is None:
            continue
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise FitError(f"{name} must be a non-negative integer, got {value!r}")


def spec_regimes(spec: Spec, dataset: Dataset) -> tuple[str, ...]:
    """The regimes whose data judge ``spec``: its mode, or every regime in the data."""
    if spec.mode is not None:
        if spec.mode not in dataset.regimes:
            have = ", ".join(dataset.regimes) or "none"
            raise FitError(
                f"spec {spec.name!r} is for regime {spec.mode!r}, but the dataset {dataset.path} has no "
                f"{spec.mode} trajectories (it has: {have}); collect them with --regime {spec.mode}"
            )
        return (spec.mode,)
    return tuple(dataset.regimes)


def check_against_data(spec_set: SpecSet, dataset: Dataset) -> None:
    """Every signal a spec uses is in the dataset (else a clear error naming spec and signal)."""
    try:
        validate_spec_set(spec_set, dataset.signal_info)
    except UnknownSignalError as exc:
        raise FitError(f"{exc} — the dataset {dataset.path} has no such signal") from None


def valid_start(spec: Spec, horizon: int, warmup: int, shapes) -> int:
    """First step at which a spec's value counts: ``max(warmup, lookback)``."""
    return max(int(warmup), compile_spec(spec, shapes, horizon=horizon).lookback)


def spec_robustness(spec: Spec, dataset: Dataset, horizon: int, warmup: int,
                    regimes: Sequence[str] | None = None) -> dict[str, np.ndarray]:
    """Exact robustness of ``spec`` at its valid times, per regime: regime -> [K] float64.

    Each regime's trajectories are scored with that regime's parameter values (a shared spec fitted
    per regime, see :meth:`~specloco.stl.specset.ParamRule.value_for`).

    Args:
        regimes: the regimes to score (default: those that judge the spec, :func:`spec_regimes`).

    Raises:
        FitError: unfitted parameters, no valid samples, or NaN robustness.
    """
    where = f"spec {spec.name!r}"
    try:
        spec.param_values()
    except UnboundParameterError as exc:  # names the spec and says to run `specloco fit`
        raise FitError(str(exc)) from None
    compiled = compile_spec(spec, dataset.signal_shapes(), horizon=horizon, semantics="exact")
    start = max(int(warmup), compiled.lookback)
    out: dict[str, np.ndarray] = {}
    for r in spec_regimes(spec, dataset) if regimes is None else regimes:
        data = dataset.regimes[r]
        signals = {n: data.signals[n] for n in compiled.signals}
        rho = np.asarray(compiled.robustness(signals, spec.param_values(r)), np.float64)
        mask = data.valid(start)
        values = rho[mask]
        if not np.all(np.isfinite(values)):
            bad = np.argwhere(~np.isfinite(rho) & mask)[0]
            raise FitError(
                f"{where}: robustness is NaN/inf on {r} data (first at trajectory {bad[0]}, step {bad[1]}); "
                "does the formula divide by a signal that can be zero?"
            )
        if values.size:  # a regime whose trajectories all ended before `start` does not judge
            out[r] = values
    if not out:
        raise FitError(f"{where}: no valid samples (steps >= {start} of alive trajectories in {list(out)})")
    return out
