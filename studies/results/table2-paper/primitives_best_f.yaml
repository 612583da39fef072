source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 1e7fbe4953cf182ce3be71e0a7c6c8
  dx_mm: 19.556982849182013
  dy_mm: 1.404560876770541
  yaw_deg: 1.6041699196082928
  fitness: 3.1564213064605546
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 18f5af79e267c6eb59a4b6e553343b
  dx_mm: 13.075535015110454
  dy_mm: 14.795694618671803
  yaw_deg: -2.9113327888059057
  fitness: 5.437653412901478
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 52162442d0cc7fbd485943b7378a3e
  dx_mm: -0.765288357433641
  dy_mm: 19.840231147395134
  yaw_deg: -0.8133197744604461
  fitness: 6.177378380932507
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 9385bc0f27c1915fca5e7cea1b54af
  dx_mm: -12.62375812937961
  dy_mm: 14.001919827248875
  yaw_deg: -2.3699646169864326
  fitness: 6.194187501314499
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 58e5d610a3990d159a7cf24e7a60ff
  dx_mm: -17.384449302543864
  dy_mm: 0.49763827196425625
  yaw_deg: 2.84057858987273
  fitness: 7.062138364791405
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - dc0fa584c5b3b170d42aedd19b96cd
  dx_mm: -14.472684150969148
  dy_mm: -12.813617749103177
  yaw_deg: -0.10198209966817622
  fitness: 4.83640280962725
  rank: 0
  run: direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - eaf62097b6cabb6578b226f2b7f494
  dx_mm: -0.16154720436579167
  dy_mm: -18.646521564916295
  yaw_deg: 0.19245697204258497
  fitness: 3.935773556287069
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 6cfd8f78ad73f7389a06d7bb1eafbe
  dx_mm: 14.178158665550116
  dy_mm: -14.716747172534113
  yaw_deg: -2.019304874012944
  fitness: 4.356212523069985
  rank: 0
  run: direction_315
