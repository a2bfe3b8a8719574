train:
  reward: stl:paper-qwen36-mg-fitted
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
  ref: stl:paper-qwen36-mg-fitted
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
  - spec: roll_bound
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
  - spec: pitch_bound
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
  - spec: base_height_bound
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.003774121403694153
    params:
      base_height_max:
        walking_trot: 0.28424142450094225
        trot: 0.25864747166633606
        bound: 0.27423903346061707
      base_height_min:
        walking_trot: 0.2573942244052887
        trot: 0.23774297535419464
        bound: 0.24803891777992249
  - spec: slip_bound
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.7858904600143433
    params:
      slip_max:
        walking_trot: 2.478148937225342
        trot: 2.7678629279136633
        bound: 2.630268049240112
  - spec: swing_clearance_bound
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 9.926967322826385e-05
    params:
      swing_clearance_min:
        walking_trot: 0.0
        trot: 0.0
        bound: 0.0
  - spec: velocity_tracking_error_bound
    group: tracking
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.06387334316968918
    params:
      vel_err_max:
        walking_trot: 0.17103509604930878
        trot: 0.2782132625579834
        bound: 0.24715358018875122
  - spec: three_plus_contact_fraction
    group: pattern
    modes:
    - walking_trot
    scale: 0.3499999940395355
    params:
      p_3plus_min: 0.5
  - spec: no_flight_phase
    group: pattern
    modes:
    - walking_trot
    scale: 0.10000000149011612
    params:
      p_flight_max: 0.0
  - spec: duty_factor_high
    group: pattern
    modes:
    - walking_trot
    scale: 0.1625000238418579
    params:
      duty_factor_min_walk: 0.675000011920929
  - spec: diagonal_pair_support
    group: pattern
    modes:
    - trot
    scale: 0.6000000238418579
    params:
      p_diag2_min: 0.550000011920929
  - spec: two_contact_dominance
    group: pattern
    modes:
    - trot
    scale: 0.3999999761581421
    params:
      p_2contact_min: 0.6000000238418579
  - spec: diagonal_sync_error_low
    group: pattern
    modes:
    - trot
    scale: 0.625
    params:
      diag_sync_err_max: 0.2750000059604645
  - spec: low_flight_time
    group: pattern
    modes:
    - trot
    scale: 0.10000000149011612
    params:
      p_flight_trot_max: 0.0
  - spec: pitch_stability_during_flight
    group: safety
    modes:
    - bound
    scale: 0.08729941956698895
    params:
      pitch_max_bound: 0.13819070160388947
  - spec: front_hind_pair_support
    group: pattern
    modes:
    - bound
    scale: 0.6000000238418579
    params:
      p_pair_support_min: 0.550000011920929
  - spec: significant_flight_phase
    group: pattern
    modes:
    - bound
    scale: 0.05000000074505806
    params:
      p_flight_min_bound: 0.0
  - spec: front_hind_phase_offset
    group: pattern
    modes:
    - bound
    scale: 0.15000000596046448
    params:
      phase_offset_max: 0.6000000238418579
      phase_offset_min: 0.10000000149011612
  - spec: low_diagonal_support
    group: pattern
    modes:
    - bound
    scale: 0.699999988079071
    params:
      p_diag2_bound_max: 0.0
  name: stl:paper-qwen36-mg-fitted
  metrics:
  - stl/roll_bound
  - stl/pitch_bound
  - stl/base_height_bound
  - stl/slip_bound
  - stl/swing_clearance_bound
  - stl/velocity_tracking_error_bound
  - stl/three_plus_contact_fraction
  - stl/no_flight_phase
  - stl/duty_factor_high
  - stl/diagonal_pair_support
  - stl/two_contact_dominance
  - stl/diagonal_sync_error_low
  - stl/low_flight_time
  - stl/pitch_stability_during_flight
  - stl/front_hind_pair_support
  - stl/significant_flight_phase
  - stl/front_hind_phase_offset
  - stl/low_diagonal_support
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
