"""``specloco evaluate`` and ``specloco report``."""

from __future__ import annotations

import argparse
from pathlib import Path

from specloco._cli import ConfigFlags, Flag, add_command
from specloco.eval.errors import EvalError
from specloco.eval.report import ReportConfig, build_report, count_outputs
from specloco.eval.rollout import EvalConfig
from specloco.experts.reference import reference_setting, resolve_actor
from specloco.vocab import SETTINGS


_EVAL = ConfigFlags(EvalConfig, {
    "speeds": "commanded forward speeds in m/s, comma-separated",
    "rollouts": "rollouts per speed",
    "steps": "control steps (0.02 s each) per rollout",
    "warmup": "steps excluded from tracking",
    "seed": "base seed of the rollouts",
    "stochastic": "sample policy actions instead of the mean action",
    "dr": "domain randomisation (friction, kp) per rollout",
    "init_noise": "initial joint-angle perturbation U[-x, x] rad",
    "obs_noise": "observation noise U[-x, x] (default: env's 0.05)",
    "horizon": "robustness horizon H for --spec-set (default: its own)",
}, error=EvalError)

_REPORT = ConfigFlags(ReportConfig, {
    "title": "report title",
    "gait_speeds": "speeds of gait diagrams (default: 3 spread over the evaluated)",
    "video_speeds": "speeds rendered to video (default: as --gait-speeds)",
    "video": "skip videos",
    "notes": Flag("a line for the report's notes (repeatable)", flag="--note", repeat=True),
}, error=EvalError)


def register(subparsers) -> None:
    ev = add_command(subparsers, "evaluate", _evaluate,
                     "evaluate a policy, the scripted expert or the oracle with the paper's protocol")
    ev.add_argument("--policy", action="append", required=True, metavar="RUN_DIR|expert:scripted|oracle",
                    help="a training run directory, expert:scripted, or oracle; repeat --policy RUN_DIR to pool "
                    "several seeds of one method into one result")
    ev.add_argument("--setting", choices=SETTINGS, default=None,
                    help="ga (gait-agnostic) or mg (gait-aware); default: the policy's training setting")
    _EVAL.add_to(ev, "speeds", "rollouts", "steps", "warmup", "seed", "stochastic", "dr", "init_noise", "obs_noise")
    ev.add_argument("--spec-set", default=None, metavar="SPECSET",
                    help="fitted spec set (path or bundled name) whose per-spec robustness is reported")
    _EVAL.add_to(ev, "horizon")
    ev.add_argument("--oracle-experts", default=None, metavar="walking_trot=RUN,trot=RUN,bound=RUN",
                    help="with --policy oracle: the expert per regime (scripted or a run directory; default scripted)")
    ev.add_argument("--method", default=None, help="display name in tables (default: from the policy)")
    ev.add_argument("--window", type=int, default=None, help="horizon H the policy was trained with (for Tables III/IV)")
    ev.add_argument("--out", required=True, metavar="EVAL_DIR", help="output directory")

    rp = add_command(subparsers, "report", _report,
                     "paper-style tables (Markdown/LaTeX/CSV), plots and videos from evaluation directories")
    rp.add_argument("eval_dirs", nargs="*", metavar="EVAL_DIR", help="evaluation directories (specloco evaluate)")
    rp.add_argument("--ablation", nargs="*", default=[], metavar="EVAL_DIR",
                    help="window-ablation evaluations for Tables III/IV (default: the EVAL_DIRs that carry a window)")
    rp.add_argument("--runs", nargs="*", default=[], metavar="RUN_DIR", help="training runs for training curves")
    rp.add_argument("--out", required=True, metavar="REPORT_DIR", help="output directory")
    _REPORT.add_to(rp)


def _evaluate(args: argparse.Namespace) -> int:
    """Per commanded speed (vy = wz = 0), run R rollouts of T steps in MJX (vmap over rollouts, one
    compiled scan reused for every speed), deterministic actions and no domain randomisation by default.
    Rollouts differ by seed: an initial joint-angle perturbation (±--init-noise rad) and the env's
    observation noise. Writes EVAL_DIR/metrics.json, metrics.csv and traces/ (rollout 0 of each speed:
    metrics inputs, all signals, qpos for video)."""
    from rich.console import Console

    from specloco.eval import rollout as ro
    from specloco.eval.tables import COT_FLAG_NOTE, any_cot_flagged, fmt_dominant, fmt_pct, fmt_speed, speed_cot

    setting = args.setting or reference_setting(args.policy)
    if setting not in SETTINGS:
        raise EvalError("--setting is needed (ga or mg): it could not be read from the policy's run directory")
    config = EvalConfig(setting=setting, **_EVAL.values(args))
    if len(args.policy) > 1 and any(p == "oracle" or p.startswith("expert:") for p in args.policy):
        raise EvalError("pooling several --policy values works for run directories only")
    if args.oracle_experts and args.policy != ["oracle"]:
        raise EvalError("--oracle-experts is only used with --policy oracle")
    env = ro.make_env(setting, config.obs_noise)
    actors = [resolve_actor(f"oracle:{args.oracle_experts}" if args.oracle_experts else p,
                            obs_size=env.observation_size, rollouts=config.rollouts, stochastic=config.stochastic)
              for p in args.policy]
    run = ro.evaluate(actors, config, method=args.method, spec_set=args.spec_set, window=args.window, env=env,
                      progress=True)
    ro.write_eval_dir(run, args.out)
    from rich.table import Table

    res = run.result
    table = Table(title=f"{res.method} ({setting}): {config.rollouts} rollouts × {config.steps} steps per speed")
    for col in ("vx", "CoT", "survival", "success", "mean vx", "gait", "match"):
        table.add_column(col, justify="left" if col in ("gait", "match") else "right")
    for s in res.speeds:
        table.add_row(fmt_speed(s.cmd_vx), speed_cot(s), fmt_pct(s.survival_rate),
                      fmt_pct(s.success_rate), "—" if s.vx_mean != s.vx_mean else f"{s.vx_mean:.2f}",
                      fmt_dominant(s), s.gait_match)
    console = Console(highlight=False)
    console.print(table)
    if any_cot_flagged([res]):
        console.print(COT_FLAG_NOTE)
    console.print(f"wrote {Path(args.out) / 'metrics.json'}, metrics.csv and traces/")
    return 0


def _report(args: argparse.Namespace) -> int:
    """Tables I/II shape (method blocks × speeds), Tables III/IV shape (method × H, when evaluations
    carry a window), CoT / survival / success vs speed, gait diagrams, per-spec robustness, training
    curves (--runs) and offscreen MP4 videos; REPORT_DIR/report.md links everything."""
    if not args.eval_dirs and not args.ablation:
        raise EvalError("give at least one EVAL_DIR (a directory written by `specloco evaluate`)")
    path = build_report(args.eval_dirs, args.out, runs=args.runs, ablation=args.ablation,
                        config=ReportConfig(**_REPORT.values(args)))
    n = count_outputs(args.out)
    print(f"wrote {path} ({n['tables']} tables, {n['plots']} plots, {n['videos']} videos)")
    return 0
