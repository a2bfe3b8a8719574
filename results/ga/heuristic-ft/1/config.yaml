train:
  reward: heuristic
  reward_overrides: {}
  setting: ga
  preset: smoke
  num_timesteps: 100000
  num_envs: 128
  episode_length: 200
  unroll_length: 10
  batch_size: 128
  num_minibatches: 4
  num_updates_per_batch: 2
  discounting: 0.955
  learning_rate: 3.0e-05
  entropy_cost: 0.004
  normalize_observations: true
  reward_scaling: 1.0
  clipping_epsilon: 0.3
  gae_lambda: 0.95
  max_grad_norm: null
  policy_hidden_layer_sizes:
  - 128
  - 128
  - 128
  - 128
  value_hidden_layer_sizes:
  - 128
  - 128
  - 128
  eval_every: 10000
  time_budget: null
  num_eval_envs: 16
  deterministic_eval: false
  run_evals: true
  log_training_metrics: false
  seed: 1
  horizon: null
  signal_window: fixed
  curriculum_stage_steps: 12500
  domain_randomization: true
  env_overrides:
    curriculum.enabled: false
  model_path: null
  max_devices_per_host: null
  init: src/specloco/experts/distilled/ga
  value_warmup_steps: 0
  freeze_normalizer: true
  init_action_std: 0.1
env:
  setting: gait_agnostic
  ctrl_dt: 0.02
  sim_dt: 0.004
  action_scale: 0.3
  history: 15
  window: 20
  sensors: false
  physics: mjx
  physics_threads: 0
  command:
    vx_max: 1.9
    vy_max: 0.2
    wz_max: 0.2
    resample_steps: 500
    regime_probs:
    - 0.25
    - 0.35
    - 0.4
    regime_edges:
    - 0.0
    - 0.7
    - 1.7
    bound_straight: true
    fixed: null
    clear_windows_on_resample: true
  gait:
    thresholds:
    - 0.7
    - 1.7
    hysteresis: 0.0
  curriculum:
    enabled: false
    vx_max_stages:
    - 0.5
    - 0.75
    - 1.0
    - 1.2
    - 1.4
    - 1.6
    - 1.8
    - 1.9
    steps_per_stage: 6104
    start_level: 0
  noise:
    obs: 0.05
  push:
    enabled: false
    interval: 10
    kick_vel: 0.05
  dr:
    enabled: true
    friction:
    - 0.6
    - 1.4
    kp_delta:
    - -5.0
    - 5.0
  termination:
    min_height: 0.18
    min_height_bound: null
reward:
  ref: heuristic
  config:
    tracking_lin_vel: 1.5
    tracking_ang_vel: 0.8
    lin_vel_z: -2.0
    ang_vel_xy: -0.05
    orientation: -5.0
    torques: -0.0002
    action_rate: -0.01
    stand_still: -0.5
    termination: -1.0
    feet_air_time: 0.2
    foot_slip: -0.1
    tracking_sigma: 0.25
    air_time_target: 0.1
    slip_height: 0.03
    clip_max: 10000.0
  name: heuristic
  metrics:
  - reward/tracking_lin_vel
  - reward/tracking_ang_vel
  - reward/lin_vel_z
  - reward/ang_vel_xy
  - reward/orientation
  - reward/torques
  - reward/action_rate
  - reward/stand_still
  - reward/termination
  - reward/feet_air_time
  - reward/foot_slip
versions:
  specloco: 0.1.0
  jax: 0.10.2
  jaxlib: 0.10.2
  brax: 0.14.2
  mujoco: 4.1.0
  mujoco-mjx: 4.1.0
  flax: 0.12.8
  optax: 0.2.9
  orbax-checkpoint: 0.12.13
