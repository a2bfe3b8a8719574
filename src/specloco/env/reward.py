"""The reward interface the joystick env calls once per control step.

The env owns this interface; reward sources (:mod:`specloco.rewards`) implement it structurally and
the env is given one (``BarkourJoystick(config, reward)``; None means no reward term, see
:class:`ZeroReward`). A reward source is any object with

* ``name: str`` and ``metric_names: tuple[str, ...]`` (the keys of the metrics it returns, e.g.
  ``"reward/tracking_lin_vel"`` or ``"stl/<spec>"``);
* ``init(signals) -> reward_state``: the reward's state at episode start (any pytree of fixed shape),
  given the signals of the episode's first state;
* ``__call__(reward_state, signals, info) -> (new_reward_state, reward, metrics)``: one step, with
  ``reward`` a float32 scalar and ``metrics`` a dict ``name -> float32 scalar`` holding exactly
  ``metric_names``.

It is called per env (unbatched); Brax vmaps the env. ``signals`` is the step's dict of the
catalogued signals (:mod:`specloco.catalog`; name -> array of the signal's shape). ``info`` is a dict
with:

``command`` (3,) commanded (vx, vy, wz); ``gait_mode`` () int32 (0 walking_trot, 1 trot, 2 bound);
``step`` () int32, 1-based index of this transition in the episode; ``done`` () float32, 1 when this
step terminated the episode (fall, joint limit, low torso, non-finite state; not the time limit);
``first`` () float32, 1 on an episode's first transition; ``action`` / ``last_action`` (12,)
normalised actions of this and the previous step; ``dt`` (python float) control period in seconds;
``setting`` (python str) ``"gait_aware"`` or ``"gait_agnostic"``.

The env keeps the reward state in ``state.info["reward_state"]``, re-initialises it at every episode
start (also under Brax's AutoResetWrapper) and writes the metrics into ``state.metrics``.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import jax
import jax.numpy as jnp

from specloco.env import EnvError


class RewardSourceError(EnvError):
    """An object given to the env as its reward lacks the reward-source interface."""


@runtime_checkable
class RewardSource(Protocol):
    name: str
    metric_names: tuple[str, ...]

    def init(self, signals: dict[str, jax.Array]) -> Any: ...

    def __call__(
        self, state: Any, signals: dict[str, jax.Array], info: dict[str, Any]
    ) -> tuple[Any, jax.Array, dict[str, jax.Array]]: ...


class ZeroReward:
    """Reward 0 with no state and no metrics (for physics/signal benchmarks and scripted rollouts)."""

    name = "zero"
    metric_names: tuple[str, ...] = ()

    def init(self, signals):
        return ()

    def __call__(self, state, signals, info):
        return state, jnp.zeros((), jnp.float32), {}


def check_reward_source(obj: Any) -> None:
    """Raise :class:`RewardSourceError` unless ``obj`` has the reward-source attributes."""
    missing = [a for a in ("name", "metric_names", "init", "__call__") if not hasattr(obj, a)]
    if missing:
        raise RewardSourceError(f"reward source {obj!r} lacks {', '.join(missing)}")
    if not isinstance(obj.metric_names, tuple) or not all(isinstance(n, str) for n in obj.metric_names):
        raise RewardSourceError(
            f"reward source {obj.name!r}: metric_names must be a tuple of str, got {obj.metric_names!r}")
