"""Typed errors of the experts stage."""

from __future__ import annotations

from specloco.errors import SpeclocoError


class ExpertError(SpeclocoError):
    """A user-caused problem with an expert: a bad parameter table, an unknown gait or regime, an actor
    reference that names nothing, a policy that cannot be loaded."""
