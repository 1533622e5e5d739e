# Acceptance (3D, the paper's Exp. 3): walking at 0.5 m/s, a 200 N forward
# push on the torso for 0.35 s (docs/walking-controller.md).
description: 3D walking at 0.5 m/s, pushed forward with 200 N for 0.35 s
plant: 3d
duration: 20
terrain_file: terrains/flat.yaml
speed: 0.5
pushes:
  - {start: 8.0, duration: 0.35, force: 200, direction: forward}
policy: gaits/train_periodic.jsonl
