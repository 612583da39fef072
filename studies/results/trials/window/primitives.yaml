source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 0.00335690352043639
  max_error_deg: 0.0025206755391409263
  rounds: 1
primitives:
- kind: translation
  direction_deg: 90.0
  chromosome:
  - b65ca34fa60a74e4d275a2a7f6e7cf
  dx_mm: 1.506259770062432
  dy_mm: 15.15328482001867
  yaw_deg: 1.6695672593254574
  fitness: 9.88337150209466
  rank: 0
  run: seed_1/direction_090
  from_initial:
    dx_mm: 1.0570184867032741
    dy_mm: 14.479703363288456
    yaw_deg: 1.50716700778357
