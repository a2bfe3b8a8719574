train:
  reward: heuristic
  reward_overrides: {}
  setting: ga
  preset: smoke
  num_timesteps: 20000
  num_envs: 32
  episode_length: 200
  unroll_length: 10
  batch_size: 32
  num_minibatches: 4
  num_updates_per_batch: 2
  discounting: 0.955
  learning_rate: 0.0003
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
  seed: 0
  horizon: null
  signal_window: fixed
  curriculum_stage_steps: null
  domain_randomization: true
  env_overrides: {}
  model_path: null
  max_devices_per_host: null
  init: null
  value_warmup_steps: 0
  freeze_normalizer: false
  init_action_std: null
distill:
  expert: scripted
  setting: ga
  preset: smoke
  vx_max: 2.1
  domain_randomization: true
  dagger:
    iterations: 8
    envs: 128
    steps_per_iter: 500
    beta: 1.0
    beta_decay: 0.5
    beta_min: 0.5
    updates_per_iter: 6000
    minibatch: 2048
    learning_rate: 0.001
    action_std: 0.2
    eval_steps: 200
    episode_length: 1000
    seed: 0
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
    vx_max: 2.1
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
  ref: distill:scripted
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
