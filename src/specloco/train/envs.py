"""The env a run trains on: the reward source, the Barkour joystick env and its evaluation twin for a
:class:`~specloco.train.config.TrainConfig` (:func:`make_env`), and the warnings about a reward's fit."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Callable

from specloco import vocab
from specloco.train.config import TrainConfig, resolved_stage_steps


@dataclass
class EnvBundle:
    """What :func:`run_ppo` trains on.

    Attributes:
      env: the (unwrapped, unbatched) training env.
      eval_env: env for evaluation episodes (None: ``env``).
      randomization_fn: brax-style ``fn(sys, rng) -> (sys_v, in_axes)`` or None (no DR).
      total_steps_offset: per-env step count each env starts at (curriculum continuation; 0 = none).
      env_config: the env config as a plain dict (recorded in config.yaml), or None.
      reward_name: the reward source's name.
      metric_names: the reward source's metric names.
    """

    env: Any
    eval_env: Any = None
    randomization_fn: Callable | None = None
    total_steps_offset: int = 0
    env_config: dict[str, Any] | None = None
    reward_name: str = ""
    metric_names: tuple[str, ...] = ()


def build_reward(cfg: TrainConfig):
    """The reward source named by ``cfg.reward`` (typed errors for broken references, before any JAX)."""
    from specloco.rewards.registry import make_reward

    return make_reward(cfg.reward, cfg.setting, horizon=cfg.horizon,
                       overrides=cfg.reward_overrides)


def reward_record(cfg: TrainConfig, reward=None) -> dict[str, Any]:
    """What ``config.yaml`` and ``--dry-run`` say of the reward: its reference and resolved config.

    ``reward``: the reward object in use when it was not built from ``cfg`` (its own ``config``).
    """
    from specloco.rewards.registry import config_dict, reward_config

    if reward is None:
        config = reward_config(cfg.reward, cfg.reward_overrides, horizon=cfg.horizon)
        if cfg.reward.startswith("stl:"):
            reward = build_reward(cfg)
    else:
        config = getattr(reward, "config", None)
    record = {"ref": cfg.reward, "config": config_dict(config) if dataclasses.is_dataclass(config) else None}
    if hasattr(reward, "describe"):  # an STL reward: the horizon, scales and per-regime values it uses
        record["horizon"] = reward.horizon
        record["specs"] = reward.describe()
    return record


def used_horizon(cfg: TrainConfig, reward=None) -> int:
    """The robustness horizon H of a run: its STL reward's (which resolved it from ``cfg.horizon`` and
    the spec set), else :func:`specloco.stl.resolved_horizon` of ``cfg.horizon`` (no spec set)."""
    from specloco.stl import resolved_horizon

    h = getattr(reward, "horizon", None)
    return int(h) if h is not None else resolved_horizon(cfg.horizon)


def window_warning(reward, window: int) -> str | None:
    """A warning when an STL spec set's window statistics were fitted with another W than training uses."""
    from specloco.catalog import SIGNALS
    from specloco.rewards.stl import STLReward

    if not isinstance(reward, STLReward):
        return None
    fitted = (reward.spec_set.metadata.get("fit") or {}).get("signal_window")
    uses = sorted({n for c in reward.compiled for n in c.signals if n in SIGNALS and SIGNALS[n].kind == "window"})
    if fitted is None or int(fitted) == int(window) or not uses:
        return None
    return (f"spec set {reward.spec_set.name!r} was fitted on window statistics over W = {fitted} steps "
            f"({', '.join(uses)}), but training computes them over W = {window}: their thresholds may not "
            f"hold; collect the expert data with --signal-window {window} and fit again")


def survival_warning(cfg: TrainConfig, reward) -> str | None:
    """A warning when the STL reward lets PPO gain by falling (see :func:`~specloco.rewards.stl.survival_margin`)."""
    from specloco.rewards.stl import STLReward, survival_margin

    if not isinstance(reward, STLReward):
        return None
    worst, _ = reward.step_bounds()
    margin = survival_margin(worst, reward.config.termination_penalty, cfg.discounting)
    if margin >= 0:
        return None
    return (f"termination_penalty {reward.config.termination_penalty:g} is below the worst discounted value of staying "
            f"alive ({-worst:g} / (1 - {cfg.discounting:g}) = {-worst / (1 - cfg.discounting):.3g}): the policy can gain "
            "by falling; raise it with --reward-set termination_penalty=...")


def env_config(cfg: TrainConfig, reward=None):
    """The env config of ``cfg`` before the curriculum is placed: the setting's defaults with
    ``env_overrides``, domain randomisation and the signal window applied (``reward``: the run's reward,
    built from ``cfg`` when None, whose horizon a ``tied`` window follows).

    Raises:
      EnvConfigError: a bad override (its key and value named).
    """
    from specloco.env.config import default_config, override_config

    env_cfg = default_config(cfg.setting)
    if cfg.env_overrides:
        env_cfg = override_config(env_cfg, dict(cfg.env_overrides))
    if not cfg.domain_randomization:
        env_cfg = dataclasses.replace(env_cfg, dr=dataclasses.replace(env_cfg.dr, enabled=False))
    if cfg.signal_window != "fixed":
        if reward is None:
            reward = build_reward(cfg)
        env_cfg = dataclasses.replace(env_cfg, window=vocab.resolve_signal_window(cfg.signal_window,
                                                                                  used_horizon(cfg, reward)))
    return env_cfg


def make_env(cfg: TrainConfig, step_offset: int = 0, reward=None) -> EnvBundle:
    """The Barkour joystick env for ``cfg``, with the curriculum placed at global env step ``step_offset``.

    The env's curriculum counts per-env steps; brax spreads ``num_timesteps`` over ``num_envs``, so a
    stage of ``S`` env steps is ``S // num_envs`` per-env steps (at least 1).
    """
    from specloco.env.config import config_dict
    from specloco.env.joystick import BarkourJoystick
    from specloco.env.randomize import make_randomization_fn

    if reward is None:
        reward = build_reward(cfg)
    env_cfg = env_config(cfg, reward)
    cu = env_cfg.curriculum
    offset = 0
    eval_cfg = env_cfg
    if cu.enabled:
        # The stage follows from each env's total_steps alone; a resumed segment starts that counter
        # where the run stands (a reset-time constant), so the step program stays the same.
        per_env_stage = max(1, resolved_stage_steps(cfg, len(cu.vx_max_stages)) // cfg.num_envs)
        offset = int(step_offset) // cfg.num_envs
        env_cfg = dataclasses.replace(env_cfg, curriculum=dataclasses.replace(cu, steps_per_stage=per_env_stage))
        eval_cfg = dataclasses.replace(
            env_cfg, curriculum=dataclasses.replace(env_cfg.curriculum, enabled=False),
            command=dataclasses.replace(env_cfg.command, vx_max=float(cu.vx_max_stages[-1])))
    env = BarkourJoystick(env_cfg, reward, model_path=cfg.model_path)
    eval_env = BarkourJoystick(eval_cfg, reward, model_path=cfg.model_path) if eval_cfg is not env_cfg else None
    return EnvBundle(
        env=env, eval_env=eval_env, randomization_fn=make_randomization_fn(env_cfg), total_steps_offset=offset,
        env_config=config_dict(env_cfg), reward_name=getattr(reward, "name", type(reward).__name__),
        metric_names=tuple(reward.metric_names),
    )


__all__ = ["EnvBundle", "build_reward", "env_config", "make_env", "reward_record", "survival_warning", "used_horizon",
           "window_warning"]
