"""Shared by the env and training benchmarks: jitted env-step runners and interleaved timing."""

from __future__ import annotations

import time

import jax

from specloco.env.joystick import BarkourJoystick
from specloco.env.randomize import randomization_fn
from specloco.env.rollout import on_model


def make_runner(env: BarkourJoystick, num_envs: int, unroll: int, physics_only: bool):
    """(run, state): ``run(state, key)`` advances ``num_envs`` domain-randomised envs ``unroll``
    control steps with small random actions. ``physics_only`` runs the MJX substeps alone."""
    sys_v, in_axes = randomization_fn(env.sys, jax.random.split(jax.random.PRNGKey(1), num_envs), env.config.dr)
    v_reset = jax.vmap(on_model(env, env.reset), in_axes=(in_axes, 0))
    if physics_only:
        step = lambda s, a: s.replace(pipeline_state=env.physics_step(s.pipeline_state, env.action_to_targets(a)))  # noqa: E731
    else:
        step = env.step
    v_step = jax.vmap(on_model(env, step), in_axes=(in_axes, 0, 0))

    @jax.jit
    def run(state, key):
        def body(s, k):
            a = 0.2 * jax.random.uniform(k, (num_envs, env.action_size), minval=-1.0, maxval=1.0)
            return v_step(sys_v, s, a), ()

        return jax.lax.scan(body, state, jax.random.split(key, unroll))[0]

    state = jax.jit(lambda k: v_reset(sys_v, jax.random.split(k, num_envs)))(jax.random.PRNGKey(0))
    return run, jax.block_until_ready(run(state, jax.random.PRNGKey(2)))  # compile + warm up


def interleaved_times(runners: dict, calls: int) -> dict[str, tuple[float, float]]:
    """(wall, CPU) seconds per call of each ``name -> (run, state)`` runner; ``run(state, key) -> state``.

    The variants take turns call by call (the order reversed every other round) and the totals count,
    so slow drifts of a shared machine hit every variant alike, and the CPU clock's lag in charging
    running worker threads evens out over many calls.
    """
    states = {name: state for name, (_, state) in runners.items()}
    wall = dict.fromkeys(runners, 0.0)
    cpu = dict.fromkeys(runners, 0.0)
    names = list(runners)
    for i in range(calls):
        for name in names if i % 2 == 0 else names[::-1]:
            t0, c0 = time.perf_counter(), time.process_time()
            states[name] = jax.block_until_ready(runners[name][0](states[name], jax.random.PRNGKey(10 + i)))
            wall[name] += time.perf_counter() - t0
            cpu[name] += time.process_time() - c0
    return {name: (wall[name] / calls, cpu[name] / calls) for name in runners}


def interleaved_rates(runners: dict, steps_per_call: int, calls: int) -> dict[str, tuple[float, float]]:
    """(wall, CPU) steps/s of each ``name -> (run, state)`` runner (see :func:`interleaved_times`)."""
    return {name: (steps_per_call / w, steps_per_call / max(c, 1e-9))
            for name, (w, c) in interleaved_times(runners, calls).items()}
