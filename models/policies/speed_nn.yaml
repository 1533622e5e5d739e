# Speed regulation policy (the paper's Section IV): the periodic gaits on flat
# ground, one feature (the speed of the gait the step should follow).
name: speed_nn
method: mlp_tanh
features: [commanded_speed]
training:
  libraries: [../gaits/train_periodic.jsonl]
  kinds: [periodic]
  terrain_height: 0.0
mlp: {hidden: [10], max_iterations: 500, validation_fraction: 0.15, max_validation_failures: 6,
      restarts: 8, seed: 1}
