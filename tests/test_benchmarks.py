"""Every benchmark imports (``make bench`` is not part of CI, so a renamed import would go unseen)."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"


@pytest.mark.parametrize("path", sorted(BENCHMARKS.glob("[!_]*.py")), ids=lambda p: p.stem)
def test_benchmark_imports(path, monkeypatch):
    monkeypatch.syspath_prepend(str(BENCHMARKS))  # for the shared _envbench helpers
    spec = importlib.util.spec_from_file_location(f"benchmark_{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, spec.name, module)
    spec.loader.exec_module(module)
    assert callable(module.main)


def _learnability():
    spec = importlib.util.spec_from_file_location("benchmark_learnability_render", BENCHMARKS / "learnability.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_learnability_tables_are_what_the_raw_outputs_give(tmp_path):
    """The benchmarks page's learnability blocks (docs/benchmarks.md) are generated (`benchmarks/learnability.py
    render`) from the committed raw outputs under results/bench/, each with its provenance (commit, date)
    beside it: a hand edit, or a raw output changed without re-rendering, fails here."""
    lb = _learnability()
    page = lb.PAGE
    assert page == BENCHMARKS.parent / "docs" / "benchmarks.md"
    raw = sorted(lb.RESULTS.glob("learnability-*-mg.json"))
    if not raw:
        pytest.skip("no learnability raw output committed yet")
    text = page.read_text(encoding="utf-8")
    copy = tmp_path / "benchmarks.md"
    copy.write_text(text, encoding="utf-8")
    lb.render(copy, "mg")
    assert copy.read_text(encoding="utf-8") == text, (
        "docs/benchmarks.md's learnability tables differ from results/bench/: run python benchmarks/learnability.py render")
    for path in raw:
        name = path.stem.split("-")[1]
        assert f"<!-- learnability:{name}:begin (generated" in text, name
        block = text.partition(f"<!-- learnability:{name}:begin")[2].partition(f"<!-- learnability:{name}:end -->")[0]
        assert "Measured 20" in block and "at commit `" in block, f"{name}: no provenance beside the table"


def test_learnability_tables_from_a_hand_made_raw_output():
    lb = _learnability()
    fig = {"survival": 1.0, "success": 0.9, "vx": 0.31, "abs_vx_error": 0.02}
    data = {"speeds": [0.3], "figures": {lb.START: {"0.3": fig}, "stl:x": {"0.3": {**fig, "success": 0.0}}}}
    assert lb.finetune_table(data).splitlines() == [
        "| Policy | 0.3 m/s |", "|---|---|", f"| {lb.START} | 90 % / 0.31 / 0.02 |", "| + `stl:x` | 0 % / 0.31 / 0.02 |"]
    curve = {"stl:x": {"2000000": {"0.5": fig}, "1000000": {"0.5": {**fig, "vx": 0.0}}}}
    assert lb.scratch_table({"speeds": [0.5], "figures": curve}).splitlines()[2:] == [
        "| `stl:x` | 1,000,000 | 0.000 (100 %) |", "| `stl:x` | 2,000,000 | 0.310 (100 %) |"]
