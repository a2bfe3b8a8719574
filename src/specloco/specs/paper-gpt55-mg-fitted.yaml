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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
    tracking_warmup: 150
    shared_params: per-regime
    date: '2026-12-24T13:49:26+00:00'
  filter:
    rule: median >= 0
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
    date: '2026-12-24T13:49:26+00:00'
  reward_defaults:
    weights.tracking: 2.0
    termination_penalty: 2.133
specs:
- name: bounded_roll
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= theta_roll_max)
  description: 'Limits excessive lateral body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[0]:
    Roll <= theta_roll_max]'
  params:
    theta_roll_max:
      value: 0.16805753111839294
      values:
        walking_trot: 0.16805753111839294
        trot: 0.09782446920871735
        bound: 0.031202681362628937
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        per_regime:
          walking_trot: 0.16805753111839294
          trot: 0.09782446920871735
          bound: 0.031202681362628937
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.05227099172770977
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.030384529381990433
    q05: 0.0
    satisfaction: 0.9502074074074074
    samples: 67500
    regimes:
      walking_trot:
        median: 0.11211218684911728
        q05: 0.0
        satisfaction: 0.9500888888888889
        samples: 22500
      trot:
        median: 0.04030255228281021
        q05: 0.0
        satisfaction: 0.9503111111111111
        samples: 22500
      bound:
        median: 0.02192259393632412
        q05: 0.0
        satisfaction: 0.9502222222222222
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
- name: bounded_pitch
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= theta_pitch_max)
  description: 'Limits excessive sagittal body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[1]:
    Pitch <= theta_pitch_max]'
  params:
    theta_pitch_max:
      value: 0.13819070160388947
      values:
        walking_trot: 0.08397644013166428
        trot: 0.06389036774635315
        bound: 0.13819070160388947
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        per_regime:
          walking_trot: 0.08397644013166428
          trot: 0.06389036774635315
          bound: 0.13819070160388947
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.027689307928085327
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.02734082192182541
    q05: 0.0
    satisfaction: 0.9503259259259259
    samples: 67500
    regimes:
      walking_trot:
        median: 0.042650699615478516
        q05: 0.0
        satisfaction: 0.9500888888888889
        samples: 22500
      trot:
        median: 0.03542131185531616
        q05: 0.0
        satisfaction: 0.9504444444444444
        samples: 22500
      bound:
        median: 0.020301103591918945
        q05: 0.0
        satisfaction: 0.9504444444444444
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
- name: bounded_base_height
  group: safety
  mode: null
  formula: G[0,H](h_base_min <= base_height <= h_base_max)
  description: 'Maintains the base within a feasible height range and discourages collapse or excessive
    hopping. [imported from shared_specifications.safety_specification.predicates[2]: h_base_min <= Base_height
    <= h_base_max]'
  params:
    h_base_max:
      value: 0.28424142450094225
      values:
        walking_trot: 0.28424142450094225
        trot: 0.25864747166633606
        bound: 0.27423903346061707
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        per_regime:
          walking_trot: 0.28424142450094225
          trot: 0.25864747166633606
          bound: 0.27423903346061707
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
    h_base_min:
      value: 0.23774297535419464
      values:
        walking_trot: 0.2573942244052887
        trot: 0.23774297535419464
        bound: 0.24803891777992249
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        per_regime:
          walking_trot: 0.2573942244052887
          trot: 0.23774297535419464
          bound: 0.24803891777992249
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.003774121403694153
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.003716900944709778
    q05: -0.0010342895984649658
    satisfaction: 0.9053629629629629
    samples: 67500
    regimes:
      walking_trot:
        median: 0.003983914852142334
        q05: -0.0006133615970611572
        satisfaction: 0.9002222222222223
        samples: 22500
      trot:
        median: 0.0032639503479003906
        q05: -0.0010322898626327509
        satisfaction: 0.9028444444444444
        samples: 22500
      bound:
        median: 0.003932148218154907
        q05: -0.002752840518951416
        satisfaction: 0.9130222222222222
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        walking_trot: 14.125513076782227
        trot: 18.0
        bound: 18.0
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        per_regime:
          walking_trot: 14.125513076782227
          trot: 18.0
          bound: 18.0
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: true
  scale:
    value: 0.9165630340576172
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.983437037037037
    samples: 67500
    regimes:
      walking_trot:
        median: 1.104665756225586
        q05: 0.0
        satisfaction: 0.9503111111111111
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
      value: 2.7678629279136633
      values:
        walking_trot: 2.478148937225342
        trot: 2.7678629279136633
        bound: 2.630268049240112
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        per_regime:
          walking_trot: 2.478148937225342
          trot: 2.7678629279136633
          bound: 2.630268049240112
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.7858904600143433
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 1.2252302169799805
    q05: 0.0
    satisfaction: 0.9501037037037037
    samples: 67500
    regimes:
      walking_trot:
        median: 1.4676860570907593
        q05: 0.0
        satisfaction: 0.9503111111111111
        samples: 22500
      trot:
        median: 1.3916547298431396
        q05: 1.0728836075780219e-07
        satisfaction: 0.95
        samples: 22500
      bound:
        median: 0.9905698299407959
        q05: 4.768371582807539e-08
        satisfaction: 0.95
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
- name: bounded_smoothness
  group: safety
  mode: null
  formula: G[0,H](action_rate <= smoothness_max)
  description: 'Discourages abrupt actions or state changes that may destabilize locomotion. [imported
    from shared_specifications.safety_specification.predicates[5]: Smoothness <= smoothness_max]'
  params:
    smoothness_max:
      value: 15.107821464538574
      values:
        walking_trot: 2.6843080520629883
        trot: 8.787480354309082
        bound: 15.107821464538574
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        per_regime:
          walking_trot: 2.6843080520629883
          trot: 8.787480354309082
          bound: 15.107821464538574
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 2.781585931777954
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 1.4667155742645264
    q05: 0.0
    satisfaction: 0.9502666666666667
    samples: 67500
    regimes:
      walking_trot:
        median: 1.473325252532959
        q05: 0.0
        satisfaction: 0.9502666666666667
        samples: 22500
      trot:
        median: 4.195406436920166
        q05: 0.0
        satisfaction: 0.9504
        samples: 22500
      bound:
        median: 0.18616199493408203
        q05: 0.0
        satisfaction: 0.9501333333333334
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
- name: bounded_velocity_tracking_error
  group: tracking
  mode: null
  formula: G[0,H](vel_error_norm <= e_vel_max)
  description: 'Encourages the robot to follow commanded forward, lateral, and/or yaw velocity commands.
    [imported from shared_specifications.tracking_specification.predicates[0]: Velocity_tracking_error
    <= e_vel_max]'
  params:
    e_vel_max:
      value: 0.2782132625579834
      values:
        walking_trot: 0.17103509604930878
        trot: 0.2782132625579834
        bound: 0.24715358018875122
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        per_regime:
          walking_trot: 0.17103509604930878
          trot: 0.2782132625579834
          bound: 0.24715358018875122
        samples_per_regime:
          walking_trot: 17500
          trot: 17500
          bound: 17500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.06387334316968918
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 52500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 150
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0990201085805893
    q05: 0.0
    satisfaction: 0.9503809523809523
    samples: 52500
    regimes:
      walking_trot:
        median: 0.09808791056275368
        q05: 0.0
        satisfaction: 0.9505714285714286
        samples: 17500
      trot:
        median: 0.1037968248128891
        q05: 0.0
        satisfaction: 0.9502285714285714
        samples: 17500
      bound:
        median: 0.09686984866857529
        q05: 0.0
        satisfaction: 0.9503428571428572
        samples: 17500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 150
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        at_data_extreme: false
    df_walk_min:
      value: 0.675000011920929
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
        at_data_extreme: false
  scale:
    value: 0.1625000238418579
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0125 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.012499988079071045
    q05: 0.0
    satisfaction: 0.9658222222222222
    samples: 22500
    regimes:
      walking_trot:
        median: 0.012499988079071045
        q05: 0.0
        satisfaction: 0.9658222222222222
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.09999996423721313
    q05: 0.0
    satisfaction: 0.9866222222222222
    samples: 22500
    regimes:
      trot:
        median: 0.09999996423721313
        q05: 0.0
        satisfaction: 0.9866222222222222
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.09999996423721313
    q05: 0.0
    satisfaction: 0.9790666666666666
    samples: 22500
    regimes:
      trot:
        median: 0.09999996423721313
        q05: 0.0
        satisfaction: 0.9790666666666666
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:25+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.10000000894069672
    q05: 0.0
    satisfaction: 0.9862666666666666
    samples: 22500
    regimes:
      trot:
        median: 0.10000000894069672
        q05: 0.0
        satisfaction: 0.9862666666666666
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
        at_data_extreme: false
    df_trot_min:
      value: 0.5249999761581421
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.025 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.025000035762786865
    q05: -0.012499988079071045
    satisfaction: 0.9470666666666666
    samples: 22500
    regimes:
      trot:
        median: 0.025000035762786865
        q05: -0.012499988079071045
        satisfaction: 0.9470666666666666
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.003143 >= 0 on 22500 expert samples (trot)'
    rule: median >= 0
    median: 0.0031429510563611984
    q05: 0.0
    satisfaction: 1.0
    samples: 22500
    regimes:
      trot:
        median: 0.0031429510563611984
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
      value: 0.13819070160388947
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0203 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.020301103591918945
    q05: 0.0
    satisfaction: 0.9504444444444444
    samples: 22500
    regimes:
      bound:
        median: 0.020301103591918945
        q05: 0.0
        satisfaction: 0.9504444444444444
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
- name: bounded_bound_base_height
  group: safety
  mode: bound
  formula: G[0,H](h_base_bound_min <= base_height <= h_base_bound_max)
  description: 'Allows a bound-specific vertical motion envelope while preventing collapse or excessive
    launch height. [imported from gait_templates[2].mode_specific_safety.predicates[1]: h_base_bound_min
    <= Base_height <= h_base_bound_max]'
  params:
    h_base_bound_max:
      value: 0.27423903346061707
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
        at_data_extreme: false
    h_base_bound_min:
      value: 0.24803891777992249
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
        at_data_extreme: false
  scale:
    value: 0.009197406470775604
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.003932 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.003932148218154907
    q05: -0.002752840518951416
    satisfaction: 0.9130222222222222
    samples: 22500
    regimes:
      bound:
        median: 0.003932148218154907
        q05: -0.002752840518951416
        satisfaction: 0.9130222222222222
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
        at_data_extreme: false
    phi_bound_min:
      value: 0.10000000149011612
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.05000000447034836
    q05: 0.0
    satisfaction: 0.9581777777777778
    samples: 22500
    regimes:
      bound:
        median: 0.05000000447034836
        q05: 0.0
        satisfaction: 0.9581777777777778
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
        at_data_extreme: false
    df_bound_min:
      value: 0.5249999761581421
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
        at_data_extreme: false
  scale:
    value: 0.13750004768371582
    provenance:
      rule: iqr
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: -0.02499997615814209
    satisfaction: 0.9368
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: -0.02499997615814209
        satisfaction: 0.9368
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:49:26+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:49:26+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:49:26+00:00'
    flags:
    - degenerate
    - at_extreme
