"""Smooth semantics: documented bounds, convergence, and behaviour at non-finite values."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from specloco.stl import Semantics, SpecError, compile_formula

values = arrays(np.float32, st.integers(1, 12), elements=st.floats(-50, 50, width=32, allow_subnormal=False))


@settings(max_examples=100, deadline=None)
@given(z=values, beta=st.floats(0.05, 20))
def test_paper_softmin_lies_between_min_and_mean(z, beta):
    v = float(Semantics("softmin", beta).min(jnp.asarray(z)))
    tol = 1e-4 * (1 + np.abs(z).max())
    assert z.min() - tol <= v <= z.mean() + tol


@settings(max_examples=100, deadline=None)
@given(z=values, temp=st.floats(0.05, 20))
def test_lse_under_approximates_min_within_tau_log_k(z, temp):
    v = float(Semantics.parse(f"lse:{temp}").min(jnp.asarray(z)))
    tol = 1e-4 * (1 + np.abs(z).max())
    assert v <= z.min() + tol
    assert v >= z.min() - temp * np.log(len(z)) - tol


def test_smooth_converges_to_exact():
    z = jnp.asarray([0.3, -0.2, 1.5, 0.9])
    errs_soft = [abs(float(Semantics("softmin", b).min(z)) + 0.2) for b in (1, 10, 100, 1000)]
    errs_lse = [abs(float(Semantics.parse(f"lse:{t}").min(z)) + 0.2) for t in (1, 0.1, 0.01, 0.001)]
    assert errs_soft == sorted(errs_soft, reverse=True) and errs_soft[-1] < 1e-4
    assert errs_lse == sorted(errs_lse, reverse=True) and errs_lse[-1] < 1e-2


def test_hand_computed_softmin():
    # z = (0, 1), beta = 1: weights e^0 / (1 + e^-1) = 0.7311, e^-1/(1+e^-1) = 0.2689 -> 0.2689
    assert float(Semantics("softmin", 1.0).min(jnp.asarray([0.0, 1.0]))) == pytest.approx(0.268941, abs=1e-6)
    # lse with tau = 1: -log(e^0 + e^-1) = -0.313262
    assert float(Semantics.parse("lse:1").min(jnp.asarray([0.0, 1.0]))) == pytest.approx(-0.313262, abs=1e-6)
    # soft max mirrors soft min: max over (0, 1) with beta 1 = 1 - 0.2689 = 0.7311
    assert float(Semantics("softmin", 1.0).max(jnp.asarray([0.0, 1.0]))) == pytest.approx(0.731059, abs=1e-6)


@pytest.mark.parametrize("sem", ["exact", "softmin:3", "lse:0.5"])
def test_non_finite_values_follow_the_exact_rule(sem):
    s = Semantics.parse(sem)
    assert float(s.min(jnp.asarray([jnp.inf, jnp.inf]))) == np.inf  # a min over nothing
    assert float(s.min(jnp.asarray([1.0, -jnp.inf]))) == -np.inf
    assert float(s.min(jnp.asarray([2.0, jnp.inf]))) == pytest.approx(2.0)


def test_semantics_parse_errors():
    for bad in ["softmin", "softmin:-1", "lse:abc", "fuzzy:3", "softmin:inf"]:
        with pytest.raises(SpecError):
            Semantics.parse(bad)
    assert str(Semantics.parse("softmin:5")) == "softmin:5" and str(Semantics.parse("lse:0.5")) == "lse:0.5"


def test_vector_predicate_is_conjunction_over_components():
    c = compile_formula("abs(joint_torque) <= tau_max", {"joint_torque": (3,)})
    tau = np.array([[1.0, -5.0, 2.0], [0.0, 0.5, -0.5]])  # [T=2, 3]
    # t=0: min(18-1, 18-5, 18-2) = 13; t=1: 18 - 0.5 = 17.5
    np.testing.assert_allclose(np.asarray(c.robustness({"joint_torque": tau}, {"tau_max": 18.0})), [13.0, 17.5])


def test_mixed_scalar_and_vector_terms_broadcast():
    c = compile_formula("joint_vel - vx <= 1", {"joint_vel": (2,), "vx": ()})
    out = c.robustness({"joint_vel": np.array([[0.0, 3.0]]), "vx": np.array([1.0])})
    np.testing.assert_allclose(np.asarray(out), [-1.0])  # min(1-(0-1), 1-(3-1)) = min(2, -1)


def test_thresholds_do_not_recompile():
    import jax

    c = compile_formula("G[0,5](x <= eps)", ["x"])
    traces = []
    fn = jax.jit(lambda sig, p: (traces.append(1), c.robustness(sig, p))[1])
    x = {"x": np.linspace(0, 1, 20, dtype=np.float32)}
    a = fn(x, {"eps": 0.5})
    b = fn(x, {"eps": 0.7})
    assert len(traces) == 1
    np.testing.assert_allclose(np.asarray(b) - np.asarray(a), 0.2, atol=1e-6)
