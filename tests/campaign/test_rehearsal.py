"""The GPU job script rehearsed on the CPU: ``scripts/gpu_run.sh --rehearse OUTDIR`` end to end (slow).

Smoke preset, a temp ledger, training stopped by its time budget at the first evaluation, a short
evaluation, the packed entry and campaign.json in OUTDIR; the pack then goes into a ledger here.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from specloco.campaign import ledger as lg

pytestmark = pytest.mark.slow
REPO = Path(__file__).resolve().parents[2]


def test_rehearsal_writes_a_whole_entry(tmp_path):
    out = tmp_path / "out"
    env = dict(os.environ, PYTHON=sys.executable, SPECLOCO_SITE=str(tmp_path / "site"))
    proc = subprocess.run(["bash", "scripts/gpu_run.sh", "--rehearse", str(out)], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stdout[-4000:] + proc.stderr[-4000:]
    assert "== machine facts" in proc.stdout and "== campaign next" in proc.stdout
    summary = json.loads((out / "campaign.json").read_text())
    assert summary["job"] == "mg/heuristic/0" and summary["status"] == "budget"
    assert summary["env_steps"] == 10_240 and summary["phases_s"]["train"] > 0
    assert (out / "machine-facts.txt").is_file() and (out / "gpu_run.log").is_file()
    # everything to copy back sits in OUTDIR itself: the log, the facts, campaign.json and the pack
    assert sorted(p.name for p in out.iterdir()) == sorted(
        ["gpu_run.log", "machine-facts.txt", "campaign.json", summary["pack"]])
    entry = lg.unpack_entry(out / summary["pack"], tmp_path / "results")
    assert lg.is_whole(entry)
    prov = lg.read_provenance(entry)
    assert prov["rehearsal"] is True and prov["device"]["backend"] == "cpu"
    assert prov["env_steps"] == 10_240 and "brax" in prov["packages"] and prov["source_sha256"]
