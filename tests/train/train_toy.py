"""Test helpers: a tiny brax env (compiles in seconds) and a simulation of jax without device_put_replicated."""

from __future__ import annotations

import contextlib

import jax
import jax.numpy as jnp
from brax.envs.base import Env, State

from specloco.train.envs import EnvBundle


class ToyEnv(Env):
    """A point in R^2 driven by the action; reward -|x|² (NaN every ``nan_every`` steps if set).

    Observation (4,): position and velocity. Terminates when |x| > 3.
    """

    def __init__(self, nan_every: int = 0):
        self.nan_every = nan_every

    @property
    def observation_size(self) -> int:
        return 4

    @property
    def action_size(self) -> int:
        return 2

    @property
    def backend(self) -> str:
        return "toy"

    def reset(self, rng):
        x = jax.random.uniform(rng, (2,), minval=-1.0, maxval=1.0)
        obs = jnp.concatenate([x, jnp.zeros(2)])
        metrics = {"reward/dist": jnp.zeros(()), "stl/toy": jnp.zeros(()), "stl/huge": jnp.zeros(())}
        info = {"t": jnp.zeros((), jnp.int32), "total_steps": jnp.zeros((), jnp.int32)}
        return State(pipeline_state=obs, obs=obs, reward=jnp.zeros(()), done=jnp.zeros(()), metrics=metrics, info=info)

    def step(self, state, action):
        x, v = state.pipeline_state[:2], state.pipeline_state[2:]
        v = 0.8 * v + 0.1 * action
        x = x + v
        dist = jnp.sum(x**2)
        reward = -dist
        t = state.info["t"] + 1
        if self.nan_every:
            reward = jnp.where(t % self.nan_every == 0, jnp.nan, reward)
        obs = jnp.concatenate([x, v])
        metrics = dict(state.metrics)
        metrics.update({"reward/dist": -dist, "stl/toy": jnp.where(t % 3 == 0, jnp.nan, 1.0),
                        "stl/huge": jnp.where(t % 2 == 0, jnp.inf, 3e38)})
        info = dict(state.info, t=t, total_steps=state.info["total_steps"] + 1)
        done = (dist > 9.0).astype(jnp.float32)
        return state.replace(pipeline_state=obs, obs=obs, reward=reward, done=done, metrics=metrics, info=info)


def toy_factory(nan_every: int = 0, record: list | None = None):
    """An ``env_factory`` for :func:`specloco.train.train`; ``record`` collects the offsets it was called with."""

    def factory(cfg, step_offset):
        if record is not None:
            record.append(step_offset)
        env = ToyEnv(nan_every)
        return EnvBundle(env=env, total_steps_offset=step_offset // cfg.num_envs, env_config={"toy": True},
                         reward_name="toy", metric_names=("reward/dist", "stl/toy", "stl/huge"))

    return factory


@contextlib.contextmanager
def without_device_put_replicated():
    """Simulate jax >= 0.10, where ``jax.device_put_replicated`` no longer exists.

    jax 0.9 serves the name through a deprecation ``__getattr__`` (cached), so both the module
    attribute and the deprecation entry are removed, and everything is put back afterwards.
    """
    name = "device_put_replicated"
    module_had = vars(jax).get(name, _MISSING)
    deps = getattr(jax, "_deprecations", {})
    dep_had = deps.get(name, _MISSING)
    clear = getattr(getattr(jax, "__getattr__", None), "cache_clear", lambda: None)
    if module_had is not _MISSING:
        delattr(jax, name)
    if dep_had is not _MISSING:
        del deps[name]
    clear()
    try:
        yield
    finally:
        vars(jax).pop(name, None)
        if module_had is not _MISSING:
            setattr(jax, name, module_had)
        if dep_had is not _MISSING:
            deps[name] = dep_had
        clear()


_MISSING = object()
