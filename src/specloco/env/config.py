"""The joystick env's configuration: the config dataclasses, :func:`default_config` per setting,
dotted-key overrides (:func:`specloco._overrides.override`) and validation (MuJoCo Playground's ``default_config()`` beside the env).

What each section means for the env's dynamics, commands and curriculum is described in
:mod:`specloco.env.joystick`.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

from specloco._overrides import override
from specloco.env import EnvConfigError, PhysicsBackendError
from specloco.robot import constants as C
from specloco.vocab import DEFAULT_SIGNAL_WINDOW, REGIME_THRESHOLDS, Setting, SettingError


@dataclass(frozen=True)
class CommandConfig:
    """Joystick command sampling.

    Attributes:
      vx_max: top forward speed when the curriculum is off, m/s.
      vy_max: lateral commands are U[-vy_max, vy_max], m/s.
      wz_max: yaw-rate commands are U[-wz_max, wz_max], rad/s.
      resample_steps: a new command every this many control steps (and at each episode start).
      regime_probs: probabilities of walking-trot, trot and bound commands.
      regime_edges: lower vx edges of the three regimes; a regime spans up to the next edge (the last
        up to vmax). A regime is reachable when its lower edge is below vmax.
      bound_straight: bound commands have vy = wz = 0.
      fixed: if set, (vx, vy, wz) used for every episode, never resampled.
      clear_windows_on_resample: a mid-episode resample resets the signal window and re-initialises
        the reward state as an episode start does (the paper's code zeroed its histories on a command
        reset).
    """

    vx_max: float = 1.9
    vy_max: float = 0.2
    wz_max: float = 0.2
    resample_steps: int = 500
    regime_probs: tuple[float, float, float] = (0.25, 0.35, 0.40)
    regime_edges: tuple[float, float, float] = (0.0, *REGIME_THRESHOLDS)
    bound_straight: bool = True
    fixed: tuple[float, float, float] | None = None
    clear_windows_on_resample: bool = True


@dataclass(frozen=True)
class GaitConfig:
    """Gait modes from |vx_cmd|: thresholds between walking-trot/trot and trot/bound, and hysteresis."""

    thresholds: tuple[float, float] = REGIME_THRESHOLDS
    hysteresis: float = 0.0


@dataclass(frozen=True)
class CurriculumConfig:
    """Forward-speed curriculum (see the module docstring); the defaults are the gait-agnostic setting's.

    Attributes:
      enabled: use the stages (else vmax = command.vx_max).
      vx_max_stages: vmax of each stage, m/s.
      steps_per_stage: per-env control steps per stage (paper scale, 400 M env steps over 8192 envs:
        50 M / 8192 ≈ 6104 for 8 stages; the gait-aware 3 stages use 133 M / 8192 ≈ 16276).
      start_level: stage of a fresh env (a trainer resuming at stage k sets k).
    """

    enabled: bool = True
    vx_max_stages: tuple[float, ...] = (0.5, 0.75, 1.0, 1.2, 1.4, 1.6, 1.8, 1.9)
    steps_per_stage: int = 6104
    start_level: int = 0


@dataclass(frozen=True)
class NoiseConfig:
    """Uniform observation noise U[-obs, obs] added after the clip (0 disables)."""

    obs: float = 0.05


@dataclass(frozen=True)
class PushConfig:
    """Random pushes: every ``interval`` steps the torso's xy velocity gets ``kick_vel`` in a random direction."""

    enabled: bool = False
    interval: int = 10
    kick_vel: float = 0.05


@dataclass(frozen=True)
class DRConfig:
    """Domain randomisation (:func:`~specloco.env.randomize.randomization_fn`), per env and training run.

    Attributes:
      enabled: ``make_randomization_fn`` returns None when False.
      friction: range of the sliding friction of every geom (so of every foot-floor contact).
      kp_delta: range of the offset added to kp 35 (the bias is matched: biasprm[1] = -kp).
    """

    enabled: bool = True
    friction: tuple[float, float] = (0.6, 1.4)
    kp_delta: tuple[float, float] = (-5.0, 5.0)


@dataclass(frozen=True)
class TerminationConfig:
    """Termination: torso height below ``min_height`` (``min_height_bound`` in bound mode if set)."""

    min_height: float = 0.18
    min_height_bound: float | None = None


@dataclass(frozen=True)
class EnvConfig:
    """The joystick env's configuration (one per setting, see :func:`default_config`).

    Attributes:
      setting: "gait_aware" (gait-mode one-hot in the observation) or "gait_agnostic".
      ctrl_dt: control period, s.
      sim_dt: physics step, s (overrides the model's timestep).
      action_scale: joint-target offset per unit action, rad.
      history: observation frames stacked.
      window: W, length of the window statistics' contact buffer, control steps.
      sensors: keep MuJoCo's sensors on (off by default: the env computes everything from the state and
        MJX sensors cost about a third of the physics time).
      physics: the physics backend, one of :data:`PHYSICS_BACKENDS`: ``mjx`` (MJX inside the jitted
        step) or ``mujoco_c`` (MuJoCo C on host threads through ``jax.pure_callback``, CPU only, one
        local device; see :mod:`specloco.env.physics_c`).
      physics_threads: threads of the ``mujoco_c`` backend (0: the cores this process may use).
      command, gait, curriculum, noise, push, dr, termination: sub-configs.
    """

    setting: str = "gait_aware"
    ctrl_dt: float = C.CTRL_DT
    sim_dt: float = C.SIM_DT
    action_scale: float = 0.3
    history: int = 15
    window: int = DEFAULT_SIGNAL_WINDOW
    sensors: bool = False
    physics: str = "mjx"
    physics_threads: int = 0
    command: CommandConfig = field(default_factory=CommandConfig)
    gait: GaitConfig = field(default_factory=GaitConfig)
    curriculum: CurriculumConfig = field(default_factory=CurriculumConfig)
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    push: PushConfig = field(default_factory=PushConfig)
    dr: DRConfig = field(default_factory=DRConfig)
    termination: TerminationConfig = field(default_factory=TerminationConfig)

    @property
    def gait_aware(self) -> bool:
        return self.setting == "gait_aware"


PHYSICS_BACKENDS = ("mjx", "mujoco_c")
"""The env's physics backends (``EnvConfig.physics``)."""


def _normalise_setting(setting: str) -> str:
    """The env's name (``gait_agnostic``/``gait_aware``) of a setting in any spelling (the env's own,
    ``ga``/``mg`` or a :class:`~specloco.vocab.Setting`); :class:`EnvConfigError` for an unknown one."""
    try:
        return Setting.parse(setting).env_name
    except SettingError as err:
        raise EnvConfigError(str(err)) from None


def default_config(setting: str = "gait_aware") -> EnvConfig:
    """Default config of a setting: "gait_aware" (alias "mg") or "gait_agnostic" (alias "ga").

    Gait-agnostic uses the 8-stage vmax curriculum (0.5 -> 1.9 m/s). Gait-aware trains easier gaits
    first, as the paper's multi-gait code did: 3 stages with vmax at the upper regime edges and the top
    speed (0.7, 1.7, 1.9 m/s), so stage 0 samples walking-trot only, stage 1 adds trot and stage 2
    bound, each stage ``16276`` per-env steps (400 M env steps / 3 / 8192 envs). Both curricula are
    switched off with ``curriculum.enabled=false`` (then every regime up to ``command.vx_max`` from the
    start).
    """
    s = _normalise_setting(setting)
    cfg = EnvConfig(setting=s)
    if s == "gait_aware":
        c = cfg.command
        cfg = dataclasses.replace(cfg, curriculum=dataclasses.replace(
            cfg.curriculum, vx_max_stages=(c.regime_edges[1], c.regime_edges[2], c.vx_max), steps_per_stage=16276))
    validate_config(cfg)
    return cfg


def override_config(cfg: EnvConfig, overrides: dict[str, Any]) -> EnvConfig:
    """Return ``cfg`` with dotted-key overrides applied, e.g. ``{"command.vx_max": 1.0}``
    (:func:`specloco._overrides.override`: values checked against the fields' types), then validated.

    Raises:
      EnvConfigError: unknown key (the message lists the valid keys of that section), a section given
        a value, a bad type or an invalid result.
    """
    cfg = override(cfg, overrides, error=EnvConfigError, where="env config")
    if "setting" in overrides:
        cfg = dataclasses.replace(cfg, setting=_normalise_setting(cfg.setting))
    validate_config(cfg)
    return cfg


def validate_config(cfg: EnvConfig) -> None:
    """Raise :class:`EnvConfigError` for values that cannot work."""
    _normalise_setting(cfg.setting)
    if cfg.physics not in PHYSICS_BACKENDS:
        raise PhysicsBackendError(f"physics must be one of {', '.join(PHYSICS_BACKENDS)}, got {cfg.physics!r}")
    if cfg.physics_threads < 0:
        raise EnvConfigError(f"physics_threads must be >= 0 (0: all cores), got {cfg.physics_threads}")
    n = cfg.ctrl_dt / cfg.sim_dt
    if cfg.sim_dt <= 0 or abs(n - round(n)) > 1e-6 or round(n) < 1:
        raise EnvConfigError(f"ctrl_dt ({cfg.ctrl_dt}) must be a positive multiple of sim_dt ({cfg.sim_dt})")
    if cfg.history < 1 or cfg.window < 1:
        raise EnvConfigError(f"history ({cfg.history}) and window ({cfg.window}) must be >= 1")
    c = cfg.command
    if len(c.regime_probs) != 3 or min(c.regime_probs) < 0 or sum(c.regime_probs) <= 0:
        raise EnvConfigError(f"command.regime_probs must be 3 non-negative numbers, got {c.regime_probs}")
    if len(c.regime_edges) != 3 or list(c.regime_edges) != sorted(c.regime_edges) or c.regime_edges[0] < 0:
        raise EnvConfigError(f"command.regime_edges must be 3 increasing speeds >= 0, got {c.regime_edges}")
    if c.fixed is not None and len(c.fixed) != 3:
        raise EnvConfigError(f"command.fixed must be (vx, vy, wz), got {c.fixed}")
    if c.resample_steps < 1:
        raise EnvConfigError(f"command.resample_steps must be >= 1, got {c.resample_steps}")
    cu = cfg.curriculum
    if not cu.vx_max_stages or cu.steps_per_stage < 1 or not 0 <= cu.start_level < len(cu.vx_max_stages):
        raise EnvConfigError(
            f"curriculum needs stages, steps_per_stage >= 1 and 0 <= start_level < {len(cu.vx_max_stages)}; "
            f"got stages={cu.vx_max_stages}, steps_per_stage={cu.steps_per_stage}, start_level={cu.start_level}")
    if len(cfg.gait.thresholds) != 2 or cfg.gait.thresholds[0] >= cfg.gait.thresholds[1]:
        raise EnvConfigError(f"gait.thresholds must be two increasing speeds, got {cfg.gait.thresholds}")
    if cfg.dr.friction[0] <= 0 or cfg.dr.friction[0] > cfg.dr.friction[1]:
        raise EnvConfigError(f"dr.friction must be an increasing positive range, got {cfg.dr.friction}")


def config_dict(cfg: EnvConfig) -> dict[str, Any]:
    """The config as a plain (JSON-ready) nested dict."""
    return dataclasses.asdict(cfg)
