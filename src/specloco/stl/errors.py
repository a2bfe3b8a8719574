"""Typed errors of the STL engine. Every one names the bad token or value and, where known, its place."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

from specloco.errors import SpeclocoError


class SpecError(SpeclocoError):
    """Base class of every error about a formula, a spec or a spec set."""


class SpecSyntaxError(SpecError):
    """Formula text that does not parse, with line, column and a caret under the bad spot."""

    def __init__(self, message: str, text: str = "", line: int | None = None, column: int | None = None):
        self.reason = message
        self.text = text
        self.line = line
        self.column = column
        super().__init__(self._render())

    def _render(self) -> str:
        if self.line is None or self.column is None:
            return self.reason
        lines = self.text.splitlines() or [""]
        src = lines[self.line - 1] if 0 < self.line <= len(lines) else ""
        # Show at most 70 characters around the error so a 1 MB line stays readable.
        start = max(0, self.column - 36)
        snippet = src[start : start + 72]
        caret = " " * (self.column - 1 - start) + "^"
        return f"{self.reason} (line {self.line}, column {self.column})\n  {snippet}\n  {caret}"


class UnknownSignalError(SpecError):
    """An identifier that must be a signal is not one; lists the closest known names."""

    def __init__(self, name: str, known: Iterable[str], where: str = ""):
        self.name = name
        self.suggestions = tuple(difflib.get_close_matches(name, sorted(set(known)), n=3, cutoff=0.5))
        hint = f"; did you mean {', '.join(repr(s) for s in self.suggestions)}?" if self.suggestions else ""
        prefix = f"{where}: " if where else ""
        super().__init__(f"{prefix}unknown signal {name!r}{hint}")


class UnboundParameterError(SpecError):
    """A parameter (or symbolic window bound) has no value at evaluation time."""

    def __init__(self, names: Iterable[str], where: str = "", note: str = ""):
        self.names = tuple(sorted(set(names)))
        prefix = f"{where}: " if where else ""
        listed = ", ".join(repr(n) for n in self.names)
        super().__init__(f"{prefix}no value for parameter(s) {listed}" + (f" ({note})" if note else ""))


class WindowError(SpecError):
    """A temporal window that cannot be used (empty, negative, non-integer, longer than allowed)."""


class TraceError(SpecError):
    """Signal data that cannot be evaluated: missing column, wrong shape, NaN or inf values."""


class SpecSetError(SpecError):
    """A spec-set file or object that is malformed; the message names the spec and the field."""
