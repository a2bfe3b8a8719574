specloco_spec_set: 1
name: human-mg-fitted
setting: mg
description: 'Hand-written gait-aware (multi-gait) spec set (the paper''s Human-STL baseline): the shared
  safety and tracking specs of human-ga (torque limit fixed at the 18 N·m actuator limit, roll and pitch
  bounds, minimum centre-of-mass height, minimum support contacts, vx/vy tracking relative to the command:
  the error divided by max(|command|, 0.1 m/s), vx averaged over the signal window) plus contact-pattern
  specs per gait regime: walking-trot (support and duty factor), trot (diagonal-pair support and synchronisation),
  bound (front-pair and hind-pair synchronisation, front/hind alternation, flight share). Thresholds are
  symbolic and fitted per regime from expert data (`specloco fit`).


  Fitted and filtered from scripted-expert data (50 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: human
  author: specloco
  reward_defaults:
    alphas.tracking: 10.0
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
    date: '2026-12-25T12:12:55+00:00'
  filter:
    rule: median >= 0
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    horizon: 10
    warmup: 50
    tracking_warmup: 150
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
    date: '2026-12-25T12:12:55+00:00'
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
    value: 3.83648681640625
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
      date: '2026-12-25T12:12:55+00:00'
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
        median: 4.9428253173828125
        q05: 1.5254325866699219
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:12:55+00:00'
- name: roll_limit
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: The torso stays level sideways.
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
- name: pitch_limit
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: The torso stays level front to back.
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
- name: com_height_min
  group: safety
  mode: null
  formula: G[0,H](com_height >= z_min)
  description: The centre of mass stays above a minimum height (no crouching or falling).
  params:
    z_min:
      value: 0.23538704216480255
      values:
        walking_trot: 0.23831914737820625
        trot: 0.23538704216480255
        bound: 0.24368467926979065
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T12:12:55+00:00'
        per_regime:
          walking_trot: 0.23831914737820625
          trot: 0.23538704216480255
          bound: 0.24368467926979065
        samples_per_regime:
          walking_trot: 22500
          trot: 22500
          bound: 22500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.008345920592546463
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
      date: '2026-12-25T12:12:55+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.00637093186378479
    q05: 0.0
    satisfaction: 0.9501925925925926
    samples: 67500
    regimes:
      walking_trot:
        median: 0.021115019917488098
        q05: 3.725290298810892e-09
        satisfaction: 0.95
        samples: 22500
      trot:
        median: 0.005767405033111572
        q05: 0.0
        satisfaction: 0.9502222222222222
        samples: 22500
      bound:
        median: 0.004851683974266052
        q05: 0.0
        satisfaction: 0.9503555555555555
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:12:55+00:00'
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
        trot: 1.0
        bound: 0.0
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T12:12:55+00:00'
        per_regime:
          walking_trot: 2.0
          trot: 1.0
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
      date: '2026-12-25T12:12:55+00:00'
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
        median: 1.0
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
    date: '2026-12-25T12:12:55+00:00'
    flags:
    - at_extreme
- name: vx_tracking
  group: tracking
  mode: null
  formula: G[0,H](vx_window_rel_error <= eps_vx)
  description: 'The forward speed the robot keeps follows the command within a share of it: the forward
    velocity averaged over the signal window (about one stride), as an error relative to the command,
    |vx_cmd - mean vx| / max(|vx_cmd|, 0.1 m/s). Averaged, the within-stride surge of a gait is not counted
    as error, so the fitted share is tight and moving smoothly but too slowly (or too fast) violates it;
    relative, one threshold serves slow and fast commands.'
  params:
    eps_vx:
      value: 0.1348524786531925
      values:
        walking_trot: 0.04910836257040499
        trot: 0.1348524786531925
        bound: 0.060525899566709944
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: vx_window_rel_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 52500
        horizon: 10
        warmup: 150
        from_step: 150
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:12:55+00:00'
        per_regime:
          walking_trot: 0.04910836257040499
          trot: 0.1348524786531925
          bound: 0.060525899566709944
        samples_per_regime:
          walking_trot: 17500
          trot: 17500
          bound: 17500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.03418830595910549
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
      date: '2026-12-25T12:12:55+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.03253592923283577
    q05: 1.1175870951432218e-09
    satisfaction: 0.95
    samples: 52500
    regimes:
      walking_trot:
        median: 0.024526692926883698
        q05: 1.1175870904726822e-09
        satisfaction: 0.95
        samples: 17500
      trot:
        median: 0.08749942108988762
        q05: 5.215406419603765e-09
        satisfaction: 0.95
        samples: 17500
      bound:
        median: 0.0308817271143198
        q05: -1.6763806312231367e-09
        satisfaction: 0.95
        samples: 17500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 150
    date: '2026-12-25T12:12:55+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_rel_error <= eps_vy)
  description: 'The lateral velocity follows the command within a share of it: the command-relative error
    |vy_cmd - vy| / max(|vy_cmd|, 0.1 m/s). Lateral commands are small (0 in evaluation and in the expert
    data); below 0.1 m/s the error is divided by that floor instead.'
  params:
    eps_vy:
      value: 2.5587353706359863
      values:
        walking_trot: 0.47123685479164124
        trot: 2.5587353706359863
        bound: 0.6241746753454207
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: vy_rel_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 52500
        horizon: 10
        warmup: 150
        from_step: 150
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:12:55+00:00'
        per_regime:
          walking_trot: 0.47123685479164124
          trot: 2.5587353706359863
          bound: 0.6241746753454207
        samples_per_regime:
          walking_trot: 17500
          trot: 17500
          bound: 17500
        combine: 'per regime (value: the loosest of them)'
        at_data_extreme: false
  scale:
    value: 0.6586727201938629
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
      date: '2026-12-25T12:12:55+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.3558388650417328
    q05: 0.0
    satisfaction: 0.9501142857142857
    samples: 52500
    regimes:
      walking_trot:
        median: 0.1428655982017517
        q05: 0.0
        satisfaction: 0.9501714285714286
        samples: 17500
      trot:
        median: 1.497380256652832
        q05: 0.0
        satisfaction: 0.9501714285714286
        samples: 17500
      bound:
        median: 0.40992069244384766
        q05: -2.0861625662531498e-08
        satisfaction: 0.95
        samples: 17500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 150
    date: '2026-12-25T12:12:55+00:00'
- name: walk_duty
  group: pattern
  mode: walking_trot
  formula: G[0,H](duty_walk_min <= duty_factor <= duty_walk_max)
  description: Walking-trot stance fraction stays in the expert's band (long stance, overlapping support).
  params:
    duty_walk_min:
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
        date: '2026-12-25T12:12:55+00:00'
        at_data_extreme: false
    duty_walk_max:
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
- name: walk_support
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_3plus >= p3plus_walk_min)
  description: In a walking trot, three or four feet are down for part of every window (double support).
  params:
    p3plus_walk_min:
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
- name: trot_diag_sync
  group: pattern
  mode: trot
  formula: G[0,H](diag_sync_error <= diag_sync_trot_max)
  description: The feet of each diagonal pair land and lift together.
  params:
    diag_sync_trot_max:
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
- name: trot_duty
  group: pattern
  mode: trot
  formula: G[0,H](duty_trot_min <= duty_factor <= duty_trot_max)
  description: Trot stance fraction stays in the expert's band.
  params:
    duty_trot_min:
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
        date: '2026-12-25T12:12:55+00:00'
        at_data_extreme: false
    duty_trot_max:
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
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
        date: '2026-12-25T12:12:55+00:00'
        at_data_extreme: false
    hind_pair_bound_min:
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 22500 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9605333333333334
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9605333333333334
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:12:55+00:00'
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
        date: '2026-12-25T12:12:55+00:00'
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
      date: '2026-12-25T12:12:55+00:00'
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
    date: '2026-12-25T12:12:55+00:00'
    flags:
    - at_extreme
