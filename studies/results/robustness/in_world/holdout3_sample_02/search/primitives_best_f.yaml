source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 82ed4046f6c954c0b9b4f7674ccb25
  dx_mm: 2.1060816261835558
  dy_mm: -1.617018124443604
  yaw_deg: 0.6702278634349214
  fitness: 40.625848260285984
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 02f14bf66e9699c1f384dabcf0abb5
  dx_mm: 9.278176173275208
  dy_mm: 11.027155097874108
  yaw_deg: 2.7178878036684386
  fitness: 27.46073145346466
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 392051483ccc26ffc677d71a7274d8
  dx_mm: 2.1525064796568767
  dy_mm: 14.415181674821577
  yaw_deg: 0.593513436098016
  fitness: 19.012160154161585
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0666ae4b38199537807c665cb55433
  dx_mm: -5.02667739788803
  dy_mm: 6.016866377212425
  yaw_deg: 0.6271305247563738
  fitness: 42.91129455608062
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7a5689f8693f8cd3413ae01d3886b3
  dx_mm: 4.306719666520064
  dy_mm: 1.3393019614332915
  yaw_deg: -0.23613923464463846
  fitness: 56.42048557037825
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - f998214a9bbc62988568f99fb4b8f6
  dx_mm: -4.9318228769642705
  dy_mm: -7.804729822661185
  yaw_deg: 0.5364032715856443
  fitness: 33.31587977826504
  rank: 0
  run: direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d5ee9e8e5a05b829e4d90029c7c432
  dx_mm: 0.9800188624055544
  dy_mm: -16.013978495092125
  yaw_deg: -0.27616745611150895
  fitness: 17.172229083932177
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc3eb50f546d7c3283783e2e07a07b
  dx_mm: 11.768377052256636
  dy_mm: -11.889146796168378
  yaw_deg: -2.0617664435022816
  fitness: 23.95379511169892
  rank: 0
  run: direction_315
