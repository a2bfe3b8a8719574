# Expected import of 03-yaml-words-mg.md (written by us for issue 28; checked by tests/llm/test_llm_corpus.py).
# specs: every imported spec, exactly; unmapped: every predicate not imported, with what its reason must say;
# duplicates: every row skipped as a repetition, with its reason.
answer: 03-yaml-words-mg.md
setting: mg
answer_notes:
- YAML found in a fenced block of the answer
specs:
  fwd_tracking:
    group: tracking
    mode: null
    formula: G[0,H](vx_error <= tol_fwd)
    params:
    - tol_fwd
  yaw_tracking:
    group: tracking
    mode: null
    formula: G[0,H](wz_error <= tol_yaw)
    params:
    - tol_yaw
  low_impact_1_walking_trot:
    group: safety
    mode: walking_trot
    formula: G[0,H](foot_force_fl <= f_max)
    params:
    - f_max
  low_impact_1_trot:
    group: safety
    mode: trot
    formula: G[0,H](foot_force_fl <= f_max)
    params:
    - f_max
  low_impact_2_walking_trot:
    group: safety
    mode: walking_trot
    formula: G[0,H](foot_force_fr <= f_max)
    params:
    - f_max
  low_impact_2_trot:
    group: safety
    mode: trot
    formula: G[0,H](foot_force_fr <= f_max)
    params:
    - f_max
  duty_walk:
    group: pattern
    mode: walking_trot
    formula: G[0,H](df_lo <= duty_factor <= df_hi)
    params:
    - df_hi
    - df_lo
  trot_sync_1:
    group: pattern
    mode: trot
    formula: G[0,H](diag_sync_error <= sync_max)
    params:
    - sync_max
  trot_sync_2:
    group: pattern
    mode: trot
    formula: F[0,H](p_2contact >= p2_min)
    params:
    - p2_min
  bound_flight:
    group: pattern
    mode: bound
    formula: G[0,H](p_flight >= flight_min_bound -> p_front_pair + p_hind_pair >= pair_min)
    params:
    - flight_min_bound
    - pair_min
unmapped:
  pace_lateral:
  - '''pace'''
  - not one of walking_trot, trot, bound
  - specifications[6].applies_to
duplicates: {}
