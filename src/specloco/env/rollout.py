"""The one batched rollout engine: evaluation, data collection, ``specloco env rollout`` and the
scripted expert's MJX loop all run through it.

A *runner* is a pair of jitted functions for a batch of ``B`` envs (vmapped, optionally over
domain-randomised models) driven by an *actor*: ``init`` resets the envs and the actor, and
``run_chunk`` advances all of them by ``chunk`` control steps in one ``lax.scan``, recording a chosen
per-step output. An env that terminates is frozen at its terminal state (env and actor state), so its
later steps repeat it; ``freeze=False`` steps it on instead (the joystick env then restarts its
episode bookkeeping from the terminal physics state). The physics is never reset mid-rollout.

Actors are batched and pure, with their parameters passed as jit arguments (``consts``) so that
actors of one structure share a compile::

    init(consts, keys [B, ...], commands [B, 3] | None, state) -> actor_state   (any pytree)
    act(consts, actor_state, state, key [2] | None) -> (actor_state, actions [B, A])

``state`` is the batched env state (``state.obs`` [B, obs], ``state.pipeline_state.qpos`` [B, 19],
``state.info["command"]`` [B, 3], ...). :class:`Controller` is the minimal actor;
``specloco.eval.rollout.Actor`` (with display name and provenance) is one too. Built here:
:func:`zero_actor`, :func:`random_actor`, :func:`constant_actor` (one action, as consts) and
:func:`command_scaled_actor` (an actor that is commanded another speed than the env, e.g. for the
reward audit's counterfactuals) and :func:`noisy_actor` (exploration noise on another actor's actions).

Any env with ``reset(key) -> State``, ``step(state, action) -> State`` (``State.done`` set),
``with_command(state, command) -> State`` and, for domain randomisation, ``sys`` and ``config.dr``
can be driven (:class:`~specloco.env.joystick.BarkourJoystick`, or a plain physics loop).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Hashable, Sequence
from typing import Any, Protocol

import jax
import jax.numpy as jnp
import numpy as np

from specloco.env.randomize import randomization_fn


class Actor(Protocol):
    """What drives a rollout (see the module docstring for the shapes)."""

    init: Callable[..., Any]
    act: Callable[..., Any]
    consts: Any
    signature: Hashable | None


@dataclasses.dataclass(frozen=True, eq=False)
class Controller:
    """A minimal :class:`Actor`.

    Attributes:
      init: ``(consts, keys, commands, state) -> actor_state``.
      act: ``(consts, actor_state, state, key) -> (actor_state, actions [B, A])``.
      consts: pytree of arrays given to ``init``/``act`` as jit arguments.
      signature: hashable description of the code of ``init``/``act``; actors with equal signatures
        share a cached runner (None: the actor object itself is the cache key).
    """

    init: Callable[..., Any]
    act: Callable[..., Any]
    consts: Any = None
    signature: Hashable | None = None


def observation_actor(policy: Callable[[jax.Array, jax.Array | None], jax.Array],
                      signature: Hashable | None = None) -> Controller:
    """An actor from ``policy(obs [B, obs], key [2] | None) -> actions [B, A]`` (no state)."""

    def init(consts, keys, commands, state):
        return None

    def act(consts, carry, state, key):
        return None, policy(state.obs, key)

    return Controller(init, act, signature=signature)


def zero_actor(action_size: int) -> Controller:
    """Zero actions [B, action_size] (the home pose)."""
    return observation_actor(lambda obs, key: jnp.zeros((obs.shape[0], action_size)), ("zero", action_size))


def random_actor(action_size: int) -> Controller:
    """Actions uniform in [-1, 1], drawn from the step key."""
    return observation_actor(
        lambda obs, key: jax.random.uniform(key, (obs.shape[0], action_size), minval=-1.0, maxval=1.0),
        ("random", action_size))


def constant_actor(action: Sequence[float] | jax.Array) -> Controller:
    """The same action [A] at every step and in every env (zeros: the home pose).

    The action is the actor's ``consts``, so constant actors of one action size share a compile.
    """
    action = jnp.asarray(action, jnp.float32).reshape(-1)
    size = int(action.shape[0])

    def init(consts, keys, commands, state):
        return None

    def act(consts, carry, state, key):
        return None, jnp.broadcast_to(consts, (state.obs.shape[0], size))

    return Controller(init, act, consts=action, signature=("constant", size))


def command_scaled_actor(actor: Actor, scale: Sequence[float] | float | jax.Array) -> Controller:
    """``actor`` driven by a scaled command while the env (and its reward) keep the real one.

    The wrapped actor's ``init`` receives ``commands * scale`` and its ``act`` sees a state whose
    ``info["command"]`` is multiplied by ``scale`` ((3,) per command component, [B, 3] per env, or
    a number); the env's own state is not changed. E.g. ``scale = 0.5``: a controller asked for half
    the speed the env commands (and the reward scores). Only ``info["command"]`` is rewritten, not
    the observation: an actor that reads its command from ``state.obs`` (a trained policy) still
    sees the env's command; the scripted controller reads ``info["command"]``.

    ``consts`` is ``(actor.consts, scale [3] or [B, 3])`` and the signature does not depend on the
    scale, so every scale of one actor shares a compile.
    """
    inner = actor.signature if actor.signature is not None else actor
    scale = jnp.broadcast_to(jnp.asarray(scale, jnp.float32), (3,)) if jnp.ndim(scale) == 0 else jnp.asarray(
        scale, jnp.float32)

    def seen(state, s):
        return state.replace(info={**state.info, "command": state.info["command"] * s})

    def init(consts, keys, commands, state):
        c, s = consts
        return actor.init(c, keys, None if commands is None else commands * s, seen(state, s))

    def act(consts, carry, state, key):
        c, s = consts
        return actor.act(c, carry, seen(state, s), key)

    return Controller(init, act, consts=(actor.consts, scale), signature=("command_scaled", inner))


# ------------------------------------------------------------------------------------------------
# records: what each step stores (unbatched functions of the env state after the step, frozen after
# a termination)


def noisy_actor(actor: Actor, std: float | jax.Array) -> Controller:
    """``actor`` with N(0, std²) added to each action and the sum clipped to [-1, 1]: the exploration
    noise PPO's rollouts carry (about the tanh-normal policy's std near a zero mean), from the step
    key (split in two: the inner actor gets one half, the noise the other).

    ``consts`` is ``(actor.consts, std)`` and the signature does not depend on ``std``, so every
    std of one actor shares a compile. Needs step keys (:func:`run`'s ``step_keys``).
    """
    inner = actor.signature if actor.signature is not None else actor

    def init(consts, keys, commands, state):
        return actor.init(consts[0], keys, commands, state)

    def act(consts, carry, state, key):
        c, sd = consts
        k_inner, k_noise = jax.random.split(key)
        carry, a = actor.act(c, carry, state, k_inner)
        return carry, jnp.clip(a + sd * jax.random.normal(k_noise, a.shape, a.dtype), -1.0, 1.0)

    return Controller(init, act, consts=(actor.consts, jnp.asarray(std, jnp.float32)), signature=("action_noise", inner))


def record_fields(names: Sequence[str]) -> Callable[[Any], dict[str, Any]]:
    """A record of named state fields: ``signals`` (``info["signals"]``), ``qpos``, ``command``,
    ``gait_mode``, ``reward``, ``env_done`` (``State.done`` as the env set it).

    Equal name tuples give the same function, so runners built with them are shared.
    """
    names = tuple(names)
    unknown = [n for n in names if n not in _FIELDS]
    if unknown:
        raise ValueError(f"unknown record fields {unknown}; use {sorted(_FIELDS)}")
    return _record_fn(names)


_FIELDS: dict[str, Callable[[Any], Any]] = {
    "signals": lambda s: s.info["signals"],
    "qpos": lambda s: s.pipeline_state.qpos,
    "command": lambda s: s.info["command"],
    "gait_mode": lambda s: s.info["gait_mode"],
    "reward": lambda s: s.reward,
    "env_done": lambda s: s.done,
}
_RECORDS: dict[tuple[str, ...], Callable[[Any], dict[str, Any]]] = {}


def _record_fn(names: tuple[str, ...]) -> Callable[[Any], dict[str, Any]]:
    if names not in _RECORDS:
        _RECORDS[names] = lambda s: {n: _FIELDS[n](s) for n in names}
    return _RECORDS[names]


# ------------------------------------------------------------------------------------------------
# the runner


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Carry:
    """The state of a batch of rollouts between chunks.

    Attributes:
      state: batched env state (leaves [B, ...]).
      actor_state: the actor's state.
      alive: [B] bool, not terminated yet.
      sys: the batched domain-randomised model (one per rollout), None without randomisation.
    """

    state: Any
    actor_state: Any
    alive: jax.Array
    sys: Any


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Steps:
    """Per-step outputs, time-major: leaves [T, B, ...] (device arrays per chunk, NumPy from :func:`run`).

    Attributes:
      record: the record function's output at each step.
      done: [T, B] bool, the rollout terminated at this step (its first termination only).
      alive: [T, B] bool, the rollout had not terminated before this step.
    """

    record: Any
    done: Any
    alive: Any


@dataclasses.dataclass(frozen=True, eq=False)
class Runner:
    """Jitted rollout functions for B envs and one actor structure.

    Attributes:
      init: ``(consts, keys [B, ...], commands [B, 3] | None, dr_keys [B, 2] | None) -> Carry``.
        ``keys`` go to the env's reset (and the actor's init), ``commands`` fix each env's command
        (None: the env samples its own), ``dr_keys`` draw the randomised models (only with ``dr``).
      run_chunk: ``(consts, carry, keys [chunk, 2] | None) -> (Carry, Steps [chunk, B, ...])``;
        ``keys[t]`` is the actor's key at step t.
      batch: B. chunk: steps per ``run_chunk`` call.
    """

    init: Callable[..., Carry]
    run_chunk: Callable[..., tuple[Carry, Steps]]
    batch: int
    chunk: int


def on_model(env, fn: Callable[..., Any]) -> Callable[..., Any]:
    """``fn(*args)`` run with ``env.sys`` swapped for a first argument ``sys`` (for vmapping over
    domain-randomised models, as Brax's DR wrapper does); ``sys=None`` keeps the env's own model."""

    def wrapped(sys, *args):
        if sys is None:
            return fn(*args)
        old = env.sys
        env.sys = sys
        try:
            return fn(*args)
        finally:
            env.sys = old

    return wrapped


def make_runner(env, actor: Actor, batch: int, chunk: int, *, dr: bool = False,
                record: Callable[[Any], Any] | None = None, freeze: bool = True,
                init_noise: float | None = None) -> Runner:
    """Build (and jit, not yet compile) a :class:`Runner`.

    Args:
      env: the env (see the module docstring).
      actor: the actor; its ``init``/``act`` code is baked in, its ``consts`` are arguments.
      batch: B, envs per rollout batch.
      chunk: control steps per ``run_chunk``.
      dr: one randomised model per env (:func:`~specloco.env.randomize.randomization_fn` with
        ``env.config.dr``).
      record: unbatched ``state -> pytree`` stored per step (default: nothing).
      freeze: hold a terminated env at its terminal state (False: step it on).
      init_noise: None resets each env with its key as is; a half-width (rad, 0 allowed) splits the
        key into a reset and a perturbation key and offsets every joint from the home pose by
        U[-init_noise, init_noise] (the newest observation frame follows).
    """
    record = record or _record_fn(())

    def reset_one(key, command):
        if init_noise is None:
            s = env.reset(key)
        else:
            k_reset, k_pert = jax.random.split(key)
            s = env.reset(k_reset)
            d = s.pipeline_state
            dq = jax.random.uniform(k_pert, (12,), minval=-init_noise, maxval=init_noise)
            # No mjx.forward here: the first env.step recomputes all kinematics from qpos, and the
            # controllers read only qpos/qvel/obs (saves a second forward pass in the compiled init).
            d = d.replace(qpos=d.qpos.at[7:19].add(dq))
            # The newest observation frame holds joint angles − home at [7:19] (env observation layout:
            # yaw rate (1), gravity (3), command (3), joints (12), ...); keep it consistent with the pose.
            s = s.replace(pipeline_state=d, obs=s.obs.at[7:19].add(dq))
        return s if command is None else env.with_command(s, command)

    # With DR, a batched model (one friction and kp per env) travels in the carry; without, None.
    in_axes = None
    if dr:
        _, in_axes = randomization_fn(env.sys, jax.random.split(jax.random.PRNGKey(0), batch), env.config.dr)
    v_reset = jax.vmap(on_model(env, reset_one), in_axes=(in_axes, 0, 0))
    v_step = jax.vmap(on_model(env, env.step), in_axes=(in_axes, 0, 0))
    v_record = jax.vmap(record)

    def init(consts, keys, commands, dr_keys):
        sys_v = randomization_fn(env.sys, dr_keys, env.config.dr)[0] if dr else None
        state = v_reset(sys_v, keys, commands)
        return Carry(state, actor.init(consts, keys, commands, state), jnp.ones((batch,), bool), sys_v)

    def one(consts, sys_v, c, key):
        state, actor_state, alive = c
        actor_state2, action = actor.act(consts, actor_state, state, key)
        state2 = v_step(sys_v, state, action)
        done = state2.done > 0.5
        if freeze:
            keep = lambda new, old: jax.tree_util.tree_map(  # noqa: E731
                lambda a, b: jnp.where(alive.reshape((-1,) + (1,) * (a.ndim - 1)), a, b), new, old)
            state2, actor_state2 = keep(state2, state), keep(actor_state2, actor_state)
        out = Steps(v_record(state2), done & alive, alive)
        return (state2, actor_state2, alive & ~done), out

    def run_chunk(consts, carry, keys):
        (state, actor_state, alive), out = jax.lax.scan(
            lambda c, k: one(consts, carry.sys, c, k), (carry.state, carry.actor_state, carry.alive), keys,
            length=chunk)
        return Carry(state, actor_state, alive, carry.sys), out

    return Runner(jax.jit(init), jax.jit(run_chunk), batch, chunk)


def runner(env, actor: Actor, batch: int, chunk: int, **options) -> Runner:
    """:func:`make_runner`, cached on the env object for its lifetime.

    The cache key is (actor signature, or the actor itself without one, batch, chunk, options), so
    actors of equal signature share one compile; pass records from :func:`record_fields` (or other
    long-lived functions) to hit it.
    """
    cache = _cache(env)
    sig = actor.signature if actor.signature is not None else actor
    key = (sig, batch, chunk, tuple(sorted(options.items())))
    if key not in cache:
        cache[key] = make_runner(env, actor, batch, chunk, **options)
    return cache[key]


def _cache(env) -> dict:
    """The env's runners (an attribute of the env, so they live and die with it)."""
    return env.__dict__.setdefault("_specloco_runners", {})


def run(runner: Runner, carry: Carry, steps: int, *, consts: Any = None,
        step_keys: Callable[[int], jax.Array] | None = None,
        on_chunk: Callable[[int], None] | None = None) -> tuple[Carry, Steps]:
    """Run ``steps`` control steps in chunks and gather the outputs on the host.

    Args:
      runner: the runner.
      carry: from ``runner.init`` (or a previous call).
      steps: T; the last chunk's surplus steps are run and dropped.
      consts: the actor's consts.
      step_keys: ``chunk index -> keys [chunk, 2]``, the actor's per-step keys (None: no keys).
      on_chunk: called after each chunk with the number of its steps counted in T.

    Returns:
      (the carry after the last chunk, :class:`Steps` of NumPy arrays [T, B, ...]).
    """
    chunk = runner.chunk
    outs = []
    for c in range(-(-steps // chunk)):
        carry, out = runner.run_chunk(consts, carry, None if step_keys is None else step_keys(c))
        outs.append(jax.device_get(out))
        if on_chunk is not None:
            on_chunk(min(chunk, steps - c * chunk))
    return carry, jax.tree_util.tree_map(lambda *xs: np.concatenate(xs, 0)[:steps], *outs)
