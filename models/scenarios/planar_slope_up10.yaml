# Acceptance (issue 5, the paper's Fig. 10 setting): walking at 0.5 m/s onto
# a 10 deg uphill slope (level for the first 2 m), the policy choosing
# each step's gait from the commanded speed and the terrain height; no fall.
description: planar walking at 0.5 m/s onto a 10 deg uphill slope
plant: planar
duration: 20
terrain_file: terrains/slope_up10.yaml
speed: 0.5
policy: gaits/train_periodic.jsonl
