"""``benchmarks/near_misses.py``: its table from a hand-made raw output, and docs/fitting.md's block as
the committed raw output gives it."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"


def _near_misses():
    if str(BENCHMARKS) not in sys.path:
        sys.path.insert(0, str(BENCHMARKS))
    spec = importlib.util.spec_from_file_location("benchmark_near_misses", BENCHMARKS / "near_misses.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _row(expert: float, slow: float, fast: float) -> dict:
    return {"expert": {"value": expert, "vx": 1.0}, "slow_0.8x": {"value": slow, "vx": 0.8},
            "fast_1.2x": {"value": fast, "vx": 1.2}}


def test_table_and_wins_from_a_hand_made_raw_output():
    nm = _near_misses()
    # at 0.5 m/s slow_0.8x (0.789) beats the expert (0.706): a win, in bold; at 1.0 the expert leads
    fig = {"weights": {}, "speeds": {"0.5": _row(0.706, 0.789, 0.486), "1": _row(0.247, 0.078, -0.277)}}
    stl = {"weights": {"tracking": 2.0}, "speeds": {"0.5": _row(0.3, 0.1, 0.3), "1": _row(0.2, 0.1, -0.1)}}
    data = {"figures": {"heuristic": fig, "stl:x": stl}}
    assert nm.near_miss_wins(fig) == ["0.5"]
    assert nm.near_miss_wins(stl) == ["0.5"]  # a tie counts: the expert must be strictly first
    assert nm.table(data).splitlines() == [
        "| Reward | 0.5 m/s | 1 m/s |", "|---|---:|---:|",
        "| `heuristic` | 0.706 / **0.789 (slow_0.8x)** | 0.247 / 0.078 (slow_0.8x) |",
        "| `stl:x` (tracking weight 2) | 0.300 / **0.300 (fast_1.2x)** | 0.200 / 0.100 (slow_0.8x) |"]
    data.update(provenance={"commit": "abc1234", "date": "2026-12-24T00:00:00+00:00"}, setting="mg")
    assert nm.readme_summary(data) == (
        "- Which speed does each reward value most? A near miss (the expert commanded 0.8× or 1.2×, just outside\n"
        "  the success band) is valued at least as the expert by `heuristic` at 0.5 m/s; `x` (tracking weight 2)\n"
        "  at 0.5 m/s of 0.5, 1 m/s (commit `abc1234`, 2026-12-24, `results/bench/near-misses-mg.json`;\n"
        "  [Fitting](docs/fitting.md#near-misses-what-fine-tuning-drifts-to)).")


def test_docs_block_is_what_the_raw_output_gives(tmp_path):
    nm = _near_misses()
    if nm.read_raw("near-misses-mg") is None:
        pytest.skip("no near-misses raw output committed yet")
    text = nm.PAGE.read_text(encoding="utf-8")
    copy = tmp_path / "fitting.md"
    copy.write_text(text, encoding="utf-8")
    readme = nm.README.read_text(encoding="utf-8")
    readme_copy = tmp_path / "README.md"
    readme_copy.write_text(readme, encoding="utf-8")
    nm.render(copy, "mg", readme=readme_copy)
    assert copy.read_text(encoding="utf-8") == text and readme_copy.read_text(encoding="utf-8") == readme, (
        "docs/fitting.md's near-miss table or the README's bullet differs from results/bench/near-misses-mg.json: "
        "run python benchmarks/near_misses.py render")
