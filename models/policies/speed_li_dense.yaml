# Speed regulation policy on the dense periodic library: the same method and
# feature as speed_li, its training gaits 0.05 m/s apart instead of 0.2
# (train_periodic_dense.yaml says why), tested on gaits 0.025 m/s apart.
name: speed_li_dense
method: linear_interpolation
features: [commanded_speed]
training:
  libraries: [../gaits/train_periodic_dense.jsonl]
  kinds: [periodic]
  terrain_height: 0.0
testing:
  libraries: [../gaits/test_periodic_dense.jsonl]
