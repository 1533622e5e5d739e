# Transition testing set: the same construction between the testing grid's
# speeds {0.1, 0.3, 0.5} m/s, with larger perturbations than the training
# set's, kept apart from it.
kind: transition
periodic_library: test_periodic.jsonl
steps: 3
terrain_height: 0.0
pairs: [[0.1, 0.3], [0.1, 0.5], [0.3, 0.1], [0.3, 0.5], [0.5, 0.1], [0.5, 0.3]]
perturbations:
  - {d_theta_rate: 20}
  - {d_theta_rate: -20}
  - {d_swing_leg_rate: 60}
  - {d_swing_leg_rate: -60}
# 96 RK4 steps per step (64 for the periodic gaits): with 64 a test
# transition from a +20 deg/s torso-rate perturbation verified with a
# continuity residual of 1.3e-6, over the 1e-6 bound.
optimizer: {rk4_steps: 96}
