"""JSON-safe floats, shared by the eval modules."""

from __future__ import annotations

import math
from typing import Any


def json_float(x: float | None) -> float | None:
    """Map NaN/inf to None so the JSON stays strict (RFC 8259 has no NaN)."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def float_or_nan(x: Any) -> float:
    """Inverse of :func:`json_float`: None becomes NaN."""
    return math.nan if x is None else float(x)
