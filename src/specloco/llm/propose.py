"""Ask a model for a spec set: prompt → answer → parse → validate → repair (bounded) → spec set.

Every answer is read leniently (:mod:`specloco.llm.extract`, :mod:`specloco.llm.schema`), every formula
is parsed with the STL grammar and checked against the signal registry, and the model is re-asked with
the precise error messages up to ``max_repairs`` times. Every attempt (messages sent, raw answer,
errors, token usage, cache hit) is kept in :class:`ProposalResult.attempts` and written beside the
spec set (``<stem>.llm-log.json``); the spec set's metadata records the model, the date, the prompt
hash and the answer hashes.

Checks on a proposed spec (each failure becomes a repair message naming the spec):
  * the formula parses (the parser's line/column/caret message is passed on);
  * window bounds are ``H`` or integers, and the upper bound is symbolic (horizons are chosen later);
  * identifiers that look like signals but are not (``Roll``, ``base_hieght``, an alias such as
    ``e_vx``) are rejected with the registry name to use instead;
  * every comparison involves at least one signal, and no threshold is a bare number (except 0);
  * group and mode are valid for the setting (gait-aware pattern specs need a mode);
  * the engine's own :func:`specloco.stl.validate_spec_set` passes.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import difflib
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Collection

from specloco import __version__
from specloco._io import atomic_write_text
from specloco.catalog import signal_names
from specloco.llm.aliases import lookup_alias
from specloco.llm.cache import sha256_text
from specloco.llm.client import ChatClient, ChatRequest, ChatResponse
from specloco.llm.errors import LLMConfigError, LLMResponseError, SpecGenerationError
from specloco.llm.extract import extract_json
from specloco.llm.prompts import Prompt, spec_prompt, spec_repair_message
from specloco.llm.schema import SCHEMA_VERSION, Candidate, read_candidates, spec_list
from specloco.stl import (
    ParamRule,
    Spec,
    SpecError,
    SpecSet,
    ast,
    format_formula,
    format_node,
    parse_formula,
    save_spec_set,
    validate_spec_set,
)
from specloco.vocab import SETTINGS

MAX_SAMPLES = 64
MAX_REPAIRS = 10


@dataclass(frozen=True)
class ProposeConfig:
    """What to ask for.

    Attributes:
        setting: ``ga`` (gait-agnostic) or ``mg`` (gait-aware).
        samples: independent answers to request; their valid specs are merged (duplicates removed).
        temperature: sampling temperature (``None``: the server's default).
        seed: sampling seed; sample ``i`` uses ``seed + i``.
        max_repairs: re-asks per sample after an invalid answer (attempts = 1 + max_repairs).
        strict: fail when any spec is still invalid after the repairs (default: keep the valid ones and
            list the dropped ones in the log and metadata).
        name: name of the spec set (default ``llm-<model>-<setting>``).
    """

    setting: str
    samples: int = 1
    temperature: float | None = None
    seed: int | None = None
    max_repairs: int = 2
    strict: bool = False
    name: str | None = None

    def __post_init__(self) -> None:
        if self.setting not in SETTINGS:
            raise LLMConfigError(f"setting {self.setting!r} is not 'ga' or 'mg'")
        if not 1 <= self.samples <= MAX_SAMPLES:
            raise LLMConfigError(f"samples must be in 1..{MAX_SAMPLES}, got {self.samples}")
        check_sampling(self.max_repairs, self.temperature)


def check_sampling(max_repairs: int, temperature: float | None) -> None:
    """Raise LLMConfigError naming a repair count or temperature out of range (generate, refine)."""
    if not 0 <= max_repairs <= MAX_REPAIRS:
        raise LLMConfigError(f"max_repairs must be in 0..{MAX_REPAIRS}, got {max_repairs}")
    if temperature is not None and not 0.0 <= temperature <= 2.0:
        raise LLMConfigError(f"temperature must be in [0, 2], got {temperature}")


@dataclass(frozen=True)
class Attempt:
    """One request/answer round."""

    sample: int
    attempt: int
    request_key: str
    sent: tuple[dict[str, str], ...]  # the messages added in this round (all of them in round 0)
    response: str
    errors: tuple[str, ...]
    valid_specs: tuple[str, ...]
    usage: dict[str, Any]
    cached: bool
    model: str
    response_id: str | None
    finish_reason: str | None
    structured_mode: str
    tries: int
    latency_s: float
    created: str

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class ProposalResult:
    """The spec set, every attempt, and the specs dropped as still invalid."""

    spec_set: Any
    attempts: tuple[Attempt, ...]
    dropped: tuple[str, ...]
    prompt: Prompt


# --------------------------------------------------------------------------------------------------
# Validation of one proposed spec


def _looks_like_signal(name: str, signals: Collection[str]) -> str | None:
    """The registry signal a non-signal identifier was probably meant to be, or ``None``."""
    alias = lookup_alias(name)
    if alias is not None:
        return alias.expr
    lowered = {s.lower(): s for s in signals}
    if name.lower() in lowered:
        return lowered[name.lower()]
    close = difflib.get_close_matches(name, list(signals), n=1, cutoff=0.88)
    return close[0] if close else None


def validate_candidate(c: Candidate, setting: str, signals: Collection[str]) -> tuple[Any, list[str]]:
    """``(Spec or None, errors)`` for one proposed spec. Errors name the spec."""
    where = f"spec {c.name!r}"
    errors = [f"{where}: {p}" for p in c.problems]
    if not c.formula:
        return None, errors
    try:
        formula = parse_formula(c.formula)
    except SpecError as err:
        errors.append(f"{where}: formula {c.formula!r} does not parse: {err}")
        return None, errors
    sigs = set(signals)
    for node in ast.walk(formula):
        if isinstance(node, (ast.Always, ast.Eventually)):
            for b in (node.lo, node.hi):
                if isinstance(b, str) and b != "H":
                    errors.append(f"{where}: window bound {b!r}: use the horizon symbol H (or an integer lower bound)")
            if isinstance(node.hi, int):
                errors.append(
                    f"{where}: numeric horizon {node.hi}: write the window as [0,H]; the horizon H is chosen later"
                )
        if isinstance(node, ast.Compare):
            used = {n.name for n in ast.walk(node) if isinstance(n, ast.Var)}
            if not used & sigs:
                errors.append(f"{where}: predicate '{format_node(node)}' compares no signal of the table")
            for term in node.terms:
                if isinstance(term, ast.Num) and term.value != 0:
                    errors.append(
                        f"{where}: threshold {term.value:g} is a number; use a named parameter "
                        "(values are fitted from expert data)"
                    )
    params = sorted(ast.variables_in(formula) - sigs)
    for p in params:
        if p == "H":
            errors.append(f"{where}: 'H' is the horizon symbol and cannot be a parameter inside a predicate")
            continue
        meant = _looks_like_signal(p, sigs)
        if meant is not None and (p not in c.parameters or lookup_alias(p) is not None):
            errors.append(f"{where}: {p!r} is not a signal of the table; did you mean {meant}?")
    if errors:
        return None, errors
    meanings = [f"{p}: {c.parameters[p]}" for p in params if c.parameters.get(p)]
    description = c.rationale.strip()
    if meanings:
        description = (description + " Parameters: " + "; ".join(meanings) + ".").strip()
    spec = Spec(
        name=c.name,
        group=c.group or "safety",
        formula=format_formula(formula),
        mode=c.mode,
        params={p: ParamRule() for p in params},
        description=description,
    )
    return spec, []


def validate_answer(text: str, setting: str, signals: Collection[str], finish_reason: str | None = None):
    """Parse one answer: ``(valid specs, errors, notes)``."""
    try:
        data = extract_json(text)
    except LLMResponseError as err:
        msg = str(err)
        if finish_reason == "length":
            msg += " (the answer was cut off by the token limit: write fewer, shorter specs)"
        return [], [msg], []
    items = spec_list(data)
    if items is None:
        keys = ", ".join(map(str, data)) if isinstance(data, dict) else type(data).__name__
        return [], [f"the JSON object has no 'specs' list (its keys: {keys}); use the requested format"], []
    if not items:
        return [], ["the 'specs' list is empty"], []
    notes = data.get("notes") if isinstance(data, dict) else None
    notes = [str(n) for n in notes] if isinstance(notes, list) else ([str(notes)] if notes else [])
    specs, errors = [], []
    seen: set[str] = set()
    for c in read_candidates(items, setting):
        if c.name in seen:
            errors.append(f"spec {c.name!r}: the name is used twice; names must be unique")
            continue
        seen.add(c.name)
        spec, errs = validate_candidate(c, setting, signals)
        errors += errs
        if spec is not None:
            specs.append(spec)
    if specs and not errors:
        errors += _engine_check(specs, setting, signals)
    return specs, errors, notes


def _engine_check(specs: list[Any], setting: str, signals: Collection[str]) -> list[str]:
    try:
        validate_spec_set(SpecSet("candidate", setting, tuple(specs)), signals)
    except SpecError as err:
        return [str(err)]
    return []


# --------------------------------------------------------------------------------------------------
# The loop


def propose_spec_set(
    config: ProposeConfig,
    client: ChatClient,
    *,
    signals: Collection[str] | None = None,
    prompt: Prompt | None = None,
    progress: Callable[[str], None] | None = None,
) -> ProposalResult:
    """Generate, validate and repair; returns the merged spec set of all samples.

    Raises:
        SpecGenerationError: no valid spec at all (or, with ``strict``, any spec left invalid), with
            every collected error.
        LLMError subclasses: the server could not be used (auth, unreachable, timeout, cache miss).

    ``progress(message)`` is called before every request (the CLI shows it in a status line).
    """
    sigs = tuple(signals) if signals is not None else signal_names()
    prompt = prompt or spec_prompt(config.setting)
    attempts: list[Attempt] = []
    all_errors: list[str] = []
    merged: list[Any] = []
    seen_formula: dict[tuple[str, str | None], str] = {}
    dropped: list[str] = []
    notes: list[str] = []
    final_hashes: list[str] = []
    for sample in range(config.samples):
        messages = list(prompt.messages)
        sent: list[dict[str, str]] = list(prompt.messages)
        accepted: dict[str, Any] = {}
        errors: list[str] = []
        for attempt in range(config.max_repairs + 1):
            req = ChatRequest(
                messages=tuple(messages),
                temperature=config.temperature,
                seed=None if config.seed is None else config.seed + sample,
                sample=sample,
                schema=prompt.schema,
                schema_name=prompt.schema_name,
            )
            if progress is not None:
                progress(f"sample {sample + 1}/{config.samples}, attempt {attempt + 1}/{config.max_repairs + 1}: "
                         f"asking {client.config.model}")
            resp: ChatResponse = client.complete(req)
            specs, errors, ans_notes = validate_answer(resp.text, config.setting, sigs, resp.finish_reason)
            for s in specs:
                accepted[s.name] = s
            attempts.append(
                Attempt(
                    sample=sample, attempt=attempt, request_key=resp.key, sent=tuple(sent), response=resp.text,
                    errors=tuple(errors), valid_specs=tuple(s.name for s in specs), usage=dict(resp.usage),
                    cached=resp.cached, model=resp.model, response_id=resp.response_id,
                    finish_reason=resp.finish_reason, structured_mode=resp.structured_mode, tries=resp.tries,
                    latency_s=resp.latency_s, created=resp.created,
                )
            )
            all_errors += [f"sample {sample}, attempt {attempt + 1}: {e}" for e in errors]
            if not errors:
                notes += ans_notes
                break
            repair = {"role": "user", "content": spec_repair_message(errors)}
            messages += [{"role": "assistant", "content": resp.text}, repair]
            sent = [{"role": "assistant", "content": resp.text}, repair]
        final_hashes.append(sha256_text(attempts[-1].response))
        if errors:
            bad = sorted({e.split("'")[1] for e in errors if e.startswith("spec '")})
            dropped += [f"sample {sample}: {b}" for b in bad] or [f"sample {sample}: unusable answer"]
            if config.strict:
                raise SpecGenerationError(
                    f"sample {sample}: still invalid after {config.max_repairs} repair(s) (--strict)", all_errors
                )
        for spec in accepted.values():
            key = (spec.formula, spec.mode)
            if key in seen_formula:
                continue
            name = spec.name
            taken = {s.name for s in merged}
            if name in taken:
                name = f"{name}_s{sample}"
                k = 2
                while name in taken:
                    name = f"{spec.name}_s{sample}_{k}"
                    k += 1
                spec = dataclasses.replace(spec, name=name)
            merged.append(spec)
            seen_formula[key] = name
    if not merged:
        raise SpecGenerationError(
            f"no valid spec after {config.max_repairs + 1} attempt(s) per sample "
            f"({config.samples} sample(s), model {client.config.model!r})",
            all_errors,
        )
    first = next((a.created for a in attempts if a.created), "")
    metadata = {
        "source": "llm",
        "model": client.config.model,
        "server_model": attempts[-1].model,
        "base_url": client.config.resolved_base_url,
        "setting": config.setting,
        "created": first or _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "prompt_sha256": prompt.sha256,
        "response_sha256": final_hashes,
        "schema_version": SCHEMA_VERSION,
        "sampling": {
            "temperature": config.temperature,
            "seed": config.seed,
            "samples": config.samples,
            "max_repairs": config.max_repairs,
        },
        "attempts": len(attempts),
        "usage_total_tokens": sum(int(a.usage.get("total_tokens", 0) or 0) for a in attempts),
        "dropped": dropped,
        "llm_notes": list(dict.fromkeys(notes)),
        "generator": f"specloco {__version__} (specloco generate)",
    }
    name = config.name or f"llm-{_slug(client.config.model)}-{config.setting}"
    spec_set = SpecSet(
        name=name,
        setting=config.setting,
        specs=tuple(merged),
        horizon=None,
        description=f"Proposed by {client.config.model} for the {config.setting} setting (structure only; fit before use).",
        metadata=metadata,
    )
    return ProposalResult(spec_set, tuple(attempts), tuple(dropped), prompt)


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9.]+", "-", text).strip("-").lower() or "model"


def log_path_for(out: str | Path) -> Path:
    out = Path(out)
    stem = out.name[: -len(out.suffix)] if out.suffix else out.name
    return out.with_name(f"{stem}.llm-log.json")


def write_proposal(result: ProposalResult, out: str | Path) -> tuple[Path, Path]:
    """Write the spec set YAML and the attempt log beside it; returns both paths."""
    out = Path(out)
    log = log_path_for(out)
    meta = dict(result.spec_set.metadata)
    meta["attempt_log"] = log.name
    spec_set = dataclasses.replace(result.spec_set, metadata=meta)
    payload = {
        "spec_set": spec_set.name,
        "prompt": {"sha256": result.prompt.sha256, "messages": list(result.prompt.messages),
                   "schema": result.prompt.schema},
        "attempts": [a.to_dict() for a in result.attempts],
        "dropped": list(result.dropped),
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(log, json.dumps(payload, indent=1, ensure_ascii=False) + "\n")
    save_spec_set(spec_set, out)
    return out, log

