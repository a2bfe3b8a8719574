"""Gates: a plan's conditions on measured evidence, each read from a committed raw output.

A gate names a learnability raw output (``results/bench/learnability-<protocol>-<setting>.json``,
written by ``benchmarks/learnability.py``), the rewards it is about and the least survival each of
them must keep at every measured speed. The verdict is computed from that file whenever a plan's
needs are checked, never typed in: a gate whose file is missing, unreadable or lacks one of its
rewards does not hold, and says why. Survival, not success, because the gates guard against what
the first STL rewards did (teach the robot to fall); how well each reward tracks the command is in
the same file and its rendered tables.

In the plan::

    gates:
      stl-learnability-mg:
        measured: results/bench/learnability-finetune-mg.json
        rewards: [stl:human-mg-fitted, stl:paper-gpt55-mg-fitted]
        min_survival: 0.9

The file's ``figures`` are per reward and speed (the ``finetune`` protocol) or per reward, checkpoint
step and speed (``scratch``: the last checkpoint is judged). Nothing here imports JAX.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from specloco.campaign.errors import CampaignError

GATE_FIELDS = ("measured", "rewards", "min_survival")


@dataclass(frozen=True)
class Verdict:
    """A gate's verdict: whether it holds and why (the file, its commit and date, the figures)."""

    holds: bool
    why: str


@dataclass(frozen=True)
class Gate:
    """A named condition on a learnability raw output.

    Attributes:
      name: the name jobs refer to as ``gate:<name>``.
      measured: the raw output's path, relative to the repository root.
      rewards: the reward references (``stl:human-mg-fitted``) that must each keep ``min_survival``.
      min_survival: the least share of rollouts alive at the end, at every measured speed, in [0, 1].
    """

    name: str
    measured: str
    rewards: tuple[str, ...]
    min_survival: float

    def verdict(self, repo_root: Path) -> Verdict:
        """The verdict from the raw output under ``repo_root`` as it is now."""
        path = Path(repo_root) / self.measured
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            return Verdict(False, f"no raw output at {self.measured} (benchmarks/learnability.py writes it)")
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
            return Verdict(False, f"{self.measured} is unreadable: {err}")
        figures = doc.get("figures") if isinstance(doc, Mapping) else None
        if not isinstance(figures, Mapping):
            return Verdict(False, f"{self.measured} has no 'figures'")
        prov = doc.get("provenance") or {}
        source = f"{self.measured} ({prov.get('commit', '?')}, {str(prov.get('date', '?'))[:10]})"
        parts, holds = [], True
        for ref in self.rewards:
            worst = _worst_survival(figures.get(ref))
            if worst is None:
                return Verdict(False, f"{source} has no survival figures for {ref}")
            holds = holds and worst >= self.min_survival
            parts.append(f"{ref} {worst:.0%}")
        op = ">=" if holds else "not all >="
        return Verdict(holds, f"{source}: least survival over the speeds {', '.join(parts)} ({op} "
                              f"{self.min_survival:.0%})")


def _worst_survival(per_reward: Any) -> float | None:
    """The least survival over the speeds of one reward's figures (finetune: speed -> figures;
    scratch: step -> speed -> figures, the last step); None when there is none."""
    if not isinstance(per_reward, Mapping) or not per_reward:
        return None
    first = next(iter(per_reward.values()))
    if isinstance(first, Mapping) and "survival" not in first:  # scratch: judge the last checkpoint
        try:
            per_reward = per_reward[max(per_reward, key=int)]
        except (TypeError, ValueError):
            return None
    try:
        values = [float(f["survival"]) for f in per_reward.values()]
    except (TypeError, KeyError, ValueError):
        return None
    return min(values) if values and all(math.isfinite(v) for v in values) else None


def parse_gate(name: str, raw: Any, where: str) -> Gate:
    """The gate ``name`` of a plan from its mapping; a :class:`CampaignError` naming the gate and
    field otherwise (``where``: the plan's path, for the message)."""
    def bad(what: str) -> CampaignError:
        return CampaignError(f"{where}: gate {name!r}: {what}")

    if not isinstance(raw, Mapping):
        raise bad(f"expected a mapping with {', '.join(GATE_FIELDS)}, got {raw!r}")
    if "holds" in raw:
        raise bad("a typed 'holds' verdict is not read; name the raw output it comes from "
                  f"({', '.join(GATE_FIELDS)})")
    unknown = sorted(set(raw) - set(GATE_FIELDS))
    if unknown:
        raise bad(f"unknown field(s) {unknown}; valid: {', '.join(GATE_FIELDS)}")
    measured = raw.get("measured")
    if not isinstance(measured, str) or not measured or Path(measured).is_absolute():
        raise bad(f"measured: expected a repository-relative path of a raw output, got {measured!r}")
    rewards = raw.get("rewards")
    if (not isinstance(rewards, list) or not rewards
            or not all(isinstance(r, str) and r for r in rewards)):
        raise bad(f"rewards: expected a non-empty list of reward references, got {rewards!r}")
    ms = raw.get("min_survival")
    if isinstance(ms, bool) or not isinstance(ms, (int, float)) or not 0.0 <= float(ms) <= 1.0:
        raise bad(f"min_survival: expected a number in [0, 1], got {ms!r}")
    return Gate(name=name, measured=measured, rewards=tuple(rewards), min_survival=float(ms))
