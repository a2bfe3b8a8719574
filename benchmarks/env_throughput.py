"""Env steps per second: physics only vs the full env step with signals vs with the heuristic reward.

All three variants run side by side in one process on the same domain-randomised models, with a jitted
``lax.scan`` of ``--unroll`` control steps per call. "physics" is the MJX step alone (5 substeps per
control step); "signals" is ``BarkourJoystick.step`` with a zero reward (observation, termination,
commands and every registry signal); "heuristic" adds the heuristic reward.

Prints one line per (variant, env count) and a final
``RESULT signals_over_physics=<x> heuristic_over_physics=<y>`` (ratios of steps/s at the largest
env count; on the CPU backend measured in process CPU time, which other load on a shared machine
barely disturbs, on accelerators in wall time; ``--clock`` overrides).

Usage: python benchmarks/env_throughput.py [--envs 128 512] [--steps 100] [--unroll 20] [--repeats 3]
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".cache" / "jax"))

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402

from specloco.env.joystick import BarkourJoystick, default_config, on_model, randomization_fn  # noqa: E402
from specloco.rewards import HeuristicReward, ZeroReward  # noqa: E402


def _make_runner(env: BarkourJoystick, num_envs: int, unroll: int, physics_only: bool):
    sys_v, in_axes = randomization_fn(env.sys, jax.random.split(jax.random.PRNGKey(1), num_envs), env.config.dr)

    def on_sys(fn):
        return on_model(env, fn)

    v_reset = jax.vmap(on_sys(env.reset), in_axes=(in_axes, 0))
    if physics_only:
        v_step = jax.vmap(on_sys(lambda s, a: s.replace(pipeline_state=env.physics_step(
            s.pipeline_state, env.action_to_targets(a)))), in_axes=(in_axes, 0, 0))
    else:
        v_step = jax.vmap(on_sys(env.step), in_axes=(in_axes, 0, 0))

    @jax.jit
    def run(state, key):
        def body(s, k):
            a = 0.2 * jax.random.uniform(k, (num_envs, env.action_size), minval=-1.0, maxval=1.0)
            return v_step(sys_v, s, a), ()

        return jax.lax.scan(body, state, jax.random.split(key, unroll))[0]

    state = jax.jit(lambda k: v_reset(sys_v, jax.random.split(k, num_envs)))(jax.random.PRNGKey(0))
    return run, state


def _time(run, state, key, calls):
    """(wall seconds, process CPU seconds, state) of ``calls`` jitted calls."""
    t0, c0 = time.perf_counter(), time.process_time()
    for i in range(calls):
        state = run(state, jax.random.fold_in(key, i))
    jax.block_until_ready(state)
    return time.perf_counter() - t0, time.process_time() - c0, state


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--envs", type=int, nargs="+", default=[128, 512])
    p.add_argument("--steps", type=int, default=100, help="control steps timed per variant and env count")
    p.add_argument("--unroll", type=int, default=20)
    p.add_argument("--repeats", type=int, default=3, help="interleaved timing rounds (best counts)")
    p.add_argument("--setting", default="gait_aware")
    p.add_argument("--clock", choices=("auto", "wall", "cpu"), default="auto",
                   help="clock of the RESULT ratios: process CPU time (steady on a shared CPU), wall time, or "
                        "auto = cpu on the CPU backend, wall on accelerators")
    args = p.parse_args()
    cfg = default_config(args.setting)
    variants = {
        "physics": (BarkourJoystick(cfg, reward=ZeroReward()), True),
        "signals": (BarkourJoystick(cfg, reward=ZeroReward()), False),
        "heuristic": (BarkourJoystick(cfg, reward=HeuristicReward()), False),
    }
    res = {}
    calls = max(1, args.steps // args.unroll)
    for n in args.envs:
        runners = {}
        for name, (env, phys) in variants.items():
            run, state = _make_runner(env, n, args.unroll, phys)
            runners[name] = [run, jax.block_until_ready(run(state, jax.random.PRNGKey(2)))]  # compile + warm up
        best = {name: 0.0 for name in variants}
        best_cpu = {name: 0.0 for name in variants}
        for r in range(args.repeats):  # interleaved rounds; the best round counts (the CPU may be shared)
            for name, rs in runners.items():
                dt, ct, rs[1] = _time(rs[0], rs[1], jax.random.PRNGKey(10 + r), calls)
                best[name] = max(best[name], n * args.unroll * calls / dt)
                best_cpu[name] = max(best_cpu[name], n * args.unroll * calls / ct)
        for name in variants:
            res[(name, n)] = best[name]
            res[(name, n, "cpu")] = best_cpu[name]
            print(f"envs={n} variant={name} steps_per_s={best[name]:.0f} steps_per_cpu_s={best_cpu[name]:.0f} "
                  f"device={jax.devices()[0].platform}", flush=True)
    n = max(args.envs)
    clock = args.clock if args.clock != "auto" else ("cpu" if jax.devices()[0].platform == "cpu" else "wall")
    key = "cpu" if clock == "cpu" else None
    r = lambda name: res[(name, n, key)] if key else res[(name, n)]
    for name in ("signals", "heuristic"):
        print(f"ratio {name}_over_physics wall={res[(name, n)] / res[('physics', n)]:.3f} "
              f"cpu={res[(name, n, 'cpu')] / res[('physics', n, 'cpu')]:.3f}")
    print(f"clock {clock}")
    print(f"RESULT signals_over_physics={r('signals') / r('physics'):.3f} "
          f"heuristic_over_physics={r('heuristic') / r('physics'):.3f}")


if __name__ == "__main__":
    main()
