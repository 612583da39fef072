primitives:
- direction_deg: 0.0
  chromosome:
  - 945d44af1aef4a760d92ee45074a50
  dx_mm: 20.718554927498253
  dy_mm: 0.6165418531411232
  yaw_deg: -0.7793247034132745
  fitness: 2.5867525595130543
  transitions: 2
  sim_time_s: 1.48
