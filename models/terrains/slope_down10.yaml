# Level for the first 2 m, then downhill at 10 deg in the walking direction (+x).
terrain:
  type: slope
  angle_deg: -10.0
  heading_deg: 0.0
  start: 2.0
  height: 0.0
  whole_plane: false
