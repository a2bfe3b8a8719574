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


def _benchmark(name: str):
    """The module of ``benchmarks/<name>.py``, its shared helpers (``_provenance``) importable."""
    if str(BENCHMARKS) not in sys.path:
        sys.path.insert(0, str(BENCHMARKS))
    spec = importlib.util.spec_from_file_location(f"benchmark_{name}_render", BENCHMARKS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _learnability():
    return _benchmark("learnability")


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


def test_pytest_summary_reads_the_last_summary_line():
    st = _benchmark("setup_times")
    out = ("3 passed in 1.00s\n"
           "==== 1226 passed, 19 skipped, 2 deselected, 1 warning in 393.12s (0:06:33) ====\n")
    assert st.pytest_summary(out) == {"passed": 1226, "skipped": 19, "deselected": 2, "seconds": 393.12}
    # pytest -q (make test) writes the summary without the rules
    assert st.pytest_summary("..\n1233 passed, 19 skipped, 1 warning in 401.50s (0:06:41)\n") == {
        "passed": 1233, "skipped": 19, "seconds": 401.5}
    assert st.pytest_summary("== 2 failed, 10 passed in 5.50s ==") == {"failed": 2, "passed": 10, "seconds": 5.5}
    assert st.pytest_summary("no summary here") is None


def test_setup_times_block_from_a_hand_made_raw_output():
    st = _benchmark("setup_times")
    data = {"provenance": {"commit": "abc1234", "date": "2026-12-24T18:00:00+00:00", "machine": "x86_64, 2 cores"},
            "figures": {"make_test": {"wall_s": 512.4, "exit": 0, "load_1min_before": 0.1,
                                      "pytest": {"passed": 1200, "skipped": 19, "seconds": 401.0}},
                        "make_demo": {"wall_s": 590.0, "exit": 2, "load_1min_before": 1.5}}}
    text = st.block(data)
    assert "fresh clone of commit `abc1234` on 2026-12-24 (x86_64, 2 cores;" in text
    assert "- `make test`: 512 s (the install from the lock, then 401 s of pytest: 1200 passed, 19 skipped)" in text
    assert "- `make demo` after it (the same venv and compilation cache): 590 s, **exit 2**" in text
    data["figures"]["make_test"]["pytest"] = None
    assert "pytest's own summary was not recorded" in st.block(data)


def test_readme_setup_times_are_what_the_raw_output_gives(tmp_path):
    """The README's set-up times are generated from results/bench/setup-times.json: a hand edit, or a
    re-measurement not rendered, fails here."""
    st = _benchmark("setup_times")
    readme = BENCHMARKS.parent / "README.md"
    text = readme.read_text(encoding="utf-8")
    assert f"<!-- {st.BLOCK}:begin (generated" in text and f"<!-- {st.BLOCK}:end -->" in text
    if not st.RAW.is_file():
        pytest.skip("no setup-times raw output committed yet")
    copy = tmp_path / "README.md"
    copy.write_text(text, encoding="utf-8")
    st.render(copy)
    assert copy.read_text(encoding="utf-8") == text, "README's set-up times differ: python benchmarks/setup_times.py render"
