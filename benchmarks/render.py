"""Write the README's and the benchmarks page's measured figures from the raw outputs in ``results/bench/``.

One command for every generated block of measured figures:

- README ``<!-- measured-experts:begin/end -->``: the scripted expert (``expert-eval-mg.json``, from
  ``benchmarks/expert_eval.py``) and the bundled distilled policy (the evaluation its
  ``experts/distilled/mg/provenance.json`` records, the distillation time its ``metrics.csv`` does);
- README ``<!-- measured-audit:begin/end -->``: the bundled fitted sets' reward audits
  (``src/specloco/specs/<name>-fitted.audit.json``, from ``scripts/fit_bundled.py``);
- README ``<!-- measured-stl:begin/end -->``: the STL engine against RTAMT (``stl-vs-rtamt.json``) and
  the STL reward's share of an env step (``train-throughput.json``);
- docs/benchmarks.md ``<!-- bench-summary:begin/end -->``: the table of every benchmark's figures
  (``stl-vs-rtamt``, ``stl-vs-stljax``, ``env-throughput``, ``train-throughput``) and
  ``<!-- stl-vs-stljax:begin/end -->``: the stljax table per semantics and H;
- docs/fitting.md ``<!-- expert-eval:begin/end -->`` and docs/distillation.md
  ``<!-- distilled-eval:begin/end -->`` (``distilled-eval-ga``): the per-speed tables of the scripted
  expert and the bundled distilled policies (MG, GA);
- and, through their own scripts' ``render``, the README's set-up times (``setup_times.py``) and the
  page's learnability tables (``learnability.py``).

Each block says beside its figures the commit and date they were measured at; a raw output not
measured yet leaves a line saying so. ``tests/test_benchmarks.py`` fails when a block differs from
what the committed files give.

Usage: python benchmarks/render.py
"""

from __future__ import annotations

import argparse
import csv
import functools
import json
import math
import textwrap
from pathlib import Path

from _provenance import RESULTS, ROOT, measured, read_raw, replace_block

README = ROOT / "README.md"
PAGE = ROOT / "docs" / "benchmarks.md"
DISTILLED = ROOT / "src" / "specloco" / "experts" / "distilled" / "mg"
SOURCE = "`python benchmarks/render.py`"


def _when(p: dict) -> str:
    return f"commit `{p['commit']}`, {p['date'][:10]}"


def _pct_range(values: list[float]) -> str:
    lo, hi = 100 * min(values), 100 * max(values)
    return f"{lo:.0f} %" if round(lo) == round(hi) else f"{lo:.0f}–{hi:.0f} %"


def _x(v: float) -> str:
    """A speedup: ``2075×``, ``4.52×``."""
    return "–" if not math.isfinite(v) else (f"{v:.0f}×" if v >= 100 else f"{v:.3g}×")


def _range(values: list[float], fmt) -> str:
    lo, hi = min(values), max(values)
    return fmt(lo) if fmt(lo) == fmt(hi) else f"{fmt(lo)} – {fmt(hi)}"


def _missing(name: str, script: str) -> str:
    return f"not measured yet (`python benchmarks/{script}` writes `results/bench/{name}.json`)"


def _bullet(text: str) -> str:
    """A Markdown list item wrapped at 104 columns, as the README's prose is."""
    return textwrap.fill(text, 104, initial_indent="- ", subsequent_indent="  ", break_long_words=False,
                         break_on_hyphens=False)


# ------------------------------------------------------------------------------------------
# README


def _tracked(success: dict[float, float]) -> tuple[list[float], float | None]:
    """(successes, highest speed) of the speeds tracked (success ≥ 90 %) from the lowest speed up to the
    first one that is not."""
    band, hi = [], None
    for v in sorted(success):
        if success[v] < 0.9:
            break
        band.append(success[v])
        hi = v
    return band, hi


def experts_block(results: Path = RESULTS, distilled: Path = DISTILLED) -> str:
    """The README's bullet on the scripted expert and the bundled distilled policy."""
    ex = read_raw("expert-eval-mg", results)
    if ex is None:
        expert = "The scripted expert's figures are " + _missing("expert-eval-mg", "expert_eval.py") + ","
    else:
        f, pr = ex["figures"], ex["protocol"]
        band, hi = _tracked({float(v): c["success"] for v, c in f.items()})
        top = max(c["vx"] for c in f.values())
        tracks = (f"tracks {_speed(min(map(float, f)))}–{_speed(hi)} m/s (success {_pct_range(band)} at "
                  f"{len(band)} speeds" if band else "tracks none of its speeds (success < 90 % at the lowest")
        expert = (f"The scripted expert {tracks}, {pr['rollouts']} rollouts × {pr['steps']} steps, seed {pr['seed']}; "
                  f"its bound tops out at {top:.2f} m/s; {_when(ex['provenance'])}, "
                  "`results/bench/expert-eval-mg.json`),")
    prov = json.loads((distilled / "provenance.json").read_text(encoding="utf-8"))
    ev = prov["evaluation"]
    inside, hi = _tracked({s["cmd_vx"]: s["success_rate"] for s in ev["speeds"]})
    lo = min(s["cmd_vx"] for s in ev["speeds"])
    with (distilled / "metrics.csv").open(encoding="utf-8") as fh:
        wall = float(list(csv.DictReader(fh))[-1]["wall_s"])
    return _bullet(f"{expert} and the bundled distilled policy, one network made by `specloco distill` in "
                   f"{wall / 60:.0f} min on 2 cores, succeeds at {_pct_range(inside)} at {_speed(lo)}–{_speed(hi)} "
                   f"m/s ({ev['protocol']['rollouts']} rollouts; commit `{prov['commit'][:7]}`, its `provenance.json`; "
                   "[Distillation](docs/distillation.md)).")


SPECS = ROOT / "src" / "specloco" / "specs"


def _speeds(values: list[float]) -> str:
    return ", ".join(_speed(v) for v in values) + " m/s"


def audit_block(results: Path = RESULTS, specs: Path = SPECS) -> str:
    """The README's bullet on the bundled fitted sets' reward audits (``<name>-fitted.audit.json``, written
    by ``scripts/fit_bundled.py``; ``results`` is unused: the audits live beside the sets they judge)."""
    paths = sorted(specs.glob("*-fitted.audit.json"))
    if not paths:
        return _bullet("The bundled fitted sets' reward audits are not measured yet (`python scripts/fit_bundled.py` "
                       "writes `src/specloco/specs/<name>-fitted.audit.json`).")
    audits = [json.loads(p.read_text(encoding="utf-8")) for p in paths]
    passed, failed, whens = [], [], set()
    for a in audits:
        name, meta = a["reward"].removeprefix("stl:"), a["meta"]
        weight = meta.get("tracking_weight", 1.0)
        label = f"`{name}`" + (f" (tracking weight {weight:g})" if weight != 1 else "")
        whens.add(_when(meta["provenance"]))
        if a["passed"]:
            passed.append(label)
        else:
            bad = [v for v in a["verdicts"] if v["status"] == "fail"]
            tried = ", ".join(f"{t['weight']:g}" for t in meta.get("tried", ()))
            failed.append(f"{label} at {_speeds([v['cmd_vx'] for v in bad])} (runner-up "
                          f"{', '.join(sorted({v['runner_up'] for v in bad}))}; weights tried {tried})")
    untracked = sorted({v["cmd_vx"] for a in audits for v in a["verdicts"] if v["status"] == "untracked"})
    p = audits[0]["protocol"]
    text = (f"The reward audit (does the training reward rank the scripted expert above standing, falling, walking "
            f"backwards, the wrong speed, the near misses at 0.8× and 1.2× and, in MG, the other gaits? "
            f"{p['rollouts']} rollouts × {p['steps']} steps per behaviour at {len(audits[0]['speeds'])} speeds, "
            f"seed {p['seed']}) passes for "
            + (", ".join(passed) if passed else "none of the bundled fitted sets"))
    if failed:
        text += "; it fails for " + "; ".join(failed)
    if untracked:
        text += f"; not judged where the expert does not track the speed itself ({_speeds(untracked)})"
    text += (f" ({'; '.join(sorted(whens))}; `src/specloco/specs/<name>-fitted.audit.json`; each set's filter report "
             "says what was tried; [Fitting](docs/fitting.md#reward-audit-specloco-audit)).")
    return _bullet(text)


def stl_block(results: Path = RESULTS) -> str:
    """The README's bullet on the STL engine's speed and the STL reward's cost."""
    rt, tt = read_raw("stl-vs-rtamt", results), read_raw("train-throughput", results)
    parts = []
    if rt is None:
        parts.append(_missing("stl-vs-rtamt", "stl_vs_rtamt.py"))
    else:
        r = rt["figures"]["result"]
        parts.append(f"The STL engine's robustness is {_x(r['offline_speedup'])} faster than RTAMT's offline and "
                     f"{_x(r['online_speedup'])} online (the slowest of {len(rt['figures']['cells'])} formula × H "
                     f"cells, {rt['clock']} time; {_when(rt['provenance'])})")
    if tt is None:
        parts.append(_missing("train-throughput", "train_throughput.py"))
    else:
        share = 1 - tt["figures"]["result"]["stl_env_over_zero_reward_env"]
        cost = f"{100 * share:.0f} %" if share >= 0.005 else "under 1 %"
        parts.append(f"the STL reward (H = 30) costs {cost} of an env step at {tt['sizes']['env_envs']} "
                     f"envs ({_when(tt['provenance'])})")
    if rt is None:
        parts[0] = "The STL engine's speed against RTAMT is " + parts[0]
    if tt is None:
        parts[-1] = "the STL reward's cost is " + parts[-1]
    return _bullet("; ".join(parts) + ".")


# ------------------------------------------------------------------------------------------
# docs/benchmarks.md


def summary_block(results: Path = RESULTS) -> str:
    """The benchmarks page's table of every benchmark's figures, each row's raw output and its provenance."""
    rows = ["| Benchmark | Figure | Measured | Target |", "|---|---|---:|---:|"]
    notes = []
    rt = read_raw("stl-vs-rtamt", results)
    if rt:
        r, cells = rt["figures"]["result"], rt["figures"]["cells"]
        s = rt["sizes"]
        rows += [
            f"| `stl_vs_rtamt` | offline speedup vs RTAMT ({s['offline_traces']} traces × {s['steps']} steps, min over "
            f"{len(cells)} cells) | {_x(r['offline_speedup'])} (up to {_x(max(c['offline_speedup'] for c in cells.values()))}) "
            "| ≥ 1000 |",
            f"| | online speedup vs RTAMT `update` ({s['online_streams']} streams, min over {len(cells)} cells) | "
            f"{_x(r['online_speedup'])} (up to {_x(max(c['online_speedup'] for c in cells.values()))}) | ≥ 1000 |",
            f"| | online cost H = 30 / H = 1 (worst of {sum('online_cost_h30_over_h1' in c for c in cells.values())} "
            f"formulas) | {r['h30_over_h1']:.2f} | ≤ 1.2 |"]
        notes.append(("stl-vs-rtamt", rt))
    sj = read_raw("stl-vs-stljax", results)
    if sj:
        r, cells = sj["figures"]["result"], sj["figures"]["cells"]
        fwd = [c for c in cells.values() if c["what"] == "offline"]
        grad = [c for c in cells.values() if c["what"] == "grad"]
        exact = [c["speedup"] for c in fwd if c["semantics"] == "exact"]
        rows += [
            f"| `stl_vs_stljax` | offline speedup vs stljax ({sj['sizes']['traces']} × {sj['sizes']['steps']}, exact and "
            f"smooth, min over {len(fwd)} cells) | {_x(r['offline_speedup'])} (exact alone: {_range(exact, _x)}) | ≥ 10 |",
            f"| | gradient of the smooth robustness, speedup (min over {len(grad)} cells) | {_x(r['grad_speedup'])} | ≥ 10 |"]
        notes.append(("stl-vs-stljax", sj))
    et = read_raw("env-throughput", results)
    if et:
        r, n = et["figures"]["result"], et["sizes"]["ratio_envs"]
        rows += [f"| `env_throughput` | env step with signals / physics only ({n} envs) | "
                 f"{r['signals_over_physics']:.3f} | ≥ 0.9 |",
                 f"| | with heuristic reward / physics only | {r['heuristic_over_physics']:.3f} | ≥ 0.9 |"]
        notes.append(("env-throughput", et))
    tt = read_raw("train-throughput", results)
    if tt:
        r, s = tt["figures"]["result"], tt["sizes"]
        ppo = s["ppo"]
        if isinstance(ppo, dict):
            rows.append(f"| `train_throughput` | PPO steps/s, STL ({tt['spec_set']}, H = 30) / heuristic "
                        f"(`{ppo['preset']}` preset, {ppo['envs']} envs, best of {ppo['ppo_repeats']}) | "
                        f"{r['stl_over_heuristic']:.3f} | ≥ 0.95 |")
            rows.append(f"| | PPO steps/s (STL) / physics-only steps/s (`ppo_over_physics`) | "
                        f"{r['ppo_over_physics']:.3f} | ≥ 0.6 |")
        rows += [("| |" if isinstance(ppo, dict) else "| `train_throughput` |") + " env step with STL reward / physics "
                 f"only ({s['env_envs']} envs) | {r['stl_env_over_physics']:.3f} | ≥ 0.90 |",
                 f"| | env step with STL reward / with a zero reward | {r['stl_env_over_zero_reward_env']:.3f} | |",
                 f"| | env step with STL reward, H = 30 / H = 1 | {r['h30_over_h1']:.3f} | ≥ 0.95 |"]
        notes.append(("train-throughput", tt))
    rows.append("| `learnability` | success and tracking error per speed after fine-tuning, mean vx after PPO "
                "from scratch | tables in \"Can PPO learn the task from the STL reward?\", generated from "
                "`results/bench/` | success ≥ 80 % at 0.3–1.6 m/s |")
    lines = ["One run each; the ratios are of rates measured side by side in that run"
             + (f" ({notes[0][1].get('clock', 'cpu')} time)" if notes else "") + ". Raw outputs:", ""]
    for name, data in notes:
        p = data["provenance"]
        end = p.get("load_avg_end")
        lines.append(_bullet(f"`results/bench/{name}.json`: {measured(p)}"
                             + (f", {end[0]:g} at the end" if end else "") + f"; `{p['command']}`."))
    if not notes:
        lines.append("- none measured yet: `make bench` writes them.")
    return "\n".join(rows + [""] + lines)


def stljax_block(results: Path = RESULTS) -> str:
    """The benchmarks page's stljax table: speedup ranges over the formulas per semantics and H."""
    sj = read_raw("stl-vs-stljax", results)
    if sj is None:
        return _missing("stl-vs-stljax", "stl_vs_stljax.py")
    cells, s = sj["figures"]["cells"], sj["sizes"]
    hs = s["horizons"]
    beta = s["beta"]
    kinds = [("offline", "exact", "exact, offline"),
             ("offline", "softmin", f"smooth (`softmin:{beta:g}`), offline"),
             ("offline", "lse", f"smooth (`lse:{1 / beta:g}`), offline"),
             ("grad", "softmin", "`softmin`, gradient"), ("grad", "lse", "`lse`, gradient")]
    lines = ["| Semantics | " + " | ".join(f"H = {h}" for h in hs) + " |", "|---|" + "---:|" * len(hs)]
    for what, kind, label in kinds:
        row = []
        for h in hs:
            v = [c["speedup"] for c in cells.values() if (c["what"], c["semantics"], c["horizon"]) == (what, kind, h)]
            row.append(_range(v, _x) if v else "–")
        lines.append(f"| {label} | " + " | ".join(row) + " |")
    r = sj["figures"]["result"]
    met = {w: (sum(c["speedup"] >= 10 for c in cells.values() if c["what"] == w),
               sum(c["what"] == w for c in cells.values())) for w in ("offline", "grad")}
    p = sj["provenance"]
    return (_para(f"Measured at {measured(p)}; cores: {sj['cores']}, {sj['clock']} time; `{p['command']}`; "
                  f"{s['traces']} traces × {s['steps']} steps, ranges over the formulas {', '.join(s['formulas'])}; "
                  f"stljax {sj['versions']['stljax']}, jax {sj['versions']['jax']}:") + "\n\n" + "\n".join(lines)
            + "\n\n" + _para(f"`RESULT offline_speedup={r['offline_speedup']:.2f} grad_speedup={r['grad_speedup']:.2f}` (the minimum "
            f"over the cells); the target of 10 is met in {met['offline'][0]} of {met['offline'][1]} forward cells and "
            f"{met['grad'][0]} of {met['grad'][1]} gradient cells."))


# ------------------------------------------------------------------------------------------
# docs/fitting.md and docs/distillation.md: the per-speed tables


def _para(text: str) -> str:
    """A paragraph wrapped at 104 columns."""
    return textwrap.fill(text, 104, break_long_words=False, break_on_hyphens=False)


def _speed(v: float) -> str:
    return f"{v:.1f}" if round(v, 1) == v else f"{v:g}"


def speed_table(rows: list[dict], cot: bool) -> str:
    """``rows``: per speed ``cmd_vx``, ``survival``, ``success``, ``vx`` (and ``cot``), ``gait``."""
    head = "| vx cmd | " + " | ".join(_speed(r["cmd_vx"]) for r in rows) + " |"
    lines = [head, "|---|" + "---|" * len(rows)]
    cells = [("survival %", lambda r: f"{100 * r['survival']:.0f}"), ("success %", lambda r: f"{100 * r['success']:.0f}"),
             ("mean vx", lambda r: f"{r['vx']:.3f}")]
    if cot:
        cells.append(("CoT", lambda r: f"{r['cot']:.2f}"))
    cells.append(("gait (classifier)", lambda r: (r["gait"] or "–").replace("_", "-")))
    for label, cell in cells:
        lines.append(f"| {label} | " + " | ".join(cell(r) for r in rows) + " |")
    return "\n".join(lines)


def expert_table_block(results: Path = RESULTS) -> str:
    """docs/fitting.md's table of the scripted expert under the protocol."""
    ex = read_raw("expert-eval-mg", results)
    if ex is None:
        return "The scripted expert's table is " + _missing("expert-eval-mg", "expert_eval.py") + "."
    pr, p = ex["protocol"], ex["provenance"]
    rows = [{"cmd_vx": float(v), **c} for v, c in ex["figures"].items()]
    return (_para(f"Measured at {measured(p)}: `{p['command']}` ({pr['rollouts']} rollouts × {pr['steps']} steps "
                  f"per speed, seed {pr['seed']}; raw output `results/bench/expert-eval-mg.json`):") + "\n\n"
            + speed_table(rows, cot=False))


def distilled_table_block(results: Path = RESULTS, distilled: Path = DISTILLED) -> str:
    """docs/distillation.md's table of a bundled distilled policy (the evaluation its provenance records)."""
    prov = json.loads((distilled / "provenance.json").read_text(encoding="utf-8"))
    ev = prov["evaluation"]
    rows = [{"cmd_vx": s["cmd_vx"], "survival": s["survival_rate"], "success": s["success_rate"], "vx": s["vx_mean"],
             "cot": s["cot_mean"], "gait": s["dominant_gait"]} for s in ev["speeds"]]
    return (_para(f"From the evaluation its `provenance.json` records (commit `{prov['commit'][:7]}`; "
                  f"{ev['protocol']['rollouts']} rollouts × {ev['protocol']['steps']} steps per speed, seed "
                  f"{ev['protocol']['seed']}):") + "\n\n" + speed_table(rows, cot=True))


FITTING = ROOT / "docs" / "fitting.md"
DISTILLATION = ROOT / "docs" / "distillation.md"
BLOCKS = {
    README: {"measured-experts": experts_block, "measured-audit": audit_block, "measured-stl": stl_block},
    PAGE: {"bench-summary": summary_block, "stl-vs-stljax": stljax_block},
    FITTING: {"expert-eval": expert_table_block},
    DISTILLATION: {"distilled-eval": distilled_table_block,
                   "distilled-eval-ga": functools.partial(distilled_table_block, distilled=DISTILLED.parent / "ga")},
}
"""Page -> its blocks of measured figures, each block's body a function of the raw outputs' folder."""


def render_text(text: str, blocks: dict, results: Path = RESULTS) -> str:
    for name, make in blocks.items():
        where = "`src/specloco/specs/`" if make is audit_block else "`results/bench/`"
        text = replace_block(text, name, make(results), f"{SOURCE} from {where}")
    return text


def render(pages: dict[Path, Path] | None = None, results: Path = RESULTS) -> None:
    """Rewrite the blocks of :data:`BLOCKS` from the raw outputs under ``results``; ``pages`` maps a
    page of :data:`BLOCKS` to the file to write instead (default: each page itself)."""
    from specloco._io import atomic_write_text

    for page, blocks in BLOCKS.items():
        path = (pages or {}).get(page, page)
        text = path.read_text(encoding="utf-8")
        new = render_text(text, blocks, results)
        if new != text:
            atomic_write_text(path, new)


def main() -> None:
    argparse.ArgumentParser(description=__doc__.splitlines()[0]).parse_args()
    render()
    import learnability
    import setup_times

    if setup_times.RAW.is_file():
        setup_times.render(README)
    for setting in ("mg", "ga"):
        learnability.render(PAGE, setting)


if __name__ == "__main__":
    main()
