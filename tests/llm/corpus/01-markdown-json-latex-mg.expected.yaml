# Expected import of 01-markdown-json-latex-mg.md (written by us for issue 28; checked by tests/llm/test_llm_corpus.py).
# specs: every imported spec, exactly; unmapped: every predicate not imported, with what its reason must say;
# duplicates: every row skipped as a repetition, with its reason.
answer: 01-markdown-json-latex-mg.md
setting: mg
answer_notes:
- JSON found in a fenced block of the answer (the text around it ignored)
specs:
  joint_torque_limit:
    group: safety
    mode: null
    formula: G[0,H](abs(joint_torque) <= tau_max)
    params:
    - tau_max
  torso_attitude_1:
    group: safety
    mode: null
    formula: G[0,H](abs(roll) <= phi_max)
    params:
    - phi_max
  torso_attitude_2:
    group: safety
    mode: null
    formula: G[0,H](abs(pitch) <= theta_max)
    params:
    - theta_max
  trunk_height:
    group: safety
    mode: null
    formula: G[0,H](base_height >= h_min)
    params:
    - h_min
  forward_tracking:
    group: tracking
    mode: null
    formula: G[0,H](vx_error <= eps_v)
    params:
    - eps_v
  yaw_tracking:
    group: tracking
    mode: null
    formula: G[0,H](wz_error <= eps_psi_dot)
    params:
    - eps_psi_dot
  walk_support_1:
    group: pattern
    mode: walking_trot
    formula: G[0,H](p_3plus >= p_3plus_min)
    params:
    - p_3plus_min
  walk_support_2:
    group: pattern
    mode: walking_trot
    formula: G[0,H](p_flight <= p_flight_max)
    params:
    - p_flight_max
  trot_diagonals:
    group: pattern
    mode: trot
    formula: G[0,H](p_diag2 >= p_diag_min)
    params:
    - p_diag_min
  bound_pairs_1:
    group: pattern
    mode: bound
    formula: G[0,H](front_sync_error <= delta_max)
    params:
    - delta_max
  bound_pairs_2:
    group: pattern
    mode: bound
    formula: G[0,H](hind_sync_error <= delta_max)
    params:
    - delta_max
  bound_pairs_3:
    group: pattern
    mode: bound
    formula: F[0,H](p_flight >= p_flight_min)
    params:
    - p_flight_min
unmapped: {}
duplicates:
  forward_tracking_tr: 'repeats forward_tracking (its trot values: one spec with per-regime parameters)'
  forward_tracking_bd: 'repeats forward_tracking (its bound values: one spec with per-regime parameters)'
