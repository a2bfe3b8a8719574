specloco_spec_set: 1
name: human-mg
setting: mg
description: >-
  Hand-written gait-aware (multi-gait) spec set (the paper's Human-STL baseline): the shared safety
  and tracking specs of human-ga (torque limit fixed at the 18 N·m actuator limit, roll and pitch
  bounds, minimum centre-of-mass height, minimum support contacts, vx/vy tracking relative to the
  command: the error divided by max(|command|, 0.1 m/s), vx averaged over the signal window) plus contact-pattern
  specs per gait regime: walking-trot (support and duty factor), trot (diagonal-pair support and
  synchronisation), bound (front-pair and hind-pair synchronisation, front/hind alternation, flight
  share). Thresholds are symbolic and fitted per regime from expert data (`specloco fit`).
horizon: 10
metadata:
  source: human
  author: specloco
  # the reward options this set's authors chose (specloco.rewards.stl.REWARD_DEFAULTS_KEY; ours):
  # the tracking spec's fitted scale is the expert's spread (a few % of the command), so at alpha 1 its
  # tanh saturated at a ~12 % speed error; --reward-set overrides it
  reward_defaults:
    alphas.tracking: 10.0
specs:
  - name: torque_limit
    group: safety
    mode: null
    formula: G[0,H](max_abs_torque <= tau_max)
    description: No motor exceeds the actuator's peak torque.
    params:
      tau_max: {value: 18.0, fit: fixed}
  - name: roll_limit
    group: safety
    mode: null
    formula: G[0,H](abs(roll) <= roll_max)
    description: The torso stays level sideways.
    params:
      roll_max: {fit: auto}
  - name: pitch_limit
    group: safety
    mode: null
    formula: G[0,H](abs(pitch) <= pitch_max)
    description: The torso stays level front to back.
    params:
      pitch_max: {fit: auto}
  - name: com_height_min
    group: safety
    mode: null
    formula: G[0,H](com_height >= z_min)
    description: The centre of mass stays above a minimum height (no crouching or falling).
    params:
      z_min: {fit: auto}
  - name: support_contacts
    group: safety
    mode: null
    formula: G[0,H](contact_count >= n_min)
    description: At least a minimum number of feet support the body.
    params:
      n_min: {fit: auto}
  - name: vx_tracking
    group: tracking
    mode: null
    formula: G[0,H](vx_window_rel_error <= eps_vx)
    description: >-
      The forward speed the robot keeps follows the command within a share of it: the forward
      velocity averaged over the signal window (about one stride), as an error relative to the
      command, |vx_cmd - mean vx| / max(|vx_cmd|, 0.1 m/s). Averaged, the within-stride surge of a
      gait is not counted as error, so the fitted share is tight and moving smoothly but too slowly
      (or too fast) violates it; relative, one threshold serves slow and fast commands.
    params:
      eps_vx: {fit: auto}
  - name: vy_tracking
    group: tracking
    mode: null
    formula: G[0,H](vy_rel_error <= eps_vy)
    description: >-
      The lateral velocity follows the command within a share of it: the command-relative error
      |vy_cmd - vy| / max(|vy_cmd|, 0.1 m/s). Lateral commands are small (0 in evaluation and in the
      expert data); below 0.1 m/s the error is divided by that floor instead.
    params:
      eps_vy: {fit: auto}
  - name: walk_duty
    group: pattern
    mode: walking_trot
    formula: G[0,H](duty_walk_min <= duty_factor <= duty_walk_max)
    description: Walking-trot stance fraction stays in the expert's band (long stance, overlapping support).
    params:
      duty_walk_min: {fit: auto}
      duty_walk_max: {fit: auto}
  - name: walk_support
    group: pattern
    mode: walking_trot
    formula: G[0,H](p_3plus >= p3plus_walk_min)
    description: In a walking trot, three or four feet are down for part of every window (double support).
    params:
      p3plus_walk_min: {fit: auto}
  - name: walk_no_flight
    group: pattern
    mode: walking_trot
    formula: G[0,H](p_flight <= flight_walk_max)
    description: A walking trot has (almost) no flight phase.
    params:
      flight_walk_max: {fit: auto}
  - name: trot_diag_support
    group: pattern
    mode: trot
    formula: G[0,H](p_diag2 >= diag2_trot_min)
    description: In a trot, the body is carried on one diagonal pair (FL+HR or FR+HL) much of the time.
    params:
      diag2_trot_min: {fit: auto}
  - name: trot_diag_sync
    group: pattern
    mode: trot
    formula: G[0,H](diag_sync_error <= diag_sync_trot_max)
    description: The feet of each diagonal pair land and lift together.
    params:
      diag_sync_trot_max: {fit: auto}
  - name: trot_duty
    group: pattern
    mode: trot
    formula: G[0,H](duty_trot_min <= duty_factor <= duty_trot_max)
    description: Trot stance fraction stays in the expert's band.
    params:
      duty_trot_min: {fit: auto}
      duty_trot_max: {fit: auto}
  - name: bound_front_sync
    group: pattern
    mode: bound
    formula: G[0,H](front_sync_error <= front_sync_bound_max)
    description: In a bound, the two front feet land and lift together.
    params:
      front_sync_bound_max: {fit: auto}
  - name: bound_hind_sync
    group: pattern
    mode: bound
    formula: G[0,H](hind_sync_error <= hind_sync_bound_max)
    description: In a bound, the two hind feet land and lift together.
    params:
      hind_sync_bound_max: {fit: auto}
  - name: bound_alternation
    group: pattern
    mode: bound
    formula: G[0,H](p_front_pair >= front_pair_bound_min and p_hind_pair >= hind_pair_bound_min)
    description: A bound alternates between front-pair-only and hind-pair-only support within every window.
    params:
      front_pair_bound_min: {fit: auto}
      hind_pair_bound_min: {fit: auto}
  - name: bound_flight
    group: pattern
    mode: bound
    formula: G[0,H](p_flight >= flight_bound_min)
    description: A bound has a share of flight (no foot down) in every window.
    params:
      flight_bound_min: {fit: auto}
