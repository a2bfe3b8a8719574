"""``specloco env ...``: model info, the signal registry and quick rollouts."""

from __future__ import annotations

import argparse
import json
import os
import tempfile
from pathlib import Path

from specloco._cli import add_setting, command_group, console, output_path, parse_pairs
from specloco.env import EnvConfigError


def register(subparsers) -> None:
    sub = command_group(subparsers, "env", "the Barkour vB model and joystick env", "env_command", "SUBCOMMAND")

    info = sub.add_parser("info", help="print the robot model's numbers (mass, joints, actuators, feet, timing)")
    info.add_argument("--json", action="store_true", help="print JSON instead of a table")
    info.add_argument("--model-path", default=None,
                      help="MJCF to load instead of the bundled model (e.g. menagerie's scene_mjx.xml)")
    info.set_defaults(func=_info)

    sigs = sub.add_parser("signals", help="print the signal registry")
    sigs.add_argument("--format", choices=("table", "markdown", "json"), default="table", help="output format")
    sigs.set_defaults(func=_signals)

    ro = sub.add_parser("rollout", help="run K envs for N steps with a zero or random policy and summarise")
    ro.add_argument("--policy", choices=("zero", "random"), default="zero", help="the actions: zeros or uniform random")
    add_setting(ro, default="mg")
    ro.add_argument("--envs", type=int, default=16, help="parallel envs")
    ro.add_argument("--steps", type=int, default=500, help="control steps")
    ro.add_argument("--vx", type=float, default=None, help="fix the command to (vx, 0, 0) instead of sampling")
    ro.add_argument("--seed", type=int, default=0, help="PRNG seed")
    ro.add_argument("--no-dr", action="store_true", help="disable domain randomisation")
    ro.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="env config override by dotted key, e.g. --set noise.obs=0 (repeatable; VALUE is JSON or text)")
    ro.add_argument("--model-path", default=None, help="MJCF to load instead of the bundled model")
    ro.add_argument("--out", default=None, metavar="FILE.npz", help="write the trajectories to this .npz")
    ro.add_argument("--json", action="store_true", help="print the summary as JSON")
    ro.set_defaults(func=_rollout)


def _info(args: argparse.Namespace) -> int:
    from specloco.robot import load_model, model_info
    from specloco.versions import require_supported

    versions = require_supported()
    info = model_info(load_model(args.model_path))
    info["versions"] = {n: {"installed": v, "supported": versions.declared[n]} for n, v in versions.installed.items()}
    if args.json:
        print(json.dumps(info, indent=2))
        return 0
    from rich.table import Table

    con = console()
    t = Table(title=f"Barkour vB model ({args.model_path or 'bundled'})", show_header=False)
    rows = [
        ("total mass", f"{info['total_mass_kg']:.6f} kg"),
        ("nq / nv / nu", f"{info['nq']} / {info['nv']} / {info['nu']}"),
        ("actuator kp", ", ".join(sorted({f'{v:g}' for v in info['actuator_kp']}))),
        ("actuator bias", ", ".join(sorted({str([round(x, 4) for x in b]) for b in info['actuator_bias']}))),
        ("force range", ", ".join(sorted({str(r) for r in info['actuator_forcerange']})) + " N·m"),
        ("joint damping / armature", f"{info['joint_damping'][0]:g} / {info['joint_armature'][0]:g}"),
        ("foot radius", f"{info['foot_radius_m']:g} m"),
        ("foot friction", str(info["foot_friction"])),
        ("sim_dt / ctrl_dt", f"{info['sim_dt_s']:g} s / {info['ctrl_dt_s']:g} s"),
        ("home torso height", f"{info['home_torso_height_m']:.4f} m"),
        ("leg length (home / max)", f"{info['leg_length_home_m']:.4f} m / {info['leg_length_max_m']:.4f} m"),
        ("model hash", info["model_hash"]),
    ]
    for k, v in rows:
        t.add_row(k, v)
    con.print(t)
    j = Table(title="joints (model order)")
    for c in ("joint", "range (rad)", "ctrlrange (rad)"):
        j.add_column(c)
    for row in info["joints"]:
        j.add_row(row["name"], "[{:.5g}, {:.5g}]".format(*row["range"]), "[{:.5g}, {:.5g}]".format(*row["ctrlrange"]))
    con.print(j)
    v = Table(title="physics / learning stack")
    for c in ("package", "installed", "supported"):
        v.add_column(c)
    for name, row in info["versions"].items():
        v.add_row(name, row["installed"] or "(missing)", row["supported"] or "(not declared: source tree)")
    con.print(v)
    return 0


def _signals(args: argparse.Namespace) -> int:
    from specloco.catalog import SIGNALS, signals_markdown

    if args.format == "markdown":
        print(signals_markdown(), end="")
    elif args.format == "json":
        print(json.dumps([{"name": s.name, "unit": s.unit, "shape": list(s.shape), "kind": s.kind,
                           "description": s.description} for s in SIGNALS.values()], indent=2))
    else:
        from rich.markup import escape
        from rich.table import Table

        t = Table(title="signals")
        for c in ("name", "kind", "unit", "shape", "description"):
            t.add_column(c, overflow="fold")
        for s in SIGNALS.values():
            t.add_row(s.name, s.kind, s.unit, str(s.shape or "scalar"), escape(s.description))  # "[a != b]" is text
        console().print(t)
    return 0


def _json_or_text(text: str):
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text


def _rollout(args: argparse.Namespace) -> int:
    con = console()
    if args.envs < 1 or args.steps < 1:
        raise EnvConfigError(f"--envs and --steps must be >= 1, got {args.envs} and {args.steps}")
    out_path = Path(args.out) if args.out else None
    if out_path is not None and out_path.suffix != ".npz":
        raise EnvConfigError(f"--out must end in .npz, got {out_path}")
    if out_path is not None:
        output_path(out_path, "--out")
    from specloco.env.config import default_config, override_config
    from specloco.env.joystick import BarkourJoystick, rollout

    overrides = parse_pairs(args.set, "--set", error=EnvConfigError, value=_json_or_text)
    cfg = override_config(default_config(args.setting), overrides)
    env = BarkourJoystick(cfg, model_path=args.model_path)
    command = None if args.vx is None else (args.vx, 0.0, 0.0)
    with con.status(f"compiling and running {args.envs} envs x {args.steps} steps ({cfg.setting}, policy {args.policy})"):
        res = rollout(env, args.policy, num_envs=args.envs, steps=args.steps, seed=args.seed, dr=not args.no_dr,
                      command=command)
    summary = res.summary()
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        con.print(f"setting {cfg.setting}  policy {args.policy}  envs {summary['envs']}  steps {summary['steps']}  "
                  f"DR {'off' if args.no_dr else 'on'}")
        con.print(f"survival rate     {summary['survival_rate']:.3f}")
        con.print(f"mean base height  {summary['mean_base_height']:.4f} m (min {summary['min_base_height']:.4f} m)")
        con.print(f"mean vx           {summary['mean_vx']:+.4f} m/s (mean command {summary['mean_vx_cmd']:+.4f} m/s)")
        shares = "  ".join(f"{k} {v:.3f}" for k, v in summary["contact_pattern_share"].items() if v > 0)
        con.print(f"contact patterns  {shares}")
    if out_path is not None:
        import numpy as np

        arrays = {f"signals/{k}": v for k, v in res.signals.items()}
        arrays.update(qpos=res.qpos, done=res.done, alive=res.alive, command=res.command, gait_mode=res.gait_mode,
                      reward=res.reward)
        fd, tmp = tempfile.mkstemp(dir=out_path.parent, suffix=".npz.tmp")
        try:
            with os.fdopen(fd, "wb") as f:
                np.savez_compressed(f, **arrays)
            os.replace(tmp, out_path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        con.print(f"wrote {out_path}")
    return 0
