"""The Barkour vB joystick environment (MJX), its signal registry and gait modes.

Submodules: :mod:`specloco.env.signals` (the registry every formula, prompt and dataset column comes
from), :mod:`specloco.env.gaits` (gait modes and contact-pattern shares), :mod:`specloco.env.joystick`
(the env, its config, domain randomisation and rollouts), :mod:`specloco.env.rollout` (the batched
rollout engine every caller runs on). This module only holds the typed errors,
so importing a submodule stays cheap.
"""

from __future__ import annotations

from specloco.errors import SpeclocoError


class EnvError(SpeclocoError):
    """Base of the env area's user-facing errors."""


class EnvConfigError(EnvError):
    """An env config key or value is invalid (the message names the key and the valid choices)."""


class SignalError(EnvError):
    """An unknown signal name or a malformed signal request."""


__all__ = ["EnvConfigError", "EnvError", "SignalError"]
