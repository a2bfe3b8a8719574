specloco_spec_set: 1
name: paper-gpt55-ga
setting: ga
description: 'Imported from gpt55_gait_agnostic.json: 6 specs, 0 predicates not mapped (see the import
  report).'
horizon: null
metadata:
  source: llm-import
  source_file: gpt55_gait_agnostic.json
  source_sha256: 0c31caf652a9b07b8e3c24aad8cb8f0e6b55714e48fa7f4fac84a2269a761bfb
  import_counts:
    mapped: 6
    approximate: 0
    unmapped: 0
    duplicate: 6
  unmapped: []
  llm_warnings:
  - The STL template assumes velocity errors e_vx, e_vy, and e_wz are precomputed as nonnegative scalar
    signals.
  - The body_tilt_angle signal is assumed to be a nonnegative scalar summary of roll and pitch, for example
    max(|roll|, |pitch|).
  - The contact-count bounds should be tuned to the desired gait. For trotting, n_contact_min = 1 or 2
    and n_contact_max = 4 are common starting choices, but overly strict bounds may conflict with transient
    maneuvers or high-speed commands.
  - More detailed gait specifications using periodic contact, pair synchronization, duty factor, or phase
    offset may be useful, but they require reliable gait phase or foot-contact event signals. They are
    omitted here to keep the template simple and unambiguous under the allowed grammar.
  - Use H equal to approximately 2 to 3 nominal gait cycles, i.e., H = N_gait*T_gait with N_gait in [2,3].
    For Barkour-style trotting in MuJoCo, a practical starting point is H around 0.6 to 1.0 seconds, then
    tune based on the controller frequency and observed gait period.
  model: gpt-5.5 (gpt-5.5-2026-04-23)
  origin: 'the paper''s published GPT-5.5 outputs (M-Atasever/llm-stl-locomotion), recorded byte for byte
    as gpt55_gait_agnostic.json; regenerate with: specloco llm import gpt55_gait_agnostic.json --setting
    ga --name paper-gpt55-ga --out paper-gpt55-ga.yaml'
  importer: specloco 0.1.0 (specloco llm import)
specs:
- name: forward_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vx_error <= eps_vx)
  description: 'Encourages the robot to track the commanded forward velocity with bounded error. [imported
    from stl_specifications.specification_group_1.predicates[0]: e_vx <= eps_vx]'
  params:
    eps_vx:
      value: null
      fit: auto
  status: active
- name: lateral_velocity_tracking
  group: tracking
  mode: null
  formula: G[0,H](vy_error <= eps_vy)
  description: 'Encourages accurate lateral velocity tracking and prevents excessive sideways drift. [imported
    from stl_specifications.specification_group_1.predicates[1]: e_vy <= eps_vy]'
  params:
    eps_vy:
      value: null
      fit: auto
  status: active
- name: yaw_rate_tracking
  group: tracking
  mode: null
  formula: G[0,H](wz_error <= eps_wz)
  description: 'Encourages the robot to track the commanded angular yaw velocity. [imported from stl_specifications.specification_group_1.predicates[2]:
    e_wz <= eps_wz]'
  params:
    eps_wz:
      value: null
      fit: auto
  status: active
- name: base_height_bounds
  group: safety
  mode: null
  formula: G[0,H](z_min <= base_height <= z_max)
  description: 'Keeps the robot body within a safe height range, discouraging collapse, excessive crouching,
    or unrealistic jumping. [imported from stl_specifications.specification_group_2.predicates[0]: z_min
    <= z_base <= z_max]'
  params:
    z_max:
      value: null
      fit: auto
    z_min:
      value: null
      fit: auto
  status: active
- name: body_tilt_bound
  group: safety
  mode: null
  formula: G[0,H](tilt <= theta_max)
  description: 'Encourages stable upright locomotion by penalizing excessive roll or pitch. [imported
    from stl_specifications.specification_group_2.predicates[1]: body_tilt_angle <= theta_max]'
  params:
    theta_max:
      value: null
      fit: auto
  status: active
- name: stance_contact_count_bounds
  group: safety
  mode: null
  formula: G[0,H](n_contact_min <= contact_count <= n_contact_max)
  description: 'Encourages feasible quadruped locomotion by maintaining a reasonable number of feet in
    contact with the ground. [imported from stl_specifications.specification_group_2.predicates[2]: n_contact_min
    <= n_stance_contacts <= n_contact_max]'
  params:
    n_contact_max:
      value: null
      fit: auto
    n_contact_min:
      value: null
      fit: auto
  status: active
