"""Closed-loop rollouts of the scripted expert outside the env, and their protocol metrics.

The tuner (``scripts/tune_scripted.py``), the expert's tests and its protocol tables run the controller
of :mod:`specloco.experts.scripted` on the raw robot model, without the joystick env: no observation
noise, domain randomisation or pushes, every rollout starting at ``home`` with its joint angles
perturbed by U(-perturb, perturb) rad. Joint targets are ``home + action_scale * action`` clipped to
the env's joint window, and a rollout ends by the env's termination rule,
:func:`specloco.env.termination.terminated` (upside down, a joint outside the window, torso below the
env's minimum height, a non-finite qpos or qvel).

Two engines run the same loop (:func:`rollout`): ``c``, MuJoCo C stepped from Python with the
controller jit-called once per control step for all rollouts, and ``mjx``, the MJX physics on the
rollout engine (:mod:`specloco.env.rollout`), the engine that collection and evaluation use.
:func:`rollout_params` is the C loop with one explicit parameter vector per rollout (the tuner's path).
:func:`summarize` turns either's output into the protocol's metrics (paper: warm-up 50, +-15 % success).
"""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from brax.envs.base import State
from mujoco import mjx

from specloco.catalog import CONTACT_THRESHOLD
from specloco.env import rollout as engine
from specloco.env import signals as sig
from specloco.env.termination import terminated
from specloco.experts.actors import scripted_actor
from specloco.experts.errors import ExpertError
from specloco.experts.scripted import ScriptedExpert, controller_step, init_state
from specloco.robot import constants as C
from specloco.robot.model import foot_geom_ids, home_key_id

ENGINES: tuple[str, ...] = ("c", "mjx")
"""The engines of :func:`rollout`: MuJoCo C from Python, or MJX on the rollout engine."""

CONTACT_PATTERNS: tuple[str, ...] = (
    "flight", "front_only", "hind_only", "diagonal_only", "lateral_only", "single_diag_mix", "three_plus",
)


# ---------------------------------------------------------------------------------------------
# The rollouts
# ---------------------------------------------------------------------------------------------
def rollout(
    model,
    vx: float | Sequence[float],
    steps: int = 500,
    seed: int = 0,
    perturb: float = 0.05,
    n: int = 1,
    expert: ScriptedExpert | None = None,
    *,
    engine: str = "c",
    vy: float = 0.0,
    wz: float = 0.0,
    stop_on_done: bool = True,
) -> dict[str, np.ndarray]:
    """``n`` closed-loop rollouts of the scripted expert side by side (no DR, no pushes).

    Args:
        model: a ``mujoco.MjModel`` (its timestep's substeps make a 0.02 s control step).
        vx: commanded forward speed, scalar or (n,).
        steps: control steps.
        seed: seed of the initial perturbations (``numpy`` for ``c``, ``jax.random`` for ``mjx``, so
            the two engines start from different perturbations).
        perturb: joint perturbation half-width, rad.
        n: number of rollouts.
        expert: controller (default ``ScriptedExpert()``).
        engine: ``c`` or ``mjx`` (see the module docstring).
        vy, wz: lateral speed and yaw-rate commands.
        stop_on_done: stop stepping a rollout once it terminates (its arrays then repeat the last
            values); ``mjx`` always does.

    Returns:
        dict with ``vx_body (n, T)``, ``vy_body (n, T)``, ``wz (n, T)`` (body yaw rate),
        ``alive (n, T)`` (True while not terminated, after the step),
        ``contacts (n, T, 4)`` in ``C.FEET`` order (FL, FR, HL, HR), ``height (n, T)``,
        ``pitch (n, T)``, ``power (n, T)`` (sum |tau * qdot|, W), ``path (n,)`` planar path length
        (m), ``saturation (n,)`` share of action entries at +-1 (NaN for ``mjx``), ``cmd (n,)`` and,
        for ``c``, ``actions (n, T, 12)``.

    Raises:
        ExpertError: an unknown engine, or ``stop_on_done=False`` with ``mjx``.
    """
    if engine not in ENGINES:
        raise ExpertError(f"unknown rollout engine {engine!r}; use one of {', '.join(ENGINES)}")
    expert = expert or ScriptedExpert()
    if engine == "mjx":
        if not stop_on_done:
            raise ExpertError("the MJX rollout always freezes a terminated rollout "
                              "(stop_on_done=False needs engine 'c')")
        return _rollout_mjx(model, vx, steps, seed, perturb, n, expert, vy, wz)
    vx_arr = np.broadcast_to(np.asarray(vx, dtype=np.float64), (n,)).copy()
    cmd = np.stack([vx_arr, np.full(n, vy), np.full(n, wz)], -1).astype(np.float32)
    state = jax.vmap(expert.init, in_axes=(None, 0))(None, jnp.asarray(cmd))
    return _run_c(model, expert.batched_act_with_info, state, cmd, steps, seed, perturb, expert.action_scale,
                  stop_on_done)


def rollout_params(
    model,
    pvecs: np.ndarray,
    gait_id: int | Sequence[int],
    vx: float | Sequence[float],
    steps: int = 500,
    seed: int = 0,
    perturb: float = 0.05,
    action_scale: float = 0.3,
    stop_on_done: bool = True,
) -> dict[str, np.ndarray]:
    """The ``c`` loop of :func:`rollout` with one explicit parameter vector per rollout (the tuner's path).

    Args:
        pvecs: (n, P) parameter vectors in ``PARAM_NAMES`` order.
        gait_id: gait index (scalar or (n,)).
        vx: command per rollout (scalar or (n,)).
        action_scale: rad per unit action.

    Returns:
        the keys of :func:`rollout` for ``c``.
    """
    pvecs = jnp.asarray(pvecs, jnp.float32)
    n = pvecs.shape[0]
    gid = jnp.broadcast_to(jnp.asarray(gait_id, jnp.int32), (n,))
    vx_arr = np.broadcast_to(np.asarray(vx, dtype=np.float64), (n,)).copy()
    cmd = np.stack([vx_arr, np.zeros(n), np.zeros(n)], -1).astype(np.float32)
    inner = _param_act(float(action_scale))
    act = lambda st, qp, qv, c: inner(pvecs, gid, st, qp, qv, c)  # noqa: E731
    state = jax.vmap(init_state)(jnp.asarray(cmd))
    return _run_c(model, act, state, cmd, steps, seed, perturb, action_scale, stop_on_done)


@functools.lru_cache(maxsize=None)
def _param_act(action_scale: float):
    """The batched, jitted :func:`~specloco.experts.scripted.controller_step` (one compile per action scale)."""
    return jax.jit(jax.vmap(lambda p, g, st, qp, qv, c: controller_step(p, g, action_scale, st, qp, qv, c)))


def _run_c(model, act, state, cmd, steps, seed, perturb, action_scale, stop_on_done):
    """The MuJoCo C loop: ``act(state, qpos [n, 19], qvel [n, 18], cmd [n, 3]) -> (state, actions, info)``."""
    n = cmd.shape[0]
    rng = np.random.default_rng(seed)
    substeps = max(1, int(round(C.CTRL_DT / model.opt.timestep)))
    key = home_key_id(model)
    datas = []
    for _ in range(n):
        d = mujoco.MjData(model)
        mujoco.mj_resetDataKeyframe(model, d, key)
        d.qpos[7:] += rng.uniform(-perturb, perturb, size=12)
        d.ctrl[:] = C.HOME_CTRL
        mujoco.mj_forward(model, d)
        datas.append(d)
    foot_ids = foot_geom_ids(model)
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
    alive = np.ones(n, bool)
    out = {
        "vx_body": np.zeros((n, steps)),
        "vy_body": np.zeros((n, steps)),
        "wz": np.zeros((n, steps)),
        "alive": np.zeros((n, steps), bool),
        "contacts": np.zeros((n, steps, 4), bool),
        "height": np.zeros((n, steps)),
        "pitch": np.zeros((n, steps)),
        "power": np.zeros((n, steps)),
        "actions": np.zeros((n, steps, 12), np.float32),
    }
    path = np.zeros(n)
    qpos = np.zeros((n, model.nq), np.float32)
    qvel = np.zeros((n, model.nv), np.float32)
    cmd_j = jnp.asarray(cmd)
    for t in range(steps):
        for i, d in enumerate(datas):
            qpos[i] = d.qpos
            qvel[i] = d.qvel
        state, action, _ = act(state, qpos, qvel, cmd_j)
        action = np.asarray(action, dtype=np.float64)
        out["actions"][:, t] = action
        ctrl = np.clip(C.HOME_JOINTS + action_scale * action, C.ENV_JOINT_LOWER, C.ENV_JOINT_UPPER)
        for i, d in enumerate(datas):
            if not alive[i] and stop_on_done:
                for k in ("vx_body", "vy_body", "wz", "height", "pitch", "contacts"):
                    out[k][i, t] = out[k][i, t - 1]
                continue
            xy0 = d.qpos[:2].copy()
            d.ctrl[:] = ctrl[i]
            mujoco.mj_step(model, d, nstep=substeps)
            path[i] += float(np.hypot(*(d.qpos[:2] - xy0)))
            Rm = d.xmat[torso].reshape(3, 3)
            out["vx_body"][i, t] = float(Rm[:, 0] @ d.qvel[:3])
            out["vy_body"][i, t] = float(Rm[:, 1] @ d.qvel[:3])
            out["wz"][i, t] = float(d.qvel[5])
            out["height"][i, t] = d.qpos[2]
            out["pitch"][i, t] = float(np.arcsin(np.clip(-Rm[2, 0], -1.0, 1.0)))
            out["power"][i, t] = float(np.sum(np.abs(d.actuator_force * d.qvel[6:])))
            out["contacts"][i, t] = d.geom_xpos[foot_ids, 2] - C.FOOT_RADIUS <= CONTACT_THRESHOLD
            if terminated(d.qpos, d.qvel, Rm[2, 2]):
                alive[i] = False
        out["alive"][:, t] = alive
    out["path"] = path
    out["cmd"] = cmd[:, 0].astype(np.float64)
    out["saturation"] = np.mean(np.abs(out["actions"]) >= 0.999, axis=(1, 2))
    return out


class _PhysicsLoop:
    """The closed loop of the ``c`` engine in MJX, as an env of the rollout engine: raw physics of
    ``model``, joint targets ``home + action_scale * action`` clipped to the joint window (actions
    themselves unclipped), the env's :func:`~specloco.env.termination.terminated`, and the planar path length in
    ``info["path"]``. ``reset`` takes the initial joint offsets (12,) where an env takes a key."""

    def __init__(self, model, action_scale: float):
        self.sys = mjx.put_model(model)
        self._home_qpos = jnp.asarray(model.key_qpos[home_key_id(model)], jnp.float32)
        self._substeps = max(1, int(round(C.CTRL_DT / model.opt.timestep)))
        self.torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
        self.foot_ids = jnp.asarray(foot_geom_ids(model))
        self._lower, self._upper = jnp.asarray(C.ENV_JOINT_LOWER), jnp.asarray(C.ENV_JOINT_UPPER)
        self._home_j = jnp.asarray(C.HOME_JOINTS, jnp.float32)
        self._scale = action_scale

    def reset(self, dq):
        d = mjx.make_data(self.sys)
        d = mjx.forward(self.sys, d.replace(qpos=self._home_qpos.at[7:].add(dq), ctrl=self._home_j))
        zero = jnp.zeros((), jnp.float32)
        return State(pipeline_state=d, obs=jnp.zeros((0,), jnp.float32), reward=zero, done=zero, metrics={},
                     info={"command": jnp.zeros(3, jnp.float32), "path": zero})

    def with_command(self, state, command):
        return state.replace(info={**state.info, "command": command})

    def step(self, state, action):
        d = state.pipeline_state
        ctrl = jnp.clip(self._home_j + self._scale * action, self._lower, self._upper)
        d2 = jax.lax.fori_loop(0, self._substeps, lambda _, dd: mjx.step(self.sys, dd), d.replace(ctrl=ctrl))
        done = terminated(d2.qpos, d2.qvel, d2.xmat[self.torso][2, 2])
        path = state.info["path"] + jnp.linalg.norm(d2.qpos[:2] - d.qpos[:2])
        return state.replace(pipeline_state=d2, done=done.astype(jnp.float32), info={**state.info, "path": path})

    def record(self, state):
        """What the ``c`` loop records, through :mod:`specloco.env.signals` where that gives the same
        numbers: the body-frame velocity and the pitch of the torso's ``xmat`` (the ``c`` loop's frame,
        not the env's quaternion), and the ``c`` loop's own contact rule (foot geoms, ``<=``)."""
        d = state.pipeline_state
        rm = d.xmat[self.torso]
        v = sig.body_linear_velocity(d, rm)
        return {
            "vx_body": v[0],
            "vy_body": v[1],
            "wz": d.qvel[5],
            "contacts": d.geom_xpos[self.foot_ids, 2] - C.FOOT_RADIUS <= CONTACT_THRESHOLD,
            "height": d.qpos[2],
            "pitch": sig.roll_pitch(rm)[1],
            "power": jnp.sum(jnp.abs(d.actuator_force * d.qvel[6:])),
        }


def _rollout_mjx(model, vx, steps, seed, perturb, n, expert, vy, wz) -> dict[str, np.ndarray]:
    """The ``mjx`` engine of :func:`rollout`: a terminated rollout is frozen at its last state."""
    loop = _PhysicsLoop(model, expert.action_scale)
    vx_arr = jnp.broadcast_to(jnp.asarray(vx, jnp.float32), (n,))
    cmd = jnp.stack([vx_arr, jnp.full(n, vy, jnp.float32), jnp.full(n, wz, jnp.float32)], -1)
    noise = jax.random.uniform(jax.random.PRNGKey(seed), (n, 12), minval=-perturb, maxval=perturb)
    r = engine.make_runner(loop, scripted_actor(expert=expert), n, steps, record=loop.record)
    carry, steps_out = engine.run(r, r.init(None, noise, cmd, None), steps)
    out = {k: np.swapaxes(v, 0, 1) for k, v in steps_out.record.items()}
    out["alive"] = np.swapaxes(steps_out.alive & ~steps_out.done, 0, 1)
    out["path"] = np.asarray(carry.state.info["path"])
    out["cmd"] = np.asarray(vx_arr, np.float64)
    out["saturation"] = np.full(n, np.nan)
    return out


# ---------------------------------------------------------------------------------------------
# Metrics
# ---------------------------------------------------------------------------------------------
def contact_shares(contacts: np.ndarray, valid: np.ndarray | None = None) -> dict[str, float]:
    """Share of steps in each contact pattern.

    Args:
        contacts: (..., 4) booleans in ``C.FEET`` order (FL, FR, HL, HR).
        valid: optional (...) mask of steps to count.

    Returns:
        dict pattern -> share: ``flight`` (no foot), ``front_only`` / ``hind_only`` (a non-empty
        subset of that pair and nothing else), ``diagonal_only`` (exactly FL+HR or FR+HL),
        ``lateral_only`` (exactly FL+HL or FR+HR), ``three_plus`` (3 or 4 feet), and
        ``single_diag_mix`` for the rest (never occurs with four feet: kept for completeness).
    """
    c = np.asarray(contacts, bool).reshape(-1, 4)
    m = np.ones(len(c), bool) if valid is None else np.asarray(valid, bool).reshape(-1)
    c = c[m]
    fl, fr, hl, hr = c[:, 0], c[:, 1], c[:, 2], c[:, 3]
    n = c.sum(1)
    front = (fl | fr) & ~hl & ~hr
    hind = (hl | hr) & ~fl & ~fr
    diag = (n == 2) & ((fl & hr) | (fr & hl))
    lat = (n == 2) & ((fl & hl) | (fr & hr))
    cats = {
        "flight": n == 0,
        "front_only": front,
        "hind_only": hind,
        "diagonal_only": diag,
        "lateral_only": lat,
        "three_plus": n >= 3,
    }
    total = max(len(c), 1)
    shares = {k: float(np.sum(v)) / total for k, v in cats.items()}
    shares["single_diag_mix"] = max(0.0, 1.0 - sum(shares.values()))
    return {k: shares[k] for k in CONTACT_PATTERNS}


def summarize(out: Mapping[str, np.ndarray], warmup: int = 50, tol: float = 0.15) -> dict[str, Any]:
    """Protocol metrics of :func:`rollout` output (paper: warm-up 50, +-15 % success).

    Returns:
        dict with survival, success (shares), mean_vx (over survivors' post-warm-up steps; all
        rollouts when none survive), cot, saturation, the contact shares over alive post-warm-up steps
        and the dominant pattern.
    """
    alive = out["alive"]
    survived = alive[:, -1]
    cmd = np.asarray(out["cmd"])
    vx_mean = out["vx_body"][:, warmup:].mean(1)
    success = survived & (np.abs(vx_mean - cmd) <= tol * np.abs(cmd))
    sel = survived if survived.any() else np.ones_like(survived)
    valid = np.zeros(alive.shape, bool)
    valid[:, warmup:] = alive[:, warmup:]
    shares = contact_shares(out["contacts"], valid)
    energy = (out["power"] * alive).sum(1) * C.CTRL_DT
    cot = energy / (C.TOTAL_MASS * C.GRAVITY * np.maximum(out["path"], 1e-6))
    return {
        "survival": float(survived.mean()),
        "success": float(success.mean()),
        "mean_vx": float(vx_mean[sel].mean()),
        "cot": float(np.mean(cot[sel])),
        "saturation": float(np.mean(out["saturation"])),
        "shares": shares,
        "dominant": max(shares, key=shares.get),
    }
