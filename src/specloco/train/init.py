"""Starting a PPO run from another run's policy (``specloco train --init RUN_DIR``).

A policy fits an env when the env gives it the observations it was trained on and reads its actions
the same way: the *policy interface* of the env config (setting, i.e. the observation layout with or
without the gait mode; control and physics steps; action scale; observation history; sensor set; gait
thresholds). Commands, curriculum, noise, pushes, randomisation and termination may differ: those are
what fine-tuning is for. The interface is compared key by key, and a policy file bundled with the
package records its hash (:func:`interface_hash`).
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from specloco.train.checkpoints import load_checkpoint_params
from specloco.train.config import TrainConfig, TrainConfigError
from specloco.train.policy import load_policy_params, read_policy_meta
from specloco.train.rundir import CHECKPOINT_PARAMS, is_checkpoint, list_checkpoints

INTERFACE_KEYS = ("setting", "ctrl_dt", "sim_dt", "action_scale", "history", "sensors", "gait")
"""The env-config keys a policy depends on."""


def policy_interface(env_config: Mapping[str, Any]) -> dict[str, Any]:
    """The policy-interface part of an env config (a ``config_dict`` of the env), as plain JSON values
    (so a config read back from a file compares equal to the live one)."""
    return json.loads(json.dumps({k: env_config.get(k) for k in INTERFACE_KEYS}))


def interface_hash(env_config: Mapping[str, Any]) -> str:
    """SHA-256 of the policy interface, as canonical JSON."""
    text = json.dumps(policy_interface(env_config), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


def check_interface(given: Mapping[str, Any] | None, env_config: Mapping[str, Any], where: str) -> None:
    """Raise :class:`TrainConfigError` naming every interface key where ``given`` (the env config a policy
    was made for) differs from ``env_config`` (the env it is to run in)."""
    if not isinstance(given, Mapping):
        raise TrainConfigError(f"{where}: the policy records no env config, so its observation layout is unknown")
    a, b = policy_interface(given), policy_interface(env_config)
    diff = [f"{k}: {a[k]!r} (policy) vs {b[k]!r} (this run)" for k in INTERFACE_KEYS if a[k] != b[k]]
    if diff:
        raise TrainConfigError(f"{where} was made for another env: " + "; ".join(diff)
                               + ". Start from a policy of this setting and env config.")


def load_init_params(ref: str | Path, cfg: TrainConfig, env_config: Mapping[str, Any]):
    """(normalizer, policy, value | None) of the run, checkpoint or policy file ``ref``, checked against
    this run's network sizes and env.

    The value network comes along when ``ref`` is a checkpoint with one of this run's sizes; a policy
    file holds none (None: the run starts a fresh one).

    Raises:
      TrainConfigError: another network or another env interface. RunDirError: nothing loadable.
    """
    where = f"--init {ref}"
    meta = read_policy_meta(ref)
    if tuple(meta.policy_hidden_layer_sizes) != tuple(cfg.policy_hidden_layer_sizes):
        raise TrainConfigError(f"{where}: its policy network has layers {list(meta.policy_hidden_layer_sizes)}, this run's "
                               f"{list(cfg.policy_hidden_layer_sizes)}; pass --set policy_hidden_layer_sizes=... to match")
    if meta.normalize_observations != cfg.normalize_observations:
        raise TrainConfigError(f"{where}: normalize_observations is {meta.normalize_observations} there and "
                               f"{cfg.normalize_observations} here")
    check_interface(meta.env_config, env_config, where)
    p = Path(ref)
    ckpt = p / CHECKPOINT_PARAMS if is_checkpoint(p) else None
    if ckpt is None and p.is_dir():
        found = list_checkpoints(p)
        ckpt = found[-1].params_path if found else None
    if ckpt is not None:
        norm, policy, value = load_checkpoint_params(ckpt)
        net = meta.raw.get("network", {})
        if tuple(net.get("value_hidden_layer_sizes", ())) != tuple(cfg.value_hidden_layer_sizes):
            value = None
        return norm, policy, value
    _, (norm, policy) = load_policy_params(ref)
    return norm, policy, None


def with_action_std(norm, policy, cfg: TrainConfig, observation_size: int, action_size: int, std: float):
    """``policy`` with its exploration std set to ``std`` at the normaliser's mean observation.

    The policy head's second half parametrises brax's tanh-normal scale, ``(softplus(raw) + min_std) ·
    var_scale`` per action; the last layer's bias of each scale output is shifted by the raw value
    ``std`` needs minus the raw value the policy gives at the mean observation (where the normalised
    input is zero). A distilled policy, whose std was fitted to one constant, then has ``std``
    everywhere; the means of the actions are untouched.

    Args:
      norm, policy: the normaliser state and policy parameters (brax's, as :func:`load_init_params`).
      cfg: the run's config (its network sizes).
      observation_size, action_size: the env's.
      std: the std to set, > 0.

    Returns:
      The policy parameters with the shifted bias.

    Raises:
      TrainConfigError: ``std`` not above the distribution's minimum std, or a policy head that is
        not brax's tanh-normal one.
    """
    import jax.numpy as jnp
    import numpy as np
    from brax.training import distribution

    from specloco.train.networks import network_factory

    net = network_factory(cfg)(observation_size, action_size)
    dist = net.parametric_action_distribution
    if not isinstance(dist, distribution.NormalTanhDistribution):
        raise TrainConfigError(f"init_action_std needs brax's tanh-normal policy head, not {type(dist).__name__}")
    min_std, var_scale = float(dist._min_std), float(dist._var_scale)
    if not std / var_scale > min_std:
        raise TrainConfigError(f"training config init_action_std={std!r}: must exceed the policy's minimum std "
                               f"{min_std * var_scale:g}")
    logits = net.policy_network.apply(norm, policy, jnp.asarray(norm.mean)[None])
    raw = np.asarray(jnp.split(logits, 2, axis=-1)[1][0], np.float64)
    target = np.log(np.expm1(std / var_scale - min_std))  # softplus⁻¹
    layers = policy["params"]
    last = max(layers, key=lambda name: int(name.rsplit("_", 1)[-1]))
    bias = np.array(layers[last]["bias"], np.float64)
    bias[action_size:] += target - raw
    shifted = {**layers, last: {**layers[last], "bias": jnp.asarray(bias, jnp.asarray(layers[last]["bias"]).dtype)}}
    return {**policy, "params": shifted}
