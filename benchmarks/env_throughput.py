"""Env steps per second: physics only vs the full env step with signals vs with the heuristic reward.

All three variants run side by side in one process on the same domain-randomised models, with a jitted
``lax.scan`` of ``--unroll`` control steps per call; the variants take turns call by call. "physics" is the MJX step alone (5 substeps per
control step); "signals" is ``BarkourJoystick.step`` with a zero reward (observation, termination,
commands and every registry signal); "heuristic" adds the heuristic reward.

Prints one line per (variant, env count) and a final
``RESULT signals_over_physics=<x> heuristic_over_physics=<y>`` (ratios of steps/s at the largest
env count; on the CPU backend measured in process CPU time, which other load on a shared machine
barely disturbs, on accelerators in wall time; ``--clock`` overrides). The raw output (every rate, the
RESULT ratios, commit, date, machine and its load, command) goes to ``results/bench/env-throughput.json``.

Usage: python benchmarks/env_throughput.py [--envs 128 512] [--calls 10] [--unroll 20]
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".cache" / "jax"))

import jax  # noqa: E402
from _envbench import interleaved_rates, make_runner  # noqa: E402
from _provenance import provenance, write_raw  # noqa: E402

from specloco.env.joystick import BarkourJoystick, default_config  # noqa: E402
from specloco.env.reward import ZeroReward  # noqa: E402
from specloco.rewards import HeuristicReward  # noqa: E402


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--envs", type=int, nargs="+", default=[128, 512])
    p.add_argument("--calls", type=int, default=10, help="timed calls per variant and env count (interleaved)")
    p.add_argument("--unroll", type=int, default=20, help="control steps per call")
    p.add_argument("--setting", default="gait_aware")
    p.add_argument("--clock", choices=("auto", "wall", "cpu"), default="auto",
                   help="clock of the RESULT ratios: process CPU time (steady on a shared CPU), wall time, or "
                        "auto = cpu on the CPU backend, wall on accelerators")
    args = p.parse_args()
    meta = provenance("env_throughput.py", sys.argv[1:], backend=jax.devices()[0].platform)
    cfg = default_config(args.setting)
    variants = {
        "physics": (BarkourJoystick(cfg, reward=ZeroReward()), True),
        "signals": (BarkourJoystick(cfg, reward=ZeroReward()), False),
        "heuristic": (BarkourJoystick(cfg, reward=HeuristicReward()), False),
    }
    res = {}
    for n in args.envs:
        runners = {name: make_runner(env, n, args.unroll, phys) for name, (env, phys) in variants.items()}
        for name, (wall, cpu) in interleaved_rates(runners, n * args.unroll, args.calls).items():
            res[(name, n)] = wall
            res[(name, n, "cpu")] = cpu
            print(f"envs={n} variant={name} steps_per_s={wall:.0f} steps_per_cpu_s={cpu:.0f} "
                  f"device={jax.devices()[0].platform}", flush=True)
    n = max(args.envs)
    clock = args.clock if args.clock != "auto" else ("cpu" if jax.devices()[0].platform == "cpu" else "wall")
    key = "cpu" if clock == "cpu" else None
    r = lambda name: res[(name, n, key)] if key else res[(name, n)]
    for name in ("signals", "heuristic"):
        print(f"ratio {name}_over_physics wall={res[(name, n)] / res[('physics', n)]:.3f} "
              f"cpu={res[(name, n, 'cpu')] / res[('physics', n, 'cpu')]:.3f}")
    print(f"clock {clock}")
    rates = {f"{name} envs={m}": {"steps_per_s": res[(name, m)], "steps_per_cpu_s": res[(name, m, "cpu")]}
             for name in variants for m in args.envs}
    write_raw("env-throughput", meta, {"result": {f"{name}_over_physics": r(name) / r("physics")
                                                  for name in ("signals", "heuristic")}, "rates": rates},
              clock=clock, sizes={"envs": args.envs, "ratio_envs": n, "calls": args.calls, "unroll": args.unroll},
              setting=args.setting)
    print(f"RESULT signals_over_physics={r('signals') / r('physics'):.3f} "
          f"heuristic_over_physics={r('heuristic') / r('physics'):.3f}")


if __name__ == "__main__":
    main()
