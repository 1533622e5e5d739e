# Acceptance (issue 5): 20 s of planar walking at 1.2 m/s on flat ground; no
# fall, and a steady speed error below 0.05 m/s after the first 3 s.
description: planar walking at 1.2 m/s on flat ground
plant: planar
duration: 20
terrain_file: terrains/flat.yaml
speed: 1.2
policy: gaits/train_periodic.jsonl
