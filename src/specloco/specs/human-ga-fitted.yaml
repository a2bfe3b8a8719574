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
  reward_defaults:
    alphas.tracking: 10.0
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
    date: '2026-12-25T11:53:46+00:00'
  filter:
    rule: median >= 0
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
    date: '2026-12-25T11:53:48+00:00'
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
    value: 3.83648681640625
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
      date: '2026-12-25T11:53:48+00:00'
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
        median: 4.9428253173828125
        q05: 1.5254325866699219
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T11:53:48+00:00'
- name: roll_limit
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: The torso stays level sideways.
  params:
    roll_max:
      value: 0.08375279605388641
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:53:46+00:00'
        at_data_extreme: false
  scale:
    value: 0.02610127069056034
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
      date: '2026-12-25T11:53:48+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.05292 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.052916865795850754
    q05: 0.0
    satisfaction: 0.9500444444444445
    samples: 67500
    regimes:
      walking_trot:
        median: 0.05161372944712639
        q05: 0.044023048132658005
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.02630937285721302
        q05: -0.014403373003005981
        satisfaction: 0.8501333333333333
        samples: 22500
      bound:
        median: 0.07456976920366287
        q05: 0.053068794310092926
        satisfaction: 1.0
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T11:53:48+00:00'
- name: pitch_limit
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: The torso stays level front to back.
  params:
    pitch_max:
      value: 0.12698271870613098
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:53:46+00:00'
        at_data_extreme: false
  scale:
    value: 0.08124908059835434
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
      date: '2026-12-25T11:53:48+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.08335 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.08335450291633606
    q05: 0.0
    satisfaction: 0.9501185185185185
    samples: 67500
    regimes:
      walking_trot:
        median: 0.08662795275449753
        q05: 0.07689514756202698
        satisfaction: 1.0
        samples: 22500
      trot:
        median: 0.09854734688997269
        q05: 0.06298100762069225
        satisfaction: 0.9994222222222222
        samples: 22500
      bound:
        median: 0.009099386632442474
        q05: -0.011709600687026978
        satisfaction: 0.8509333333333333
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T11:53:48+00:00'
- name: com_height_min
  group: safety
  mode: null
  formula: G[0,H](com_height >= z_min)
  description: The centre of mass stays above a minimum height (no crouching or falling).
  params:
    z_min:
      value: 0.23673388361930847
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:53:46+00:00'
        at_data_extreme: false
  scale:
    value: 0.00949782133102417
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
      date: '2026-12-25T11:53:48+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.01016 >= 0 on 67500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.010164842009544373
    q05: 0.0
    satisfaction: 0.9500148148148149
    samples: 67500
    regimes:
      walking_trot:
        median: 0.02270027995109558
        q05: 0.0015852637588977818
        satisfaction: 0.9829333333333333
        samples: 22500
      trot:
        median: 0.004420563578605652
        q05: -0.0013468414545059204
        satisfaction: 0.8878222222222222
        samples: 22500
      bound:
        median: 0.01180247962474823
        q05: 0.006950795650482178
        satisfaction: 0.9792888888888889
        samples: 22500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T11:53:48+00:00'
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
        date: '2026-12-25T11:53:46+00:00'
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
      data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
      horizon: 10
      warmup: 50
      date: '2026-12-25T11:53:48+00:00'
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
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 50
    date: '2026-12-25T11:53:48+00:00'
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
      value: 0.10135978497564793
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:53:46+00:00'
        at_data_extreme: false
  scale:
    value: 0.025821548886597157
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
      date: '2026-12-25T11:53:48+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 0.0712 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 0.07120294496417046
    q05: -3.7252902976284336e-10
    satisfaction: 0.95
    samples: 52500
    regimes:
      walking_trot:
        median: 0.0767781138420105
        q05: 0.05225142203271389
        satisfaction: 1.0
        samples: 17500
      trot:
        median: 0.05400672182440758
        q05: -0.03349269405007362
        satisfaction: 0.8508571428571429
        samples: 17500
      bound:
        median: 0.07171561568975449
        q05: 0.040833885036408904
        satisfaction: 0.9991428571428571
        samples: 17500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 150
    date: '2026-12-25T11:53:48+00:00'
- name: vy_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_rel_error <= eps_vy)
  description: 'The lateral velocity follows the command within a share of it: the command-relative error
    |vy_cmd - vy| / max(|vy_cmd|, 0.1 m/s). Lateral commands are small (0 in evaluation and in the expert
    data); below 0.1 m/s the error is divided by that floor instead.'
  params:
    eps_vy:
      value: 2.0802223682403564
      fit: auto
      provenance:
        data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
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
        date: '2026-12-25T11:53:46+00:00'
        at_data_extreme: false
  scale:
    value: 0.45541369915008545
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
      date: '2026-12-25T11:53:48+00:00'
  status: active
  filter:
    decision: kept
    reason: 'kept: median robustness 1.724 >= 0 on 52500 expert samples (walking_trot, trot, bound)'
    rule: median >= 0
    median: 1.7241607904434204
    q05: 0.0
    satisfaction: 0.9501714285714286
    samples: 52500
    regimes:
      walking_trot:
        median: 1.7518510818481445
        q05: 1.6089855432510376
        satisfaction: 1.0
        samples: 17500
      trot:
        median: 1.0188672542572021
        q05: -0.4785130023956299
        satisfaction: 0.8505142857142857
        samples: 17500
      bound:
        median: 1.8659684658050537
        q05: 1.4560476958751678
        satisfaction: 1.0
        samples: 17500
    data: 827f0119bd312d73a202f5f236db026f66aea92414daa59a7dda095b1a724b07
    horizon: 10
    warmup: 150
    date: '2026-12-25T11:53:48+00:00'
