"""A stand-in for ``python -m specloco.pipeline.worker`` (same arguments, no JAX).

``train --run-dir D --config C [--resume]``: a fresh run writes config.yaml, run.json and a checkpoint
(an empty params/ and meta.json) at step num_timesteps // 2; if the file ``D/../KILL_ONCE`` exists it
is removed and the process kills itself with SIGKILL right there (a crash mid-training). Otherwise (and
on ``--resume``) the run is completed: a checkpoint at num_timesteps, policy.msgpack, metrics.csv,
run.json status complete. Every call is appended to ``D/../calls.jsonl``.
"""

import argparse
import json
import os
import signal
import sys
from pathlib import Path


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("cmd")
    ap.add_argument("--run-dir", required=True)
    ap.add_argument("--config", required=True)
    ap.add_argument("--resume", action="store_true")
    a = ap.parse_args()
    rd = Path(a.run_dir)
    cfg = json.loads(Path(a.config).read_text())
    budget = int(cfg["num_timesteps"])
    with open(rd.parent / "calls.jsonl", "a") as fh:
        fh.write(json.dumps({"run_dir": rd.name, "resume": a.resume, "reward": cfg["reward"],
                             "horizon": cfg.get("horizon"), "signal_window": cfg.get("signal_window"),
                             "steps": budget}) + "\n")
    if a.resume:
        state = json.loads((rd / "run.json").read_text())
        assert state["status"] == "running", state
        start = state["steps"]
    else:
        assert not (rd / "run.json").exists(), "fresh training into a used run directory"
        rd.mkdir(parents=True, exist_ok=True)
        (rd / "config.yaml").write_text(json.dumps({"train": cfg}))
        half = budget // 2
        ck = rd / "checkpoints" / f"{half:012d}"
        (ck / "params").mkdir(parents=True)
        (ck / "meta.json").write_text(json.dumps({"step": half}))
        (rd / "run.json").write_text(json.dumps({"status": "running", "steps": half, "segments": [{"start_step": 0}]}))
        kill = rd.parent / "KILL_ONCE"
        if kill.exists():
            kill.unlink()
            os.kill(os.getpid(), signal.SIGKILL)
        start = 0
    ck = rd / "checkpoints" / f"{budget:012d}"
    (ck / "params").mkdir(parents=True, exist_ok=True)
    (ck / "meta.json").write_text(json.dumps({"step": budget}))
    (rd / "policy.msgpack").write_bytes(f"policy {cfg['reward']} {cfg.get('horizon')} {cfg['seed']}".encode())
    (rd / "metrics.csv").write_text(f"step,eval/episode_reward\n0,0.1\n{budget},0.5\n")
    segs = [{"start_step": 0}] + ([{"start_step": start}] if a.resume else [])
    (rd / "run.json").write_text(json.dumps({"status": "complete", "steps": budget, "segments": segs}))
    print(f"RESULT status=complete steps={budget}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
