"""``specloco run --refine K``: K more rounds for each LLM-backed method, each round revising the spec set.

Round 0 is the usual chain of the method (import -> fit -> filter -> train -> evaluate). Round k ≥ 1
starts with the stage ``<setting>/specs/<method>/refine-<k>``: ``specloco refine``'s path
(:mod:`specloco.llm.refine`) asks the LLM for a revised structure from round k − 1's filtered set,
filter report, first training run and test evaluation (at the H the method reported); the round then
fits, filters, trains and evaluates the new set exactly like round 0, in its own folder::

    <setting>/refine-<k>/specs/<method>.yaml (+ .refine-report.md, .llm-log.json), <method>.H<h>.*
    <setting>/refine-<k>/train/..., val/..., eval/..., selection/...

Stage keys of round k carry the method as ``<method>/refine-<k>`` (``mg/fit/gpt55/refine-1/H10``), so
the manifest skips every round that is up to date, and a changed round re-runs only what follows it.
The report's tables get one row per method and round; ``report/refine-rounds.md`` compares the rounds.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from specloco.errors import SpeclocoError
from specloco.llm.refine import REFINE_PROMPT_VERSION, RefineConfig
from specloco.pipeline.config import REFINE_DEFAULT_MODELS, LLMConnection, RunConfig, refine_dir
from specloco.pipeline.manifest import content_hash

ROUNDS_FILE = "refine-rounds.md"


@dataclass(frozen=True)
class RefineRequest:
    """Whom the refine stage asks and how (the stage's config).

    Attributes:
      connection: the LLM; its model is the run's ``--llm-model``, else the method's own
        (:data:`REFINE_DEFAULT_MODELS`).
      refine: sampling and repair settings (:class:`RefineConfig`).
    """

    connection: LLMConnection
    refine: RefineConfig = RefineConfig()

    @classmethod
    def from_run(cls, cfg: RunConfig, method: str) -> RefineRequest:
        return cls(LLMConnection.from_run(cfg, cfg.llm_model or REFINE_DEFAULT_MODELS[method]))

    def stage_inputs(self) -> dict[str, Any]:
        """What decides the answer; the cache folder and ``offline`` do not (a replay is the same answer)."""
        c = self.connection
        return {"model": c.model, "provider": c.provider, "base_url": c.base_url,
                "refine": asdict(self.refine), "prompt": REFINE_PROMPT_VERSION}


@dataclass(frozen=True)
class RoundEvidence:
    """The outputs of one round that the next round's refine stage reads, and the report compares.

    Attributes:
      setting, method, name: the method and its display name in this round.
      round: 0 for the first generation.
      specs: the symbolic spec set of the round; filtered, report: the filtered set and its report at
        the reported H; train_run: the round's first training run at that H; eval_dir: its test
        evaluation; eval_key: that evaluation's stage key (the next round needs it).
    """

    setting: str
    method: str
    name: str
    round: int
    specs: Path
    filtered: Path
    report: Path
    train_run: Path | None
    eval_dir: Path
    eval_key: str

    def stage_inputs(self) -> dict[str, Any]:
        """Content hashes of the evidence (the training run by its metrics only: checkpoints change nothing)."""
        return {"filtered": content_hash(self.filtered), "report": content_hash(self.report),
                "train": content_hash(self.train_run / "metrics.csv") if self.train_run else None,
                "eval": content_hash(self.eval_dir / "metrics.json")}


def round_key(method: str, k: int) -> str:
    """The method part of round ``k``'s stage keys: ``gpt55`` for round 0, ``gpt55/refine-1`` after."""
    return method if k == 0 else f"{method}/{refine_dir(k)}"


def _spec_counts(path: Path) -> tuple[int | None, int | None, dict[str, int]]:
    from specloco.stl import load_spec_set

    try:
        ss = load_spec_set(path)
    except SpeclocoError:
        return None, None, {}
    return len(ss.active_specs), len(ss.specs), dict(ss.metadata.get("changes") or {})


def _pct(x: float) -> str:
    return "—" if not math.isfinite(x) else f"{100 * x:.0f} %"


def rounds_table(rounds: Sequence[RoundEvidence]) -> str:
    """``refine-rounds.md``: per setting and method, one row per round (specs, changes, test metrics)."""
    from specloco.eval.metrics import EvalResult

    lines = ["# Refinement rounds", "",
             "Per method, each round's spec set (kept by the filter / total, at the reported H), what its refine "
             "stage changed, and the test metrics averaged over the commanded speeds. Round 0 is the first "
             "generation.", ""]
    groups: dict[tuple[str, str], list[RoundEvidence]] = {}
    for r in rounds:
        groups.setdefault((r.setting, r.method), []).append(r)
    for (s, m), rs in groups.items():
        lines += [f"## {rs[0].name} ({s})", "",
                  "| Round | Specs kept / total | Revised | Added | Removed | Survival | Success | Gait matched "
                  "| CoT |",
                  "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        for r in sorted(rs, key=lambda r: r.round):
            kept, total, _ = _spec_counts(r.filtered)
            _, _, changes = _spec_counts(r.specs)
            try:
                res = EvalResult.read_json(r.eval_dir / "metrics.json")
                a = res.averaged()
                judged = [x for x in res.speeds if x.prescribed_gait is not None]
                gait = f"{sum(x.gait_match == 'Success' for x in judged)}/{len(judged)}" if judged else "—"
                metrics = f"{_pct(a['survival_rate'])} | {_pct(a['success_rate'])} | {gait} | " + (
                    f"{a['cot']:.3g}" if math.isfinite(a["cot"]) else "—")
            except SpeclocoError:
                metrics = "— | — | — | —"
            ch = (" | ".join(str(changes.get(k, 0)) for k in ("revised", "added", "removed")) if r.round
                  else "— | — | —")
            counts = f"{'—' if kept is None else kept} / {'—' if total is None else total}"
            lines.append(f"| {r.round} | {counts} | {ch} | {metrics} |")
        lines.append("")
    return "\n".join(lines)


__all__ = ["ROUNDS_FILE", "RefineRequest", "RoundEvidence", "round_key", "rounds_table"]
