"""Gait modes (walking-trot, trot, bound) and contact-pattern shares.

The gait-aware setting derives a mode from the commanded forward speed: ``|vx_cmd| <= 0.7`` is
walking_trot (0), ``0.7 < |vx_cmd| <= 1.7`` is trot (1), above is bound (2). With a hysteresis
``h > 0`` the previous mode is kept while ``|vx_cmd|`` stays within ``h`` of the threshold between
the two modes.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from specloco.env import EnvConfigError
from specloco.vocab import GAITS, REGIME_THRESHOLDS

WALKING_TROT, TROT, BOUND = 0, 1, 2


def mode_index(name: str) -> int:
    try:
        return GAITS.index(name)
    except ValueError:
        raise EnvConfigError(f"unknown gait mode {name!r}; valid: {', '.join(GAITS)}") from None


def gait_mode(
    vx_cmd: jax.Array,
    prev_mode: jax.Array | None = None,
    thresholds: tuple[float, float] = REGIME_THRESHOLDS,
    hysteresis: float = 0.0,
) -> jax.Array:
    """Gait-mode index (int32) of a commanded forward speed.

    Args:
      vx_cmd: () or (B,) commanded forward speed, m/s (its absolute value is used).
      prev_mode: previous mode (same shape), needed only when ``hysteresis > 0``.
      thresholds: (walk/trot, trot/bound) speed thresholds, m/s.
      hysteresis: half-width of the band around each threshold in which ``prev_mode`` is kept.

    Returns:
      int32 array of the input's shape with values 0 (walking_trot), 1 (trot), 2 (bound).
    """
    s = jnp.abs(vx_cmd)
    lo, hi = thresholds
    mode = jnp.where(s <= lo, WALKING_TROT, jnp.where(s <= hi, TROT, BOUND)).astype(jnp.int32)
    if hysteresis > 0.0 and prev_mode is not None:
        prev = jnp.asarray(prev_mode, jnp.int32)
        near_lo = (jnp.abs(s - lo) <= hysteresis) & (prev <= TROT) & (mode <= TROT)
        near_hi = (jnp.abs(s - hi) <= hysteresis) & (prev >= TROT) & (mode >= TROT)
        mode = jnp.where(near_lo | near_hi, prev, mode)
    return mode


def one_hot(mode: jax.Array) -> jax.Array:
    """(…,) mode index -> (…, 3) float one-hot."""
    return jax.nn.one_hot(mode, len(GAITS), dtype=jnp.float32)


# Contact patterns of a single step, FEET order (FL, FR, HL, HR).
PATTERNS: dict[str, tuple[tuple[int, int, int, int], ...]] = {
    "flight": ((0, 0, 0, 0),),
    "one_foot": ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)),
    "diagonal_pair": ((1, 0, 0, 1), (0, 1, 1, 0)),
    "front_pair": ((1, 1, 0, 0),),
    "hind_pair": ((0, 0, 1, 1),),
    "lateral_pair": ((1, 0, 1, 0), (0, 1, 0, 1)),
    "three_feet": ((1, 1, 1, 0), (1, 1, 0, 1), (1, 0, 1, 1), (0, 1, 1, 1)),
    "four_feet": ((1, 1, 1, 1),),
}


def pattern_shares(contacts: np.ndarray, mask: np.ndarray | None = None) -> dict[str, float]:
    """Share of steps per support pattern.

    Args:
      contacts: (..., 4) 0/1 contacts in FEET order, any leading shape.
      mask: optional (...) bool; only True steps count (e.g. alive steps).

    Returns:
      dict pattern name -> share in [0, 1] (the shares sum to 1; all 0 if no step counts).
    """
    c = np.asarray(contacts).reshape(-1, 4).round().astype(int)
    m = np.ones(len(c), bool) if mask is None else np.asarray(mask, bool).reshape(-1)
    c = c[m]
    total = max(len(c), 1)
    out = {}
    for name, pats in PATTERNS.items():
        hit = np.zeros(len(c), bool)
        for p in pats:
            hit |= np.all(c == np.array(p), axis=1)
        out[name] = float(hit.sum() / total)
    return out
