"""The one call into ``brax.training.agents.ppo.train``: :func:`run_ppo`, every setting taken from a
:class:`~specloco.train.config.TrainConfig`, and what brax makes of a budget (:func:`num_evals_for`,
:func:`realised_steps`). :mod:`specloco.train.ppo` (the run-directory loop) and the benchmarks train
through it.

How brax is driven (and why):

* The env is wrapped like brax's default training wrapper (domain randomisation vmap, episode time
  limit, auto-reset) plus a guard that replaces non-finite rewards, observations and metrics by 0
  before anything reaches PPO (and clips logged metrics to ±1e9, so episode sums stay finite), and — on a resumed run with the curriculum on — a wrapper that starts
  every env's ``total_steps`` where the previous segment left it.
* Brax counts env steps from 0 in every ``ppo.train`` call and only restores parameters, so a resumed
  segment is trained for the remaining budget and every step it reports is offset by the steps done
  before. Its Adam state starts fresh (brax does not expose it).
* Initial parameters are built here with brax's own key derivation and passed as ``restore_params``:
  the result is identical to brax's initialisation, but every leaf is a strongly typed array, so the
  evaluation program is compiled once instead of twice (brax's initial normaliser holds a Python
  float); see also :mod:`specloco.train.compat`.
* Evaluation episodes run on an env whose curriculum is off and whose top speed is the last stage's:
  evaluations measure the target task, not the stage the training envs are at.
"""

from __future__ import annotations

import functools
import math
from typing import Callable

from specloco.train import compat
from specloco.train.checkpoints import to_device
from specloco.train.config import TrainConfig
from specloco.train.envs import EnvBundle
from specloco.train.networks import initial_params, network_factory
from specloco.train.wrappers import wrap_for_training


def num_evals_for(cfg: TrainConfig, num_timesteps: int) -> int:
    """Brax's ``num_evals`` (evaluations including the one at the start) for a segment of ``num_timesteps``."""
    return 1 + max(1, math.ceil(num_timesteps / cfg.eval_every))


def realised_steps(cfg: TrainConfig, num_timesteps: int) -> int:
    """Env steps brax will actually run for ``num_timesteps`` (whole batches per epoch)."""
    epochs = num_evals_for(cfg, num_timesteps) - 1
    per_epoch = math.ceil(num_timesteps / (epochs * cfg.steps_per_batch))
    return epochs * per_epoch * cfg.steps_per_batch


def _fixed_key_randomization(randomization_fn, sys, rng, *, seed: int):
    """``randomization_fn`` with keys from the run's seed instead of brax's per-call key.

    Every segment of a run (and its evaluation envs) then sees the same randomised robots, as one
    uninterrupted run would, and the compiled programs — which embed the randomised models as
    constants — are identical across segments, so a resume is served from the compilation cache.
    """
    import jax

    keys = jax.random.split(jax.random.fold_in(jax.random.PRNGKey(seed), 0x5EED), rng.shape[0])
    return randomization_fn(sys, keys)


def run_ppo(cfg: TrainConfig, bundle: EnvBundle, *, num_timesteps: int, seed: int, restore_params=None,
            progress_fn: Callable[[int, dict], None] = lambda *a: None,
            policy_params_fn: Callable[..., None] = lambda *a: None):
    """One ``brax.training.agents.ppo.train`` call with every setting taken from ``cfg``.

    Args:
      cfg: the run's config.
      bundle: env, eval env, DR function and curriculum offset.
      num_timesteps: env steps of this call (brax counts from 0).
      seed: PRNG seed of this call.
      restore_params: (normalizer, policy, value) to start from; None: fresh (see :func:`initial_params`).
      progress_fn: brax's progress callback ``(step, metrics)``; step counts from 0 in this call.
      policy_params_fn: brax's ``(step, make_policy, params)`` callback, called at the start and after
        every epoch.

    Returns:
      brax's ``(make_policy, params, metrics)``.
    """
    compat.install()
    from brax.training.agents.ppo import train as ppo_train

    env = bundle.env
    if restore_params is None:
        restore_params = initial_params(cfg, env.observation_size, env.action_size, seed)
    else:
        restore_params = to_device(restore_params)
    def wrap(e, episode_length, action_repeat, randomization_fn):
        offset = bundle.total_steps_offset if e is env else 0  # the eval env restarts its episodes
        return wrap_for_training(e, episode_length, action_repeat, randomization_fn, total_steps_offset=offset)

    randomization_fn = None
    if bundle.randomization_fn is not None:
        randomization_fn = functools.partial(_fixed_key_randomization, bundle.randomization_fn, seed=cfg.seed)
    kwargs = dict(
        environment=env, eval_env=bundle.eval_env, num_timesteps=int(num_timesteps),
        max_devices_per_host=cfg.max_devices_per_host, wrap_env_fn=wrap, randomization_fn=randomization_fn,
        num_envs=cfg.num_envs, episode_length=cfg.episode_length, action_repeat=1,
        learning_rate=cfg.learning_rate, entropy_cost=cfg.entropy_cost, discounting=cfg.discounting,
        unroll_length=cfg.unroll_length, batch_size=cfg.batch_size, num_minibatches=cfg.num_minibatches,
        num_updates_per_batch=cfg.num_updates_per_batch, normalize_observations=cfg.normalize_observations,
        normalize_until_count=0 if cfg.freeze_normalizer else None,  # honoured by compat.install()
        reward_scaling=cfg.reward_scaling, clipping_epsilon=cfg.clipping_epsilon, gae_lambda=cfg.gae_lambda,
        max_grad_norm=cfg.max_grad_norm, network_factory=network_factory(cfg), seed=int(seed),
        num_evals=num_evals_for(cfg, num_timesteps), num_eval_envs=cfg.num_eval_envs,
        deterministic_eval=cfg.deterministic_eval, run_evals=cfg.run_evals,
        log_training_metrics=cfg.log_training_metrics, progress_fn=progress_fn, policy_params_fn=policy_params_fn,
        restore_params=restore_params,
    )
    with compat.pmap_without_recompile():
        return ppo_train.train(**kwargs)


__all__ = ["num_evals_for", "realised_steps", "run_ppo"]
