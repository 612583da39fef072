source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 8cf02df34d64d46a810dcd8d576205
  dx_mm: 8.817667856730303
  dy_mm: -4.511855862587824
  yaw_deg: 0.8101140812021337
  fitness: 22.454274765180664
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e119e5690085c02c8bda3cf0a2c4
  dx_mm: 7.285417309307
  dy_mm: 8.50012605446651
  yaw_deg: -0.9837740388854496
  fitness: 16.33548031640364
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - b25c8719d0837f8f14946f2a3ca99d
  dx_mm: -1.2216420350366393
  dy_mm: 8.293551126288419
  yaw_deg: 0.0869507381007097
  fitness: 20.499255000323892
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - b7dbe93f988e2e6e336a39b0490550
  - abf189b4bb631a22783e1f9a3e84d2
  - 4ff958e17897d35ee1cad775d07310
  - 5bd56b0471089b1b1095430d29d22f
  dx_mm: -14.927489279453857
  dy_mm: 13.654622806917253
  yaw_deg: -1.3150354714865717
  fitness: 23.083842369810398
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 4c8e4281e5424f6c48963e761fd849
  dx_mm: -2.26660334103881
  dy_mm: -1.066660463288835
  yaw_deg: -0.08319869211654936
  fitness: 24.01653758904647
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 2d6cf20c60c72b323c3505907af7b7
  dx_mm: -2.027577986016051
  dy_mm: -6.149665128899597
  yaw_deg: -4.252140858252112
  fitness: 26.226660837053796
  rank: 0
  run: direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - c17d54d5b915c32125d1edc056bbfc
  dx_mm: 1.3307815368809028
  dy_mm: -8.912091191150862
  yaw_deg: -1.1893447009717149
  fitness: 19.478443694058498
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - db9628d3854d15f341a4ec24d31e84
  - 8f960b8a342c9cc565cf26a4d31e84
  - aa1f2353ebbd5252b45c13c342e0d1
  dx_mm: 15.315069945326439
  dy_mm: -11.75094820756792
  yaw_deg: 2.326336144751235
  fitness: 20.50156508214289
  rank: 0
  run: direction_315
