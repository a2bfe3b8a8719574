"""Deterministic inference from a trained run: ``load_policy(run_dir) -> fn(obs) -> action``.

The network is rebuilt from the meta stored with the parameters (observation and action sizes,
layer widths, whether observations are normalised), so nothing but the file is needed::

    act = jax.jit(load_policy("runs/demo"))
    action = act(state.obs)          # (obs_size,) -> (12,), or (K, obs_size) -> (K, 12)

The action is the mode of brax's tanh-normal policy (tanh of the mean), in [-1, 1].
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import jax
import jax.numpy as jnp

from specloco.train.checkpoints import load_checkpoint_params, read_policy_file
from specloco.train.config import RunDirError, TrainError
from specloco.train.rundir import CHECKPOINT_META, POLICY_FILE, Checkpoint, is_checkpoint, policy_path, read_json


@dataclass(frozen=True)
class PolicyMeta:
    """What a policy expects and where it came from.

    Attributes:
      observation_size: length of the observation vector.
      action_size: length of the action vector.
      policy_hidden_layer_sizes: MLP widths.
      normalize_observations: whether a running normaliser is applied first.
      step: global env step the parameters were taken at.
      setting: ``mg`` or ``ga``.
      reward: the reward reference the run trained with.
      env_config: the env config of the run (plain dict), or None.
      raw: the whole stored meta.
    """

    observation_size: int
    action_size: int
    policy_hidden_layer_sizes: tuple[int, ...]
    normalize_observations: bool
    step: int
    setting: str | None
    reward: str | None
    env_config: dict[str, Any] | None
    raw: dict[str, Any]


def network_meta(observation_size: int, action_size: int, policy_hidden_layer_sizes, value_hidden_layer_sizes,
                 normalize_observations: bool) -> dict[str, Any]:
    """The network description stored with checkpoints and the policy file."""
    return {
        "observation_size": int(observation_size), "action_size": int(action_size),
        "policy_hidden_layer_sizes": [int(w) for w in policy_hidden_layer_sizes],
        "value_hidden_layer_sizes": [int(w) for w in value_hidden_layer_sizes],
        "normalize_observations": bool(normalize_observations), "activation": "swish",
        "distribution": "tanh_normal",
    }


def _meta(raw: dict[str, Any], where: Path) -> PolicyMeta:
    net = raw.get("network")
    if not isinstance(net, dict):
        raise RunDirError(f"{where}: no network description in the policy meta")
    try:
        return PolicyMeta(
            observation_size=int(net["observation_size"]), action_size=int(net["action_size"]),
            policy_hidden_layer_sizes=tuple(int(w) for w in net["policy_hidden_layer_sizes"]),
            normalize_observations=bool(net["normalize_observations"]), step=int(raw.get("step", 0)),
            setting=raw.get("setting"), reward=raw.get("reward"), env_config=raw.get("env_config"), raw=raw,
        )
    except (KeyError, TypeError, ValueError) as err:
        raise RunDirError(f"{where}: malformed network description ({err})") from None


def _networks(meta: PolicyMeta):
    from brax.training.acme import running_statistics
    from brax.training.agents.ppo import networks as ppo_networks
    from brax.training import types

    normalize = running_statistics.normalize if meta.normalize_observations else types.identity_observation_preprocessor
    return ppo_networks.make_ppo_networks(
        meta.observation_size, meta.action_size, preprocess_observations_fn=normalize,
        policy_hidden_layer_sizes=meta.policy_hidden_layer_sizes, value_hidden_layer_sizes=(1,),
    )


def _templates(meta: PolicyMeta, net) -> tuple[Any, Any]:
    from brax.training.acme import running_statistics, specs

    norm = running_statistics.init_state(specs.Array((meta.observation_size,), jnp.dtype("float32")))
    policy = net.policy_network.init(jax.random.PRNGKey(0))
    return norm, policy


def _resolve(path: str | Path) -> tuple[str, Path]:
    p = Path(path)
    if p.is_file():
        return "file", p
    if policy_path(p).is_file():
        return "file", policy_path(p)
    if is_checkpoint(p):
        return "checkpoint", p
    if not p.exists():
        raise RunDirError(f"no policy at {p}: the path does not exist")
    raise RunDirError(f"no policy at {p}: expected a run directory with {POLICY_FILE}, a {POLICY_FILE} file "
                      f"or a checkpoint folder (checkpoints/<step>/ with meta.json and params/)")


def load_policy_params(path: str | Path) -> tuple[PolicyMeta, tuple[Any, Any]]:
    """(meta, (normalizer, policy params)) from a run dir, a policy file or a checkpoint folder."""
    from flax import serialization

    kind, p = _resolve(path)
    if kind == "file":
        raw_meta, state = read_policy_file(p)
        meta = _meta(raw_meta, p)
        net = _networks(meta)
        templates = _templates(meta, net)
        try:
            params = serialization.from_state_dict(templates, state)
        except (KeyError, ValueError, TypeError) as err:
            raise RunDirError(f"{p}: parameters do not match the stored network ({err})") from None
        _check_shapes(templates, params, p)
    else:
        raw_meta = read_json(p / CHECKPOINT_META)
        meta = _meta(raw_meta, p)
        full = load_checkpoint_params(Checkpoint(p, meta.step, raw_meta))
        params = (full[0], full[1])
    return meta, params


def _check_shapes(template: Any, params: Any, where: Path) -> None:
    ts = [jnp.shape(x) for x in jax.tree_util.tree_leaves(template)]
    ps = [jnp.shape(x) for x in jax.tree_util.tree_leaves(params)]
    if ts != ps:
        raise RunDirError(f"{where}: parameter shapes {ps} do not match the stored network {ts}")


def read_policy_meta(path: str | Path) -> PolicyMeta:
    """Only the meta of a policy (run dir, policy file or checkpoint folder)."""
    kind, p = _resolve(path)
    if kind == "file":
        return _meta(read_policy_file(p)[0], p)
    return _meta(read_json(p / CHECKPOINT_META), p)


def load_policy(path: str | Path, deterministic: bool = True) -> Callable[..., jax.Array]:
    """The policy of a run as a pure function (wrap it in ``jax.jit``).

    Args:
      path: a run directory (its ``policy.msgpack``: the latest parameters), a ``policy.msgpack`` file,
        or a checkpoint folder ``RUN_DIR/checkpoints/<step>/``.
      deterministic: True (default): ``fn(obs) -> action``, the mode of brax's tanh-normal policy
        (tanh of the mean). False: ``fn(obs, key) -> action``, a sample (what brax's default
        inference, and so the paper's evaluators, used).

    Returns:
      ``fn`` mapping (..., observation_size) float32 observations to (..., action_size) actions in
      [-1, 1]. It carries ``fn.meta`` (:class:`PolicyMeta`).

    Raises:
      RunDirError: nothing loadable at ``path`` or parameters that do not fit the stored network.
    """
    from specloco.train import compat

    compat.install()
    meta, params = load_policy_params(path)
    from brax.training.agents.ppo import networks as ppo_networks

    net = _networks(meta)
    params = jax.tree_util.tree_map(jnp.asarray, params)
    inference = ppo_networks.make_inference_fn(net)(params, deterministic=deterministic)

    def check(obs):
        obs = jnp.asarray(obs, jnp.float32)
        if obs.shape[-1] != meta.observation_size:
            raise TrainError(f"policy expects observations of size {meta.observation_size}, got shape {obs.shape}")
        return obs

    if deterministic:
        key0 = jax.random.PRNGKey(0)  # unused by the deterministic policy

        def policy(obs: jax.Array) -> jax.Array:
            return inference(check(obs), key0)[0]
    else:
        def policy(obs: jax.Array, key: jax.Array) -> jax.Array:
            return inference(check(obs), key)[0]

    policy.meta = meta  # type: ignore[attr-defined]
    return policy
