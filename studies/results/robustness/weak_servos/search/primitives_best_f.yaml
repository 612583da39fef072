source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 82fd6146e7c836b1b8d5d7675ac902
  dx_mm: 12.845946867695703
  dy_mm: 0.35456620947142586
  yaw_deg: 0.059415899316513025
  fitness: 8.131172270592046
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 11f119e66fa887b2e393ccadf0b992
  dx_mm: 12.947087129721481
  dy_mm: 13.014549536415402
  yaw_deg: 3.1733059418670897
  fitness: 12.946528335570541
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 3a2040483cdc15eee357e70a6295ea
  dx_mm: -0.7731683093108108
  dy_mm: 19.976228414504163
  yaw_deg: 0.6650441298752682
  fitness: 2.485456910893678
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0477bf3a373aa528806e566dc65432
  dx_mm: -8.559924562166808
  dy_mm: 9.541522965079858
  yaw_deg: 1.7669415003970712
  fitness: 29.63018831253335
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7a6598d8491f8ce5402ae02e178790
  dx_mm: 1.2758237806465917
  dy_mm: -0.8396268652541575
  yaw_deg: 2.859892239030333
  fitness: 24.08165583753519
  rank: 0
  run: direction_180
