"""``specloco evaluate`` and ``specloco report``."""

from __future__ import annotations

import argparse
import functools
from pathlib import Path

from specloco._cli import ConfigFlags, Flag, add_command, add_setting, console, input_dir, output_path
from specloco.eval.errors import EvalError
from specloco.vocab import SETTINGS


@functools.cache
def _eval_flags() -> ConfigFlags:
    """``evaluate``'s protocol flags (:class:`~specloco.eval.rollout.EvalConfig` lives beside the MJX
    rollouts: loaded when ``evaluate`` is parsed)."""
    from specloco.eval.rollout import EvalConfig

    return ConfigFlags(EvalConfig, {
        "speeds": "commanded forward speeds in m/s, comma-separated",
        "rollouts": "rollouts per speed",
        "steps": "control steps (0.02 s each) per rollout",
        "warmup": "steps excluded from tracking",
        "seed": "base seed of the rollouts",
        "stochastic": "sample policy actions instead of the mean action",
        "dr": "domain randomisation (friction, kp) per rollout",
        "init_noise": "initial joint-angle perturbation U[-x, x] rad",
        "obs_noise": "observation noise U[-x, x] (default: env's 0.05)",
        "horizon": "robustness horizon H of --spec-set (default: its own), also recorded as the H the policy was "
                   "trained with for Tables III/IV (default: the policy's)",
    }, error=EvalError)


@functools.cache
def _report_flags() -> ConfigFlags:
    from specloco.eval.report import ReportConfig

    return ConfigFlags(ReportConfig, {
        "title": "report title",
        "gait_speeds": "speeds of gait diagrams (default: 3 spread over the evaluated)",
        "video_speeds": "speeds rendered to video (default: as --gait-speeds)",
        "video": "skip videos",
        "notes": Flag("a line for the report's notes (repeatable)", flag="--note", repeat=True),
    }, error=EvalError)


def register(subparsers) -> None:
    add_command(subparsers, "evaluate", _evaluate,
                "evaluate a policy, the scripted expert or the oracle with the paper's protocol",
                arguments=_evaluate_arguments)
    add_command(subparsers, "report", _report,
                "paper-style tables (Markdown/LaTeX/CSV), plots and videos from evaluation directories",
                arguments=_report_arguments)


def _evaluate_arguments(ev: argparse.ArgumentParser) -> None:
    flags = _eval_flags()
    ev.add_argument("--policy", action="append", required=True, metavar="RUN_DIR|distilled|expert:scripted|oracle",
                    help="a training run directory, distilled (the bundled distilled policy), expert:scripted, or "
                    "oracle; repeat --policy RUN_DIR to pool several seeds of one method into one result")
    add_setting(ev, help="ga (gait-agnostic, also gait_agnostic) or mg (gait-aware, also gait_aware); default: the "
                "policy's training setting")
    flags.add_to(ev, "speeds", "rollouts", "steps", "warmup", "seed", "stochastic", "dr", "init_noise", "obs_noise")
    ev.add_argument("--spec-set", default=None, metavar="SPECSET",
                    help="fitted spec set (path or bundled name) whose per-spec robustness is reported")
    flags.add_to(ev, "horizon")
    ev.add_argument("--oracle-experts", default=None, metavar="walking_trot=RUN,trot=RUN,bound=RUN",
                    help="with --policy oracle: the expert per regime (scripted or a run directory; default scripted)")
    ev.add_argument("--method", default=None, help="display name in tables (default: from the policy)")
    ev.add_argument("--out", required=True, metavar="EVAL_DIR", help="output directory")


def _report_arguments(rp: argparse.ArgumentParser) -> None:
    rp.add_argument("eval_dirs", nargs="*", metavar="EVAL_DIR", help="evaluation directories (specloco evaluate)")
    rp.add_argument("--ablation", nargs="*", default=[], metavar="EVAL_DIR",
                    help="horizon-ablation evaluations for Tables III/IV (default: the EVAL_DIRs that carry a horizon H)")
    rp.add_argument("--runs", nargs="*", default=[], metavar="RUN_DIR", help="training runs for training curves")
    rp.add_argument("--out", required=True, metavar="REPORT_DIR", help="output directory")
    _report_flags().add_to(rp)


def _evaluate(args: argparse.Namespace) -> int:
    """Per commanded speed (vy = wz = 0), run R rollouts of T steps in MJX (vmap over rollouts, one
    compiled scan reused for every speed), deterministic actions and no domain randomisation by default.
    Rollouts differ by seed: an initial joint-angle perturbation (±--init-noise rad) and the env's
    observation noise. Writes EVAL_DIR/metrics.json, metrics.csv and traces/ (rollout 0 of each speed:
    metrics inputs, all signals, qpos for video)."""
    from specloco.eval import rollout as ro
    from specloco.eval.rollout import EvalConfig
    from specloco.eval.tables import COT_FLAG_NOTE, any_cot_flagged, fmt_dominant, fmt_pct, fmt_speed, speed_cot
    from specloco.experts.reference import reference_setting, resolve_actor

    setting = args.setting or reference_setting(args.policy)
    if setting not in SETTINGS:
        raise EvalError("--setting is needed (ga or mg): it could not be read from the policy's run directory")
    config = EvalConfig(setting=setting, **_eval_flags().values(args))
    if len(args.policy) > 1 and any(p == "oracle" or p.startswith("expert:") for p in args.policy):
        raise EvalError("pooling several --policy values works for run directories only")
    if args.oracle_experts and args.policy != ["oracle"]:
        raise EvalError("--oracle-experts is only used with --policy oracle")
    output_path(args.out, "--out", folder=True)
    env = ro.make_env(setting, config.obs_noise)
    actors = [resolve_actor(f"oracle:{args.oracle_experts}" if args.oracle_experts else p,
                            obs_size=env.observation_size, rollouts=config.rollouts, stochastic=config.stochastic)
              for p in args.policy]
    run = ro.evaluate(actors, config, method=args.method, spec_set=args.spec_set, env=env,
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
    out = console()
    out.print(table)
    if any_cot_flagged([res]):
        out.print(COT_FLAG_NOTE)
    out.print(f"wrote {Path(args.out) / 'metrics.json'}, metrics.csv and traces/")
    return 0


def _report(args: argparse.Namespace) -> int:
    """Tables I/II shape (method blocks × speeds), Tables III/IV shape (method × H, when evaluations
    carry a horizon H), CoT / survival / success vs speed, gait diagrams, per-spec robustness, training
    curves (--runs) and offscreen MP4 videos; REPORT_DIR/report.md links everything."""
    if not args.eval_dirs and not args.ablation:
        raise EvalError("give at least one EVAL_DIR (a directory written by `specloco evaluate`)")
    from specloco.eval.report import ReportConfig, build_report, count_outputs

    for run in args.runs:
        input_dir(run, "--runs")
    output_path(args.out, "--out", folder=True)
    path = build_report(args.eval_dirs, args.out, runs=args.runs, ablation=args.ablation,
                        config=ReportConfig(**_report_flags().values(args)))
    n = count_outputs(args.out)
    print(f"wrote {path} ({n['tables']} tables, {n['plots']} plots, {n['videos']} videos)")
    return 0
