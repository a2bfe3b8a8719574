specloco_spec_set: 1
name: human-ga-fitted
setting: ga
description: 'Hand-written gait-agnostic spec set (the paper''s Human-STL baseline), following the examples
  of paper section III-A: motor torque limit (fixed at the 18 N·m actuator limit), roll and pitch bounds,
  minimum centre-of-mass height, minimum number of support contacts, forward and lateral velocity tracking.
  Thresholds are symbolic and fitted from expert data (`specloco fit`).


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
    date: '2026-12-16T15:52:46+00:00'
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
    dropped: []
    date: '2026-12-16T15:52:46+00:00'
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
    reason: 'kept: median robustness 0 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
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
    date: '2026-12-16T15:52:46+00:00'
- name: roll_limit
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: The torso stays level sideways.
  params:
    roll_max:
      value: 0.09962406791746616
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
        date: '2026-12-16T15:52:46+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0658 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.06580261886119843
    q05: -0.05201062560081482
    satisfaction: 0.8761777777777778
    samples: 67500
    regimes:
      walking_trot:
        median: 0.044950127601623535
        q05: -0.06857474148273468
        satisfaction: 0.6715111111111111
        samples: 22500
      trot:
        median: 0.04224119335412979
        q05: 0.0013465285301208496
        satisfaction: 0.9570222222222222
        samples: 22500
      bound:
        median: 0.09055159240961075
        q05: 0.06919064372777939
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:46+00:00'
- name: pitch_limit
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: The torso stays level front to back.
  params:
    pitch_max:
      value: 0.11041866987943649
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
        date: '2026-12-16T15:52:46+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05806 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.058064332231879234
    q05: -0.016607962548732758
    satisfaction: 0.719037037037037
    samples: 67500
    regimes:
      walking_trot:
        median: 0.06900734454393387
        q05: 0.02642282098531723
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.08194679766893387
        q05: 0.04642001539468765
        satisfaction: 0.9973333333333333
        samples: 22500
      bound:
        median: -0.007477637380361557
        q05: -0.02827409654855728
        satisfaction: 0.15977777777777777
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:46+00:00'
- name: com_height_min
  group: safety
  mode: null
  formula: G[0,H](com_height >= z_min)
  description: The centre of mass stays above a minimum height (no crouching or falling).
  params:
    z_min:
      value: 0.2390960156917572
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
        date: '2026-12-16T15:52:46+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.009544 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.009544312953948975
    q05: -0.0021450072526931763
    satisfaction: 0.877362962962963
    samples: 67500
    regimes:
      walking_trot:
        median: 0.019087672233581543
        q05: 0.013231377303600312
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.002116277813911438
        q05: -0.003730282187461853
        satisfaction: 0.6593333333333333
        samples: 22500
      bound:
        median: 0.009435370564460754
        q05: 0.004626139998435974
        satisfaction: 0.9727555555555556
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:46+00:00'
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
        date: '2026-12-16T15:52:46+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.0
    q05: -2.0
    satisfaction: 0.6879851851851851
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
        satisfaction: 0.9295111111111111
        samples: 22500
      bound:
        median: -2.0
        q05: -2.0
        satisfaction: 0.13444444444444445
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:46+00:00'
    flags:
    - degenerate
- name: vx_tracking
  group: tracking
  mode: null
  formula: G[0,H](abs(vx - vx_cmd) <= eps_vx)
  description: The forward velocity follows the command.
  params:
    eps_vx:
      value: 0.25007268190383874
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
        date: '2026-12-16T15:52:46+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1357 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.1357307732105255
    q05: -0.14188769459724426
    satisfaction: 0.8980148148148148
    samples: 67500
    regimes:
      walking_trot:
        median: 0.1935253143310547
        q05: 0.1398737132549286
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.1301155984401703
        q05: -0.052024632692337036
        satisfaction: 0.9167111111111111
        samples: 22500
      bound:
        median: 0.08601459860801697
        q05: -0.6365630626678467
        satisfaction: 0.7773333333333333
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:46+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](abs(vy - vy_cmd) <= eps_vy)
  description: The lateral velocity follows the command.
  params:
    eps_vy:
      value: 0.16153506115078925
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
        date: '2026-12-16T15:52:46+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1144 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.11441121995449066
    q05: -0.035283878445625305
    satisfaction: 0.8968592592592592
    samples: 67500
    regimes:
      walking_trot:
        median: 0.10491317510604858
        q05: -0.0032825618982315063
        satisfaction: 0.9254666666666667
        samples: 22500
      trot:
        median: 0.07080155611038208
        q05: -0.08665646985173225
        satisfaction: 0.7651111111111111
        samples: 22500
      bound:
        median: 0.14333172887563705
        q05: 0.10489888489246368
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:46+00:00'
