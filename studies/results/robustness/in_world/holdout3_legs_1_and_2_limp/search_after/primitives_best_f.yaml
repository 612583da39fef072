source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e02ab07a229ae968de3cbb17007294
  dx_mm: 16.35317099636179
  dy_mm: 0.4394721836362933
  yaw_deg: 10.544285446533788
  fitness: 6.306441430202545
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 00e208f563f18775b373d99cf0bb81
  dx_mm: 3.2864605896676182
  dy_mm: 21.145044210442148
  yaw_deg: 6.672050236642632
  fitness: 8.359933900181233
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 180.0
  chromosome:
  - a541350296c80c664697180179a477
  dx_mm: 1.5130793530428872
  dy_mm: -0.16718913084683243
  yaw_deg: -0.9345633884421132
  fitness: 27.472374323689838
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4ffbe7c7b48c659d4e80046c7d425
  - d4efbe7b6976b448d5e90236b6c345
  dx_mm: -0.1945818320670448
  dy_mm: -20.171158218453698
  yaw_deg: -3.817407150774784
  fitness: 11.968986359049609
  rank: 0
  run: direction_270
