"""The ``specloco`` command: one subcommand per pipeline stage.

Each stage package contributes its subcommands through a ``register(subparsers)`` function in its
``cli`` module, listed here in the order ``--help`` shows them.
"""

from __future__ import annotations

import argparse
import sys

from specloco import __version__
from specloco.errors import SpeclocoError
from specloco.versions import require_supported


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="specloco",
        description="Specification-driven locomotion learning (PSTL specs -> STL rewards -> PPO in MJX).",
    )
    parser.add_argument("--version", action="version", version=f"specloco {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for stage in _stages():
        stage.register(subparsers)
    return parser


def _stages():
    """The stage CLI modules, in ``--help`` order. They load JAX and MJX, so they are imported after the
    version check, which then reports a mismatched install as an error instead of a traceback."""
    require_supported()
    from specloco.campaign import cli as campaign_cli
    from specloco.data import cli as data_cli
    from specloco.distill import cli as distill_cli
    from specloco.env import cli as env_cli
    from specloco.eval import audit_cli
    from specloco.eval import cli as eval_cli
    from specloco.fitting import cli as fitting_cli
    from specloco.llm import cli as llm_cli
    from specloco.pipeline import cli as pipeline_cli
    from specloco.stl import cli as stl_cli
    from specloco.train import cli as train_cli

    return (stl_cli, env_cli, llm_cli, data_cli, fitting_cli, train_cli, distill_cli, eval_cli, audit_cli,
            pipeline_cli, campaign_cli)


def main(argv: list[str] | None = None) -> int:
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            parser.print_help()
            return 2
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
