# Acceptance (random terrain, in the sagittal plane): walking at 0.5 m/s over
# seeded random blocks, 0.5 m long, each at most 3 cm above or below the one
# before (within +-0.1 m overall), with 2 cm edge ramps. The controller has no
# preview: the terrain estimate is the last footfall's height. Steps of up to
# 4 and 5 cm trip the robot at a first riser (docs/walking-controller.md).
description: planar walking at 0.5 m/s over random blocks with steps of up to 3 cm
plant: planar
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
