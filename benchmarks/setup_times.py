"""How long the README's set-up commands take on a fresh clone: ``make test``, and optionally ``make demo``.

``measure`` clones this repository's HEAD into a temporary folder and runs there, as a new user would,
``make test`` (the venv built from the lock, a cold JAX compilation cache inside the clone) and, with
``--demo``, ``make demo`` after it (reusing that venv and cache, as a user who ran ``make test``
first would). It writes ``results/bench/setup-times.json``: each command's wall seconds and exit
status, pytest's own summary line (passed, skipped, failed, its seconds), the 1-minute load average
before and after each command (other work on the machine slows it), and where it was measured.
Uncommitted changes of the working tree are not measured (the clone is HEAD).

``render`` writes the README's ``<!-- setup-times:begin/end -->`` block from that file, so the
times the README quotes are the measured ones. Last line of ``measure``:

    RESULT make_test_s=<wall> pytest_s=<pytest's seconds> [make_demo_s=<wall>]

Usage: python benchmarks/setup_times.py [measure] [--demo] [--keep]
       python benchmarks/setup_times.py render [--readme README.md]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _provenance import RESULTS, ROOT, git_commit, provenance, replace_block

from specloco._io import atomic_write_text

RAW = RESULTS / "setup-times.json"
BLOCK = "setup-times"
_SUMMARY = re.compile(r"^(?:=+ )?(?P<body>\d+ (?:passed|failed|error)\b.*?) in (?P<seconds>[\d.]+)s", re.M)


def pytest_summary(output: str) -> dict | None:
    """Counts and seconds of pytest's last summary line in ``output`` (None if there is none), e.g.
    ``=== 1226 passed, 19 skipped in 393.12s (0:06:33) ===`` -> {passed: 1226, skipped: 19, seconds: 393.12}."""
    found = list(_SUMMARY.finditer(output))
    if not found:
        return None
    m = found[-1]
    counts = {word: int(n) for n, word in re.findall(r"(\d+) (passed|failed|skipped|errors?|xfailed|xpassed|deselected)",
                                                    m.group("body"))}
    return {**counts, "seconds": float(m.group("seconds"))}


def timed(command: list[str], cwd: Path, log: Path) -> dict:
    """Run ``command`` in ``cwd`` with its output to ``log``; wall seconds, exit status and load averages."""
    env = {k: v for k, v in os.environ.items() if k not in ("JAX_COMPILATION_CACHE_DIR", "VIRTUAL_ENV")}
    load_before = os.getloadavg()[0]
    t0 = time.monotonic()
    with log.open("w", encoding="utf-8") as out:
        rc = subprocess.run(command, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT).returncode
    wall = time.monotonic() - t0
    return {"command": " ".join(command), "wall_s": round(wall, 1), "exit": rc,
            "load_1min_before": round(load_before, 2), "load_1min_after": round(os.getloadavg()[0], 2)}


def measure(demo: bool, keep: bool) -> dict:
    commit = git_commit()
    clone = Path(tempfile.mkdtemp(prefix="specloco-setup-"))
    try:
        subprocess.run(["git", "clone", "--quiet", str(ROOT), str(clone / "repo")], check=True)
        repo = clone / "repo"
        figures = {}
        runs = [("make_test", ["make", "test"])] + ([("make_demo", ["make", "demo"])] if demo else [])
        for name, command in runs:
            log = clone / f"{name}.log"
            print(f"{name}: {' '.join(command)} in a fresh clone ...", flush=True)
            figures[name] = timed(command, repo, log)
            if name == "make_test":
                figures[name]["pytest"] = pytest_summary(log.read_text(encoding="utf-8", errors="replace"))
            print(f"  {figures[name]['wall_s']:.0f} s, exit {figures[name]['exit']}", flush=True)
            if figures[name]["exit"] != 0:
                print(log.read_text(encoding="utf-8", errors="replace")[-4000:], file=sys.stderr)
                break
    finally:
        if keep:
            print(f"kept {clone}")
        else:
            shutil.rmtree(clone, ignore_errors=True)
    argv = ["measure"] + (["--demo"] if demo else [])
    return {"provenance": provenance("setup_times.py", argv, commit=commit.removesuffix("+changes")),
            "figures": figures}


def block(data: dict) -> str:
    """The README's lines for the measured set-up times."""
    p, f = data["provenance"], data["figures"]
    lines = [f"Measured on a fresh clone of commit `{p['commit']}` on {p['date'][:10]} ({p['machine']}; "
             "`python benchmarks/setup_times.py measure --demo`, raw output `results/bench/setup-times.json`):", ""]
    test = f.get("make_test")
    if test:
        py = test.get("pytest")
        status = "" if test["exit"] == 0 else f", **exit {test['exit']}**"
        if py:
            counts = ", ".join(f"{py[k]} {k}" for k in ("passed", "skipped", "failed") if py.get(k))
            inside = f"the install from the lock, then {py['seconds']:.0f} s of pytest: {counts}"
        else:  # measured before the parser read pytest's -q summary line
            inside = "the install from the lock and the fast suite; pytest's own summary was not recorded"
        lines.append(f"- `make test`: {test['wall_s']:.0f} s ({inside}){status}; "
                     f"1-minute load {test['load_1min_before']:g} before.")
    d = f.get("make_demo")
    if d:
        status = "" if d["exit"] == 0 else f", **exit {d['exit']}**"
        lines.append(f"- `make demo` after it (the same venv and compilation cache): {d['wall_s']:.0f} s{status}; "
                     f"1-minute load {d['load_1min_before']:g} before.")
    return "\n".join(lines)


def render(readme: Path) -> None:
    data = json.loads(RAW.read_text(encoding="utf-8"))
    text = replace_block(readme.read_text(encoding="utf-8"), BLOCK, block(data),
                         f"`python benchmarks/setup_times.py render` from `results/bench/{RAW.name}`")
    atomic_write_text(readme, text)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("action", nargs="?", default="measure", choices=("measure", "render"),
                   help="default measure (what `make bench` runs: make test on a fresh clone, ~10 min on 2 cores)")
    p.add_argument("--demo", action="store_true", help="measure: also run make demo after make test")
    p.add_argument("--keep", action="store_true", help="measure: keep the clone and the logs")
    p.add_argument("--readme", default=str(ROOT / "README.md"), help="render: the README to update")
    args = p.parse_args()
    if args.action == "render":
        render(Path(args.readme))
        return
    data = measure(args.demo, args.keep)
    RESULTS.mkdir(parents=True, exist_ok=True)
    atomic_write_text(RAW, json.dumps(data, indent=2) + "\n")
    render(Path(args.readme))
    f = data["figures"]
    parts = [f"{k}_s={v['wall_s']:.0f}" for k, v in f.items()]
    if f.get("make_test", {}).get("pytest"):
        parts.insert(1, f"pytest_s={f['make_test']['pytest']['seconds']:.0f}")
    print("RESULT " + " ".join(parts))


if __name__ == "__main__":
    main()
