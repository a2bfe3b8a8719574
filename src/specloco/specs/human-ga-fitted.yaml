specloco_spec_set: 1
name: human-ga-fitted
setting: ga
description: 'Hand-written gait-agnostic spec set (the paper''s Human-STL baseline), following the examples
  of paper section III-A: motor torque limit (fixed at the 18 N·m actuator limit), roll and pitch bounds,
  minimum centre-of-mass height, minimum number of support contacts, forward and lateral velocity tracking.
  Thresholds are symbolic and fitted from expert data (`specloco fit`).


  Fitted and filtered from scripted-expert data (16 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: human
  author: specloco
  fit:
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    data_path: /tmp/tmpy055p6bm/data-ga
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
    date: '2026-12-12T18:41:43+00:00'
  filter:
    rule: median >= 0
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    data_path: /tmp/tmpy055p6bm/data-ga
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
    date: '2026-12-12T18:41:43+00:00'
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
    date: '2026-12-12T18:41:43+00:00'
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
        date: '2026-12-12T18:41:43+00:00'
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
    date: '2026-12-12T18:41:43+00:00'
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
        date: '2026-12-12T18:41:43+00:00'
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
    date: '2026-12-12T18:41:43+00:00'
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
        date: '2026-12-12T18:41:43+00:00'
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
    date: '2026-12-12T18:41:43+00:00'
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
        date: '2026-12-12T18:41:43+00:00'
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
    date: '2026-12-12T18:41:43+00:00'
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
        date: '2026-12-12T18:41:43+00:00'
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
    date: '2026-12-12T18:41:43+00:00'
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
        date: '2026-12-12T18:41:43+00:00'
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
    date: '2026-12-12T18:41:43+00:00'
