train:
  reward: stl:human-mg-fitted
  reward_overrides: {}
  setting: mg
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
  seed: 2
  horizon: null
  signal_window: fixed
  curriculum_stage_steps: 33334
  domain_randomization: true
  env_overrides:
    curriculum.enabled: false
  model_path: null
  max_devices_per_host: null
  init: src/specloco/experts/distilled/mg
  value_warmup_steps: 0
  freeze_normalizer: true
  init_action_std: 0.1
env:
  setting: gait_aware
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
    - 0.7
    - 1.7
    - 1.9
    steps_per_stage: 16276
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
  ref: stl:human-mg-fitted
  config:
    horizon: null
    spec_semantics: exact
    group_semantics: softmin:5
    weights:
      safety: 1.0
      tracking: 1.0
      pattern: 1.0
    alphas:
      safety: 1.0
      tracking: 10.0
      pattern: 1.0
    step_scale: 0.02
    termination_penalty: 1.6
    reward_clip:
    - -100.0
    - 1000.0
    max_window: 256
    spec_scale: fitted
  horizon: 10
  specs:
  - spec: torque_limit
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 4.365179061889648
    params:
      tau_max: 18.0
  - spec: roll_limit
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.05227099172770977
    params:
      roll_max:
        walking_trot: 0.16805753111839294
        trot: 0.09782446920871735
        bound: 0.031202681362628937
  - spec: pitch_limit
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.027689307928085327
    params:
      pitch_max:
        walking_trot: 0.08397644013166428
        trot: 0.06389036774635315
        bound: 0.13819070160388947
  - spec: com_height_min
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.006283298134803772
    params:
      z_min:
        walking_trot: 0.2523273929953575
        trot: 0.2354348599910736
        bound: 0.24380317330360413
  - spec: support_contacts
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 1.0
    params:
      n_min:
        walking_trot: 2.0
        trot: 1.0
        bound: 0.0
  - spec: vx_tracking
    group: tracking
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.03139424882829189
    params:
      eps_vx:
        walking_trot: 0.05885328724980354
        trot: 0.13391146063804626
        bound: 0.059811174869537354
  - spec: vy_tracking
    group: tracking
    modes:
    - walking_trot
    - trot
    - bound
    scale: 1.0023205876350403
    params:
      eps_vy:
        walking_trot: 1.6575407981872559
        trot: 2.558793306350708
        bound: 0.6751794219017029
  - spec: walk_duty
    group: pattern
    modes:
    - walking_trot
    scale: 0.1625000238418579
    params:
      duty_walk_min: 0.675000011920929
      duty_walk_max: 0.875
  - spec: walk_support
    group: pattern
    modes:
    - walking_trot
    scale: 0.3499999940395355
    params:
      p3plus_walk_min: 0.5
  - spec: walk_no_flight
    group: pattern
    modes:
    - walking_trot
    scale: 0.10000000149011612
    params:
      flight_walk_max: 0.0
  - spec: trot_diag_support
    group: pattern
    modes:
    - trot
    scale: 0.6000000238418579
    params:
      diag2_trot_min: 0.550000011920929
  - spec: trot_diag_sync
    group: pattern
    modes:
    - trot
    scale: 0.625
    params:
      diag_sync_trot_max: 0.2750000059604645
  - spec: trot_duty
    group: pattern
    modes:
    - trot
    scale: 0.1875
    params:
      duty_trot_min: 0.5249999761581421
      duty_trot_max: 0.612500011920929
  - spec: bound_front_sync
    group: pattern
    modes:
    - bound
    scale: 0.850000012665987
    params:
      front_sync_bound_max: 0.05000000074505806
  - spec: bound_hind_sync
    group: pattern
    modes:
    - bound
    scale: 0.8500000238418579
    params:
      hind_sync_bound_max: 0.0
  - spec: bound_alternation
    group: pattern
    modes:
    - bound
    scale: 0.20000000298023224
    params:
      front_pair_bound_min: 0.20000000298023224
      hind_pair_bound_min: 0.20000000298023224
  - spec: bound_flight
    group: pattern
    modes:
    - bound
    scale: 0.05000000074505806
    params:
      flight_bound_min: 0.0
  name: stl:human-mg-fitted
  metrics:
  - stl/torque_limit
  - stl/roll_limit
  - stl/pitch_limit
  - stl/com_height_min
  - stl/support_contacts
  - stl/vx_tracking
  - stl/vy_tracking
  - stl/walk_duty
  - stl/walk_support
  - stl/walk_no_flight
  - stl/trot_diag_support
  - stl/trot_diag_sync
  - stl/trot_duty
  - stl/bound_front_sync
  - stl/bound_hind_sync
  - stl/bound_alternation
  - stl/bound_flight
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
