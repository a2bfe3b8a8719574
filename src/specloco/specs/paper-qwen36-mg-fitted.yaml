specloco_spec_set: 1
name: paper-qwen36-mg-fitted
setting: mg
description: 'Imported from qwen36_multi_gait.json: 18 specs, 0 predicates not mapped (see the import
  report).


  Fitted and filtered from scripted-expert data (50 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: llm-import
  source_file: qwen36_multi_gait.json
  source_sha256: 93d2022d23e5972e48e7481d5743cda89aaaa82081fe2fc9510c56c30dd0f8a0
  import_counts:
    mapped: 16
    approximate: 2
    unmapped: 0
    duplicate: 30
  unmapped: []
  llm_warnings:
  - All horizons H are symbolic and should be chosen as integer multiples of the dominant gait period
    to capture full cycles.
  - Smooth approximations of STL robustness (e.g., using log-sum-exp) will be needed for differentiable
    rewards in PPO.
  - Some signals like 'Duty_factor' and 'Front_hind_phase_error' require cycle detection or event-based
    processing; their computation must be compatible with online evaluation over [t-H, t].
  - Parameter fitting assumes availability of segmented, labeled expert trajectories for each gait mode.
  - H_walk = N_cycle_walk * T_cycle_walk
  - 'p_3plus_min: fit as average P_3plus over expert walking trajectories.'
  - 'p_flight_max: set slightly above observed noise floor in expert data (e.g., 0.01).'
  - 'duty_factor_min_walk: estimate from mean duty factor of individual legs in expert walk data.'
  - All safety and tracking bounds can be fit as max/min observed values plus small margins.
  - H_trot = N_cycle_trot * T_cycle_trot
  - 'p_diag2_min and p_2contact_min: fit from empirical fractions in expert trot data.'
  - 'diag_sync_err_max: compute as max observed diagonal sync error in successful trots.'
  - 'p_flight_trot_max: set based on maximum observed flight fraction in expert trot (typically <0.2).'
  - Phase error predicate assumes a well-defined phase signal; if phase is noisy or undefined during long
    flight, robustness may degrade.
  - The symbolic form 'Front_hind_phase_error ≈ π' is approximated by a bounded interval; this assumes
    phase is normalized to [0, 2π] or [-π, π].
  - H_bound = N_cycle_bound * T_cycle_bound
  - 'p_pair_support_min: sum of mean P_front_pair and P_hind_pair from expert bounding data.'
  - 'p_flight_min_bound: fit as average P_flight in successful bounds (typically >0.2).'
  - 'phase_offset_min/max: center around π with tolerance fitted from phase error distribution.'
  - 'p_diag2_bound_max: set below typical trot values (e.g., <0.1) based on expert data.'
  - 'pitch_max_bound: may be stricter than general pitch_max; fit from max pitch during flight in expert
    bounds.'
  model: qwen3.6-plus (paper run label multi_gait_qwen3.6-plus)
  origin: 'the paper''s recorded Qwen 3.6 gait-aware output, byte for byte as qwen36_multi_gait.json;
    regenerate with: specloco llm import qwen36_multi_gait.json --setting mg --name paper-qwen36-mg --out
    paper-qwen36-mg.yaml'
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
    date: '2026-12-24T13:54:56+00:00'
  filter:
    rule: median >= 0
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    horizon: 10
    warmup: 50
    tracking_warmup: 150
    kept:
    - roll_bound
    - pitch_bound
    - base_height_bound
    - slip_bound
    - swing_clearance_bound
    - velocity_tracking_error_bound
    - three_plus_contact_fraction
    - no_flight_phase
    - duty_factor_high
    - diagonal_pair_support
    - two_contact_dominance
    - diagonal_sync_error_low
    - low_flight_time
    - pitch_stability_during_flight
    - front_hind_pair_support
    - significant_flight_phase
    - front_hind_phase_offset
    - low_diagonal_support
    dropped: []
    date: '2026-12-24T13:54:57+00:00'
  reward_defaults:
    weights.tracking: 2.0
    termination_penalty: 2.133
specs:
- name: roll_bound
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: 'Limit base roll to maintain lateral stability. [imported from shared_specifications.safety_specification.predicates[0]:
    Roll <= roll_max]'
  params:
    roll_max:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: pitch_bound
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: 'Limit base pitch to avoid tipping forward or backward. [imported from shared_specifications.safety_specification.predicates[1]:
    Pitch <= pitch_max]'
  params:
    pitch_max:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: base_height_bound
  group: safety
  mode: null
  formula: G[0,H](base_height_min <= base_height <= base_height_max)
  description: 'Maintain feasible and stable base height above ground. [imported from shared_specifications.safety_specification.predicates[2]:
    base_height_min <= Base_height <= base_height_max]'
  params:
    base_height_max:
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
        date: '2026-12-24T13:54:56+00:00'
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
    base_height_min:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: slip_bound
  group: safety
  mode: null
  formula: G[0,H](foot_slip <= slip_max)
  description: 'Limit foot slippage to ensure reliable contact forces. [imported from shared_specifications.safety_specification.predicates[3]:
    Slip <= slip_max]'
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: swing_clearance_bound
  group: safety
  mode: null
  formula: G[0,H](swing_clearance >= swing_clearance_min)
  description: 'Ensure sufficient foot clearance during swing to avoid collisions. [imported from shared_specifications.safety_specification.predicates[4]:
    Swing_clearance >= swing_clearance_min]'
  params:
    swing_clearance_min:
      value: 0.0
      values:
        walking_trot: 0.0
        trot: 0.0
        bound: 0.0
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
        quantile: 0.05
        side: lower
        expression: swing_clearance
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-24T13:54:56+00:00'
        per_regime:
          walking_trot: 0.0
          trot: 0.0
          bound: 0.0
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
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
      date: '2026-12-24T13:54:56+00:00'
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
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.0031429510563611984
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
    date: '2026-12-24T13:54:57+00:00'
    flags:
    - at_extreme
- name: velocity_tracking_error_bound
  group: tracking
  mode: null
  formula: G[0,H](vel_error_norm <= vel_err_max)
  description: 'Track commanded velocity within acceptable error. [imported from shared_specifications.tracking_specification.predicates[0]:
    Velocity_tracking_error <= vel_err_max]'
  params:
    vel_err_max:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: three_plus_contact_fraction
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_3plus >= p_3plus_min)
  description: 'Walking typically maintains at least three feet on the ground for static stability. [imported
    from gait_templates[0].gait_specification.predicates[0]: P_3plus >= p_3plus_min]'
  params:
    p_3plus_min:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: no_flight_phase
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_flight <= p_flight_max)
  description: 'Walking should not include aerial phases; enforce near-zero flight time. [imported from
    gait_templates[0].gait_specification.predicates[1]: P_flight <= p_flight_max]'
  params:
    p_flight_max:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
    flags:
    - degenerate
    - at_extreme
- name: duty_factor_high
  group: pattern
  mode: walking_trot
  formula: G[0,H](duty_factor >= duty_factor_min_walk)
  description: 'Walking uses high duty factor (>0.5) per leg. [imported from gait_templates[0].gait_specification.predicates[2]:
    Duty_factor >= duty_factor_min_walk]'
  params:
    duty_factor_min_walk:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0375 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.037499964237213135
    q05: 0.0
    satisfaction: 0.9726666666666667
    samples: 22500
    regimes:
      walking_trot:
        median: 0.037499964237213135
        q05: 0.0
        satisfaction: 0.9726666666666667
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:54:57+00:00'
- name: diagonal_pair_support
  group: pattern
  mode: trot
  formula: G[0,H](p_diag2 >= p_diag2_min)
  description: 'Trot relies on alternating diagonal two-foot support phases. [imported from gait_templates[1].gait_specification.predicates[0]:
    P_diag2 >= p_diag2_min]'
  params:
    p_diag2_min:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: two_contact_dominance
  group: pattern
  mode: trot
  formula: G[0,H](p_2contact >= p_2contact_min)
  description: 'Trot spends most time with exactly two feet in contact. [imported from gait_templates[1].gait_specification.predicates[1]:
    P_2contact >= p_2contact_min]'
  params:
    p_2contact_min:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: diagonal_sync_error_low
  group: pattern
  mode: trot
  formula: G[0,H](diag_sync_error <= diag_sync_err_max)
  description: 'Diagonal legs should land and lift synchronously in trot. [imported from gait_templates[1].gait_specification.predicates[2]:
    Diagonal_pair_sync_error <= diag_sync_err_max]'
  params:
    diag_sync_err_max:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: low_flight_time
  group: pattern
  mode: trot
  formula: G[0,H](p_flight <= p_flight_trot_max)
  description: 'Trot may have brief flight phases but should remain mostly grounded. [imported from gait_templates[1].gait_specification.predicates[3]:
    P_flight <= p_flight_trot_max]'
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
    flags:
    - degenerate
    - at_extreme
- name: pitch_stability_during_flight
  group: safety
  mode: bound
  formula: G[0,H](abs(pitch) <= pitch_max_bound)
  description: 'Bounding involves aerial phases that can amplify pitch instability; tighter pitch bound
    may be needed. [imported from gait_templates[2].mode_specific_safety.predicates[0]: Pitch <= pitch_max_bound]'
  params:
    pitch_max_bound:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:56+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
- name: front_hind_pair_support
  group: pattern
  mode: bound
  formula: G[0,H](p_front_pair + p_hind_pair >= p_pair_support_min)
  description: 'Bounding alternates between front-pair and hind-pair stance. [imported from gait_templates[2].gait_specification.predicates[0]:
    (P_front_pair + P_hind_pair) >= p_pair_support_min]'
  params:
    p_pair_support_min:
      value: 0.550000011920929
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
        quantile: 0.05
        side: lower
        expression: p_front_pair + p_hind_pair
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:57+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.050000011920928955
    q05: 0.0
    satisfaction: 0.9904
    samples: 22500
    regimes:
      bound:
        median: 0.050000011920928955
        q05: 0.0
        satisfaction: 0.9904
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:54:57+00:00'
- name: significant_flight_phase
  group: pattern
  mode: bound
  formula: G[0,H](p_flight >= p_flight_min_bound)
  description: 'Bounding includes substantial aerial phases; require minimum flight fraction. [imported
    from gait_templates[2].gait_specification.predicates[1]: P_flight >= p_flight_min_bound]'
  params:
    p_flight_min_bound:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:57+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
    flags:
    - at_extreme
- name: front_hind_phase_offset
  group: pattern
  mode: bound
  formula: G[0,H](phase_offset_min <= front_hind_phase <= phase_offset_max)
  description: 'Bounding requires anti-phase coordination between front and hind pairs. [imported from
    gait_templates[2].gait_specification.predicates[2]: Front_hind_phase_error ≈ π (mod 2π), encoded via
    bounded deviation]'
  params:
    phase_offset_max:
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
        date: '2026-12-24T13:54:56+00:00'
        at_data_extreme: false
    phase_offset_min:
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
        date: '2026-12-24T13:54:56+00:00'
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
      date: '2026-12-24T13:54:57+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
    flags:
    - at_extreme
- name: low_diagonal_support
  group: pattern
  mode: bound
  formula: G[0,H](p_diag2 <= p_diag2_bound_max)
  description: 'Bounding should avoid diagonal support patterns typical of trot. [imported from gait_templates[2].gait_specification.predicates[3]:
    P_diag2 <= p_diag2_bound_max]'
  params:
    p_diag2_bound_max:
      value: 0.0
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
        quantile: 0.95
        side: upper
        expression: p_diag2
        regimes:
        - bound
        samples: 22500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-24T13:54:56+00:00'
        at_data_extreme: true
  scale:
    value: 0.699999988079071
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
      date: '2026-12-24T13:54:57+00:00'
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
    date: '2026-12-24T13:54:57+00:00'
    flags:
    - degenerate
    - at_extreme
