"""One process of a two-process toy training: python train_toy_distributed.py RUN_DIR PORT PROCESS_ID."""

from __future__ import annotations

import os
import sys
from pathlib import Path

os.environ["JAX_PLATFORMS"] = "cpu"
sys.path.insert(0, str(Path(__file__).resolve().parent))

from specloco.train.distributed import DistributedConfig, initialize  # noqa: E402


def main() -> int:
    run_dir, port, process_id = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    initialize(DistributedConfig(coordinator=f"127.0.0.1:{port}", num_processes=2, process_id=process_id))
    from train_toy import toy_factory

    from specloco.train import preset, train

    cfg = preset("smoke", num_envs=8, batch_size=8, num_minibatches=2, unroll_length=5, num_timesteps=400,
                 eval_every=200, episode_length=20, num_eval_envs=4, policy_hidden_layer_sizes=(16,),
                 value_hidden_layer_sizes=(16,))
    res = train(cfg, run_dir, env_factory=toy_factory(), progress=False)
    print(f"RESULT process={process_id} status={res.status} steps={res.steps} digest={res.params_digest}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
