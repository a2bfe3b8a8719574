"""``scripts/gpu_run.sh OUTDIR`` and the GPU docs, without a GPU and without training.

The script is run with ``PYTHON`` set to a stub that records how it was called and succeeds, so the
argument handling (the output folder, the arguments passed on to ``campaign next``) is checked in
well under a second; ``test_rehearsal.py`` (slow) runs the real thing on the CPU. The commands that
docs/gpu.md shows are parsed with specloco's own parser, and its shell blocks with ``bash -n``.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
from pathlib import Path

import pytest

from specloco.campaign.plan import CampaignError, load_plan, parse_plan
from specloco.campaign.run import CampaignConfig, suggest

REPO = Path(__file__).resolve().parents[2]
DOC = REPO / "docs" / "gpu.md"

_STUB = """#!/usr/bin/env bash
# records `-m specloco ...` calls, swallows everything else (pip, the jax checks)
if [[ "${1:-}" == "-m" && "${2:-}" == "specloco" ]]; then
  shift 2; printf '%s\\n' "$@" > "$STUB_LOG"; echo "stub specloco: $*"
fi
cat >/dev/null 2>&1 <&0 || true
exit 0
"""


def _run_script(tmp_path: Path, *args: str) -> tuple[subprocess.CompletedProcess, list[str]]:
    stub = tmp_path / "python"
    stub.write_text(_STUB)
    stub.chmod(0o755)
    log = tmp_path / "specloco-argv.txt"
    env = dict(os.environ, PYTHON=str(stub), STUB_LOG=str(log), SPECLOCO_SITE=str(tmp_path / "site"))
    env.pop("OUT", None)
    proc = subprocess.run(["bash", str(REPO / "scripts" / "gpu_run.sh"), *args], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL)
    return proc, (log.read_text().splitlines() if log.exists() else [])


def test_outdir_is_the_first_argument_and_the_rest_goes_to_campaign_next(tmp_path):
    proc, argv = _run_script(tmp_path, "--rehearse", "out/job1", "--job", "mg/human/0")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    out = (tmp_path / "out" / "job1").resolve()
    assert argv == ["campaign", "next", "--out", str(out), "--rehearse", "--job", "mg/human/0"]
    assert sorted(p.name for p in out.iterdir()) == ["gpu_run.log", "machine-facts.txt"]
    assert f"output folder: {out}" in (out / "gpu_run.log").read_text()


def test_without_outdir_it_writes_under_runs(tmp_path):
    proc, argv = _run_script(tmp_path, "--rehearse", "--time-budget", "30")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    made = list((tmp_path / "runs").iterdir())
    assert len(made) == 1 and re.fullmatch(r"gpu-run-\d{8}T\d{6}Z", made[0].name)
    assert argv == ["campaign", "next", "--out", str(made[0].resolve()), "--rehearse", "--time-budget", "30"]


def test_help_names_outdir(tmp_path):
    proc = subprocess.run(["bash", str(REPO / "scripts" / "gpu_run.sh"), "--help"], cwd=tmp_path, capture_output=True,
                          text=True, timeout=30)
    assert proc.returncode == 0 and "bash scripts/gpu_run.sh OUTDIR" in proc.stdout
    assert not (tmp_path / "runs").exists()  # --help creates no output folder


def test_suggested_budget_fills_the_wall_limit():
    figures = {"steady_epoch_s": 20.0, "train_sps_steady": 1000.0, "setup_and_first_eval_s": 30.0,
               "compile_s": 50.0}
    phases = {"install": 40.0, "select": 0.0, "device": 5.0, "train": 250.0, "evaluate": 75.0, "ledger": 5.0}
    # 3600 - 60 margin - 125 other phases - 20 (one epoch) = 3395 s; steps at 1000/s past 80 s of setup
    assert suggest(figures, phases, 240.0, wall_limit=3600.0) == {
        "time_budget_s": 3395.0, "steps": 3_315_000, "wall_limit_s": 3600.0,
        "note": "set campaign.time_budget / campaign.steps in results/plan.yaml to these (rounded down)"}
    assert suggest(figures, phases, 240.0)["time_budget_s"] == 395.0  # the default limit, 600 s


def test_plan_wall_limit_is_read_and_checked():
    plan = load_plan(REPO / "results" / "plan.yaml")
    assert plan.settings.wall_limit == 600.0
    doc = {"campaign": {"wall_limit": 14400}, "jobs": [{"setting": "mg", "method": "heuristic", "seed": 0,
                                                        "reward": "heuristic"}]}
    assert parse_plan(doc).settings.wall_limit == 14400.0
    doc["campaign"]["wall_limit"] = 0
    with pytest.raises(CampaignError, match="wall_limit=0"):
        parse_plan(doc)
    with pytest.raises(CampaignError, match="--wall-limit"):
        CampaignConfig(wall_limit=-1.0)


def _blocks(text: str) -> list[str]:
    return re.findall(r"^```bash\n(.*?)^```", text, flags=re.S | re.M)


def test_doc_shell_blocks_are_valid_bash():
    blocks = _blocks(DOC.read_text(encoding="utf-8"))
    assert any("#SBATCH" in b for b in blocks), "docs/gpu.md lacks its SLURM example"
    for b in blocks:
        proc = subprocess.run(["bash", "-n"], input=b.replace("<the hash>", "HASH"), capture_output=True, text=True)
        assert proc.returncode == 0, f"{proc.stderr}\n{b}"


def test_doc_specloco_commands_parse():
    from specloco.cli import build_parser

    parser = build_parser()
    seen = set()
    for block in _blocks(DOC.read_text(encoding="utf-8")):
        for line in block.replace("\\\n", " ").splitlines():
            words = shlex.split(line, comments=True)
            if not words or words[0] != "specloco":
                continue
            words = [re.sub(r"\$\{?(\w+)\}?", r"X\1", w) for w in words[1:]]  # $RUN -> XRUN
            try:
                args = parser.parse_args(words)
            except SystemExit as exit_:  # argparse's exit on an unknown flag or a missing argument
                pytest.fail(f"docs/gpu.md: `{line.strip()}` does not parse (exit {exit_.code})")
            assert getattr(args, "func", None), line
            seen.add(" ".join(words[:2]))
    assert {"train --preset", "train --resume", "evaluate --policy", "campaign next", "campaign unpack"} <= seen


def test_doc_says_how_to_test_on_the_gpu():
    text = DOC.read_text(encoding="utf-8")
    assert "JAX_PLATFORMS ?= cpu" in text and "JAX_PLATFORMS=cuda" in text
    assert "requirements/lock-cuda12.txt" in text and "make wheelhouse" in text
    assert "scripts/gpu_run.sh OUTDIR" in text
