specloco_spec_set: 1
name: human-ga-fitted
setting: ga
description: 'Hand-written gait-agnostic spec set (the paper''s Human-STL baseline), following the examples
  of paper section III-A: motor torque limit (fixed at the 18 N·m actuator limit), roll and pitch bounds,
  minimum centre-of-mass height, minimum number of support contacts, forward and lateral velocity tracking
  relative to the command (the error divided by max(|command|, 0.1 m/s), so one threshold serves slow
  and fast commands; the forward velocity averaged over the signal window, about one stride). Thresholds
  are symbolic and fitted from expert data (`specloco fit`).


  Fitted and filtered from scripted-expert data (50 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: human
  author: specloco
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
    date: '2026-12-24T14:19:29+00:00'
  filter:
    rule: median >= 0
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
    dropped: []
    date: '2026-12-24T14:19:31+00:00'
  reward_defaults:
    alphas.tracking: 10.0
    weights.tracking: 2.0
    termination_penalty: 2.133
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T14:19:31+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:19:31+00:00'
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
        date: '2026-12-24T14:19:29+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T14:19:31+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:19:31+00:00'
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
        date: '2026-12-24T14:19:29+00:00'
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
      date: '2026-12-24T14:19:31+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:19:31+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:19:29+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T14:19:31+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:19:31+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:19:29+00:00'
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
      date: '2026-12-24T14:19:31+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:19:31+00:00'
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
      value: 0.10135901719331741
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:19:29+00:00'
        at_data_extreme: false
  scale:
    value: 0.02635558694601059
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
      date: '2026-12-24T14:19:31+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.06963 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.06963353604078293
    q05: 0.0
    satisfaction: 0.9500571428571428
    samples: 52500
    regimes:
      walking_trot:
        median: 0.07405050098896027
        q05: 0.04250572994351387
        satisfaction: 0.9959428571428571
        samples: 17500
      trot:
        median: 0.054764777421951294
        q05: -0.03255244344472885
        satisfaction: 0.8542285714285714
        samples: 17500
      bound:
        median: 0.07140418142080307
        q05: 0.04154784232378006
        satisfaction: 1.0
        samples: 17500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 150
    date: '2026-12-24T14:19:31+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_rel_error <= eps_vy)
  description: 'The lateral velocity follows the command within a share of it: the command-relative error
    |vy_cmd - vy| / max(|vy_cmd|, 0.1 m/s). Lateral commands are small (0 in evaluation and in the expert
    data); below 0.1 m/s the error is divided by that floor instead.'
  params:
    eps_vy:
      value: 2.092112529277796
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:19:29+00:00'
        at_data_extreme: false
  scale:
    value: 0.8868862390518188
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
      date: '2026-12-24T14:19:31+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 1.586 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 1.5862535238265991
    q05: 1.1920929286778938e-08
    satisfaction: 0.95
    samples: 52500
    regimes:
      walking_trot:
        median: 1.5338716506958008
        q05: 0.4345717430114746
        satisfaction: 1.0
        samples: 17500
      trot:
        median: 1.0146456956863403
        q05: -0.46668076515197754
        satisfaction: 0.85
        samples: 17500
      bound:
        median: 1.874203085899353
        q05: 1.4169330596923828
        satisfaction: 1.0
        samples: 17500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 150
    date: '2026-12-24T14:19:31+00:00'
