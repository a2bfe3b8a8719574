"""Child process of ``specloco run`` for one training stage (so a crash or kill stays in the child).

``python -m specloco.pipeline.worker train --run-dir DIR --config CONFIG.json [--resume]``

* without ``--resume``: ``specloco.train.train(TrainConfig(**CONFIG), DIR)``;
* with ``--resume``: ``specloco.train.resume(DIR, num_timesteps=CONFIG["num_timesteps"])``, continuing
  from the last checkpoint with the step counter intact.

Exit codes: 0 when the run is complete, 2 for a user error (message on stderr), 3 when the run was
interrupted (a final checkpoint is written by the training stage).
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import signal
import sys

from specloco.errors import SpeclocoError
from specloco.train import config as tconfig
from specloco.train import resume, train


def _die_with_parent() -> None:
    """Linux: get SIGTERM when the parent (``specloco run``) dies, so no orphan keeps writing into a run
    directory that the next invocation resumes. (Done here, not in a preexec_fn: forking a
    multithreaded JAX process to run Python code before exec can deadlock.)"""
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, int(signal.SIGTERM))  # PR_SET_PDEATHSIG
        if os.getppid() == 1:  # the parent died before prctl took effect
            sys.exit(3)
    except (OSError, AttributeError):
        pass


def main(argv: list[str] | None = None) -> int:
    _die_with_parent()
    ap = argparse.ArgumentParser(prog="python -m specloco.pipeline.worker")
    sub = ap.add_subparsers(dest="cmd", required=True)
    tr = sub.add_parser("train")
    tr.add_argument("--run-dir", required=True)
    tr.add_argument("--config", required=True, help="JSON file with TrainConfig fields")
    tr.add_argument("--resume", action="store_true")
    args = ap.parse_args(argv)
    try:
        with open(args.config, encoding="utf-8") as fh:
            raw = json.load(fh)
        cfg = tconfig.from_dict(raw, where=args.config)
        if args.resume:
            result = resume(args.run_dir, num_timesteps=cfg.num_timesteps)
        else:
            result = train(cfg, args.run_dir)
    except SpeclocoError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 3
    print(f"RESULT status={result.status} steps={result.steps} wall_s={result.wall_s:.1f}")
    return 0 if result.status == "complete" else 3


if __name__ == "__main__":
    sys.exit(main())
