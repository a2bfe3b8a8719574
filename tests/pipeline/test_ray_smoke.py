"""``specloco run --backend ray`` with the real stages, smoke preset, on a two-node Ray cluster started
here on loopback addresses (``conftest.py``), against ``specloco run`` with the local backend (slow).

A tiny grid: setting mg, methods gpt55 and qwen, 2 training seeds each, the smallest training budget
(one PPO batch, 1280 env steps, 8 envs) and evaluation (1 speed, 1 rollout, 60 steps). The worker
node is SIGKILLed as soon as a training starts on it; the same command is then run again with a new
worker node and must redo only that seed and what reads it.

Compilation dominates: about 3 minutes per backend on a 2-core CPU once the persistent compilation
cache holds these programs (the local run fills it, the Ray run's training children read it), ~8
minutes for the test; more with a cold cache.

Compared: every file of the two run folders, with the run folder's path replaced. Equal as they are:
the expert data, the spec sets but for their fit/filter ``date``, the training configs, the
evaluations (metrics, traces), the report's tables and evaluation plots, report.md. Equal once
wall-clock values are left out (:data:`CLOCK_KEYS`, :data:`CLOCK_COLUMNS`): the data's meta.json
(``created``), each training's run.json, metrics.csv, checkpoint meta.json and policy.msgpack (its
``meta.time``; the parameters are equal bit for bit). pipeline.json and report.html: equal but for
the ``backend`` and ``address`` lines. Not compared: :data:`NOT_COMPARED`, each with its reason.
"""

from __future__ import annotations

import csv
import io
import json
import re
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("ray")

import msgpack  # noqa: E402
import yaml  # noqa: E402

from specloco.cli import main  # noqa: E402

pytestmark = pytest.mark.slow

WORKER_IP = "127.0.0.3"
GRID = ["run", "--preset", "smoke", "--setting", "mg", "--methods", "gpt55,qwen", "--seeds", "2", "--no-video",
        "--train-steps", "1280", "--train-envs", "8", "--speeds", "1.0", "--rollouts", "1", "--eval-steps", "60"]
# a node lost mid-grid is declared dead after 3 missed checks 1 s apart, not Ray's default 5 checks 3 s
# apart (each check may take 5 s: a loaded machine must not lose a live node)
HEALTH_CHECK = {"RAY_health_check_period_ms": "1000", "RAY_health_check_timeout_ms": "5000",
                "RAY_health_check_failure_threshold": "3"}

CLOCK_KEYS = {"created", "date", "time", "started", "wall_s"}
"""Keys of wall-clock values (times of day, durations) in the JSON and YAML outputs."""
CLOCK_COLUMNS = {"wall_s", "training/sps", "training/walltime"}
"""Wall-clock columns of a training's metrics.csv."""
NOT_COMPARED = {
    r"manifest\.json|stages\.md": "stage start times and durations",
    r"logs/.*": "the training children's console output (progress bars, timings)",
    r".*/tb/.*": "TensorBoard event files, named and stamped by wall-clock time",
    r".*/checkpoints/\d+/params/.*": "orbax's files: random file names, commit times (the parameters are "
                                      "compared in policy.msgpack)",
    r"report/plots/training_.*\.png": "a panel per metrics.csv column, the wall-clock ones included",
}
BACKEND_LINE = re.compile(r".*(backend|address)\W.*")
"""pipeline.json and report.html (which embeds it) differ by the run's ``backend`` and ``address``
lines alone."""


def _drop_clock(x, root: str = ""):
    """``x`` without :data:`CLOCK_KEYS`, ``root`` in its strings replaced by ``RUN``."""
    if isinstance(x, dict):
        return {k: _drop_clock(v, root) for k, v in x.items() if k not in CLOCK_KEYS}
    if isinstance(x, list):
        return [_drop_clock(v, root) for v in x]
    return x.replace(root, "RUN") if root and isinstance(x, str) else x


def _normalized(path: Path, root: Path, rel: str):
    """What is compared of one output file (None: not compared)."""
    if any(re.fullmatch(p, rel) for p in NOT_COMPARED):
        return None
    data = path.read_bytes()
    if path.suffix == ".msgpack":
        return _drop_clock(msgpack.unpackb(data, strict_map_key=False), str(root))
    try:
        text = data.decode().replace(str(root), "RUN")
    except UnicodeDecodeError:  # arrays (.npz, .npy), images
        return data
    if rel in ("pipeline.json", "report/report.html"):
        return BACKEND_LINE.sub("", text)
    if path.suffix == ".json":
        return _drop_clock(json.loads(text))
    if path.suffix == ".yaml":
        return _drop_clock(yaml.safe_load(text))
    if path.name == "metrics.csv" and "/train/" in rel:
        return [{k: v for k, v in row.items() if k not in CLOCK_COLUMNS} for row in csv.DictReader(io.StringIO(text))]
    return text


def _compare(local: Path, remote: Path) -> tuple[list[str], list[str]]:
    """(files whose compared content differs, files only one side has)."""
    def files(root):
        return {p.relative_to(root).as_posix(): p for p in root.rglob("*") if p.is_file()}

    a, b = files(local), files(remote)
    kept = [r for r in sorted(set(a) | set(b)) if not any(re.fullmatch(p, r) for p in NOT_COMPARED)]
    one_side = [r for r in kept if (r in a) != (r in b)]
    differ = [r for r in kept if r in a and r in b and _normalized(a[r], local, r) != _normalized(b[r], remote, r)]
    return differ, one_side


class KillWorkerAtFirstTraining(threading.Thread):
    """SIGKILLs the cluster's worker node as soon as a training task has started on it: within 0.2 s,
    while its training child still imports JAX (long before its first checkpoint), so the re-run
    trains that seed from the start."""

    def __init__(self, cluster):
        super().__init__(daemon=True)
        self.cluster, self.killed, self.done = cluster, None, threading.Event()

    def run(self):
        while not self.done.is_set():
            started = [t for t, ips in self.cluster.task_nodes().items() if "/train/" in t and WORKER_IP in ips]
            if started:
                self.cluster.kill_worker()
                self.killed = started[0]
                return
            self.done.wait(0.2)


def _stages(run: Path) -> dict[str, dict]:
    return json.loads((run / "manifest.json").read_text())["stages"]


def test_smoke_grid_on_two_nodes_equals_local_and_resumes_after_losing_a_node(ray_cluster_factory, tmp_path):
    local, remote = tmp_path / "local" / "run", tmp_path / "ray" / "run"  # same folder name: same report title
    t0 = time.monotonic()
    assert main([*GRID, "--out", str(local)]) == 0
    t_local = time.monotonic() - t0
    with ray_cluster_factory(env=HEALTH_CHECK) as cluster:
        cluster.disconnect()  # `specloco run --address` makes its own connection
        worker = cluster.worker_id
        killer = KillWorkerAtFirstTraining(cluster)
        killer.start()
        t1 = time.monotonic()
        try:
            rc = main([*GRID, "--backend", "ray", "--address", cluster.address, "--out", str(remote)])
        finally:
            killer.done.set()
            killer.join(30)
        t_ray = time.monotonic() - t1
        placed = cluster.task_nodes()
        assert killer.killed is not None, f"no training started on the worker node: {placed}"
        assert rc == 1  # a stage failed
        assert {ip for ips in placed.values() for ip in ips} == {"127.0.0.2", WORKER_IP}, placed
        first = _stages(remote)
        lost = killer.killed
        assert first[lost]["status"] == "failed" and "was lost" in first[lost]["reason"], first[lost]
        assert [k for k, r in first.items() if r["status"] != "done"] == [lost], first  # the others went on
        method_eval = "mg/eval/" + lost.split("/")[2] + "/H10"  # ran on the seed that trained

        # the same command again, on a new worker node: only the lost seed and what reads it run
        cluster.add_worker()
        cluster.wait_dead(worker)
        cluster.disconnect()
        t2 = time.time()
        t_start2 = time.monotonic()
        assert main([*GRID, "--backend", "ray", "--address", cluster.address, "--out", str(remote)]) == 0
        t_rerun = time.monotonic() - t_start2
    second = _stages(remote)
    assert all(r["status"] == "done" for r in second.values()), second
    rerun = sorted(k for k, r in second.items() if r["started_at"] >= t2)
    assert rerun == sorted([lost, method_eval, "report"]), rerun
    assert second[lost]["resumed_from"] is None  # killed before its first checkpoint: trained from the start
    for key in (k for k in second if "/train/" in k and k != lost):  # trained once, in the first run
        log = (remote / "logs" / (key.replace("/", "_") + ".log")).read_text()
        assert log.count("\n$ ") == 1, key

    differ, one_side = _compare(local, remote)
    assert one_side == [], one_side
    assert differ == [], differ
    print(f"local {t_local:.0f} s, ray {t_ray:.0f} s (worker node killed at {lost}), re-run {t_rerun:.0f} s")
