"""specloco's STL engine vs stljax (stlcg for JAX, PyPI ``stljax``), side by side in one run.

Three formulas (one predicate, a 6-way conjunction and a nested F under G, as in stl_vs_rtamt.py) at
H in {1, 10, 30}, on 256 traces x 500 steps of 6 signals, batched and on the device:

(a) offline robustness at every step, exact semantics (min / max);
(b) the same with the smooth min / max of each library: specloco ``softmin:β`` vs stljax ``softmax``
    and specloco ``lse:1/β`` vs stljax ``logsumexp``, both at stljax temperature β (``--beta``);
(c) the gradient (``jax.grad``) of the smooth robustness, summed over the steps and traces, w.r.t. the trace.

Every function is jitted; compile time (building the formula, tracing, XLA compilation) is reported
apart from the run time. One line per cell; speedup = stljax time / specloco time, where the stljax
time is that of the faster of its two forms (below). Last line:
``RESULT offline_speedup=<min over the (a) and (b) cells> grad_speedup=<min over the (c) cells>``.

How the two definitions are made to coincide:

* stljax has two forms of G and F. ``Always`` / ``Eventually`` (every window at once, as a masked
  T x T matrix per trace) are future-time: the value at step t covers steps t+a .. t+b.
  ``AlwaysRecurrent`` / ``EventuallyRecurrent`` (a ``lax.scan`` over time with a shift register of
  b+1 samples) are past-time, like specloco's windows t-b .. t-a. The future-time form is given the
  time-reversed trace and its output is read reversed; the recurrent form gets the trace as it is. Both
  are measured ("stljax" and "stljax-rec"); reversing and laying out the traces is done once, untimed,
  as is building specloco's dict of per-signal arrays.
* The smooth operators are the same functions. stljax's softmax min, ``Σ softmax(-β z)_k z_k``, is
  specloco's ``softmin:β``; its logsumexp min, ``-log Σ exp(-β z_k) / β``, is specloco's ``lse:1/β``.
  Boolean operators agree as well: stljax folds a chain of ``And`` into one 6-way min, as specloco does.
  So smooth values and gradients are compared tightly (float32 rounding only), not within a bound.
* Windows at the start of a trace differ: specloco uses only the samples that exist (RTAMT's rule);
  stljax fills the missing ones with -1e9 (or, with ``padding="last"``, with copies of the first sample,
  which is exact for min / max but moves the smooth values, by up to τ log(1 + H) per lse operator).
  So every trace starts with ``lookback`` neutral samples, then 500 - lookback samples of data. For
  these three formulas, all signals at -1e9 make every predicate +1e9 where a G reads it and -1e9
  where an F does: values that no min / max, exact or smooth, gives any weight. Both engines get the
  same arrays; values and gradients are compared on the data steps, where no window reaches before
  the trace, and the run checks that specloco's values there equal its values on the data alone: the
  comparison is of the definitions on plain traces.

The raw output (every cell's times, speedup and largest difference, the RESULT figures, commit, date,
machine and its load, command) goes to ``results/bench/stl-vs-stljax.json`` (``stl-vs-stljax-all-cores.json``
with ``--cores all``); ``python benchmarks/render.py`` writes the benchmarks page's table from it.

A disagreement (exact: |Δ| > 1e-6; smooth: > 1e-5 + 1e-5 |value|; gradient: > 1e-4 + 1e-4 |grad|)
stops the run with exit status 1.

Times are process CPU time by default (``--clock cpu``), ``--clock wall`` uses wall time; the process
runs on one core by default (``--cores one``, as in stl_vs_rtamt.py), ``--cores all`` lets XLA use
every core. The persistent compilation cache is off, so that compile times are real.

Usage: python benchmarks/stl_vs_stljax.py [--clock cpu|wall] [--cores one|all] [--traces 256]
       [--steps 500] [--horizons 1 10 30] [--beta 10]
Needs stljax: ``pip install -e '.[bench]'`` (``make bench`` installs it from the lock).
"""

from __future__ import annotations

import argparse
import functools
import os
import sys
import time

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402

from _provenance import provenance, write_raw  # noqa: E402

from specloco.stl import compile_formula  # noqa: E402

SIGNALS = [f"x{i}" for i in range(6)]
FORMULAS = {
    "single": "G[0,H](x0 <= 0.5)",
    "conj6": "G[0,H](" + " and ".join(f"x{i} <= {0.2 * i}" for i in range(6)) + ")",
    "nested": "G[0,H](F[0,5](x0 >= 0.1) or x1 <= 0.3)",
}
INNER_LOOKBACK = {"single": 0, "conj6": 0, "nested": 5}  # steps read below the outer G
NEUTRAL = -1e9  # every signal in the prefix; see the module docstring
# (specloco semantics, stljax approx_method): the stljax temperature is β for both smooth kinds.
SEMANTICS = {"exact": "true", "softmin": "softmax", "lse": "logsumexp"}
TOL = {"exact": (1e-6, 0.0), "smooth": (1e-5, 1e-5), "grad": (1e-4, 1e-4)}  # (atol, rtol)
ENGINES = ("specloco", "stljax", "stljax-rec")

CLOCK = time.process_time
MIN_BLOCK_S = 0.1  # see stl_vs_rtamt.py: short blocks mislead the CPU clock
TIME_BUDGET_S = 1.5  # per timed function, beyond the minimum number of repeats


class Mismatch(Exception):
    pass


def timed_block(fn, calls: int) -> float:
    """Clock time per call of ``calls`` back-to-back calls."""
    t0 = CLOCK()
    for _ in range(calls):
        fn()
    return (CLOCK() - t0) / calls


def best_time(fn, repeats: int = 5, min_repeats: int = 3) -> float:
    """Best of ``repeats`` blocks of calls, each filling MIN_BLOCK_S of wall time; fewer blocks (but at
    least ``min_repeats``) for functions so slow that ``repeats`` would take over TIME_BUDGET_S."""
    fn()  # warm-up
    t0 = time.perf_counter()
    fn()
    once = max(time.perf_counter() - t0, 1e-6)
    calls = max(1, int(MIN_BLOCK_S / once))
    repeats = max(min_repeats, min(repeats, int(TIME_BUDGET_S / (calls * once))))
    return min(timed_block(fn, calls) for _ in range(repeats))


def stljax_formula(stl, name: str, h: int, recurrent: bool):
    """The formula ``FORMULAS[name]`` at H = h, built from stljax's objects over a [T, 6] signal."""
    always = stl.AlwaysRecurrent if recurrent else stl.Always
    eventually = stl.EventuallyRecurrent if recurrent else stl.Eventually
    x = [stl.Predicate(s, functools.partial(lambda sig, i: sig[..., i], i=i)) for i, s in enumerate(SIGNALS)]
    if name == "single":
        return always(x[0] <= 0.5, interval=[0, h])
    if name == "conj6":
        return always(functools.reduce(stl.And, [x[i] <= 0.2 * i for i in range(6)]), interval=[0, h])
    if name == "nested":
        return always(stl.Or(eventually(x[0] >= 0.1, interval=[0, 5]), x[1] <= 0.3), interval=[0, h])
    raise KeyError(name)


def specloco_semantics(kind: str, beta: float) -> str:
    return {"exact": "exact", "softmin": f"softmin:{beta:g}", "lse": f"lse:{1.0 / beta:g}"}[kind]


def build(make, arg):
    """(compiled executable, compile time): ``make()`` builds the function, then jit, lower, compile."""
    t0 = CLOCK()
    fn = make()
    exe = jax.jit(fn).lower(arg).compile()
    return exe, CLOCK() - t0


def check(what: str, ours, theirs, tol):
    """Max |Δ|; raises Mismatch past the tolerance."""
    atol, rtol = tol
    ours, theirs = np.asarray(ours, np.float64), np.asarray(theirs, np.float64)
    diff = np.abs(ours - theirs)
    bad = diff > atol + rtol * np.abs(ours)
    if not np.all(np.isfinite(theirs)) or bad.any():
        idx = np.unravel_index(np.argmax(np.where(np.isfinite(diff), diff, np.inf)), diff.shape)
        raise Mismatch(f"{what}: {int(bad.sum())} values differ (tolerance {atol:g} + {rtol:g}|x|); worst at "
                       f"{tuple(int(i) for i in idx)}: specloco {float(ours[idx])!r}, other {float(theirs[idx])!r}")
    return float(diff.max())


def main() -> int:
    global CLOCK
    parser = argparse.ArgumentParser(
        description=__doc__.splitlines()[0], formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="See the module docstring (top of this file) for how the two engines' definitions are matched.",
    )
    parser.add_argument("--clock", choices=("cpu", "wall"), default="cpu")
    parser.add_argument(
        "--cores", choices=("one", "all"), default="one",
        help="'one' (default) pins the process to one core; 'all' lets XLA split kernels across cores",
    )
    parser.add_argument("--traces", type=int, default=256, help="batch of traces (default 256)")
    parser.add_argument("--steps", type=int, default=500, help="steps per trace, neutral prefix included (default 500)")
    parser.add_argument("--horizons", type=int, nargs="+", default=[1, 10, 30])
    parser.add_argument("--beta", type=float, default=10.0,
                        help="smooth sharpness: softmin:β, lse:1/β, stljax temperature β (default 10)")
    parser.add_argument("--formulas", nargs="+", choices=tuple(FORMULAS), default=list(FORMULAS))
    args = parser.parse_args()
    meta = provenance("stl_vs_stljax.py", sys.argv[1:], backend="cpu")
    try:
        import stljax  # noqa: F401
        import stljax.formula as stl
    except ImportError:
        print("stl_vs_stljax: stljax is not installed; pip install -e '.[bench]' (or make bench)", file=sys.stderr)
        return 2
    from importlib.metadata import version

    CLOCK = time.process_time if args.clock == "cpu" else time.perf_counter
    jax.config.update("jax_enable_compilation_cache", False)
    cores = "all (pinning needs Linux)"
    if hasattr(os, "sched_setaffinity"):
        if args.cores == "one":
            # Before the first JAX computation, so that XLA sizes its thread pool to one core.
            os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
        cores = f"{args.cores} ({len(os.sched_getaffinity(0))} usable)"
    n, t_total, beta = args.traces, args.steps, args.beta
    print(f"clock: {args.clock} time; cores: {cores}; jax {jax.__version__}, stljax {version('stljax')}, "
          f"device {jax.devices()[0].platform}")
    print(f"{n} traces x {t_total} steps x {len(SIGNALS)} signals; smooth: softmin:{beta:g} ~ softmax, "
          f"lse:{1 / beta:g} ~ logsumexp (stljax temperature {beta:g}); times per call, ms")
    rng = np.random.default_rng(0)
    data = rng.normal(size=(n, t_total, len(SIGNALS))).astype(np.float32)

    offline_ratios, grad_ratios = [], []
    results: dict[str, dict] = {}
    for name in args.formulas:
        text = FORMULAS[name]
        for h in args.horizons:
            prefix = h + INNER_LOOKBACK[name]
            if prefix >= t_total:
                raise SystemExit(f"--steps {t_total} leaves no data after the {prefix}-step prefix")
            x = data.copy()
            x[:, :prefix] = NEUTRAL
            # Each engine's layout, on the device: specloco a dict of [N, T] per signal; stljax [N, T, 6],
            # time-reversed for the future-time form.
            ours_in = {s: jnp.asarray(x[..., i]) for i, s in enumerate(SIGNALS)}
            plain_in = {s: jnp.asarray(x[:, prefix:, i]) for i, s in enumerate(SIGNALS)}
            inputs = {"specloco": ours_in, "stljax": jnp.asarray(x[:, ::-1].copy()), "stljax-rec": jnp.asarray(x)}
            # Output slice of the data steps in each engine's time order.
            data_steps = {"specloco": np.s_[:, prefix:], "stljax": np.s_[:, : t_total - prefix],
                          "stljax-rec": np.s_[:, prefix:]}

            def to_time(engine, values):
                values = np.asarray(values)
                return values[:, ::-1] if engine == "stljax" else values

            for kind, approx in SEMANTICS.items():
                sem = specloco_semantics(kind, beta)
                temperature = None if kind == "exact" else beta

                def forward(engine, sem=sem, approx=approx, temperature=temperature):
                    if engine == "specloco":
                        return compile_formula(text, SIGNALS, horizon=h, semantics=sem).robustness
                    f = stljax_formula(stl, name, h, recurrent=engine == "stljax-rec")
                    return jax.vmap(lambda sig: f(sig, approx_method=approx, temperature=temperature))

                def objective(engine, forward=forward):
                    fwd, steps = forward(engine), data_steps[engine]
                    return jax.grad(lambda trace: jnp.sum(fwd(trace)[steps]))

                cells = [("offline", forward)] + ([("grad", objective)] if kind != "exact" else [])
                for what, make in cells:
                    compiled, compile_s, times, values = {}, {}, {}, {}
                    for engine in ENGINES:
                        compiled[engine], compile_s[engine] = build(functools.partial(make, engine), inputs[engine])
                        values[engine] = jax.block_until_ready(compiled[engine](inputs[engine]))
                    label = f"{what:7s} {sem:12s} {name:6s} H={h:2d}"
                    if what == "offline":
                        tol = TOL["exact" if kind == "exact" else "smooth"]
                        ours = np.asarray(values["specloco"])[data_steps["specloco"]]
                        # The prefix is neutral for specloco: same values as on the data alone.
                        check(f"{label}: specloco with vs without the prefix", ours,
                              jax.jit(forward("specloco"))(plain_in), tol)
                        diffs = [check(f"{label}: {e} vs specloco", ours, to_time(e, values[e])[:, prefix:], tol)
                                 for e in ENGINES[1:]]
                    else:
                        ours = np.stack([np.asarray(values["specloco"][s]) for s in SIGNALS], -1)[:, prefix:]
                        diffs = [check(f"{label}: {e} gradient vs specloco", ours,
                                       to_time(e, values[e])[:, prefix:], TOL["grad"]) for e in ENGINES[1:]]
                    for engine in ENGINES:
                        exe, arg = compiled[engine], inputs[engine]
                        times[engine] = best_time(lambda exe=exe, arg=arg: jax.block_until_ready(exe(arg)))
                    fastest = min(times["stljax"], times["stljax-rec"])
                    ratio = fastest / times["specloco"]
                    (offline_ratios if what == "offline" else grad_ratios).append(ratio)
                    results[f"{what} {kind} {name} H={h}"] = {
                        "what": what, "semantics": kind, "specloco_semantics": sem, "formula": name, "horizon": h,
                        "seconds": times, "compile_s": compile_s, "speedup": ratio, "max_abs_diff": max(diffs)}
                    print(f"{label}: specloco {times['specloco'] * 1e3:8.3f}  stljax {times['stljax'] * 1e3:8.2f}  "
                          f"stljax-rec {times['stljax-rec'] * 1e3:8.2f}  speedup {ratio:8.2f}x  "
                          f"max|Δ| {max(diffs):.1e}  compile s {compile_s['specloco']:.2f} "
                          f"{compile_s['stljax']:.2f} {compile_s['stljax-rec']:.2f}", flush=True)
    write_raw("stl-vs-stljax" + ("-all-cores" if args.cores == "all" else ""), meta,
              {"result": {"offline_speedup": min(offline_ratios), "grad_speedup": min(grad_ratios)}, "cells": results},
              clock=args.clock, cores=cores, versions={"jax": jax.__version__, "stljax": version("stljax")},
              sizes={"traces": n, "steps": t_total, "horizons": args.horizons, "beta": beta, "formulas": args.formulas})
    print(f"RESULT offline_speedup={min(offline_ratios):.2f} grad_speedup={min(grad_ratios):.2f}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Mismatch as e:
        print(f"MISMATCH {e}", file=sys.stderr)
        sys.exit(1)
