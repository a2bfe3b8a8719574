"""The STL robustness reward (paper §III-B): a fitted spec set -> a pure JAX reward source.

Per step, every retained (``status: active``) spec is evaluated online by the STL engine over its
trailing window (ring buffers in the env state, re-initialised at each episode start). Per group
g ∈ {safety, tracking, pattern}::

    ρ_g = smin_β(ρ_spec / s_spec for the group's active specs)  (soft-min; exact available)
    r   = clip(step_scale · Σ_g w_g · tanh(ρ_g / α_g)  −  termination_penalty · done,  reward_clip)

The defaults (:class:`STLRewardConfig`) come from the paper where its text says, from the paper's
code where the text is silent (step scale 0.02, termination penalty 1.6 on a physical failure, clip
[−100, 1000], α = w = 1), and are ours otherwise (soft-min β = 5); a spec set may choose its own
(:data:`REWARD_DEFAULTS_KEY`: the human sets' α_tracking = 10); docs/training.md "STL reward defaults"
lists each with its source. The termination penalty is what makes staying alive worth more than falling:
a step's STL term is at worst −step_scale·Σw, so with discount γ falling early gains nothing while
``termination_penalty ≥ step_scale·Σw / (1 − γ)`` (1.33 at γ = 0.955 with three groups);
:func:`survival_margin` computes that margin and training warns when it is negative. Without a
penalty, PPO learns to fall at once wherever the robustness is negative (measured: mean episode
length 156 → 9 steps in 256 k CPU steps).

In the gait-aware setting a spec counts only while the env's commanded gait mode is one of its
modes (:attr:`specloco.stl.specset.Spec.modes`: its own mode, or for a shared spec the
``active_modes`` the filter found consistent, else all); in the gait-agnostic setting every spec counts. A group with no counting spec at a step
contributes 0. Non-finite robustness never leaks into the reward: ``+inf`` (an empty past window
at an episode's start) counts as satisfied (tanh → 1), ``-inf`` and NaN as violated (tanh → −1).

``s_spec`` is the spec's fitted robustness scale (``scale`` in the spec file,
:mod:`specloco.fitting.scales`; 1 where the file has none, or everywhere with ``spec_scale: none``),
so that margins in N·m, rad and shares compare inside the soft-min.

A parameter with per-regime values (a shared spec of a gait-aware set, ``values`` in the spec file)
takes the value of the commanded gait mode at each step: the parameters are a [S, modes + 1] table
gathered by the mode index inside the one compiled program (the last column, the parameter's
``value``, serves a step with no mode).

Metrics: ``stl/<spec>`` (robustness in the signals' units, unscaled, clipped to ±1e3 for logging)
and ``stl_group/<g>`` (the weighted tanh term).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from typing import Any

import jax.numpy as jnp

from specloco.catalog import SIGNALS
from specloco.rewards.base import RewardError
from specloco.stl import Semantics, SpecSet, compile_spec, normalize_setting, resolved_horizon, validate_spec_set
from specloco.vocab import GAITS, GROUPS

_LOG_CLIP = 1e3
SPEC_SCALES = ("fitted", "none")

REWARD_DEFAULTS_KEY = "reward_defaults"
"""The spec-set metadata key of the reward options its authors chose (dotted keys of
:class:`STLRewardConfig`, e.g. ``{"alphas.tracking": 10.0}``): they replace the defaults for that
set's reward, and ``--reward-set`` overrides them (:func:`specloco.rewards.registry.reward_config`).
The human sets set α_tracking = 10: their tracking spec's fitted scale is the expert's spread, 3 % of
the command in human-mg-fitted (tolerance 6 % in walking trot), so at α = 1 the term reached −0.96 at
a 12 % speed error and every wrong speed scored alike; fine-tuned with it the distilled policy drifted
off the command (success 0 % at 4 of 6 speeds), at α = 10 it kept ≥ 90 % (docs/benchmarks.md, fine-tuning). The
LLM sets' per-step absolute tolerances are loose (0.28 m/s in GPT-MG) and did worse at α = 10."""


def default_alphas() -> dict[str, float]:
    """α_g per group: 1 (the paper's code)."""
    return {g: 1.0 for g in GROUPS}


@dataclasses.dataclass(frozen=True)
class STLRewardConfig:
    """Configuration of the STL reward.

    Attributes:
        horizon: robustness horizon H substituted into symbolic windows; None = the spec set's
            ``horizon`` (10 if it has none).
        spec_semantics: semantics inside each spec (over its window and its Boolean structure):
            ``exact``, ``softmin:BETA`` or ``lse:TEMP``.
        group_semantics: how a group aggregates its specs (the paper's soft-min by default).
        weights: w_g per group (default 1).
        alphas: α_g per group: the scaled robustness at which the group's tanh reaches 0.76 (default 1;
            a spec set may choose others, :data:`REWARD_DEFAULTS_KEY`).
        step_scale: multiplies the summed group terms (the paper's code: 0.02).
        termination_penalty: subtracted (unscaled) on a terminating step (the paper's code: 1.6).
        reward_clip: (low, high) bounds of the per-step reward (the paper's code: −100, 1000).
        max_window: reject specs that need more history than this many steps.
        spec_scale: ``fitted`` (divide each spec's robustness by its fitted scale; ours) or ``none``
            (raw units, as the paper's code).
    """

    horizon: int | None = None
    spec_semantics: str = "exact"
    group_semantics: str = "softmin:5"
    weights: Mapping[str, float] = dataclasses.field(default_factory=lambda: {g: 1.0 for g in GROUPS})
    alphas: Mapping[str, float] = dataclasses.field(default_factory=default_alphas)
    step_scale: float = 0.02
    termination_penalty: float = 1.6
    reward_clip: tuple[float, float] = (-100.0, 1000.0)
    max_window: int = 256
    spec_scale: str = SPEC_SCALES[0]

    def __post_init__(self):
        if self.spec_scale not in SPEC_SCALES:
            raise RewardError(f"STL reward spec_scale must be one of {', '.join(SPEC_SCALES)}, got {self.spec_scale!r}")
        object.__setattr__(self, "weights", {**{g: 1.0 for g in GROUPS}, **dict(self.weights)})
        object.__setattr__(self, "alphas", {**default_alphas(), **dict(self.alphas)})
        object.__setattr__(self, "reward_clip", tuple(float(x) for x in self.reward_clip))
        if len(self.reward_clip) != 2 or not self.reward_clip[0] < self.reward_clip[1]:
            raise RewardError(f"STL reward reward_clip must be (low, high) with low < high, got {self.reward_clip}")
        if not self.step_scale > 0:
            raise RewardError(f"STL reward step_scale must be > 0, got {self.step_scale}")
        if self.termination_penalty < 0:
            raise RewardError(f"STL reward termination_penalty must be >= 0, got {self.termination_penalty}")
        for label, table in (("weights", self.weights), ("alphas", self.alphas)):
            bad = sorted(set(table) - set(GROUPS))
            if bad:
                raise RewardError(f"STL reward {label}: unknown group(s) {bad}; groups are {', '.join(GROUPS)}")
        for g, a in self.alphas.items():
            if not a > 0:
                raise RewardError(f"STL reward alphas: alpha for {g!r} must be > 0, got {a}")
        Semantics.parse(self.spec_semantics)
        Semantics.parse(self.group_semantics)


class STLReward:
    """Reward source compiled from a fitted spec set (see the module docstring)."""

    def __init__(self, spec_set: SpecSet, config: STLRewardConfig | None = None, *,
                 setting: str | None = None, signal_shapes: Mapping[str, tuple] | None = None):
        """Validate and compile ``spec_set``; every problem is reported here, before any JAX tracing.

        Args:
            spec_set: a fitted spec set (every active spec's parameters have values).
            config: reward configuration.
            setting: the training setting ("ga"/"mg"); must match the spec set's.
            signal_shapes: name -> shape of the env's signals (default: the signal catalogue).

        Raises:
            UnknownSignalError, UnboundParameterError, WindowError, SpecSetError, RewardError.
        """
        self.config = config = config or STLRewardConfig()
        if signal_shapes is None:
            signal_shapes = {name: tuple(sig.shape) for name, sig in SIGNALS.items()}
        if setting is not None:
            setting = normalize_setting(setting)  # parsed once here (a public entry point)
            if setting != spec_set.setting:
                raise RewardError(
                    f"spec set {spec_set.name!r} is for setting {spec_set.setting!r}, "
                    f"but the reward is built for {setting!r}"
                )
        validate_spec_set(spec_set, signal_shapes, require_values=True)
        specs = spec_set.active_specs
        if not specs:
            raise RewardError(f"spec set {spec_set.name!r} has no active specs (all were dropped by the filter)")
        horizon = resolved_horizon(config.horizon, spec_set)
        self.horizon = horizon
        self.spec_set = spec_set
        self.specs = specs
        self.compiled = tuple(
            compile_spec(s, signal_shapes, horizon=horizon, semantics=config.spec_semantics, max_window=config.max_window)
            for s in specs
        )
        # name -> [modes + 1]: the value per commanded mode, then the value for a step with no mode
        self.params = tuple(
            {n: jnp.asarray([s.param_values(m)[n] for m in GAITS] + [v], jnp.float32)
             for n, v in s.param_values().items()}
            for s in specs
        )
        self.scales = tuple(s.robustness_scale if config.spec_scale == "fitted" else 1.0 for s in specs)
        self.group_semantics = Semantics.parse(config.group_semantics)
        self.groups = tuple(g for g in GROUPS if any(s.group == g for s in specs))
        # [S, len(GAITS)]: spec i counts while the commanded mode is m
        self.mode_mask = jnp.asarray([[m in s.modes for m in GAITS] for s in specs], bool)
        self.name = f"stl:{spec_set.name}"
        self.metric_names = tuple(f"stl/{s.name}" for s in specs) + tuple(f"stl_group/{g}" for g in self.groups)

    def init(self, signals: dict[str, Any]) -> tuple:
        return tuple(c.init(()) for c in self.compiled)

    def __call__(self, state: tuple, signals: dict[str, Any], info: dict[str, Any]):
        cfg = self.config
        mode = jnp.asarray(info.get("gait_mode", -1), jnp.int32)
        column = jnp.where(mode < 0, len(GAITS), jnp.clip(mode, 0, len(GAITS) - 1))
        new_state, rho = [], []
        for c, st, p in zip(self.compiled, state, self.params):
            st, r = c.update(st, signals, {n: v[column] for n, v in p.items()})
            new_state.append(st)
            rho.append(jnp.where(jnp.isnan(r), -jnp.inf, r))
        # gait-agnostic envs pass no mode (-1): every spec counts
        counts = jnp.where(mode < 0, True, self.mode_mask[:, jnp.clip(mode, 0, len(GAITS) - 1)])
        metrics = {f"stl/{s.name}": jnp.clip(r, -_LOG_CLIP, _LOG_CLIP) for s, r in zip(self.specs, rho)}
        reward = jnp.zeros((), jnp.float32)
        for g in self.groups:
            idx = [i for i, s in enumerate(self.specs) if s.group == g]
            values = jnp.stack([rho[i] / self.scales[i] for i in idx])
            valid = counts[jnp.asarray(idx)]
            rho_g = self.group_semantics.min(values, valid)
            term = cfg.weights.get(g, 1.0) * jnp.tanh(rho_g / cfg.alphas.get(g, 1.0))
            term = jnp.where(valid.any(), term, 0.0).astype(jnp.float32)
            metrics[f"stl_group/{g}"] = term
            reward = reward + term
        reward = cfg.step_scale * reward
        if cfg.termination_penalty:
            reward = reward - cfg.termination_penalty * jnp.asarray(info.get("done", 0.0), jnp.float32)
        reward = jnp.clip(reward, *cfg.reward_clip).astype(jnp.float32)
        return tuple(new_state), reward, metrics

    def describe(self) -> list[dict[str, Any]]:
        """Per active spec what the reward uses: group, modes it counts in, robustness scale, and each
        parameter's value (regime -> value for a per-regime parameter). For ``config.yaml``,
        ``--dry-run`` and the report."""
        out = []
        for s, scale in zip(self.specs, self.scales):
            params = {n: ({m: float(r.value_for(m)) for m in GAITS} if r.values else float(r.value))
                      for n, r in s.params.items()}
            out.append({"spec": s.name, "group": s.group, "modes": list(s.modes), "scale": float(scale),
                        "params": params})
        return out

    def step_bounds(self) -> tuple[float, float]:
        """(worst, best) per-step reward of a step that does not terminate."""
        total = self.config.step_scale * sum(abs(self.config.weights[g]) for g in self.groups)
        return -total, total


def survival_margin(worst_step: float, termination_penalty: float, discounting: float) -> float:
    """How much the termination penalty exceeds the worst discounted value of staying alive.

    Staying alive forever at the worst per-step reward ``worst_step`` (≤ 0) is worth
    ``worst_step / (1 − γ)``; falling now costs ``termination_penalty``. A negative margin means
    PPO can gain by ending the episode.
    """
    if discounting >= 1.0:
        return math.inf if worst_step >= 0 else -math.inf
    return termination_penalty + min(worst_step, 0.0) / (1.0 - discounting)
