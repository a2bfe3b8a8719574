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
    date: '2026-12-25T11:56:34+00:00'
  filter:
    rule: median >= 0
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
    date: '2026-12-25T11:56:34+00:00'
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
      value: 0.23029553890228271
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:56:34+00:00'
        at_data_extreme: false
  scale:
    value: 0.09253446012735367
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
      date: '2026-12-25T11:56:34+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1257 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.12574875354766846
    q05: 0.0
    satisfaction: 0.9500761904761905
    samples: 52500
    regimes:
      walking_trot:
        median: 0.18339955806732178
        q05: 0.1516373932361603
        satisfaction: 1.0
        samples: 17500
      trot:
        median: 0.12137818336486816
        q05: -0.011011838912963867
        satisfaction: 0.9317714285714286
        samples: 17500
      bound:
        median: 0.08273482322692871
        q05: -0.016666769981384277
        satisfaction: 0.9184571428571429
        samples: 17500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 150
    date: '2026-12-25T11:56:34+00:00'
- name: lateral_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_error <= eps_vy)
  description: 'Encourages accurate lateral velocity tracking and prevents excessive sideways drift. [imported
    from stl_specifications.specification_group_1.predicates[1]: e_vy <= eps_vy]'
  params:
    eps_vy:
      value: 0.20802225172519684
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:56:34+00:00'
        at_data_extreme: false
  scale:
    value: 0.04554136097431183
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
      date: '2026-12-25T11:56:34+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.1724 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.1724160984158516
    q05: 0.0
    satisfaction: 0.9501714285714286
    samples: 52500
    regimes:
      walking_trot:
        median: 0.17518512904644012
        q05: 0.16089856624603271
        satisfaction: 1.0
        samples: 17500
      trot:
        median: 0.10188673436641693
        q05: -0.04785127937793732
        satisfaction: 0.8505142857142857
        samples: 17500
      bound:
        median: 0.1865968555212021
        q05: 0.14560478404164315
        satisfaction: 1.0
        samples: 17500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 150
    date: '2026-12-25T11:56:34+00:00'
- name: yaw_rate_tracking
  group: tracking
  mode: null
  formula: G[0,H](wz_error <= eps_wz)
  description: 'Encourages the robot to track the commanded angular yaw velocity. [imported from stl_specifications.specification_group_1.predicates[2]:
    e_wz <= eps_wz]'
  params:
    eps_wz:
      value: 0.3781064525246617
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:56:34+00:00'
        at_data_extreme: false
  scale:
    value: 0.17148733139038086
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
      date: '2026-12-25T11:56:34+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.2459 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.24591176956892014
    q05: -7.4505805754159675e-09
    satisfaction: 0.95
    samples: 52500
    regimes:
      walking_trot:
        median: 0.2757006585597992
        q05: 0.16722619533538818
        satisfaction: 1.0
        samples: 17500
      trot:
        median: 0.0921330451965332
        q05: -0.06572282314300537
        satisfaction: 0.8513714285714286
        samples: 17500
      bound:
        median: 0.30615176260471344
        q05: 0.15988706052303314
        satisfaction: 0.9986285714285714
        samples: 17500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 150
    date: '2026-12-25T11:56:34+00:00'
- name: base_height_bounds
  group: safety
  mode: null
  formula: G[0,H](z_min <= base_height <= z_max)
  description: 'Keeps the robot body within a safe height range, discouraging collapse, excessive crouching,
    or unrealistic jumping. [imported from stl_specifications.specification_group_2.predicates[0]: z_min
    <= z_base <= z_max]'
  params:
    z_max:
      value: 0.27266645431518555
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:56:34+00:00'
        at_data_extreme: false
    z_min:
      value: 0.2392735779285431
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:56:34+00:00'
        at_data_extreme: false
  scale:
    value: 0.005187030881643295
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
      date: '2026-12-25T11:56:34+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.003736 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.0037364065647125244
    q05: -0.0011812396347522726
    satisfaction: 0.9045185185185185
    samples: 67500
    regimes:
      walking_trot:
        median: 0.0018905401229858398
        q05: -0.0003692209720611572
        satisfaction: 0.9187111111111111
        samples: 22500
      trot:
        median: 0.004625484347343445
        q05: -0.001551702618598938
        satisfaction: 0.8754666666666666
        samples: 22500
      bound:
        median: 0.003911465406417847
        q05: -0.0020020902156829834
        satisfaction: 0.9193777777777777
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T11:56:34+00:00'
- name: body_tilt_bound
  group: safety
  mode: null
  formula: G[0,H](tilt <= theta_max)
  description: 'Encourages stable upright locomotion by penalizing excessive roll or pitch. [imported
    from stl_specifications.specification_group_2.predicates[1]: body_tilt_angle <= theta_max]'
  params:
    theta_max:
      value: 0.12721973657608032
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:56:34+00:00'
        at_data_extreme: false
  scale:
    value: 0.07244310900568962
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
      date: '2026-12-25T11:56:34+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.06807 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.06807177513837814
    q05: 0.0
    satisfaction: 0.9500148148148149
    samples: 67500
    regimes:
      walking_trot:
        median: 0.08686285838484764
        q05: 0.07713216543197632
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.06833755970001221
        q05: 0.02861159481108189
        satisfaction: 0.9952444444444445
        samples: 22500
      bound:
        median: 0.009336404502391815
        q05: -0.011472582817077637
        satisfaction: 0.8548
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T11:56:34+00:00'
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
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:56:34+00:00'
        at_data_extreme: true
    n_contact_min:
      value: 0.0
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
        date: '2026-12-25T11:56:34+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T11:56:34+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T11:56:34+00:00'
    flags:
    - at_extreme
