"""The root of specloco's typed errors.

Every error a user can cause (bad spec text, unknown signal, corrupt dataset, unsafe reward code, ...)
derives from :class:`SpeclocoError`. The CLI prints its message and exits with code 2; nothing else
escapes as a traceback.
"""

from __future__ import annotations


class SpeclocoError(Exception):
    """Base class of all user-facing specloco errors."""

    exit_code: int = 2
