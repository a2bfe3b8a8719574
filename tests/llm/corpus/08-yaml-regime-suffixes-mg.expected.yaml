# Expected import of 08-yaml-regime-suffixes-mg.yaml (written by us for issue 28; checked by tests/llm/test_llm_corpus.py).
# specs: every imported spec, exactly; unmapped: every predicate not imported, with what its reason must say;
# duplicates: every row skipped as a repetition, with its reason.
answer: 08-yaml-regime-suffixes-mg.yaml
setting: mg
answer_notes:
- answer read as YAML
specs:
  roll_limit:
    group: safety
    mode: null
    formula: G[0,H](abs(roll) <= roll_max)
    params:
    - roll_max
  lateral_tracking:
    group: tracking
    mode: null
    formula: G[0,H](vy_error <= eps_vy)
    params:
    - eps_vy
  height:
    group: safety
    mode: null
    formula: G[0,H](base_height >= h_min)
    params:
    - h_min
  duty_walk:
    group: pattern
    mode: walking_trot
    formula: G[0,H](duty_factor >= df_min_walk)
    params:
    - df_min_walk
  duty_trot:
    group: pattern
    mode: trot
    formula: G[0,H](duty_factor >= df_min_trot)
    params:
    - df_min_trot
unmapped:
  flight_bound:
  - '''p_fl_min_trot'' is tagged trot'
  - '''trot'' at position 29'
  - the spec is for bound
duplicates:
  height_trot: 'repeats height (its trot values: one spec with per-regime parameters)'
  height_bound: 'repeats height (its bound values: one spec with per-regime parameters)'
