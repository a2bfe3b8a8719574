"""Exact robustness against RTAMT 0.4 (discrete time, past-time operators), and online == offline."""

from __future__ import annotations

import math

import jax
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from specloco.stl import ast, compile_formula

from .strategies import SIGNALS, formulas

rtamt = pytest.importorskip("rtamt")


def to_rtamt(f) -> str:
    """Our AST in RTAMT's syntax (historically/once for G/F)."""
    if isinstance(f, ast.Compare):
        parts = [expr_rtamt(f.terms[0])]
        pieces = []
        for op, lhs, rhs in zip(f.ops, f.terms, f.terms[1:]):
            pieces.append(f"({expr_rtamt(lhs)} {op} {expr_rtamt(rhs)})")
        return pieces[0] if len(pieces) == 1 else "(" + " and ".join(pieces) + ")"
    if isinstance(f, ast.Not):
        return f"(not {to_rtamt(f.operand)})"
    if isinstance(f, ast.And):
        return "(" + " and ".join(to_rtamt(o) for o in f.operands) + ")"
    if isinstance(f, ast.Or):
        return "(" + " or ".join(to_rtamt(o) for o in f.operands) + ")"
    if isinstance(f, ast.Implies):
        return f"({to_rtamt(f.left)} implies {to_rtamt(f.right)})"
    op = "historically" if isinstance(f, ast.Always) else "once"
    return f"({op}[{f.lo}:{f.hi}]{to_rtamt(f.operand)})"


def expr_rtamt(e) -> str:
    if isinstance(e, ast.Num):
        return f"({e.value!r})"
    if isinstance(e, ast.Var):
        return e.name
    if isinstance(e, ast.BinOp):
        return f"({expr_rtamt(e.left)} {e.op} {expr_rtamt(e.right)})"
    if isinstance(e, ast.Call):
        return f"abs({expr_rtamt(e.args[0])})"
    raise TypeError(e)


def rtamt_offline(formula, trace: dict[str, np.ndarray]) -> np.ndarray:
    spec = rtamt.StlDiscreteTimeSpecification()
    for s in SIGNALS:
        spec.declare_var(s, "float")
    spec.spec = to_rtamt(formula)
    spec.parse()
    n = len(trace[SIGNALS[0]])
    data = {"time": list(range(n)), **{s: [float(v) for v in trace[s]] for s in SIGNALS}}
    return np.array([v for _, v in spec.evaluate(data)], dtype=np.float64)


def assert_close(ours: np.ndarray, ref: np.ndarray) -> None:
    assert ours.shape == ref.shape
    both_inf = np.isinf(ref) & (ours == ref)
    err = np.abs(np.where(both_inf, 0.0, ours - ref))
    tol = 1e-9 * np.maximum(1.0, np.abs(np.where(np.isinf(ref), 0.0, ref)))
    bad = ~(err <= tol)
    assert not bad.any(), f"first mismatch at t={np.argmax(bad)}: ours {ours[bad][:3]}, rtamt {ref[bad][:3]}"


traces = st.just(64).flatmap(
    lambda n: st.lists(st.floats(-3, 3, allow_nan=False, allow_subnormal=False), min_size=3 * n, max_size=3 * n).map(
        lambda v: {s: np.asarray(v[i::3], np.float64) for i, s in enumerate(SIGNALS)}
    )
)


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(formula=st.integers(3, 5).flatmap(lambda d: formulas(d, max_window=50)), trace=traces)
def test_exact_robustness_equals_rtamt(formula, trace):
    compiled = compile_formula(formula, SIGNALS)
    with jax.enable_x64(True):
        ours = np.asarray(compiled.robustness(trace))
    assert_close(ours, rtamt_offline(formula, trace))


def test_rtamt_reference_on_a_hand_computed_trace():
    # historically[2:4](x <= 1) at t: min over x[t-4..t-2] that exist; +inf while t < 2.
    # x = 0.5, 2, -1, 0.3, 4 -> t=2: 1-0.5 = 0.5; t=3: min(0.5, -1) = -1; t=4: min(.5,-1,2)=-1
    f = ast.Always(2, 4, ast.Compare((ast.Var("x"), ast.Num(1.0)), ("<=",)))
    trace = {s: np.array([0.5, 2.0, -1.0, 0.3, 4.0]) for s in SIGNALS}
    with jax.enable_x64(True):
        ours = np.asarray(compile_formula(f, SIGNALS).robustness(trace))
    np.testing.assert_array_equal(ours, [math.inf, math.inf, 0.5, -1.0, -1.0])
    np.testing.assert_array_equal(ours, rtamt_offline(f, trace))


def _offline_per_episode(compiled, x: np.ndarray, resets: np.ndarray) -> np.ndarray:
    """Offline robustness of each episode segment of each stream, evaluated in one batched call.

    Each segment is placed at the start of a full-length row; the padding after it cannot change
    earlier values because every operator looks only into the past.
    """
    rows, spans = [], []
    for b in range(x.shape[0]):
        starts = [0] + [t for t in range(1, x.shape[1]) if resets[b, t]] + [x.shape[1]]
        for s, e in zip(starts, starts[1:]):
            row = np.zeros_like(x[b])
            row[: e - s] = x[b, s:e]
            rows.append(row)
            spans.append((b, s, e))
    rows = np.stack(rows)
    values = np.asarray(compiled.robustness({n: rows[:, :, i] for i, n in enumerate(SIGNALS)}))
    out = np.zeros(x.shape[:2])
    for row, (b, s, e) in zip(values, spans):
        out[b, s:e] = row[: e - s]
    return out


@pytest.mark.parametrize("semantics", ["exact", "softmin:4", "lse:0.3"])
@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(formula=formulas(3, max_window=12), seed=st.integers(0, 2**31 - 1))
def test_online_equals_offline_across_resets(semantics, formula, seed):
    rng = np.random.default_rng(seed)
    batch, steps = 3, 40
    x = rng.normal(size=(batch, steps, len(SIGNALS)))
    resets = rng.random((batch, steps)) < 0.06
    resets[:, 0] = False
    compiled = compile_formula(formula, SIGNALS, semantics=semantics)
    with jax.enable_x64(True):

        def step(state, inputs):
            values, reset = inputs
            sig = {name: values[:, i] for i, name in enumerate(SIGNALS)}
            return compiled.update(state, sig, {}, reset)

        scan = jax.jit(lambda s, xs, rs: jax.lax.scan(step, s, (xs, rs))[1])
        online = np.asarray(scan(compiled.init((batch,)), np.swapaxes(x, 0, 1), resets.T)).T
        offline = _offline_per_episode(compiled, x, resets)
    rtol = 1e-12 if semantics == "exact" else 1e-9  # jit may fuse differently from the offline graph
    finite = np.isfinite(offline)
    np.testing.assert_array_equal(np.isfinite(online), finite)
    np.testing.assert_array_equal(online[~finite], offline[~finite])
    np.testing.assert_allclose(online[finite], offline[finite], rtol=rtol, atol=1e-12)


@pytest.mark.parametrize("semantics", ["exact", "softmin:4"])
@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(formula=formulas(3, max_window=9), seed=st.integers(0, 2**31 - 1), reset_rate=st.sampled_from([0.03, 0.2, 0.5]))
def test_batched_and_per_stream_online_agree_with_offline(semantics, formula, seed, reset_rate):
    """The batched update (one shared clock) and a vmapped per-stream update (a clock per stream, as
    inside a vmapped env step) give the offline values, with resets at any block position."""
    rng = np.random.default_rng(seed)
    batch, steps = 4, 60
    x = rng.normal(size=(batch, steps, len(SIGNALS)))
    resets = rng.random((batch, steps)) < reset_rate
    resets[:, 0] = False
    compiled = compile_formula(formula, SIGNALS, semantics=semantics)
    with jax.enable_x64(True):

        def step(update, state, inputs):
            values, reset = inputs
            sig = {name: values[:, i] for i, name in enumerate(SIGNALS)}
            return update(state, sig, {}, reset)

        per_stream = jax.vmap(compiled.update, in_axes=(0, 0, None, 0))
        streams = jax.vmap(lambda _: compiled.init(()))(np.arange(batch))
        xs, rs = np.swapaxes(x, 0, 1), resets.T
        run = jax.jit(lambda upd, s: jax.lax.scan(lambda c, i: step(upd, c, i), s, (xs, rs))[1], static_argnums=0)
        batched = np.asarray(run(compiled.update, compiled.init((batch,)))).T
        vmapped = np.asarray(run(per_stream, streams)).T
        offline = _offline_per_episode(compiled, x, resets)
    for online in (batched, vmapped):
        np.testing.assert_array_equal(np.isfinite(online), np.isfinite(offline))
        finite = np.isfinite(offline)
        np.testing.assert_allclose(online[finite], offline[finite], rtol=1e-9, atol=1e-12)
