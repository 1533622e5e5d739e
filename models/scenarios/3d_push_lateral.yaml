# Acceptance (3D): walking at 0.5 m/s, a 150 N push to the left on the torso
# for 0.35 s (docs/walking-controller.md).
description: 3D walking at 0.5 m/s, pushed left with 150 N for 0.35 s
plant: 3d
duration: 20
terrain_file: terrains/flat.yaml
speed: 0.5
pushes:
  - {start: 8.0, duration: 0.35, force: 150, direction: left}
policy: gaits/train_periodic.jsonl
