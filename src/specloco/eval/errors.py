"""Typed errors of the evaluation stage."""

from __future__ import annotations

from specloco.errors import SpeclocoError


class EvalError(SpeclocoError):
    """Bad evaluation input: a trace with inconsistent shapes, a corrupt metrics file, an unknown gait."""
