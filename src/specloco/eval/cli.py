"""``specloco evaluate`` and ``specloco report``."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from specloco._cli import parse_number_list
from specloco.eval.errors import EvalError
from specloco.vocab import SETTINGS, normalize_setting


def parse_speeds(text: str, flag: str = "--speeds") -> tuple[float, ...]:
    """``"0.3,0.5,1.0"`` -> (0.3, 0.5, 1.0).

    Raises:
      EvalError: an empty list or an item that is not a number.
    """
    return parse_number_list(text, flag, float, error=EvalError, kind="a number",
                             empty=f"{flag}: give at least one speed, e.g. {flag} 0.5,1.0,1.9")


def register(subparsers) -> None:
    from specloco.eval.rollout import PAPER_SPEEDS

    ev = subparsers.add_parser(
        "evaluate",
        help="evaluate a policy, the scripted expert or the oracle with the paper's protocol",
        description="Per commanded speed (vy = wz = 0), run R rollouts of T steps in MJX (vmap over rollouts, one "
        "compiled scan reused for every speed), deterministic actions and no domain randomisation by default. "
        "Rollouts differ by seed: an initial joint-angle perturbation (±--init-noise rad) and the env's "
        "observation noise. Writes EVAL_DIR/metrics.json, metrics.csv and traces/ (rollout 0 of each speed: "
        "metrics inputs, all signals, qpos for video).",
    )
    ev.add_argument("--policy", action="append", required=True, metavar="RUN_DIR|expert:scripted|oracle",
                    help="a training run directory, expert:scripted, or oracle; repeat --policy RUN_DIR to pool "
                    "several seeds of one method into one result")
    ev.add_argument("--setting", choices=SETTINGS, default=None,
                    help="ga (gait-agnostic) or mg (gait-aware); default: the policy's training setting")
    ev.add_argument("--speeds", default=",".join(f"{v:g}" for v in PAPER_SPEEDS),
                    help="commanded forward speeds in m/s, comma-separated (default: the paper's nine)")
    ev.add_argument("--rollouts", type=int, default=20, help="rollouts per speed (default 20)")
    ev.add_argument("--steps", type=int, default=500, help="control steps per rollout (default 500 = 10 s)")
    ev.add_argument("--warmup", type=int, default=50, help="steps excluded from tracking (default 50)")
    ev.add_argument("--seed", type=int, default=0, help="base seed of the rollouts (default 0)")
    ev.add_argument("--stochastic", action="store_true", help="sample policy actions instead of the mean action")
    ev.add_argument("--dr", action="store_true", help="domain randomisation (friction, kp) per rollout")
    ev.add_argument("--init-noise", type=float, default=0.05,
                    help="initial joint-angle perturbation U[-x, x] rad (default 0.05)")
    ev.add_argument("--obs-noise", type=float, default=None, help="observation noise U[-x, x] (default: env's 0.05)")
    ev.add_argument("--spec-set", default=None, metavar="SPECSET",
                    help="fitted spec set (path or bundled name) whose per-spec robustness is reported")
    ev.add_argument("--horizon", type=int, default=None, help="robustness horizon H for --spec-set (default: its own)")
    ev.add_argument("--oracle-experts", default=None, metavar="walking_trot=RUN,trot=RUN,bound=RUN",
                    help="with --policy oracle: the expert per regime (scripted or a run directory; default scripted)")
    ev.add_argument("--method", default=None, help="display name in tables (default: from the policy)")
    ev.add_argument("--window", type=int, default=None, help="horizon H the policy was trained with (for Tables III/IV)")
    ev.add_argument("--out", required=True, metavar="EVAL_DIR", help="output directory")
    ev.set_defaults(func=_evaluate)

    rp = subparsers.add_parser(
        "report",
        help="paper-style tables (Markdown/LaTeX/CSV), plots and videos from evaluation directories",
        description="Tables I/II shape (method blocks × speeds), Tables III/IV shape (method × H, when evaluations "
        "carry a window), CoT / survival / success vs speed, gait diagrams, per-spec robustness, training curves "
        "(--runs) and offscreen MP4 videos; REPORT_DIR/report.md links everything.",
    )
    rp.add_argument("eval_dirs", nargs="*", metavar="EVAL_DIR", help="evaluation directories (specloco evaluate)")
    rp.add_argument("--ablation", nargs="*", default=[], metavar="EVAL_DIR",
                    help="window-ablation evaluations for Tables III/IV (default: the EVAL_DIRs that carry a window)")
    rp.add_argument("--runs", nargs="*", default=[], metavar="RUN_DIR", help="training runs for training curves")
    rp.add_argument("--out", required=True, metavar="REPORT_DIR", help="output directory")
    rp.add_argument("--title", default="specloco evaluation report", help="report title")
    rp.add_argument("--gait-speeds", default=None, help="speeds of gait diagrams (default: 3 spread over the evaluated)")
    rp.add_argument("--video-speeds", default=None, help="speeds rendered to video (default: as --gait-speeds)")
    rp.add_argument("--no-video", action="store_true", help="skip videos")
    rp.add_argument("--note", action="append", default=[], help="a line for the report's notes (repeatable)")
    rp.set_defaults(func=_report)


def resolve_actor(ref: str, *, obs_size: int, rollouts: int, stochastic: bool = False,
                  oracle_experts: str | None = None):
    """An evaluation Actor from a CLI reference: RUN_DIR, ``expert:scripted`` or ``oracle``.

    Args:
      ref: the reference.
      obs_size: the evaluation env's observation size (``env.observation_size``).
      rollouts: rollouts per speed.
      stochastic: sample policy actions.
      oracle_experts: ``walking_trot=RUN,...`` for the oracle.

    Raises:
      EvalError: an unknown ``expert:`` name or a path that is not a run directory.
    """
    from specloco.eval import rollout as ro

    if ref == "oracle":
        from specloco.experts.oracle import oracle_actor, parse_oracle_experts

        return oracle_actor(parse_oracle_experts(oracle_experts), obs_size=obs_size, rollouts=rollouts,
                            stochastic=stochastic)
    if oracle_experts:
        raise EvalError("--oracle-experts is only used with --policy oracle")
    if ref.startswith("expert:"):
        name = ref[len("expert:"):]
        if name != "scripted":
            raise EvalError(f"--policy {ref}: unknown expert {name!r}; use expert:scripted, oracle or a run directory")
        return ro.scripted_actor()
    return ro.policy_actor(ref, obs_size=obs_size, rollouts=rollouts, stochastic=stochastic)


def infer_setting(refs: list[str]) -> str | None:
    """The training setting recorded in the first run directory among ``refs`` (None if none)."""
    from specloco.train.rundir import read_config

    for ref in refs:
        if ref == "oracle" or ref.startswith("expert:") or not Path(ref).is_dir():
            continue
        train = read_config(ref, required=False).get("train")
        s = train.get("setting") if isinstance(train, dict) else None
        if s is not None:
            return normalize_setting(s, default=str(s))
    return None


def _evaluate(args: argparse.Namespace) -> int:
    from rich.console import Console

    from specloco.eval import rollout as ro
    from specloco.eval.tables import fmt_cot, fmt_dominant, fmt_pct, fmt_speed

    setting = args.setting or infer_setting(args.policy)
    if setting not in SETTINGS:
        raise EvalError("--setting is needed (ga or mg): it could not be read from the policy's run directory")
    config = ro.EvalConfig(setting=setting, speeds=parse_speeds(args.speeds), rollouts=args.rollouts,
                           steps=args.steps, warmup=args.warmup, seed=args.seed, stochastic=args.stochastic,
                           dr=args.dr, init_noise=args.init_noise, obs_noise=args.obs_noise, horizon=args.horizon)
    if len(args.policy) > 1 and any(p == "oracle" or p.startswith("expert:") for p in args.policy):
        raise EvalError("pooling several --policy values works for run directories only")
    env = ro.make_env(setting, config.obs_noise)
    actors = [resolve_actor(p, obs_size=env.observation_size, rollouts=config.rollouts,
                            stochastic=config.stochastic, oracle_experts=args.oracle_experts) for p in args.policy]
    run = ro.evaluate(actors, config, method=args.method, spec_set=args.spec_set, window=args.window, env=env,
                      progress=True)
    ro.write_eval_dir(run, args.out)
    from rich.table import Table

    res = run.result
    table = Table(title=f"{res.method} ({setting}): {config.rollouts} rollouts × {config.steps} steps per speed")
    for col in ("vx", "CoT", "survival", "success", "mean vx", "gait", "match"):
        table.add_column(col, justify="left" if col in ("gait", "match") else "right")
    for s in res.speeds:
        table.add_row(fmt_speed(s.cmd_vx), fmt_cot(s.cot_mean, s.cot_std), fmt_pct(s.survival_rate),
                      fmt_pct(s.success_rate), "—" if s.vx_mean != s.vx_mean else f"{s.vx_mean:.2f}",
                      fmt_dominant(s), s.gait_match)
    console = Console(highlight=False)
    console.print(table)
    console.print(f"wrote {Path(args.out) / 'metrics.json'}, metrics.csv and traces/")
    return 0


def _report(args: argparse.Namespace) -> int:
    from specloco.eval.report import ReportConfig, build_report, count_outputs

    if not args.eval_dirs and not args.ablation:
        raise EvalError("give at least one EVAL_DIR (a directory written by `specloco evaluate`)")
    cfg = ReportConfig(title=args.title,
                       gait_speeds=parse_speeds(args.gait_speeds, "--gait-speeds") if args.gait_speeds else None,
                       video_speeds=parse_speeds(args.video_speeds, "--video-speeds") if args.video_speeds else None,
                       video=not args.no_video, notes=tuple(args.note))
    path = build_report(args.eval_dirs, args.out, runs=args.runs, ablation=args.ablation, config=cfg)
    n = count_outputs(args.out)
    print(f"wrote {path} ({n['tables']} tables, {n['plots']} plots, {n['videos']} videos)")
    return 0
