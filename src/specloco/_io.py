"""File helpers shared by every stage: atomic writes and the one file hash.

Writes go to a temp file in the target folder, then ``os.replace``: readers never see a half-written
dataset, checkpoint, spec set or report, and a crash leaves the old file (or none) in place. Files get
the usual permissions (0666 minus the umask), not mkstemp's 0600.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

from specloco.errors import SpeclocoError


def default_mode(directory: bool = False) -> int:
    """0o666 minus the process umask (what ``open(path, "w")`` would give); 0o777 minus it for a
    ``directory`` (what ``mkdir`` would give)."""
    umask = os.umask(0)
    os.umask(umask)
    return (0o777 if directory else 0o666) & ~umask


DISK_FULL = (errno.ENOSPC, errno.EDQUOT, errno.EFBIG)
"""The errnos of a write that found no room: a full disk, a spent quota, a file-size limit."""

_DISK_FULL_TEXT = ("No space left on device", "Disk quota exceeded", "File too large")


class DiskFullError(SpeclocoError):
    """A write found no room (full disk, quota, file-size limit): exit 2, one line naming the file.
    The file written atomically is unchanged (its previous complete version, or none) and no temp file
    is left."""

    def __init__(self, path: str | os.PathLike, err: BaseException):
        self.path = Path(path)
        why = getattr(err, "strerror", None) or next((t for t in _DISK_FULL_TEXT if t in str(err)), str(err))
        super().__init__(f"cannot write {path}: {why}; the previous complete version (if any) is unchanged. "
                         f"Free some space and run the same command again")


def is_disk_full(err: BaseException) -> bool:
    """Whether ``err`` says a write found no room: an OSError with a :data:`DISK_FULL` errno, or an
    error of a library that writes on its own (orbax's tensorstore) whose message says so."""
    if isinstance(err, DiskFullError):
        return True
    if isinstance(err, OSError) and err.errno in DISK_FULL:
        return True
    return any(t in str(err) for t in _DISK_FULL_TEXT)


FAULT_HOOK_ENV = "SPECLOCO_TEST_FAULT_PAUSE"
"""Test-only (the fault-injection suite, tests/faults/): ``<match>:<n>`` makes the n-th atomic write
(1-based, counted in this process) whose target path contains ``<match>`` stop just before its rename:
the temp file (or folder) is complete, the target still holds its old version (or is missing). It then
writes the marker file ``.<name>.fault-paused`` next to the target, holding the temp path, and sleeps
until killed. Unset (always, outside tests), nothing of it runs."""

FAULT_MARKER_SUFFIX = ".fault-paused"


class _FaultPause:
    def __init__(self, spec: str):
        match, _, n = spec.rpartition(":")
        if not match or not n.isdigit() or int(n) < 1:
            raise ValueError(f"{FAULT_HOOK_ENV}={spec!r}: expected <match>:<n> with n >= 1")
        self.match, self.n, self.seen = match, int(n), 0

    def __call__(self, target: Path, tmp: str | os.PathLike) -> None:
        if self.match not in target.as_posix():
            return
        self.seen += 1
        if self.seen != self.n:
            return
        marker = target.parent / f".{target.name}{FAULT_MARKER_SUFFIX}"
        part = marker.with_name(marker.name + ".part")  # renamed when whole: the test never reads half of it
        part.write_text(f"{os.fspath(tmp)}\n", encoding="utf-8")
        os.replace(part, marker)
        while True:  # until the test's SIGKILL
            time.sleep(3600)


_fault_pause = _FaultPause(os.environ[FAULT_HOOK_ENV]) if os.environ.get(FAULT_HOOK_ENV) else None


def fault_point(target: str | os.PathLike, tmp: str | os.PathLike) -> None:
    """The fault-injection suite's pause point (see :data:`FAULT_HOOK_ENV`), for a writer that renames a
    complete temp file or folder ``tmp`` onto ``target`` itself: call it just before the rename."""
    if _fault_pause is not None:
        _fault_pause(Path(target), tmp)


def atomic_write(path: str | os.PathLike, writer: Callable[[IO[Any]], Any], *, binary: bool = False) -> Path:
    """Write ``path`` atomically; ``writer`` receives the open temp file (its parent is created).

    Raises:
      DiskFullError: no room for it (the temp file is removed, ``path`` keeps its old content).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as err:
        if is_disk_full(err):
            raise DiskFullError(path, err) from None
        raise
    try:
        os.fchmod(fd, default_mode())
        with os.fdopen(fd, "wb" if binary else "w", **({} if binary else {"encoding": "utf-8", "newline": ""})) as fh:
            writer(fh)
        if _fault_pause is not None:
            _fault_pause(path, tmp)
        os.replace(tmp, path)
    except BaseException as err:
        if os.path.exists(tmp):
            os.unlink(tmp)
        if isinstance(err, OSError) and is_disk_full(err):
            raise DiskFullError(path, err) from None
        raise
    return path


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    return atomic_write(path, lambda fh: fh.write(text))


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically."""
    return atomic_write(path, lambda fh: fh.write(data), binary=True)


def sha256_file(path: str | os.PathLike) -> str:
    """Hex SHA-256 of a file's bytes (read in 1 MiB blocks, so large files are not held in memory)."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def sha256_tree(folder: str | os.PathLike, *, skip_names: tuple[str, ...] = ()) -> str:
    """Hex SHA-256 of a folder's files: their relative names and contents, sorted. Hidden files and
    folders (temp files of atomic writes) and those named in ``skip_names`` are left out."""
    root = Path(folder)
    h = hashlib.sha256()
    for f in sorted(q for q in root.rglob("*") if q.is_file()):
        rel = f.relative_to(root)
        if any(part.startswith(".") or part in skip_names for part in rel.parts):
            continue
        h.update(str(rel).replace(os.sep, "/").encode())
        h.update(b"\0")
        h.update(sha256_file(f).encode())
    return h.hexdigest()


SEAL = "self_sha256"
"""The key of a JSON document's own content hash (:func:`seal`)."""


def _canonical(doc: dict[str, Any]) -> str:
    return json.dumps({k: v for k, v in doc.items() if k != SEAL}, sort_keys=True, separators=(",", ":"),
                      ensure_ascii=False, default=str)


def seal(doc: dict[str, Any]) -> dict[str, Any]:
    """``doc`` (JSON-able) with :data:`SEAL` set to the SHA-256 of its other keys' canonical JSON, for
    formats with no checksum of their own: a truncated file does not parse, an edited or bit-flipped
    one that still parses fails :func:`seal_problem`."""
    plain = json.loads(json.dumps(doc, default=str))
    return {**plain, SEAL: hashlib.sha256(_canonical(plain).encode("utf-8")).hexdigest()}


def seal_problem(doc: Any) -> str | None:
    """Why a document read back does not match its :data:`SEAL` (None: it matches, or it has none: a
    file written before seals existed still loads)."""
    if not isinstance(doc, dict) or SEAL not in doc:
        return None
    if doc[SEAL] != hashlib.sha256(_canonical(doc).encode("utf-8")).hexdigest():
        return "its content does not match its self_sha256 (changed or damaged after it was written)"
    return None
