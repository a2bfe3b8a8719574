specloco_spec_set: 1
name: human-ga-fitted
setting: ga
description: 'Hand-written gait-agnostic spec set (the paper''s Human-STL baseline), following the examples
  of paper section III-A: motor torque limit (fixed at the 18 N·m actuator limit), roll and pitch bounds,
  minimum centre-of-mass height, minimum number of support contacts, forward and lateral velocity tracking
  relative to the command (the error divided by max(|command|, 0.1 m/s), so one threshold serves slow
  and fast commands). Thresholds are symbolic and fitted from expert data (`specloco fit`).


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
    date: '2026-12-24T10:46:58+00:00'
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
    dropped: []
    date: '2026-12-24T10:46:59+00:00'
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
      date: '2026-12-24T10:46:59+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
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
    date: '2026-12-24T10:46:59+00:00'
- name: roll_limit
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: The torso stays level sideways.
  params:
    roll_max:
      value: 0.15149103105068207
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
        over: worst over steps t-10..t-0
        date: '2026-12-24T10:46:58+00:00'
        at_data_extreme: false
  scale:
    value: 0.05496544390916824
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
      date: '2026-12-24T10:46:59+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1174 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.11739832162857056
    q05: 0.0
    satisfaction: 0.9500888888888889
    samples: 67500
    regimes:
      walking_trot:
        median: 0.0955456867814064
        q05: -0.016566500067710876
        satisfaction: 0.8502666666666666
        samples: 22500
      trot:
        median: 0.09396911412477493
        q05: 0.05366656184196472
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 0.1422109454870224
        q05: 0.12028834968805313
        satisfaction: 1.0
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T10:46:59+00:00'
- name: pitch_limit
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: The torso stays level front to back.
  params:
    pitch_max:
      value: 0.12696179747581482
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
        over: worst over steps t-10..t-0
        date: '2026-12-24T10:46:58+00:00'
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
      date: '2026-12-24T10:46:59+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.07419 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.07418732345104218
    q05: 0.0
    satisfaction: 0.9500592592592593
    samples: 67500
    regimes:
      walking_trot:
        median: 0.08563605695962906
        q05: 0.04298535734415054
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.09849274158477783
        q05: 0.06307142972946167
        satisfaction: 0.9994222222222222
        samples: 22500
      bound:
        median: 0.0090721994638443
        q05: -0.011228904128074646
        satisfaction: 0.8507555555555556
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T10:46:59+00:00'
- name: com_height_min
  group: safety
  mode: null
  formula: G[0,H](com_height >= z_min)
  description: The centre of mass stays above a minimum height (no crouching or falling).
  params:
    z_min:
      value: 0.23695100843906403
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
        over: worst over steps t-10..t-0
        date: '2026-12-24T10:46:58+00:00'
        at_data_extreme: false
  scale:
    value: 0.010703012347221375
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
      date: '2026-12-24T10:46:59+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.01174 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.011744379997253418
    q05: 0.0
    satisfaction: 0.9500444444444445
    samples: 67500
    regimes:
      walking_trot:
        median: 0.021197155117988586
        q05: 0.015376384556293489
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.004208289086818695
        q05: -0.0015161484479904175
        satisfaction: 0.8718222222222223
        samples: 22500
      bound:
        median: 0.011589616537094116
        q05: 0.0068521648645401
        satisfaction: 0.9783111111111111
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T10:46:59+00:00'
- name: support_contacts
  group: safety
  mode: null
  formula: G[0,H](contact_count >= n_min)
  description: At least a minimum number of feet support the body.
  params:
    n_min:
      value: 0.0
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
        over: worst over steps t-10..t-0
        date: '2026-12-24T10:46:58+00:00'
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
      date: '2026-12-24T10:46:59+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 2 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 2.0
    q05: 0.0
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 2.0
        q05: 2.0
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 2.0
        q05: 1.0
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
    date: '2026-12-24T10:46:59+00:00'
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
      value: 0.31929180771112364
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
        over: worst over steps t-10..t-0
        date: '2026-12-24T10:46:58+00:00'
        at_data_extreme: false
  scale:
    value: 0.06416347622871399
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
      date: '2026-12-24T10:46:59+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.2088 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.20883191376924515
    q05: -7.45058054679303e-09
    satisfaction: 0.95
    samples: 67500
    regimes:
      walking_trot:
        median: 0.19549664855003357
        q05: 0.08833083510398865
        satisfaction: 0.9782222222222222
        samples: 22500
      trot:
        median: 0.20748883485794067
        q05: 0.0636274516582489
        satisfaction: 0.9684444444444444
        samples: 22500
      bound:
        median: 0.22751149535179138
        q05: -0.1715703308582306
        satisfaction: 0.9033333333333333
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T10:46:59+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_rel_error <= eps_vy)
  description: 'The lateral velocity follows the command within a share of it: the command-relative error
    |vy_cmd - vy| / max(|vy_cmd|, 0.1 m/s). Lateral commands are small (0 in evaluation and in the expert
    data); below 0.1 m/s the error is divided by that floor instead.'
  params:
    eps_vy:
      value: 1.960769772529602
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
        over: worst over steps t-10..t-0
        date: '2026-12-24T10:46:58+00:00'
        at_data_extreme: false
  scale:
    value: 0.7613142132759094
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
      date: '2026-12-24T10:46:59+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 1.483 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 1.4825270175933838
    q05: 0.0
    satisfaction: 0.9500296296296297
    samples: 67500
    regimes:
      walking_trot:
        median: 1.3918178081512451
        q05: 0.3125801086425781
        satisfaction: 0.9994666666666666
        samples: 22500
      trot:
        median: 1.0533972382545471
        q05: -0.5095492601394653
        satisfaction: 0.8506222222222222
        samples: 22500
      bound:
        median: 1.7770432233810425
        q05: 1.3367846012115479
        satisfaction: 1.0
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T10:46:59+00:00'
