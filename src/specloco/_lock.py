"""One writer per output folder: the lock that ``specloco run``, ``train`` (``--resume`` too) and
``distill`` hold on their folder while they write it.

The lock is ``<folder>/.lock``, a small JSON file naming its holder (pid, host, start time, command),
locked with ``fcntl.flock(LOCK_EX | LOCK_NB)``. Why flock and not ``O_CREAT | O_EXCL``: the kernel
drops a flock when its process ends, however it ends (SIGKILL, the OOM killer, a pre-empted job), so a
dead writer can never keep a folder locked and a live one can never lose its lock to a guess about a
pid (``O_EXCL`` leaves the file behind after a hard kill, and telling a dead holder from a live one
would rest on ``kill(pid, 0)``, which is wrong after pid reuse and impossible across hosts). Linux
NFS clients implement flock with POSIX byte-range locks, which the server enforces across hosts.

* A second process on a locked folder is refused at once with :class:`RunLockedError` (exit 2),
  which names the holder.
* A lock file whose process is gone (the flock is free but the file still names a holder, because
  that process was killed before it could remove it) is *stale*: it is reported on stderr (and in
  :attr:`RunLock.stale`) and taken over.
* The lock is released (its file removed) on exit from the ``with`` block, on an exception and on
  Ctrl-C alike; a folder the lock created and that is still empty is removed too, so a command
  refused before it wrote anything leaves nothing behind.
* A process may take the lock of a folder it already holds (nested calls, e.g. a resume that
  trains); only the outermost release releases it.
* On a file system without flock support (``ENOLCK``, ``EOPNOTSUPP``), the holder named in the file
  decides: one on this host whose pid is alive, or one on another host (which cannot be checked),
  refuses; one on this host whose pid is gone is stale.

Part of the package's lowest layer (beside :mod:`specloco._io`): every stage may import it.
"""

from __future__ import annotations

import dataclasses
import errno
import fcntl
import json
import os
import socket
import sys
import threading
import time
from pathlib import Path
from typing import Any

from specloco._io import default_mode
from specloco.errors import SpeclocoError

LOCK_FILE = ".lock"
"""The lock file's name inside the locked folder (hidden: content hashes and listings skip it)."""

_NO_FLOCK = (errno.ENOLCK, errno.EOPNOTSUPP, errno.ENOSYS, errno.EINVAL)


@dataclasses.dataclass(frozen=True)
class Holder:
    """Who holds (or held) a lock: the process id, its host, when it took the lock, its command line."""

    pid: int | None
    host: str | None
    since: str | None
    command: str | None = None

    def describe(self) -> str:
        what = f"pid {self.pid} on host {self.host}, since {self.since}"
        return what + (f" ({self.command})" if self.command else "")

    def on_this_host(self) -> bool:
        return self.host == socket.gethostname()

    def alive(self) -> bool:
        """Whether the pid runs on this host (False for another host's pid: this cannot tell)."""
        if not self.on_this_host() or not isinstance(self.pid, int) or self.pid <= 0:
            return False
        try:
            os.kill(self.pid, 0)
        except ProcessLookupError:
            return False
        except PermissionError:  # another user's live process
            return True
        return True


class RunLockedError(SpeclocoError):
    """Another live process holds the folder's lock (exit 2); the message names it."""

    def __init__(self, folder: Path, holder: Holder | None):
        self.folder, self.holder = folder, holder
        who = holder.describe() if holder is not None else "another process (it has not written its details yet)"
        super().__init__(f"{folder} is in use by {who}: one process writes a run folder at a time; wait for it to "
                         f"finish, stop it, or choose another --out (lock file {folder / LOCK_FILE})")


def _holder_of(text: str) -> Holder | None:
    try:
        doc = json.loads(text)
    except ValueError:
        doc = None
    if not isinstance(doc, dict):
        return Holder(None, None, None, f"unreadable lock file content {text[:60]!r}") if text.strip() else None
    pid = doc.get("pid")
    return Holder(pid if isinstance(pid, int) else None, doc.get("host"), doc.get("since"), doc.get("command"))


def _read_fd(fd: int) -> str:
    chunks = []
    offset = 0
    while True:
        block = os.pread(fd, 65536, offset)
        if not block:
            return b"".join(chunks).decode("utf-8", "replace")
        chunks.append(block)
        offset += len(block)


def read_holder(folder: str | os.PathLike) -> Holder | None:
    """The holder named in ``folder``'s lock file (None: no lock file, or an empty one)."""
    try:
        return _holder_of((Path(folder) / LOCK_FILE).read_text(encoding="utf-8", errors="replace"))
    except FileNotFoundError:
        return None


_HELD: dict[str, RunLock] = {}
_HELD_GUARD = threading.Lock()


class RunLock:
    """The exclusive lock of one output folder; use as ``with RunLock(folder):`` (see the module docstring).

    Attributes:
      folder: the locked folder.
      stale: the holder of a stale lock this one took over, else None.
    """

    def __init__(self, folder: str | os.PathLike):
        self.folder = Path(folder)
        self.path = self.folder / LOCK_FILE
        self.stale: Holder | None = None
        self._fd: int | None = None
        self._depth = 0
        self._created = False
        self._outer: RunLock | None = None

    # -- taking it

    def acquire(self) -> RunLock:
        """Take the lock (creating the folder when missing).

        Raises:
          RunLockedError: a live process holds it.
        """
        key = os.path.realpath(self.folder)
        with _HELD_GUARD:
            held = _HELD.get(key)
            if held is not None:  # this process holds it already
                held._depth += 1
                self._outer = held
                return self
            self._created = not self.folder.exists()
            self.folder.mkdir(parents=True, exist_ok=True)
            try:
                self._fd = self._lock_file()
            except BaseException:
                self._remove_folder_if_created()
                raise
            self._depth = 1
            _HELD[key] = self
        return self

    def _lock_file(self) -> int:
        for _ in range(10):
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, default_mode())
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                holder = _holder_of(_read_fd(fd))
                os.close(fd)
                raise RunLockedError(self.folder, holder) from None
            except OSError as err:
                if err.errno not in _NO_FLOCK:
                    os.close(fd)
                    raise
                self._check_by_pid(fd)  # no flock here: the file's holder decides
            # a releasing holder removes the file: the one locked may be gone or replaced since it was opened
            try:
                same = os.path.samestat(os.stat(self.path), os.fstat(fd))
            except FileNotFoundError:
                same = False
            if not same:
                os.close(fd)
                continue
            previous = _holder_of(_read_fd(fd))
            if previous is not None and previous.pid != os.getpid():
                self.stale = previous
                print(f"warning: {self.path}: took over the stale lock of {previous.describe()}, "
                      f"which no longer holds it (it ended without releasing the folder: killed?)", file=sys.stderr)
            self._write_holder(fd)
            return fd
        raise RunLockedError(self.folder, read_holder(self.folder))  # the file kept changing: others are racing

    def _check_by_pid(self, fd: int) -> None:
        holder = _holder_of(_read_fd(fd))
        if holder is not None and holder.pid != os.getpid() and (holder.alive() or not holder.on_this_host()):
            os.close(fd)
            raise RunLockedError(self.folder, holder)

    def _write_holder(self, fd: int) -> None:
        doc: dict[str, Any] = {"pid": os.getpid(), "host": socket.gethostname(),
                               "since": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "command": " ".join(sys.argv)[:500]}
        data = (json.dumps(doc) + "\n").encode()
        os.ftruncate(fd, 0)
        os.pwrite(fd, data, 0)

    # -- releasing it

    def release(self) -> None:
        """Release the lock (only the outermost holder in this process really releases it)."""
        with _HELD_GUARD:
            if self._outer is not None:
                self._outer._depth -= 1
                self._outer = None
                return
            if self._fd is None:
                return
            self._depth -= 1
            if self._depth > 0:
                return
            _HELD.pop(os.path.realpath(self.folder), None)
            fd, self._fd = self._fd, None
            try:
                try:  # removed while still locked, so no one can lock the old file after it is released
                    if os.path.samestat(os.stat(self.path), os.fstat(fd)):
                        os.unlink(self.path)
                except FileNotFoundError:
                    pass
            finally:
                os.close(fd)
            self._remove_folder_if_created()

    def _remove_folder_if_created(self) -> None:
        if self._created:
            try:
                self.folder.rmdir()  # only when empty: a refused or failed command leaves nothing
            except OSError:
                pass

    def __enter__(self) -> RunLock:
        return self.acquire()

    def __exit__(self, *exc: Any) -> None:
        self.release()


def run_lock(folder: str | os.PathLike) -> RunLock:
    """``with run_lock(out):`` holds ``out``'s lock for the block (see :class:`RunLock`)."""
    return RunLock(folder)


__all__ = ["LOCK_FILE", "Holder", "RunLock", "RunLockedError", "read_holder", "run_lock"]
