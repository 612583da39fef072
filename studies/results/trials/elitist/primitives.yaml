source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 0.0028554919958268202
  max_error_deg: 0.0021719195624543275
  rounds: 1
primitives:
- kind: translation
  direction_deg: 90.0
  chromosome:
  - a63da91b0603e8f86d764b5e9a32fb
  dx_mm: -0.24869204795824643
  dy_mm: 19.668889172770278
  yaw_deg: -2.5500659526915985
  fitness: 2.4630219113331395
  rank: 0
  run: seed_1/direction_090
  from_initial:
    dx_mm: 0.07201275191751015
    dy_mm: 20.162569086033603
    yaw_deg: -2.370937224389283
