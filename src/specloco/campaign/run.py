"""``specloco campaign next``: train and evaluate the plan's next pending job into a ledger entry.

One call does one job, in phases whose wall times the entry's provenance records:

1. ``select``: the first pending job of the device (``--device``, default ``gpu``) against the
   ledger, or ``--job KEY``;
2. ``device``: jax's backend must be the job's device: a GPU for a GPU job (``--rehearse``: the CPU
   is expected), the CPU for a CPU job;
3. ``train``: ``specloco train`` with the job's protocol (:mod:`specloco.campaign.protocol`), env-step
   budget and time budget (stopped at the first evaluation after the budget; compilation included);
4. ``evaluate``: the plan's protocol (9 speeds × 20 rollouts × 500 steps; CPU jobs: the ``cpu:``
   block's rollouts and eval_steps where it sets them) in the job's setting;
5. ``ledger``: the entry, written whole (:mod:`specloco.campaign.ledger`), then packed as one file
   under ``--out`` with ``campaign.json`` (the figures the next job's budget is sized from: compile
   time, steps/s, phase times, and, for GPU jobs, a suggested ``time_budget`` and ``steps`` that fill
   the plan's ``wall_limit``).

A GPU job's entry is written whatever the time budget left of its env steps (status ``budget``: the
budget is the job's size). A CPU job is trained to its full env-step budget over as many calls as
its time budget needs: its run is kept in a work folder (``runs/campaign-cpu/<setting>/<method>/<seed>/``,
or under ``--work``), a call whose time budget is spent stops at an evaluation (``specloco train``'s
``time_budget``) with no entry, and the next call continues it from its last checkpoint
(:func:`specloco.train.ppo.resume`); the call that completes it evaluates it and writes the entry,
whose provenance sums the phases of every call and lists each call's.

``--rehearse`` runs the GPU path on the CPU with the ``smoke`` preset, a 20 000-step budget, a
time budget that stops training at its first evaluation, a short evaluation protocol and (unless
``--ledger`` is given) a temp ledger.
"""

from __future__ import annotations

import csv
import json
import math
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
from specloco.campaign.errors import CampaignError
from specloco.campaign.plan import PAPER_STEPS, CpuSettings, Job, Plan, load_plan, next_job
from specloco.campaign.protocol import DEFAULT_DEVICE, DEVICES, train_overrides

CPU_WORK = Path("runs") / "campaign-cpu"
"""Where a CPU job's run is kept between calls, under the repository root (``runs/`` is not committed)."""
WORK_STATE = "campaign-state.json"
"""A CPU job's work-folder record of its calls (phases, steps before and after each)."""
_IGNORED_ON_RESUME = ("time_budget", "curriculum_stage_steps")
"""Train-config fields a kept run may differ in from the job's (the budget is per call; training
fills in the curriculum's stage length)."""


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
      repo_root: the repository root (``file:`` needs, the source hash, the CPU work folder).
      out: where the packed entry and ``campaign.json`` are written (a folder to copy back from the GPU
        machine); None: nowhere.
      work: folder for the training run and the evaluation (None: a temp folder, removed after; CPU
        jobs: :data:`CPU_WORK`). A CPU job's run is kept in ``work/<setting>/<method>/<seed>/``.
      job: run this job (``mg/heuristic/0``) instead of the next pending one.
      device: take the next job of this device (``gpu`` or ``cpu``; None: ``gpu``, or with ``job``
        that job's device).
      rehearse: CPU rehearsal of a GPU job (see :class:`Rehearsal`).
      time_budget, steps, wall_limit: override the plan's ``campaign`` values (CPU jobs: ``time_budget``
        and ``steps`` override the job's and its ``cpu:`` block's).
      install_s: seconds the offline install took (measured by ``scripts/gpu_run.sh``), for the record.
      progress: show the training progress bar.
    """

    plan: Path = Path("results/plan.yaml")
    ledger: Path = Path("results")
    repo_root: Path = Path(".")
    out: Path | None = None
    work: Path | None = None
    job: str | None = None
    device: str | None = None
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
        if self.device is not None and self.device not in DEVICES:
            raise CampaignError(f"--device {self.device!r}: use one of {', '.join(DEVICES)}")


@dataclass(frozen=True)
class JobOutcome:
    """What ``campaign next`` did: the job (None: nothing pending), its entry (None: a CPU job stopped
    by its time budget, to be continued), pack and figures."""

    job: Job | None
    entry: Path | None = None
    pack: Path | None = None
    summary: dict[str, Any] = field(default_factory=dict)


def cpu_settings(job: Job, plan: Plan) -> CpuSettings:
    """A CPU job's :class:`~specloco.campaign.plan.CpuSettings`: its own ``cpu:`` block over the campaign's."""
    return plan.settings.cpu.over(job.cpu)


def job_train_config(job: Job, plan: Plan, cfg: CampaignConfig):
    """The :class:`~specloco.train.config.TrainConfig` of ``job`` under ``cfg`` (rehearsal applied).

    The preset is the protocol's (``finetune``: smoke), else the job's, else the plan's; the env-step
    budget ``--steps``, else the job's ``steps``, else ``campaign.steps``. GPU jobs evaluate and may
    stop every ``campaign.eval_every`` env steps; CPU jobs keep their preset's ``eval_every`` (no more
    than their budget), since the campaign's is sized for GPU batches.
    """
    from specloco.train.presets import preset

    s = plan.settings
    r = cfg.rehearsal if cfg.rehearse else None
    proto = job.training
    name = r.preset if r else (proto.preset or job.preset or s.preset)
    steps = cfg.steps or (r.steps if r else (job.steps or s.steps))
    if job.device == "cpu":
        budget = cfg.time_budget or cpu_settings(job, plan).time_budget
        eval_every = None
    else:
        budget = cfg.time_budget or (r.time_budget if r else s.time_budget)
        eval_every = r.eval_every if r else s.eval_every
    over: dict[str, Any] = dict(reward=job.reward, setting=job.setting, seed=job.seed, horizon=job.horizon,
                                num_timesteps=steps, time_budget=None if budget is None else float(budget))
    if eval_every is not None:
        over["eval_every"] = eval_every
    else:
        over["eval_every"] = min(int(job.train.get("eval_every", preset(name).eval_every)), steps)
    over.update(train_overrides(proto, job.setting))
    over.update(job.train)
    return preset(name, **over)


def eval_config(job: Job, plan: Plan, cfg: CampaignConfig):
    """The evaluation protocol of ``job`` (the plan's, the rehearsal's, or for a CPU job the plan's with
    its ``cpu:`` block's rollouts and eval_steps)."""
    from specloco.eval.rollout import EvalConfig

    s = plan.settings
    if cfg.rehearse:
        r = cfg.rehearsal
        return EvalConfig(setting=job.setting, speeds=r.speeds, rollouts=r.rollouts, steps=r.eval_steps)
    kw: dict[str, Any] = {"rollouts": s.rollouts, "steps": s.eval_steps}
    if job.device == "cpu":
        c = cpu_settings(job, plan)
        kw = {"rollouts": c.rollouts or s.rollouts, "steps": c.eval_steps or s.eval_steps}
    if s.speeds is not None:
        kw["speeds"] = s.speeds
    return EvalConfig(setting=job.setting, **kw)


def training_figures(run_dir: Path, train_wall_s: float, steps: int) -> dict[str, Any]:
    """Compile time and steps/s from a run's ``metrics.csv`` (one row per brax evaluation).

    Row 0 (step 0) comes after the env build, the first evaluation's compilation and run; the first
    epoch's wall time includes the training step's compilation, later epochs do not, so
    ``compile_s`` ≈ first epoch − the median later epoch (None with fewer than two epochs: then
    ``first_epoch_s`` bounds it). Epochs are timed within the first segment (a resumed run's clock
    restarts with each segment); ``steps_per_wall_s`` is ``steps`` over ``train_wall_s``.
    """
    with open(run_dir / lg.ENTRY_FILES[2], newline="", encoding="utf-8") as fh:
        rows = [r for r in csv.DictReader(fh)]
    first_segment = rows[0].get("segment") if rows else None
    rows = [r for r in rows if r.get("segment") == first_segment]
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


def cpu_work_dir(cfg: CampaignConfig, job: Job) -> Path:
    """The folder a CPU job's run and evaluation are kept in between calls."""
    return (Path(cfg.work) if cfg.work else Path(cfg.repo_root) / CPU_WORK) / job.key


def _select(cfg: CampaignConfig, plan: Plan) -> Job | None:
    if cfg.job:
        job = plan.job(cfg.job)
        if cfg.device is not None and job.device != cfg.device:
            raise CampaignError(f"job {job.key} has device {job.device!r} in {plan.path}, not {cfg.device!r}; "
                                f"run it with --device {job.device}")
        return job
    return next_job(plan, cfg.ledger, cfg.repo_root, cfg.device or DEFAULT_DEVICE)


def run_next(cfg: CampaignConfig) -> JobOutcome:
    """Select, train, evaluate and record the next job (see the module docstring)."""
    phases: dict[str, float] = {}
    if cfg.install_s is not None:
        phases["install"] = round(float(cfg.install_s), 2)
    t = time.monotonic()
    plan = load_plan(cfg.plan)
    job = _select(cfg, plan)
    if job is None:
        return JobOutcome(job=None)
    if cfg.rehearse and job.device == "cpu":
        raise CampaignError(f"job {job.key} is a CPU job: --rehearse rehearses GPU jobs on the CPU; a CPU job runs "
                            "as planned (for a trial, give it a plan with a small steps / cpu: block)")
    if (Path(cfg.ledger) / job.key).exists():
        raise CampaignError(f"ledger entry {Path(cfg.ledger) / job.key} exists already; remove it to redo {job.key}")
    tcfg = job_train_config(job, plan, cfg)
    ecfg = eval_config(job, plan, cfg)
    phases["select"] = round(time.monotonic() - t, 2)
    budget = "none" if tcfg.time_budget is None else f"{tcfg.time_budget:g} s"
    _say(f"campaign job {job.key}: {job.label}, reward {job.reward}, {job.device} job, protocol {job.protocol}, "
         f"preset {tcfg.preset}, {tcfg.num_timesteps} env steps, time budget {budget}")

    t = time.monotonic()
    dev = pv.jax_device()
    phases["device"] = round(time.monotonic() - t, 2)
    _say(f"jax backend {dev['backend']}: {dev['device_count']} × {dev['device_kind']}")
    if job.device == "gpu" and not cfg.rehearse and dev["backend"] != "gpu":
        raise CampaignError(f"jax sees no GPU (backend {dev['backend']!r}, device {dev['device_kind']!r}); "
                            "nothing trained (use --rehearse for a CPU run)")
    if job.device == "cpu" and dev["backend"] != "cpu":
        raise CampaignError(f"job {job.key} is a CPU job but jax's backend is {dev['backend']!r}; set "
                            "JAX_PLATFORMS=cpu, so that its figures are the CPU's")
    if job.device == "cpu":
        return _run_cpu(cfg, plan, job, tcfg, ecfg, dev, phases)

    work_tmp = None
    work = Path(cfg.work) if cfg.work else Path(work_tmp := tempfile.mkdtemp(prefix="specloco-campaign-"))
    try:
        run_dir = work / "run"
        from specloco.train.ppo import train

        t = time.monotonic()
        result = train(tcfg, run_dir, progress=cfg.progress)
        phases["train"] = round(time.monotonic() - t, 2)
        _check_trained(job, result.status)
        figures = training_figures(run_dir, phases["train"], result.steps)
        _say(f"trained {result.steps} env steps ({result.status}) in {phases['train']:.1f} s; "
             f"compile ≈ {_f(figures['compile_s'])} s, first epoch {_f(figures['first_epoch_s'])} s, "
             f"steady {_f(figures['train_sps_steady'], 0)} steps/s")
        ev = _evaluate(job, ecfg, run_dir, work / "eval", cfg.out, phases)
        hardware = {"backend": dev["backend"], "name": dev["device_kind"], "count": dev["device_count"],
                    **pv.nvidia_smi()}
        return _record(cfg, plan, job, tcfg, ecfg, ev, run_dir, work / "eval", status=result.status,
                       steps=result.steps, hardware=hardware, phases=phases, figures=figures)
    finally:
        if work_tmp is not None:
            shutil.rmtree(work_tmp, ignore_errors=True)


def _run_cpu(cfg: CampaignConfig, plan: Plan, job: Job, tcfg, ecfg, dev: dict[str, Any],
             phases: dict[str, float]) -> JobOutcome:
    """Train a CPU job in its kept work folder (starting it, or resuming it from its last checkpoint),
    then, once it reached its env steps, evaluate it and write its entry; else stop with no entry."""
    work = cpu_work_dir(cfg, job)
    run_dir = work / "run"
    calls = _read_calls(work, job)
    started = time.strftime("%Y-%m-%dT%H:%M:%S%z")
    t = time.monotonic()
    before, status, steps = _train_kept(job, tcfg, run_dir, cfg.progress)
    phases["train"] = round(time.monotonic() - t, 2)
    call = {"started": started, "steps_before": before, "steps_after": steps,
            "status": status, "time_budget_s": tcfg.time_budget, "phases_s": phases}
    _say(f"trained to {steps} of {tcfg.num_timesteps} env steps ({status}) in {phases['train']:.1f} s"
         + (f", from {before}" if before else ""))
    if status == "budget":
        _write_calls(work, job, calls + [call])
        summary = {"job": job.key, "entry": None, "status": "budget", "resumable": True, "env_steps": steps,
                   "env_steps_planned": tcfg.num_timesteps, "work": str(work), "phases_s": phases}
        _say(f"time budget spent: {job.key} stopped at {steps} of {tcfg.num_timesteps} env steps, kept in {work}; "
             "run `specloco campaign next --device cpu` again to continue it")
        if cfg.out is not None:
            Path(cfg.out).mkdir(parents=True, exist_ok=True)
            atomic_write_text(Path(cfg.out) / "campaign.json", json.dumps(summary, indent=2) + "\n")
        return JobOutcome(job=job, summary=summary)
    eval_dir = work / "eval"
    shutil.rmtree(eval_dir, ignore_errors=True)  # an evaluation a killed call left half-written
    ev = _evaluate(job, ecfg, run_dir, eval_dir, cfg.out, phases)
    calls = calls + [call]
    _write_calls(work, job, calls)
    train_wall = sum(float(c["phases_s"].get("train", 0.0)) for c in calls)
    figures = training_figures(run_dir, train_wall, steps)
    hardware = {"backend": dev["backend"], "name": pv.cpu_model() or dev["device_kind"], "count": dev["device_count"],
                **pv.cpu()}
    outcome = _record(cfg, plan, job, tcfg, ecfg, ev, run_dir, eval_dir, status=status, steps=steps,
                      hardware=hardware, phases=phases, figures=figures, calls=calls)
    if cfg.work is None:
        shutil.rmtree(work, ignore_errors=True)
    return outcome


def _train_kept(job: Job, tcfg, run_dir: Path, progress: bool) -> tuple[int, str, int]:
    """Start ``run_dir`` or continue it (this call's time budget), with the one mechanism ``specloco
    train --time-budget`` / ``--resume`` uses: :func:`~specloco.train.ppo.train` and
    :func:`~specloco.train.ppo.resume`. Returns (steps before this call, status, steps after).

    Raises:
      CampaignError: the kept run was made with another config (the plan changed), or training ended
        other than ``complete`` / ``budget``.
    """
    from specloco.train import rundir
    from specloco.train.ppo import resume, train

    state = None
    if (run_dir / rundir.RUN_FILE).is_file():
        _check_kept(job, tcfg, run_dir)
        state = rundir.read_run_state(run_dir)
        if rundir.latest_checkpoint(run_dir, required=False) is None:  # killed before its first checkpoint
            shutil.rmtree(run_dir)
            state = None
    if state is None:
        if run_dir.exists():
            shutil.rmtree(run_dir)
        result = train(tcfg, run_dir, progress=progress)
        _check_trained(job, result.status)
        return 0, result.status, result.steps
    before = int(state.get("steps", 0))
    if state.get("status") == "complete" and rundir.policy_path(run_dir).is_file():
        return before, "complete", before  # trained by an earlier call, whose evaluation did not finish
    if tcfg.time_budget is None:  # resume() keeps the stored budget unless given one: this call has none
        doc = rundir.read_config(run_dir)
        rundir.write_config(run_dir, {**doc, "train": {**doc["train"], "time_budget": None}})
    result = resume(run_dir, time_budget=tcfg.time_budget, progress=progress)
    _check_trained(job, result.status)
    return before, result.status, result.steps


def _check_kept(job: Job, tcfg, run_dir: Path) -> None:
    from specloco.train.config import to_dict
    from specloco.train.rundir import read_train_section

    kept, planned = read_train_section(run_dir), to_dict(tcfg)
    diff = sorted(k for k in set(kept) | set(planned) if k not in _IGNORED_ON_RESUME
                  and json.dumps(kept.get(k), sort_keys=True) != json.dumps(planned.get(k), sort_keys=True))
    if diff:
        raise CampaignError(f"job {job.key}: the run kept in {run_dir} was started with other settings ("
                            + "; ".join(f"{k}: {kept.get(k)!r} there, {planned.get(k)!r} now" for k in diff)
                            + f"); remove {run_dir.parent} to start the job again")


def _check_trained(job: Job, status: str) -> None:
    if status not in ("complete", "budget"):
        raise CampaignError(f"training of {job.key} ended {status!r}; no entry written")


def _read_calls(work: Path, job: Job) -> list[dict[str, Any]]:
    path = work / WORK_STATE
    if not path.is_file():
        return []
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise CampaignError(f"cannot read {path}: {err}; remove {work} to start {job.key} again") from None
    if not isinstance(doc, dict) or doc.get("key") != job.key or not isinstance(doc.get("calls"), list):
        raise CampaignError(f"{path} is not the record of job {job.key}; remove {work} to start it again")
    return doc["calls"]


def _write_calls(work: Path, job: Job, calls: list[dict[str, Any]]) -> None:
    work.mkdir(parents=True, exist_ok=True)
    atomic_write_text(work / WORK_STATE, json.dumps({"key": job.key, "calls": calls}, indent=2) + "\n")


def _evaluate(job: Job, ecfg, run_dir: Path, eval_dir: Path, out: Path | None, phases: dict[str, float]):
    """Evaluate the trained run with ``ecfg`` into ``eval_dir``; after a failure the run is packed under
    ``out`` (:func:`_keep_training`)."""
    import dataclasses

    from specloco.eval import rollout as ro
    from specloco.experts.actors import policy_actor
    from specloco.train.rundir import POLICY_FILE

    t = time.monotonic()
    try:
        env = ro.make_env(job.setting, ecfg.obs_noise)
        actor = policy_actor(run_dir, obs_size=env.observation_size, rollouts=ecfg.rollouts, name=job.label)
        # the entry holds the policy itself; the training folder's path on this machine means nothing in the ledger
        actor = dataclasses.replace(actor, meta={**actor.meta, "policy": f"{job.key}/{POLICY_FILE}"})
        ev = ro.evaluate(actor, ecfg, method=job.label, horizon=job.horizon, env=env, progress=False,
                         meta={"ledger_key": job.key})
        ro.write_eval_dir(ev, eval_dir)
    except BaseException:
        _keep_training(run_dir, job, out)
        raise
    phases["evaluate"] = round(time.monotonic() - t, 2)
    _say("evaluated: " + ", ".join(f"{s.cmd_vx:g} m/s {s.survival_rate:.0%}" for s in ev.result.speeds)
         + f" survival ({phases['evaluate']:.1f} s)")
    return ev


def _total(calls: list[dict[str, Any]]) -> dict[str, float]:
    out: dict[str, float] = {}
    for c in calls:
        for k, v in c["phases_s"].items():
            out[k] = round(out.get(k, 0.0) + float(v), 2)
    return out


def _record(cfg: CampaignConfig, plan: Plan, job: Job, tcfg, ecfg, ev, run_dir: Path, eval_dir: Path, *,
            status: str, steps: int, hardware: dict[str, Any], phases: dict[str, float], figures: dict[str, Any],
            calls: list[dict[str, Any]] | None = None) -> JobOutcome:
    """Write the job's ledger entry (and, with ``out``, its pack and ``campaign.json``)."""
    t = time.monotonic()
    dev_after = pv.jax_device()
    proto = job.training
    provenance = {
        "format": "specloco-ledger-entry", "version": 1, "key": job.key, "label": job.label,
        "setting": job.setting, "method": job.method, "seed": job.seed, "reward": job.reward,
        "horizon": job.horizon, "group": job.group, "rehearsal": cfg.rehearse,
        "job_device": job.device,
        "protocol": {"name": proto.name, "start": proto.start, "init": tcfg.init,
                     "learning_rate": tcfg.learning_rate, "env_overrides": dict(tcfg.env_overrides or {}),
                     **{k: getattr(tcfg, k) for k in train_overrides(proto, job.setting)
                        if k not in ("init", "learning_rate", "env_overrides")}},
        "preset": tcfg.preset, "status": status,
        "env_steps": steps, "env_steps_planned": tcfg.num_timesteps, "paper_env_steps": PAPER_STEPS,
        "share_of_paper_budget": steps / PAPER_STEPS, "time_budget_s": tcfg.time_budget,
        "device": hardware,
        "peak_gpu_memory_bytes": dev_after["peak_bytes_in_use"] if hardware["backend"] == "gpu" else None,
        "host": pv.host(), "packages": pv.package_versions(), "commit": pv.commit(cfg.repo_root),
        "source_sha256": pv.source_sha256(cfg.repo_root),
        "phases_s": phases if calls is None else _total(calls), "training": figures,
        "evaluation": {"protocol": ev.result.protocol, "speeds": list(ecfg.speeds), "rollouts": ecfg.rollouts,
                       "steps": ecfg.steps},
        "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    if calls is not None:
        provenance["calls"] = calls
    files = {name: run_dir / name for name in ("config.yaml", "run.json", "metrics.csv", "policy.msgpack")}
    files.update({"eval/metrics.json": eval_dir / "metrics.json", "eval/metrics.csv": eval_dir / "metrics.csv"})
    entry = lg.write_entry(cfg.ledger, job.key, files, provenance)
    pack = lg.pack_entry(cfg.ledger, job.key, cfg.out) if cfg.out is not None else None
    phases["ledger"] = round(time.monotonic() - t, 2)
    summary = {"job": job.key, "entry": str(entry), "pack": None if pack is None else pack.name,
               "status": status, "env_steps": steps, "phases_s": phases, "training": figures,
               "device": provenance["device"], "peak_gpu_memory_bytes": provenance["peak_gpu_memory_bytes"]}
    if job.device == "gpu":
        summary["suggested"] = suggest(figures, phases, float(tcfg.time_budget or 0.0),
                                       cfg.wall_limit or plan.settings.wall_limit)
    if cfg.out is not None:
        atomic_write_text(Path(cfg.out) / "campaign.json", json.dumps(summary, indent=2) + "\n")
    _say(f"ledger entry {entry} written" + (f", packed as {pack}" if pack else "")
         + f"; phases {json.dumps(phases)}")
    if "suggested" in summary:
        _say(f"suggested for the next job: {json.dumps(summary['suggested'])}")
    return JobOutcome(job=job, entry=entry, pack=pack, summary=summary)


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


__all__ = ["CPU_WORK", "CampaignConfig", "JobOutcome", "Rehearsal", "run_next", "job_train_config", "eval_config",
           "cpu_settings", "cpu_work_dir", "training_figures", "suggest"]
