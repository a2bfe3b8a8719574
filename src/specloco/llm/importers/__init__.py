"""Import recorded LLM outputs (the paper's JSON format and look-alikes) into a specloco spec set.

What is read (:mod:`specloco.llm.answers`, :mod:`.formats`)
    An answer's text: JSON (also fenced or inside prose, also with LaTeX backslashes left unescaped),
    YAML, or a plain list of formulas with regime labels; in it, *groups*: objects with a
    ``predicates`` list and/or a formula string, their fields named as :mod:`specloco.llm.fields`
    lists. Formulas may be written in LaTeX (:mod:`specloco.llm.latex`). The paper's gait-agnostic file (``stl_specifications`` →
    ``specification_group_N``) and gait-aware file (``shared_specifications`` + ``gait_templates``)
    are two instances; specloco's own answer format (``{"specs": [...]}``) is another. A group's
    safety/tracking/pattern role comes from its key (``safety_specification``, ``gait_specification``,
    ``mode_specific_safety``), else from the predicate's category (``"signal": "Velocity tracking"``),
    else from the signals used. Its gait mode comes from a ``gait_family``/``mode``/``gait`` field or
    key (``walk-like`` → ``walking_trot``). ``combined_*`` formulas only repeat the groups: what they
    add is imported, what they repeat is counted as a duplicate.

One spec per predicate (:mod:`.candidates`)
    A group formula is split into one spec per conjunct; a formula that does not split (``or``,
    nested temporal operators) becomes one spec. Window symbols other than ``H`` (``H_safety``,
    ``H_walk``) become ``H``: the robustness horizon is one number per run (the paper chose it from
    {1, 5, 10, 20, 30}).

Names (:mod:`.resolve`)
    Each identifier becomes a catalogue signal, a definition the model gave (simplified back to a
    signal, :mod:`.normalise`), an alias, or a parameter; anything else is unmapped with the reason.

Everything that cannot be mapped is listed per predicate, with the reason, in the report
(:mod:`.report`); the rest is imported (:mod:`.build`). Nothing here raises on messy content: only a
file that is not JSON, or holds no predicate and no formula at all, raises :class:`ImportFormatError`.
"""

from specloco.llm.importers.build import import_llm_output, write_import
from specloco.llm.importers.report import STATUSES, ImportReport, ImportResult, PredicateReport

__all__ = ["STATUSES", "ImportReport", "ImportResult", "PredicateReport", "import_llm_output", "write_import"]
