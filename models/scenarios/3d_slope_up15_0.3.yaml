# Acceptance (3D): 0.3 m/s up a 15 deg slope from x = 2 m.
description: 3D walking at 0.3 m/s up a 15 deg slope
plant: 3d
duration: 40
terrain_file: terrains/slope_up15.yaml
speed: 0.3
policy: gaits/train_periodic.jsonl
