# Expected import of 02-flat-list-unicode-ga.json (written by us for issue 28; checked by tests/llm/test_llm_corpus.py).
# specs: every imported spec, exactly; unmapped: every predicate not imported, with what its reason must say;
# duplicates: every row skipped as a repetition, with its reason.
answer: 02-flat-list-unicode-ga.json
setting: ga
answer_notes: []
specs:
  safe_1_1:
    group: safety
    mode: null
    formula: G[0,H](base_height >= z_min)
    params:
    - z_min
  safe_1_2:
    group: safety
    mode: null
    formula: G[0,H](tilt <= theta_lim)
    params:
    - theta_lim
  safe_2:
    group: safety
    mode: null
    formula: G[0,H](foot_slip <= s_max)
    params:
    - s_max
  track_1_1:
    group: tracking
    mode: null
    formula: G[0,H](vx_error <= eps_x)
    params:
    - eps_x
  track_1_2:
    group: tracking
    mode: null
    formula: G[0,H](vy_error <= eps_y)
    params:
    - eps_y
  track_2:
    group: tracking
    mode: null
    formula: G[0,H](wz_error <= eps_omega)
    params:
    - eps_omega
  gait_1_1:
    group: pattern
    mode: null
    formula: F[0,H](contact_count <= 2)
    params: []
  gait_1_2:
    group: pattern
    mode: null
    formula: G[0,H](contact_count >= n_min)
    params:
    - n_min
  gait_3:
    group: pattern
    mode: null
    formula: G[0,H](swing_clearance >= c_min -> foot_slip <= s_swing)
    params:
    - c_min
    - s_swing
unmapped:
  safe_3_1:
  - energy_per_metre
  - electrical energy per metre travelled [J/m]
  - energy efficiency
  gait_2:
  - gait-specific (trot)
  - gait-agnostic
duplicates: {}
