"""The documented alias table: names language models use for a quantity → specloco registry signals.

A name is looked up after normalisation (lower case, every run of non-alphanumerics → ``_``; a second
try ignores the underscores altogether, so ``P_2_contact``, ``p2contact`` and ``P_2contact`` match).
Each entry maps to an expression over registry signals in the canonical formula syntax. Signed
registry signals (``roll``, ``pitch``, ``joint_torque``, ``joint_vel``) map to themselves; the
importer reads a one-sided upper bound on one of them (``Roll <= theta_max``) as a bound on its
magnitude (see :data:`MAGNITUDE_OF`), the way the paper's code evaluated it. ``kind`` says how
faithful the mapping is:

* ``exact``: the same quantity;
* ``approximate``: the closest registry quantity; the import report says what differs.

Names the table does not list are read word by word by two documented rules (:func:`lookup_alias`):
velocity errors in any word order (``vel_err_x``, ``velocity_error_yaw``, ``err_wz``, ``yawRateErr``),
absolute or relative to the command (``vx_err_rel``, ``normalizedYawRateError``), and per-foot forces
and contacts (``foot_force_RL``, ``force_FL``, ``GRF_rear_right``; RL/RR are the hind legs, as "rear").
Names of quantities the registry does not measure are in :data:`UNMEASURED`, with the reason given in
the import report (and the closest signal, if any). Single Greek letters (``tau``, ``theta``,
``phi``) are deliberately not aliases: models use them for thresholds.

:func:`alias_table_markdown` renders the table for the documentation.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from specloco.catalog import VX_REL_FLOOR


@dataclass(frozen=True)
class Alias:
    """One alias target.

    Attributes:
        expr: canonical expression over registry signals (``abs(roll)``, ``vx_error``).
        kind: ``exact`` or ``approximate``.
        note: what differs, for approximate mappings (goes into the import report).
    """

    expr: str
    kind: str = "exact"
    note: str = ""


def norm_key(name: str) -> str:
    """Lower case, non-alphanumerics → ``_`` (collapsed, stripped)."""
    return re.sub(r"[^a-z0-9]+", "_", str(name).lower()).strip("_")


def compact_key(name: str) -> str:
    """:func:`norm_key` without underscores."""
    return norm_key(name).replace("_", "")


_VEL = "approximate"

_FORWARD_RELATIVE_NOTE = (
    f"a command-relative error naming no axis read as the forward one, vx_rel_error = |vx_cmd - vx| / "
    f"max(|vx_cmd|, {VX_REL_FLOOR:g}) (the paper's code normalised only the forward error by the command, "
    f"its lateral and yaw terms had weight 0.01); the lateral and yaw ones are vy_rel_error and wz_rel_error")

# target expression -> (names, kind, note)
_TABLE: list[tuple[str, tuple[str, ...], str, str]] = [
    # velocities and commands
    ("vx", ("v_x", "vx", "forward_velocity", "forward_speed", "base_vx", "body_vx", "lin_vel_x",
            "linear_velocity_x", "velocity_x", "vel_x", "v_forward", "base_forward_velocity", "v_fwd"), "exact", ""),
    ("vy", ("v_y", "vy", "lateral_velocity", "lateral_speed", "base_vy", "body_vy", "lin_vel_y",
            "linear_velocity_y", "velocity_y", "vel_y", "sideways_velocity"), "exact", ""),
    ("wz", ("w_z", "wz", "omega_z", "omega", "yaw_rate", "yaw_velocity", "angular_velocity_z", "ang_vel_z",
            "ang_vel_yaw", "omega_yaw", "turn_rate", "r_yaw"), "exact", ""),
    ("vx_cmd", ("v_x_cmd", "vx_cmd", "v_x_command", "vx_command", "cmd_vx", "command_vx", "commanded_vx",
                "v_x_des", "vx_des", "v_x_desired", "vx_ref", "v_x_ref", "v_x_star", "vx_star", "v_x_target",
                "vx_target", "forward_velocity_command", "commanded_forward_velocity", "v_cmd_x", "v_x_c"),
     "exact", ""),
    ("vy_cmd", ("v_y_cmd", "vy_cmd", "v_y_command", "vy_command", "cmd_vy", "command_vy", "commanded_vy",
                "v_y_des", "vy_des", "v_y_desired", "vy_ref", "v_y_ref", "v_y_star", "vy_target",
                "lateral_velocity_command", "v_cmd_y", "v_y_c"), "exact", ""),
    ("wz_cmd", ("w_z_cmd", "wz_cmd", "omega_z_cmd", "omega_cmd", "omega_z_command", "yaw_rate_cmd",
                "yaw_rate_command", "commanded_yaw_rate", "cmd_wz", "command_wz", "omega_z_des", "wz_des",
                "omega_z_ref", "wz_ref", "omega_z_star", "wz_target", "w_cmd_z", "omega_z_c"), "exact", ""),
    ("vx_error", ("e_vx", "vx_error", "v_x_error", "vx_err", "err_vx", "error_vx", "e_v_x", "delta_vx",
                  "forward_velocity_error", "forward_velocity_tracking_error", "forward_tracking_error",
                  "vel_error_x", "tracking_error_x", "abs_vx_error"), "exact", ""),
    ("vy_error", ("e_vy", "vy_error", "v_y_error", "vy_err", "err_vy", "error_vy", "e_v_y", "delta_vy",
                  "lateral_velocity_error", "lateral_velocity_tracking_error", "lateral_tracking_error",
                  "vel_error_y", "tracking_error_y"), "exact", ""),
    ("wz_error", ("e_wz", "wz_error", "w_z_error", "wz_err", "err_wz", "e_w_z", "e_omega_z", "e_omega",
                  "omega_z_error", "yaw_rate_error", "yaw_rate_tracking_error", "e_yaw_rate", "e_yaw",
                  "delta_wz", "angular_velocity_error", "yaw_tracking_error"), "exact", ""),
    ("vx_rel_error", ("vx_rel_error", "vx_error_rel", "vx_err_rel", "rel_vx_error", "relative_vx_error",
                      "vx_relative_error", "normalized_vx_error", "normalised_vx_error", "vx_error_normalized",
                      "vx_error_normalised", "e_vx_rel", "rel_e_vx", "relative_forward_velocity_error",
                      "normalized_forward_velocity_error", "normalised_forward_velocity_error",
                      "forward_velocity_relative_error"), "exact", ""),
    ("vy_rel_error", ("vy_rel_error", "vy_error_rel", "vy_err_rel", "rel_vy_error", "relative_vy_error",
                      "vy_relative_error", "normalized_vy_error", "normalised_vy_error", "vy_error_normalized",
                      "vy_error_normalised", "e_vy_rel", "rel_e_vy", "relative_lateral_velocity_error",
                      "normalized_lateral_velocity_error", "normalised_lateral_velocity_error",
                      "lateral_velocity_relative_error"), "exact", ""),
    ("wz_rel_error", ("wz_rel_error", "wz_error_rel", "wz_err_rel", "rel_wz_error", "relative_wz_error",
                      "wz_relative_error", "normalized_wz_error", "normalised_wz_error", "wz_error_normalized",
                      "wz_error_normalised", "e_wz_rel", "rel_e_wz", "relative_yaw_rate_error",
                      "normalized_yaw_rate_error", "normalised_yaw_rate_error", "yaw_rate_relative_error"),
     "exact", ""),
    ("vx_window_mean", ("vx_window_mean", "vx_mean", "mean_vx", "vx_avg", "avg_vx", "average_vx",
                        "mean_forward_velocity", "average_forward_velocity", "stride_averaged_vx",
                        "vx_stride_mean", "stride_mean_vx"), "exact", ""),
    ("vx_window_rel_error", ("vx_window_rel_error", "vx_mean_rel_error", "mean_vx_rel_error",
                             "vx_avg_rel_error", "stride_averaged_vx_rel_error", "vx_stride_rel_error",
                             "relative_mean_vx_error", "relative_average_velocity_error",
                             "stride_averaged_velocity_error", "mean_velocity_relative_error"), "exact", ""),
    ("vx_rel_error", ("relative_velocity_error", "normalised_velocity_error", "normalized_velocity_error",
                      "relative_velocity_tracking_error", "normalised_velocity_tracking_error",
                      "normalized_velocity_tracking_error", "relative_tracking_error", "normalised_tracking_error",
                      "normalized_tracking_error", "velocity_error_relative_to_the_command",
                      "velocity_error_relative_to_command", "relative_speed_error", "normalised_speed_error",
                      "normalized_speed_error"), _VEL, _FORWARD_RELATIVE_NOTE),
    ("vel_error_norm", ("velocity_tracking_error", "vel_error_norm", "velocity_error", "velocity_error_norm",
                        "vel_tracking_error", "tracking_error", "command_tracking_error", "e_vel", "e_v",
                        "vel_err", "v_err", "speed_tracking_error", "planar_velocity_error",
                        "linear_velocity_error", "e_track", "twist_error"),
     _VEL, "registry vel_error_norm is the planar error sqrt((vx_cmd-vx)^2 + (vy_cmd-vy)^2); "
           "it carries no yaw-rate term and no normalisation by the command"),
    # attitude and height
    ("roll", ("roll", "body_roll", "base_roll", "torso_roll", "roll_angle", "abs_roll", "roll_abs",
                   "phi_roll", "roll_magnitude"), "exact", ""),
    ("pitch", ("pitch", "body_pitch", "base_pitch", "torso_pitch", "pitch_angle", "abs_pitch", "pitch_abs",
                    "theta_pitch", "pitch_magnitude"), "exact", ""),
    ("tilt", ("tilt", "body_tilt", "body_tilt_angle", "tilt_angle", "base_tilt", "torso_tilt", "max_tilt",
              "inclination", "body_inclination", "roll_pitch_max", "max_roll_pitch"), "exact", ""),
    ("orientation_error", ("orientation_error", "orient_error", "orient_err", "orientation_err", "attitude_error",
                           "body_orientation_error", "base_orientation_error", "upright_error", "uprightness_error",
                           "orientation_deviation", "gravity_alignment_error", "projected_gravity_error",
                           "tilt_from_upright", "deviation_from_upright"), "exact", ""),
    ("base_height", ("base_height", "z_base", "h_base", "torso_height", "z_torso", "h_torso", "body_height",
                     "z_body", "base_z", "torso_z", "body_z", "trunk_height", "root_height", "z", "h", "height",
                     "base_pos_z", "standing_height", "ride_height"), "exact", ""),
    ("com_height", ("com_height", "z_com", "com_z", "h_com", "center_of_mass_height", "centre_of_mass_height",
                    "z_cm", "cog_height", "z_cog", "h_cm"), "exact", ""),
    # effort
    ("joint_torque", ("joint_torque", "joint_torques", "torques", "tau_j", "motor_torque", "motor_torques",
                      "actuator_torque", "actuator_torques"), "exact", ""),
    ("max_abs_torque", ("torque", "abs_torque", "max_abs_torque", "max_torque", "peak_torque",
                        "joint_torque_magnitude", "max_joint_torque", "torque_magnitude"), "exact", ""),
    ("joint_vel", ("joint_velocity", "joint_velocities", "joint_vel", "qvel", "q_dot", "qdot", "dq",
                        "joint_speed", "joint_speeds"), "exact", ""),
    ("power", ("power", "mechanical_power", "joint_power", "motor_power", "actuator_power", "power_consumption",
               "instantaneous_power", "abs_power"), "exact", ""),
    # contacts and feet
    ("contact_count", ("contact_count", "n_contact", "n_contacts", "n_stance_contacts", "n_stance", "num_contacts",
                       "number_of_contacts", "n_c", "nc", "feet_in_contact", "n_feet_in_contact",
                       "num_feet_in_contact", "stance_count", "support_count", "n_support", "foot_contact_count",
                       "ground_contacts", "n_feet_contact", "contacts", "num_stance_feet", "n_stance_feet"),
     "exact", ""),
    ("foot_slip", ("slip", "foot_slip", "feet_slip", "slip_velocity", "foot_slip_velocity", "stance_slip",
                   "slippage", "slip_speed", "stance_foot_velocity", "foot_sliding", "stance_foot_speed"), "exact", ""),
    ("swing_clearance", ("swing_clearance", "foot_clearance", "clearance", "swing_height", "swing_foot_clearance",
                         "step_height", "toe_clearance", "swing_foot_height", "foot_lift", "foot_lift_height"),
     "exact", ""),
    ("action_rate", ("action_rate", "action_smoothness", "action_delta", "delta_action", "action_change",
                     "action_diff", "action_difference", "action_jerk"), "exact", ""),
    ("action_rate", ("smoothness", "control_smoothness", "motion_smoothness", "smoothness_cost"),
     "approximate", "'smoothness' read as the action change sum((a - a_prev)^2) (action_rate); "
                    "other notions of smoothness (jerk, base acceleration) are not in the registry"),
    # window statistics
    ("p_flight", ("p_flight", "flight_fraction", "flight_ratio", "flight_share", "p_0contact", "p_zero_contact",
                  "p_no_contact", "aerial_fraction", "p_aerial", "p_air", "frac_flight", "p_0"), "exact", ""),
    ("p_1contact", ("p_1contact", "p_one_contact", "p_single_contact", "single_support_fraction", "p_1"), "exact", ""),
    ("p_2contact", ("p_2contact", "p_two_contact", "p_double_contact", "two_contact_fraction",
                    "double_support_fraction", "p_2feet", "p_2"), "exact", ""),
    ("p_3plus", ("p_3plus", "p_3_plus", "p_three_plus", "p_3contact_plus", "p_3_or_more", "p_3ormore", "p_ge3",
                 "p_geq3", "three_plus_contact_fraction", "p_3plus_contact", "p_3plus_contacts", "p_3p"), "exact", ""),
    ("p_diag2", ("p_diag2", "p_diag", "p_diagonal", "p_diagonal_pair", "p_diag_pair", "diag2",
                 "diagonal_fraction", "diagonal_pair_fraction", "p_diag_2contact", "p_trot_support"), "exact", ""),
    ("p_front_pair", ("p_front_pair", "p_front", "p_front_only", "p_fore_pair", "p_front_pair_contact",
                      "front_pair_fraction", "front_pair_contact_fraction", "p_front_support"), "exact", ""),
    ("p_hind_pair", ("p_hind_pair", "p_hind", "p_hind_only", "p_rear_pair", "p_rear", "p_rear_only", "p_back_pair",
                     "p_hind_pair_contact", "hind_pair_fraction", "hind_pair_contact_fraction",
                     "p_hind_support"), "exact", ""),
    ("duty_factor", ("duty_factor", "duty", "df", "duty_cycle", "duty_ratio", "stance_fraction", "stance_ratio",
                     "mean_duty_factor", "stance_duty"), "exact", ""),
    ("diag_sync_error", ("diag_sync_error", "diagonal_pair_sync_error", "diagonal_sync_error", "e_diag_sync",
                         "diag_sync", "diagonal_synchronization_error", "diagonal_synchronisation_error",
                         "diag_pair_sync_error", "e_diag", "diagonal_desync"), "exact", ""),
    ("front_sync_error", ("front_sync_error", "front_pair_sync_error", "e_front_sync", "fore_sync_error",
                          "front_synchronization_error", "front_synchronisation_error", "front_desync"), "exact", ""),
    ("hind_sync_error", ("hind_sync_error", "hind_pair_sync_error", "e_hind_sync", "rear_sync_error",
                         "rear_pair_sync_error", "hind_synchronization_error", "hind_synchronisation_error",
                         "hind_desync"), "exact", ""),
    ("front_hind_phase", ("front_hind_phase", "front_hind_phase_offset", "fh_phase", "phase_offset",
                          "front_hind_lag", "front_to_hind_phase", "phi_fh", "pair_phase_offset"), "exact", ""),
    ("front_hind_phase", ("front_hind_phase_error", "phase_error", "front_hind_phase_err", "fh_phase_error",
                          "e_phase", "bound_phase_error"),
     "approximate", "registry front_hind_phase is the phase offset itself (a fraction of the window in "
                    "[0, 1)), not its distance from a nominal offset; a two-sided range on it expresses the "
                    "same intent"),
]

for _foot, _long in (("fl", ("front_left", "left_front", "lf")), ("fr", ("front_right", "right_front", "rf")),
                     ("hl", ("hind_left", "rear_left", "back_left", "left_hind", "left_rear", "rl", "lh")),
                     ("hr", ("hind_right", "rear_right", "back_right", "right_hind", "right_rear", "rr", "rh"))):
    _names = [f"contact_{_foot}", f"c_{_foot}", f"{_foot}_contact"]
    for _l in _long:
        _names += [f"contact_{_l}", f"{_l}_contact", f"c_{_l}", f"{_l}_foot_contact", f"{_l}_in_contact"]
    _TABLE.append((f"contact_{_foot}", tuple(_names), "exact", ""))

#: Signed registry signals whose one-sided upper bound means a bound on the magnitude.
MAGNITUDE_OF: dict[str, str] = {
    "roll": "abs(roll)",
    "pitch": "abs(pitch)",
    "joint_torque": "max_abs_torque",
    "joint_vel": "abs(joint_vel)",
    "joint_pos_offset": "abs(joint_pos_offset)",
}

#: Quantities models ask for that the registry does not measure: normalised name → (reason, closest).
UNMEASURED: dict[str, tuple[str, str | None]] = {}
for _names, _reason, _closest in (
    (("energy_efficiency", "cost_of_transport", "cot", "energy", "energy_consumption", "energy_per_distance",
      "efficiency", "specific_resistance", "effort", "energy_cost"),
     "no registry signal measures energy efficiency (cost of transport needs distance and mass); "
     "`power` is the motors' mechanical power, not an efficiency", "power"),
    (("gait_phase", "phase", "leg_phase", "foot_phase", "gait_cycle_phase"),
     "the registry has no gait-phase clock (only contact-based window statistics)", "front_hind_phase"),
    (("stride_length", "step_length", "stride_frequency", "step_frequency", "cadence", "stride_period",
      "gait_period", "cycle_time", "t_gait"),
     "stride timing and length are not registry signals", None),
    (("heading", "yaw", "yaw_angle", "heading_error", "heading_drift", "lateral_drift", "position_error",
      "distance", "x_position", "y_position"),
     "the registry has velocities, not positions or headings", "wz_error"),
    (("base_acceleration", "acceleration", "jerk", "base_jerk", "vertical_acceleration", "body_acceleration"),
     "accelerations are not registry signals", None),
    (("foot_force", "contact_force", "ground_reaction_force", "grf", "impact_force", "normal_force", "foot_forces",
      "contact_forces", "total_contact_force", "total_grf"),
     "the registry has the normal contact force per foot (foot_force_fl, foot_force_fr, foot_force_hl, "
     "foot_force_hr), not one force for all feet; name the foot", "foot_force_fl"),
    (("self_collision", "collision", "knee_contact", "body_contact"),
     "collisions other than foot contacts are not registry signals", None),
    (("joint_position", "joint_angle", "joint_limit_margin", "joint_pos", "q"),
     "absolute joint angles are not registry signals (joint_pos_offset is the offset from the standing pose)",
     "joint_pos_offset"),
):
    for _n in _names:
        UNMEASURED[norm_key(_n)] = (_reason, _closest)


def _build_index() -> tuple[dict[str, Alias], dict[str, Alias]]:
    by_norm: dict[str, Alias] = {}
    by_compact: dict[str, Alias] = {}
    for expr, names, kind, note in _TABLE:
        alias = Alias(expr, kind, note)
        for n in names:
            k = norm_key(n)
            if k in by_norm and by_norm[k] != alias:
                raise AssertionError(f"alias {n!r} maps to two targets")
            by_norm[k] = alias
            by_compact.setdefault(compact_key(n), alias)
    return by_norm, by_compact


_BY_NORM, _BY_COMPACT = _build_index()


def name_tokens(name: str) -> tuple[str, ...]:
    """The words of a name: camelCase split (``yawRateErr`` → yaw, rate, err), then :func:`norm_key` parts."""
    spaced = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", str(name))
    return tuple(t for t in norm_key(spaced).split("_") if t)


# Name rules: what the table cannot list, every order and spelling of the words of a velocity error or of
# a per-foot quantity. A rule applies only when every word of the name is one of its words.
_ERROR_WORDS = frozenset({"err", "error", "errors", "e", "dev", "deviation", "delta", "diff", "difference"})
_RELATIVE_WORDS = frozenset({"rel", "relative", "normalised", "normalized", "normalise", "normalize"})
_RELATIVE_FILLERS = frozenset({"to", "the", "of", "by", "wrt", "vs", "versus", "over"})  # "relative to the command"
_VELOCITY_WORDS = frozenset({"v", "vel", "velocity", "lin", "linear", "speed", "ang", "angular", "rate", "track",
                             "tracking", "cmd", "command", "commanded", "abs", "body", "base"})
_EXPLICIT_AXES = {"vx": "vx", "vy": "vy", "wz": "wz", "omega": "wz", "omegaz": "wz"}
_AXIS_WORDS = {"x": "vx", "fwd": "vx", "forward": "vx", "longitudinal": "vx", "y": "vy", "lat": "vy",
               "lateral": "vy", "side": "vy", "sideways": "vy", "yaw": "wz", "turn": "wz", "turning": "wz"}
_FOOT_CODES = {"fl": "fl", "lf": "fl", "fr": "fr", "rf": "fr", "hl": "hl", "lh": "hl", "rl": "hl", "bl": "hl",
               "hr": "hr", "rh": "hr", "rr": "hr", "br": "hr"}
_FRONT_WORDS = frozenset({"front", "fore"})
_HIND_WORDS = frozenset({"hind", "rear", "back"})
_FORCE_WORDS = frozenset({"force", "forces", "grf", "load", "reaction", "fz", "fn"})
_CONTACT_WORDS = frozenset({"contact", "stance", "touchdown", "grounded", "touch", "touching"})
_FOOT_FILLERS = frozenset({"foot", "feet", "leg", "paw", "toe", "ground", "floor", "normal", "vertical", "z",
                           "indicator", "flag", "state", "is", "in", "on", "of"})


def _velocity_error_rule(words: tuple[str, ...]) -> Alias | None:
    """``vel_err_x``, ``velocity_error_yaw``, ``err_wz``, ``yawRateErr`` → ``vx_error``/``vy_error``/``wz_error``;
    with a relative word (rel, relative, normalised, normalized: ``vx_err_rel``, ``normalized_vy_error``,
    ``yaw rate error relative to the command``) → the command-relative ``vx_rel_error``/``vy_rel_error``/
    ``wz_rel_error``, and a relative velocity or tracking error naming no axis → ``vx_rel_error``
    (approximate: the forward one).

    A plain axis word (x, y, yaw) needs a velocity word beside it (``err_x`` may be a position error);
    ``vx``/``vy``/``wz``/``omega`` (and ``w`` with ``z``) are velocities themselves."""
    ws = set(words)
    if not ws & _ERROR_WORDS:
        return None
    relative = bool(ws & _RELATIVE_WORDS)
    axes = {_EXPLICIT_AXES[w] for w in ws if w in _EXPLICIT_AXES}
    explicit = bool(axes)
    used = set(_ERROR_WORDS | _VELOCITY_WORDS | set(_EXPLICIT_AXES))
    if relative:
        used |= _RELATIVE_WORDS | _RELATIVE_FILLERS
    if {"w", "z"} <= ws:
        axes.add("wz")
        explicit = True
        used |= {"w", "z"}
    elif "z" in ws and ws & {"ang", "angular", "rate"}:
        axes.add("wz")
        used.add("z")
    axes |= {_AXIS_WORDS[w] for w in ws if w in _AXIS_WORDS}
    used |= set(_AXIS_WORDS)
    if ws - used or len(axes) > 1 or not (explicit or ws & _VELOCITY_WORDS):
        return None
    if not axes:
        return Alias("vx_rel_error", _VEL, _FORWARD_RELATIVE_NOTE) if relative else None
    return Alias(f"{axes.pop()}_{'rel_' if relative else ''}error")


def _foot_rule(words: tuple[str, ...]) -> Alias | None:
    """``foot_force_RL``, ``force_FL``, ``GRF_rear_right``, ``FootForce_LH``, ``stance_FR`` → the per-foot
    registry signal. Foot codes: FL/FR/HL/HR, LF/RF/LH/RH, and RL/RR (rear = hind) or BL/BR (back)."""
    ws = set(words)
    feet = {_FOOT_CODES[w] for w in ws if w in _FOOT_CODES}
    used = set(_FOOT_CODES)
    side = ws & {"left", "right"}
    end = "f" if ws & _FRONT_WORDS else "h" if ws & _HIND_WORDS else None
    if len(side) == 1 and end and not (ws & _FRONT_WORDS and ws & _HIND_WORDS):
        feet.add(end + ("l" if side == {"left"} else "r"))
        used |= {"left", "right"} | _FRONT_WORDS | _HIND_WORDS
    kinds = {"foot_force" for w in ws if w in _FORCE_WORDS} | {"contact" for w in ws if w in _CONTACT_WORDS}
    used |= _FORCE_WORDS | _CONTACT_WORDS | _FOOT_FILLERS
    if ws - used or len(feet) != 1 or len(kinds) != 1:
        return None
    return Alias(f"{kinds.pop()}_{feet.pop()}")


_NAME_RULES = (_velocity_error_rule, _foot_rule)


def lookup_alias(name: str) -> Alias | None:
    """The alias target of an LLM signal name, or ``None``: the table, then the name rules."""
    k = norm_key(name)
    if k in _BY_NORM:
        return _BY_NORM[k]
    found = _BY_COMPACT.get(compact_key(name))
    if found is not None:
        return found
    words = name_tokens(name)
    for rule in _NAME_RULES:
        found = rule(words)
        if found is not None:
            return found
    return None


def lookup_unmeasured(name: str) -> tuple[str, str | None] | None:
    """``(reason, closest signal or None)`` for a quantity the registry does not measure."""
    return UNMEASURED.get(norm_key(name))


def alias_table() -> list[tuple[str, str, tuple[str, ...], str]]:
    """``[(target, kind, names, note), ...]`` in table order (for docs and tests)."""
    return [(expr, kind, names, note) for expr, names, kind, note in _TABLE]


def alias_table_markdown() -> str:
    """The alias table as Markdown."""
    lines = ["| Registry expression | Kind | LLM names (normalised) | Note |", "|---|---|---|---|"]
    for expr, kind, names, note in alias_table():
        lines.append(f"| `{expr}` | {kind} | {', '.join(names)} | {note} |")
    lines += ["", "Names the table does not list are read word by word (camelCase split too) by two rules:", ""]
    lines += [f"- {' '.join(rule.__doc__.split())}" for rule in _NAME_RULES]
    lines += ["", "| Not measured | Reason | Closest signal |", "|---|---|---|"]
    seen: dict[str, list[str]] = {}
    for k, (reason, closest) in UNMEASURED.items():
        seen.setdefault(f"{reason}\x00{closest}", []).append(k)
    for key, names in seen.items():
        reason, closest = key.split("\x00")
        lines.append(f"| {', '.join(names)} | {reason} | {closest if closest != 'None' else '-'} |")
    return "\n".join(lines) + "\n"
