source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 0.7113410152138678
  max_error_deg: 0.19162263087735099
  rounds: 1
primitives:
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 627294e13ae36d2bbdec60ae2ebc29
  dx_mm: -0.9511878594028835
  dy_mm: 19.116812614824557
  yaw_deg: -0.3961383448261212
  fitness: 1.358406419580855
  rank: 0
  run: seed_3/direction_090
  from_initial:
    dx_mm: -0.17614602010690367
    dy_mm: 19.974621052803393
    yaw_deg: -0.5826518850257042
- kind: translation
  direction_deg: 135.0
  chromosome:
  - e721737a53d4e24504ef618d956140
  dx_mm: -14.295993326393553
  dy_mm: 14.346700004369705
  yaw_deg: -5.404585547494396
  fitness: 1.2431364151873905
  rank: 0
  run: seed_2/direction_135
  from_initial:
    dx_mm: -14.145129312954895
    dy_mm: 14.119830683298401
    yaw_deg: -5.3326700811443954
