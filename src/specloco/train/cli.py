"""``specloco train``: PPO on the joystick env with a heuristic, STL or code reward."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any

from specloco._cli import ConfigFlags, Flag, add_command, output_path, parse_pairs, setting_flag, yaml_value
from specloco.train.config import TrainConfig, TrainConfigError, to_dict
from specloco.train.distributed import DistributedConfig, from_environment, is_primary
from specloco.train.distributed import initialize as initialize_distributed
from specloco.train.distributed import validate as validate_distributed
from specloco.train.presets import PRESETS, preset
from specloco.vocab import parse_signal_window

_EPILOG = """\
examples:
  specloco train --reward heuristic --setting mg --preset smoke --steps 20000 --out runs/heur
  specloco train --reward stl:human-mg-fitted --setting mg --preset smoke --horizon 30 --out runs/stl
  specloco train --reward stl:human-mg-fitted --reward-set termination_penalty=2 --reward-set weights.pattern=0.5 ...
  specloco train --reward code:my_reward.py --setting ga --preset paper --steps 100000000 --out runs/t2r
  specloco train --init runs/distilled --reward stl:human-mg-fitted --set learning_rate=3e-5 --env-set curriculum.enabled=false --out runs/ft
  specloco train --init distilled --reward stl:human-mg-fitted --out runs/ft   # from the bundled distilled policy
  specloco train --resume runs/heur --steps 40000          # continue to 40 000 env steps
  specloco train --preset paper --time-budget 240 --out runs/gpu   # stop at the first evaluation after 4 min
  specloco train --preset paper --out runs/x --dry-run      # print the resolved config only

Run directory: config.yaml, run.json, metrics.csv, tb/ (TensorBoard), checkpoints/<step>/ and
policy.msgpack (load with specloco.train.load_policy). Ctrl-C writes a final checkpoint; --resume
continues from the last one with the step counter intact.
"""


_FLAGS = ConfigFlags(TrainConfig, {
    "reward": "heuristic | stl:<spec set name or path> | code:<reward.py>",
    "setting": setting_flag(),
    "num_timesteps": Flag("total env-step budget (brax rounds up to whole epochs)", flag="--steps"),
    "num_envs": Flag("parallel training envs (must divide batch_size*num_minibatches)", flag="--envs"),
    "seed": "PRNG seed",
    "horizon": "STL robustness horizon H (default: the spec set's)",
    "eval_every": "env steps between evaluations/checkpoints",
    "signal_window": Flag("W of the window statistics (duty factor, flight share, sync errors): fixed (20), tied "
                          "(H + 1, follows --horizon) or N steps; fit the spec set on data collected with the same W",
                          metavar="fixed|tied|N", parse=parse_signal_window),
    "time_budget": Flag("wall-clock seconds for this call, compilation included: training stops at the next "
                        "evaluation after them, writes its checkpoint and policy (status 'budget'; --resume "
                        "continues)", flag="--time-budget", metavar="SECONDS"),
    "init": Flag("start from this policy instead of fresh parameters: distilled (the bundled distilled policy of "
                 "the setting; distilled:SETTING), a specloco distill or train run directory (also policy:RUN_DIR), "
                 "a checkpoint folder or a policy file", metavar="distilled|RUN_DIR"),
}, error=TrainConfigError, presets=PRESETS)


def register(subparsers) -> None:
    p = add_command(subparsers, "train", _train,
                    "train a policy with brax PPO (heuristic | stl:SPECSET | code:REWARD.py reward)",
                    epilog=_EPILOG)
    _FLAGS.add_to(p, "reward", "setting")
    p.add_argument("--preset", default=None,
                   help=f"smoke (CPU check) | cpu (CPU training, 128 envs) | paper (GPU, the paper's PPO settings) "
                        f"(default {TrainConfig.preset})")
    _FLAGS.add_to(p, "num_timesteps", "num_envs", "seed", "horizon", "eval_every", "time_budget", "signal_window",
                  "init")
    p.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE",
                   help="any training-config field, e.g. --set learning_rate=1e-4 (VALUE is YAML; repeatable)")
    p.add_argument("--reward-set", action="append", default=[], metavar="KEY=VALUE",
                   help="reward option by dotted key, e.g. --reward-set step_scale=0.02, weights.safety=2, "
                        "reward_clip=[-100,1000], group_semantics=softmin:5 (STL); any HeuristicConfig field "
                        "(heuristic); see --dry-run for the resolved values (repeatable)")
    p.add_argument("--env-set", action="append", default=[], metavar="KEY=VALUE",
                   help="env config override by dotted key, e.g. --env-set noise.obs=0.001 (repeatable)")
    p.add_argument("--resume", default=None, metavar="RUN_DIR", help="continue this run from its last checkpoint")
    p.add_argument("--out", default=None, metavar="RUN_DIR", help="run directory to write (with --resume: default RUN_DIR)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    hosts = p.add_argument_group(
        "several hosts", "one process per host, all given the same --coordinator and --out (a shared folder; "
        "process 0 writes it); or JAX_COORDINATOR_ADDRESS / JAX_NUM_PROCESSES / JAX_PROCESS_ID")
    hosts.add_argument("--coordinator", default=None, metavar="HOST:PORT",
                       help="process 0's address and a free port, or 'auto' (SLURM, Open MPI, ... tell JAX)")
    hosts.add_argument("--num-processes", type=int, default=None, metavar="N", help="processes in the run")
    hosts.add_argument("--process-id", type=int, default=None, metavar="I", help="this process, 0 .. N-1")
    p.add_argument("--dry-run", action="store_true", help="print the resolved config and exit")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


def _use_compile_cache() -> None:
    if os.environ.get("JAX_COMPILATION_CACHE_DIR"):
        return
    import jax

    jax.config.update("jax_compilation_cache_dir", str(Path.home() / ".cache" / "specloco" / "jax"))


def _overrides(args: argparse.Namespace) -> dict[str, Any]:
    """The TrainConfig fields the command line changes (the preset holds the others)."""
    ov = _FLAGS.values(args)
    ov.update(_pairs(args.set, "--set"))
    env = _pairs(args.env_set, "--env-set")
    if env:
        ov["env_overrides"] = {**ov.get("env_overrides", {}), **env}
    rew = _pairs(args.reward_set, "--reward-set")
    if rew:
        ov["reward_overrides"] = {**ov.get("reward_overrides", {}), **rew}
    for k in ("policy_hidden_layer_sizes", "value_hidden_layer_sizes"):
        if isinstance(ov.get(k), list):
            ov[k] = tuple(ov[k])
    return ov


def _pairs(items: list[str], flag: str) -> dict[str, Any]:
    return parse_pairs(items, flag, error=TrainConfigError, value=yaml_value)


def _train(args: argparse.Namespace) -> int:
    """Train a joystick policy with brax PPO and write a run directory."""
    ov = _overrides(args)
    hosts = DistributedConfig(args.coordinator, args.num_processes, args.process_id)
    validate_distributed(from_environment(hosts))
    if args.resume and from_environment(hosts).requested:
        raise TrainConfigError("--resume of a multi-process run is not supported yet; resume it with one process")
    if args.resume:
        from specloco.train.ppo import resume
        from specloco.train.rundir import read_run_config

        stored = read_run_config(args.resume)
        if "init" in ov:
            ov["init"] = _policy_path(args, ov["init"], stored.setting)
        if args.preset is not None and args.preset != stored.preset:
            raise TrainConfigError(f"--preset {args.preset} does not match the run's preset {stored.preset!r}; "
                                   "a resumed run keeps its config (only --steps may change)")
        budget = ov.pop("num_timesteps", None)
        changes = {k: ov.pop(k) for k in ("time_budget",) if k in ov}
        if budget is not None:
            changes["num_timesteps"] = budget
        for key, value in ov.items():
            if getattr(stored, key) != value:
                raise TrainConfigError(f"cannot change {key} on --resume (run has {getattr(stored, key)!r}, "
                                       f"asked {value!r}); only --steps and --time-budget may change")
        if args.dry_run:
            _print_resolved(stored.replace(**changes) if changes else stored)
            return 0
        if args.out:
            output_path(args.out, "--out", folder=True)
        _use_compile_cache()
        result = resume(args.resume, num_timesteps=budget, time_budget=changes.get("time_budget"), out=args.out,
                        progress=not args.no_progress)
    else:
        if not args.out:
            raise TrainConfigError("--out RUN_DIR is required (or --resume RUN_DIR to continue a run)")
        cfg = preset(args.preset or TrainConfig.preset, **ov)
        if cfg.init is not None:
            cfg = cfg.replace(init=_policy_path(args, cfg.init, cfg.setting))
        if args.dry_run:
            _print_resolved(cfg)
            return 0
        output_path(args.out, "--out", folder=True)
        from specloco.train.ppo import train

        initialize_distributed(hosts)  # before the first JAX computation
        _use_compile_cache()
        result = train(cfg, args.out, progress=not args.no_progress and is_primary())
    if result.params_digest is not None:
        import jax

        print(f"process {jax.process_index()} of {jax.process_count()}: final parameters {result.params_digest}")
        if not is_primary():
            return 0
    summary = {"run_dir": str(result.run_dir), "status": result.status, "steps": result.steps,
               "checkpoint": None if result.checkpoint is None else str(result.checkpoint),
               "eval_episode_reward": result.metrics.get("eval/episode_reward"),
               "eval_avg_episode_length": result.metrics.get("eval/avg_episode_length"),
               "wall_s": round(result.wall_s, 1)}
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(f"{result.status}: {result.steps} env steps in {result.run_dir} "
              f"(eval episode reward {_fmt(summary['eval_episode_reward'])}, "
              f"length {_fmt(summary['eval_avg_episode_length'])}; {summary['wall_s']} s)")
    if result.status == "budget":
        print(f"time budget spent: stopped at {result.steps} env steps; continue with "
              f"specloco train --resume {result.run_dir}", file=sys.stderr)
    if result.status == "interrupted":
        print(f"interrupted: final checkpoint {result.checkpoint}; continue with "
              f"specloco train --resume {result.run_dir}", file=sys.stderr)
        return 130
    return 0


def _policy_path(args: argparse.Namespace, ref: str, setting: str) -> str:
    """``--init`` as a path: the bundled policy names (``distilled``) are resolved by the parser's
    ``policy_path`` (:func:`specloco.cli.policy_path`; the experts they live in sit above training)."""
    resolve = getattr(args, "policy_path", None)
    return resolve(ref, setting) if resolve is not None else ref


def _print_resolved(cfg) -> None:
    """``--dry-run``: the training config and the reward's resolved config, as ``config.yaml`` records them,
    but with the robustness horizon H the run uses (the STL reward's, else
    :func:`~specloco.stl.resolved_horizon`'s default) where the config leaves it open (``horizon: null``)."""
    from specloco.stl import resolved_horizon
    from specloco.train.envs import env_config, reward_record

    env_config(cfg)  # a bad --env-set fails here as it would in the run (EnvConfigError, exit 2)
    reward = reward_record(cfg)
    horizon = reward.get("horizon", resolved_horizon(cfg.horizon))
    if isinstance(reward.get("config"), dict) and "horizon" in reward["config"]:
        reward["config"]["horizon"] = horizon
    print(json.dumps({"train": {**to_dict(cfg), "horizon": horizon}, "reward": reward}, indent=2))


def _fmt(v) -> str:
    return "-" if v is None else f"{v:.4g}"
