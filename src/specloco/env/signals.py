"""The signals' compute functions: one pure function of :class:`SignalInputs` per catalogued name.

Names, units, shapes, kinds and descriptions live in :mod:`specloco.catalog` (JAX-free); this module
maps each of those names to its function (:data:`SIGNAL_FNS`, checked against the catalogue at import).
The env builds one ``SignalInputs`` per control step (0.02 s) from the MJX state, computes every
signal and stores the dict in ``state.info["signals"]``. The conventions (frames, orders, contact
rule, window) are the catalogue's.
"""

from __future__ import annotations

import types
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

from specloco.catalog import (
    CONTACT_THRESHOLD,
    SIGNALS,
    VX_REL_FLOOR,
    VY_REL_FLOOR,
    WZ_REL_FLOOR,
    SignalError,
    get_signal_info,
)
from specloco.robot import constants as C
from specloco.vocab import DEFAULT_SIGNAL_WINDOW


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class SignalWindow:
    """Right-aligned buffers of the last W contact vectors and body-frame forward velocities.

    Attributes:
      buf: (W, 4) contacts in FEET order, newest in the last row; rows older than ``count`` are 0.
      vx: (W,) forward velocity of the torso in the body frame (m/s), aligned with ``buf``'s rows.
      count: () int32, number of valid (newest) rows, 0..W.
    """

    buf: jax.Array
    vx: jax.Array
    count: jax.Array

    @staticmethod
    def empty(window: int = DEFAULT_SIGNAL_WINDOW) -> "SignalWindow":
        if window < 1:
            raise SignalError(f"window length must be >= 1, got {window}")
        return SignalWindow(jnp.zeros((window, 4), jnp.float32), jnp.zeros((window,), jnp.float32),
                            jnp.zeros((), jnp.int32))

    def push(self, contact: jax.Array, vx: jax.Array) -> "SignalWindow":
        """Append one step: a (4,) contact vector and the () forward velocity (the oldest row drops out)."""
        buf = jnp.concatenate([self.buf[1:], contact[None].astype(self.buf.dtype)], axis=0)
        vxs = jnp.concatenate([self.vx[1:], jnp.reshape(vx, (1,)).astype(self.vx.dtype)])
        return SignalWindow(buf, vxs, jnp.minimum(self.count + 1, self.buf.shape[0]).astype(jnp.int32))

    @property
    def valid(self) -> jax.Array:
        """(W,) bool, True for the rows that hold real samples."""
        w = self.buf.shape[0]
        return jnp.arange(w) >= w - self.count


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class SignalInputs:
    """Everything a signal may depend on, for one env at one control step (unbatched).

    Attributes:
      base_pos: (3,) torso origin in the world frame, m.
      base_rot: (3, 3) torso body-to-world rotation matrix.
      lin_vel_body: (3,) torso-origin linear velocity in the body frame, m/s.
      ang_vel_body: (3,) torso angular velocity in the body frame, rad/s.
      com_pos: (3,) whole-robot centre of mass in the world frame, m.
      joint_pos: (12,) joint angles, rad (model joint order).
      joint_vel: (12,) joint velocities, rad/s.
      joint_torque: (12,) actuator torques after the ±18 N·m clip, N·m.
      foot_pos: (4, 3) foot-sphere centres in the world frame, FEET order, m.
      foot_vel: (4, 3) foot-centre velocities in the world frame, FEET order, m/s.
      contact: (4,) float 0/1 contacts, FEET order.
      foot_force: (4,) normal contact force of each foot on the floor, FEET order, N.
      command: (3,) commanded (vx, vy, wz) in the body frame.
      action: (12,) normalised action applied at this step.
      last_action: (12,) normalised action of the previous step (0 at episode start).
      window: the signal window, already including this step.
    """

    base_pos: jax.Array
    base_rot: jax.Array
    lin_vel_body: jax.Array
    ang_vel_body: jax.Array
    com_pos: jax.Array
    joint_pos: jax.Array
    joint_vel: jax.Array
    joint_torque: jax.Array
    foot_pos: jax.Array
    foot_vel: jax.Array
    contact: jax.Array
    foot_force: jax.Array
    command: jax.Array
    action: jax.Array
    last_action: jax.Array
    window: SignalWindow


# ----------------------------------------------------------------------------------------------
# helpers


def body_linear_velocity(data, rot: jax.Array | None = None) -> jax.Array:
    """(3,) torso-origin linear velocity in the body frame from an ``mjx.Data``'s qvel; ``rot``: the
    torso's (3, 3) body-to-world rotation if already computed."""
    rot = quat_to_mat(data.qpos[3:7]) if rot is None else rot
    return rot.T @ data.qvel[0:3]


def foot_contact(foot_pos: jax.Array) -> jax.Array:
    """(4, 3) foot centres -> (4,) float contacts: sphere bottom below 1 mm."""
    return (foot_pos[:, 2] - C.FOOT_RADIUS < CONTACT_THRESHOLD).astype(jnp.float32)


_FOOT_CONTACT_REACH = C.FOOT_RADIUS + 0.005
"""A contact point closer than this to a foot centre (m) is that foot's: a sphere's contact point lies
about one radius from its centre (minus half the penetration)."""


def foot_normal_force(data, foot_pos: jax.Array) -> jax.Array:
    """(4,) normal force (N) of the contacts of each foot, from an ``mjx.Data`` after a physics step.

    The contact solver's forces live in MJX's backend data (``data._impl``: ``contact`` and
    ``efc_force``, as in ``mjx._src.support.contact_force``). A pyramidal contact of dimension d has
    2(d - 1) rows whose sum is the normal force (1 row when d = 1); an elliptic contact's first row
    is the normal force. Inactive contacts (no constraint rows, ``efc_address < 0``) give 0. Each
    contact goes to the foot whose centre is within :data:`_FOOT_CONTACT_REACH` of its point.
    """
    impl = data._impl
    con = impl.contact
    if con.dist.shape[0] == 0:
        return jnp.zeros(4, jnp.float32)
    adr = con.efc_address
    efc = impl.efc_force
    rows = jnp.arange(10)  # the most rows one contact has: pyramidal, d = 6
    n_rows = jnp.where(con.dim == 1, 1, 2 * (con.dim - 1))
    elliptic = impl.efc_type[jnp.clip(adr, 0, efc.shape[0] - 1)] == int(mujoco.mjtConstraint.mjCNSTR_CONTACT_ELLIPTIC)
    n_rows = jnp.where(elliptic, 1, n_rows)
    idx = jnp.clip(adr[:, None] + rows[None], 0, efc.shape[0] - 1)
    use = (rows[None] < n_rows[:, None]) & (adr[:, None] >= 0)
    normal = jnp.sum(jnp.where(use, efc[idx], 0.0), axis=1)  # (ncon,)
    dist = jnp.linalg.norm(con.pos[:, None, :] - foot_pos[None], axis=-1)  # (ncon, 4)
    owner = (dist < _FOOT_CONTACT_REACH) & (dist == jnp.min(dist, axis=1, keepdims=True))
    return (normal @ owner.astype(normal.dtype)).astype(jnp.float32)


def roll_pitch(rot: jax.Array) -> tuple[jax.Array, jax.Array]:
    """ZYX Euler roll and pitch (rad) of a body-to-world rotation matrix."""
    roll = jnp.arctan2(rot[2, 1], rot[2, 2])
    pitch = jnp.arcsin(jnp.clip(-rot[2, 0], -1.0, 1.0))
    return roll, pitch


def quat_to_mat(q: jax.Array) -> jax.Array:
    """(4,) unit quaternion (w, x, y, z) -> (3, 3) rotation matrix."""
    w, x, y, z = q[0], q[1], q[2], q[3]
    return jnp.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def _rel_error(cmd: jax.Array, actual: jax.Array, floor: float) -> jax.Array:
    """``|cmd - actual| / max(|cmd|, floor)`` for () scalars: the tracking error as a share of the command."""
    return jnp.abs(cmd - actual) / jnp.maximum(jnp.abs(cmd), floor)


def _wmean(x: jax.Array, w: SignalWindow) -> jax.Array:
    """Mean of a (W,) per-row quantity over the valid rows (0 for an empty window)."""
    v = w.valid.astype(jnp.float32)
    return jnp.sum(x * v) / jnp.maximum(jnp.sum(v), 1.0)


def _rows(s: SignalInputs) -> tuple[jax.Array, jax.Array, jax.Array, jax.Array, jax.Array]:
    b = s.window.buf
    return b[:, 0], b[:, 1], b[:, 2], b[:, 3], jnp.sum(b, axis=1)  # FL, FR, HL, HR, count per row


def _exactly(s: SignalInputs, pattern: tuple[int, int, int, int]) -> jax.Array:
    """(W,) 1 where the row's contacts equal ``pattern`` (FL, FR, HL, HR)."""
    return jnp.all(s.window.buf == jnp.asarray(pattern, jnp.float32), axis=1).astype(jnp.float32)


def _front_hind_phase(s: SignalInputs) -> jax.Array:
    w = s.window
    W = w.buf.shape[0]
    n = jnp.maximum(w.count, 1)
    valid = w.valid.astype(jnp.float32)
    front = 0.5 * (w.buf[:, 0] + w.buf[:, 1])
    hind = 0.5 * (w.buf[:, 2] + w.buf[:, 3])
    front = (front - _wmean(front, w)) * valid
    hind = (hind - _wmean(hind, w)) * valid
    start = W - n
    pos = jnp.arange(W) - start  # position inside the valid part (negative for invalid rows)
    lags = jnp.arange(W)
    idx = start + jnp.mod(pos[None, :] + lags[:, None], n)  # (lag, row) -> row of hind shifted by lag
    idx = jnp.clip(idx, 0, W - 1)
    corr = jnp.sum(front[None, :] * hind[idx], axis=1)  # (W,) circular cross-correlation per lag
    corr = jnp.where(lags < n, corr, -jnp.inf)
    corr = jnp.round(corr * 1e4)  # ties (e.g. a flat correlation) resolve to the smallest lag
    k = jnp.argmax(corr)
    return (k / n).astype(jnp.float32)


# ----------------------------------------------------------------------------------------------
# compute functions, keyed by the catalogue's names

_SignalFn = Callable[["SignalInputs"], jax.Array]

SIGNAL_FNS: Mapping[str, _SignalFn] = types.MappingProxyType({
    "vx": lambda s: s.lin_vel_body[0],
    "vy": lambda s: s.lin_vel_body[1],
    "wz": lambda s: s.ang_vel_body[2],
    "vx_cmd": lambda s: s.command[0],
    "vy_cmd": lambda s: s.command[1],
    "wz_cmd": lambda s: s.command[2],
    "vx_error": lambda s: jnp.abs(s.command[0] - s.lin_vel_body[0]),
    "vy_error": lambda s: jnp.abs(s.command[1] - s.lin_vel_body[1]),
    "wz_error": lambda s: jnp.abs(s.command[2] - s.ang_vel_body[2]),
    "vel_error_norm": lambda s: jnp.linalg.norm(s.command[:2] - s.lin_vel_body[:2]),
    "vx_rel_error": lambda s: _rel_error(s.command[0], s.lin_vel_body[0], VX_REL_FLOOR),
    "vy_rel_error": lambda s: _rel_error(s.command[1], s.lin_vel_body[1], VY_REL_FLOOR),
    "wz_rel_error": lambda s: _rel_error(s.command[2], s.ang_vel_body[2], WZ_REL_FLOOR),
    "roll": lambda s: roll_pitch(s.base_rot)[0],
    "pitch": lambda s: roll_pitch(s.base_rot)[1],
    "tilt": lambda s: jnp.maximum(*map(jnp.abs, roll_pitch(s.base_rot))),
    "base_height": lambda s: s.base_pos[2],
    "com_height": lambda s: s.com_pos[2],
    "joint_torque": lambda s: s.joint_torque,
    "max_abs_torque": lambda s: jnp.max(jnp.abs(s.joint_torque)),
    "joint_vel": lambda s: s.joint_vel,
    "power": lambda s: jnp.sum(jnp.abs(s.joint_torque * s.joint_vel)),
    "contact_fl": lambda s: s.contact[0],
    "contact_fr": lambda s: s.contact[1],
    "contact_hl": lambda s: s.contact[2],
    "contact_hr": lambda s: s.contact[3],
    "contact_count": lambda s: jnp.sum(s.contact),
    "foot_slip": lambda s: jnp.max(jnp.linalg.norm(s.foot_vel[:, :2], axis=1) * s.contact),
    "swing_clearance": lambda s: jnp.max(jnp.maximum(s.foot_pos[:, 2] - C.FOOT_RADIUS, 0.0)),
    "action_rate": lambda s: jnp.sum(jnp.square(s.action - s.last_action)),
    # extras (beyond the contract list)
    "vz": lambda s: s.lin_vel_body[2],
    "wx": lambda s: s.ang_vel_body[0],
    "wy": lambda s: s.ang_vel_body[1],
    "joint_pos_offset": lambda s: s.joint_pos - jnp.asarray(C.HOME_JOINTS, s.joint_pos.dtype),
    "foot_height": lambda s: s.foot_pos[:, 2] - C.FOOT_RADIUS,
    "foot_speed": lambda s: jnp.linalg.norm(s.foot_vel[:, :2], axis=1),
    "foot_force_fl": lambda s: s.foot_force[0],
    "foot_force_fr": lambda s: s.foot_force[1],
    "foot_force_hl": lambda s: s.foot_force[2],
    "foot_force_hr": lambda s: s.foot_force[3],
    # arccos(R_zz) written as atan2 of the up axis' horizontal and vertical parts: exact near level, where
    # arccos loses float32 precision
    "orientation_error": lambda s: jnp.arctan2(jnp.linalg.norm(s.base_rot[:2, 2]), s.base_rot[2, 2]),
    # window statistics
    "p_flight": lambda s: _wmean((_rows(s)[4] == 0).astype(jnp.float32), s.window),
    "p_1contact": lambda s: _wmean((_rows(s)[4] == 1).astype(jnp.float32), s.window),
    "p_2contact": lambda s: _wmean((_rows(s)[4] == 2).astype(jnp.float32), s.window),
    "p_3plus": lambda s: _wmean((_rows(s)[4] >= 3).astype(jnp.float32), s.window),
    "p_diag2": lambda s: _wmean(_exactly(s, (1, 0, 0, 1)) + _exactly(s, (0, 1, 1, 0)), s.window),
    "p_front_pair": lambda s: _wmean(_exactly(s, (1, 1, 0, 0)), s.window),
    "p_hind_pair": lambda s: _wmean(_exactly(s, (0, 0, 1, 1)), s.window),
    "duty_factor": lambda s: _wmean(_rows(s)[4] / 4.0, s.window),
    "diag_sync_error": lambda s: _wmean(
        0.5 * (jnp.abs(_rows(s)[0] - _rows(s)[3]) + jnp.abs(_rows(s)[1] - _rows(s)[2])), s.window),
    "front_sync_error": lambda s: _wmean(jnp.abs(_rows(s)[0] - _rows(s)[1]), s.window),
    "hind_sync_error": lambda s: _wmean(jnp.abs(_rows(s)[2] - _rows(s)[3]), s.window),
    "front_hind_phase": _front_hind_phase,
    "vx_window_mean": lambda s: _wmean(s.window.vx, s.window),
    "vx_window_rel_error": lambda s: _rel_error(s.command[0], _wmean(s.window.vx, s.window), VX_REL_FLOOR),
})
"""Catalogued signal name -> pure function ``SignalInputs -> jax.Array`` of the signal's shape."""

if tuple(SIGNAL_FNS) != tuple(SIGNALS):  # a catalogue entry without a function, or the reverse
    raise AssertionError(f"env.signals and the catalogue disagree: {sorted(set(SIGNAL_FNS) ^ set(SIGNALS))}")


def compute_signals(inputs: SignalInputs, names: tuple[str, ...] | None = None) -> dict[str, jax.Array]:
    """Evaluate signals on one env's inputs (unbatched; vmap for batches).

    Args:
      inputs: the step's :class:`SignalInputs`.
      names: subset to compute (default: all, in catalogue order).

    Returns:
      dict name -> float32 array of the signal's shape.
    """
    names = tuple(SIGNALS) if names is None else names
    return {n: jnp.asarray(SIGNAL_FNS[n](inputs), jnp.float32).reshape(get_signal_info(n).shape) for n in names}


def zero_signals() -> dict[str, jax.Array]:
    """A dict of zeros with every signal's shape (a template for pytrees)."""
    return {n: jnp.zeros(s.shape, jnp.float32) for n, s in SIGNALS.items()}


def inputs_from_data(
    data,
    *,
    torso_body: int,
    foot_sites: np.ndarray,
    foot_bodies: np.ndarray,
    command: jax.Array,
    action: jax.Array,
    last_action: jax.Array,
    window: SignalWindow,
) -> tuple[SignalInputs, SignalWindow]:
    """Build the step's inputs from an ``mjx.Data`` and push this step's contacts and forward velocity
    into the window.

    Base pose and velocities come from qpos/qvel (current). Foot and CoM positions, foot velocities and
    foot contact forces come from the last physics substep (at most one ``sim_dt`` = 4 ms old).

    Args:
      data: ``mjx.Data`` (unbatched).
      torso_body: body id of the torso.
      foot_sites: (4,) site ids of the feet in FEET order.
      foot_bodies: (4,) body ids of the lower legs carrying the feet, FEET order.
      command: (3,) command. action, last_action: (12,).
      window: the signal window before this step.

    Returns:
      (inputs, updated window).
    """
    rot = quat_to_mat(data.qpos[3:7])
    lin_vel_body = body_linear_velocity(data, rot)
    ang_vel_body = data.qvel[3:6]
    foot_pos = data.site_xpos[foot_sites]
    cvel = data.cvel[foot_bodies]  # (4, 6) [angular; linear] at the subtree CoM of the root body
    root_com = data.subtree_com[torso_body]
    foot_vel = cvel[:, 3:] + jnp.cross(cvel[:, :3], foot_pos - root_com)
    contact = foot_contact(foot_pos)
    window = window.push(contact, lin_vel_body[0])
    inputs = SignalInputs(
        base_pos=data.qpos[0:3],
        base_rot=rot,
        lin_vel_body=lin_vel_body,
        ang_vel_body=ang_vel_body,
        com_pos=data.subtree_com[torso_body],
        joint_pos=data.qpos[7:19],
        joint_vel=data.qvel[6:18],
        joint_torque=data.actuator_force,
        foot_pos=foot_pos,
        foot_vel=foot_vel,
        contact=contact,
        foot_force=foot_normal_force(data, foot_pos),
        command=command,
        action=action,
        last_action=last_action,
        window=window,
    )
    return inputs, window
