"""Small helpers shared by the eval modules: atomic file writes and JSON-safe floats."""

from __future__ import annotations

import math
from typing import Any

from specloco._io import atomic_write, atomic_write_text  # noqa: F401  (re-exported for eval modules)


def json_float(x: float | None) -> float | None:
    """Map NaN/inf to None so the JSON stays strict (RFC 8259 has no NaN)."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def float_or_nan(x: Any) -> float:
    """Inverse of :func:`json_float`: None becomes NaN."""
    return math.nan if x is None else float(x)
