# Acceptance (3D): 20 m across the 3D Wave Field's crests at 30 deg to its
# troughs (the heading command turns the robot from 0 to 30 deg).
description: 3D walking at 0.5 m/s across the Wave Field at 30 deg
plant: 3d
duration: 45
terrain_file: terrains/wave_field_3d.yaml
speed_profile:
  - {start: 0, speed: 0.5, heading_deg: 30}
policy: gaits/train_periodic.jsonl
