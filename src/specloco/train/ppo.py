"""PPO training: a thin adapter over ``brax.training.agents.ppo.train`` driven by one :class:`TrainConfig`.

:func:`train` starts a run in a run directory, :func:`resume` continues one from its last checkpoint
with the env-step counter intact. Both go through :func:`~specloco.train.brax_call.run_ppo`, the only
place that calls brax.

The run directory it writes (config.yaml, run.json, metrics.csv, tb/, checkpoints/, policy.msgpack) is
described, named and read by :mod:`specloco.train.rundir`. The env comes from
:mod:`specloco.train.envs`, its wrappers from :mod:`specloco.train.wrappers`, the networks and their
initial parameters from :mod:`specloco.train.networks`, and metrics.csv, TensorBoard and the progress
bar are written by :mod:`specloco.train.logging`, and brax is called, with how and why, by
:mod:`specloco.train.brax_call`; this module is the loop.
"""

from __future__ import annotations

import dataclasses
import shutil
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from specloco._lock import LOCK_FILE, run_lock
from specloco.train import compat, distributed
from specloco.train.checkpoints import (
    load_latest_intact, read_policy_file, save_checkpoint, save_policy_file, write_json,
)
from specloco.train.config import (
    RunDirError, TrainConfig, TrainConfigError, TrainError, normalize_setting, resolved_stage_steps, to_dict, validate,
)
from specloco.train.envs import EnvBundle, build_reward, make_env, reward_record, survival_warning, window_warning
from specloco.train.brax_call import num_evals_for, realised_steps, run_ppo
from specloco.train.init import load_init_params, with_action_std
from specloco.train.logging import MetricsLog, Progress
from specloco.train.networks import initial_params
from specloco.train.policy import network_meta
from specloco.train.rundir import (
    CHECKPOINT_META, CONFIG_FILE, METRICS_FILE, RUN_FILE, TB_DIR, latest_checkpoint, package_versions, policy_path,
    read_config, read_json, read_run_config, read_run_state, scan_checkpoints, write_config,
)


# ------------------------------------------------------------------------------------------------
# run directory


@dataclass(frozen=True)
class TrainResult:
    """Outcome of :func:`train` / :func:`resume`.

    Attributes:
      run_dir: the run directory.
      steps: global env steps reached.
      status: ``complete``, ``budget`` (stopped by ``time_budget``, at an evaluation) or ``interrupted``.
      metrics: the last evaluation's metrics (name -> float).
      checkpoint: folder of the last checkpoint written (None on processes other than 0 of a
        multi-process run, which write no run directory).
      wall_s: wall time of this call, s.
      params_digest: of a multi-process run, a hash of the final parameters, the same on every
        process (:func:`specloco.train.distributed.params_digest`); None otherwise.
    """

    run_dir: Path
    steps: int
    status: str
    metrics: dict[str, float]
    checkpoint: Path | None
    wall_s: float
    params_digest: str | None = None


def _float(v: Any) -> float | None:
    try:
        a = np.asarray(v, dtype=np.float64)
    except (TypeError, ValueError):
        return None
    return float(a.mean()) if a.size else None


def _fmt(v: float | None, digits: int = 3) -> str | None:
    return None if v is None else f"{v:.{digits}g}"


class _BudgetReached(Exception):
    """Raised from brax's progress callback to end a segment whose ``time_budget`` is spent."""


def _run_segment(cfg: TrainConfig, run_dir: Path, bundle: EnvBundle, *, offset: int, segment: int, restore,
                 state: dict[str, Any], progress: bool = True) -> TrainResult:
    t_start = time.monotonic()
    seed = cfg.seed + segment
    remaining = cfg.num_timesteps - offset
    net = network_meta(bundle.env.observation_size, bundle.env.action_size, cfg.policy_hidden_layer_sizes,
                       cfg.value_hidden_layer_sizes, cfg.normalize_observations)
    common_meta = {"segment": segment, "setting": cfg.setting, "reward": cfg.reward,
                   "reward_name": bundle.reward_name, "network": net, "env_config": bundle.env_config}
    log = MetricsLog(run_dir)
    bar = Progress(progress, total=offset + realised_steps(cfg, remaining), start=offset,
                    label=f"train {bundle.reward_name or cfg.reward}")
    latest: dict[str, Any] = {"params": None, "step": offset, "ckpt": None, "metrics": {}}
    seg = {"index": segment, "start_step": offset, "end_step": offset, "seed": seed, "num_timesteps": remaining,
           "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "wall_s": 0.0, "status": "running"}
    state["segments"].append(seg)

    def save_state(status: str) -> None:
        seg["end_step"] = latest["step"]
        seg["wall_s"] = round(time.monotonic() - t_start, 3)
        seg["status"] = status
        state.update(status=status, steps=latest["step"],
                     last_checkpoint=None if latest["ckpt"] is None else str(latest["ckpt"].relative_to(run_dir)))
        write_json(run_dir / RUN_FILE, state)

    def write_checkpoint(step: int, params, reason: str) -> None:
        ck = save_checkpoint(run_dir, step, params, {**common_meta, "reason": reason})
        save_policy_file(policy_path(run_dir), params, ck.meta)
        latest.update(ckpt=ck.path)

    def on_params(step, make_policy, params):
        g = offset + int(step)
        latest.update(params=params, step=g)
        if int(step) == 0 and segment > 0:
            return  # the previous segment's last checkpoint holds these parameters
        write_checkpoint(g, params, "eval")
        save_state("running")

    def on_progress(step, metrics):
        try:
            g = offset + int(step)
            if any(k.startswith("eval/") for k in metrics) or (not cfg.run_evals and "training/sps" in metrics):
                vals = {k: _float(v) for k, v in metrics.items()}
                vals = {k: v for k, v in vals.items() if v is not None}
                latest["metrics"] = vals
                if not (int(step) == 0 and segment > 0):
                    log.add(g, segment, time.monotonic() - t_start, vals)
                fields = {"eval": _fmt(vals.get("eval/episode_reward"))}
                if not cfg.log_training_metrics:  # no training-episode stream: show the evaluation's
                    fields.update(reward=fields["eval"], length=_fmt(vals.get("eval/avg_episode_length"), 4))
                    if vals.get("training/sps"):
                        fields["sps"] = f"{vals['training/sps']:,.0f}"
                bar.update(g, **fields)
            else:
                bar.update(g, reward=_fmt(_float(metrics.get("episode/sum_reward"))),
                           length=_fmt(_float(metrics.get("episode/length")), 4))
        except Exception as err:  # a callback must never take training down
            bar.note(f"[yellow]progress callback failed: {err}")

    def on_progress_with_budget(step, metrics):
        on_progress(step, metrics)
        # The epoch's checkpoint (on_params) and evaluation (on_progress) are written: stop here once
        # the budget is spent. Raised outside on_progress, whose errors are only reported.
        if (cfg.time_budget is not None and int(step) > 0
                and time.monotonic() - t_start >= cfg.time_budget and latest["step"] < cfg.num_timesteps):
            raise _BudgetReached(latest["step"])

    status = "complete"
    try:
        _, params, _ = run_ppo(cfg, bundle, num_timesteps=remaining, seed=seed, restore_params=restore,
                               progress_fn=on_progress_with_budget, policy_params_fn=on_params)
        latest["params"] = params
        if latest["ckpt"] is None or int(latest["ckpt"].name) != latest["step"]:
            write_checkpoint(latest["step"], params, "final")
        else:  # the last epoch's checkpoint is the end of the run
            _mark_checkpoint(run_dir, latest["ckpt"], params, "final")
        save_state("complete")
    except _BudgetReached:
        status = "budget"
        if latest["ckpt"] is None or int(latest["ckpt"].name) != latest["step"]:
            write_checkpoint(latest["step"], latest["params"], "budget")
        else:  # the epoch's checkpoint is where the run stops: mark it, and its policy file
            _mark_checkpoint(run_dir, latest["ckpt"], latest["params"], "budget")
        seg["time_budget_s"] = cfg.time_budget
        save_state("budget")
        bar.note(f"time budget of {cfg.time_budget:g} s spent: stopped at {latest['step']} env steps "
                 f"(resume with specloco train --resume {run_dir})")
    except KeyboardInterrupt:
        status = "interrupted"
        if latest["params"] is not None:
            write_checkpoint(latest["step"], latest["params"], "interrupt")
        save_state("interrupted")
    except BaseException:
        save_state("failed")
        raise
    finally:
        bar.stop()
        log.close()
    return TrainResult(run_dir=run_dir, steps=latest["step"], status=status, metrics=latest["metrics"],
                       checkpoint=latest["ckpt"], wall_s=time.monotonic() - t_start)


def _mark_checkpoint(run_dir: Path, ckpt: Path, params, reason: str) -> None:
    """Record why the run stopped at the existing checkpoint folder ``ckpt`` (its meta's ``reason``) and
    write the run's policy file from it."""
    meta = {**read_json(ckpt / CHECKPOINT_META), "reason": reason}
    write_json(ckpt / CHECKPOINT_META, meta)
    save_policy_file(policy_path(run_dir), params, meta)


def _write_config(run_dir: Path, cfg: TrainConfig, bundle_env_config: dict | None, reward_info: dict) -> None:
    write_config(run_dir, {"train": to_dict(cfg), "env": bundle_env_config, "reward": reward_info,
                           "versions": package_versions()})


def train(cfg: TrainConfig, run_dir: str | Path, *, reward=None, env_factory: Callable | None = None,
          progress: bool = True, _scratch: bool = False) -> TrainResult:
    """Train a policy from scratch into ``run_dir`` (created; must not hold a run already).

    Args:
      cfg: the config (see :mod:`specloco.train.presets`).
      run_dir: output folder.
      reward: a reward-source object to use instead of building ``cfg.reward`` (tests, notebooks).
      env_factory: ``fn(cfg, step_offset) -> EnvBundle`` replacing :func:`make_env` (tests).
      progress: show the rich progress bar (on stderr).

    Returns:
      A :class:`TrainResult`; ``status`` is ``interrupted`` after Ctrl-C (a final checkpoint is written).

    Raises:
      TrainConfigError, RunDirError, and the reward registry's typed errors — all before any compilation.
    """
    validate(cfg)
    cfg = cfg.replace(setting=normalize_setting(cfg.setting))  # parsed once, a plain "ga"/"mg" from here on
    run_dir = Path(run_dir)
    if cfg.time_budget is not None and distributed.process_count() > 1:
        raise TrainConfigError("--time-budget stops process 0 alone (brax reports progress there only), which would "
                               "leave the other processes waiting; it is not supported with several processes")
    if not (_scratch or distributed.is_primary()):  # process 0 writes run_dir; this one trains beside it
        steps = realised_steps(cfg, cfg.num_timesteps)  # brax reports progress on process 0 alone
        return _as_secondary(run_dir, steps, lambda scratch: train(cfg, scratch, reward=reward, env_factory=env_factory,
                                                                   progress=False, _scratch=True))
    with run_lock(run_dir):  # one writer per run directory (RunLockedError names the other)
        return _train_here(cfg, run_dir, reward=reward, env_factory=env_factory, progress=progress)


def _train_here(cfg: TrainConfig, run_dir: Path, *, reward, env_factory: Callable | None, progress: bool) -> TrainResult:
    """:func:`train`'s work in this process, which holds the run directory's lock."""
    if (run_dir / CONFIG_FILE).exists() or (run_dir / RUN_FILE).exists():
        raise RunDirError(f"{run_dir} already holds a run; continue it with --resume {run_dir} or choose another --out")
    if reward is None and env_factory is None:
        reward = build_reward(cfg)  # typed errors for a broken reference, before creating anything
    warning = survival_warning(cfg, reward)
    if warning:
        print(f"warning: {warning}", file=sys.stderr)
    from specloco.env.config import default_config

    if cfg.curriculum_stage_steps is None:
        stages = len(default_config(cfg.setting).curriculum.vx_max_stages)
        cfg = cfg.replace(curriculum_stage_steps=resolved_stage_steps(cfg, stages))
    bundle = env_factory(cfg, 0) if env_factory is not None else make_env(cfg, 0, reward=reward)
    restore = None
    if cfg.init is not None:  # checked before the run directory exists, so a refused policy leaves nothing
        norm, policy, value = load_init_params(cfg.init, cfg, bundle.env_config)
        if cfg.init_action_std is not None:
            policy = with_action_std(norm, policy, cfg, bundle.env.observation_size, bundle.env.action_size,
                                     cfg.init_action_std)
        fresh_value = value is None
        if fresh_value:
            value = initial_params(cfg, bundle.env.observation_size, bundle.env.action_size, cfg.seed)[2]
        restore = (norm, policy, value)
    run_dir.mkdir(parents=True, exist_ok=True)
    mismatch = window_warning(reward, bundle.env.config.window) if env_factory is None else None
    if mismatch:
        print(f"warning: {mismatch}", file=sys.stderr)
    reward_info = {**reward_record(cfg, reward), "name": bundle.reward_name, "metrics": list(bundle.metric_names)}
    _write_config(run_dir, cfg, bundle.env_config, reward_info)
    compat.install()
    state = {"format": "specloco-run", "version": 1, "status": "running", "steps": 0, "num_timesteps": cfg.num_timesteps,
             "last_checkpoint": None, "segments": [], "compat": compat.active()}
    write_json(run_dir / RUN_FILE, state)
    if restore is not None and cfg.value_warmup_steps:
        if fresh_value:
            from specloco.train.value_fit import fit_value

            value, fit = fit_value(cfg, bundle, restore, steps=cfg.value_warmup_steps, seed=cfg.seed)
            restore = (restore[0], restore[1], value)
            state["value_warmup"] = fit.to_dict()
            write_json(run_dir / RUN_FILE, state)
            print(fit.summary(), file=sys.stderr)
        else:
            print(f"value warm-up skipped: {cfg.init} brought its value network", file=sys.stderr)
    result = _run_segment(cfg, run_dir, bundle, offset=0, segment=0, restore=restore, state=state, progress=progress)
    return _with_digest(result)


def _as_secondary(run_dir: Path, steps: int, run: Callable[[Path], TrainResult]) -> TrainResult:
    """A process other than 0 of a multi-process run: the same training into a scratch folder of its
    own, removed after, so that only process 0 writes ``run_dir``."""
    import tempfile

    scratch = Path(tempfile.mkdtemp(prefix="specloco-process-"))
    try:
        result = run(scratch / "run")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return dataclasses.replace(result, run_dir=run_dir, checkpoint=None, steps=steps)


def _with_digest(result: TrainResult) -> TrainResult:
    if distributed.process_count() == 1 or result.checkpoint is None:
        return result
    # From the policy file (flax msgpack): restoring the orbax checkpoint would wait for the other processes.
    params = read_policy_file(policy_path(result.run_dir))[1]
    return dataclasses.replace(result, params_digest=distributed.params_digest(params))


def resume(run_dir: str | Path, *, num_timesteps: int | None = None, out: str | Path | None = None, reward=None,
           env_factory: Callable | None = None, progress: bool = True,
           time_budget: float | None = None) -> TrainResult:
    """Continue a run from its last checkpoint, with the env-step counter intact.

    Args:
      run_dir: the run to continue.
      num_timesteps: new total budget (default: the stored one); must exceed the steps already done.
      out: write the continued run here instead (a copy of ``run_dir`` is made first).
      reward, env_factory, progress: as for :func:`train`.
      time_budget: a new wall-clock budget for this segment, s (default: the stored one).

    Raises:
      RunDirError: not a run, no checkpoint, or the budget is already reached.
      RunLockedError: another process writes the run (or ``out``).
    """
    run_dir = Path(run_dir)
    if out is not None and Path(out).resolve() == run_dir.resolve():
        out = None
    with run_lock(run_dir if out is None else out):  # one writer per run directory
        return _resume_here(run_dir, num_timesteps=num_timesteps, out=out, reward=reward, env_factory=env_factory,
                            progress=progress, time_budget=time_budget)


def _resume_here(run_dir: Path, *, num_timesteps: int | None, out: str | Path | None, reward,
                 env_factory: Callable | None, progress: bool, time_budget: float | None) -> TrainResult:
    """:func:`resume`'s work in this process, which holds the lock of the run it writes."""
    cfg = read_run_config(run_dir)
    cfg = cfg.replace(setting=normalize_setting(cfg.setting))  # parsed once, a plain "ga"/"mg" from here on
    state = read_run_state(run_dir)
    if num_timesteps is not None:
        cfg = cfg.replace(num_timesteps=int(num_timesteps))
    if time_budget is not None:
        cfg = cfg.replace(time_budget=float(time_budget))
    if out is None and scan_checkpoints(run_dir) == ([], []):
        return _restart(run_dir, cfg, reward=reward, env_factory=env_factory, progress=progress)
    ckpt = latest_checkpoint(run_dir)
    if ckpt.step >= cfg.num_timesteps:
        if num_timesteps is None and state.get("status") != "complete":
            return _finish(run_dir, state)
        raise RunDirError(f"{run_dir} already reached {ckpt.step} env steps of its {cfg.num_timesteps}-step budget; "
                          f"pass a larger --steps to continue")
    if out is not None:
        out = Path(out)
        if any(p.name != LOCK_FILE for p in out.iterdir()):  # out exists: its lock is held
            raise RunDirError(f"--out {out} is not empty; give a new folder (the run is copied there) or the run itself")
        shutil.copytree(run_dir, out, dirs_exist_ok=True, ignore=shutil.ignore_patterns(LOCK_FILE))
        run_dir = out
    if reward is None and env_factory is None:
        reward = build_reward(cfg)
    ckpt, params = load_latest_intact(run_dir)  # a damaged newest checkpoint: the one before, said on stderr
    write_config(run_dir, {**read_config(run_dir), "train": to_dict(cfg)})
    state["num_timesteps"] = cfg.num_timesteps
    state["steps"] = ckpt.step
    compat.install()
    state["compat"] = compat.active()
    segment = len(state.get("segments", []))
    state.setdefault("segments", [])
    bundle = env_factory(cfg, ckpt.step) if env_factory is not None else make_env(cfg, ckpt.step, reward=reward)
    return _run_segment(cfg, run_dir, bundle, offset=ckpt.step, segment=segment, restore=params, state=state,
                        progress=progress)


def _restart(run_dir: Path, cfg: TrainConfig, *, reward, env_factory: Callable | None, progress: bool) -> TrainResult:
    """A run stopped (killed) before its first checkpoint was complete: nothing of its training is
    kept, so it starts again from step 0 with its stored config; its bookkeeping files go first."""
    print(f"{run_dir}: no checkpoint was completed before the run stopped; training it again from step 0 "
          "with its stored config", file=sys.stderr)
    for name in (RUN_FILE, CONFIG_FILE, METRICS_FILE):
        (run_dir / name).unlink(missing_ok=True)
    shutil.rmtree(run_dir / TB_DIR, ignore_errors=True)
    policy_path(run_dir).unlink(missing_ok=True)
    return _train_here(cfg, run_dir, reward=reward, env_factory=env_factory, progress=progress)


def _finish(run_dir: Path, state: dict[str, Any]) -> TrainResult:
    """A run stopped (killed) after its last checkpoint but before it recorded the end: that checkpoint
    is the end of the run; mark it final, write its policy file and the run's state as complete."""
    ckpt, params = load_latest_intact(run_dir)
    print(f"{run_dir}: its last checkpoint (step {ckpt.step}) completes the budget; recording the run as complete",
          file=sys.stderr)
    _mark_checkpoint(run_dir, ckpt.path, params, "final")
    if state.get("segments"):
        state["segments"][-1].update(end_step=ckpt.step, status="complete")
    state.update(status="complete", steps=ckpt.step, last_checkpoint=str(ckpt.path.relative_to(run_dir)))
    write_json(run_dir / RUN_FILE, state)
    return TrainResult(run_dir=run_dir, steps=ckpt.step, status="complete", metrics={}, checkpoint=ckpt.path,
                       wall_s=0.0)


__all__ = ["TrainError", "TrainConfigError", "TrainResult", "num_evals_for", "realised_steps", "resume", "run_ppo", "train"]
