source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 17.506021892880405
  dy_mm: -0.12494810878646334
  yaw_deg: 1.6632480221084776
  fitness: 14.828251340602609
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 13.932956305321497
  dy_mm: 14.42354022695608
  yaw_deg: 0.5029916452088614
  fitness: 3.24591565167934
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: 0.35490659188042095
  dy_mm: 19.694934181116203
  yaw_deg: -1.2486494573477607
  fitness: 4.167762473470226
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -13.460488175451362
  dy_mm: 12.95190335574143
  yaw_deg: 2.4306637709583705
  fitness: 3.137394446115799
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -17.025682612056823
  dy_mm: -2.6775025721457624
  yaw_deg: 1.5369409070291482
  fitness: 7.572648485222565
  rank: 0
  run: direction_180
