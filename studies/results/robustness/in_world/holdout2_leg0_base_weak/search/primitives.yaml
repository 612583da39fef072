source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 0.7025444536569224
  max_error_deg: 0.215541519563345
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 82ed5146d8b934b2a8e4f7774cb922
  dx_mm: 20.573156779113802
  dy_mm: 0.8029148971544346
  yaw_deg: -0.16485429230450588
  fitness: 2.295906969560924
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 20.57457571100505
    dy_mm: 0.802795658438738
    yaw_deg: -0.16612742540395029
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 859a78f87a5fd51ff4722bbf0693d1
  dx_mm: -21.33113404752035
  dy_mm: -0.07223614683294641
  yaw_deg: 0.143183726855866
  fitness: 2.9892023864163515
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -21.625703888721088
    dy_mm: -0.2894372898873719
    yaw_deg: 0.3308075889008504
