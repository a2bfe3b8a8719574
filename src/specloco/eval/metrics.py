"""The evaluation protocol's metrics (paper §IV-B), in NumPy, from per-rollout arrays.

Definitions (T = steps recorded, t_end = index of the first step whose ``done`` is true, or T − 1;
the *valid* steps are 0..t_end, the terminating step included):

- **Energy** E = Σ_{t ≤ t_end} Σ_joints |τ_tj · q̇_tj| · Δt (J). The absolute value counts negative
  (braking) work as spent energy, as the paper's code does.
- **Distance** d = net planar displacement of the torso: ‖xy_{t_end} − xy_first‖, where xy_first is
  the reset position ``start_xy`` when it is known and xy_0 otherwise (m). Not the path length:
  sway and back-and-forth motion add path length without carrying the robot anywhere, so a standing
  policy would otherwise show a small CoT.
- **CoT** = E / (m · g · d), m = total robot mass. When d ≤ ``min_distance`` (the robot did not
  move) CoT is undefined: it is reported as NaN with ``cot_valid = False`` and left out of the
  per-speed mean and std.
- **Short-distance flag.** The commanded distance is |cmd| · duration, the duration being the time
  the displacement spans (t_end + 1 steps from the reset position, t_end steps from xy_0). When d is
  below ``cot_min_distance_share`` (½) of it, the robot covered less than half the commanded distance:
  its CoT divides by a small distance and is not comparable, ``cot_flagged = True`` and tables mark
  it †. A zero command is never flagged.
- **Per-speed CoT.** Over the rollouts with a defined CoT: if at least half of them are not flagged,
  the mean and std are over the unflagged ones only (so an unmarked CoT is always a mean of
  comparable values); if most are flagged, they are over all of them and the speed's CoT is marked †
  (:attr:`SpeedResult.cot_flagged`). ``n_cot_valid`` counts the rollouts with a defined CoT and
  ``n_cot_flagged`` the flagged ones among them.
- **Survival**: no ``done`` within the recorded steps (``done`` must mean termination — a fall or a
  violated termination condition — not a time-limit truncation).
- **Mean forward speed** v̄ = mean of body-frame vx over steps ``warmup_steps``..t_end (0-based; the
  paper's 1-based t = 51..T). NaN if the rollout ended before the warm-up did.
- **Success**: survived and |v̄ − cmd| ≤ ``success_tolerance`` · |cmd|. For a zero command (|cmd| <
  1e-9) the relative band is empty, so the absolute band ``zero_cmd_tolerance`` (m/s) is used instead.
- **Robustness** of a spec: mean of its per-step robustness over the post-warm-up valid steps (NaN
  samples — windows not yet filled — are skipped).

Per speed, means and standard deviations are over rollouts, with the population std (ddof = 0) as in
the paper's evaluator. Rates are fractions in [0, 1]; tables print them as percentages.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from specloco._io import atomic_write, atomic_write_text
from specloco.eval import gait_classifier as gc
from specloco.eval._io import float_or_nan, json_float
from specloco.eval.errors import EvalError
from specloco.robot.constants import GRAVITY
from specloco.vocab import SETTINGS

SCHEMA = "specloco.eval/1"
N_JOINTS = 12
CONTACT_SIGNALS: tuple[str, ...] = ("contact_fl", "contact_fr", "contact_hl", "contact_hr")


@dataclasses.dataclass(frozen=True)
class MetricsConfig:
    """Protocol constants of the metrics.

    Attributes:
      warmup_steps: steps excluded from tracking (and robustness) averages.
      success_tolerance: relative speed band of a success (0.15 = ±15 % of the command).
      zero_cmd_tolerance: absolute band (m/s) used instead when the command is zero.
      gravity: g in m/s².
      min_distance: a displacement at or below this (m) makes CoT undefined (NaN).
      cot_min_distance_share: a displacement below this share of the commanded distance
        (|cmd| · duration) flags the CoT as not comparable (``RolloutMetrics.cot_flagged``).
      gait_na_without_success: gait match is ``NA`` at a speed where no rollout succeeded (the
        commanded regime was never reached, so its gait is not judged — as in the paper's Table II).
      gait: thresholds of the gait classifier and match rule.
    """

    warmup_steps: int = 50
    success_tolerance: float = 0.15
    zero_cmd_tolerance: float = 0.05
    gravity: float = GRAVITY
    min_distance: float = 0.0
    cot_min_distance_share: float = 0.5
    gait_na_without_success: bool = True
    gait: gc.GaitClassifierConfig = gc.GaitClassifierConfig()

    def __post_init__(self) -> None:
        if self.warmup_steps < 0:
            raise EvalError(f"MetricsConfig.warmup_steps must be >= 0, got {self.warmup_steps}")
        if self.success_tolerance < 0 or self.zero_cmd_tolerance < 0:
            raise EvalError("MetricsConfig tolerances must be >= 0, got "
                            f"{self.success_tolerance} and {self.zero_cmd_tolerance}")
        if not 0.0 <= self.cot_min_distance_share <= 1.0:
            raise EvalError("MetricsConfig.cot_min_distance_share must be in [0, 1], got "
                            f"{self.cot_min_distance_share}")


def _as_bool(x) -> np.ndarray:
    a = np.asarray(x)
    return a if a.dtype == bool else a > 0.5


@dataclasses.dataclass(frozen=True, eq=False)
class RolloutTrace:
    """Per-step arrays of one rollout (T steps; row t is the state after the t-th action).

    Attributes:
      torque: [T, 12] actuator joint torques τ (N·m).
      joint_vel: [T, 12] joint velocities q̇ (rad/s).
      torso_xy: [T, 2] torso world x, y (m).
      vx_body: [T] forward speed in the body frame (m/s).
      contacts: [T, 4] foot contacts, order FL, FR, HL, HR.
      done: [T] termination flags; steps after the first true one are ignored.
      robustness: optional spec name → [T] per-step robustness.
      start_xy: optional (2,) torso x, y at reset, so the first step's displacement counts.
      dt: control step (s).
    """

    torque: np.ndarray
    joint_vel: np.ndarray
    torso_xy: np.ndarray
    vx_body: np.ndarray
    contacts: np.ndarray
    done: np.ndarray
    robustness: Mapping[str, np.ndarray] | None = None
    start_xy: np.ndarray | None = None
    dt: float = 0.02

    def __post_init__(self) -> None:
        conv = {
            "torque": np.asarray(self.torque, dtype=np.float64),
            "joint_vel": np.asarray(self.joint_vel, dtype=np.float64),
            "torso_xy": np.asarray(self.torso_xy, dtype=np.float64),
            "vx_body": np.asarray(self.vx_body, dtype=np.float64).reshape(-1),
            "contacts": _as_bool(self.contacts),
            "done": _as_bool(self.done),
        }
        t = conv["vx_body"].shape[0]
        want = {"torque": (t, N_JOINTS), "joint_vel": (t, N_JOINTS), "torso_xy": (t, 2),
                "vx_body": (t,), "contacts": (t, 4), "done": (t,)}
        for name, shape in want.items():
            if conv[name].shape != shape:
                raise EvalError(f"RolloutTrace.{name} must have shape {shape} (T = {t} from vx_body), "
                                f"got {conv[name].shape}")
        for name, arr in conv.items():
            object.__setattr__(self, name, arr)
        if self.robustness is not None:
            rob = {}
            for k, v in self.robustness.items():
                v = np.asarray(v, dtype=np.float64).reshape(-1)
                if v.shape != (t,):
                    raise EvalError(f"RolloutTrace.robustness[{k!r}] must have shape ({t},), got {v.shape}")
                rob[str(k)] = v
            object.__setattr__(self, "robustness", rob)
        if self.start_xy is not None:
            sxy = np.asarray(self.start_xy, dtype=np.float64).reshape(-1)
            if sxy.shape != (2,):
                raise EvalError(f"RolloutTrace.start_xy must have shape (2,), got {sxy.shape}")
            object.__setattr__(self, "start_xy", sxy)
        if not self.dt > 0:
            raise EvalError(f"RolloutTrace.dt must be positive, got {self.dt}")

    @property
    def steps(self) -> int:
        """Number of recorded steps T."""
        return int(self.vx_body.shape[0])

    @property
    def valid_steps(self) -> int:
        """Steps up to and including termination (T when the rollout survived)."""
        hit = np.flatnonzero(self.done)
        return int(hit[0]) + 1 if hit.size else self.steps

    @property
    def survived(self) -> bool:
        return not bool(self.done.any())

    @classmethod
    def from_signals(cls, signals: Mapping[str, Any], torso_xy, done, *,
                     robustness: Mapping[str, Any] | None = None, start_xy=None, dt: float = 0.02
                     ) -> RolloutTrace:
        """Build a trace from the env's per-step signals stacked over time.

        Args:
          signals: name → [T, ...] arrays with at least ``joint_torque`` [T, 12], ``joint_vel``
            [T, 12], ``vx`` [T] and ``contact_fl``, ``contact_fr``, ``contact_hl``, ``contact_hr``
            [T] (the env's ``state.info["signals"]`` collected per step).
          torso_xy: [T, 2] torso x, y (``data.qpos[0:2]`` per step).
          done: [T] termination flags.
          robustness, start_xy, dt: as in the class.
        """
        missing = [k for k in ("joint_torque", "joint_vel", "vx", *CONTACT_SIGNALS) if k not in signals]
        if missing:
            raise EvalError(f"signals lack {', '.join(missing)}; got {', '.join(sorted(signals)) or 'none'}")
        contacts = np.stack([np.asarray(signals[k]).reshape(-1) for k in CONTACT_SIGNALS], axis=-1)
        return cls(torque=signals["joint_torque"], joint_vel=signals["joint_vel"], torso_xy=torso_xy,
                   vx_body=signals["vx"], contacts=contacts, done=done, robustness=robustness,
                   start_xy=start_xy, dt=dt)

    def save_npz(self, path: str | os.PathLike) -> Path:
        """Write the trace to ``path`` (.npz, atomic); robustness arrays are stored as ``rob/<name>``."""
        arrays = {k: getattr(self, k) for k in ("torque", "joint_vel", "torso_xy", "vx_body", "contacts", "done")}
        arrays["dt"] = np.asarray(self.dt)
        if self.start_xy is not None:
            arrays["start_xy"] = self.start_xy
        for k, v in (self.robustness or {}).items():
            arrays[f"rob/{k}"] = v
        return atomic_write(path, lambda fh: np.savez_compressed(fh, **arrays), binary=True)

    @classmethod
    def load_npz(cls, path: str | os.PathLike) -> RolloutTrace:
        """Read a trace written by :meth:`save_npz`."""
        try:
            with np.load(path, allow_pickle=False) as z:
                rob = {k[4:]: z[k] for k in z.files if k.startswith("rob/")}
                return cls(torque=z["torque"], joint_vel=z["joint_vel"], torso_xy=z["torso_xy"],
                           vx_body=z["vx_body"], contacts=z["contacts"], done=z["done"],
                           robustness=rob or None, start_xy=z["start_xy"] if "start_xy" in z.files else None,
                           dt=float(z["dt"]))
        except (OSError, KeyError, ValueError) as err:
            raise EvalError(f"cannot read rollout trace {path}: {err}") from err


def traces_from_batch(signals: Mapping[str, Any], torso_xy, done, *, robustness: Mapping[str, Any] | None = None,
                      start_xy=None, dt: float = 0.02) -> list[RolloutTrace]:
    """Split time-major batched arrays ([T, B, ...], as a vmapped rollout stacks them) into B traces.

    Args:
      signals: name → [T, B, ...]; see :meth:`RolloutTrace.from_signals` for the names needed.
      torso_xy: [T, B, 2]; done: [T, B]; robustness: name → [T, B]; start_xy: [B, 2] or None.
    """
    done = np.asarray(done)
    if done.ndim != 2:
        raise EvalError(f"batched done must have shape [T, B], got {done.shape}")
    xy = np.asarray(torso_xy)
    sig = {k: np.asarray(v) for k, v in signals.items()}
    rob = {k: np.asarray(v) for k, v in (robustness or {}).items()}
    sxy = None if start_xy is None else np.asarray(start_xy)
    out = []
    for b in range(done.shape[1]):
        out.append(RolloutTrace.from_signals(
            {k: v[:, b] for k, v in sig.items()}, xy[:, b], done[:, b],
            robustness={k: v[:, b] for k, v in rob.items()} or None,
            start_xy=None if sxy is None else sxy[b], dt=dt))
    return out


def robot_mass(model: Any) -> float:
    """Total robot mass: Σ body_mass over all bodies but the world (an MjModel or mjx.Model)."""
    return float(np.sum(np.asarray(model.body_mass)[1:]))


@dataclasses.dataclass(frozen=True)
class RolloutMetrics:
    """Metrics of one rollout (see the module docstring for the definitions).

    Attributes:
      energy: E (J) up to termination.
      distance: d (m), the net planar displacement up to termination.
      cot: cost of transport; NaN when ``cot_valid`` is False.
      cot_valid: whether d > min_distance.
      survived: no early termination.
      steps: valid steps (termination step included).
      mean_vx: post-warm-up mean body-frame vx (NaN if the rollout ended within the warm-up).
      success: survived and |mean_vx − cmd| within the band.
      cot_flagged: d is below ``cot_min_distance_share`` (½) of the commanded distance: the CoT is
        not comparable (tables mark †).
        Absent from files written before the flag (whose distance was the path length): False.
      robustness: spec name → post-warm-up mean robustness.
    """

    energy: float
    distance: float
    cot: float
    cot_valid: bool
    survived: bool
    steps: int
    mean_vx: float
    success: bool
    cot_flagged: bool = False
    robustness: Mapping[str, float] = dataclasses.field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"energy": json_float(self.energy), "distance": json_float(self.distance),
                "cot": json_float(self.cot), "cot_valid": self.cot_valid, "cot_flagged": self.cot_flagged,
                "survived": self.survived, "steps": self.steps, "mean_vx": json_float(self.mean_vx),
                "success": self.success, "robustness": {k: json_float(v) for k, v in self.robustness.items()}}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> RolloutMetrics:
        return cls(energy=float_or_nan(d["energy"]), distance=float_or_nan(d["distance"]),
                   cot=float_or_nan(d["cot"]), cot_valid=bool(d["cot_valid"]), survived=bool(d["survived"]),
                   steps=int(d["steps"]), mean_vx=float_or_nan(d["mean_vx"]), success=bool(d["success"]),
                   cot_flagged=bool(d.get("cot_flagged", False)),
                   robustness={k: float_or_nan(v) for k, v in d.get("robustness", {}).items()})


def energy(trace: RolloutTrace) -> float:
    """E = Σ_{t ≤ t_end} Σ_j |τ_tj · q̇_tj| · Δt (J)."""
    n = trace.valid_steps
    return float(np.sum(np.abs(trace.torque[:n] * trace.joint_vel[:n])) * trace.dt)


def _planar_positions(trace: RolloutTrace) -> np.ndarray:
    """[n, 2] torso x, y from the first known position (the reset one, if known) to termination."""
    xy = trace.torso_xy[:trace.valid_steps]
    if trace.start_xy is not None:
        xy = np.concatenate([trace.start_xy[None, :], xy], axis=0)
    return xy


def path_length(trace: RolloutTrace) -> float:
    """Planar path length of the torso up to termination (m); sway included (not the CoT's d)."""
    return float(np.sum(np.linalg.norm(np.diff(_planar_positions(trace), axis=0), axis=1)))


def net_displacement(trace: RolloutTrace) -> float:
    """Net planar displacement of the torso up to termination (m): the CoT's d.

    ‖xy_{t_end} − xy_first‖ with xy_first the reset position ``start_xy`` when known, else xy_0.
    """
    xy = _planar_positions(trace)
    return float(np.linalg.norm(xy[-1] - xy[0]))


def commanded_distance(trace: RolloutTrace, cmd_vx: float) -> float:
    """|cmd_vx| times the time :func:`net_displacement` spans (m).

    That is t_end + 1 steps from the reset position when ``start_xy`` is known, else t_end steps
    from the first recorded position.
    """
    if not math.isfinite(cmd_vx):
        raise EvalError(f"cmd_vx must be finite, got {cmd_vx}")
    spans = trace.valid_steps if trace.start_xy is not None else trace.valid_steps - 1
    return abs(float(cmd_vx)) * spans * trace.dt


def cost_of_transport(energy_j: float, distance_m: float, mass_kg: float, gravity: float = GRAVITY,
                      min_distance: float = 0.0) -> float:
    """E / (m g d); NaN when d ≤ min_distance (undefined for a robot that did not move)."""
    if not mass_kg > 0:
        raise EvalError(f"robot mass must be positive, got {mass_kg}")
    if not distance_m > min_distance:
        return math.nan
    return energy_j / (mass_kg * gravity * distance_m)


def success_band(cmd_vx: float, config: MetricsConfig = MetricsConfig()) -> float:
    """Half-width (m/s) of the success band around ``cmd_vx``."""
    if abs(cmd_vx) < 1e-9:
        return config.zero_cmd_tolerance
    return config.success_tolerance * abs(cmd_vx)


def rollout_metrics(trace: RolloutTrace, cmd_vx: float, mass_kg: float,
                    config: MetricsConfig = MetricsConfig()) -> RolloutMetrics:
    """All per-rollout metrics of one trace.

    Args:
      trace: the rollout.
      cmd_vx: commanded forward speed (m/s).
      mass_kg: total robot mass (see :func:`robot_mass`).
      config: protocol constants.
    """
    n = trace.valid_steps
    survived = trace.survived
    if survived and trace.steps <= config.warmup_steps:
        raise EvalError(f"rollout has {trace.steps} steps, not more than the warm-up of "
                        f"{config.warmup_steps}: the success metric is undefined")
    e, d = energy(trace), net_displacement(trace)
    cot = cost_of_transport(e, d, mass_kg, config.gravity, config.min_distance)
    flagged = bool(d < config.cot_min_distance_share * commanded_distance(trace, cmd_vx))
    w = config.warmup_steps
    mean_vx = float(np.mean(trace.vx_body[w:n])) if n > w else math.nan
    # 1e-9 absorbs float rounding exactly at the band edge (1.0 − 0.85 is 0.15000000000000002).
    success = bool(survived and math.isfinite(mean_vx)
                   and abs(mean_vx - cmd_vx) <= success_band(cmd_vx, config) + 1e-9)
    rob = {}
    for k, v in (trace.robustness or {}).items():
        seg = v[w:n]
        seg = seg[np.isfinite(seg)]
        rob[k] = float(seg.mean()) if seg.size else math.nan
    return RolloutMetrics(energy=e, distance=d, cot=cot, cot_valid=math.isfinite(cot), survived=survived,
                          steps=n, mean_vx=mean_vx, success=success, cot_flagged=flagged, robustness=rob)


@dataclasses.dataclass(frozen=True)
class SpeedResult:
    """Aggregate over the rollouts of one commanded speed.

    Attributes:
      cmd_vx: commanded forward speed (m/s).
      n_rollouts: rollouts evaluated.
      cot_mean, cot_std: CoT mean and population std (NaN if no rollout has a defined CoT): over the
        unflagged rollouts with a defined CoT when they are at least half of those, else over all
        rollouts with a defined CoT (and :attr:`cot_flagged` is True). See :func:`cot_summary`.
      n_cot_valid: rollouts with a defined (finite) CoT.
      n_cot_flagged: rollouts among those whose CoT is flagged (d below half the commanded distance).
        Absent from files written before the flag: 0.
      survival_rate, success_rate: fractions in [0, 1].
      vx_mean, vx_std: mean and std of the per-rollout post-warm-up mean vx (finite ones).
      energy_mean, distance_mean, steps_mean: means over rollouts.
      prescribed_gait: the prescribed gait (None in the gait-agnostic setting).
      dominant_gait: dominant classified gait over the survived rollouts (None if none survived).
      gait_share: its pooled share (NaN if none).
      gait_shares: label → pooled share.
      gait_match: Success / Partial / Fail / NA / —.
      robustness: spec → mean over rollouts of the per-rollout mean robustness.
      rollouts: the per-rollout metrics.
    """

    cmd_vx: float
    n_rollouts: int
    cot_mean: float
    cot_std: float
    n_cot_valid: int
    survival_rate: float
    success_rate: float
    vx_mean: float
    vx_std: float
    energy_mean: float
    distance_mean: float
    steps_mean: float
    n_cot_flagged: int = 0
    prescribed_gait: str | None = None
    dominant_gait: str | None = None
    gait_share: float = math.nan
    gait_shares: Mapping[str, float] = dataclasses.field(default_factory=dict)
    gait_match: str = gc.NO_GAIT
    robustness: Mapping[str, float] = dataclasses.field(default_factory=dict)
    rollouts: tuple[RolloutMetrics, ...] = ()

    _FLOATS = ("cmd_vx", "cot_mean", "cot_std", "survival_rate", "success_rate", "vx_mean", "vx_std",
               "energy_mean", "distance_mean", "steps_mean", "gait_share")

    @property
    def cot_flagged_share(self) -> float:
        """Share of the rollouts with a defined CoT whose CoT is flagged (NaN when none is defined)."""
        return self.n_cot_flagged / self.n_cot_valid if self.n_cot_valid else math.nan

    @property
    def cot_flagged(self) -> bool:
        """Whether the speed's CoT is marked † : most rollouts with a defined CoT are flagged, so
        ``cot_mean`` averages CoTs that divide by small distances."""
        return 2 * self.n_cot_flagged > self.n_cot_valid

    def to_dict(self, *, with_rollouts: bool = True) -> dict[str, Any]:
        d: dict[str, Any] = {f: json_float(getattr(self, f)) for f in self._FLOATS}
        d.update(n_rollouts=self.n_rollouts, n_cot_valid=self.n_cot_valid, n_cot_flagged=self.n_cot_flagged,
                 cot_flagged=self.cot_flagged, prescribed_gait=self.prescribed_gait,
                 dominant_gait=self.dominant_gait, gait_match=self.gait_match,
                 gait_shares={k: json_float(v) for k, v in self.gait_shares.items()},
                 robustness={k: json_float(v) for k, v in self.robustness.items()})
        if with_rollouts:
            d["rollouts"] = [r.to_dict() for r in self.rollouts]
        return d

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> SpeedResult:
        try:
            kw: dict[str, Any] = {f: float_or_nan(d.get(f)) for f in cls._FLOATS}
            # cot_flagged is written for readers of the JSON; it is recomputed from the counts here.
            kw.update(n_rollouts=int(d["n_rollouts"]), n_cot_valid=int(d["n_cot_valid"]),
                      n_cot_flagged=int(d.get("n_cot_flagged", 0)),
                      prescribed_gait=d.get("prescribed_gait"), dominant_gait=d.get("dominant_gait"),
                      gait_match=str(d.get("gait_match", gc.NO_GAIT)),
                      gait_shares={k: float_or_nan(v) for k, v in d.get("gait_shares", {}).items()},
                      robustness={k: float_or_nan(v) for k, v in d.get("robustness", {}).items()},
                      rollouts=tuple(RolloutMetrics.from_dict(r) for r in d.get("rollouts", [])))
        except (KeyError, TypeError, ValueError) as err:
            raise EvalError(f"malformed speed entry {dict(d).get('cmd_vx', '?')}: {err!r}") from err
        return cls(**kw)


def _mean_std(values: Sequence[float]) -> tuple[float, float]:
    v = np.asarray([x for x in values if math.isfinite(x)], dtype=np.float64)
    if v.size == 0:
        return math.nan, math.nan
    return float(v.mean()), float(v.std())


def cot_summary(rollouts: Sequence[RolloutMetrics]) -> tuple[float, float, int, int]:
    """A speed's CoT: (mean, population std, n_cot_valid, n_cot_flagged).

    Over the rollouts with a defined CoT; the flagged ones (d below half the commanded distance)
    are left out when they are at most half of them, so that an unmarked CoT averages comparable
    values only. When most are flagged, all of them are averaged and the caller marks the result †
    (:attr:`SpeedResult.cot_flagged`): there is then no comparable CoT to report, and the flagged
    one says what the rollouts did spend.
    """
    valid = [r for r in rollouts if r.cot_valid and math.isfinite(r.cot)]
    n_flagged = sum(r.cot_flagged for r in valid)
    used = valid if 2 * n_flagged > len(valid) else [r for r in valid if not r.cot_flagged]
    mean, std = _mean_std([r.cot for r in used])
    return mean, std, len(valid), n_flagged


def aggregate_speed(cmd_vx: float, rollouts: Sequence[RolloutMetrics], *,
                    gaits: Sequence[gc.GaitAnalysis] = (), setting: str = "ga",
                    config: MetricsConfig = MetricsConfig()) -> SpeedResult:
    """Per-speed aggregate of per-rollout metrics and (optionally) gait analyses.

    Args:
      cmd_vx: commanded speed.
      rollouts: per-rollout metrics (at least one).
      gaits: gait analyses of the rollouts to judge (normally the survived ones, post warm-up).
      setting: ``"mg"`` prescribes a gait per speed; ``"ga"`` prescribes none.
      config: protocol constants.
    """
    if not rollouts:
        raise EvalError(f"no rollouts to aggregate at cmd_vx = {cmd_vx}")
    n = len(rollouts)
    cot_m, cot_s, n_valid, n_flagged = cot_summary(rollouts)
    vx_m, vx_s = _mean_std([r.mean_vx for r in rollouts])
    success_rate = sum(r.success for r in rollouts) / n
    prescribed = gc.prescribed_gait(cmd_vx, setting)
    dominant, share, shares = gc.pool_gaits(list(gaits))
    judged = dominant
    if config.gait_na_without_success and success_rate == 0.0:
        judged = None
    match = gc.gait_match(prescribed, judged, share, shares, config.gait)
    names = sorted({k for r in rollouts for k in r.robustness})
    rob = {k: _mean_std([r.robustness.get(k, math.nan) for r in rollouts])[0] for k in names}
    return SpeedResult(
        cmd_vx=float(cmd_vx), n_rollouts=n, cot_mean=cot_m, cot_std=cot_s,
        n_cot_valid=n_valid, n_cot_flagged=n_flagged,
        survival_rate=sum(r.survived for r in rollouts) / n, success_rate=success_rate,
        vx_mean=vx_m, vx_std=vx_s, energy_mean=float(np.mean([r.energy for r in rollouts])),
        distance_mean=float(np.mean([r.distance for r in rollouts])),
        steps_mean=float(np.mean([r.steps for r in rollouts])), prescribed_gait=prescribed,
        dominant_gait=dominant, gait_share=share, gait_shares=shares, gait_match=match,
        robustness=rob, rollouts=tuple(rollouts))


def evaluate_speed(cmd_vx: float, traces: Sequence[RolloutTrace], mass_kg: float, *, setting: str = "ga",
                   config: MetricsConfig = MetricsConfig()) -> SpeedResult:
    """Metrics, gait classification and aggregation for the rollouts of one speed.

    The gait is classified on the post-warm-up contacts of the survived rollouts (a falling robot's
    contacts say nothing about its gait); each such rollout weighs equally in the dominant gait.
    """
    metrics = [rollout_metrics(t, cmd_vx, mass_kg, config) for t in traces]
    gaits = [gc.classify_gait(t.contacts[config.warmup_steps:], t.dt, config.gait)
             for t in traces if t.survived]
    return aggregate_speed(cmd_vx, metrics, gaits=gaits, setting=setting, config=config)


CSV_COLUMNS: tuple[str, ...] = (
    "method", "setting", "horizon", "cmd_vx", "n_rollouts", "cot_mean", "cot_std", "n_cot_valid",
    "n_cot_flagged", "cot_flagged", "survival_rate", "success_rate", "vx_mean", "vx_std", "energy_mean", "distance_mean", "steps_mean",
    "prescribed_gait", "dominant_gait", "gait_share", "gait_match")


@dataclasses.dataclass(frozen=True)
class EvalResult:
    """One evaluated policy (method) in one setting: a result per commanded speed.

    Attributes:
      method: display name of the method (e.g. "GPT-MG", "Expert Oracle").
      setting: "ga" (gait-agnostic) or "mg" (multi-gait / gait-aware).
      speeds: per-speed results, in command order.
      horizon: robustness horizon H the policy was trained with (None if not applicable). Stored as
        ``horizon`` in ``metrics.json``; files written before the rename, with ``window``, still read.
      protocol: how it was evaluated (rollouts, steps, warm-up, deterministic, DR, seed, ...).
      spec_set: name or path of the spec set whose robustness is reported, if any.
      meta: free-form provenance (policy path, checkpoint step, software version, ...).
    """

    method: str
    setting: str
    speeds: tuple[SpeedResult, ...]
    horizon: int | None = None
    protocol: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    spec_set: str | None = None
    meta: Mapping[str, Any] = dataclasses.field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.setting not in SETTINGS:
            raise EvalError(f"EvalResult.setting must be 'ga' or 'mg', got {self.setting!r} (method {self.method!r})")
        object.__setattr__(self, "speeds", tuple(self.speeds))

    def speed(self, cmd_vx: float) -> SpeedResult:
        """The result at a commanded speed (matched to 1e-6)."""
        for s in self.speeds:
            if abs(s.cmd_vx - cmd_vx) < 1e-6:
                return s
        raise EvalError(f"{self.method}: no result at cmd_vx = {cmd_vx}; have "
                        f"{', '.join(f'{s.cmd_vx:g}' for s in self.speeds)}")

    def averaged(self) -> dict[str, float]:
        """Metrics averaged over speeds (Tables III/IV): cot (mean of the per-speed CoT means, NaN
        speeds skipped), cot_flagged (share of those speeds whose CoT is marked †, NaN without any;
        tables mark the average † when it is above 0, since one CoT over a small distance can
        dominate the mean), survival_rate and success_rate (means of the per-speed rates)."""
        if not self.speeds:
            return {"cot": math.nan, "cot_flagged": math.nan, "survival_rate": math.nan, "success_rate": math.nan}
        with_cot = [s for s in self.speeds if math.isfinite(s.cot_mean)]
        return {"cot": _mean_std([s.cot_mean for s in self.speeds])[0],
                "cot_flagged": float(np.mean([s.cot_flagged for s in with_cot])) if with_cot else math.nan,
                "survival_rate": float(np.mean([s.survival_rate for s in self.speeds])),
                "success_rate": float(np.mean([s.success_rate for s in self.speeds]))}

    def to_dict(self, *, with_rollouts: bool = True) -> dict[str, Any]:
        return {"schema": SCHEMA, "method": self.method, "setting": self.setting, "horizon": self.horizon,
                "spec_set": self.spec_set, "protocol": dict(self.protocol), "meta": dict(self.meta),
                "speeds": [s.to_dict(with_rollouts=with_rollouts) for s in self.speeds]}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], *, source: str = "<dict>") -> EvalResult:
        if not isinstance(d, Mapping) or d.get("schema") != SCHEMA:
            got = d.get("schema") if isinstance(d, Mapping) else type(d).__name__
            raise EvalError(f"{source}: not a specloco evaluation result (schema {got!r}, expected {SCHEMA!r})")
        try:
            return cls(method=str(d["method"]), setting=str(d["setting"]),
                       speeds=tuple(SpeedResult.from_dict(s) for s in d["speeds"]),
                       horizon=_stored_horizon(d),
                       protocol=dict(d.get("protocol") or {}), spec_set=d.get("spec_set"),
                       meta=dict(d.get("meta") or {}))
        except KeyError as err:
            raise EvalError(f"{source}: missing field {err}") from err

    def to_json(self, *, with_rollouts: bool = True, indent: int | None = 2) -> str:
        """Strict JSON (NaN and inf become null)."""
        return json.dumps(self.to_dict(with_rollouts=with_rollouts), indent=indent, allow_nan=False,
                          ensure_ascii=False)

    @classmethod
    def from_json(cls, text: str, *, source: str = "<json>") -> EvalResult:
        try:
            data = json.loads(text)
        except json.JSONDecodeError as err:
            raise EvalError(f"{source}: invalid JSON at line {err.lineno}, column {err.colno}: {err.msg}") from err
        return cls.from_dict(data, source=source)

    def write_json(self, path: str | os.PathLike) -> Path:
        """Write ``metrics.json``-style output atomically."""
        return atomic_write_text(path, self.to_json() + "\n")

    @classmethod
    def read_json(cls, path: str | os.PathLike) -> EvalResult:
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as err:
            raise EvalError(f"cannot read evaluation result {path}: {err.strerror}") from err
        return cls.from_json(text, source=str(path))

    def csv_rows(self) -> list[dict[str, Any]]:
        """One row per speed: CSV_COLUMNS plus ``rob/<spec>`` columns; empty cells for NaN / None."""
        specs = sorted({k for s in self.speeds for k in s.robustness})
        rows = []
        for s in self.speeds:
            row: dict[str, Any] = {"method": self.method, "setting": self.setting,
                                   "horizon": "" if self.horizon is None else self.horizon}
            for c in CSV_COLUMNS[3:]:
                v = getattr(s, c)
                row[c] = "" if v is None or (isinstance(v, float) and not math.isfinite(v)) else v
            for k in specs:
                v = s.robustness.get(k, math.nan)
                row[f"rob/{k}"] = v if math.isfinite(v) else ""
            rows.append(row)
        return rows

    def write_csv(self, path: str | os.PathLike) -> Path:
        """Write ``metrics.csv`` atomically."""
        return write_results_csv([self], path)


def _stored_horizon(d: Mapping[str, Any]) -> int | None:
    """H of a stored result: its ``horizon``, or ``window`` in files written before the rename."""
    h = d.get("horizon", d.get("window"))
    return None if h is None else int(h)


def results_csv_text(results: Sequence[EvalResult]) -> str:
    """CSV text of several results (one row per method × speed)."""
    rows = [r for res in results for r in res.csv_rows()]
    extra = sorted({k for r in rows for k in r if k not in CSV_COLUMNS})
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=[*CSV_COLUMNS, *extra], restval="", lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue()


def write_results_csv(results: Sequence[EvalResult], path: str | os.PathLike) -> Path:
    """Write the CSV of several results atomically."""
    return atomic_write_text(path, results_csv_text(results))
