# Transition testing set: the same construction between the testing grid's
# speeds {-0.3, -0.1, 0.1, 0.3, 0.5} m/s, with larger perturbations than the
# training set's (the swing-leg rate up to the paper's +-114 deg/s), kept
# apart from it.
kind: transition
periodic_library: test_periodic.jsonl
steps: 3
terrain_height: 0.0
pairs: [[-0.3, -0.1], [-0.3, 0.1], [-0.3, 0.3], [-0.3, 0.5],
        [-0.1, -0.3], [-0.1, 0.1], [-0.1, 0.3], [-0.1, 0.5],
        [0.1, -0.3], [0.1, -0.1], [0.1, 0.3], [0.1, 0.5],
        [0.3, -0.3], [0.3, -0.1], [0.3, 0.1], [0.3, 0.5],
        [0.5, -0.3], [0.5, -0.1], [0.5, 0.1], [0.5, 0.3]]
perturbations:
  - {d_theta_rate: 20}
  - {d_theta_rate: -20}
  - {d_swing_leg_rate: 114}
  - {d_swing_leg_rate: -114}
# 96 RK4 steps per step, the torso-pitch cost of the periodic gaits.
optimizer: {rk4_steps: 96, torso_pitch_weight: 1000}
