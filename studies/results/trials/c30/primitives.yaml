source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 0.0026837772928814713
  max_error_deg: 9.234000768115758e-05
  rounds: 2
primitives:
- kind: translation
  direction_deg: 90.0
  chromosome:
  - c1e1185bd98579253542ca4fe91de6
  dx_mm: 0.22690727095920638
  dy_mm: 20.39820590575107
  yaw_deg: 0.27461633711012134
  fitness: 2.6913209248414094
  rank: 1
  run: seed_1/direction_090
  from_initial:
    dx_mm: 0.22694795174895777
    dy_mm: 19.846423095893577
    yaw_deg: -0.41381794287253637
