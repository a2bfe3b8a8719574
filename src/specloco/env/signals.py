"""The signal registry: every quantity a formula, prompt, reward or dataset may name.

Each :class:`Signal` has a name, a unit, a shape, a self-contained description (it goes verbatim into
LLM prompts) and a pure function of :class:`SignalInputs`. The env builds one ``SignalInputs`` per
control step (0.02 s) from the MJX state, computes every registered signal and stores the dict in
``state.info["signals"]``.

Conventions (used in every formula below):

* Body frame: x forward, y left, z up, attached to the torso. ``R`` is the torso's body-to-world
  rotation, ``v_b = Rᵀ v_world`` the torso-origin linear velocity and ``ω_b`` the angular velocity,
  both in the body frame.
* Joint 12-vectors follow the model's order (abduction, hip, knee) × (front_left, hind_left,
  front_right, hind_right). Per-foot 4-vectors follow ``FEET = (FL, FR, HL, HR)``.
* A foot is in contact when the bottom of its sphere is less than 1 mm above the floor:
  ``c_f = [z_f − r < 0.001]`` with ``z_f`` the foot-centre height and ``r = 0.0175`` m.
* Window statistics use the contacts of the last ``W`` control steps including the current one
  (``W`` = env config ``window``, default 20 steps = 0.4 s). At the start of an episode the window
  holds only the ``n ≤ W`` steps that exist (RTAMT's rule); every mean is over those ``n`` rows. The
  window is a right-aligned shift buffer kept in the env state and cleared at each episode start.

Signals added beyond the contract list (used by the heuristic reward, also available to formulas):
``vz``, ``wx``, ``wy``, ``joint_pos_offset``, ``foot_height``, ``foot_speed``.
"""

from __future__ import annotations

import dataclasses
import types
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Literal

import jax
import jax.numpy as jnp
import numpy as np

from specloco.env import SignalError
from specloco.robot import constants as C
from specloco.vocab import DEFAULT_SIGNAL_WINDOW

CONTACT_THRESHOLD: float = 1e-3
"""A foot is in contact when its sphere bottom is below this height (m)."""

DEFAULT_WINDOW: int = DEFAULT_SIGNAL_WINDOW
"""Default window length W in control steps (0.4 s)."""

Kind = Literal["step", "window"]


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class ContactWindow:
    """Right-aligned buffer of the last W contact vectors.

    Attributes:
      buf: (W, 4) contacts in FEET order, newest in the last row; rows older than ``count`` are 0.
      count: () int32, number of valid (newest) rows, 0..W.
    """

    buf: jax.Array
    count: jax.Array

    @staticmethod
    def empty(window: int = DEFAULT_WINDOW) -> "ContactWindow":
        if window < 1:
            raise SignalError(f"window length must be >= 1, got {window}")
        return ContactWindow(jnp.zeros((window, 4), jnp.float32), jnp.zeros((), jnp.int32))

    def push(self, contact: jax.Array) -> "ContactWindow":
        """Append one (4,) contact vector (the oldest row drops out)."""
        buf = jnp.concatenate([self.buf[1:], contact[None].astype(self.buf.dtype)], axis=0)
        return ContactWindow(buf, jnp.minimum(self.count + 1, self.buf.shape[0]).astype(jnp.int32))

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
      command: (3,) commanded (vx, vy, wz) in the body frame.
      action: (12,) normalised action applied at this step.
      last_action: (12,) normalised action of the previous step (0 at episode start).
      window: the contact window, already including ``contact``.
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
    command: jax.Array
    action: jax.Array
    last_action: jax.Array
    window: ContactWindow


@dataclass(frozen=True)
class Signal:
    """One registered signal.

    Attributes:
      name: identifier used in formulas, prompts and dataset columns.
      unit: SI unit ("1" for dimensionless ratios and indicators).
      shape: shape of one value (``()`` for scalars).
      description: self-contained meaning and formula (goes verbatim into LLM prompts).
      kind: "step" (a value of the current control step) or "window" (a statistic over the last W steps).
      fn: pure function ``SignalInputs -> jax.Array`` of ``shape``.
    """

    name: str
    unit: str
    shape: tuple[int, ...]
    description: str
    kind: Kind
    fn: Callable[[SignalInputs], jax.Array] = dataclasses.field(repr=False, compare=False)


# ----------------------------------------------------------------------------------------------
# helpers


def foot_contact(foot_pos: jax.Array) -> jax.Array:
    """(4, 3) foot centres -> (4,) float contacts: sphere bottom below 1 mm."""
    return (foot_pos[:, 2] - C.FOOT_RADIUS < CONTACT_THRESHOLD).astype(jnp.float32)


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


def _wmean(x: jax.Array, w: ContactWindow) -> jax.Array:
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
# registry

_W = "the last W control steps (W = env config `window`, default 20 steps = 0.4 s; at episode start only the steps so far)"

_DEFS: list[tuple[str, str, tuple[int, ...], Kind, str, Callable[[SignalInputs], jax.Array]]] = [
    ("vx", "m/s", (), "step",
     "Forward velocity of the torso in the body frame (x axis points forward).",
     lambda s: s.lin_vel_body[0]),
    ("vy", "m/s", (), "step",
     "Lateral velocity of the torso in the body frame (positive to the robot's left).",
     lambda s: s.lin_vel_body[1]),
    ("wz", "rad/s", (), "step",
     "Yaw rate: angular velocity of the torso about its body z (up) axis, positive turning left.",
     lambda s: s.ang_vel_body[2]),
    ("vx_cmd", "m/s", (), "step",
     "Commanded forward velocity (the joystick command the robot must track), body frame.",
     lambda s: s.command[0]),
    ("vy_cmd", "m/s", (), "step",
     "Commanded lateral velocity (the joystick command the robot must track), body frame, positive to the left.",
     lambda s: s.command[1]),
    ("wz_cmd", "rad/s", (), "step",
     "Commanded yaw rate (the joystick command the robot must track), positive turning left.",
     lambda s: s.command[2]),
    ("vx_error", "m/s", (), "step",
     "Forward-velocity tracking error |vx_cmd - vx| (absolute, body frame).",
     lambda s: jnp.abs(s.command[0] - s.lin_vel_body[0])),
    ("vy_error", "m/s", (), "step",
     "Lateral-velocity tracking error |vy_cmd - vy| (absolute, body frame).",
     lambda s: jnp.abs(s.command[1] - s.lin_vel_body[1])),
    ("wz_error", "rad/s", (), "step",
     "Yaw-rate tracking error |wz_cmd - wz| (absolute).",
     lambda s: jnp.abs(s.command[2] - s.ang_vel_body[2])),
    ("vel_error_norm", "m/s", (), "step",
     "Planar velocity tracking error: sqrt((vx_cmd - vx)^2 + (vy_cmd - vy)^2), body frame.",
     lambda s: jnp.linalg.norm(s.command[:2] - s.lin_vel_body[:2])),
    ("roll", "rad", (), "step",
     "Torso roll angle (signed; positive = left side up), ZYX Euler angle from the torso orientation.",
     lambda s: roll_pitch(s.base_rot)[0]),
    ("pitch", "rad", (), "step",
     "Torso pitch angle (signed; positive = nose down), ZYX Euler angle from the torso orientation.",
     lambda s: roll_pitch(s.base_rot)[1]),
    ("tilt", "rad", (), "step",
     "Torso tilt: max(|roll|, |pitch|).",
     lambda s: jnp.maximum(*map(jnp.abs, roll_pitch(s.base_rot)))),
    ("base_height", "m", (), "step",
     "Height of the torso origin above the floor (the standing pose starts at 0.28 m and settles near 0.23 m).",
     lambda s: s.base_pos[2]),
    ("com_height", "m", (), "step",
     "Height of the whole robot's centre of mass above the floor.",
     lambda s: s.com_pos[2]),
    ("joint_torque", "N·m", (12,), "step",
     "Torque of each of the 12 joint motors (order: abduction, hip, knee of front-left, hind-left, "
     "front-right, hind-right), limited to ±18 N·m.",
     lambda s: s.joint_torque),
    ("max_abs_torque", "N·m", (), "step",
     "Largest absolute joint torque over the 12 motors at this step (the motor limit is 18 N·m).",
     lambda s: jnp.max(jnp.abs(s.joint_torque))),
    ("joint_vel", "rad/s", (12,), "step",
     "Angular velocity of each of the 12 joints (same order as joint_torque).",
     lambda s: s.joint_vel),
    ("power", "W", (), "step",
     "Mechanical power of the motors: sum over the 12 joints of |torque * joint velocity|.",
     lambda s: jnp.sum(jnp.abs(s.joint_torque * s.joint_vel))),
    ("contact_fl", "1", (), "step",
     "1 if the front-left foot touches the ground (foot bottom less than 1 mm above the floor), else 0.",
     lambda s: s.contact[0]),
    ("contact_fr", "1", (), "step",
     "1 if the front-right foot touches the ground (foot bottom less than 1 mm above the floor), else 0.",
     lambda s: s.contact[1]),
    ("contact_hl", "1", (), "step",
     "1 if the hind-left foot touches the ground (foot bottom less than 1 mm above the floor), else 0.",
     lambda s: s.contact[2]),
    ("contact_hr", "1", (), "step",
     "1 if the hind-right foot touches the ground (foot bottom less than 1 mm above the floor), else 0.",
     lambda s: s.contact[3]),
    ("contact_count", "1", (), "step",
     "Number of feet touching the ground at this step (0 to 4).",
     lambda s: jnp.sum(s.contact)),
    ("foot_slip", "m/s", (), "step",
     "Foot slip: the largest horizontal speed among the feet that touch the ground (0 if none touches).",
     lambda s: jnp.max(jnp.linalg.norm(s.foot_vel[:, :2], axis=1) * s.contact)),
    ("swing_clearance", "m", (), "step",
     "Swing-foot clearance: the largest height of a foot bottom above the floor, max over the 4 feet of "
     "max(foot height - foot radius, 0); 0 when all feet are down.",
     lambda s: jnp.max(jnp.maximum(s.foot_pos[:, 2] - C.FOOT_RADIUS, 0.0))),
    ("action_rate", "1", (), "step",
     "Action change: sum over the 12 normalised actions of (action - previous action)^2 (actions are in [-1, 1]).",
     lambda s: jnp.sum(jnp.square(s.action - s.last_action))),
    # extras (beyond the contract list)
    ("vz", "m/s", (), "step",
     "Vertical velocity of the torso in the body frame (positive up).",
     lambda s: s.lin_vel_body[2]),
    ("wx", "rad/s", (), "step",
     "Roll rate: angular velocity of the torso about its body x (forward) axis.",
     lambda s: s.ang_vel_body[0]),
    ("wy", "rad/s", (), "step",
     "Pitch rate: angular velocity of the torso about its body y (left) axis.",
     lambda s: s.ang_vel_body[1]),
    ("joint_pos_offset", "rad", (12,), "step",
     "Each joint angle minus its standing-pose angle (abduction 0, hip 0.5, knee 1.0 rad), same order as joint_torque.",
     lambda s: s.joint_pos - jnp.asarray(C.HOME_JOINTS, s.joint_pos.dtype)),
    ("foot_height", "m", (4,), "step",
     "Height of each foot bottom above the floor (foot-centre height minus the 0.0175 m radius), "
     "order front-left, front-right, hind-left, hind-right.",
     lambda s: s.foot_pos[:, 2] - C.FOOT_RADIUS),
    ("foot_speed", "m/s", (4,), "step",
     "Horizontal speed of each foot (order front-left, front-right, hind-left, hind-right), in or out of contact.",
     lambda s: jnp.linalg.norm(s.foot_vel[:, :2], axis=1)),
    # window statistics
    ("p_flight", "1", (), "window",
     f"Share of {_W} in which no foot touches the ground.",
     lambda s: _wmean((_rows(s)[4] == 0).astype(jnp.float32), s.window)),
    ("p_1contact", "1", (), "window",
     f"Share of {_W} in which exactly one foot touches the ground.",
     lambda s: _wmean((_rows(s)[4] == 1).astype(jnp.float32), s.window)),
    ("p_2contact", "1", (), "window",
     f"Share of {_W} in which exactly two feet touch the ground.",
     lambda s: _wmean((_rows(s)[4] == 2).astype(jnp.float32), s.window)),
    ("p_3plus", "1", (), "window",
     f"Share of {_W} in which three or four feet touch the ground.",
     lambda s: _wmean((_rows(s)[4] >= 3).astype(jnp.float32), s.window)),
    ("p_diag2", "1", (), "window",
     f"Share of {_W} in which exactly one diagonal pair is down and the other two feet are up "
     "(front-left + hind-right, or front-right + hind-left): the trot support pattern.",
     lambda s: _wmean(_exactly(s, (1, 0, 0, 1)) + _exactly(s, (0, 1, 1, 0)), s.window)),
    ("p_front_pair", "1", (), "window",
     f"Share of {_W} in which exactly the two front feet are down and both hind feet are up.",
     lambda s: _wmean(_exactly(s, (1, 1, 0, 0)), s.window)),
    ("p_hind_pair", "1", (), "window",
     f"Share of {_W} in which exactly the two hind feet are down and both front feet are up.",
     lambda s: _wmean(_exactly(s, (0, 0, 1, 1)), s.window)),
    ("duty_factor", "1", (), "window",
     f"Duty factor: mean over the 4 feet and {_W} of the contact indicator (the stance fraction).",
     lambda s: _wmean(_rows(s)[4] / 4.0, s.window)),
    ("diag_sync_error", "1", (), "window",
     f"Diagonal-pair desynchronisation over {_W}: mean of ([FL != HR] + [FR != HL]) / 2, where [a != b] is 1 "
     "when exactly one of the two feet is down; 0 for a perfect trot.",
     lambda s: _wmean(0.5 * (jnp.abs(_rows(s)[0] - _rows(s)[3]) + jnp.abs(_rows(s)[1] - _rows(s)[2])), s.window)),
    ("front_sync_error", "1", (), "window",
     f"Front-pair desynchronisation over {_W}: share of steps in which exactly one of the two front feet is down "
     "(0 when the front feet always land and lift together, as in a bound).",
     lambda s: _wmean(jnp.abs(_rows(s)[0] - _rows(s)[1]), s.window)),
    ("hind_sync_error", "1", (), "window",
     f"Hind-pair desynchronisation over {_W}: share of steps in which exactly one of the two hind feet is down.",
     lambda s: _wmean(jnp.abs(_rows(s)[2] - _rows(s)[3]), s.window)),
    ("front_hind_phase", "1", (), "window",
     f"Front-to-hind phase offset over {_W}, as a fraction of the window in [0, 1): with f and h the mean "
     "contact of the front and of the hind pair per step (each minus its window mean), the circular lag k "
     "(0 <= k < n, n = steps in the window) that maximises sum_i f[i] * h[(i + k) mod n], divided by n. "
     "It is the delay of the hind pattern behind the front pattern; 0 when either pair's contact never changes.",
     _front_hind_phase),
]


def _build() -> Mapping[str, Signal]:
    out: dict[str, Signal] = {}
    for name, unit, shape, kind, desc, fn in _DEFS:
        if name in out:
            raise AssertionError(f"duplicate signal {name}")
        out[name] = Signal(name=name, unit=unit, shape=tuple(shape), description=desc, kind=kind, fn=fn)
    return types.MappingProxyType(out)


SIGNALS: Mapping[str, Signal] = _build()
"""All signals, in a fixed order (per-step first, then window statistics)."""


def signal_names(kind: Kind | None = None) -> tuple[str, ...]:
    """Names of the registered signals, optionally only one kind ("step" or "window")."""
    if kind not in (None, "step", "window"):
        raise SignalError(f"unknown signal kind {kind!r}; use 'step', 'window' or None")
    return tuple(n for n, s in SIGNALS.items() if kind is None or s.kind == kind)


def get_signal(name: str) -> Signal:
    """The signal called ``name``; raises :class:`SignalError` listing the valid names otherwise."""
    try:
        return SIGNALS[name]
    except KeyError:
        raise SignalError(f"unknown signal {name!r}; valid signals: {', '.join(SIGNALS)}") from None


def scalar_signal_names(kind: Kind | None = None) -> tuple[str, ...]:
    """Names of the scalar (shape ``()``) signals, the ones a predicate can compare directly."""
    return tuple(n for n in signal_names(kind) if SIGNALS[n].shape == ())


def compute_signals(inputs: SignalInputs, names: tuple[str, ...] | None = None) -> dict[str, jax.Array]:
    """Evaluate signals on one env's inputs (unbatched; vmap for batches).

    Args:
      inputs: the step's :class:`SignalInputs`.
      names: subset to compute (default: all, in registry order).

    Returns:
      dict name -> float32 array of the signal's shape.
    """
    names = tuple(SIGNALS) if names is None else names
    return {n: jnp.asarray(get_signal(n).fn(inputs), jnp.float32).reshape(SIGNALS[n].shape) for n in names}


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
    window: ContactWindow,
) -> tuple[SignalInputs, ContactWindow]:
    """Build the step's inputs from an ``mjx.Data`` and push this step's contacts into the window.

    Base pose and velocities come from qpos/qvel (current). Foot and CoM positions and foot velocities
    come from the kinematics of the last physics substep (at most one ``sim_dt`` = 4 ms old).

    Args:
      data: ``mjx.Data`` (unbatched).
      torso_body: body id of the torso.
      foot_sites: (4,) site ids of the feet in FEET order.
      foot_bodies: (4,) body ids of the lower legs carrying the feet, FEET order.
      command: (3,) command. action, last_action: (12,).
      window: the contact window before this step.

    Returns:
      (inputs, updated window).
    """
    rot = quat_to_mat(data.qpos[3:7])
    lin_vel_body = rot.T @ data.qvel[0:3]
    ang_vel_body = data.qvel[3:6]
    foot_pos = data.site_xpos[foot_sites]
    cvel = data.cvel[foot_bodies]  # (4, 6) [angular; linear] at the subtree CoM of the root body
    root_com = data.subtree_com[torso_body]
    foot_vel = cvel[:, 3:] + jnp.cross(cvel[:, :3], foot_pos - root_com)
    contact = foot_contact(foot_pos)
    window = window.push(contact)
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
        command=command,
        action=action,
        last_action=last_action,
        window=window,
    )
    return inputs, window


def signals_markdown() -> str:
    """The registry as a Markdown table (name, kind, unit, shape, description)."""
    lines = [
        "| Signal | Kind | Unit | Shape | Meaning |",
        "|---|---|---|---|---|",
    ]
    for s in SIGNALS.values():
        shape = "scalar" if s.shape == () else "×".join(map(str, s.shape))
        desc = s.description.replace("|", "\\|")
        lines.append(f"| `{s.name}` | {s.kind} | {s.unit} | {shape} | {desc} |")
    return "\n".join(lines) + "\n"
