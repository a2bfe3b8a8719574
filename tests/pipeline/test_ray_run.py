"""``specloco run --backend ray --address HEAD`` on a real Ray cluster of two nodes started here on
loopback addresses (``conftest.py``: a head and a worker node, one CPU each; slow, sharing the
session's cluster with ``test_ray_smoke.py``): the same outputs as the
local backend, per-task failures, a worker node killed mid-grid, resume on the node left.

The stages are the fast fakes of ``test_run.py`` (training is a real child process of a Ray worker,
``fake_worker.py``); every call a Ray worker makes is logged to a file with the id of the node it ran
on, as its counters stay remote. Skipped when Ray is not installed (``pip install 'specloco[ray]'``).
"""

from __future__ import annotations

import json
import os
import signal
import sys
import time
from pathlib import Path

import pytest

ray = pytest.importorskip("ray")

from ray import cloudpickle  # noqa: E402

import test_run  # noqa: E402  (same folder; its fakes are shipped to the workers by value)
from specloco.pipeline import RunConfig, run_pipeline  # noqa: E402
from specloco.pipeline.executor import RayExecutor, StageCall, make_executor  # noqa: E402

# slow: starting the cluster and Ray's workers takes a minute on 2 cores; the cluster is the session's
# (conftest.ray_cluster), shared with test_ray_smoke.py
pytestmark = pytest.mark.slow


class LoggedStages(test_run.FakeStages):
    """:class:`FakeStages` that append each call (kind, output name, Ray node id) to ``log`` (shared by
    driver and workers) and take ``pause`` seconds, so stages submitted together overlap and spread
    over the nodes. With ``kill_node`` (a JSON file: a node id and the pid of its ``ray start``), the
    first training that starts on that node SIGKILLs the node and goes down with it."""

    def __init__(self, log: Path, kill_node: Path | None = None, pause: float = 0.2):
        super().__init__()
        self.log, self.kill_node, self.pause = log, kill_node, pause

    def _log(self, kind, what):
        node = ray.get_runtime_context().get_node_id() if ray.is_initialized() else "driver"
        with open(self.log, "a") as fh:
            fh.write(json.dumps([kind, str(what), node]) + "\n")
        time.sleep(self.pause)

    def collect(self, setting, out, **kw):
        self._log("collect", out.name)
        super().collect(setting, out, **kw)

    def fit(self, spec, data, out, **kw):
        self._log("fit", out.name)
        super().fit(spec, data, out, **kw)

    def filter(self, fitted, data, out, report, **kw):
        self._log("filter", out.name)
        return super().filter(fitted, data, out, report, **kw)

    def train(self, run_dir, train_config, **kw):
        self._log("train", run_dir.name)
        target = json.loads(self.kill_node.read_text()) if self.kill_node and self.kill_node.exists() else None
        if target and target["node"] == ray.get_runtime_context().get_node_id():
            try:
                os.replace(self.kill_node, self.kill_node.with_suffix(".taken"))  # one task takes it
            except FileNotFoundError:
                pass
            else:
                self._log("kill-node", run_dir.name)
                os.kill(target["pid"], signal.SIGKILL)
                time.sleep(60)  # this Ray worker dies with its node
                raise RuntimeError("the worker node outlived its SIGKILL")
        super().train(run_dir, train_config, **kw)

    def audit(self, train_config, out, **kw):
        self._log("audit", out.name)
        return super().audit(train_config, out, **kw)

    def evaluate(self, refs, setting, out, **kw):
        self._log("evaluate", out.name)
        super().evaluate(refs, setting, out, **kw)


@pytest.fixture
def cluster(ray_cluster):
    cloudpickle.register_pickle_by_value(test_run)
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    return ray_cluster  # connected: the runs share one Ray job, so its workers import specloco once per node


def _cfg(root: Path, **kw) -> RunConfig:
    base = dict(out=str(root), preset="smoke", settings=("mg",), methods=("gpt55", "qwen"), seeds=2,
                train_steps=1000, video=False, train_command=test_run.WORKER)
    base.update(kw)
    return RunConfig(**base)


def _log(path: Path) -> list[list[str]]:
    return [json.loads(x) for x in path.read_text().splitlines()] if path.exists() else []


def _outputs(root: Path) -> dict[str, str]:
    """Every stage output (specs, data, policies, evaluations, tables), absolute paths made relative."""
    out = {}
    for p in sorted(root.rglob("*")):
        rel = p.relative_to(root).as_posix()
        if p.is_file() and not rel.startswith(("logs/", "report/report.")) and p.name not in (
                "manifest.json", "pipeline.json", "stages.md", "calls.jsonl", "stage-calls.jsonl"):
            out[rel] = p.read_text(errors="replace").replace(str(root), "RUN")
    return out


def _train_key(run_dir: str) -> str:
    return "mg/train/" + run_dir.replace("-", "/")  # gpt55-H10-s0 -> mg/train/gpt55/H10/s0


def _run_dir(train_key: str) -> str:
    return train_key.split("/", 2)[2].replace("/", "-")


# first: the grid test below kills the worker node (the next test of the session starts another)
def test_ray_executor_asks_a_gpu_only_where_the_cluster_has_one(cluster):
    cluster.disconnect()  # the executor connects to --address itself, and closes what it opened
    ex = make_executor("ray", test_run.FakeStages(), cluster.address)
    try:
        assert isinstance(ex, RayExecutor) and ex.concurrent and ex.gpus == 0
        assert "CPUs" in ex.describe()
        assert ex.resources(StageCall("train", accelerator=True)) == {"num_cpus": 1, "num_gpus": 0}
        ex.gpus = 2.0
        assert ex.resources(StageCall("train", accelerator=True))["num_gpus"] == 1
        assert ex.resources(StageCall("fit"))["num_gpus"] == 0
        assert ex.resources(StageCall("audit", accelerator=True))["num_gpus"] == 1  # rollouts, as evaluation
    finally:
        ex.close()  # its own connection
    assert not ray.is_initialized()


def test_two_node_grid_equals_local_and_a_killed_node_resumes(cluster, tmp_path):
    local, remote = tmp_path / "local", tmp_path / "ray"
    _, lo = run_pipeline(_cfg(local), stages=test_run.FakeStages())
    assert all(o.status == "done" for o in lo), [(o.key, o.status, o.reason) for o in lo]

    # run 1: one training child is SIGKILLed (KILL_ONCE), and the worker node is SIGKILLed by the first
    # training that starts on it
    log = tmp_path / "stage-calls.jsonl"
    (remote / "mg" / "train").mkdir(parents=True)
    (remote / "mg" / "train" / "KILL_ONCE").write_text("")
    kill = tmp_path / "KILL_NODE.json"
    kill.write_text(json.dumps({"node": cluster.worker_id, "pid": cluster.worker.pid}))
    head, worker = cluster.head_id, cluster.worker_id
    _, first = run_pipeline(_cfg(remote, backend="ray", address=cluster.address), stages=LoggedStages(log, kill))
    calls1 = _log(log)
    assert not kill.exists(), f"no training ran on the worker node: {calls1}"
    assert cluster.worker.wait(30) == -signal.SIGKILL
    assert {c[2] for c in calls1} == {head, worker}, "the stages ran on both nodes"
    [(_, lost_dir, where)] = [c for c in calls1 if c[0] == "kill-node"]
    assert where == worker
    s = {o.key: o for o in first}
    lost = _train_key(lost_dir)
    assert s[lost].status == "failed" and "was lost" in s[lost].reason, s[lost]
    failed = sorted(k for k, o in s.items() if o.status == "failed")
    [child] = [k for k in failed if k != lost]
    assert "/train/" in child and "killed by signal 9" in s[child].reason
    trains = [k for k in s if "/train/" in k]
    assert len(trains) == 4 and all(s[k].status == "done" for k in trains if k not in (lost, child))  # others went on
    for m in ("gpt55", "qwen"):  # an evaluation pools the seeds that trained; skipped only when none did
        seeds_ok = [k for k in trains if f"/{m}/" in k and s[k].status == "done"]
        assert s[f"mg/eval/{m}/H10"].status == ("done" if seeds_ok else "skipped")
    assert all(o.status in ("done", "skipped") for k, o in s.items() if k not in (lost, child))
    assert len([c for c in calls1 if c[0] == "collect"]) == 1  # shared by both methods, collected once

    # run 2, on the node left: the same command resumes; only what did not finish runs again
    cluster.wait_dead(worker)
    # what did not finish, and what reads it: its method's evaluation (it pooled the other seed), the report
    not_done = {k for k, o in s.items() if o.status != "done"}
    not_done |= {f"mg/eval/{k.split('/')[2]}/H10" for k in (lost, child)} | {"report"}
    _, second = run_pipeline(_cfg(remote, backend="ray", address=cluster.address), stages=LoggedStages(log))
    s2 = {o.key: o.status for o in second}
    assert {k for k, v in s2.items() if v == "done"} == not_done, s2
    assert {k for k, v in s2.items() if v == "cached"} == set(s2) - not_done
    rerun = _log(log)[len(calls1):]
    assert sorted(c[1] for c in rerun if c[0] == "train") == sorted(_run_dir(k) for k in (lost, child))
    assert {c[0] for c in rerun} <= {"train", "evaluate"}  # no collect, fit, filter or audit again
    calls = _log(remote / "mg" / "train" / "calls.jsonl")  # the training child's own log
    fresh = [c["run_dir"] for c in calls if not c["resume"]]
    assert sorted(fresh) == sorted(_run_dir(k) for k in trains), "none retrained"
    assert [c["run_dir"] for c in calls if c["resume"]] == [_run_dir(child)]  # from its checkpoint

    # outputs and plan order equal the local backend's
    assert [o.key for o in second] == [o.key for o in lo]
    lo_out, ray_out = _outputs(local), _outputs(remote)
    assert set(lo_out) == set(ray_out)
    differ = [k for k in lo_out if lo_out[k] != ray_out[k] and not k.endswith("run.json")]
    assert differ == [], differ  # run.json differs only by the resumed segment

    # a finished grid does nothing
    n_before = len(_log(log))
    _, third = run_pipeline(_cfg(remote, backend="ray", address=cluster.address), stages=LoggedStages(log))
    assert all(o.status == "cached" for o in third) and len(_log(log)) == n_before
