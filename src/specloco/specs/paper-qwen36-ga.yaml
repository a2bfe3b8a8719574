specloco_spec_set: 1
name: paper-qwen36-ga
setting: ga
description: 'Imported from qwen36_gait_agnostic.json: 11 specs, 0 predicates not mapped (see the import
  report).'
horizon: null
metadata:
  source: llm-import
  source_file: qwen36_gait_agnostic.json
  source_sha256: b4a758124fdbab92e915ddc991f1c0280c13a1b89551901249dfd6e76c9fc957
  import_counts:
    mapped: 11
    approximate: 0
    unmapped: 0
    duplicate: 11
  unmapped: []
  llm_warnings:
  - 'Parameter Sensitivity: Thresholds (eps_vx, h_min, slip_max, rate_max) must be carefully tuned. Overly
    tight bounds may make the specification unsatisfiable, causing reward vanishing; loose bounds may
    yield poor behavior.'
  - 'Conflict Potential: Velocity tracking may conflict with low_slip and smooth_action at high speeds
    or during rapid accelerations. The robustness aggregation (e.g., min vs. weighted sum) will determine
    trade-offs.'
  - 'Contact Ambiguity: F_[0,h](force >= f_th) ensures the foot contacts the ground at least once every
    h seconds, but does not enforce a swing phase. The robot could satisfy this by dragging feet. If swing
    is required, additional constraints on swing_clearance or pair_alternation are recommended.'
  - 'Horizon Adaptation: The periodicity horizon h is fixed in the template. For variable velocity commands,
    the optimal step frequency changes. A fixed h may penalize valid gaits at extreme speeds. Consider
    scheduling h based on commanded velocity.'
  - 'Robustness Scaling: For PPO, robustness scores from different predicates (e.g., velocity error vs.
    binary contact events) must be normalized or scaled to comparable ranges to prevent gradient domination
    by specific terms.'
  - 'Grammar Simplification: The template uses G(F(event)) for periodicity. This is valid under the allowed
    grammar but assumes the evaluation window H is sufficiently larger than h to capture the recurrence
    reliably.'
  - H=1.0s, h=0.5s
  model: qwen3.6-plus
  origin: 'the paper''s recorded Qwen 3.6 gait-agnostic output, byte for byte as qwen36_gait_agnostic.json;
    regenerate with: specloco llm import qwen36_gait_agnostic.json --setting ga --name paper-qwen36-ga
    --out paper-qwen36-ga.yaml'
  importer: specloco 0.1.0 (specloco llm import)
specs:
- name: vel_track_x
  group: tracking
  mode: null
  formula: G[0,H](vx_error <= eps_vx)
  description: 'Ensures forward velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[0]:
    -eps_vx <= vel_err_x <= eps_vx]'
  params:
    eps_vx:
      value: null
      fit: auto
  status: active
- name: vel_track_y
  group: tracking
  mode: null
  formula: G[0,H](vy_error <= eps_vy)
  description: 'Ensures lateral velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[1]:
    -eps_vy <= vel_err_y <= eps_vy]'
  params:
    eps_vy:
      value: null
      fit: auto
  status: active
- name: vel_track_yaw
  group: tracking
  mode: null
  formula: G[0,H](wz_error <= eps_vyaw)
  description: 'Ensures angular velocity tracks command within tolerance. [imported from stl_specifications.task_and_safety.predicates[2]:
    -eps_vyaw <= vel_err_yaw <= eps_vyaw]'
  params:
    eps_vyaw:
      value: null
      fit: auto
  status: active
- name: safe_height
  group: safety
  mode: null
  formula: G[0,H](base_height >= h_min)
  description: 'Prevents robot body from collapsing or touching ground. [imported from stl_specifications.task_and_safety.predicates[3]:
    base_height >= h_min]'
  params:
    h_min:
      value: null
      fit: auto
  status: active
- name: safe_orientation
  group: safety
  mode: null
  formula: G[0,H](orientation_error <= ori_max)
  description: 'Keeps roll and pitch within safe limits to avoid falls. [imported from stl_specifications.task_and_safety.predicates[4]:
    -ori_max <= orientation_err <= ori_max]'
  params:
    ori_max:
      value: null
      fit: auto
  status: active
- name: low_slip
  group: pattern
  mode: null
  formula: G[0,H](foot_slip <= slip_max)
  description: 'Minimizes foot slip during contact for stability and efficiency. [imported from stl_specifications.gait_quality_and_efficiency.predicates[0]:
    slip_velocity <= slip_max]'
  params:
    slip_max:
      value: null
      fit: auto
  status: active
- name: smooth_action
  group: pattern
  mode: null
  formula: G[0,H](action_rate <= rate_max)
  description: 'Encourages smooth control outputs to reduce wear and improve sim-to-real transfer. [imported
    from stl_specifications.gait_quality_and_efficiency.predicates[1]: action_rate <= rate_max]'
  params:
    rate_max:
      value: null
      fit: auto
  status: active
- name: contact_fl
  group: pattern
  mode: null
  formula: G[0,H](F[0,H](foot_force_fl >= f_th))
  description: 'Atomic predicate detecting front-left foot contact event. [imported from stl_specifications.gait_quality_and_efficiency.predicates[2]:
    force_FL >= f_th]'
  params:
    f_th:
      value: null
      fit: auto
  status: active
- name: contact_fr
  group: pattern
  mode: null
  formula: G[0,H](F[0,H](foot_force_fr >= f_th))
  description: 'Atomic predicate detecting front-right foot contact event. [imported from stl_specifications.gait_quality_and_efficiency.predicates[3]:
    force_FR >= f_th]'
  params:
    f_th:
      value: null
      fit: auto
  status: active
- name: contact_rl
  group: pattern
  mode: null
  formula: G[0,H](F[0,H](foot_force_hl >= f_th))
  description: 'Atomic predicate detecting rear-left foot contact event. [imported from stl_specifications.gait_quality_and_efficiency.predicates[4]:
    force_RL >= f_th]'
  params:
    f_th:
      value: null
      fit: auto
  status: active
- name: contact_rr
  group: pattern
  mode: null
  formula: G[0,H](F[0,H](foot_force_hr >= f_th))
  description: 'Atomic predicate detecting rear-right foot contact event. [imported from stl_specifications.gait_quality_and_efficiency.predicates[5]:
    force_RR >= f_th]'
  params:
    f_th:
      value: null
      fit: auto
  status: active
