"""Typed errors of the LLM layer (spec proposal, recorded-output import, reward-code generation)."""

from __future__ import annotations

from specloco.errors import SpeclocoError


class LLMError(SpeclocoError):
    """Base class of all errors raised by :mod:`specloco.llm`."""


class LLMConfigError(LLMError):
    """A bad option: unknown setting or provider, impossible sampling parameters, missing file."""


class LLMAuthError(LLMError):
    """The API key is missing or the server rejected it (HTTP 401/403)."""


class LLMConnectionError(LLMError):
    """The server could not be reached (refused, DNS failure, reset) after all retries."""


class LLMTimeoutError(LLMError):
    """The server did not answer within the timeout, on every try."""


class LLMServerError(LLMError):
    """The server kept answering 429 or 5xx until the retries ran out, or refused the request (4xx)."""

    def __init__(self, message: str, status: int | None = None):
        super().__init__(message)
        self.status = status


class LLMCacheMissError(LLMError):
    """``--offline`` was given and the response cache has no entry for this exact request."""


class LLMResponseError(LLMError):
    """A response could not be understood (no JSON object, no code block, empty or refused answer)."""


class SpecGenerationError(LLMError):
    """No valid spec came out of the model within the allowed repair rounds.

    Attributes:
        errors: every error message collected, one string per problem, prefixed by sample and attempt.
    """

    def __init__(self, message: str, errors: list[str] | None = None):
        self.errors = list(errors or [])
        detail = "\n".join(f"  - {e}" for e in self.errors[-40:])
        super().__init__(message + ("\n" + detail if detail else ""))


class ImportFormatError(LLMError):
    """A recorded LLM output file is not JSON, or holds nothing that looks like a predicate or formula."""
