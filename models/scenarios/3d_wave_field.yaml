# The 3D plant on the Wave Field (rolling ground from x = 1 m, waves along
# and across the walking direction), walking at 0.5 m/s. Not an acceptance
# scenario of the planar controller: 3D walking needs lateral foot placement.
description: 3D walking at 0.5 m/s on the Wave Field
plant: 3d
duration: 20
terrain_file: terrains/wave_field.yaml
speed: 0.5
policy: gaits/train_periodic.jsonl
