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
    date: '2026-12-25T12:19:19+00:00'
  filter:
    rule: median >= 0
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
    date: '2026-12-25T12:19:19+00:00'
specs:
- name: roll_bound
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: 'Limit base roll to maintain lateral stability. [imported from shared_specifications.safety_specification.predicates[0]:
    Roll <= roll_max]'
  params:
    roll_max:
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
- name: pitch_bound
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: 'Limit base pitch to avoid tipping forward or backward. [imported from shared_specifications.safety_specification.predicates[1]:
    Pitch <= pitch_max]'
  params:
    pitch_max:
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
- name: base_height_bound
  group: safety
  mode: null
  formula: G[0,H](base_height_min <= base_height <= base_height_max)
  description: 'Maintain feasible and stable base height above ground. [imported from shared_specifications.safety_specification.predicates[2]:
    base_height_min <= Base_height <= base_height_max]'
  params:
    base_height_max:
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
        date: '2026-12-25T12:19:19+00:00'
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
    base_height_min:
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
- name: slip_bound
  group: safety
  mode: null
  formula: G[0,H](foot_slip <= slip_max)
  description: 'Limit foot slippage to ensure reliable contact forces. [imported from shared_specifications.safety_specification.predicates[3]:
    Slip <= slip_max]'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
        median: 0.0031336378306150436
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
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
- name: three_plus_contact_fraction
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_3plus >= p_3plus_min)
  description: 'Walking typically maintains at least three feet on the ground for static stability. [imported
    from gait_templates[0].gait_specification.predicates[0]: P_3plus >= p_3plus_min]'
  params:
    p_3plus_min:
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0125 >= 0 on 22500 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.012499988079071045
    q05: 0.0
    satisfaction: 0.9797333333333333
    samples: 22500
    regimes:
      walking_trot:
        median: 0.012499988079071045
        q05: 0.0
        satisfaction: 0.9797333333333333
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.050000011920928955
    q05: 0.0
    satisfaction: 0.9892
    samples: 22500
    regimes:
      bound:
        median: 0.050000011920928955
        q05: 0.0
        satisfaction: 0.9892
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        date: '2026-12-25T12:19:19+00:00'
        at_data_extreme: false
    phase_offset_min:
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
        date: '2026-12-25T12:19:19+00:00'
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
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T12:19:19+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T12:19:19+00:00'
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
    date: '2026-12-25T12:19:19+00:00'
    flags:
    - degenerate
    - at_extreme
