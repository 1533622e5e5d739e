# Steps from x = 1 m: 0.5 m blocks over 20 m whose heights walk randomly by at
# most 5 cm per edge and stay within 10 cm of the ground; each edge is a 2 cm
# smooth ramp so that a foot sphere never meets a vertical wall.
terrain:
  type: random_blocks
  seed: 2017
  height: 0.0
  start: 1.0
  length: 20.0
  block_length: 0.5
  max_step: 0.05
  max_height: 0.1
  ramp_length: 0.02
