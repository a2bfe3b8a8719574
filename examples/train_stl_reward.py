"""A bundled fitted spec set as the STL reward, and a very short PPO training with it.

Loads the fitted human-written gait-aware spec set that ships with specloco, builds the STL reward
from it (per group: the soft minimum of its specs' robustness; groups weighted and summed), and
trains the smoke preset for a few thousand env steps. That checks the whole path; the policy does
not learn to walk in so few steps. Training for real is `specloco train --preset cpu|paper`.

    python examples/train_stl_reward.py [--out runs/examples/train] [--spec-set human-mg-fitted] [--steps 2560]

Writes the run directory OUT/run (config.yaml, metrics.csv, checkpoints/, policy.msgpack; the next
free OUT/run-N when OUT/run already holds a run) and prints where it went.
"""

from __future__ import annotations

import argparse
import os
from collections import Counter
from pathlib import Path

# Keep compiled programs between runs, as the specloco commands do: a second run skips most of the compile.
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(Path.home() / ".cache" / "specloco" / "jax"))

from specloco import stl, train  # noqa: E402 (after the cache setting)
from specloco.rewards.registry import make_reward  # noqa: E402


def free_run_dir(out: Path) -> Path:
    """OUT/run, or OUT/run-2, -3, ... when it is taken (a run directory is never overwritten)."""
    run, n = out / "run", 1
    while run.exists() and any(run.iterdir()):
        n += 1
        run = out / f"run-{n}"
    return run


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/examples/train", help="output folder (default: %(default)s)")
    parser.add_argument("--spec-set", default="human-mg-fitted",
                        help=f"a bundled spec set ({', '.join(stl.bundled_spec_sets())}) or a file "
                             "(default: %(default)s)")
    parser.add_argument("--steps", type=int, default=2560,
                        help="env steps; the smoke preset trains in batches of 1280 (default: %(default)s)")
    args = parser.parse_args(argv)

    spec_set = stl.load_spec_set(args.spec_set)
    groups = Counter(s.group for s in spec_set.active_specs)
    print(f"spec set {spec_set.name} ({spec_set.setting}): {len(spec_set.active_specs)} active specs, "
          + ", ".join(f"{n} {g}" for g, n in groups.items()))
    reward = make_reward(f"stl:{args.spec_set}", spec_set.setting)
    print(f"STL reward: groups {', '.join(reward.groups)}, horizon H = {reward.horizon}, "
          f"group semantics {reward.config.group_semantics}")

    cfg = train.preset("smoke", reward=f"stl:{args.spec_set}", setting=spec_set.setting,
                       num_timesteps=args.steps, eval_every=args.steps)
    run_dir = free_run_dir(Path(args.out))
    print(f"training {cfg.num_timesteps} env steps ({cfg.num_envs} envs) into {run_dir} "
          "(compiling the env and the PPO update takes most of the time)")
    result = train.train(cfg, run_dir, reward=reward, progress=False)

    print(f"status {result.status}: {result.steps} env steps in {result.wall_s:.0f} s")
    for key in ("eval/episode_reward", "eval/avg_episode_length"):
        if key in result.metrics:
            print(f"  {key} = {result.metrics[key]:.3f}")
    print(f"the run went to {result.run_dir}:")
    for p in sorted(result.run_dir.iterdir()):
        print(f"  {p.name}{'/' if p.is_dir() else ''}")
    print(f"evaluate it: specloco evaluate --policy {result.run_dir} --setting {spec_set.setting} --out EVAL_DIR")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
