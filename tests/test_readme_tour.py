"""The README's tour is a test: every command in the bash blocks between its ``<!-- tour:begin`` and
``<!-- tour:end -->`` markers runs verbatim, in order, in an empty temporary folder, with the venv's
``specloco`` and ``python`` first on PATH. A changed README is a changed test."""

from __future__ import annotations

import math
import os
import re
import shlex
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
BEGIN, END = "<!-- tour:begin", "<!-- tour:end -->"


def tour_commands(text: str) -> list[str]:
    """The tour's commands: each line of each ```bash block between the markers (a trailing ``\\`` joins
    the next line), blank lines and comment-only lines left out."""
    i, j = text.find(BEGIN), text.find(END)
    assert 0 <= i < j, "README.md lacks the tour markers"
    commands = []
    for block in re.findall(r"^```bash\n(.*?)^```", text[i:j], flags=re.S | re.M):
        pending = ""
        for line in block.splitlines():
            line = pending + line
            if line.endswith("\\"):
                pending = line[:-1] + " "
                continue
            pending = ""
            if line.strip() and not line.lstrip().startswith("#"):
                commands.append(line.strip())
        assert not pending, f"a tour command ends in a line continuation: {pending!r}"
    return commands


def test_the_tour_is_specloco_commands_at_tiny_scale():
    """Cheap checks of what the slow test runs: the tour exists, each command is the venv's specloco or
    python, none names an absolute path, and training and collection run at tiny scale."""
    commands = tour_commands(README.read_text(encoding="utf-8"))
    assert len(commands) >= 5
    for cmd in commands:
        words = shlex.split(cmd, comments=True)
        assert words[0] in ("specloco", "python"), cmd
        assert not any(w.startswith(("/", "~")) for w in words), f"absolute path in the tour: {cmd}"
    assert commands[0].startswith("specloco llm prompt") or "specloco.llm.examples" in commands[0]
    assert any(c.startswith("specloco llm import ") for c in commands)
    train = [c for c in commands if c.startswith("specloco train ")]
    assert train and all("--preset smoke" in c and "--steps" in c for c in train)
    for c in commands:
        m = re.search(r"--steps (\d+)", c)
        if m and c.startswith("specloco train "):
            assert int(m.group(1)) <= 20_000, c


@pytest.mark.slow
def test_readme_tour_runs_verbatim(tmp_path):
    commands = tour_commands(README.read_text(encoding="utf-8"))
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env.setdefault("JAX_PLATFORMS", "cpu")
    env.setdefault("JAX_COMPILATION_CACHE_DIR", str(REPO / ".cache" / "jax"))
    timings = []
    for cmd in commands:
        t0 = time.monotonic()
        proc = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], cwd=tmp_path, env=env,
                              capture_output=True, text=True, timeout=1200)
        timings.append((round(time.monotonic() - t0), cmd))
        assert proc.returncode == 0, (
            f"tour command failed (exit {proc.returncode}): {cmd}\n{(proc.stdout + proc.stderr)[-4000:]}")
    print("\n".join(f"{s:5d} s  {c}" for s, c in timings))
    for cmd in commands:
        if cmd.startswith("specloco train ") and "--reward stl:" in cmd:
            _check_stl_run(tmp_path / shlex.split(cmd)[shlex.split(cmd).index("--out") + 1])


def _check_stl_run(run: Path) -> None:
    """What an STL reward's training writes (the one CLI training of an STL reward in the suite): its
    resolved reward config, and every spec's and group's episode robustness in metrics.csv, finite."""
    import csv

    import yaml

    reward = yaml.safe_load((run / "config.yaml").read_text())["reward"]
    assert reward["ref"].startswith("stl:") and reward["config"]["step_scale"] > 0 and reward["horizon"] >= 1
    groups, specs = set(reward["config"]["weights"]), {s["spec"] for s in reward["specs"]}
    with (run / "metrics.csv").open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert rows, f"{run}: metrics.csv has no rows"
    cols = set(rows[-1])
    assert {f"eval/episode_stl_group/{g}" for g in groups} <= cols, sorted(cols)
    stl = {c for c in cols if c.startswith("eval/episode_stl/") and not c.endswith("_std")}
    assert stl == {f"eval/episode_stl/{s}" for s in specs}, sorted(stl)
    assert all(rows[-1][c] and math.isfinite(float(rows[-1][c])) for c in stl)


def test_the_shipped_example_answer_imports_whole_and_says_who_wrote_it(tmp_path):
    """The tour's first import: the example answer ships in the package, maps every predicate, and says
    that it is an example we wrote, not a model's output."""
    import json

    from specloco.llm.examples import NAMES, copy_example, example_path
    from specloco.llm.importers import import_llm_output

    path = example_path(NAMES[0])
    assert "not the output of any model" in json.loads(path.read_text(encoding="utf-8"))["about"]
    result = import_llm_output(copy_example(NAMES[0], tmp_path), "mg")
    counts = result.report.counts()
    assert counts["unmapped"] == 0 and counts["mapped"] == len(result.spec_set.specs) >= 10
    assert {s.mode for s in result.spec_set.specs} == {None, "walking_trot", "trot", "bound"}
