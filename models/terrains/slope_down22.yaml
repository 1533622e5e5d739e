# The paper's Exp. 4 (its Table II): a 22 deg downhill, from x = 2 m on.
terrain:
  type: slope
  angle_deg: -22.0
  heading_deg: 0.0
  start: 2.0
  height: 0.0
  whole_plane: false
