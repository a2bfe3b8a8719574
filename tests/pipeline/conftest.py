"""A real two-node Ray cluster on this machine's loopback interface, for the ``--backend ray`` tests.

:class:`LoopbackRayCluster` starts ``ray start --head --block`` (the head node: GCS and a raylet, one
CPU) and ``ray start --address HEAD --block`` (a worker node: its own raylet, one CPU) as child
processes of the test, each node on its own loopback address, and stops exactly those processes.
The :func:`ray_cluster` fixture is one such cluster for the whole session (the Ray tests are in the
slow suite and share it: starting one takes tens of seconds on 2 cores).

Why 127.0.0.2 and 127.0.0.3, not 127.0.0.1: Ray replaces ``127.0.0.1`` and ``localhost`` with the
machine's outward address wherever it reads an address (``resolve_ip_for_localhost``: in ``ray start
--node-ip-address`` and in ``ray.init(address=...)``). A node started with ``_node_ip_address=127.0.0.1``
listens on 127.0.0.1 while a driver given ``127.0.0.1:PORT`` dials ``<outward address>:PORT``: here
``ray.init`` logged "Failed to connect to GCS at address 192.0.2.2:PORT" for 20 attempts of ~41 s and
raised ConnectionError after 820 s. Linux routes all of 127.0.0.0/8 to the loopback interface and Ray
leaves those addresses alone, so nothing here is reachable from outside.

Every process of the cluster, the drivers included, runs with ``RAY_AUTH_MODE=disabled``: Ray 2.60
turns token authentication on by default for a head started here but not for a node or driver
joining it by address, and a cluster whose processes disagree rejects the joiners
(``AuthenticationError: InvalidAuthToken``).
"""

from __future__ import annotations

import contextlib
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

HEAD_IP, WORKER_IP = "127.0.0.2", "127.0.0.3"
RAY_ENV = {"RAY_AUTH_MODE": "disabled", "RAY_USAGE_STATS_ENABLED": "0"}

# ``ray start`` in this interpreter; PR_SET_PDEATHSIG ties each node to the test process, so a test run
# that dies without its teardown (SIGKILL) leaves no Ray node behind.
_RAY_START = ("import ctypes, os, signal, sys\n"
              "try:\n"
              "    ctypes.CDLL('libc.so.6').prctl(1, int(signal.SIGTERM))\n"
              "except (OSError, AttributeError):\n"
              "    pass\n"
              "if os.getppid() == 1:\n"
              "    sys.exit(1)\n"
              "from ray.scripts.scripts import main\n"
              "sys.argv[0] = 'ray'\n"
              "sys.exit(main())\n")


def _free_port(host: str) -> int:
    with socket.socket() as s:
        s.bind((host, 0))
        return s.getsockname()[1]


def _loopback_usable() -> bool:
    try:
        for ip in (HEAD_IP, WORKER_IP):
            _free_port(ip)
    except OSError:
        return False
    return True


class LoopbackRayCluster:
    """A head node on :data:`HEAD_IP` and a worker node on :data:`WORKER_IP`, one CPU each.

    Attributes:
      address: ``host:port`` of the head's GCS (what ``--address`` takes).
      head_id, worker_id: the Ray node ids (the current worker node's; :meth:`add_worker` replaces it).
      worker: the worker node's ``ray start --block`` process; SIGKILL on it takes the whole node down
        (its raylet and Ray workers die with it).
    """

    def __init__(self, cpus_per_node: int = 1, env: dict[str, str] | None = None):
        self.cpus = cpus_per_node
        # short: Ray's Unix sockets live under it, and a socket path is limited to 107 bytes
        self.temp_dir = Path(tempfile.mkdtemp(prefix="ray-"))
        self.env = {**os.environ, **RAY_ENV, **(env or {})}
        self.port = _free_port(HEAD_IP)
        self.address = f"{HEAD_IP}:{self.port}"
        self.head: subprocess.Popen | None = None
        self.worker: subprocess.Popen | None = None
        self.head_id = self.worker_id = None
        self._stopped: list[subprocess.Popen] = []

    def _start(self, name: str, args: list[str]) -> subprocess.Popen:
        log = open(self.temp_dir / f"{name}.out", "ab")
        try:
            return subprocess.Popen([sys.executable, "-c", _RAY_START, "start", "--block", *args],
                                    stdout=log, stderr=subprocess.STDOUT, env=self.env, start_new_session=True)
        finally:
            log.close()

    def start(self, timeout: float = 120) -> LoopbackRayCluster:
        """Start the head, then the worker node; returns once both are alive, with this process
        connected to the cluster (:meth:`disconnect`)."""
        self.head = self._start("head", [
            "--head", f"--node-ip-address={HEAD_IP}", f"--port={self.port}", f"--temp-dir={self.temp_dir}",
            f"--num-cpus={self.cpus}", "--num-gpus=0", "--include-dashboard=false", "--disable-usage-stats",
            f"--ray-client-server-port={_free_port(HEAD_IP)}", f"--dashboard-agent-listen-port={_free_port(HEAD_IP)}",
            f"--metrics-export-port={_free_port(HEAD_IP)}"])
        deadline = time.monotonic() + timeout
        while True:  # the worker node can join once the GCS listens
            self._check_alive(self.head, "head")
            with contextlib.suppress(OSError):
                socket.create_connection((HEAD_IP, self.port), timeout=1).close()
                break
            if time.monotonic() > deadline:
                raise TimeoutError(f"the Ray head did not listen on {self.address}: {self.log('head')}")
            time.sleep(0.2)
        self.add_worker(timeout)
        self.head_id = next(n["NodeID"] for n in self.nodes() if n["NodeManagerAddress"] == HEAD_IP)
        return self

    def add_worker(self, timeout: float = 120) -> str:
        """Start a (new) worker node and wait until it is alive; returns its node id."""
        before = {n["NodeID"] for n in self.nodes()} if self.head_id else set()
        self.worker = self._start("worker", [
            f"--address={self.address}", f"--node-ip-address={WORKER_IP}", f"--num-cpus={self.cpus}", "--num-gpus=0",
            f"--dashboard-agent-listen-port={_free_port(WORKER_IP)}", f"--metrics-export-port={_free_port(WORKER_IP)}"])
        deadline = time.monotonic() + timeout
        while True:
            self._check_alive(self.head, "head")
            self._check_alive(self.worker, "worker")
            alive = {n["NodeManagerAddress"]: n["NodeID"] for n in self.nodes()
                     if n["Alive"] and n["NodeID"] not in before}
            if WORKER_IP in alive and (self.head_id or HEAD_IP in alive):
                self.worker_id = alive[WORKER_IP]
                return self.worker_id
            if time.monotonic() > deadline:
                raise TimeoutError(f"the Ray worker node did not join {self.address}: {self.log('worker')}")
            time.sleep(0.3)

    def kill_worker(self) -> None:
        """SIGKILL the worker node (no graceful shutdown: a machine lost mid-grid)."""
        if self.worker is None:
            return
        if self.worker.poll() is None:
            self.worker.send_signal(signal.SIGKILL)
            self.worker.wait(30)
        self._stopped.append(self.worker)

    def wait_dead(self, node_id: str, timeout: float = 60) -> None:
        """Wait until the GCS has declared ``node_id`` dead (its health checks failed)."""
        deadline = time.monotonic() + timeout
        while any(n["NodeID"] == node_id and n["Alive"] for n in self.nodes()):
            if time.monotonic() > deadline:
                raise TimeoutError(f"the GCS still lists node {node_id} as alive after {timeout} s")
            time.sleep(0.5)

    def nodes(self) -> list[dict]:
        """``ray.nodes()``, through this process's Ray connection (made here if there is none)."""
        import ray

        if not ray.is_initialized():
            ray.init(address=self.address, log_to_driver=False, logging_level="ERROR")
        return ray.nodes()

    def _task_logs(self) -> list[Path]:
        return sorted((self.temp_dir / "session_latest" / "logs").glob("worker-*.out"))

    def log_mark(self) -> dict[str, int]:
        """Where the Ray workers' task logs end now: :meth:`task_nodes` given it reads only what comes
        after (the tasks of a later run on a cluster that earlier tests used too)."""
        return {p.name: p.stat().st_size for p in self._task_logs()}

    def task_nodes(self, since: dict[str, int] | None = None) -> dict[str, set[str]]:
        """The address of the node(s) that ran each Ray task, by task name, read from the session logs
        both nodes write under :attr:`temp_dir`: each Ray worker's ``python-core-worker-<id>_<pid>.log``
        names its node's address, and its ``worker-<id>-<job>-<pid>.out`` has a ``:task_name:<name>``
        line for each task it started (a Ray 2.60 log format: the state API needs the dashboard).
        ``since``: a :meth:`log_mark`; only the tasks logged after it."""
        logs = self.temp_dir / "session_latest" / "logs"
        node = {}
        for core in logs.glob("python-core-worker-*.log"):
            m = re.search(r"Initializing worker at address: ([0-9.]+):", core.read_text(errors="replace"))
            if m:
                node[core.name[len("python-core-worker-"):].rsplit("_", 1)[0]] = m.group(1)
        found: dict[str, set[str]] = {}
        for out in self._task_logs():
            ip = node.get(out.name.split("-")[1])
            with open(out, "rb") as fh:
                fh.seek((since or {}).get(out.name, 0))
                text = fh.read().decode(errors="replace")
            for line in text.splitlines():
                if ip and line.startswith(":task_name:"):
                    found.setdefault(line[len(":task_name:"):], set()).add(ip)
        return found

    def disconnect(self) -> None:
        """Close this process's Ray connection (a run under test then makes its own from ``address``)."""
        import ray

        if ray.is_initialized():
            ray.shutdown()

    def log(self, name: str) -> str:
        p = self.temp_dir / f"{name}.out"
        return p.read_text(errors="replace")[-3000:] if p.exists() else "(no output)"

    def _check_alive(self, proc: subprocess.Popen | None, name: str) -> None:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"the Ray {name} node exited ({proc.returncode}): {self.log(name)}")

    def stop(self) -> None:
        """SIGTERM the node processes this cluster started (``ray start --block`` then stops its own
        raylet, GCS and Ray workers), SIGKILL what is left after 30 s; remove the temp dir."""
        self.disconnect()
        procs = [p for p in (self.worker, self.head) if p is not None]
        for p in procs:
            if p.poll() is None:
                p.terminate()
        for p in procs + self._stopped:
            try:
                p.wait(30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(10)
        shutil.rmtree(self.temp_dir, ignore_errors=True)


@contextlib.contextmanager
def loopback_ray_cluster(env: dict[str, str] | None = None):
    """A started :class:`LoopbackRayCluster` (``env``: more environment for its processes, e.g. Ray
    settings); this process's environment has :data:`RAY_ENV` meanwhile (a driver must use the
    cluster's auth mode). Stopped on exit."""
    saved = {k: os.environ.get(k) for k in RAY_ENV}
    os.environ.update(RAY_ENV)
    cluster = LoopbackRayCluster(env=env)
    try:
        yield cluster.start()
    finally:
        cluster.stop()
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


HEALTH_CHECK = {"RAY_health_check_initial_delay_ms": "0", "RAY_health_check_period_ms": "1000",
                "RAY_health_check_timeout_ms": "5000", "RAY_health_check_failure_threshold": "3"}
"""The shared cluster's health checks: a SIGKILLed node is declared dead after 3 missed checks 1 s
apart, not after Ray's default 5 checks 3 s apart (a run that follows then schedules on the live node
only); each check may take 5 s, so that a machine loaded by compiling children does not lose a live
node."""


def _skip_without_a_cluster() -> None:
    pytest.importorskip("ray")
    if not sys.platform.startswith("linux") or not _loopback_usable():
        pytest.skip(f"needs the loopback addresses {HEAD_IP} and {WORKER_IP} (Linux)")


@pytest.fixture(scope="session")
def _session_ray_cluster():
    """The session's :func:`loopback_ray_cluster`, or a skip where Ray or the loopback addresses are
    missing."""
    _skip_without_a_cluster()
    with loopback_ray_cluster(env=HEALTH_CHECK) as cluster:
        yield cluster


@pytest.fixture
def ray_cluster(_session_ray_cluster):
    """One two-node cluster (:data:`HEALTH_CHECK`) for every Ray test of the session (``make test-slow``
    starts it once): each test gets it with a live worker node, started anew (and the killed one
    declared dead) where an earlier test killed it, and this process connected to it."""
    cluster = _session_ray_cluster
    if cluster.worker is None or cluster.worker.poll() is not None:
        lost = cluster.worker_id
        if cluster.worker is not None:
            cluster._stopped.append(cluster.worker)
        cluster.add_worker()
        if lost is not None:
            cluster.wait_dead(lost)
    cluster.nodes()  # connects
    return cluster
