"""Controllers as actors of the rollout engine, with a display name and provenance.

An :class:`Actor` is what collection (:mod:`specloco.data.collect`) and evaluation
(:mod:`specloco.eval.rollout`) drive through :mod:`specloco.env.rollout`: batched, pure JAX, its
parameters passed as jit arguments. Two kinds are built here, the scripted gait controller
(:func:`scripted_actor`, acting on the simulator state) and a trained policy (:func:`policy_actor`,
acting on observations); :mod:`specloco.experts.oracle` switches between them by regime, and
:func:`specloco.experts.reference.resolve_actor` builds any of them from a text reference.
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from specloco._io import sha256_file
from specloco.errors import SpeclocoError
from specloco.experts import scripted
from specloco.experts.errors import ExpertError
from specloco.train import load_policy
from specloco.train.rundir import read_train_section
from specloco.vocab import REGIME_THRESHOLDS, normalize_setting

SCRIPTED_NAME = "Scripted expert"
"""Display name of the scripted expert."""


@dataclasses.dataclass(frozen=True, eq=False)
class Actor:
    """A controller the rollout engine can drive (batched over rollouts, pure JAX), with a display
    name and provenance.

    Attributes:
      name: display name (the method's block in the tables).
      kind: ``scripted`` | ``policy`` | ``oracle``.
      init: ``(consts, keys [R, 2], commands [R, 3], state) -> carry`` (any pytree).
      act: ``(consts, carry, state, key) -> (carry, actions [R, 12])``; ``state`` is the batched env
        state (``state.obs`` [R, obs], ``state.pipeline_state.qpos`` [R, 19], ...).
      consts: pytree of arrays passed to ``init``/``act`` as jit arguments (e.g. policy parameters).
      signature: hashable description of the code of ``init``/``act``: actors with equal signatures
        share a compiled rollout (their consts may differ).
      meta: provenance recorded in ``metrics.json``.
      horizon: robustness horizon H the controller was trained with, if any.
      setting: the observation layout it needs (``ga``/``mg``), None if any.
      for_speed: optional ``cmd_vx -> Actor``: the controller to run at a commanded speed (the oracle
        picks its regime's expert this way, on the host, when a rollout's command is fixed).
    """

    name: str
    kind: str
    init: Callable[..., Any]
    act: Callable[..., Any]
    consts: Any = None
    signature: Any = None
    meta: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    horizon: int | None = None
    setting: str | None = None
    for_speed: Callable[[float], Actor] | None = None

    def resolve(self, cmd_vx: float) -> Actor:
        """The actor that runs at ``cmd_vx`` (itself unless ``for_speed`` picks another)."""
        return self if self.for_speed is None else self.for_speed(cmd_vx).resolve(cmd_vx)


def scripted_actor(name: str = SCRIPTED_NAME, gait: str | None = None,
                   expert: scripted.ScriptedExpert | None = None) -> Actor:
    """The scripted gait controller (:class:`specloco.experts.scripted.ScriptedExpert`), acting on the
    simulator state (qpos, qvel, ``info["command"]``), not on observations.

    Args:
      name: display name.
      gait: force one gait; None picks it from |vx_cmd| (0.7 / 1.7 m/s).
      expert: a ScriptedExpert to use instead of the bundled parameter table (``gait`` is then its own).

    Raises:
      ExpertError: an unknown gait.
    """
    ex = expert if expert is not None else scripted.ScriptedExpert(gait=gait)
    # no bundled table means the default parameters (and no hash)
    sha = sha256_file(scripted.PARAMS_PATH) if expert is None and scripted.PARAMS_PATH.is_file() else None
    # The bundled table is baked into the trace: instances of it (same gait) share a compile.
    signature = ("scripted", ex.gait, ex if expert is not None else sha)

    def init(consts, keys, commands, state):
        return jax.vmap(ex.init)(keys, commands)

    def act(consts, carry, state, key):
        d = state.pipeline_state
        return jax.vmap(ex.act)(carry, d.qpos, d.qvel, state.info["command"])

    return Actor(name=name, kind="scripted", init=init, act=act, consts=None, signature=signature,
                 meta={"expert": "scripted",
                       "gait": ex.gait or "from |vx_cmd| ({:g} / {:g} m/s)".format(*REGIME_THRESHOLDS),
                       "params_sha256": sha})


def hoist_constants(fn: Callable, *example_args) -> tuple[Callable, list]:
    """Turn the arrays a function closes over into explicit arguments.

    ``fn(*args)`` is traced once; the returned ``apply(consts, *args)`` evaluates the traced program
    with ``consts`` (the closed-over arrays, e.g. network weights) as inputs, so jitting ``apply``
    compiles a program that does not depend on the weights' values.

    Returns:
      (apply, consts) plus, as ``apply.signature``, a hash of the traced program (equal for functions
      of the same structure).
    """
    closed = jax.make_jaxpr(fn)(*example_args)
    jaxpr, consts = closed.jaxpr, list(closed.consts)
    out_tree = jax.tree_util.tree_structure(jax.eval_shape(fn, *example_args))

    def apply(consts, *args):
        flat = jax.tree_util.tree_leaves(args)
        out = jax.core.eval_jaxpr(jaxpr, consts, *flat)
        return jax.tree_util.tree_unflatten(out_tree, out)

    text = str(jaxpr) + "|" + ",".join(f"{np.shape(c)}:{np.asarray(c).dtype}" for c in consts)
    apply.signature = hashlib.sha256(text.encode()).hexdigest()  # type: ignore[attr-defined]
    return apply, consts


def policy_actor(run_dir: str | os.PathLike, *, obs_size: int, rollouts: int, stochastic: bool = False,
                 name: str | None = None) -> Actor:
    """A trained policy loaded with :func:`specloco.train.load_policy`, acting on observations.

    Args:
      run_dir: the training run directory.
      obs_size: the env's observation size (to trace the policy on a batch of the right shape).
      rollouts: R, the batch the policy is applied to.
      stochastic: sample actions from the policy's distribution (with the engine's step key).
      name: display name (default: the run directory's name).

    Raises:
      ExpertError: no such directory, a policy that cannot be loaded, or one that does not accept
        observations of this size (trained for the other setting).
    """
    rd = Path(run_dir)
    if not rd.is_dir():
        raise ExpertError(f"policy {run_dir}: not a directory (expected a training run directory)")
    try:
        fn = load_policy(rd, deterministic=not stochastic)
    except SpeclocoError:
        raise
    except Exception as err:  # noqa: BLE001 - a damaged file raises whatever flax or msgpack raise
        raise ExpertError(f"policy {run_dir}: cannot load the policy: {err}") from err
    obs = jnp.zeros((rollouts, obs_size), jnp.float32)
    try:
        if stochastic:
            apply, consts = hoist_constants(lambda o, k: fn(o, k), obs, jax.random.PRNGKey(0))
        else:
            apply, consts = hoist_constants(lambda o: fn(o), obs)
    except Exception as err:  # noqa: BLE001 - wrong observation size, policy of another setting, ...
        raise ExpertError(f"policy {run_dir}: the policy does not accept observations of shape "
                          f"({rollouts}, {obs_size}) (trained for another setting?): {err}") from err

    def init(consts, keys, commands, state):
        return jnp.zeros((commands.shape[0],), jnp.float32)

    if stochastic:
        def act(consts, carry, state, key):
            return carry, jnp.asarray(apply(consts, state.obs, key), jnp.float32).reshape(state.obs.shape[0], -1)
    else:
        def act(consts, carry, state, key):
            return carry, jnp.asarray(apply(consts, state.obs), jnp.float32).reshape(state.obs.shape[0], -1)

    train_cfg = read_train_section(rd)
    meta = fn.meta
    horizon = train_cfg.get("horizon")
    setting = meta.setting or train_cfg.get("setting")
    setting = normalize_setting(setting, default=None) if setting else None
    reward = meta.reward or train_cfg.get("reward")
    return Actor(name=name or rd.name, kind="policy", init=init, act=act, consts=consts,
                 signature=("policy", apply.signature, stochastic), setting=setting,
                 horizon=int(horizon) if isinstance(horizon, (int, float)) and not isinstance(horizon, bool) else None,
                 meta={"policy": str(rd.resolve()), "deterministic": not stochastic,
                       **({"reward": str(reward)} if reward is not None else {}), "policy_step": int(meta.step)})
