"""The ``specloco`` command: one subcommand per pipeline stage.

Each stage package contributes its subcommands through a ``register(subparsers)`` function in its
``cli`` module, listed here in the order ``--help`` shows them. The ``cli`` modules import no JAX,
MJX or numpy (the handlers do), so building the parser, ``--help`` and ``--version`` are quick; the
conventions they share are in :mod:`specloco._cli`.
"""

from __future__ import annotations

import argparse
import sys

from specloco import __version__
from specloco._cli import Parser, name_flags
from specloco.errors import SpeclocoError


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="specloco",
        description="Specification-driven locomotion learning (PSTL specs -> STL rewards -> PPO in MJX).",
    )
    parser.add_argument("--version", action="version", version=f"specloco {__version__}")
    # the commands of a lower part (train) take the bundled policies of a higher one (experts) through this
    parser.set_defaults(policy_path=policy_path)
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for stage in _stages():
        stage.register(subparsers)
    return parser


def _stages():
    """The stage CLI modules, in ``--help`` order."""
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


def policy_path(ref: str, setting: str) -> str:
    """A policy to start from (``train --init``) as a path: ``distilled`` (the bundled policy of
    ``setting``) and ``distilled:SETTING`` are the bundled policy's folder, as ``evaluate --policy``
    takes them (:mod:`specloco.experts.reference`); ``policy:RUN_DIR`` is ``RUN_DIR``; other text is
    the path as given."""
    head, sep, rest = str(ref).strip().partition(":")
    if head == "distilled":
        from specloco.experts.reference import distilled_policy, parse_actor_ref

        return str(distilled_policy(parse_actor_ref(ref).setting if sep else setting).resolve())
    if head == "policy" and rest:
        return rest
    return str(ref)


def main(argv: list[str] | None = None) -> int:
    args = None
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            parser.print_help()
            return 2
        # before any stage work (a subcommand whose flags load JAX checked it while parsing), so a
        # mismatched install is one error naming the versions, not a traceback from deep inside MJX
        from specloco.versions import require_supported

        require_supported()
        code = args.func(args)
    except SpeclocoError as err:
        print(f"error: {name_flags(str(err), args)}", file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except OSError as err:  # a write no helper turned into DiskFullError (a library's own file): still one line
        from specloco._io import DiskFullError, is_disk_full

        if not is_disk_full(err):
            raise
        print(f"error: {DiskFullError(err.filename or 'a file', err)}", file=sys.stderr)
        return 2
    return int(code or 0)


if __name__ == "__main__":
    sys.exit(main())
