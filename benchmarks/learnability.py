"""Can PPO learn from the STL reward on a CPU? The same PPO settings and env-step budget per reward.

For each reward (default: ``heuristic``, ``stl:human-mg-fitted``, ``stl:paper-gpt55-mg-fitted``;
``--setting ga`` switches to the gait-agnostic trio) this trains one smoke-preset policy with the
same seed, envs and budget, then evaluates its first checkpoint (the untrained policy, step 0) and
its last with the evaluation protocol at vx_cmd = 0.5 and 1.0 m/s (deterministic actions, DR off).

Per reward it prints brax's evaluation episode length at the start and end of training (of the
preset's 200-step episodes), and per checkpoint and speed the survival rate, the share of rollouts
that ended in termination and the mean forward speed reached after the warm-up.

The question it answers: does the STL reward teach the robot to stay up at least as well as the
hand-designed reward? (As first shipped, without a termination cost, it taught the robot to fall:
episode length 156 → 9 steps.) Last line:

    RESULT <name>_end_over_start=<final / initial eval episode length>
           <name>_vs_heuristic=<final eval episode length / the heuristic's final> ...

for each STL reward; the targets are >= 1 and >= 0.9. Sized for <= 30 minutes on 2 cores.

Usage: python benchmarks/learnability.py [--setting mg|ga] [--steps 400000] [--envs 64]
       [--eval-every 100000] [--rollouts 8] [--eval-steps 200] [--seed 0] [--rewards A,B,...]
       [--out runs/learnability]
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import time
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".cache" / "jax"))

from specloco.eval import rollout as ro  # noqa: E402
from specloco.experts.actors import policy_actor  # noqa: E402
from specloco.train import preset  # noqa: E402
from specloco.train.ppo import METRICS_FILE, train  # noqa: E402

DEFAULT_REWARDS = {
    "mg": ("heuristic", "stl:human-mg-fitted", "stl:paper-gpt55-mg-fitted"),
    "ga": ("heuristic", "stl:human-ga-fitted", "stl:paper-gpt55-ga-fitted"),
}
SPEEDS = (0.5, 1.0)


def result_name(ref: str) -> str:
    """``stl:human-mg-fitted`` -> ``human_mg_fitted`` (a RESULT key)."""
    return ref.partition(":")[2].replace("-", "_") if ":" in ref else ref


def episode_lengths(run_dir: Path) -> tuple[float, float]:
    """(first, last) ``eval/avg_episode_length`` of a run's metrics.csv."""
    with open(run_dir / METRICS_FILE, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("eval/avg_episode_length")]
    return float(rows[0]["eval/avg_episode_length"]), float(rows[-1]["eval/avg_episode_length"])


def checkpoint_dirs(run_dir: Path) -> tuple[Path, Path]:
    """(first, last) checkpoint folders of a run."""
    found = sorted(p for p in (run_dir / "checkpoints").iterdir() if p.is_dir() and p.name.isdigit())
    return found[0], found[-1]


def protocol_figures(checkpoint: Path, setting: str, rollouts: int, steps: int, env) -> dict[str, dict[str, float]]:
    """speed -> survival, termination share and mean vx of one checkpoint under the eval protocol."""
    cfg = ro.EvalConfig(setting=setting, speeds=SPEEDS, rollouts=rollouts, steps=steps, warmup=50, seed=777)
    actor = policy_actor(checkpoint, obs_size=env.observation_size, rollouts=rollouts, name=checkpoint.name)
    result = ro.evaluate(actor, cfg, env=env, progress=False).result
    return {f"{s.cmd_vx:g}": {"survival": s.survival_rate, "terminated": 1.0 - s.survival_rate, "vx": s.vx_mean}
            for s in result.speeds}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--setting", choices=("mg", "ga"), default="mg")
    p.add_argument("--steps", type=int, default=400_000, help="env-step budget per reward")
    p.add_argument("--envs", type=int, default=64)
    p.add_argument("--eval-every", type=int, default=100_000)
    p.add_argument("--rollouts", type=int, default=8, help="protocol rollouts per speed and checkpoint")
    p.add_argument("--eval-steps", type=int, default=200, help="control steps per protocol rollout")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--rewards", default=None, help="comma-separated reward references (first: the reference)")
    p.add_argument("--out", default="runs/learnability", help="folder of the training runs (replaced)")
    args = p.parse_args()
    rewards = tuple(args.rewards.split(",")) if args.rewards else DEFAULT_REWARDS[args.setting]
    out = Path(args.out)
    shutil.rmtree(out, ignore_errors=True)
    env = ro.make_env(args.setting)
    figures: dict[str, dict] = {}
    for ref in rewards:
        t0 = time.monotonic()
        cfg = preset("smoke", reward=ref, setting=args.setting, num_timesteps=args.steps, num_envs=args.envs,
                     eval_every=args.eval_every, seed=args.seed)
        run_dir = out / result_name(ref)
        train(cfg, run_dir, progress=False)
        start_len, end_len = episode_lengths(run_dir)
        first, last = checkpoint_dirs(run_dir)
        start, end = (protocol_figures(c, args.setting, args.rollouts, args.eval_steps, env) for c in (first, last))
        figures[ref] = {"start_len": start_len, "end_len": end_len, "start": start, "end": end,
                        "wall_s": time.monotonic() - t0}
        print(f"{ref}: eval episode length {start_len:.1f} -> {end_len:.1f} (of {cfg.episode_length}) "
              f"in {figures[ref]['wall_s']:.0f} s", flush=True)
        for label, fig in (("start", start), ("end", end)):
            cells = "  ".join(f"vx_cmd {v}: survival {f['survival']:.0%} terminated {f['terminated']:.0%} "
                              f"vx {f['vx']:.3f}" for v, f in fig.items())
            print(f"    {label:5s} {cells}", flush=True)
    (out / "learnability.json").write_text(json.dumps(figures, indent=2))
    reference = figures[rewards[0]]["end_len"]
    parts = []
    for ref in rewards[1:]:
        f = figures[ref]
        name = result_name(ref)
        parts.append(f"{name}_end_over_start={f['end_len'] / f['start_len']:.3f}")
        parts.append(f"{name}_vs_{result_name(rewards[0])}={f['end_len'] / reference:.3f}")
    print("RESULT " + " ".join(parts))


if __name__ == "__main__":
    main()
