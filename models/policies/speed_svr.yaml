# Speed regulation policy (the paper's Section IV): the periodic gaits on flat
# ground, one feature (the speed of the gait the step should follow).
name: speed_svr
method: svr_rbf
features: [commanded_speed]
training:
  libraries: [../gaits/train_periodic.jsonl]
  kinds: [periodic]
  terrain_height: 0.0
svr: {folds: 5, seed: 1}
