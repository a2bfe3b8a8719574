specloco_spec_set: 1
name: human-ga
setting: ga
description: >-
  Hand-written gait-agnostic spec set (the paper's Human-STL baseline), following the examples of
  paper section III-A: motor torque limit (fixed at the 18 N·m actuator limit), roll and pitch bounds,
  minimum centre-of-mass height, minimum number of support contacts, forward and lateral velocity
  tracking relative to the command (the error divided by max(|command|, 0.1 m/s), so one threshold
  serves slow and fast commands; the forward velocity averaged over the signal window, about one
  stride). Thresholds are symbolic and fitted from expert data (`specloco fit`).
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
