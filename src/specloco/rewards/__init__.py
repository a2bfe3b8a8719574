"""Reward sources for the joystick env (see :mod:`specloco.rewards.base` for the interface)."""

from specloco.rewards.base import RewardError, RewardSource, ZeroReward, check_reward_source
from specloco.rewards.heuristic import HeuristicConfig, HeuristicReward

__all__ = ["HeuristicConfig", "HeuristicReward", "RewardError", "RewardSource", "ZeroReward", "check_reward_source"]
