source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d2399833def1b0919ce3e21ba8600
  dx_mm: 19.88792815504005
  dy_mm: 0.008345744754195281
  yaw_deg: 0.357189909805583
  fitness: 1.5976399245085948
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e11af66f8487c1e183cbbcf0aa84
  dx_mm: 14.74925901012636
  dy_mm: 14.295252538509263
  yaw_deg: 2.2825423391957473
  fitness: 1.9237221373453348
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - c1e3085bd7c57d252542ca44fb3cc6
  dx_mm: -0.2410515725852796
  dy_mm: 19.814267741911355
  yaw_deg: 2.5783904762750374
  fitness: 2.241270614041255
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - b78cd79779f1882943a7042629b295
  dx_mm: -14.583539838539636
  dy_mm: 13.500626133744623
  yaw_deg: -1.7410686241382325
  fitness: 3.6408163393481128
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 85a8a8f78b7fd51fd0731abc0675d3
  dx_mm: -19.84946103774119
  dy_mm: -0.8205537960505237
  yaw_deg: 0.13736435870064745
  fitness: 1.6670155893910041
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89474aabcd90aa746ab9aeb4bae7
  dx_mm: -14.073394469319071
  dy_mm: -14.355354116243278
  yaw_deg: 0.04724030974244239
  fitness: 1.810850277849977
  rank: 0
  run: direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4d569755fe0b8e07bc49a0a3ef235
  - 78a429755ce0b8e067c589c43cf230
  dx_mm: -0.11217315828525158
  dy_mm: -19.71905173465924
  yaw_deg: -5.53745098799024
  fitness: 3.318075435183219
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 36cc1e4d16ae4df00306240868ab26
  dx_mm: 13.8878687424399
  dy_mm: -13.691807286491661
  yaw_deg: 3.763928036366765
  fitness: 2.6413307752917934
  rank: 0
  run: direction_315
