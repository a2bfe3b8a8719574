# Expected import of 04-numbered-list-latex-mg.md (written by us for issue 28; checked by tests/llm/test_llm_corpus.py).
# specs: every imported spec, exactly; unmapped: every predicate not imported, with what its reason must say;
# duplicates: every row skipped as a repetition, with its reason.
answer: 04-numbered-list-latex-mg.md
setting: mg
answer_notes:
- answer read as a list of formulas (10 items)
- 'list items without a formula skipped (prose): line 27, line 28'
specs:
  torque:
    group: safety
    mode: null
    formula: G[0,H](abs(joint_torque) <= tau_lim)
    params:
    - tau_lim
  body_clearance:
    group: safety
    mode: null
    formula: G[0,H](com_height >= z_com_min)
    params:
    - z_com_min
  joint_speed:
    group: safety
    mode: null
    formula: G[0,H](abs(joint_vel) <= q_dot_max)
    params:
    - q_dot_max
  lateral_drift:
    group: tracking
    mode: null
    formula: G[0,H](not (vy_error >= eps_y))
    params:
    - eps_y
  support:
    group: pattern
    mode: walking_trot
    formula: G[0,H](contact_count >= 3 or p_2contact >= p_2_min)
    params:
    - p_2_min
  diagonal_pairs:
    group: pattern
    mode: trot
    formula: G[0,H](p_diag2 >= rho_diag)
    params:
    - rho_diag
  duty_factor_1_trot:
    group: pattern
    mode: trot
    formula: G[0,H](duty_factor >= beta_min)
    params:
    - beta_min
  duty_factor_1_bound:
    group: pattern
    mode: bound
    formula: G[0,H](duty_factor >= beta_min)
    params:
    - beta_min
  duty_factor_2_trot:
    group: pattern
    mode: trot
    formula: G[0,H](duty_factor <= beta_max)
    params:
    - beta_max
  duty_factor_2_bound:
    group: pattern
    mode: bound
    formula: G[0,H](duty_factor <= beta_max)
    params:
    - beta_max
  flight:
    group: pattern
    mode: bound
    formula: F[0,H](p_flight >= p_flight_min)
    params:
    - p_flight_min
  front_hind_alternation_1:
    group: pattern
    mode: bound
    formula: G[0,H](front_hind_phase >= Phi_min)
    params:
    - Phi_min
  front_hind_alternation_2:
    group: pattern
    mode: bound
    formula: G[0,H](front_hind_phase <= Phi_max)
    params:
    - Phi_max
unmapped:
  feet_lift_1:
  - unknown signal 'clear_FL'
  - contact_fl
duplicates: {}
