"""Startup time of the ``specloco`` command: ``specloco --version`` and ``specloco --help``.

Each is run ``--repeats`` times (default 5) as a fresh process, the way a user runs it (the installed
``specloco`` script next to this interpreter, else ``python -m specloco``), after one untimed warm-up
run that fills the OS file cache; the median wall time of each counts. The stage ``cli`` modules
import no JAX, MJX or numpy, so both should take well under 0.5 s (on the shared 2-core machine they
took about 2 s idle and 5 s under load when every stage's CLI loaded JAX). Last line:
``RESULT version_s=<median> help_s=<median>``.

Usage: python benchmarks/cli_startup.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path


def command() -> list[str]:
    """How to start specloco: the console script beside this Python, else ``python -m specloco``."""
    script = Path(sys.executable).with_name("specloco")
    return [str(script)] if script.is_file() and os.access(script, os.X_OK) else [sys.executable, "-m", "specloco"]


def median_wall_s(argv: list[str], repeats: int) -> float:
    """Median wall time of ``repeats`` runs of ``argv`` (each must exit 0), after an untimed one."""
    times = []
    for i in range(repeats + 1):
        start = time.perf_counter()
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if i:
            times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="timed runs of each command (default 5)")
    args = parser.parse_args()
    base = command()
    label = "specloco" if len(base) == 1 else "python -m specloco"
    results = {}
    for name, flag in (("version", "--version"), ("help", "--help")):
        results[name] = median_wall_s([*base, flag], args.repeats)
        print(f"{label} {flag}: median {results[name]:.3f} s of {args.repeats} runs")
    print(f"RESULT version_s={results['version']:.3f} help_s={results['help']:.3f}")


if __name__ == "__main__":
    main()
