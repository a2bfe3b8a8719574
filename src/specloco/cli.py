"""The ``specloco`` command: one subcommand per pipeline stage.

Each stage package contributes its subcommands through a ``register(subparsers)`` function in its
``cli`` module; stages that are not installed are simply absent.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from specloco import __version__
from specloco.errors import SpeclocoError

_STAGE_MODULES = (
    "specloco.stl.cli",
    "specloco.env.cli",
    "specloco.llm.cli",
    "specloco.experts.cli",
    "specloco.data.cli",
    "specloco.fitting.cli",
    "specloco.train.cli",
    "specloco.eval.cli",
    "specloco.pipeline.cli",
)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="specloco",
        description="Specification-driven locomotion learning (PSTL specs -> STL rewards -> PPO in MJX).",
    )
    parser.add_argument("--version", action="version", version=f"specloco {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in _STAGE_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as err:
            if err.name and (name == err.name or name.startswith(err.name + ".")):
                # the stage does not exist (yet); a broken import inside it must surface
                continue
            raise
        module.register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        code = args.func(args)
    except SpeclocoError as err:
        print(f"error: {err}", file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    return int(code or 0)


if __name__ == "__main__":
    sys.exit(main())
