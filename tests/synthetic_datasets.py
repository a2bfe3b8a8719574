"""Synthetic expert datasets shared by the data and fitting tests (no env needed); a pytest plugin."""

from __future__ import annotations

import numpy as np
import pytest

from specloco.data import RegimeData, SignalInfo, build_meta, load_dataset, write_dataset


TWO_REGIME_SPEC_SET = {
    "specloco_spec_set": 1, "name": "two-regime", "setting": "mg", "horizon": 3,
    "specs": [
        {"name": "walk_x", "group": "pattern", "mode": "walking_trot", "formula": "G[0,H](x <= a)",
         "params": {"a": {"fit": "auto"}}},
        {"name": "shared_floor", "group": "safety", "formula": "G[0,H](x >= b)", "params": {"b": {"fit": "auto"}}},
        {"name": "too_strict", "group": "safety", "mode": "trot", "formula": "G[0,H](x <= c)",
         "params": {"c": {"fit": "auto", "quantile": 0.2}}},
    ],
}
"""A spec set of three free parameters on one synthetic signal ``x`` for a walking-trot and a trot
regime (``x`` ~ N(0, 1) and N(5, 1) in the tests): a walking-trot spec, a shared one, and a trot spec
whose 0.2 quantile its own expert violates, so the filter drops it."""


def regime_data(regime: str, signals: dict[str, np.ndarray], done: np.ndarray | None = None) -> RegimeData:
    """RegimeData from signal arrays [N, T, *shape] (commands 0, contacts 0)."""
    first = next(iter(signals.values()))
    n, t = first.shape[:2]
    return RegimeData(
        regime=regime,
        signals={k: np.asarray(v, np.float32) for k, v in signals.items()},
        command=np.zeros((n, t, 3), np.float32),
        contacts=np.zeros((n, t, 4), np.float32),
        done=np.zeros((n, t), bool) if done is None else np.asarray(done, bool),
        seed=np.arange(n, dtype=np.int64),
    )


@pytest.fixture
def make_dataset(tmp_path):
    """make_dataset({regime: {signal: array}}, dones={regime: [N,T]}) -> loaded Dataset."""
    counter = iter(range(10_000))

    def make(regimes: dict[str, dict[str, np.ndarray]], dones: dict[str, np.ndarray] | None = None):
        dones = dones or {}
        data = {r: regime_data(r, s, dones.get(r)) for r, s in regimes.items()}
        first = next(iter(data.values()))
        info = {n: SignalInfo(n, "1", tuple(a.shape[2:])) for n, a in first.signals.items()}
        meta = build_meta(info, data, expert={"id": "synthetic"})
        path = tmp_path / f"ds{next(counter)}"
        write_dataset(path, data, meta)
        return load_dataset(path)

    return make
