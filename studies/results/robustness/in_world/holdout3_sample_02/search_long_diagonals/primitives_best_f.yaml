source: each run's best-F chromosome; moves from the initial posture
primitives:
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
  direction_deg: 315.0
  chromosome:
  - fc1da10f548f7c3085883e3f07907d
  dx_mm: 13.963114892415087
  dy_mm: -14.433019355985177
  yaw_deg: -2.370397377128462
  fitness: 21.11202554977119
  rank: 0
  run: direction_315
