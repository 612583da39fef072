source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.367176344381243
  max_error_deg: 0.6920002160116474
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d039fa336fe3b0898bb3e55b90837
  dx_mm: 10.02310491176541
  dy_mm: -0.5446342297626321
  yaw_deg: -0.23703167416621765
  fitness: 11.170211308636466
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 10.083668304940634
    dy_mm: -0.41205634472081204
    yaw_deg: -0.2618374023982298
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 1a3052483cd215fcb657f70a6296e3
  dx_mm: -0.9737632784998445
  dy_mm: 19.251527105039656
  yaw_deg: 0.8687974298983926
  fitness: 4.138578914961772
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: -0.9258673948557103
    dy_mm: 19.26423366600736
    yaw_deg: 0.8659934013043012
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e5cfad9d691aa808f5ea0349b7c32d
  dx_mm: -1.1406242542942238
  dy_mm: -19.06566877234029
  yaw_deg: -0.8004021231021885
  fitness: 3.9287568724350654
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: -1.0572725552220967
    dy_mm: -19.07173920649552
    yaw_deg: -0.7876056564835489
- kind: translation
  direction_deg: 315.0
  chromosome:
  - dc3fc70f55797c3433784e1c099079
  dx_mm: 9.465602765394621
  dy_mm: -11.781800826573775
  yaw_deg: -3.2641279603112383
  fitness: 6.914912696840885
  rank: 0
  run: direction_315
  from_initial:
    dx_mm: 9.46313466156616
    dy_mm: -11.782395650927175
    yaw_deg: -3.269470219987311
