# Expected import of 07-bullets-plain-ga.md (written by us for issue 28; checked by tests/llm/test_llm_corpus.py).
# specs: every imported spec, exactly; unmapped: every predicate not imported, with what its reason must say;
# duplicates: every row skipped as a repetition, with its reason.
answer: 07-bullets-plain-ga.md
setting: ga
answer_notes:
- answer read as a list of formulas (10 items)
- 'list items without a formula skipped (prose): line 22'
specs:
  upright:
    group: safety
    mode: null
    formula: G[0,H](tilt <= tilt_max)
    params:
    - tilt_max
  no_belly_contact:
    group: safety
    mode: null
    formula: G[0,H](base_height >= z_floor)
    params:
    - z_floor
  torque:
    group: safety
    mode: null
    formula: G[0,H](max_abs_torque <= tau_peak)
    params:
    - tau_peak
  smooth_actions:
    group: safety
    mode: null
    formula: G[0,H](action_rate <= da_max)
    params:
    - da_max
  speed:
    group: tracking
    mode: null
    formula: G[0,H](vx_rel_error <= rel_tol)
    params:
    - rel_tol
  turning:
    group: tracking
    mode: null
    formula: G[0,H](wz_cmd >= w_turn -> wz >= w_resp)
    params:
    - w_resp
    - w_turn
  stepping:
    group: pattern
    mode: null
    formula: F[0,H](p_flight >= p_air_min) or F[0,H](p_1contact >= p_one)
    params:
    - p_air_min
    - p_one
  no_dragging:
    group: pattern
    mode: null
    formula: G[0,H](swing_clearance >= h_lift)
    params:
    - h_lift
  equal_duty:
    group: pattern
    mode: null
    formula: G[0,H](d_lo <= duty_factor <= d_hi)
    params:
    - d_hi
    - d_lo
  slip:
    group: pattern
    mode: null
    formula: G[0,H](0 - slip_tol <= foot_slip <= 0 + slip_tol)
    params:
    - slip_tol
unmapped: {}
duplicates: {}
