"""Which speed does each reward value most? The expert against its near misses, per commanded speed.

PPO moves a policy towards what its reward's value prefers. The reward audit's near misses
(``slow_0.8x``, ``fast_1.2x``: the scripted expert commanded just outside the ±15 % success band while
the env and the reward keep the command) tell whether a reward's optimum lies inside the band: a
reward that ranks a near miss above the expert lets fine-tuning drift out of it. ``measure`` audits
each reward as ``specloco train`` builds it (bundled spec sets with their ``reward_defaults``) with the
expert and the near misses at the fine-tuning protocol's speeds (0.3–1.6 m/s, 4 rollouts × 300
steps, :func:`specloco.eval.audit.audit_reward`) and writes the values and mean speeds to
``results/bench/near-misses-<setting>.json``; ``render`` writes the table of the reward-audit section
of ``docs/fitting.md`` from it (between ``<!-- near-misses:begin/end -->``). Last line:

    RESULT <name>_near_miss_wins=<speeds where a near miss outranks the expert> ...

Usage: python benchmarks/near_misses.py measure [--setting mg] [--rewards A,B,...] [--speeds ...]
       python benchmarks/near_misses.py render [--setting mg] [--page docs/fitting.md]
"""

from __future__ import annotations

import argparse
import os
import sys
import textwrap
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py
ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(ROOT / ".cache" / "jax"))

from _provenance import measured, provenance, read_raw, replace_block, write_raw  # noqa: E402
from specloco._io import atomic_write_text  # noqa: E402
from specloco.eval import audit as au  # noqa: E402

PAGE = ROOT / "docs" / "fitting.md"
README = ROOT / "README.md"
NEAR = (au.SLOW_NEAR, au.FAST_NEAR)
SPEEDS = (0.3, 0.5, 0.7, 1.0, 1.3, 1.6)
DEFAULT_REWARDS = {
    "mg": ("heuristic", "stl:human-mg-fitted", "stl:paper-gpt55-mg-fitted", "stl:paper-qwen36-mg-fitted"),
    "ga": ("heuristic", "stl:human-ga-fitted", "stl:paper-gpt55-ga-fitted", "stl:paper-qwen36-ga-fitted"),
}


def measure_one(ref: str, setting: str, speeds, rollouts: int, steps: int) -> dict:
    """speed -> behaviour -> value and mean vx, and the tracking weight the reward used."""
    cfg = au.AuditConfig(speeds=tuple(speeds), rollouts=rollouts, steps=steps, behaviours=NEAR)
    res = au.audit_reward(ref, setting, cfg)
    out: dict = {"weights": dict((res.reward_config.get("config") or {}).get("weights") or {}), "speeds": {}}
    for v in res.speeds:
        out["speeds"][f"{v:g}"] = {s.behaviour: {"value": s.value, "vx": s.mean_vx}
                                   for s in res.scores if s.cmd_vx == v}
    return out


def near_miss_wins(fig: dict) -> list[str]:
    """The speeds at which a near miss's value is at least the expert's."""
    return [v for v, row in fig["speeds"].items()
            if any(row[b]["value"] >= row[au.EXPERT]["value"] for b in NEAR if b in row)]


def table(data: dict) -> str:
    speeds = list(next(iter(data["figures"].values()))["speeds"])
    lines = ["| Reward | " + " | ".join(f"{v} m/s" for v in speeds) + " |",
             "|---|" + "---:|" * len(speeds)]
    for ref, fig in data["figures"].items():
        cells = []
        for v in speeds:
            row = fig["speeds"][v]
            best = max(NEAR, key=lambda b: row[b]["value"])
            mark = "**" if row[best]["value"] >= row[au.EXPERT]["value"] else ""
            cells.append(f"{row[au.EXPERT]['value']:.3f} / {mark}{row[best]['value']:.3f} ({best}){mark}")
        w = fig["weights"].get("tracking")
        label = f"`{ref}`" + (f" (tracking weight {w:g})" if ref.startswith("stl:") and w is not None else "")
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def readme_summary(data: dict) -> str:
    """The README's bullet: per reward, the speeds where a near miss is valued at least as the expert."""
    p = data["provenance"]
    parts = []
    for ref, fig in data["figures"].items():
        wins = near_miss_wins(fig)
        w = fig["weights"].get("tracking")
        label = f"`{ref.partition(':')[2] or ref}`" + (f" (tracking weight {w:g})" if w not in (None, 1.0) else "")
        parts.append(f"{label} at {', '.join(wins)} m/s" if wins else f"{label} at none")
    body = ("- Which speed does each reward value most? A near miss (the expert commanded 0.8× or 1.2×, just "
            "outside the success band) is valued at least as the expert by "
            + "; ".join(parts) + f" of {', '.join(next(iter(data['figures'].values()))['speeds'])} m/s "
            f"(commit `{p['commit']}`, {p['date'][:10]}, `results/bench/near-misses-{data['setting']}.json`; "
            "[Fitting](docs/fitting.md#near-misses-what-fine-tuning-drifts-to)).")
    return "\n".join(textwrap.wrap(body, 104, subsequent_indent="  ", break_on_hyphens=False))


def render(page: Path, setting: str, readme: Path | None = README) -> None:
    """Rewrite ``page``'s near-miss table and the README's bullet (``readme``; None: leave it)."""
    data = read_raw(f"near-misses-{setting}")
    if data is None:
        sys.exit(f"no results/bench/near-misses-{setting}.json: run `python benchmarks/near_misses.py measure` first")
    source = f"`python benchmarks/near_misses.py render` from `results/bench/near-misses-{setting}.json`"
    if readme is not None:
        atomic_write_text(readme, replace_block(readme.read_text(encoding="utf-8"), "measured-near-misses",
                                                readme_summary(data), source))
    p = data["provenance"]
    body = (f"Measured with `{p['command']}` ({measured(p)}); each cell: the expert's value / the better near "
            f"miss's (bold where it is at least the expert's), {data['rollouts']} rollouts × {data['steps']} steps.\n\n"
            + table(data))
    text = replace_block(page.read_text(encoding="utf-8"), "near-misses", body, source)
    atomic_write_text(page, text)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("action", choices=("measure", "render"))
    p.add_argument("--setting", choices=("mg", "ga"), default="mg")
    p.add_argument("--rewards", default=None, help="comma-separated reward references (default: heuristic and the "
                                                   "bundled fitted sets of the setting)")
    p.add_argument("--speeds", default=",".join(f"{v:g}" for v in SPEEDS))
    p.add_argument("--rollouts", type=int, default=4)
    p.add_argument("--steps", type=int, default=300)
    p.add_argument("--page", default=str(PAGE))
    args = p.parse_args()
    if args.action == "render":
        render(Path(args.page), args.setting)
        return
    import jax

    meta = provenance("near_misses.py", sys.argv[1:], backend=jax.devices()[0].platform)
    rewards = args.rewards.split(",") if args.rewards else DEFAULT_REWARDS[args.setting]
    speeds = [float(v) for v in args.speeds.split(",")]
    figures = {}
    for ref in rewards:
        figures[ref] = measure_one(ref, args.setting, speeds, args.rollouts, args.steps)
        print(f"{ref}: near misses outrank the expert at {near_miss_wins(figures[ref]) or 'no speed'}", flush=True)
    write_raw(f"near-misses-{args.setting}", meta, figures, setting=args.setting, rollouts=args.rollouts,
              steps=args.steps)
    print("RESULT " + " ".join(f"{ref.partition(':')[2].replace('-', '_') or ref}_near_miss_wins="
                               f"{len(near_miss_wins(fig))}" for ref, fig in figures.items()))


if __name__ == "__main__":
    main()
