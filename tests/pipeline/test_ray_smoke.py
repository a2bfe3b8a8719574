"""``specloco run --backend ray`` with the real stages, smoke preset, on a two-node Ray cluster started
here on loopback addresses (``conftest.py``), against ``specloco run`` with the local backend (slow).

A tiny grid: setting mg, methods heuristic (no specs: its training starts at once) and gpt55 (the STL
chain: specs, expert data, fit, filter, audit, training), one training seed each, the smallest training budget
(one PPO batch, 1280 env steps, 8 envs) and evaluation (1 speed, 1 rollout, 60 steps). The two
methods' chains run side by side, one on each node; the worker node is SIGKILLed as soon as a reward
audit or a training starts on it. Which of the two that is depends on Ray's placement and the machine's
load (each node has one CPU: an audit that is slow on the worker lets the head take both trainings), so
the test accepts either: a lost training leaves its method's evaluation without a seed (skipped) while
the other method goes on to its evaluation; a lost audit (which training does not wait for without
``--strict-audit``) leaves both evaluations done. The same command is then run again with a new worker
node and must redo only the lost stage and what reads it (a training's evaluation; the report), not the
other method's.

One seed per method, not two (issue 27: the test took 711 s with a cold cache): each training is a
child process that costs about two minutes on a loaded 2-core machine whether or not the compilation
cache holds its programs (start-up, tracing, the run), and the grid had 9 of them (4 local, 4 on Ray,
1 re-run); now 5. One STL method beside the heuristic, not two STL methods: each STL method's reward
audit compiles two rollout programs of its own (about two minutes of the local run in CI). Pooling seeds into one evaluation and resuming with a seed of the same method done
are covered with the fake stages on the same cluster (``test_ray_run.py``) and locally
(``test_run.py``); here the real stages, the file-by-file equality with the local backend and the
node loss are what is tested.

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
GRID = ["run", "--preset", "smoke", "--setting", "mg", "--methods", "heuristic,gpt55", "--seeds", "1", "--no-video",
        "--train-steps", "1280", "--train-envs", "8", "--speeds", "1.0", "--rollouts", "1", "--eval-steps", "60"]

CLOCK_KEYS = {"created", "date", "time", "started", "wall_s", "self_sha256", "params_sha256"}
"""Keys of wall-clock values (times of day, durations) in the JSON and YAML outputs, and of the hashes
over content that holds them (a file's own ``self_sha256``; a checkpoint's ``params_sha256`` over
orbax's files, which record their commit times)."""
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


LOSABLE = ("/audit/", "/train/")
"""The stages whose start on the worker node has it killed (:class:`KillWorkerAtFirstLongStage`)."""


class KillWorkerAtFirstLongStage(threading.Thread):
    """SIGKILLs the cluster's worker node as soon as an audit or training task (:data:`LOSABLE`) has
    started on it: within 0.2 s, while it still compiles (a training: its child still imports JAX, long
    before its first checkpoint, so the re-run trains that seed from the start)."""

    def __init__(self, cluster, since: dict[str, int]):
        super().__init__(daemon=True)
        self.cluster, self.since, self.killed, self.done = cluster, since, None, threading.Event()

    def run(self):
        while not self.done.is_set():
            started = [t for t, ips in self.cluster.task_nodes(self.since).items()
                       if any(k in t for k in LOSABLE) and WORKER_IP in ips]
            if started:
                self.cluster.kill_worker()
                self.killed = started[0]
                return
            self.done.wait(0.2)


def _stages(run: Path) -> dict[str, dict]:
    return json.loads((run / "manifest.json").read_text())["stages"]


def test_smoke_grid_on_two_nodes_equals_local_and_resumes_after_losing_a_node(ray_cluster, tmp_path):
    cluster = ray_cluster  # the session's (conftest.py), with a live worker node
    local, remote = tmp_path / "local" / "run", tmp_path / "ray" / "run"  # same folder name: same report title
    t0 = time.monotonic()
    assert main([*GRID, "--out", str(local)]) == 0
    t_local = time.monotonic() - t0
    cluster.disconnect()  # `specloco run --address` makes its own connection
    worker = cluster.worker_id
    mark = cluster.log_mark()  # the tasks of the Ray tests before this one are not this run's
    killer = KillWorkerAtFirstLongStage(cluster, mark)
    killer.start()
    t1 = time.monotonic()
    try:
        rc = main([*GRID, "--backend", "ray", "--address", cluster.address, "--out", str(remote)])
    finally:
        killer.done.set()
        killer.join(30)
    t_ray = time.monotonic() - t1
    placed = cluster.task_nodes(mark)
    assert killer.killed is not None, f"no audit or training started on the worker node: {placed}"
    assert rc == 1  # a stage failed
    assert {ip for ips in placed.values() for ip in ips} == {"127.0.0.2", WORKER_IP}, placed
    first = _stages(remote)
    lost = killer.killed
    assert first[lost]["status"] == "failed" and "was lost" in first[lost]["reason"], first[lost]
    lost_method = lost.split("/")[2]
    # a lost training: its method's only seed, nothing to evaluate; a lost audit: nothing reads it but the report
    readers = [k for k in first if k.startswith(f"mg/eval/{lost_method}")] if "/train/" in lost else []
    not_done = {k: r["status"] for k, r in first.items() if r["status"] != "done"}
    assert not_done == {lost: "failed", **{k: "skipped" for k in readers}}, first  # the other method went on
    other = [k for k in first if "/eval/" in k and lost_method not in k]
    assert len(other) == 1 and first[other[0]]["status"] == "done", first

    # the same command again, on a new worker node: only the lost training and what reads it run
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
    assert rerun == sorted([lost, *readers, "report"]), rerun
    if "/train/" in lost:
        assert second[lost]["resumed_from"] is None  # killed before its first checkpoint: trained from the start
    for key in (k for k in second if "/train/" in k and k != lost):  # trained once, in the first run
        log = (remote / "logs" / (key.replace("/", "_") + ".log")).read_text()
        assert log.count("\n$ ") == 1, key

    differ, one_side = _compare(local, remote)
    assert one_side == [], one_side
    assert differ == [], differ
    print(f"local {t_local:.0f} s, ray {t_ray:.0f} s (worker node killed at {lost}), re-run {t_rerun:.0f} s")
