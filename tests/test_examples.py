"""examples/: each script runs at its defaults from a fresh folder (its --out default is relative to the
working directory) and writes what its docstring says."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
SCRIPTS = ("formula_robustness.py", "train_stl_reward.py", "evaluate_gait.py")


def run_example(name: str, cwd: Path, *args: str) -> tuple[str, float]:
    t0 = time.monotonic()
    proc = subprocess.run([sys.executable, str(EXAMPLES / name), *args], cwd=cwd, env=dict(os.environ),
                          capture_output=True, text=True, timeout=900)
    wall = time.monotonic() - t0
    assert proc.returncode == 0, f"{name} exited {proc.returncode}:\n{proc.stdout}\n{proc.stderr[-4000:]}"
    print(f"{name}: {wall:.1f} s")
    return proc.stdout, wall


def test_the_examples_use_the_public_api_only():
    """No private names (``_x``) imported from specloco, a --out option on each, and no machine paths."""
    for name in SCRIPTS:
        text = (EXAMPLES / name).read_text(encoding="utf-8")
        imports = [ln for ln in text.splitlines() if ln.startswith(("from specloco", "import specloco"))]
        assert imports, name
        assert not [ln for ln in imports if "._" in ln or " _" in ln.split("import", 1)[1]], name
        assert "--out" in text and "runs/examples/" in text, name
        assert "/work/" not in text and "/home/" not in text, name


def test_the_training_example_never_overwrites_a_run(tmp_path):
    import importlib.util

    spec = importlib.util.spec_from_file_location("train_stl_reward", EXAMPLES / "train_stl_reward.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert module.free_run_dir(tmp_path) == tmp_path / "run"
    (tmp_path / "run").mkdir()
    assert module.free_run_dir(tmp_path) == tmp_path / "run"  # empty: still free
    (tmp_path / "run" / "config.yaml").write_text("x")
    (tmp_path / "run-2").mkdir()
    (tmp_path / "run-2" / "run.json").write_text("x")
    assert module.free_run_dir(tmp_path) == tmp_path / "run-3"


@pytest.mark.slow
def test_formula_example(tmp_path):
    out, _ = run_example("formula_robustness.py", tmp_path)
    d = tmp_path / "runs" / "examples" / "formula"
    summary = json.loads((d / "summary.json").read_text())
    assert summary["robustness_at_1s"] > 0 > summary["robustness_last"]
    assert summary["first_violation_s"] == pytest.approx(2.0)
    rows = list(csv.DictReader((d / "robustness.csv").open()))
    assert len(rows) == summary["steps"] == 150 and set(rows[0]) == {"t_s", "vx", "vx_cmd", "robustness"}
    assert "robustness at the end:   -0.200 (violated)" in out


@pytest.mark.slow
def test_train_example(tmp_path):
    out, _ = run_example("train_stl_reward.py", tmp_path)
    run = tmp_path / "runs" / "examples" / "train" / "run"
    for f in ("config.yaml", "metrics.csv", "policy.msgpack"):
        assert (run / f).is_file(), f
    assert "horizon H = 10" in out and "status complete" in out and f"the run went to {Path('runs/examples/train/run')}" in out
    header = (run / "metrics.csv").read_text().splitlines()[0].split(",")
    assert "eval/episode_stl_group/tracking" in header and "eval/episode_stl/vx_tracking" in header


@pytest.mark.slow
def test_evaluate_example(tmp_path):
    out, _ = run_example("evaluate_gait.py", tmp_path)
    d = tmp_path / "runs" / "examples" / "evaluate"
    png = (d / "gait.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 1000
    metrics = json.loads((d / "eval" / "metrics.json").read_text())
    assert metrics["method"] and len(metrics["speeds"]) == 1 and metrics["speeds"][0]["cmd_vx"] == 1.0
    assert (d / "eval" / "traces" / "vx1.00.npz").is_file()
    assert "gait match" in out and "rollout 0:" in out
