# Periodic testing set of the paper (Sec. VI-A): 25 speeds x 11 terrain heights.
kind: periodic_grid
speed: {min: -1.2, max: 1.2, step: 0.1}            # m/s
terrain_height: {min: -0.1, max: 0.1, step: 0.02}  # m, next footfall above the stance foot
# A small cost on the torso pitch, (N m)^2/rad^2 times the integral of theta^2:
# without it every gait leans onto the 0.2 rad torso bound, one way for
# v >= 0 and the other for v < 0, and the family jumps at v = 0. With it the
# lean stays within 2 deg, the torque integral rises by at most 1.5 %, and
# neighbouring gaits differ smoothly (docs/gait-design.md). 96 RK4 steps per
# step: with 64 the fastest gaits onto lower treads verified with periodicity
# residuals up to 1.2e-6, over the 1e-6 bound.
optimizer: {torso_pitch_weight: 1000, rk4_steps: 96}
