"""``specloco collect`` and ``specloco data validate``."""

from __future__ import annotations

from specloco.data.dataset import load_dataset, summarize_dataset
from specloco.vocab import DEFAULT_SIGNAL_WINDOW


def register(subparsers) -> None:
    col = subparsers.add_parser(
        "collect",
        help="collect expert trajectories (every registry signal per step) into a dataset folder",
        description="Roll out an expert in the MJX joystick env: one forward-speed command per trajectory drawn "
        "uniformly from the regime's band (vy = wz = 0, domain randomisation off), all registry signals, "
        "command, regime, contacts and done per step; written atomically as DATA_DIR/<regime>.npz + meta.json.",
    )
    col.add_argument("--expert", default="scripted", help="scripted (default) or policy:RUN_DIR")
    col.add_argument("--setting", default="mg", help="ga (gait-agnostic) or mg (gait-aware); default mg")
    col.add_argument("--regime", default="all", help="walking_trot | trot | bound | all (default all)")
    col.add_argument("--trajectories", type=int, default=50, help="trajectories per regime (default 50)")
    col.add_argument("--steps", type=int, default=500, help="control steps per trajectory (default 500)")
    col.add_argument("--seed", type=int, default=0, help="base seed (default 0)")
    col.add_argument("--band", action="append", default=[], metavar="REGIME=LO,HI",
                     help="override a regime's commanded-vx band, e.g. trot=0.8,1.4 (repeatable)")
    col.add_argument("--batch", type=int, default=None,
                     help="trajectories simulated in parallel (default: all of a regime at once)")
    col.add_argument("--signal-window", type=int, default=DEFAULT_SIGNAL_WINDOW, metavar="W",
                     help=f"control steps behind the window statistics (duty factor, flight share, sync errors); "
                          f"train with the same W (default {DEFAULT_SIGNAL_WINDOW})")
    col.add_argument("--out", required=True, metavar="DATA_DIR", help="output folder (must not exist)")
    col.add_argument("--force", action="store_true", help="replace DATA_DIR if it exists")
    col.set_defaults(func=_collect)

    data = subparsers.add_parser("data", help="inspect and check expert datasets")
    sub = data.add_subparsers(dest="data_command", metavar="COMMAND")
    val = sub.add_parser("validate", help="check a dataset folder: files, hashes, shapes, NaN, regimes, metadata")
    val.add_argument("path", metavar="DATA_DIR")
    val.set_defaults(func=_validate)
    data.set_defaults(func=lambda args: (data.print_help(), 2)[1])


def _validate(args) -> int:
    from rich.console import Console
    from rich.table import Table

    ds = load_dataset(args.path)
    table = Table(title=f"{args.path}: ok")
    for col in ("regime", "trajectories", "steps", "terminated", "vx_cmd range"):
        table.add_column(col)
    for row in summarize_dataset(ds):
        table.add_row(row["regime"], str(row["trajectories"]), str(row["steps"]), str(row["terminated"]),
                      f"{row['vx_cmd_min']:.3f} .. {row['vx_cmd_max']:.3f}")
    console = Console(highlight=False)
    console.print(table)
    expert = (ds.meta.get("expert") or {}).get("id", "?")
    console.print(
        f"ok: {len(ds.signal_info)} signals, expert {expert!r}, format {ds.meta['format_version']}, "
        f"specloco {ds.meta.get('specloco_version', '?')}, data hash {ds.data_hash[:16]}"
    )
    return 0


def _collect(args) -> int:
    from specloco.data.collect import CollectConfig, collect, parse_bands

    config = CollectConfig(
        expert=args.expert, setting=args.setting, regime=args.regime, trajectories=args.trajectories,
        steps=args.steps, seed=args.seed, bands=parse_bands(args.band), batch=args.batch, window=args.signal_window,
    )
    path = collect(config, args.out, overwrite=args.force, progress=True)
    ds = load_dataset(path)
    for row in summarize_dataset(ds):
        print(f"{row['regime']}: {row['trajectories']} trajectories x {row['steps']} steps, "
              f"{row['terminated']} terminated early")
    print(f"wrote {path} (data hash {ds.data_hash[:16]})")
    return 0
