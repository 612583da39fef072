source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 0->90
  - 0->270
  - 90->90
  - 90->180
  - 90->270
  - 180->90
  - 180->270
  - 270->90
  - 270->180
  - 270->270
  max_error_mm: 8.597609430161183
  max_error_deg: 1.8297432199273889
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e01ab05a238ae967ef2cbb17017294
  dx_mm: 19.280228645408613
  dy_mm: 1.5536547253878403
  yaw_deg: 8.111107896475927
  fitness: 4.08343198032467
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 19.964625675833723
    dy_mm: -0.37928309144086536
    yaw_deg: 9.232851467665691
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 01e018f564f28885b383dbacf0bb72
  dx_mm: -0.2822035344548973
  dy_mm: 22.436244118718882
  yaw_deg: 11.685059782219351
  fitness: 3.347581710810013
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: 0.9927135002826514
    dy_mm: 18.879205548877305
    yaw_deg: 10.467990153462218
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 4abebb864c886af8fec499b8fd8947
  dx_mm: -15.613898084614778
  dy_mm: -0.4717081823167284
  yaw_deg: -3.021001624640417
  fitness: 7.547940698059403
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -17.20812629245868
    dy_mm: 0.003014087928512394
    yaw_deg: -3.137171894238812
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4efbe6c7b67c759d5e80137c7d425
  - d4eebf7b6a77b558d5e90246c6c335
  dx_mm: -3.720167399608771
  dy_mm: -9.655858484050544
  yaw_deg: -1.271379692369762
  fitness: 7.403870650098176
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: -0.22999925886135092
    dy_mm: -16.20562179714379
    yaw_deg: -1.644285997199478
