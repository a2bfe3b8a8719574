"""Bundle a ``specloco distill`` run as the package's distilled policy (``distilled:SETTING``).

Copies the run's policy file, config and metrics into ``src/specloco/experts/distilled/<setting>/``
and writes ``provenance.json``: the command that re-makes the run, the commit it was bundled at
(``git rev-parse HEAD``, ``+changes`` when ``src/`` had uncommitted changes), its seed, the
env-interface hash it was made for (checked when the policy is loaded), and the evaluation given with
``--eval``.

    python scripts/bundle_distilled.py runs/distilled --eval runs/distilled-eval
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import shutil
import subprocess
from pathlib import Path

from specloco._io import atomic_write_text
from specloco.distill.cli import LOOP_FLAGS, STAGE_FLAGS
from specloco.distill.config import DaggerConfig, DistillConfig
from specloco.experts.reference import DISTILLED_DIR
from specloco.train.init import interface_hash
from specloco.train.rundir import CONFIG_FILE, METRICS_FILE, POLICY_FILE, read_config, read_json
from specloco.vocab import normalize_setting


def command_of(distill: dict) -> str:
    """The ``specloco distill`` command line that reproduces a run's ``distill`` config (the flags whose
    values differ from the defaults, which are the recipe of the bundled policy)."""
    stage = DistillConfig(**{**distill, "dagger": DaggerConfig(**distill["dagger"])})
    flags = ["--expert", stage.expert, "--setting", normalize_setting(stage.setting)]
    flags += STAGE_FLAGS.argv(dataclasses.replace(stage, expert=DistillConfig.expert))  # --expert given above
    flags += LOOP_FLAGS.argv(stage.dagger)
    return " ".join(["specloco distill", *flags, "--out RUN_DIR"])


def bundle_commit() -> str:
    """HEAD of this checkout, with ``+changes`` when ``src/`` differs from it (the code that made the run
    may then not be that commit's); ``unknown (no git)`` where git or the repository is missing."""
    root = Path(__file__).resolve().parents[1]
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
        # the bundles themselves are not the code that made the run (a re-bundle must not count them)
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--", "src",
                                ":(exclude)src/specloco/experts/distilled"], capture_output=True,
                               text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown (no git)"
    return head + ("+changes" if dirty else "")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--eval", type=Path, default=None, help="a specloco evaluate directory of the run")
    args = ap.parse_args()
    doc = read_config(args.run_dir)
    setting = normalize_setting(doc["distill"]["setting"])
    out = DISTILLED_DIR / setting
    out.mkdir(parents=True, exist_ok=True)
    for name in (POLICY_FILE, CONFIG_FILE, METRICS_FILE):
        shutil.copyfile(args.run_dir / name, out / name)
    provenance = {
        "command": command_of(doc["distill"]),
        "commit": bundle_commit(),
        "seed": doc["distill"]["dagger"]["seed"],
        "interface_sha256": interface_hash(doc["env"]),
        "versions": doc.get("versions", {}),
        "steps": read_json(args.run_dir / "run.json").get("steps"),
    }
    if args.eval is not None:
        metrics = read_json(args.eval / "metrics.json")
        provenance["evaluation"] = {"protocol": metrics.get("protocol"), "speeds": [
            {k: s.get(k) for k in ("cmd_vx", "survival_rate", "success_rate", "vx_mean", "cot_mean", "dominant_gait", "gait_match")}
            for s in metrics.get("speeds", [])]}
    atomic_write_text(out / "provenance.json", json.dumps(provenance, indent=2) + "\n")
    print(f"bundled {args.run_dir} as distilled:{setting} in {out}")


if __name__ == "__main__":
    main()
