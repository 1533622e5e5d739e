# Terrain adaptation policy (the paper's Section VI-B.1): the periodic gaits
# over the speed x terrain-height grid, features (speed, next footfall height).
name: terrain_bili
method: bilinear_interpolation
features: [commanded_speed, terrain_height]
training:
  libraries: [../gaits/train_periodic.jsonl]
  kinds: [periodic]
