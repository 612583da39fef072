source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 90->135
  - 90->270
  - 270->90
  - 315->270
  max_error_mm: 5.443358386459006
  max_error_deg: 1.1057051617393183
  rounds: 61
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d129fb336dd1b0898cb3e47b90937
  dx_mm: 20.51481411649585
  dy_mm: 0.2688805371080475
  yaw_deg: -0.5642257533445802
  fitness: 1.1585352206990616
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 20.22287633360708
    dy_mm: 0.16790439672106386
    yaw_deg: -0.7689235670048296
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9787b1e383cbacf0aa83
  dx_mm: 14.45898228903393
  dy_mm: 14.144669820323063
  yaw_deg: 2.477672358025516
  fitness: 1.0329621798100705
  rank: 3
  run: direction_045
  from_initial:
    dx_mm: 14.116526258426038
    dy_mm: 14.279860441182516
    yaw_deg: 2.4134836211607125
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 2a2050483cdc15eec657e70a6295d7
  dx_mm: -0.7784804271278396
  dy_mm: 22.344010421886573
  yaw_deg: 0.8840473623309977
  fitness: 2.3226391554457577
  rank: 3
  run: direction_090
  from_initial:
    dx_mm: 0.025588973764547832
    dy_mm: 19.95357981186465
    yaw_deg: 1.0197399412106938
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567bb55443
  dx_mm: -13.99367527525915
  dy_mm: 13.29199466917613
  yaw_deg: -0.6254890020397086
  fitness: 1.1853327504085387
  rank: 0
  run: direction_135
  from_initial:
    dx_mm: -13.999354111837304
    dy_mm: 14.137884087188816
    yaw_deg: -0.6714501958509433
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7a5587f96a2f8ce5402ae01d0885a2
  dx_mm: -19.73827212684886
  dy_mm: 0.3079295723309266
  yaw_deg: 0.3330812654166264
  fitness: 0.8756110655227648
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -19.943413934901162
    dy_mm: 0.06614376918985637
    yaw_deg: 0.2786084118348628
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89544aabbb80a9a56ad97fb4b7f5
  dx_mm: -14.205888028126612
  dy_mm: -13.661233885868793
  yaw_deg: 0.07608316855797209
  fitness: 0.8812476183082203
  rank: 0
  run: direction_225
  from_initial:
    dx_mm: -14.125821252541902
    dy_mm: -14.11171144292087
    yaw_deg: -0.014291576514518218
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e5cfae9d691ca808f4ea0229b7c21b
  dx_mm: -0.4561696506412273
  dy_mm: -22.27139548037538
  yaw_deg: 0.2196426407792279
  fitness: 2.050419364725391
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: 0.0016730059422877881
    dy_mm: -20.011088786909177
    yaw_deg: 0.05432378821437683
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fb1ec70f547a7c2462785f1b09a149
  dx_mm: 14.533429040851274
  dy_mm: -14.255024261000798
  yaw_deg: -2.7223865651663743
  fitness: 0.7921201185122749
  rank: 0
  run: direction_315
  from_initial:
    dx_mm: 14.175664307785025
    dy_mm: -14.155203237510161
    yaw_deg: -2.445608617142299
