source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 0->90
  - 0->270
  - 90->270
  - 180->90
  - 180->270
  - 270->90
  - 270->270
  max_error_mm: 7.001393551797408
  max_error_deg: 2.245913087682572
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e02ab07a229ad968de3cbb17007294
  dx_mm: 17.23347665130551
  dy_mm: 0.5039320615197124
  yaw_deg: 9.53357792755622
  fitness: 6.306441430202545
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 16.35317099636179
    dy_mm: 0.4394721836362933
    yaw_deg: 10.544285446533788
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 00e208f563f18775b373d99cf0bb81
  dx_mm: -2.44537360672712
  dy_mm: 18.629159619322174
  yaw_deg: 7.735178966289638
  fitness: 8.359933900181233
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: 3.2864605896676182
    dy_mm: 21.145044210442148
    yaw_deg: 6.672050236642632
- kind: translation
  direction_deg: 180.0
  chromosome:
  - a541350296c80c664697180179a477
  dx_mm: 3.3752426232900667
  dy_mm: -0.39786690375612743
  yaw_deg: -1.147328716107312
  fitness: 27.472374323689838
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: 1.5130793530428872
    dy_mm: -0.16718913084683243
    yaw_deg: -0.9345633884421132
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4ffbe7c7b48c659d4e80046c7d425
  - d4efbe7b6976b448d5e90236b6c345
  dx_mm: 0.08945981926354282
  dy_mm: -15.108101184589044
  yaw_deg: -3.241219771010282
  fitness: 11.968986359049609
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: -0.1945818320670448
    dy_mm: -20.171158218453698
    yaw_deg: -3.817407150774784
