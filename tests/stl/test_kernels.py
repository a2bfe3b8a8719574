"""Offline min kernels: values and hand-written gradients against a plain reference.

The reference takes, for every t, the window's samples as one stacked axis and applies
``Semantics.min`` (one reduce, differentiated by JAX), in float64 — what the kernels compute by
doubling levels and by their closed-form gradients.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from specloco.stl import Semantics, compile_formula, kernels

SMOOTH = ["softmin:3", "lse:0.25"]
WINDOWS = [(0, 1), (0, 4), (2, 6), (0, 10), (3, 3)]


@pytest.fixture(autouse=True)
def x64():
    with jax.enable_x64(True):
        yield


def reference_sliding_min(sem: Semantics, x, lo: int, hi: int):
    """[..., T] -> [..., T]: the window of every t stacked on a new axis, padded with +inf."""
    t = x.shape[-1]
    padded = jnp.concatenate([jnp.full(x.shape[:-1] + (hi,), jnp.inf, x.dtype), x], -1)
    window = jnp.stack([padded[..., hi - j : hi - j + t] for j in range(lo, hi + 1)], -1)
    return sem.min(window)


def trace(seed: int, shape=(3, 40)):
    return np.random.default_rng(seed).normal(size=shape) * 2.0


@pytest.mark.parametrize("sem", SMOOTH + ["exact"])
@pytest.mark.parametrize("lo,hi", WINDOWS)
def test_sliding_min_values_match_the_stacked_window(sem, lo, hi):
    s = Semantics.parse(sem)
    x = jnp.asarray(trace(lo * 10 + hi))
    np.testing.assert_allclose(kernels.sliding_min(s, x, lo, hi), reference_sliding_min(s, x, lo, hi), atol=1e-10)


@pytest.mark.parametrize("sem", SMOOTH)
@pytest.mark.parametrize("lo,hi", WINDOWS)
def test_sliding_min_gradient_matches_autodiff_of_the_reference(sem, lo, hi):
    s = Semantics.parse(sem)
    x = jnp.asarray(trace(lo * 10 + hi + 1))
    g = jnp.asarray(trace(99))  # an arbitrary cotangent, signs mixed

    def loss(f):
        return lambda v: jnp.sum(g * f(s, v, lo, hi))

    ours = jax.grad(loss(kernels.sliding_min))(x)
    ref = jax.grad(loss(reference_sliding_min))(x)
    np.testing.assert_allclose(ours, ref, atol=1e-9, rtol=1e-7)


@pytest.mark.parametrize("sem", SMOOTH)
def test_min_of_value_and_gradient_match_the_stacked_reduce(sem):
    s = Semantics.parse(sem)
    values = tuple(jnp.asarray(trace(i, (4, 7))) for i in range(5))
    g = jnp.asarray(trace(7, (4, 7)))
    ours = jax.grad(lambda vs: jnp.sum(g * kernels.min_of(s, list(vs))))(values)
    ref = jax.grad(lambda vs: jnp.sum(g * s.min(jnp.stack(vs, -1))))(values)
    np.testing.assert_allclose(kernels.min_of(s, list(values)), s.min(jnp.stack(values, -1)), atol=1e-12)
    for a, b in zip(ours, ref):
        np.testing.assert_allclose(a, b, atol=1e-9, rtol=1e-7)


@pytest.mark.parametrize("sem", SMOOTH)
def test_non_finite_samples_follow_the_exact_rule_and_carry_no_gradient(sem):
    s = Semantics.parse(sem)
    x = np.array([[1.0, np.inf, 0.5, -np.inf, 2.0, 3.0, np.inf, np.inf, 1.5]])
    out = np.asarray(kernels.sliding_min(s, jnp.asarray(x), 0, 1))
    ref = np.asarray(reference_sliding_min(s, jnp.asarray(x), 0, 1))
    np.testing.assert_array_equal(np.isinf(out), np.isinf(ref))
    np.testing.assert_allclose(out[np.isfinite(ref)], ref[np.isfinite(ref)], atol=1e-12)
    assert out[0, 3] == out[0, 4] == -np.inf  # windows holding -inf
    assert out[0, 7] == np.inf  # both samples +inf: a min over nothing
    grad = np.asarray(jax.grad(lambda v: jnp.sum(jnp.where(jnp.isfinite(out), kernels.sliding_min(s, v, 0, 1), 0.0)))(jnp.asarray(x)))
    assert np.all(np.isfinite(grad))
    assert np.all(grad[~np.isfinite(x)] == 0.0)
    # Sample 0 enters only finite windows: t = 0 alone, and t = 1 with a +inf (ignored), weight 1 each.
    assert grad[0, 0] == pytest.approx(2.0)


@pytest.mark.parametrize("sem", SMOOTH)
def test_formula_gradient_matches_finite_differences(sem):
    # The whole offline evaluator (windows nested in Boolean nodes) under jax.grad.
    c = compile_formula("G[0,4](F[1,3](x >= 0.1) or y <= 0.3) and not F[0,2](y > 2)", ["x", "y"], semantics=sem)
    rng = np.random.default_rng(3)
    sig = {"x": jnp.asarray(rng.normal(size=(2, 30))), "y": jnp.asarray(rng.normal(size=(2, 30)))}
    objective = lambda s: jnp.sum(c.robustness(s)[:, 8:])  # noqa: E731
    grad = jax.grad(objective)(sig)
    eps = 1e-6
    for name in sig:
        for idx in [(0, 10), (1, 17), (0, 25), (1, 29)]:
            bump = sig[name].at[idx].add(eps)
            fd = (objective({**sig, name: bump}) - objective(sig)) / eps
            assert float(grad[name][idx]) == pytest.approx(float(fd), abs=1e-4)
