"""Diagnostics of an import: what happened to each predicate of the source file, as JSON or Markdown."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from specloco.stl import SpecSet

STATUSES = ("mapped", "approximate", "unmapped", "duplicate")


@dataclass(frozen=True)
class PredicateReport:
    """What happened to one predicate (or formula conjunct) of the source file.

    Attributes:
        name: the predicate's name in the file (or a made-up ``<group>_<k>`` for formula-only atoms).
        source: JSON path of the predicate in the file.
        original: the text as the model wrote it.
        status: ``mapped`` | ``approximate`` (mapped, but a name or form was approximated) |
            ``unmapped`` | ``duplicate``.
        spec: the spec it became (``None`` when unmapped).
        formula: the canonical formula (``None`` when unmapped).
        group, mode: where it went.
        notes: every rewrite applied (aliases, definitions, window renames, operator spellings).
        reason: why it was not imported (unmapped) or what it duplicates.
    """

    name: str
    source: str
    original: str
    status: str
    spec: str | None = None
    formula: str | None = None
    group: str | None = None
    mode: str | None = None
    notes: tuple[str, ...] = ()
    reason: str | None = None


@dataclass(frozen=True)
class ImportReport:
    source_file: str
    source_sha256: str
    setting: str
    spec_set_name: str
    predicates: tuple[PredicateReport, ...]
    llm_warnings: tuple[str, ...] = ()
    answer_notes: tuple[str, ...] = ()  # how the answer's text was read (a fenced JSON block, YAML, a list ...)

    def counts(self) -> dict[str, int]:
        return {s: sum(1 for p in self.predicates if p.status == s) for s in STATUSES}

    @property
    def unmapped(self) -> tuple[PredicateReport, ...]:
        return tuple(p for p in self.predicates if p.status == "unmapped")

    def to_dict(self) -> dict[str, Any]:
        return {
            "source_file": self.source_file,
            "source_sha256": self.source_sha256,
            "setting": self.setting,
            "spec_set": self.spec_set_name,
            "counts": self.counts(),
            "predicates": [dataclasses.asdict(p) for p in self.predicates],
            "llm_warnings": list(self.llm_warnings),
            **({"answer": list(self.answer_notes)} if self.answer_notes else {}),
        }

    def to_markdown(self) -> str:
        c = self.counts()
        lines = [
            f"# Import report: {self.spec_set_name}",
            "",
            f"- source: `{self.source_file}` (sha256 `{self.source_sha256[:16]}…`)",
            f"- setting: {self.setting}",
            *([f"- answer: {_md('; '.join(self.answer_notes))}"] if self.answer_notes else []),
            f"- predicates: {c['mapped']} mapped, {c['approximate']} mapped approximately, "
            f"{c['unmapped']} not mapped, {c['duplicate']} duplicates skipped",
            "",
        ]
        if self.unmapped:
            lines += ["## Not mapped", "", "| Predicate | Where | As written | Reason |", "|---|---|---|---|"]
            for p in self.unmapped:
                lines.append(f"| {p.name} | `{p.source}` | `{_md(p.original)}` | {_md(p.reason or '')} |")
            lines.append("")
        lines += ["## Imported", "", "| Spec | Group | Mode | Formula | As written | Notes |", "|---|---|---|---|---|---|"]
        for p in self.predicates:
            if p.status in ("mapped", "approximate"):
                approx = "**approximate**: " if p.status == "approximate" else ""
                lines.append(
                    f"| {p.spec} | {p.group} | {p.mode or '-'} | `{_md(p.formula or '')}` | `{_md(p.original)}` | "
                    f"{approx}{_md('; '.join(p.notes))} |"
                )
        dups = [p for p in self.predicates if p.status == "duplicate"]
        if dups:
            lines += ["", "## Duplicates skipped", ""]
            by_source: dict[str, list[PredicateReport]] = {}
            for p in dups:
                by_source.setdefault(p.source, []).append(p)
            for src, items in by_source.items():
                what = ", ".join(sorted({(p.reason or "").replace("repeats ", "") for p in items}))
                lines.append(f"- `{src}`: {len(items)} conjunct(s) repeating {_md(what)}")
        if self.llm_warnings:
            lines += ["", "## Warnings written by the model", ""]
            lines += [f"- {_md(w)}" for w in self.llm_warnings]
        return "\n".join(lines) + "\n"


def _md(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


@dataclass(frozen=True)
class ImportResult:
    """The imported spec set (``None`` when nothing could be mapped) and the report."""

    spec_set: SpecSet | None
    report: ImportReport
