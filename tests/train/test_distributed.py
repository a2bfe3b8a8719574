"""Multi-process training: flag checks, and a two-process toy run on the loopback address (JAX's gloo
collectives on the CPU) whose processes end with the same parameters and one run directory."""

from __future__ import annotations

import re
import socket
import subprocess
import sys
from pathlib import Path

import pytest

from specloco.train.config import TrainConfigError
from specloco.train.distributed import DistributedConfig, from_environment, validate

HERE = Path(__file__).resolve().parent


@pytest.mark.parametrize("cfg,message", [
    (DistributedConfig(num_processes=2, process_id=0), "need --coordinator"),
    (DistributedConfig(coordinator="localhost", num_processes=2, process_id=0), "expected HOST:PORT"),
    (DistributedConfig(coordinator="10.0.0.1:99999", num_processes=2, process_id=0), "expected HOST:PORT"),
    (DistributedConfig(coordinator="10.0.0.1:1234", num_processes=2), "--process-id I"),
    (DistributedConfig(coordinator="10.0.0.1:1234", num_processes=0, process_id=0), "--num-processes 0"),
    (DistributedConfig(coordinator="10.0.0.1:1234", num_processes=2, process_id=2), "--process-id 2: must be in 0 .. 1"),
    (DistributedConfig(coordinator="auto", process_id=1), "drop --num-processes"),
])
def test_bad_settings_are_refused_with_the_value(cfg, message):
    with pytest.raises(TrainConfigError, match=re.escape(message)):
        validate(cfg)


def test_good_settings_pass():
    validate(DistributedConfig())
    validate(DistributedConfig(coordinator="auto"))
    validate(DistributedConfig(coordinator="node-1.cluster:8476", num_processes=4, process_id=3))
    validate(DistributedConfig(coordinator="[::1]:8476", num_processes=1, process_id=0))


def test_environment_fills_what_the_flags_leave_unset(monkeypatch):
    monkeypatch.setenv("JAX_COORDINATOR_ADDRESS", "10.0.0.1:1234")
    monkeypatch.setenv("JAX_NUM_PROCESSES", "2")
    monkeypatch.setenv("JAX_PROCESS_ID", "1")
    assert from_environment(DistributedConfig(process_id=0)) == DistributedConfig("10.0.0.1:1234", 2, 0)
    monkeypatch.setenv("JAX_NUM_PROCESSES", "two")
    with pytest.raises(TrainConfigError, match="JAX_NUM_PROCESSES='two'"):
        from_environment(DistributedConfig())


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.mark.slow  # two training processes, each compiling PPO: ~35 s on 2 cores
def test_two_processes_train_one_run_with_the_same_parameters(tmp_path):
    run, port = tmp_path / "run", _free_port()
    procs = [subprocess.Popen([sys.executable, str(HERE / "train_toy_distributed.py"), str(run), str(port), str(i)],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) for i in (0, 1)]
    outs = []
    for p in procs:
        try:
            outs.append(p.communicate(timeout=240)[0])
        except subprocess.TimeoutExpired:
            for q in procs:
                q.kill()
            pytest.fail("a training process did not finish in 240 s")
    results = []
    for i, (p, out) in enumerate(zip(procs, outs)):
        assert p.returncode == 0, f"process {i} failed:\n{out[-3000:]}"
        found = re.search(r"RESULT process=(\d) status=(\w+) steps=(\d+) digest=(\w+)", out)
        assert found, out[-3000:]
        results.append(found.groups())
    assert [r[1] for r in results] == ["complete", "complete"]
    assert results[0][2] == results[1][2]  # the same env-step count: every process's envs are counted
    assert results[0][3] == results[1][3]  # gradients averaged across the processes: the same parameters
    assert (run / "config.yaml").is_file() and (run / "policy.msgpack").is_file()
    assert not any(p.name.startswith("tmp") for p in run.iterdir())
