"""Domain randomisation of the joystick env, Brax style: one friction and one kp per env.

``randomization_fn(sys, rng)`` returns a batched ``mjx.Model`` and its ``in_axes``, the form Brax's
``DomainRandomizationVmapWrapper`` and the rollout engine vmap over; the ranges come from
:class:`~specloco.env.config.DRConfig`.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, Any, Callable

import jax

from specloco.env.config import DRConfig, EnvConfig

if TYPE_CHECKING:  # annotations only: importing mjx is the env's job (specloco.versions.import_mjx_quietly)
    from mujoco import mjx


def randomization_fn(sys: mjx.Model, rng: jax.Array, config: DRConfig | None = None) -> tuple[mjx.Model, Any]:
    """Brax-style domain randomisation: one friction and one kp per env.

    Args:
      sys: the env's ``mjx.Model``.
      rng: (N, 2) keys, one per env (Brax's PPO passes ``num_envs // devices`` of them).
      config: ranges (default :class:`DRConfig`).

    Returns:
      (batched model, in_axes): ``geom_friction[:, 0]`` (all geoms, so the foot-floor contact) ~
      U[0.6, 1.4]; ``actuator_gainprm[:, 0] = 35 + U[-5, 5]`` and ``actuator_biasprm[:, 1] = -gain``.
    """
    cfg = config or DRConfig()

    @jax.vmap
    def one(key):
        k1, k2 = jax.random.split(key)
        friction = jax.random.uniform(k1, (), minval=cfg.friction[0], maxval=cfg.friction[1])
        geom_friction = sys.geom_friction.at[:, 0].set(friction)
        gain = sys.actuator_gainprm[:, 0] + jax.random.uniform(k2, (), minval=cfg.kp_delta[0], maxval=cfg.kp_delta[1])
        gainprm = sys.actuator_gainprm.at[:, 0].set(gain)
        biasprm = sys.actuator_biasprm.at[:, 1].set(-gain)
        return geom_friction, gainprm, biasprm

    friction, gainprm, biasprm = one(rng)
    in_axes = jax.tree_util.tree_map(lambda x: None, sys)
    in_axes = in_axes.tree_replace({"geom_friction": 0, "actuator_gainprm": 0, "actuator_biasprm": 0})
    sys_v = sys.tree_replace({"geom_friction": friction, "actuator_gainprm": gainprm, "actuator_biasprm": biasprm})
    return sys_v, in_axes


def make_randomization_fn(cfg: EnvConfig) -> Callable[..., tuple[mjx.Model, Any]] | None:
    """``randomization_fn`` bound to ``cfg.dr`` for ``ppo.train(randomization_fn=...)``; None if DR is off."""
    if not cfg.dr.enabled:
        return None
    return functools.partial(randomization_fn, config=cfg.dr)
