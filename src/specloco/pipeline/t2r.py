"""Where ``specloco run --methods t2r`` gets its reward code, and the provenance recorded for it.

In order: the file given with ``--spec t2r=FILE``; else, when ``--llm-model`` is set, code generated
through the same path as ``specloco generate-reward`` (same prompt, same request parameters, same
response cache, so a cached generation is replayed without a server, and ``--llm-offline`` never
reaches one); else, or when the generation fails, the bundled hand-written example, labelled
"(hand-written stand-in)" in every table.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from specloco._io import atomic_write_text
from specloco.llm.prompts import reward_prompt
from specloco.llm.reward_gen import generate_reward_code, write_reward_code
from specloco.pipeline.config import LLMConnection, PipelineError, RunConfig

GENERATED = "generated"
SUPPLIED = "supplied"
STAND_IN = "bundled hand-written stand-in"

PROVENANCE_SUFFIX = ".provenance.json"


@dataclass(frozen=True)
class GenerationRequest:
    """What the run asks the LLM for, with ``specloco generate-reward``'s defaults so both share cache entries.

    Attributes:
      setting: ``ga`` or ``mg``.
      connection: the LLM (the run's ``--llm-*`` flags).
      temperature, seed, max_repairs: as ``generate-reward``'s flags (part of the cache key, except
        ``max_repairs``).
    """

    setting: str
    connection: LLMConnection
    temperature: float | None = None
    seed: int | None = None
    max_repairs: int = 2

    @classmethod
    def from_run(cls, cfg: RunConfig, setting: str) -> GenerationRequest | None:
        """The request of ``cfg`` for ``setting``; None when the run names no LLM."""
        if cfg.llm_model is None:
            return None
        return cls(setting=setting, connection=LLMConnection.from_run(cfg, cfg.llm_model))

    def stage_inputs(self) -> dict[str, Any]:
        """What the generated code depends on: everything in the cache key, not where the answer comes from
        (server URL, cache folder, offline), so replaying a cached answer does not retrain."""
        return {"model": self.connection.model, "setting": self.setting,
                "prompt_sha256": reward_prompt(self.setting).sha256,
                "temperature": self.temperature, "seed": self.seed, "max_repairs": self.max_repairs}


def generate(request: GenerationRequest, out: Path) -> dict[str, Any]:
    """Generate, check and write reward code to ``out`` (log and provenance beside it); the provenance.

    Raises the LLM layer's errors (no server, cache miss offline, every attempt rejected).
    """
    client = request.connection.client()
    result = generate_reward_code(request.setting, client, max_repairs=request.max_repairs,
                                  temperature=request.temperature, seed=request.seed)
    code, log = write_reward_code(result, out)
    last = result.attempts[-1]
    prov = {"origin": GENERATED, "model": result.model, "server_model": last.model, "setting": result.setting,
            "prompt_sha256": result.prompt.sha256, "cache_key": last.request_key,
            "cache_keys": [a.request_key for a in result.attempts], "attempts": len(result.attempts),
            "replayed_from_cache": all(a.cached for a in result.attempts), "created": last.created,
            "path": code.name, "log": log.name}
    atomic_write_text(provenance_path(out), json.dumps(prov, indent=1) + "\n")
    return prov


def provenance_path(code: Path) -> Path:
    return code.with_name(code.stem + PROVENANCE_SUFFIX)


def read_provenance(code: Path) -> dict[str, Any]:
    """The provenance written by :func:`generate` beside ``code``."""
    p = provenance_path(code)
    try:
        return json.loads(p.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise PipelineError(f"{p}: cannot read the provenance of the generated reward code ({err})") from None


def record_in_run_config(root: Path, setting: str, provenance: dict[str, Any]) -> None:
    """Add the t2r provenance of ``setting`` to ``RUN/pipeline.json`` (key ``reward_code``)."""
    path = root / "pipeline.json"
    try:
        d = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        d = {}
    d.setdefault("reward_code", {})[setting] = provenance
    atomic_write_text(path, json.dumps(d, indent=1, default=str) + "\n")
