"""The one configuration object of a training run, its validation and its YAML form.

A :class:`TrainConfig` holds every setting of a PPO run (reward, setting, env overrides, PPO
hyper-parameters, budget, evaluation cadence). :mod:`specloco.train.presets` builds the ``smoke``
and ``paper`` configs; the run directory stores the resolved config as ``config.yaml`` so a run can be
resumed or reproduced from it alone.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from specloco import vocab
from specloco._overrides import coerce
from specloco.errors import SpeclocoError


class TrainError(SpeclocoError):
    """Base of the training area's user-facing errors."""


class TrainConfigError(TrainError):
    """A training config value is invalid (the message names the field and the value)."""


class RunDirError(TrainError):
    """A run directory is missing, incomplete, or does not match what was asked for."""


def normalize_setting(value: str) -> str:
    """:func:`specloco.vocab.normalize_setting` (``ga`` or ``mg``), raising :class:`TrainConfigError`."""
    try:
        return vocab.normalize_setting(value)
    except vocab.SettingError as err:
        raise TrainConfigError(str(err)) from None


@dataclass(frozen=True)
class TrainConfig:
    """Everything a PPO training run needs (defaults: the ``smoke`` preset's).

    Attributes:
      reward: reward reference: ``heuristic``, ``stl:<bundled spec set name or path>`` (a fitted spec
        set) or ``code:<path to reward .py>`` (checked in the sandbox before use).
      reward_overrides: dotted-key options of the reward's config, e.g. ``{"termination_penalty": 2.0,
        "weights.pattern": 0.5}`` (STL: :class:`~specloco.rewards.stl.STLRewardConfig`; heuristic:
        :class:`~specloco.rewards.heuristic.HeuristicConfig`). The resolved reward config is recorded
        in ``config.yaml`` under ``reward.config``.
      setting: ``mg`` (gait-aware: gait-mode one-hot in the observation, gait-gated pattern specs, a
        3-stage curriculum adding one gait regime per stage) or ``ga`` (gait-agnostic, with the
        8-stage forward-speed curriculum).
      preset: name of the preset this config started from (informational).
      num_timesteps: total env-step budget of the run (across resumes). Brax rounds it up to whole
        training epochs, so the realised count can be slightly higher.
      num_envs: parallel training envs (must divide ``batch_size * num_minibatches``).
      episode_length: time limit of an episode in control steps (0.02 s each).
      unroll_length: steps per env in one PPO rollout segment.
      batch_size: rollout segments per minibatch.
      num_minibatches: minibatches per PPO batch (one batch = batch_size · num_minibatches ·
        unroll_length env steps).
      num_updates_per_batch: passes over each batch.
      discounting: discount factor γ.
      learning_rate: Adam learning rate.
      entropy_cost: entropy bonus coefficient.
      normalize_observations: running mean/std observation normalisation (saved with the policy).
      reward_scaling: reward multiplier inside the PPO loss.
      clipping_epsilon: PPO ratio clip.
      gae_lambda: GAE λ.
      max_grad_norm: global gradient-norm clip (None: off).
      policy_hidden_layer_sizes: policy MLP widths.
      value_hidden_layer_sizes: value MLP widths.
      eval_every: env steps between evaluations; a checkpoint is written at every evaluation and at
        the end. The first evaluation runs at the segment's start.
      time_budget: wall-clock budget of one training call in seconds (compilation included; None: no
        limit). Once it is spent, training stops at the next evaluation (the end of the PPO epoch under
        way: one every ``eval_every`` env steps), writes that checkpoint and the policy, and the run's
        status is ``budget`` with the env steps reached; ``--resume`` continues it. A resumed segment
        gets the budget anew.
      num_eval_envs: envs of each evaluation (one episode each, run in parallel).
      deterministic_eval: evaluate with the policy's mean action instead of sampling.
      run_evals: run evaluation episodes (False: log the training episodes' metrics at each
        checkpoint instead; used by benchmarks).
      log_training_metrics: stream training-episode metrics to the progress bar after every PPO batch
        (else it moves at evaluations only). The stream is a host callback inside the training
        program, and JAX never stores programs with host callbacks in its persistent compilation
        cache, so it is off for ``smoke`` (where compiling dominates and a resume would otherwise
        recompile) and on for ``paper``.
      seed: PRNG seed (a resumed segment k uses ``seed + k``).
      horizon: robustness horizon H substituted into an STL spec set's symbolic windows (None: the
        spec set's own).
      signal_window: W of the window statistics (duty factor, flight share, sync errors): ``fixed``
        (the env's, 20 steps unless ``env_overrides`` sets ``window``), ``tied`` (H + 1, following the
        robustness horizon, as the paper's code did) or an integer N. Fitted thresholds hold for the W
        their expert data was collected with (``specloco collect --signal-window``); training warns
        when they differ.
      curriculum_stage_steps: env steps (all envs together) per curriculum stage when the env's
        curriculum is on; None: the budget split evenly over the stages (resolved when a run starts
        and kept on resume, so the curriculum follows training progress).
      domain_randomization: apply the env's friction / kp randomisation per env.
      env_overrides: dotted-key overrides of the env config, e.g. ``{"noise.obs": 0.001}``.
      model_path: MJCF to load instead of the bundled Barkour vB model.
      max_devices_per_host: cap on the local devices used (None: all).
      init: a run directory, checkpoint folder or policy file whose observation normaliser and policy
        (and value network, from a checkpoint of this run's value sizes) start the run instead of fresh
        parameters, e.g. a ``specloco distill`` run. Its network and env interface must match
        (:mod:`specloco.train.init`). None: fresh parameters.
      value_warmup_steps: with ``init`` and no value network to start from, env steps of the starting
        policy's rollouts that the fresh value network is regressed on before PPO
        (:mod:`specloco.train.value_fit`; not counted in ``num_timesteps``). 0: off.
      freeze_normalizer: with ``init``, keep its observation normaliser as it is: PPO does not update
        the running mean and std (brax's ``normalize_until_count=0``). The policy was fitted to those
        statistics, and PPO's rollouts, with their sampled actions, have others: updated, they move
        the policy before any gradient step does (docs/distillation.md). On in the fine-tuning settings
        (:data:`specloco.pipeline.config.FINE_TUNE_OVERRIDES`).
      init_action_std: with ``init``, the exploration std the run starts with: the starting policy's
        scale outputs are shifted so that its std at the mean observation is this
        (:func:`specloco.train.init.with_action_std`; the mean actions are untouched). None: the
        policy's own (the bundled distilled policy's is 0.2). PPO's sampled rollouts are what it
        improves, so a wide exploration moves the deterministic policy towards what is good under
        that noise (docs/distillation.md).
    """

    reward: str = "heuristic"
    reward_overrides: Mapping[str, Any] = field(default_factory=dict)
    setting: str = "mg"
    preset: str = "smoke"
    num_timesteps: int = 20_000
    num_envs: int = 32
    episode_length: int = 200
    unroll_length: int = 10
    batch_size: int = 32
    num_minibatches: int = 4
    num_updates_per_batch: int = 2
    discounting: float = 0.955
    learning_rate: float = 3e-4
    entropy_cost: float = 0.004
    normalize_observations: bool = True
    reward_scaling: float = 1.0
    clipping_epsilon: float = 0.3
    gae_lambda: float = 0.95
    max_grad_norm: float | None = None
    policy_hidden_layer_sizes: tuple[int, ...] = (128, 128, 128, 128)
    value_hidden_layer_sizes: tuple[int, ...] = (128, 128, 128)
    eval_every: int = 10_000
    time_budget: float | None = None
    num_eval_envs: int = 16
    deterministic_eval: bool = False
    run_evals: bool = True
    log_training_metrics: bool = False
    seed: int = 0
    horizon: int | None = None
    signal_window: str | int = "fixed"
    curriculum_stage_steps: int | None = None
    domain_randomization: bool = True
    env_overrides: Mapping[str, Any] = field(default_factory=dict)
    model_path: str | None = None
    max_devices_per_host: int | None = None
    init: str | None = None
    value_warmup_steps: int = 0
    freeze_normalizer: bool = False
    init_action_std: float | None = None

    @property
    def steps_per_batch(self) -> int:
        """Env steps consumed by one PPO batch (one brax "training step")."""
        return self.batch_size * self.num_minibatches * self.unroll_length

    def replace(self, **changes: Any) -> "TrainConfig":
        """A copy with ``changes`` applied and validated."""
        unknown = sorted(set(changes) - {f.name for f in dataclasses.fields(self)})
        if unknown:
            raise TrainConfigError(f"unknown training config field(s) {unknown}; valid: {', '.join(field_names())}")
        return from_dict({**to_dict(self), **changes})


def field_names() -> tuple[str, ...]:
    return tuple(f.name for f in dataclasses.fields(TrainConfig))


def _check(cond: bool, name: str, value: Any, need: str) -> None:
    if not cond:
        raise TrainConfigError(f"training config {name}={value!r}: {need}")


def validate(cfg: TrainConfig) -> None:
    """Raise :class:`TrainConfigError` for values that cannot work, naming the field."""
    normalize_setting(cfg.setting)
    ref = str(cfg.reward).strip()
    kind, sep, target = ref.partition(":")
    _check(ref == "heuristic" or (sep and kind in ("stl", "code") and target), "reward", cfg.reward,
           "use 'heuristic', 'stl:<spec set name or path>' or 'code:<reward.py>'")
    for name in ("num_timesteps", "num_envs", "episode_length", "unroll_length", "batch_size", "num_minibatches",
                 "num_updates_per_batch", "eval_every", "num_eval_envs"):
        v = getattr(cfg, name)
        _check(isinstance(v, int) and not isinstance(v, bool) and v >= 1, name, v, "must be an integer >= 1")
    _check((cfg.batch_size * cfg.num_minibatches) % cfg.num_envs == 0, "num_envs", cfg.num_envs,
           f"must divide batch_size * num_minibatches = {cfg.batch_size * cfg.num_minibatches}")
    _check(0.0 < cfg.discounting <= 1.0, "discounting", cfg.discounting, "must be in (0, 1]")
    _check(cfg.learning_rate > 0, "learning_rate", cfg.learning_rate, "must be > 0")
    _check(cfg.entropy_cost >= 0, "entropy_cost", cfg.entropy_cost, "must be >= 0")
    _check(cfg.clipping_epsilon > 0, "clipping_epsilon", cfg.clipping_epsilon, "must be > 0")
    _check(0.0 <= cfg.gae_lambda <= 1.0, "gae_lambda", cfg.gae_lambda, "must be in [0, 1]")
    _check(cfg.max_grad_norm is None or cfg.max_grad_norm > 0, "max_grad_norm", cfg.max_grad_norm, "must be > 0 or null")
    for name in ("policy_hidden_layer_sizes", "value_hidden_layer_sizes"):
        v = getattr(cfg, name)
        _check(isinstance(v, tuple) and len(v) >= 1 and all(isinstance(w, int) and w >= 1 for w in v), name, v,
               "must be a non-empty list of positive layer widths")
    _check(cfg.horizon is None or (isinstance(cfg.horizon, int) and cfg.horizon >= 1), "horizon", cfg.horizon,
           "must be an integer >= 1 or null")
    try:
        vocab.resolve_signal_window(cfg.signal_window, 0)
    except vocab.SettingError as err:
        raise TrainConfigError(f"training config signal_window={cfg.signal_window!r}: {err}") from None
    _check(cfg.signal_window == "fixed" or "window" not in cfg.env_overrides, "signal_window", cfg.signal_window,
           "conflicts with env_overrides' 'window'; set one of them")
    _check(cfg.time_budget is None or (isinstance(cfg.time_budget, (int, float)) and not isinstance(cfg.time_budget, bool)
                                       and math.isfinite(cfg.time_budget) and cfg.time_budget > 0),
           "time_budget", cfg.time_budget, "must be a number of seconds > 0 or null")
    _check(cfg.curriculum_stage_steps is None or cfg.curriculum_stage_steps >= 1, "curriculum_stage_steps",
           cfg.curriculum_stage_steps, "must be >= 1 or null")
    _check(isinstance(cfg.env_overrides, Mapping), "env_overrides", cfg.env_overrides, "must be a mapping")
    _check(isinstance(cfg.reward_overrides, Mapping), "reward_overrides", cfg.reward_overrides, "must be a mapping")
    _check(cfg.max_devices_per_host is None or cfg.max_devices_per_host >= 1, "max_devices_per_host",
           cfg.max_devices_per_host, "must be >= 1 or null")
    w = cfg.value_warmup_steps
    _check(isinstance(w, int) and not isinstance(w, bool) and w >= 0, "value_warmup_steps", w, "must be an integer >= 0")
    _check(w == 0 or cfg.init is not None, "value_warmup_steps", w,
           "fits the value network to the policy a run starts from: set init too (or 0)")
    _check(w == 0 or cfg.discounting < 1.0, "value_warmup_steps", w, "needs discounting < 1")
    _check(not cfg.freeze_normalizer or cfg.init is not None, "freeze_normalizer", cfg.freeze_normalizer,
           "keeps the observation statistics of the policy a run starts from: set init too (or false)")
    _check(not cfg.freeze_normalizer or cfg.normalize_observations, "freeze_normalizer", cfg.freeze_normalizer,
           "needs normalize_observations (there are no statistics to keep without it)")
    s = cfg.init_action_std
    _check(s is None or cfg.init is not None, "init_action_std", s,
           "sets the exploration of the policy a run starts from: set init too (or null)")
    _check(s is None or (math.isfinite(s) and s > 0), "init_action_std", s, "must be a number > 0 or null")


def resolved_stage_steps(cfg: TrainConfig, num_stages: int) -> int:
    """Env steps per curriculum stage: the config's, or the budget split evenly over ``num_stages``."""
    if cfg.curriculum_stage_steps is not None:
        return int(cfg.curriculum_stage_steps)
    return max(1, math.ceil(cfg.num_timesteps / max(1, num_stages)))


# ------------------------------------------------------------------------------------------------
# plain-dict / YAML form


def to_dict(cfg: TrainConfig) -> dict[str, Any]:
    """The config as plain YAML-ready values (tuples as lists)."""
    out: dict[str, Any] = {}
    for f in dataclasses.fields(cfg):
        v = getattr(cfg, f.name)
        if isinstance(v, tuple):
            v = list(v)
        elif isinstance(v, Mapping):
            v = {str(k): (list(x) if isinstance(x, tuple) else x) for k, x in v.items()}
        out[f.name] = v
    return out


def from_dict(raw: Mapping[str, Any], where: str = "training config") -> TrainConfig:
    """Build and validate a config from plain values; unknown keys and wrong types are errors."""
    if not isinstance(raw, Mapping):
        raise TrainConfigError(f"{where}: expected a mapping of fields, got {type(raw).__name__}")
    fields = {f.name: f for f in dataclasses.fields(TrainConfig)}
    unknown = sorted(set(raw) - set(fields))
    if unknown:
        raise TrainConfigError(f"{where}: unknown field(s) {unknown}; valid: {', '.join(fields)}")
    cfg = TrainConfig(**{name: _field(name, value, where) for name, value in raw.items()})
    validate(cfg)
    return cfg


_KINDS: dict[str, Any] = typing.get_type_hints(TrainConfig)


def _field(name: str, value: Any, where: str) -> Any:
    if name == "signal_window" and isinstance(value, str):
        value = vocab.parse_signal_window(value)
    return coerce(value, _KINDS[name], f"{where}: field {name!r}", error=TrainConfigError)
