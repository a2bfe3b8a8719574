specloco_spec_set: 1
name: human-mg-fitted
setting: mg
description: 'Hand-written gait-aware (multi-gait) spec set (the paper''s Human-STL baseline): the shared
  safety and tracking specs of human-ga (torque limit fixed at the 18 N·m actuator limit, roll and pitch
  bounds, minimum centre-of-mass height, minimum support contacts, vx/vy tracking) plus contact-pattern
  specs per gait regime: walking-trot (support and duty factor), trot (diagonal-pair support and synchronisation),
  bound (front-pair and hind-pair synchronisation, front/hind alternation, flight share). Thresholds are
  symbolic and fitted per regime from expert data (`specloco fit`).


  Fitted and filtered from scripted-expert data (16 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: human
  author: specloco
  fit:
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    data_path: /tmp/tmpy055p6bm/data-mg
    expert:
      id: scripted
      params_file: scripted_params.json
      params_sha256: 658c6f7dc7004b23910c1f7d3557d80143954d762439fdf450cd1bdfb8d15e6a
      gait: from |vx_cmd| (0.7 / 1.7 m/s)
    regimes:
      walking_trot: 16
      trot: 16
      bound: 16
    upper_q: 0.95
    lower_q: 0.05
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
  filter:
    rule: median >= 0
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    data_path: /tmp/tmpy055p6bm/data-mg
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
    date: '2026-12-12T18:43:16+00:00'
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
    reason: 'kept: median robustness 0 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 1.0
    samples: 21600
    regimes:
      walking_trot:
        median: 5.182952880859375
        q05: 3.986707973480225
        satisfaction: 1.0
        samples: 7200
      trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 7200
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
- name: roll_limit
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: The torso stays level sideways.
  params:
    roll_max:
      value: 0.11939155347645282
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: abs(roll)
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.07835 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.07834948599338531
    q05: -0.0433335080742836
    satisfaction: 0.8674074074074074
    samples: 21600
    regimes:
      walking_trot:
        median: 0.01722722500562668
        q05: -0.05210108309984207
        satisfaction: 0.6126388888888888
        samples: 7200
      trot:
        median: 0.05823392979800701
        q05: 0.01989094130694868
        satisfaction: 0.9895833333333334
        samples: 7200
      bound:
        median: 0.1092587485909462
        q05: 0.08602816909551621
        satisfaction: 1.0
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
- name: pitch_limit
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: The torso stays level front to back.
  params:
    pitch_max:
      value: 0.11042063049972056
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: abs(pitch)
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.04841 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.04841093719005585
    q05: -0.016771897673606873
    satisfaction: 0.7197222222222223
    samples: 21600
    regimes:
      walking_trot:
        median: 0.05529266968369484
        q05: 0.024720314145088195
        satisfaction: 1.0
        samples: 7200
      trot:
        median: 0.0824054479598999
        q05: 0.03905610740184784
        satisfaction: 0.9983333333333333
        samples: 7200
      bound:
        median: -0.007483251392841339
        q05: -0.029204070568084717
        satisfaction: 0.16083333333333333
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
- name: com_height_min
  group: safety
  mode: null
  formula: G[0,H](com_height >= z_min)
  description: The centre of mass stays above a minimum height (no crouching or falling).
  params:
    z_min:
      value: 0.2398352086544037
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: com_height
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.008798 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.008798345923423767
    q05: -0.0027249902486801147
    satisfaction: 0.8661111111111112
    samples: 21600
    regimes:
      walking_trot:
        median: 0.022163212299346924
        q05: 0.012568295001983643
        satisfaction: 1.0
        samples: 7200
      trot:
        median: 0.0015177726745605469
        q05: -0.0038986898958683004
        satisfaction: 0.6265277777777778
        samples: 7200
      bound:
        median: 0.008701086044311523
        q05: 0.004123866558074951
        satisfaction: 0.9718055555555556
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: contact_count
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.0
    q05: -2.0
    satisfaction: 0.675324074074074
    samples: 21600
    regimes:
      walking_trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 7200
      trot:
        median: 0.0
        q05: -1.0
        satisfaction: 0.8944444444444445
        samples: 7200
      bound:
        median: -2.0
        q05: -2.0
        satisfaction: 0.13152777777777777
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
- name: vx_tracking
  group: tracking
  mode: null
  formula: G[0,H](abs(vx - vx_cmd) <= eps_vx)
  description: The forward velocity follows the command.
  params:
    eps_vx:
      value: 0.24043538868427256
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: abs(vx - vx_cmd)
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1258 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.12575110793113708
    q05: -0.13430264592170715
    satisfaction: 0.8801388888888889
    samples: 21600
    regimes:
      walking_trot:
        median: 0.17614540457725525
        q05: 0.13147619366645813
        satisfaction: 1.0
        samples: 7200
      trot:
        median: 0.12077096104621887
        q05: -0.03359934687614441
        satisfaction: 0.9205555555555556
        samples: 7200
      bound:
        median: 0.05751052498817444
        q05: -0.6473437547683716
        satisfaction: 0.7198611111111111
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](abs(vy - vy_cmd) <= eps_vy)
  description: The lateral velocity follows the command.
  params:
    eps_vy:
      value: 0.15645988807082173
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: abs(vy - vy_cmd)
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1016 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.10156000405550003
    q05: -0.0280781090259552
    satisfaction: 0.865
    samples: 21600
    regimes:
      walking_trot:
        median: 0.06032446771860123
        q05: -0.011703014373779297
        satisfaction: 0.8123611111111111
        samples: 7200
      trot:
        median: 0.0633927434682846
        q05: -0.07916806638240814
        satisfaction: 0.7826388888888889
        samples: 7200
      bound:
        median: 0.1354193091392517
        q05: 0.09754105284810068
        satisfaction: 1.0
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - walking_trot
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
    duty_walk_max:
      value: 0.8374999761581421
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - walking_trot
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 7200 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.0
    q05: -0.025000035762786865
    satisfaction: 0.55
    samples: 7200
    regimes:
      walking_trot:
        median: 0.0
        q05: -0.025000035762786865
        satisfaction: 0.55
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: p_3plus
        regimes:
        - walking_trot
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 7200 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.050000011920928955
    q05: 0.0
    satisfaction: 0.9831944444444445
    samples: 7200
    regimes:
      walking_trot:
        median: 0.050000011920928955
        q05: 0.0
        satisfaction: 0.9831944444444445
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: p_flight
        regimes:
        - walking_trot
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 7200 expert samples (walking_trot)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 1.0
    samples: 7200
    regimes:
      walking_trot:
        median: 0.0
        q05: 0.0
        satisfaction: 1.0
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: p_diag2
        regimes:
        - trot
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 7200 expert samples (trot)'
    rule: median >= 0
    median: 0.04999995231628418
    q05: -0.050000011920928955
    satisfaction: 0.9265277777777777
    samples: 7200
    regimes:
      trot:
        median: 0.04999995231628418
        q05: -0.050000011920928955
        satisfaction: 0.9265277777777777
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
- name: trot_diag_sync
  group: pattern
  mode: trot
  formula: G[0,H](diag_sync_error <= diag_sync_trot_max)
  description: The feet of each diagonal pair land and lift together.
  params:
    diag_sync_trot_max:
      value: 0.22624999433754056
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: diag_sync_error
        regimes:
        - trot
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05125 >= 0 on 7200 expert samples (trot)'
    rule: median >= 0
    median: 0.051249995827674866
    q05: -0.04875001311302185
    satisfaction: 0.8480555555555556
    samples: 7200
    regimes:
      trot:
        median: 0.051249995827674866
        q05: -0.04875001311302185
        satisfaction: 0.8480555555555556
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: duty_factor
        regimes:
        - trot
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
    duty_trot_max:
      value: 0.6000000238418579
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: duty_factor
        regimes:
        - trot
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0125 >= 0 on 7200 expert samples (trot)'
    rule: median >= 0
    median: 0.012499988079071045
    q05: -0.01250004768371582
    satisfaction: 0.8579166666666667
    samples: 7200
    regimes:
      trot:
        median: 0.012499988079071045
        q05: -0.01250004768371582
        satisfaction: 0.8579166666666667
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: front_sync_error
        regimes:
        - bound
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 7200 expert samples (bound)'
    rule: median >= 0
    median: 0.05000000074505806
    q05: 0.0
    satisfaction: 0.9630555555555556
    samples: 7200
    regimes:
      bound:
        median: 0.05000000074505806
        q05: 0.0
        satisfaction: 0.9630555555555556
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: hind_sync_error
        regimes:
        - bound
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 7200 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9751388888888889
    samples: 7200
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9751388888888889
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: p_front_pair
        regimes:
        - bound
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
    hind_pair_bound_min:
      value: 0.20000000298023224
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: p_hind_pair
        regimes:
        - bound
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 7200 expert samples (bound)'
    rule: median >= 0
    median: 0.0
    q05: 0.0
    satisfaction: 0.9513888888888888
    samples: 7200
    regimes:
      bound:
        median: 0.0
        q05: 0.0
        satisfaction: 0.9513888888888888
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: p_flight
        regimes:
        - bound
        samples: 7200
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:43:16+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05 >= 0 on 7200 expert samples (bound)'
    rule: median >= 0
    median: 0.05000000074505806
    q05: 0.0
    satisfaction: 1.0
    samples: 7200
    regimes:
      bound:
        median: 0.05000000074505806
        q05: 0.0
        satisfaction: 1.0
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:43:16+00:00'
