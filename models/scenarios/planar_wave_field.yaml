# Acceptance (the paper's Wave Field, in the sagittal plane): walking at
# 0.5 m/s onto terrains/wave_field.yaml, whose profile along x (5 cm
# amplitude, 2 m wavelength, from x = 1 m with a 1 m ramp) gives slopes of up
# to 9 deg that change sign every metre. The planar plant sees only that
# profile (y = 0). The terrain estimate is the last footfall's height.
description: planar walking at 0.5 m/s over the Wave Field
plant: planar
duration: 20
terrain_file: terrains/wave_field.yaml
speed: 0.5
policy: policies/terrain_bili.json
