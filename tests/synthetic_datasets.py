"""Synthetic expert datasets shared by the data and fitting tests (no env needed); a pytest plugin."""

from __future__ import annotations

import numpy as np
import pytest

from specloco.data import RegimeData, SignalInfo, build_meta, load_dataset, write_dataset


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
