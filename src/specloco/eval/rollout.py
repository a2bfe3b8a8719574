"""Batched evaluation rollouts in MJX: the protocol of paper §IV-B for any controller.

Protocol (``specloco evaluate``; defaults in brackets):

* **Commands**: one forward speed at a time from ``speeds`` [0.3, 0.5, 0.7, 1.0, 1.3, 1.6, 1.9, 2.0,
  2.1 m/s], vy = ωz = 0, fixed for the whole rollout (never resampled, also not across the env's
  5 s resample period).
* **Rollouts**: ``rollouts`` [20] envs per speed, ``steps`` [500] control steps (10 s) each, no reset:
  a rollout that terminates is frozen at its terminal state and its later steps are ignored by the
  metrics. The first ``warmup`` [50] steps are left out of tracking and robustness averages.
* **What differs between rollouts** (so the ± std is meaningful): rollout *i* uses the key
  ``fold_in(PRNGKey(seed), i)`` — the same key at every speed (common random numbers), so speeds are
  compared on the same perturbations. From it come (1) an initial joint-angle perturbation, every
  joint offset from the home pose by U[−``init_noise``, ``init_noise``] (0.05 rad), and (2) the env's
  observation noise (U[−0.05, 0.05] per observation value, the env default; ``obs_noise`` overrides).
  The scripted expert acts on the simulator state, not on observations, so for it only (1) differs.
* **Actions**: deterministic by default (a policy's mean action); ``stochastic`` samples from the
  policy's action distribution instead (as the paper code's Qwen evaluator did).
* **Domain randomisation** off by default; ``dr`` draws one friction and one kp per rollout from the
  env's DR ranges (same keys at every speed). Random pushes are always off.
* **Metrics**: :mod:`specloco.eval.metrics` (CoT, survival, success, gait classification and match);
  with a spec set, every active spec's exact robustness is evaluated offline on each rollout's recorded
  signals (:mod:`specloco.stl`, min/max semantics, the spec set's horizon unless one is given). A
  mode-specific spec of a gait-aware set is judged only at speeds whose regime is its mode
  (elsewhere it is reported as undefined).

Controllers are :class:`specloco.experts.actors.Actor` objects (built from a reference such as
``scripted``, ``policy:RUN_DIR`` or ``oracle`` by :func:`specloco.experts.reference.resolve_actor`).

Compilation: the rollouts run on :mod:`specloco.env.rollout` (one jitted ``lax.scan`` over a chunk of
``chunk`` steps, vmap over the rollouts), compiled per (env, controller structure, rollouts, chunk,
dr, init_noise), cached on the env and reused for every speed (the command is an argument). A
policy's parameters are arguments too (its closure constants are hoisted), so policies of one
architecture share the compile; JAX's persistent compilation cache
(``JAX_COMPILATION_CACHE_DIR``) carries it across processes.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import math
import os
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from specloco import __version__
from specloco._io import atomic_write
from specloco.catalog import SIGNALS
from specloco.env import rollout as engine
from specloco.env.config import default_config, override_config
from specloco.env.joystick import BarkourJoystick
from specloco.eval.errors import EvalError
from specloco.eval.metrics import (
    EvalResult, MetricsConfig, RolloutTrace, SpeedResult, evaluate_speed, robot_mass, traces_from_batch,
)
from specloco.experts.actors import Actor
from specloco.stl import compile_spec, load_spec_set, resolved_horizon, validate_spec_set
from specloco.stl.errors import UnboundParameterError
from specloco.vocab import GAITS, SETTINGS, regime_of

PAPER_SPEEDS: tuple[float, ...] = (0.3, 0.5, 0.7, 1.0, 1.3, 1.6, 1.9, 2.0, 2.1)
"""The paper's commanded forward speeds (m/s)."""


@dataclasses.dataclass(frozen=True)
class EvalConfig:
    """Settings of one evaluation (see the module docstring for the protocol).

    Attributes:
      setting: ``ga`` (gait-agnostic) or ``mg`` (gait-aware): the env's observation layout and whether a
        gait is prescribed per speed.
      speeds: commanded forward speeds (m/s).
      rollouts: rollouts per speed (per policy when several are pooled).
      steps: control steps per rollout.
      warmup: steps left out of tracking and robustness averages.
      seed: base seed of the per-rollout keys.
      stochastic: sample actions from the policy distribution instead of taking the mean.
      dr: domain randomisation (friction, kp) per rollout.
      init_noise: half-width (rad) of the uniform initial joint-angle perturbation.
      obs_noise: half-width of the uniform observation noise; None keeps the env's default (0.05).
      chunk: steps per jitted scan call (the progress bar advances per chunk); clipped to ``steps``.
      horizon: robustness horizon H for ``spec_set`` robustness (None: the spec set's, else 10).
    """

    setting: str = "mg"
    speeds: tuple[float, ...] = PAPER_SPEEDS
    rollouts: int = 20
    steps: int = 500
    warmup: int = 50
    seed: int = 0
    stochastic: bool = False
    dr: bool = False
    init_noise: float = 0.05
    obs_noise: float | None = None
    chunk: int = 50
    horizon: int | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "speeds", tuple(float(v) for v in self.speeds))
        if self.setting not in SETTINGS:
            raise EvalError(f"setting must be 'ga' (gait-agnostic) or 'mg' (gait-aware), got {self.setting!r}")
        if not self.speeds:
            raise EvalError("no speeds to evaluate (speeds is empty)")
        if any(not math.isfinite(v) for v in self.speeds):
            raise EvalError(f"speeds must be finite numbers, got {list(self.speeds)}")
        for name, low in (("rollouts", 1), ("steps", 1), ("warmup", 0), ("chunk", 1)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < low:
                raise EvalError(f"{name} must be an integer >= {low}, got {v!r}")
        if self.steps <= self.warmup:
            raise EvalError(f"steps ({self.steps}) must exceed the warm-up ({self.warmup}): the success "
                            "metric averages the speed after the warm-up")
        if not (0.0 <= self.init_noise <= 0.5):
            raise EvalError(f"init_noise must be in [0, 0.5] rad, got {self.init_noise}")
        if self.obs_noise is not None and not self.obs_noise >= 0:
            raise EvalError(f"obs_noise must be >= 0, got {self.obs_noise}")
        if self.horizon is not None and (isinstance(self.horizon, bool) or not isinstance(self.horizon, int)
                                         or self.horizon < 0):
            raise EvalError(f"horizon must be a non-negative integer, got {self.horizon!r}")

    def protocol(self) -> dict[str, Any]:
        """The protocol as recorded in ``metrics.json``."""
        return {"rollouts": self.rollouts, "steps": self.steps, "warmup": self.warmup, "seed": self.seed,
                "deterministic": not self.stochastic, "domain_randomization": self.dr,
                "init_joint_noise_rad": self.init_noise,
                "obs_noise": "env default (0.05)" if self.obs_noise is None else self.obs_noise,
                "pushes": False, "command": "vx fixed per rollout, vy = wz = 0",
                "rollout_keys": "fold_in(PRNGKey(seed), i), same at every speed"}


# ------------------------------------------------------------------------------------------
# The batched rollout


@functools.lru_cache(maxsize=8)
def make_env(setting: str, obs_noise: float | None = None):
    """The evaluation env: the setting's default config with the command fixed by the evaluator,
    pushes off and (optionally) another observation noise level.

    Cached per (setting, obs_noise): compiled rollouts are keyed on the env, so reusing it lets every
    evaluation in a process share them (the env holds no per-rollout state).
    """
    over: dict[str, Any] = {"push.enabled": False}
    if obs_noise is not None:
        over["noise.obs"] = float(obs_noise)
    return BarkourJoystick(override_config(default_config(setting), over))


@dataclasses.dataclass(frozen=True, eq=False)
class SpeedRecord:
    """Raw arrays of one speed's rollouts (host NumPy, time-major).

    Attributes:
      cmd_vx: the commanded speed.
      signals: name -> [T, R, ...] per-step signals (frozen after termination).
      qpos: [T, R, 19]; done: [T, R] (true only at the terminating step); start_xy: [R, 2].
    """

    cmd_vx: float
    signals: Mapping[str, np.ndarray]
    qpos: np.ndarray
    done: np.ndarray
    start_xy: np.ndarray


def rollout_speed(env, actor: Actor, cmd_vx: float, config: EvalConfig, *, on_chunk: Callable[[int], None] | None = None
                  ) -> SpeedRecord:
    """Run ``config.rollouts`` rollouts of ``actor`` at one commanded speed.

    Args:
      env: a BarkourJoystick (see :func:`make_env`).
      actor: the controller.
      cmd_vx: forward speed command (m/s).
      config: protocol settings.
      on_chunk: called with the number of steps done after each chunk (progress bars).
    """
    actor = actor.resolve(cmd_vx)
    chunk = min(config.chunk, config.steps)
    runner = engine.runner(env, actor, config.rollouts, chunk, dr=config.dr, init_noise=float(config.init_noise),
                           record=engine.record_fields(("signals", "qpos")))
    base = jax.random.PRNGKey(config.seed)
    keys = jax.vmap(lambda i: jax.random.fold_in(base, i))(jnp.arange(config.rollouts))
    cmds = jnp.zeros((config.rollouts, 3), jnp.float32).at[:, 0].set(float(cmd_vx))
    dr_keys = jax.vmap(lambda k: jax.random.fold_in(k, 7))(keys) if config.dr else None
    carry = runner.init(actor.consts, keys, cmds, dr_keys)
    start_xy = np.asarray(carry.state.pipeline_state.qpos[:, :2])
    step_base = jax.random.fold_in(base, 1_000_003)
    _, out = engine.run(runner, carry, config.steps, consts=actor.consts, on_chunk=on_chunk,
                        step_keys=lambda c: jax.random.split(jax.random.fold_in(step_base, c), chunk))
    return SpeedRecord(float(cmd_vx), out.record["signals"], out.record["qpos"], out.done, start_xy)


# ------------------------------------------------------------------------------------------
# Spec robustness


@dataclasses.dataclass(frozen=True, eq=False)
class SpecRobustness:
    """Offline exact robustness of a spec set's active specs on recorded rollouts.

    Attributes:
      name: the spec set's name (or path).
      specs: (spec name, the gait modes it counts in, compiled formula, parameter values) per active spec;
        the values are per commanded regime (``mode -> name -> value``; key None: regime unknown).
      setting: the spec set's setting.
      horizon: the H used.
    """

    name: str
    specs: tuple[tuple[str, tuple[str, ...], Any, dict[str | None, dict[str, float]]], ...]
    setting: str
    horizon: int

    @classmethod
    def load(cls, ref: str | os.PathLike, setting: str, horizon: int | None = None) -> SpecRobustness:
        """Load and compile a fitted spec set (path or bundled name).

        Raises:
          EvalError: a spec set of the other setting, or one with unfitted parameters.
        """
        ss = load_spec_set(ref)
        if ss.setting != setting:
            raise EvalError(f"--spec-set {ref}: a spec set for setting {ss.setting!r}, but the evaluation is {setting!r}")
        shapes = {n: tuple(s.shape) for n, s in SIGNALS.items()}
        validate_spec_set(ss, shapes)
        h = resolved_horizon(horizon, ss)
        specs = []
        for sp in ss.active_specs:
            try:
                params = {m: sp.param_values(m) for m in (None, *GAITS)}
            except UnboundParameterError as err:
                raise EvalError(f"--spec-set {ref}: {err} (evaluate robustness with a fitted spec set)") from None
            specs.append((sp.name, sp.modes, compile_spec(sp, shapes, horizon=h, semantics="exact"), params))
        if not specs:
            raise EvalError(f"--spec-set {ref}: no active spec (all were dropped by the filter?)")
        return cls(name=str(ss.name or ref), specs=tuple(specs), setting=setting, horizon=h)

    def evaluate(self, record: SpeedRecord) -> dict[str, np.ndarray]:
        """spec -> [T, R] robustness for the specs that apply at the record's speed."""
        regime = regime_of(record.cmd_vx)
        out = {}
        for name, modes, compiled, params in self.specs:
            if self.setting == "mg" and regime not in modes:
                continue
            sig = {n: np.swapaxes(record.signals[n], 0, 1) for n in compiled.signals}  # [R, T, ...]
            values = params[regime if self.setting == "mg" else None]
            rho = np.asarray(jax.device_get(compiled.robustness(sig, values)), np.float64)
            out[name] = np.swapaxes(rho, 0, 1)
        return out


# ------------------------------------------------------------------------------------------
# Evaluation


@dataclasses.dataclass(frozen=True, eq=False)
class EvalRun:
    """An evaluation result plus the raw arrays of one rollout per speed.

    Attributes:
      result: the :class:`EvalResult` (what ``metrics.json`` holds).
      examples: per speed, (trace of rollout 0, its qpos [T, 19], its signals name -> [T, ...]).
    """

    result: EvalResult
    examples: tuple[tuple[RolloutTrace, np.ndarray, dict[str, np.ndarray]], ...]


def _traces(record: SpeedRecord, rob: Mapping[str, np.ndarray], dt: float) -> list[RolloutTrace]:
    return traces_from_batch(record.signals, record.qpos[:, :, :2], record.done, robustness=rob or None,
                             start_xy=record.start_xy, dt=dt)


def evaluate(actors: Actor | Sequence[Actor], config: EvalConfig, *, method: str | None = None,
             spec_set: str | os.PathLike | None = None, horizon: int | None = None, env=None,
             progress: bool = True, metrics_config: MetricsConfig | None = None,
             meta: Mapping[str, Any] | None = None) -> EvalRun:
    """Evaluate one controller (or pool several, e.g. the seeds of one method) with the protocol.

    Args:
      actors: the controller(s); with several, each runs ``config.rollouts`` rollouts per speed and
        the per-speed statistics pool all of them.
      config: protocol settings.
      method: display name (default: the first actor's name).
      spec_set: a fitted spec set whose per-spec robustness is reported.
      horizon: robustness horizon H the method was trained with, recorded as ``EvalResult.horizon``
        (default: ``config.horizon``, the H of the reported robustness, else the actors' own).
      env: an env from :func:`make_env` to reuse.
      progress: show a rich progress bar over speeds.
      metrics_config: protocol constants of the metrics (default: warm-up from ``config``).
      meta: extra provenance.

    Returns:
      An :class:`EvalRun`.
    """
    actors = [actors] if isinstance(actors, Actor) else list(actors)
    if not actors:
        raise EvalError("nothing to evaluate: no controller given")
    for a in actors:
        if a.setting is not None and a.setting != config.setting:
            raise EvalError(f"{a.name}: trained for setting {a.setting!r}, evaluated in {config.setting!r}; "
                            f"pass --setting {a.setting}")
        if config.stochastic and a.kind == "scripted":
            raise EvalError("--stochastic applies to trained policies; the scripted expert is deterministic")
    env = env if env is not None else make_env(config.setting, config.obs_noise)
    mcfg = metrics_config or MetricsConfig(warmup_steps=config.warmup)
    rob_eval = SpecRobustness.load(spec_set, config.setting, config.horizon) if spec_set is not None else None
    mass = robot_mass(env.mj_model)
    dt = float(env.config.ctrl_dt)
    steps_total = len(config.speeds) * config.steps * len(actors)

    bar = task = None
    if progress:
        bar = Progress(TextColumn("evaluate {task.description}"), BarColumn(), MofNCompleteColumn(),
                       TextColumn("steps"), TimeElapsedColumn(), transient=False)
    speeds: list[SpeedResult] = []
    examples = []
    name = method or actors[0].name
    with bar if bar is not None else contextlib.nullcontext():
        if bar is not None:
            task = bar.add_task(f"{name} (compiling)", total=steps_total)
        for vx in config.speeds:
            traces: list[RolloutTrace] = []
            example = None
            for a in actors:
                if bar is not None:
                    bar.update(task, description=f"{name} vx={vx:g} m/s")
                rec = rollout_speed(env, a, vx, config,
                                    on_chunk=(lambda n: bar.advance(task, n)) if bar is not None else None)
                rob = rob_eval.evaluate(rec) if rob_eval is not None else {}
                tr = _traces(rec, rob, dt)
                traces += tr
                if example is None:
                    example = (tr[0], rec.qpos[:, 0].astype(np.float32),
                               {k: v[:, 0] for k, v in rec.signals.items()})
            speeds.append(evaluate_speed(vx, traces, mass, setting=config.setting, config=mcfg))
            examples.append(example)
    own = {a.horizon for a in actors}
    h = horizon if horizon is not None else config.horizon if config.horizon is not None else (
        own.pop() if len(own) == 1 else None)
    info = {"controllers": [dict(a.meta, name=a.name, kind=a.kind) for a in actors], "robot_mass_kg": mass,
            **(dict(meta) if meta else {}), "specloco_version": __version__}
    protocol = dict(config.protocol(), speeds=list(config.speeds), pooled_controllers=len(actors))
    if rob_eval is not None:
        protocol["robustness"] = {"semantics": "exact", "horizon": rob_eval.horizon,
                                  "mode_specific_specs": "judged only at speeds of their regime"}
    result = EvalResult(method=name, setting=config.setting, speeds=tuple(speeds), horizon=h, protocol=protocol,
                        spec_set=None if rob_eval is None else str(spec_set), meta=info)
    return EvalRun(result, tuple(examples))


def speed_tag(vx: float) -> str:
    """File-name tag of a speed: 1.0 -> "vx1.00", 0.25 -> "vx0.25"."""
    return f"vx{vx:.2f}"


def write_eval_dir(run: EvalRun, out_dir: str | os.PathLike) -> dict[str, Path]:
    """Write an evaluation directory.

    Layout::

        metrics.json            EvalResult (schema specloco.eval/1) with per-rollout metrics
        metrics.csv             one row per speed
        traces/vx1.00.npz       RolloutTrace of rollout 0 at that speed (metrics inputs + robustness)
        traces/vx1.00.qpos.npy  its qpos [T, 19] (for video)
        traces/vx1.00.signals.npz  all its registry signals [T, ...]

    Returns:
      name -> path of the main files.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"json": run.result.write_json(out / "metrics.json"), "csv": run.result.write_csv(out / "metrics.csv")}
    for s, (trace, qpos, signals) in zip(run.result.speeds, run.examples):
        tag = speed_tag(s.cmd_vx)
        trace.save_npz(out / "traces" / f"{tag}.npz")
        atomic_write(out / "traces" / f"{tag}.qpos.npy", lambda fh, q=qpos: np.save(fh, q), binary=True)
        atomic_write(out / "traces" / f"{tag}.signals.npz",
                     lambda fh, sg=signals: np.savez_compressed(fh, **sg), binary=True)
    return paths


def load_example(eval_dir: str | os.PathLike, cmd_vx: float) -> tuple[RolloutTrace | None, np.ndarray | None]:
    """The saved rollout of an evaluation directory at one speed: (trace, qpos), None where missing."""
    d = Path(eval_dir) / "traces"
    tag = speed_tag(cmd_vx)
    trace = RolloutTrace.load_npz(d / f"{tag}.npz") if (d / f"{tag}.npz").is_file() else None
    qpos = None
    if (d / f"{tag}.qpos.npy").is_file():
        try:
            qpos = np.load(d / f"{tag}.qpos.npy", allow_pickle=False)
        except (OSError, ValueError) as err:
            raise EvalError(f"cannot read {d / f'{tag}.qpos.npy'}: {err}") from err
    return trace, qpos
