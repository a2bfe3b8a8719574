"""Exact and smooth min/max for robustness, as monoids so that offline and online agree.

Three semantics, selectable per call (``Semantics.parse("exact" | "softmin:BETA" | "lse:TEMP")``):

* ``exact``: min / max. Matches RTAMT.
* ``softmin:β`` (the paper's soft-min): ``Σ_k softmax(-β z)_k z_k``. It lies between the min and
  the mean of its inputs and tends to the min as β → ∞. Soft-max mirrors it: ``-softmin(-z)``.
* ``lse:τ`` (log-sum-exp, temperature τ): ``-τ log Σ_k exp(-z_k / τ)``. It is at most the min
  (an under-approximation, within ``τ log K`` of it) and tends to the min as τ → 0.

Non-finite inputs follow the exact rule in every semantics: ``+inf`` (an empty ``G`` window) is the
identity of min and is ignored; any ``-inf`` makes the min ``-inf``; a min over nothing is ``+inf``.

Each semantics is a monoid over a small tuple of arrays (an "element"): ``lift`` makes an element
from values, ``combine`` merges two, ``reduce`` folds an axis, ``lower`` returns the value. The
online evaluator folds windows with ``combine`` in O(1) per step; the offline kernels (kernels.py)
combine doubling levels of a window and fold several operands.
"""

from __future__ import annotations

import dataclasses
import functools
from typing import Literal

import jax.numpy as jnp

from specloco.stl.errors import SpecError

Kind = Literal["exact", "softmin", "lse"]
_INF = jnp.inf


@dataclasses.dataclass(frozen=True)
class Semantics:
    """How min and max are computed.

    Attributes:
        kind: ``"exact"``, ``"softmin"`` (paper) or ``"lse"`` (log-sum-exp).
        beta: sharpness; for ``lse`` it is 1 / temperature. Ignored for ``exact``.
    """

    kind: Kind = "exact"
    beta: float = 1.0

    @staticmethod
    def parse(text: "str | Semantics") -> "Semantics":
        """Parse ``exact``, ``softmin:BETA`` or ``lse:TEMP``."""
        if isinstance(text, Semantics):
            return text
        name, _, arg = str(text).strip().partition(":")
        name = name.lower()
        if name == "exact" and not arg:
            return Semantics("exact")
        if name in ("softmin", "lse"):
            try:
                value = float(arg)
            except ValueError:
                raise SpecError(f"semantics {text!r}: '{name}' needs a positive number, e.g. '{name}:10'") from None
            if not value > 0 or value == _INF:
                raise SpecError(f"semantics {text!r}: the parameter must be a positive finite number")
            return Semantics("softmin", value) if name == "softmin" else Semantics("lse", 1.0 / value)
        raise SpecError(f"unknown semantics {text!r}; use 'exact', 'softmin:BETA' or 'lse:TEMP'")

    def __str__(self) -> str:
        if self.kind == "exact":
            return "exact"
        if self.kind == "softmin":
            return f"softmin:{self.beta:g}"
        return f"lse:{1.0 / self.beta:g}"

    # --- monoid interface -------------------------------------------------------------------
    @property
    def size(self) -> int:
        """Number of arrays in one element."""
        return {"exact": 1, "lse": 2, "softmin": 3}[self.kind]

    def identity(self, shape=(), dtype=jnp.float32) -> tuple:
        inf = jnp.full(shape, _INF, dtype)
        zero = jnp.zeros(shape, dtype)
        return (inf,) + (zero,) * (self.size - 1)

    def lift(self, z) -> tuple:
        """Element holding the single value ``z`` (elementwise)."""
        if self.kind == "exact":
            return (z,)
        finite = jnp.isfinite(z)
        s = jnp.where(z == _INF, 0.0, 1.0).astype(z.dtype)
        if self.kind == "lse":
            return (z, s)
        return (z, s, jnp.where(finite, z, 0.0))

    def combine(self, a: tuple, b: tuple) -> tuple:
        """The element of the values of ``a`` and ``b`` together (elementwise).

        One exponential per call: the part holding the smaller minimum keeps its sums as they are, the
        other's are scaled by ``exp(-β |gap|)``. A gap between two equal minima (both infinite
        included) is 0, so no ``inf - inf`` reaches the arithmetic, nor a NaN the gradient.
        """
        if self.kind == "exact":
            return (jnp.minimum(a[0], b[0]),)
        a_min, b_min = a[0], b[0]
        a_first = a_min <= b_min
        gap = jnp.where(a_min == b_min, 0.0, a_min - b_min)
        scale = jnp.exp(-self.beta * jnp.abs(gap))
        sums = tuple(jnp.where(a_first, x + y * scale, x * scale + y) for x, y in zip(a[1:], b[1:]))
        return (jnp.where(a_first, a_min, b_min),) + sums

    def fold(self, elements) -> tuple:
        """The element of a sequence of same-shape elements, combined pairwise (elementwise work
        only: XLA runs a stack-then-reduce over a short trailing axis as a slow kernel of its own)."""
        return functools.reduce(self.combine, elements)

    def _factor(self, mi, m):
        # exp(-β (mi - m)) for finite m; 0 for an identity (+inf) part; arbitrary when m is -inf.
        finite_m = jnp.isfinite(m)
        diff = jnp.where(finite_m & jnp.isfinite(mi), mi - jnp.where(finite_m, m, 0.0), 0.0)
        return jnp.where(mi == _INF, 0.0, jnp.exp(-self.beta * diff))

    def reduce(self, z, valid=None, axis: int = -1) -> tuple:
        """Element of all values of ``z`` along ``axis`` where ``valid`` (default: all)."""
        if valid is not None:
            z = jnp.where(valid, z, _INF)
        m = jnp.min(z, axis=axis)
        if self.kind == "exact":
            return (m,)
        me = jnp.expand_dims(m, axis)
        f = self._factor(z, me)
        s = jnp.sum(f, axis=axis)
        if self.kind == "lse":
            return (m, s)
        return (m, s, jnp.sum(f * jnp.where(jnp.isfinite(z), z, 0.0), axis=axis))

    def lower(self, e: tuple):
        """The robustness value of an element."""
        m = e[0]
        if self.kind == "exact":
            return m
        finite = jnp.isfinite(m)
        s = jnp.where(finite & (e[1] > 0), e[1], 1.0)
        if self.kind == "lse":
            value = m - jnp.log(s) / self.beta
        else:
            value = e[2] / s
        return jnp.where(finite, value, m)

    # --- conveniences -----------------------------------------------------------------------
    def min(self, z, valid=None, axis: int = -1):
        """Semantic min of ``z`` along ``axis``."""
        return self.lower(self.reduce(z, valid, axis))

    def max(self, z, valid=None, axis: int = -1):
        """Semantic max of ``z`` along ``axis`` (mirror of :meth:`min`)."""
        return -self.min(-z, valid, axis)


EXACT = Semantics("exact")
