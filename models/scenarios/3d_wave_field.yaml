# The 3D plant on the Wave Field (rolling ground from x = 1 m, waves along
# and across the walking direction), walking at 0.5 m/s, with the lateral
# foot-placement controller. Not an acceptance scenario: the 3D robot falls
# at 5.4 s, 2.5 m in (measured 18 Dec 2026; with the paper's controller,
# `controller: {heading_gain: 0}`, at 7.6 s, 5.0 m in; docs/walking-controller.md).
description: 3D walking at 0.5 m/s on the Wave Field
plant: 3d
duration: 20
terrain_file: terrains/wave_field.yaml
speed: 0.5
policy: gaits/train_periodic.jsonl
