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

from specloco._io import atomic_write_text, seal, seal_problem
from specloco.llm.errors import LLMError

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


class LLMCacheError(LLMError):
    """A cache entry that is truncated or damaged (exit 2); the message names its file and what to do."""

    def __init__(self, path: Path, problem: str):
        self.path = path
        super().__init__(f"LLM cache entry {path} {problem}; delete it to ask the model again (or, offline, "
                         f"restore the cache folder from where the answers were recorded)")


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
        """The stored record, or ``None`` when there is none.

        Raises:
          LLMCacheError: the entry is truncated, damaged (its ``self_sha256`` does not match; entries
            written before the hash was recorded load without the check) or not this key's.
        """
        path = self.path_for(key)
        try:
            with open(path, encoding="utf-8") as fh:
                record = json.load(fh)
        except FileNotFoundError:
            return None
        except (OSError, ValueError) as err:  # ValueError: bad JSON or bad UTF-8 (truncated, bit-flipped)
            raise LLMCacheError(path, f"cannot be read ({err})") from None
        if not isinstance(record, dict) or "response" not in record:
            raise LLMCacheError(path, "is not a cached response")
        if record.get("key") != key:
            raise LLMCacheError(path, f"holds the entry of key {str(record.get('key'))[:16]}…, not of {key[:16]}…")
        problem = seal_problem(record)
        if problem:
            raise LLMCacheError(path, problem)
        return record

    def put(self, key: str, record: dict[str, Any]) -> Path:
        """Store ``record`` (must be JSON-able) under ``key`` with its SHA-256 (``self_sha256``);
        returns the file written."""
        path = self.path_for(key)
        atomic_write_text(path, json.dumps(seal({**record, "key": key}), indent=1, ensure_ascii=False, default=str))
        return path

    def __contains__(self, key: str) -> bool:
        return self.get(key) is not None
