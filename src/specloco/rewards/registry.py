"""Reward references used everywhere a reward is taken: ``heuristic``, ``stl:SPECSET``, ``code:FILE``."""

from __future__ import annotations

from specloco.rewards.base import RewardError


def make_reward(ref: str, setting: str, *, horizon: int | None = None, stl_config=None):
    """Build a reward source from its reference.

    Args:
        ref: ``heuristic``; ``stl:<bundled name or path>`` (a fitted spec set); ``code:<path>``
            (Text2Reward-style code, checked in the sandbox before use).
        setting: training setting (``ga``/``mg``); an STL spec set must match it.
        horizon: robustness horizon H for STL rewards (overrides the spec set's).
        stl_config: an :class:`~specloco.rewards.stl.STLRewardConfig` (its horizon is replaced
            by ``horizon`` when given).

    Raises:
        RewardError and the STL engine's typed errors, naming the bad reference or spec.
    """
    import dataclasses

    text = str(ref).strip()
    if text == "heuristic":
        from specloco.rewards.heuristic import HeuristicReward

        return HeuristicReward()
    kind, sep, target = text.partition(":")
    if sep and kind == "stl" and target:
        from specloco.rewards.stl import STLReward, STLRewardConfig
        from specloco.stl import load_spec_set

        config = stl_config or STLRewardConfig()
        if horizon is not None:
            config = dataclasses.replace(config, horizon=horizon)
        return STLReward(load_spec_set(target), config, setting=setting)
    if sep and kind == "code" and target:
        from specloco.rewards.code import load_code_reward

        return load_code_reward(target)
    raise RewardError(f"unknown reward {ref!r}; use 'heuristic', 'stl:<spec set name or path>' or 'code:<file.py>'")
