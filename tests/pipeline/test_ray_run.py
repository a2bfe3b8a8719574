"""``specloco run --backend ray`` on a real local Ray cluster started here on 127.0.0.1 (``ray.init``,
2 CPUs, one node): the same outputs as the local backend, per-task failures, resume.

The stages are the fast fakes of ``test_run.py`` (training is a real child process of a Ray worker,
``fake_worker.py``); every call a Ray worker makes is logged to a file, as its counters stay remote.
Skipped when Ray is not installed (``pip install 'specloco[ray]'``).
"""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import pytest

ray = pytest.importorskip("ray")

from ray import cloudpickle  # noqa: E402

import test_run  # noqa: E402  (same folder; its fakes are shipped to the workers by value)
from specloco.pipeline import RunConfig, run_pipeline  # noqa: E402
from specloco.pipeline.config import PipelineError  # noqa: E402
from specloco.pipeline.executor import RayExecutor, make_executor  # noqa: E402


class LoggedStages(test_run.FakeStages):
    """:class:`FakeStages` that append each call to ``log`` (shared by driver and workers); the first
    evaluation of a method named in ``crash_once`` (a marker file) kills its Ray worker process."""

    def __init__(self, log: Path, crash_once: Path | None = None):
        super().__init__()
        self.log, self.crash_once = log, crash_once

    def _log(self, kind, what):
        with open(self.log, "a") as fh:
            fh.write(json.dumps([kind, str(what)]) + "\n")

    def collect(self, setting, out, **kw):
        self._log("collect", out.name)
        super().collect(setting, out, **kw)

    def fit(self, spec, data, out, **kw):
        self._log("fit", out.name)
        super().fit(spec, data, out, **kw)

    def filter(self, fitted, data, out, report, **kw):
        self._log("filter", out.name)
        return super().filter(fitted, data, out, report, **kw)

    def evaluate(self, refs, setting, out, **kw):
        if self.crash_once is not None and self.crash_once.exists() and out.name in self.crash_once.read_text():
            self.crash_once.unlink()
            os._exit(1)  # the Ray worker process dies mid-grid
        self._log("evaluate", out.name)
        super().evaluate(refs, setting, out, **kw)


@pytest.fixture(scope="module")
def cluster():
    cloudpickle.register_pickle_by_value(test_run)
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False, _node_ip_address="127.0.0.1")
    yield
    ray.shutdown()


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


def test_ray_grid_equals_local_then_failures_resume(cluster, tmp_path):
    local, remote = tmp_path / "local", tmp_path / "ray"
    _, lo = run_pipeline(_cfg(local), stages=test_run.FakeStages())
    assert all(o.status == "done" for o in lo), [(o.key, o.status, o.reason) for o in lo]

    log = tmp_path / "stage-calls.jsonl"
    (remote / "mg" / "train").mkdir(parents=True)
    (remote / "mg" / "train" / "KILL_ONCE").write_text("")  # one training child is SIGKILLed
    crash = tmp_path / "CRASH_ONCE"
    crash.write_text("qwen-H10")  # qwen's evaluation kills its Ray worker
    _, first = run_pipeline(_cfg(remote, backend="ray"), stages=LoggedStages(log, crash))
    s = {o.key: o for o in first}
    failed = sorted(k for k, o in s.items() if o.status == "failed")
    train_failed = [k for k in failed if "/train/" in k]
    assert len(train_failed) == 1 and "killed by signal 9" in s[train_failed[0]].reason
    assert "mg/eval/qwen/H10" in failed and "was lost" in s["mg/eval/qwen/H10"].reason
    assert [k for k in failed if k not in train_failed] == ["mg/eval/qwen/H10"]
    other_seeds = [k for k in s if "/train/" in k and k not in train_failed]
    assert len(other_seeds) == 3 and all(s[k].status == "done" for k in other_seeds)  # the others went on
    assert [k for k, o in s.items() if o.status == "skipped"] == [], "evaluations use the seeds that trained"
    assert len([c for c in _log(log) if c[0] == "collect"]) == 1  # shared by both methods, collected once

    # the same command resumes: only what failed (and what reads it) runs again
    n_before = len(_log(log))
    _, second = run_pipeline(_cfg(remote, backend="ray"), stages=LoggedStages(log))
    s2 = {o.key: o.status for o in second}
    assert all(v in ("done", "cached") for v in s2.values()), s2
    rerun = _log(log)[n_before:]
    assert {c[0] for c in rerun} == {"evaluate"} and all(c[0] != "fit" for c in rerun)
    assert s2[train_failed[0]] == "done" and all(s2[k] == "cached" for k in other_seeds)
    calls = _log(remote / "mg" / "train" / "calls.jsonl")
    assert len(calls) == 5 and sum(c["resume"] for c in calls) == 1  # 4 seeds + 1 resume, none retrained

    # outputs and plan order equal the local backend's
    assert [o.key for o in second] == [o.key for o in lo]
    lo_out, ray_out = _outputs(local), _outputs(remote)
    assert set(lo_out) == set(ray_out)
    differ = [k for k in lo_out if lo_out[k] != ray_out[k] and not k.endswith("run.json")]
    assert differ == [], differ  # run.json differs only by the resumed segment

    # a finished grid does nothing
    n_before = len(_log(log))
    _, third = run_pipeline(_cfg(remote, backend="ray"), stages=LoggedStages(log))
    assert all(o.status == "cached" for o in third) and len(_log(log)) == n_before


def test_ray_executor_asks_a_gpu_only_where_the_cluster_has_one(cluster):
    from specloco.pipeline.executor import StageCall

    ex = make_executor("ray", test_run.FakeStages())
    assert isinstance(ex, RayExecutor) and ex.concurrent and ex.gpus == 0
    assert ex.resources(StageCall("train", accelerator=True)) == {"num_cpus": 1, "num_gpus": 0}
    ex.gpus = 2.0
    assert ex.resources(StageCall("train", accelerator=True))["num_gpus"] == 1
    assert ex.resources(StageCall("fit"))["num_gpus"] == 0
    ex.close()  # not its connection: the cluster stays up
    assert ray.is_initialized()
