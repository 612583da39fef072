source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d129fb336dd1b0898cb3e47b90937
  dx_mm: 20.22287633360708
  dy_mm: 0.16790439672106386
  yaw_deg: -0.7689235670048296
  fitness: 1.1585352206990616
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
  - 2a2050483cdc15eec657e70a6295e8
  dx_mm: 0.0021906778228856796
  dy_mm: 20.001659208551775
  yaw_deg: 1.037741325285283
  fitness: 2.1895079091212124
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
  - 7a5587f96a2f8ce5402ae01d0885a2
  dx_mm: -19.943413934901162
  dy_mm: 0.06614376918985637
  yaw_deg: 0.2786084118348628
  fitness: 0.8756110655227648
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
  - e5cfae9d691ca808f4ea0229b7c21b
  dx_mm: 0.0016730059422877881
  dy_mm: -20.011088786909177
  yaw_deg: 0.05432378821437683
  fitness: 2.050419364725391
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fb1ec70f547a7c2462785f1b09a149
  dx_mm: 14.175664307785025
  dy_mm: -14.155203237510161
  yaw_deg: -2.445608617142299
  fitness: 0.7921201185122749
  rank: 0
  run: direction_315
