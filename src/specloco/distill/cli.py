"""``specloco distill``: DAgger from an expert into the PPO policy network."""

from __future__ import annotations

import argparse
import json

from specloco._cli import ConfigFlags, add_command, add_setting, output_path
from specloco.distill.config import DaggerConfig, DistillConfig, DistillError

_EPILOG = """\
examples:
  specloco distill --expert scripted --setting mg --out runs/distilled
  specloco distill --expert oracle --setting ga --iterations 4 --envs 32 --out runs/d-ga
  specloco distill --resume runs/distilled            # continue after an interruption
  specloco evaluate --policy runs/distilled --setting mg --out runs/distilled-eval
  specloco train --init runs/distilled --reward stl:human-mg-fitted --out runs/ft

The run directory is a training run's (config.yaml, run.json, metrics.csv, tb/, checkpoints/,
policy.msgpack) plus dagger/iter_<i>.npz, the aggregated (observation, expert action) pairs.
"""

STAGE_FLAGS = ConfigFlags(DistillConfig, {
    "expert": "scripted | oracle | a reference of specloco evaluate --policy (RUN_DIR, policy:RUN_DIR, ...)",
    "preset": "training preset the student's network sizes come from",
    "vx_max": "largest forward command of the rollouts, m/s",
    "domain_randomization": "no domain randomisation in the rollouts",
}, error=DistillError)

LOOP_FLAGS = ConfigFlags(DaggerConfig, {
    "iterations": "rollout + regression rounds",
    "envs": "parallel envs per rollout",
    "steps_per_iter": "control steps per rollout",
    "beta_decay": "the expert's share of the executed actions shrinks by this factor per iteration",
    "beta_min": "the expert's share never falls below this",
    "updates_per_iter": "gradient steps per iteration",
    "minibatch": "pairs per gradient step",
    "learning_rate": "Adam learning rate",
    "action_std": "standard deviation the policy head is fitted to (a fine-tuning run's exploration)",
    "eval_steps": "steps of the student-only rollout that measures survival each iteration",
    "seed": "PRNG seed",
}, error=DistillError)


def register(subparsers) -> None:
    p = add_command(subparsers, "distill", _distill,
                    "distil an expert (scripted | oracle | RUN_DIR) into a policy network with DAgger",
                    epilog=_EPILOG)
    add_setting(p, default="mg")
    STAGE_FLAGS.add_to(p)
    LOOP_FLAGS.add_to(p)
    p.add_argument("--out", default=None, metavar="RUN_DIR", help="run directory to write")
    p.add_argument("--resume", default=None, metavar="RUN_DIR", help="continue this distillation run")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--json", action="store_true", help="print the iterations as JSON")


def _distill(args: argparse.Namespace) -> int:
    """DAgger: roll out the student (mixed with the expert), label every visited state with the expert's
    action, regress the student on all pairs so far; writes a run directory that evaluate, collect and
    train --init take."""
    if (args.out is None) == (args.resume is None):
        raise DistillError("give --out RUN_DIR for a new run or --resume RUN_DIR to continue one")
    cfg = DistillConfig(**STAGE_FLAGS.values(args), setting=args.setting,
                        dagger=DaggerConfig(**LOOP_FLAGS.values(args)))
    from specloco.distill.run import distill, summary  # JAX and MJX load when the command runs, not for --help

    if args.out is not None:
        output_path(args.out, "--out", folder=True)
    run_dir = args.resume or args.out
    results = distill(cfg, run_dir, resume=args.resume is not None, progress=not args.no_progress)
    if args.json:
        print(json.dumps({"run_dir": str(run_dir), "iterations": summary(results)}, indent=2))
        return 0
    for r in results:
        print(f"iteration {r.iteration}: beta {r.beta:.3f}, {r.pairs} pairs, loss {r.loss:.4f}, "
              f"student survival {r.survival:.0%}")
    print(f"run directory: {run_dir}")
    return 0
