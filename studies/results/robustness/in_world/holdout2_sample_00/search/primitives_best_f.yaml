source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d039fa336fe3b0898bb3e55b90837
  dx_mm: 10.083668304940634
  dy_mm: -0.41205634472081204
  yaw_deg: -0.2618374023982298
  fitness: 11.170211308636466
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 12f117f46f9788b1e383ccbcf0b985
  dx_mm: 9.36451675735311
  dy_mm: 11.133676068134687
  yaw_deg: 3.569576317371425
  fitness: 17.404474149758737
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 1a3052483cd215fcb657f70a6296e3
  dx_mm: -0.9258673948557103
  dy_mm: 19.26423366600736
  yaw_deg: 0.8659934013043012
  fitness: 4.138578914961772
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 03659a2b4508a455726f557cc56251
  dx_mm: -10.0918835549214
  dy_mm: 11.417368106292361
  yaw_deg: 2.48384325110442
  fitness: 26.423817590499677
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 859a7ae77a3dd51dd2740adf4896c0
  dx_mm: 0.9201034775687125
  dy_mm: -0.5874183490852107
  yaw_deg: -2.1909514716155387
  fitness: 31.73262304436215
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - dc99554aac9eb0aa915adb8dc2a9f7
  dx_mm: -5.698236133131792
  dy_mm: -7.0643109763106
  yaw_deg: -1.385841637011146
  fitness: 22.225910928449665
  rank: 0
  run: direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e5cfad9d691aa808f5ea0349b7c32d
  dx_mm: -1.0572725552220967
  dy_mm: -19.07173920649552
  yaw_deg: -0.7876056564835489
  fitness: 3.9287568724350654
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - dc3fc70f55797c3433784e1c099079
  dx_mm: 9.46313466156616
  dy_mm: -11.782395650927175
  yaw_deg: -3.269470219987311
  fitness: 6.914912696840885
  rank: 0
  run: direction_315
