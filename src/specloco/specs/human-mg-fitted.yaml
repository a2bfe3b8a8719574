specloco_spec_set: 1
name: human-mg-fitted
setting: mg
description: 'Hand-written gait-aware (multi-gait) spec set (the paper''s Human-STL baseline): the shared
  safety and tracking specs of human-ga (torque limit fixed at the 18 N·m actuator limit, roll and pitch
  bounds, minimum centre-of-mass height, minimum support contacts, vx/vy tracking) plus contact-pattern
  specs per gait regime: walking-trot (support and duty factor), trot (diagonal-pair support and synchronisation),
  bound (front-pair and hind-pair synchronisation, front/hind alternation, flight share). Thresholds are
  symbolic and fitted per regime from expert data (`specloco fit`).


  Fitted and filtered from scripted-expert data (50 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: human
  author: specloco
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
    date: '2026-12-16T15:53:08+00:00'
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
- name: roll_limit
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: The torso stays level sideways.
  params:
    roll_max:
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
- name: pitch_limit
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: The torso stays level front to back.
  params:
    pitch_max:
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
- name: com_height_min
  group: safety
  mode: null
  formula: G[0,H](com_height >= z_min)
  description: The centre of mass stays above a minimum height (no crouching or falling).
  params:
    z_min:
      value: 0.23725688010454177
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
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
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 0.25363277494907377
          trot: 0.23725688010454177
          bound: 0.24714341387152672
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.01138344407081604
    q05: -0.00030587613582611084
    satisfaction: 0.9416148148148148
    samples: 67500
    regimes:
      walking_trot:
        median: 0.02092680335044861
        q05: 0.015070508420467378
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.003955408930778503
        q05: -0.0018911510705947876
        satisfaction: 0.8490222222222222
        samples: 22500
      bound:
        median: 0.01127450168132782
        q05: 0.0064652711153030396
        satisfaction: 0.9758222222222223
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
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
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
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
        date: '2026-12-16T15:53:08+00:00'
        per_regime:
          walking_trot: 2.0
          trot: 2.0
          bound: 0.0
        combine: loosest of the per-regime quantiles
        at_data_extreme: true
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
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
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
    flags:
    - at_extreme
- name: vx_tracking
  group: tracking
  mode: null
  formula: G[0,H](abs(vx - vx_cmd) <= eps_vx)
  description: The forward velocity follows the command.
  params:
    eps_vx:
      value: 0.6930169999599456
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: abs(vx - vx_cmd)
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
          walking_trot: 0.08297589719295499
          trot: 0.21734519600868224
          bound: 0.6930169999599456
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.5786750912666321
    q05: 0.3010566234588623
    satisfaction: 0.9741925925925926
    samples: 67500
    regimes:
      walking_trot:
        median: 0.6364696025848389
        q05: 0.5828180313110352
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.5730599164962769
        q05: 0.39091968536376953
        satisfaction: 0.9976
        samples: 22500
      bound:
        median: 0.5289589166641235
        q05: -0.1936187744140625
        satisfaction: 0.9249777777777778
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](abs(vy - vy_cmd) <= eps_vy)
  description: The lateral velocity follows the command.
  params:
    eps_vy:
      value: 0.20992786139249803
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: abs(vy - vy_cmd)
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
          walking_trot: 0.1402529381215572
          trot: 0.20992786139249803
          bound: 0.042393358796834944
        combine: loosest of the per-regime quantiles
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept in every mode: median robustness >= 0 on each regime''s expert data (walking_trot, trot,
      bound)'
    rule: median >= 0
    median: 0.1628040224313736
    q05: 0.01310892403125763
    satisfaction: 0.9608888888888889
    samples: 67500
    regimes:
      walking_trot:
        median: 0.15330597758293152
        q05: 0.04511024057865143
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.11919435858726501
        q05: -0.03826366737484931
        satisfaction: 0.8826666666666667
        samples: 22500
      bound:
        median: 0.19172453135252
        q05: 0.15329168736934662
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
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
    duty_walk_max:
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
    duty_trot_max:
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
    hind_pair_bound_min:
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
    satisfaction: 0.9610222222222222
    samples: 22500
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9610222222222222
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:53:08+00:00'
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
