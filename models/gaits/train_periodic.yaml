# Periodic training set of the paper (Sec. VI-A): 13 speeds x 5 terrain heights.
kind: periodic_grid
speed: {min: -1.2, max: 1.2, step: 0.2}            # m/s
terrain_height: {min: -0.1, max: 0.1, step: 0.05}  # m, next footfall above the stance foot
