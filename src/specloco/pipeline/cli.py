"""``specloco run``: one command for a whole experiment."""

from __future__ import annotations

import argparse
import os

from specloco.vocab import SETTINGS


def _ints(text: str, flag: str) -> tuple[int, ...]:
    from specloco._cli import parse_number_list
    from specloco.pipeline.run import PipelineError

    return parse_number_list(text, flag, int, error=PipelineError, kind="an integer",
                             empty=f"{flag}: give at least one value, e.g. {flag} 1,5,10")


def register(subparsers) -> None:
    from specloco.pipeline.run import ALL_METHODS, PRESETS

    p = subparsers.add_parser(
        "run",
        help="run a whole experiment: specs -> expert data -> fit -> filter -> train -> evaluate -> report",
        description="Chains every stage for each setting and method, records each stage's inputs by content hash "
        "in RUN/manifest.json and skips stages that are up to date, so an interrupted run resumes (training "
        "continues from its last checkpoint). A method whose inputs are unavailable is skipped with the reason; "
        "a failing method does not stop the others. Writes RUN/report/report.md.",
    )
    p.add_argument("--preset", default="smoke", choices=sorted(PRESETS),
                   help="smoke: CPU, minutes, checks the pipeline; paper: GPU, the paper's scale (default smoke)")
    p.add_argument("--setting", default="mg", choices=(*SETTINGS, "both"), help="ga, mg or both (default mg)")
    p.add_argument("--methods", default=",".join(ALL_METHODS),
                   help=f"comma-separated subset of {','.join(ALL_METHODS)} (default: all)")
    p.add_argument("--windows", default=None, metavar="H,H,...",
                   help="train each STL method per robustness horizon H (e.g. 1,5,10,20,30) and report the H chosen "
                   "on validation seeds; default: each spec set's own H")
    p.add_argument("--signal-window", default="fixed", metavar="fixed|tied|N",
                   help="window of the window statistics (duty factor, flight share, sync errors) for the STL "
                   "methods: fixed (20 steps, default), tied (H + 1 per window H: expert data collected, fitted "
                   "and trained with it, as the paper's code sized them by H) or N steps")
    p.add_argument("--seeds", type=int, default=1, help="training seeds per method, pooled in evaluation (default 1)")
    p.add_argument("--seed", type=int, default=0, help="base seed (default 0)")
    p.add_argument("--spec", action="append", default=[], metavar="METHOD=FILE",
                   help="input for a method (repeatable): for an STL method a spec-set YAML or a recorded LLM JSON "
                   "output, e.g. qwen=qwen-mg.json; for t2r generated Text2Reward code (specloco generate-reward), "
                   "e.g. t2r=reward.py, used for every setting of the run. Without it t2r trains on the bundled "
                   "example code, which we wrote by hand, labelled 'T2R-<S> (hand-written stand-in)'")
    p.add_argument("--train-steps", type=int, default=None, help="training budget per policy (default: the preset's)")
    p.add_argument("--train-envs", type=int, default=None, help="training envs (default: the preset's)")
    p.add_argument("--speeds", default=None, help="evaluation speeds (default: the preset's)")
    p.add_argument("--rollouts", type=int, default=None, help="evaluation rollouts per speed (default: the preset's)")
    p.add_argument("--eval-steps", type=int, default=None, help="evaluation steps per rollout (default: the preset's)")
    p.add_argument("--no-video", action="store_true", help="no videos in the report")
    p.add_argument("--out", required=True, metavar="RUN", help="run directory (reused to resume)")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from rich.console import Console

    from specloco.eval.cli import parse_speeds
    from specloco.pipeline.run import PipelineError, RunConfig, run_pipeline

    specs = {}
    for item in args.spec:
        m, sep, path = item.partition("=")
        if not sep or not path.strip():
            raise PipelineError(f"--spec {item!r}: expected METHOD=FILE, e.g. qwen=qwen-mg.json")
        specs[m.strip()] = path.strip()
    cfg = RunConfig(
        out=args.out, preset=args.preset, settings=SETTINGS if args.setting == "both" else (args.setting,),
        methods=tuple(m.strip() for m in args.methods.split(",") if m.strip()),
        windows=_ints(args.windows, "--windows") if args.windows else None, seeds=args.seeds, seed=args.seed,
        signal_window=int(args.signal_window) if args.signal_window.isdigit() else args.signal_window,
        specs=specs, train_steps=args.train_steps, train_envs=args.train_envs,
        speeds=parse_speeds(args.speeds) if args.speeds else None, rollouts=args.rollouts, eval_steps=args.eval_steps,
        video=not args.no_video)
    console = Console(highlight=False)
    report, outcomes = run_pipeline(cfg, console=console)
    failed = [o for o in outcomes if o.status == "failed"]
    from rich.table import Table

    table = Table(title=f"stages of {args.out}")
    for col in ("stage", "status", "seconds"):
        table.add_column(col, justify="right" if col == "seconds" else "left")
    for o in outcomes:
        table.add_row(o.key, o.status, f"{o.seconds:.1f}" if o.status == "done" else "")
    console.print(table)
    if report is None:
        console.print("[red]no report was written[/red] (see the failures above)")
        return 1
    console.print(f"report: {report}")
    if failed:
        console.print(f"[red]{len(failed)} stage(s) failed[/red]; the report lists them")
        return 1
    return 0
