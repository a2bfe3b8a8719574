"""The campaign plan (``results/plan.yaml``): the ordered training jobs of the paper's tables.

A plan has three sections::

    campaign:   settings shared by every job (preset, env-step budget, time budget, evaluation protocol)
    gates:      named conditions with a recorded verdict, e.g. "the STL reward is learnable on the CPU"
    jobs:       the jobs, in the order they are run; each names its setting, method, seed, reward and
                what it needs (``gate:<name>`` holding, ``file:<repo path>`` existing)

A job is *done* when its ledger entry is whole (:mod:`specloco.campaign.ledger`), *blocked* while one
of its needs is unmet, else *pending*; :func:`next_job` is the first pending job in plan order.
Nothing here imports JAX.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from specloco.errors import SpeclocoError
from specloco.vocab import SETTINGS

PAPER_STEPS = 400_000_000
"""Env steps the paper's code trained each policy for (the ``paper`` preset's default budget)."""

_METHOD = re.compile(r"^[a-z0-9][a-z0-9_-]*$")
_GATE = re.compile(r"^[a-z0-9][a-z0-9_.-]*$")


class CampaignError(SpeclocoError):
    """A campaign plan, ledger or run is invalid (the message names the value and the file)."""


@dataclass(frozen=True)
class Gate:
    """A named condition with a recorded verdict.

    Attributes:
      name: the name jobs refer to as ``gate:<name>``.
      holds: the verdict; jobs that need the gate are blocked while it is false.
      evidence: where the verdict comes from (a benchmark, its date and figures).
    """

    name: str
    holds: bool
    evidence: str = ""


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

    @property
    def key(self) -> str:
        """``<setting>/<method>/<seed>``: the job's name and its ledger entry's path."""
        return f"{self.setting}/{self.method}/{self.seed}"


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
    """

    preset: str = "paper"
    steps: int = 20_000_000
    eval_every: int = 2_457_600
    time_budget: float = 240.0
    wall_limit: float = 600.0
    speeds: tuple[float, ...] | None = None
    rollouts: int = 20
    eval_steps: int = 500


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
        if not isinstance(raw, Mapping) or not isinstance(raw.get("holds"), bool):
            raise _err(path, f"gate {name!r}: expected {{holds: true|false, evidence: ...}}, got {raw!r}")
        gates[name] = Gate(name=name, holds=raw["holds"], evidence=str(raw.get("evidence", "")))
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
                   "speeds": tuple, "rollouts": int, "eval_steps": int}


def _settings(raw: Any, path: Path | None) -> CampaignSettings:
    if not isinstance(raw, Mapping):
        raise _err(path, f"'campaign' must be a mapping, got {raw!r}")
    unknown = sorted(set(raw) - set(_SETTING_FIELDS))
    if unknown:
        raise _err(path, f"campaign: unknown field(s) {unknown}; valid: {', '.join(_SETTING_FIELDS)}")
    values: dict[str, Any] = {}
    for name, value in raw.items():
        kind = _SETTING_FIELDS[name]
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
            raise _err(path, f"campaign: {name}={value!r} is not a valid {kind.__name__}"
                             + (" (> 0)" if kind in (int, float) else ""))
        values[name] = value
    return CampaignSettings(**values)


_JOB_FIELDS = ("setting", "method", "seed", "reward", "label", "horizon", "needs", "train", "group")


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
    return Job(setting=setting, method=method, seed=seed, reward=raw["reward"], label=str(label), horizon=horizon,
               needs=tuple(needs), train=dict(train), group=group)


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


def unmet_needs(job: Job, plan: Plan, root: Path) -> tuple[str, ...]:
    """The needs of ``job`` that do not hold (``file:`` paths are relative to the repository ``root``)."""
    out = []
    for n in job.needs:
        kind, _, target = n.partition(":")
        if kind == "gate" and not plan.gates[target].holds:
            out.append(n)
        elif kind == "file" and not (root / target).is_file():
            out.append(n)
    return tuple(out)


def job_states(plan: Plan, ledger_root: Path, repo_root: Path) -> list[JobState]:
    """Every job of ``plan`` with its state against the ledger at ``ledger_root``."""
    from specloco.campaign.ledger import is_whole

    states = []
    for job in plan.jobs:
        if is_whole(Path(ledger_root) / job.key):
            states.append(JobState(job, "done"))
            continue
        unmet = unmet_needs(job, plan, Path(repo_root))
        states.append(JobState(job, "blocked" if unmet else "pending", unmet))
    return states


def next_job(plan: Plan, ledger_root: Path, repo_root: Path) -> Job | None:
    """The first pending job in plan order (None: every job is done or blocked)."""
    for st in job_states(plan, ledger_root, repo_root):
        if st.state == "pending":
            return st.job
    return None
