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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
    shared_params: per-regime
    date: '2026-12-24T09:50:52+00:00'
  filter:
    rule: median >= 0
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
    date: '2026-12-24T09:50:52+00:00'
specs:
- name: bounded_roll
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= theta_roll_max)
  description: 'Limits excessive lateral body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[0]:
    Roll <= theta_roll_max]'
  params:
    theta_roll_max:
      value: 0.1409487329423427
      values:
        walking_trot: 0.1409487329423427
        trot: 0.07666815184056758
        bound: 0.021282980311661957
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
        date: '2026-12-24T09:50:52+00:00'
        per_regime:
          walking_trot: 0.1409487329423427
          trot: 0.07666815184056758
          bound: 0.021282980311661957
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.04404253512620926
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.017324574291706085
    q05: -0.021265193819999695
    satisfaction: 0.8106518518518518
    samples: 67500
    regimes:
      walking_trot:
        median: 0.08500338345766068
        q05: -0.027108803391456604
        satisfaction: 0.8143555555555556
        samples: 22500
      trot:
        median: 0.019146233797073364
        q05: -0.021156318485736847
        satisfaction: 0.7855111111111112
        samples: 22500
      bound:
        median: 0.012002892792224884
        q05: -0.009919701144099236
        satisfaction: 0.8320888888888889
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
- name: bounded_pitch
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= theta_pitch_max)
  description: 'Limits excessive sagittal body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[1]:
    Pitch <= theta_pitch_max]'
  params:
    theta_pitch_max:
      value: 0.12149299904704094
      values:
        walking_trot: 0.07095333077013492
        trot: 0.04671822879463433
        bound: 0.12149299904704094
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
        date: '2026-12-24T09:50:52+00:00'
        per_regime:
          walking_trot: 0.07095333077013492
          trot: 0.04671822879463433
          bound: 0.12149299904704094
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.027610487770289183
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.011058574542403221
    q05: -0.014805782586336136
    satisfaction: 0.7644444444444445
    samples: 67500
    regimes:
      walking_trot:
        median: 0.029627591371536255
        q05: -0.01302310824394226
        satisfaction: 0.7912888888888889
        samples: 22500
      trot:
        median: 0.01824917085468769
        q05: -0.017172139137983322
        satisfaction: 0.8238222222222222
        samples: 22500
      bound:
        median: 0.0036033987998962402
        q05: -0.016697704792022705
        satisfaction: 0.6782222222222222
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
- name: bounded_base_height
  group: safety
  mode: null
  formula: G[0,H](h_base_min <= base_height <= h_base_max)
  description: 'Maintains the base within a feasible height range and discourages collapse or excessive
    hopping. [imported from shared_specifications.safety_specification.predicates[2]: h_base_min <= Base_height
    <= h_base_max]'
  params:
    h_base_max:
      value: 0.28150197565555574
      values:
        walking_trot: 0.28150197565555574
        trot: 0.25564028322696686
        bound: 0.2698303282260895
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
        date: '2026-12-24T09:50:52+00:00'
        per_regime:
          walking_trot: 0.28150197565555574
          trot: 0.25564028322696686
          bound: 0.2698303282260895
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
    h_base_min:
      value: 0.24008887484669686
      values:
        walking_trot: 0.259026375412941
        trot: 0.24008887484669686
        bound: 0.2512851685285568
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
        date: '2026-12-24T09:50:52+00:00'
        per_regime:
          walking_trot: 0.259026375412941
          trot: 0.24008887484669686
          bound: 0.2512851685285568
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.003390103578567505
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0006839931011199951
    q05: -0.0038365907967090602
    satisfaction: 0.6121629629629629
    samples: 67500
    regimes:
      walking_trot:
        median: 0.0021362006664276123
        q05: -0.003217935562133789
        satisfaction: 0.6899555555555555
        samples: 22500
      trot:
        median: 0.0006305426359176636
        q05: -0.0037737488746643066
        satisfaction: 0.6081333333333333
        samples: 22500
      bound:
        median: 0.0001766979694366455
        q05: -0.007161557674407959
        satisfaction: 0.5384
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
- name: bounded_joint_torque
  group: safety
  mode: null
  formula: G[0,H](max_abs_torque <= tau_joint_max)
  description: 'Discourages actuator saturation and unsafe high-effort motions. [imported from shared_specifications.safety_specification.predicates[3]:
    Joint_torque <= tau_joint_max]'
  params:
    tau_joint_max:
      value: 18.0
      values:
        walking_trot: 13.671121978759766
        trot: 18.0
        bound: 18.0
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
        date: '2026-12-24T09:50:52+00:00'
        per_regime:
          walking_trot: 13.671121978759766
          trot: 18.0
          bound: 18.0
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: true
  scale:
    value: 0.6615505218505859
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0
    q05: -0.14844512939453125
    satisfaction: 0.924
    samples: 67500
    regimes:
      walking_trot:
        median: 0.6502742767333984
        q05: -0.4543914794921875
        satisfaction: 0.772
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
      value: 1.7403488516807555
      values:
        walking_trot: 1.0171168386936187
        trot: 1.6413796007633208
        bound: 1.7403488516807555
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
        date: '2026-12-24T09:50:52+00:00'
        per_regime:
          walking_trot: 1.0171168386936187
          trot: 1.6413796007633208
          bound: 1.7403488516807555
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.6581416130065918
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.11208367347717285
    q05: -1.213865041732788
    satisfaction: 0.5796592592592592
    samples: 67500
    regimes:
      walking_trot:
        median: 0.006653904914855957
        q05: -1.4610321521759033
        satisfaction: 0.5048
        samples: 22500
      trot:
        median: 0.2651712894439697
        q05: -1.126483333110809
        satisfaction: 0.6464
        samples: 22500
      bound:
        median: 0.10065054893493652
        q05: -0.8899192333221435
        satisfaction: 0.5877777777777777
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
      value: 14.889114379882812
      values:
        walking_trot: 1.4115460634231567
        trot: 5.216496992111204
        bound: 14.889114379882812
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
        date: '2026-12-24T09:50:52+00:00'
        per_regime:
          walking_trot: 1.4115460634231567
          trot: 5.216496992111204
          bound: 14.889114379882812
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.963503360748291
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in walking_trot, trot; inactive in bound (bound: median -0.03255 < 0, 45 % satisfied)'
    rule: median >= 0
    median: 0.07309591770172119
    q05: -2.498436450958252
    satisfaction: 0.5409925925925926
    samples: 67500
    regimes:
      walking_trot:
        median: 0.20056331157684326
        q05: -1.2727619409561157
        satisfaction: 0.5700444444444445
        samples: 22500
      trot:
        median: 0.6244230270385742
        q05: -3.570983409881592
        satisfaction: 0.6017777777777777
        samples: 22500
      bound:
        median: -0.03254508972167969
        q05: -0.21870708465576172
        satisfaction: 0.45115555555555553
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
- name: bounded_velocity_tracking_error
  group: tracking
  mode: null
  formula: G[0,H](vel_error_norm <= e_vel_max)
  description: 'Encourages the robot to follow commanded forward, lateral, and/or yaw velocity commands.
    [imported from shared_specifications.tracking_specification.predicates[0]: Velocity_tracking_error
    <= e_vel_max]'
  params:
    e_vel_max:
      value: 0.6930175065994262
      values:
        walking_trot: 0.15349477156996724
        trot: 0.2530476704239845
        bound: 0.6930175065994262
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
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
        date: '2026-12-24T09:50:52+00:00'
        per_regime:
          walking_trot: 0.15349477156996724
          trot: 0.2530476704239845
          bound: 0.6930175065994262
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.4076535701751709
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.09699513018131256
    q05: -0.030402690172195435
    satisfaction: 0.8659407407407408
    samples: 67500
    regimes:
      walking_trot:
        median: 0.07176690548658371
        q05: -0.018520444631576538
        satisfaction: 0.8174222222222223
        samples: 22500
      trot:
        median: 0.07982330024242401
        q05: -0.05562892556190491
        satisfaction: 0.8554222222222222
        samples: 22500
      bound:
        median: 0.5261366069316864
        q05: -0.19361931085586548
        satisfaction: 0.9249777777777778
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: contact_count
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: true
  scale:
    value: 2.0
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: p_flight
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: true
  scale:
    value: 0.10000000149011612
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: p_3plus
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.3499999940395355
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
    df_walk_min:
      value: 0.6875
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.15000003576278687
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.0
    q05: -0.02499997615814209
    satisfaction: 0.6254222222222222
    samples: 22500
    regimes:
      walking_trot:
        median: 0.0
        q05: -0.02499997615814209
        satisfaction: 0.6254222222222222
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: true
  scale:
    value: 9.926967322826385e-05
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: p_flight
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: true
  scale:
    value: 0.10000000149011612
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: p_diag2
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.6000000238418579
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.04999995231628418
    q05: -0.050000011920928955
    satisfaction: 0.9405777777777777
    samples: 22500
    regimes:
      trot:
        median: 0.04999995231628418
        q05: -0.050000011920928955
        satisfaction: 0.9405777777777777
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: p_2contact
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.3999999761581421
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.050000011920928955
    q05: -0.04999995231628418
    satisfaction: 0.8568
    samples: 22500
    regimes:
      trot:
        median: 0.050000011920928955
        q05: -0.04999995231628418
        satisfaction: 0.8568
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: diag_sync_error
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.6249999701976776
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.04999999701976776
    q05: -0.050000011920928955
    satisfaction: 0.8506666666666667
    samples: 22500
    regimes:
      trot:
        median: 0.04999999701976776
        q05: -0.050000011920928955
        satisfaction: 0.8506666666666667
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
    df_trot_min:
      value: 0.5375000238418579
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.1875
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0125 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.012499988079071045
    q05: -0.02499997615814209
    satisfaction: 0.8416888888888889
    samples: 22500
    regimes:
      trot:
        median: 0.012499988079071045
        q05: -0.02499997615814209
        satisfaction: 0.8416888888888889
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
- name: trot_swing_clearance
  group: pattern
  mode: trot
  formula: G[0,H](swing_clearance >= clearance_trot_min)
  description: 'Ensures adequate foot clearance during swing. [imported from gait_templates[1].gait_specification.predicates[4]:
    Swing_clearance >= clearance_trot_min]'
  params:
    clearance_trot_min:
      value: 0.002372043207287789
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 9.926967322826385e-05
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0007709 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.00077090784907341
    q05: -0.0023720432072877884
    satisfaction: 0.5694666666666667
    samples: 22500
    regimes:
      trot:
        median: 0.00077090784907341
        q05: -0.0023720432072877884
        satisfaction: 0.5694666666666667
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
- name: bounded_bound_pitch
  group: safety
  mode: bound
  formula: G[0,H](abs(pitch) <= theta_pitch_bound_max)
  description: 'Bounding can induce larger sagittal oscillations, so a mode-specific pitch envelope may
    be useful. [imported from gait_templates[2].mode_specific_safety.predicates[0]: Pitch <= theta_pitch_bound_max]'
  params:
    theta_pitch_bound_max:
      value: 0.12149299904704094
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: abs(pitch)
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.08729941956698895
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.003603 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0036033987998962402
    q05: -0.016697704792022705
    satisfaction: 0.6782222222222222
    samples: 22500
    regimes:
      bound:
        median: 0.0036033987998962402
        q05: -0.016697704792022705
        satisfaction: 0.6782222222222222
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
- name: bounded_bound_base_height
  group: safety
  mode: bound
  formula: G[0,H](h_base_bound_min <= base_height <= h_base_bound_max)
  description: 'Allows a bound-specific vertical motion envelope while preventing collapse or excessive
    launch height. [imported from gait_templates[2].mode_specific_safety.predicates[1]: h_base_bound_min
    <= Base_height <= h_base_bound_max]'
  params:
    h_base_bound_max:
      value: 0.2698303282260895
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: base_height
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
    h_base_bound_min:
      value: 0.2512851685285568
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: base_height
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.008879542350769043
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0001767 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0001766979694366455
    q05: -0.007161557674407959
    satisfaction: 0.5384
    samples: 22500
    regimes:
      bound:
        median: 0.0001766979694366455
        q05: -0.007161557674407959
        satisfaction: 0.5384
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: front_sync_error
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.850000012665987
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.05000000074505806
    q05: 0.0
    satisfaction: 0.9851555555555556
    samples: 22500
    regimes:
      bound:
        median: 0.05000000074505806
        q05: 0.0
        satisfaction: 0.9851555555555556
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: hind_sync_error
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.8500000238418579
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9883555555555555
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9883555555555555
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: front_hind_phase
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
    phi_bound_min:
      value: 0.15000000596046448
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: front_hind_phase
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.15000000596046448
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: -0.40000003576278687
    satisfaction: 0.8812
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: -0.40000003576278687
        satisfaction: 0.8812
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: p_front_pair
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.20000000298023224
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9827555555555556
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9827555555555556
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: p_hind_pair
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.20000000298023224
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9790222222222222
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9790222222222222
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: p_flight
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: true
  scale:
    value: 0.05000000074505806
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
    df_bound_min:
      value: 0.5249999761581421
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.17500001192092896
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: -0.03750002384185791
    satisfaction: 0.8762666666666666
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: -0.03750002384185791
        satisfaction: 0.8762666666666666
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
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
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:52+00:00'
        at_data_extreme: true
  scale:
    value: 9.926967322826385e-05
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:52+00:00'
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:52+00:00'
    flags:
    - degenerate
    - at_extreme
