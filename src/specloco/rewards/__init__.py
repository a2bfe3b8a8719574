"""Reward sources for the joystick env (the interface they implement: :mod:`specloco.env.reward`)."""

from specloco.rewards.base import RewardError
from specloco.rewards.heuristic import HeuristicConfig, HeuristicReward

__all__ = ["HeuristicConfig", "HeuristicReward", "RewardError"]
