# Gait-aware specification set; thresholds per regime carry the regime as a suffix.
shared:
  - name: roll_limit
    category: safety
    regime: all
    formula: G[0,H](|roll| <= roll_max)
  - name: lateral_tracking
    category: tracking
    regime: all
    formula: G[0,H](vy_error <= eps_vy)
    parameters:
      - eps_vy_walk: 0.10
      - eps_vy_trot: 0.15
      - eps_vy_bound: 0.25
per_regime:
  - name: height_walk
    category: safety
    regime: walking_trot
    formula: G[0,H](base_height >= h_min_walk)
  - name: height_trot
    category: safety
    regime: trot
    formula: G[0,H](base_height >= h_min_trot)
  - name: height_bound
    category: safety
    regime: bound
    formula: G[0,H](base_height >= h_min_bound)
  - name: duty_walk
    category: gait
    regime: walking_trot
    formula: G[0,H](duty_factor >= df_min_walk)
  - name: duty_trot
    category: gait
    regime: trot
    formula: G[0,H](duty_factor >= df_min_trot)
  - name: flight_bound
    category: gait
    regime: bound
    formula: F[0,H](p_flight >= p_fl_min_trot)
