"""A model-based scripted gait controller for specloco's Barkour vB (no learned weights).

The controller is written as pure JAX functions of the raw simulator state (``qpos (19,)``,
``qvel (18,)``) and the joystick command ``(vx, vy, wz)``, so the same code runs

* batched in MJX (``jax.vmap(expert.act)`` over ``mjx.Data`` fields), like a policy, and
* jit-called once per control step from a MuJoCo C loop (:func:`rollout_mujoco`), for tuning and tests.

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
3. **Analytic inverse kinematics** per leg (abduction, then a planar hip/knee two-link).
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
import json
import math
import os
from pathlib import Path
from typing import Any, Mapping, Sequence

import jax
import jax.numpy as jnp
import numpy as np

from specloco.errors import SpeclocoError
from specloco.robot import constants as C
from specloco.vocab import GAITS, REGIME_THRESHOLDS


class ExpertError(SpeclocoError):
    """A user-caused problem with an expert (bad parameter table, unknown gait, bad command)."""


# ---------------------------------------------------------------------------------------------
# Robot geometry (measured on specloco's barkour_vb.xml; tests/experts check FK against MuJoCo)
# Leg order everywhere below: C.LEGS = (front_left, hind_left, front_right, hind_right).
# ---------------------------------------------------------------------------------------------
_ABD_ANCHOR = np.array(
    [
        [0.171671, 0.0892493, -0.0000098],
        [-0.171829, 0.0892493, -0.0000098],
        [0.171671, -0.0907507, -0.0000098],
        [-0.171829, -0.0907507, -0.0000098],
    ]
)
"""(4, 3) abduction-axis anchor of each leg in the torso frame, m."""
_HIP_X = np.array([0.065, -0.065, 0.065, -0.0648])
"""(4,) hip-axis point along x from the abduction anchor (front legs ahead, hind legs behind)."""
_LATERAL = np.array([0.03085 + 0.069575, 0.03085 + 0.069925, 0.03085 + 0.069575, 0.03085 + 0.069575])
"""(4,) outward offset of the leg plane from the abduction anchor."""
_SIDE = np.array([1.0, 1.0, -1.0, -1.0])
"""(4,) +1 for left legs, -1 for right legs."""
_THIGH = 0.19
_SHANK_VEC = np.array([0.21425, -0.0779806])
"""Knee axis to foot centre in the thigh's sagittal frame at knee = hip = 0 (x forward, z up)."""
_SHANK = float(np.hypot(*_SHANK_VEC))
_SHANK_ANGLE0 = float(np.arctan2(_SHANK_VEC[1], _SHANK_VEC[0]))
_MASS = C.TOTAL_MASS
_G = 9.81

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
# Kinematics
# ---------------------------------------------------------------------------------------------
def _rot2(theta, x, z):
    c, s = jnp.cos(theta), jnp.sin(theta)
    return x * c - z * s, x * s + z * c


def leg_fk(q: jax.Array) -> jax.Array:
    """Foot centres relative to the abduction anchors, in the torso frame.

    Args:
        q: (4, 3) joint angles (abduction, hip, knee) per leg in ``C.LEGS`` order.

    Returns:
        (4, 3) foot positions, m.
    """
    qa, qh, qk = q[:, 0], q[:, 1], q[:, 2]
    tx, tz = _rot2(qh, -_THIGH, 0.0)
    sx, sz = _rot2(qh - qk, _SHANK_VEC[0], _SHANK_VEC[1])
    x = _HIP_X + tx + sx
    z = tz + sz
    y_loc = jnp.asarray(_LATERAL) + 0.0 * z
    y2 = y_loc * jnp.cos(qa) + z * jnp.sin(qa)
    z2 = -y_loc * jnp.sin(qa) + z * jnp.cos(qa)
    return jnp.stack([x, _SIDE * y2, z2], axis=-1)


def foot_positions_body(q: jax.Array) -> jax.Array:
    """(4, 3) foot centres in the torso frame for joint angles ``q`` (4, 3)."""
    return leg_fk(q) + _ABD_ANCHOR


def leg_ik(p: jax.Array) -> jax.Array:
    """Analytic inverse of :func:`leg_fk` (unreachable targets are pulled onto the workspace).

    Args:
        p: (4, 3) desired foot positions relative to the abduction anchors, torso frame.

    Returns:
        (4, 3) joint angles (abduction, hip, knee).
    """
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    y_loc = _SIDE * y
    d = jnp.asarray(_LATERAL)
    r2 = y_loc**2 + z**2
    zs = -jnp.sqrt(jnp.maximum(r2 - d**2, 1e-6))
    qa = jnp.arctan2(zs, d) - jnp.arctan2(z, y_loc)
    qa = jnp.arctan2(jnp.sin(qa), jnp.cos(qa))
    xs = x - _HIP_X
    l1, l2 = _THIGH, _SHANK
    length2 = jnp.clip(xs**2 + zs**2, (l2 - l1 + 1e-3) ** 2, (l1 + l2 - 1e-3) ** 2)
    cos_k = jnp.clip((l1**2 + l2**2 - length2) / (2 * l1 * l2), -1.0, 1.0)
    qk = _SHANK_ANGLE0 + jnp.arccos(cos_k)
    vx = -l1 + l2 * jnp.cos(_SHANK_ANGLE0 - qk)
    vz = l2 * jnp.sin(_SHANK_ANGLE0 - qk)
    qh = jnp.arctan2(zs, xs) - jnp.arctan2(vz, vx)
    qh = jnp.arctan2(jnp.sin(qh), jnp.cos(qh))
    return jnp.stack([qa, qh, qk], axis=-1)


def _leg_jacobians(q: jax.Array) -> jax.Array:
    """(4, 3, 3) d foot / d (qa, qh, qk) per leg, torso frame."""

    def one(qi, hx, lat, side):
        def fk(qq):
            tx, tz = _rot2(qq[1], -_THIGH, 0.0)
            sx, sz = _rot2(qq[1] - qq[2], _SHANK_VEC[0], _SHANK_VEC[1])
            zz = tz + sz
            y2 = lat * jnp.cos(qq[0]) + zz * jnp.sin(qq[0])
            z2 = -lat * jnp.sin(qq[0]) + zz * jnp.cos(qq[0])
            return jnp.stack([hx + tx + sx, side * y2, z2])

        return jax.jacfwd(fk)(qi)

    return jax.vmap(one)(q, jnp.asarray(_HIP_X), jnp.asarray(_LATERAL), jnp.asarray(_SIDE))


def _quat_to_mat(q):
    w, x, y, z = q[0], q[1], q[2], q[3]
    return jnp.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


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
    table: ParamTable,
    gait: str | None,
    action_scale: float,
    state: Mapping[str, jax.Array],
    qpos: jax.Array,
    qvel: jax.Array,
    command: jax.Array,
) -> tuple[dict[str, jax.Array], jax.Array, dict[str, jax.Array]]:
    """One control step. Pure, unbatched, jit/vmap-able.

    Args:
        table: parameter knots (static).
        gait: forced gait name, or None to choose from |vx_cmd|.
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
    speed = jnp.abs(command[0])
    gait_id = gait_index(speed) if gait is None else jnp.asarray(GAITS.index(gait))
    return step_with_params(table.params_at(gait_id, speed), gait_id, action_scale, state, qpos, qvel, command)


def step_with_params(
    pvec: jax.Array,
    gait_id: jax.Array,
    action_scale: float,
    state: Mapping[str, jax.Array],
    qpos: jax.Array,
    qvel: jax.Array,
    command: jax.Array,
) -> tuple[dict[str, jax.Array], jax.Array, dict[str, jax.Array]]:
    """:func:`controller_step` with an explicit parameter vector ``pvec`` (P,) (used by the tuner)."""
    command = jnp.asarray(command, jnp.float32)
    qpos = jnp.asarray(qpos, jnp.float32)
    qvel = jnp.asarray(qvel, jnp.float32)
    vx_c, vy_c, wz_c = command[0], command[1], command[2]
    P = _unpack(jnp.asarray(pvec, jnp.float32))

    # --- base state
    R = _quat_to_mat(qpos[3:7])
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
    hip_xy = jnp.asarray(_ABD_ANCHOR[:, :2]) + jnp.stack([jnp.asarray(_HIP_X), 0.0 * jnp.asarray(_HIP_X)], -1)
    # per-leg planar velocity of the ground under each hip (commanded body twist)
    v_leg = v_des[None, :] + wz_des * jnp.stack([-hip_xy[:, 1], hip_xy[:, 0]], -1)
    step = P["step_gain"] * t_stance * v_leg  # (4, 2) stance travel
    raib = jnp.clip(P["k_raibert"] * (v_filt - v_des), -0.12, 0.12)  # (2,)

    nominal = jnp.stack(
        [jnp.asarray(_HIP_X) + P["x_nom"], _SIDE * (jnp.asarray(_LATERAL) + P["y_nom"])], -1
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
    fz_tot = P["k_grav"] * _MASS * _G + P["k_height"] * (P["body_h"] - height)
    fx_tot = P["k_thrust"] * v_des[0] + P["kv_thrust"] * (v_des[0] - v_filt[0])
    fy_tot = P["kv_thrust"] * (v_des[1] - v_filt[1])
    fz = fz_tot * w / norm
    fx = fx_tot * w / norm
    fy = fy_tot * w / norm
    # virtual-model moments: tau_y = -sum(x_i Fz_i), tau_x = sum(y_i Fz_i)
    lever = jnp.asarray(_ABD_ANCHOR[:, :2]) + nominal
    m_pitch = -(P["kp_pitch"] * (pitch - P["pitch_ref"]) + P["kd_pitch"] * w_l[1])
    m_roll = -(P["kp_roll"] * roll + P["kd_roll"] * w_l[0])
    sxx = jnp.sum(w * lever[:, 0] ** 2) + 1e-3
    syy = jnp.sum(w * lever[:, 1] ** 2) + 1e-3
    fz = fz - m_pitch * w * lever[:, 0] / sxx + m_roll * w * lever[:, 1] / syy
    f_lvl = jnp.stack([fx, fy, fz], -1)  # (4, 3) force of the ground on each foot
    f_body = f_lvl @ R_rp  # rows: R_rp^T f
    J = _leg_jacobians(q)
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

    def act(self, ctrl_state, qpos, qvel, command):
        """One control step: ``(ctrl_state, qpos (19,), qvel (18,), command (3,)) -> (ctrl_state, action (12,))``."""
        new_state, action, _ = controller_step(
            self.table, self.gait, self.action_scale, ctrl_state, qpos, qvel, command
        )
        return new_state, action

    def act_with_info(self, ctrl_state, qpos, qvel, command):
        """Like :meth:`act`, also returning a dict of diagnostics (targets, planned stance)."""
        return controller_step(self.table, self.gait, self.action_scale, ctrl_state, qpos, qvel, command)


# ---------------------------------------------------------------------------------------------
# MuJoCo C rollouts (tuning, tests, tables)
# ---------------------------------------------------------------------------------------------
FOOT_CONTACT_TOL = 1e-3
"""A foot is in contact when its sphere's bottom is within 1 mm of the floor (z = 0)."""


def termination(qpos: np.ndarray, R_zz: np.ndarray) -> np.ndarray:
    """The env's termination rule on a batch: upside down, joint outside window, torso z < 0.18.

    Args:
        qpos: (N, 19).
        R_zz: (N,) z-component of the torso's z axis in the world frame.
    """
    joints = qpos[:, 7:]
    out = np.any(joints < C.ENV_JOINT_LOWER, axis=1) | np.any(joints > C.ENV_JOINT_UPPER, axis=1)
    return (R_zz < 0.0) | out | (qpos[:, 2] < 0.18) | ~np.all(np.isfinite(qpos), axis=1)


def load_model(path: str | os.PathLike | None = None):
    """The MuJoCo model (specloco's ``barkour_vb.xml`` unless a path is given)."""
    import mujoco

    try:
        from specloco.robot import load_model as _robot_load  # type: ignore[attr-defined]
    except ImportError:
        _robot_load = None
    if path is None and _robot_load is not None:
        return _robot_load()
    return mujoco.MjModel.from_xml_path(str(path or C.MODEL_PATH))


_JIT_CACHE: dict[Any, Any] = {}


def _batched_act(expert: ScriptedExpert):
    fn = getattr(expert, "_batched_jit", None)
    if fn is None:  # compiled once per expert instance (its table is baked into the trace)
        fn = jax.jit(jax.vmap(expert.act_with_info))
        expert._batched_jit = fn
    return fn


def _batched_param_act(action_scale: float):
    key = ("params", action_scale)
    fn = _JIT_CACHE.get(key)
    if fn is None:
        fn = jax.jit(
            jax.vmap(lambda p, g, st, qp, qv, c: step_with_params(p, g, action_scale, st, qp, qv, c))
        )
        _JIT_CACHE[key] = fn
    return fn


def rollout_mujoco(
    model,
    vx: float | Sequence[float],
    steps: int = 500,
    seed: int = 0,
    perturb: float = 0.05,
    n: int = 1,
    expert: ScriptedExpert | None = None,
    vy: float = 0.0,
    wz: float = 0.0,
    stop_on_done: bool = True,
) -> dict[str, np.ndarray]:
    """Closed-loop rollouts of the scripted expert in MuJoCo C (no DR, no pushes).

    ``n`` rollouts run side by side; the controller is evaluated for all of them in one jitted,
    vmapped call per control step. Each starts at ``home`` with joint angles perturbed by
    U(-perturb, perturb) rad (seeded).

    Args:
        model: a ``mujoco.MjModel`` (5 substeps of its timestep make a 0.02 s control step).
        vx: commanded forward speed, scalar or (n,).
        steps: control steps.
        seed: seed of the initial perturbations.
        perturb: joint perturbation half-width, rad.
        n: number of rollouts.
        expert: controller (default ``ScriptedExpert()``).
        vy, wz: lateral speed and yaw-rate commands.
        stop_on_done: stop stepping a rollout once it terminates (its arrays then repeat the last
            values).

    Returns:
        dict with ``vx_body (n, T)``, ``vy_body (n, T)``, ``wz (n, T)`` (body yaw rate),
        ``alive (n, T)`` (True while not terminated, after the step),
        ``contacts (n, T, 4)`` in ``C.FEET`` order (FL, FR, HL, HR), ``height (n, T)``,
        ``pitch (n, T)``, ``power (n, T)`` (sum |tau * qdot|, W), ``path (n,)`` planar path length
        (m), ``actions (n, T, 12)``, ``saturation (n,)`` share of action entries at +-1, ``cmd (n,)``.
    """
    expert = expert or ScriptedExpert()
    act = _batched_act(expert)
    vx_arr = np.broadcast_to(np.asarray(vx, dtype=np.float64), (n,)).copy()
    cmd = np.stack([vx_arr, np.full(n, vy), np.full(n, wz)], -1).astype(np.float32)
    state = jax.vmap(expert.init, in_axes=(None, 0))(None, jnp.asarray(cmd))
    return _run_batch(model, act, state, cmd, steps, seed, perturb, expert.action_scale, stop_on_done)


def rollout_mujoco_params(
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
    """Like :func:`rollout_mujoco`, with one explicit parameter vector per rollout (the tuner's path).

    Args:
        pvecs: (n, P) parameter vectors in ``PARAM_NAMES`` order.
        gait_id: gait index (scalar or (n,)).
        vx: command per rollout (scalar or (n,)).
    """
    pvecs = jnp.asarray(pvecs, jnp.float32)
    n = pvecs.shape[0]
    gid = jnp.broadcast_to(jnp.asarray(gait_id, jnp.int32), (n,))
    vx_arr = np.broadcast_to(np.asarray(vx, dtype=np.float64), (n,)).copy()
    cmd = np.stack([vx_arr, np.zeros(n), np.zeros(n)], -1).astype(np.float32)
    inner = _batched_param_act(float(action_scale))
    act = lambda st, qp, qv, c: inner(pvecs, gid, st, qp, qv, c)  # noqa: E731
    state = jax.vmap(init_state)(jnp.asarray(cmd))
    return _run_batch(model, act, state, cmd, steps, seed, perturb, action_scale, stop_on_done)


def _run_batch(model, act, state, cmd, steps, seed, perturb, action_scale, stop_on_done):
    import mujoco

    n = cmd.shape[0]
    rng = np.random.default_rng(seed)
    substeps = max(1, int(round(C.CTRL_DT / model.opt.timestep)))
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, C.HOME_KEY)
    datas = []
    for _ in range(n):
        d = mujoco.MjData(model)
        if key >= 0:
            mujoco.mj_resetDataKeyframe(model, d, key)
        else:
            d.qpos[:] = C.HOME_QPOS
        d.qpos[7:] += rng.uniform(-perturb, perturb, size=12)
        d.ctrl[:] = C.HOME_CTRL
        mujoco.mj_forward(model, d)
        datas.append(d)
    foot_ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in C.FOOT_GEOMS]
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
            out["contacts"][i, t] = d.geom_xpos[foot_ids, 2] - C.FOOT_RADIUS <= FOOT_CONTACT_TOL
            if termination(d.qpos[None], np.array([Rm[2, 2]]))[0]:
                alive[i] = False
        out["alive"][:, t] = alive
    out["path"] = path
    out["cmd"] = cmd[:, 0].astype(np.float64)
    out["saturation"] = np.mean(np.abs(out["actions"]) >= 0.999, axis=(1, 2))
    return out


CONTACT_PATTERNS: tuple[str, ...] = (
    "flight", "front_only", "hind_only", "diagonal_only", "lateral_only", "single_diag_mix", "three_plus",
)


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
    """Protocol metrics of :func:`rollout_mujoco` output (paper: warm-up 50, +-15 % success).

    Returns:
        dict with survival, success (shares), mean_vx (over survivors' post-warm-up steps; all
        rollouts when none survive), cot, the contact shares over alive post-warm-up steps and the
        dominant pattern.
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
    cot = energy / (_MASS * _G * np.maximum(out["path"], 1e-6))
    return {
        "survival": float(survived.mean()),
        "success": float(success.mean()),
        "mean_vx": float(vx_mean[sel].mean()),
        "cot": float(np.mean(cot[sel])),
        "saturation": float(np.mean(out["saturation"])),
        "shares": shares,
        "dominant": max(shares, key=shares.get),
    }


# ---------------------------------------------------------------------------------------------
# MJX rollouts (validation of the controller in the engine that collection uses)
# ---------------------------------------------------------------------------------------------
def controller(expert: ScriptedExpert, signature: Any = None):
    """The expert as an actor of the rollout engine (:mod:`specloco.env.rollout`): batched over
    envs, acting on the simulator state (qpos, qvel, ``info["command"]``), not on observations.

    Args:
      expert: the controller.
      signature: the actor's cache signature (default: the expert object, whose table is baked in).
    """
    from specloco.env.rollout import Controller

    def init(consts, keys, commands, state):
        return jax.vmap(expert.init)(keys, commands)

    def act(consts, carry, state, key):
        d = state.pipeline_state
        return jax.vmap(expert.act)(carry, d.qpos, d.qvel, state.info["command"])

    return Controller(init, act, signature=signature if signature is not None else ("scripted", expert))


class _PhysicsLoop:
    """The closed loop of :func:`rollout_mujoco` in MJX, as an env of the rollout engine: raw
    physics of ``model``, joint targets ``home + action_scale * action`` clipped to the joint window
    (actions themselves unclipped), :func:`termination`'s rule, and the planar path length in
    ``info["path"]``. ``reset`` takes the initial joint offsets (12,) where an env takes a key."""

    def __init__(self, model, action_scale: float):
        import mujoco
        from mujoco import mjx

        self.sys = mjx.put_model(model)
        key_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, C.HOME_KEY)
        self._home_qpos = jnp.asarray(model.key_qpos[key_id] if key_id >= 0 else C.HOME_QPOS, jnp.float32)
        self._substeps = max(1, int(round(C.CTRL_DT / model.opt.timestep)))
        self.torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
        self.foot_ids = jnp.asarray([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in C.FOOT_GEOMS])
        self._lower, self._upper = jnp.asarray(C.ENV_JOINT_LOWER), jnp.asarray(C.ENV_JOINT_UPPER)
        self._home_j = jnp.asarray(C.HOME_JOINTS, jnp.float32)
        self._scale = action_scale

    def reset(self, dq):
        from brax.envs.base import State
        from mujoco import mjx

        d = mjx.make_data(self.sys)
        d = mjx.forward(self.sys, d.replace(qpos=self._home_qpos.at[7:].add(dq), ctrl=self._home_j))
        zero = jnp.zeros((), jnp.float32)
        return State(pipeline_state=d, obs=jnp.zeros((0,), jnp.float32), reward=zero, done=zero, metrics={},
                     info={"command": jnp.zeros(3, jnp.float32), "path": zero})

    def with_command(self, state, command):
        return state.replace(info={**state.info, "command": command})

    def step(self, state, action):
        from mujoco import mjx

        d = state.pipeline_state
        ctrl = jnp.clip(self._home_j + self._scale * action, self._lower, self._upper)
        d2 = jax.lax.fori_loop(0, self._substeps, lambda _, dd: mjx.step(self.sys, dd), d.replace(ctrl=ctrl))
        rm = d2.xmat[self.torso]
        joints = d2.qpos[7:]
        done = ((rm[2, 2] < 0.0) | jnp.any(joints < self._lower) | jnp.any(joints > self._upper)
                | (d2.qpos[2] < 0.18) | ~jnp.all(jnp.isfinite(d2.qpos)))
        path = state.info["path"] + jnp.linalg.norm(d2.qpos[:2] - d.qpos[:2])
        return state.replace(pipeline_state=d2, done=done.astype(jnp.float32), info={**state.info, "path": path})

    def record(self, state):
        d = state.pipeline_state
        rm = d.xmat[self.torso]
        return {
            "vx_body": rm[:, 0] @ d.qvel[:3],
            "vy_body": rm[:, 1] @ d.qvel[:3],
            "wz": d.qvel[5],
            "contacts": d.geom_xpos[self.foot_ids, 2] - C.FOOT_RADIUS <= FOOT_CONTACT_TOL,
            "height": d.qpos[2],
            "pitch": jnp.arcsin(jnp.clip(-rm[2, 0], -1.0, 1.0)),
            "power": jnp.sum(jnp.abs(d.actuator_force * d.qvel[6:])),
        }


def rollout_mjx(
    model,
    vx: float | Sequence[float],
    steps: int = 500,
    seed: int = 0,
    perturb: float = 0.05,
    n: int = 1,
    expert: ScriptedExpert | None = None,
) -> dict[str, np.ndarray]:
    """The same closed loop as :func:`rollout_mujoco`, stepped in MJX (the rollout engine).

    A terminated rollout is frozen at its last state. Initial perturbations are drawn with
    ``jax.random`` (so they differ from the MuJoCo C rollouts of the same seed).

    Returns:
        the same keys as :func:`rollout_mujoco` (``actions`` omitted).
    """
    from specloco.env import rollout as engine

    expert = expert or ScriptedExpert()
    loop = _PhysicsLoop(model, expert.action_scale)
    vx_arr = jnp.broadcast_to(jnp.asarray(vx, jnp.float32), (n,))
    cmd = jnp.stack([vx_arr, jnp.zeros(n), jnp.zeros(n)], -1)
    noise = jax.random.uniform(jax.random.PRNGKey(seed), (n, 12), minval=-perturb, maxval=perturb)
    r = engine.make_runner(loop, controller(expert), n, steps, record=loop.record)
    carry, steps_out = engine.run(r, r.init(None, noise, cmd, None), steps)
    out = {k: np.swapaxes(v, 0, 1) for k, v in steps_out.record.items()}
    out["alive"] = np.swapaxes(steps_out.alive & ~steps_out.done, 0, 1)
    out["path"] = np.asarray(carry.state.info["path"])
    out["cmd"] = np.asarray(vx_arr, np.float64)
    out["saturation"] = np.full(n, np.nan)
    return out
