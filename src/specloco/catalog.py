"""The signal catalogue: every quantity a formula, prompt, reward or dataset may name.

Each :class:`SignalInfo` has a name, a unit, a shape, a kind and a self-contained description (it
goes verbatim into LLM prompts). This module is the bottom layer's list of names and imports no JAX,
so the STL engine, the LLM prompts and the dataset reader can know the signals without the simulator;
:mod:`specloco.env.signals` holds one compute function per name.

Conventions (used in every description below):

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
``vz``, ``wx``, ``wy``, ``joint_pos_offset``, ``foot_height``, ``foot_speed``; for the quantities
language models name most often beyond it, the per-foot normal contact forces ``foot_force_fl`` …
``foot_force_hr`` and ``orientation_error`` (the yaw-rate error they ask for is ``wz_error``); and the
command-relative tracking errors ``vx_rel_error``, ``vy_rel_error``, ``wz_rel_error`` (the absolute error
divided by ``max(|command|, floor)``, floors :data:`VX_REL_FLOOR`, :data:`VY_REL_FLOOR`,
:data:`WZ_REL_FLOOR`), so that one threshold can serve slow and fast commands.
"""

from __future__ import annotations

import types
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Literal

from specloco.errors import SpeclocoError

CONTACT_THRESHOLD: float = 1e-3
"""A foot is in contact when its sphere bottom is below this height (m)."""

# The floors of the command-relative tracking errors: below them the error is divided by the floor, not by
# the command, so a zero or tiny command does not blow the ratio up.
VX_REL_FLOOR: float = 0.10
"""Floor (m/s) of ``vx_rel_error``'s divisor ``max(|vx_cmd|, VX_REL_FLOOR)``: the paper's code's value
(its tracking error was ``|vx* - vx| / max(|vx*|, 0.10)``)."""

VY_REL_FLOOR: float = 0.10
"""Floor (m/s) of ``vy_rel_error``'s divisor ``max(|vy_cmd|, VY_REL_FLOOR)``.

Lateral commands are U(-0.2, 0.2) m/s in training and 0 in evaluation, and the experts are recorded at
vy_cmd = 0, so there the floor alone sets the value (|vy| / floor) and a threshold fitted on expert data
is the expert's zero-command sway divided by the floor. With the floor at half the largest training
command, the relative form widens that sway bound by at most a factor 2 at the largest lateral
commands; a floor scaled like the forward one to the lateral range (0.10 · 0.2 / 1.9 ≈ 0.01 m/s) would
widen it twentyfold. 0.10 m/s is also the forward floor, so a slow command is slow on both axes."""

WZ_REL_FLOOR: float = 0.10
"""Floor (rad/s) of ``wz_rel_error``'s divisor ``max(|wz_cmd|, WZ_REL_FLOOR)``: half the largest yaw-rate
command of training (U(-0.2, 0.2) rad/s, 0 in evaluation, experts recorded at 0), for the reasons given
for :data:`VY_REL_FLOOR`."""

Kind = Literal["step", "window"]
"""A signal's kind: "step" (a value of the current control step) or "window" (a statistic over the last W steps)."""


class SignalError(SpeclocoError):
    """An unknown signal name or a malformed signal request."""


@dataclass(frozen=True)
class SignalInfo:
    """What one signal is.

    Attributes:
      name: identifier used in formulas, prompts and dataset columns.
      unit: SI unit ("1" for dimensionless ratios and indicators).
      shape: shape of one value (``()`` for scalars).
      kind: "step" (a value of the current control step) or "window" (a statistic over the last W steps).
      description: self-contained meaning and formula (goes verbatim into LLM prompts).
    """

    name: str
    unit: str
    shape: tuple[int, ...]
    kind: Kind
    description: str


_W = "the last W control steps (W = env config `window`, default 20 steps = 0.4 s; at episode start only the steps so far)"

_FOOT_LABELS = (("fl", "front-left"), ("fr", "front-right"), ("hl", "hind-left"), ("hr", "hind-right"))
"""Per-foot signal suffix and its words, in ``FEET`` order."""

_INFOS: tuple[SignalInfo, ...] = (
    SignalInfo("vx", "m/s", (), "step",
     "Forward velocity of the torso in the body frame (x axis points forward)."),
    SignalInfo("vy", "m/s", (), "step",
     "Lateral velocity of the torso in the body frame (positive to the robot's left)."),
    SignalInfo("wz", "rad/s", (), "step",
     "Yaw rate: angular velocity of the torso about its body z (up) axis, positive turning left."),
    SignalInfo("vx_cmd", "m/s", (), "step",
     "Commanded forward velocity (the joystick command the robot must track), body frame."),
    SignalInfo("vy_cmd", "m/s", (), "step",
     "Commanded lateral velocity (the joystick command the robot must track), body frame, positive to the left."),
    SignalInfo("wz_cmd", "rad/s", (), "step",
     "Commanded yaw rate (the joystick command the robot must track), positive turning left."),
    SignalInfo("vx_error", "m/s", (), "step",
     "Forward-velocity tracking error |vx_cmd - vx| (absolute, body frame)."),
    SignalInfo("vy_error", "m/s", (), "step",
     "Lateral-velocity tracking error |vy_cmd - vy| (absolute, body frame)."),
    SignalInfo("wz_error", "rad/s", (), "step",
     "Yaw-rate tracking error |wz_cmd - wz| (absolute)."),
    SignalInfo("vel_error_norm", "m/s", (), "step",
     "Planar velocity tracking error: sqrt((vx_cmd - vx)^2 + (vy_cmd - vy)^2), body frame."),
    # command-relative tracking errors (beyond the contract list)
    SignalInfo("vx_rel_error", "1", (), "step",
     f"Forward-velocity tracking error relative to the command (normalised, command-relative; unitless): "
     f"|vx_cmd - vx| / max(|vx_cmd|, {VX_REL_FLOOR:g} m/s), body frame. 0.2 means an error of 20 % of the "
     f"command at any speed; for commands below the {VX_REL_FLOOR:g} m/s floor (and a zero command) the "
     f"error is divided by the floor instead."),
    SignalInfo("vy_rel_error", "1", (), "step",
     f"Lateral-velocity tracking error relative to the command (normalised, command-relative; unitless): "
     f"|vy_cmd - vy| / max(|vy_cmd|, {VY_REL_FLOOR:g} m/s), body frame. Lateral commands are small (at most "
     f"0.2 m/s in training, 0 in evaluation), so the {VY_REL_FLOOR:g} m/s floor, half the largest one, often "
     f"decides the value: at a zero command it is |vy| / {VY_REL_FLOOR:g}."),
    SignalInfo("wz_rel_error", "1", (), "step",
     f"Yaw-rate tracking error relative to the command (normalised, command-relative; unitless): "
     f"|wz_cmd - wz| / max(|wz_cmd|, {WZ_REL_FLOOR:g} rad/s). Yaw-rate commands are small (at most 0.2 rad/s "
     f"in training, 0 in evaluation), so the {WZ_REL_FLOOR:g} rad/s floor, half the largest one, often "
     f"decides the value: at a zero command it is |wz| / {WZ_REL_FLOOR:g}."),
    SignalInfo("roll", "rad", (), "step",
     "Torso roll angle (signed; positive = left side up), ZYX Euler angle from the torso orientation."),
    SignalInfo("pitch", "rad", (), "step",
     "Torso pitch angle (signed; positive = nose down), ZYX Euler angle from the torso orientation."),
    SignalInfo("tilt", "rad", (), "step",
     "Torso tilt: max(|roll|, |pitch|)."),
    SignalInfo("base_height", "m", (), "step",
     "Height of the torso origin above the floor (the standing pose starts at 0.28 m and settles near 0.23 m)."),
    SignalInfo("com_height", "m", (), "step",
     "Height of the whole robot's centre of mass above the floor."),
    SignalInfo("joint_torque", "N·m", (12,), "step",
     "Torque of each of the 12 joint motors (order: abduction, hip, knee of front-left, hind-left, "
     "front-right, hind-right), limited to ±18 N·m."),
    SignalInfo("max_abs_torque", "N·m", (), "step",
     "Largest absolute joint torque over the 12 motors at this step (the motor limit is 18 N·m)."),
    SignalInfo("joint_vel", "rad/s", (12,), "step",
     "Angular velocity of each of the 12 joints (same order as joint_torque)."),
    SignalInfo("power", "W", (), "step",
     "Mechanical power of the motors: sum over the 12 joints of |torque * joint velocity|."),
    *(SignalInfo(f"contact_{foot}", "1", (), "step",
      f"1 if the {label} foot touches the ground (foot bottom less than 1 mm above the floor), else 0.")
      for foot, label in _FOOT_LABELS),
    SignalInfo("contact_count", "1", (), "step",
     "Number of feet touching the ground at this step (0 to 4)."),
    SignalInfo("foot_slip", "m/s", (), "step",
     "Foot slip: the largest horizontal speed among the feet that touch the ground (0 if none touches)."),
    SignalInfo("swing_clearance", "m", (), "step",
     "Swing-foot clearance: the largest height of a foot bottom above the floor, max over the 4 feet of "
     "max(foot height - foot radius, 0); 0 when all feet are down."),
    SignalInfo("action_rate", "1", (), "step",
     "Action change: sum over the 12 normalised actions of (action - previous action)^2 (actions are in [-1, 1])."),
    # extras (beyond the contract list)
    SignalInfo("vz", "m/s", (), "step",
     "Vertical velocity of the torso in the body frame (positive up)."),
    SignalInfo("wx", "rad/s", (), "step",
     "Roll rate: angular velocity of the torso about its body x (forward) axis."),
    SignalInfo("wy", "rad/s", (), "step",
     "Pitch rate: angular velocity of the torso about its body y (left) axis."),
    SignalInfo("joint_pos_offset", "rad", (12,), "step",
     "Each joint angle minus its standing-pose angle (abduction 0, hip 0.5, knee 1.0 rad), same order as joint_torque."),
    SignalInfo("foot_height", "m", (4,), "step",
     "Height of each foot bottom above the floor (foot-centre height minus the 0.0175 m radius), "
     "order front-left, front-right, hind-left, hind-right."),
    SignalInfo("foot_speed", "m/s", (4,), "step",
     "Horizontal speed of each foot (order front-left, front-right, hind-left, hind-right), in or out of contact."),
    *(SignalInfo(f"foot_force_{foot}", "N", (), "step",
      f"Normal contact force of the {label} foot: the component along the contact normal (the floor's up "
      "axis) of the constraint force between that foot and the floor, from the simulator's contact solver "
      "at the last physics substep; 0 when the foot does not touch the floor. The four sum to about the "
      "robot's weight when it stands still.")
      for foot, label in _FOOT_LABELS),
    SignalInfo("orientation_error", "rad", (), "step",
     "Orientation error from upright: the angle between the torso's up (body z) axis and the world up axis, "
     "arccos(R_zz); 0 when the torso is level whatever its heading. Unlike tilt = max(|roll|, |pitch|) it "
     "combines roll and pitch (a torso rolled and pitched by 0.1 rad each has tilt 0.1, orientation error about 0.141)."),
    # window statistics
    *(SignalInfo(name, "1", (), "window", f"Share of {_W} in which {when}.") for name, when in (
        ("p_flight", "no foot touches the ground"),
        ("p_1contact", "exactly one foot touches the ground"),
        ("p_2contact", "exactly two feet touch the ground"),
        ("p_3plus", "three or four feet touch the ground"),
        ("p_diag2", "exactly one diagonal pair is down and the other two feet are up "
                    "(front-left + hind-right, or front-right + hind-left): the trot support pattern"),
        ("p_front_pair", "exactly the two front feet are down and both hind feet are up"),
        ("p_hind_pair", "exactly the two hind feet are down and both front feet are up"),
    )),
    SignalInfo("duty_factor", "1", (), "window",
     f"Duty factor: mean over the 4 feet and {_W} of the contact indicator (the stance fraction)."),
    SignalInfo("diag_sync_error", "1", (), "window",
     f"Diagonal-pair desynchronisation over {_W}: mean of ([FL != HR] + [FR != HL]) / 2, where [a != b] is 1 "
     "when exactly one of the two feet is down; 0 for a perfect trot."),
    SignalInfo("front_sync_error", "1", (), "window",
     f"Front-pair desynchronisation over {_W}: share of steps in which exactly one of the two front feet is down "
     "(0 when the front feet always land and lift together, as in a bound)."),
    SignalInfo("hind_sync_error", "1", (), "window",
     f"Hind-pair desynchronisation over {_W}: share of steps in which exactly one of the two hind feet is down."),
    SignalInfo("front_hind_phase", "1", (), "window",
     f"Front-to-hind phase offset over {_W}, as a fraction of the window in [0, 1): with f and h the mean "
     "contact of the front and of the hind pair per step (each minus its window mean), the circular lag k "
     "(0 <= k < n, n = steps in the window) that maximises sum_i f[i] * h[(i + k) mod n], divided by n. "
     "It is the delay of the hind pattern behind the front pattern; 0 when either pair's contact never changes."),
    # stride-averaged forward speed (beyond the contract list)
    SignalInfo("vx_window_mean", "m/s", (), "window",
     f"Forward velocity (body frame) averaged over {_W}: about one stride at the regimes' step "
     "frequencies, so the within-stride surge of a gait averages out and what is left is the speed the "
     "robot keeps."),
    SignalInfo("vx_window_rel_error", "1", (), "window",
     f"Stride-averaged forward-velocity tracking error relative to the command (unitless): "
     f"|vx_cmd - vx_window_mean| / max(|vx_cmd|, {VX_REL_FLOOR:g} m/s). Unlike vx_rel_error it does not "
     "count the within-stride surge as error, so a threshold fitted on expert data is tight (it measures "
     "how well the expert keeps its mean speed) and a robot that moves smoothly but too slowly violates it."),
)


def _build() -> Mapping[str, SignalInfo]:
    out: dict[str, SignalInfo] = {}
    for info in _INFOS:
        if info.name in out:
            raise AssertionError(f"duplicate signal {info.name}")
        out[info.name] = info
    return types.MappingProxyType(out)


SIGNALS: Mapping[str, SignalInfo] = _build()
"""All signals, in a fixed order (per-step first, then window statistics)."""


NONNEGATIVE: frozenset[str] = frozenset(
    ("vx_error", "vy_error", "wz_error", "vel_error_norm", "vx_rel_error", "vy_rel_error", "wz_rel_error", "tilt",
     "orientation_error", "max_abs_torque", "power", "contact_count", "foot_slip", "swing_clearance", "action_rate",
     "foot_speed")
    + tuple(f"contact_{f}" for f, _ in _FOOT_LABELS) + tuple(f"foot_force_{f}" for f, _ in _FOOT_LABELS)
    + tuple(n for n, info in SIGNALS.items() if info.kind == "window" and n != "vx_window_mean")  # shares, phases, errors
)
"""Signals that are never negative by definition (absolute errors, magnitudes, counts, shares, forces):
``abs`` of one of them is the signal itself."""

if not NONNEGATIVE <= set(SIGNALS):
    raise AssertionError(f"NONNEGATIVE names unknown signals: {sorted(NONNEGATIVE - set(SIGNALS))}")


def signal_names(kind: Kind | None = None) -> tuple[str, ...]:
    """Names of the catalogued signals, optionally only one kind ("step" or "window")."""
    if kind not in (None, "step", "window"):
        raise SignalError(f"unknown signal kind {kind!r}; use 'step', 'window' or None")
    return tuple(n for n, s in SIGNALS.items() if kind is None or s.kind == kind)


def scalar_signal_names(kind: Kind | None = None) -> tuple[str, ...]:
    """Names of the scalar (shape ``()``) signals, the ones a predicate can compare directly."""
    return tuple(n for n in signal_names(kind) if SIGNALS[n].shape == ())


def get_signal_info(name: str) -> SignalInfo:
    """The signal called ``name``; raises :class:`SignalError` listing the valid names otherwise."""
    try:
        return SIGNALS[name]
    except KeyError:
        raise SignalError(f"unknown signal {name!r}; valid signals: {', '.join(SIGNALS)}") from None


def signals_markdown() -> str:
    """The catalogue as a Markdown table (name, kind, unit, shape, description)."""
    lines = [
        "| Signal | Kind | Unit | Shape | Meaning |",
        "|---|---|---|---|---|",
    ]
    for s in SIGNALS.values():
        shape = "scalar" if s.shape == () else "×".join(map(str, s.shape))
        desc = s.description.replace("|", "\\|")
        lines.append(f"| `{s.name}` | {s.kind} | {s.unit} | {shape} | {desc} |")
    return "\n".join(lines) + "\n"
