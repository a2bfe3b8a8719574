"""CPU jobs of the campaign without training: the plan's device / protocol fields and their errors,
job selection by device, the training and evaluation configs of a CPU fine-tuning job, the CPU
provenance, and the report's separate CPU tables (from hand-written ledger entries)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from specloco.campaign import ledger as lg
from specloco.campaign import provenance as pv
from specloco.campaign.plan import CampaignError, CpuSettings, job_states, load_plan, next_job, parse_plan
from specloco.campaign.protocol import PROTOCOLS, format_steps
from specloco.campaign.report import NOT_TRAINED, render
from specloco.campaign.run import CampaignConfig, _select, eval_config, job_train_config

REPO = Path(__file__).resolve().parents[2]
PLAN = REPO / "results" / "plan.yaml"
GPU_JOB = {"setting": "mg", "method": "heuristic", "seed": 0, "reward": "heuristic", "label": "Heuristic"}
CPU_JOB = {"setting": "mg", "method": "human-ft", "seed": 0, "reward": "stl:human-mg-fitted", "label": "Human-MG",
           "device": "cpu", "protocol": "finetune", "steps": 100_000}


def _plan(*jobs, **campaign):
    return parse_plan({"campaign": campaign, "jobs": list(jobs)} if campaign else {"jobs": list(jobs)})


def test_old_plans_load_as_gpu_scratch_jobs():
    job = _plan(GPU_JOB).jobs[0]
    assert (job.device, job.protocol, job.steps, job.preset, job.cpu) == ("gpu", "scratch", None, None, None)
    assert job.training is PROTOCOLS["scratch"] and job.training.init is None


@pytest.mark.parametrize("change, match", [
    ({"device": "tpu"}, r"jobs\[1\] \(mg/human-ft/0\): device 'tpu': use one of gpu, cpu"),
    ({"protocol": "distill"}, r"jobs\[1\] \(mg/human-ft/0\): protocol 'distill': use one of scratch, finetune"),
    ({"steps": None}, r"jobs\[1\] \(mg/human-ft/0\): steps is required for a CPU job"),
    ({"steps": 0}, r"jobs\[1\] \(mg/human-ft/0\): steps 0"),
    ({"preset": "cpu"}, r"jobs\[1\] \(mg/human-ft/0\): preset 'cpu': protocol 'finetune' trains on the 'smoke'"),
    ({"cpu": {"rollouts": 0}}, r"jobs\[1\]: cpu: rollouts=0"),
    ({"cpu": {"speeds": [1.0]}}, r"jobs\[1\]: cpu: unknown field\(s\) \['speeds'\]"),
    ({"device": "gpu", "cpu": {"rollouts": 5}}, r"jobs\[1\] \(mg/human-ft/0\): cpu: .*device: cpu jobs only"),
])
def test_bad_device_or_protocol_is_an_error_naming_the_job_and_the_field(change, match):
    job = {k: v for k, v in {**CPU_JOB, **change}.items() if v is not None}
    with pytest.raises(CampaignError, match=match):
        _plan(GPU_JOB, job)


def test_the_campaign_cpu_block_is_checked_and_a_job_overrides_it():
    with pytest.raises(CampaignError, match=r"campaign: cpu: time_budget=-1"):
        _plan(CPU_JOB, cpu={"time_budget": -1})
    plan = _plan(dict(CPU_JOB, cpu={"rollouts": 5}), cpu={"rollouts": 10, "time_budget": 600})
    assert plan.settings.cpu == CpuSettings(rollouts=10, time_budget=600.0)
    assert plan.settings.cpu.over(plan.jobs[0].cpu) == CpuSettings(rollouts=5, time_budget=600.0)


def test_the_cli_exits_2_naming_the_job_and_the_field(tmp_path, capsys):
    from specloco.cli import main

    (tmp_path / "plan.yaml").write_text(yaml.safe_dump({"jobs": [dict(CPU_JOB, device="tpu")]}))
    assert main(["campaign", "status", "--plan", str(tmp_path / "plan.yaml")]) == 2
    err = capsys.readouterr().err
    assert "jobs[0] (mg/human-ft/0): device 'tpu'" in err


def test_next_job_takes_the_jobs_of_one_device(tmp_path):
    plan = _plan(GPU_JOB, CPU_JOB, dict(CPU_JOB, seed=1), dict(GPU_JOB, method="human", reward="stl:human-mg-fitted"))
    root = tmp_path / "results"
    assert next_job(plan, root, REPO).key == "mg/heuristic/0"  # gpu, as before CPU jobs existed
    assert next_job(plan, root, REPO, "cpu").key == "mg/human-ft/0"
    _fake_entry(root, "mg/human-ft/0", cpu=True)
    assert next_job(plan, root, REPO, "cpu").key == "mg/human-ft/1"
    assert next_job(plan, root, REPO, "gpu").key == "mg/heuristic/0"
    _fake_entry(root, "mg/human-ft/1", cpu=True)
    assert next_job(plan, root, REPO, "cpu") is None
    with pytest.raises(CampaignError, match="device 'tpu'"):
        next_job(plan, root, REPO, "tpu")
    # --job takes its job's device; naming another device is an error that says which
    assert _select(CampaignConfig(job="mg/human-ft/1"), plan).key == "mg/human-ft/1"
    with pytest.raises(CampaignError, match=r"mg/human-ft/1 has device 'cpu'.*--device cpu"):
        _select(CampaignConfig(job="mg/human-ft/1", device="gpu"), plan)
    with pytest.raises(CampaignError, match="--device 'tpu'"):
        CampaignConfig(device="tpu")


def test_a_cpu_finetune_job_trains_from_distilled_with_the_fine_tune_overrides(monkeypatch):
    from specloco.pipeline.config import FINE_TUNE_OVERRIDES

    monkeypatch.chdir(REPO)
    plan = _plan(GPU_JOB, dict(CPU_JOB, cpu={"rollouts": 4}), cpu={"time_budget": 900})
    job = plan.jobs[1]
    tcfg = job_train_config(job, plan, CampaignConfig())
    assert tcfg.preset == "smoke" and tcfg.num_timesteps == 100_000 and tcfg.reward == "stl:human-mg-fitted"
    assert tcfg.learning_rate == FINE_TUNE_OVERRIDES["learning_rate"]
    assert dict(tcfg.env_overrides) == dict(FINE_TUNE_OVERRIDES["env_overrides"])
    assert tcfg.init == "src/specloco/experts/distilled/mg"  # relative: no machine path in the entry
    assert tcfg.time_budget == 900.0 and tcfg.eval_every <= 100_000
    assert job_train_config(job, plan, CampaignConfig(time_budget=60.0, steps=5000)).time_budget == 60.0
    ecfg = eval_config(job, plan, CampaignConfig())
    assert (ecfg.rollouts, ecfg.steps) == (4, 500)
    # the GPU job keeps the plan's preset and budget, from scratch
    gcfg = job_train_config(plan.jobs[0], plan, CampaignConfig())
    assert gcfg.preset == "paper" and gcfg.init is None and gcfg.time_budget == 240.0


def test_cpu_provenance_reads_the_model_name(tmp_path):
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nmodel name\t: Example CPU @ 2.00GHz\nflags\t: x\n")
    assert pv.cpu_model(info) == "Example CPU @ 2.00GHz"
    got = pv.cpu()
    assert got["cores"] >= 1 and 1 <= got["usable_cores"] <= got["cores"]


def test_budget_labels():
    assert format_steps(100_000) == "100 k" and format_steps(20_000_000) == "20 M" and format_steps(2560) == "2 560"
    assert PROTOCOLS["finetune"].describe(100_000, "cpu", 2) == "fine-tuned from distilled, 100 k steps, 2-core CPU"
    assert PROTOCOLS["scratch"].describe(3_000_000, "cpu") == "trained from scratch, 3 M steps, CPU"


def _fake_entry(root: Path, key: str, *, cpu: bool, success: float = 0.25, cores: int = 2) -> Path:
    """A whole entry evaluated at two speeds; a CPU one records the CPU and the protocol."""
    src = root.parent / ("src-" + key.replace("/", "-"))
    (src / "eval").mkdir(parents=True, exist_ok=True)
    for name in ("config.yaml", "run.json", "metrics.csv", "policy.msgpack"):
        (src / name).write_text(name)
    speed = {"cmd_vx": 1.0, "n_rollouts": 2, "cot_mean": 1.5, "cot_std": 0.1, "n_cot_valid": 2, "survival_rate": 0.5,
             "success_rate": success, "vx_mean": 0.9, "vx_std": 0.1, "energy_mean": 1.0, "distance_mean": 1.0,
             "steps_mean": 400.0, "gait_match": "Success"}
    doc = {"schema": "specloco.eval/1", "method": "X", "setting": "mg", "speeds": [speed, dict(speed, cmd_vx=2.0)]}
    (src / "eval" / "metrics.json").write_text(json.dumps(doc))
    (src / "eval" / "metrics.csv").write_text("cmd_vx\n1.0\n")
    files = {n: src / n for n in lg.ENTRY_FILES if n != lg.PROVENANCE}
    if cpu:
        prov = {"env_steps": 100_000, "job_device": "cpu", "protocol": {"name": "finetune"},
                "device": {"backend": "cpu", "name": "Example CPU", "cpu_model": "Example CPU", "cores": cores},
                "evaluation": {"rollouts": 20, "steps": 500}, "rehearsal": False}
    else:
        prov = {"env_steps": 12_000_000, "device": {"gpu_name": "NVIDIA H100 80GB HBM3"}, "rehearsal": False}
    return lg.write_entry(root, key, files, prov)


def test_the_report_shows_cpu_entries_in_their_own_labelled_tables(tmp_path):
    plan = _plan(GPU_JOB, dict(GPU_JOB, method="human", reward="stl:human-mg-fitted", label="Human-MG"),
                 CPU_JOB, dict(CPU_JOB, seed=1), dict(CPU_JOB, seed=2),
                 dict(CPU_JOB, method="heuristic-ft", reward="heuristic", label="Heuristic"))
    root = tmp_path / "results"
    _fake_entry(root, "mg/heuristic/0", cpu=False)
    _fake_entry(root, "mg/human-ft/0", cpu=True, success=0.25)
    _fake_entry(root, "mg/human-ft/1", cpu=True, success=0.75)
    text = render(plan, root, REPO)
    gpu_part, cpu_part = text.split("### CPU results (not the paper's protocol)")
    # the GPU tables hold the GPU jobs only
    assert "Human-MG | not yet trained" in gpu_part and "fine-tuned" not in gpu_part
    assert "1 of 2 planned GPU policies trained; 2 of 4 CPU jobs" in gpu_part
    heur = next(line for line in gpu_part.splitlines() if line.startswith("| Heuristic | 12.0 M"))
    assert "NVIDIA H100" in heur
    # the CPU table: one row per method over its seeds, naming protocol, budget and machine
    human = next(line for line in cpu_part.splitlines() if line.startswith("| Human-MG |"))
    cells = [c.strip() for c in human.strip("|").split("|")]
    assert cells[1] == "fine-tuned from distilled, 100 k steps, 2-core CPU" and cells[2] == "2 of 3"
    assert cells[3] == "50% [50%, 50%]"  # survival: the same for both seeds
    assert cells[4].startswith("50% [") and cells[6] == "2 of 2 speeds"  # success: mean of 25% and 75%
    heur_cpu = next(line for line in cpu_part.splitlines() if line.startswith("| Heuristic |"))
    assert "0 of 1" in heur_cpu and NOT_TRAINED in heur_cpu
    assert "20 rollouts × 500 steps" in cpu_part and "not the paper's figures" in cpu_part
    per_speed = next(line for line in cpu_part.splitlines() if line.startswith("| Human-MG | 50% / 50%"))
    assert per_speed.count("50% / 50%") == 2


def test_the_committed_plan_has_the_cpu_finetune_table():
    plan = load_plan(PLAN)
    cpu = [j for j in plan.jobs if j.device == "cpu"]
    for setting in ("mg", "ga"):
        here = [j for j in cpu if j.setting == setting]
        assert {(j.method, j.reward) for j in here} == {
            ("heuristic-ft", "heuristic"), ("human-ft", f"stl:human-{setting}-fitted"),
            ("gpt55-ft", f"stl:paper-gpt55-{setting}-fitted"), ("qwen-ft", f"stl:paper-qwen36-{setting}-fitted"),
            ("t2r-example-ft", f"code:src/specloco/rewards/examples/t2r_example_{setting}.py")}
        assert sorted(j.seed for j in here) == [0] * 5 + [1] * 5 + [2] * 5
    assert all("stand-in" in j.label for j in cpu if j.reward.startswith("code:"))  # not a generated T2R reward
    assert all(j.protocol == "finetune" and j.steps == 100_000 for j in cpu)
    gpu_keys = {j.key for j in plan.jobs if j.device == "gpu"}
    assert not gpu_keys & {j.key for j in cpu}
    assert {s.state for s in job_states(plan, REPO / "results", REPO) if s.job.device == "cpu"} <= {"pending", "done"}
