"""The env wrappers of training: brax's training stack plus a NaN guard and the curriculum offset."""

from __future__ import annotations


def _finite(x):
    import jax.numpy as jnp

    return jnp.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0)


METRIC_CLIP = 1e9  # logged metrics are clipped so that their episode sums stay finite in float32


def _guard(state):
    import jax
    import jax.numpy as jnp

    return state.replace(
        reward=_finite(state.reward), obs=jax.tree_util.tree_map(_finite, state.obs),
        metrics={k: jnp.clip(_finite(v), -METRIC_CLIP, METRIC_CLIP) for k, v in state.metrics.items()})


def _wrappers():
    from brax.envs.base import Wrapper

    class FiniteGuard(Wrapper):
        """Replaces non-finite rewards, observations and metrics by 0 (batched states); clips metrics."""

        def reset(self, rng):
            return _guard(self.env.reset(rng))

        def step(self, state, action):
            return _guard(self.env.step(state, action))

    class TotalStepsOffset(Wrapper):
        """Starts ``info['total_steps']`` of every env at ``offset`` (batched states)."""

        def __init__(self, env, offset: int):
            super().__init__(env)
            self.offset = int(offset)

        def reset(self, rng):
            import jax.numpy as jnp

            state = self.env.reset(rng)
            if "total_steps" not in state.info:
                return state
            info = dict(state.info)
            info["total_steps"] = jnp.full_like(info["total_steps"], self.offset)
            return state.replace(info=info)

    return FiniteGuard, TotalStepsOffset


def wrap_for_training(env, episode_length: int = 1000, action_repeat: int = 1, randomization_fn=None, *,
                      total_steps_offset: int = 0):
    """Brax's training wrapper stack with the NaN guard (and the curriculum offset when non-zero)."""
    from brax.envs.wrappers.training import AutoResetWrapper, DomainRandomizationVmapWrapper, EpisodeWrapper, VmapWrapper

    finite_guard, total_steps = _wrappers()
    env = VmapWrapper(env) if randomization_fn is None else DomainRandomizationVmapWrapper(env, randomization_fn)
    if total_steps_offset:
        env = total_steps(env, total_steps_offset)
    env = finite_guard(env)
    env = EpisodeWrapper(env, episode_length, action_repeat)
    return AutoResetWrapper(env)


__all__ = ["METRIC_CLIP", "wrap_for_training"]
