# Transition training set (issue 4; the paper's Section V): three-step
# optimizations from the periodic gait at v_i, unperturbed or with its
# initial state perturbed, to the periodic gait at v_j, for every ordered pair
# of distinct speeds in {0, 0.2, 0.4, 0.6} m/s on flat ground. Each of the
# three steps is one record. Backward speeds are left out: the periodic
# family's torso lean changes sign at v = 0 (docs/gait-design.md).
kind: transition
periodic_library: train_periodic.jsonl
steps: 3
terrain_height: 0.0
pairs: [[0.0, 0.2], [0.0, 0.4], [0.0, 0.6], [0.2, 0.0], [0.2, 0.4], [0.2, 0.6],
        [0.4, 0.0], [0.4, 0.2], [0.4, 0.6], [0.6, 0.0], [0.6, 0.2], [0.6, 0.4]]
perturbations:
  - {d_theta_rate: 10}
  - {d_theta_rate: -10}
  - {d_swing_leg_rate: 40}
  - {d_swing_leg_rate: -40}
# 96 RK4 steps per step (64 for the periodic gaits): with 64 a test
# transition from a +20 deg/s torso-rate perturbation verified with a
# continuity residual of 1.3e-6, over the 1e-6 bound.
optimizer: {rk4_steps: 96}
