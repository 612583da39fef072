source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.4986155081116284
  max_error_deg: 0.7345251528572948
  rounds: 4
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 8cf02df34d64d46a810dcd8d576205
  dx_mm: 9.050838678608773
  dy_mm: -4.6699085314779865
  yaw_deg: 0.19730478073021268
  fitness: 22.454274765180664
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 8.817667856730303
    dy_mm: -4.511855862587824
    yaw_deg: 0.8101140812021337
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e118e5690085c06c8bda3cf0a2c4
  dx_mm: 2.51976058109927
  dy_mm: 7.4764906175332175
  yaw_deg: -0.2695989704037611
  fitness: 19.763440442788166
  rank: 1
  run: direction_045
  from_initial:
    dx_mm: 2.6635859973090517
    dy_mm: 7.396607053269924
    yaw_deg: -0.15319804395141187
- kind: translation
  direction_deg: 90.0
  chromosome:
  - b25c8719d0837f8f14946f2a3ca99d
  dx_mm: -1.5237285402610194
  dy_mm: 8.24239266365328
  yaw_deg: 0.21293201124082686
  fitness: 20.499255000323892
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: -1.2216420350366393
    dy_mm: 8.293551126288419
    yaw_deg: 0.0869507381007097
- kind: translation
  direction_deg: 135.0
  chromosome:
  - b7dbe93f988e2e6e336a39b0490550
  - abf189b4bb631a22783e1f9a3e84d2
  - 4ff958e17897d35ee1cad775d07310
  - 5bd56b0471089b1b1095430d29d22f
  dx_mm: -14.85598913038239
  dy_mm: 13.028573229473771
  yaw_deg: -1.3617266847619836
  fitness: 23.083842369810398
  rank: 0
  run: direction_135
  from_initial:
    dx_mm: -14.927489279453857
    dy_mm: 13.654622806917253
    yaw_deg: -1.3150354714865717
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 4c8e4281e5424f6c48963e761fd849
  dx_mm: -1.81515027707464
  dy_mm: -0.21207122861471378
  yaw_deg: -0.6141806373695917
  fitness: 24.01653758904647
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -2.26660334103881
    dy_mm: -1.066660463288835
    yaw_deg: -0.08319869211654936
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 2c4ce20c28c72b323c35059072f7b3
  dx_mm: 1.8872146782674335
  dy_mm: 0.612229675385944
  yaw_deg: -1.0369691935284369
  fitness: 27.357611370399866
  rank: 1
  run: direction_225
  from_initial:
    dx_mm: 2.513352260867473
    dy_mm: 0.7159084961085238
    yaw_deg: -1.0300470142512594
- kind: translation
  direction_deg: 270.0
  chromosome:
  - c17d54d5b915c32125d1edc056bbfc
  dx_mm: 0.5520538255504114
  dy_mm: -8.954593739665217
  yaw_deg: -1.2791761895930804
  fitness: 19.478443694058498
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: 1.3307815368809028
    dy_mm: -8.912091191150862
    yaw_deg: -1.1893447009717149
- kind: translation
  direction_deg: 315.0
  chromosome:
  - a6e73e75a471fa4b94db2dde69ef97
  dx_mm: 6.060317733910827
  dy_mm: -8.958510591101664
  yaw_deg: 3.689920411522187
  fitness: 21.27835646504271
  rank: 1
  run: direction_315
  from_initial:
    dx_mm: 5.806151906476034
    dy_mm: -9.721498339201416
    yaw_deg: 3.6206559672947045
