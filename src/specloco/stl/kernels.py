"""Offline min kernels over whole traces: the min of several operands and the sliding-window min.

Time runs along the last axis. Exact semantics uses plain minima. The smooth semantics (``softmin``,
``lse``) work on the elements of :class:`~specloco.stl.semantics.Semantics` and have their
gradients written out (``jax.custom_vjp``), for two reasons measured on the CPU: differentiating
the forward pass lets XLA fuse every doubling level of a window into one kernel that recomputes the
levels below it, so a window of 11 costs 7x its forward pass; and the gradient has a closed form in
terms of the forward's outputs that costs about as much as the forward pass itself.

Gradients (``p_tk`` is the softmax weight of sample k in the value at t, ``exp(-β(z_k - m_t)) / s_t``):

* ``lse``: ``∂v_t/∂z_k = p_tk = exp(-β(z_k - v_t))``;
* ``softmin``: ``∂v_t/∂z_k = p_tk (1 - β(z_k - v_t))``.

For a window the sum over the values a sample enters, ``Σ_t ḡ_t ∂v_t/∂z_k`` (t = k+lo .. k+hi), is
itself a window aggregate of the same monoid, looking ahead instead of back: pairs (``-m_t``,
weight) combine with the same rescaling, so the backward pass is one more doubling pass, O(T log W),
with no exponential that can overflow (every exponent is a sample minus a minimum of values it
entered, ≤ 0).

Samples at ±inf follow the exact rule (see semantics.py) and get a zero gradient.
"""

from __future__ import annotations

import functools

import jax
import jax.numpy as jnp

from specloco.stl.semantics import Semantics


def min_of(sem: Semantics, values: list) -> jax.Array:
    """Semantic min of same-shape arrays, elementwise."""
    if sem.kind == "exact":
        return functools.reduce(jnp.minimum, values)
    return _jit_smooth_min_of(sem, tuple(values))


def max_of(sem: Semantics, values: list) -> jax.Array:
    return -min_of(sem, [-v for v in values])


def sliding_min(sem: Semantics, x: jax.Array, lo: int, hi: int) -> jax.Array:
    """Semantic min over x[..., t-hi .. t-lo] (the samples that exist) for every t; x: [..., T]."""
    if hi == 0:
        return x  # lo == 0 as well: a window of the sample itself
    if sem.kind == "exact":
        return _sliding_min_exact(x, lo, hi)
    return _jit_smooth_sliding_min(sem, lo, hi, x)


# --- smooth min of several operands ----------------------------------------------------------


@functools.partial(jax.custom_vjp, nondiff_argnums=(0,))
def _smooth_min_of(sem: Semantics, values: tuple) -> jax.Array:
    return sem.lower(sem.fold([sem.lift(v) for v in values]))


def _smooth_min_of_fwd(sem: Semantics, values: tuple):
    elem = sem.fold([sem.lift(v) for v in values])
    out = sem.lower(elem)
    # The operands stay as they are (often cheap to recompute); the fold is done once.
    return out, (values, materialize(_residuals(sem, elem, out), values[0].reshape(-1)[0]))


def _smooth_min_of_bwd(sem: Semantics, residuals, g):
    values, kept = residuals
    weight = _weight(sem, kept, g)
    return (tuple(_grad_of_sample(sem, z, weight) for z in values),)


_smooth_min_of.defvjp(_smooth_min_of_fwd, _smooth_min_of_bwd)


# --- smooth sliding-window min ---------------------------------------------------------------


@functools.partial(jax.custom_vjp, nondiff_argnums=(0, 1, 2))
def _smooth_sliding_min(sem: Semantics, lo: int, hi: int, x: jax.Array) -> jax.Array:
    # The operand once into memory (it may be a costly subformula), lifted where it is read.
    return sem.lower(sliding_fold(sem, sem.lift(materialize(x, x.reshape(-1)[0])), lo, hi))


def _smooth_sliding_min_fwd(sem: Semantics, lo: int, hi: int, x):
    x = materialize(x, x.reshape(-1)[0])
    elem = sliding_fold(sem, sem.lift(x), lo, hi)
    out = sem.lower(elem)
    return out, (x, materialize(_residuals(sem, elem, out), x.reshape(-1)[0]))


def _smooth_sliding_min_bwd(sem: Semantics, lo: int, hi: int, residuals, g):
    x, kept = residuals
    # Sample k entered the values at t = k+lo .. k+hi.
    entered = sliding_fold(sem, _weight(sem, kept, g), lo, hi, ahead=True)
    return (_grad_of_sample(sem, x, entered),)


_smooth_sliding_min.defvjp(_smooth_sliding_min_fwd, _smooth_sliding_min_bwd)

# Called outside jit (offline evaluation of a few traces, tests), each kernel is one compiled program
# instead of its operations dispatched one by one (the conditionals of materialize compiled apart each
# time); inside jit these are inlined.
_jit_smooth_min_of = jax.jit(_smooth_min_of, static_argnums=0)
_jit_smooth_sliding_min = jax.jit(_smooth_sliding_min, static_argnums=(0, 1, 2))


def _residuals(sem: Semantics, elem: tuple, out) -> tuple:
    """What the gradient needs of the forward pass: the minima, sums and values. (lse could make do
    with its values alone, its weight ``exp(-β(z_k - m_t)) / s_t`` being ``exp(-β(z_k - v_t))``, but
    that measured 1.5x slower for a conjunction under a window.)"""
    return (elem[0], elem[1], out)


def _weight(sem: Semantics, kept: tuple, g) -> tuple:
    """Per value t, the element (``-m_t``, sums) whose rescaled sums give Σ_t ḡ_t ∂v_t/∂z_k, with
    ``p_tk = exp(-β(z_k - m_t)) / s_t``.

    lse: ``p_tk``, one sum ``ḡ_t / s_t``; softmin: ``p_tk (1 + β v_t - β z_k)``, two sums
    ``ḡ_t (1 + β v_t) / s_t`` and ``ḡ_t / s_t``. Values at ±inf carry no gradient.
    """
    m, s, out = kept
    finite = jnp.isfinite(m)
    per_s = jnp.where(finite, g / jnp.where(finite & (s > 0), s, 1.0), 0.0)
    shift = jnp.where(finite, -m, jnp.inf)
    if sem.kind == "lse":
        return (shift, per_s)
    return (shift, per_s * (1.0 + sem.beta * jnp.where(finite, out, 0.0)), per_s)


def _grad_of_sample(sem: Semantics, z, weight: tuple) -> jax.Array:
    """``Σ_t ḡ_t ∂v_t/∂z_k`` from the weight element of the values sample k entered (its first part
    -max m_t over them, its sums rescaled to that)."""
    shift = weight[0]
    usable = jnp.isfinite(z) & jnp.isfinite(shift)
    scale = jnp.exp(-sem.beta * jnp.where(usable, z + shift, 0.0))
    if sem.kind == "lse":
        total = weight[1]
    else:
        total = weight[1] - sem.beta * jnp.where(usable, z, 0.0) * weight[2]
    return jnp.where(usable, scale * total, 0.0)


def materialize(tree, probe):
    """``tree`` as it is, computed into buffers of its own: XLA does not fuse across the branches of
    a conditional, and its CPU backend drops ``optimization_barrier`` before fusion. Left to fuse,
    a doubling level (or a forward pass under its gradient) is recomputed by every reader, at every
    offset it reads.

    The predicate ``probe == probe``, on a scalar from the input data so that it is not a constant
    XLA can fold, is false only for a NaN, where the other branch gives the same values; the
    branches differ (x + 0 turns -0 into +0) so that XLA cannot merge them into one.
    """
    return jax.lax.cond(probe == probe, lambda t: t, lambda t: jax.tree.map(lambda a: a + 0, t), tree)


# --- windows -----------------------------------------------------------------------------------


def sliding_fold(sem: Semantics, elem: tuple, lo: int, hi: int, ahead: bool = False) -> tuple:
    """The element of elem[..., t-hi .. t-lo] (``ahead``: t+lo .. t+hi), the samples that exist, for
    every t; elem: arrays [..., T].

    Doubling: level k holds the element of 2^k consecutive samples, one combine per sample from
    level k - 1, and a width is the combine of the levels of its binary digits: O(T log W) combines
    instead of the O(T W) of combining W shifted copies. Each level is its own array (see
    _sliding_min_doubling).
    """
    t = elem[0].shape[-1]
    width = hi - lo + 1
    probe = elem[0].reshape(-1)[0]
    # p[..., j] holds sample j - hi (ahead: j + lo), the identity outside the trace; the window at t
    # is p[..., t : t + width].
    kept = [x[..., lo:] if ahead else x[..., : max(t - lo, 0)] for x in elem]
    fill = sem.identity(elem[0].shape[:-1] + (t + width - 1 - kept[0].shape[-1],), elem[0].dtype)
    levels = [tuple(jnp.concatenate([k, f] if ahead else [f, k], -1) for f, k in zip(fill, kept))]
    span = 1
    while span * 2 <= width:
        # Read at two offsets: computed once, except the input level (lifting is elementwise and cheap).
        below = levels[-1] if span == 1 else materialize(levels[-1], probe)
        n = below[0].shape[-1] - span
        levels[-1] = below
        levels.append(sem.combine(tuple(x[..., :n] for x in below), tuple(x[..., span : span + n] for x in below)))
        span *= 2
    out, offset = None, 0
    for k in range(len(levels) - 1, -1, -1):
        if width & (1 << k):
            part = tuple(x[..., offset : offset + t] for x in levels[k])
            out = part if out is None else sem.combine(out, part)
            offset += 1 << k
    return out


def _sliding_min_exact(x, lo: int, hi: int):
    width = hi - lo + 1
    if width > 8:
        return _sliding_min_doubling(x, lo, width)
    t = x.shape[-1]
    padded = jnp.concatenate([jnp.full(x.shape[:-1] + (hi,), jnp.inf, x.dtype), x], axis=-1)
    # Window element j (0 .. width-1) at time t is x[t - lo - j] == padded[hi + t - lo - j].
    return functools.reduce(jnp.minimum, [padded[..., hi - lo - j : hi - lo - j + t] for j in range(width)])


def _sliding_min_doubling(x, lo: int, width: int):
    """Exact sliding min in O(T log W): min is idempotent, so two overlapping power-of-two windows
    cover any width. Used for windows longer than 8, where W shifted copies cost O(T W).

    The trace is padded once in front, so that every level takes plain slices (no per-element pad
    test), and each level is kept as its own array: left to itself, XLA fuses the levels into one
    kernel that recomputes every level from the input, 2^levels reads per output.
    """
    t = x.shape[-1]
    kept = x[..., : max(t - lo, 0)]
    m = jnp.concatenate([jnp.full(x.shape[:-1] + (t - kept.shape[-1] + width - 1,), jnp.inf, x.dtype), kept], -1)
    # m[..., i + width - 1] == x[..., i - lo]; the window at t is m[..., t : t + width].
    span = 1
    while span * 2 <= width:
        n = m.shape[-1] - span
        m = jax.lax.optimization_barrier(jnp.minimum(m[..., :n], m[..., span : span + n]))
        span *= 2
    if width > span:
        return jnp.minimum(m[..., :t], m[..., width - span : width - span + t])
    return m[..., :t]
