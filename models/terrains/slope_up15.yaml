# A 15 deg uphill from x = 2 m on.
terrain:
  type: slope
  angle_deg: 15.0
  heading_deg: 0.0
  start: 2.0
  height: 0.0
  whole_plane: false
