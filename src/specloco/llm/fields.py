"""The documented table of answer field names: what an LLM answer may call each field of a spec.

The importer (:mod:`specloco.llm.importers.formats`) looks a field up by its role, in this order of
names; a key matches after normalisation (lower case, every run of non-alphanumerics → ``_``), so
``Symbolic Form``, ``symbolic-form`` and ``symbolic_form`` are one name. The paper's recorded answers
use the first names of most rows; the others are the spellings chat answers use for the same field
(flat spec lists with ``id``/``category``/``regime``/``signals``/``parameters``, YAML answers, ...).

:func:`fields_table_markdown` renders the table for docs/llm-notations.md.
"""

from __future__ import annotations

#: role -> (accepted names, what the field holds). The order of names is the order of lookup.
FIELDS: dict[str, tuple[tuple[str, ...], str]] = {
    "name": (("name", "predicate_name", "id", "spec_name", "label", "title", "spec_id", "identifier"),
             "the spec's or predicate's name (also `predicate_<k>_name`)"),
    "predicate_form": (("symbolic_form", "form", "expression", "predicate", "condition", "constraint", "stl",
                        "formula", "stl_formula", "symbolic", "inequality", "latex", "stl_latex", "formula_latex",
                        "math"),
                       "a predicate's formula (plain, Unicode or LaTeX)"),
    "formula": (("formula", "stl_formula", "stl", "symbolic_stl", "specification", "expression", "stl_spec", "spec",
                 "latex", "stl_latex", "formula_latex", "math", "temporal_formula"),
                "a spec's or group's formula (split into one spec per conjunct)"),
    "predicates": (("predicates", "atomic_predicates", "atoms", "predicate_list", "constraints"),
                   "the list of a group's predicates"),
    "regime": (("gait_family", "gait", "mode", "gait_mode", "regime", "speed_regime", "gait_name", "regimes",
                "applies_to", "applicable_regimes", "for_regime", "for_regimes", "speed_regimes", "gaits_applied"),
               "the gait regime: a name (`trot`, `walk-like`), a list of names, or `all`"),
    "category": (("group", "category", "spec_group", "type", "role", "kind", "class", "spec_type"),
                 "safety, tracking or pattern (also `gait`, `task`, `stability` ...)"),
    "parameters": (("symbolic_parameters", "parameters", "params", "thresholds", "symbols", "constants"),
                   "the thresholds: names, names with a description or value, definitions (`e = abs(a - b)`), "
                   "or per-regime values"),
    "signals": (("signals", "signal_definitions", "signal_descriptions", "signal_list", "signals_used"),
                "the signals used, each with a description in words (matched to the registry by it)"),
    "signal": (("signal", "signals", "variable", "quantity", "category"),
               "a predicate's declared signal (a name or an alias; breaks ties with its symbol)"),
    "operator": (("operator", "op", "relation", "comparison", "comparator"),
                 "a predicate's comparison, to rebuild it from signal and parameters"),
    "reason": (("reason", "rationale", "description", "explanation", "why", "justification", "intent"),
               "why the spec is there (kept as its description)"),
}


def names(role: str) -> tuple[str, ...]:
    """The accepted field names of ``role`` (:data:`FIELDS`), in lookup order."""
    return FIELDS[role][0]


def fields_table_markdown() -> str:
    """The field table as Markdown."""
    lines = ["| Field | Names accepted (normalised, in lookup order) | Holds |", "|---|---|---|"]
    for role, (accepted, what) in FIELDS.items():
        lines.append(f"| {role} | {', '.join(f'`{n}`' for n in accepted)} | {what.replace('|', chr(92) + '|')} |")
    return "\n".join(lines) + "\n"
