source: search_long/primitives_best_f.yaml and search_long_diagonals/primitives_best_f.yaml,
  in direction order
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
  direction_deg: 45.0
  chromosome:
  - 02d15af76e8c99e2f184fba8f0ccb9
  dx_mm: 14.07481671695739
  dy_mm: 14.320576430317626
  yaw_deg: 3.1930912464785015
  fitness: 24.43093332275793
  rank: 0
  run: direction_045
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
  direction_deg: 135.0
  chromosome:
  - 0677a7490a079538937a7769a58430
  dx_mm: -9.25154675207199
  dy_mm: 9.590342665962517
  yaw_deg: 1.5970749236837105
  fitness: 18.01611572865557
  rank: 0
  run: direction_135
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
  direction_deg: 225.0
  chromosome:
  - f988034a9bbd1479a168f98eb4a8f5
  dx_mm: -9.921071185025484
  dy_mm: -9.87802801052582
  yaw_deg: 1.6603885710918103
  fitness: 28.78095964519717
  rank: 0
  run: direction_225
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
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc1da10f548f7c3085883e3f07907d
  dx_mm: 13.963114892415087
  dy_mm: -14.433019355985177
  yaw_deg: -2.370397377128462
  fitness: 21.11202554977119
  rank: 0
  run: direction_315
