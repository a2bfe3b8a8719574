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
    date: '2026-12-24T14:34:18+00:00'
  filter:
    rule: median >= 0
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
    date: '2026-12-24T14:34:18+00:00'
  reward_defaults:
    weights.tracking: 3.0
    termination_penalty: 2.666
specs:
- name: vel_track_x
  group: tracking
  mode: null
  formula: G[0,H](vx_error <= eps_vx)
  description: 'Ensures forward velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[0]:
    -eps_vx <= vel_err_x <= eps_vx]'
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
        date: '2026-12-24T14:34:18+00:00'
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
      date: '2026-12-24T14:34:18+00:00'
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
    date: '2026-12-24T14:34:18+00:00'
- name: vel_track_y
  group: tracking
  mode: null
  formula: G[0,H](vy_error <= eps_vy)
  description: 'Ensures lateral velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[1]:
    -eps_vy <= vel_err_y <= eps_vy]'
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
        date: '2026-12-24T14:34:18+00:00'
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
      date: '2026-12-24T14:34:18+00:00'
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
    date: '2026-12-24T14:34:18+00:00'
- name: vel_track_yaw
  group: tracking
  mode: null
  formula: G[0,H](wz_error <= eps_vyaw)
  description: 'Ensures angular velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[2]:
    -eps_vyaw <= vel_err_yaw <= eps_vyaw]'
  params:
    eps_vyaw:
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
        date: '2026-12-24T14:34:18+00:00'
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
      date: '2026-12-24T14:34:18+00:00'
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
    date: '2026-12-24T14:34:18+00:00'
- name: safe_height
  group: safety
  mode: null
  formula: G[0,H](base_height >= h_min)
  description: 'Prevents robot body from collapsing or touching ground. [imported from stl_specifications.task_and_safety.predicates[3]:
    base_height >= h_min]'
  params:
    h_min:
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
        date: '2026-12-24T14:34:18+00:00'
        at_data_extreme: false
  scale:
    value: 0.01274774968624115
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
      date: '2026-12-24T14:34:18+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.01368 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.01368442177772522
    q05: 0.0
    satisfaction: 0.9500740740740741
    samples: 67500
    regimes:
      walking_trot:
        median: 0.026732832193374634
        q05: 0.018031001091003418
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.004535838961601257
        q05: -0.0016202479600906372
        satisfaction: 0.8708
        samples: 22500
      bound:
        median: 0.01364639401435852
        q05: 0.008675694465637207
        satisfaction: 0.9794222222222222
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:34:18+00:00'
- name: safe_orientation
  group: safety
  mode: null
  formula: G[0,H](orientation_error <= ori_max)
  description: 'Keeps roll and pitch within safe limits to avoid falls. [imported from stl_specifications.task_and_safety.predicates[4]:
    -ori_max <= orientation_err <= ori_max]'
  params:
    ori_max:
      value: 0.1689906120300293
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:34:18+00:00'
        at_data_extreme: false
  scale:
    value: 0.06607792526483536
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
      date: '2026-12-24T14:34:18+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.07701 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.07701431214809418
    q05: 0.0
    satisfaction: 0.9501185185185185
    samples: 67500
    regimes:
      walking_trot:
        median: 0.10043224319815636
        q05: -0.014697175472974774
        satisfaction: 0.8682666666666666
        samples: 22500
      trot:
        median: 0.10549292713403702
        q05: 0.06534627079963684
        satisfaction: 0.9989777777777777
        samples: 22500
      bound:
        median: 0.050655797123909
        q05: 0.029545143246650696
        satisfaction: 0.9831111111111112
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:34:18+00:00'
- name: low_slip
  group: pattern
  mode: null
  formula: G[0,H](foot_slip <= slip_max)
  description: 'Minimizes foot slip during contact for stability and efficiency. [imported from stl_specifications.gait_quality_and_efficiency.predicates[0]:
    slip_velocity <= slip_max]'
  params:
    slip_max:
      value: 2.64505672454834
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:34:18+00:00'
        at_data_extreme: false
  scale:
    value: 0.8042640089988708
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
      date: '2026-12-24T14:34:18+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 1.244 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 1.244434118270874
    q05: 0.0
    satisfaction: 0.9500740740740741
    samples: 67500
    regimes:
      walking_trot:
        median: 1.6345938444137573
        q05: 0.16690778732299805
        satisfaction: 0.9627555555555556
        samples: 22500
      trot:
        median: 1.2688484191894531
        q05: -0.12280620336532577
        satisfaction: 0.9350222222222222
        samples: 22500
      bound:
        median: 1.0053584575653076
        q05: 0.014788675308227547
        satisfaction: 0.9524444444444444
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:34:18+00:00'
- name: smooth_action
  group: pattern
  mode: null
  formula: G[0,H](action_rate <= rate_max)
  description: 'Encourages smooth control outputs to reduce wear and improve sim-to-real transfer. [imported
    from stl_specifications.gait_quality_and_efficiency.predicates[1]: action_rate <= rate_max]'
  params:
    rate_max:
      value: 15.047828674316406
      fit: auto
      provenance:
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:34:18+00:00'
        at_data_extreme: false
  scale:
    value: 12.787459373474121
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
      date: '2026-12-24T14:34:18+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 10.47 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 10.465770721435547
    q05: 0.0
    satisfaction: 0.9501333333333334
    samples: 67500
    regimes:
      walking_trot:
        median: 13.836845397949219
        q05: 12.363520622253418
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 10.455755233764648
        q05: 6.260348320007324
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 0.12616920471191406
        q05: -0.05999279022216797
        satisfaction: 0.8504
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:34:18+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:34:18+00:00'
        at_data_extreme: true
  scale:
    value: 28.900464057922363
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
      date: '2026-12-24T14:34:18+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 75.73 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 75.72651290893555
    q05: 17.246660232543945
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 39.86140060424805
        q05: 5.803436279296875
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 95.27888488769531
        q05: 83.28997039794922
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 72.4716796875
        q05: 64.59486389160156
        satisfaction: 1.0
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:34:18+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:34:18+00:00'
        at_data_extreme: true
  scale:
    value: 28.75847625732422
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
      date: '2026-12-24T14:34:18+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 74.98 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 74.97789001464844
    q05: 18.0335636138916
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 39.36210823059082
        q05: 6.423900127410889
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 95.54776000976562
        q05: 83.28240203857422
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 71.75358581542969
        q05: 64.40228271484375
        satisfaction: 1.0
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:34:18+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:34:18+00:00'
        at_data_extreme: true
  scale:
    value: 23.602264404296875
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
      date: '2026-12-24T14:34:18+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 78.39 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 78.38973999023438
    q05: 25.312374114990234
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 58.555503845214844
        q05: 18.512725830078125
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 77.8465576171875
        q05: 65.9596176147461
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 91.00469207763672
        q05: 81.79782104492188
        satisfaction: 1.0
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:34:18+00:00'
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
        data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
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
        date: '2026-12-24T14:34:18+00:00'
        at_data_extreme: true
  scale:
    value: 23.588134765625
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
      date: '2026-12-24T14:34:18+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 78.08 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 78.07771301269531
    q05: 25.63905124664307
    satisfaction: 1.0
    samples: 67500
    regimes:
      walking_trot:
        median: 58.31373977661133
        q05: 18.304607391357422
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 77.76775360107422
        q05: 64.49079895019531
        satisfaction: 1.0
        samples: 22500
      bound:
        median: 90.83892822265625
        q05: 82.10029602050781
        satisfaction: 1.0
        samples: 22500
    data: b7928634cf9bf73487d62e8f71bc2cc3f6e7c5df89f2ebc900c112f767db7576
    horizon: 10
    warmup: 50
    date: '2026-12-24T14:34:18+00:00'
    flags:
    - at_extreme
