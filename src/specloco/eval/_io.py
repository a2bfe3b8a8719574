"""Small helpers shared by the eval modules: atomic file writes and JSON-safe floats."""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any


def atomic_write(path: str | os.PathLike, writer: Callable[[IO], Any], *, binary: bool = False) -> Path:
    """Write a file atomically: ``writer(fh)`` fills a temp file in the same folder, then os.replace.

    Args:
      path: destination; its parent folder is created if missing.
      writer: called with the open temp file handle.
      binary: open the temp file in binary mode.

    Returns:
      The destination path.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb" if binary else "w", **({} if binary else {"encoding": "utf-8", "newline": ""})) as fh:
            writer(fh)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` to ``path`` atomically (UTF-8)."""
    return atomic_write(path, lambda fh: fh.write(text))


def json_float(x: float | None) -> float | None:
    """Map NaN/inf to None so the JSON stays strict (RFC 8259 has no NaN)."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def float_or_nan(x: Any) -> float:
    """Inverse of :func:`json_float`: None becomes NaN."""
    return math.nan if x is None else float(x)
