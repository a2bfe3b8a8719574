"""``specloco campaign``: ``status``, ``next`` (one job: train + evaluate + ledger entry), ``unpack``
(packed entries, e.g. copied back from a GPU machine, into the ledger) and ``report`` (the README's
Results section)."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from specloco._cli import add_command, command_group

_PLAN = "results/plan.yaml"
_LEDGER = "results"


def register(subparsers) -> None:
    group = command_group(subparsers, "campaign", "the GPU results campaign: plan, ledger, next job, README tables",
                          dest="campaign_command")

    st = add_command(group, "status", _status, "list the plan's jobs: done, pending or blocked (and by what)")
    _common(st)
    st.add_argument("--json", action="store_true", help="print as JSON")

    nx = add_command(group, "next", _next, "train and evaluate the next pending job into a ledger entry")
    _common(nx)
    nx.add_argument("--out", default=None, metavar="DIR",
                    help="also write the entry packed as one file, and campaign.json, into this folder "
                         "(to copy back from the GPU machine; default: none)")
    nx.add_argument("--job", default=None, metavar="SETTING/METHOD/SEED", help="run this job instead of the next")
    nx.add_argument("--time-budget", type=float, default=None, metavar="SECONDS",
                    help="training wall-clock budget, compilation included (default: the plan's campaign.time_budget)")
    nx.add_argument("--steps", type=int, default=None, help="env-step budget (default: the plan's campaign.steps)")
    nx.add_argument("--wall-limit", type=float, default=None, metavar="SECONDS",
                    help="wall-clock seconds the whole job may take where it runs (e.g. the batch job's time "
                         "limit), which campaign.json's suggested budget fills (default: the plan's "
                         "campaign.wall_limit)")
    nx.add_argument("--work", default=None, metavar="DIR", help="keep the training run and evaluation here "
                    "(default: a temp folder, removed)")
    nx.add_argument("--rehearse", action="store_true",
                    help="CPU rehearsal: smoke preset, 20 000 steps, stop at the first evaluation, short "
                         "evaluation, a temp ledger unless --ledger is given")
    nx.add_argument("--progress", action="store_true", help="show the training progress bar")

    up = add_command(group, "unpack", _unpack, "put packed entries (ledger-*.tar.gz from `campaign next --out`) "
                     "into the ledger")
    up.add_argument("packs", nargs="+", metavar="PACK")
    up.add_argument("--ledger", default=_LEDGER, help=f"ledger root (default {_LEDGER})")
    up.add_argument("--replace", action="store_true", help="replace an entry that exists already")

    rp = add_command(group, "report", _report, "write the README's Results section from the ledger")
    rp.add_argument("ledger", nargs="?", default=_LEDGER, help=f"ledger root (default {_LEDGER})")
    rp.add_argument("--plan", default=None, help="plan file (default LEDGER/plan.yaml)")
    rp.add_argument("--readme", default="README.md", help="README to update between its Results markers")
    rp.add_argument("--print", action="store_true", help="print the section instead of writing the README")


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--plan", default=_PLAN, help=f"plan file (default {_PLAN})")
    p.add_argument("--ledger", default=None, help=f"ledger root (default {_LEDGER}; with --rehearse a temp folder)")


def _status(args: argparse.Namespace) -> int:
    """Every job of the plan, in order, with its state against the ledger: done (a whole entry),
    pending, or blocked (the unmet gate or missing input named); the first pending one is next."""
    from specloco.campaign.plan import job_states, load_plan

    plan = load_plan(args.plan)
    states = job_states(plan, Path(args.ledger or _LEDGER), Path("."))
    nxt = next((s.job.key for s in states if s.state == "pending"), None)
    if args.json:
        print(json.dumps([{"job": s.job.key, "label": s.job.label, "state": s.state, "unmet": list(s.unmet),
                           "next": s.job.key == nxt} for s in states], indent=2))
        return 0
    for s in states:
        mark = "->" if s.job.key == nxt else "  "
        why = f"  (needs {', '.join(s.unmet)})" if s.unmet else ""
        print(f"{mark} {s.state:8s} {s.job.key:22s} {s.job.label:14s} {s.job.reward}{why}")
    print(f"next: {nxt or 'none (every job is done or blocked)'}")
    return 0


def _next(args: argparse.Namespace) -> int:
    """Take the plan's next pending job (or --job), train it with the plan's preset under the time
    budget, evaluate it with the full protocol, and write its ledger entry whole (temp folder, then
    rename); with --out, also the entry as one tar file and campaign.json (phase times, compile time,
    steps/s, a suggested budget). Exit 0 with a note when nothing is pending."""
    import tempfile

    from specloco.campaign.run import CampaignConfig, run_next

    ledger = args.ledger
    if ledger is None:
        ledger = os.path.join(tempfile.mkdtemp(prefix="specloco-ledger-"), "results") if args.rehearse else _LEDGER
    install = os.environ.get("SPECLOCO_INSTALL_S")
    cfg = CampaignConfig(plan=Path(args.plan), ledger=Path(ledger), out=Path(args.out) if args.out else None,
                         work=Path(args.work) if args.work else None, job=args.job, rehearse=args.rehearse,
                         time_budget=args.time_budget, steps=args.steps, wall_limit=args.wall_limit,
                         progress=args.progress,
                         install_s=float(install) if install else None)
    _use_compile_cache()
    outcome = run_next(cfg)
    if outcome.job is None:
        print("nothing to do: every job of the plan is done or blocked (specloco campaign status)")
        return 0
    print(json.dumps(outcome.summary, indent=2))
    return 0


def _use_compile_cache() -> None:
    if os.environ.get("JAX_COMPILATION_CACHE_DIR"):
        return
    import jax

    jax.config.update("jax_compilation_cache_dir", str(Path.home() / ".cache" / "specloco" / "jax"))


def _unpack(args: argparse.Namespace) -> int:
    """Check each pack is one whole entry and move it into the ledger in one rename."""
    from specloco.campaign.ledger import unpack_entry

    for p in args.packs:
        print(f"{p} -> {unpack_entry(p, args.ledger, replace=args.replace)}")
    return 0


def _report(args: argparse.Namespace) -> int:
    """Regenerate the README's Results section (between its markers) from the ledger and the plan;
    jobs without an entry read "not yet trained"."""
    from specloco.campaign.plan import load_plan
    from specloco.campaign.report import render, update_readme

    plan = load_plan(args.plan or Path(args.ledger) / "plan.yaml")
    section = render(plan, args.ledger, ".")
    if args.print:
        print(section, end="")
        return 0
    print(f"wrote the Results section of {update_readme(args.readme, section)}")
    return 0
