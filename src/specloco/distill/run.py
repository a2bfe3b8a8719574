"""``specloco distill``: DAgger from an expert into the PPO policy network, written as a run directory.

The run directory has the layout of a training run (:mod:`specloco.train.rundir`): ``config.yaml``
(``train``: the preset's training config the student's network comes from, ``distill``: this stage's
config, ``env``, ``reward``, ``versions``), ``run.json``, ``metrics.csv`` and ``tb/`` (one row per
iteration), ``checkpoints/<env step>/`` and ``policy.msgpack``; so ``evaluate``, ``report``, ``collect
--expert policy:RUN_DIR`` and ``train --init`` take it unchanged. ``dagger/iter_<i>.npz`` holds each
iteration's (observation, expert action) pairs, so ``--resume`` continues the aggregate.

The rollouts use the training env of the setting (same observation layout, noise and domain
randomisation) with the curriculum off and forward commands up to ``vx_max``, so every regime is
visited from the first iteration.
"""

from __future__ import annotations

import dataclasses
import io
import os
import time
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
from brax.training import types
from brax.training.acme import running_statistics

from specloco._io import atomic_write_bytes
from specloco._lock import run_lock
from specloco.distill.config import DaggerConfig, DistillConfig, DistillError
from specloco.distill.dagger import IterationResult, Student, dagger, steps_per_iteration
from specloco.env.config import config_dict, default_config
from specloco.env.joystick import BarkourJoystick
from specloco.experts.reference import resolve_actor
from specloco.train import presets
from specloco.train.checkpoints import load_checkpoint_params, save_checkpoint, save_policy_file, to_device, write_json
from specloco.train.config import RunDirError, normalize_setting, to_dict
from specloco.train.logging import MetricsLog, Progress
from specloco.train.networks import initial_params, network_factory
from specloco.train.policy import network_meta
from specloco.train.rundir import (CONFIG_FILE, RUN_FILE, latest_checkpoint, package_versions, policy_path, read_config,
                                   read_json, write_config)

DATA_DIR = "dagger"
REWARD_PREFIX = "distill:"
"""The ``reward`` a distilled run records: ``distill:<expert reference>``."""


def _train_config(cfg: DistillConfig):
    return presets.preset(cfg.preset, setting=cfg.setting,
                          domain_randomization=cfg.domain_randomization)


def make_env(cfg: DistillConfig):
    """The setting's training env with the curriculum off and forward commands up to ``vx_max``."""
    env_cfg = default_config(cfg.setting)
    env_cfg = dataclasses.replace(
        env_cfg, curriculum=dataclasses.replace(env_cfg.curriculum, enabled=False),
        command=dataclasses.replace(env_cfg.command, vx_max=float(cfg.vx_max)),
        dr=dataclasses.replace(env_cfg.dr, enabled=cfg.domain_randomization and env_cfg.dr.enabled))
    return BarkourJoystick(env_cfg)  # no reward term: DAgger regresses on the expert's actions


def _student(train_cfg, env, seed: int):
    # as brax's PPO builds it: the observation normaliser runs inside the policy network
    normalize = running_statistics.normalize if train_cfg.normalize_observations else types.identity_observation_preprocessor
    net = network_factory(train_cfg)(env.observation_size, env.action_size, preprocess_observations_fn=normalize)
    norm, policy, value = initial_params(train_cfg, env.observation_size, env.action_size, seed)
    return Student(net, env.action_size), (norm, policy), value


def _data_path(run_dir: Path, iteration: int) -> Path:
    return run_dir / DATA_DIR / f"iter_{iteration:03d}.npz"


def _save_data(run_dir: Path, iteration: int, obs: np.ndarray, label: np.ndarray) -> None:
    buf = io.BytesIO()
    np.savez(buf, obs=obs, label=label)
    path = _data_path(run_dir, iteration)
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(path, buf.getvalue())


def _load_data(run_dir: Path, iterations: int) -> tuple[np.ndarray, np.ndarray]:
    obs, label = [], []
    for i in range(iterations):
        path = _data_path(run_dir, i)
        try:
            with np.load(path) as f:
                obs.append(f["obs"])
                label.append(f["label"])
        except (OSError, KeyError, ValueError, EOFError, zipfile.BadZipFile) as err:  # truncated, bit-flipped (CRC)
            raise RunDirError(f"cannot read the DAgger data of iteration {i} ({path}): {err}; the aggregate is "
                              f"needed to resume: distil again into a new --out") from None
    return np.concatenate(obs), np.concatenate(label)


def _config_from_run(run_dir: Path) -> DistillConfig:
    doc = read_config(run_dir)
    raw = doc.get("distill")
    if not isinstance(raw, dict):
        raise RunDirError(f"{run_dir / CONFIG_FILE}: not a distillation run (no 'distill' section)")
    try:
        return DistillConfig(**{**raw, "dagger": DaggerConfig(**raw.get("dagger", {}))})
    except TypeError as err:
        raise RunDirError(f"{run_dir / CONFIG_FILE}: malformed 'distill' section ({err})") from None


def distill(cfg: DistillConfig, run_dir: str | os.PathLike, *, resume: bool = False, progress: bool = True) -> list[IterationResult]:
    """Distil ``cfg.expert`` into a fresh student and write ``run_dir`` (see the module docstring).

    Args:
      cfg: the config (ignored with ``resume``: the run's own is used).
      run_dir: the run directory (new, or with ``resume`` one this function wrote).
      resume: continue from the last completed iteration (the aggregate and the student; Adam's moments
        and the rollout envs start afresh).
      progress: show a progress bar on stderr.

    Returns:
      The results of the iterations run by this call.

    Raises:
      RunLockedError: another process writes ``run_dir``.
    """
    run_dir = Path(run_dir)
    with run_lock(run_dir):  # one writer per run directory
        return _distill_here(cfg, run_dir, resume=resume, progress=progress)


def _distill_here(cfg: DistillConfig, run_dir: Path, *, resume: bool, progress: bool) -> list[IterationResult]:
    """:func:`distill`'s work, in the process that holds ``run_dir``'s lock."""
    if resume:
        cfg = _config_from_run(run_dir)
        state = read_json(run_dir / RUN_FILE)
    elif (run_dir / CONFIG_FILE).exists() or (run_dir / RUN_FILE).exists():
        raise RunDirError(f"{run_dir} already holds a run; continue it with --resume {run_dir} or choose another --out")
    cfg = dataclasses.replace(cfg, setting=normalize_setting(cfg.setting))  # parsed once, a plain "ga"/"mg"
    train_cfg = _train_config(cfg)
    env = make_env(cfg)
    expert = resolve_actor(cfg.expert, obs_size=env.observation_size, rollouts=cfg.dagger.envs)
    student, params, value = _student(train_cfg, env, cfg.dagger.seed)
    env_config = config_dict(env.config)
    meta = {"setting": cfg.setting, "reward": REWARD_PREFIX + cfg.expert, "reward_name": f"DAgger ({cfg.expert})",
            "network": network_meta(env.observation_size, env.action_size, train_cfg.policy_hidden_layer_sizes,
                                    train_cfg.value_hidden_layer_sizes, train_cfg.normalize_observations),
            "env_config": env_config}
    start, data = 0, None
    if resume:
        start = int(state.get("iteration", 0))
        if start >= cfg.dagger.iterations:
            return []
        if start:
            full = to_device(load_checkpoint_params(latest_checkpoint(run_dir)))  # read back as NumPy
            params, value = (full[0], full[1]), full[2]
            data = _load_data(run_dir, start)
    else:
        run_dir.mkdir(parents=True, exist_ok=True)
        write_config(run_dir, {"train": to_dict(train_cfg), "distill": dataclasses.asdict(cfg), "env": env_config,
                               "reward": {"ref": REWARD_PREFIX + cfg.expert}, "versions": package_versions()})
        state = {"format": "specloco-run", "version": 1, "kind": "distill", "status": "running", "steps": 0,
                 "iteration": 0, "iterations": cfg.dagger.iterations, "last_checkpoint": None, "segments": []}
        write_json(run_dir / RUN_FILE, state)
    log = MetricsLog(run_dir)
    bar = Progress(progress, total=(cfg.dagger.iterations - start) * steps_per_iteration(cfg.dagger), start=0,
                   label="distill", fields=(("it", "iter {}"), ("loss", "loss {}"), ("survival", "survival {}")))
    t0 = time.monotonic()
    steps0 = int(state.get("steps", 0))

    def on_iteration(res: IterationResult, p, new) -> None:
        step = steps0 + res.env_steps
        ck = save_checkpoint(run_dir, step, (p[0], p[1], value), {**meta, "iteration": res.iteration, "reason": "iteration"})
        save_policy_file(policy_path(run_dir), (p[0], p[1]), ck.meta)
        _save_data(run_dir, res.iteration, *new)
        state.update(status="complete" if res.iteration + 1 >= cfg.dagger.iterations else "running",
                     steps=step, iteration=res.iteration + 1, last_checkpoint=str(ck.path.relative_to(run_dir)))
        write_json(run_dir / RUN_FILE, state)
        log.add(step, 0, time.monotonic() - t0, {
            "distill/iteration": res.iteration, "distill/beta": res.beta, "distill/pairs": res.pairs,
            "distill/loss": res.loss, "distill/expert_gap": res.expert_gap, "distill/survival": res.survival})
        bar.update(bar.done, it=str(res.iteration), loss=f"{res.loss:.4f}", survival=f"{res.survival:.0%}")

    try:
        _, results = dagger(env, expert, student, params, cfg.dagger, data=data, start_iteration=start,
                            on_chunk=lambda steps: bar.advance(steps * cfg.dagger.envs),
                            on_iteration=on_iteration)
    except KeyboardInterrupt:
        state.update(status="interrupted")
        write_json(run_dir / RUN_FILE, state)
        raise
    finally:
        bar.stop()
        log.close()
    return results


def summary(results: list[IterationResult]) -> list[dict[str, Any]]:
    """The iterations as plain dicts (the CLI's ``--json``)."""
    return [dataclasses.asdict(r) for r in results]
