"""A full disk (issue 30 item 3): a write that finds no room fails with one line naming the file
(DiskFullError, exit 2), the previous complete version intact and no temp file left. Real failed
writes: a subprocess with a file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored, so write() fails with
EFBIG), and ENOSPC raised by the low-level write inside the atomic-write helper."""

from __future__ import annotations

import errno
import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from specloco._io import DiskFullError, atomic_write_bytes, atomic_write_text

_LIMITED = textwrap.dedent("""\
    import resource, signal, sys
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write() then fails with EFBIG instead of killing us
    def limit(n):
        resource.setrlimit(resource.RLIMIT_FSIZE, (n, resource.getrlimit(resource.RLIMIT_FSIZE)[1]))
    """)


def _run_limited(code: str, *args: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "JAX_COMPILATION_CACHE_DIR"}
    env.update(JAX_PLATFORMS="cpu", PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-c", _LIMITED + textwrap.dedent(code), *args], capture_output=True,
                          text=True, timeout=180, env=env)


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.rglob("*") if p.name.startswith(".") or p.name.endswith(".tmp"))


def test_a_file_size_limit_leaves_the_old_file_and_no_temp_file(tmp_path):
    target = tmp_path / "out" / "state.json"
    target.parent.mkdir()
    target.write_text('{"old": true}\n')
    out = _run_limited("""
        from specloco._io import DiskFullError, atomic_write_text
        limit(1000)
        try:
            atomic_write_text(sys.argv[1], "x" * 100_000)
        except DiskFullError as err:
            print(err)
            sys.exit(3)
        """, str(target))
    assert out.returncode == 3, out.stderr
    assert str(target) in out.stdout and "File too large" in out.stdout and len(out.stdout.strip().splitlines()) == 1
    assert target.read_text() == '{"old": true}\n'
    assert _leftovers(target.parent) == []


def test_enospc_in_the_low_level_write_removes_the_temp_file(tmp_path, monkeypatch):
    target = tmp_path / "policy.msgpack"
    target.write_bytes(b"old complete version")
    real_write = os.write
    calls = []

    class Full:  # the temp file object: its write() is where the kernel says ENOSPC
        def __init__(self, fh):
            self.fh = fh

        def write(self, data):
            calls.append(len(data))
            self.fh.write(data[:3])
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

        def __getattr__(self, name):
            return getattr(self.fh, name)

    import specloco._io as io_mod

    real_fdopen = io_mod.os.fdopen
    monkeypatch.setattr(io_mod.os, "fdopen", lambda *a, **k: _Ctx(Full(real_fdopen(*a, **k))))
    with pytest.raises(DiskFullError) as err:
        atomic_write_bytes(target, b"new" * 1000)
    assert calls and os.write is real_write
    msg = str(err.value)
    assert str(target) in msg and "No space left on device" in msg and "\n" not in msg
    assert target.read_bytes() == b"old complete version"
    assert _leftovers(tmp_path) == []
    with pytest.raises(DiskFullError):
        atomic_write_text(tmp_path / "new.txt", "text")  # none before: none after
    assert sorted(p.name for p in tmp_path.iterdir()) == ["policy.msgpack"]


class _Ctx:
    def __init__(self, obj):
        self.obj = obj

    def __enter__(self):
        return self.obj

    def __exit__(self, *exc):
        self.obj.fh.close()

    def __getattr__(self, name):
        return getattr(self.obj, name)


def test_a_checkpoint_save_without_room_keeps_the_earlier_ones_and_leaves_no_partial_folder(tmp_path):
    run = tmp_path / "run"
    out = _run_limited("""
        import numpy as np, jax.numpy as jnp
        from brax.training.acme import running_statistics, specs
        from specloco._io import DiskFullError
        from specloco.train.checkpoints import save_checkpoint, save_policy_file
        norm = running_statistics.init_state(specs.Array((4,), jnp.float32))
        w = np.random.default_rng(0).normal(size=(64, 64)).astype(np.float32)  # incompressible
        params = (norm, {"params": {"w": w}}, {"params": {"v": np.zeros((4,), np.float32)}})
        ck = save_checkpoint(sys.argv[1], 100, params, {"segment": 0})
        save_policy_file(sys.argv[1] + "/policy.msgpack", params, ck.meta)
        limit(4000)  # the 64x64 float32 weights need 16 kB
        for name, write in (("checkpoint", lambda: save_checkpoint(sys.argv[1], 200, params, {"segment": 0})),
                            ("policy", lambda: save_policy_file(sys.argv[1] + "/policy.msgpack", params, ck.meta))):
            try:
                write()
                print(name, "written")
            except DiskFullError as err:
                print(name, "refused:", err)
        """, str(run))
    assert out.returncode == 0, out.stderr
    lines = [line for line in out.stdout.splitlines() if line.startswith(("checkpoint", "policy"))]
    assert lines[0].startswith("checkpoint refused: cannot write ") and "000000000200" in lines[0], out.stdout
    assert lines[1].startswith("policy refused: cannot write ") and "policy.msgpack" in lines[1]
    from specloco.train.checkpoints import list_checkpoints, load_checkpoint_params, read_policy_file

    assert [c.step for c in list_checkpoints(run)] == [100]
    assert len(load_checkpoint_params(list_checkpoints(run)[0])) == 3  # intact
    assert read_policy_file(run / "policy.msgpack")[0]["step"] == 100  # the old policy file, whole
    assert _leftovers(run) == []


def test_the_cli_says_a_full_disk_in_one_line_and_exits_2(tmp_path):
    trace = tmp_path / "trace.csv"
    trace.write_text("vx\n" + "".join(f"{i / 100}\n" for i in range(2000)))
    target = tmp_path / "rob.csv"
    target.write_text("old\n")
    out = _run_limited("""
        from specloco.cli import main
        limit(4000)
        sys.exit(main(["stl", "robustness", "--formula", "vx >= 0.5", "--trace", sys.argv[1], "--out", sys.argv[2]]))
        """, str(trace), str(target))
    assert out.returncode == 2, out.stderr
    err = [line for line in out.stderr.splitlines() if line.startswith("error:")]
    assert len(err) == 1 and str(target) in err[0] and "File too large" in err[0], out.stderr
    assert "Traceback" not in out.stderr
    assert target.read_text() == "old\n"
    assert _leftovers(tmp_path) == []
    json.dumps(err)  # plain text
