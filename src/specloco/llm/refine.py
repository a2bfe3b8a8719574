"""``specloco refine``: ask the LLM to revise a spec set's *structure* from measured evidence.

Evidence (each part optional; what is missing is said so in the prompt and the report):

* the expert-consistency filter: per spec its decision, median and 5 % quantile robustness and
  satisfaction rate on the expert data (per regime in the gait-aware setting), read from a filter
  report's JSON (``*.filter-report.json`` / the pipeline's ``*.filtered.json``, beside the Markdown;
  an old report with no JSON has its Markdown table parsed: :func:`specloco.llm.evidence.read_filter_report`)
  or from a filtered spec set's own ``filter`` records;
* a training run: per spec the mean per-step robustness at the run's last evaluation
  (``eval/episode_stl/<spec>`` ÷ ``eval/avg_episode_length`` in ``metrics.csv``; logged only when the
  run made training evaluations);
* an evaluation folder (``metrics.json``): per commanded speed the survival, success and gait match,
  and per spec its mean robustness at each speed and the share of rollouts whose mean robustness is
  non-negative.

The answer format is the proposal format (:mod:`specloco.llm.schema`) plus a ``changes`` list (spec,
action, the spec it replaces, the reason). The answer is validated, repaired, cached and logged by the
same loop as ``specloco generate`` (:func:`specloco.llm.propose.propose_spec_set`); every parameter of
the revised set is left without a value, so thresholds are always fitted again from expert data. A
number the model gives for a parameter is discarded and listed in the report.

Outputs for ``--out NEW.yaml``: ``NEW.yaml`` (the revised symbolic set), ``NEW.refine-report.md``
(the evidence, the structural diff against the old set with the reason per change) and
``NEW.llm-log.json`` (every attempt, as ``generate`` writes it).

The evidence is read by :mod:`specloco.llm.evidence`; this module builds the prompt, asks, diffs and
writes.
"""

from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping

from specloco import __version__
from specloco._io import atomic_write_text
from specloco.llm.client import ChatClient
from specloco.llm.errors import LLMResponseError
from specloco.llm.evidence import (  # noqa: F401  (the evidence readers, re-exported)
    Evidence, ExpertStats, RefineEvidenceError, SpecEvidence, SpeedOutcome, gather_evidence, read_evaluation,
    read_filter_report, read_train_robustness,
)
from specloco.llm.extract import extract_json
from specloco.llm.prompts import (
    ROBOT, Prompt, grammar_text, objective_text, signal_table, spec_rules,
)
from specloco.llm.propose import (
    ProposalResult, ProposeConfig, check_sampling, propose_spec_set, write_proposal,
)
from specloco.llm.schema import response_schema, snake_name, spec_list
from specloco.stl import SpecSet, SpecSetError, load_spec_set

REFINE_PROMPT_VERSION = "specloco-refine/1"
"""Changes whenever the refine prompt's wording or layout changes (recorded in the spec set's metadata)."""

CHANGE_ACTIONS = ("keep", "revise", "add", "remove")


@dataclass(frozen=True)
class RefineConfig:
    """How to ask for the revision.

    Attributes:
        temperature: sampling temperature (``None``: the server's default).
        seed: sampling seed sent to the server.
        max_repairs: re-asks after an invalid answer (attempts = 1 + max_repairs).
        strict: fail when any revised spec is still invalid after the repairs (default: keep the valid
            ones and list the others in the report).
        name: name of the new spec set (default: the ``--out`` file's name).
    """

    temperature: float | None = None
    seed: int | None = None
    max_repairs: int = 2
    strict: bool = False
    name: str | None = None

    def __post_init__(self) -> None:
        check_sampling(self.max_repairs, self.temperature)


# --------------------------------------------------------------------------------------------------
# The prompt


def _num(x: float | None) -> str:
    return "n/a" if x is None else f"{x:.4g}"


def _pct(x: float | None) -> str:
    return "n/a" if x is None else f"{100 * x:.0f} %"


def _speeds(xs) -> str:
    return ", ".join(f"{v:g}" for v in xs)


def failed_speeds(evidence: Evidence) -> dict[str, list[float]]:
    """``survival``/``success``/``gait`` -> the commanded speeds where that measure fell short."""
    return {"survival": [s.cmd_vx for s in evidence.speeds if s.survival < 1.0],
            "success": [s.cmd_vx for s in evidence.speeds if s.success < 1.0],
            "gait": [s.cmd_vx for s in evidence.speeds if s.gait_failed]}


def _spec_block(e: SpecEvidence) -> str:
    active = f", active only in {', '.join(e.active_modes)} after the filter" if e.active_modes else ""
    lines = [f"- {e.name} (group {e.group}, mode {e.mode or 'all'}{active}): {e.formula}"]
    if e.expert is not None:
        x = e.expert
        flags = f", flagged {', '.join(x.flags)}" if x.flags else ""
        lines.append(f"  experts: {x.decision}{flags}; median robustness {_num(x.median)}, 5 % quantile "
                     f"{_num(x.q05)}, satisfied at {_pct(x.satisfaction)} of the expert steps")
        for r, v in x.regimes.items():
            lines.append(f"    {r}: median {_num(v.get('median'))}, 5 % quantile {_num(v.get('q05'))}, "
                         f"satisfied {_pct(v.get('satisfaction'))}")
        if x.reason:
            lines.append(f"    filter: {x.reason}")
    else:
        lines.append("  experts: no filter statistics")
    if e.train_rho is not None:
        lines.append(f"  training: mean robustness per step {_num(e.train_rho)} "
                     f"({'satisfied' if e.train_rho >= 0 else 'violated'} on average)")
    if e.eval_rho:
        neg = [v for v, r in e.eval_rho.items() if r < 0]
        sat = (f"; satisfied on average in {e.eval_satisfied[0]} of {e.eval_satisfied[1]} rollouts"
               if e.eval_satisfied else "")
        per_speed = ", ".join(f"{_num(r)} at {v:g} m/s" for v, r in e.eval_rho.items())
        violated = f"; violated at {_speeds(neg)} m/s" if neg else ""
        lines.append(f"  evaluation: mean robustness {per_speed}{sat}{violated}")
    return "\n".join(lines)


def _speed_table(evidence: Evidence) -> str:
    rows = ["speed (m/s) | survival | success | prescribed gait | dominant gait | gait match"]
    for s in evidence.speeds:
        rows.append(f"{s.cmd_vx:g} | {_pct(s.survival)} | {_pct(s.success)} | {s.prescribed_gait or 'any'} | "
                    f"{s.dominant_gait or 'none'} | {s.gait_match}")
    failed = failed_speeds(evidence)
    rows.append("")
    for what, xs in failed.items():
        rows.append(f"{what} fell short at: {_speeds(xs) + ' m/s' if xs else 'no speed'}")
    return "\n".join(rows)


_REFINE_SYSTEM = """\
You are a formal-methods engineer for legged robots. You revise Parametric Signal Temporal Logic (PSTL)
specifications after seeing how they did: how robust expert demonstrations are on each one, how well
a policy trained with them as its reward satisfied them, and where that policy failed. You change the
structure of the specifications only. Every threshold stays a named parameter; after your revision
all parameters are fitted again from expert demonstrations, so a number given for a parameter is
discarded. You answer with one JSON object and nothing else."""

_HOW_JUDGED = """\
How to read the evidence: robustness is the signed margin by which a trace meets a spec (positive:
met with room to spare, negative: violated). Thresholds were fitted from expert data at a 95 % upper
or 5 % lower quantile; a spec is kept only if its median robustness on the expert data is >= 0. A kept
spec flagged "degenerate" is met only at its threshold (robustness <= 0 at 95 % of the expert steps),
so as a reward it can only penalise. Each group's reward is a soft minimum over its specs, so one spec
that the policy cannot satisfy dominates its group."""

_REFINE_TASK = """\
Task: write the revised spec set.
- Return the complete set: every spec you keep (same name and formula), revise (same name, new
  formula, group or mode) or add (a new name). A spec of the current set that you leave out is removed.
- Look first at specs the experts violate (dropped), at degenerate ones, and at specs with negative
  robustness in training or evaluation at the speeds where survival, success or the gait fell short;
  reformulate them (other signals, abs(), a different window operator, a mode of their own) or remove
  them. Add a spec when a failure points to a requirement that no spec states.
- Do not change a spec that works only to change it.
- List every revision, addition and removal in "changes" with a one-sentence reason that refers to the
  evidence; "replaces" names the current spec a new spec takes the place of (null otherwise)."""


def _refine_format(setting: str) -> str:
    return """\
Answer format: one JSON object, no text before or after it:
{
  "specs": [
    {
      "name": "roll_limit",
      "group": "safety",
      "mode": null,
      "formula": "G[0,H](abs(roll) <= roll_max)",
      "parameters": [{"name": "roll_max", "meaning": "largest tolerated |roll|, rad"}],
      "rationale": "one sentence: why this describes good locomotion"
    }
  ],
  "changes": [
    {"spec": "roll_limit", "action": "revise", "replaces": null, "reason": "why, from the evidence"}
  ],
  "notes": ["anything the person fitting the parameters should know"]
}
"action" is one of revise, add, remove (keep needs no entry). The example only shows the format."""


def refine_schema(setting: str) -> dict[str, Any]:
    """The proposal schema of ``setting`` plus the required ``changes`` list."""
    schema = copy.deepcopy(response_schema(setting))
    schema["properties"]["changes"] = {
        "type": "array",
        "items": {
            "type": "object",
            "additionalProperties": False,
            "required": ["spec", "action", "replaces", "reason"],
            "properties": {
                "spec": {"type": "string"},
                "action": {"type": "string", "enum": list(CHANGE_ACTIONS)},
                "replaces": {"type": ["string", "null"]},
                "reason": {"type": "string"},
            },
        },
    }
    schema["required"] = ["specs", "changes", "notes"]
    return schema


def refine_prompt(spec_set: SpecSet, evidence: Evidence) -> Prompt:
    """The feedback prompt: the task, the current specs with their evidence, the grammar and signals."""
    setting = spec_set.setting
    objective = objective_text(setting)
    parts = [ROBOT, objective, _HOW_JUDGED,
             f"The current spec set ({len(evidence.specs)} specs), each with its evidence:\n"
             + "\n".join(_spec_block(e) for e in evidence.specs)]
    if evidence.speeds:
        parts.append("The policy trained with these specs, evaluated per commanded forward speed:\n"
                     + _speed_table(evidence))
    if evidence.missing:
        parts.append("Evidence not available (judge those aspects from the formulas alone):\n"
                     + "\n".join(f"- {m}" for m in evidence.missing))
    parts += ["Allowed grammar:\n" + grammar_text(),
              "Signals a formula may use (nothing else is measured):\n" + signal_table(),
              spec_rules(setting), _REFINE_TASK, _refine_format(setting)]
    return Prompt(setting=setting, kind="refine",
                  messages=({"role": "system", "content": _REFINE_SYSTEM},
                            {"role": "user", "content": "\n\n".join(parts)}),
                  schema=refine_schema(setting), schema_name="spec_refinement")


# --------------------------------------------------------------------------------------------------
# The loop and the diff


@dataclass(frozen=True)
class Change:
    """One line of the diff: ``kind`` is unchanged | revised | added | removed."""

    kind: str
    old: str | None
    new: str | None
    old_formula: str | None
    new_formula: str | None
    reason: str


@dataclass(frozen=True)
class RefineResult:
    """The revised spec set, the diff, the numbers discarded and the proposal's attempts."""

    spec_set: SpecSet
    old: SpecSet
    changes: tuple[Change, ...]
    ignored_numbers: tuple[str, ...]
    evidence: Evidence
    proposal: ProposalResult


_NUMBER_KEYS = ("value", "default", "threshold", "initial", "init", "guess", "estimate", "suggested")


def _answer_extras(text: str) -> tuple[dict[str, dict[str, Any]], list[str]]:
    """``(reason records keyed by spec name, parameter numbers found)`` of one answer (lenient)."""
    try:
        data = extract_json(text)
    except LLMResponseError:
        return {}, []
    reasons: dict[str, dict[str, Any]] = {}
    raw = data.get("changes") if isinstance(data, dict) else None
    for item in raw if isinstance(raw, list) else ():
        if isinstance(item, dict) and item.get("spec"):
            rec = {"action": str(item.get("action") or "").lower(), "reason": str(item.get("reason") or "").strip(),
                   "replaces": snake_name(item["replaces"]) if item.get("replaces") else None}
            reasons[snake_name(item["spec"])] = rec
    numbers = []
    for spec in spec_list(data) or ():
        if not isinstance(spec, dict):
            continue
        params = spec.get("parameters") or spec.get("params")
        items = params.items() if isinstance(params, dict) else (
            ((p.get("name"), p) for p in params if isinstance(p, dict)) if isinstance(params, list) else ())
        for pname, p in items:
            vals = [p] if isinstance(p, (int, float)) and not isinstance(p, bool) else [
                p.get(k) for k in _NUMBER_KEYS if isinstance(p, dict) and isinstance(p.get(k), (int, float))]
            for v in vals:
                numbers.append(f"{spec.get('name', '?')}.{pname} = {v}")
    return reasons, numbers


def _structure(spec) -> tuple[str, str, str | None]:
    return spec.formula, spec.group, spec.mode


def structural_diff(old: SpecSet, new: SpecSet, reasons: Mapping[str, Mapping[str, Any]]) -> tuple[Change, ...]:
    """Match new specs to old ones by name (or the ``replaces`` of their change record) and classify."""
    old_by = {s.name: s for s in old.specs}
    matched: set[str] = set()
    out: list[Change] = []
    for s in new.specs:
        rec = reasons.get(s.name) or {}
        o = old_by.get(s.name)
        if o is None and rec.get("replaces") in old_by and rec["replaces"] not in matched:
            o = old_by[rec["replaces"]]
        reason = rec.get("reason") or ""
        if o is None:
            out.append(Change("added", None, s.name, None, s.formula, reason or f"(no reason given; rationale: "
                                                                               f"{s.description or 'none'})"))
            continue
        matched.add(o.name)
        if _structure(o) == _structure(s) and o.name == s.name:
            out.append(Change("unchanged", o.name, s.name, o.formula, s.formula, reason))
        else:
            out.append(Change("revised", o.name, s.name, o.formula, s.formula,
                              reason or f"(no reason given; rationale: {s.description or 'none'})"))
    for o in old.specs:
        if o.name not in matched:
            rec = reasons.get(o.name) or {}
            out.append(Change("removed", o.name, None, o.formula, None, rec.get("reason") or "(no reason given)"))
    return tuple(out)


def refine_spec_set(spec_set: SpecSet, evidence: Evidence, config: RefineConfig, client: ChatClient, *,
                    progress: Callable[[str], None] | None = None, source: str | None = None) -> RefineResult:
    """Ask for the revision, validate and repair it (as ``generate`` does) and diff it against the old set.

    Raises:
        SpecGenerationError: no valid spec came back within the repairs (or, with ``strict``, one stayed invalid).
        LLMError subclasses: the server could not be used (auth, unreachable, timeout, offline cache miss).
    """
    prompt = refine_prompt(spec_set, evidence)
    name = config.name or f"{spec_set.name}-refined"
    proposal = propose_spec_set(
        ProposeConfig(setting=spec_set.setting, samples=1, temperature=config.temperature, seed=config.seed,
                      max_repairs=config.max_repairs, strict=config.strict, name=name),
        client, prompt=prompt, progress=progress)
    reasons: dict[str, dict[str, Any]] = {}
    numbers: list[str] = []
    for a in proposal.attempts:
        r, n = _answer_extras(a.response)
        reasons.update(r)
        numbers += n
    new = proposal.spec_set
    changes = structural_diff(spec_set, new, reasons)
    counts = {k: sum(c.kind == k for c in changes) for k in ("unchanged", "revised", "added", "removed")}
    meta = dict(new.metadata)
    meta.update({
        "source": "llm-refine",
        "generator": f"specloco {__version__} (specloco refine)",
        "refine_prompt": REFINE_PROMPT_VERSION,
        "refined_from": {"name": spec_set.name, **({"path": source} if source else {})},
        "evidence": {k: {"path": p, "sha256": h} for k, (p, h) in evidence.sources.items()},
        "evidence_missing": list(evidence.missing),
        "changes": counts,
        "ignored_parameter_numbers": sorted(set(numbers)),
    })
    new = dataclasses.replace(
        new, horizon=spec_set.horizon, metadata=meta,
        description=f"Revised by {client.config.model} from {spec_set.name} and its measured evidence "
                    "(structure only; fit before use).")
    return RefineResult(new, spec_set, changes, tuple(sorted(set(numbers))), evidence,
                        dataclasses.replace(proposal, spec_set=new))


def report_path_for(out: str | Path) -> Path:
    """``NEW.refine-report.md`` beside ``NEW.yaml``."""
    out = Path(out)
    stem = out.name[: -len(out.suffix)] if out.suffix else out.name
    return out.with_name(f"{stem}.refine-report.md")


def _md(text: str | None) -> str:
    return "—" if not text else str(text).replace("|", "\\|").replace("\n", " ")


def render_refine_report(result: RefineResult, log_name: str | None = None) -> str:
    """The Markdown report: provenance, the evidence given, the diff with the reason per change."""
    new, old, ev = result.spec_set, result.old, result.evidence
    meta = new.metadata
    counts = meta.get("changes", {})
    lines = [f"# Refinement: `{old.name}` → `{new.name}` ({new.setting})", "",
             f"- Model: `{meta.get('model')}` at `{meta.get('base_url')}`; prompt `{REFINE_PROMPT_VERSION}` "
             f"(sha256 `{str(meta.get('prompt_sha256', ''))[:16]}`), {meta.get('attempts')} attempt(s)",
             f"- Changes: {counts.get('revised', 0)} revised, {counts.get('added', 0)} added, "
             f"{counts.get('removed', 0)} removed, {counts.get('unchanged', 0)} unchanged",
             "- Thresholds: none taken from the model; every parameter is fitted again from expert data"
             + (" (numbers the model gave and that were discarded: "
                + ", ".join(f"`{n}`" for n in result.ignored_numbers) + ")" if result.ignored_numbers else ""), ""]
    lines += ["## Evidence", ""]
    for kind, (path, h) in ev.sources.items():
        lines.append(f"- {kind}: `{path}`" + (f" (sha256 `{h[:16]}`)" if h else ""))
    for m in ev.missing:
        lines.append(f"- not available: {m}")
    lines += ["", "| Spec | Group | Mode | Experts | Median ρ | 5 % ρ | Satisfied | Training ρ/step | "
              "Evaluation ρ (violated at) |", "|---|---|---|---|---:|---:|---:|---:|---|"]
    for e in ev.specs:
        x = e.expert
        neg = [v for v, r in e.eval_rho.items() if r < 0]
        evs = (f"{_num(sum(e.eval_rho.values()) / len(e.eval_rho))}" + (f" ({_speeds(neg)} m/s)" if neg else "")
               if e.eval_rho else "—")
        lines.append(f"| `{e.name}` | {e.group} | {e.mode or 'all'} | "
                     f"{(x.decision + (' (' + ', '.join(x.flags) + ')' if x.flags else '')) if x else '—'} | "
                     f"{_num(x.median) if x else '—'} | {_num(x.q05) if x else '—'} | "
                     f"{_pct(x.satisfaction) if x else '—'} | "
                     f"{_num(e.train_rho) if e.train_rho is not None else '—'} | "
                     f"{evs} |")
    if ev.speeds:
        lines += ["", "| Speed (m/s) | Survival | Success | Prescribed gait | Dominant gait | Gait match |",
                  "|---:|---:|---:|---|---|---|"]
        for s in ev.speeds:
            lines.append(f"| {s.cmd_vx:g} | {_pct(s.survival)} | {_pct(s.success)} | {s.prescribed_gait or 'any'} | "
                         f"{s.dominant_gait or 'none'} | {s.gait_match} |")
    lines += ["", "## Changes", "", "| Change | Old spec | New spec | Old formula | New formula | Reason |",
              "|---|---|---|---|---|---|"]
    order = {"revised": 0, "added": 1, "removed": 2, "unchanged": 3}
    for c in sorted(result.changes, key=lambda c: order[c.kind]):
        same = c.kind == "unchanged"
        lines.append(f"| {c.kind} | {_md(c.old and f'`{c.old}`')} | {_md(c.new and f'`{c.new}`')} | "
                     f"{_md(c.old_formula and f'`{c.old_formula}`')} | "
                     f"{'(same)' if same else _md(c.new_formula and f'`{c.new_formula}`')} | {_md(c.reason)} |")
    if result.proposal.dropped:
        lines += ["", "Still invalid after the repairs and left out: "
                  + ", ".join(f"`{d}`" for d in result.proposal.dropped) + "."]
    notes = meta.get("llm_notes") or []
    if notes:
        lines += ["", "## Notes from the model", ""] + [f"- {_md(n)}" for n in notes]
    if log_name:
        lines += ["", f"Every request and answer: `{log_name}`."]
    lines.append("")
    return "\n".join(lines)


def write_refinement(result: RefineResult, out: str | Path) -> tuple[Path, Path, Path]:
    """Write ``NEW.yaml``, ``NEW.llm-log.json`` and ``NEW.refine-report.md``; returns the three paths."""
    out = Path(out)
    yaml_path, log = write_proposal(result.proposal, out)
    report = report_path_for(out)
    atomic_write_text(report, render_refine_report(result, log.name))
    return yaml_path, report, log


def load_for_refine(ref: str | Path) -> SpecSet:
    """The spec set to refine (a path or a bundled name); a typed error naming it otherwise."""
    try:
        return load_spec_set(ref)
    except SpecSetError as err:
        raise RefineEvidenceError(f"--specs {ref}: {err}") from None


__all__ = [
    "CHANGE_ACTIONS", "REFINE_PROMPT_VERSION", "Change", "Evidence", "ExpertStats", "RefineConfig",
    "RefineEvidenceError", "RefineResult", "SpecEvidence", "SpeedOutcome", "failed_speeds", "gather_evidence",
    "load_for_refine", "read_evaluation", "read_filter_report", "read_train_robustness", "refine_prompt",
    "refine_schema", "refine_spec_set", "render_refine_report", "report_path_for", "structural_diff",
    "write_refinement",
]
