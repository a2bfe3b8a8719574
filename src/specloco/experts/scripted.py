"""A model-based scripted gait controller for specloco's Barkour vB (no learned weights).

The controller is written as pure JAX functions of the raw simulator state (``qpos (19,)``,
``qvel (18,)``) and the joystick command ``(vx, vy, wz)``, so the same code runs

* batched in MJX (``jax.vmap(expert.act)`` over ``mjx.Data`` fields), like a policy, and
* jit-called once per control step from a MuJoCo C loop (:func:`specloco.experts.tuning.rollout`), for
  tuning and tests.

How one control step (0.02 s) is computed
-----------------------------------------
1. **Phase clock.** A global phase ``phi`` advances by ``freq * dt``; leg *i* runs at
   ``phi + offset_i`` with the gait's offsets (walking-trot / trot: diagonal pairs half a cycle
   apart; bound: front pair, then hind pair ``fh_offset`` later). A leg is in stance while its phase
   is below the duty factor.
2. **Foot trajectories** in a gravity-aligned, heading-aligned frame attached to each leg's
   abduction axis: in stance the foot moves backwards at the commanded speed (step length
   ``step_gain * v_des * T_stance``), in swing it follows a cycloid forward with a raised-cosine lift.
   The touchdown point carries a Raibert term ``k_raibert * (v_filtered - v_des)``; the offset it
   had at touchdown decays to zero over the following stance, so targets stay continuous.
   Expressing the targets in the level frame and rotating them into the body frame levels the body
   kinematically (each hip is asked to stay ``body_h`` above its foot).
3. **Analytic inverse kinematics** per leg (abduction, then a planar hip/knee two-link;
   :mod:`specloco.robot.kinematics`).
4. **Feed-forward through the leg Jacobian.** The servo is a soft position loop (kp = 35 N m/rad)
   that lags badly under load. Each stance leg is assigned a desired ground-reaction force —
   its share of body weight, forward thrust for the commanded speed and the velocity error, and a
   virtual-model pitch/roll moment — and the joint targets are offset by ``-J(q)^T F / kp`` so the
   servo produces that torque at the planned pose.
5. **Lag compensation.** Targets are planned ``lead`` seconds ahead, the tracking error
   ``q_des - q`` is amplified by ``k_amp`` and the passive joint damping at the planned joint
   velocity is compensated (``k_dq``).
6. **Action.** ``a = clip((q_target - home) / action_scale, -1, 1)`` after clipping ``q_target`` to
   the env's joint window, exactly the interface policies use (``action_scale`` 0.3 by default).

Parameters live per gait at a few tuned speeds (``scripted_params.json``, produced offline by
``scripts/tune_scripted.py`` with CMA-ES) and are interpolated linearly in ``|vx_cmd|`` between them
(clamped at the ends of each gait's table). Table layout::

    {"format": "specloco-scripted-params/1",
     "gaits": {"trot": {"knots": [{"speed": 1.0, "params": {"freq": 3.8, ...}, "tuning": {...}}, ...]},
               ...}}

Parameters missing from a knot take ``DEFAULT_PARAMS[gait]``.

Action range. The env's interface (targets within home +- 0.3 rad) is tight for this robot: the
tuned controller drives 11-22 % of the action entries to +-1 in the walking trot, 38-50 % in the
trot and about 48 % in the bound (mostly the hips at the ends of the stroke and the knees at full
extension). It still meets its targets with the default ``action_scale`` 0.3, so no override is
needed; ``action_scale`` exists for experiments and must then match the env's scale.

Known limits: the bound's speed saturates at about 1.74-1.76 m/s (commands 1.9-2.1); yaw-rate
commands are tracked weakly (the table was tuned with vy = wz = 0).

Usage in MJX (unbatched functions, vmapped by the caller)::

    expert = ScriptedExpert()
    ctrl = jax.vmap(expert.init)(keys, commands)                       # commands (B, 3)
    ctrl, action = jax.vmap(expert.act)(ctrl, data.qpos, data.qvel, commands)
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import os
from pathlib import Path
from typing import Any, Mapping

import jax
import jax.numpy as jnp
import numpy as np

from specloco.env.signals import quat_to_mat
from specloco.experts.errors import ExpertError
from specloco.robot import constants as C
from specloco.robot.constants import GRAVITY
from specloco.robot.kinematics import ABD_ANCHOR, HIP_X, LATERAL, SIDE, foot_positions_body, leg_ik, leg_jacobians
from specloco.vocab import GAITS, REGIME_THRESHOLDS

_LR_OFFSET = {"walking_trot": 0.5, "trot": 0.5, "bound": 0.0}
"""Phase offset of the right legs relative to the left legs, per gait."""

PARAM_NAMES: tuple[str, ...] = (
    "freq",  # gait frequency, Hz
    "duty",  # stance share of the cycle
    "step_gain",  # stance travel = step_gain * v_des * T_stance
    "swing_h",  # swing apex above the stance line, m
    "body_h",  # planned abduction-axis height above the feet, m
    "x_nom",  # neutral foot x relative to the hip axis, m (forward +)
    "y_nom",  # extra outward foot offset, m
    "k_raibert",  # touchdown shift per m/s of velocity error, s
    "k_grav",  # share of body weight carried by the feed-forward
    "k_thrust",  # forward ground force per m/s of command (whole body), N s/m
    "kv_thrust",  # forward ground force per m/s of velocity error (whole body), N s/m
    "kp_pitch",  # virtual pitch stiffness, N m/rad
    "kd_pitch",  # virtual pitch damping, N m s/rad
    "kp_roll",  # virtual roll stiffness, N m/rad
    "kd_roll",  # virtual roll damping, N m s/rad
    "k_amp",  # amplification of the joint tracking error
    "lead",  # planning lead, s
    "k_dq",  # compensation of joint damping at the planned joint velocity (1 = full)
    "k_int",  # integral gain of the speed error added to v_des, 1/s
    "fh_offset",  # phase of the hind legs relative to the front legs (trot: 0.5)
    "pitch_ref",  # desired body pitch, rad (nose down +)
    "k_height",  # vertical force per m of base-height error (whole body), N/m
    "kh_pitch",  # stance-hip torque per rad of pitch error (attitude servo through the hips), N m/rad
    "kh_pitch_d",  # stance-hip torque per rad/s of pitch rate, N m s/rad
    "ramp_t",  # time over which the commanded speed is ramped in after init(), s
)

DEFAULT_PARAMS: dict[str, dict[str, float]] = {
    "walking_trot": dict(
        freq=2.5, duty=0.6, step_gain=1.0, swing_h=0.06, body_h=0.25, x_nom=0.0, y_nom=0.0,
        k_raibert=0.05, k_grav=1.0, k_thrust=0.0, kv_thrust=20.0, kp_pitch=60.0, kd_pitch=4.0,
        kp_roll=60.0, kd_roll=4.0, k_amp=0.5, lead=0.02, k_dq=1.0, k_int=0.5, fh_offset=0.5,
        pitch_ref=0.0, k_height=0.0, kh_pitch=0.0, kh_pitch_d=0.0, ramp_t=0.4,
    ),
    "trot": dict(
        freq=3.0, duty=0.5, step_gain=1.0, swing_h=0.07, body_h=0.25, x_nom=0.0, y_nom=0.0,
        k_raibert=0.05, k_grav=1.0, k_thrust=0.0, kv_thrust=20.0, kp_pitch=60.0, kd_pitch=4.0,
        kp_roll=60.0, kd_roll=4.0, k_amp=0.5, lead=0.02, k_dq=1.0, k_int=0.5, fh_offset=0.5,
        pitch_ref=0.0, k_height=0.0, kh_pitch=0.0, kh_pitch_d=0.0, ramp_t=0.4,
    ),
    "bound": dict(
        freq=3.0, duty=0.4, step_gain=1.0, swing_h=0.07, body_h=0.25, x_nom=0.0, y_nom=0.0,
        k_raibert=0.05, k_grav=1.0, k_thrust=0.0, kv_thrust=20.0, kp_pitch=60.0, kd_pitch=4.0,
        kp_roll=60.0, kd_roll=4.0, k_amp=0.5, lead=0.02, k_dq=1.0, k_int=0.5, fh_offset=0.5,
        pitch_ref=0.0, k_height=0.0, kh_pitch=0.0, kh_pitch_d=0.0, ramp_t=0.4,
    ),
}

PARAMS_PATH: Path = Path(__file__).with_name("scripted_params.json")
TABLE_FORMAT = "specloco-scripted-params/1"

_HOME = jnp.asarray(C.HOME_JOINTS, dtype=jnp.float32)
_LOWER = jnp.asarray(C.ENV_JOINT_LOWER, dtype=jnp.float32)
_UPPER = jnp.asarray(C.ENV_JOINT_UPPER, dtype=jnp.float32)
_DT = C.CTRL_DT
_VEL_FILTER_TAU = 0.1  # s, low-pass on the measured base velocity used for feedback
_K_YAW = 0.5  # yaw-rate feedback added to the commanded yaw rate (larger gains oscillate)


# ---------------------------------------------------------------------------------------------
# Parameter table
# ---------------------------------------------------------------------------------------------
@dataclasses.dataclass(frozen=True)
class ParamTable:
    """Per-gait parameter knots.

    Attributes:
        speeds: (3, K) knot speeds |vx| per gait (padded by repeating the last knot).
        values: (3, K, P) parameter values at the knots, ``P = len(PARAM_NAMES)``.
    """

    speeds: np.ndarray
    values: np.ndarray

    @staticmethod
    def from_dict(table: Mapping[str, Any], where: str = "<dict>") -> "ParamTable":
        """Build from the JSON layout ``{"gaits": {gait: {"knots": [{"speed", "params"}]}}}``."""
        gaits = table.get("gaits")
        if not isinstance(gaits, Mapping):
            raise ExpertError(f"{where}: expected a 'gaits' mapping, got {type(gaits).__name__}")
        unknown = set(gaits) - set(GAITS)
        if unknown:
            raise ExpertError(f"{where}: unknown gait(s) {sorted(unknown)}; expected a subset of {list(GAITS)}")
        per_gait = []
        for gait in GAITS:
            knots = gaits.get(gait, {}).get("knots") or [{"speed": _default_speed(gait), "params": {}}]
            rows = []
            for k, knot in enumerate(knots):
                bad = set(knot.get("params", {})) - set(PARAM_NAMES)
                if bad:
                    raise ExpertError(f"{where}: gait {gait!r} knot {k}: unknown parameter(s) {sorted(bad)}")
                merged = {**DEFAULT_PARAMS[gait], **knot.get("params", {})}
                try:
                    speed = float(knot["speed"])
                    vals = [float(merged[n]) for n in PARAM_NAMES]
                except (KeyError, TypeError, ValueError) as err:
                    raise ExpertError(f"{where}: gait {gait!r} knot {k}: bad entry ({err})") from None
                if not all(math.isfinite(v) for v in vals + [speed]):
                    raise ExpertError(f"{where}: gait {gait!r} knot {k}: non-finite value")
                rows.append((speed, vals))
            rows.sort(key=lambda r: r[0])
            per_gait.append(rows)
        width = max(len(r) for r in per_gait)
        speeds = np.zeros((len(GAITS), width))
        values = np.zeros((len(GAITS), width, len(PARAM_NAMES)))
        for g, rows in enumerate(per_gait):
            rows = rows + [rows[-1]] * (width - len(rows))
            for k, (s, v) in enumerate(rows):
                speeds[g, k] = s + 1e-6 * k if k and s <= speeds[g, k - 1] else s
                values[g, k] = v
        return ParamTable(speeds, values)

    @staticmethod
    def load(path: str | os.PathLike | None = None) -> "ParamTable":
        """Load a table file (default: the bundled ``scripted_params.json``; defaults if absent)."""
        p = Path(path) if path is not None else PARAMS_PATH
        if not p.exists():
            if path is not None:
                raise ExpertError(f"scripted parameter table not found: {p}")
            return ParamTable.from_dict({"gaits": {}})
        try:
            data = json.loads(p.read_text())
        except (OSError, json.JSONDecodeError) as err:
            raise ExpertError(f"cannot read scripted parameter table {p}: {err}") from None
        return ParamTable.from_dict(data, where=str(p))

    def params_at(self, gait_id, speed) -> jax.Array:
        """(P,) parameters of gait ``gait_id`` interpolated at ``speed`` (|vx|), traceable."""
        speeds = jnp.asarray(self.speeds, dtype=jnp.float32)[gait_id]
        values = jnp.asarray(self.values, dtype=jnp.float32)[gait_id]
        return jax.vmap(lambda col: jnp.interp(speed, speeds, col), in_axes=1)(values)


def _default_speed(gait: str) -> float:
    return {"walking_trot": 0.5, "trot": 1.0, "bound": 1.9}[gait]


def gait_index(speed) -> jax.Array:
    """Gait index from |vx_cmd| (0 walking_trot <= 0.7 < 1 trot <= 1.7 < 2 bound); traceable."""
    s = jnp.abs(speed)
    lo, hi = REGIME_THRESHOLDS
    return jnp.where(s <= lo, 0, jnp.where(s <= hi, 1, 2))


def gait_offsets(gait_id, fh_offset) -> jax.Array:
    """(4,) phase offsets in leg order (FL, HL, FR, HR) for a gait index and front-hind offset."""
    lr = jnp.asarray([_LR_OFFSET[g] for g in GAITS], dtype=jnp.float32)[gait_id]
    return jnp.stack([0.0 * lr, fh_offset, lr, lr + fh_offset]) % 1.0


# ---------------------------------------------------------------------------------------------
# The controller
# ---------------------------------------------------------------------------------------------
def init_state(command) -> dict[str, jax.Array]:
    """Controller state after a reset (pytree of float32 arrays)."""
    del command
    return {
        "phase": jnp.zeros((), jnp.float32),
        "td_off": jnp.zeros((4, 2), jnp.float32),
        "stance": jnp.ones((4,), jnp.float32),
        "v_filt": jnp.zeros((2,), jnp.float32),
        "v_int": jnp.zeros((), jnp.float32),
        "t": jnp.zeros((), jnp.float32),
    }


def _unpack(p: jax.Array) -> dict[str, jax.Array]:
    return {n: p[i] for i, n in enumerate(PARAM_NAMES)}


def controller_step(
    pvec: jax.Array,
    gait_id: jax.Array,
    action_scale: float,
    state: Mapping[str, jax.Array],
    qpos: jax.Array,
    qvel: jax.Array,
    command: jax.Array,
) -> tuple[dict[str, jax.Array], jax.Array, dict[str, jax.Array]]:
    """One control step. Pure, unbatched, jit/vmap-able.

    Args:
        pvec: (P,) parameters in ``PARAM_NAMES`` order (:meth:`ScriptedExpert.params`, or the tuner's).
        gait_id: () gait index (0 walking_trot, 1 trot, 2 bound).
        action_scale: rad per unit action (the env's 0.3 unless overridden).
        state: controller state from :func:`init_state` / a previous step.
        qpos: (19,) MuJoCo qpos (free joint, then 12 joints in ``C.LEGS`` order).
        qvel: (18,) MuJoCo qvel.
        command: (3,) vx, vy (body/heading frame, m/s), wz (rad/s).

    Returns:
        (new_state, action (12,) in [-1, 1], info) where info holds the joint targets and the
        planned stance flags (4,) in leg order.
    """
    command = jnp.asarray(command, jnp.float32)
    qpos = jnp.asarray(qpos, jnp.float32)
    qvel = jnp.asarray(qvel, jnp.float32)
    vx_c, vy_c, wz_c = command[0], command[1], command[2]
    P = _unpack(jnp.asarray(pvec, jnp.float32))

    # --- base state
    R = quat_to_mat(qpos[3:7])
    yaw = jnp.arctan2(R[1, 0], R[0, 0])
    cy, sy = jnp.cos(yaw), jnp.sin(yaw)
    Rz = jnp.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    R_rp = Rz.T @ R  # torso -> level (heading) frame
    pitch = jnp.arcsin(jnp.clip(-R_rp[2, 0], -1.0, 1.0))
    roll = jnp.arctan2(R_rp[2, 1], R_rp[2, 2])
    v_h = Rz.T @ qvel[0:3]
    w_l = R_rp @ qvel[3:6]
    q = qpos[7:].reshape(4, 3)

    alpha = _DT / (_VEL_FILTER_TAU + _DT)
    v_filt = state["v_filt"] + alpha * (v_h[:2] - state["v_filt"])
    t = state["t"] + _DT
    ramp = jnp.clip(t / jnp.maximum(P["ramp_t"], _DT), 0.0, 1.0)
    v_cmd = jnp.stack([vx_c, vy_c]) * ramp
    v_int = jnp.clip(state["v_int"] + _DT * (v_cmd[0] - v_filt[0]), -1.0, 1.0)
    v_des = v_cmd + jnp.stack([P["k_int"] * v_int, 0.0])
    wz_des = wz_c * ramp + _K_YAW * (wz_c * ramp - w_l[2])

    # --- phase clock
    freq = jnp.maximum(P["freq"], 0.5)
    duty = jnp.clip(P["duty"], 0.2, 0.85)
    phase = (state["phase"] + freq * _DT) % 1.0
    offsets = gait_offsets(gait_id, P["fh_offset"])
    t_stance = duty / freq
    hip_xy = jnp.asarray(ABD_ANCHOR[:, :2]) + jnp.stack([jnp.asarray(HIP_X), 0.0 * jnp.asarray(HIP_X)], -1)
    # per-leg planar velocity of the ground under each hip (commanded body twist)
    v_leg = v_des[None, :] + wz_des * jnp.stack([-hip_xy[:, 1], hip_xy[:, 0]], -1)
    step = P["step_gain"] * t_stance * v_leg  # (4, 2) stance travel
    raib = jnp.clip(P["k_raibert"] * (v_filt - v_des), -0.12, 0.12)  # (2,)

    nominal = jnp.stack(
        [jnp.asarray(HIP_X) + P["x_nom"], SIDE * (jnp.asarray(LATERAL) + P["y_nom"])], -1
    )  # (4, 2) relative to the abduction anchor

    def plan(ph_global, td_off):
        """Desired feet (4, 3) in the level frame relative to the anchors, stance flags, s."""
        ph = (ph_global + offsets) % 1.0
        in_stance = ph < duty
        s_st = jnp.clip(ph / duty, 0.0, 1.0)
        s_sw = jnp.clip((ph - duty) / (1.0 - duty), 0.0, 1.0)
        st_xy = nominal + step * (0.5 - s_st)[:, None] + td_off * (1.0 - s_st)[:, None]
        lift = nominal - 0.5 * step
        land = nominal + 0.5 * step + raib[None, :]
        blend = s_sw - jnp.sin(2 * jnp.pi * s_sw) / (2 * jnp.pi)
        sw_xy = lift + (land - lift) * blend[:, None]
        sw_z = P["swing_h"] * 0.5 * (1.0 - jnp.cos(2 * jnp.pi * s_sw))
        xy = jnp.where(in_stance[:, None], st_xy, sw_xy)
        z = -P["body_h"] + jnp.where(in_stance, 0.0, sw_z)
        return jnp.concatenate([xy, z[:, None]], -1), in_stance, s_st

    # touchdown bookkeeping at the current (un-led) phase
    _, stance_now, _ = plan(phase, state["td_off"])
    touchdown = stance_now & (state["stance"] < 0.5)
    td_off = jnp.where(touchdown[:, None], raib[None, :], state["td_off"])

    lead_phase = phase + freq * P["lead"]

    def q_plan(ph_global):
        p_lvl, _, _ = plan(ph_global, td_off)
        p_body = p_lvl @ R_rp  # rows: R_rp^T p
        return leg_ik(p_body)

    q_des, dq_des_per_phase = jax.jvp(q_plan, (lead_phase,), (jnp.ones_like(lead_phase),))
    dq_des = dq_des_per_phase * freq
    _, stance_lead, s_lead = plan(lead_phase, td_off)

    # --- ground-reaction-force feed-forward (level frame), only on planned stance legs
    w = jnp.where(stance_lead, jnp.sin(jnp.pi * s_lead), 0.0)  # (4,)
    norm = 4.0 * duty * (2.0 / jnp.pi)  # mean of sum(w) over a cycle
    height = -jnp.mean(jnp.where(stance_now, (foot_positions_body(q) @ R_rp.T)[:, 2], -P["body_h"]))
    fz_tot = P["k_grav"] * C.TOTAL_MASS * GRAVITY + P["k_height"] * (P["body_h"] - height)
    fx_tot = P["k_thrust"] * v_des[0] + P["kv_thrust"] * (v_des[0] - v_filt[0])
    fy_tot = P["kv_thrust"] * (v_des[1] - v_filt[1])
    fz = fz_tot * w / norm
    fx = fx_tot * w / norm
    fy = fy_tot * w / norm
    # virtual-model moments: tau_y = -sum(x_i Fz_i), tau_x = sum(y_i Fz_i)
    lever = jnp.asarray(ABD_ANCHOR[:, :2]) + nominal
    m_pitch = -(P["kp_pitch"] * (pitch - P["pitch_ref"]) + P["kd_pitch"] * w_l[1])
    m_roll = -(P["kp_roll"] * roll + P["kd_roll"] * w_l[0])
    sxx = jnp.sum(w * lever[:, 0] ** 2) + 1e-3
    syy = jnp.sum(w * lever[:, 1] ** 2) + 1e-3
    fz = fz - m_pitch * w * lever[:, 0] / sxx + m_roll * w * lever[:, 1] / syy
    f_lvl = jnp.stack([fx, fy, fz], -1)  # (4, 3) force of the ground on each foot
    f_body = f_lvl @ R_rp  # rows: R_rp^T f
    J = leg_jacobians(q)
    tau_ff = -jnp.einsum("lij,li->lj", J, f_body)  # (4, 3)
    # attitude servo through the stance hips: a positive hip torque pitches the body nose down
    tau_hip = -(P["kh_pitch"] * (pitch - P["pitch_ref"]) + P["kh_pitch_d"] * w_l[1])
    tau_ff = tau_ff.at[:, 1].add(tau_hip * w / jnp.maximum(jnp.sum(w), 0.5))

    target = (
        q_des
        + tau_ff / C.KP
        + P["k_amp"] * (q_des - q)
        + P["k_dq"] * (C.KD / C.KP) * dq_des
    ).reshape(12)
    target = jnp.clip(target, _LOWER, _UPPER)
    action = jnp.clip((target - _HOME) / action_scale, -1.0, 1.0)

    new_state = {
        "phase": phase,
        "td_off": td_off,
        "stance": stance_now.astype(jnp.float32),
        "v_filt": v_filt,
        "v_int": v_int,
        "t": t,
    }
    info = {"target": target, "stance": stance_now, "gait": gait_id, "q_des": q_des.reshape(12)}
    return new_state, action, info


class ScriptedExpert:
    """The scripted gait expert with the policy-like interface.

    Args:
        params: a parameter table (:class:`ParamTable`, a dict in the JSON layout, or a path);
            None loads the bundled ``scripted_params.json``.
        gait: force one gait (``walking_trot`` | ``trot`` | ``bound``) instead of choosing it
            from |vx_cmd| with thresholds 0.7 / 1.7.
        action_scale: rad per unit action; must match the env's action scale (0.3).

    Use ``init(rng, command) -> ctrl_state`` and ``act(ctrl_state, qpos, qvel, command) ->
    (ctrl_state, action)``; both are unbatched and pure (wrap them in ``jax.vmap``/``jax.jit``).
    """

    def __init__(
        self,
        params: ParamTable | Mapping[str, Any] | str | os.PathLike | None = None,
        gait: str | None = None,
        action_scale: float = 0.3,
    ):
        if isinstance(params, ParamTable):
            self.table = params
        elif isinstance(params, Mapping):
            self.table = ParamTable.from_dict(params)
        else:
            self.table = ParamTable.load(params)
        if gait is not None and gait not in GAITS:
            raise ExpertError(f"unknown gait {gait!r}; expected one of {list(GAITS)}")
        if not (isinstance(action_scale, (int, float)) and 0.0 < action_scale <= 2.0):
            raise ExpertError(f"action_scale must be in (0, 2], got {action_scale!r}")
        self.gait = gait
        self.action_scale = float(action_scale)

    def init(self, rng: jax.Array | None, command: jax.Array) -> dict[str, jax.Array]:
        """Controller state for a new episode. ``rng`` is accepted for API symmetry (unused)."""
        del rng
        return init_state(command)

    def params(self, command: jax.Array) -> tuple[jax.Array, jax.Array]:
        """(P,) parameters and () gait index for a command (3,): the forced gait, else the gait of
        |vx_cmd|, with the table interpolated at |vx_cmd|. Traceable."""
        command = jnp.asarray(command, jnp.float32)
        speed = jnp.abs(command[0])
        gait_id = gait_index(speed) if self.gait is None else jnp.asarray(GAITS.index(self.gait))
        return self.table.params_at(gait_id, speed), gait_id

    def act(self, ctrl_state, qpos, qvel, command):
        """One control step: ``(ctrl_state, qpos (19,), qvel (18,), command (3,)) -> (ctrl_state, action (12,))``."""
        new_state, action, _ = self.act_with_info(ctrl_state, qpos, qvel, command)
        return new_state, action

    def act_with_info(self, ctrl_state, qpos, qvel, command):
        """Like :meth:`act`, also returning a dict of diagnostics (targets, planned stance)."""
        return controller_step(*self.params(command), self.action_scale, ctrl_state, qpos, qvel, command)

    @functools.cached_property
    def batched_act_with_info(self):
        """``jax.jit(jax.vmap(act_with_info))``: the batched step [n, ...], compiled once per instance
        (the table is baked into the trace)."""
        return jax.jit(jax.vmap(self.act_with_info))
