source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d2198733f9e1b0937ce3b10b87800
  dx_mm: 20.047796146477676
  dy_mm: 0.14253189498788105
  yaw_deg: 0.16477981212820259
  fitness: 0.8116695921177636
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03f14af66f9787b1c383cc9bf0aa82
  dx_mm: 14.109794228995268
  dy_mm: 14.051490868453387
  yaw_deg: 2.5488234426771004
  fitness: 0.9835057526784249
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - c1e3295bc8937d251642b963fb3cb6
  dx_mm: -0.01730312614445856
  dy_mm: 19.90674342117496
  yaw_deg: 1.5334885708043309
  fitness: 0.9210530299070997
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567bb55443
  dx_mm: -13.999354111837304
  dy_mm: 14.137884087188816
  yaw_deg: -0.6714501958509433
  fitness: 1.1853327504085387
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7a5578f96a2f8ce5512ae01e088585
  dx_mm: -19.88835027126691
  dy_mm: 0.06483715920053289
  yaw_deg: -0.009159177524864552
  fitness: 0.9256521509717403
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89544aabbb80a9a56ad97fb4b7f5
  dx_mm: -14.125821252541902
  dy_mm: -14.11171144292087
  yaw_deg: -0.014291576514518218
  fitness: 0.8812476183082203
  rank: 0
  run: direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 3e1bd604c259bd469b82ebf9a4366a
  dx_mm: -0.015921614778155322
  dy_mm: -20.034690253133473
  yaw_deg: -1.159524846894424
  fitness: 0.8330775371221499
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f547a7c2462784e1d099178
  dx_mm: 14.173656431421504
  dy_mm: -14.098842464847666
  yaw_deg: -2.3582195350799435
  fitness: 0.9403680655731894
  rank: 0
  run: direction_315
- kind: rotation
  rotation: ccw
  chromosome:
  - 6c8c23642950ba48df336094749a1d
  - 5c8c24653a607649cf626094739a4c
  dx_mm: -0.16293729516511618
  dy_mm: -0.07710245243220037
  yaw_deg: 10.92910749205443
  fitness: 6.455531359859967
  rank: 0
  run: rotation_ccw
- kind: rotation
  rotation: cw
  chromosome:
  - 8373db8b65c2ac9f6b55b8209bd6af
  - a373da7b74b29d9f6b67a7309ad5af
  dx_mm: -0.07747520883717046
  dy_mm: 0.11388234831836108
  yaw_deg: -11.001626411690985
  fitness: 6.217977412730892
  rank: 0
  run: rotation_cw
