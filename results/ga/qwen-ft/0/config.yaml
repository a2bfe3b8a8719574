train:
  reward: stl:paper-qwen36-ga-fitted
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
  seed: 0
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
  ref: stl:paper-qwen36-ga-fitted
  config:
    horizon: null
    spec_semantics: exact
    group_semantics: softmin:5
    weights:
      safety: 1.0
      tracking: 2.0
      pattern: 1.0
    alphas:
      safety: 1.0
      tracking: 1.0
      pattern: 1.0
    step_scale: 0.02
    termination_penalty: 2.133
    reward_clip:
    - -100.0
    - 1000.0
    max_window: 256
    spec_scale: fitted
  horizon: 10
  specs:
  - spec: vel_track_x
    group: tracking
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.09253446012735367
    params:
      eps_vx: 0.23029553890228271
  - spec: vel_track_y
    group: tracking
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.04554136097431183
    params:
      eps_vy: 0.20802225172519684
  - spec: vel_track_yaw
    group: tracking
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.17148733139038086
    params:
      eps_vyaw: 0.3781064525246617
  - spec: safe_height
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.010392799973487854
    params:
      h_min: 0.2392735779285431
  - spec: safe_orientation
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.06398406252264977
    params:
      ori_max: 0.12810484319925305
  - spec: low_slip
    group: pattern
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.8335321545600891
    params:
      slip_max: 2.585012674331665
  - spec: smooth_action
    group: pattern
    modes:
    - walking_trot
    - trot
    - bound
    scale: 12.331338882446289
    params:
      rate_max: 15.04691219329834
  - spec: contact_fl
    group: pattern
    modes:
    - walking_trot
    - trot
    - bound
    scale: 28.02342987060547
    params:
      f_th: 0.0
  - spec: contact_fr
    group: pattern
    modes:
    - walking_trot
    - trot
    - bound
    scale: 28.682565689086914
    params:
      f_th: 0.0
  - spec: contact_rl
    group: pattern
    modes:
    - walking_trot
    - trot
    - bound
    scale: 25.211538314819336
    params:
      f_th: 0.0
  - spec: contact_rr
    group: pattern
    modes:
    - walking_trot
    - trot
    - bound
    scale: 25.19352912902832
    params:
      f_th: 0.0
  name: stl:paper-qwen36-ga-fitted
  metrics:
  - stl/vel_track_x
  - stl/vel_track_y
  - stl/vel_track_yaw
  - stl/safe_height
  - stl/safe_orientation
  - stl/low_slip
  - stl/smooth_action
  - stl/contact_fl
  - stl/contact_fr
  - stl/contact_rl
  - stl/contact_rr
  - stl_group/safety
  - stl_group/tracking
  - stl_group/pattern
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
