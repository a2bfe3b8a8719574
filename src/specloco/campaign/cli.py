"""``specloco campaign``: ``status``, ``next`` (one job: train + evaluate + ledger entry; ``--device
cpu`` for the plan's CPU jobs), ``unpack`` (packed entries, e.g. copied back from a GPU machine, into
the ledger) and ``report`` (the README's Results section)."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from specloco._cli import add_command, command_group, output_path
from specloco.campaign.protocol import DEVICES

_PLAN = "results/plan.yaml"
_LEDGER = "results"


def register(subparsers) -> None:
    group = command_group(subparsers, "campaign", "the results campaign (GPU and CPU jobs): plan, ledger, next job, "
                          "README tables", dest="campaign_command")

    st = add_command(group, "status", _status, "list the plan's jobs: done, pending or blocked (and by what); a CPU "
                     "job in progress says how far its kept run got")
    _common(st)
    st.add_argument("--device", choices=DEVICES, default=None, help="list only the jobs of this device "
                    "(default: all; the next job is named for each device)")
    st.add_argument("--work", default=None, metavar="DIR",
                    help="where CPU jobs' runs are kept, as given to `campaign next --work` "
                         "(default runs/campaign-cpu)")
    st.add_argument("--json", action="store_true", help="print as JSON")

    nx = add_command(group, "next", _next, "train and evaluate the next pending job of a device into a ledger entry "
                     "(a CPU job over as many calls as its time budget needs)")
    _common(nx)
    nx.add_argument("--device", choices=DEVICES, default=None,
                    help="take the next job of this device: gpu (the default; jax must see a GPU) or cpu (the "
                         "plan's device: cpu jobs, on jax's CPU backend; resumable: a call whose --time-budget is "
                         "spent keeps the run in runs/campaign-cpu/ and the next call continues it)")
    nx.add_argument("--out", default=None, metavar="DIR",
                    help="also write the entry packed as one file, and campaign.json, into this folder "
                         "(to copy back from the GPU machine; default: none)")
    nx.add_argument("--job", default=None, metavar="SETTING/METHOD/SEED", help="run this job instead of the next")
    nx.add_argument("--time-budget", type=float, default=None, metavar="SECONDS",
                    help="training wall-clock budget of this call, compilation included; training stops at the "
                         "first evaluation after it (default: the plan's campaign.time_budget; CPU jobs: the "
                         "time_budget of their cpu: block, else none; a CPU job stopped by it is continued by the "
                         "next call)")
    nx.add_argument("--steps", type=int, default=None,
                    help="env-step budget (default: the job's steps, else the plan's campaign.steps)")
    nx.add_argument("--wall-limit", type=float, default=None, metavar="SECONDS",
                    help="wall-clock seconds the whole job may take where it runs (e.g. the batch job's time "
                         "limit), which campaign.json's suggested budget fills (default: the plan's "
                         "campaign.wall_limit)")
    nx.add_argument("--work", default=None, metavar="DIR", help="keep the training run and evaluation here "
                    "(default: a temp folder, removed; CPU jobs: DIR/<setting>/<method>/<seed>/, default "
                    "runs/campaign-cpu/..., removed once the entry is written unless --work is given)")
    nx.add_argument("--rehearse", action="store_true",
                    help="CPU rehearsal of a GPU job: smoke preset, 20 000 steps, stop at the first evaluation, "
                         "short evaluation, a temp ledger unless --ledger is given")
    nx.add_argument("--progress", action="store_true", help="show the training progress bar")

    up = add_command(group, "unpack", _unpack, "put packed entries (ledger-*.tar.gz from `campaign next --out`) "
                     "into the ledger")
    up.add_argument("packs", nargs="+", metavar="PACK")
    up.add_argument("--ledger", default=_LEDGER, help=f"ledger root (default {_LEDGER})")
    up.add_argument("--replace", action="store_true", help="replace an entry that exists already")

    rp = add_command(group, "report", _report, "write the README's Results section from the ledger (GPU and CPU "
                     "entries in separate tables)")
    rp.add_argument("ledger", nargs="?", default=_LEDGER, help=f"ledger root (default {_LEDGER})")
    rp.add_argument("--plan", default=None, help="plan file (default LEDGER/plan.yaml)")
    rp.add_argument("--readme", default="README.md", help="README to update between its Results markers")
    rp.add_argument("--print", action="store_true", help="print the section instead of writing the README")


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--plan", default=_PLAN, help=f"plan file (default {_PLAN})")
    p.add_argument("--ledger", default=None, help=f"ledger root (default {_LEDGER}; with --rehearse a temp folder)")


def _status(args: argparse.Namespace) -> int:
    """Every job of the plan, in order, with its state against the ledger: done (a whole entry),
    pending, or blocked (the unmet gate or missing input named); the first pending job of each device
    is its next; a pending CPU job with a kept run says how many env steps it reached."""
    from specloco.campaign.plan import job_states, load_plan

    plan = load_plan(args.plan)
    states = [s for s in job_states(plan, Path(args.ledger or _LEDGER), Path("."))
              if args.device is None or s.job.device == args.device]
    nxt = {d: next((s.job.key for s in states if s.state == "pending" and s.job.device == d), None) for d in DEVICES}
    nexts = set(nxt.values())
    progress = {s.job.key: _kept_steps(s.job, args.work) for s in states
                if s.state == "pending" and s.job.device == "cpu"}
    if args.json:
        print(json.dumps([{"job": s.job.key, "label": s.job.label, "device": s.job.device,
                           "protocol": s.job.protocol, "state": s.state, "unmet": list(s.unmet),
                           "next": s.job.key in nexts, "kept_steps": progress.get(s.job.key)} for s in states],
                         indent=2))
        return 0
    for s in states:
        mark = "->" if s.job.key in nexts else "  "
        why = f"  (needs {', '.join(s.unmet)})" if s.unmet else ""
        kept = progress.get(s.job.key)
        if kept is not None:
            why += f"  (kept run at {kept} of {s.job.steps} env steps)"
        print(f"{mark} {s.state:8s} {s.job.device:3s} {s.job.key:22s} {s.job.label:14s} {s.job.reward}{why}")
    for d in DEVICES:
        if args.device in (None, d) and any(s.job.device == d for s in states):
            print(f"next {d}: {nxt[d] or 'none (every job is done or blocked)'}")
    for name, gate in plan.gates.items():
        v = gate.verdict(Path("."))
        print(f"gate {name}: {'holds' if v.holds else 'does not hold'}: {v.why}")
    return 0


def _kept_steps(job, work: str | None) -> int | None:
    """Env steps the kept run of a CPU job reached (None: no run kept in the work folder)."""
    from specloco.campaign.run import CampaignConfig, cpu_work_dir

    state = cpu_work_dir(CampaignConfig(work=Path(work) if work else None), job) / "run" / "run.json"
    try:
        return int(json.loads(state.read_text(encoding="utf-8")).get("steps", 0))
    except (OSError, ValueError, AttributeError):
        return None


def _next(args: argparse.Namespace) -> int:
    """Take the plan's next pending job of --device (or --job), train it with its protocol under the
    time budget, evaluate it with the plan's protocol, and write its ledger entry whole (temp folder,
    then rename); with --out, also the entry as one tar file and campaign.json (phase times, compile
    time, steps/s, a suggested budget). A CPU job stopped by its time budget writes no entry: the next
    call continues it. Exit 0 with a note when nothing is pending."""
    import tempfile

    from specloco.campaign.run import CampaignConfig, run_next

    for flag, path in (("--out", args.out), ("--work", args.work)):
        if path:
            output_path(path, flag, folder=True)
    ledger = args.ledger
    if ledger is None:
        ledger = os.path.join(tempfile.mkdtemp(prefix="specloco-ledger-"), "results") if args.rehearse else _LEDGER
    install = os.environ.get("SPECLOCO_INSTALL_S")
    cfg = CampaignConfig(plan=Path(args.plan), ledger=Path(ledger), out=Path(args.out) if args.out else None,
                         work=Path(args.work) if args.work else None, job=args.job, device=args.device,
                         rehearse=args.rehearse,
                         time_budget=args.time_budget, steps=args.steps, wall_limit=args.wall_limit,
                         progress=args.progress,
                         install_s=float(install) if install else None)
    _use_compile_cache()
    outcome = run_next(cfg)
    if outcome.job is None:
        print(f"nothing to do: every {args.device or 'gpu'} job of the plan is done or blocked "
              "(specloco campaign status)")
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
