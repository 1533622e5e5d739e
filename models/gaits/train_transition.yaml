# Transition training set (issue 4; the paper's Section V): three-step
# optimizations from the periodic gait at v_i, unperturbed or with its
# initial state perturbed, to the periodic gait at v_j, for every ordered pair
# of distinct speeds in {-0.4, -0.2, 0, 0.2, 0.4, 0.6} m/s on flat ground.
# Each of the three steps is one record. The perturbations span the testing
# set's (up to the paper's +-114 deg/s swing-leg rate), so the testing set,
# at other speeds, is held out without being an extrapolation.
kind: transition
periodic_library: train_periodic.jsonl
steps: 3
terrain_height: 0.0
pairs: [[-0.4, -0.2], [-0.4, 0.0], [-0.4, 0.2], [-0.4, 0.4], [-0.4, 0.6],
        [-0.2, -0.4], [-0.2, 0.0], [-0.2, 0.2], [-0.2, 0.4], [-0.2, 0.6],
        [0.0, -0.4], [0.0, -0.2], [0.0, 0.2], [0.0, 0.4], [0.0, 0.6],
        [0.2, -0.4], [0.2, -0.2], [0.2, 0.0], [0.2, 0.4], [0.2, 0.6],
        [0.4, -0.4], [0.4, -0.2], [0.4, 0.0], [0.4, 0.2], [0.4, 0.6],
        [0.6, -0.4], [0.6, -0.2], [0.6, 0.0], [0.6, 0.2], [0.6, 0.4]]
perturbations:
  - {d_theta_rate: 10}
  - {d_theta_rate: -10}
  - {d_swing_leg_rate: 57}
  - {d_swing_leg_rate: -57}
  - {d_theta_rate: 20}
  - {d_theta_rate: -20}
  - {d_swing_leg_rate: 114}
  - {d_swing_leg_rate: -114}
# 96 RK4 steps per step: with 64 a test transition from a +20 deg/s torso-rate
# perturbation verified with a continuity residual of 1.3e-6, over the 1e-6
# bound. The torso-pitch cost of the periodic gaits (train_periodic.yaml).
optimizer: {rk4_steps: 96, torso_pitch_weight: 1000}
