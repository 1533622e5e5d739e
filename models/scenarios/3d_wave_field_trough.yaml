# Acceptance (3D, the paper's Exp. 6-8): 20 m along a trough of the 3D Wave
# Field (terrains/wave_field_3d.yaml) at 0.5 m/s.
description: 3D walking at 0.5 m/s along a trough of the Wave Field
plant: 3d
duration: 45
terrain_file: terrains/wave_field_3d.yaml
speed: 0.5
policy: gaits/train_periodic.jsonl
