"""Prompts for spec proposal and for Text2Reward code, generated from the grammar and the signal registry.

Nothing here lists signals or grammar rules by hand: the signal table comes from the catalogue
(:data:`specloco.catalog.SIGNALS`) and the grammar from :data:`specloco.stl.GRAMMAR_DOC`, so a
signal added to the catalogue appears in every prompt. The objectives restate the paper's two settings
in our own words: gait-agnostic (track the command safely, any gait) and gait-aware (walking-trot up
to 0.7 m/s, trot up to 1.7 m/s, bound above, from Froude numbers 0.15 and 0.74 with a 0.41 m leg).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

from specloco.catalog import SIGNALS, SignalInfo
from specloco.llm.cache import canonical_json, sha256_text
from specloco.llm.errors import LLMConfigError
from specloco.llm.schema import SCHEMA_VERSION, response_schema
from specloco.stl import GRAMMAR_DOC
from specloco.vocab import GAITS, GROUPS, REGIME_SPANS, SettingError, normalize_setting

#: Gait regimes of the gait-aware setting: (mode, lower |vx_cmd| bound, upper bound or None) in m/s.
GAIT_REGIMES: tuple[tuple[str, float, float | None], ...] = tuple(
    (mode, lo, hi if math.isfinite(hi) else None) for mode, (lo, hi) in REGIME_SPANS.items())

REWARD_FUNCTION = "compute_dense_reward"

ROBOT = """\
The robot is Google's Barkour vB quadruped simulated in MuJoCo: a 12-joint robot (abduction, hip and
knee motor per leg, legs front-left, front-right, hind-left, hind-right) with position-controlled
motors limited to 18 N·m. A learned policy acts every control step of 0.02 s. It receives a velocity
command in its body frame: forward speed vx_cmd (0 to about 2 m/s), lateral speed vy_cmd and yaw rate
wz_cmd (both small, within about ±0.2)."""

_OBJECTIVE_GA = """\
Objective (gait-agnostic): the robot must follow the velocity command over the whole speed range while
staying upright, at a safe body height, within its motor limits and without harmful motions. No gait
is prescribed: the contact pattern is free to emerge from the task. Specify command tracking and
safety; add contact-statistics specs only if they hold for any reasonable gait."""

_OBJECTIVE_MG = """\
Objective (gait-aware, one policy for three gaits): the robot must follow the velocity command while
staying safe, and its gait must depend on the commanded forward speed |vx_cmd|:
{regimes}
The transition speeds come from Froude numbers Fr = v^2 / (g h) of 0.15 and 0.74 with the leg length
h = 0.41 m. The environment tells the reward which mode is active. Specify (1) shared safety and
tracking specs that hold in every mode (mode null), (2) mode-specific safety specs where a gait needs
its own envelope, and (3) pattern specs for each mode that describe its contact pattern with the
window statistics (they are active only in their mode)."""

_REGIME_TEXT = {
    "walking_trot": "a slow walking trot, at least two feet on the ground most of the time, no flight phase",
    "trot": "a trot: diagonal leg pairs (front-left with hind-right, front-right with hind-left) move together",
    "bound": "a bound: the front legs land approximately together, followed by the hind legs; flight phases allowed",
}


def _check_setting(setting: str) -> str:
    try:
        return normalize_setting(setting)
    except SettingError as err:
        raise LLMConfigError(str(err)) from None


def regimes_text() -> str:
    lines = []
    for mode, lo, hi in GAIT_REGIMES:
        span = f"{lo:g} < |vx_cmd| <= {hi:g} m/s" if lo > 0 and hi is not None else (
            f"0 <= |vx_cmd| <= {hi:g} m/s" if hi is not None else f"|vx_cmd| > {lo:g} m/s")
        lines.append(f"  - {mode}: {span}: {_REGIME_TEXT[mode]}")
    return "\n".join(lines)


def _shape_text(shape: tuple[int, ...]) -> str:
    return "scalar" if shape == () else " x ".join(str(d) for d in shape) + " values"


def signal_table(signals: Mapping[str, SignalInfo] | None = None) -> str:
    """One line per catalogued signal: ``name | unit | shape | kind | meaning``."""
    sigs = SIGNALS if signals is None else signals
    lines = ["name | unit | shape | kind | meaning"]
    for s in sigs.values():
        lines.append(f"{s.name} | {s.unit} | {_shape_text(tuple(s.shape))} | {s.kind} | {s.description}")
    return "\n".join(lines)


def grammar_text() -> str:
    return GRAMMAR_DOC.rstrip()


@dataclass(frozen=True)
class Prompt:
    """A ready-to-send prompt.

    Attributes:
        setting: ``ga`` or ``mg``.
        kind: ``specs`` or ``reward``.
        messages: chat messages (system, user).
        schema: JSON schema for structured output (``None`` for reward code).
        schema_name: name sent with the schema.
    """

    setting: str
    kind: str
    messages: tuple[dict[str, str], ...]
    schema: dict[str, Any] | None = None
    schema_name: str = "spec_proposal"

    @property
    def sha256(self) -> str:
        """Hash of the messages and schema (recorded as the prompt's provenance)."""
        return sha256_text(canonical_json({"messages": list(self.messages), "schema": self.schema}))

    def text(self) -> str:
        """Human-readable rendering (what ``specloco llm prompt`` prints)."""
        parts = []
        for m in self.messages:
            parts.append(f"===== {m['role']} =====\n{m['content']}")
        return "\n\n".join(parts) + "\n"


_SPEC_SYSTEM = """\
You are a formal-methods engineer for legged robots. You write Parametric Signal Temporal Logic (PSTL)
specifications that describe good locomotion. You propose the structure of each specification only:
every threshold stays a named parameter, to be fitted later from expert demonstrations. You answer
with one JSON object and nothing else."""


def objective_text(setting: str) -> str:
    """The locomotion objective of a setting (``ga`` or ``mg``), as the spec prompts state it."""
    return _OBJECTIVE_GA if setting == "ga" else _OBJECTIVE_MG.format(regimes=regimes_text())


def spec_rules(setting: str) -> str:
    modes = ", ".join(GAITS)
    mode_rule = (
        f'- "mode": one of {modes} for a spec that applies only in that gait, or null for a spec that applies '
        "in every mode. Every pattern spec needs a mode."
        if setting == "mg"
        else '- "mode": always null (no gait is prescribed in this setting).'
    )
    return f"""\
Rules:
- Structure only. Every threshold is a parameter with a descriptive snake_case name (for example
  roll_max, eps_vx, p_flight_walk_max). Never write a numeric threshold: values are fitted from expert
  data afterwards (an upper quantile for a parameter bounding from above, a lower quantile for one
  bounding from below). Small structural constants inside arithmetic (0, 1, 0.5 ...) are fine.
- Temporal windows: write G[0,H](...) (or F[0,H](...)) with the symbol H, the robustness horizon in
  control steps, chosen later. Use no other window symbol and no numeric horizon.
- One requirement per spec: each spec is checked on its own against expert data and dropped if the
  experts violate it (median robustness below zero), so do not bundle unrelated predicates in one spec.
- Use only the signal names of the table, spelled exactly; any other identifier is read as a
  parameter, so a misspelt signal becomes a meaningless parameter. A parameter must not have a
  signal's name. Signed signals need abs() when their magnitude is meant (abs(roll) <= roll_max).
  A predicate on a vector signal must hold for every component.
- "group": safety (the robot must never do this), tracking (follow the command) or pattern (gait and
  contact pattern); these are the groups {", ".join(GROUPS)}.
{mode_rule}
- "parameters": every parameter the formula uses, with its meaning and unit.
- Names are unique snake_case identifiers."""


def _spec_format(setting: str) -> str:
    example_mode = "null"
    return f"""\
Answer format (JSON schema "{SCHEMA_VERSION}"): one JSON object, no text before or after it:
{{
  "specs": [
    {{
      "name": "roll_limit",
      "group": "safety",
      "mode": {example_mode},
      "formula": "G[0,H](abs(roll) <= roll_max)",
      "parameters": [{{"name": "roll_max", "meaning": "largest tolerated |roll|, rad"}}],
      "rationale": "one sentence: why this describes good locomotion"
    }}
  ],
  "notes": ["anything the person fitting the parameters should know"]
}}
The example only shows the format; choose your own specs."""


def spec_prompt(setting: str, *, signals: Mapping[str, SignalInfo] | None = None) -> Prompt:
    """The spec-proposal prompt of ``setting`` (``ga``/``mg``), built from the grammar and registry."""
    setting = _check_setting(setting)
    objective = objective_text(setting)
    user = "\n\n".join(
        [
            ROBOT,
            objective,
            "Allowed grammar:\n" + grammar_text(),
            "Signals a formula may use (nothing else is measured):\n" + signal_table(signals),
            spec_rules(setting),
            _spec_format(setting),
        ]
    )
    return Prompt(
        setting=setting,
        kind="specs",
        messages=({"role": "system", "content": _SPEC_SYSTEM}, {"role": "user", "content": user}),
        schema=response_schema(setting),
        schema_name="spec_proposal",
    )


def spec_repair_message(errors: list[str]) -> str:
    """The follow-up message listing what was wrong with the previous answer."""
    listed = "\n".join(f"- {e}" for e in errors)
    return (
        "Your answer could not be used as it is:\n"
        f"{listed}\n\n"
        "Fix these problems and answer again with the complete JSON object (all specs, same format), "
        "and nothing else. Use only the signal names of the table and the grammar given above."
    )


# --------------------------------------------------------------------------------------------------
# Text2Reward

#: Context fields beyond the registry signals: name -> (unit, shape, meaning).
EXTRA_CONTEXT_FIELDS: dict[str, tuple[str, tuple[int, ...], str]] = {
    "dt": ("s", (), "control period (0.02 s); do not scale the reward by it"),
    "done": ("1", (), "1.0 when this step ended the episode by a failure (fall, joint limit, low torso), else 0.0"),
    "gait_mode": ("1", (), "active gait mode from |vx_cmd|: 0 walking_trot, 1 trot, 2 bound (float)"),
}

_REWARD_OBJECTIVE_GA = """\
Objective (gait-agnostic): reward following the velocity command over the whole speed range while
staying upright, at a safe body height, within the motor limits and without harmful motions. No gait
is prescribed: the contact pattern is free to emerge."""

_REWARD_OBJECTIVE_MG = """\
Objective (gait-aware, one policy for three gaits): reward following the velocity command safely,
with the gait chosen by the commanded forward speed |vx_cmd|:
{regimes}
Reward the gait of the active band: use ctx.gait_mode, or bands computed from ctx.vx_cmd at 0.7 and
1.7 m/s."""

_REWARD_SYSTEM = """\
You are a reinforcement-learning engineer. You write dense reward functions in JAX for legged-robot
locomotion trained with PPO. You answer with one Python code block and nothing else."""

_JNP_HINT = (
    "abs, exp, log, log1p, sqrt, square, tanh, sin, cos, clip, minimum, maximum, where, sum, mean, max, min, "
    "linalg.norm, logical_and, logical_or, logical_not, sign, pi"
)


def reward_context_table(signals: Mapping[str, SignalInfo] | None = None) -> str:
    sigs = SIGNALS if signals is None else signals
    lines = ["field | unit | shape | meaning"]
    for s in sigs.values():
        lines.append(f"ctx.{s.name} | {s.unit} | {_shape_text(tuple(s.shape))} | {s.description}")
    for name, (unit, shape, meaning) in EXTRA_CONTEXT_FIELDS.items():
        lines.append(f"ctx.{name} | {unit} | {_shape_text(shape)} | {meaning}")
    return "\n".join(lines)


def reward_prompt(setting: str, *, signals: Mapping[str, SignalInfo] | None = None) -> Prompt:
    """The Text2Reward prompt: write ``compute_dense_reward(ctx)`` for ``setting``."""
    setting = _check_setting(setting)
    objective = _REWARD_OBJECTIVE_GA if setting == "ga" else _REWARD_OBJECTIVE_MG.format(regimes=regimes_text())
    rules = f"""\
Write one Python function

    def {REWARD_FUNCTION}(ctx):
        ...
        return reward            # or: return reward, {{"term_name": term, ...}}

Rules (the code is checked automatically and rejected otherwise):
- No imports. `jnp` (jax.numpy) is already available; use only jnp functions such as {_JNP_HINT}.
- Read inputs only as ctx.<field> from the table; ctx is read-only. No other attribute access, no
  dunder names, no exec/eval/open/getattr/globals, no lambda, no while loops, no recursion; a for loop
  only over range(N) with a literal N <= 16. Helper functions defined in the same code are allowed.
- It runs per robot (one unbatched step) under jax.jit and jax.vmap: no Python if/else, and/or or
  comparisons chained on array values (use jnp.where, jnp.logical_and ...), no printing.
- Return a finite float scalar for every input, including a zero command (guard every division,
  e.g. x / jnp.maximum(y, 1e-6)). Keep the per-step reward of order 1; do not multiply by ctx.dt.
- Optionally return a dict of named scalar terms as well; they are logged."""
    user = "\n\n".join(
        [
            ROBOT,
            objective,
            "Context fields (one robot, one control step):\n" + reward_context_table(signals),
            rules,
            "Answer with the code in one ```python block.",
        ]
    )
    return Prompt(
        setting=setting,
        kind="reward",
        messages=({"role": "system", "content": _REWARD_SYSTEM}, {"role": "user", "content": user}),
        schema=None,
        schema_name="reward_code",
    )


def reward_repair_message(reason: str) -> str:
    return (
        "The code was rejected by the automatic checks:\n"
        f"{reason}\n\n"
        f"Fix it and answer again with the complete `{REWARD_FUNCTION}(ctx)` in one ```python block."
    )
