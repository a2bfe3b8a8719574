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

Experts: ``scripted`` (:class:`specloco.experts.scripted.ScriptedExpert`, acting on raw qpos/qvel), or
``policy:RUN_DIR`` (``specloco.train.load_policy(run_dir) -> fn(obs) -> action``, called inside the
jitted scan on the batch of env observations ``[B, obs_size] -> [B, 12]``; the training stage decides
whether it is deterministic).
"""

from __future__ import annotations

import dataclasses
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from specloco._io import sha256_file
from specloco.data.dataset import REGIMES, DatasetError, RegimeData, SignalInfo, build_meta, write_dataset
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
        expert: ``scripted`` or ``policy:RUN_DIR``.
        setting: ``ga`` or ``mg`` (selects the env's observation layout; recorded in meta).
        regime: ``walking_trot`` | ``trot`` | ``bound`` | ``all``.
        trajectories: per regime.
        steps: control steps per trajectory.
        seed: base seed.
        bands: per-regime overrides of :data:`DEFAULT_BANDS`.
        batch: trajectories simulated in parallel (None: all at once).
        window: W, control steps of the contact window behind the window statistics (duty factor,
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
        if not (self.expert == "scripted" or self.expert.startswith("policy:")):
            raise CollectError(f"unknown expert {self.expert!r}; use 'scripted' or 'policy:RUN_DIR'")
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
# Experts.


def _file_sha(path: Path) -> str | None:
    try:
        return sha256_file(path)
    except OSError:
        return None


def make_expert(spec: str):
    """(kind, expert object or policy fn, meta dict) for ``scripted`` or ``policy:RUN_DIR``."""
    if spec == "scripted":
        from specloco.experts import scripted

        expert = scripted.ScriptedExpert()
        meta = {"id": "scripted", "params_file": scripted.PARAMS_PATH.name,
                "params_sha256": _file_sha(scripted.PARAMS_PATH), "gait": f"from |vx_cmd| ({_LO:g} / {_HI:g} m/s)"}
        return "scripted", expert, meta
    run_dir = spec[len("policy:"):]
    if not run_dir:
        raise CollectError("--expert policy:RUN_DIR needs a training run directory after 'policy:'")
    try:
        from specloco.train import load_policy  # written by the training stage
    except ImportError as exc:
        raise CollectError(
            f"--expert {spec}: policy experts need specloco.train.load_policy, which is not available ({exc})"
        ) from None
    if not Path(run_dir).is_dir():
        raise CollectError(f"--expert {spec}: {run_dir} is not a directory")
    fn = load_policy(run_dir)
    return "policy", fn, {"id": f"policy:{run_dir}", "run_dir": str(Path(run_dir).resolve())}


# ------------------------------------------------------------------------------------------
# The batched rollout.


def _env_config(setting: str, window: int = DEFAULT_SIGNAL_WINDOW):
    from specloco.env import joystick

    cfg = joystick.default_config(setting)
    return joystick.override_config(cfg, {"noise.obs": 0.0, "push.enabled": False, "dr.enabled": False,
                                          "window": window})


def _actor(kind: str, expert, batch: int):
    """The expert as a rollout-engine actor (cache signature: the expert object)."""
    import jax.numpy as jnp

    from specloco.env import rollout as engine

    if kind == "scripted":
        from specloco.experts import scripted

        return scripted.controller(expert)
    return engine.observation_actor(lambda obs, key: jnp.asarray(expert(obs), jnp.float32).reshape(batch, -1),
                                    ("policy", expert))


def rollout_batch(
    env, kind: str, expert, commands: np.ndarray, seeds: np.ndarray, steps: int, progress=None, task=None,
) -> dict[str, np.ndarray]:
    """Run one batch (frozen after a termination). Returns arrays [B, T, ...]: signals/<name>, command, done."""
    import jax

    from specloco.env import rollout as engine

    batch = commands.shape[0]
    runner = engine.runner(env, _actor(kind, expert, batch), batch, min(CHUNK, steps),
                           record=engine.record_fields(("signals", "command")))
    keys = jax.vmap(jax.random.PRNGKey)(np.asarray(seeds, np.uint32))
    carry = runner.init(None, keys, np.asarray(commands, np.float32), None)
    on_chunk = None if progress is None else (lambda n: progress.advance(task, n * batch))
    _, out = engine.run(runner, carry, steps, on_chunk=on_chunk)
    swap = lambda x: x.swapaxes(0, 1)  # noqa: E731
    return {"signals": {k: swap(v) for k, v in out.record["signals"].items()},
            "command": swap(out.record["command"]), "done": swap(out.done)}


def collect_arrays(
    config: CollectConfig, env=None, expert=None, progress: bool = False
) -> tuple[dict[str, RegimeData], dict]:
    """Roll out the expert and return (regime -> RegimeData, info) without writing anything.

    Args:
        config: the settings.
        env: a ``BarkourJoystick`` to reuse (default: built from ``config.setting``, DR/noise/pushes off).
        expert: a ``(kind, expert, meta)`` triple from :func:`make_expert` to reuse.
        progress: show a rich progress bar.

    Returns:
        (regime -> :class:`RegimeData`, {"kind", "meta" (expert description), "env"}).
    """
    config.check()
    from specloco.env.joystick import BarkourJoystick

    kind, expert_obj, expert_meta = make_expert(config.expert) if expert is None else expert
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

    results = []
    bar = None
    if progress:
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        bar = Progress(TextColumn("collect {task.description}"), BarColumn(), MofNCompleteColumn(),
                       TextColumn("env-steps"), TimeElapsedColumn(), transient=False)
    task = None
    steps_total = (total + pad) * config.steps
    ctx = bar if bar is not None else _Null()
    with ctx:
        if bar is not None:
            task = bar.add_task(f"{config.expert} {'+'.join(regimes)}", total=steps_total)
        for start in range(0, total + pad, batch):
            sl = slice(start, start + batch)
            results.append(rollout_batch(env, kind, expert_obj, commands[sl], traj_seeds[sl], config.steps, bar, task))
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
    return out, {"kind": kind, "meta": expert_meta, "env": env}


class _Null:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def signal_infos() -> dict[str, SignalInfo]:
    """The env's signal registry as dataset column descriptions."""
    from specloco.env.signals import SIGNALS

    return {n: SignalInfo(n, s.unit, tuple(s.shape), s.kind, s.description) for n, s in SIGNALS.items()}


def collect(config: CollectConfig, out: str | os.PathLike, *, overwrite: bool = False, progress: bool = False) -> Path:
    """Collect and write a dataset folder atomically; returns its path.

    Raises:
        CollectError / DatasetError: bad settings, an expert that cannot be loaded, or data that
            fails validation (nothing is written then).
    """
    config.check()
    out = Path(out)
    if out.exists() and not overwrite and (not out.is_dir() or any(out.iterdir())):
        raise CollectError(f"{out}: already exists; choose another --out or pass --force to replace it")
    regimes, info = collect_arrays(config, progress=progress)
    env = info["env"]
    from specloco.env.joystick import config_dict
    from specloco.robot.model import model_hash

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
