source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 0.082577107844435
  max_error_deg: 0.014282915919955563
  rounds: 1
primitives:
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 0a0186578bb5e1d5284e66bb5ea152
  dx_mm: 3.0296782336276413
  dy_mm: 21.285067302421083
  yaw_deg: 4.522256529516784
  fitness: 4.9211744166681495
  rank: 0
  run: seed_3/direction_090
  from_initial:
    dx_mm: 1.278831960333109
    dy_mm: 17.96176836400234
    yaw_deg: 3.976846910451494
