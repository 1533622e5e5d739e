# Acceptance (3D): walking at 0.5 m/s onto a 10 deg downhill from x = 2 m.
description: 3D walking at 0.5 m/s onto a 10 deg downhill slope
plant: 3d
duration: 20
terrain_file: terrains/slope_down10.yaml
speed: 0.5
policy: gaits/train_periodic.jsonl
