# Expected import of 05-paper-format-latex-ga.json (written by us for issue 28; checked by tests/llm/test_llm_corpus.py).
# specs: every imported spec, exactly; unmapped: every predicate not imported, with what its reason must say;
# duplicates: every row skipped as a repetition, with its reason.
answer: 05-paper-format-latex-ga.json
setting: ga
answer_notes:
- 'JSON read with its LaTeX backslashes kept (the answer did not escape them: \square, \tau ...)'
specs:
  forward_tracking:
    group: tracking
    mode: null
    formula: G[0,H](vx_error <= eps_x)
    params:
    - eps_x
  lateral_tracking:
    group: tracking
    mode: null
    formula: G[0,H](vy_error <= eps_y)
    params:
    - eps_y
  turn_tracking:
    group: tracking
    mode: null
    formula: G[0,H](wz_error <= eps_omega)
    params:
    - eps_omega
  upright:
    group: safety
    mode: null
    formula: G[0,H](tilt <= theta_tilt)
    params:
    - theta_tilt
  standing_height:
    group: safety
    mode: null
    formula: G[0,H](h_min <= base_height <= h_max)
    params:
    - h_max
    - h_min
  support:
    group: safety
    mode: null
    formula: G[0,H](contact_count >= n_min)
    params:
    - n_min
  gentle_steps:
    group: safety
    mode: null
    formula: G[0,H](abs(joint_torque * joint_vel) <= P_max)
    params:
    - P_max
unmapped: {}
duplicates:
  combined_symbolic_stl_1: repeats forward_tracking
  combined_symbolic_stl_2: repeats lateral_tracking
  combined_symbolic_stl_3: repeats turn_tracking
  combined_symbolic_stl_4: repeats upright
  combined_symbolic_stl_5: repeats standing_height
  combined_symbolic_stl_6: repeats support
  combined_symbolic_stl_7: repeats gentle_steps
