source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.682216543323725
  max_error_deg: 0.7089635434990482
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 82dd3147d6f964b0ba95f6a64ceb10
  dx_mm: 4.673208680385841
  dy_mm: -0.4338401083555421
  yaw_deg: -0.24121529591690172
  fitness: 16.515587614486016
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 4.087396651845529
    dy_mm: 0.29268518998358856
    yaw_deg: 0.11799439095391209
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 3a1041483adc46ffa848972b7393ff
  dx_mm: 0.16221792373829322
  dy_mm: 19.507487058284397
  yaw_deg: 1.1169720816293078
  fitness: 2.821306191595264
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: 0.09435287559951261
    dy_mm: 20.57173369236512
    yaw_deg: 0.818323328471408
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4eebe8d5b02a94af6b90023c7c430
  dx_mm: 0.03861481606916739
  dy_mm: -19.137872029093618
  yaw_deg: 0.14469657529217617
  fitness: 1.768103852129017
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: 0.025699688895796175
    dy_mm: -19.13891360930601
    yaw_deg: 0.13108470664184052
