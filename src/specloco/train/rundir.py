"""The run directory of a training run: its file names, its config and state, its checkpoints.

``specloco train`` (:mod:`specloco.train.ppo`) writes::

    RUN_DIR/
      config.yaml        resolved config: {train: TrainConfig fields, env: env config, reward: {...},
                         versions: {package: version}}
      run.json           status (running | complete | budget | interrupted | failed), steps reached, budget, segments
      metrics.csv        one row per evaluation: step, segment, wall_s, every eval/* and training/*
                         metric brax reports (reward terms as eval/episode_reward/*, eval/episode_stl/*,
                         eval/episode_stl_group/*, eval/episode_t2r/*)
      tb/                TensorBoard events of the same metrics (tensorboardX)
      checkpoints/<step:012d>/{params/, meta.json}    at every evaluation and at the end
      policy.msgpack     the latest policy (normaliser + policy parameters + meta), for load_policy
      .lock              while train / resume / distill writes the run: the writer (pid, host, since);
                         a second writer is refused (specloco._lock)

This module names those files and reads them; it imports no JAX, so the pipeline, the evaluator and the
report can look at a run cheaply. Parameters (checkpoint ``params/``, the policy file) are read and
written by :mod:`specloco.train.checkpoints`.
"""

from __future__ import annotations

import enum
import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from specloco._io import atomic_write_text, seal_problem
from specloco.train.config import RunDirError, TrainConfig, from_dict

CONFIG_FILE = "config.yaml"
RUN_FILE = "run.json"
METRICS_FILE = "metrics.csv"
TB_DIR = "tb"
CHECKPOINT_DIR = "checkpoints"
CHECKPOINT_META = "meta.json"
CHECKPOINT_PARAMS = "params"
POLICY_FILE = "policy.msgpack"


def policy_path(run_dir: str | os.PathLike) -> Path:
    """``RUN_DIR/policy.msgpack``."""
    return Path(run_dir) / POLICY_FILE


def checkpoint_path(run_dir: str | os.PathLike, step: int) -> Path:
    """The folder of the checkpoint at global env step ``step``, ``RUN_DIR/checkpoints/<step:012d>``."""
    return Path(run_dir) / CHECKPOINT_DIR / f"{int(step):012d}"


def read_json(path: str | os.PathLike) -> Any:
    """Parse a JSON file and check its ``self_sha256`` when it has one (written by
    :func:`specloco.train.checkpoints.write_json`; older files have none and load unchecked).

    Raises:
      RunDirError: unreadable (missing, truncated, not JSON) or damaged (the hash does not match).
    """
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:  # ValueError: bad JSON or bad UTF-8 (truncated, bit-flipped)
        raise RunDirError(f"cannot read {path}: {err}") from None
    problem = seal_problem(doc)
    if problem:
        raise RunDirError(f"{path}: {problem}")
    return doc


# ------------------------------------------------------------------------------------------------
# config.yaml and run.json


def read_config(run_dir: str | os.PathLike, *, required: bool = True) -> dict[str, Any]:
    """The ``config.yaml`` document (sections ``train``, ``env``, ``reward``, ``versions``).

    Args:
      run_dir: the run directory.
      required: False: ``{}`` when the file is missing, unreadable or not a mapping (evaluation and
        reports read it for provenance only, and must not fail on it).

    Raises:
      RunDirError: (``required``) the file is missing, unreadable or not a mapping.
    """
    path = Path(run_dir) / CONFIG_FILE
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        if not required:
            return {}
        raise RunDirError(f"{run_dir} is not a run directory: {CONFIG_FILE} is missing") from None
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        if not required:
            return {}
        raise RunDirError(f"cannot read {path}: {err}") from None
    if not isinstance(doc, dict):
        if not required:
            return {}
        raise RunDirError(f"{path}: expected a mapping with 'train', 'env', 'reward' and 'versions' sections")
    return doc


def read_train_section(run_dir: str | os.PathLike) -> dict[str, Any]:
    """The ``train`` section of ``config.yaml`` as written, for provenance (the setting, horizon and
    reward a policy was trained with): ``{}`` when the file or the section is missing or unreadable.
    Nothing is validated (:func:`read_run_config` does)."""
    train = read_config(run_dir, required=False).get("train")
    return train if isinstance(train, dict) else {}


def write_config(run_dir: str | os.PathLike, doc: dict[str, Any]) -> Path:
    """Write the ``config.yaml`` document atomically (keys in the given order); a ``str`` enum such as
    :class:`specloco.vocab.Setting` is written as its plain value (``mg``)."""
    return atomic_write_text(Path(run_dir) / CONFIG_FILE, yaml.safe_dump(_plain(doc), sort_keys=False, width=100))


def _plain(value: Any) -> Any:
    """``value`` with every ``str`` enum (a parsed setting) replaced by its plain string, for yaml.safe_dump."""
    if isinstance(value, enum.Enum) and isinstance(value, str):
        return value.value
    if isinstance(value, dict):
        return {_plain(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value)(_plain(v) for v in value)
    return value


def read_run_config(run_dir: str | os.PathLike) -> TrainConfig:
    """The :class:`TrainConfig` stored in ``RUN_DIR/config.yaml`` (its ``train`` section).

    Raises:
      RunDirError: no readable config, or one without a ``train`` section.
      TrainConfigError: the section holds an invalid value.
    """
    doc = read_config(run_dir)
    path = Path(run_dir) / CONFIG_FILE
    if "train" not in doc:
        raise RunDirError(f"{path}: expected a mapping with a 'train' section")
    return from_dict(doc["train"], where=str(path))


def read_run_state(run_dir: str | os.PathLike) -> dict[str, Any]:
    """The ``run.json`` document (status, steps, budget, segments, ...).

    Raises:
      RunDirError: the file is missing, unreadable or not a JSON object.
    """
    path = Path(run_dir) / RUN_FILE
    if not path.exists():
        raise RunDirError(f"{run_dir} is not a run directory: {RUN_FILE} is missing")
    try:
        state = read_json(path)
        if not isinstance(state, dict):
            raise RunDirError(f"{path}: expected a JSON object")
    except RunDirError as err:
        raise RunDirError(f"{err}. The run's state is lost but its checkpoints are not: start a new run from the "
                          f"last one with specloco train --init {Path(run_dir) / CHECKPOINT_DIR}/<step> --out NEW_RUN "
                          f"(or restore {RUN_FILE} from a backup)") from None
    return state


# ------------------------------------------------------------------------------------------------
# checkpoints


@dataclass(frozen=True)
class Checkpoint:
    """A complete checkpoint on disk: its folder, global env step and meta."""

    path: Path
    step: int
    meta: dict[str, Any]

    @property
    def params_path(self) -> Path:
        return self.path / CHECKPOINT_PARAMS

    @property
    def meta_path(self) -> Path:
        return self.path / CHECKPOINT_META


def is_checkpoint(folder: str | os.PathLike) -> bool:
    """Whether ``folder`` holds a complete checkpoint (``params/``, and ``meta.json``, which is written last)."""
    folder = Path(folder)
    return (folder / CHECKPOINT_META).is_file() and (folder / CHECKPOINT_PARAMS).is_dir()


class CheckpointError(RunDirError):
    """A checkpoint that is truncated or damaged; the message names its folder and what to do."""

    def __init__(self, folder: Path, problem: str):
        self.folder, self.problem = Path(folder), problem
        super().__init__(f"checkpoint {folder} is damaged: {problem}. specloco train --resume falls back to the "
                         f"previous complete checkpoint by itself; elsewhere move this folder out of "
                         f"{CHECKPOINT_DIR}/ to use the one before it")


def scan_checkpoints(run_dir: str | os.PathLike) -> tuple[list[Checkpoint], list[CheckpointError]]:
    """(complete checkpoints, oldest (lowest step) first; the damaged ones: a ``meta.json`` that does
    not parse or fails its ``self_sha256``). Incomplete ones (no ``meta.json`` yet: a save that was cut
    short) are neither; the parameters themselves are checked when they are loaded
    (:func:`specloco.train.checkpoints.load_checkpoint_params`)."""
    root = Path(run_dir) / CHECKPOINT_DIR
    out: list[Checkpoint] = []
    damaged: list[CheckpointError] = []
    if not root.is_dir():
        return out, damaged
    for d in sorted(root.iterdir()):
        # hidden folders are saves in progress, replaced checkpoints being deleted or damaged ones set aside
        if not (d.is_dir() and d.name.isdigit() and is_checkpoint(d)):
            continue
        try:
            meta = read_json(d / CHECKPOINT_META)
            if not isinstance(meta, dict):
                raise RunDirError(f"{d / CHECKPOINT_META}: expected a JSON object")
            step = int(meta.get("step", int(d.name)))
        except (RunDirError, TypeError, ValueError) as err:
            damaged.append(CheckpointError(d, str(err)))
            continue
        out.append(Checkpoint(d, step, meta))
    out.sort(key=lambda c: c.step)
    return out, damaged


def list_checkpoints(run_dir: str | os.PathLike) -> list[Checkpoint]:
    """Complete checkpoints of a run, oldest (lowest step) first; incomplete or damaged ones are skipped."""
    return scan_checkpoints(run_dir)[0]


def latest_checkpoint(run_dir: str | os.PathLike, *, required: bool = True) -> Checkpoint | None:
    """The newest complete checkpoint (None when there is none and not ``required``).

    Raises:
      RunDirError: (``required``) the run has none.
    """
    found, damaged = scan_checkpoints(run_dir)
    if found:
        return found[-1]
    if not required:
        return None
    why = f"; damaged: {'; '.join(e.problem for e in damaged)}" if damaged else ""
    raise RunDirError(f"{run_dir}: no complete checkpoint under {CHECKPOINT_DIR}/ (nothing to resume from{why})")



def package_versions() -> dict[str, str]:
    """Installed versions of specloco and the packages a run depends on (config.yaml `versions`)."""
    import importlib.metadata as md

    out = {}
    for pkg in ("specloco", "jax", "jaxlib", "brax", "mujoco", "mujoco-mjx", "flax", "optax", "orbax-checkpoint"):
        try:
            out[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            pass
    return out


__all__ = [
    "CHECKPOINT_DIR", "CHECKPOINT_META", "CHECKPOINT_PARAMS", "CONFIG_FILE", "METRICS_FILE", "POLICY_FILE",
    "RUN_FILE", "TB_DIR", "Checkpoint", "CheckpointError", "RunDirError", "checkpoint_path", "is_checkpoint", "latest_checkpoint",
    "list_checkpoints", "package_versions", "scan_checkpoints", "policy_path", "read_config", "read_json", "read_run_config", "read_run_state",
    "read_train_section", "write_config",
]
