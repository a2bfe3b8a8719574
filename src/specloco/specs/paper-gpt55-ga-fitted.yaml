specloco_spec_set: 1
name: paper-gpt55-ga-fitted
setting: ga
description: 'Imported from gpt55_gait_agnostic.json: 6 specs, 0 predicates not mapped (see the import
  report).


  Fitted and filtered from scripted-expert data (16 trajectories x 500 steps per regime, seed 2026) by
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
    date: '2026-12-12T18:41:45+00:00'
  filter:
    rule: median >= 0
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    data_path: /tmp/tmpy055p6bm/data-ga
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
    date: '2026-12-12T18:41:45+00:00'
specs:
- name: forward_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vx_error <= eps_vx)
  description: 'Encourages the robot to track the commanded forward velocity with bounded error. [imported
    from stl_specifications.specification_group_1.predicates[0]: e_vx <= eps_vx]'
  params:
    eps_vx:
      value: 0.24043538868427256
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: vx_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:41:45+00:00'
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
    date: '2026-12-12T18:41:45+00:00'
- name: lateral_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_error <= eps_vy)
  description: 'Encourages accurate lateral velocity tracking and prevents excessive sideways drift. [imported
    from stl_specifications.specification_group_1.predicates[1]: e_vy <= eps_vy]'
  params:
    eps_vy:
      value: 0.15645988807082173
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: vy_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:41:45+00:00'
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
    date: '2026-12-12T18:41:45+00:00'
- name: yaw_rate_tracking
  group: tracking
  mode: null
  formula: G[0,H](wz_error <= eps_wz)
  description: 'Encourages the robot to track the commanded angular yaw velocity. [imported from stl_specifications.specification_group_1.predicates[2]:
    e_wz <= eps_wz]'
  params:
    eps_wz:
      value: 0.7561339288949963
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: wz_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:41:45+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.517 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.5169683694839478
    q05: -0.1796664595603943
    satisfaction: 0.8785185185185185
    samples: 21600
    regimes:
      walking_trot:
        median: 0.18815523386001587
        q05: -0.27595532536506645
        satisfaction: 0.6355555555555555
        samples: 7200
      trot:
        median: 0.4692222476005554
        q05: 0.3134193614125252
        satisfaction: 1.0
        samples: 7200
      bound:
        median: 0.6872101426124573
        q05: 0.5249175757169724
        satisfaction: 1.0
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:41:45+00:00'
- name: base_height_bounds
  group: safety
  mode: null
  formula: G[0,H](z_min <= base_height <= z_max)
  description: 'Keeps the robot body within a safe height range, discouraging collapse, excessive crouching,
    or unrealistic jumping. [imported from stl_specifications.specification_group_2.predicates[0]: z_min
    <= z_base <= z_max]'
  params:
    z_max:
      value: 0.2797521635890007
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: base_height
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:41:45+00:00'
    z_min:
      value: 0.2428960956633091
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.05
        side: lower
        expression: base_height
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:41:45+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.006351 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.006350606679916382
    q05: -0.004698395729064941
    satisfaction: 0.7511574074074074
    samples: 21600
    regimes:
      walking_trot:
        median: 0.00582239031791687
        q05: -0.005110353231430054
        satisfaction: 0.6963888888888888
        samples: 7200
      trot:
        median: 0.0012636631727218628
        q05: -0.004942998290061951
        satisfaction: 0.5913888888888889
        samples: 7200
      bound:
        median: 0.009214319288730621
        q05: 0.003110051155090332
        satisfaction: 0.9656944444444444
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:41:45+00:00'
- name: body_tilt_bound
  group: safety
  mode: null
  formula: G[0,H](tilt <= theta_max)
  description: 'Encourages stable upright locomotion by penalizing excessive roll or pitch. [imported
    from stl_specifications.specification_group_2.predicates[1]: body_tilt_angle <= theta_max]'
  params:
    theta_max:
      value: 0.12702789455652236
      fit: auto
      provenance:
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: tilt
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:41:45+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.02488 >= 0 on 21600 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.02487543225288391
    q05: -0.03787657096982002
    satisfaction: 0.8258333333333333
    samples: 21600
    regimes:
      walking_trot:
        median: 0.02486357092857361
        q05: -0.04446473717689514
        satisfaction: 0.6365277777777778
        samples: 7200
      trot:
        median: 0.06417148932814598
        q05: 0.02716502547264099
        satisfaction: 0.9931944444444445
        samples: 7200
      bound:
        median: 0.009124018251895905
        q05: -0.012596800923347473
        satisfaction: 0.8477777777777777
        samples: 7200
    data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
    horizon: 10
    warmup: 50
    date: '2026-12-12T18:41:45+00:00'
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
        data: 4f93df906c7133bf480e8c702ac20f593722387e84973fa12625e3e7646d1474
        quantile: 0.95
        side: upper
        expression: contact_count
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 21600
        horizon: 10
        warmup: 50
        from_step: 50
        date: '2026-12-12T18:41:45+00:00'
    n_contact_min:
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
        date: '2026-12-12T18:41:45+00:00'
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
    date: '2026-12-12T18:41:45+00:00'
