"""One writer per run folder (issue 30 item 4): the lock of specloco._lock, held by a real second
process, a killed one (stale), and released on exceptions; the three commands that take it refuse a
folder another process holds with exit 2 and the holder's pid."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from specloco._lock import LOCK_FILE, RunLock, RunLockedError, read_holder, run_lock
from specloco.errors import SpeclocoError

_HOLD = ("import sys, time\n"
         "from specloco._lock import RunLock\n"
         "RunLock(sys.argv[1]).acquire()\n"
         "print('locked', flush=True)\n"
         "time.sleep(120)\n")


@pytest.fixture
def holder(tmp_path):
    """A live second process holding ``tmp_path / 'run'``'s lock: (folder, process)."""
    folder = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-c", _HOLD, str(folder)], stdout=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == "locked"
        yield folder, proc
    finally:
        proc.kill()
        proc.wait()
        proc.stdout.close()


def test_a_second_process_is_refused_with_the_holders_pid_host_and_time(holder):
    folder, proc = holder
    with pytest.raises(RunLockedError) as err:
        RunLock(folder).acquire()
    assert isinstance(err.value, SpeclocoError) and err.value.exit_code == 2
    msg = str(err.value)
    assert f"pid {proc.pid}" in msg and socket.gethostname() in msg and str(folder) in msg
    assert err.value.holder.pid == proc.pid and err.value.holder.since
    assert read_holder(folder).pid == proc.pid
    assert (folder / LOCK_FILE).is_file()  # the refused process leaves the holder's lock alone


def test_a_killed_holders_lock_is_stale_reported_and_taken_over(holder, capsys):
    folder, proc = holder
    proc.send_signal(signal.SIGKILL)  # no cleanup ran: the lock file still names it
    proc.wait()
    assert read_holder(folder).pid == proc.pid
    with RunLock(folder) as lock:
        assert lock.stale is not None and lock.stale.pid == proc.pid
        assert read_holder(folder).pid == os.getpid()
    err = capsys.readouterr().err
    assert "stale lock" in err and f"pid {proc.pid}" in err and str(folder) in err
    assert not (folder / LOCK_FILE).exists()


def test_the_lock_is_released_after_an_exception_and_ctrl_c(tmp_path):
    folder = tmp_path / "run"
    folder.mkdir()
    for exc in (ValueError("boom"), KeyboardInterrupt()):
        with pytest.raises(type(exc)):
            with run_lock(folder):
                assert read_holder(folder).pid == os.getpid()
                raise exc
        assert not (folder / LOCK_FILE).exists()
    # and another process can take it now
    out = subprocess.run([sys.executable, "-c", _HOLD.replace("time.sleep(120)", ""), str(folder)],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.strip() == "locked", out.stderr
    assert "stale" not in out.stderr


def test_nested_locks_in_one_process_and_a_created_folder_left_empty_is_removed(tmp_path):
    folder = tmp_path / "new" / "run"
    with run_lock(folder):
        with run_lock(folder):  # e.g. a resume that trains: the same process, the same folder
            pass
        assert read_holder(folder).pid == os.getpid()  # the outer one still holds it
    assert not folder.exists()  # created by the lock, nothing written: nothing left behind
    folder.mkdir(parents=True)
    with run_lock(folder):
        (folder / "x").write_text("1")
    assert sorted(p.name for p in folder.iterdir()) == ["x"]


def test_a_lock_file_that_is_not_json_is_still_a_stale_lock(tmp_path, capsys):
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / LOCK_FILE).write_text("\x00garbage")
    with run_lock(folder) as lock:
        assert lock.stale is not None
    assert "stale lock" in capsys.readouterr().err


def test_without_flock_a_live_pid_on_this_host_refuses_and_a_dead_one_is_stale(tmp_path, monkeypatch):
    import errno
    import fcntl

    def no_flock(fd, op):
        raise OSError(errno.ENOLCK, "No locks available")

    monkeypatch.setattr(fcntl, "flock", no_flock)
    folder = tmp_path / "run"
    folder.mkdir()
    parent = os.getppid()  # alive, and not this process
    (folder / LOCK_FILE).write_text(json.dumps({"pid": parent, "host": socket.gethostname(), "since": "t"}))
    with pytest.raises(RunLockedError, match=f"pid {parent}"):
        RunLock(folder).acquire()
    (folder / LOCK_FILE).write_text(json.dumps({"pid": parent, "host": "another-host", "since": "t"}))
    with pytest.raises(RunLockedError, match="another-host"):
        RunLock(folder).acquire()
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    (folder / LOCK_FILE).write_text(json.dumps({"pid": dead.pid, "host": socket.gethostname(), "since": "t"}))
    with run_lock(folder) as lock:
        assert lock.stale.pid == dead.pid


@pytest.mark.parametrize("argv", [
    ["train", "--reward", "heuristic", "--preset", "smoke", "--out", "{out}"],
    ["train", "--resume", "{out}"],
    ["distill", "--expert", "scripted", "--out", "{out}"],
    ["run", "--preset", "smoke", "--setting", "mg", "--methods", "heuristic", "--out", "{out}"],
], ids=["train", "train-resume", "distill", "run"])
def test_each_writing_command_refuses_a_folder_in_use_with_exit_2(holder, argv, capsys):
    from specloco.cli import main

    folder, proc = holder
    if argv[1] == "--resume":  # a run to resume: a config and a state (the lock is taken before they are read)
        (folder / "config.yaml").write_text("train: {}\n")
        (folder / "run.json").write_text("{}\n")
    before = sorted(p.name for p in folder.iterdir())
    code = main([a.format(out=folder) for a in argv])
    err = capsys.readouterr().err
    assert code == 2, err
    assert f"pid {proc.pid}" in err and "in use by" in err and "Traceback" not in err
    assert sorted(p.name for p in folder.iterdir()) == before  # nothing written beside the holder


def test_train_releases_the_lock_when_it_refuses_a_folder_that_holds_a_run(tmp_path):
    from specloco.train import RunDirError, preset, train

    run = tmp_path / "run"
    run.mkdir()
    (run / "run.json").write_text("{}\n")
    with pytest.raises(RunDirError, match="already holds a run"):
        train(preset("smoke"), run, env_factory=lambda *a: None, progress=False)
    assert not (run / LOCK_FILE).exists()
    with run_lock(run) as lock:
        assert lock.stale is None
