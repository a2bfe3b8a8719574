"""The campaign's training protocols and devices: what a plan job's ``protocol`` and ``device`` mean.

This module is the one place they are defined; :mod:`specloco.campaign.plan` validates jobs against
:data:`PROTOCOLS` and :data:`DEVICES`, :mod:`specloco.campaign.run` builds the training config from
:func:`train_overrides`, and :mod:`specloco.campaign.report` labels rows with :meth:`Protocol.describe`.

``scratch``
    PPO from a freshly initialised network, on the job's ``preset`` (default: the plan's
    ``campaign.preset``), for the job's env steps. The GPU jobs of the paper's tables use it.
``finetune``
    PPO from the bundled distilled policy of the job's setting
    (:func:`specloco.experts.reference.distilled_policy`) with
    :data:`specloco.pipeline.config.FINE_TUNE_OVERRIDES` (learning rate 3e-5, no speed curriculum, the
    policy's observation statistics kept, exploration std 0.1) on the ``smoke`` preset with the CPU batch shape
    :data:`specloco.pipeline.config.FINE_TUNE_CPU_BATCH`, for the job's env steps: the protocol of
    ``benchmarks/learnability.py finetune``, which a 2-core CPU can run for 10⁵ steps.

Importing this module loads no JAX (the fine-tuning overrides and the distilled policy are looked up
when a job is trained).
"""

from __future__ import annotations

import copy
import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

DEVICES: tuple[str, ...] = ("gpu", "cpu")
"""Where a job is trained; ``gpu`` is the default (plans written before CPU jobs existed)."""
DEFAULT_DEVICE = "gpu"
DEFAULT_PROTOCOL = "scratch"
INIT_DISTILLED = "distilled"
"""A protocol's ``init``: the bundled distilled policy of the job's setting."""


@dataclass(frozen=True)
class Protocol:
    """A training protocol of the campaign.

    Attributes:
      name: the plan's name for it (``finetune``, ``scratch``).
      start: what training starts from, for the tables (``from distilled``, ``from scratch``).
      preset: the training preset the protocol fixes (None: the job's ``preset``, else the plan's).
      init: :data:`INIT_DISTILLED` to start from the bundled distilled policy; None: a fresh network.
    """

    name: str
    start: str
    preset: str | None = None
    init: str | None = None

    def describe(self, steps: int, device: str, cores: int | str | None = None) -> str:
        """The row label of a budget under this protocol, e.g. ``fine-tuned from distilled, 100 k steps,
        2-core CPU`` (``cores`` None: the device alone)."""
        verb = "fine-tuned" if self.init is not None else "trained"
        where = device.upper() if cores is None else f"{cores}-core {device.upper()}"
        return f"{verb} {self.start}, {format_steps(steps)} steps, {where}"


PROTOCOLS: Mapping[str, Protocol] = {
    "scratch": Protocol(name="scratch", start="from scratch"),
    "finetune": Protocol(name="finetune", start="from distilled", preset="smoke", init=INIT_DISTILLED),
}
"""Every protocol a plan job may name."""


def format_steps(n: int) -> str:
    """``100 k``, ``2.5 M``, ``3 000`` (env steps, as the tables write them)."""
    if n >= 1_000_000:
        return f"{n / 1e6:.3g} M"
    if n >= 10_000:
        return f"{n / 1e3:.3g} k"
    return f"{n:,}".replace(",", " ")


def train_overrides(protocol: Protocol, setting: str, base: str | os.PathLike = ".") -> dict[str, Any]:
    """The :class:`~specloco.train.config.TrainConfig` fields ``protocol`` sets for a job of ``setting``.

    ``init`` is the distilled policy's folder relative to ``base`` (the working directory training
    runs in, the repository root for the campaign) when it lies inside it, so that the ledger entry's
    ``config.yaml`` names no machine path; else absolute.
    """
    if protocol.init is None:
        return {}
    from specloco.experts.reference import distilled_policy
    from specloco.pipeline.config import FINE_TUNE_CPU_BATCH, FINE_TUNE_OVERRIDES

    init = distilled_policy(setting).resolve()
    root = Path(base).resolve()
    shown = init.relative_to(root) if init.is_relative_to(root) else init
    return {"init": shown.as_posix(), **copy.deepcopy(dict(FINE_TUNE_OVERRIDES)), **FINE_TUNE_CPU_BATCH}


def settings_text(protocol: Protocol) -> str:
    """What ``protocol`` changes from its preset, in words for the tables' notes, e.g. ``the smoke
    preset, learning rate 3e-05, no speed curriculum, 128 envs × batch 128, observation statistics kept,
    exploration std 0.1`` (from the overrides themselves)."""
    over = train_overrides(protocol, "mg") if protocol.init is not None else {}
    parts = [f"the `{protocol.preset}` preset" if protocol.preset else "the job's preset"]
    if "learning_rate" in over:
        parts.append(f"learning rate {over['learning_rate']:g}")
    curriculum = (over.get("env_overrides") or {}).get("curriculum.enabled")
    if curriculum is False:
        parts.append("no speed curriculum")
    if "num_envs" in over:
        parts.append(f"{over['num_envs']} envs × batch {over.get('batch_size', '?')}")
    if over.get("freeze_normalizer"):
        parts.append("observation statistics kept")
    if over.get("init_action_std") is not None:
        parts.append(f"exploration std {over['init_action_std']:g}")
    return ", ".join(parts)


__all__ = ["DEVICES", "DEFAULT_DEVICE", "DEFAULT_PROTOCOL", "INIT_DISTILLED", "PROTOCOLS", "Protocol",
           "format_steps", "settings_text", "train_overrides"]
