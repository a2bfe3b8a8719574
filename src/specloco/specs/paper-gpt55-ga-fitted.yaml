specloco_spec_set: 1
name: paper-gpt55-ga-fitted
setting: ga
description: 'Imported from gpt55_gait_agnostic.json: 6 specs, 0 predicates not mapped (see the import
  report).


  Fitted and filtered from scripted-expert data (50 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: llm-import
  source_file: gpt55_gait_agnostic.json
  source_sha256: 0c31caf652a9b07b8e3c24aad8cb8f0e6b55714e48fa7f4fac84a2269a761bfb
  import_counts:
    mapped: 6
    approximate: 0
    unmapped: 0
    duplicate: 6
  unmapped: []
  llm_warnings:
  - The STL template assumes velocity errors e_vx, e_vy, and e_wz are precomputed as nonnegative scalar
    signals.
  - The body_tilt_angle signal is assumed to be a nonnegative scalar summary of roll and pitch, for example
    max(|roll|, |pitch|).
  - The contact-count bounds should be tuned to the desired gait. For trotting, n_contact_min = 1 or 2
    and n_contact_max = 4 are common starting choices, but overly strict bounds may conflict with transient
    maneuvers or high-speed commands.
  - More detailed gait specifications using periodic contact, pair synchronization, duty factor, or phase
    offset may be useful, but they require reliable gait phase or foot-contact event signals. They are
    omitted here to keep the template simple and unambiguous under the allowed grammar.
  - Use H equal to approximately 2 to 3 nominal gait cycles, i.e., H = N_gait*T_gait with N_gait in [2,3].
    For Barkour-style trotting in MuJoCo, a practical starting point is H around 0.6 to 1.0 seconds, then
    tune based on the controller frequency and observed gait period.
  model: gpt-5.5 (gpt-5.5-2026-04-23)
  origin: 'the paper''s published GPT-5.5 outputs (M-Atasever/llm-stl-locomotion), recorded byte for byte
    as gpt55_gait_agnostic.json; regenerate with: specloco llm import gpt55_gait_agnostic.json --setting
    ga --name paper-gpt55-ga --out paper-gpt55-ga.yaml'
  importer: specloco 0.1.0 (specloco llm import)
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
    date: '2026-12-24T13:44:13+00:00'
  filter:
    rule: median >= 0
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    horizon: 10
    warmup: 50
    tracking_warmup: 150
    kept:
    - forward_velocity_tracking
    - lateral_velocity_tracking
    - yaw_rate_tracking
    - base_height_bounds
    - body_tilt_bound
    - stance_contact_count_bounds
    dropped: []
    date: '2026-12-24T13:44:13+00:00'
  reward_defaults:
    weights.tracking: 3.0
    termination_penalty: 2.667
specs:
- name: forward_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vx_error <= eps_vx)
  description: 'Encourages the robot to track the commanded forward velocity with bounded error. [imported
    from stl_specifications.specification_group_1.predicates[0]: e_vx <= eps_vx]'
  params:
    eps_vx:
      value: 0.23023438453674316
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
        quantile: 0.95
        side: upper
        expression: vx_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 52500
        horizon: 10
        warmup: 150
        from_step: 150
        over: worst over steps t-10..t-0
        date: '2026-12-24T13:44:13+00:00'
        at_data_extreme: false
  scale:
    value: 0.08777770400047302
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
      date: '2026-12-24T13:44:13+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1246 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.12459397315979004
    q05: 0.0
    satisfaction: 0.9500571428571428
    samples: 52500
    regimes:
      walking_trot:
        median: 0.1766524612903595
        q05: 0.13325458765029907
        satisfaction: 1.0
        samples: 17500
      trot:
        median: 0.12187027931213379
        q05: -0.011072516441345215
        satisfaction: 0.932
        samples: 17500
      bound:
        median: 0.08254903554916382
        q05: -0.015674948692321777
        satisfaction: 0.9181714285714285
        samples: 17500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 150
    date: '2026-12-24T13:44:13+00:00'
- name: lateral_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_error <= eps_vy)
  description: 'Encourages accurate lateral velocity tracking and prevents excessive sideways drift. [imported
    from stl_specifications.specification_group_1.predicates[1]: e_vy <= eps_vy]'
  params:
    eps_vy:
      value: 0.20921125933527893
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
        quantile: 0.95
        side: upper
        expression: vy_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 52500
        horizon: 10
        warmup: 150
        from_step: 150
        over: worst over steps t-10..t-0
        date: '2026-12-24T13:44:13+00:00'
        at_data_extreme: false
  scale:
    value: 0.08868861943483353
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
      date: '2026-12-24T13:44:13+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1586 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.15862536430358887
    q05: 7.450580928649035e-10
    satisfaction: 0.95
    samples: 52500
    regimes:
      walking_trot:
        median: 0.1533871591091156
        q05: 0.04345718026161194
        satisfaction: 1.0
        samples: 17500
      trot:
        median: 0.10146457701921463
        q05: -0.04666808247566223
        satisfaction: 0.85
        samples: 17500
      bound:
        median: 0.1874203085899353
        q05: 0.1416933238506317
        satisfaction: 1.0
        samples: 17500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 150
    date: '2026-12-24T13:44:13+00:00'
- name: yaw_rate_tracking
  group: tracking
  mode: null
  formula: G[0,H](wz_error <= eps_wz)
  description: 'Encourages the robot to track the commanded angular yaw velocity. [imported from stl_specifications.specification_group_1.predicates[2]:
    e_wz <= eps_wz]'
  params:
    eps_wz:
      value: 0.8994917273521423
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
        quantile: 0.95
        side: upper
        expression: wz_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 52500
        horizon: 10
        warmup: 150
        from_step: 150
        over: worst over steps t-10..t-0
        date: '2026-12-24T13:44:13+00:00'
        at_data_extreme: false
  scale:
    value: 0.2520255446434021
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
      date: '2026-12-24T13:44:13+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.6842 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.6842390894889832
    q05: 0.0
    satisfaction: 0.9501714285714286
    samples: 52500
    regimes:
      walking_trot:
        median: 0.5389367341995239
        q05: -0.08341819047927856
        satisfaction: 0.8525714285714285
        samples: 17500
      trot:
        median: 0.6132383942604065
        q05: 0.45589494705200195
        satisfaction: 0.9979428571428571
        samples: 17500
      bound:
        median: 0.8272138237953186
        q05: 0.67398501932621
        satisfaction: 1.0
        samples: 17500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 150
    date: '2026-12-24T13:44:13+00:00'
- name: base_height_bounds
  group: safety
  mode: null
  formula: G[0,H](z_min <= base_height <= z_max)
  description: 'Keeps the robot body within a safe height range, discouraging collapse, excessive crouching,
    or unrealistic jumping. [imported from stl_specifications.specification_group_2.predicates[0]: z_min
    <= z_base <= z_max]'
  params:
    z_max:
      value: 0.28126446902751917
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:44:13+00:00'
        at_data_extreme: false
    z_min:
      value: 0.23936322331428528
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T13:44:13+00:00'
        at_data_extreme: false
  scale:
    value: 0.008644670248031616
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
      date: '2026-12-24T13:44:13+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.01017 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.010168120265007019
    q05: -0.0018772453069686881
    satisfaction: 0.9010666666666667
    samples: 67500
    regimes:
      walking_trot:
        median: 0.011998653411865234
        q05: -0.002976970374584198
        satisfaction: 0.8589333333333333
        samples: 22500
      trot:
        median: 0.004535838961601257
        q05: -0.0016202479600906372
        satisfaction: 0.8708
        samples: 22500
      bound:
        median: 0.011791735887527466
        q05: 0.004419925808906555
        satisfaction: 0.9734666666666667
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:44:13+00:00'
- name: body_tilt_bound
  group: safety
  mode: null
  formula: G[0,H](tilt <= theta_max)
  description: 'Encourages stable upright locomotion by penalizing excessive roll or pitch. [imported
    from stl_specifications.specification_group_2.predicates[1]: body_tilt_angle <= theta_max]'
  params:
    theta_max:
      value: 0.156950443983078
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
        quantile: 0.95
        side: upper
        expression: tilt
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-24T13:44:13+00:00'
        at_data_extreme: false
  scale:
    value: 0.07205754518508911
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
      date: '2026-12-24T13:44:13+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.07165 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.07165088504552841
    q05: 0.0
    satisfaction: 0.9500740740740741
    samples: 67500
    regimes:
      walking_trot:
        median: 0.09982195496559143
        q05: -0.011107087135314941
        satisfaction: 0.8780888888888889
        samples: 22500
      trot:
        median: 0.09786185622215271
        q05: 0.05875937640666962
        satisfaction: 0.9995111111111111
        samples: 22500
      bound:
        median: 0.03906084597110748
        q05: 0.018759742379188538
        satisfaction: 0.9726222222222223
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:44:13+00:00'
- name: stance_contact_count_bounds
  group: safety
  mode: null
  formula: G[0,H](n_contact_min <= contact_count <= n_contact_max)
  description: 'Encourages feasible quadruped locomotion by maintaining a reasonable number of feet in
    contact with the ground. [imported from stl_specifications.specification_group_2.predicates[2]: n_contact_min
    <= n_stance_contacts <= n_contact_max]'
  params:
    n_contact_max:
      value: 4.0
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
        quantile: 0.95
        side: upper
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
        date: '2026-12-24T13:44:13+00:00'
        at_data_extreme: true
    n_contact_min:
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
        date: '2026-12-24T13:44:13+00:00'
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
      data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
      horizon: 10
      warmup: 50
      date: '2026-12-24T13:44:13+00:00'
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
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T13:44:13+00:00'
    flags:
    - at_extreme
