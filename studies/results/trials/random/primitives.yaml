source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 0.01453922573509618
  max_error_deg: 0.005264098720711319
  rounds: 2
primitives:
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 025b3a3fa19f06ec69ffa0af0fc14a
  dx_mm: -2.4512553408409983
  dy_mm: 19.257118655981476
  yaw_deg: -1.7001835633786624
  fitness: 10.6045544563589
  rank: 1
  run: seed_1/direction_090
  from_initial:
    dx_mm: -3.2532360959062103
    dy_mm: 19.68603542494261
    yaw_deg: -1.6180988163459449
