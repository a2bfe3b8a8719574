"""The campaign plan's order and next-job selection, whole-or-absent ledger entries, packs, the report."""

from __future__ import annotations

import json
import re
import tarfile
from pathlib import Path

import pytest
import yaml

from specloco.campaign import ledger as lg
from specloco.campaign.plan import CampaignError, job_states, load_plan, next_job, parse_plan
from specloco.campaign.report import BEGIN, END, NOT_TRAINED, render, update_readme

REPO = Path(__file__).resolve().parents[2]
PLAN = REPO / "results" / "plan.yaml"


def _fake_entry(root: Path, key: str, *, rehearsal: bool = False) -> Path:
    """A whole entry with an evaluation of two speeds (the files' contents are what the report reads)."""
    src = root.parent / ("src-" + key.replace("/", "-"))
    (src / "eval").mkdir(parents=True, exist_ok=True)
    for name in ("config.yaml", "run.json", "metrics.csv", "policy.msgpack"):
        (src / name).write_text(name)
    setting = key.split("/")[0]
    speed = {"cmd_vx": 1.0, "n_rollouts": 2, "cot_mean": 1.5, "cot_std": 0.1, "n_cot_valid": 2, "survival_rate": 0.5,
             "success_rate": 0.25, "vx_mean": 0.9, "vx_std": 0.1, "energy_mean": 1.0, "distance_mean": 1.0,
             "steps_mean": 400.0, "gait_match": "Success" if setting == "mg" else "NA"}
    doc = {"schema": "specloco.eval/1", "method": "X", "setting": setting, "speeds": [speed, dict(speed, cmd_vx=2.0)]}
    (src / "eval" / "metrics.json").write_text(json.dumps(doc))
    (src / "eval" / "metrics.csv").write_text("cmd_vx\n1.0\n")
    files = {n: src / n for n in lg.ENTRY_FILES if n != lg.PROVENANCE}
    prov = {"env_steps": 12_000_000, "device": {"gpu_name": "NVIDIA H100 80GB HBM3"}, "rehearsal": rehearsal}
    return lg.write_entry(root, key, files, prov)


def test_the_plan_is_in_the_issue_order():
    plan = load_plan(PLAN)
    gpu = [j for j in plan.jobs if j.device == "gpu"]  # the CPU jobs: test_cpu_jobs.py
    keys = [j.key for j in gpu]
    assert keys[:6] == ["mg/heuristic/0", "mg/human/0", "mg/gpt55/0", "ga/heuristic/0", "ga/human/0", "ga/gpt55/0"]
    assert {k.split("/")[1] for k in keys[6:10]} == {"t2r", "qwen"}
    assert all(j.group == "ablation" and j.horizon for j in gpu[10:])
    assert plan.settings.preset == "paper"


def test_next_job_follows_the_ledger_and_the_gates(tmp_path):
    # The plan with its GA and Qwen gates unmet (their raw output absent) and the MG gate met,
    # whatever the committed raw outputs show.
    doc = yaml.safe_load(PLAN.read_text())
    for gate in ("stl-learnability-ga", "stl-learnability-qwen-mg"):
        doc["gates"][gate]["measured"] = "results/bench/not-measured.json"
    doc["gates"]["stl-learnability-mg"]["measured"] = "mg-finetune.json"
    figures = {"survival": 1.0, "success": 1.0, "vx": 1.0, "abs_vx_error": 0.0}
    (tmp_path / "mg-finetune.json").write_text(json.dumps({"figures": {
        r: {"0.5": figures, "1": figures} for r in doc["gates"]["stl-learnability-mg"]["rewards"]}}))
    (tmp_path / "plan.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))
    plan = load_plan(tmp_path / "plan.yaml")
    root = tmp_path / "results"
    assert next_job(plan, root, tmp_path).key == "mg/heuristic/0"
    for key in ("mg/heuristic/0", "mg/human/0", "mg/gpt55/0"):
        _fake_entry(root, key)
    assert next_job(plan, root, tmp_path).key == "ga/heuristic/0"
    _fake_entry(root, "ga/heuristic/0")
    states = {s.job.key: s for s in job_states(plan, root, tmp_path)}
    assert states["ga/human/0"].state == "blocked" and states["ga/human/0"].unmet == ("gate:stl-learnability-ga",)
    assert states["mg/t2r/0"].unmet == ("file:results/inputs/t2r-mg.py",)
    # the GA STL jobs and t2r / qwen are blocked: the next one is the first ablation cell
    assert next_job(plan, root, tmp_path).key == "mg/human-h1/0"


def test_a_partial_entry_is_no_entry(tmp_path):
    plan = load_plan(PLAN)
    root = tmp_path / "results"
    entry = _fake_entry(root, "mg/heuristic/0")
    (entry / "eval" / "metrics.json").unlink()
    assert not lg.is_whole(entry)
    assert next_job(plan, root, tmp_path).key == "mg/heuristic/0"


def test_file_needs_are_met_by_the_file(tmp_path):
    doc = {"jobs": [{"setting": "mg", "method": "t2r", "reward": "code:in/t2r.py", "needs": ["file:in/t2r.py"]}]}
    plan = parse_plan(doc)
    assert next_job(plan, tmp_path / "results", tmp_path) is None
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / "t2r.py").write_text("")
    assert next_job(plan, tmp_path / "results", tmp_path).key == "mg/t2r/0"


@pytest.mark.parametrize("doc, match", [
    ({"jobs": []}, "non-empty"),
    ({"jobs": [{"setting": "xx", "method": "a", "reward": "heuristic"}]}, "setting 'xx'"),
    ({"jobs": [{"setting": "mg", "method": "a", "reward": "heuristic", "needs": ["gate:nope"]}]}, "no such gate"),
    ({"jobs": [{"setting": "mg", "method": "a", "reward": "heuristic", "needs": ["file:/etc/x"]}]}, "relative"),
    ({"jobs": [{"setting": "mg", "method": "a", "reward": "heuristic"}] * 2}, "listed twice"),
    ({"campaign": {"time_budget": -5}, "jobs": [{"setting": "mg", "method": "a", "reward": "heuristic"}]},
     "time_budget=-5"),
    ({"jobs": [{"setting": "mg", "method": "a", "reward": "heuristic", "seeds": 3}]}, "unknown field"),
])
def test_bad_plans_are_typed_errors_naming_the_value(doc, match):
    with pytest.raises(CampaignError, match=match):
        parse_plan(doc)


def test_entry_write_is_whole_or_absent(tmp_path, monkeypatch):
    root = tmp_path / "results"
    entry = _fake_entry(root, "mg/heuristic/0")
    assert lg.is_whole(entry) and lg.entries(root) == [entry]
    with pytest.raises(CampaignError, match="exists already"):
        _fake_entry(root, "mg/heuristic/0")
    # a failure while assembling leaves neither the entry nor its temp folder
    calls = {"n": 0}
    real = lg.shutil.copyfile

    def failing(src, dst):
        calls["n"] += 1
        if calls["n"] == 3:
            raise OSError("disk full")
        return real(src, dst)

    monkeypatch.setattr(lg.shutil, "copyfile", failing)
    with pytest.raises(OSError, match="disk full"):
        _fake_entry(root, "mg/human/0")
    monkeypatch.undo()
    assert not (root / "mg" / "human").exists() or not any((root / "mg" / "human").iterdir())
    with pytest.raises(CampaignError, match="no source"):
        lg.write_entry(root, "mg/gpt55/0", {"config.yaml": entry / "config.yaml"}, {})
    assert not (root / "mg" / "gpt55" / "0").exists()


def test_pack_and_unpack_round_trip(tmp_path):
    root = tmp_path / "device" / "results"
    entry = _fake_entry(root, "mg/heuristic/0")
    pack = lg.pack_entry(root, "mg/heuristic/0", tmp_path / "out")
    assert pack.name == "ledger-mg-heuristic-0.tar.gz"
    here = tmp_path / "here" / "results"
    got = lg.unpack_entry(pack, here)
    assert got == here / "mg" / "heuristic" / "0" and lg.is_whole(got)
    for name in lg.ENTRY_FILES:
        assert (got / name).read_bytes() == (entry / name).read_bytes(), name
    with pytest.raises(CampaignError, match="exists already"):
        lg.unpack_entry(pack, here)


def test_unpack_refuses_a_partial_pack(tmp_path):
    src = tmp_path / "x.txt"
    src.write_text("x")
    bad = tmp_path / "bad.tar.gz"
    with tarfile.open(bad, "w:gz") as tar:
        tar.add(src, arcname="mg/heuristic/0/config.yaml")
    with pytest.raises(CampaignError, match="not a whole ledger entry"):
        lg.unpack_entry(bad, tmp_path / "results")
    assert not (tmp_path / "results" / "mg").exists()


def test_report_shows_entries_and_says_what_is_missing(tmp_path):
    plan = load_plan(PLAN)
    root = tmp_path / "results"
    empty = render(plan, root, REPO)
    assert empty.count(NOT_TRAINED) >= sum(j.device == "gpu" for j in plan.jobs) and "H100" not in empty
    _fake_entry(root, "mg/heuristic/0")
    _fake_entry(root, "mg/human/0", rehearsal=True)  # a rehearsal is never a result
    text = render(plan, root, REPO)
    row = next(line for line in text.splitlines() if line.startswith("| Heuristic | 12.0 M"))
    assert "3.0% of 400 M" in row and "NVIDIA H100" in row and "50%" in row
    assert "2 of 2 speeds" in row
    human = next(line for line in text.splitlines() if line.startswith("| Human-MG |"))
    assert NOT_TRAINED in human


def test_readme_results_section_is_the_generated_one():
    text = (REPO / "README.md").read_text(encoding="utf-8")
    i, j = text.find(BEGIN), text.find(END)
    assert 0 <= i < j, "README.md lacks the Results markers"
    assert text[i + len(BEGIN) + 1:j] == render(load_plan(PLAN), REPO / "results", REPO), \
        "README's Results section is stale: run `specloco campaign report`"


def test_update_readme_replaces_between_the_markers(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text(f"# x\n\n{BEGIN}\nold\n{END}\n\n## after\n")
    update_readme(readme, "new\n")
    assert readme.read_text() == f"# x\n\n{BEGIN}\nnew\n{END}\n\n## after\n"
    (tmp_path / "plain.md").write_text("# x\n")
    with pytest.raises(CampaignError, match="markers"):
        update_readme(tmp_path / "plain.md", "new\n")


def test_plan_yaml_parses_as_plain_yaml():
    assert isinstance(yaml.safe_load(PLAN.read_text()), dict)


def test_no_machine_path_in_the_committed_ledger():
    """Ledger entries are committed: no absolute path of the machine that made them (a policy is named
    by its entry, ``<key>/policy.msgpack``)."""
    found = [f"{p.relative_to(REPO)}: {m.group(0)}" for p in sorted((REPO / "results").rglob("*"))
             if p.is_file() and p.suffix in (".json", ".yaml", ".csv", ".md")
             for m in re.finditer(r'"/[^"\s]+/[^"\s]*"', p.read_text(encoding="utf-8", errors="replace"))]
    assert found == [], found[:5]
