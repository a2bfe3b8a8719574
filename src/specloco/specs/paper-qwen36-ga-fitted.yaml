specloco_spec_set: 1
name: paper-qwen36-ga-fitted
setting: ga
description: 'Imported from qwen36_gait_agnostic.json: 11 specs, 0 predicates not mapped (see the import
  report).


  Fitted and filtered from scripted-expert data (50 trajectories x 500 steps per regime, seed 2026) by
  scripts/fit_bundled.py.'
horizon: 10
metadata:
  source: llm-import
  source_file: qwen36_gait_agnostic.json
  source_sha256: b4a758124fdbab92e915ddc991f1c0280c13a1b89551901249dfd6e76c9fc957
  import_counts:
    mapped: 11
    approximate: 0
    unmapped: 0
    duplicate: 11
  unmapped: []
  llm_warnings:
  - 'Parameter Sensitivity: Thresholds (eps_vx, h_min, slip_max, rate_max) must be carefully tuned. Overly
    tight bounds may make the specification unsatisfiable, causing reward vanishing; loose bounds may
    yield poor behavior.'
  - 'Conflict Potential: Velocity tracking may conflict with low_slip and smooth_action at high speeds
    or during rapid accelerations. The robustness aggregation (e.g., min vs. weighted sum) will determine
    trade-offs.'
  - 'Contact Ambiguity: F_[0,h](force >= f_th) ensures the foot contacts the ground at least once every
    h seconds, but does not enforce a swing phase. The robot could satisfy this by dragging feet. If swing
    is required, additional constraints on swing_clearance or pair_alternation are recommended.'
  - 'Horizon Adaptation: The periodicity horizon h is fixed in the template. For variable velocity commands,
    the optimal step frequency changes. A fixed h may penalize valid gaits at extreme speeds. Consider
    scheduling h based on commanded velocity.'
  - 'Robustness Scaling: For PPO, robustness scores from different predicates (e.g., velocity error vs.
    binary contact events) must be normalized or scaled to comparable ranges to prevent gradient domination
    by specific terms.'
  - 'Grammar Simplification: The template uses G(F(event)) for periodicity. This is valid under the allowed
    grammar but assumes the evaluation window H is sufficiently larger than h to capture the recurrence
    reliably.'
  - H=1.0s, h=0.5s
  model: qwen3.6-plus
  origin: 'the paper''s recorded Qwen 3.6 gait-agnostic output, byte for byte as qwen36_gait_agnostic.json;
    regenerate with: specloco llm import qwen36_gait_agnostic.json --setting ga --name paper-qwen36-ga
    --out paper-qwen36-ga.yaml'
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
    date: '2026-12-25T12:05:12+00:00'
  filter:
    rule: median >= 0
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    data_path: 'scripted-expert data made by: python scripts/fit_bundled.py --trajectories 50 --steps
      500 --seed 2026'
    horizon: 10
    warmup: 50
    tracking_warmup: 150
    kept:
    - vel_track_x
    - vel_track_y
    - vel_track_yaw
    - safe_height
    - safe_orientation
    - low_slip
    - smooth_action
    - contact_fl
    - contact_fr
    - contact_rl
    - contact_rr
    dropped: []
    date: '2026-12-25T12:05:12+00:00'
  reward_defaults:
    weights.tracking: 2.0
    termination_penalty: 2.133
specs:
- name: vel_track_x
  group: tracking
  mode: null
  formula: G[0,H](vx_error <= eps_vx)
  description: 'Ensures forward velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[0]:
    -eps_vx <= vel_err_x <= eps_vx]'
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
        date: '2026-12-25T12:05:12+00:00'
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
      date: '2026-12-25T12:05:12+00:00'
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
    date: '2026-12-25T12:05:12+00:00'
- name: vel_track_y
  group: tracking
  mode: null
  formula: G[0,H](vy_error <= eps_vy)
  description: 'Ensures lateral velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[1]:
    -eps_vy <= vel_err_y <= eps_vy]'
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
        date: '2026-12-25T12:05:12+00:00'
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
      date: '2026-12-25T12:05:12+00:00'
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
    date: '2026-12-25T12:05:12+00:00'
- name: vel_track_yaw
  group: tracking
  mode: null
  formula: G[0,H](wz_error <= eps_vyaw)
  description: 'Ensures angular velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[2]:
    -eps_vyaw <= vel_err_yaw <= eps_vyaw]'
  params:
    eps_vyaw:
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
        date: '2026-12-25T12:05:12+00:00'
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
      date: '2026-12-25T12:05:12+00:00'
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
    date: '2026-12-25T12:05:12+00:00'
- name: safe_height
  group: safety
  mode: null
  formula: G[0,H](base_height >= h_min)
  description: 'Prevents robot body from collapsing or touching ground. [imported from stl_specifications.task_and_safety.predicates[3]:
    base_height >= h_min]'
  params:
    h_min:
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
        date: '2026-12-25T12:05:12+00:00'
        at_data_extreme: false
  scale:
    value: 0.010392799973487854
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
      date: '2026-12-25T12:05:12+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.01181 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.011812418699264526
    q05: 0.0
    satisfaction: 0.9500444444444445
    samples: 67500
    regimes:
      walking_trot:
        median: 0.025481224060058594
        q05: 0.003944039344787598
        satisfaction: 0.9952444444444445
        samples: 22500
      trot:
        median: 0.004628404974937439
        q05: -0.001551702618598938
        satisfaction: 0.8754666666666666
        samples: 22500
      bound:
        median: 0.013730525970458984
        q05: 0.008741185069084167
        satisfaction: 0.9794222222222222
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:05:12+00:00'
- name: safe_orientation
  group: safety
  mode: null
  formula: G[0,H](orientation_error <= ori_max)
  description: 'Keeps roll and pitch within safe limits to avoid falls. [imported from stl_specifications.task_and_safety.predicates[4]:
    -ori_max <= orientation_err <= ori_max]'
  params:
    ori_max:
      value: 0.12810484319925305
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: orientation_error
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:05:12+00:00'
        at_data_extreme: false
  scale:
    value: 0.06398406252264977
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
      date: '2026-12-25T12:05:12+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.06303 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.06302916258573532
    q05: -7.450580595500813e-09
    satisfaction: 0.95
    samples: 67500
    regimes:
      walking_trot:
        median: 0.0776825025677681
        q05: 0.0651036947965622
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.06479405611753464
        q05: 0.024054668843746185
        satisfaction: 0.9888
        samples: 22500
      bound:
        median: 0.009903483092784882
        q05: -0.011544033885002136
        satisfaction: 0.8612
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:05:12+00:00'
- name: low_slip
  group: pattern
  mode: null
  formula: G[0,H](foot_slip <= slip_max)
  description: 'Minimizes foot slip during contact for stability and efficiency. [imported from stl_specifications.gait_quality_and_efficiency.predicates[0]:
    slip_velocity <= slip_max]'
  params:
    slip_max:
      value: 2.585012674331665
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: foot_slip
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:05:12+00:00'
        at_data_extreme: false
  scale:
    value: 0.8335321545600891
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
      date: '2026-12-25T12:05:12+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 1.173 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 1.1730278730392456
    q05: 0.0
    satisfaction: 0.9501037037037037
    samples: 67500
    regimes:
      walking_trot:
        median: 1.6901321411132812
        q05: 0.18400979042053223
        satisfaction: 0.9763111111111111
        samples: 22500
      trot:
        median: 1.208806037902832
        q05: -0.18623661994934082
        satisfaction: 0.9291555555555555
        samples: 22500
      bound:
        median: 0.9478869438171387
        q05: -0.05958819389343262
        satisfaction: 0.9448444444444445
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:05:12+00:00'
- name: smooth_action
  group: pattern
  mode: null
  formula: G[0,H](action_rate <= rate_max)
  description: 'Encourages smooth control outputs to reduce wear and improve sim-to-real transfer. [imported
    from stl_specifications.gait_quality_and_efficiency.predicates[1]: action_rate <= rate_max]'
  params:
    rate_max:
      value: 15.04691219329834
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.95
        side: upper
        expression: action_rate
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: worst over steps t-10..t-0
        date: '2026-12-25T12:05:12+00:00'
        at_data_extreme: false
  scale:
    value: 12.331338882446289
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
      date: '2026-12-25T12:05:12+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 10.39 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 10.385335922241211
    q05: 0.0
    satisfaction: 0.9501333333333334
    samples: 67500
    regimes:
      walking_trot:
        median: 13.87228775024414
        q05: 11.0252601146698
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 10.449353218078613
        q05: 6.265030860900879
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 0.12638092041015625
        q05: -0.06090068817138672
        satisfaction: 0.8504
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:05:12+00:00'
- name: contact_fl
  group: pattern
  mode: null
  formula: G[0,H](F[0,H](foot_force_fl >= f_th))
  description: 'Atomic predicate detecting front-left foot contact event. [imported from stl_specifications.gait_quality_and_efficiency.predicates[2]:
    force_FL >= f_th]'
  params:
    f_th:
      value: 0.0
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: foot_force_fl
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: per step
        date: '2026-12-25T12:05:12+00:00'
        at_data_extreme: true
  scale:
    value: 28.02342987060547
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
      date: '2026-12-25T12:05:12+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 73.96 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 73.96014404296875
    q05: 44.87758255004883
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 53.76904296875
        q05: 38.2794303894043
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 95.1249771118164
        q05: 83.30514526367188
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 72.64806747436523
        q05: 64.71893310546875
        satisfaction: 1.0
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:05:12+00:00'
    flags:
    - at_extreme
- name: contact_fr
  group: pattern
  mode: null
  formula: G[0,H](F[0,H](foot_force_fr >= f_th))
  description: 'Atomic predicate detecting front-right foot contact event. [imported from stl_specifications.gait_quality_and_efficiency.predicates[3]:
    force_FR >= f_th]'
  params:
    f_th:
      value: 0.0
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: foot_force_fr
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: per step
        date: '2026-12-25T12:05:12+00:00'
        at_data_extreme: true
  scale:
    value: 28.682565689086914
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
      date: '2026-12-25T12:05:12+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 73.14 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 73.14118194580078
    q05: 44.20394515991211
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 54.08709716796875
        q05: 37.503448486328125
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 95.52313232421875
        q05: 83.20540618896484
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 71.78279113769531
        q05: 64.66500091552734
        satisfaction: 1.0
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:05:12+00:00'
    flags:
    - at_extreme
- name: contact_rl
  group: pattern
  mode: null
  formula: G[0,H](F[0,H](foot_force_hl >= f_th))
  description: 'Atomic predicate detecting rear-left foot contact event. [imported from stl_specifications.gait_quality_and_efficiency.predicates[4]:
    force_RL >= f_th]'
  params:
    f_th:
      value: 0.0
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: foot_force_hl
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: per step
        date: '2026-12-25T12:05:12+00:00'
        at_data_extreme: true
  scale:
    value: 25.211538314819336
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
      date: '2026-12-25T12:05:12+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 77.84 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 77.84326934814453
    q05: 9.673203468322754
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 43.367462158203125
        q05: 7.987518310546875
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 77.79483032226562
        q05: 65.93775177001953
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 90.99533081054688
        q05: 81.79043579101562
        satisfaction: 1.0
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:05:12+00:00'
    flags:
    - at_extreme
- name: contact_rr
  group: pattern
  mode: null
  formula: G[0,H](F[0,H](foot_force_hr >= f_th))
  description: 'Atomic predicate detecting rear-right foot contact event. [imported from stl_specifications.gait_quality_and_efficiency.predicates[5]:
    force_RR >= f_th]'
  params:
    f_th:
      value: 0.0
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
        quantile: 0.05
        side: lower
        expression: foot_force_hr
        regimes:
        - walking_trot
        - trot
        - bound
        samples: 67500
        horizon: 10
        warmup: 50
        from_step: 50
        over: per step
        date: '2026-12-25T12:05:12+00:00'
        at_data_extreme: true
  scale:
    value: 25.19352912902832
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
      date: '2026-12-25T12:05:12+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 77.89 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 77.89138793945312
    q05: 9.783341407775879
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 44.0976448059082
        q05: 8.01052188873291
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 77.80072784423828
        q05: 64.53721618652344
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 90.86851501464844
        q05: 82.19113159179688
        satisfaction: 1.0
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T12:05:12+00:00'
    flags:
    - at_extreme
