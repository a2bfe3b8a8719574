"""The scripted expert under the paper's evaluation protocol: survival, success and mean vx per speed.

Evaluates ``expert:scripted`` (the bundled parameter table, gait from |vx_cmd|) as ``specloco evaluate``
does: deterministic, DR off, seed 777, 20 rollouts x 500 steps per speed (``--rollouts``, ``--steps``),
warm-up 50, in MJX. Writes ``results/bench/expert-eval-<setting>.json``: per speed the survival,
success (±15 % of the command after the warm-up), mean vx and dominant classified gait, with the
commit, date, machine (and its load) and command. The README's figures of the scripted expert are
rendered from it (``python benchmarks/render.py``). Last line:

    RESULT min_success_to_2=<lowest success over the speeds up to 2.0 m/s> top_vx=<highest mean vx>

Usage: python benchmarks/expert_eval.py [--setting mg] [--speeds 0.3,...,2.1] [--rollouts 20] [--steps 500]
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".cache" / "jax"))

from _provenance import provenance, write_raw  # noqa: E402

SPEEDS = "0.3,0.5,0.7,1.0,1.3,1.6,1.9,2.0,2.1"


def name(setting: str) -> str:
    return f"expert-eval-{setting}"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--setting", choices=("mg", "ga"), default="mg")
    p.add_argument("--speeds", default=SPEEDS)
    p.add_argument("--rollouts", type=int, default=20)
    p.add_argument("--steps", type=int, default=500)
    p.add_argument("--seed", type=int, default=777)
    args = p.parse_args()
    import jax

    from specloco.eval import rollout as ro
    from specloco.experts.actors import scripted_actor

    meta = provenance("expert_eval.py", sys.argv[1:], backend=jax.devices()[0].platform)
    cfg = ro.EvalConfig(setting=args.setting, speeds=tuple(float(v) for v in args.speeds.split(",")),
                        rollouts=args.rollouts, steps=args.steps, warmup=50, seed=args.seed)
    result = ro.evaluate(scripted_actor(), cfg, progress=False).result
    figures = {}
    for s in result.speeds:
        figures[f"{s.cmd_vx:g}"] = {"survival": s.survival_rate, "success": s.success_rate, "vx": s.vx_mean,
                                    "gait": s.dominant_gait}
        print(f"vx_cmd={s.cmd_vx:g} survival={s.survival_rate:.2f} success={s.success_rate:.2f} "
              f"vx={s.vx_mean:.3f} gait={s.dominant_gait}", flush=True)
    write_raw(name(args.setting), meta, figures, expert="expert:scripted", setting=args.setting,
              protocol=result.protocol)
    upto2 = [f["success"] for v, f in figures.items() if float(v) <= 2.0]
    print(f"RESULT min_success_to_2={min(upto2):.2f} top_vx={max(f['vx'] for f in figures.values()):.3f}")


if __name__ == "__main__":
    main()
