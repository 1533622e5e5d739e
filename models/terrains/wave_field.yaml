# Rolling ground from x = 1 m: 5 cm waves 2 m long in the walking direction and
# 3 cm waves 1.5 m long sideways, faded in over 1 m so that the ground stays
# smooth where they begin. The steepest slope is about 11 deg.
terrain:
  type: wave_field
  height: 0.0
  amplitude_x: 0.05
  wavelength_x: 2.0
  phase_x: 0.0
  amplitude_y: 0.03
  wavelength_y: 1.5
  phase_y: 0.0
  start: 1.0
  ramp_length: 1.0
