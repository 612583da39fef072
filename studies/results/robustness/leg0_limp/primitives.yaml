source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 45->45
  - 45->90
  - 45->135
  - 45->180
  - 90->135
  - 90->180
  - 135->135
  - 135->180
  - 180->135
  - 180->180
  max_error_mm: 8.133590861122002
  max_error_deg: 2.3060074541226707
  rounds: 1
primitives:
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 13.60317950047955
  dy_mm: 15.077656546161577
  yaw_deg: -0.1551248518356478
  fitness: 3.24591565167934
  rank: 0
  run: direction_045
  from_initial:
    dx_mm: 13.932956305321497
    dy_mm: 14.42354022695608
    yaw_deg: 0.5029916452088614
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: 1.9071645031586018
  dy_mm: 19.043979887725683
  yaw_deg: -0.9828016511613064
  fitness: 4.167762473470226
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: 0.35490659188042095
    dy_mm: 19.694934181116203
    yaw_deg: -1.2486494573477607
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -12.229650137278242
  dy_mm: 4.983514727853377
  yaw_deg: 0.31094601003430233
  fitness: 3.137394446115799
  rank: 0
  run: direction_135
  from_initial:
    dx_mm: -13.460488175451362
    dy_mm: 12.95190335574143
    yaw_deg: 2.4306637709583705
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -13.44233126393642
  dy_mm: -2.452012888595739
  yaw_deg: 1.223099280292225
  fitness: 7.572648485222565
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -17.025682612056823
    dy_mm: -2.6775025721457624
    yaw_deg: 1.5369409070291482
