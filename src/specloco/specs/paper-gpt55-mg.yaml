specloco_spec_set: 1
name: paper-gpt55-mg
setting: mg
description: 'Imported from gpt55_multi_gait.json: 28 specs, 3 predicates not mapped (see the import report).'
horizon: null
metadata:
  source: llm-import
  source_file: gpt55_multi_gait.json
  source_sha256: f0032d353f4e17941e9cc9c1e0cc055fd92cde9c1aa552e05319f59d858cbf53
  import_counts:
    mapped: 25
    approximate: 3
    unmapped: 3
    duplicate: 45
  unmapped:
  - 'walk_energy_efficiency: signal ''Energy_efficiency'': no registry signal measures energy efficiency
    (cost of transport needs distance and mass); `power` is the motors'' mechanical power, not an efficiency
    (closest registry signal: power)'
  - 'trot_energy_efficiency: signal ''Energy_efficiency'': no registry signal measures energy efficiency
    (cost of transport needs distance and mass); `power` is the motors'' mechanical power, not an efficiency
    (closest registry signal: power)'
  - 'bound_energy_efficiency: signal ''Energy_efficiency'': no registry signal measures energy efficiency
    (cost of transport needs distance and mass); `power` is the motors'' mechanical power, not an efficiency
    (closest registry signal: power)'
  llm_warnings:
  - All thresholds and horizons are symbolic as requested and must be fitted from expert data before use.
  - The formulas use only the allowed STL grammar forms, primarily globally enforced conjunctions over
    finite symbolic horizons.
  - Signals such as Duty_factor, P_flight, P_diag2, and synchronization errors are assumed to be computed
    over the same finite evaluation window or a compatible symbolic subwindow.
  - For dense PPO reward shaping, robustness values for integer or event-like contact signals may need
    differentiable smoothing, such as contact probabilities or filtered contact indicators.
  - The allowed grammar does not include nested until, explicit leg-indexed sequencing, or disjunction,
    so the templates describe gait families through aggregate contact statistics and synchronization errors
    rather than exact footfall automata.
  - The allowed grammar does not include explicit sequencing of individual leg contacts, so this walk-like
    template uses aggregate contact-count and duty-factor statistics rather than a full footfall order
    specification.
  - If Contact_count is integer-valued, smooth robustness may require a differentiable surrogate or smoothing
    of contact probabilities.
  - Use H_walk_total = max(H_safety, H_track, H_walk_safe, H_walk), with H_walk chosen to cover at least
    one symbolic walking gait cycle T_walk_cycle and preferably multiple cycles, e.g. H_walk >= k_walk_cycles
    * T_walk_cycle where k_walk_cycles is symbolic.
  - Fit theta_roll_max, theta_pitch_max, h_base_min, h_base_max, tau_joint_max, slip_max, and smoothness_max
    from safe expert trajectory quantiles with margins.
  - Fit e_vel_max from the distribution of expert command-tracking errors at the target walking speed
    regime.
  - Fit c_walk_min, p_flight_walk_max, and p_3plus_walk_min from contact-count statistics of successful
    walking demonstrations.
  - Fit df_walk_min and df_walk_max from empirical stance fractions over expert walking cycles.
  - Fit clearance_walk_min from the lower quantile of successful swing-foot clearance values.
  - Fit energy_walk_max from expert cost-of-transport or normalized effort statistics.
  - The template does not explicitly enforce alternation between the two diagonal pairs because the allowed
    grammar and signals provide only aggregate pair synchronization and contact fractions.
  - P_diag2 and P_2contact may be correlated; if reward shaping becomes redundant, one of these predicates
    can be removed during ablation.
  - Use H_trot_total = max(H_safety, H_track, H_trot_safe, H_trot), with H_trot chosen to cover at least
    one symbolic trot cycle T_trot_cycle and preferably multiple cycles, e.g. H_trot >= k_trot_cycles
    * T_trot_cycle where k_trot_cycles is symbolic.
  - Fit p_diag2_trot_min and p_2contact_trot_min from the fraction of expert windows exhibiting diagonal
    two-foot support.
  - Fit e_diag_sync_trot_max from diagonal-pair contact timing or phase synchronization errors in successful
    trot demonstrations.
  - Fit df_trot_min and df_trot_max from expert trot stance fractions.
  - Fit p_flight_trot_max according to whether the expert data contains grounded trots or running trots
    with short aerial phases.
  - Fit clearance_trot_min and energy_trot_max from successful expert swing-clearance and effort distributions.
  - Fit shared safety and tracking parameters separately per speed regime if expert data shows speed-dependent
    safe envelopes.
  - Requiring P_flight >= p_flight_bound_min assumes the desired bound includes an aerial phase; if expert
    trajectories show grounded bounding, this predicate should be relaxed or removed.
  - The shared pitch and base-height safety predicates may conflict with bound-specific envelopes unless
    fitted consistently; the effective constraint is the intersection of shared and mode-specific bounds.
  - Use H_bound_total = max(H_safety, H_track, H_bound_safe, H_bound), with H_bound chosen to cover at
    least one symbolic bound cycle T_bound_cycle and preferably multiple cycles, e.g. H_bound >= k_bound_cycles
    * T_bound_cycle where k_bound_cycles is symbolic.
  - Fit e_front_sync_bound_max and e_hind_sync_bound_max from within-pair timing errors in successful
    bounding demonstrations.
  - Fit phi_bound_min and phi_bound_max from the empirical front-hind phase offset distribution.
  - Fit p_front_pair_bound_min, p_hind_pair_bound_min, and p_flight_bound_min from contact-mode occupancy
    fractions in expert bounding windows.
  - Fit df_bound_min and df_bound_max from stance fractions of front and hind pairs over expert bound
    cycles.
  - Fit theta_pitch_bound_max, h_base_bound_min, and h_base_bound_max from bound-specific body-pitch and
    base-height envelopes, since bounding may require larger sagittal and vertical excursions than walking
    or trotting.
  - Fit clearance_bound_min and energy_bound_max from expert swing-clearance and effort statistics at
    the bound speed regime.
  model: gpt-5.5 (gpt-5.5-2026-04-23)
  origin: 'the paper''s published GPT-5.5 outputs (M-Atasever/llm-stl-locomotion), recorded byte for byte
    as gpt55_multi_gait.json; regenerate with: specloco llm import gpt55_multi_gait.json --setting mg
    --name paper-gpt55-mg --out paper-gpt55-mg.yaml'
  importer: specloco 0.1.0 (specloco llm import)
specs:
- name: bounded_roll
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= theta_roll_max)
  description: 'Limits excessive lateral body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[0]:
    Roll <= theta_roll_max]'
  params:
    theta_roll_max:
      value: null
      fit: auto
  status: active
- name: bounded_pitch
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= theta_pitch_max)
  description: 'Limits excessive sagittal body tilt for all locomotion modes. [imported from shared_specifications.safety_specification.predicates[1]:
    Pitch <= theta_pitch_max]'
  params:
    theta_pitch_max:
      value: null
      fit: auto
  status: active
- name: bounded_base_height
  group: safety
  mode: null
  formula: G[0,H](h_base_min <= base_height <= h_base_max)
  description: 'Maintains the base within a feasible height range and discourages collapse or excessive
    hopping. [imported from shared_specifications.safety_specification.predicates[2]: h_base_min <= Base_height
    <= h_base_max]'
  params:
    h_base_max:
      value: null
      fit: auto
    h_base_min:
      value: null
      fit: auto
  status: active
- name: bounded_joint_torque
  group: safety
  mode: null
  formula: G[0,H](max_abs_torque <= tau_joint_max)
  description: 'Discourages actuator saturation and unsafe high-effort motions. [imported from shared_specifications.safety_specification.predicates[3]:
    Joint_torque <= tau_joint_max]'
  params:
    tau_joint_max:
      value: null
      fit: auto
  status: active
- name: bounded_slip
  group: safety
  mode: null
  formula: G[0,H](foot_slip <= slip_max)
  description: 'Reduces foot sliding during stance and improves physical plausibility. [imported from
    shared_specifications.safety_specification.predicates[4]: Slip <= slip_max]'
  params:
    slip_max:
      value: null
      fit: auto
  status: active
- name: bounded_smoothness
  group: safety
  mode: null
  formula: G[0,H](action_rate <= smoothness_max)
  description: 'Discourages abrupt actions or state changes that may destabilize locomotion. [imported
    from shared_specifications.safety_specification.predicates[5]: Smoothness <= smoothness_max]'
  params:
    smoothness_max:
      value: null
      fit: auto
  status: active
- name: bounded_velocity_tracking_error
  group: tracking
  mode: null
  formula: G[0,H](vel_error_norm <= e_vel_max)
  description: 'Encourages the robot to follow commanded forward, lateral, and/or yaw velocity commands.
    [imported from shared_specifications.tracking_specification.predicates[0]: Velocity_tracking_error
    <= e_vel_max]'
  params:
    e_vel_max:
      value: null
      fit: auto
  status: active
- name: minimum_support_for_walk
  group: safety
  mode: walking_trot
  formula: G[0,H](contact_count >= c_walk_min)
  description: 'Walk-like gaits typically maintain multiple contacts and avoid extended aerial phases.
    [imported from gait_templates[0].mode_specific_safety.predicates[0]: Contact_count >= c_walk_min]'
  params:
    c_walk_min:
      value: null
      fit: auto
  status: active
- name: limited_flight_for_walk
  group: safety
  mode: walking_trot
  formula: G[0,H](p_flight <= p_flight_walk_max)
  description: 'Discourages flight phases in a walking regime. [imported from gait_templates[0].mode_specific_safety.predicates[1]:
    P_flight <= p_flight_walk_max]'
  params:
    p_flight_walk_max:
      value: null
      fit: auto
  status: active
- name: high_three_or_more_contact_fraction
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_3plus >= p_3plus_walk_min)
  description: 'Walk-like locomotion is characterized by frequent three-or-more-foot support. [imported
    from gait_templates[0].gait_specification.predicates[0]: P_3plus >= p_3plus_walk_min]'
  params:
    p_3plus_walk_min:
      value: null
      fit: auto
  status: active
- name: walk_duty_factor_range
  group: pattern
  mode: walking_trot
  formula: G[0,H](df_walk_min <= duty_factor <= df_walk_max)
  description: 'Constrains stance duration to a walking-like duty factor range. [imported from gait_templates[0].gait_specification.predicates[1]:
    df_walk_min <= Duty_factor <= df_walk_max]'
  params:
    df_walk_max:
      value: null
      fit: auto
    df_walk_min:
      value: null
      fit: auto
  status: active
- name: walk_swing_clearance
  group: pattern
  mode: walking_trot
  formula: G[0,H](swing_clearance >= clearance_walk_min)
  description: 'Ensures feet clear the ground during swing. [imported from gait_templates[0].gait_specification.predicates[2]:
    Swing_clearance >= clearance_walk_min]'
  params:
    clearance_walk_min:
      value: null
      fit: auto
  status: active
- name: limited_flight_for_trot
  group: safety
  mode: trot
  formula: G[0,H](p_flight <= p_flight_trot_max)
  description: 'Allows fitting to either grounded or mildly aerial trots while preventing excessive flight
    if undesired. [imported from gait_templates[1].mode_specific_safety.predicates[0]: P_flight <= p_flight_trot_max]'
  params:
    p_flight_trot_max:
      value: null
      fit: auto
  status: active
- name: high_diagonal_two_contact_fraction
  group: pattern
  mode: trot
  formula: G[0,H](p_diag2 >= p_diag2_trot_min)
  description: 'Trot-like gaits are characterized by diagonal-pair support. [imported from gait_templates[1].gait_specification.predicates[0]:
    P_diag2 >= p_diag2_trot_min]'
  params:
    p_diag2_trot_min:
      value: null
      fit: auto
  status: active
- name: high_two_contact_fraction
  group: pattern
  mode: trot
  formula: G[0,H](p_2contact >= p_2contact_trot_min)
  description: 'Encourages two-foot support typical of trotting. [imported from gait_templates[1].gait_specification.predicates[1]:
    P_2contact >= p_2contact_trot_min]'
  params:
    p_2contact_trot_min:
      value: null
      fit: auto
  status: active
- name: low_diagonal_pair_sync_error
  group: pattern
  mode: trot
  formula: G[0,H](diag_sync_error <= e_diag_sync_trot_max)
  description: 'Encourages synchronization within diagonal leg pairs. [imported from gait_templates[1].gait_specification.predicates[2]:
    Diagonal_pair_sync_error <= e_diag_sync_trot_max]'
  params:
    e_diag_sync_trot_max:
      value: null
      fit: auto
  status: active
- name: trot_duty_factor_range
  group: pattern
  mode: trot
  formula: G[0,H](df_trot_min <= duty_factor <= df_trot_max)
  description: 'Constrains stance duration to a trot-like range. [imported from gait_templates[1].gait_specification.predicates[3]:
    df_trot_min <= Duty_factor <= df_trot_max]'
  params:
    df_trot_max:
      value: null
      fit: auto
    df_trot_min:
      value: null
      fit: auto
  status: active
- name: trot_swing_clearance
  group: pattern
  mode: trot
  formula: G[0,H](swing_clearance >= clearance_trot_min)
  description: 'Ensures adequate foot clearance during swing. [imported from gait_templates[1].gait_specification.predicates[4]:
    Swing_clearance >= clearance_trot_min]'
  params:
    clearance_trot_min:
      value: null
      fit: auto
  status: active
- name: bounded_bound_pitch
  group: safety
  mode: bound
  formula: G[0,H](abs(pitch) <= theta_pitch_bound_max)
  description: 'Bounding can induce larger sagittal oscillations, so a mode-specific pitch envelope may
    be useful. [imported from gait_templates[2].mode_specific_safety.predicates[0]: Pitch <= theta_pitch_bound_max]'
  params:
    theta_pitch_bound_max:
      value: null
      fit: auto
  status: active
- name: bounded_bound_base_height
  group: safety
  mode: bound
  formula: G[0,H](h_base_bound_min <= base_height <= h_base_bound_max)
  description: 'Allows a bound-specific vertical motion envelope while preventing collapse or excessive
    launch height. [imported from gait_templates[2].mode_specific_safety.predicates[1]: h_base_bound_min
    <= Base_height <= h_base_bound_max]'
  params:
    h_base_bound_max:
      value: null
      fit: auto
    h_base_bound_min:
      value: null
      fit: auto
  status: active
- name: front_pair_synchronization
  group: pattern
  mode: bound
  formula: G[0,H](front_sync_error <= e_front_sync_bound_max)
  description: 'Bound-like gaits require the two front legs to move approximately together. [imported
    from gait_templates[2].gait_specification.predicates[0]: Front_pair_sync_error <= e_front_sync_bound_max]'
  params:
    e_front_sync_bound_max:
      value: null
      fit: auto
  status: active
- name: hind_pair_synchronization
  group: pattern
  mode: bound
  formula: G[0,H](hind_sync_error <= e_hind_sync_bound_max)
  description: 'Bound-like gaits require the two hind legs to move approximately together. [imported from
    gait_templates[2].gait_specification.predicates[1]: Hind_pair_sync_error <= e_hind_sync_bound_max]'
  params:
    e_hind_sync_bound_max:
      value: null
      fit: auto
  status: active
- name: front_hind_phase_offset
  group: pattern
  mode: bound
  formula: G[0,H](phi_bound_min <= front_hind_phase <= phi_bound_max)
  description: 'Encourages alternating front-pair and hind-pair contacts with a bound-like phase relationship.
    [imported from gait_templates[2].gait_specification.predicates[2]: phi_bound_min <= Front_hind_phase_error
    <= phi_bound_max]'
  params:
    phi_bound_max:
      value: null
      fit: auto
    phi_bound_min:
      value: null
      fit: auto
  status: active
- name: front_pair_contact_fraction
  group: pattern
  mode: bound
  formula: G[0,H](p_front_pair >= p_front_pair_bound_min)
  description: 'Ensures the front-pair support phase appears sufficiently often. [imported from gait_templates[2].gait_specification.predicates[3]:
    P_front_pair >= p_front_pair_bound_min]'
  params:
    p_front_pair_bound_min:
      value: null
      fit: auto
  status: active
- name: hind_pair_contact_fraction
  group: pattern
  mode: bound
  formula: G[0,H](p_hind_pair >= p_hind_pair_bound_min)
  description: 'Ensures the hind-pair support phase appears sufficiently often. [imported from gait_templates[2].gait_specification.predicates[4]:
    P_hind_pair >= p_hind_pair_bound_min]'
  params:
    p_hind_pair_bound_min:
      value: null
      fit: auto
  status: active
- name: bound_flight_fraction
  group: pattern
  mode: bound
  formula: G[0,H](p_flight >= p_flight_bound_min)
  description: 'Many bound-like gaits include aerial phases; this predicate encourages such behavior when
    present in expert data. [imported from gait_templates[2].gait_specification.predicates[5]: P_flight
    >= p_flight_bound_min]'
  params:
    p_flight_bound_min:
      value: null
      fit: auto
  status: active
- name: bound_duty_factor_range
  group: pattern
  mode: bound
  formula: G[0,H](df_bound_min <= duty_factor <= df_bound_max)
  description: 'Constrains stance duration to a bound-like range. [imported from gait_templates[2].gait_specification.predicates[6]:
    df_bound_min <= Duty_factor <= df_bound_max]'
  params:
    df_bound_max:
      value: null
      fit: auto
    df_bound_min:
      value: null
      fit: auto
  status: active
- name: bound_swing_clearance
  group: pattern
  mode: bound
  formula: G[0,H](swing_clearance >= clearance_bound_min)
  description: 'Ensures adequate clearance during fast aerial or swing phases. [imported from gait_templates[2].gait_specification.predicates[7]:
    Swing_clearance >= clearance_bound_min]'
  params:
    clearance_bound_min:
      value: null
      fit: auto
  status: active
