# Acceptance (3D, the paper's Exp. 4): 0.2 m/s down a 22 deg slope from
# x = 2 m, at least 15 m of it.
description: 3D walking at 0.2 m/s down a 22 deg slope
plant: 3d
duration: 90
terrain_file: terrains/slope_down22.yaml
speed: 0.2
policy: gaits/train_periodic.jsonl
