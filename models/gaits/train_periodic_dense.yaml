# Dense periodic training set: the paper's range at four times its density
# (0.05 m/s x 0.0125 m; the paper's Sec. VI-A grid is 0.2 m/s x 0.05 m,
# train_periodic.yaml). The optimal family bends where a constraint enters or
# leaves the active set (impact friction at 0.725 m/s, motor torque at
# 0.775 m/s, the knee bound near h = 0 and above 0.95 m/s); interpolation on
# the paper's grid cuts those bends by up to 1.4 deg, on this one by 0.14 deg
# at most (docs/learning.md). 49 speeds x 17 terrain heights.
kind: periodic_grid
speed: {min: -1.2, max: 1.2, step: 0.05}             # m/s
terrain_height: {min: -0.1, max: 0.1, step: 0.0125}  # m, next footfall above the stance foot
# The same optimizer settings as the paper's sets (train_periodic.yaml says why).
optimizer: {torso_pitch_weight: 1000, rk4_steps: 96}
