"""The hand-designed joystick reward (the Barkour reward of the MJX tutorial), as a reward source.

reward = clip(dt · Σ_k scale_k · term_k, 0, 10000), with the terms (σ = 0.25):

=================  =====  ==========================================================================
term               scale  value
=================  =====  ==========================================================================
tracking_lin_vel    1.5   exp(-((vx_cmd - vx)² + (vy_cmd - vy)²) / σ), body frame
tracking_ang_vel    0.8   exp(-(wz_cmd - wz)² / σ)
lin_vel_z          -2.0   vz² (body frame)
ang_vel_xy         -0.05  wx² + wy²
orientation        -5.0   squared horizontal part of the torso's up axis = 1 - (cos roll · cos pitch)²
torques            -2e-4  ‖τ‖₂ + ‖τ‖₁
action_rate        -0.01  Σ (a - a_prev)²
stand_still        -0.5   Σ |q - q_home|, only when ‖cmd_xy‖ < 0.1
termination        -1.0   1 on a terminating step (fall, joint limit, ...; not the time limit)
feet_air_time       0.2   Σ_feet (air_time - 0.1) at touchdown, only when ‖cmd_xy‖ > 0.05
foot_slip          -0.1   Σ_feet horizontal foot speed² for feet near the ground (< 3 cm, or touching last step)
=================  =====  ==========================================================================

Touchdown uses a filtered contact (contact now or at the previous step). Each term is logged as
``reward/<term>`` = dt · scale · term (its share of the reward before the clip).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import jax.numpy as jnp

from specloco.rewards.base import RewardError

TERMS: tuple[str, ...] = (
    "tracking_lin_vel", "tracking_ang_vel", "lin_vel_z", "ang_vel_xy", "orientation", "torques",
    "action_rate", "stand_still", "termination", "feet_air_time", "foot_slip",
)


@dataclass(frozen=True)
class HeuristicConfig:
    """Scales and shape parameters of the heuristic reward (defaults: the MJX tutorial's)."""

    tracking_lin_vel: float = 1.5
    tracking_ang_vel: float = 0.8
    lin_vel_z: float = -2.0
    ang_vel_xy: float = -0.05
    orientation: float = -5.0
    torques: float = -0.0002
    action_rate: float = -0.01
    stand_still: float = -0.5
    termination: float = -1.0
    feet_air_time: float = 0.2
    foot_slip: float = -0.1
    tracking_sigma: float = 0.25
    air_time_target: float = 0.1
    slip_height: float = 0.03
    clip_max: float = 10000.0

    def __post_init__(self):
        if self.tracking_sigma <= 0:
            raise RewardError(f"heuristic reward: tracking_sigma must be > 0, got {self.tracking_sigma}")


class HeuristicReward:
    """The tutorial's joystick reward. State: per-foot air time and last raw contact (FEET order)."""

    name = "heuristic"
    metric_names: tuple[str, ...] = tuple(f"reward/{t}" for t in TERMS)

    def __init__(self, config: HeuristicConfig | None = None):
        self.config = config or HeuristicConfig()

    def init(self, signals):
        return {"feet_air_time": jnp.zeros(4, jnp.float32), "last_contact": jnp.zeros(4, jnp.float32)}

    def __call__(self, state, signals, info):
        cfg = self.config
        dt = float(info["dt"])
        s = signals
        cmd = info["command"]
        contact = jnp.stack([s["contact_fl"], s["contact_fr"], s["contact_hl"], s["contact_hr"]])
        last = state["last_contact"]
        filt = jnp.maximum(contact, last)
        air = state["feet_air_time"]
        first_contact = (air > 0.0) & (filt > 0.5)
        air = air + dt
        cmd_xy = jnp.linalg.norm(cmd[:2])
        near = jnp.maximum((s["foot_height"] < cfg.slip_height).astype(jnp.float32), last)
        tau = s["joint_torque"]
        terms = {
            "tracking_lin_vel": jnp.exp(-(jnp.square(cmd[0] - s["vx"]) + jnp.square(cmd[1] - s["vy"])) / cfg.tracking_sigma),
            "tracking_ang_vel": jnp.exp(-jnp.square(cmd[2] - s["wz"]) / cfg.tracking_sigma),
            "lin_vel_z": jnp.square(s["vz"]),
            "ang_vel_xy": jnp.square(s["wx"]) + jnp.square(s["wy"]),
            "orientation": 1.0 - jnp.square(jnp.cos(s["roll"]) * jnp.cos(s["pitch"])),
            "torques": jnp.sqrt(jnp.sum(jnp.square(tau))) + jnp.sum(jnp.abs(tau)),
            "action_rate": s["action_rate"],
            "stand_still": jnp.sum(jnp.abs(s["joint_pos_offset"])) * (cmd_xy < 0.1),
            "termination": info["done"],
            "feet_air_time": jnp.sum((air - cfg.air_time_target) * first_contact) * (cmd_xy > 0.05),
            "foot_slip": jnp.sum(jnp.square(s["foot_speed"]) * near),
        }
        weighted = {k: dt * getattr(cfg, k) * jnp.asarray(v, jnp.float32) for k, v in terms.items()}
        total = sum(weighted.values())
        reward = jnp.clip(total, 0.0, cfg.clip_max).astype(jnp.float32)
        new_state = {"feet_air_time": air * (1.0 - filt), "last_contact": contact}
        metrics = {f"reward/{k}": v.astype(jnp.float32) for k, v in weighted.items()}
        return new_state, reward, metrics


def with_overrides(overrides: dict[str, float]) -> HeuristicReward:
    """A heuristic reward with some scales replaced, e.g. ``{"foot_slip": 0.0}``."""
    valid = {f.name for f in dataclasses.fields(HeuristicConfig)}
    bad = sorted(set(overrides) - valid)
    if bad:
        raise RewardError(f"heuristic reward: unknown key(s) {', '.join(bad)}; valid: {', '.join(sorted(valid))}")
    return HeuristicReward(dataclasses.replace(HeuristicConfig(), **overrides))
