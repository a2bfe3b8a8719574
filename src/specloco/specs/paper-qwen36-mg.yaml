specloco_spec_set: 1
name: paper-qwen36-mg
setting: mg
description: 'Imported from qwen36_multi_gait.json: 18 specs, 0 predicates not mapped (see the import
  report).'
horizon: null
metadata:
  source: llm-import
  source_file: qwen36_multi_gait.json
  source_sha256: 93d2022d23e5972e48e7481d5743cda89aaaa82081fe2fc9510c56c30dd0f8a0
  import_counts:
    mapped: 16
    approximate: 2
    unmapped: 0
    duplicate: 30
  unmapped: []
  llm_warnings:
  - All horizons H are symbolic and should be chosen as integer multiples of the dominant gait period
    to capture full cycles.
  - Smooth approximations of STL robustness (e.g., using log-sum-exp) will be needed for differentiable
    rewards in PPO.
  - Some signals like 'Duty_factor' and 'Front_hind_phase_error' require cycle detection or event-based
    processing; their computation must be compatible with online evaluation over [t-H, t].
  - Parameter fitting assumes availability of segmented, labeled expert trajectories for each gait mode.
  - H_walk = N_cycle_walk * T_cycle_walk
  - 'p_3plus_min: fit as average P_3plus over expert walking trajectories.'
  - 'p_flight_max: set slightly above observed noise floor in expert data (e.g., 0.01).'
  - 'duty_factor_min_walk: estimate from mean duty factor of individual legs in expert walk data.'
  - All safety and tracking bounds can be fit as max/min observed values plus small margins.
  - H_trot = N_cycle_trot * T_cycle_trot
  - 'p_diag2_min and p_2contact_min: fit from empirical fractions in expert trot data.'
  - 'diag_sync_err_max: compute as max observed diagonal sync error in successful trots.'
  - 'p_flight_trot_max: set based on maximum observed flight fraction in expert trot (typically <0.2).'
  - Phase error predicate assumes a well-defined phase signal; if phase is noisy or undefined during long
    flight, robustness may degrade.
  - The symbolic form 'Front_hind_phase_error ≈ π' is approximated by a bounded interval; this assumes
    phase is normalized to [0, 2π] or [-π, π].
  - H_bound = N_cycle_bound * T_cycle_bound
  - 'p_pair_support_min: sum of mean P_front_pair and P_hind_pair from expert bounding data.'
  - 'p_flight_min_bound: fit as average P_flight in successful bounds (typically >0.2).'
  - 'phase_offset_min/max: center around π with tolerance fitted from phase error distribution.'
  - 'p_diag2_bound_max: set below typical trot values (e.g., <0.1) based on expert data.'
  - 'pitch_max_bound: may be stricter than general pitch_max; fit from max pitch during flight in expert
    bounds.'
  model: qwen3.6-plus (paper run label multi_gait_qwen3.6-plus)
  origin: 'the paper''s recorded Qwen 3.6 gait-aware output, byte for byte as qwen36_multi_gait.json;
    regenerate with: specloco llm import qwen36_multi_gait.json --setting mg --name paper-qwen36-mg --out
    paper-qwen36-mg.yaml'
  importer: specloco 0.1.0 (specloco llm import)
specs:
- name: roll_bound
  group: safety
  mode: null
  formula: G[0,H](abs(roll) <= roll_max)
  description: 'Limit base roll to maintain lateral stability. [imported from shared_specifications.safety_specification.predicates[0]:
    Roll <= roll_max]'
  params:
    roll_max:
      value: null
      fit: auto
  status: active
- name: pitch_bound
  group: safety
  mode: null
  formula: G[0,H](abs(pitch) <= pitch_max)
  description: 'Limit base pitch to avoid tipping forward or backward. [imported from shared_specifications.safety_specification.predicates[1]:
    Pitch <= pitch_max]'
  params:
    pitch_max:
      value: null
      fit: auto
  status: active
- name: base_height_bound
  group: safety
  mode: null
  formula: G[0,H](base_height_min <= base_height <= base_height_max)
  description: 'Maintain feasible and stable base height above ground. [imported from shared_specifications.safety_specification.predicates[2]:
    base_height_min <= Base_height <= base_height_max]'
  params:
    base_height_max:
      value: null
      fit: auto
    base_height_min:
      value: null
      fit: auto
  status: active
- name: slip_bound
  group: safety
  mode: null
  formula: G[0,H](foot_slip <= slip_max)
  description: 'Limit foot slippage to ensure reliable contact forces. [imported from shared_specifications.safety_specification.predicates[3]:
    Slip <= slip_max]'
  params:
    slip_max:
      value: null
      fit: auto
  status: active
- name: swing_clearance_bound
  group: safety
  mode: null
  formula: G[0,H](swing_clearance >= swing_clearance_min)
  description: 'Ensure sufficient foot clearance during swing to avoid collisions. [imported from shared_specifications.safety_specification.predicates[4]:
    Swing_clearance >= swing_clearance_min]'
  params:
    swing_clearance_min:
      value: null
      fit: auto
  status: active
- name: velocity_tracking_error_bound
  group: tracking
  mode: null
  formula: G[0,H](vel_error_norm <= vel_err_max)
  description: 'Track commanded velocity within acceptable error. [imported from shared_specifications.tracking_specification.predicates[0]:
    Velocity_tracking_error <= vel_err_max]'
  params:
    vel_err_max:
      value: null
      fit: auto
  status: active
- name: three_plus_contact_fraction
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_3plus >= p_3plus_min)
  description: 'Walking typically maintains at least three feet on the ground for static stability. [imported
    from gait_templates[0].gait_specification.predicates[0]: P_3plus >= p_3plus_min]'
  params:
    p_3plus_min:
      value: null
      fit: auto
  status: active
- name: no_flight_phase
  group: pattern
  mode: walking_trot
  formula: G[0,H](p_flight <= p_flight_max)
  description: 'Walking should not include aerial phases; enforce near-zero flight time. [imported from
    gait_templates[0].gait_specification.predicates[1]: P_flight <= p_flight_max]'
  params:
    p_flight_max:
      value: null
      fit: auto
  status: active
- name: duty_factor_high
  group: pattern
  mode: walking_trot
  formula: G[0,H](duty_factor >= duty_factor_min_walk)
  description: 'Walking uses high duty factor (>0.5) per leg. [imported from gait_templates[0].gait_specification.predicates[2]:
    Duty_factor >= duty_factor_min_walk]'
  params:
    duty_factor_min_walk:
      value: null
      fit: auto
  status: active
- name: diagonal_pair_support
  group: pattern
  mode: trot
  formula: G[0,H](p_diag2 >= p_diag2_min)
  description: 'Trot relies on alternating diagonal two-foot support phases. [imported from gait_templates[1].gait_specification.predicates[0]:
    P_diag2 >= p_diag2_min]'
  params:
    p_diag2_min:
      value: null
      fit: auto
  status: active
- name: two_contact_dominance
  group: pattern
  mode: trot
  formula: G[0,H](p_2contact >= p_2contact_min)
  description: 'Trot spends most time with exactly two feet in contact. [imported from gait_templates[1].gait_specification.predicates[1]:
    P_2contact >= p_2contact_min]'
  params:
    p_2contact_min:
      value: null
      fit: auto
  status: active
- name: diagonal_sync_error_low
  group: pattern
  mode: trot
  formula: G[0,H](diag_sync_error <= diag_sync_err_max)
  description: 'Diagonal legs should land and lift synchronously in trot. [imported from gait_templates[1].gait_specification.predicates[2]:
    Diagonal_pair_sync_error <= diag_sync_err_max]'
  params:
    diag_sync_err_max:
      value: null
      fit: auto
  status: active
- name: low_flight_time
  group: pattern
  mode: trot
  formula: G[0,H](p_flight <= p_flight_trot_max)
  description: 'Trot may have brief flight phases but should remain mostly grounded. [imported from gait_templates[1].gait_specification.predicates[3]:
    P_flight <= p_flight_trot_max]'
  params:
    p_flight_trot_max:
      value: null
      fit: auto
  status: active
- name: pitch_stability_during_flight
  group: safety
  mode: bound
  formula: G[0,H](abs(pitch) <= pitch_max_bound)
  description: 'Bounding involves aerial phases that can amplify pitch instability; tighter pitch bound
    may be needed. [imported from gait_templates[2].mode_specific_safety.predicates[0]: Pitch <= pitch_max_bound]'
  params:
    pitch_max_bound:
      value: null
      fit: auto
  status: active
- name: front_hind_pair_support
  group: pattern
  mode: bound
  formula: G[0,H](p_front_pair + p_hind_pair >= p_pair_support_min)
  description: 'Bounding alternates between front-pair and hind-pair stance. [imported from gait_templates[2].gait_specification.predicates[0]:
    (P_front_pair + P_hind_pair) >= p_pair_support_min]'
  params:
    p_pair_support_min:
      value: null
      fit: auto
  status: active
- name: significant_flight_phase
  group: pattern
  mode: bound
  formula: G[0,H](p_flight >= p_flight_min_bound)
  description: 'Bounding includes substantial aerial phases; require minimum flight fraction. [imported
    from gait_templates[2].gait_specification.predicates[1]: P_flight >= p_flight_min_bound]'
  params:
    p_flight_min_bound:
      value: null
      fit: auto
  status: active
- name: front_hind_phase_offset
  group: pattern
  mode: bound
  formula: G[0,H](phase_offset_min <= front_hind_phase <= phase_offset_max)
  description: 'Bounding requires anti-phase coordination between front and hind pairs. [imported from
    gait_templates[2].gait_specification.predicates[2]: Front_hind_phase_error ≈ π (mod 2π), encoded via
    bounded deviation]'
  params:
    phase_offset_max:
      value: null
      fit: auto
    phase_offset_min:
      value: null
      fit: auto
  status: active
- name: low_diagonal_support
  group: pattern
  mode: bound
  formula: G[0,H](p_diag2 <= p_diag2_bound_max)
  description: 'Bounding should avoid diagonal support patterns typical of trot. [imported from gait_templates[2].gait_specification.predicates[3]:
    P_diag2 <= p_diag2_bound_max]'
  params:
    p_diag2_bound_max:
      value: null
      fit: auto
  status: active
