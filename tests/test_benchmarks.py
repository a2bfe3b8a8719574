"""Every benchmark imports (``make bench`` is not part of CI, so a renamed import would go unseen)."""

from __future__ import annotations

import importlib.util
import json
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


def _renders_unchanged(tmp_path: Path, render, page: Path, readme: Path, setting: str = "mg") -> tuple[bool, bool]:
    """Whether ``render(page_copy, setting, readme=readme_copy)`` leaves copies of ``page`` and ``readme`` as they are."""
    copies = []
    for path in (page, readme):
        copy = tmp_path / path.name
        copy.write_text(path.read_text(encoding="utf-8"), encoding="utf-8")
        copies.append(copy)
    render(copies[0], setting, readme=copies[1])
    return tuple(c.read_text(encoding="utf-8") == p.read_text(encoding="utf-8") for c, p in zip(copies, (page, readme)))


def _learnability():
    return _benchmark("learnability")


def test_learnability_tables_are_what_the_raw_outputs_give(tmp_path):
    """The benchmarks page's learnability blocks (docs/benchmarks.md) are generated (`benchmarks/learnability.py
    render`) from the committed raw outputs under results/bench/, each with its provenance (commit, date)
    beside it: a hand edit, or a raw output changed without re-rendering, fails here."""
    lb = _learnability()
    page = lb.PAGE
    assert page == BENCHMARKS.parent / "docs" / "benchmarks.md"
    raw = sorted(lb.RESULTS.glob("learnability-*-*.json"))
    if not raw:
        pytest.skip("no learnability raw output committed yet")
    text = page.read_text(encoding="utf-8")
    page_same, readme_same = _renders_unchanged(tmp_path, lb.render, page, lb.README)
    for setting in {path.stem.split("-")[2] for path in raw} - {"mg"}:  # the other settings' blocks too
        page_same = page_same and _renders_unchanged(tmp_path, lb.render, page, lb.README, setting)[0]
    assert page_same, (
        "docs/benchmarks.md's learnability tables differ from results/bench/: run python benchmarks/learnability.py render")
    assert readme_same, (
        "the README's fine-tuning bullet differs from results/bench/: run python benchmarks/learnability.py render")
    for path in raw:
        name = path.stem.partition("-")[2]  # <protocol>-<setting>[-seed<k>]
        base, _, seed = name.partition("-seed")
        if seed:  # another seed's fine-tuning: summarised under seed 0's table
            block = text.partition(f"<!-- learnability:{base}:begin")[2].partition(f"<!-- learnability:{base}:end -->")[0]
            assert "Seeds " in block and f"{base}-seed*.json" in block, name
            continue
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


def test_measured_figures_are_what_the_raw_outputs_give(tmp_path):
    """The README's and the benchmarks page's blocks of measured figures (`benchmarks/render.py`) are
    generated from the committed raw outputs under results/bench/ (and the bundled distilled policy's
    provenance.json), with the commit and date beside the figures: a hand edit, or a raw output
    changed without re-rendering, fails here."""
    rd = _benchmark("render")
    copies = {}
    for page in rd.BLOCKS:
        copies[page] = tmp_path / page.name
        copies[page].write_text(page.read_text(encoding="utf-8"), encoding="utf-8")
    rd.render(copies)
    for page, copy in copies.items():
        assert copy.read_text(encoding="utf-8") == page.read_text(encoding="utf-8"), (
            f"{page.name}'s measured figures differ from results/bench/: run python benchmarks/render.py")
    for page, blocks in rd.BLOCKS.items():
        text = page.read_text(encoding="utf-8")
        for name in blocks:
            assert f"<!-- {name}:begin (generated" in text, f"{page.name}: no generated {name} block"
            body = text.partition(f"<!-- {name}:begin")[2].partition(f"<!-- {name}:end -->")[0]
            body = " ".join(body.split())  # a wrapped line may break between "commit" and its hash
            assert "commit `" in body or "not measured yet" in body, f"{name}: no provenance beside the figures"


def test_measured_figures_from_hand_made_raw_outputs(tmp_path):
    rd = _benchmark("render")
    prov = {"commit": "abc1234", "date": "2026-12-24T18:00:00+00:00", "machine": "x86_64, 2 cores",
            "load_avg_start": [3.5, 3.0, 2.5], "load_avg_end": [4.0, 3.0, 2.5], "command": "python benchmarks/x.py"}
    cell = {"offline_speedup": 3000.0, "online_speedup": 2500.0}
    raw = {
        "expert-eval-mg": {"provenance": prov, "protocol": {"rollouts": 20, "steps": 500, "seed": 777},
                           "figures": {"0.3": {"survival": 1.0, "success": 1.0, "vx": 0.3, "gait": "walking_trot"},
                                       "1.6": {"survival": 1.0, "success": 0.95, "vx": 1.58, "gait": "trot"},
                                       "2.0": {"survival": 1.0, "success": 0.8, "vx": 1.75, "gait": "bound"},
                                       "2.1": {"survival": 0.5, "success": 0.0, "vx": 1.76, "gait": None}}},
        "stl-vs-rtamt": {"provenance": prov, "clock": "cpu",
                         "sizes": {"offline_traces": 256, "steps": 500, "online_streams": 4096},
                         "figures": {"result": {"offline_speedup": 2075.4, "online_speedup": 1561.2, "h30_over_h1": 1.15},
                                     "cells": {"a H=1": cell, "a H=30": {**cell, "online_cost_h30_over_h1": 1.15}}}},
        "train-throughput": {"provenance": prov, "clock": "cpu", "spec_set": "human-mg-fitted",
                             "sizes": {"ppo": "skipped (--skip-ppo)", "env_envs": 128},
                             "figures": {"result": {"stl_env_over_physics": 0.92, "stl_env_over_zero_reward_env": 0.96,
                                                    "h30_over_h1": 0.99}}},
    }
    sj = lambda what, kind, h, x: {"what": what, "semantics": kind, "horizon": h, "speedup": x}  # noqa: E731
    raw["stl-vs-stljax"] = {
        "provenance": prov, "clock": "cpu", "cores": "one (1 usable)", "versions": {"stljax": "1.0", "jax": "0.10"},
        "sizes": {"traces": 256, "steps": 500, "horizons": [1, 30], "beta": 10.0, "formulas": ["single", "conj6"]},
        "figures": {"result": {"offline_speedup": 4.5, "grad_speedup": 3.1},
                    "cells": {"a": sj("offline", "exact", 1, 13.0), "b": sj("offline", "exact", 30, 35.2),
                              "c": sj("offline", "exact", 1, 25.0), "d": sj("offline", "lse", 1, 4.5),
                              "e": sj("grad", "lse", 30, 3.1)}}}
    for name, data in raw.items():
        (tmp_path / f"{name}.json").write_text(json.dumps(data), encoding="utf-8")
    experts = " ".join(rd.experts_block(tmp_path).split())
    assert "The scripted expert tracks 0.3–1.6 m/s (success 95–100 % at 2 speeds, 20 rollouts × 500 steps" in experts
    assert "its bound tops out at 1.76 m/s; commit `abc1234`, 2026-12-24" in experts
    assert "succeeds at 100 % at 0.3–1.6 m/s" in experts  # the bundled policy's provenance.json
    stl = " ".join(rd.stl_block(tmp_path).split())
    assert "2075× faster than RTAMT's offline and 1561× online (the slowest of 2 formula × H cells" in stl
    assert "costs 4 % of an env step at 128 envs (commit `abc1234`, 2026-12-24)" in stl
    summary = rd.summary_block(tmp_path)
    flat = " ".join(summary.split())
    assert "| online cost H = 30 / H = 1 (worst of 1 formulas) | 1.15 | ≤ 1.2 |" in summary
    assert "| `train_throughput` | env step with STL reward / physics only (128 envs) | 0.920 | ≥ 0.90 |" in summary
    assert "1-min load 3.5 at the start (more than its cores: shared with other processes), 4 at the end" in flat
    assert "| `stl_vs_stljax` | offline speedup vs stljax (256 × 500, exact and smooth, min over 4 cells) | 4.5× " \
           "(exact alone: 13× – 35.2×) | ≥ 10 |" in summary
    stljax = rd.stljax_block(tmp_path)
    assert "| exact, offline | 13× – 25× | 35.2× |" in stljax and "| `lse`, gradient | – | 3.1× |" in stljax
    assert "met in 3 of 4 forward cells and 0 of 1 gradient cells" in " ".join(stljax.split())
    assert "not measured yet" in rd.stljax_block(tmp_path / "none")
    assert "not measured yet" in rd.stl_block(tmp_path / "none")
    head, _, table = rd.expert_table_block(tmp_path).partition("\n\n")
    assert "commit `abc1234`, 2026-12-24" in " ".join(head.split())
    assert table.splitlines() == ["| vx cmd | 0.3 | 1.6 | 2.0 | 2.1 |", "|---|---|---|---|---|", "| survival % | 100 | 100 | 100 | 50 |",
                         "| success % | 100 | 95 | 80 | 0 |", "| mean vx | 0.300 | 1.580 | 1.750 | 1.760 |",
                         "| gait (classifier) | walking-trot | trot | bound | – |"]


def test_audit_sentence_from_hand_made_audits(tmp_path):
    """The README's audit bullet names each bundled fitted set's verdict from its <name>-fitted.audit.json:
    a pass with its calibrated weight, a fail with its speeds and runner-up, the speeds not judged."""
    rd = _benchmark("render")
    prov = {"commit": "abc1234", "date": "2026-12-24T18:00:00+00:00"}
    protocol = {"rollouts": 4, "steps": 300, "seed": 0}
    verdict = lambda v, status, runner="stand": {"cmd_vx": v, "status": status, "runner_up": runner}  # noqa: E731
    audits = {
        "a-mg": {"reward": "stl:a-mg-fitted", "passed": True, "protocol": protocol, "speeds": [0.5, 2.1],
                 "verdicts": [verdict(0.5, "pass"), verdict(2.1, "untracked")],
                 "meta": {"provenance": prov, "tracking_weight": 2.0, "tried": [{"weight": 1.0}, {"weight": 2.0}]}},
        "b-ga": {"reward": "stl:b-ga-fitted", "passed": False, "protocol": protocol, "speeds": [0.5, 2.1],
                 "verdicts": [verdict(0.5, "fail", "slow_0.8x"), verdict(2.1, "pass")],
                 "meta": {"provenance": prov, "tracking_weight": 3.0,
                          "tried": [{"weight": 1.0}, {"weight": 2.0}, {"weight": 3.0}]}},
    }
    for name, audit in audits.items():
        (tmp_path / f"{name}-fitted.audit.json").write_text(json.dumps(audit), encoding="utf-8")
    text = " ".join(rd.audit_block(specs=tmp_path).split())
    assert "4 rollouts × 300 steps per behaviour at 2 speeds, seed 0) passes for `a-mg-fitted` (tracking weight 2);" in text
    assert ("it fails for `b-ga-fitted` (tracking weight 3) at 0.5 m/s (runner-up slow_0.8x; weights tried 1, 2, 3); "
            "not judged where the expert does not track the speed itself (2.1 m/s) (commit `abc1234`, 2026-12-24;") in text
    assert "not measured yet" in rd.audit_block(specs=tmp_path / "none")


def _row(expert: float, slow: float, fast: float) -> dict:
    return {"expert": {"value": expert, "vx": 1.0}, "slow_0.8x": {"value": slow, "vx": 0.8},
            "fast_1.2x": {"value": fast, "vx": 1.2}}


def test_near_miss_table_and_wins_from_a_hand_made_raw_output():
    nm = _benchmark("near_misses")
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


def test_near_miss_blocks_are_what_the_raw_output_gives(tmp_path):
    nm = _benchmark("near_misses")
    if nm.read_raw("near-misses-mg") is None:
        pytest.skip("no near-misses raw output committed yet")
    assert all(_renders_unchanged(tmp_path, nm.render, nm.PAGE, nm.README)), (
        "docs/fitting.md's near-miss table or the README's bullet differs from results/bench/near-misses-mg.json: "
        "run python benchmarks/near_misses.py render")
