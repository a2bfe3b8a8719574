"""``specloco collect`` and ``specloco data validate``."""

from __future__ import annotations

import functools

from specloco._cli import ConfigFlags, Flag, add_command, command_group, console, output_path, setting_flag


@functools.cache
def _flags() -> ConfigFlags:
    """``collect``'s flags (:class:`~specloco.data.collect.CollectConfig` lives beside the env, so it is
    loaded when ``collect`` is parsed, not when the parser is built)."""
    from specloco.data.collect import CollectConfig, CollectError, parse_bands

    return ConfigFlags(CollectConfig, {
        "expert": "scripted, policy:RUN_DIR, distilled, ... (a reference of specloco evaluate --policy)",
        "setting": setting_flag(),
        "regime": "walking_trot | trot | bound | all",
        "trajectories": "trajectories per regime",
        "steps": "control steps per trajectory",
        "seed": "base seed",
        "bands": Flag("override a regime's commanded-vx band, e.g. trot=0.8,1.4 (repeatable)", flag="--band",
                      metavar="REGIME=LO,HI", repeat=True, parse=parse_bands),
        "batch": "trajectories simulated in parallel (default: all of a regime at once)",
        "window": Flag("control steps behind the window statistics (duty factor, flight share, sync errors); "
                       "train with the same W", flag="--signal-window", metavar="W"),
    }, error=CollectError)


def register(subparsers) -> None:
    add_command(subparsers, "collect", _collect,
                "collect expert trajectories (every registry signal per step) into a dataset folder",
                arguments=_collect_arguments)

    sub = command_group(subparsers, "data", "inspect and check expert datasets", "data_command")
    val = sub.add_parser("validate", help="check a dataset folder: files, hashes, shapes, NaN, regimes, metadata")
    val.add_argument("path", metavar="DATA_DIR")
    val.set_defaults(func=_validate)


def _collect_arguments(col) -> None:
    _flags().add_to(col)
    col.add_argument("--out", required=True, metavar="DATA_DIR", help="output folder (must not exist)")
    col.add_argument("--force", action="store_true", help="replace DATA_DIR if it exists")


def _validate(args) -> int:
    from rich.table import Table

    from specloco.data.dataset import load_dataset, summarize_dataset

    ds = load_dataset(args.path)
    table = Table(title=f"{args.path}: ok")
    for col in ("regime", "trajectories", "steps", "terminated", "vx_cmd range"):
        table.add_column(col)
    for row in summarize_dataset(ds):
        table.add_row(row["regime"], str(row["trajectories"]), str(row["steps"]), str(row["terminated"]),
                      f"{row['vx_cmd_min']:.3f} .. {row['vx_cmd_max']:.3f}")
    out = console()
    out.print(table)
    expert = (ds.meta.get("expert") or {}).get("id", "?")
    out.print(
        f"ok: {len(ds.signal_info)} signals, expert {expert!r}, format {ds.meta['format_version']}, "
        f"specloco {ds.meta.get('specloco_version', '?')}, data hash {ds.data_hash[:16]}"
    )
    return 0


def _collect(args) -> int:
    """Roll out an expert in the MJX joystick env: one forward-speed command per trajectory drawn
    uniformly from the regime's band (vy = wz = 0, domain randomisation off), all registry signals,
    command, regime, contacts and done per step; written atomically as DATA_DIR/<regime>.npz + meta.json."""
    from specloco.data.collect import CollectConfig, collect
    from specloco.data.dataset import load_dataset, summarize_dataset

    config = CollectConfig(**_flags().values(args))
    path = collect(config, output_path(args.out, "--out", folder=True), overwrite=args.force, progress=True)
    ds = load_dataset(path)
    for row in summarize_dataset(ds):
        print(f"{row['regime']}: {row['trajectories']} trajectories x {row['steps']} steps, "
              f"{row['terminated']} terminated early")
    print(f"wrote {path} (data hash {ds.data_hash[:16]})")
    return 0
