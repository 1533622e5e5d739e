# Acceptance (3D): the full 3D plant walking 20 s at 0.5 m/s on flat ground,
# the planar gait policy augmented with the lateral foot-placement controller
# (the paper's Section II); no fall. Heading is not controlled (MARLO has no
# yaw actuator), so the path may curve.
description: 3D walking at 0.5 m/s on flat ground
plant: 3d
duration: 20
terrain_file: terrains/flat.yaml
speed: 0.5
policy: gaits/train_periodic.jsonl
