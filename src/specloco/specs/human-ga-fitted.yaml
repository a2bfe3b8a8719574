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
    date: '2026-12-24T09:49:40+00:00'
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
    date: '2026-12-24T09:49:41+00:00'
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
      date: '2026-12-24T09:49:41+00:00'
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
    date: '2026-12-24T09:49:41+00:00'
- name: roll_limit
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: The torso stays level sideways.
  params:
    roll_max:
      value: 0.09977333247661588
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
        date: '2026-12-24T09:49:40+00:00'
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
      date: '2026-12-24T09:49:41+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.06568 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.0656806230545044
    q05: -0.05171769857406616
    satisfaction: 0.8761777777777778
    samples: 67500
    regimes:
      walking_trot:
        median: 0.04382798820734024
        q05: -0.06828419864177704
        satisfaction: 0.6680444444444444
        samples: 22500
      trot:
        median: 0.04225141555070877
        q05: 0.0019488632678985596
        satisfaction: 0.9604888888888888
        samples: 22500
      bound:
        median: 0.09049324691295624
        q05: 0.06857065111398697
        satisfaction: 1.0
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:49:41+00:00'
- name: pitch_limit
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: The torso stays level front to back.
  params:
    pitch_max:
      value: 0.11040960624814028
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
        date: '2026-12-24T09:49:40+00:00'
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
      date: '2026-12-24T09:49:41+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05764 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.05763513222336769
    q05: -0.016552194952964783
    satisfaction: 0.7194074074074074
    samples: 67500
    regimes:
      walking_trot:
        median: 0.06908386200666428
        q05: 0.02643316239118576
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.08194054663181305
        q05: 0.04651923477649689
        satisfaction: 0.9978666666666667
        samples: 22500
      bound:
        median: -0.007479995489120483
        q05: -0.02778109908103943
        satisfaction: 0.16035555555555556
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:49:41+00:00'
- name: com_height_min
  group: safety
  mode: null
  formula: G[0,H](com_height >= z_min)
  description: The centre of mass stays above a minimum height (no crouching or falling).
  params:
    z_min:
      value: 0.23911531642079353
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
        date: '2026-12-24T09:49:40+00:00'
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
      date: '2026-12-24T09:49:41+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.00958 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.009580075740814209
    q05: -0.002164304256439209
    satisfaction: 0.8776
    samples: 67500
    regimes:
      walking_trot:
        median: 0.019032850861549377
        q05: 0.01321208029985428
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.002043984830379486
        q05: -0.0036804527044296265
        satisfaction: 0.6590666666666667
        samples: 22500
      bound:
        median: 0.009425312280654907
        q05: 0.004687860608100891
        satisfaction: 0.9737333333333333
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:49:41+00:00'
- name: support_contacts
  group: safety
  mode: null
  formula: G[0,H](contact_count >= n_min)
  description: At least a minimum number of feet support the body.
  params:
    n_min:
      value: 2.0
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
        date: '2026-12-24T09:49:40+00:00'
        at_data_extreme: false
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
      date: '2026-12-24T09:49:41+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.0
    q05: -2.0
    satisfaction: 0.6869925925925926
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
        median: -2.0
        q05: -2.0
        satisfaction: 0.13444444444444445
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:49:41+00:00'
    flags:
    - degenerate
- name: vx_tracking
  group: tracking
  mode: null
  formula: G[0,H](vx_rel_error <= eps_vx)
  description: 'The forward velocity follows the command within a share of it: the command-relative error
    |vx_cmd - vx| / max(|vx_cmd|, 0.1 m/s), so one threshold serves slow and fast commands.'
  params:
    eps_vx:
      value: 0.199926995486021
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
        date: '2026-12-24T09:49:40+00:00'
        at_data_extreme: false
  scale:
    value: 0.06416346877813339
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
      date: '2026-12-24T09:49:41+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.08947 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.0894671157002449
    q05: -0.11936480551958079
    satisfaction: 0.8992740740740741
    samples: 67500
    regimes:
      walking_trot:
        median: 0.07613185793161392
        q05: -0.031033962965011597
        satisfaction: 0.9223555555555556
        samples: 22500
      trot:
        median: 0.08812404423952103
        q05: -0.05573734641075134
        satisfaction: 0.9021333333333333
        samples: 22500
      bound:
        median: 0.10814668983221054
        q05: -0.29093512892723083
        satisfaction: 0.8733333333333333
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:49:41+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_rel_error <= eps_vy)
  description: 'The lateral velocity follows the command within a share of it: the command-relative error
    |vy_cmd - vy| / max(|vy_cmd|, 0.1 m/s). Lateral commands are small (0 in evaluation and in the expert
    data); below 0.1 m/s the error is divided by that floor instead.'
  params:
    eps_vy:
      value: 1.6120872616767883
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
        date: '2026-12-24T09:49:40+00:00'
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
      date: '2026-12-24T09:49:41+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 1.134 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 1.1338444948196411
    q05: -0.3486825227737427
    satisfaction: 0.8975111111111111
    samples: 67500
    regimes:
      walking_trot:
        median: 1.0431352853775024
        q05: -0.03610241413116455
        satisfaction: 0.9238666666666666
        samples: 22500
      trot:
        median: 0.7047147154808044
        q05: -0.858231782913208
        satisfaction: 0.7686666666666667
        samples: 22500
      bound:
        median: 1.4283605813980103
        q05: 0.98810213804245
        satisfaction: 1.0
        samples: 22500
    data: b0c2998978147466e8cd62df213c197ae816f577aad00e15c86ae55de6d50c00
    horizon: 10
    warmup: 50
    date: '2026-12-24T09:49:41+00:00'
