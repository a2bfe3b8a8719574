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
