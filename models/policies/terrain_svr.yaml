# Terrain adaptation policy (the paper's Section VI-B.1): the periodic gaits
# over the speed x terrain-height grid, features (speed, next footfall height).
name: terrain_svr
method: svr_rbf
features: [commanded_speed, terrain_height]
training:
  libraries: [../gaits/train_periodic.jsonl]
  kinds: [periodic]
# Narrow kernels too (gamma up to 30 in standardized units): the
# periodic family bends where active constraints change (docs/learning.md).
svr: {folds: 5, seed: 1, c: [10, 100, 1000, 10000], gamma: [1, 3, 10, 30], epsilon: [0.001, 0.01]}
