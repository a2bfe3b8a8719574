"""The run manifest: every stage's inputs by content hash, its outputs, status and time.

``RUN/manifest.json`` maps a stage key (e.g. ``mg/fit/gpt55/H10``) to a record::

    {"inputs": <sha256 of the stage's input description>, "status": "running" | "done" | "failed" | "skipped",
     "outputs": {relative path: sha256}, "seconds": float, "reason": str | null, "finished": ISO time}

A stage is *up to date* when its record is ``done``, the hash of its current inputs equals the
recorded one, and every recorded output still exists with the recorded hash. The input description
of a stage holds its parameters and the content hashes of the files it reads (which are upstream
outputs), so a change anywhere upstream reaches every stage below it.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import os
import threading
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from specloco._io import atomic_write_text, seal, seal_problem, sha256_file, sha256_tree
from specloco.errors import SpeclocoError
from specloco.train.rundir import TB_DIR

FORMAT = "specloco-run-manifest/1"
_SKIP_NAMES = (TB_DIR,)  # TensorBoard events change on every write and are not results


def content_hash(path: str | os.PathLike) -> str | None:
    """sha256 of a file, or of a directory's files (relative names and contents, sorted); None if missing.

    Hidden files (temp files of atomic writes) and TensorBoard folders are left out.
    """
    p = Path(path)
    if p.is_file():
        return sha256_file(p)
    if not p.is_dir():
        return None
    return sha256_tree(p, skip_names=_SKIP_NAMES)


def hash_inputs(inputs: Mapping[str, Any]) -> str:
    """sha256 of a JSON-serialisable description (keys sorted)."""
    text = json.dumps(inputs, sort_keys=True, default=str, ensure_ascii=True)
    return hashlib.sha256(text.encode()).hexdigest()


class ManifestError(SpeclocoError):
    """``RUN/manifest.json`` is truncated or damaged (exit 2); the message names it and what to do."""

    def __init__(self, path: Path, problem: str):
        self.path = path
        super().__init__(f"{path} {problem}. It records which stages are done; to go on, move it away "
                         f"(e.g. mv {path} {path}.damaged) and run the same command again: every stage is then "
                         f"redone, training from scratch, and the manifest is written anew")


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


class Manifest:
    """The manifest of one run directory (loaded on creation, saved atomically on every change; safe to
    record from several threads, as the Runner does with a concurrent executor)."""

    def __init__(self, root: str | os.PathLike):
        self._lock = threading.RLock()
        self.root = Path(root)
        self.path = self.root / "manifest.json"
        self.stages: dict[str, dict[str, Any]] = {}
        if self.path.is_file():
            self.stages = self._read()

    def _read(self) -> dict[str, dict[str, Any]]:
        """The stages of the manifest on disk.

        Raises:
          ManifestError: it is truncated, damaged (its self_sha256 does not match) or not a manifest.
        """
        try:
            data = json.loads(self.path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as err:  # ValueError: bad JSON or bad UTF-8 (truncated, bit-flipped)
            raise ManifestError(self.path, f"cannot be read ({err})") from None
        if not (isinstance(data, dict) and data.get("format") == FORMAT and isinstance(data.get("stages"), dict)):
            raise ManifestError(self.path, f"is not a {FORMAT} manifest")
        problem = seal_problem(data)
        if problem:
            raise ManifestError(self.path, problem)
        return data["stages"]

    def get(self, key: str) -> dict[str, Any] | None:
        return self.stages.get(key)

    def up_to_date(self, key: str, inputs_hash: str) -> bool:
        rec = self.stages.get(key)
        if not rec or rec.get("status") != "done" or rec.get("inputs") != inputs_hash:
            return False
        for rel, h in (rec.get("outputs") or {}).items():
            if content_hash(self.root / rel) != h:
                return False
        return True

    def output_hashes(self, outputs) -> dict[str, str | None]:
        out = {}
        for p in outputs:
            p = Path(p)
            rel = os.path.relpath(p, self.root) if p.is_absolute() else str(p)
            out[rel.replace(os.sep, "/")] = content_hash(self.root / rel)
        return out

    def record(self, key: str, **fields: Any) -> None:
        with self._lock:
            rec = dict(self.stages.get(key) or {})
            rec.update(fields)
            rec["updated"] = _now()
            self.stages[key] = rec
            self.save()

    def save(self) -> None:
        with self._lock:
            self.root.mkdir(parents=True, exist_ok=True)
            text = json.dumps(seal({"format": FORMAT, "stages": self.stages}), indent=1, sort_keys=True)
            atomic_write_text(self.path, text + "\n")
