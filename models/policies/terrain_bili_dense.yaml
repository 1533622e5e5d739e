# Terrain adaptation policy on the dense periodic library: the same method and
# features as terrain_bili, on the 0.05 m/s x 0.0125 m grid instead of the
# paper's 0.2 m/s x 0.05 m (train_periodic_dense.yaml says why), tested on the
# grid twice as fine.
name: terrain_bili_dense
method: bilinear_interpolation
features: [commanded_speed, terrain_height]
training:
  libraries: [../gaits/train_periodic_dense.jsonl]
  kinds: [periodic]
testing:
  libraries: [../gaits/test_periodic_dense.jsonl]
