"""Reward references used everywhere a reward is taken: ``heuristic``, ``stl:SPECSET``, ``code:FILE``.

A reward's options (its config dataclass: :class:`~specloco.rewards.heuristic.HeuristicConfig` or
:class:`~specloco.rewards.stl.STLRewardConfig`) are changed by dotted keys, e.g.
``{"termination_penalty": 2.0, "weights.pattern": 0.5}`` — ``specloco train --reward-set KEY=VALUE``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from specloco._overrides import override
from specloco.rewards.base import RewardError
from specloco.rewards.code import load_code_reward
from specloco.rewards.heuristic import HeuristicConfig, HeuristicReward
from specloco.rewards.stl import REWARD_DEFAULTS_KEY, STLReward, STLRewardConfig
from specloco.stl import load_spec_set


def _kind(ref: str) -> tuple[str, str]:
    text = str(ref).strip()
    if text == "heuristic":
        return "heuristic", ""
    kind, sep, target = text.partition(":")
    if sep and kind in ("stl", "code") and target:
        return kind, target
    raise RewardError(f"unknown reward {ref!r}; use 'heuristic', 'stl:<spec set name or path>' or 'code:<file.py>'")


def apply_overrides(config: Any, overrides: Mapping[str, Any], where: str = "reward") -> Any:
    """``config`` (a frozen dataclass) with dotted-key ``overrides`` applied
    (:func:`specloco._overrides.override`).

    ``"a"`` replaces field ``a``; ``"a.b"`` replaces entry ``b`` of the mapping field ``a``.

    Raises:
        RewardError: an unknown key (naming the valid ones) or a value of the wrong type.
    """
    return override(config, overrides, error=RewardError, where=where, noun="reward option")


def reward_config(ref: str, overrides: Mapping[str, Any] | None = None, *, horizon: int | None = None) -> Any:
    """The resolved config dataclass of the reward ``ref`` (None for ``code:`` rewards), without building it:
    the config's defaults, then an STL spec set's own choices (its ``metadata.reward_defaults``), then
    ``overrides``."""
    kind, target = _kind(ref)
    overrides = dict(overrides or {})
    if kind == "heuristic":
        return apply_overrides(HeuristicConfig(), overrides, f"reward {ref!r}")
    if kind == "stl":
        return _stl_config(load_spec_set(target), ref, overrides, horizon)
    if overrides:
        raise RewardError(f"reward {ref!r}: reward code takes no options (got {', '.join(overrides)})")
    return None


def _stl_config(spec_set, ref: str, overrides: Mapping[str, Any], horizon: int | None) -> STLRewardConfig:
    """The STL reward's config: defaults, then ``spec_set``'s own choices, then ``overrides``."""
    chosen = spec_set.metadata.get(REWARD_DEFAULTS_KEY) or {}
    if not isinstance(chosen, Mapping):
        raise RewardError(f"reward {ref!r}: the spec set's metadata.{REWARD_DEFAULTS_KEY} must be a mapping of "
                          f"reward options (e.g. {{alphas.tracking: 10}}), got {chosen!r}")
    config = apply_overrides(STLRewardConfig(), {**chosen, **dict(overrides or {})}, f"reward {ref!r}")
    return config if horizon is None else dataclasses.replace(config, horizon=horizon)


def config_dict(config: Any) -> dict[str, Any] | None:
    """A reward config as plain YAML-ready values (tuples as lists); None stays None."""
    if config is None:
        return None
    out = {}
    for f in dataclasses.fields(config):
        v = getattr(config, f.name)
        out[f.name] = list(v) if isinstance(v, tuple) else (dict(v) if isinstance(v, Mapping) else v)
    return out


def make_reward(ref: str, setting: str, *, horizon: int | None = None, overrides: Mapping[str, Any] | None = None):
    """Build a reward source from its reference.

    Args:
        ref: ``heuristic``; ``stl:<bundled name or path>`` (a fitted spec set); ``code:<path>``
            (Text2Reward-style code, checked in the sandbox before use).
        setting: training setting (``ga``/``mg``); an STL spec set must match it.
        horizon: robustness horizon H for STL rewards (overrides the spec set's).
        overrides: dotted-key options of the reward's config (module docstring).

    Raises:
        RewardError and the STL engine's typed errors, naming the bad reference, option or spec.
    """
    kind, target = _kind(ref)
    if kind == "stl":
        spec_set = load_spec_set(target)
        return STLReward(spec_set, _stl_config(spec_set, ref, overrides, horizon), setting=setting)
    config = reward_config(ref, overrides, horizon=horizon)
    if kind == "heuristic":
        return HeuristicReward(config)
    return load_code_reward(target)
