"""The rewards area's typed error.

Reward sources implement the env's reward interface (:mod:`specloco.env.reward`, what the env calls
each control step) without importing it: the interface is structural.
"""

from __future__ import annotations

from specloco.errors import SpeclocoError


class RewardError(SpeclocoError):
    """A reward source is malformed or its configuration is invalid."""
