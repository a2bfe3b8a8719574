"""The campaign's one error type (its own module, so that plan, ledger and run import it without
importing each other)."""

from __future__ import annotations

from specloco.errors import SpeclocoError


class CampaignError(SpeclocoError):
    """A campaign plan, ledger or run is invalid (the message names the value and the file)."""
