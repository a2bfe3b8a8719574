"""``specloco campaign next``: train and evaluate the plan's next pending job into a ledger entry.

One call does one job, in phases whose wall times the entry's provenance records:

1. ``select``: the first pending job of the plan against the ledger (or ``--job KEY``);
2. ``device``: jax's backend must be a GPU (``--rehearse``: the CPU is expected);
3. ``train``: ``specloco train`` with the plan's preset, env-step budget and ``time_budget``
   (stopped at the first evaluation after the budget; compilation included in the budget);
4. ``evaluate``: the full protocol (9 speeds × 20 rollouts × 500 steps) in the job's setting;
5. ``ledger``: the entry, written whole (:mod:`specloco.campaign.ledger`), then packed as one file
   under ``--out`` with ``campaign.json`` (the figures the next job's budget is sized from: compile
   time, steps/s, phase times, and a suggested ``time_budget`` and ``steps`` that fill the plan's
   ``wall_limit``).

``--rehearse`` runs the same path on the CPU with the ``smoke`` preset, a 20 000-step budget, a
time budget that stops training at its first evaluation, a short evaluation protocol and (unless
``--ledger`` is given) a temp ledger.
"""

from __future__ import annotations

import csv
import json
import math
import os
import shutil
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from specloco._io import atomic_write_text
from specloco.campaign import ledger as lg
from specloco.campaign import provenance as pv
from specloco.campaign.plan import PAPER_STEPS, CampaignError, Job, Plan, load_plan, next_job



@dataclass(frozen=True)
class Rehearsal:
    """What ``--rehearse`` replaces in the plan's campaign settings (a CPU-sized run of the same path)."""

    preset: str = "smoke"
    steps: int = 20_000
    eval_every: int = 10_000
    time_budget: float = 1.0
    speeds: tuple[float, ...] = (0.5, 1.0)
    rollouts: int = 2
    eval_steps: int = 100


@dataclass(frozen=True)
class CampaignConfig:
    """One ``specloco campaign next`` call.

    Attributes:
      plan: the plan file.
      ledger: the ledger root the job is chosen against and its entry written to.
      repo_root: the repository root (``file:`` needs, the source hash).
      out: where the packed entry and ``campaign.json`` are written (a folder to copy back from the GPU
        machine); None: nowhere.
      work: folder for the training run and the evaluation (None: a temp folder, removed after).
      job: run this job (``mg/heuristic/0``) instead of the next pending one.
      rehearse: CPU rehearsal (see :class:`Rehearsal`).
      time_budget, steps, wall_limit: override the plan's ``campaign`` values.
      install_s: seconds the offline install took (measured by ``scripts/gpu_run.sh``), for the record.
      progress: show the training progress bar.
    """

    plan: Path = Path("results/plan.yaml")
    ledger: Path = Path("results")
    repo_root: Path = Path(".")
    out: Path | None = None
    work: Path | None = None
    job: str | None = None
    rehearse: bool = False
    time_budget: float | None = None
    steps: int | None = None
    wall_limit: float | None = None
    install_s: float | None = None
    progress: bool = False
    rehearsal: Rehearsal = field(default_factory=Rehearsal)

    def __post_init__(self) -> None:
        if self.time_budget is not None and not (self.time_budget > 0 and math.isfinite(self.time_budget)):
            raise CampaignError(f"--time-budget {self.time_budget!r}: must be a number of seconds > 0")
        if self.steps is not None and (isinstance(self.steps, bool) or not isinstance(self.steps, int)
                                       or self.steps < 1):
            raise CampaignError(f"--steps {self.steps!r}: must be an integer >= 1")
        if self.wall_limit is not None and not (self.wall_limit > 0 and math.isfinite(self.wall_limit)):
            raise CampaignError(f"--wall-limit {self.wall_limit!r}: must be a number of seconds > 0")


@dataclass(frozen=True)
class JobOutcome:
    """What ``campaign next`` did: the job (None: nothing pending), its entry, pack and figures."""

    job: Job | None
    entry: Path | None = None
    pack: Path | None = None
    summary: dict[str, Any] = field(default_factory=dict)


def job_train_config(job: Job, plan: Plan, cfg: CampaignConfig):
    """The :class:`~specloco.train.config.TrainConfig` of ``job`` under ``cfg`` (rehearsal applied)."""
    from specloco.train.presets import preset

    s = plan.settings
    r = cfg.rehearsal if cfg.rehearse else None
    name = r.preset if r else s.preset
    steps = cfg.steps or (r.steps if r else s.steps)
    budget = cfg.time_budget or (r.time_budget if r else s.time_budget)
    eval_every = r.eval_every if r else s.eval_every
    over: dict[str, Any] = dict(reward=job.reward, setting=job.setting, seed=job.seed, horizon=job.horizon,
                                num_timesteps=steps, eval_every=eval_every, time_budget=float(budget))
    over.update(job.train)
    return preset(name, **over)


def eval_config(job: Job, plan: Plan, cfg: CampaignConfig):
    """The evaluation protocol of ``job`` (the plan's, or the rehearsal's)."""
    from specloco.eval.rollout import EvalConfig

    s = plan.settings
    if cfg.rehearse:
        r = cfg.rehearsal
        return EvalConfig(setting=job.setting, speeds=r.speeds, rollouts=r.rollouts, steps=r.eval_steps)
    kw: dict[str, Any] = {"rollouts": s.rollouts, "steps": s.eval_steps}
    if s.speeds is not None:
        kw["speeds"] = s.speeds
    return EvalConfig(setting=job.setting, **kw)


def training_figures(run_dir: Path, train_wall_s: float, steps: int) -> dict[str, Any]:
    """Compile time and steps/s from a run's ``metrics.csv`` (one row per brax evaluation).

    Row 0 (step 0) comes after the env build, the first evaluation's compilation and run; the first
    epoch's wall time includes the training step's compilation, later epochs do not, so
    ``compile_s`` ≈ first epoch − the median later epoch (None with fewer than two epochs: then
    ``first_epoch_s`` bounds it).
    """
    with open(run_dir / lg.ENTRY_FILES[2], newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.DictReader(fh)]
    walls = [float(r["wall_s"]) for r in rows]
    stepss = [int(float(r["step"])) for r in rows]
    sps = [float(r["training/sps"]) for r in rows if r.get("training/sps") not in (None, "")]
    epochs = [b - a for a, b in zip(walls, walls[1:])]
    first = epochs[0] if epochs else None
    steady = statistics.median(epochs[1:]) if len(epochs) >= 2 else None
    per_epoch = (stepss[1] - stepss[0]) if len(stepss) >= 2 else None
    return {
        "setup_and_first_eval_s": walls[0] if walls else None,
        "first_epoch_s": first,
        "steady_epoch_s": steady,
        "compile_s": None if first is None or steady is None else max(0.0, first - steady),
        "steps_per_epoch": per_epoch,
        "train_sps_brax": sps[-1] if sps else None,
        "train_sps_steady": (per_epoch / steady) if per_epoch and steady else None,
        "steps_per_wall_s": steps / train_wall_s if train_wall_s > 0 else None,
    }


def suggest(figures: dict[str, Any], phases: dict[str, float], time_budget: float,
            wall_limit: float = 600.0) -> dict[str, Any]:
    """The training budget the next job could use: ``wall_limit`` (the plan's: what one whole job may
    take) minus the measured non-training phases and one epoch of overshoot, with 60 s of margin; and
    the env steps that reach at the steady rate (the plan's ``steps``, so the curriculum spans the run)."""
    other = sum(v for k, v in phases.items() if k != "train")
    epoch = figures.get("steady_epoch_s") or figures.get("first_epoch_s") or 0.0
    budget = wall_limit - 60.0 - other - epoch
    sps = figures.get("train_sps_steady") or figures.get("train_sps_brax")
    fixed = (figures.get("setup_and_first_eval_s") or 0.0) + (figures.get("compile_s") or 0.0)
    steps = int(sps * max(0.0, budget - fixed)) if sps else None
    return {"time_budget_s": round(max(budget, 0.0), 0), "steps": steps, "wall_limit_s": wall_limit,
            "note": "set campaign.time_budget / campaign.steps in results/plan.yaml to these (rounded down)"}


def run_next(cfg: CampaignConfig) -> JobOutcome:
    """Select, train, evaluate and record the next job (see the module docstring)."""
    phases: dict[str, float] = {}
    if cfg.install_s is not None:
        phases["install"] = round(float(cfg.install_s), 2)
    t = time.monotonic()
    plan = load_plan(cfg.plan)
    job = plan.job(cfg.job) if cfg.job else next_job(plan, cfg.ledger, cfg.repo_root)
    if job is None:
        return JobOutcome(job=None)
    if (Path(cfg.ledger) / job.key).exists():
        raise CampaignError(f"ledger entry {Path(cfg.ledger) / job.key} exists already; remove it to redo {job.key}")
    tcfg = job_train_config(job, plan, cfg)
    ecfg = eval_config(job, plan, cfg)
    phases["select"] = round(time.monotonic() - t, 2)
    _say(f"campaign job {job.key}: {job.label}, reward {job.reward}, preset {tcfg.preset}, "
         f"{tcfg.num_timesteps} env steps, time budget {tcfg.time_budget:g} s")

    t = time.monotonic()
    dev = pv.jax_device()
    phases["device"] = round(time.monotonic() - t, 2)
    _say(f"jax backend {dev['backend']}: {dev['device_count']} × {dev['device_kind']}")
    if not cfg.rehearse and dev["backend"] != "gpu":
        raise CampaignError(f"jax sees no GPU (backend {dev['backend']!r}, device {dev['device_kind']!r}); "
                            "nothing trained (use --rehearse for a CPU run)")

    work_tmp = None
    work = Path(cfg.work) if cfg.work else Path(work_tmp := tempfile.mkdtemp(prefix="specloco-campaign-"))
    try:
        run_dir = work / "run"
        eval_dir = work / "eval"
        from specloco.train.ppo import train

        t = time.monotonic()
        result = train(tcfg, run_dir, progress=cfg.progress)
        phases["train"] = round(time.monotonic() - t, 2)
        if result.status not in ("complete", "budget"):
            raise CampaignError(f"training of {job.key} ended {result.status!r}; no entry written")
        figures = training_figures(run_dir, phases["train"], result.steps)
        _say(f"trained {result.steps} env steps ({result.status}) in {phases['train']:.1f} s; "
             f"compile ≈ {_f(figures['compile_s'])} s, first epoch {_f(figures['first_epoch_s'])} s, "
             f"steady {_f(figures['train_sps_steady'], 0)} steps/s")

        from specloco.eval import rollout as ro
        from specloco.experts.actors import policy_actor

        t = time.monotonic()
        try:
            env = ro.make_env(job.setting, ecfg.obs_noise)
            actor = policy_actor(run_dir, obs_size=env.observation_size, rollouts=ecfg.rollouts, name=job.label)
            ev = ro.evaluate(actor, ecfg, method=job.label, window=job.horizon, env=env, progress=False,
                             meta={"ledger_key": job.key})
            ro.write_eval_dir(ev, eval_dir)
        except BaseException:
            _keep_training(run_dir, job, cfg.out)
            raise
        phases["evaluate"] = round(time.monotonic() - t, 2)
        _say("evaluated: " + ", ".join(f"{s.cmd_vx:g} m/s {s.survival_rate:.0%}" for s in ev.result.speeds)
             + f" survival ({phases['evaluate']:.1f} s)")

        t = time.monotonic()
        dev_after = pv.jax_device()
        provenance = {
            "format": "specloco-ledger-entry", "version": 1, "key": job.key, "label": job.label,
            "setting": job.setting, "method": job.method, "seed": job.seed, "reward": job.reward,
            "horizon": job.horizon, "group": job.group, "rehearsal": cfg.rehearse,
            "preset": tcfg.preset, "status": result.status,
            "env_steps": result.steps, "env_steps_planned": tcfg.num_timesteps, "paper_env_steps": PAPER_STEPS,
            "share_of_paper_budget": result.steps / PAPER_STEPS, "time_budget_s": tcfg.time_budget,
            "device": {"backend": dev["backend"], "name": dev["device_kind"], "count": dev["device_count"],
                       **pv.nvidia_smi()},
            "peak_gpu_memory_bytes": dev_after["peak_bytes_in_use"] if dev["backend"] == "gpu" else None,
            "host": pv.host(), "packages": pv.package_versions(), "commit": pv.commit(cfg.repo_root),
            "source_sha256": pv.source_sha256(cfg.repo_root),
            "phases_s": phases, "training": figures,
            "evaluation": {"protocol": ev.result.protocol, "speeds": list(ecfg.speeds)},
            "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        }
        files = {name: run_dir / name for name in ("config.yaml", "run.json", "metrics.csv", "policy.msgpack")}
        files.update({"eval/metrics.json": eval_dir / "metrics.json", "eval/metrics.csv": eval_dir / "metrics.csv"})
        entry = lg.write_entry(cfg.ledger, job.key, files, provenance)
        pack = lg.pack_entry(cfg.ledger, job.key, cfg.out) if cfg.out is not None else None
        phases["ledger"] = round(time.monotonic() - t, 2)
        summary = {"job": job.key, "entry": str(entry), "pack": None if pack is None else pack.name,
                   "status": result.status, "env_steps": result.steps, "phases_s": phases, "training": figures,
                   "device": provenance["device"], "peak_gpu_memory_bytes": provenance["peak_gpu_memory_bytes"],
                   "suggested": suggest(figures, phases, float(tcfg.time_budget),
                                        cfg.wall_limit or plan.settings.wall_limit)}
        if cfg.out is not None:
            atomic_write_text(Path(cfg.out) / "campaign.json", json.dumps(summary, indent=2) + "\n")
        _say(f"ledger entry {entry} written" + (f", packed as {pack}" if pack else "")
             + f"; phases {json.dumps(phases)}")
        _say(f"suggested for the next job: {json.dumps(summary['suggested'])}")
        return JobOutcome(job=job, entry=entry, pack=pack, summary=summary)
    finally:
        if work_tmp is not None:
            shutil.rmtree(work_tmp, ignore_errors=True)


def _keep_training(run_dir: Path, job: Job, out: Path | None) -> None:
    """After a failed evaluation: the trained policy is packed anyway (``train-<key>.tar.gz`` under
    ``--out``), so it can be evaluated elsewhere; it is no ledger entry."""
    if out is None or not (run_dir / "policy.msgpack").is_file():
        return
    import tarfile

    try:
        Path(out).mkdir(parents=True, exist_ok=True)
        dest = Path(out) / ("train-" + job.key.replace("/", "-") + ".tar.gz")
        with tarfile.open(dest, "w:gz") as tar:
            for name in ("config.yaml", "run.json", "metrics.csv", "policy.msgpack"):
                if (run_dir / name).is_file():
                    tar.add(run_dir / name, arcname=f"{job.key}/{name}")
        _say(f"evaluation failed; the trained run is kept in {dest} (not a ledger entry)")
    except OSError as err:
        _say(f"evaluation failed, and the trained run could not be kept: {err}")


def _f(v, digits: int = 1) -> str:
    return "?" if v is None else f"{v:,.{digits}f}"


def _say(text: str) -> None:
    print(text, file=sys.stderr, flush=True)


__all__ = ["CampaignConfig", "JobOutcome", "Rehearsal", "run_next", "job_train_config", "eval_config",
           "training_figures", "suggest"]
