source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 82dd3147d6f964b0ba95f6a64ceb10
  dx_mm: 4.087396651845529
  dy_mm: 0.29268518998358856
  yaw_deg: 0.11799439095391209
  fitness: 16.515587614486016
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 3a1041483adc46ffa848972b7393ff
  dx_mm: 0.09435287559951261
  dy_mm: 20.57173369236512
  yaw_deg: 0.818323328471408
  fitness: 2.821306191595264
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7a6488f7575e8cc2403ae14f3996b4
  dx_mm: -1.7454566367987319
  dy_mm: 0.5699220941490214
  yaw_deg: 0.2609253085673154
  fitness: 49.95892022714338
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4eebe8d5b02a94af6b90023c7c430
  dx_mm: 0.025699688895796175
  dy_mm: -19.13891360930601
  yaw_deg: 0.13108470664184052
  fitness: 1.768103852129017
  rank: 0
  run: direction_270
