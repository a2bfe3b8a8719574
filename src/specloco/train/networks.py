"""The PPO networks of a run (brax's ``make_ppo_networks`` with the config's widths) and their initial
parameters."""

from __future__ import annotations

import functools

from specloco.train.checkpoints import to_device
from specloco.train.config import TrainConfig


def network_factory(cfg: TrainConfig):
    from brax.training.agents.ppo import networks as ppo_networks

    return functools.partial(ppo_networks.make_ppo_networks,
                             policy_hidden_layer_sizes=tuple(cfg.policy_hidden_layer_sizes),
                             value_hidden_layer_sizes=tuple(cfg.value_hidden_layer_sizes))


def initial_params(cfg: TrainConfig, observation_size: int, action_size: int, seed: int):
    """Fresh (normalizer, policy, value) parameters, as brax's ``ppo.train`` would make them for ``seed``."""
    import jax
    import jax.numpy as jnp
    from brax.training.acme import running_statistics, specs

    net = network_factory(cfg)(observation_size, action_size)
    global_key, _ = jax.random.split(jax.random.PRNGKey(seed))
    key_policy, key_value = jax.random.split(global_key)
    norm = running_statistics.init_state(specs.Array((observation_size,), jnp.dtype("float32")))
    return to_device((norm, net.policy_network.init(key_policy), net.value_network.init(key_value)))


__all__ = ["initial_params", "network_factory"]
