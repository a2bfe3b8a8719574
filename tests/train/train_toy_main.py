"""Run a long toy training in a child process (for the Ctrl-C test): python train_toy_main.py RUN_DIR."""

from __future__ import annotations

import signal
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from train_toy import toy_factory  # noqa: E402

from specloco.train import preset, train  # noqa: E402

BUDGET = 80 * 40_000
"""Env steps: far more than the test waits for, so its Ctrl-C always lands mid-run (a cached toy epoch
takes milliseconds, and 400 of them once finished before the signal arrived)."""


def main() -> int:
    # Started from a background job of a non-interactive shell (`make test &` in a script), this process
    # inherits SIGINT ignored, and Python leaves it so; the test's Ctrl-C must reach it all the same.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    # test_adapter.py's tiny_config and toy, but for the budget: the programs its runs compiled are in
    # the persistent compilation cache
    cfg = preset("smoke", num_envs=8, batch_size=8, num_minibatches=2, unroll_length=5, num_timesteps=BUDGET,
                 eval_every=200, episode_length=20, num_eval_envs=4, policy_hidden_layer_sizes=(16, 16),
                 value_hidden_layer_sizes=(16,))
    res = train(cfg, sys.argv[1], env_factory=toy_factory(nan_every=4), progress=False)
    print(f"RESULT status={res.status} steps={res.steps}", flush=True)
    return 130 if res.status == "interrupted" else 0


if __name__ == "__main__":
    sys.exit(main())
