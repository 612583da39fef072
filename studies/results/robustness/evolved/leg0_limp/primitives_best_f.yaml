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
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 4.075819634607139
  dy_mm: 2.3597656527805397
  yaw_deg: -0.8690499257455822
  fitness: 54.20091691889035
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: 3.19772996953786
  dy_mm: 5.80702313338838
  yaw_deg: -0.3031157471708415
  fitness: 47.74647800138765
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -2.7808130165621328
  dy_mm: 2.930415549385133
  yaw_deg: -2.7417325976361133
  fitness: 22.51734983101301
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
