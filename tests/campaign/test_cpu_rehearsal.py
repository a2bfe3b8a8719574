"""A CPU job of the campaign end to end at tiny scale (slow): ``specloco campaign next --device cpu``.

A plan with one CPU ``finetune`` job (the bundled distilled MG policy, the smoke preset, 2 560 env
steps in two PPO batches, an evaluation of 1 rollout × 60 steps at one speed). The first call's time
budget stops training at its first evaluation (no entry; the run is kept); the second call resumes
it, evaluates it and writes the entry, whose provenance names the CPU, the protocol and both calls.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from specloco.campaign import ledger as lg
from specloco.campaign.plan import load_plan
from specloco.campaign.report import render
from specloco.cli import main

pytestmark = pytest.mark.slow
REPO = Path(__file__).resolve().parents[2]

PLAN = {
    "campaign": {"speeds": [1.0]},
    "jobs": [
        {"setting": "mg", "method": "heuristic", "seed": 0, "reward": "heuristic", "label": "Heuristic"},
        {"setting": "mg", "method": "heuristic-ft", "seed": 0, "reward": "heuristic", "label": "Heuristic",
         "device": "cpu", "protocol": "finetune", "steps": 2560,
         "train": {"eval_every": 1280, "num_envs": 32, "batch_size": 32},  # the smoke preset's batches: 2 here
         "cpu": {"rollouts": 1, "eval_steps": 60}},
    ],
}


def _next(tmp_path: Path, capsys, *extra: str) -> dict:
    rc = main(["campaign", "next", "--device", "cpu", "--plan", str(tmp_path / "plan.yaml"),
               "--ledger", str(tmp_path / "results"), "--work", str(tmp_path / "work"), *extra])
    got = capsys.readouterr()
    assert rc == 0, got.err[-4000:]
    return json.loads(got.out)


def test_a_cpu_finetune_job_is_resumed_and_recorded(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(REPO)  # the distilled policy is named relative to the repository root
    (tmp_path / "plan.yaml").write_text(yaml.safe_dump(PLAN, sort_keys=False))
    key = "mg/heuristic-ft/0"
    work = tmp_path / "work" / key

    first = _next(tmp_path, capsys, "--time-budget", "0.001")
    assert first["job"] == key and first["status"] == "budget" and first["resumable"] is True
    assert first["env_steps"] == 1280 and first["entry"] is None
    assert not (tmp_path / "results" / "mg").exists()  # no entry, not even a partial one
    assert (work / "run" / "run.json").is_file() and (work / "campaign-state.json").is_file()

    second = _next(tmp_path, capsys)
    assert second["job"] == key and second["status"] == "complete" and second["env_steps"] == 2560
    entry = tmp_path / "results" / key
    assert lg.is_whole(entry)
    prov = lg.read_provenance(entry)
    assert prov["job_device"] == "cpu" and prov["protocol"]["name"] == "finetune"
    assert prov["protocol"]["learning_rate"] == pytest.approx(3e-5)
    assert prov["protocol"]["env_overrides"] == {"curriculum.enabled": False}
    assert prov["protocol"]["freeze_normalizer"] is True and prov["protocol"]["init_action_std"] == 0.1
    assert prov["protocol"]["num_envs"] == 32  # the job's own train block over the protocol's 128
    assert prov["preset"] == "smoke" and prov["env_steps"] == 2560 and prov["status"] == "complete"
    assert prov["device"]["backend"] == "cpu" and prov["device"]["cpu_model"] and prov["device"]["cores"] >= 1
    assert prov["commit"] and prov["evaluation"]["rollouts"] == 1 and prov["evaluation"]["steps"] == 60
    calls = prov["calls"]
    assert [(c["steps_before"], c["steps_after"], c["status"]) for c in calls] == [(0, 1280, "budget"),
                                                                                   (1280, 2560, "complete")]
    assert prov["phases_s"]["train"] == pytest.approx(sum(c["phases_s"]["train"] for c in calls), abs=0.05)
    assert "evaluate" in prov["phases_s"]
    config = yaml.safe_load((entry / "config.yaml").read_text())
    assert config["train"]["init"] == "src/specloco/experts/distilled/mg"  # no machine path in the entry
    # the GPU job is untouched, and the CPU entry shows in the CPU table only
    plan = load_plan(tmp_path / "plan.yaml")
    text = render(plan, tmp_path / "results", REPO)
    cpu_part = text[text.index("### CPU results"):]
    row = next(line for line in cpu_part.splitlines() if line.startswith("| Heuristic |"))
    assert "fine-tuned from distilled, 2 560 steps" in row and "-core CPU" in row and "1 of 1" in row
    gpu_row = next(line for line in text[:text.index("### CPU results")].splitlines()
                   if line.startswith("| Heuristic |"))
    assert "not yet trained" in gpu_row
