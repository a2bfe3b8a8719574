"""Reward audit: does a training reward rank the expert above the behaviours it should not teach?

``specloco audit SPECSET --setting ga|mg`` (or :func:`audit_reward`) rolls out, per commanded speed,
the scripted expert and a few counterfactual behaviours, and scores each with the **training reward
exactly as** ``specloco train`` **builds it**: the reward object comes from
:func:`specloco.train.envs.build_reward` and the env from :func:`specloco.train.envs.make_env` for a
:class:`~specloco.train.config.TrainConfig` of the same reward reference, setting, horizon, reward
and env overrides and signal window (horizon, windows, termination penalty, spec scales, per-regime
parameters, group semantics: whatever the reward does in training, it does here). Only domain
randomisation and pushes are switched off, as in evaluation.

Behaviours (their names are part of the interface):

* ``expert``: the scripted gait controller with the gait of the command's regime (what the oracle
  runs at that speed; in the gait-agnostic setting the scripted expert at that command), commanded
  at the speed.
* ``stand``: the zero action (the home pose held).
* ``slow_0.5x``, ``fast_1.5x``: the expert (same gait) whose controller is commanded at 0.5× and
  1.5× the speed, while the env, its gait mode and the reward keep the speed: moving at the wrong
  speed.
* ``slow_0.8x``, ``fast_1.2x``: the near misses, the expert commanded just outside the ±15 %
  success band. PPO moves a policy towards what its reward's value prefers: a reward that ranks a
  near miss above the expert has its optimum outside the band, and fine-tuning drifts there (a
  tracking term flat at zero error, as exp(−e²/σ), loses to effort penalties that are not; the
  heuristic reward's audit in docs/fitting.md shows it).
* ``backwards``: the expert (same gait) commanded at −speed.
* ``fall``: a fixed action (every hip +1, every knee −1: ±0.3 rad from home) that drops the torso
  below the termination height: it terminates after 8 steps in every rollout at every speed
  (measured at 0.3, 1.0 and 2.1 m/s).
* ``other_gait:<regime>`` (gait-aware setting only): the scripted controller forced into another
  regime's gait at this speed (the wrong gait for the command); one per other regime.
* ``policy:RUN_DIR``, ``distilled[:SETTING]`` (given by name only, never by default): a trained
  policy (deterministic actions), scored beside the others but **not ranked** — the audit's verdict
  is about the reward, and a policy is what a reward taught. Scoring the policy a run ended with
  against the one it started from says whether the reward prefers what training drifted to (a
  reward question) or the policy is simply worse under it (an optimisation question).

How the controller sees another command than the env: the scripted controller reads its command
from the actor's ``init`` (``commands``) and from ``state.info["command"]``;
:func:`specloco.env.rollout.command_scaled_actor` wraps it so that both are scaled while the env's
state (and so its reward, gait mode and signals) keeps the real command. Every scale of one gait
shares one compile, so an audit compiles once per gait plus once for ``stand``/``fall`` (one
constant-action actor).

Protocol (defaults of :class:`AuditConfig`): per speed (the evaluation protocol's nine speeds) and
behaviour, 4 rollouts × 300 control steps (6 s), vy = ωz = 0, rollout *i* starting from the home
pose with every joint offset by U[−0.05, 0.05] rad drawn from ``fold_in(PRNGKey(seed), i)`` — the
same keys for every behaviour and speed (common random numbers). No reset: a terminating rollout
is frozen by the rollout engine (:mod:`specloco.env.rollout`).

Scores (per behaviour and speed, means over rollouts):

* ``reward``: the return per step over the whole budget, Σ_{t<T} r_t · alive_t / T, where the step
  that terminates is counted with its reward (which carries the reward's termination penalty, as in
  training) and every step after it counts 0. Falling early is thus penalised by the penalty and
  by the reward it forgoes (for a reward whose steps are negative, also by the negative steps it
  escapes: that is what PPO would see too). ``reward_std``: the std over rollouts.
* ``terms``: each reward component the reward logs — the ``stl_group/<g>`` metrics (the weighted
  tanh term of group g, before ``step_scale``) of an STL reward, every ``reward/<term>`` of the
  heuristic — averaged over the steps before termination (terminating step included).
* ``alive_fraction``, ``terminated`` (share of rollouts that terminated), ``steps_to_termination``;
  ``mean_vx``: body-frame forward speed over the post-warm-up steps before termination;
  ``success_rate``: rollouts that survived with ``mean_vx`` within ±15 % of the command
  (:func:`specloco.eval.metrics.success_band`); ``discounted_return``: Σ γ^t r_t from the start
  with the training discount γ (what PPO's value of the initial state sees).
* ``value``: the mean, over the steps before termination, of the discounted return-to-go
  G_t = Σ_{k≥0} γ^k r_{t+k} (training γ; truncated at the budget's end): the value of the states the
  behaviour visits, which is what PPO improves. It ranks the behaviours.

A wrong-speed behaviour (``slow_*``, ``fast_*``) that moves within the success band at a speed anyway
(at least ``track_min_success`` of its rollouts succeed) is left out of that speed's ranking.

Verdict per speed (:func:`judge`): the expert *passes* when its ``value`` is strictly above every
other behaviour's. Why the value and not the reward per step: with a reward whose steps are
negative (the expert's are, at some speeds), a fixed budget makes a fall cheap — 1.6 spread over
300 steps is 0.005 a step — while under the training discount (γ = 0.955, about 22 steps ahead) it
costs what it costs PPO; and the start-up from rest, the same for every behaviour, weighs one
step in 300 instead of most of G_0. the margin is expert − best other (the runner-up, or the winner when negative).
A speed where the expert itself does not track the command (its success rate below
``track_min_success``, 0.5 by default) is reported as ``untracked`` with that reason and not
counted. The audit passes when the expert ranks first at every speed it tracks (and it tracks at
least one).

The pipeline calls :func:`audit_reward` with the training config of the method it audits and
:func:`write_audit_files` (``<method>.H<h>.audit.{json,png,md}`` beside the filtered set; ``specloco
audit --out DIR``: :func:`write_audit_dir`, ``DIR/audit.{json,png,md}``); :meth:`AuditResult.to_markdown`
gives the report section and :func:`append_audit` the one a bundled set's filter report ends with.
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import math
import os
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from specloco import __version__
from specloco._io import atomic_write, atomic_write_text
from specloco.errors import SpeclocoError
from specloco.eval._io import float_or_nan, json_float
from specloco.eval.errors import EvalError
from specloco.eval.metrics import MetricsConfig, success_band
from specloco.vocab import GAITS, normalize_setting, regime_of

SCHEMA = "specloco.audit/1"
PAPER_SPEEDS: tuple[float, ...] = (0.3, 0.5, 0.7, 1.0, 1.3, 1.6, 1.9, 2.0, 2.1)
"""The evaluation protocol's commanded speeds (m/s), as :data:`specloco.eval.rollout.PAPER_SPEEDS`."""

EXPERT = "expert"
STAND = "stand"
SLOW = "slow_0.5x"
FAST = "fast_1.5x"
SLOW_NEAR = "slow_0.8x"
FAST_NEAR = "fast_1.2x"
BACKWARDS = "backwards"
FALL = "fall"
OTHER_GAIT = "other_gait"

COMMAND_SCALES: dict[str, float] = {EXPERT: 1.0, SLOW: 0.5, FAST: 1.5, SLOW_NEAR: 0.8, FAST_NEAR: 1.2, BACKWARDS: -1.0}
"""Behaviour -> the factor on the command its (expert) controller sees; the env keeps the command."""

FALL_ACTION: tuple[float, ...] = (0.0, 1.0, -1.0) * 4
"""``fall``'s constant action per leg (abduction, hip, knee): hip +0.3 rad and knee −0.3 rad from
home, the full action range; the torso sinks below the termination height within 8 steps (a crouch
with hips and knees both at +1 takes 40–45 steps, too slow to tell falling from standing)."""

BASE_BEHAVIOURS: tuple[str, ...] = (EXPERT, STAND, SLOW, FAST, SLOW_NEAR, FAST_NEAR, BACKWARDS, FALL)
CONTROLLER_PREFIXES: tuple[str, ...] = ("policy:", "distilled")
"""Behaviour names that are controller references (:mod:`specloco.experts.reference`): scored, not ranked."""


def is_controller(behaviour: str) -> bool:
    """Whether a behaviour name is a trained policy's reference (scored, not ranked)."""
    return behaviour.startswith(CONTROLLER_PREFIXES)


def _controller_name(name: str) -> str:
    """The canonical text of a controller behaviour, checked (``distilled`` -> ``distilled:mg``)."""
    from specloco.experts.reference import parse_actor_ref

    try:
        ref = parse_actor_ref(name)
    except SpeclocoError as err:
        raise AuditError(f"behaviour {name!r}: {err}") from None
    if ref.kind == "policy" and not Path(ref.run_dir).is_dir():
        raise AuditError(f"behaviour {name!r}: no directory {ref.run_dir} (expected a training run directory)")
    return str(ref)


class AuditError(EvalError):
    """Bad audit input: an unknown behaviour, a speed <= 0, an empty protocol; the message names the value."""


def behaviour_names(setting: str) -> tuple[str, ...]:
    """Every behaviour the audit knows in ``setting`` (its default list)."""
    setting = _setting(setting)
    extra = tuple(f"{OTHER_GAIT}:{g}" for g in GAITS) if setting == "mg" else ()
    return BASE_BEHAVIOURS + extra


def resolve_behaviours(names: Sequence[str] | None, setting: str) -> tuple[str, ...]:
    """The behaviours to audit: ``names`` (None: all of the setting's), ``expert`` first.

    ``expert`` is always audited (the verdict ranks it) and added when missing.

    Raises:
      AuditError: an unknown name (naming it and the valid ones), a repeated one, or no behaviour
        besides the expert.
    """
    valid = behaviour_names(setting)
    if names is None:
        return valid
    out: list[str] = []
    for n in (str(n).strip() for n in names):
        if is_controller(n):
            n = _controller_name(n)
        elif n not in valid:
            hint = (" (other_gait behaviours exist in the gait-aware setting only)"
                    if n.startswith(OTHER_GAIT + ":") and setting == "ga" else "")
            raise AuditError(f"unknown behaviour {n!r}{hint}; valid in setting {setting!r}: {', '.join(valid)}, "
                             "and policy:RUN_DIR or distilled (a trained policy, scored but not ranked)")
        if n in out:
            raise AuditError(f"behaviour {n!r} given twice")
        out.append(n)
    out = [EXPERT] + [n for n in out if n != EXPERT]
    if not [n for n in out[1:] if not is_controller(n)]:
        raise AuditError(f"give at least one behaviour besides {EXPERT!r} to rank it against; valid: {', '.join(valid)}")
    return tuple(out)


def _setting(value: str) -> str:
    try:
        return normalize_setting(value)
    except SpeclocoError as err:
        raise AuditError(str(err)) from None


def reward_reference(text: str) -> str:
    """A reward reference as ``train`` takes it: ``heuristic``, ``stl:...`` and ``code:...`` as
    given, anything else is a spec set name or path (``stl:`` + it)."""
    text = str(text).strip()
    if not text:
        raise AuditError("no reward given: pass a spec set (name or path), stl:SPECSET, heuristic or code:FILE.py")
    if text == "heuristic" or text.startswith(("stl:", "code:")):
        return text
    return f"stl:{text}"


# ------------------------------------------------------------------------------------------------
# configuration


@dataclasses.dataclass(frozen=True)
class AuditConfig:
    """Settings of one reward audit (module docstring: protocol and scores).

    Attributes:
      speeds: commanded forward speeds (m/s, each > 0).
      rollouts: rollouts per behaviour and speed.
      steps: control steps per rollout (the episode budget the return per step is taken over).
      warmup: steps left out of ``mean_vx`` (and so of the expert's tracking check).
      seed: base seed of the per-rollout keys.
      init_noise: half-width (rad) of the initial joint-angle perturbation.
      behaviours: behaviour names (None: every behaviour of the setting); ``expert`` is always added.
      track_min_success: the expert tracks a speed when at least this share of its rollouts succeed.
      chunk: control steps per compiled scan call (the progress bar advances per chunk).
      preset: the training preset the reward's TrainConfig starts from (the reward and env do not
        depend on it; its discount gives ``discounted_return``).
      horizon: robustness horizon H (None: the spec set's), as ``train --horizon``.
      signal_window: W of the window statistics, as ``train --signal-window``.
      reward_overrides: dotted-key reward options, as ``train --reward-set``.
      env_overrides: dotted-key env options, as ``train --env-set``.
      action_noise: std of Gaussian noise added to every behaviour's actions (clipped to [-1, 1];
        :func:`specloco.env.rollout.noisy_actor`), as PPO's sampled rollouts carry it (a distilled
        policy's std is 0.2); the same noise keys for every behaviour. 0: deterministic behaviours.
    """

    speeds: tuple[float, ...] = PAPER_SPEEDS
    rollouts: int = 4
    steps: int = 300
    warmup: int = 50
    seed: int = 0
    init_noise: float = 0.05
    behaviours: tuple[str, ...] | None = None
    track_min_success: float = 0.5
    chunk: int = 50
    preset: str = "smoke"
    horizon: int | None = None
    signal_window: str | int = "fixed"
    reward_overrides: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    env_overrides: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    action_noise: float = 0.0

    def __post_init__(self) -> None:
        try:
            speeds = tuple(float(v) for v in self.speeds)
        except (TypeError, ValueError):
            raise AuditError(f"speeds must be numbers, got {self.speeds!r}") from None
        object.__setattr__(self, "speeds", speeds)
        if self.behaviours is not None:
            object.__setattr__(self, "behaviours", tuple(self.behaviours))
        object.__setattr__(self, "reward_overrides", dict(self.reward_overrides))
        object.__setattr__(self, "env_overrides", dict(self.env_overrides))
        if not speeds:
            raise AuditError("no speeds to audit (speeds is empty)")
        for v in speeds:
            if not (math.isfinite(v) and v > 0):
                raise AuditError(f"speed {v:g} m/s: every commanded speed must be a finite number > 0 "
                                 "(backwards is a behaviour, not a speed)")
        if len(set(speeds)) != len(speeds):
            raise AuditError(f"speeds repeat: {', '.join(f'{v:g}' for v in speeds)}")
        for name, low in (("rollouts", 1), ("steps", 1), ("warmup", 0), ("chunk", 1)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < low:
                raise AuditError(f"{name} must be an integer >= {low}, got {v!r}")
        if self.steps <= self.warmup:
            raise AuditError(f"steps ({self.steps}) must exceed the warm-up ({self.warmup}): the expert's "
                             "tracking check averages the speed after the warm-up")
        if not (0.0 <= self.init_noise <= 0.5):
            raise AuditError(f"init_noise must be in [0, 0.5] rad, got {self.init_noise}")
        if isinstance(self.action_noise, bool) or not isinstance(self.action_noise, (int, float)) \
                or not 0.0 <= self.action_noise <= 1.0:
            raise AuditError(f"action_noise must be a std in [0, 1] (action units), got {self.action_noise!r}")
        if not (0.0 < self.track_min_success <= 1.0):
            raise AuditError(f"track_min_success must be in (0, 1], got {self.track_min_success}")

    def protocol(self) -> dict[str, Any]:
        """The protocol as recorded in ``audit.json``."""
        return {"speeds": list(self.speeds), "rollouts": self.rollouts, "steps": self.steps, "warmup": self.warmup,
                "seed": self.seed, "init_joint_noise_rad": self.init_noise, "domain_randomization": False,
                "pushes": False, "command": "vx fixed per rollout, vy = wz = 0",
                "rollout_keys": "fold_in(PRNGKey(seed), i), same for every behaviour and speed",
                "reward": "return per step: sum of r_t over the steps up to termination (its step included, "
                          "with the termination penalty) / steps",
                "value": "mean over the steps up to termination of the discounted return-to-go (training "
                         "discount); ranks the behaviours",
                "terms": "mean over the steps up to termination",
                "track_min_success": self.track_min_success, "action_noise_std": float(self.action_noise),
                "success_band": f"±{MetricsConfig().success_tolerance:.0%} of the command"}


def train_config(reward_ref: str, setting: str, config: AuditConfig = AuditConfig(), *, base=None):
    """The :class:`~specloco.train.config.TrainConfig` the audit builds the reward and env from.

    Args:
      reward_ref: reward reference (:func:`reward_reference`).
      setting: ``ga`` or ``mg``.
      config: the audit settings (horizon, signal window, reward and env overrides, preset).
      base: a training run's config to audit instead (its reward, setting, horizon, overrides and
        signal window are kept; ``reward_ref``/``setting`` and the config's reward fields are ignored).

    Domain randomisation and pushes are off in both cases, as in evaluation.
    """
    from specloco.train.presets import preset

    if base is None:
        cfg = preset(config.preset, reward=reward_reference(reward_ref), setting=_setting(setting),
                     horizon=config.horizon, signal_window=config.signal_window,
                     reward_overrides=dict(config.reward_overrides), env_overrides=dict(config.env_overrides))
    else:
        cfg = base
    return cfg.replace(domain_randomization=False, env_overrides={**dict(cfg.env_overrides), "push.enabled": False})


# ------------------------------------------------------------------------------------------------
# scores


@dataclasses.dataclass(frozen=True)
class Score:
    """One behaviour at one speed (module docstring: definitions).

    Attributes:
      behaviour: its name; cmd_vx: the env's (and reward's) commanded speed.
      controller_vx: the forward speed its controller was commanded (None: no controller).
      gait: the scripted controller's gait (None: no controller).
      reward, reward_std: return per step over the budget, mean and std over rollouts.
      terms: reward metric -> mean over the steps before termination.
      alive_fraction: share of the budget before termination; terminated: share of rollouts that terminated.
      steps_to_termination: mean steps up to and including the terminating one (terminated rollouts; None).
      mean_vx: post-warm-up forward speed (NaN when no rollout lasted past the warm-up).
      success_rate: rollouts that survived with ``mean_vx`` in the success band of ``cmd_vx``.
      discounted_return: Σ γ^t r_t from the first step, mean over rollouts.
      value: mean over the steps before termination of the discounted return-to-go (ranks the
        behaviours; module docstring). NaN in files written before it existed.
    """

    behaviour: str
    cmd_vx: float
    controller_vx: float | None
    gait: str | None
    reward: float
    reward_std: float
    terms: Mapping[str, float]
    alive_fraction: float
    terminated: float
    steps_to_termination: float | None
    mean_vx: float
    success_rate: float
    discounted_return: float
    value: float = math.nan

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        for k in ("reward", "reward_std", "alive_fraction", "terminated", "steps_to_termination", "mean_vx",
                  "success_rate", "discounted_return", "value", "controller_vx"):
            d[k] = json_float(d[k])
        d["terms"] = {k: json_float(v) for k, v in self.terms.items()}
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> Score:
        return cls(behaviour=str(d["behaviour"]), cmd_vx=float(d["cmd_vx"]),
                   controller_vx=None if d.get("controller_vx") is None else float(d["controller_vx"]),
                   gait=d.get("gait"), reward=float_or_nan(d["reward"]), reward_std=float_or_nan(d.get("reward_std")),
                   terms={k: float_or_nan(v) for k, v in (d.get("terms") or {}).items()},
                   alive_fraction=float_or_nan(d.get("alive_fraction")), terminated=float_or_nan(d.get("terminated")),
                   steps_to_termination=None if d.get("steps_to_termination") is None
                   else float(d["steps_to_termination"]),
                   mean_vx=float_or_nan(d.get("mean_vx")), success_rate=float_or_nan(d.get("success_rate")),
                   discounted_return=float_or_nan(d.get("discounted_return")), value=float_or_nan(d.get("value")))


def score_rollouts(behaviour: str, cmd_vx: float, *, reward, alive, done, terms: Mapping[str, Any], vx,
                   warmup: int, discounting: float, controller_vx: float | None = None, gait: str | None = None,
                   metrics_config: MetricsConfig = MetricsConfig()) -> Score:
    """A :class:`Score` from one batch of rollouts (arrays [T, R], time-major as the engine returns them).

    Args:
      reward: the env's per-step reward (frozen after termination); alive: the step is at or before
        the rollout's termination; done: the terminating step.
      terms: metric -> [T, R]; vx: body-frame forward speed [T, R].
    """
    reward, alive, done, vx = (np.asarray(a, np.float64) for a in (reward, alive, done, vx))
    alive = alive > 0.5
    done = done > 0.5
    steps = reward.shape[0]
    per_rollout = np.where(alive, reward, 0.0).sum(0) / steps
    n_alive = alive.sum(0)
    term_means = {k: float(np.mean(np.where(alive, np.asarray(v, np.float64), 0.0).sum(0) / np.maximum(n_alive, 1)))
                  for k, v in terms.items()}
    terminated = done.any(0)
    first = np.argmax(done, 0) + 1
    late = alive.copy()
    late[:warmup] = False
    n_late = late.sum(0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mvx = np.where(n_late > 0, np.where(late, vx, 0.0).sum(0) / np.maximum(n_late, 1), np.nan)
    band = success_band(cmd_vx, metrics_config)
    success = ~terminated & np.isfinite(mvx) & (np.abs(mvx - cmd_vx) <= band + 1e-9)
    disc = (discounting ** np.arange(steps))[:, None]
    finite_vx = mvx[np.isfinite(mvx)]
    counted = np.where(alive, reward, 0.0)
    to_go = np.zeros_like(counted)
    acc = np.zeros(counted.shape[1])
    for t in range(steps - 1, -1, -1):
        acc = counted[t] + discounting * acc
        to_go[t] = acc
    value = np.where(alive, to_go, 0.0).sum(0) / np.maximum(n_alive, 1)
    return Score(
        behaviour=behaviour, cmd_vx=float(cmd_vx), controller_vx=None if controller_vx is None else float(controller_vx),
        gait=gait, reward=float(per_rollout.mean()), reward_std=float(per_rollout.std()), terms=term_means,
        alive_fraction=float(np.mean(n_alive / steps)), terminated=float(np.mean(terminated)),
        steps_to_termination=float(np.mean(first[terminated])) if terminated.any() else None,
        mean_vx=float(finite_vx.mean()) if finite_vx.size else math.nan, success_rate=float(np.mean(success)),
        discounted_return=float(np.mean((counted * disc).sum(0))), value=float(np.mean(value)))


# ------------------------------------------------------------------------------------------------
# verdict


@dataclasses.dataclass(frozen=True)
class SpeedVerdict:
    """The verdict at one speed.

    Attributes:
      cmd_vx: the speed.
      status: ``pass`` (the expert ranks first), ``fail`` (another behaviour scores at least as high)
        or ``untracked`` (the expert does not track this speed itself: not counted).
      expert_value: the expert's value (the score that ranks; module docstring).
      expert_rank: 1 + the number of other behaviours scoring at least as high.
      runner_up: the best other behaviour (the winner when the expert is not first).
      runner_up_value: its value.
      margin: expert − runner-up (> 0 on a pass).
      reason: a sentence saying why.
    """

    cmd_vx: float
    status: str
    expert_value: float
    expert_rank: int
    runner_up: str
    runner_up_value: float
    margin: float
    reason: str

    def to_dict(self) -> dict[str, Any]:
        return {**dataclasses.asdict(self), "expert_value": json_float(self.expert_value),
                "runner_up_value": json_float(self.runner_up_value), "margin": json_float(self.margin)}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SpeedVerdict:
        return cls(cmd_vx=float(d["cmd_vx"]), status=str(d["status"]), expert_value=float_or_nan(d["expert_value"]),
                   expert_rank=int(d["expert_rank"]), runner_up=str(d["runner_up"]),
                   runner_up_value=float_or_nan(d["runner_up_value"]), margin=float_or_nan(d["margin"]),
                   reason=str(d.get("reason", "")))


def judge_speed(cmd_vx: float, rewards: Mapping[str, float], *, expert_tracks: bool = True,
                untracked_reason: str = "", expert: str = EXPERT) -> SpeedVerdict:
    """The verdict at one speed from behaviour -> score (its value; a pure function).

    Raises:
      AuditError: no expert score, or no other behaviour to compare with.
    """
    if expert not in rewards:
        raise AuditError(f"no {expert!r} score at {cmd_vx:g} m/s")
    others = {b: float(r) for b, r in rewards.items() if b != expert}
    if not others:
        raise AuditError(f"nothing to rank {expert!r} against at {cmd_vx:g} m/s")
    mine = float(rewards[expert])
    best = max(others, key=lambda b: (others[b], b))  # ties broken by name, deterministically
    margin = mine - others[best]
    rank = 1 + sum(r >= mine for r in others.values())
    if not expert_tracks:
        status, reason = "untracked", untracked_reason or f"the expert does not track {cmd_vx:g} m/s"
    elif margin > 0:
        status, reason = "pass", f"expert first, {margin:.3g} above {best}"
    else:
        status, reason = "fail", (f"{best} scores {-margin:.3g} above the expert" if margin < 0
                                  else f"{best} ties with the expert")
    return SpeedVerdict(float(cmd_vx), status, mine, rank, best, others[best], margin, reason)


def ranked_values(scores: Sequence[Score], track_min_success: float) -> dict[str, float]:
    """behaviour -> value of the scores of one speed that are ranked: all but the wrong-speed behaviours
    (``slow_*``, ``fast_*``) that move within the success band anyway (at least ``track_min_success``
    of their rollouts succeed), which are not a wrong speed there (the scripted bound tops out below
    1.8 m/s, so ``fast_1.2x`` at 1.9 m/s runs as fast as the expert) and the trained policies
    (:func:`is_controller`), which are scored, not ranked."""
    return {s.behaviour: s.value for s in scores
            if not is_controller(s.behaviour)
            and not (s.behaviour in COMMAND_SCALES and s.behaviour not in (EXPERT, BACKWARDS)
                     and s.success_rate >= track_min_success)}


def judge(table: Mapping[float, Mapping[str, float]], tracks: Mapping[float, bool] | None = None,
          reasons: Mapping[float, str] | None = None) -> tuple[tuple[SpeedVerdict, ...], bool, str]:
    """Verdicts for a score table {speed: {behaviour: reward}} (a pure function).

    Args:
      table: per speed, behaviour -> reward (``expert`` included).
      tracks: per speed, whether the expert tracks it (missing: it does).
      reasons: per speed, why the expert does not track it.

    Returns:
      (per-speed verdicts in the table's order, overall pass, a one-line summary). The audit passes
      when no tracked speed fails and at least one speed is tracked.
    """
    tracks, reasons = tracks or {}, reasons or {}
    verdicts = tuple(judge_speed(v, rw, expert_tracks=tracks.get(v, True), untracked_reason=reasons.get(v, ""))
                     for v, rw in table.items())
    judged = [v for v in verdicts if v.status != "untracked"]
    failed = [v for v in verdicts if v.status == "fail"]
    skipped = len(verdicts) - len(judged)
    note = f" ({skipped} speed{'s' * (skipped != 1)} the expert does not track left out)" if skipped else ""
    if not judged:
        return verdicts, False, "no verdict: the expert tracks none of the audited speeds"
    if failed:
        worst = min(failed, key=lambda v: v.margin)
        return verdicts, False, (f"FAIL at {len(failed)} of {len(judged)} tracked speeds "
                                 f"({', '.join(f'{v.cmd_vx:g}' for v in failed)} m/s); worst at {worst.cmd_vx:g} m/s: "
                                 f"{worst.reason}{note}")
    low = min(judged, key=lambda v: v.margin)
    return verdicts, True, (f"PASS: the expert ranks first at all {len(judged)} tracked speeds; smallest margin "
                            f"{low.margin:.3g} at {low.cmd_vx:g} m/s (over {low.runner_up}){note}")


# ------------------------------------------------------------------------------------------------
# result


@dataclasses.dataclass(frozen=True)
class AuditResult:
    """What :func:`audit_reward` found (``audit.json`` holds it; schema ``specloco.audit/1``).

    Attributes:
      reward: the reward reference; reward_name: the reward object's name.
      setting: ``ga`` or ``mg``.
      behaviours: the audited behaviours, expert first; speeds: the audited speeds.
      scores: one :class:`Score` per (speed, behaviour) that applies (an ``other_gait`` equal to the
        expert's gait at a speed is left out there).
      verdicts: one :class:`SpeedVerdict` per speed; passed: the overall verdict; summary: its sentence.
      term_names: the reward metrics reported as terms.
      protocol: :meth:`AuditConfig.protocol`; reward_config: what ``config.yaml`` would record of the
        reward (:func:`specloco.train.envs.reward_record`); train: the TrainConfig fields that shape
        the env and reward.
      wall_s: seconds the rollouts took (compilation included); meta: provenance.
    """

    reward: str
    reward_name: str
    setting: str
    behaviours: tuple[str, ...]
    speeds: tuple[float, ...]
    scores: tuple[Score, ...]
    verdicts: tuple[SpeedVerdict, ...]
    passed: bool
    summary: str
    term_names: tuple[str, ...] = ()
    protocol: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    reward_config: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    train: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    wall_s: float = 0.0
    meta: Mapping[str, Any] = dataclasses.field(default_factory=dict)

    @property
    def status(self) -> str:
        """``pass``, ``fail`` (the expert does not rank first at a speed it tracks) or ``no verdict``
        (it tracks none of the speeds)."""
        if self.passed:
            return "pass"
        return "fail" if any(v.status == "fail" for v in self.verdicts) else "no verdict"

    def score(self, behaviour: str, cmd_vx: float) -> Score | None:
        """The score of a behaviour at a speed (matched to 1e-6), None where it was not run."""
        for s in self.scores:
            if s.behaviour == behaviour and abs(s.cmd_vx - cmd_vx) < 1e-6:
                return s
        return None

    def verdict(self, cmd_vx: float) -> SpeedVerdict:
        for v in self.verdicts:
            if abs(v.cmd_vx - cmd_vx) < 1e-6:
                return v
        raise AuditError(f"no verdict at {cmd_vx:g} m/s; audited {', '.join(f'{v:g}' for v in self.speeds)}")

    def matrix(self, key: str = "reward") -> np.ndarray:
        """[behaviours, speeds] of a score field (or a term name), NaN where not run."""
        out = np.full((len(self.behaviours), len(self.speeds)), np.nan)
        for i, b in enumerate(self.behaviours):
            for j, v in enumerate(self.speeds):
                s = self.score(b, v)
                if s is not None:
                    out[i, j] = s.terms.get(key, np.nan) if key in self.term_names else getattr(s, key)
        return out

    def to_dict(self) -> dict[str, Any]:
        return {"schema": SCHEMA, "reward": self.reward, "reward_name": self.reward_name, "setting": self.setting,
                "passed": self.passed, "status": self.status, "summary": self.summary, "behaviours": list(self.behaviours),
                "speeds": list(self.speeds), "term_names": list(self.term_names),
                "verdicts": [v.to_dict() for v in self.verdicts], "scores": [s.to_dict() for s in self.scores],
                "protocol": dict(self.protocol), "reward_config": dict(self.reward_config), "train": dict(self.train),
                "wall_s": round(float(self.wall_s), 3), "meta": dict(self.meta)}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], *, source: str = "<dict>") -> AuditResult:
        if d.get("schema") != SCHEMA:
            raise AuditError(f"{source}: not a reward audit (schema {d.get('schema')!r}, expected {SCHEMA!r})")
        try:
            return cls(reward=str(d["reward"]), reward_name=str(d.get("reward_name", d["reward"])),
                       setting=str(d["setting"]), behaviours=tuple(d["behaviours"]),
                       speeds=tuple(float(v) for v in d["speeds"]),
                       scores=tuple(Score.from_dict(s) for s in d["scores"]),
                       verdicts=tuple(SpeedVerdict.from_dict(v) for v in d["verdicts"]), passed=bool(d["passed"]),
                       summary=str(d.get("summary", "")), term_names=tuple(d.get("term_names", ())),
                       protocol=d.get("protocol") or {}, reward_config=d.get("reward_config") or {},
                       train=d.get("train") or {}, wall_s=float(d.get("wall_s", 0.0)), meta=d.get("meta") or {})
        except (KeyError, TypeError, ValueError) as err:
            raise AuditError(f"{source}: malformed reward audit: {err}") from None

    def to_json(self, indent: int | None = 2) -> str:
        return json.dumps(self.to_dict(), indent=indent, allow_nan=False)

    def write_json(self, path: str | os.PathLike) -> Path:
        """Write ``audit.json`` atomically."""
        return atomic_write_text(path, self.to_json() + "\n")

    @classmethod
    def read_json(cls, path: str | os.PathLike) -> AuditResult:
        try:
            d = json.loads(Path(path).read_text(encoding="utf-8"))
        except (OSError, ValueError) as err:
            raise AuditError(f"cannot read reward audit {path}: {err}") from err
        return cls.from_dict(d, source=str(path))

    def to_markdown(self, *, title: str | None = None, level: int = 2, detail: bool = True) -> str:
        """The audit as a Markdown section: heading, verdict, reward matrix, verdicts per speed and,
        with ``detail``, the share of the budget alive and every term's matrix."""
        h = "#" * level
        p = self.protocol
        lines = [f"{h} {title or f'Reward audit: {self.reward_name} ({self.setting})'}", "",
                 f"**{self.summary}**", "",
                 f"Reward `{self.reward}` as `specloco train` builds it; {p.get('rollouts')} rollouts × "
                 f"{p.get('steps')} steps per behaviour and speed, seed {p.get('seed')}, no domain randomisation. "
                 "Value: the mean over the steps alive of the discounted return-to-go (the training γ), what PPO "
                 "improves; it ranks the behaviours. Reward per step: the return over the budget per step (steps "
                 "after a termination count 0; the terminating step carries the termination penalty). Bold: best "
                 "at that speed.", ""]
        lines += self._md_matrix("value", f"{h}# Value (mean discounted return-to-go over the steps alive; ranks)")
        lines += self._md_matrix("reward", f"{h}# Reward per step", bold=False)
        lines += [f"{h}# Verdict per speed", "", "| vx cmd | status | expert | runner-up | margin | expert mean vx | why |",
                  "|---|---|---|---|---|---|---|"]
        for v in self.verdicts:
            ex = self.score(EXPERT, v.cmd_vx)
            lines.append(f"| {v.cmd_vx:g} | {v.status} | {_fmt(v.expert_value)} | {v.runner_up} "
                         f"{_fmt(v.runner_up_value)} | {_fmt(v.margin)} | "
                         f"{'—' if ex is None or not math.isfinite(ex.mean_vx) else f'{ex.mean_vx:.2f}'} | {v.reason} |")
        lines.append("")
        if not detail:
            return "\n".join(lines).rstrip() + "\n"
        lines += self._md_matrix("alive_fraction", f"{h}# Share of the budget alive", fmt=lambda x: f"{x:.0%}",
                                 bold=False)
        lines += self._md_matrix("mean_vx", f"{h}# Mean forward speed after the warm-up (m/s)",
                                 fmt=lambda x: f"{x:.2f}", bold=False)
        for t in self.term_names:
            lines += self._md_matrix(t, f"{h}# Term `{t}` (mean over the steps alive)", bold=False)
        return "\n".join(lines).rstrip() + "\n"

    def _md_matrix(self, key: str, heading: str, fmt: Callable[[float], str] | None = None,
                   bold: bool = True) -> list[str]:
        fmt = fmt or _fmt
        m = self.matrix(key)
        lines = [heading, "", "| behaviour | " + " | ".join(f"{v:g}" for v in self.speeds) + " |",
                 "|---|" + "---|" * len(self.speeds)]
        best = [np.nanargmax(m[:, j]) if bold and np.isfinite(m[:, j]).any() else -1 for j in range(m.shape[1])]
        for i, b in enumerate(self.behaviours):
            cells = []
            for j in range(len(self.speeds)):
                x = m[i, j]
                text = "—" if not math.isfinite(x) else fmt(x)
                cells.append(f"**{text}**" if best[j] == i else text)
            lines.append(f"| {b} | " + " | ".join(cells) + " |")
        return lines + [""]


def _fmt(x: float) -> str:
    if x is None or not math.isfinite(x):
        return "—"
    return f"{x:+.4f}" if abs(x) < 10 else f"{x:+.4g}"


# ------------------------------------------------------------------------------------------------
# the audit


@dataclasses.dataclass(frozen=True)
class _Run:
    behaviour: str
    actor: Any
    controller_vx: float | None
    gait: str | None


def _runs(behaviours: Sequence[str], cmd_vx: float, action_size: int, scripted: Callable[[str], Any],
          controller: Callable[[str], Any]) -> list[_Run]:
    """The rollouts one speed needs: (behaviour, actor, what the controller is commanded, its gait)."""
    from specloco.env import rollout as engine

    own = regime_of(cmd_vx)
    out = []
    for b in behaviours:
        if is_controller(b):
            out.append(_Run(b, controller(b), cmd_vx, None))
        elif b in COMMAND_SCALES:
            scale = COMMAND_SCALES[b]
            out.append(_Run(b, engine.command_scaled_actor(scripted(own), scale), scale * cmd_vx, own))
        elif b.startswith(OTHER_GAIT + ":"):
            gait = b.partition(":")[2]
            if gait != own:  # the expert's own gait is the expert
                out.append(_Run(b, engine.command_scaled_actor(scripted(gait), 1.0), cmd_vx, gait))
        elif b == STAND:
            out.append(_Run(b, engine.constant_actor(np.zeros(action_size, np.float32)), None, None))
        elif b == FALL:
            out.append(_Run(b, engine.constant_actor(np.asarray(FALL_ACTION, np.float32)), None, None))
        else:  # resolve_behaviours rejects unknown names before this
            raise AuditError(f"unknown behaviour {b!r}")
    return out


def audit_reward(reward_ref: str | None, setting: str | None, config: AuditConfig = AuditConfig(), *,
                 base_config=None, progress: bool = False) -> AuditResult:
    """Audit a training reward (module docstring).

    Args:
      reward_ref: ``stl:SPECSET``, a spec set name or path, ``heuristic`` or ``code:FILE.py``.
      setting: ``ga`` or ``mg``; None: the spec set's own (an STL reward only).
      config: the protocol.
      base_config: a training run's TrainConfig to take the reward from instead (``reward_ref`` and
        ``setting`` may then be None; :func:`train_config`).
      progress: show a rich progress bar (stderr) over the rollouts.

    Raises:
      AuditError (bad behaviours, speeds, settings) and the reward registry's typed errors (unknown
      spec set, unfitted parameters, a spec set of the other setting, bad reward options), all
      before any compilation.
    """
    if base_config is None:
        ref = reward_reference(reward_ref or "")
        setting = _setting(setting) if setting is not None else default_setting(ref)
        cfg = train_config(ref, setting, config)
    else:
        cfg = train_config("", "", config, base=base_config)
        ref, setting = cfg.reward, _setting(cfg.setting)
    behaviours = resolve_behaviours(config.behaviours, setting)

    from specloco.train.envs import build_reward, make_env, reward_record

    reward = build_reward(cfg)  # typed errors for the reference and its options, before any JAX
    bundle = make_env(cfg, 0, reward=reward)
    return _audit(ref, setting, behaviours, config, cfg, reward, bundle.eval_env or bundle.env,
                  reward_record(cfg, reward), progress=progress)


TRACKING_WEIGHTS: tuple[float, ...] = (1.0, 2.0, 3.0)
"""The tracking-group weights :func:`calibrate_tracking_weight` tries, in order: the paper code's 1,
then 2 and 3 — 3 outweighs the two other groups together, so that no gain in safety and pattern can
pay for missing the commanded speed."""


CALIBRATED_OPTIONS: tuple[str, ...] = ("weights.tracking", "termination_penalty")
"""The reward options :func:`calibrate_tracking_weight` sets (a spec set's other ``reward_defaults`` are
its authors' choices)."""


def tracking_weight_options(reward_ref: str, weight: float, overrides: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The reward options of an STL reward with tracking weight ``weight``: ``weights.tracking`` and the
    termination penalty scaled with Σw (the resolved penalty · Σw_new / Σw_old), so that falling costs
    as much against a step's best and worst reward as before (the survival margin of
    :func:`specloco.rewards.stl.survival_margin` keeps its sign at the same γ). ``overrides``: the
    options already chosen (the spec set's own ``reward_defaults`` are read by the registry)."""
    from specloco.rewards.registry import reward_config

    cfg = reward_config(reward_ref, overrides)
    total = sum(cfg.weights.values())
    new_total = total - cfg.weights["tracking"] + weight
    return {**dict(overrides or {}), "weights.tracking": float(weight),
            "termination_penalty": round(cfg.termination_penalty * new_total / total, 3)}


@dataclasses.dataclass(frozen=True)
class Calibration:
    """What :func:`calibrate_tracking_weight` found.

    Attributes:
      weight: the chosen tracking weight (the last tried when none passed).
      options: the reward options of that weight (``reward_defaults`` for the spec file).
      audit: the audit with those options; passed: whether it passes.
      tried: (weight, passed, summary) of every audit run, in order.
    """

    weight: float
    options: Mapping[str, Any]
    audit: AuditResult
    passed: bool
    tried: tuple[tuple[float, bool, str], ...]

    def note(self) -> str:
        """One paragraph for the filter report: what was tried and chosen."""
        steps = "; ".join(f"w = {w:g}: {'pass' if ok else 'fail'}" for w, ok, _ in self.tried)
        if len(self.tried) == 1 and self.passed:
            return f"Tracking weight: the default (w_tracking = {self.weight:g}) passes the audit."
        chosen = ", ".join(f"`{k}: {v:g}`" if isinstance(v, (int, float)) else f"`{k}: {v}`"
                           for k, v in self.options.items())
        verdict = "chosen" if self.passed else "no weight tried passes; kept the last"
        return (f"Tracking weight calibrated by the audit ({steps}): {verdict}, written to the spec set's "
                f"`metadata.reward_defaults` as {chosen} (the termination penalty scaled with Σw).")


def calibrate_tracking_weight(reward_ref: str, setting: str | None = None, config: AuditConfig = AuditConfig(), *,
                              weights: tuple[float, ...] = TRACKING_WEIGHTS, progress: bool = False) -> Calibration:
    """The smallest tracking weight of ``weights`` whose audit passes (an STL reward).

    The audit checks that the reward ranks the expert above moving at the wrong speed, standing and
    falling; where safety and pattern specs fitted on one expert outweigh tracking for another
    behaviour (the gait-agnostic sets' pooled thresholds at a bound's speeds), a heavier tracking
    group restores the order. Each try is one :func:`audit_reward` (about 2.5 min on 2 CPU cores at
    the default protocol).

    Raises:
      AuditError: not an STL reward, or no weights; and :func:`audit_reward`'s errors.
    """
    ref = reward_reference(reward_ref)
    if not ref.startswith("stl:"):
        raise AuditError(f"calibrating the tracking weight needs an STL reward, got {reward_ref!r}")
    if not weights:
        raise AuditError("no tracking weights to try")
    tried = []
    for w in weights:
        options = tracking_weight_options(ref, w, config.reward_overrides)
        audit = audit_reward(ref, setting, dataclasses.replace(config, reward_overrides=options), progress=progress)
        tried.append((float(w), audit.passed, audit.summary))
        if audit.passed:
            break
    return Calibration(float(w), options, audit, audit.passed, tuple(tried))


def default_setting(ref: str) -> str:
    """The setting of an STL reward's spec set (others need one given)."""
    if not ref.startswith("stl:"):
        raise AuditError(f"give the setting (--setting ga|mg) for the reward {ref!r}")
    from specloco.stl import load_spec_set

    return load_spec_set(ref[4:]).setting


def _audit(ref: str, setting: str, behaviours: tuple[str, ...], config: AuditConfig, cfg, reward, env,
           reward_info: Mapping[str, Any], *, progress: bool) -> AuditResult:
    import jax
    import jax.numpy as jnp
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from specloco.env import rollout as engine
    from specloco.experts.actors import scripted_actor
    from specloco.experts.reference import resolve_actor

    names = tuple(reward.metric_names)
    term_names = tuple(n for n in names if n.startswith("stl_group/")) or names
    record = _record(term_names)
    scripted_cache: dict[str, Any] = {}

    def scripted(gait: str):
        if gait not in scripted_cache:
            scripted_cache[gait] = scripted_actor(gait=gait)
        return scripted_cache[gait]

    def controller(name: str):
        if name not in scripted_cache:
            try:
                scripted_cache[name] = resolve_actor(name, obs_size=env.observation_size, rollouts=config.rollouts,
                                                     name=name)
            except SpeclocoError as err:
                raise AuditError(f"behaviour {name!r}: {err}") from None
        return scripted_cache[name]

    plan = [(v, _runs(behaviours, v, env.action_size, scripted, controller)) for v in config.speeds]
    total = sum(len(runs) for _, runs in plan) * config.steps
    chunk = min(config.chunk, config.steps)
    base = jax.random.PRNGKey(config.seed)
    keys = jax.vmap(lambda i: jax.random.fold_in(base, i))(jnp.arange(config.rollouts))
    mcfg = MetricsConfig(warmup_steps=config.warmup)
    noise_base = jax.random.fold_in(base, 1 << 20)  # apart from the rollouts' reset keys
    step_keys = None if not config.action_noise else (
        lambda c: jax.random.split(jax.random.fold_in(noise_base, c), chunk))

    bar = Progress(TextColumn("audit {task.description}"), BarColumn(), MofNCompleteColumn(), TextColumn("steps"),
                   TimeElapsedColumn(), console=Console(stderr=True)) if progress else None
    scores: list[Score] = []
    t0 = time.monotonic()
    with bar if bar is not None else contextlib.nullcontext():
        task = bar.add_task("(compiling)", total=total) if bar is not None else None
        for v, runs in plan:
            cmds = jnp.zeros((config.rollouts, 3), jnp.float32).at[:, 0].set(float(v))
            for run in runs:
                if bar is not None:
                    bar.update(task, description=f"{run.behaviour} at vx={v:g} m/s")
                actor = run.actor if not config.action_noise else engine.noisy_actor(run.actor, config.action_noise)
                runner = engine.runner(env, actor, config.rollouts, chunk, init_noise=float(config.init_noise),
                                       record=record)
                carry = runner.init(actor.consts, keys, cmds, None)
                _, out = engine.run(runner, carry, config.steps, consts=actor.consts, step_keys=step_keys,
                                    on_chunk=(lambda n: bar.advance(task, n)) if bar is not None else None)
                rec = out.record
                scores.append(score_rollouts(run.behaviour, v, reward=rec["reward"], alive=out.alive, done=out.done,
                                             terms=rec["terms"], vx=rec["vx"], warmup=config.warmup,
                                             discounting=cfg.discounting, controller_vx=run.controller_vx,
                                             gait=run.gait, metrics_config=mcfg))
    wall = time.monotonic() - t0

    table, tracks, reasons = {}, {}, {}
    band = MetricsConfig().success_tolerance
    for v in config.speeds:
        here = [s for s in scores if abs(s.cmd_vx - v) < 1e-9]
        table[v] = ranked_values(here, config.track_min_success)
        ex = next(s for s in here if s.behaviour == EXPERT)
        tracks[v] = ex.success_rate >= config.track_min_success
        vx_text = "no speed after the warm-up" if not math.isfinite(ex.mean_vx) else f"mean vx {ex.mean_vx:.2f} m/s"
        reasons[v] = (f"the expert does not track {v:g} m/s itself ({vx_text}; {ex.success_rate:.0%} of its rollouts "
                      f"within ±{band:.0%}, {ex.terminated:.0%} terminated)")
    verdicts, passed, summary = judge(table, tracks, reasons)
    train_info = {k: getattr(cfg, k) for k in ("preset", "horizon", "signal_window", "discounting", "episode_length")}
    train_info.update(reward_overrides=dict(cfg.reward_overrides), env_overrides=dict(cfg.env_overrides),
                      domain_randomization=cfg.domain_randomization, resolved_horizon=getattr(reward, "horizon", None),
                      signal_window_steps=int(env.config.window))
    return AuditResult(
        reward=ref, reward_name=getattr(reward, "name", ref), setting=setting, behaviours=behaviours,
        speeds=config.speeds, scores=tuple(scores), verdicts=verdicts, passed=passed, summary=summary,
        term_names=term_names, protocol=dict(config.protocol(), behaviours=list(behaviours)),
        reward_config=_plain(reward_info), train=_plain(train_info), wall_s=wall,
        meta={"specloco_version": __version__, "fall_action": list(FALL_ACTION),
              "command_scales": dict(COMMAND_SCALES),
              "expert": "scripted controller, gait of the command's regime (scripted_params.json)"})


_RECORDS: dict[tuple[str, ...], Callable[[Any], Any]] = {}


def _record(term_names: tuple[str, ...]) -> Callable[[Any], Any]:
    """The per-step record (one function per term tuple, so runners built with it are shared)."""
    if term_names not in _RECORDS:
        _RECORDS[term_names] = lambda s: {"reward": s.reward, "vx": s.info["signals"]["vx"],
                                          "terms": {k: s.metrics[k] for k in term_names}}
    return _RECORDS[term_names]


def _plain(x: Any) -> Any:
    """JSON-ready: mappings and sequences of plain values (non-finite floats as None)."""
    if isinstance(x, Mapping):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, (bool, int, str)) or x is None:
        return x
    if isinstance(x, (float, np.floating)):
        return json_float(float(x))
    if isinstance(x, np.integer):
        return int(x)
    return str(x)


# ------------------------------------------------------------------------------------------------
# outputs


def plot_audit(result: AuditResult, path: str | os.PathLike) -> Path:
    """Heat map behaviours × speeds: the numbers are the value (which ranks); the colour is the value
    scaled within each speed (0 the worst behaviour there, 1 the best), so a column shows the
    ranking at that speed. The best per speed is boxed; speed labels say pass / FAIL / untracked."""
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    m = result.matrix("value")
    nb, ns = m.shape
    lo, hi = np.nanmin(m, 0, initial=np.inf, where=np.isfinite(m)), np.nanmax(m, 0, initial=-np.inf,
                                                                             where=np.isfinite(m))
    span = np.where(hi > lo, hi - lo, 1.0)
    colour = (m - lo) / span
    fig = Figure(figsize=(1.0 + 1.05 * ns + 1.6, 1.4 + 0.45 * nb))
    ax = fig.add_subplot(1, 1, 1)
    im = ax.imshow(np.ma.masked_invalid(colour), cmap="RdYlGn", vmin=0.0, vmax=1.0, aspect="auto")
    for i in range(nb):
        for j in range(ns):
            text = f"{m[i, j]:.3g}" if math.isfinite(m[i, j]) else "= expert" if result.behaviours[i].startswith(
                OTHER_GAIT + ":") else "—"
            ax.text(j, i, text, ha="center", va="center", fontsize=7, color="black" if math.isfinite(m[i, j]) else "grey")
    for j in range(ns):
        if np.isfinite(m[:, j]).any():
            i = int(np.nanargmax(m[:, j]))
            ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, lw=2, ec="black"))
    status = {"pass": "pass", "fail": "FAIL", "untracked": "untracked"}
    ax.set_xticks(range(ns), [f"{v:g}\n{status[result.verdict(v).status]}" for v in result.speeds], fontsize=8)
    ax.set_yticks(range(nb), list(result.behaviours), fontsize=8)
    for lab, v in zip(ax.get_xticklabels(), result.speeds):
        if result.verdict(v).status == "fail":
            lab.set_color("red")
    ax.set_xlabel("commanded vx (m/s)")
    ax.set_title(f"{result.reward_name} ({result.setting}): value (mean discounted return-to-go) — "
                 f"{result.status.upper()}", fontsize=9)
    cb = fig.colorbar(im, ax=ax, fraction=0.04, pad=0.02)
    cb.set_label("within-speed scale (0 worst, 1 best)", fontsize=7)
    fig.tight_layout()
    return atomic_write(path, lambda fh: fig.savefig(fh, format="png", dpi=120), binary=True)


def audit_files(stem: str | os.PathLike) -> dict[str, Path]:
    """The three files of an audit named ``stem``: ``<stem>.json``, ``<stem>.png``, ``<stem>.md``
    (``specloco run``: ``<setting>/specs/<method>.H<h>.audit``)."""
    stem = Path(stem)
    return {k: stem.with_name(f"{stem.name}.{ext}") for k, ext in (("json", "json"), ("plot", "png"),
                                                                    ("markdown", "md"))}


def write_audit_files(result: AuditResult, stem: str | os.PathLike) -> dict[str, Path]:
    """Write :func:`audit_files` of ``stem`` (JSON, heat map, Markdown; atomically each)."""
    paths = audit_files(stem)
    paths["json"].parent.mkdir(parents=True, exist_ok=True)
    return {"json": result.write_json(paths["json"]), "plot": plot_audit(result, paths["plot"]),
            "markdown": atomic_write_text(paths["markdown"], result.to_markdown(level=1))}


def write_audit_dir(result: AuditResult, out_dir: str | os.PathLike) -> dict[str, Path]:
    """Write ``audit.json``, ``audit.png`` (heat map) and ``audit.md`` into ``out_dir`` (atomically each)."""
    return write_audit_files(result, Path(out_dir) / "audit")


AUDIT_HEADING = "## Reward audit"
"""The heading of the audit section :func:`append_audit` adds to a filter report."""


def append_audit(report_text: str, result: AuditResult) -> str:
    """``report_text`` (a filter report, Markdown) with ``result`` as its last section, under
    :data:`AUDIT_HEADING` (a pure function). A report that already ends with such a section has it
    replaced, so appending again gives the same text."""
    text = report_text
    at = text.find(f"\n{AUDIT_HEADING}\n")
    if text.startswith(f"{AUDIT_HEADING}\n"):
        at = 0
    if at >= 0:
        text = text[:at]
    section = result.to_markdown(title=AUDIT_HEADING[3:], level=2)
    return (text.rstrip() + "\n\n" if text.strip() else "") + section


__all__ = [
    "AUDIT_HEADING", "AuditConfig", "ranked_values", "AuditError", "AuditResult", "BASE_BEHAVIOURS", "COMMAND_SCALES", "CALIBRATED_OPTIONS",
    "Calibration", "FALL_ACTION", "TRACKING_WEIGHTS", "calibrate_tracking_weight", "tracking_weight_options",
    "Score", "SpeedVerdict", "append_audit", "audit_files", "audit_reward", "behaviour_names", "judge", "judge_speed",
    "plot_audit", "resolve_behaviours", "reward_reference", "score_rollouts", "train_config", "write_audit_dir",
    "write_audit_files",
]
