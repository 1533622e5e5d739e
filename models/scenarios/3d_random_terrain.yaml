# Acceptance (3D): walking at 0.5 m/s over the seeded random blocks of
# planar_random_terrain.yaml (0.5 m long, steps of up to 3 cm), the full 3D
# plant with the lateral foot-placement controller; no fall.
description: 3D walking at 0.5 m/s over random blocks with steps of up to 3 cm
plant: 3d
duration: 20
terrain:
  type: random_blocks
  seed: 2017
  height: 0.0
  start: 1.0
  length: 20.0
  block_length: 0.5
  max_step: 0.03
  max_height: 0.1
  ramp_length: 0.02
speed: 0.5
policy: policies/terrain_bili.json
