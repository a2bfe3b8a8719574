"""Does PPO learn the *task* from a reward on a CPU? Tracking, not survival, in two protocols.

``finetune`` (protocol a): PPO from the bundled distilled policy (``experts/distilled/<setting>``)
for ``--steps`` env steps (default 10⁵) per reward with the settings ``specloco run --init`` uses
(smoke preset, learning rate 3e-5, no speed curriculum) on the ``cpu`` preset's batch shape (128 envs,
batch 128: ``FINE_TUNE_CPU_BATCH``), then the evaluation protocol at 0.3–1.6 m/s
(10 rollouts × 500 steps, seed 777, deterministic actions, DR off) for the distilled start and each
fine-tuned policy. Per reward and speed: survival, success (±15 % of the command after the 50-step
warm-up), mean forward speed and mean |vx − cmd| (the mean over rollouts of each rollout's
post-warm-up |mean vx − cmd|). The question: does the reward keep a walking policy walking at the
commanded speed? (The fitted STL reward of the first spec sets let it drift slow: 30 % success at
0.3 m/s and 0 % at 1.0 m/s.)

``scratch`` (protocol b): PPO from a random policy with the same budget per reward (default the
``cpu`` preset with Playground-like settings, 3 M env steps, a checkpoint every 10⁶), and the
protocol at 0.5 and 1.0 m/s (4 rollouts × 500 steps) on every checkpoint: mean forward speed
against env steps.

Each protocol writes its raw output (commit, date, machine, command, every figure) to
``results/bench/learnability-<protocol>-<setting>.json`` (a fine-tuning run with ``--seed k`` other
than 0: ``...-seed<k>.json``, summarised beside seed 0's table and in the README); ``render`` writes the tables of the benchmarks
docs page (``docs/benchmarks.md``) from those files between the
``<!-- learnability:<protocol>-<setting>:begin/end -->`` markers, each with the commit, date, machine and command it was measured with. Last line:

    RESULT <name>_min_success=<lowest success over the speeds> ...            (finetune)
    RESULT <name>_vx_<speed>=<mean vx at the last checkpoint> ...             (scratch)

Usage: python benchmarks/learnability.py finetune [--setting mg] [--rewards A,B,...] [--steps 100000]
       python benchmarks/learnability.py scratch [--setting mg] [--rewards A,B] [--steps 3000000]
       python benchmarks/learnability.py render [--page docs/benchmarks.md]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import sys
import textwrap
import time
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py
ROOT = Path(__file__).resolve().parents[1]
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(ROOT / ".cache" / "jax"))

from _provenance import RESULTS, provenance, replace_block  # noqa: E402
from specloco._io import atomic_write_text  # noqa: E402
from specloco.eval import rollout as ro  # noqa: E402
from specloco.experts.actors import policy_actor  # noqa: E402
from specloco.experts.reference import distilled_policy  # noqa: E402
from specloco.pipeline.config import FINE_TUNE_CPU_BATCH, FINE_TUNE_OVERRIDES  # noqa: E402
from specloco.train import preset  # noqa: E402
from specloco.train.ppo import train  # noqa: E402

PAGE = ROOT / "docs" / "benchmarks.md"  # where `render` writes the tables
README = ROOT / "README.md"  # and its fine-tuning bullet
DEFAULT_REWARDS = {
    ("finetune", "mg"): ("heuristic", "stl:human-mg-fitted", "stl:paper-gpt55-mg-fitted", "stl:paper-qwen36-mg-fitted"),
    ("scratch", "mg"): ("heuristic", "stl:human-mg-fitted"),
    ("finetune", "ga"): ("heuristic", "stl:human-ga-fitted", "stl:paper-gpt55-ga-fitted"),
    ("scratch", "ga"): ("heuristic", "stl:human-ga-fitted"),
}
FINETUNE_SPEEDS = (0.3, 0.5, 0.7, 1.0, 1.3, 1.6)
SCRATCH_SPEEDS = (0.5, 1.0)
SCRATCH_SETTINGS = {"episode_length": 1000, "discounting": 0.97, "entropy_cost": 0.01, "num_updates_per_batch": 4,
                    "unroll_length": 20}
"""The from-scratch protocol's PPO changes to the ``cpu`` preset, after MuJoCo Playground's Barkour
joystick settings (long episodes, γ 0.97, more entropy and updates): with the preset as it is, neither
reward's policy walked in 20 M steps."""
START = "distilled (before)"


def raw_path(protocol: str, setting: str, seed: int = 0) -> Path:
    """The raw output of a run: ``learnability-<protocol>-<setting>.json`` for seed 0 (the one the
    tables and gates read), ``...-seed<k>.json`` for a fine-tuning run with another seed."""
    suffix = f"-seed{seed}" if protocol == "finetune" and seed != 0 else ""
    return RESULTS / f"learnability-{protocol}-{setting}{suffix}.json"


def other_seeds(setting: str) -> list[dict]:
    """The fine-tuning raw outputs of seeds other than 0, by seed."""
    found = [json.loads(p.read_text(encoding="utf-8")) for p in RESULTS.glob(f"learnability-finetune-{setting}-seed*.json")]
    return sorted(found, key=lambda d: d["seed"])


def result_name(ref: str) -> str:
    """``stl:human-mg-fitted`` -> ``human_mg_fitted`` (a RESULT key)."""
    return ref.partition(":")[2].replace("-", "_") if ":" in ref else ref


def protocol(run_dir: Path, setting: str, speeds, rollouts: int, steps: int, env) -> dict[str, dict[str, float]]:
    """speed -> survival, success, mean vx and mean |vx − cmd| of a policy under the eval protocol."""
    cfg = ro.EvalConfig(setting=setting, speeds=tuple(speeds), rollouts=rollouts, steps=steps, warmup=50, seed=777)
    actor = policy_actor(run_dir, obs_size=env.observation_size, rollouts=rollouts, name=run_dir.name)
    result = ro.evaluate(actor, cfg, env=env, progress=False).result
    out = {}
    for s in result.speeds:
        errors = [abs(r.mean_vx - s.cmd_vx) for r in s.rollouts if math.isfinite(r.mean_vx)]
        out[f"{s.cmd_vx:g}"] = {"survival": s.survival_rate, "success": s.success_rate, "vx": s.vx_mean,
                                "abs_vx_error": sum(errors) / len(errors) if errors else math.nan}
    return out


def checkpoints(run_dir: Path) -> list[Path]:
    return sorted(p for p in (run_dir / "checkpoints").iterdir() if p.is_dir() and p.name.isdigit())


def finetune(args, out: Path, env) -> dict:
    start = distilled_policy(args.setting)
    figures = {START: protocol(start, args.setting, FINETUNE_SPEEDS, args.rollouts, args.eval_steps, env)}
    weights: dict[str, dict[str, float] | None] = {}
    report(START, figures[START])
    for ref in args.rewards:
        t0 = time.monotonic()
        cfg = preset("smoke", reward=ref, setting=args.setting, num_timesteps=args.steps, seed=args.seed,
                     init=str(start), **FINE_TUNE_OVERRIDES, **FINE_TUNE_CPU_BATCH)
        run_dir = out / result_name(ref)
        train(cfg, run_dir, progress=False)
        figures[ref] = protocol(run_dir, args.setting, FINETUNE_SPEEDS, args.rollouts, args.eval_steps, env)
        weights[ref] = group_weights(run_dir)
        report(f"{ref} ({time.monotonic() - t0:.0f} s)", figures[ref])
    return {"speeds": list(FINETUNE_SPEEDS), "steps": args.steps, "seed": args.seed, "rollouts": args.rollouts,
            "eval_steps": args.eval_steps, "settings": {"preset": "smoke", **FINE_TUNE_OVERRIDES, **FINE_TUNE_CPU_BATCH},
            "group_weights": weights, "figures": figures}


def group_weights(run_dir: Path) -> dict[str, float] | None:
    """The STL reward's group weights a training run used (its ``config.yaml``; None for other rewards)."""
    from specloco.train.rundir import read_config

    reward = read_config(run_dir).get("reward") or {}
    return dict((reward.get("config") or {}).get("weights") or {}) or None


def scratch(args, out: Path, env) -> dict:
    figures: dict[str, dict] = {}
    for ref in args.rewards:
        t0 = time.monotonic()
        cfg = preset("cpu", reward=ref, setting=args.setting, num_timesteps=args.steps, seed=args.seed,
                     eval_every=args.eval_every, **SCRATCH_SETTINGS)
        run_dir = out / result_name(ref)
        train(cfg, run_dir, progress=False)
        curve = {}
        for ckpt in checkpoints(run_dir):
            curve[str(int(ckpt.name))] = protocol(ckpt, args.setting, SCRATCH_SPEEDS, args.rollouts, args.eval_steps, env)
        figures[ref] = curve
        last = curve[max(curve, key=int)]
        report(f"{ref} at {max(map(int, curve))} steps ({time.monotonic() - t0:.0f} s)", last)
    return {"speeds": list(SCRATCH_SPEEDS), "steps": args.steps, "seed": args.seed, "rollouts": args.rollouts,
            "eval_steps": args.eval_steps, "settings": {"preset": "cpu", **SCRATCH_SETTINGS}, "figures": figures}


def report(label: str, fig: dict[str, dict[str, float]]) -> None:
    cells = "  ".join(f"{v}: surv {f['survival']:.0%} succ {f['success']:.0%} vx {f['vx']:.3f}" for v, f in fig.items())
    print(f"{label}\n    {cells}", flush=True)


# ------------------------------------------------------------------------------------------
# The benchmarks page's tables from the raw output


def _pct(x: float) -> str:
    return "–" if not math.isfinite(x) else f"{100 * x:.0f}"


def _num(x: float, digits: int = 2) -> str:
    return "–" if not math.isfinite(x) else f"{x:.{digits}f}"


def finetune_table(data: dict) -> str:
    speeds = [f"{s:g}" for s in data["speeds"]]
    lines = ["| Policy | " + " | ".join(f"{s} m/s" for s in speeds) + " |", "|---|" + "---|" * len(speeds)]
    for name, fig in data["figures"].items():
        label = name if name == START else f"+ `{name}`"
        cells = [f"{_pct(fig[s]['success'])} % / {_num(fig[s]['vx'])} / {_num(fig[s]['abs_vx_error'])}" for s in speeds]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def scratch_table(data: dict) -> str:
    speeds = [f"{s:g}" for s in data["speeds"]]
    lines = ["| Reward | env steps | " + " | ".join(f"mean vx at {s} (survival)" for s in speeds) + " |",
             "|---|---:|" + "---|" * len(speeds)]
    for name, curve in data["figures"].items():
        for step in sorted(curve, key=int):
            fig = curve[step]
            cells = [f"{_num(fig[s]['vx'], 3)} ({_pct(fig[s]['survival'])} %)" for s in speeds]
            lines.append(f"| `{name}` | {int(step):,} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


TABLES = {"finetune": finetune_table, "scratch": scratch_table}


def least_success(fig: dict) -> str:
    """``100 %`` or ``60 % at 1.3 m/s``: a reward's lowest success over the speeds, and where."""
    low = min(fig.values(), key=lambda f: f["success"])["success"]
    where = [s for s, f in fig.items() if f["success"] == low]
    return f"{_pct(low)} %" + ("" if low >= 1.0 else f" at {', '.join(where)} m/s")


def seeds_sentence(data: dict, seeds: list[dict]) -> str:
    """Per reward, the least success of each other seed's run (same settings), or '' without any."""
    seeds = [d for d in seeds if d.get("settings") == data.get("settings") and d.get("steps") == data.get("steps")]
    if not seeds:
        return " One seed; fine-tuning is seed-sensitive."
    names = ", ".join(str(d["seed"]) for d in seeds)
    parts = []
    for name in data["figures"]:
        if name == START:
            continue
        each = [least_success(d["figures"][name]) for d in seeds if name in d["figures"]]
        parts.append(f"`{name.partition(':')[2] or name}` {' / '.join(each)}")
    files = f"`results/bench/learnability-finetune-{data['setting']}-seed*.json`"
    return f" Seeds {names}, the same settings ({files}), least success over the speeds: " + "; ".join(parts) + "."


def readme_summary(data: dict, seeds: list[dict] = ()) -> str:
    """The README's bullet on fine-tuning: per reward, the speeds where success fell below 80 %, and the
    other seeds' least success."""
    p = data["provenance"]
    parts = []
    for name, fig in data["figures"].items():
        low = [f"{s} m/s ({_pct(f['success'])} %)" for s, f in fig.items() if f["success"] < 0.8]
        w = (data.get("group_weights") or {}).get(name) or {}
        label = "the distilled start" if name == START else f"`{name.partition(':')[2] or name}`"
        if w.get("tracking", 1.0) != 1.0:
            label += f" (tracking weight {w['tracking']:g})"
        parts.append(f"{label}: " + (f"below 80 % at {', '.join(low)}" if low else "≥ 80 % at every speed"))
    body = (f"- Fine-tuning that policy for {data['steps']:,} PPO steps with each reward (seed {data['seed']}, "
            f"{data['rollouts']} rollouts × {data['eval_steps']} steps at 0.3–1.6 m/s; commit `{p['commit']}`, "
            f"{p['date'][:10]}, `results/bench/learnability-finetune-{data['setting']}.json`): " + "; ".join(parts)
            + "." + seeds_sentence(data, list(seeds)))
    return "\n".join(textwrap.wrap(body, 104, subsequent_indent="  ", break_on_hyphens=False))


def render(page: Path, setting: str, readme: Path | None = README) -> None:
    """Rewrite the learnability blocks of ``page`` (default :data:`PAGE`) and the README's fine-tuning
    bullet (``readme``; None: leave it) from the raw outputs."""
    finetune_raw = RESULTS / f"learnability-finetune-{setting}.json"
    if readme is not None and finetune_raw.is_file():
        summary = readme_summary(json.loads(finetune_raw.read_text(encoding="utf-8")), other_seeds(setting))
        atomic_write_text(readme, replace_block(readme.read_text(encoding="utf-8"), "measured-finetune", summary,
                                                f"`python benchmarks/learnability.py render` from "
                                                f"`results/bench/{finetune_raw.name}`"))
    text = page.read_text(encoding="utf-8")
    for name, table in TABLES.items():
        path = RESULTS / f"learnability-{name}-{setting}.json"
        marker = f"learnability:{name}-{setting}"
        if not path.is_file() or f"<!-- {marker}:begin" not in text:
            continue
        data = json.loads(path.read_text(encoding="utf-8"))
        p = data["provenance"]
        body = (f"Measured {p['date'][:10]} at commit `{p['commit']}` on {p['machine']}: `{p['command']}`\n\n"
                f"{table(data)}")
        if name == "finetune":
            body += "\n\n" + textwrap.fill(seeds_sentence(data, other_seeds(setting)).strip(), 104,
                                            break_on_hyphens=False)
        text = replace_block(text, marker, body,
                             f"`python benchmarks/learnability.py render` from `results/bench/{path.name}`")
    atomic_write_text(page, text)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("protocol", nargs="?", default="finetune", choices=("finetune", "scratch", "render"),
                   help="default finetune (what `make bench` runs, ~25 min on 2 cores)")
    p.add_argument("--setting", choices=("mg", "ga"), default="mg")
    p.add_argument("--rewards", default=None, help="comma-separated reward references")
    p.add_argument("--steps", type=int, default=None, help="env steps per reward (finetune 100000, scratch 3000000)")
    p.add_argument("--eval-every", type=int, default=1_000_000, help="scratch: env steps between checkpoints")
    p.add_argument("--rollouts", type=int, default=None, help="protocol rollouts per speed (finetune 10, scratch 4)")
    p.add_argument("--eval-steps", type=int, default=500, help="control steps per protocol rollout")
    p.add_argument("--seed", type=int, default=0,
                   help="PPO seed; finetune with another seed than 0 writes learnability-finetune-<setting>-seed<k>.json")
    p.add_argument("--out", default="runs/learnability", help="folder of the training runs (replaced)")
    p.add_argument("--page", default=str(PAGE), help="render: the Markdown page to update (default docs/benchmarks.md)")
    args = p.parse_args()
    if args.protocol == "render":
        render(Path(args.page), args.setting)
        return
    args.rewards = tuple(args.rewards.split(",")) if args.rewards else DEFAULT_REWARDS[(args.protocol, args.setting)]
    args.steps = args.steps or (100_000 if args.protocol == "finetune" else 3_000_000)
    args.rollouts = args.rollouts or (10 if args.protocol == "finetune" else 4)
    out = Path(args.out) / f"{args.protocol}-{args.setting}"
    shutil.rmtree(out, ignore_errors=True)
    import jax

    meta = provenance("learnability.py", sys.argv[1:], backend=jax.devices()[0].platform)
    env = ro.make_env(args.setting)
    data = (finetune if args.protocol == "finetune" else scratch)(args, out, env)
    data = {"provenance": meta, "protocol": args.protocol, "setting": args.setting, **data}
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = raw_path(args.protocol, args.setting, args.seed)
    atomic_write_text(path, json.dumps(data, indent=2, allow_nan=True) + "\n")
    print(f"wrote {path.relative_to(ROOT)}")
    parts = []
    for ref, fig in data["figures"].items():
        if args.protocol == "finetune":
            key = "distilled" if ref == START else result_name(ref)
            parts.append(f"{key}_min_success={min(f['success'] for f in fig.values()):.2f}")
        else:
            last = fig[max(fig, key=int)]
            parts += [f"{result_name(ref)}_vx_{s}={f['vx']:.3f}" for s, f in last.items()]
    print("RESULT " + " ".join(parts))


if __name__ == "__main__":
    main()
