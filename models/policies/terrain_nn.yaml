# Terrain adaptation policy (the paper's Section VI-B.1): the periodic gaits
# over the speed x terrain-height grid, features (speed, next footfall height).
name: terrain_nn
method: mlp_tanh
features: [commanded_speed, terrain_height]
training:
  libraries: [../gaits/train_periodic.jsonl]
  kinds: [periodic]
mlp: {hidden: [12], max_iterations: 500, validation_fraction: 0.15, max_validation_failures: 6,
      restarts: 8, seed: 1}
