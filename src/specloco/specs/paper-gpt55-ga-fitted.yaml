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
    date: '2026-12-16T15:52:47+00:00'
  filter:
    rule: median >= 0
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    horizon: 10
    warmup: 50
    kept:
    - forward_velocity_tracking
    - lateral_velocity_tracking
    - yaw_rate_tracking
    - base_height_bounds
    - body_tilt_bound
    - stance_contact_count_bounds
    dropped: []
    date: '2026-12-16T15:52:47+00:00'
specs:
- name: forward_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vx_error <= eps_vx)
  description: 'Encourages the robot to track the commanded forward velocity with bounded error. [imported
    from stl_specifications.specification_group_1.predicates[0]: e_vx <= eps_vx]'
  params:
    eps_vx:
      value: 0.25007268190383874
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: vx_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:52:47+00:00'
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
    date: '2026-12-16T15:52:47+00:00'
- name: lateral_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_error <= eps_vy)
  description: 'Encourages accurate lateral velocity tracking and prevents excessive sideways drift. [imported
    from stl_specifications.specification_group_1.predicates[1]: e_vy <= eps_vy]'
  params:
    eps_vy:
      value: 0.16153506115078925
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: vy_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:52:47+00:00'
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
    date: '2026-12-16T15:52:47+00:00'
- name: yaw_rate_tracking
  group: tracking
  mode: null
  formula: G[0,H](wz_error <= eps_wz)
  description: 'Encourages the robot to track the commanded angular yaw velocity. [imported from stl_specifications.specification_group_1.predicates[2]:
    e_wz <= eps_wz]'
  params:
    eps_wz:
      value: 0.6260726243257523
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
        quantile: 0.95
        side: upper
        expression: wz_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-16T15:52:47+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.4102 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.41017186641693115
    q05: -0.2630620062351226
    satisfaction: 0.9038074074074074
    samples: 67500
    regimes:
      walking_trot:
        median: 0.260466992855072
        q05: -0.3568406105041504
        satisfaction: 0.7152888888888889
        samples: 22500
      trot:
        median: 0.34677964448928833
        q05: 0.19438165426254272
        satisfaction: 0.9961333333333333
        samples: 22500
      bound:
        median: 0.5630225539207458
        q05: 0.4197049140930176
        satisfaction: 1.0
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:47+00:00'
- name: base_height_bounds
  group: safety
  mode: null
  formula: G[0,H](z_min <= base_height <= z_max)
  description: 'Keeps the robot body within a safe height range, discouraging collapse, excessive crouching,
    or unrealistic jumping. [imported from stl_specifications.specification_group_2.predicates[0]: z_min
    <= z_base <= z_max]'
  params:
    z_max:
      value: 0.2775180503726005
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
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
        date: '2026-12-16T15:52:47+00:00'
        at_data_extreme: false
    z_min:
      value: 0.24223761558532714
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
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
        date: '2026-12-16T15:52:47+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.006913 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.006912976503372192
    q05: -0.0052566081285476685
    satisfaction: 0.7779407407407407
    samples: 67500
    regimes:
      walking_trot:
        median: 0.00826600193977356
        q05: -0.006723332405090332
        satisfaction: 0.7753777777777778
        samples: 22500
      trot:
        median: 0.001684814691543579
        q05: -0.004549756646156311
        satisfaction: 0.6028
        samples: 22500
      bound:
        median: 0.008347868919372559
        q05: 0.0007262825965881348
        satisfaction: 0.9556444444444444
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:47+00:00'
- name: body_tilt_bound
  group: safety
  mode: null
  formula: G[0,H](tilt <= theta_max)
  description: 'Encourages stable upright locomotion by penalizing excessive roll or pitch. [imported
    from stl_specifications.specification_group_2.predicates[1]: body_tilt_angle <= theta_max]'
  params:
    theta_max:
      value: 0.12049549221992492
      fit: auto
      provenance:
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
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
        date: '2026-12-16T15:52:47+00:00'
        at_data_extreme: false
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0349 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.03490043431520462
    q05: -0.03668031617999077
    satisfaction: 0.7913925925925926
    samples: 67500
    regimes:
      walking_trot:
        median: 0.0640430897474289
        q05: -0.04770331829786301
        satisfaction: 0.7473777777777778
        samples: 22500
      trot:
        median: 0.061800211668014526
        q05: 0.02170567959547043
        satisfaction: 0.9929333333333333
        samples: 22500
      bound:
        median: 0.0025991834700107574
        q05: -0.018197275698184967
        satisfaction: 0.6338666666666667
        samples: 22500
    data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
    horizon: 10
    warmup: 50
    date: '2026-12-16T15:52:47+00:00'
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
        data: b85db17292aad2493c53dae91beaaceaa99ce7d2d96b1305db0c1d03978d847c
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
        date: '2026-12-16T15:52:47+00:00'
        at_data_extreme: true
    n_contact_min:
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
        date: '2026-12-16T15:52:47+00:00'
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
    date: '2026-12-16T15:52:47+00:00'
    flags:
    - degenerate
    - at_extreme
