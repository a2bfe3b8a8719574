"""DAgger: distil an expert into the PPO policy network.

Each iteration ``i`` rolls the student out in the env (at each step, with probability
``beta_i = beta * beta_decay**i``, the expert's action is executed instead of the student's), labels
every visited state with the expert's action, adds the pairs to the aggregate, and regresses the
student on all of it (Ross et al., 2011). Iteration 0 with ``beta = 1`` is behaviour cloning.

The student is exactly the network ``specloco train`` trains (brax's PPO networks: observation
normaliser, MLP, tanh-normal head), so its parameters load with ``load_policy`` and start a PPO run
with ``specloco train --init``. The regression fits the head's mean to the expert's action
(``tanh(loc) ≈ a*``, squared error) and its standard deviation to ``action_std``, the exploration a
fine-tuning run starts from.

This module is env-agnostic: any env the rollout engine drives (``reset``/``step``, ``obs``) with an
actor of :mod:`specloco.env.rollout` as expert; :mod:`specloco.distill.run` wires it to the joystick
env, the experts and a run directory.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
import optax

from specloco.distill.config import DaggerConfig
from specloco.env import rollout as engine

_MIN_STD = 0.001  # brax's NormalTanhDistribution adds this to softplus(scale)


class Student:
    """The brax PPO policy network and its deterministic action.

    Args:
      network: brax ``PPONetworks`` (``make_ppo_networks(...)``).
      action_size: A.
    """

    def __init__(self, network, action_size: int):
        self.network = network
        self.action_size = action_size

    def head(self, params, obs: jax.Array) -> tuple[jax.Array, jax.Array]:
        """(mean action tanh(loc) [N, A], std [N, A]) for ``params = (normalizer, policy)``."""
        logits = self.network.policy_network.apply(params[0], params[1], obs)
        loc, scale = jnp.split(logits, 2, axis=-1)
        return jnp.tanh(loc), jax.nn.softplus(scale) + _MIN_STD

    def act(self, params, obs: jax.Array) -> jax.Array:
        return self.head(params, obs)[0]


class LabelledEnv:
    """The env under DAgger.

    An action is ``[executed (A) | expert label (A)]``: the env steps with the first half and stores
    the observation the label answers (the one before the step) and the label in ``info``. Episodes that
    terminate or reach ``episode_length`` restart from their first state, as brax's ``AutoResetWrapper``
    does, and ``info["episode_step"]`` counts steps since the (re)start. Model swaps (domain
    randomisation) reach the wrapped env.
    """

    def __init__(self, env, episode_length: int = 1000):
        self.env = env
        self.episode_length = int(episode_length)

    @property
    def sys(self):
        return self.env.sys

    @sys.setter
    def sys(self, value):
        self.env.sys = value

    @property
    def config(self):
        return self.env.config

    @property
    def action_size(self) -> int:
        return self.env.action_size

    @property
    def observation_size(self) -> int:
        return self.env.observation_size

    def reset(self, key):
        s = self.env.reset(key)
        a = self.env.action_size
        info = {**s.info, "first_pipeline_state": s.pipeline_state, "first_obs": s.obs,
                "episode_step": jnp.zeros((), jnp.int32), "label_obs": s.obs, "label": jnp.zeros(a, jnp.float32),
                "terminated": jnp.zeros((), jnp.float32)}
        return s.replace(info=info)

    def with_command(self, state, command):
        return self.env.with_command(state, command)

    def step(self, state, action):
        a = self.env.action_size
        s = self.env.step(state, action[:a])
        steps = state.info["episode_step"] + 1
        restart = (s.done > 0.5) | (steps >= self.episode_length)
        back = lambda first, now: jnp.where(restart, first, now)  # noqa: E731
        info = {**s.info, "episode_step": jnp.where(restart, 0, steps), "label_obs": state.obs, "label": action[a:],
                "terminated": s.done}
        if "needs_reset" in info:  # the joystick env rebuilds its episode bookkeeping on the next step
            info["needs_reset"] = restart.astype(jnp.float32)
        return s.replace(pipeline_state=jax.tree_util.tree_map(back, s.info["first_pipeline_state"], s.pipeline_state),
                         obs=back(s.info["first_obs"], s.obs), info=info)


def record(state) -> dict:
    """What a DAgger rollout stores per step (unbatched): the observation [O] the label answers, the
    expert's action [A] for it, and whether the step ended the episode by termination []."""
    return {"obs": state.info["label_obs"], "label": state.info["label"], "terminated": state.info["terminated"]}


def mixed_actor(expert: engine.Actor, student: Student) -> engine.Controller:
    """An actor that runs the expert every step (for its label and its own state) and executes the
    expert's action with probability ``beta``, else the student's.

    consts: ``(expert consts, student params (normalizer, policy), beta [])``. The expert's state restarts
    with each episode (``info["episode_step"] == 0``).
    """

    def init(consts, keys, commands, state):
        return expert.init(consts[0], keys, commands, state)

    def act(consts, carry, state, key):
        expert_consts, params, beta = consts
        k_expert, k_mix, k_init = jax.random.split(key, 3)
        batch = state.obs.shape[0]
        fresh = expert.init(expert_consts, jax.random.split(k_init, batch), state.info["command"], state)
        restart = state.info["episode_step"] == 0
        carry = jax.tree_util.tree_map(
            lambda f, c: jnp.where(restart.reshape((-1,) + (1,) * (c.ndim - 1)), f, c), fresh, carry)
        carry, label = expert.act(expert_consts, carry, state, k_expert)
        label = jnp.clip(label, -1.0, 1.0)  # the student's tanh head reaches only [-1, 1]
        own = student.act(params, state.obs)
        use_expert = jax.random.uniform(k_mix, (batch, 1)) < beta
        return carry, jnp.concatenate([jnp.where(use_expert, label, own), label], axis=-1)

    return engine.Controller(init, act, signature=None)


def regression_loss(student: Student, params, obs: jax.Array, label: jax.Array, action_std: float) -> jax.Array:
    """Mean squared error of the mean action plus that of the std against ``action_std``."""
    mean, std = student.head(params, obs)
    return jnp.mean(jnp.square(mean - label)) + jnp.mean(jnp.square(std - action_std))


def make_update(student: Student, config: DaggerConfig):
    """A jitted ``(policy params, opt state, normalizer, obs [N, O], label [N, A], key) -> (params, opt
    state, mean loss)`` running ``updates_per_iter`` Adam steps on minibatches drawn from the N pairs."""
    opt = optax.adam(config.learning_rate)

    def loss(policy, norm, obs, label):
        return regression_loss(student, (norm, policy), obs, label, config.action_std)

    @jax.jit
    def update(policy, opt_state, norm, obs, label, key):
        def one(carry, k):
            policy, opt_state = carry
            idx = jax.random.randint(k, (config.minibatch,), 0, obs.shape[0])
            value, grads = jax.value_and_grad(loss)(policy, norm, obs[idx], label[idx])
            updates, opt_state = opt.update(grads, opt_state, policy)
            return (optax.apply_updates(policy, updates), opt_state), value

        (policy, opt_state), values = jax.lax.scan(one, (policy, opt_state), jax.random.split(key, config.updates_per_iter))
        return policy, opt_state, jnp.mean(values[-max(1, config.updates_per_iter // 10):])

    return opt, update


@dataclass(frozen=True)
class IterationResult:
    """One DAgger iteration.

    Attributes:
      iteration: i. beta: the expert's share of the executed actions.
      pairs: size of the aggregate after it. loss: mean regression loss over the last tenth of its updates.
      expert_gap: mean squared difference between the student's and the expert's action on the iteration's
        new states, before the regression (how far the student was from the expert where it went).
      survival: share of the student-only evaluation rollouts that did not terminate in ``eval_steps``.
      env_steps: env steps so far (rollouts and evaluations).
    """

    iteration: int
    beta: float
    pairs: int
    loss: float
    expert_gap: float
    survival: float
    env_steps: int


def dagger(env, expert: engine.Actor, student: Student, params, config: DaggerConfig, *,
           data: tuple[np.ndarray, np.ndarray] | None = None, start_iteration: int = 0,
           on_chunk: Callable[[int], None] | None = None,
           on_iteration: Callable[[IterationResult, Any, tuple[np.ndarray, np.ndarray]], None] | None = None,
           chunk: int = 50):
    """Run the DAgger loop.

    Args:
      env: the env (wrapped here in :class:`LabelledEnv`); ``dr`` follows ``env.config.dr.enabled`` when
        the env has one.
      expert: the expert actor.
      student: the student network.
      params: the student's starting ``(normalizer, policy)`` parameters.
      config: the loop's settings.
      data: an aggregate to continue from, ``(obs [N, O], label [N, A])`` (a resumed run).
      start_iteration: the first iteration's index (a resumed run).
      on_chunk: called with the steps of each rollout chunk (a progress bar).
      on_iteration: called after each iteration with its result, the parameters and the iteration's new
        ``(obs, label)`` pairs.
      chunk: rollout steps per jitted call.

    Returns:
      (final ``(normalizer, policy)`` parameters, list of :class:`IterationResult`).
    """
    from brax.training.acme import running_statistics

    wrapped = LabelledEnv(env, config.episode_length)
    dr = bool(getattr(getattr(getattr(env, "config", None), "dr", None), "enabled", False))
    runner = engine.runner(wrapped, mixed_actor(expert, student), config.envs, chunk, dr=dr, record=record,
                           freeze=False)
    opt, update = make_update(student, config)
    norm, policy = params
    opt_state = opt.init(policy)
    obs_all, label_all = data if data is not None else (
        np.zeros((0, env.observation_size), np.float32), np.zeros((0, env.action_size), np.float32))
    key = jax.random.fold_in(jax.random.PRNGKey(config.seed), start_iteration)
    k_reset, k_dr, key = jax.random.split(key, 3)
    dr_keys = jax.random.split(k_dr, config.envs) if dr else None
    def consts(beta):
        return (expert.consts, (norm, policy), jnp.asarray(beta, jnp.float32))

    carry = runner.init(consts(1.0), jax.random.split(k_reset, config.envs), None, dr_keys)
    eval_keys = jax.random.split(jax.random.PRNGKey(config.seed + 1), config.envs)
    eval_dr = jax.random.split(jax.random.PRNGKey(config.seed + 2), config.envs) if dr else None
    env_steps = 0
    results = []

    def keys_for(k):
        return lambda c: jax.random.split(jax.random.fold_in(k, c), chunk)

    for it in range(start_iteration, config.iterations):
        beta = config.beta_at(it)
        key, k_roll, k_upd, k_eval = jax.random.split(key, 4)
        carry, steps = engine.run(runner, carry, config.steps_per_iter, consts=consts(beta),
                                  step_keys=keys_for(k_roll), on_chunk=on_chunk)
        obs = steps.record["obs"].reshape(-1, env.observation_size)
        label = steps.record["label"].reshape(-1, env.action_size)
        env_steps += obs.shape[0]  # the evaluation's are added below
        gap = float(jnp.mean(jnp.square(student.act((norm, policy), jnp.asarray(obs)) - jnp.asarray(label))))
        norm = running_statistics.update(norm, jnp.asarray(obs))
        obs_all = np.concatenate([obs_all, obs.astype(np.float32)])
        label_all = np.concatenate([label_all, label.astype(np.float32)])
        policy, opt_state, loss = update(policy, opt_state, norm, jnp.asarray(obs_all), jnp.asarray(label_all), k_upd)
        # The student alone, from fresh episodes on fixed keys: did it stay up?
        ev_carry = runner.init(consts(0.0), eval_keys, None, eval_dr)
        _, ev = engine.run(runner, ev_carry, config.eval_steps, consts=consts(0.0), step_keys=keys_for(k_eval),
                           on_chunk=on_chunk)
        env_steps += config.envs * config.eval_steps
        survival = float(np.mean(~np.any(ev.record["terminated"] > 0.5, axis=0)))
        res = IterationResult(it, beta, int(obs_all.shape[0]), float(loss), gap, survival, env_steps)
        results.append(res)
        if on_iteration is not None:
            on_iteration(res, (norm, policy), (obs, label))
    return (norm, policy), results


def steps_per_iteration(config: DaggerConfig) -> int:
    """Env steps one iteration runs: its rollout and its student-only evaluation, over all envs."""
    return config.envs * (config.steps_per_iter + config.eval_steps)
