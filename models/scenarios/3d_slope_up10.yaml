# Acceptance (3D): the full 3D plant walking at 0.5 m/s onto a 10 deg uphill
# slope (level for the first 2 m), the planar gait policy with the lateral
# foot-placement controller; no fall. The contact's spin friction keeps the
# heading: without it the robot turned 80 deg across the slope and fell
# (docs/plant.md).
description: 3D walking at 0.5 m/s up a 10 deg slope
plant: 3d
duration: 20
terrain_file: terrains/slope_up10.yaml
speed: 0.5
policy: gaits/train_periodic.jsonl
