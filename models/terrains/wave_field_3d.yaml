# A Wave Field for the 3D robot (after the paper's Sec. VIII-C): troughs
# along x, 0.1 m deep waves 1.5 m apart sideways (y = 0 is a trough's
# bottom; under the feet, 0.18 m to either side, the ground slopes sideways
# by 16 deg, at most 23 deg between trough and crest), and 5 cm waves 2 m long
# along x; faded in over 1 m from x = 1 m.
terrain:
  type: wave_field
  height: 0.0
  amplitude_x: 0.05
  wavelength_x: 2.0
  phase_x: 0.0
  amplitude_y: 0.1
  wavelength_y: 1.5
  phase_y: -1.5707963267948966
  start: 1.0
  ramp_length: 1.0
