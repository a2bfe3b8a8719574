"""The fault suite's training command: a short toy training (tests/train/train_toy.py's env, compiles in
seconds) into RUN_DIR, or, when RUN_DIR already holds a run, its resumption (``specloco train --out``
then ``specloco train --resume``, the documented way on after a kill): python train_fault_main.py RUN_DIR."""

from __future__ import annotations

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "train"))

from train_toy import toy_factory  # noqa: E402

from specloco.train import preset, resume, train  # noqa: E402

EVAL_EVERY = 80
BUDGET = 8 * EVAL_EVERY
"""Env steps: eight evaluations, each writing a checkpoint, metrics.csv, run.json and the policy."""


def main() -> int:
    run = Path(sys.argv[1])
    state = json.loads((run / "run.json").read_text()) if (run / "run.json").exists() else None
    if state is not None and state["status"] == "complete" and state["steps"] >= BUDGET:
        res = state  # an earlier start had finished the budget (a kill that came too late): nothing left to do
        print(f"RESULT status={res['status']} steps={res['steps']}", flush=True)
        return 0
    if state is not None:
        res = resume(run, env_factory=toy_factory(), progress=False)
    else:
        cfg = preset("smoke", num_envs=8, batch_size=8, num_minibatches=2, unroll_length=5, num_timesteps=BUDGET,
                     eval_every=EVAL_EVERY, episode_length=20, num_eval_envs=4, policy_hidden_layer_sizes=(16,),
                     value_hidden_layer_sizes=(16,))
        res = train(cfg, run, env_factory=toy_factory(), progress=False)
    print(f"RESULT status={res.status} steps={res.steps}", flush=True)
    return 0 if res.status == "complete" else 1


if __name__ == "__main__":
    sys.exit(main())
