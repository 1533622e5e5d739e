# Testing set of the dense training set (train_periodic_dense.yaml), built as
# the paper builds its testing set: the same range on a grid twice as fine
# (0.025 m/s x 0.00625 m), so that three of every four gaits are held out.
# 97 speeds x 33 terrain heights.
kind: periodic_grid
speed: {min: -1.2, max: 1.2, step: 0.025}              # m/s
terrain_height: {min: -0.1, max: 0.1, step: 0.00625}   # m, next footfall above the stance foot
# The same optimizer settings as the paper's sets (train_periodic.yaml says why).
optimizer: {torso_pitch_weight: 1000, rk4_steps: 96}
