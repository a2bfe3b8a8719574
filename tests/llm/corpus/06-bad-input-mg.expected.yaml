# Expected import of 06-bad-input-mg.md (written by us for issue 28; checked by tests/llm/test_llm_corpus.py).
# specs: every imported spec, exactly; unmapped: every predicate not imported, with what its reason must say;
# duplicates: every row skipped as a repetition, with its reason.
answer: 06-bad-input-mg.md
setting: mg
answer_notes:
- JSON found in a fenced block of the answer (the text around it ignored)
specs:
  roll_ok:
    group: safety
    mode: null
    formula: G[0,H](abs(roll) <= phi_max)
    params:
    - phi_max
  bound_pitch:
    group: safety
    mode: bound
    formula: G[0,H](abs(pitch) <= theta_max)
    params:
    - theta_max
  trot_support:
    group: pattern
    mode: trot
    formula: G[0,H](p_diag2 >= p_diag_min)
    params:
    - p_diag_min
unmapped:
  unknown_macro_formula:
  - unknown LaTeX macro
  - '''\norminf'' at position 24'
  unbalanced_formula:
  - unbalanced \left(
  - '''\left('' at position 17'
  some_foot_formula:
  - \bigvee over the components
  - not expressible
  - '''\bigvee'' at position 25'
  gallop_flight:
  - '''gallop'' is not one of walking_trot, trot, bound'
  - specs[4].mode
  pace_pairs:
  - regime 'pace'
  - item 2 of the regime list
  - specs[5].mode
  gallop_tag:
  - '''p_fl_gallop'''
  - '''gallop'' at position 74'
  - not one of walking_trot, trot, bound
  heading_1:
  - yaw angle
  - headings
  - wz_error
  until_formula:
  - \mathcal{U} is not expressible
  - until
  - '''\mathcal{U}'' at position 30'
duplicates: {}
