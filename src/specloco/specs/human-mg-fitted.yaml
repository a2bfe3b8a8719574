specloco_spec_set: 1
name: human-mg-fitted
setting: mg
description: 'Hand-written gait-aware (multi-gait) spec set (the paper''s Human-STL baseline): the shared
  safety and tracking specs of human-ga (torque limit fixed at the 18 N·m actuator limit, roll and pitch
  bounds, minimum centre-of-mass height, minimum support contacts, vx/vy tracking relative to the command:
  the error divided by max(|command|, 0.1 m/s)) plus contact-pattern specs per gait regime: walking-trot
  (support and duty factor), trot (diagonal-pair support and synchronisation), bound (front-pair and hind-pair
  synchronisation, front/hind alternation, flight share). Thresholds are symbolic and fitted per regime
  from expert data (`specloco fit`).


  Fitted and filtered from scripted-expert data (50 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: human
  author: specloco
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
    date: '2026-12-24T09:50:51+00:00'
  filter:
    rule: median >= 0
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    horizon: 10
    warmup: 50
    kept:
    - torque_limit
    - roll_limit
    - pitch_limit
    - com_height_min
    - support_contacts
    - vx_tracking
    - vy_tracking
    - walk_duty
    - walk_support
    - walk_no_flight
    - trot_diag_support
    - trot_diag_sync
    - trot_duty
    - bound_front_sync
    - bound_hind_sync
    - bound_alternation
    - bound_flight
    dropped: []
    date: '2026-12-24T09:50:51+00:00'
specs:
- name: torque_limit
  group: safety
  mode: null
  formula: G[0,H](max_abs_torque <= tau_max)
  description: No motor exceeds the actuator's peak torque.
  params:
    tau_max:
      value: 18.0
      fit: fixed
  scale:
    value: 4.365179061889648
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
      date: '2026-12-24T09:50:51+00:00'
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
        median: 4.979152679443359
        q05: 3.8744869232177734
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
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:51+00:00'
- name: roll_limit
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: The torso stays level sideways.
  params:
    roll_max:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
- name: pitch_limit
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: The torso stays level front to back.
  params:
    pitch_max:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
- name: com_height_min
  group: safety
  mode: null
  formula: G[0,H](com_height >= z_min)
  description: The centre of mass stays above a minimum height (no crouching or falling).
  params:
    z_min:
      value: 0.2372641831636429
      values:
        walking_trot: 0.2536326050758362
        trot: 0.2372641831636429
        bound: 0.2471551015973091
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: com_height
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:51+00:00'
        per_regime:
          walking_trot: 0.2536326050758362
          trot: 0.2372641831636429
          bound: 0.2471551015973091
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.006655886769294739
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
      date: '2026-12-24T09:50:51+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0028077661991119385
    q05: -0.002202257513999939
    satisfaction: 0.7923555555555556
    samples: 67500
    regimes:
      walking_trot:
        median: 0.004515558481216431
        q05: -0.0013052120804786678
        satisfaction: 0.8264444444444444
        samples: 22500
      trot:
        median: 0.003895111382007599
        q05: -0.0018293261528015137
        satisfaction: 0.85
        samples: 22500
      bound:
        median: 0.001385524868965149
        q05: -0.003351926803588867
        satisfaction: 0.7006222222222223
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:51+00:00'
- name: support_contacts
  group: safety
  mode: null
  formula: G[0,H](contact_count >= n_min)
  description: At least a minimum number of feet support the body.
  params:
    n_min:
      value: 0.0
      values:
        walking_trot: 2.0
        trot: 2.0
        bound: 0.0
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.05
        side: lower
        expression: contact_count
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:51+00:00'
        per_regime:
          walking_trot: 2.0
          trot: 2.0
          bound: 0.0
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: true
  scale:
    value: 1.0
    provenance:
      rule: q05-q95
      statistic: q75 - q25 of the exact robustness on every regime's expert data
      regimes:
      - walking_trot
      - trot
      - bound
      samples: 67500
      data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
      horizon: 10
      warmup: 50
      date: '2026-12-24T09:50:51+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9755111111111111
    samples: 67500
    regimes:
      walking_trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.0
        q05: -1.0
        satisfaction: 0.9265333333333333
        samples: 22500
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:51+00:00'
    flags:
    - at_extreme
- name: vx_tracking
  group: tracking
  mode: null
  formula: G[0,H](vx_rel_error <= eps_vx)
  description: 'The forward velocity follows the command within a share of it: the command-relative error
    |vx_cmd - vx| / max(|vx_cmd|, 0.1 m/s), so one threshold serves slow and fast commands.'
  params:
    eps_vx:
      value: 0.3836158394813531
      values:
        walking_trot: 0.15909013971686353
        trot: 0.18006207942962646
        bound: 0.3836158394813531
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: vx_rel_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:51+00:00'
        per_regime:
          walking_trot: 0.15909013971686353
          trot: 0.18006207942962646
          bound: 0.3836158394813531
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.22810712456703186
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
      date: '2026-12-24T09:50:51+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.07538800686597824
    q05: -0.08391867578029633
    satisfaction: 0.8662222222222222
    samples: 67500
    regimes:
      walking_trot:
        median: 0.03529500216245651
        q05: -0.071870818734169
        satisfaction: 0.8155555555555556
        samples: 22500
      trot:
        median: 0.06825912743806839
        q05: -0.07560226321220398
        satisfaction: 0.8581777777777778
        samples: 22500
      bound:
        median: 0.2918355464935303
        q05: -0.1072462797164917
        satisfaction: 0.9249333333333334
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:51+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_rel_error <= eps_vy)
  description: 'The lateral velocity follows the command within a share of it: the command-relative error
    |vy_cmd - vy| / max(|vy_cmd|, 0.1 m/s). Lateral commands are small (0 in evaluation and in the expert
    data); below 0.1 m/s the error is divided by that floor instead.'
  params:
    eps_vy:
      value: 2.1034563779830933
      values:
        walking_trot: 1.4016851782798767
        trot: 2.1034563779830933
        bound: 0.44747411459684366
      fit: auto
      provenance:
        data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
        quantile: 0.95
        side: upper
        expression: vy_rel_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-24T09:50:51+00:00'
        per_regime:
          walking_trot: 1.4016851782798767
          trot: 2.1034563779830933
          bound: 0.44747411459684366
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.9398883581161499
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
      date: '2026-12-24T09:50:51+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.43441179394721985
    q05: -0.24874281883239746
    satisfaction: 0.8605333333333334
    samples: 67500
    regimes:
      walking_trot:
        median: 0.8327332735061646
        q05: -0.24650442600250244
        satisfaction: 0.8131555555555555
        samples: 22500
      trot:
        median: 1.1960839629173279
        q05: -0.36686253547668457
        satisfaction: 0.8844
        samples: 22500
      bound:
        median: 0.26374751329421997
        q05: -0.1765109896659851
        satisfaction: 0.8840444444444444
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:51+00:00'
- name: walk_duty
  group: pattern
  mode: walking_trot
  formula: G[0,H](duty_walk_min <= duty_factor <= duty_walk_max)
  description: Walking-trot stance fraction stays in the expert's band (long stance, overlapping support).
  params:
    duty_walk_min:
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
        date: '2026-12-24T09:50:51+00:00'
        at_data_extreme: false
    duty_walk_max:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
- name: walk_support
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_3plus >= p3plus_walk_min)
  description: In a walking trot, three or four feet are down for part of every window (double support).
  params:
    p3plus_walk_min:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
- name: walk_no_flight
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_flight <= flight_walk_max)
  description: A walking trot has (almost) no flight phase.
  params:
    flight_walk_max:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
    flags:
    - degenerate
    - at_extreme
- name: trot_diag_support
  group: pattern
  mode: trot
  formula: G[0,H](p_diag2 >= diag2_trot_min)
  description: In a trot, the body is carried on one diagonal pair (FL+HR or FR+HL) much of the time.
  params:
    diag2_trot_min:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
- name: trot_diag_sync
  group: pattern
  mode: trot
  formula: G[0,H](diag_sync_error <= diag_sync_trot_max)
  description: The feet of each diagonal pair land and lift together.
  params:
    diag_sync_trot_max:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
- name: trot_duty
  group: pattern
  mode: trot
  formula: G[0,H](duty_trot_min <= duty_factor <= duty_trot_max)
  description: Trot stance fraction stays in the expert's band.
  params:
    duty_trot_min:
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
        date: '2026-12-24T09:50:51+00:00'
        at_data_extreme: false
    duty_trot_max:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
- name: bound_front_sync
  group: pattern
  mode: bound
  formula: G[0,H](front_sync_error <= front_sync_bound_max)
  description: In a bound, the two front feet land and lift together.
  params:
    front_sync_bound_max:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
- name: bound_hind_sync
  group: pattern
  mode: bound
  formula: G[0,H](hind_sync_error <= hind_sync_bound_max)
  description: In a bound, the two hind feet land and lift together.
  params:
    hind_sync_bound_max:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
    flags:
    - degenerate
- name: bound_alternation
  group: pattern
  mode: bound
  formula: G[0,H](p_front_pair >= front_pair_bound_min and p_hind_pair >= hind_pair_bound_min)
  description: A bound alternates between front-pair-only and hind-pair-only support within every window.
  params:
    front_pair_bound_min:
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
        date: '2026-12-24T09:50:51+00:00'
        at_data_extreme: false
    hind_pair_bound_min:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9622666666666667
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9622666666666667
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:50:51+00:00'
    flags:
    - degenerate
- name: bound_flight
  group: pattern
  mode: bound
  formula: G[0,H](p_flight >= flight_bound_min)
  description: A bound has a share of flight (no foot down) in every window.
  params:
    flight_bound_min:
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
        date: '2026-12-24T09:50:51+00:00'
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
      date: '2026-12-24T09:50:51+00:00'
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
    date: '2026-12-24T09:50:51+00:00'
    flags:
    - at_extreme
