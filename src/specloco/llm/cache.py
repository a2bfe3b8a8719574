"""Content-addressed on-disk cache of chat completions.

A request is identified by the SHA-256 of its canonical JSON (model, messages, sampling parameters,
requested output format, sample index and :data:`CACHE_SCHEMA_VERSION`). One JSON file per entry,
``<dir>/<key[:2]>/<key>.json``, written atomically, so concurrent runs never see half a file and a
run can be replayed without any network access.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from specloco._io import atomic_write_text

#: Bump when the meaning of a cached record changes; old entries then simply stop matching.
CACHE_SCHEMA_VERSION = 1


def default_cache_dir() -> Path:
    """``$SPECLOCO_CACHE_DIR/llm`` if set, else ``$XDG_CACHE_HOME/specloco/llm`` (``~/.cache``)."""
    root = os.environ.get("SPECLOCO_CACHE_DIR")
    if root:
        return Path(root) / "llm"
    xdg = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(xdg) / "specloco" / "llm"


def canonical_json(obj: Any) -> str:
    """Deterministic JSON text (sorted keys, no whitespace, UTF-8 kept)."""
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), ensure_ascii=False, default=str)


def sha256_text(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def request_key(payload: dict[str, Any]) -> str:
    """The cache key of a request payload (any JSON-able dict)."""
    return sha256_text(canonical_json({"cache_schema": CACHE_SCHEMA_VERSION, **payload}))


class ResponseCache:
    """A folder of cached chat completions keyed by :func:`request_key`.

    Args:
        root: the cache folder; created on first write.
    """

    def __init__(self, root: str | os.PathLike[str] | None = None):
        self.root = Path(root) if root is not None else default_cache_dir()

    def path_for(self, key: str) -> Path:
        return self.root / key[:2] / f"{key}.json"

    def get(self, key: str) -> dict[str, Any] | None:
        """The stored record, or ``None`` when absent or unreadable (a corrupt entry is a miss)."""
        path = self.path_for(key)
        try:
            with open(path, encoding="utf-8") as fh:
                record = json.load(fh)
        except (OSError, ValueError):
            return None
        if not isinstance(record, dict) or record.get("key") != key or "response" not in record:
            return None
        return record

    def put(self, key: str, record: dict[str, Any]) -> Path:
        """Store ``record`` (must be JSON-able) under ``key``; returns the file written."""
        path = self.path_for(key)
        atomic_write_text(path, json.dumps({**record, "key": key}, indent=1, ensure_ascii=False, default=str))
        return path

    def __contains__(self, key: str) -> bool:
        return self.get(key) is not None
