source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.5447609556452164
  max_error_deg: 0.4235258005934205
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 82fd6146e7c836b1b8d5d7675ac902
  dx_mm: 12.831113136813489
  dy_mm: 0.39794166622392496
  yaw_deg: 0.0871249411132769
  fitness: 8.131172270592046
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 12.845946867695703
    dy_mm: 0.35456620947142586
    yaw_deg: 0.059415899316513025
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 3a2040483cdc15eee357e70a6295ea
  dx_mm: -0.0873172877280918
  dy_mm: 19.94769318801079
  yaw_deg: 0.7434820072802714
  fitness: 2.485456910893678
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: -0.7731683093108108
    dy_mm: 19.976228414504163
    yaw_deg: 0.6650441298752682
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7a6598d8491f8ce5402ae02e178790
  dx_mm: 1.5401552262986449
  dy_mm: -0.7612878010843707
  yaw_deg: 2.8320535519667427
  fitness: 24.08165583753519
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: 1.2758237806465917
    dy_mm: -0.8396268652541575
    yaw_deg: 2.859892239030333
