source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e01ac05a348cea76cf2ccb170162a4
  dx_mm: 20.45998854004892
  dy_mm: 0.6755577518602224
  yaw_deg: 8.632914980637215
  fitness: 5.547689547201746
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 01e118e465e18985b383dbacf0bb71
  dx_mm: 3.3256664033655436
  dy_mm: 19.74263825201956
  yaw_deg: 9.69156613647862
  fitness: 8.275103060100667
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 3bbebc864c7969f7fcd499b8fe8937
  dx_mm: -15.369329955744748
  dy_mm: -1.1127523287502659
  yaw_deg: -2.7498942074513746
  fitness: 13.094132789246595
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4efbe6c7b67ca59d4e80127c7d425
  - d4eeaf9a6b77b648c5e90246c5c337
  dx_mm: -0.7033735842504578
  dy_mm: -14.453700952392824
  yaw_deg: -3.4055611836047386
  fitness: 12.749079595770155
  rank: 0
  run: direction_270
