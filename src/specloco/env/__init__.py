"""The Barkour vB joystick environment (MJX), its signal functions and gait modes.

Submodules: :mod:`specloco.env.signals` (one compute function per signal of
:mod:`specloco.catalog`), :mod:`specloco.env.gaits` (gait modes and contact-pattern shares),
:mod:`specloco.env.config` (the env config and its defaults), :mod:`specloco.env.randomize` (domain
randomisation), :mod:`specloco.env.reward` (the reward interface the env calls),
:mod:`specloco.env.joystick` (the env and its rollouts), :mod:`specloco.env.rollout` (the batched
rollout engine every caller runs on), :mod:`specloco.env.physics_c` (the ``mujoco_c`` physics backend). This module only holds the typed errors, so importing a
submodule stays cheap.
"""

from __future__ import annotations

from specloco.catalog import SignalError
from specloco.errors import SpeclocoError


class EnvError(SpeclocoError):
    """Base of the env area's user-facing errors."""


class EnvConfigError(EnvError):
    """An env config key or value is invalid (the message names the key and the valid choices)."""


class PhysicsBackendError(EnvConfigError):
    """The ``physics`` option names an unknown backend, or ``mujoco_c`` where it cannot run (a GPU,
    several local devices)."""


__all__ = ["EnvConfigError", "EnvError", "PhysicsBackendError", "SignalError"]
