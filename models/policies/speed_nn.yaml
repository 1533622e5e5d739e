# Speed regulation policy (the paper's Section IV): the periodic gaits on flat
# ground, one feature (the speed of the gait the step should follow).
name: speed_nn
method: mlp_tanh
features: [commanded_speed]
training:
  libraries: [../gaits/train_periodic.jsonl]
  kinds: [periodic]
  terrain_height: 0.0
# With 13 gaits an early-stopping split leaves 11 to fit (R^2 0.63 on the
# testing set that way); instead all 13 are fitted with a weight decay chosen
# by 5-fold cross-validation on them.
mlp: {hidden: [10], max_iterations: 500, validation_fraction: 0, max_validation_failures: 6,
      restarts: 8, seed: 1, weight_decay: [0.00001, 0.0001, 0.001, 0.01, 0.1], folds: 5}
