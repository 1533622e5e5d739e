# Acceptance (3D, the paper's Exp. 3): a 200 N backward push on the torso for
# 0.35 s while walking at 0.5 m/s, the full 3D plant with the lateral
# foot-placement and heading controllers; the acceptance test moves the push
# over 8 times within a step (docs/walking-controller.md, "The 3D acceptance").
description: 3D walking at 0.5 m/s, pushed backward with 200 N for 0.35 s
plant: 3d
duration: 20
terrain_file: terrains/flat.yaml
speed: 0.5
pushes:
  - {start: 8.0, duration: 0.35, force: 200, direction: backward}
policy: gaits/train_periodic.jsonl
