# Periodic testing set of the paper (Sec. VI-A): 25 speeds x 11 terrain heights.
kind: periodic_grid
speed: {min: -1.2, max: 1.2, step: 0.1}            # m/s
terrain_height: {min: -0.1, max: 0.1, step: 0.02}  # m, next footfall above the stance foot
