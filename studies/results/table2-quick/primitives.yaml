source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.750757829130168
  max_error_deg: 0.8681812305490619
  rounds: 4
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 8cf02df34d64d46a810dcd8d576205
  dx_mm: 9.051360250025999
  dy_mm: -4.6699085314779865
  yaw_deg: 0.23618726063116102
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
  dx_mm: 2.5219105369094867
  dy_mm: 7.483713895964914
  yaw_deg: -0.2674146451478878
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
  dx_mm: -1.5233905117943196
  dy_mm: 8.24018900621892
  yaw_deg: 0.2134308220594065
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
  dx_mm: -14.854222241184168
  dy_mm: 13.03087702694888
  yaw_deg: -1.3599904601646058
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
  dy_mm: -0.21337279390445896
  yaw_deg: -0.6139950826900975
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
  - 2c4ce20c20872b323c3505907ad7b7
  dx_mm: 2.211374108219812
  dy_mm: -1.957402734845104
  yaw_deg: -3.530449740097744
  fitness: 27.836628111345117
  rank: 2
  run: direction_225
  from_initial:
    dx_mm: 2.879088977550242
    dy_mm: -1.6617232061275913
    yaw_deg: -3.898912695606096
- kind: translation
  direction_deg: 270.0
  chromosome:
  - c17d54d5b915c32125d1edc056bbfc
  dx_mm: 0.5521259294790688
  dy_mm: -8.954082950360986
  yaw_deg: -1.280537838834028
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
  - db9628d3854d15f341a4ec24d31e84
  - 8f960b8a342c9cc565cf26a4d31e84
  - aa1f2353ebbd5252b45c13c342e0d1
  dx_mm: 14.860528689954553
  dy_mm: -11.17145907837853
  yaw_deg: 2.3668006588902974
  fitness: 20.50156508214289
  rank: 0
  run: direction_315
  from_initial:
    dx_mm: 15.315069945326439
    dy_mm: -11.75094820756792
    yaw_deg: 2.326336144751235
