# Acceptance (3D, the paper's Exp. 9): from standing to 0.5 m/s, back to
# standing, backward at 0.3 m/s and standing again, 8 s each.
description: 3D speed profile 0, 0.5, 0, -0.3, 0 m/s
plant: 3d
duration: 40
terrain_file: terrains/flat.yaml
speed_profile:
  - {start: 0, speed: 0}
  - {start: 8, speed: 0.5}
  - {start: 16, speed: 0}
  - {start: 24, speed: -0.3}
  - {start: 32, speed: 0}
policy: gaits/train_periodic.jsonl
