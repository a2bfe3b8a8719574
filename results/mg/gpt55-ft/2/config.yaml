train:
  reward: stl:paper-gpt55-mg-fitted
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
  ref: stl:paper-gpt55-mg-fitted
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
  - spec: bounded_roll
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.05227099172770977
    params:
      theta_roll_max:
        walking_trot: 0.16805753111839294
        trot: 0.09782446920871735
        bound: 0.031202681362628937
  - spec: bounded_pitch
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.027689307928085327
    params:
      theta_pitch_max:
        walking_trot: 0.08397644013166428
        trot: 0.06389036774635315
        bound: 0.13819070160388947
  - spec: bounded_base_height
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.003774121403694153
    params:
      h_base_max:
        walking_trot: 0.28424142450094225
        trot: 0.25864747166633606
        bound: 0.27423903346061707
      h_base_min:
        walking_trot: 0.2573942244052887
        trot: 0.23774297535419464
        bound: 0.24803891777992249
  - spec: bounded_joint_torque
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.9165630340576172
    params:
      tau_joint_max:
        walking_trot: 14.125513076782227
        trot: 18.0
        bound: 18.0
  - spec: bounded_slip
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
  - spec: bounded_smoothness
    group: safety
    modes:
    - walking_trot
    - trot
    - bound
    scale: 2.781585931777954
    params:
      smoothness_max:
        walking_trot: 2.6843080520629883
        trot: 8.787480354309082
        bound: 15.107821464538574
  - spec: bounded_velocity_tracking_error
    group: tracking
    modes:
    - walking_trot
    - trot
    - bound
    scale: 0.06387334316968918
    params:
      e_vel_max:
        walking_trot: 0.17103509604930878
        trot: 0.2782132625579834
        bound: 0.24715358018875122
  - spec: minimum_support_for_walk
    group: safety
    modes:
    - walking_trot
    scale: 2.0
    params:
      c_walk_min: 2.0
  - spec: limited_flight_for_walk
    group: safety
    modes:
    - walking_trot
    scale: 0.10000000149011612
    params:
      p_flight_walk_max: 0.0
  - spec: high_three_or_more_contact_fraction
    group: pattern
    modes:
    - walking_trot
    scale: 0.3499999940395355
    params:
      p_3plus_walk_min: 0.5
  - spec: walk_duty_factor_range
    group: pattern
    modes:
    - walking_trot
    scale: 0.1625000238418579
    params:
      df_walk_max: 0.875
      df_walk_min: 0.675000011920929
  - spec: walk_swing_clearance
    group: pattern
    modes:
    - walking_trot
    scale: 9.926967322826385e-05
    params:
      clearance_walk_min: 0.0
  - spec: limited_flight_for_trot
    group: safety
    modes:
    - trot
    scale: 0.10000000149011612
    params:
      p_flight_trot_max: 0.0
  - spec: high_diagonal_two_contact_fraction
    group: pattern
    modes:
    - trot
    scale: 0.6000000238418579
    params:
      p_diag2_trot_min: 0.550000011920929
  - spec: high_two_contact_fraction
    group: pattern
    modes:
    - trot
    scale: 0.3999999761581421
    params:
      p_2contact_trot_min: 0.6000000238418579
  - spec: low_diagonal_pair_sync_error
    group: pattern
    modes:
    - trot
    scale: 0.625
    params:
      e_diag_sync_trot_max: 0.2750000059604645
  - spec: trot_duty_factor_range
    group: pattern
    modes:
    - trot
    scale: 0.1875
    params:
      df_trot_max: 0.612500011920929
      df_trot_min: 0.5249999761581421
  - spec: trot_swing_clearance
    group: pattern
    modes:
    - trot
    scale: 9.926967322826385e-05
    params:
      clearance_trot_min: 0.0
  - spec: bounded_bound_pitch
    group: safety
    modes:
    - bound
    scale: 0.08729941956698895
    params:
      theta_pitch_bound_max: 0.13819070160388947
  - spec: bounded_bound_base_height
    group: safety
    modes:
    - bound
    scale: 0.009197406470775604
    params:
      h_base_bound_max: 0.27423903346061707
      h_base_bound_min: 0.24803891777992249
  - spec: front_pair_synchronization
    group: pattern
    modes:
    - bound
    scale: 0.850000012665987
    params:
      e_front_sync_bound_max: 0.05000000074505806
  - spec: hind_pair_synchronization
    group: pattern
    modes:
    - bound
    scale: 0.8500000238418579
    params:
      e_hind_sync_bound_max: 0.0
  - spec: front_hind_phase_offset
    group: pattern
    modes:
    - bound
    scale: 0.15000000596046448
    params:
      phi_bound_max: 0.6000000238418579
      phi_bound_min: 0.10000000149011612
  - spec: front_pair_contact_fraction
    group: pattern
    modes:
    - bound
    scale: 0.20000000298023224
    params:
      p_front_pair_bound_min: 0.20000000298023224
  - spec: hind_pair_contact_fraction
    group: pattern
    modes:
    - bound
    scale: 0.20000000298023224
    params:
      p_hind_pair_bound_min: 0.20000000298023224
  - spec: bound_flight_fraction
    group: pattern
    modes:
    - bound
    scale: 0.05000000074505806
    params:
      p_flight_bound_min: 0.0
  - spec: bound_duty_factor_range
    group: pattern
    modes:
    - bound
    scale: 0.13750004768371582
    params:
      df_bound_max: 0.675000011920929
      df_bound_min: 0.5249999761581421
  - spec: bound_swing_clearance
    group: pattern
    modes:
    - bound
    scale: 9.926967322826385e-05
    params:
      clearance_bound_min: 0.0
  name: stl:paper-gpt55-mg-fitted
  metrics:
  - stl/bounded_roll
  - stl/bounded_pitch
  - stl/bounded_base_height
  - stl/bounded_joint_torque
  - stl/bounded_slip
  - stl/bounded_smoothness
  - stl/bounded_velocity_tracking_error
  - stl/minimum_support_for_walk
  - stl/limited_flight_for_walk
  - stl/high_three_or_more_contact_fraction
  - stl/walk_duty_factor_range
  - stl/walk_swing_clearance
  - stl/limited_flight_for_trot
  - stl/high_diagonal_two_contact_fraction
  - stl/high_two_contact_fraction
  - stl/low_diagonal_pair_sync_error
  - stl/trot_duty_factor_range
  - stl/trot_swing_clearance
  - stl/bounded_bound_pitch
  - stl/bounded_bound_base_height
  - stl/front_pair_synchronization
  - stl/hind_pair_synchronization
  - stl/front_hind_phase_offset
  - stl/front_pair_contact_fraction
  - stl/hind_pair_contact_fraction
  - stl/bound_flight_fraction
  - stl/bound_duty_factor_range
  - stl/bound_swing_clearance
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
