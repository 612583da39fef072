source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 0->90
  - 0->270
  - 90->270
  - 180->0
  - 180->90
  - 180->270
  - 270->90
  - 270->270
  max_error_mm: 8.390584137339014
  max_error_deg: 2.2643107952265735
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e02ab07a229ad968de3cbb17007294
  dx_mm: 17.18234966885953
  dy_mm: 0.7547394343161277
  yaw_deg: 9.42050382547571
  fitness: 6.306441430202545
  rank: 0
  run: ../search_after/direction_000
  from_initial:
    dx_mm: 16.35317099636179
    dy_mm: 0.4394721836362933
    yaw_deg: 10.544285446533788
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 00e208f563f18775b373d99cf0bb81
  dx_mm: -2.058282752021962
  dy_mm: 19.15712794766541
  yaw_deg: 7.716781258745637
  fitness: 8.359933900181233
  rank: 0
  run: ../search_after/direction_090
  from_initial:
    dx_mm: 3.2864605896676182
    dy_mm: 21.145044210442148
    yaw_deg: 6.672050236642632
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 4abebb864c886af8fec499b8fd8947
  dx_mm: -15.86500978945816
  dy_mm: -0.06195169671524418
  yaw_deg: -2.91843722295503
  fitness: 7.547940698059403
  rank: 0
  run: ../search_long/direction_180
  from_initial:
    dx_mm: -17.20812629245868
    dy_mm: 0.003014087928512394
    yaw_deg: -3.137171894238812
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4ffbe7c7b48c659d4e80046c7d425
  - d4efbe7b6976b448d5e90236b6c345
  dx_mm: -1.2761941613636612
  dy_mm: -14.71645105948642
  yaw_deg: -3.218546986967599
  fitness: 11.968986359049609
  rank: 0
  run: ../search_after/direction_270
  from_initial:
    dx_mm: -0.1945818320670448
    dy_mm: -20.171158218453698
    yaw_deg: -3.817407150774784
