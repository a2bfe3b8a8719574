"""Collect expert trajectories in the MJX joystick env into a dataset folder.

Protocol (``specloco collect``):

* One forward-speed command per trajectory, drawn uniformly from the regime's band; vy = wz = 0.
  Default bands (m/s), inside the paper's regimes walking-trot ``|vx| <= 0.7``, trot ``0.7 < |vx| <=
  1.7``, bound ``|vx| > 1.7``, and limited to what the scripted expert does reliably (its trot
  saturates near 1.6 m/s):

  ============  =============
  regime        band of vx
  ============  =============
  walking_trot  [0.3, 0.7]
  trot          (0.7, 1.6]
  bound         (1.7, 1.9]
  ============  =============

  ``--band REGIME=LO,HI`` overrides a band; it must stay inside the regime's speed range, so the
  expert's and the env's gait mode (both chosen from |vx_cmd|) agree with the regime label.
* Domain randomisation, pushes and observation noise are off; every env starts from the home pose.
* All trajectories of all requested regimes run as one batch (``--batch`` splits them into fixed-size
  chunks) on the rollout engine (:mod:`specloco.env.rollout`): ``jax.vmap`` over trajectories, a
  jitted ``lax.scan`` over chunks of steps (so a progress bar can advance between chunks without
  recompiling).
* Each step records ``state.info["signals"]`` (every registry signal), the command, the foot contacts
  and the termination flag. A terminated trajectory is frozen at its terminal state (its later steps
  repeat it and are marked not alive by the dataset's ``done`` convention).
* Seeds: regime *r*'s commands come from ``numpy.random.default_rng([seed, r])``; trajectory *i* of
  regime *r* uses the PRNG key ``PRNGKey(seed_ri)`` with ``seed_ri`` from
  ``SeedSequence([seed, r]).generate_state``, recorded per trajectory.

Experts: any actor reference of :mod:`specloco.experts.reference` (``scripted`` and ``scripted:GAIT``,
the scripted expert acting on raw qpos/qvel; ``policy:RUN_DIR``, a trained policy's deterministic action
on the batch of env observations ``[B, obs_size] -> [B, 12]``; ``oracle[:REGIME=EXPERT,...]``),
resolved by :func:`specloco.experts.reference.resolve_actor` and driven inside the jitted scan.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import jax
import numpy as np
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from specloco.catalog import SIGNALS
from specloco.data.dataset import REGIMES, DatasetError, RegimeData, SignalInfo, build_meta, write_dataset
from specloco.env import rollout as engine
from specloco.env.config import config_dict, default_config, override_config
from specloco.env.joystick import BarkourJoystick
from specloco.experts.actors import Actor
from specloco.experts.errors import ExpertError
from specloco.experts.reference import ActorRef, parse_actor_ref, resolve_actor
from specloco.experts.scripted import PARAMS_PATH
from specloco.robot.model import model_hash
from specloco.vocab import DEFAULT_SIGNAL_WINDOW, REGIME_SPANS, REGIME_THRESHOLDS, SettingError, normalize_setting

_LO, _HI = REGIME_THRESHOLDS
DEFAULT_BANDS: dict[str, tuple[float, float]] = {
    "walking_trot": (0.3, _LO),
    "trot": (_LO, 1.6),
    "bound": (_HI, 1.9),
}
"""Commanded |vx| bands per regime (lower end open for trot and bound)."""

_OPEN_LOW = {"walking_trot": False, "trot": True, "bound": True}
CHUNK = 50


class CollectError(DatasetError):
    """Bad collection settings (expert, regime, band, counts) or an expert that cannot be loaded."""


@dataclasses.dataclass(frozen=True)
class CollectConfig:
    """Settings of ``specloco collect``.

    Attributes:
        expert: the expert's actor reference (``scripted``, ``policy:RUN_DIR``, ...; see
            :mod:`specloco.experts.reference`).
        setting: ``ga`` or ``mg`` (selects the env's observation layout; recorded in meta).
        regime: ``walking_trot`` | ``trot`` | ``bound`` | ``all``.
        trajectories: per regime.
        steps: control steps per trajectory.
        seed: base seed.
        bands: per-regime overrides of :data:`DEFAULT_BANDS`.
        batch: trajectories simulated in parallel (None: all at once).
        window: W, control steps of the signal window behind the window statistics (duty factor,
            flight share, sync errors); training must use the same W for fitted thresholds to apply.
    """

    expert: str = "scripted"
    setting: str = "mg"
    regime: str = "all"
    trajectories: int = 50
    steps: int = 500
    seed: int = 0
    bands: Mapping[str, tuple[float, float]] = dataclasses.field(default_factory=dict)
    batch: int | None = None
    window: int = DEFAULT_SIGNAL_WINDOW

    def regimes(self) -> tuple[str, ...]:
        if self.regime == "all":
            return REGIMES
        if self.regime not in REGIMES:
            raise CollectError(f"unknown regime {self.regime!r}; use one of {', '.join(REGIMES)} or all")
        return (self.regime,)

    def expert_ref(self) -> ActorRef:
        """The parsed :attr:`expert` (CollectError if it names nothing)."""
        try:
            return parse_actor_ref(self.expert)
        except ExpertError as err:
            raise CollectError(f"--expert: {err}") from None

    def band(self, regime: str) -> tuple[float, float]:
        return tuple(self.bands.get(regime, DEFAULT_BANDS[regime]))  # type: ignore[return-value]

    def check(self) -> None:
        self.regimes()
        for name, value, low in (("trajectories", self.trajectories, 1), ("steps", self.steps, 1)):
            if isinstance(value, bool) or not isinstance(value, int) or value < low:
                raise CollectError(f"--{name} must be an integer >= {low}, got {value!r}")
        if self.batch is not None and (not isinstance(self.batch, int) or self.batch < 1):
            raise CollectError(f"--batch must be a positive integer, got {self.batch!r}")
        if isinstance(self.window, bool) or not isinstance(self.window, int) or self.window < 1:
            raise CollectError(f"--signal-window must be an integer >= 1, got {self.window!r}")
        try:
            normalize_setting(self.setting)
        except SettingError as err:
            raise CollectError(str(err)) from None
        self.expert_ref()
        for r, band in self.bands.items():
            if r not in REGIMES:
                raise CollectError(f"--band: unknown regime {r!r}; use one of {', '.join(REGIMES)}")
            lo, hi = band
            rlo, rhi = REGIME_SPANS[r]
            if not (lo <= hi and lo >= rlo and hi <= rhi and hi > 0):
                raise CollectError(
                    f"--band {r}={lo},{hi}: must be an interval inside the {r} regime's speed range "
                    f"({rlo} .. {rhi} m/s), so that the gait mode chosen from |vx_cmd| is {r}"
                )


def parse_bands(items: Sequence[str]) -> dict[str, tuple[float, float]]:
    """``["trot=0.8,1.4"]`` -> ``{"trot": (0.8, 1.4)}``."""
    out = {}
    for item in items:
        name, sep, rest = item.partition("=")
        parts = rest.split(",")
        try:
            if not sep or len(parts) != 2:
                raise ValueError
            out[name.strip()] = (float(parts[0]), float(parts[1]))
        except ValueError:
            raise CollectError(f"--band {item!r}: expected REGIME=LO,HI, e.g. trot=0.8,1.4") from None
    return out


def sample_commands(regime: str, n: int, seed: int, band: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """Commands [n, 3] (vx uniform in the band, vy = wz = 0) and per-trajectory seeds [n] of a regime."""
    r = REGIMES.index(regime)
    rng = np.random.default_rng([seed, r])
    lo, hi = band
    u = rng.uniform(0.0, 1.0, n)
    vx = hi - (hi - lo) * u if _OPEN_LOW[regime] else lo + (hi - lo) * u  # (lo, hi] or [lo, hi)
    cmd = np.zeros((n, 3), np.float32)
    cmd[:, 0] = vx
    seeds = np.random.SeedSequence([seed, r]).generate_state(n, dtype=np.uint32).astype(np.int64)
    return cmd, seeds


# ------------------------------------------------------------------------------------------
# The batched rollout.


def expert_meta(ref: ActorRef, actor: Actor) -> dict[str, Any]:
    """The dataset's ``expert`` entry: the canonical reference (``id``) and the actor's provenance."""
    if actor.kind == "scripted":
        return {"id": str(ref), "params_file": PARAMS_PATH.name, "params_sha256": actor.meta["params_sha256"],
                "gait": actor.meta["gait"]}
    if actor.kind == "policy":
        return {"id": str(ref), "run_dir": actor.meta["policy"]}
    return {"id": str(ref), **actor.meta}


def _env_config(setting: str, window: int = DEFAULT_SIGNAL_WINDOW):
    return override_config(default_config(setting), {"noise.obs": 0.0, "push.enabled": False, "dr.enabled": False,
                                                     "window": window})


def rollout_batch(
    env, actor: Actor, commands: np.ndarray, seeds: np.ndarray, steps: int, progress=None, task=None,
) -> dict[str, np.ndarray]:
    """Run one batch (frozen after a termination). Returns arrays [B, T, ...]: signals/<name>, command, done."""
    batch = commands.shape[0]
    runner = engine.runner(env, actor, batch, min(CHUNK, steps), record=engine.record_fields(("signals", "command")))
    keys = jax.vmap(jax.random.PRNGKey)(np.asarray(seeds, np.uint32))
    carry = runner.init(actor.consts, keys, np.asarray(commands, np.float32), None)
    on_chunk = None if progress is None else (lambda n: progress.advance(task, n * batch))
    _, out = engine.run(runner, carry, steps, consts=actor.consts, on_chunk=on_chunk)
    swap = lambda x: x.swapaxes(0, 1)  # noqa: E731
    return {"signals": {k: swap(v) for k, v in out.record["signals"].items()},
            "command": swap(out.record["command"]), "done": swap(out.done)}


def collect_arrays(
    config: CollectConfig, env=None, actor: Actor | None = None, progress: bool = False
) -> tuple[dict[str, RegimeData], dict]:
    """Roll out the expert and return (regime -> RegimeData, info) without writing anything.

    Args:
        config: the settings.
        env: a ``BarkourJoystick`` to reuse (default: built from ``config.setting``, DR/noise/pushes off).
        actor: the actor of ``config.expert`` to reuse (default: resolved for this env and batch).
        progress: show a rich progress bar.

    Returns:
        (regime -> :class:`RegimeData`, {"actor", "meta" (the dataset's expert entry), "env"}).

    Raises:
        CollectError: bad settings; ExpertError: an expert that cannot be loaded.
    """
    config.check()
    ref = config.expert_ref()
    if env is None:
        env = BarkourJoystick(_env_config(config.setting, config.window))
    regimes = config.regimes()
    n = config.trajectories
    cmds, seeds, labels = [], [], []
    for r in regimes:
        c, s = sample_commands(r, n, config.seed, config.band(r))
        cmds.append(c)
        seeds.append(s)
        labels += [r] * n
    commands = np.concatenate(cmds)
    traj_seeds = np.concatenate(seeds)
    total = commands.shape[0]
    batch = min(config.batch or total, total)
    pad = (-total) % batch  # keep every batch the same shape: one compile
    if pad:
        commands = np.concatenate([commands, np.repeat(commands[-1:], pad, 0)])
        traj_seeds = np.concatenate([traj_seeds, np.repeat(traj_seeds[-1:], pad, 0)])
    if actor is None:
        actor = resolve_actor(ref, obs_size=env.observation_size, rollouts=batch)

    results = []
    bar = None
    if progress:
        bar = Progress(TextColumn("collect {task.description}"), BarColumn(), MofNCompleteColumn(),
                       TextColumn("env-steps"), TimeElapsedColumn(), transient=False)
    task = None
    steps_total = (total + pad) * config.steps
    with bar if bar is not None else contextlib.nullcontext():
        if bar is not None:
            task = bar.add_task(f"{config.expert} {'+'.join(regimes)}", total=steps_total)
        for start in range(0, total + pad, batch):
            sl = slice(start, start + batch)
            results.append(rollout_batch(env, actor, commands[sl], traj_seeds[sl], config.steps, bar, task))
    signals = {k: np.concatenate([r["signals"][k] for r in results])[:total] for k in results[0]["signals"]}
    command = np.concatenate([r["command"] for r in results])[:total]
    done = np.concatenate([r["done"] for r in results])[:total]

    out: dict[str, RegimeData] = {}
    labels_arr = np.asarray(labels)
    for r in regimes:
        idx = np.flatnonzero(labels_arr == r)
        sig = {k: v[idx].astype(np.float32) for k, v in signals.items()}
        contacts = np.stack([sig[f"contact_{f}"] for f in ("fl", "fr", "hl", "hr")], -1)
        out[r] = RegimeData(
            regime=r, signals=sig, command=command[idx].astype(np.float32), contacts=contacts,
            done=done[idx].astype(bool), seed=traj_seeds[idx],
        )
    return out, {"actor": actor, "meta": expert_meta(ref, actor), "env": env}


def signal_infos() -> dict[str, SignalInfo]:
    """The signal catalogue as dataset column descriptions."""
    return {n: SignalInfo(n, s.unit, tuple(s.shape), s.kind, s.description) for n, s in SIGNALS.items()}


def collect(config: CollectConfig, out: str | os.PathLike, *, overwrite: bool = False, progress: bool = False) -> Path:
    """Collect and write a dataset folder atomically; returns its path.

    Raises:
        CollectError / DatasetError / ExpertError: bad settings, an expert that cannot be loaded, or
            data that fails validation (nothing is written then).
    """
    config.check()
    out = Path(out)
    if out.exists() and not overwrite and (not out.is_dir() or any(out.iterdir())):
        raise CollectError(f"{out}: already exists; choose another --out or pass --force to replace it")
    regimes, info = collect_arrays(config, progress=progress)
    env = info["env"]
    meta = build_meta(
        signal_infos(),
        regimes,
        expert=info["meta"],
        setting=normalize_setting(config.setting),
        model={"sha256": model_hash(env.mj_model), "nq": int(env.mj_model.nq)},
        bands={r: config.band(r) for r in regimes},
        seeds={r: config.seed for r in regimes},
        collection={
            "trajectories_per_regime": config.trajectories,
            "steps": config.steps,
            "seed": config.seed,
            "command": "vx ~ U(band) per trajectory, vy = wz = 0",
            "domain_randomization": False,
            "pushes": False,
            "obs_noise": 0.0,
            "signal_window": int(env.config.window),
            "frozen_after_done": True,
            "env_config": _jsonable(config_dict(env.config)),
        },
        control_dt=float(env.config.ctrl_dt),
    )
    return write_dataset(out, regimes, meta, overwrite=overwrite)


def _jsonable(value: Any) -> Any:
    if isinstance(value, Mapping):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    return value
