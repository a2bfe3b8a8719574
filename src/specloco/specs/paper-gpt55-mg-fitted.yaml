specloco_spec_set: 1
name: paper-gpt55-mg-fitted
setting: mg
description: 'Imported from gpt55_multi_gait.json: 28 specs, 3 predicates not mapped (see the import report).


  Fitted and filtered from scripted-expert data (50 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: llm-import
  source_file: gpt55_multi_gait.json
  source_sha256: f0032d353f4e17941e9cc9c1e0cc055fd92cde9c1aa552e05319f59d858cbf53
  import_counts:
    mapped: 25
    approximate: 3
    unmapped: 3
    duplicate: 45
  unmapped:
  - 'walk_energy_efficiency: signal ''Energy_efficiency'': no registry signal measures energy efficiency
    (cost of transport needs distance and mass); `power` is the motors'' mechanical power, not an efficiency
    (closest registry signal: power)'
  - 'trot_energy_efficiency: signal ''Energy_efficiency'': no registry signal measures energy efficiency
    (cost of transport needs distance and mass); `power` is the motors'' mechanical power, not an efficiency
    (closest registry signal: power)'
  - 'bound_energy_efficiency: signal ''Energy_efficiency'': no registry signal measures energy efficiency
    (cost of transport needs distance and mass); `power` is the motors'' mechanical power, not an efficiency
    (closest registry signal: power)'
  llm_warnings:
  - All thresholds and horizons are symbolic as requested and must be fitted from expert data before use.
  - The formulas use only the allowed STL grammar forms, primarily globally enforced conjunctions over
    finite symbolic horizons.
  - Signals such as Duty_factor, P_flight, P_diag2, and synchronization errors are assumed to be computed
    over the same finite evaluation window or a compatible symbolic subwindow.
  - For dense PPO reward shaping, robustness values for integer or event-like contact signals may need
    differentiable smoothing, such as contact probabilities or filtered contact indicators.
  - The allowed grammar does not include nested until, explicit leg-indexed sequencing, or disjunction,
    so the templates describe gait families through aggregate contact statistics and synchronization errors
    rather than exact footfall automata.
  - The allowed grammar does not include explicit sequencing of individual leg contacts, so this walk-like
    template uses aggregate contact-count and duty-factor statistics rather than a full footfall order
    specification.
  - If Contact_count is integer-valued, smooth robustness may require a differentiable surrogate or smoothing
    of contact probabilities.
  - Use H_walk_total = max(H_safety, H_track, H_walk_safe, H_walk), with H_walk chosen to cover at least
    one symbolic walking gait cycle T_walk_cycle and preferably multiple cycles, e.g. H_walk >= k_walk_cycles
    * T_walk_cycle where k_walk_cycles is symbolic.
  - Fit theta_roll_max, theta_pitch_max, h_base_min, h_base_max, tau_joint_max, slip_max, and smoothness_max
    from safe expert trajectory quantiles with margins.
  - Fit e_vel_max from the distribution of expert command-tracking errors at the target walking speed
    regime.
  - Fit c_walk_min, p_flight_walk_max, and p_3plus_walk_min from contact-count statistics of successful
    walking demonstrations.
  - Fit df_walk_min and df_walk_max from empirical stance fractions over expert walking cycles.
  - Fit clearance_walk_min from the lower quantile of successful swing-foot clearance values.
  - Fit energy_walk_max from expert cost-of-transport or normalized effort statistics.
  - The template does not explicitly enforce alternation between the two diagonal pairs because the allowed
    grammar and signals provide only aggregate pair synchronization and contact fractions.
  - P_diag2 and P_2contact may be correlated; if reward shaping becomes redundant, one of these predicates
    can be removed during ablation.
  - Use H_trot_total = max(H_safety, H_track, H_trot_safe, H_trot), with H_trot chosen to cover at least
    one symbolic trot cycle T_trot_cycle and preferably multiple cycles, e.g. H_trot >= k_trot_cycles
    * T_trot_cycle where k_trot_cycles is symbolic.
  - Fit p_diag2_trot_min and p_2contact_trot_min from the fraction of expert windows exhibiting diagonal
    two-foot support.
  - Fit e_diag_sync_trot_max from diagonal-pair contact timing or phase synchronization errors in successful
    trot demonstrations.
  - Fit df_trot_min and df_trot_max from expert trot stance fractions.
  - Fit p_flight_trot_max according to whether the expert data contains grounded trots or running trots
    with short aerial phases.
  - Fit clearance_trot_min and energy_trot_max from successful expert swing-clearance and effort distributions.
  - Fit shared safety and tracking parameters separately per speed regime if expert data shows speed-dependent
    safe envelopes.
  - Requiring P_flight >= p_flight_bound_min assumes the desired bound includes an aerial phase; if expert
    trajectories show grounded bounding, this predicate should be relaxed or removed.
  - The shared pitch and base-height safety predicates may conflict with bound-specific envelopes unless
    fitted consistently; the effective constraint is the intersection of shared and mode-specific bounds.
  - Use H_bound_total = max(H_safety, H_track, H_bound_safe, H_bound), with H_bound chosen to cover at
    least one symbolic bound cycle T_bound_cycle and preferably multiple cycles, e.g. H_bound >= k_bound_cycles
    * T_bound_cycle where k_bound_cycles is symbolic.
  - Fit e_front_sync_bound_max and e_hind_sync_bound_max from within-pair timing errors in successful
    bounding demonstrations.
  - Fit phi_bound_min and phi_bound_max from the empirical front-hind phase offset distribution.
  - Fit p_front_pair_bound_min, p_hind_pair_bound_min, and p_flight_bound_min from contact-mode occupancy
    fractions in expert bounding windows.
  - Fit df_bound_min and df_bound_max from stance fractions of front and hind pairs over expert bound
    cycles.
  - Fit theta_pitch_bound_max, h_base_bound_min, and h_base_bound_max from bound-specific body-pitch and
    base-height envelopes, since bounding may require larger sagittal and vertical excursions than walking
    or trotting.
  - Fit clearance_bound_min and energy_bound_max from expert swing-clearance and effort statistics at
    the bound speed regime.
  model: gpt-5.5 (gpt-5.5-2026-04-23)
  origin: 'the paper''s published GPT-5.5 outputs (M-Atasever/llm-stl-locomotion), recorded byte for byte
    as gpt55_multi_gait.json; regenerate with: specloco llm import gpt55_multi_gait.json --setting mg
    --name paper-gpt55-mg --out paper-gpt55-mg.yaml'
  importer: specloco 0.1.0 (specloco llm import)
  fit:
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    expert:
      id: scripted
      params_file: scripted_params.json
      params_sha256: 658c6f7dc7004b23910c1f7d3557d80143954d762439fdf450cd1bdfb8d15e6a
      gait: from |vx_cmd| (0.7 / 1.7 m/s)
    regimes:
      walking_trot: 50
      trot: 50
      bound: 50
    signal_window: 20
    upper_q: 0.95
    lower_q: 0.05
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
  filter:
    rule: median >= 0
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    horizon: 10
    warmup: 50
    kept:
    - bounded_roll
    - bounded_pitch
    - bounded_base_height
    - bounded_joint_torque
    - bounded_slip
    - bounded_smoothness
    - bounded_velocity_tracking_error
    - minimum_support_for_walk
    - limited_flight_for_walk
    - high_three_or_more_contact_fraction
    - walk_duty_factor_range
    - walk_swing_clearance
    - limited_flight_for_trot
    - high_diagonal_two_contact_fraction
    - high_two_contact_fraction
    - low_diagonal_pair_sync_error
    - trot_duty_factor_range
    - trot_swing_clearance
    - bounded_bound_pitch
    - bounded_bound_base_height
    - front_pair_synchronization
    - hind_pair_synchronization
    - front_hind_phase_offset
    - front_pair_contact_fraction
    - hind_pair_contact_fraction
    - bound_flight_fraction
    - bound_duty_factor_range
    - bound_swing_clearance
    dropped: []
    date: '2026-12-16T15:53:08+00:00'
specs:
- name: bounded_roll
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= theta_roll_max)
  description: 'Limits excessive lateral body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[0]:
    Roll <= theta_roll_max]'
  params:
    theta_roll_max:
      value: 0.14106681048870082
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: abs(roll)
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 0.14106681048870082
          trot: 0.07691849768161774
          bound: 0.020527105778455724
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.10724535584449768
    q05: -0.010567888617515564
    satisfaction: 0.9379259259259259
    samples: 67500
    regimes:
      walking_trot:
        median: 0.08639286458492279
        q05: -0.027132004499435425
        satisfaction: 0.8148
        samples: 22500
      trot:
        median: 0.08368393033742905
        q05: 0.042789265513420105
        satisfaction: 0.9989777777777777
        samples: 22500
      bound:
        median: 0.1319943219423294
        q05: 0.11063338071107864
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: bounded_pitch
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= theta_pitch_max)
  description: 'Limits excessive sagittal body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[1]:
    Pitch <= theta_pitch_max]'
  params:
    theta_pitch_max:
      value: 0.12154009491205216
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: abs(pitch)
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 0.07100162282586098
          trot: 0.04617609623819589
          bound: 0.12154009491205216
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0691857561469078
    q05: -0.005486540496349335
    satisfaction: 0.8932296296296296
    samples: 67500
    regimes:
      walking_trot:
        median: 0.08012876659631729
        q05: 0.03754424303770065
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.09306821972131729
        q05: 0.057541437447071075
        satisfaction: 0.9988888888888889
        samples: 22500
      bound:
        median: 0.003643784672021866
        q05: -0.01715267449617386
        satisfaction: 0.6808
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: bounded_base_height
  group: safety
  mode: null
  formula: G[0,H](h_base_min <= base_height <= h_base_max)
  description: 'Maintains the base within a feasible height range and discourages collapse or excessive
    hopping. [imported from shared_specifications.safety_specification.predicates[2]: h_base_min <= Base_height
    <= h_base_max]'
  params:
    h_base_max:
      value: 0.2815021201968193
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: base_height
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 0.2815021201968193
          trot: 0.2556515172123909
          bound: 0.2698481693863869
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
    h_base_min:
      value: 0.24008456543087958
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: base_height
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 0.2590263783931732
          trot: 0.24008456543087958
          bound: 0.2512738943099976
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.009774908423423767
    q05: -0.0021197497844696045
    satisfaction: 0.8824
    samples: 67500
    regimes:
      walking_trot:
        median: 0.012247353792190552
        q05: -0.0027392685413360593
        satisfaction: 0.8627555555555556
        samples: 22500
      trot:
        median: 0.003837868571281433
        q05: -0.002396702766418457
        satisfaction: 0.8113777777777778
        samples: 22500
      bound:
        median: 0.011631876230239868
        q05: 0.004372537136077881
        satisfaction: 0.9730666666666666
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: bounded_joint_torque
  group: safety
  mode: null
  formula: G[0,H](max_abs_torque <= tau_joint_max)
  description: 'Discourages actuator saturation and unsafe high-effort motions. [imported from shared_specifications.safety_specification.predicates[3]:
    Joint_torque <= tau_joint_max]'
  params:
    tau_joint_max:
      value: 18.0
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: max_abs_torque
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 13.671698760986327
          trot: 18.0
          bound: 18.0
        combine: loosest of the per-regime quantiles
        at_data_extreme: true
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 4.9772491455078125
        q05: 3.8744678497314453
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - at_extreme
- name: bounded_slip
  group: safety
  mode: null
  formula: G[0,H](foot_slip <= slip_max)
  description: 'Reduces foot sliding during stance and improves physical plausibility. [imported from
    shared_specifications.safety_specification.predicates[4]: Slip <= slip_max]'
  params:
    slip_max:
      value: 1.7363783299922944
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: foot_slip
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 1.0182986676692962
          trot: 1.6355684161186206
          bound: 1.7363783299922944
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.33689355850219727
    q05: -0.9122189283370972
    satisfaction: 0.7079111111111112
    samples: 67500
    regimes:
      walking_trot:
        median: 0.7255390882492065
        q05: -0.7410732507705688
        satisfaction: 0.8491111111111111
        samples: 22500
      trot:
        median: 0.3648841381072998
        q05: -1.0308774709701538
        satisfaction: 0.6865333333333333
        samples: 22500
      bound:
        median: 0.10116899013519287
        q05: -0.9078367948532104
        satisfaction: 0.5880888888888889
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: bounded_smoothness
  group: safety
  mode: null
  active_modes:
  - walking_trot
  - trot
  formula: G[0,H](action_rate <= smoothness_max)
  description: 'Discourages abrupt actions or state changes that may destabilize locomotion. [imported
    from shared_specifications.safety_specification.predicates[5]: Smoothness <= smoothness_max]'
  params:
    smoothness_max:
      value: 14.887809371948242
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: action_rate
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 1.410875034332275
          trot: 5.20516083240509
          bound: 14.887809371948242
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in walking_trot, trot; inactive in bound (bound: median -0.03271 < 0, 45 % satisfied)'
    rule: median >= 0
    median: 10.301324844360352
    q05: -0.15978431701660156
    satisfaction: 0.8169037037037037
    samples: 67500
    regimes:
      walking_trot:
        median: 13.67682933807373
        q05: 12.203493118286133
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 10.294142246246338
        q05: 6.11274528503418
        satisfaction: 1.0
        samples: 22500
      bound:
        median: -0.03270721435546875
        q05: -0.2201213836669922
        satisfaction: 0.4507111111111111
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: bounded_velocity_tracking_error
  group: tracking
  mode: null
  formula: G[0,H](vel_error_norm <= e_vel_max)
  description: 'Encourages the robot to follow commanded forward, lateral, and/or yaw velocity commands.
    [imported from shared_specifications.tracking_specification.predicates[0]: Velocity_tracking_error
    <= e_vel_max]'
  params:
    e_vel_max:
      value: 0.6930179774761199
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: vel_error_norm
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 0.15348109900951384
          trot: 0.2543255537748336
          bound: 0.6930179774761199
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.5471331477165222
    q05: 0.29800981730222703
    satisfaction: 0.9739407407407408
    samples: 67500
    regimes:
      walking_trot:
        median: 0.6113575100898743
        q05: 0.5210025310516357
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.5194311738014221
        q05: 0.38181158900260925
        satisfaction: 0.9968444444444444
        samples: 22500
      bound:
        median: 0.5272905230522156
        q05: -0.1936178207397461
        satisfaction: 0.9249777777777778
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: minimum_support_for_walk
  group: safety
  mode: walking_trot
  formula: G[0,H](contact_count >= c_walk_min)
  description: 'Walk-like gaits typically maintain multiple contacts and avoid extended aerial phases.
    [imported from gait_templates[0].mode_specific_safety.predicates[0]: Contact_count >= c_walk_min]'
  params:
    c_walk_min:
      value: 2.0
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: contact_count
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: true
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 1.0
    samples: 22500
    regimes:
      walking_trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - degenerate
    - at_extreme
- name: limited_flight_for_walk
  group: safety
  mode: walking_trot
  formula: G[0,H](p_flight <= p_flight_walk_max)
  description: 'Discourages flight phases in a walking regime. [imported from gait_templates[0].mode_specific_safety.predicates[1]:
    P_flight <= p_flight_walk_max]'
  params:
    p_flight_walk_max:
      value: 0.0
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: p_flight
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: true
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 1.0
    samples: 22500
    regimes:
      walking_trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - degenerate
    - at_extreme
- name: high_three_or_more_contact_fraction
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_3plus >= p_3plus_walk_min)
  description: 'Walk-like locomotion is characterized by frequent three-or-more-foot support. [imported
    from gait_templates[0].gait_specification.predicates[0]: P_3plus >= p_3plus_walk_min]'
  params:
    p_3plus_walk_min:
      value: 0.5
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: p_3plus
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.050000011920928955
    q05: 0.0
    satisfaction: 0.9888888888888889
    samples: 22500
    regimes:
      walking_trot:
        median: 0.050000011920928955
        q05: 0.0
        satisfaction: 0.9888888888888889
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: walk_duty_factor_range
  group: pattern
  mode: walking_trot
  formula: G[0,H](df_walk_min <= duty_factor <= df_walk_max)
  description: 'Constrains stance duration to a walking-like duty factor range. [imported from gait_templates[0].gait_specification.predicates[1]:
    df_walk_min <= Duty_factor <= df_walk_max]'
  params:
    df_walk_max:
      value: 0.8500000238418579
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
    df_walk_min:
      value: 0.6875
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.0
    q05: -0.02499997615814209
    satisfaction: 0.6218666666666667
    samples: 22500
    regimes:
      walking_trot:
        median: 0.0
        q05: -0.02499997615814209
        satisfaction: 0.6218666666666667
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: walk_swing_clearance
  group: pattern
  mode: walking_trot
  formula: G[0,H](swing_clearance >= clearance_walk_min)
  description: 'Ensures feet clear the ground during swing. [imported from gait_templates[0].gait_specification.predicates[2]:
    Swing_clearance >= clearance_walk_min]'
  params:
    clearance_walk_min:
      value: 0.0
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: true
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 1.0
    samples: 22500
    regimes:
      walking_trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - degenerate
    - at_extreme
- name: limited_flight_for_trot
  group: safety
  mode: trot
  formula: G[0,H](p_flight <= p_flight_trot_max)
  description: 'Allows fitting to either grounded or mildly aerial trots while preventing excessive flight
    if undesired. [imported from gait_templates[1].mode_specific_safety.predicates[0]: P_flight <= p_flight_trot_max]'
  params:
    p_flight_trot_max:
      value: 0.0
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: p_flight
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: true
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 1.0
    samples: 22500
    regimes:
      trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - degenerate
    - at_extreme
- name: high_diagonal_two_contact_fraction
  group: pattern
  mode: trot
  formula: G[0,H](p_diag2 >= p_diag2_trot_min)
  description: 'Trot-like gaits are characterized by diagonal-pair support. [imported from gait_templates[1].gait_specification.predicates[0]:
    P_diag2 >= p_diag2_trot_min]'
  params:
    p_diag2_trot_min:
      value: 0.6000000238418579
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: p_diag2
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.04999995231628418
    q05: -0.050000011920928955
    satisfaction: 0.9408888888888889
    samples: 22500
    regimes:
      trot:
        median: 0.04999995231628418
        q05: -0.050000011920928955
        satisfaction: 0.9408888888888889
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: high_two_contact_fraction
  group: pattern
  mode: trot
  formula: G[0,H](p_2contact >= p_2contact_trot_min)
  description: 'Encourages two-foot support typical of trotting. [imported from gait_templates[1].gait_specification.predicates[1]:
    P_2contact >= p_2contact_trot_min]'
  params:
    p_2contact_trot_min:
      value: 0.6499999761581421
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: p_2contact
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.050000011920928955
    q05: -0.04999995231628418
    satisfaction: 0.8608888888888889
    samples: 22500
    regimes:
      trot:
        median: 0.050000011920928955
        q05: -0.04999995231628418
        satisfaction: 0.8608888888888889
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: low_diagonal_pair_sync_error
  group: pattern
  mode: trot
  formula: G[0,H](diag_sync_error <= e_diag_sync_trot_max)
  description: 'Encourages synchronization within diagonal leg pairs. [imported from gait_templates[1].gait_specification.predicates[2]:
    Diagonal_pair_sync_error <= e_diag_sync_trot_max]'
  params:
    e_diag_sync_trot_max:
      value: 0.22499999403953552
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: diag_sync_error
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.04999999701976776
    q05: -0.050000011920928955
    satisfaction: 0.8485333333333334
    samples: 22500
    regimes:
      trot:
        median: 0.04999999701976776
        q05: -0.050000011920928955
        satisfaction: 0.8485333333333334
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: trot_duty_factor_range
  group: pattern
  mode: trot
  formula: G[0,H](df_trot_min <= duty_factor <= df_trot_max)
  description: 'Constrains stance duration to a trot-like range. [imported from gait_templates[1].gait_specification.predicates[3]:
    df_trot_min <= Duty_factor <= df_trot_max]'
  params:
    df_trot_max:
      value: 0.6000000238418579
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
    df_trot_min:
      value: 0.5375000238418579
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0125 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.012499988079071045
    q05: -0.02499997615814209
    satisfaction: 0.8368888888888889
    samples: 22500
    regimes:
      trot:
        median: 0.012499988079071045
        q05: -0.02499997615814209
        satisfaction: 0.8368888888888889
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: trot_swing_clearance
  group: pattern
  mode: trot
  formula: G[0,H](swing_clearance >= clearance_trot_min)
  description: 'Ensures adequate foot clearance during swing. [imported from gait_templates[1].gait_specification.predicates[4]:
    Swing_clearance >= clearance_trot_min]'
  params:
    clearance_trot_min:
      value: 0.00235770083963871
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0007773 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.0007772631943225861
    q05: -0.00235770083963871
    satisfaction: 0.5707555555555556
    samples: 22500
    regimes:
      trot:
        median: 0.0007772631943225861
        q05: -0.00235770083963871
        satisfaction: 0.5707555555555556
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: bounded_bound_pitch
  group: safety
  mode: bound
  formula: G[0,H](abs(pitch) <= theta_pitch_bound_max)
  description: 'Bounding can induce larger sagittal oscillations, so a mode-specific pitch envelope may
    be useful. [imported from gait_templates[2].mode_specific_safety.predicates[0]: Pitch <= theta_pitch_bound_max]'
  params:
    theta_pitch_bound_max:
      value: 0.12154009491205216
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: abs(pitch)
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.003644 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.003643784672021866
    q05: -0.01715267449617386
    satisfaction: 0.6808
    samples: 22500
    regimes:
      bound:
        median: 0.003643784672021866
        q05: -0.01715267449617386
        satisfaction: 0.6808
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: bounded_bound_base_height
  group: safety
  mode: bound
  formula: G[0,H](h_base_bound_min <= base_height <= h_base_bound_max)
  description: 'Allows a bound-specific vertical motion envelope while preventing collapse or excessive
    launch height. [imported from gait_templates[2].mode_specific_safety.predicates[1]: h_base_bound_min
    <= Base_height <= h_base_bound_max]'
  params:
    h_base_bound_max:
      value: 0.2698481693863869
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: base_height
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
    h_base_bound_min:
      value: 0.2512738943099976
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: base_height
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0001978 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.00019782781600952148
    q05: -0.00723913311958313
    satisfaction: 0.5436888888888889
    samples: 22500
    regimes:
      bound:
        median: 0.00019782781600952148
        q05: -0.00723913311958313
        satisfaction: 0.5436888888888889
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: front_pair_synchronization
  group: pattern
  mode: bound
  formula: G[0,H](front_sync_error <= e_front_sync_bound_max)
  description: 'Bound-like gaits require the two front legs to move approximately together. [imported
    from gait_templates[2].gait_specification.predicates[0]: Front_pair_sync_error <= e_front_sync_bound_max]'
  params:
    e_front_sync_bound_max:
      value: 0.05000000074505806
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: front_sync_error
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.05000000074505806
    q05: 0.0
    satisfaction: 0.9859111111111111
    samples: 22500
    regimes:
      bound:
        median: 0.05000000074505806
        q05: 0.0
        satisfaction: 0.9859111111111111
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: hind_pair_synchronization
  group: pattern
  mode: bound
  formula: G[0,H](hind_sync_error <= e_hind_sync_bound_max)
  description: 'Bound-like gaits require the two hind legs to move approximately together. [imported from
    gait_templates[2].gait_specification.predicates[1]: Hind_pair_sync_error <= e_hind_sync_bound_max]'
  params:
    e_hind_sync_bound_max:
      value: 0.0
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: hind_sync_error
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9856888888888888
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9856888888888888
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - degenerate
- name: front_hind_phase_offset
  group: pattern
  mode: bound
  formula: G[0,H](phi_bound_min <= front_hind_phase <= phi_bound_max)
  description: 'Encourages alternating front-pair and hind-pair contacts with a bound-like phase relationship.
    [imported from gait_templates[2].gait_specification.predicates[2]: phi_bound_min <= Front_hind_phase_error
    <= phi_bound_max]'
  params:
    phi_bound_max:
      value: 0.20000000298023224
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: front_hind_phase
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
    phi_bound_min:
      value: 0.15000000596046448
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: front_hind_phase
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: -0.40000003576278687
    satisfaction: 0.8792
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: -0.40000003576278687
        satisfaction: 0.8792
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - degenerate
- name: front_pair_contact_fraction
  group: pattern
  mode: bound
  formula: G[0,H](p_front_pair >= p_front_pair_bound_min)
  description: 'Ensures the front-pair support phase appears sufficiently often. [imported from gait_templates[2].gait_specification.predicates[3]:
    P_front_pair >= p_front_pair_bound_min]'
  params:
    p_front_pair_bound_min:
      value: 0.20000000298023224
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: p_front_pair
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9822666666666666
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9822666666666666
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: hind_pair_contact_fraction
  group: pattern
  mode: bound
  formula: G[0,H](p_hind_pair >= p_hind_pair_bound_min)
  description: 'Ensures the hind-pair support phase appears sufficiently often. [imported from gait_templates[2].gait_specification.predicates[4]:
    P_hind_pair >= p_hind_pair_bound_min]'
  params:
    p_hind_pair_bound_min:
      value: 0.20000000298023224
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: p_hind_pair
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.978
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.978
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: bound_flight_fraction
  group: pattern
  mode: bound
  formula: G[0,H](p_flight >= p_flight_bound_min)
  description: 'Many bound-like gaits include aerial phases; this predicate encourages such behavior when
    present in expert data. [imported from gait_templates[2].gait_specification.predicates[5]: P_flight
    >= p_flight_bound_min]'
  params:
    p_flight_bound_min:
      value: 0.0
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: p_flight
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: true
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.05000000074505806
    q05: 0.0
    satisfaction: 1.0
    samples: 22500
    regimes:
      bound:
        median: 0.05000000074505806
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - at_extreme
- name: bound_duty_factor_range
  group: pattern
  mode: bound
  formula: G[0,H](df_bound_min <= duty_factor <= df_bound_max)
  description: 'Constrains stance duration to a bound-like range. [imported from gait_templates[2].gait_specification.predicates[6]:
    df_bound_min <= Duty_factor <= df_bound_max]'
  params:
    df_bound_max:
      value: 0.637499988079071
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
    df_bound_min:
      value: 0.5249999761581421
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: -0.03750002384185791
    satisfaction: 0.8723111111111111
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: -0.03750002384185791
        satisfaction: 0.8723111111111111
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - degenerate
- name: bound_swing_clearance
  group: pattern
  mode: bound
  formula: G[0,H](swing_clearance >= clearance_bound_min)
  description: 'Ensures adequate clearance during fast aerial or swing phases. [imported from gait_templates[2].gait_specification.predicates[7]:
    Swing_clearance >= clearance_bound_min]'
  params:
    clearance_bound_min:
      value: 0.0
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:53:08+00:00'
        at_data_extreme: true
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 1.0
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - degenerate
    - at_extreme
