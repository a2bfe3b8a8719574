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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    expert:
      id: scripted
      params_file: scripted_params.json
      params_sha256: 7d1aef88af9b5d162d8109b3617d8ccc94d05dfa21986dbf280a4e5578580edd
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
    tracking_warmup: 150
    shared_params: per-regime
    date: '2026-12-25T12:15:52+00:00'
  filter:
    rule: median >= 0
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    horizon: 10
    warmup: 50
    tracking_warmup: 150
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
    date: '2026-12-25T12:15:52+00:00'
specs:
- name: bounded_roll
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= theta_roll_max)
  description: 'Limits excessive lateral body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[0]:
    Roll <= theta_roll_max]'
  params:
    theta_roll_max:
      value: 0.0981561690568924
      values:
        walking_trot: 0.03972974792122841
        trot: 0.0981561690568924
        bound: 0.030684001743793488
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        per_regime:
          walking_trot: 0.03972974792122841
          trot: 0.0981561690568924
          bound: 0.030684001743793488
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.02151341736316681
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.019321180880069733
    q05: 0.0
    satisfaction: 0.9500444444444445
    samples: 67500
    regimes:
      walking_trot:
        median: 0.007590681314468384
        q05: 0.0
        satisfaction: 0.9500444444444445
        samples: 22500
      trot:
        median: 0.040712745860219
        q05: 0.0
        satisfaction: 0.9500444444444445
        samples: 22500
      bound:
        median: 0.021500971168279648
        q05: 0.0
        satisfaction: 0.9500444444444445
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: bounded_pitch
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= theta_pitch_max)
  description: 'Limits excessive sagittal body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[1]:
    Pitch <= theta_pitch_max]'
  params:
    theta_pitch_max:
      value: 0.13869231939315796
      values:
        walking_trot: 0.0500875748693943
        trot: 0.06400171108543867
        bound: 0.13869231939315796
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        per_regime:
          walking_trot: 0.0500875748693943
          trot: 0.06400171108543867
          bound: 0.13869231939315796
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.02074049785733223
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.019906381145119667
    q05: 0.0
    satisfaction: 0.9502518518518519
    samples: 67500
    regimes:
      walking_trot:
        median: 0.009732808917760849
        q05: 0.0
        satisfaction: 0.9503111111111111
        samples: 22500
      trot:
        median: 0.035566335543990135
        q05: -1.8626451459766564e-09
        satisfaction: 0.95
        samples: 22500
      bound:
        median: 0.020808987319469452
        q05: 0.0
        satisfaction: 0.9504444444444444
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: bounded_base_height
  group: safety
  mode: null
  formula: G[0,H](h_base_min <= base_height <= h_base_max)
  description: 'Maintains the base within a feasible height range and discourages collapse or excessive
    hopping. [imported from shared_specifications.safety_specification.predicates[2]: h_base_min <= Base_height
    <= h_base_max]'
  params:
    h_base_max:
      value: 0.27423933148384094
      values:
        walking_trot: 0.2729572653770447
        trot: 0.2586406171321869
        bound: 0.27423933148384094
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        per_regime:
          walking_trot: 0.2729572653770447
          trot: 0.2586406171321869
          bound: 0.27423933148384094
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
    h_base_min:
      value: 0.23772187530994415
      values:
        walking_trot: 0.2432176172733307
        trot: 0.23772187530994415
        bound: 0.24801476299762726
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        per_regime:
          walking_trot: 0.2432176172733307
          trot: 0.23772187530994415
          bound: 0.24801476299762726
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.003687724471092224
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0030714720487594604
    q05: -0.0012723803520202637
    satisfaction: 0.9055703703703704
    samples: 67500
    regimes:
      walking_trot:
        median: 0.0014943554997444153
        q05: -0.0011038482189178467
        satisfaction: 0.9007111111111111
        samples: 22500
      trot:
        median: 0.0032563209533691406
        q05: -0.0008896753191947926
        satisfaction: 0.9030666666666667
        samples: 22500
      bound:
        median: 0.003948986530303955
        q05: -0.002890080213546753
        satisfaction: 0.9129333333333334
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        walking_trot: 16.474567413330078
        trot: 18.0
        bound: 18.0
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        per_regime:
          walking_trot: 16.474567413330078
          trot: 18.0
          bound: 18.0
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: true
  scale:
    value: 2.3664989471435547
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.983362962962963
    samples: 67500
    regimes:
      walking_trot:
        median: 3.4173927307128906
        q05: 0.0
        satisfaction: 0.9500888888888889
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
      value: 2.771249294281006
      values:
        walking_trot: 2.401002883911133
        trot: 2.771249294281006
        bound: 2.6446008682250977
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        per_regime:
          walking_trot: 2.401002883911133
          trot: 2.771249294281006
          bound: 2.6446008682250977
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.8150233030319214
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 1.2120012044906616
    q05: 0.0
    satisfaction: 0.9502074074074074
    samples: 67500
    regimes:
      walking_trot:
        median: 1.506122350692749
        q05: 0.0
        satisfaction: 0.9504
        samples: 22500
      trot:
        median: 1.3950426578521729
        q05: 0.0
        satisfaction: 0.9500444444444445
        samples: 22500
      bound:
        median: 1.0074751377105713
        q05: 0.0
        satisfaction: 0.9501777777777778
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: bounded_smoothness
  group: safety
  mode: null
  formula: G[0,H](action_rate <= smoothness_max)
  description: 'Discourages abrupt actions or state changes that may destabilize locomotion. [imported
    from shared_specifications.safety_specification.predicates[5]: Smoothness <= smoothness_max]'
  params:
    smoothness_max:
      value: 15.107812881469727
      values:
        walking_trot: 4.021652531623839
        trot: 8.781881332397461
        bound: 15.107812881469727
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        per_regime:
          walking_trot: 4.021652531623839
          trot: 8.781881332397461
          bound: 15.107812881469727
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 3.2855403423309326
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 2.2620849609375
    q05: 0.0
    satisfaction: 0.9501777777777778
    samples: 67500
    regimes:
      walking_trot:
        median: 2.8470284938812256
        q05: 1.6689300548283163e-07
        satisfaction: 0.95
        samples: 22500
      trot:
        median: 4.184322357177734
        q05: 0.0
        satisfaction: 0.9504
        samples: 22500
      bound:
        median: 0.18728160858154297
        q05: 0.0
        satisfaction: 0.9501333333333334
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: bounded_velocity_tracking_error
  group: tracking
  mode: null
  formula: G[0,H](vel_error_norm <= e_vel_max)
  description: 'Encourages the robot to follow commanded forward, lateral, and/or yaw velocity commands.
    [imported from shared_specifications.tracking_specification.predicates[0]: Velocity_tracking_error
    <= e_vel_max]'
  params:
    e_vel_max:
      value: 0.27822084128856645
      values:
        walking_trot: 0.08405452966690063
        trot: 0.27822084128856645
        bound: 0.24789400622248614
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: vel_error_norm
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 52500
        horizon: 10
        warmup: 150
        from_step: 150
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        per_regime:
          walking_trot: 0.08405452966690063
          trot: 0.27822084128856645
          bound: 0.24789400622248614
        samples_per_regime:
          walking_trot: 17500
          trot: 17500
          bound: 17500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.08459975942969322
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 52500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 150
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.059376537799835205
    q05: 0.0
    satisfaction: 0.9500380952380952
    samples: 52500
    regimes:
      walking_trot:
        median: 0.030677340924739838
        q05: 0.0
        satisfaction: 0.9501142857142857
        samples: 17500
      trot:
        median: 0.1041249930858612
        q05: -8.940696708548417e-09
        satisfaction: 0.95
        samples: 17500
      bound:
        median: 0.09856848418712616
        q05: -2.2351741577027802e-09
        satisfaction: 0.95
        samples: 17500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 150
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: contact_count
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: p_flight
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
      value: 0.44999998807907104
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: p_3plus
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.050000011920928955
    q05: 0.0
    satisfaction: 0.9995111111111111
    samples: 22500
    regimes:
      walking_trot:
        median: 0.050000011920928955
        q05: 0.0
        satisfaction: 0.9995111111111111
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: walk_duty_factor_range
  group: pattern
  mode: walking_trot
  formula: G[0,H](df_walk_min <= duty_factor <= df_walk_max)
  description: 'Constrains stance duration to a walking-like duty factor range. [imported from gait_templates[0].gait_specification.predicates[1]:
    df_walk_min <= Duty_factor <= df_walk_max]'
  params:
    df_walk_max:
      value: 0.875
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
    df_walk_min:
      value: 0.699999988079071
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0125 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.012499988079071045
    q05: 0.0
    satisfaction: 0.9639111111111112
    samples: 22500
    regimes:
      walking_trot:
        median: 0.012499988079071045
        q05: 0.0
        satisfaction: 0.9639111111111112
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - walking_trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: true
  scale:
    value: 8.725188672542572e-05
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: p_flight
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
      value: 0.550000011920929
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: p_diag2
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.09999996423721313
    q05: 0.0
    satisfaction: 0.9862222222222222
    samples: 22500
    regimes:
      trot:
        median: 0.09999996423721313
        q05: 0.0
        satisfaction: 0.9862222222222222
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: high_two_contact_fraction
  group: pattern
  mode: trot
  formula: G[0,H](p_2contact >= p_2contact_trot_min)
  description: 'Encourages two-foot support typical of trotting. [imported from gait_templates[1].gait_specification.predicates[1]:
    P_2contact >= p_2contact_trot_min]'
  params:
    p_2contact_trot_min:
      value: 0.6000000238418579
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: p_2contact
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.09999996423721313
    q05: 0.0
    satisfaction: 0.9814666666666667
    samples: 22500
    regimes:
      trot:
        median: 0.09999996423721313
        q05: 0.0
        satisfaction: 0.9814666666666667
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: low_diagonal_pair_sync_error
  group: pattern
  mode: trot
  formula: G[0,H](diag_sync_error <= e_diag_sync_trot_max)
  description: 'Encourages synchronization within diagonal leg pairs. [imported from gait_templates[1].gait_specification.predicates[2]:
    Diagonal_pair_sync_error <= e_diag_sync_trot_max]'
  params:
    e_diag_sync_trot_max:
      value: 0.2750000059604645
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: diag_sync_error
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.625
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.10000000894069672
    q05: 0.0
    satisfaction: 0.9855111111111111
    samples: 22500
    regimes:
      trot:
        median: 0.10000000894069672
        q05: 0.0
        satisfaction: 0.9855111111111111
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: trot_duty_factor_range
  group: pattern
  mode: trot
  formula: G[0,H](df_trot_min <= duty_factor <= df_trot_max)
  description: 'Constrains stance duration to a trot-like range. [imported from gait_templates[1].gait_specification.predicates[3]:
    df_trot_min <= Duty_factor <= df_trot_max]'
  params:
    df_trot_max:
      value: 0.612500011920929
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
    df_trot_min:
      value: 0.5249999761581421
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.22499996423721313
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.025 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.025000035762786865
    q05: -0.012499988079071045
    satisfaction: 0.9466222222222223
    samples: 22500
    regimes:
      trot:
        median: 0.025000035762786865
        q05: -0.012499988079071045
        satisfaction: 0.9466222222222223
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: trot_swing_clearance
  group: pattern
  mode: trot
  formula: G[0,H](swing_clearance >= clearance_trot_min)
  description: 'Ensures adequate foot clearance during swing. [imported from gait_templates[1].gait_specification.predicates[4]:
    Swing_clearance >= clearance_trot_min]'
  params:
    clearance_trot_min:
      value: 0.0
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - trot
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: true
  scale:
    value: 8.725188672542572e-05
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.003134 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.0031336378306150436
    q05: 0.0
    satisfaction: 1.0
    samples: 22500
    regimes:
      trot:
        median: 0.0031336378306150436
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
    flags:
    - at_extreme
- name: bounded_bound_pitch
  group: safety
  mode: bound
  formula: G[0,H](abs(pitch) <= theta_pitch_bound_max)
  description: 'Bounding can induce larger sagittal oscillations, so a mode-specific pitch envelope may
    be useful. [imported from gait_templates[2].mode_specific_safety.predicates[0]: Pitch <= theta_pitch_bound_max]'
  params:
    theta_pitch_bound_max:
      value: 0.13869231939315796
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: abs(pitch)
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.08124908059835434
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.02081 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.020808987319469452
    q05: 0.0
    satisfaction: 0.9504444444444444
    samples: 22500
    regimes:
      bound:
        median: 0.020808987319469452
        q05: 0.0
        satisfaction: 0.9504444444444444
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
- name: bounded_bound_base_height
  group: safety
  mode: bound
  formula: G[0,H](h_base_bound_min <= base_height <= h_base_bound_max)
  description: 'Allows a bound-specific vertical motion envelope while preventing collapse or excessive
    launch height. [imported from gait_templates[2].mode_specific_safety.predicates[1]: h_base_bound_min
    <= Base_height <= h_base_bound_max]'
  params:
    h_base_bound_max:
      value: 0.27423933148384094
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: base_height
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
    h_base_bound_min:
      value: 0.24801476299762726
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: base_height
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.006096899509429932
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.003949 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.003948986530303955
    q05: -0.002890080213546753
    satisfaction: 0.9129333333333334
    samples: 22500
    regimes:
      bound:
        median: 0.003948986530303955
        q05: -0.002890080213546753
        satisfaction: 0.9129333333333334
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: front_sync_error
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
  scale:
    value: 0.8000000007450581
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.05000000074505806
    q05: 0.0
    satisfaction: 0.9846666666666667
    samples: 22500
    regimes:
      bound:
        median: 0.05000000074505806
        q05: 0.0
        satisfaction: 0.9846666666666667
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: hind_sync_error
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
      value: 0.6000000238418579
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: front_hind_phase
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
    phi_bound_min:
      value: 0.10000000149011612
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: front_hind_phase
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: true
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.05000000447034836
    q05: 0.0
    satisfaction: 0.9576888888888889
    samples: 22500
    regimes:
      bound:
        median: 0.05000000447034836
        q05: 0.0
        satisfaction: 0.9576888888888889
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
    flags:
    - at_extreme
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: p_front_pair
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: p_hind_pair
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9775111111111111
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9775111111111111
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: p_flight
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
      value: 0.675000011920929
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: false
    df_bound_min:
      value: 0.5249999761581421
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: -0.02499997615814209
    satisfaction: 0.9352
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: -0.02499997615814209
        satisfaction: 0.9352
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:15:52+00:00'
        at_data_extreme: true
  scale:
    value: 8.725188672542572e-05
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:15:52+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:15:52+00:00'
    flags:
    - degenerate
    - at_extreme
