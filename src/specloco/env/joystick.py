"""The Barkour vB joystick environment in MJX, trainable with ``brax.training.agents.ppo.train``.

``BarkourJoystick`` implements Brax's ``Env`` interface directly on ``mujoco.mjx`` (``env.sys`` is the
``mjx.Model``), so Brax's training wrappers work unchanged: ``DomainRandomizationVmapWrapper`` swaps
``env.sys`` (see :func:`specloco.env.randomize.randomization_fn`), ``EpisodeWrapper`` adds the time limit and
``AutoResetWrapper`` swaps in the first state on ``done``.

One control step (``ctrl_dt`` = 0.02 s, 5 physics substeps of 0.004 s):

* **action** (12,) in [-1, 1] -> joint targets ``home + 0.3 · action`` clipped to the env's joint
  window (per leg [-0.7, -1.0, 0.05] .. [0.52, 2.1, 2.1] rad), tracked by the kp 35 position servos.
* **observation** per frame: yaw rate × 0.25 (1), gravity in the body frame (3), command × (2, 2, 0.25)
  (3), joint angles − home (12), the action just applied (12) and, gait-aware only, the gait-mode
  one-hot (3); clipped to ±100 plus uniform noise ±``noise.obs``; the newest frame first, 15 frames
  stacked (510 values gait-aware, 465 gait-agnostic).
* **termination**: torso upside down (body z axis pointing below the horizon), any joint outside the
  joint window, torso height < ``termination.min_height`` (0.18 m), or a non-finite state. Non-finite
  observations, signals and rewards are replaced by 0, so NaN never reaches the learner.
* **commands**: vy, wz ~ U[-0.2, 0.2]; vx from the regimes walking-trot [0, 0.7], trot (0.7, 1.7] and
  bound (1.7, vmax] with probabilities (0.25, 0.35, 0.40) renormalised over the regimes reachable
  under the current vmax; bound commands are straight (vy = wz = 0). Resampled at every episode start
  and every ``command.resample_steps`` steps (500 = 10 s). A mid-episode resample also restarts the
  signal window and the reward state exactly as an episode start does
  (``command.clear_windows_on_resample``, on by default), so window statistics and temporal rewards
  judge the new command only; the step counter, observation history and last action carry on.
* **curriculum**: ``vmax = curriculum.vx_max_stages[level]`` with ``level = start_level +
  total_steps // steps_per_stage``, where ``total_steps`` counts this env's steps since ``reset`` and
  survives auto-resets. Per-env steps are ``num_timesteps / num_envs`` of a PPO run, so a trainer sets
  ``steps_per_stage = stage_budget / num_envs``. Disabled: ``vmax = command.vx_max``. Gait-agnostic:
  8 stages 0.5 -> 1.9 m/s. Gait-aware: one stage per regime, easier gaits first, with the stage vmax at
  the regime edges (0.7, 1.7, 1.9 m/s: walking-trot only, + trot, + bound); the regime stratification
  above is what keeps each stage inside its regimes.

State bookkeeping under ``AutoResetWrapper`` (which keeps ``info`` and swaps only
``pipeline_state``/``obs``): ``info["needs_reset"]`` is set on ``done``; the next ``step`` then starts a
fresh episode (new command, zeroed step counter, cleared signal window, observation history and
reward state) before stepping the physics. The same code path builds the first episode in ``reset``.

``state.info`` keys: ``rng``, ``command`` (3,), ``gait_mode`` () int32, ``command_fixed`` () float32,
``step`` () int32 (transitions in this episode), ``total_steps`` () int32, ``curriculum_level`` ()
int32, ``last_act`` (12,), ``window`` (:class:`~specloco.env.signals.SignalWindow`),
``reward_state``, ``signals`` (dict name -> array), ``needs_reset`` () float32.

The config lives in :mod:`specloco.env.config` (:func:`default_config` per setting), domain
randomisation in :mod:`specloco.env.randomize`, the reward interface the env calls in
:mod:`specloco.env.reward`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from specloco.versions import import_mjx_quietly, require_supported

require_supported()  # before MJX and Brax load: a mismatched set fails deep inside mjx.put_model
import_mjx_quietly()

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from brax.envs.base import Env, State
from mujoco import mjx

from specloco.env import EnvError, gaits
from specloco.env import physics_c
from specloco.env import rollout as engine
from specloco.env import signals as sig
from specloco.env.config import EnvConfig, default_config, validate_config
from specloco.env.reward import RewardSource, ZeroReward, check_reward_source
from specloco.env.termination import terminated
from specloco.robot import constants as C
from specloco.robot.model import foot_site_ids, home_key_id, load_model


# ------------------------------------------------------------------------------------------------
# the env


class BarkourJoystick(Env):
    """Barkour vB joystick env (Brax ``Env`` on MJX; unbatched reset/step, vmapped by Brax).

    Args:
      config: an :class:`~specloco.env.config.EnvConfig` (default: ``default_config("gait_aware")``).
      reward: the reward source the env calls each step (:mod:`specloco.env.reward`); None: no reward
        term (:class:`~specloco.env.reward.ZeroReward`, reward 0 and no metrics). Trainers pass theirs,
        e.g. :class:`~specloco.rewards.heuristic.HeuristicReward`.
      model_path: MJCF to load instead of the bundled model (see :func:`specloco.robot.load_model`).

    With ``config.physics == "mujoco_c"`` the physics substeps run in MuJoCo C
    (:mod:`specloco.env.physics_c`) and ``pipeline_state`` is a :class:`~specloco.env.physics_c.CData`
    (the ``mjx.Data`` fields the env reads); ``env.sys`` stays the ``mjx.Model`` (domain randomisation
    swaps it as before; the backend reads its randomised fields).

    Raises:
      PhysicsBackendError: ``mujoco_c`` on a JAX backend other than the CPU, or with several devices.
    """

    def __init__(self, config: EnvConfig | None = None, reward: RewardSource | None = None,
                 model_path: str | None = None):
        self.config = config if config is not None else default_config("gait_aware")
        validate_config(self.config)
        reward = ZeroReward() if reward is None else reward
        check_reward_source(reward)
        self.reward = reward
        cfg = self.config
        m = load_model(model_path)
        m.opt.timestep = cfg.sim_dt
        if not cfg.sensors:
            m.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_SENSOR
        self.mj_model = m
        self.sys = mjx.put_model(m)
        self._n_substeps = int(round(cfg.ctrl_dt / cfg.sim_dt))
        self._c = None  # the mujoco_c backend's pool (None: MJX)
        if cfg.physics == "mujoco_c":
            physics_c.check_platform()
            self._c = physics_c.CPhysics(m, physics_c.CPhysicsConfig(n_substeps=self._n_substeps,
                                                                     threads=cfg.physics_threads))
        self._home_qpos = np.asarray(m.key_qpos[home_key_id(m)], np.float32)
        self._home_joints = self._home_qpos[7:].copy()
        self._lower = C.ENV_JOINT_LOWER.astype(np.float32)
        self._upper = C.ENV_JOINT_UPPER.astype(np.float32)
        self._torso = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
        self._foot_sites = foot_site_ids(m)
        self._foot_bodies = np.asarray(m.site_bodyid[self._foot_sites], np.int32)
        self._frame_size = 31 + (3 if cfg.gait_aware else 0)
        self._stages = np.asarray(cfg.curriculum.vx_max_stages, np.float32)

    # --- Brax Env interface ---

    @property
    def observation_size(self) -> int:
        return self._frame_size * self.config.history

    @property
    def action_size(self) -> int:
        return self.mj_model.nu

    @property
    def backend(self) -> str:
        return "mjx"

    @property
    def dt(self) -> float:
        return self.config.ctrl_dt

    @property
    def frame_size(self) -> int:
        """Observation values per history frame (34 gait-aware, 31 gait-agnostic)."""
        return self._frame_size

    def reset(self, rng: jax.Array) -> State:
        rng, key = jax.random.split(rng)
        qpos = jnp.asarray(self._home_qpos)
        if self._c is not None:
            data = physics_c.init_data(self._c, self.sys, qpos, jnp.zeros(self.sys.nv, jnp.float32), qpos[7:])
        else:
            data = mjx.make_data(self.sys).replace(qpos=qpos, qvel=jnp.zeros(self.sys.nv), ctrl=qpos[7:])
            data = mjx.forward(self.sys, data)
        level = jnp.asarray(self.config.curriculum.start_level, jnp.int32)
        persistent = {
            "rng": rng,
            "total_steps": jnp.zeros((), jnp.int32),
            "curriculum_level": level,
            "command_fixed": jnp.asarray(0.0 if self.config.command.fixed is None else 1.0, jnp.float32),
            "command": (jnp.asarray(self.config.command.fixed, jnp.float32) if self.config.command.fixed is not None
                        else jnp.zeros(3, jnp.float32)),
            "gait_mode": jnp.zeros((), jnp.int32),
        }
        info, obs = self._episode_start(data, key, persistent)
        metrics = {n: jnp.zeros((), jnp.float32) for n in self.reward.metric_names}
        zero = jnp.zeros((), jnp.float32)
        return State(pipeline_state=data, obs=obs, reward=zero, done=zero, metrics=metrics, info=info)

    def step(self, state: State, action: jax.Array) -> State:
        cfg = self.config
        info = dict(state.info)
        rng, k_start, k_cmd, k_push, k_noise = jax.random.split(info["rng"], 5)
        info["rng"] = rng

        # A new episode starts here when the previous step ended one (AutoResetWrapper has already put
        # the first pipeline state back; we rebuild the episode's info and observation history).
        first = info["needs_reset"] > 0.5
        if "steps" in info:  # under Brax's EpisodeWrapper a time-limit reset zeroes its step counter
            first = first | ((info["steps"] == 0) & (info["step"] > 0))
        fresh_info, fresh_obs = self._episode_start(state.pipeline_state, k_start, info, with_signals=False)
        for k in _EPISODE_KEYS:
            info[k] = _where_tree(first, fresh_info[k], info[k])
        obs_hist = jnp.where(first, fresh_obs, state.obs)

        # Curriculum level and periodic command resampling.
        info["total_steps"] = info["total_steps"] + 1
        info["curriculum_level"] = self._level(info["total_steps"])
        step = info["step"] + 1
        resample = (jnp.mod(step, cfg.command.resample_steps) == 0) & (info["command_fixed"] < 0.5)
        new_cmd = self._sample_command(k_cmd, info["curriculum_level"])
        info["command"] = jnp.where(resample, new_cmd, info["command"])
        info["gait_mode"] = jnp.where(resample, self._mode(info["command"], info["gait_mode"]), info["gait_mode"])
        if cfg.command.clear_windows_on_resample:
            # fresh_info's window and reward state are those of an episode starting at this state; they
            # come from its contacts and signals, not from the command sampled with them.
            for k in _RESAMPLE_KEYS:
                info[k] = _where_tree(resample, fresh_info[k], info[k])
        info["step"] = step

        # Physics.
        action = jnp.clip(action, -1.0, 1.0)
        targets = jnp.clip(self._home_joints + cfg.action_scale * action, self._lower, self._upper)
        data = state.pipeline_state
        if cfg.push.enabled:
            data = self._push(data, k_push, step)
        data = self._physics(data, targets)

        # Signals, termination, observation, reward.
        signals, window = self.step_signals(data, info["command"], action, info["last_act"], info["window"])
        done = self._terminated(data, info["gait_mode"])
        obs = self._observe(data, info["command"], info["gait_mode"], action, obs_hist, k_noise)

        rinfo = self._reward_info(info, done, action, first)
        reward_state, reward, metrics = self.reward(info["reward_state"], signals, rinfo)
        reward = jnp.nan_to_num(jnp.asarray(reward, jnp.float32), nan=0.0, posinf=0.0, neginf=0.0)
        # keep keys that wrappers added (Brax's EvalWrapper stores "reward" in metrics)
        metrics = {**state.metrics, **{k: jnp.nan_to_num(jnp.asarray(metrics[k], jnp.float32))
                                       for k in self.reward.metric_names}}

        info["window"] = window
        info["last_act"] = action
        info["signals"] = signals
        info["reward_state"] = reward_state
        info["needs_reset"] = done
        return state.replace(pipeline_state=data, obs=obs, reward=reward, done=done, metrics=metrics, info=info)

    # --- helpers other modules may use ---

    def with_command(self, state: State, command: jax.Array) -> State:
        """Fix this env's command (no resampling, also across auto-resets) and refresh the newest obs frame.

        Args:
          state: an unbatched state (``jax.vmap`` it for batches).
          command: (3,) (vx, vy, wz).
        """
        info = dict(state.info)
        cmd = jnp.asarray(command, jnp.float32).reshape(3)
        info["command"] = cmd
        info["command_fixed"] = jnp.ones((), jnp.float32)
        info["gait_mode"] = self._mode(cmd, None)
        info["signals"] = dict(info["signals"])
        for i, n in enumerate(("vx_cmd", "vy_cmd", "wz_cmd")):
            info["signals"][n] = cmd[i]
        frame = state.obs[: self._frame_size]
        frame = frame.at[4:7].set(cmd * jnp.array([2.0, 2.0, 0.25]))
        if self.config.gait_aware:
            frame = frame.at[31:34].set(gaits.one_hot(info["gait_mode"]))
        obs = state.obs.at[: self._frame_size].set(frame)
        return state.replace(obs=obs, info=info)

    def step_signals(self, data: mjx.Data, command: jax.Array, action: jax.Array, last_action: jax.Array,
                     window: sig.SignalWindow) -> tuple[dict[str, jax.Array], sig.SignalWindow]:
        """Every registry signal of one control step, as ``step`` computes them (non-finite values -> 0).

        Args:
          data: the MJX state after the step's physics (unbatched).
          command: (3,). action, last_action: (12,) normalised actions of this and the previous step.
          window: the signal window before this step.

        Returns:
          (signals: dict name -> array, the window with this step's contacts pushed).
        """
        inputs, window = sig.inputs_from_data(
            data, torso_body=self._torso, foot_sites=self._foot_sites, foot_bodies=self._foot_bodies,
            command=command, action=action, last_action=last_action, window=window)
        return _finite_tree(sig.compute_signals(inputs)), window

    def physics_step(self, data: mjx.Data, targets: jax.Array) -> mjx.Data:
        """Advance one control step (all substeps) holding joint targets (12,) (no clipping).

        ``data``: an ``mjx.Data``, or under ``physics: mujoco_c`` a :class:`~specloco.env.physics_c.CData`
        (what ``reset`` puts in ``pipeline_state``)."""
        return self._physics(data, targets)

    def action_to_targets(self, action: jax.Array) -> jax.Array:
        """(12,) normalised action -> joint targets (rad), as ``step`` applies them."""
        return jnp.clip(self._home_joints + self.config.action_scale * jnp.clip(action, -1, 1), self._lower, self._upper)

    def targets_to_action(self, targets: jax.Array) -> jax.Array:
        """(12,) joint targets (rad) -> the normalised action that produces them (clipped to [-1, 1])."""
        return jnp.clip((targets - self._home_joints) / self.config.action_scale, -1.0, 1.0)

    # --- internals ---

    def _physics(self, data: mjx.Data, targets: jax.Array) -> mjx.Data:
        if self._c is not None:  # MuJoCo C on the host (data is a physics_c.CData)
            return physics_c.physics_step(self._c, self.sys, data, targets)
        data = data.replace(ctrl=targets)

        def body(d, _):
            return mjx.step(self.sys, d), None

        return jax.lax.scan(body, data, None, length=self._n_substeps)[0]

    def _level(self, total_steps: jax.Array) -> jax.Array:
        cu = self.config.curriculum
        lvl = cu.start_level + total_steps // cu.steps_per_stage
        return jnp.minimum(lvl, len(cu.vx_max_stages) - 1).astype(jnp.int32)

    def _vmax(self, level: jax.Array) -> jax.Array:
        if not self.config.curriculum.enabled:
            return jnp.asarray(self.config.command.vx_max, jnp.float32)
        return jnp.asarray(self._stages)[level]

    def _sample_command(self, key: jax.Array, level: jax.Array) -> jax.Array:
        c = self.config.command
        k_reg, k_vx, k_vy, k_wz = jax.random.split(key, 4)
        vmax = self._vmax(level)
        edges = jnp.asarray(c.regime_edges, jnp.float32)
        lo = edges
        hi = jnp.minimum(jnp.concatenate([edges[1:], vmax[None]]), vmax)
        reachable = lo < vmax
        reachable = reachable.at[0].set(True)
        p = jnp.asarray(c.regime_probs, jnp.float32) * reachable
        p = p / jnp.sum(p)
        regime = jax.random.choice(k_reg, 3, p=p)
        vx = jax.random.uniform(k_vx, (), minval=lo[regime], maxval=jnp.maximum(hi[regime], lo[regime]))
        vy = jax.random.uniform(k_vy, (), minval=-c.vy_max, maxval=c.vy_max)
        wz = jax.random.uniform(k_wz, (), minval=-c.wz_max, maxval=c.wz_max)
        if c.bound_straight:
            straight = regime == gaits.BOUND
            vy = jnp.where(straight, 0.0, vy)
            wz = jnp.where(straight, 0.0, wz)
        return jnp.stack([vx, vy, wz]).astype(jnp.float32)

    def _mode(self, command: jax.Array, prev: jax.Array | None) -> jax.Array:
        g = self.config.gait
        return gaits.gait_mode(command[0], prev, g.thresholds, g.hysteresis)

    def _episode_start(self, data: mjx.Data, key: jax.Array, info: dict[str, Any],
                       with_signals: bool = True) -> tuple[dict[str, Any], jax.Array]:
        """Per-episode info and observation history for an episode starting at ``data``.

        ``step`` passes ``with_signals=False``: it overwrites the signals anyway, and under ``vmap`` the
        fresh episode is built at every step (then selected), so skipping them saves a whole signal pass.
        """
        fixed = info["command_fixed"] > 0.5
        cmd = jnp.where(fixed, info["command"], self._sample_command(key, info["curriculum_level"]))
        mode = self._mode(cmd, info["gait_mode"])
        zeros12 = jnp.zeros(12, jnp.float32)
        window = sig.SignalWindow.empty(self.config.window)
        if with_signals:
            signals, window = self.step_signals(data, cmd, zeros12, zeros12, window)
        else:
            window = window.push(sig.foot_contact(data.site_xpos[self._foot_sites]), sig.body_linear_velocity(data)[0])
            signals = info["signals"]
        new = dict(info)
        new.update(
            command=cmd, gait_mode=mode, step=jnp.zeros((), jnp.int32), last_act=zeros12, window=window,
            signals=signals, reward_state=self.reward.init(signals), needs_reset=jnp.zeros((), jnp.float32),
        )
        hist = jnp.zeros(self.observation_size, jnp.float32)
        obs = self._observe(data, cmd, mode, zeros12, hist, None)
        return new, obs

    def _observe(self, data, command, mode, action, hist, key) -> jax.Array:
        rot = sig.quat_to_mat(data.qpos[3:7])
        gravity = rot.T @ jnp.array([0.0, 0.0, -1.0])
        parts = [
            data.qvel[5:6] * 0.25,
            gravity,
            command * jnp.array([2.0, 2.0, 0.25]),
            data.qpos[7:19] - self._home_joints,
            action,
        ]
        if self.config.gait_aware:
            parts.append(gaits.one_hot(mode))
        frame = jnp.clip(jnp.concatenate(parts), -100.0, 100.0)
        if key is not None and self.config.noise.obs > 0:
            n = self.config.noise.obs
            frame = frame + jax.random.uniform(key, frame.shape, minval=-n, maxval=n)
        frame = jnp.nan_to_num(frame, nan=0.0, posinf=0.0, neginf=0.0).astype(jnp.float32)
        return jnp.concatenate([frame, hist[: -self._frame_size]]) if self.config.history > 1 else frame

    def _terminated(self, data: mjx.Data, mode: jax.Array) -> jax.Array:
        up_z = sig.quat_to_mat(data.qpos[3:7])[2, 2]
        return terminated(data.qpos, data.qvel, up_z, mode, self.config.termination).astype(jnp.float32)

    def _push(self, data: mjx.Data, key: jax.Array, step: jax.Array) -> mjx.Data:
        p = self.config.push
        theta = jax.random.uniform(key, (), maxval=2 * jnp.pi)
        kick = p.kick_vel * jnp.array([jnp.cos(theta), jnp.sin(theta)])
        kick = kick * (jnp.mod(step, p.interval) == 0)
        return data.replace(qvel=data.qvel.at[:2].add(kick))

    def _reward_info(self, info, done, action, first) -> dict[str, Any]:
        return {
            "command": info["command"], "gait_mode": info["gait_mode"], "step": info["step"], "done": done,
            "first": first.astype(jnp.float32), "action": action, "last_action": info["last_act"],
            "dt": self.config.ctrl_dt, "setting": self.config.setting,
        }


_EPISODE_KEYS = ("command", "gait_mode", "step", "last_act", "window", "reward_state", "needs_reset")
_RESAMPLE_KEYS = ("window", "reward_state")  # what a mid-episode command resample restarts


def _where_tree(pred: jax.Array, a, b):
    """``a`` where the scalar ``pred`` holds, else ``b``, leaf by leaf (same-structure pytrees)."""
    return jax.tree_util.tree_map(lambda x, y: jnp.where(pred, x, y), a, b)


def _finite_tree(tree):
    return jax.tree_util.tree_map(lambda x: jnp.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0), tree)


# ------------------------------------------------------------------------------------------------
# rollouts (no auto-reset: an env that terminates keeps its terminal state and is marked dead)


@dataclass(frozen=True)
class RolloutResult:
    """Arrays of a batched rollout (numpy, on the host).

    Attributes:
      signals: dict name -> (K, N, *shape) per-step signals.
      qpos: (K, N, 19). done: (K, N) termination flag of each step. alive: (K, N) True for steps
      before (and including) the first termination. command: (K, N, 3). gait_mode: (K, N).
      reward: (K, N).
    """

    signals: dict[str, np.ndarray]
    qpos: np.ndarray
    done: np.ndarray
    alive: np.ndarray
    command: np.ndarray
    gait_mode: np.ndarray
    reward: np.ndarray

    def summary(self) -> dict[str, Any]:
        """Survival rate, mean base height, mean vx and contact-pattern shares over alive steps."""
        a = self.alive
        contacts = np.stack([self.signals[n] for n in ("contact_fl", "contact_fr", "contact_hl", "contact_hr")], -1)
        return {
            "envs": int(a.shape[0]),
            "steps": int(a.shape[1]),
            "survival_rate": float(np.mean(~np.any(self.done.astype(bool), axis=1))),
            "mean_base_height": float(self.signals["base_height"][a].mean()),
            "min_base_height": float(self.signals["base_height"][a].min()),
            "mean_vx": float(self.signals["vx"][a].mean()),
            "mean_vx_cmd": float(self.signals["vx_cmd"][a].mean()),
            "contact_pattern_share": gaits.pattern_shares(contacts, a),
        }


def rollout(
    env: BarkourJoystick,
    policy: str | Callable[[jax.Array, jax.Array], jax.Array] = "zero",
    num_envs: int = 16,
    steps: int = 500,
    seed: int = 0,
    dr: bool = True,
    command: tuple[float, float, float] | None = None,
) -> RolloutResult:
    """Run ``num_envs`` envs for ``steps`` control steps in one jitted scan.

    Args:
      env: the env.
      policy: "zero", "random" (uniform actions in [-1, 1]) or ``fn(obs (K, obs_size), key) -> (K, 12)``.
      num_envs: K. steps: N. seed: PRNG seed.
      dr: apply :func:`~specloco.env.randomize.randomization_fn` (with ``env.config.dr``) per env.
      command: fix (vx, vy, wz) for all envs (default: the env's sampling).

    Returns:
      A :class:`RolloutResult`.
    """
    if num_envs < 1 or steps < 1:
        raise EnvError(f"rollout needs num_envs >= 1 and steps >= 1, got {num_envs} and {steps}")
    if isinstance(policy, str):
        if policy not in ("zero", "random"):
            raise EnvError(f"unknown policy {policy!r}; use 'zero', 'random' or a callable")
        actor = engine.zero_actor(env.action_size) if policy == "zero" else engine.random_actor(env.action_size)
    else:
        actor = engine.observation_actor(policy)
    key = jax.random.PRNGKey(seed)
    k_dr, k_reset, k_run = jax.random.split(key, 3)
    # freeze=False: an env that terminates is stepped on from its terminal state (``alive`` marks the
    # steps up to its first termination), as this rollout has always done.
    runner = engine.make_runner(env, actor, num_envs, steps, dr=dr, freeze=False, record=engine.record_fields(
        ("signals", "qpos", "env_done", "command", "gait_mode", "reward")))
    cmds = None if command is None else jnp.broadcast_to(jnp.asarray(command, jnp.float32), (num_envs, 3))
    carry = runner.init(None, jax.random.split(k_reset, num_envs), cmds,
                        jax.random.split(k_dr, num_envs) if dr else None)
    _, out = engine.run(runner, carry, steps, step_keys=lambda c: jax.random.split(k_run, steps))
    rec = out.record
    t = lambda x: np.swapaxes(np.asarray(x), 0, 1)  # (N, K, ...) -> (K, N, ...)
    return RolloutResult(
        signals={k: t(v) for k, v in rec["signals"].items()}, qpos=t(rec["qpos"]), done=t(rec["env_done"]),
        alive=t(out.alive), command=t(rec["command"]), gait_mode=t(rec["gait_mode"]), reward=t(rec["reward"]),
    )
