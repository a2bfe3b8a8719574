"""``specloco audit``: does a training reward rank the expert above the counterfactual behaviours?"""

from __future__ import annotations

import argparse
import functools
import sys

from specloco._cli import ConfigFlags, Flag, add_command, add_setting, console, output_path, parse_pairs, yaml_value
from specloco.vocab import parse_signal_window

_EPILOG = """\
examples:
  specloco audit human-mg-fitted --setting mg
  specloco audit --reward stl:human-mg-fitted --speeds 0.5,1.0,1.9 --out runs/audit-human-mg
  specloco audit --reward heuristic --setting mg --behaviours stand,slow_0.5x,fall --strict
  specloco audit --run runs/mg-human                  # the reward a training run was trained with
  specloco audit human-mg-fitted --reward-set termination_penalty=3 --horizon 30
  specloco audit --run runs/mg-gpt --behaviours stand,distilled,policy:runs/mg-gpt --speeds 0.7,1.0

behaviours: expert (always), stand, slow_0.5x, fast_1.5x, slow_0.8x, fast_1.2x (the near misses),
backwards, fall, and in the gait-aware setting other_gait:walking_trot|trot|bound; and trained policies,
policy:RUN_DIR or distilled, scored beside them but not ranked (does the reward prefer what training
drifted to?). Exit 0 on pass; on a failed ranking a warning (exit 0),
or exit 1 with --strict; bad input exits 2.
"""

@functools.cache
def _flags() -> ConfigFlags:
    """``audit``'s flags (:class:`~specloco.eval.audit.AuditConfig` lives beside the rollouts: loaded
    when ``audit`` is parsed)."""
    from specloco.eval.audit import AuditConfig, AuditError

    return ConfigFlags(AuditConfig, {
        "speeds": "commanded forward speeds in m/s, comma-separated",
        "behaviours": "behaviours to roll out, comma-separated (default: all of the setting; expert is always added)",
        "rollouts": "rollouts per behaviour and speed",
        "steps": "control steps (0.02 s each) per rollout: the budget the return per step is taken over",
        "warmup": "steps left out of the expert's tracking check",
        "seed": "base seed of the rollouts",
        "init_noise": "initial joint-angle perturbation U[-x, x] rad",
        "action_noise": "std of Gaussian noise on every behaviour's actions, as PPO's sampled rollouts (0: off)",
        "track_min_success": "the expert tracks a speed when this share of its rollouts succeed (±15 %%)",
        "preset": "training preset the reward's config starts from (its discount gives discounted_return)",
        "horizon": "STL robustness horizon H, as train --horizon (default: the spec set's)",
        "signal_window": Flag("W of the window statistics, as train --signal-window", metavar="fixed|tied|N",
                              parse=parse_signal_window),
    }, error=AuditError)


def register(subparsers) -> None:
    add_command(subparsers, "audit", _audit,
                "score the expert and counterfactual behaviours with a training reward: does it rank them right?",
                epilog=_EPILOG, arguments=_arguments)


def _arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("spec_set", nargs="?", default=None, metavar="SPECSET",
                   help="a spec set (bundled name or path) whose STL reward is audited; or use --reward")
    p.add_argument("--reward", default=None, metavar="REF",
                   help="the reward as train takes it: stl:SPECSET | heuristic | code:REWARD.py")
    add_setting(p, help="ga (gait-agnostic, also gait_agnostic) or mg (gait-aware, also gait_aware); default: the "
                "spec set's")
    p.add_argument("--run", default=None, metavar="RUN_DIR",
                   help="audit the reward of this training run (its config.yaml: reward, setting, horizon, overrides)")
    _flags().add_to(p, "speeds", "behaviours", "rollouts", "steps", "warmup", "seed", "init_noise", "action_noise",
                    "track_min_success", "horizon", "signal_window", "preset")
    p.add_argument("--reward-set", action="append", default=[], metavar="KEY=VALUE",
                   help="reward option by dotted key, as train --reward-set (repeatable)")
    p.add_argument("--env-set", action="append", default=[], metavar="KEY=VALUE",
                   help="env config override by dotted key, as train --env-set (repeatable)")
    p.add_argument("--out", default=None, metavar="DIR", help="write DIR/audit.json, audit.png and audit.md")
    p.add_argument("--strict", action="store_true", help="exit 1 when the expert does not rank first")
    p.add_argument("--json", action="store_true", help="print audit.json's content instead of the tables")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def _audit(args: argparse.Namespace) -> int:
    """Per commanded speed, roll out the scripted expert and counterfactual behaviours (stand, the expert
    commanded at 0.5x / 1.5x / minus the speed while the env keeps the speed, a fixed action that falls, the
    other regimes' gaits in the gait-aware setting) and score each with the training reward exactly as
    specloco train builds it (DR and pushes off). Reports the value (which ranks), the return per step and every reward term,
    and per speed whether the expert ranks first and by what margin; speeds the expert cannot track
    itself are listed, not judged."""
    from specloco.eval.audit import AuditConfig, AuditError, audit_reward, write_audit_dir

    values = _flags().values(args)
    if "behaviours" in values:
        values["behaviours"] = tuple(b for b in values["behaviours"] if b)
    rew = parse_pairs(args.reward_set, "--reward-set", error=AuditError, value=yaml_value)
    env = parse_pairs(args.env_set, "--env-set", error=AuditError, value=yaml_value)
    given = [x for x in (args.spec_set, args.reward, args.run) if x]
    if len(given) != 1:
        raise AuditError("give one reward: a SPECSET, --reward REF or --run RUN_DIR" if not given
                         else "give only one of SPECSET, --reward and --run")
    base = None
    if args.run:
        from specloco.train.rundir import read_run_config

        base = read_run_config(args.run)
        for flag, value in (("--setting", args.setting), ("--horizon", values.get("horizon")),
                            ("--signal-window", values.get("signal_window")), ("--preset", values.get("preset")),
                            ("--reward-set", rew), ("--env-set", env)):
            if value:
                raise AuditError(f"{flag} cannot be combined with --run (the run's config.yaml fixes the reward)")
    config = AuditConfig(**values, reward_overrides=rew, env_overrides=env)
    if args.out:
        output_path(args.out, "--out", folder=True)
    result = audit_reward(args.reward or args.spec_set, args.setting, config, base_config=base,
                          progress=not args.no_progress and not args.json)
    paths = write_audit_dir(result, args.out) if args.out else {}
    if args.json:
        print(result.to_json())
    else:
        _print(result)
        if paths:
            print(f"wrote {paths['json']}, {paths['plot'].name} and {paths['markdown'].name}")
    if result.passed:
        return 0
    if args.strict:
        print(f"error: reward audit failed: {result.summary}", file=sys.stderr)
        return 1
    print(f"warning: {result.summary}", file=sys.stderr)
    return 0


def _print(result) -> None:
    from rich.table import Table

    from specloco.eval.audit import EXPERT, _fmt

    out = console()
    p = result.protocol
    m = result.matrix("value")
    table = Table(title=f"{result.reward_name} ({result.setting}): value (mean discounted return-to-go, which ranks), "
                        f"{p['rollouts']} rollouts × {p['steps']} steps (bold: best at that speed)")
    table.add_column("behaviour")
    for v in result.speeds:
        table.add_column(f"{v:g}", justify="right")
    for i, b in enumerate(result.behaviours):
        cells = []
        for j, v in enumerate(result.speeds):
            x = m[i, j]
            text = _fmt(x)
            if x == x and x >= max(y for y in m[:, j] if y == y):
                text = f"[bold]{text}[/bold]"
            if b == EXPERT:
                colour = {"pass": "green", "fail": "red"}.get(result.verdict(v).status, "yellow")
                text = f"[{colour}]{text}[/{colour}]"
            cells.append(text)
        table.add_row(b, *cells)
    out.print(table)
    vt = Table(title="verdict per speed")
    for col in ("vx", "status", "expert", "best other", "margin", "expert vx", "expert success"):
        vt.add_column(col, justify="left" if col in ("status", "best other") else "right")
    for v in result.verdicts:
        ex = result.score(EXPERT, v.cmd_vx)
        colour = {"pass": "green", "fail": "red"}.get(v.status, "yellow")
        vt.add_row(f"{v.cmd_vx:g}", f"[{colour}]{v.status}[/{colour}]", _fmt(v.expert_value), v.runner_up,
                   _fmt(v.margin), "—" if ex.mean_vx != ex.mean_vx else f"{ex.mean_vx:.2f}", f"{ex.success_rate:.0%}")
    out.print(vt)
    for v in result.verdicts:
        if v.status == "untracked":
            out.print(f"[yellow]{v.cmd_vx:g} m/s not judged:[/] {v.reason}")
    out.print(f"[{'green' if result.passed else 'red'}]{result.summary}[/] ({result.wall_s:.0f} s of rollouts)")
