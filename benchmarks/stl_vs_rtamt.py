"""specloco's STL engine vs RTAMT, side by side in one run.

(a) offline throughput: specloco batched over 256 traces vs RTAMT offline, samples/s;
(b) online per-step cost: specloco at 4096 parallel streams vs RTAMT's ``update`` per sample;
each for three formulas at H in {1, 10, 30}. Last line:
``RESULT offline_speedup=<min> online_speedup=<min> h30_over_h1=<max online cost ratio>``. The raw
output (every cell, the RESULT figures, commit, date, machine and its load, command) goes to
``results/bench/stl-vs-rtamt.json`` (``stl-vs-rtamt-all-cores.json`` with ``--cores all``), which
``python benchmarks/render.py`` quotes in the README and the benchmarks page.

Times are process CPU time by default (``--clock cpu``), which other load on a shared machine barely
disturbs and which charges specloco for every thread XLA uses; ``--clock wall`` uses wall time.
Both engines run on one core by default (``--cores one``): RTAMT is single-threaded, and on a small
host XLA's hand-off of each ~0.1 ms kernel to a second thread costs more CPU time than it saves
(2-3x on 2 cores). ``--cores all`` measures with every core XLA can use.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py

import jax
import jax.numpy as jnp
import numpy as np
import rtamt

from _provenance import provenance, write_raw  # noqa: E402

from specloco.stl import compile_formula

SIGNALS = [f"x{i}" for i in range(6)]
FORMULAS = {
    "single": ("G[0,H](x0 <= 0.5)", "historically[0:{H}](x0 <= 0.5)"),
    "conj6": (
        "G[0,H](" + " and ".join(f"x{i} <= {0.2 * i}" for i in range(6)) + ")",
        "historically[0:{H}](" + " and ".join(f"(x{i} <= {0.2 * i})" for i in range(6)) + ")",
    ),
    "nested": ("G[0,H](F[0,5](x0 >= 0.1) or x1 <= 0.3)", "historically[0:{H}]((once[0:5](x0 >= 0.1)) or (x1 <= 0.3))"),
}
HORIZONS = (1, 10, 30)
T, N_OFFLINE, N_ONLINE, ONLINE_STEPS = 500, 256, 4096, 200
ONLINE_ROUNDS = 15  # interleaved rounds of about 0.1 s per H; the best one counts


CLOCK = time.process_time


MIN_BLOCK_S = 0.1


def timed_block(fn, calls: int) -> float:
    """Clock time per call of ``calls`` back-to-back calls."""
    t0 = CLOCK()
    for _ in range(calls):
        fn()
    return (CLOCK() - t0) / calls


def calls_per_block(fn) -> int:
    """Calls that fill MIN_BLOCK_S of wall time. Short blocks mislead the CPU clock: the kernel
    charges a running XLA worker thread's time only at scheduler ticks."""
    t0 = time.perf_counter()
    fn()
    return max(1, int(MIN_BLOCK_S / max(time.perf_counter() - t0, 1e-6)))


def best_time(fn, repeats=5):
    fn()  # warm-up / compile
    calls = calls_per_block(fn)
    return min(timed_block(fn, calls) for _ in range(repeats))


def rtamt_spec(text, h):
    spec = rtamt.StlDiscreteTimeSpecification()
    for s in SIGNALS:
        spec.declare_var(s, "float")
    spec.spec = text.format(H=h)
    spec.parse()
    return spec


def main() -> None:
    global CLOCK
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--clock", choices=("cpu", "wall"), default="cpu")
    parser.add_argument(
        "--cores", choices=("one", "all"), default="one",
        help="'one' (default) pins the process to one core, as RTAMT runs; 'all' lets XLA split kernels across cores",
    )
    args = parser.parse_args()
    meta = provenance("stl_vs_rtamt.py", sys.argv[1:], backend="cpu")
    CLOCK = time.process_time if args.clock == "cpu" else time.perf_counter
    cores = "all (pinning needs Linux)"
    if hasattr(os, "sched_setaffinity"):
        if args.cores == "one":
            # Before the first JAX computation, so that XLA sizes its thread pool to one core.
            os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
        cores = f"{args.cores} ({len(os.sched_getaffinity(0))} usable)"
    print(f"clock: {args.clock} time; cores: {cores}")
    rng = np.random.default_rng(0)
    data = {s: rng.normal(size=(N_OFFLINE, T)).astype(np.float32) for s in SIGNALS}
    device_data = {s: jnp.asarray(v) for s, v in data.items()}  # traces live on the device, as in fitting
    online_data = jnp.asarray(rng.normal(size=(ONLINE_STEPS, N_ONLINE, len(SIGNALS))).astype(np.float32))
    offline_ratios, online_ratios, h_ratios = [], [], []
    cells: dict[str, dict] = {}
    for name, (ours_text, rtamt_text) in FORMULAS.items():
        online_fns = {}
        for h in HORIZONS:
            compiled = compile_formula(ours_text, SIGNALS, horizon=h)
            offline = jax.jit(compiled.robustness)
            t_ours = best_time(lambda: offline(device_data).block_until_ready(), repeats=30)
            ours_rate = N_OFFLINE * T / t_ours

            traces = 4

            def run_rtamt():
                for b in range(traces):
                    spec = rtamt_spec(rtamt_text, h)
                    spec.evaluate({"time": list(range(T)), **{s: data[s][b].tolist() for s in SIGNALS}})

            rt_rate = traces * T / best_time(run_rtamt, repeats=3)
            offline_ratios.append(ours_rate / rt_rate)
            cells[f"{name} H={h}"] = {"offline_specloco_samples_per_s": ours_rate, "offline_rtamt_samples_per_s": rt_rate,
                                      "offline_speedup": ours_rate / rt_rate}
            print(f"offline {name:7s} H={h:2d}: specloco {ours_rate:12.0f} samples/s  rtamt {rt_rate:9.0f} samples/s  "
                  f"speedup {ours_rate / rt_rate:9.0f}x")

            def step(state, x, compiled=compiled):
                return compiled.update(state, {s: x[:, i] for i, s in enumerate(SIGNALS)})

            scan = jax.jit(lambda st, xs, step=step: jax.lax.scan(step, st, xs)[1])
            init = compiled.init((N_ONLINE,))
            run = lambda scan=scan, init=init: scan(init, online_data).block_until_ready()  # noqa: E731
            run()
            online_fns[h] = (run, calls_per_block(run))

        # Interleaved rounds, best per H: load on a shared machine hits every H alike.
        online_cost = {h: float("inf") for h in HORIZONS}
        for _ in range(ONLINE_ROUNDS):
            for h, (run, calls) in online_fns.items():
                online_cost[h] = min(online_cost[h], timed_block(run, calls) / ONLINE_STEPS)
        for h in HORIZONS:
            xs = rng.normal(size=(1000, len(SIGNALS))).tolist()

            def run_online():
                spec = rtamt_spec(rtamt_text, h)
                for i, row in enumerate(xs):
                    spec.update(i, list(zip(SIGNALS, row)))

            t_rt_sample = best_time(run_online, repeats=3) / len(xs)
            t_on = online_cost[h]
            ratio = t_rt_sample / (t_on / N_ONLINE)
            online_ratios.append(ratio)
            cells[f"{name} H={h}"].update(online_specloco_s_per_step=t_on, online_rtamt_s_per_sample=t_rt_sample,
                                          online_speedup=ratio)
            print(f"online  {name:7s} H={h:2d}: specloco {t_on * 1e6:9.1f} us/step at {N_ONLINE} envs "
                  f"({t_on / N_ONLINE * 1e9:7.1f} ns/sample)  rtamt {t_rt_sample * 1e6:8.1f} us/sample  speedup {ratio:9.0f}x")
        h_ratios.append(online_cost[30] / online_cost[1])
        cells[f"{name} H=30"]["online_cost_h30_over_h1"] = online_cost[30] / online_cost[1]
        print(f"online  {name:7s} cost H=30 / H=1: {online_cost[30] / online_cost[1]:.2f}")
    result = {"offline_speedup": min(offline_ratios), "online_speedup": min(online_ratios),
              "h30_over_h1": max(h_ratios)}
    write_raw("stl-vs-rtamt" + ("-all-cores" if args.cores == "all" else ""), meta, {"result": result, "cells": cells},
              clock=args.clock, cores=cores, sizes={"offline_traces": N_OFFLINE, "steps": T, "online_streams": N_ONLINE,
                                                    "online_steps": ONLINE_STEPS, "horizons": list(HORIZONS)})
    print(f"RESULT offline_speedup={min(offline_ratios):.0f} online_speedup={min(online_ratios):.0f} "
          f"h30_over_h1={max(h_ratios):.2f}")


if __name__ == "__main__":
    main()
