"""Fitting a fine-tuning run's value network to its starting policy before PPO (``value_warmup_steps``).

A run started from a policy (``--init``: the distilled policy, another run's policy file) gets a
*fresh* value network, since a policy file holds none. PPO's first advantages are then the
reward minus a random function: noise with the policy's full gradient behind it. Fine-tuning the
bundled distilled policy for 10⁵ steps that way left it worse under its own reward, whatever the
reward (measured with ``specloco audit --behaviours distilled,policy:RUN_DIR``: the fine-tuned
GPT-MG policy's value at 1.0 m/s −0.34 against the distilled start's +0.46), and slower.

So before PPO, :func:`fit_value` rolls the starting policy out in the training env (its reward,
commands, resampling, pushes and domain randomisation; stochastic actions, as PPO collects them),
computes each step's discounted return-to-go with the training discount, and regresses the value
network on it. The policy is not touched. Returns are taken over rollouts ``tail`` steps longer
than the states fitted (γ^tail ≤ 0.01), so the cut-off at the rollout's end hardly biases them; a
rollout that terminates contributes its terminating step (with the reward's termination penalty)
and nothing after it, as in PPO's targets.
"""

from __future__ import annotations

import dataclasses
import math
import time
from typing import Any

import numpy as np

from specloco.train.config import TrainConfig

TAIL_WEIGHT = 0.01
"""The rollouts run until the discount has fallen to this weight past the last state fitted."""


@dataclasses.dataclass(frozen=True)
class ValueFitReport:
    """What :func:`fit_value` did (recorded in ``run.json`` as ``value_warmup``).

    Attributes:
      env_steps: env steps rolled out (not counted in the run's ``num_timesteps``).
      samples: states regressed on (alive states at least ``tail`` steps before the rollout's end).
      tail: steps each rollout ran past its last fitted state.
      gradient_steps: Adam steps of the regression.
      return_mean, return_std: of the targets.
      loss_start, loss_end: mean squared error on all samples before and after the fit.
      explained_variance: 1 − loss_end / Var(targets).
      wall_s: seconds, compilation included.
    """

    env_steps: int
    samples: int
    tail: int
    gradient_steps: int
    return_mean: float
    return_std: float
    loss_start: float
    loss_end: float
    explained_variance: float
    wall_s: float

    def to_dict(self) -> dict[str, Any]:
        return {k: (round(v, 6) if isinstance(v, float) else v) for k, v in dataclasses.asdict(self).items()}

    def summary(self) -> str:
        return (f"value warm-up: {self.env_steps} env steps of the starting policy, {self.samples} states, "
                f"MSE {self.loss_start:.4g} -> {self.loss_end:.4g} (explained variance {self.explained_variance:.2f}), "
                f"{self.wall_s:.0f} s")


def tail_steps(discounting: float) -> int:
    """Steps after which the discount weight falls to :data:`TAIL_WEIGHT` (γ = 1: not defined)."""
    if not 0.0 < discounting < 1.0:
        raise ValueError(f"value warm-up needs a discount in (0, 1), got {discounting}")
    return int(math.ceil(math.log(TAIL_WEIGHT) / math.log(discounting)))


def returns_to_go(rewards: np.ndarray, alive: np.ndarray, discounting: float) -> np.ndarray:
    """G_t = alive_t · (r_t + γ G_{t+1}), G_T = 0, for time-major [T, B] arrays.

    ``alive[t]``: the rollout had not terminated before step t (so the terminating step's reward
    counts, and nothing after it)."""
    rewards = np.asarray(rewards, np.float64)
    alive = np.asarray(alive, np.float64)
    out = np.zeros_like(rewards)
    g = np.zeros(rewards.shape[1:])
    for t in range(rewards.shape[0] - 1, -1, -1):
        g = alive[t] * (rewards[t] + discounting * g)
        out[t] = g
    return out


def fit_value(cfg: TrainConfig, bundle, params, *, steps: int, seed: int, gradient_steps: int = 1000,
              minibatch: int = 512, learning_rate: float = 1e-3):
    """The value parameters regressed on the starting policy's returns, and a :class:`ValueFitReport`.

    Args:
      cfg: the run's config (discount, reward scaling, network sizes, DR).
      bundle: the run's :class:`~specloco.train.envs.EnvBundle` (its training env is rolled out).
      params: (normalizer, policy, value) the run starts from; the value is the fit's start.
      steps: env steps to roll out, at least (whole batches of ``cfg.num_envs`` rollouts).
      seed: of the rollouts and minibatches.
    """
    import jax
    import jax.numpy as jnp
    import optax

    from specloco.env import rollout as engine
    from specloco.train.networks import network_factory

    t0 = time.monotonic()
    norm, policy, value = params
    env = bundle.env
    net = network_factory(cfg)(env.observation_size, env.action_size)
    dist = net.parametric_action_distribution

    def act(consts, carry, state, key):
        n, p = consts
        logits = net.policy_network.apply(n, p, state.obs)
        return None, dist.sample(logits, key)

    actor = engine.Controller(lambda consts, keys, commands, state: None, act, consts=(norm, policy))
    tail = tail_steps(cfg.discounting)
    fitted = cfg.episode_length
    length = fitted + tail
    batch = cfg.num_envs
    batches = max(1, math.ceil(steps / (batch * length)))
    record = lambda s: {"obs": s.obs, "reward": s.reward}  # noqa: E731 - the next state's obs, the step's reward
    dr = bundle.randomization_fn is not None  # the run's own choice (make_env: DR on and supported)
    runner = engine.runner(env, actor, batch, min(50, length), dr=dr, record=record)
    key = jax.random.PRNGKey(seed)
    obs_all, ret_all = [], []
    for b in range(batches):
        k_reset, k_dr, k_act, key = jax.random.split(key, 4)
        carry = runner.init(actor.consts, jax.random.split(k_reset, batch), None,
                            jax.random.split(k_dr, batch) if dr else None)
        obs0 = np.asarray(carry.state.obs)
        chunk_keys = jax.random.split(k_act, -(-length // runner.chunk) * runner.chunk).reshape(-1, runner.chunk, 2)
        _, out = engine.run(runner, carry, length, consts=actor.consts, step_keys=lambda c: chunk_keys[c])
        obs = np.concatenate([obs0[None], out.record["obs"][:-1]], 0)  # the state each action was taken in
        g = returns_to_go(out.record["reward"] * cfg.reward_scaling, out.alive, cfg.discounting)
        keep = out.alive[:fitted]
        obs_all.append(obs[:fitted][keep])
        ret_all.append(g[:fitted][keep])
    x = jnp.asarray(np.concatenate(obs_all, 0), jnp.float32)
    y = jnp.asarray(np.concatenate(ret_all, 0), jnp.float32)

    def loss(v, xb, yb):
        return jnp.mean(jnp.square(net.value_network.apply(norm, v, xb) - yb))

    opt = optax.adam(learning_rate)

    @jax.jit
    def update(v, s, k):
        idx = jax.random.randint(k, (minibatch,), 0, x.shape[0])
        lv, grad = jax.value_and_grad(loss)(v, x[idx], y[idx])
        upd, s = opt.update(grad, s, v)
        return optax.apply_updates(v, upd), s, lv

    full_loss = jax.jit(loss)
    loss_start = float(full_loss(value, x, y))
    state = opt.init(value)
    for k in jax.random.split(key, gradient_steps):
        value, state, _ = update(value, state, k)
    loss_end = float(full_loss(value, x, y))
    var = float(jnp.var(y))
    report = ValueFitReport(env_steps=batches * batch * length, samples=int(x.shape[0]), tail=tail,
                            gradient_steps=gradient_steps, return_mean=float(jnp.mean(y)), return_std=math.sqrt(var),
                            loss_start=loss_start, loss_end=loss_end,
                            explained_variance=1.0 - loss_end / var if var > 0 else float("nan"),
                            wall_s=time.monotonic() - t0)
    return value, report


__all__ = ["TAIL_WEIGHT", "ValueFitReport", "fit_value", "returns_to_go", "tail_steps"]
