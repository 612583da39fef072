primitives:
- direction_deg: 0.0
  chromosome:
  - 1e7fbe4953cf182ce3be71e0a7c6c8
  dx_mm: 19.556982849182013
  dy_mm: 1.404560876770541
  yaw_deg: 1.6041699196082928
  fitness: 3.1564213064605546
  transitions: 2
  sim_time_s: 1.16
