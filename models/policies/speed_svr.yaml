# Speed regulation policy (the paper's Section IV): the periodic gaits on flat
# ground, one feature (the speed of the gait the step should follow).
name: speed_svr
method: svr_rbf
features: [commanded_speed]
training:
  libraries: [../gaits/train_periodic.jsonl]
  kinds: [periodic]
  terrain_height: 0.0
# Narrow kernels too (gamma up to 30 in standardized units): the
# periodic family bends where active constraints change (docs/learning.md).
svr: {folds: 5, seed: 1, c: [10, 100, 1000, 10000], gamma: [1, 3, 10, 30], epsilon: [0.001, 0.01]}
