"""Names, numbers and limits of specloco's Barkour vB model.

Two orders are used, and they differ on purpose:

* **Joints and actuators** follow the reference model (MuJoCo Menagerie): abduction, hip, knee for each
  leg in the order ``LEGS = (front_left, hind_left, front_right, hind_right)``. Every 12-vector
  (joint angles, velocities, torques, actions) uses this order.
* **Feet in contact signals** use ``FEET = ("FL", "FR", "HL", "HR")`` (front pair first, then hind
  pair), the order in which gait patterns are usually written. Every 4-vector of per-foot values
  (contacts, clearance, slip) uses this order; ``FOOT_LEG_INDEX`` maps it to the leg order.

Numbers come from the reference model (masses, inertias, ranges) and from the paper's joystick env
(gains, damping, time steps, action scale and clip limits).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

MODEL_PATH: Path = Path(__file__).with_name("barkour_vb.xml")

LEGS: tuple[str, ...] = ("front_left", "hind_left", "front_right", "hind_right")
"""Leg order of joints and actuators (reference-model order)."""

JOINT_KINDS: tuple[str, ...] = ("abduction", "hip", "knee")

JOINT_NAMES: tuple[str, ...] = tuple(f"{kind}_{leg}" for leg in LEGS for kind in JOINT_KINDS)
"""The 12 hinge joints, in qpos[7:] / qvel[6:] / ctrl order."""

ACTUATOR_NAMES: tuple[str, ...] = JOINT_NAMES

FEET: tuple[str, ...] = ("FL", "FR", "HL", "HR")
"""Foot order of every per-foot signal (contacts, clearance, slip). Not the joint order."""

FOOT_LEGS: dict[str, str] = {"FL": "front_left", "FR": "front_right", "HL": "hind_left", "HR": "hind_right"}

FOOT_LEG_INDEX: tuple[int, ...] = tuple(LEGS.index(FOOT_LEGS[f]) for f in FEET)
"""For each foot in ``FEET`` order, the leg's index in ``LEGS`` order: (0, 2, 1, 3)."""

FOOT_GEOMS: tuple[str, ...] = tuple(f"foot_{FOOT_LEGS[f]}" for f in FEET)
FOOT_SITES: tuple[str, ...] = FOOT_GEOMS  # sites and collision spheres share their names
TORSO_BODY: str = "torso"
IMU_SITE: str = "imu_frame"
FLOOR_GEOM: str = "floor"
HOME_KEY: str = "home"

# --- masses (reference model, kg) ---
TORSO_MASS: float = 6.04352
ABDUCTION_LINK_MASS: float = 0.787
UPPER_LEG_MASS: float = 1.155
LOWER_LEG_MASS: float = 0.171238
TOTAL_MASS: float = TORSO_MASS + 4 * (ABDUCTION_LINK_MASS + UPPER_LEG_MASS + LOWER_LEG_MASS)  # 14.496472

# --- joints (rad) ---
_RANGE_PER_LEG = np.array([[-1.0472, 1.0472], [-1.54706, 3.02902], [0.0, 2.44346]])
_CTRL_PER_LEG = np.array([[-0.9472, 0.9472], [-1.44706, 2.92902], [0.1, 2.34346]])
JOINT_RANGE: np.ndarray = np.tile(_RANGE_PER_LEG, (4, 1))
"""(12, 2) hard joint limits of the model."""
CTRL_RANGE: np.ndarray = np.tile(_CTRL_PER_LEG, (4, 1))
"""(12, 2) actuator control ranges of the model."""

ENV_JOINT_LOWER: np.ndarray = np.tile(np.array([-0.7, -1.0, 0.05]), 4)
ENV_JOINT_UPPER: np.ndarray = np.tile(np.array([0.52, 2.1, 2.1]), 4)
"""(12,) the env's joint window: targets are clipped to it and leaving it terminates an episode."""

HOME_JOINTS: np.ndarray = np.tile(np.array([0.0, 0.5, 1.0]), 4)
"""(12,) joint angles of the ``home`` keyframe (knee = 0 is fully folded, larger is more extended)."""
HOME_TORSO_Z: float = 0.28
HOME_QPOS: np.ndarray = np.concatenate([[0.0, 0.0, HOME_TORSO_Z, 1.0, 0.0, 0.0, 0.0], HOME_JOINTS])
"""(19,) qpos of the ``home`` keyframe."""
HOME_CTRL: np.ndarray = HOME_JOINTS.copy()

# --- actuation (paper's joystick env) ---
KP: float = 35.0
"""Position-servo gain, N m / rad (gainprm[0] = KP, biasprm = [0, -KP, 0])."""
KD: float = 0.5239
"""Joint damping, N m s / rad, playing the derivative role of the PD servo."""
ARMATURE: float = 0.011
TORQUE_LIMIT: float = 18.0
"""Actuator force range is [-TORQUE_LIMIT, TORQUE_LIMIT] N m."""

# --- contact ---
FOOT_RADIUS: float = 0.0175
FOOT_FRICTION: tuple[float, float, float] = (0.8, 0.02, 0.01)
FLOOR_FRICTION: tuple[float, float, float] = (1.0, 0.005, 0.0001)

# --- physics ---
GRAVITY: float = 9.81
"""Gravitational acceleration, m/s² (the model's ``opt.gravity`` magnitude)."""

# --- timing ---
SIM_DT: float = 0.004
CTRL_DT: float = 0.02
N_SUBSTEPS: int = 5

# --- geometry (measured on the model, m) ---
THIGH_LENGTH: float = 0.19
"""Hip axis to knee axis, perpendicular to the hip axis."""
SHANK_LENGTH: float = 0.228
"""Knee axis to foot centre."""
LEG_LENGTH_HOME: float = 0.27179
"""Hip anchor to foot centre in the ``home`` pose."""
LEG_LENGTH_MAX: float = 0.41754
"""Hip anchor to foot centre at the knee's joint limit (most extended reachable pose)."""
