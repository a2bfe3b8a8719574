"""The campaign plan (``results/plan.yaml``): the ordered training jobs of the paper's tables.

A plan has three sections::

    campaign:   settings shared by every job (preset, env-step budget, time budget, evaluation protocol),
                and a ``cpu:`` block of what CPU jobs do differently (rollouts, eval_steps, time_budget)
    gates:      named conditions on measured evidence, each read from a committed raw output, e.g. "the
                STL reward keeps the robot alive when fine-tuned on the CPU" (:mod:`specloco.campaign.gates`)
    jobs:       the jobs, in the order they are run; each names its setting, method, seed, reward and
                what it needs (``gate:<name>`` holding, ``file:<repo path>`` existing), and where and how
                it trains: ``device`` (``gpu``, the default, or ``cpu``) and ``protocol`` (``scratch``,
                the default, or ``finetune``; :mod:`specloco.campaign.protocol`)

A job is *done* when its ledger entry is whole (:mod:`specloco.campaign.ledger`), *blocked* while one
of its needs is unmet, else *pending*; :func:`next_job` is the first pending job of a device in plan
order. Nothing here imports JAX.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from specloco.campaign.ledger import is_whole
from specloco.campaign.protocol import DEFAULT_DEVICE, DEFAULT_PROTOCOL, DEVICES, PROTOCOLS, Protocol
from specloco.campaign.errors import CampaignError
from specloco.campaign.gates import Gate, parse_gate
from specloco.vocab import SETTINGS

PAPER_STEPS = 400_000_000
"""Env steps the paper's code trained each policy for (the ``paper`` preset's default budget)."""

_METHOD = re.compile(r"^[a-z0-9][a-z0-9_-]*$")
_GATE = re.compile(r"^[a-z0-9][a-z0-9_.-]*$")


@dataclass(frozen=True)
class CpuSettings:
    """What CPU jobs do differently from the plan's GPU-sized settings (a ``cpu:`` block of the
    ``campaign`` section, or of one job, which overrides the campaign's field by field).

    Attributes:
      rollouts: rollouts per speed of the evaluation (None: ``campaign.rollouts``).
      eval_steps: control steps per rollout (None: ``campaign.eval_steps``).
      time_budget: training seconds per ``campaign next`` call, after which the job stops at an
        evaluation and the next call resumes it (None: train to the end in one call).
    """

    rollouts: int | None = None
    eval_steps: int | None = None
    time_budget: float | None = None

    def over(self, other: CpuSettings | None) -> CpuSettings:
        """These settings with every field ``other`` sets replaced by ``other``'s."""
        if other is None:
            return self
        return CpuSettings(**{k: getattr(other, k) if getattr(other, k) is not None else getattr(self, k)
                              for k in ("rollouts", "eval_steps", "time_budget")})


@dataclass(frozen=True)
class Job:
    """One training + evaluation job, whose result is the ledger entry ``<setting>/<method>/<seed>``.

    Attributes:
      setting: ``mg`` or ``ga``.
      method: the ledger's method key (``heuristic``, ``human``, ``gpt55``, ``t2r``, ``qwen``,
        ``human-h5`` for an ablation cell, ...).
      seed: the training seed.
      reward: the training reward reference (``heuristic``, ``stl:<spec set>``, ``code:<path>``).
      label: the method's name in the tables (e.g. ``Human-MG``).
      horizon: robustness horizon H (None: the spec set's own); set for the H-ablation jobs.
      needs: ``gate:<name>`` or ``file:<path relative to the repository root>`` conditions.
      train: extra training-config fields (``TrainConfig`` names) for this job only.
      group: the table the job belongs to: ``main`` (Tables I/II) or ``ablation`` (Tables III/IV).
      device: where it trains, ``gpu`` or ``cpu`` (:data:`~specloco.campaign.protocol.DEVICES`);
        ``campaign next --device`` takes the jobs of one device.
      protocol: how it trains, a name of :data:`~specloco.campaign.protocol.PROTOCOLS`.
      steps: env-step budget (None: ``campaign.steps``; required for CPU jobs).
      preset: training preset of a ``scratch`` job (None: ``campaign.preset``); ``finetune`` fixes its own.
      cpu: this job's :class:`CpuSettings` over the campaign's (CPU jobs only).
    """

    setting: str
    method: str
    seed: int
    reward: str
    label: str
    horizon: int | None = None
    needs: tuple[str, ...] = ()
    train: Mapping[str, Any] = field(default_factory=dict)
    group: str = "main"
    device: str = DEFAULT_DEVICE
    protocol: str = DEFAULT_PROTOCOL
    steps: int | None = None
    preset: str | None = None
    cpu: CpuSettings | None = None

    @property
    def key(self) -> str:
        """``<setting>/<method>/<seed>``: the job's name and its ledger entry's path."""
        return f"{self.setting}/{self.method}/{self.seed}"

    @property
    def training(self) -> Protocol:
        """The job's :class:`~specloco.campaign.protocol.Protocol`."""
        return PROTOCOLS[self.protocol]


@dataclass(frozen=True)
class CampaignSettings:
    """The ``campaign`` section: what every job of the plan shares.

    Attributes:
      preset: training preset (``paper`` on the GPU).
      steps: env-step budget of a job (``num_timesteps``; the curriculum is spread over it). Set it to
        what the time budget reaches at the measured steps/s, so the curriculum finishes.
      eval_every: env steps between brax's evaluations and checkpoints: the granularity at which the
        time budget can stop training.
      time_budget: wall-clock seconds of training per job, compilation included.
      wall_limit: wall-clock seconds one whole job may take where it runs (install, jax start, training,
        evaluation, packing), e.g. a batch job's time limit; ``campaign.json``'s suggested
        ``time_budget`` is sized to fill it.
      speeds, rollouts, eval_steps: the evaluation protocol (the paper's: 9 speeds × 20 × 500; speeds
        None: the protocol's, ``specloco.eval.rollout.PAPER_SPEEDS``).
      cpu: what CPU jobs do differently (:class:`CpuSettings`).
    """

    preset: str = "paper"
    steps: int = 20_000_000
    eval_every: int = 2_457_600
    time_budget: float = 240.0
    wall_limit: float = 600.0
    speeds: tuple[float, ...] | None = None
    rollouts: int = 20
    eval_steps: int = 500
    cpu: CpuSettings = field(default_factory=CpuSettings)


@dataclass(frozen=True)
class Plan:
    """A parsed plan: settings, gates and the ordered jobs."""

    settings: CampaignSettings
    gates: Mapping[str, Gate]
    jobs: tuple[Job, ...]
    path: Path | None = None

    def job(self, key: str) -> Job:
        """The job named ``key`` (``mg/heuristic/0``)."""
        for j in self.jobs:
            if j.key == key:
                return j
        raise CampaignError(f"no job {key!r} in the plan {self.path}; jobs: {', '.join(j.key for j in self.jobs)}")


@dataclass(frozen=True)
class JobState:
    """A job and where it stands: ``done``, ``pending`` or ``blocked`` (with the unmet needs)."""

    job: Job
    state: str
    unmet: tuple[str, ...] = ()


def _err(path: Path | None, what: str) -> CampaignError:
    return CampaignError(f"{path or 'plan'}: {what}")


def parse_plan(doc: Any, path: Path | None = None) -> Plan:
    """Build a :class:`Plan` from its YAML document (typed errors name the job and the field)."""
    if not isinstance(doc, Mapping):
        raise _err(path, "expected a mapping with 'campaign', 'gates' and 'jobs'")
    unknown = sorted(set(doc) - {"campaign", "gates", "jobs"})
    if unknown:
        raise _err(path, f"unknown section(s) {unknown}; valid: campaign, gates, jobs")
    settings = _settings(doc.get("campaign") or {}, path)
    gates: dict[str, Gate] = {}
    for name, raw in (doc.get("gates") or {}).items():
        if not isinstance(name, str) or not _GATE.match(name):
            raise _err(path, f"gate name {name!r}: use lower-case letters, digits, '.', '_' or '-'")
        gates[name] = parse_gate(name, raw, str(path or "plan"))
    jobs_raw = doc.get("jobs")
    if not isinstance(jobs_raw, list) or not jobs_raw:
        raise _err(path, "'jobs' must be a non-empty list")
    jobs: list[Job] = []
    seen: set[str] = set()
    for i, raw in enumerate(jobs_raw):
        job = _job(raw, i, path, gates)
        if job.key in seen:
            raise _err(path, f"job {job.key!r} is listed twice")
        seen.add(job.key)
        jobs.append(job)
    return Plan(settings=settings, gates=gates, jobs=tuple(jobs), path=path)


_SETTING_FIELDS = {"preset": str, "steps": int, "eval_every": int, "time_budget": float, "wall_limit": float,
                   "speeds": tuple, "rollouts": int, "eval_steps": int, "cpu": CpuSettings}
_CPU_FIELDS = {"rollouts": int, "eval_steps": int, "time_budget": float}


def _typed_fields(raw: Any, kinds: Mapping[str, type], path: Path | None, where: str) -> dict[str, Any]:
    """The fields of the mapping ``raw`` (the plan's ``where``), each checked against its kind in
    ``kinds``: text, a number > 0, an integer >= 1, a list of numbers, or a nested ``cpu:`` block."""
    if not isinstance(raw, Mapping):
        raise _err(path, f"'{where}' must be a mapping, got {raw!r}")
    unknown = sorted(set(raw) - set(kinds))
    if unknown:
        raise _err(path, f"{where}: unknown field(s) {unknown}; valid: {', '.join(kinds)}")
    values: dict[str, Any] = {}
    for name, value in raw.items():
        kind = kinds[name]
        if kind is CpuSettings:
            values[name] = _cpu(value, path, f"{where}: cpu")
            continue
        if kind is tuple:
            ok = isinstance(value, list) and value and all(isinstance(v, (int, float)) for v in value)
            value = tuple(float(v) for v in value) if ok else value
        elif kind is float:
            ok = isinstance(value, (int, float)) and not isinstance(value, bool) and value > 0
            value = float(value) if ok else value
        elif kind is int:
            ok = isinstance(value, int) and not isinstance(value, bool) and value >= 1
        else:
            ok = isinstance(value, str) and bool(value)
        if not ok:
            raise _err(path, f"{where}: {name}={value!r} is not a valid {kind.__name__}"
                             + (" (> 0)" if kind in (int, float) else ""))
        values[name] = value
    return values


def _cpu(raw: Any, path: Path | None, where: str) -> CpuSettings:
    return CpuSettings(**_typed_fields(raw, _CPU_FIELDS, path, where))


def _settings(raw: Any, path: Path | None) -> CampaignSettings:
    return CampaignSettings(**_typed_fields(raw, _SETTING_FIELDS, path, "campaign"))


_JOB_FIELDS = ("setting", "method", "seed", "reward", "label", "horizon", "needs", "train", "group", "device",
               "protocol", "steps", "preset", "cpu")


def _job(raw: Any, index: int, path: Path | None, gates: Mapping[str, Gate]) -> Job:
    where = f"jobs[{index}]"
    if not isinstance(raw, Mapping):
        raise _err(path, f"{where}: expected a mapping, got {raw!r}")
    unknown = sorted(set(raw) - set(_JOB_FIELDS))
    if unknown:
        raise _err(path, f"{where}: unknown field(s) {unknown}; valid: {', '.join(_JOB_FIELDS)}")
    for name in ("setting", "method", "reward"):
        if not isinstance(raw.get(name), str) or not raw[name]:
            raise _err(path, f"{where}: '{name}' is required (text), got {raw.get(name)!r}")
    setting, method = raw["setting"], raw["method"]
    if setting not in SETTINGS:
        raise _err(path, f"{where}: setting {setting!r}: use one of {', '.join(SETTINGS)}")
    if not _METHOD.match(method):
        raise _err(path, f"{where}: method {method!r}: use lower-case letters, digits, '_' or '-'")
    seed = raw.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise _err(path, f"{where}: seed {seed!r}: must be an integer >= 0")
    horizon = raw.get("horizon")
    if horizon is not None and (not isinstance(horizon, int) or isinstance(horizon, bool) or horizon < 1):
        raise _err(path, f"{where}: horizon {horizon!r}: must be an integer >= 1 or absent")
    needs = raw.get("needs") or []
    if not isinstance(needs, list) or not all(isinstance(n, str) for n in needs):
        raise _err(path, f"{where}: needs {needs!r}: expected a list of 'gate:NAME' / 'file:PATH'")
    for n in needs:
        kind, _, target = n.partition(":")
        if kind not in ("gate", "file") or not target:
            raise _err(path, f"{where}: need {n!r}: expected 'gate:NAME' or 'file:PATH'")
        if kind == "gate" and target not in gates:
            raise _err(path, f"{where}: need {n!r}: no such gate; gates: {', '.join(gates) or 'none'}")
        if kind == "file" and (Path(target).is_absolute() or ".." in Path(target).parts):
            raise _err(path, f"{where}: need {n!r}: give a path relative to the repository root")
    train = raw.get("train") or {}
    if not isinstance(train, Mapping):
        raise _err(path, f"{where}: train {train!r}: expected a mapping of TrainConfig fields")
    group = raw.get("group", "main")
    if group not in ("main", "ablation"):
        raise _err(path, f"{where}: group {group!r}: use 'main' or 'ablation'")
    label = raw.get("label") or method
    device = raw.get("device", DEFAULT_DEVICE)
    if device not in DEVICES:
        raise _err(path, f"{where} ({setting}/{method}/{seed}): device {device!r}: use one of {', '.join(DEVICES)}")
    protocol = raw.get("protocol", DEFAULT_PROTOCOL)
    if protocol not in PROTOCOLS:
        raise _err(path, f"{where} ({setting}/{method}/{seed}): protocol {protocol!r}: use one of "
                         f"{', '.join(PROTOCOLS)}")
    steps = raw.get("steps")
    if steps is not None and (not isinstance(steps, int) or isinstance(steps, bool) or steps < 1):
        raise _err(path, f"{where} ({setting}/{method}/{seed}): steps {steps!r}: must be an integer >= 1 or absent")
    if device == "cpu" and steps is None:
        raise _err(path, f"{where} ({setting}/{method}/{seed}): steps is required for a CPU job (campaign.steps "
                         "is sized for a GPU)")
    preset = raw.get("preset")
    fixed = PROTOCOLS[protocol].preset
    if preset is not None and (not isinstance(preset, str) or not preset):
        raise _err(path, f"{where} ({setting}/{method}/{seed}): preset {preset!r}: expected a preset name")
    if preset is not None and fixed is not None and preset != fixed:
        raise _err(path, f"{where} ({setting}/{method}/{seed}): preset {preset!r}: protocol {protocol!r} trains on "
                         f"the {fixed!r} preset; leave preset out")
    cpu = raw.get("cpu")
    if cpu is not None and device != "cpu":
        raise _err(path, f"{where} ({setting}/{method}/{seed}): cpu: a cpu block applies to device: cpu jobs only")
    return Job(setting=setting, method=method, seed=seed, reward=raw["reward"], label=str(label), horizon=horizon,
               needs=tuple(needs), train=dict(train), group=group, device=device, protocol=protocol, steps=steps,
               preset=preset, cpu=None if cpu is None else _cpu(cpu, path, f"{where}: cpu"))


def load_plan(path: str | Path) -> Plan:
    """Read and parse a plan file (:class:`CampaignError` when missing or invalid)."""
    path = Path(path)
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CampaignError(f"no campaign plan at {path}") from None
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        raise CampaignError(f"cannot read the campaign plan {path}: {err}") from None
    return parse_plan(doc, path)


def unmet_needs(job: Job, plan: Plan, root: Path, holding: Mapping[str, bool] | None = None) -> tuple[str, ...]:
    """The needs of ``job`` that do not hold (``file:`` paths are relative to the repository ``root``;
    ``holding``: each gate's verdict, when already read from its raw output)."""
    out = []
    for n in job.needs:
        kind, _, target = n.partition(":")
        if kind == "gate" and not (holding[target] if holding is not None else plan.gates[target].verdict(root).holds):
            out.append(n)
        elif kind == "file" and not (root / target).is_file():
            out.append(n)
    return tuple(out)


def job_states(plan: Plan, ledger_root: Path, repo_root: Path) -> list[JobState]:
    """Every job of ``plan`` with its state against the ledger at ``ledger_root``."""
    states = []
    holding = {name: gate.verdict(Path(repo_root)).holds for name, gate in plan.gates.items()}  # each file read once
    for job in plan.jobs:
        if is_whole(Path(ledger_root) / job.key):
            states.append(JobState(job, "done"))
            continue
        unmet = unmet_needs(job, plan, Path(repo_root), holding)
        states.append(JobState(job, "blocked" if unmet else "pending", unmet))
    return states


def next_job(plan: Plan, ledger_root: Path, repo_root: Path, device: str = DEFAULT_DEVICE) -> Job | None:
    """The first pending job of ``device`` in plan order (None: every such job is done or blocked).

    Raises:
      CampaignError: ``device`` is not one of :data:`~specloco.campaign.protocol.DEVICES`.
    """
    if device not in DEVICES:
        raise CampaignError(f"device {device!r}: use one of {', '.join(DEVICES)}")
    for st in job_states(plan, ledger_root, repo_root):
        if st.state == "pending" and st.job.device == device:
            return st.job
    return None
