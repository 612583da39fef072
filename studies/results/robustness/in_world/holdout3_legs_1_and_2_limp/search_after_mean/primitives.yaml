source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 0->270
  - 90->90
  - 90->270
  - 180->90
  - 270->90
  - 270->270
  max_error_mm: 9.39473552758471
  max_error_deg: 1.7875254149098438
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e01ac05a348cda76cf2ccb170162a4
  dx_mm: 18.76938894605856
  dy_mm: 1.7524148578189407
  yaw_deg: 8.635801681144692
  fitness: 5.547689547201746
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 20.45998854004892
    dy_mm: 0.6755577518602224
    yaw_deg: 8.632914980637215
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 01e118e455e18985b383dbacf0bb71
  dx_mm: 0.13198856595896152
  dy_mm: 20.63332715832118
  yaw_deg: 10.867333869610889
  fitness: 8.275103060100667
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: 3.3256664033655436
    dy_mm: 19.74263825201956
    yaw_deg: 9.69156613647862
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 3bbebc864c7969f7fcd499b8fe8937
  dx_mm: -17.44463198411035
  dy_mm: 0.121983026508098
  yaw_deg: -2.2257812470768066
  fitness: 13.094132789246595
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -15.369329955744748
    dy_mm: -1.1127523287502659
    yaw_deg: -2.7498942074513746
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4efbe6c7b67ca59d4e80127c7d425
  - d4eeaf9a6b77b648c5e90246c5c337
  dx_mm: -3.6223075688767334
  dy_mm: -10.463245413767467
  yaw_deg: -2.7258884386586066
  fitness: 12.749079595770155
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: -0.7033735842504578
    dy_mm: -14.453700952392824
    yaw_deg: -3.4055611836047386
