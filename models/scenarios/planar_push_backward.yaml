# Acceptance (issue 5, the paper's Fig. 9 setting): walking at 0.5 m/s, the
# torso is pushed backward with 200 N for 0.35 s (70 N s) at t = 8 s, after the
# gait has settled; no fall, and the speed recovers.
description: planar walking at 0.5 m/s, pushed backward with 200 N for 0.35 s
plant: planar
duration: 20
terrain_file: terrains/flat.yaml
speed: 0.5
pushes:
  - {start: 8.0, duration: 0.35, force: 200, direction: backward}
policy: gaits/train_periodic.jsonl
