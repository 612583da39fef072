source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e01ab05a238ae967ef2cbb17017294
  dx_mm: 19.964625675833723
  dy_mm: -0.37928309144086536
  yaw_deg: 9.232851467665691
  fitness: 4.08343198032467
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 01e018f565f28885b383dbacf0bb72
  dx_mm: 0.9927135002826514
  dy_mm: 18.879205548877305
  yaw_deg: 10.467990153462218
  fitness: 3.347581710810013
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 4abebb865c886af8fec499b8fd8947
  dx_mm: -17.20812629245868
  dy_mm: 0.003014087928512394
  yaw_deg: -3.137171894238812
  fitness: 7.547940698059403
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4efbe7c7b67c759d5e80137c7d425
  - d4eebf7b6a77b558d5e90246c6c335
  dx_mm: -0.22999925886135092
  dy_mm: -16.20562179714379
  yaw_deg: -1.644285997199478
  fitness: 7.403870650098176
  rank: 0
  run: direction_270
