# Acceptance (3D, the paper's Exp. 5): 20 m over seeded random blocks with
# steps of up to 5 cm (terrains/random_blocks.yaml) at 0.5 m/s.
description: 3D walking at 0.5 m/s over random blocks with steps up to 5 cm
plant: 3d
duration: 45
terrain_file: terrains/random_blocks.yaml
speed: 0.5
policy: gaits/train_periodic.jsonl
