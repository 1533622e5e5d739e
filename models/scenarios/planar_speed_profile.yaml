# Acceptance (issue 5): the speed profile 0, 1.0, -0.5, 0 m/s, 5 s each, on
# flat ground: tracked (each segment scored after its first 3 s), no fall.
description: planar speed profile 0, 1.0, -0.5, 0 m/s (5 s each)
plant: planar
duration: 20
terrain_file: terrains/flat.yaml
speed_profile:
  - {start: 0, speed: 0.0}
  - {start: 5, speed: 1.0}
  - {start: 10, speed: -0.5}
  - {start: 15, speed: 0.0}
policy: gaits/train_periodic.jsonl
