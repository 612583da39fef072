source: 'the map of moves (bsdrake map): per Table 2 direction the best cell within
  3 mm of its 20 mm move, the largest turn each way; every cell in the repertoire'
scenario:
  robot:
    leg_bumpers: true
map:
  cell_mm: 2.0
  max_move_mm: 40.0
  min_move_mm: 5.0
  yaw_cell_deg: 2.0
  simulations: 12000
  seeds: 1606
  step_cells: 1172
  good_step_cells: 604
  turn_cells: 11
  qd_score: 31355.45
  commit: d87f1d7
  command: bsdrake map --resume --out studies/results/map --profile map-improve --simulations
    12000 --workers 2
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f32
  dx_mm: 18.115934299839402
  dy_mm: 1.6694346129439221
  yaw_deg: 5.412981277666631
  fitness: 1.6836948024252973
  from_initial:
    dx_mm: 13.050244573167749
    dy_mm: 1.8020865602077913
    yaw_deg: 4.101899347891544
  swing_mm: 7.869517108382037
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e22bf66f8788b1e383cb8ef0aa84
  dx_mm: 11.948642033713853
  dy_mm: 12.563136573863488
  yaw_deg: 2.2873371184883258
  fitness: 1.5972170724879633
  from_initial:
    dx_mm: 12.277538213832111
    dy_mm: 13.008233279716562
    yaw_deg: 2.294530512565073
  swing_mm: 2.1906373693290475
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 794d1c0a9178ec1ed60f557b7c2463
  dx_mm: -1.4489715116574284
  dy_mm: 18.348343686766444
  yaw_deg: -3.1119809758497112
  fitness: 1.947403851285179
  from_initial:
    dx_mm: -1.6787060060786536
    dy_mm: 18.801507268980693
    yaw_deg: -3.393999598757598
  swing_mm: 3.6074593482021413
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376984b450a9644426f558eb55421
  dx_mm: -13.529516147382063
  dy_mm: 14.80651324499327
  yaw_deg: -0.1986959760434145
  fitness: 1.812046226019595
  from_initial:
    dx_mm: -13.738034831933998
    dy_mm: 14.227357424566621
    yaw_deg: -0.18578498098839544
  swing_mm: 2.8870656624309725
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -18.744332253216562
  dy_mm: 1.288857287457832
  yaw_deg: 0.981902506035689
  fitness: 1.3656111837843459
  from_initial:
    dx_mm: -19.353907130675093
    dy_mm: 1.3348520609143713
    yaw_deg: 0.7146685055174156
  swing_mm: 11.638249468518163
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 0f757d8b2463966a3e2c9a3efe1fdd
  dx_mm: -15.825039224893118
  dy_mm: -13.041634362056987
  yaw_deg: -3.989679519493704
  fitness: 1.8369491438163044
  from_initial:
    dx_mm: -16.100716388339993
    dy_mm: -12.900388332457604
    yaw_deg: -4.3078102220344405
  swing_mm: 2.4550946474975404
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 2c89c96d6f89be2b5d660397fc9e3c
  dx_mm: 2.5855556367089703
  dy_mm: -20.740460852945766
  yaw_deg: 1.4217840896175875
  fitness: 2.1622751495170562
  from_initial:
    dx_mm: 2.329160969695552
    dy_mm: -23.222436991278926
    yaw_deg: 1.3826197919669443
  swing_mm: 6.964547860533313
- kind: translation
  direction_deg: 315.0
  chromosome:
  - ec1ec60f55797c3256784e1d099069
  dx_mm: 12.087633541918496
  dy_mm: -12.561484648788063
  yaw_deg: -2.454446467664383
  fitness: 1.2507162249621708
  from_initial:
    dx_mm: 12.087018316660709
    dy_mm: -12.821435090702908
    yaw_deg: -2.6549268535900903
  swing_mm: 2.7706958144340943
- kind: rotation
  rotation: ccw
  chromosome:
  - 2b15f56e6f8d2a86d9ef0e2062b819
  - 341f3bf04f8d2a86dbff053e032d59
  - cf7842bb635c77df51f5b0ae44409a
  dx_mm: -3.020927081194004
  dy_mm: 1.26454579786234
  yaw_deg: 13.075042986779035
  fitness: 37.216706239210275
  from_initial:
    dx_mm: 2.8346686067992204
    dy_mm: -3.1359193119534106
    yaw_deg: 11.753974028303384
  swing_mm: 27.2563737507355
- kind: rotation
  rotation: cw
  chromosome:
  - d4ea0a9d47e610f1dfd57926919072
  - cbe0c4fcd2a600fac1d579240fb072
  - 3087bdbbbf650a4f518820ae449ca3
  dx_mm: 2.256380227640205
  dy_mm: 1.5457689002329917
  yaw_deg: -13.066179398722932
  fitness: 30.727187358819844
  from_initial:
    dx_mm: 2.834492020223582
    dy_mm: 3.1350972259896515
    yaw_deg: -11.753809287148547
  swing_mm: 26.2177545556583
repertoire:
- kind: translation
  direction_deg: 221.822
  chromosome:
  - fe54b04c3dbe4b2e5cd75c2d3a87be
  - 3314b04c3dbe4b2e5cd75c2d3a87be
  - 33124173648050386488027633a942
  dx_mm: -39.72859408232753
  dy_mm: -35.54934297149778
  yaw_deg: -16.747993712386904
  fitness: 14.462588953988638
  from_initial:
    dx_mm: -39.99889961681948
    dy_mm: -34.451564582740616
    yaw_deg: -16.50060635180118
  swing_mm: 11.916140826930443
- kind: translation
  direction_deg: 217.315
  chromosome:
  - 7ac0fd5a2a095fd60197963a7a8533
  - 1b0b89cc7934cb0e365d369d83358b
  dx_mm: -38.75797440887684
  dy_mm: -29.54176836234592
  yaw_deg: 3.427448178596661
  fitness: 15.981965593536637
  from_initial:
    dx_mm: -39.10239027952726
    dy_mm: -29.929311021504166
    yaw_deg: 3.2535163701620875
  swing_mm: 38.01948014647019
- kind: translation
  direction_deg: 209.259
  chromosome:
  - 755ce4b8e54f45800a3cf214c6c42d
  - 755ce0a8e07fc5de2a3cf230588429
  dx_mm: -39.9043009852402
  dy_mm: -22.35585058324086
  yaw_deg: -0.5563634258683329
  fitness: 9.120805581591801
  from_initial:
    dx_mm: -40.14308205213062
    dy_mm: -20.77731611027794
    yaw_deg: -1.1495587493007933
  swing_mm: 6.643907778343547
- kind: translation
  direction_deg: 209.031
  chromosome:
  - 1d5dfe06c1d26053f70619d5ef2a6c
  - f78b70d50fc0731abc0677d384b99a
  dx_mm: -38.83311187685874
  dy_mm: -21.552978618546067
  yaw_deg: 6.824076634440534
  fitness: 52.65821888821738
  from_initial:
    dx_mm: -38.94897505088025
    dy_mm: -21.097565792819726
    yaw_deg: 6.72268575489866
  swing_mm: 50.98622695045343
- kind: translation
  direction_deg: 202.196
  chromosome:
  - 092b73ea698dc7a7db5f8e39735385
  dx_mm: -39.441421508603156
  dy_mm: -16.092813709260746
  yaw_deg: 0.7680811954058065
  fitness: 38.80485434935527
  from_initial:
    dx_mm: -41.89757839022054
    dy_mm: -17.50259687241735
    yaw_deg: 0.08032983094461855
  swing_mm: 68.66381579820994
- kind: translation
  direction_deg: 199.897
  chromosome:
  - 5b473cd0b74d9e13632ad6270936ce
  - 9bc81cbd92d9e8c93b5eaef4796726
  dx_mm: -39.1474653407265
  dy_mm: -14.168727863770844
  yaw_deg: 3.331533146664839
  fitness: 12.21794851665874
  from_initial:
    dx_mm: -40.45585003109915
    dy_mm: -14.51470131457218
    yaw_deg: 2.980392464424168
  swing_mm: 32.88669729264606
- kind: translation
  direction_deg: 199.424
  chromosome:
  - 808e230f9cd34d878b83fbd5290070
  - 2e28d0b6f13963dcc461200bde5e41
  dx_mm: -38.571789791237876
  dy_mm: -13.60110296025713
  yaw_deg: -3.991649009823955
  fitness: 26.261407850009064
  from_initial:
    dx_mm: -38.16304989170074
    dy_mm: -13.385965351065424
    yaw_deg: -4.232567962105871
  swing_mm: 42.70106330210331
- kind: translation
  direction_deg: 195.527
  chromosome:
  - 371261a4384e346d4c179817e573cc
  - 7b246376694c0a9c0eee3ee70f447e
  dx_mm: -39.23103962782717
  dy_mm: -10.899403464564731
  yaw_deg: -2.2177336127549383
  fitness: 20.545985288429154
  from_initial:
    dx_mm: -38.44408404637326
    dy_mm: -10.927887366227386
    yaw_deg: -2.490538560174424
  swing_mm: 18.694380645400678
- kind: translation
  direction_deg: 190.99
  chromosome:
  - 7d6ba7bd2b8c080299fcae3f3d3ad0
  dx_mm: -38.049524053479004
  dy_mm: -7.389065060289786
  yaw_deg: 4.750664123222443
  fitness: 4.747699232926008
  from_initial:
    dx_mm: -37.955631919340064
    dy_mm: -7.647005560040554
    yaw_deg: 4.744531925412532
  swing_mm: 7.593839457765723
- kind: translation
  direction_deg: 186.181
  chromosome:
  - 7c6ba7be2b8c0801aafcad3f3e4be0
  dx_mm: -38.911674159020784
  dy_mm: -4.214337590081333
  yaw_deg: 5.206418384818857
  fitness: 3.2756663110943314
  from_initial:
    dx_mm: -38.99037985672834
    dy_mm: -4.125653513420824
    yaw_deg: 5.204068488410275
  swing_mm: 7.868368137692138
- kind: translation
  direction_deg: 180.748
  chromosome:
  - c7389a2481f51ee43b2cfd87ee3e71
  dx_mm: -39.59323104311825
  dy_mm: -0.5166191377282892
  yaw_deg: 0.3991542660219709
  fitness: 22.983876248098017
  from_initial:
    dx_mm: -39.7994205037992
    dy_mm: 0.17968041214456787
    yaw_deg: 0.16767671696106526
  swing_mm: 24.17058489867031
- kind: translation
  direction_deg: 157.937
  chromosome:
  - 08375e603dbd4d40b03facbf185bf6
  - 1e525c161a1f862c41f4fccf38bc7e
  dx_mm: -39.067118540210856
  dy_mm: 15.834481895230862
  yaw_deg: 0.16793066047944538
  fitness: 43.957456993265815
  from_initial:
    dx_mm: -39.78983165074204
    dy_mm: 15.3954616644469
    yaw_deg: -0.11665259318288028
  swing_mm: 42.54718918445738
- kind: translation
  direction_deg: 157.088
  chromosome:
  - f6d48c8cac7aa071c6385824159672
  dx_mm: -39.195778871176806
  dy_mm: 16.566889537079632
  yaw_deg: -0.31376685311484204
  fitness: 39.05836331362904
  from_initial:
    dx_mm: -41.89759138756445
    dy_mm: 17.50259477989935
    yaw_deg: -0.08032849404616402
  swing_mm: 66.86134246555844
- kind: translation
  direction_deg: 153.466
  chromosome:
  - 8aa31b393bd6c30debba7ff5471ab0
  - 8aa31fa77bd6c30dcf3a25d5571f80
  dx_mm: -38.91510788893879
  dy_mm: 19.431263981643927
  yaw_deg: 1.076044887614912
  fitness: 13.65498360356765
  from_initial:
    dx_mm: -36.4368091989404
    dy_mm: 20.52930361577976
    yaw_deg: 0.7098341140571656
  swing_mm: 7.506022276111343
- kind: translation
  direction_deg: 151.497
  chromosome:
  - 8aa31b393bf6c30cebba7ff5471ab0
  - 8aa31fa77bd6c30dcf3a25d5571f80
  dx_mm: -38.34308800073832
  dy_mm: 20.82151096065796
  yaw_deg: 1.0579208969634522
  fitness: 13.970799341388751
  from_initial:
    dx_mm: -36.34099193709887
    dy_mm: 21.550169593572257
    yaw_deg: 0.8091597014185071
  swing_mm: 7.913647124897609
- kind: translation
  direction_deg: 148.967
  chromosome:
  - 9e9968c7255b95bc5a0ffaee06b6b3
  - b650a50737e7f041fa599c2cd6b065
  dx_mm: -38.878416751139184
  dy_mm: 23.390768778136824
  yaw_deg: 11.187464657863792
  fitness: 19.790942253626174
  from_initial:
    dx_mm: -38.88141592762078
    dy_mm: 23.476288259490314
    yaw_deg: 11.16058062375875
  swing_mm: 29.511484304161538
- kind: translation
  direction_deg: 142.368
  chromosome:
  - 853f02857acc6869c5a029fea5d5f6
  - e4f4767cca74a2c96234f1c93386cb
  dx_mm: -38.721967642457756
  dy_mm: 29.854083282042964
  yaw_deg: -3.150483476887162
  fitness: 16.242599958664645
  from_initial:
    dx_mm: -39.102390262241144
    dy_mm: 29.92931104511829
    yaw_deg: -3.253516383853284
  swing_mm: 37.77701802303874
- kind: translation
  direction_deg: 141.055
  chromosome:
  - f6a398aea99da071c438d8040596f2
  dx_mm: -39.46217439508622
  dy_mm: 31.892850379226637
  yaw_deg: 2.1917537676196464
  fitness: 8.84886484112297
  from_initial:
    dx_mm: -39.81448338661142
    dy_mm: 31.73503188848228
    yaw_deg: 2.172134157594262
  swing_mm: 48.513526181221565
- kind: translation
  direction_deg: 140.919
  chromosome:
  - f6a398aea99da071c438d8040596f0
  dx_mm: -39.50073568534886
  dy_mm: 32.079368746168456
  yaw_deg: 2.189808618378079
  fitness: 8.67743686049865
  from_initial:
    dx_mm: -39.76356132322432
    dy_mm: 31.739191054429092
    yaw_deg: 2.1776322986011434
  swing_mm: 48.498629047509226
- kind: translation
  direction_deg: 134.734
  chromosome:
  - e0ffeb97f8bf11a59295e7f7323683
  - b08a306b8994b49be5eea9074aabec
  dx_mm: -38.29067362883961
  dy_mm: 38.647658345776726
  yaw_deg: -0.5399869367119116
  fitness: 26.338041064087072
  from_initial:
    dx_mm: -33.67336199501156
    dy_mm: 35.52015232983909
    yaw_deg: -0.27588454185752576
  swing_mm: 26.754839056577502
- kind: translation
  direction_deg: 226.166
  chromosome:
  - ed9be2d6f2a9ef34ccbd589c6adc64
  - 01d48bed81ecb72f969b1f3c33c3f1
  dx_mm: -36.6635189419959
  dy_mm: -38.18660418694146
  yaw_deg: -4.744147525804584
  fitness: 47.616173759362894
  from_initial:
    dx_mm: -37.03042870742731
    dy_mm: -37.84683051965566
    yaw_deg: -5.261437686339212
  swing_mm: 55.33115364860815
- kind: translation
  direction_deg: 224.208
  chromosome:
  - eec909caa9ec11886c6b9eb6b4bf88
  dx_mm: -37.57023333800216
  dy_mm: -36.54550799671607
  yaw_deg: 7.558504023431416
  fitness: 41.45416171665822
  from_initial:
    dx_mm: -37.274094382803035
    dy_mm: -36.0009245773819
    yaw_deg: 7.1984719720918084
  swing_mm: 40.80054545636896
- kind: translation
  direction_deg: 219.97
  chromosome:
  - b3c24101ab4fc5784128a3d2b4d1a3
  - b3c241cced4fc5784128a3d2b4d9a3
  - 8d9b6fccedbecc54bd77fd49afc71b
  dx_mm: -36.084676051280994
  dy_mm: -30.246116195839654
  yaw_deg: 17.0698323829466
  fitness: 20.762293710472445
  from_initial:
    dx_mm: -36.26157500890564
    dy_mm: -32.81778795529539
    yaw_deg: 16.71389238928276
  swing_mm: 17.976054922378026
- kind: translation
  direction_deg: 216.558
  chromosome:
  - e3c3d3646ce18aae69c6901b2f81fc
  - 53f50be56ce18aba5bc6a2102f810b
  dx_mm: -37.94739603157636
  dy_mm: -28.13904171708802
  yaw_deg: -2.4111180063586155
  fitness: 7.6930496437457805
  from_initial:
    dx_mm: -38.3490909972577
    dy_mm: -28.32998184000242
    yaw_deg: -2.4823295882915994
  swing_mm: 8.073669912877115
- kind: translation
  direction_deg: 214.316
  chromosome:
  - e3c3d3646ce18aae68c6901b2e81f8
  - 53f50be56ce18aba5bc6a2102f810b
  dx_mm: -37.892403167557795
  dy_mm: -25.863678685930722
  yaw_deg: -3.8032642044506098
  fitness: 8.60324082319639
  from_initial:
    dx_mm: -38.31515227240526
    dy_mm: -25.973756536556433
    yaw_deg: -3.895613524576842
  swing_mm: 9.572160329918379
- kind: translation
  direction_deg: 213.096
  chromosome:
  - 755ce4b8e54f45800a3cf214c6c42d
  - 755ce098e07fc5de2a3cf230588429
  dx_mm: -36.798857254653726
  dy_mm: -23.98512306121335
  yaw_deg: -0.889602285689195
  fitness: 8.681107493632702
  from_initial:
    dx_mm: -37.771438524687746
    dy_mm: -23.734684426920776
    yaw_deg: -1.320017161636691
  swing_mm: 6.072162561052487
- kind: translation
  direction_deg: 203.894
  chromosome:
  - 5a384cbd80d387a5bc48f4f28b3df5
  - b5560a1276f84b253e9466596f44cf
  dx_mm: -36.88544694154192
  dy_mm: -16.34084990807716
  yaw_deg: -1.8763709941502933
  fitness: 9.969284653908193
  from_initial:
    dx_mm: -36.42265808343244
    dy_mm: -15.183993811497563
    yaw_deg: -2.089273560438081
  swing_mm: 14.60835088538359
- kind: translation
  direction_deg: 199.816
  chromosome:
  - 15778bf58968abdb3fb6e56dc60d9c
  dx_mm: -37.33354683027534
  dy_mm: -13.452367072586217
  yaw_deg: -0.5970872234438533
  fitness: 27.101292704553536
  from_initial:
    dx_mm: -37.614106925524055
    dy_mm: -13.227339436718689
    yaw_deg: -0.43921095873420957
  swing_mm: 37.16341101251554
- kind: translation
  direction_deg: 193.28
  chromosome:
  - 21a599f99d47fc33bbdb5ac21cd72f
  dx_mm: -36.32499842268768
  dy_mm: -8.573203089129425
  yaw_deg: -3.1196363951682824
  fitness: 59.93866774567616
  from_initial:
    dx_mm: -39.461657945069625
    dy_mm: -9.614361734387192
    yaw_deg: -3.8544563353407333
  swing_mm: 85.6347428763264
- kind: translation
  direction_deg: 191.989
  chromosome:
  - 7c6ba7bd2b8c090299fcae3f3d3ad0
  dx_mm: -37.26942483679393
  dy_mm: -7.914484973432117
  yaw_deg: 5.104445156072126
  fitness: 4.018660251791469
  from_initial:
    dx_mm: -37.81095676485457
    dy_mm: -8.899892322354578
    yaw_deg: 5.215296191835419
  swing_mm: 8.123911803674227
- kind: translation
  direction_deg: 186.556
  chromosome:
  - 7c6ba7be2b7c0801aafcad3f3e4ad0
  dx_mm: -36.580712806053015
  dy_mm: -4.204055835486276
  yaw_deg: 4.704106077622733
  fitness: 2.7907117357459783
  from_initial:
    dx_mm: -36.46143238359152
    dy_mm: -4.68537571704239
    yaw_deg: 4.585513702270172
  swing_mm: 6.780443655558528
- kind: translation
  direction_deg: 183.909
  chromosome:
  - 7d6ba7be3b8c081098fcae3f3e3be0
  dx_mm: -36.276808176129435
  dy_mm: -2.479122090040632
  yaw_deg: 4.258778572203109
  fitness: 3.008570870211331
  from_initial:
    dx_mm: -37.12417270480771
    dy_mm: -3.085587996800185
    yaw_deg: 3.8994596868559306
  swing_mm: 7.6568024583334875
- kind: translation
  direction_deg: 182.11
  chromosome:
  - 7d6ba7be3a7c081199fc9e3f3e3be1
  dx_mm: -36.20475118042993
  dy_mm: -1.3337630030397793
  yaw_deg: 2.893083629841907
  fitness: 2.507550884818283
  from_initial:
    dx_mm: -36.28009526601124
    dy_mm: -1.379183121064383
    yaw_deg: 2.7932929772454873
  swing_mm: 8.443104906232108
- kind: translation
  direction_deg: 175.04
  chromosome:
  - 2cdd14784e1f099078fd1ff70f556c
  dx_mm: -36.35722925939871
  dy_mm: 3.155501541551666
  yaw_deg: -2.429495507421567
  fitness: 2.8523860044221485
  from_initial:
    dx_mm: -34.99791432349882
    dy_mm: 2.891712025373111
    yaw_deg: -2.4362153503577115
  swing_mm: 9.268061345550292
- kind: translation
  direction_deg: 172.352
  chromosome:
  - 9833baa637a9191702f8f8ed564b5c
  dx_mm: -36.703777136410096
  dy_mm: 4.928381403202641
  yaw_deg: -2.6678903317214395
  fitness: 6.374168971846689
  from_initial:
    dx_mm: -37.07167321279516
    dy_mm: 4.433155252852889
    yaw_deg: -2.773193148884908
  swing_mm: 7.504285957543632
- kind: translation
  direction_deg: 164.777
  chromosome:
  - de5a66e328d024a53d03cc440662b8
  dx_mm: -37.65219969618488
  dy_mm: 10.246425125990985
  yaw_deg: 3.8621363042938084
  fitness: 56.87984923653398
  from_initial:
    dx_mm: -39.46167634851603
    dy_mm: 9.613921619308098
    yaw_deg: 3.8544719915118923
  swing_mm: 85.10465792898688
- kind: translation
  direction_deg: 160.164
  chromosome:
  - ea887439f263491a925424c00a7697
  dx_mm: -37.464410132583836
  dy_mm: 13.514655068014385
  yaw_deg: 0.8829112279751872
  fitness: 27.195357209003593
  from_initial:
    dx_mm: -37.612858493921
    dy_mm: 13.232107230911891
    yaw_deg: 0.4399357194873437
  swing_mm: 37.163170767247564
- kind: translation
  direction_deg: 156.41
  chromosome:
  - a5c7b374c20ab70b0d785a43427f2c
  - 4aa9f590bb306b99a6b4dac1ed8907
  dx_mm: -36.82336284147333
  dy_mm: 16.079825303139167
  yaw_deg: 1.962640875071888
  fitness: 10.34253625251848
  from_initial:
    dx_mm: -36.4226270412915
    dy_mm: 15.183999448519536
    yaw_deg: 2.089277261009065
  swing_mm: 14.840483269045277
- kind: translation
  direction_deg: 150.507
  chromosome:
  - fa698fc727fb5f8c3b505662095c67
  dx_mm: -36.58382763436849
  dy_mm: 20.692630335800317
  yaw_deg: -0.9577817813442089
  fitness: 5.24397818058435
  from_initial:
    dx_mm: -37.701610077914026
    dy_mm: 21.886487890370418
    yaw_deg: -1.2121034951716465
  swing_mm: 51.84252600488954
- kind: translation
  direction_deg: 147.959
  chromosome:
  - 01e119f76e8787b1e283db9df57ce6
  - ebe121e788823cf33060f47b755de0
  dx_mm: -36.134348865486146
  dy_mm: 22.61487268811037
  yaw_deg: 10.752057553944422
  fitness: 9.62235643678761
  from_initial:
    dx_mm: -36.22576407372387
    dy_mm: 23.64955495367537
    yaw_deg: 10.656555994101803
  swing_mm: 19.906606035027593
- kind: translation
  direction_deg: 145.058
  chromosome:
  - 497efac84f4b2a42ea3e82ab148573
  - 5c9c4c3cdeda384eea9083ab40e62f
  - 4ac93e72663ad95a2f523dd9bbb9fc
  dx_mm: -36.52228287944811
  dy_mm: 25.51855124038687
  yaw_deg: -0.13498072219244012
  fitness: 21.403320727379718
  from_initial:
    dx_mm: -32.9608488180102
    dy_mm: 24.301388431083602
    yaw_deg: 0.6459851906608477
  swing_mm: 22.97926365165627
- kind: translation
  direction_deg: 145.26
  chromosome:
  - 1c3c2cd17e07396fe47551979b931e
  - ac0af4d07ef4395def7545a41a931e
  dx_mm: -37.67747637716724
  dy_mm: 26.12774490834537
  yaw_deg: 4.091088972060853
  fitness: 8.209119476398651
  from_initial:
    dx_mm: -38.3151523033312
    dy_mm: 25.97375649747872
    yaw_deg: 3.895613519892175
  swing_mm: 9.572160305154604
- kind: translation
  direction_deg: 141.015
  chromosome:
  - 9701c02c9752a91ea3ba6605c59dc8
  - f2eaf63df641a2ddfd7078f9253811
  dx_mm: -36.92389767776517
  dy_mm: 29.88483059503224
  yaw_deg: 1.331700322724836
  fitness: 13.022593998842174
  from_initial:
    dx_mm: -34.38200483659164
    dy_mm: 29.313956002811956
    yaw_deg: 0.506232237341651
  swing_mm: 43.51763770626946
- kind: translation
  direction_deg: 139.257
  chromosome:
  - 28fae0c4e8e9f58a9d8a5b45c8d327
  - da3efbedb742b7bcc579c1701374e2
  dx_mm: -36.70869129653144
  dy_mm: 31.622411163200503
  yaw_deg: -1.6247912883526257
  fitness: 27.0181829996057
  from_initial:
    dx_mm: -36.434131720294076
    dy_mm: 31.44054439867481
    yaw_deg: -1.5650768221732434
  swing_mm: 49.4365525659291
- kind: translation
  direction_deg: 138.13
  chromosome:
  - 01ab4fc5784128a3d2b4d1a3b3c241
  - cceb4fc5784128a3d2b4d1a3b3c241
  - ccedbecc56bd77fd89afc79b8c9b7f
  dx_mm: -37.67670055708571
  dy_mm: 33.769637178650086
  yaw_deg: 16.805021935767044
  fitness: 14.202406796606487
  from_initial:
    dx_mm: -40.11374061023779
    dy_mm: 34.70779498983259
    yaw_deg: 16.412064967292732
  swing_mm: 11.378703090104098
- kind: translation
  direction_deg: 135.317
  chromosome:
  - 1136f64b4077946149ee7793355613
  dx_mm: -37.2492202170933
  dy_mm: 36.83960407780158
  yaw_deg: -7.209525031615646
  fitness: 42.428550226228296
  from_initial:
    dx_mm: -37.27354962489101
    dy_mm: 36.00301256588275
    yaw_deg: -7.198363017299532
  swing_mm: 41.55348993005425
- kind: translation
  direction_deg: 133.958
  chromosome:
  - 12641d95239b42a76310cb33290d56
  - fe2b74cc3c0e64e0c348d069127e13
  dx_mm: -36.8427978653865
  dy_mm: 38.20745829887363
  yaw_deg: 5.225263320400591
  fitness: 48.492462374750936
  from_initial:
    dx_mm: -37.028913110871265
    dy_mm: 37.84897649146825
    yaw_deg: 5.25993007988125
  swing_mm: 55.37420649759251
- kind: translation
  direction_deg: 219.797
  chromosome:
  - 68fe3f3a62374599fa56e15cd368ad
  - 0d1509dac7ee8f87065d2202c209be
  dx_mm: -34.82824709387485
  dy_mm: -29.01515183115169
  yaw_deg: -1.3263924864711596
  fitness: 12.761778502431836
  from_initial:
    dx_mm: -35.25333613393535
    dy_mm: -29.808292643975133
    yaw_deg: -0.6766260112888782
  swing_mm: 41.56606837770471
- kind: translation
  direction_deg: 213.607
  chromosome:
  - 33db32bea7eee838e0c3d65d5eab51
  - f26b3e97b0fd5f8027009080ce9fbd
  dx_mm: -34.45247239343493
  dy_mm: -22.896415871784335
  yaw_deg: -3.983770901340601
  fitness: 44.41644056954484
  from_initial:
    dx_mm: -35.73297140185933
    dy_mm: -27.08289873182944
    yaw_deg: -4.609375427138909
  swing_mm: 60.49252594001001
- kind: translation
  direction_deg: 209.198
  chromosome:
  - 059670f6a398aea99da073c438d804
  dx_mm: -34.09487988807473
  dy_mm: -19.053251265083368
  yaw_deg: 0.5107327239064148
  fitness: 11.966433342762969
  from_initial:
    dx_mm: -30.336404230758625
    dy_mm: -14.852378225652538
    yaw_deg: 0.015533930017932407
  swing_mm: 55.87608613371407
- kind: translation
  direction_deg: 205.979
  chromosome:
  - 96fbcabb6452003cd0b7509e4aa328
  dx_mm: -34.70200233041926
  dy_mm: -16.90959154638768
  yaw_deg: 9.64106878909951
  fitness: 17.95986498418628
  from_initial:
    dx_mm: -35.13312414486418
    dy_mm: -16.623217711937674
    yaw_deg: 9.645106473387873
  swing_mm: 19.96128419885008
- kind: translation
  direction_deg: 204.44
  chromosome:
  - 96fbcabb6472003cd0b7509e4aa328
  dx_mm: -34.7696555641423
  dy_mm: -15.801768236396995
  yaw_deg: 9.481977955111383
  fitness: 18.473977343377797
  from_initial:
    dx_mm: -35.06891007145212
    dy_mm: -15.552789375653946
    yaw_deg: 9.416397158103884
  swing_mm: 20.61150025029658
- kind: translation
  direction_deg: 201.153
  chromosome:
  - 7d6fa7bd2b8c080199fcad773c3bd0
  dx_mm: -34.83844658469824
  dy_mm: -13.480018031754746
  yaw_deg: 5.099409066234122
  fitness: 9.014104424171341
  from_initial:
    dx_mm: -34.93253189216846
    dy_mm: -13.505960750064874
    yaw_deg: 5.086371131133757
  swing_mm: 10.187427575437024
- kind: translation
  direction_deg: 196.554
  chromosome:
  - 066c89695fab4c7142f17a8bbafabb
  - 6a928202a2d8a0a77127bea6e985db
  dx_mm: -35.85778413691592
  dy_mm: -10.658389221676252
  yaw_deg: 4.20833529562305
  fitness: 22.29951502061855
  from_initial:
    dx_mm: -36.7012384974653
    dy_mm: -8.763656681011067
    yaw_deg: 4.119969786214731
  swing_mm: 19.34504770063925
- kind: translation
  direction_deg: 189.892
  chromosome:
  - 7d6ab7bd2b8c080299fcad3f3e3ad0
  dx_mm: -34.719033601552354
  dy_mm: -6.054278154770186
  yaw_deg: 4.617549126348285
  fitness: 3.1984909948826568
  from_initial:
    dx_mm: -34.84466597161702
    dy_mm: -6.352675730231269
    yaw_deg: 4.479737601427257
  swing_mm: 11.814321728315688
- kind: translation
  direction_deg: 188.555
  chromosome:
  - 7c6ba7be2b8d180199fcad3f3e3bd0
  dx_mm: -34.234356788277005
  dy_mm: -5.149806059436848
  yaw_deg: 4.3118475430722665
  fitness: 2.511663980942896
  from_initial:
    dx_mm: -34.3806528880405
    dy_mm: -5.3316892198926125
    yaw_deg: 4.074366377311736
  swing_mm: 6.9687463942180266
- kind: translation
  direction_deg: 184.661
  chromosome:
  - 7d6ba7be3b8c082098fcaf3f3e3be0
  dx_mm: -34.16904259422007
  dy_mm: -2.7855051874417356
  yaw_deg: 2.7354971546152465
  fitness: 1.9201186940626578
  from_initial:
    dx_mm: -34.08369195302427
    dy_mm: -3.5322724281817584
    yaw_deg: 2.6106825053977567
  swing_mm: 8.731559094089816
- kind: translation
  direction_deg: 181.17
  chromosome:
  - 7d6ba7be3a7c081199fc9e3f3e3bf1
  dx_mm: -35.23109392078088
  dy_mm: -0.7196892882755461
  yaw_deg: 2.995227576927258
  fitness: 2.2595833623068566
  from_initial:
    dx_mm: -35.20506689532664
    dy_mm: -0.8106117976823389
    yaw_deg: 2.827257635393876
  swing_mm: 8.798851314326786
- kind: translation
  direction_deg: 178.905
  chromosome:
  - 2cdd04784e1f099178fd1ef70f557c
  dx_mm: -34.12230264610962
  dy_mm: 0.652167077345378
  yaw_deg: -2.4157330811660014
  fitness: 4.548042538077918
  from_initial:
    dx_mm: -33.73625219254754
    dy_mm: 0.7421190620162322
    yaw_deg: -2.40409151902489
  swing_mm: 8.808132838377642
- kind: translation
  direction_deg: 174.935
  chromosome:
  - 2cdd14794e2e099188fd1ef70f557c
  dx_mm: -34.670784875659365
  dy_mm: 3.0728502978423
  yaw_deg: -1.9240267595729312
  fitness: 2.7358459852266575
  from_initial:
    dx_mm: -34.5326969320916
    dy_mm: 3.252290202477166
    yaw_deg: -2.0678860641780443
  swing_mm: 9.083117981345845
- kind: translation
  direction_deg: 172.793
  chromosome:
  - 2cdd04884e1f099178fd2ef70f556d
  dx_mm: -35.08088305256835
  dy_mm: 4.436359750899406
  yaw_deg: -4.021084844045524
  fitness: 4.058766116475459
  from_initial:
    dx_mm: -34.5481993527224
    dy_mm: 4.437031661587059
    yaw_deg: -4.337545229764735
  swing_mm: 8.121907923047344
- kind: translation
  direction_deg: 169.158
  chromosome:
  - 9833baa637a9190713e8f8ed564c4c
  dx_mm: -35.19611320930271
  dy_mm: 6.740747151521127
  yaw_deg: -2.8531090464461384
  fitness: 2.844007574090437
  from_initial:
    dx_mm: -35.67347603498056
    dy_mm: 7.154159442412887
    yaw_deg: -2.9304094516368564
  swing_mm: 5.427722082983111
- kind: translation
  direction_deg: 164.566
  chromosome:
  - 9833c99637a9091704e9f86e564b5c
  dx_mm: -34.593064678358246
  dy_mm: 9.550385169761144
  yaw_deg: -4.244719863868857
  fitness: 3.5299567874596995
  from_initial:
    dx_mm: -34.168576764843
    dy_mm: 9.710101005447786
    yaw_deg: -4.163264922151113
  swing_mm: 7.165252094788161
- kind: translation
  direction_deg: 163.459
  chromosome:
  - 9834b9a637a9091703e9f86e564b5b
  dx_mm: -34.265321094431314
  dy_mm: 10.176541757069778
  yaw_deg: -4.314625742562109
  fitness: 3.08090308512324
  from_initial:
    dx_mm: -34.50754185942674
    dy_mm: 9.968071498205
    yaw_deg: -3.9651639469314355
  swing_mm: 4.83428047481055
- kind: translation
  direction_deg: 158.225
  chromosome:
  - a4b8c3f6c931d529d861ed9c2e48b2
  - 6437e38698d9a1510b173684436d26
  dx_mm: -34.166319047708825
  dy_mm: 13.648055844940643
  yaw_deg: -1.2659072574997774
  fitness: 15.189825688039042
  from_initial:
    dx_mm: -35.17902359745223
    dy_mm: 13.669476549445637
    yaw_deg: -1.1644107171785167
  swing_mm: 34.024056896552736
- kind: translation
  direction_deg: 154.396
  chromosome:
  - 690435b55cd748af61ffc32f449bad
  dx_mm: -35.043301708606904
  dy_mm: 16.792796493276306
  yaw_deg: -9.436721934320603
  fitness: 18.139384666397795
  from_initial:
    dx_mm: -35.132719434290784
    dy_mm: 16.622731284847493
    yaw_deg: -9.644982015380679
  swing_mm: 19.96249554793575
- kind: translation
  direction_deg: 148.374
  chromosome:
  - a5c7b374c21ab74a0d785a43427f1d
  - 4aaaf590bb306b99a6b4dbc1ed8907
  dx_mm: -35.07852297032467
  dy_mm: 21.602426259473106
  yaw_deg: 5.569075937101935
  fitness: 11.699662769736472
  from_initial:
    dx_mm: -33.86491401115623
    dy_mm: 20.257244472487802
    yaw_deg: 5.685593883397765
  swing_mm: 15.083348371868162
- kind: translation
  direction_deg: 141.099
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe061e788823cf33060f479755de0
  dx_mm: -34.01133374811092
  dy_mm: 27.444475221001106
  yaw_deg: -2.657529408971953
  fitness: 11.174513238710404
  from_initial:
    dx_mm: -33.95230930328354
    dy_mm: 27.603104438574128
    yaw_deg: -3.043359800933335
  swing_mm: 26.227832026696586
- kind: translation
  direction_deg: 134.839
  chromosome:
  - ddd292b1919e7fe217629e9001e54e
  - a6da5731756c8e615d89c546f678eb
  dx_mm: -34.10672809113622
  dy_mm: 34.298600120492836
  yaw_deg: 11.398505885877317
  fitness: 24.473354563889757
  from_initial:
    dx_mm: -34.02990503976092
    dy_mm: 33.09471205036145
    yaw_deg: 11.141761913523856
  swing_mm: 50.804783408334956
- kind: translation
  direction_deg: 133.344
  chromosome:
  - 01ab4fc5784128a3d2b4d1b3b3c241
  - cce94fc5784128a3d2b4d1b3b3c241
  - ccedbecc56bd77fd89afc79b8c9b7f
  dx_mm: -34.78689529051648
  dy_mm: 36.85767187218059
  yaw_deg: 17.1370402178346
  fitness: 14.57795842846772
  from_initial:
    dx_mm: -34.174393543246175
    dy_mm: 39.689033396741245
    yaw_deg: 15.514103407387985
  swing_mm: 11.503549289665878
- kind: translation
  direction_deg: 228.449
  chromosome:
  - 302b9b7f09af7fb3f4d822c0d41f06
  - 9085a7134b80b7048370e01ea944c3
  - 65eb0ba1f88c29fa3bab20fc693126
  dx_mm: -33.21658433365627
  dy_mm: -37.47743673261553
  yaw_deg: -1.5559154866635874
  fitness: 27.032871183754594
  from_initial:
    dx_mm: -33.87917890866283
    dy_mm: -35.85534282950984
    yaw_deg: -1.8112910943692622
  swing_mm: 27.569638888241553
- kind: translation
  direction_deg: 227.244
  chromosome:
  - 44190ecf51bd4795e4c0328176921f
  - 389a84f2a52bd0c3e457ddde6eefb8
  dx_mm: -33.1809679751496
  dy_mm: -35.88769681202835
  yaw_deg: 0.14463118744213796
  fitness: 18.43404523669119
  from_initial:
    dx_mm: -33.97285146175862
    dy_mm: -35.078582234094654
    yaw_deg: 0.3639986050362755
  swing_mm: 45.33829788029726
- kind: translation
  direction_deg: 223.733
  chromosome:
  - 222d6dfe1ab19d616f801de84e6e61
  - 5925a8098714763ab9719ea2ce8a93
  dx_mm: -33.83323138994079
  dy_mm: -32.36888289114819
  yaw_deg: -10.87346094652506
  fitness: 24.229367588468225
  from_initial:
    dx_mm: -34.02990392543593
    dy_mm: -33.09471391875705
    yaw_deg: -11.141762630519253
  swing_mm: 52.647599225092826
- kind: translation
  direction_deg: 221.274
  chromosome:
  - 095c67fa698fc727fb5f8c3b515662
  dx_mm: -33.133508539374944
  dy_mm: -29.081372589122537
  yaw_deg: -0.9081809376737862
  fitness: 5.003198852439483
  from_initial:
    dx_mm: -23.60959884655797
    dy_mm: -24.33259099394956
    yaw_deg: -0.027029801709117396
  swing_mm: 55.29079380267653
- kind: translation
  direction_deg: 219.089
  chromosome:
  - 091c67fa698fc726f12f8c4a735641
  dx_mm: -32.34286923429026
  dy_mm: -26.27425177836161
  yaw_deg: -0.7249690086695879
  fitness: 7.7190197839895385
  from_initial:
    dx_mm: -32.925429974291085
    dy_mm: -26.55621657631781
    yaw_deg: -0.759289625032476
  swing_mm: 41.279329878260555
- kind: translation
  direction_deg: 218.515
  chromosome:
  - 5264905038e48802b633ab42fe5241
  dx_mm: -32.254098191252304
  dy_mm: -25.670180022713033
  yaw_deg: -7.331023559288266
  fitness: 26.401961978173457
  from_initial:
    dx_mm: -32.1040629684745
    dy_mm: -23.944253775720405
    yaw_deg: -7.423275778670105
  swing_mm: 25.548468538697843
- kind: translation
  direction_deg: 214.281
  chromosome:
  - 58c76d9bd56e231c70e0f3d4cff662
  dx_mm: -32.426127268848404
  dy_mm: -22.103930212405096
  yaw_deg: 2.2625891553301543
  fitness: 8.478359845002458
  from_initial:
    dx_mm: -32.03912081080561
    dy_mm: -22.373253244289298
    yaw_deg: 1.9551263175366151
  swing_mm: 22.721110261766277
- kind: translation
  direction_deg: 213.579
  chromosome:
  - 58c76d9bd56e231c70e0f3d4cfe662
  dx_mm: -33.06773287207847
  dy_mm: -21.952867520855875
  yaw_deg: 2.4577072395694186
  fitness: 8.280720062687815
  from_initial:
    dx_mm: -33.75378185396885
    dy_mm: -23.047276190576177
    yaw_deg: 1.984258262924113
  swing_mm: 23.39714826598664
- kind: translation
  direction_deg: 210.254
  chromosome:
  - 059670f6a398ae899da073c638c840
  dx_mm: -33.71550098300174
  dy_mm: -19.665452741352908
  yaw_deg: 1.0245460572521374
  fitness: 6.682493876962817
  from_initial:
    dx_mm: -34.421392595097515
    dy_mm: -20.017490798672682
    yaw_deg: 0.9879201978081077
  swing_mm: 58.91323605977375
- kind: translation
  direction_deg: 206.739
  chromosome:
  - 96fbcabb6452003cd0b750ae4aa328
  dx_mm: -33.79811401165131
  dy_mm: -17.027808977363495
  yaw_deg: 9.47534446779196
  fitness: 18.522646184090316
  from_initial:
    dx_mm: -34.21176428464956
    dy_mm: -16.99671110521033
    yaw_deg: 9.453425908419991
  swing_mm: 20.243121277555936
- kind: translation
  direction_deg: 201.893
  chromosome:
  - 7d6fa7be1b8c080199fcad3f2c3bd0
  dx_mm: -32.22169485011711
  dy_mm: -12.948767200446703
  yaw_deg: 5.535537843317328
  fitness: 8.695961539352766
  from_initial:
    dx_mm: -32.19918411036396
    dy_mm: -13.025796566134948
    yaw_deg: 5.477558688015071
  swing_mm: 11.017480833330154
- kind: translation
  direction_deg: 197.781
  chromosome:
  - 67cc45a9b4a3160792e6e8fc59b856
  dx_mm: -32.43251014221617
  dy_mm: -10.401155719628786
  yaw_deg: 3.9427197882128233
  fitness: 4.3677984910375764
  from_initial:
    dx_mm: -32.820936153587176
    dy_mm: -10.02326181795707
    yaw_deg: 3.732950988584062
  swing_mm: 5.8463527845173875
- kind: translation
  direction_deg: 194.134
  chromosome:
  - 67cc45a9b4a3160792e6e8fc59c856
  dx_mm: -33.8853936912214
  dy_mm: -8.532876626199798
  yaw_deg: 4.477228685934476
  fitness: 4.694479193542179
  from_initial:
    dx_mm: -34.208770105961676
    dy_mm: -8.654602421079531
    yaw_deg: 4.187165034456944
  swing_mm: 4.985757290629803
- kind: translation
  direction_deg: 190.731
  chromosome:
  - 7d6ba7bd2c8c080299fcad3f3e3ad0
  dx_mm: -33.8662659974775
  dy_mm: -6.418312629131401
  yaw_deg: 5.065094622114774
  fitness: 2.670155337512827
  from_initial:
    dx_mm: -34.03758633043573
    dy_mm: -6.540599456300846
    yaw_deg: 4.94667553063759
  swing_mm: 9.905763387273707
- kind: translation
  direction_deg: 189.693
  chromosome:
  - 7c6ba7be2b8c0801aafcad3f2e4bd0
  dx_mm: -33.89736140267659
  dy_mm: -5.79018473238242
  yaw_deg: 4.955429855258536
  fitness: 3.3835806553091725
  from_initial:
    dx_mm: -35.083656342769814
    dy_mm: -6.283085225442984
    yaw_deg: 4.553944992227875
  swing_mm: 7.8677377874546615
- kind: translation
  direction_deg: 185.219
  chromosome:
  - 7d6ba7be3b8c181098fcae3f3e3be0
  dx_mm: -33.89246631000751
  dy_mm: -3.0958955362415184
  yaw_deg: 3.652281577816335
  fitness: 1.9369672989673052
  from_initial:
    dx_mm: -34.67832929042161
    dy_mm: -3.4661430412114687
    yaw_deg: 3.199239128218673
  swing_mm: 8.2667614115668
- kind: translation
  direction_deg: 181.462
  chromosome:
  - 95db9df0bb8503f129f56e8777b1e1
  dx_mm: -33.05318779887533
  dy_mm: -0.8433546434439079
  yaw_deg: 4.578117536690987
  fitness: 3.530794147498983
  from_initial:
    dx_mm: -32.161160836468
    dy_mm: -1.4719428734962003
    yaw_deg: 4.6281762062357785
  swing_mm: 8.99337680476802
- kind: translation
  direction_deg: 178.146
  chromosome:
  - 2cdd14784e2e099188fd1ef70f557c
  dx_mm: -33.18968902399632
  dy_mm: 1.0742443067975036
  yaw_deg: -2.286919827181316
  fitness: 3.459478294013635
  from_initial:
    dx_mm: -33.11094230553568
    dy_mm: 0.9873067746048749
    yaw_deg: -2.3406286901404636
  swing_mm: 9.223446516192611
- kind: translation
  direction_deg: 174.498
  chromosome:
  - 2cdd04884e1f099178fd1ef70f556d
  dx_mm: -32.82016494190198
  dy_mm: 3.1614971178852085
  yaw_deg: -3.62201972636776
  fitness: 4.1660153079224775
  from_initial:
    dx_mm: -33.229453417694586
    dy_mm: 3.452257675970603
    yaw_deg: -3.7314776718006963
  swing_mm: 9.716964896649925
- kind: translation
  direction_deg: 169.959
  chromosome:
  - 9833baa637a9181703e9f8ed564b5c
  dx_mm: -32.51299225730443
  dy_mm: 5.757144464050873
  yaw_deg: -2.5021122412996615
  fitness: 2.9499593135435096
  from_initial:
    dx_mm: -32.76853272831252
    dy_mm: 6.0413426304787645
    yaw_deg: -2.284534307707597
  swing_mm: 9.344250584877637
- kind: translation
  direction_deg: 167.013
  chromosome:
  - 9833baa637a9191703e8e8dd464b5b
  dx_mm: -32.18881592278806
  dy_mm: 7.423875179587506
  yaw_deg: -3.000355257346513
  fitness: 2.594080519511909
  from_initial:
    dx_mm: -32.68853107331262
    dy_mm: 7.389594373555988
    yaw_deg: -2.6836204277598377
  swing_mm: 9.485126671775356
- kind: translation
  direction_deg: 166.136
  chromosome:
  - 9833baa637a9191703e8f8dd464b5c
  dx_mm: -32.92529372353901
  dy_mm: 8.126039740361357
  yaw_deg: -2.6516531615427494
  fitness: 3.6203909032655597
  from_initial:
    dx_mm: -32.96143838932642
    dy_mm: 4.689745486305536
    yaw_deg: -3.0664008274602104
  swing_mm: 8.563447370065095
- kind: translation
  direction_deg: 163.295
  chromosome:
  - a833b9a637a9091703e9f86e564a5c
  dx_mm: -33.531850213451655
  dy_mm: 10.06351004645364
  yaw_deg: -3.9061232870003164
  fitness: 2.756953065874227
  from_initial:
    dx_mm: -33.44415777305062
    dy_mm: 10.39028528859337
    yaw_deg: -3.9452601771918454
  swing_mm: 6.677599568572861
- kind: translation
  direction_deg: 156.083
  chromosome:
  - ea88743af263491a925504c00a7697
  dx_mm: -32.21527087734377
  dy_mm: 14.28743976651597
  yaw_deg: 0.8756583460020093
  fitness: 24.544925971984625
  from_initial:
    dx_mm: -31.65739436541864
    dy_mm: 14.52659517737931
    yaw_deg: 0.31165945014758956
  swing_mm: 40.64670412145336
- kind: translation
  direction_deg: 150.502
  chromosome:
  - a5c7b374c20ab74b0d785a43427f2d
  - 4aaaf590bb306b99a6b4dbc1ed8907
  dx_mm: -33.863539495689224
  dy_mm: 19.157422264756747
  yaw_deg: 5.322441916873178
  fitness: 10.778339358784867
  from_initial:
    dx_mm: -32.7073873568318
    dy_mm: 18.00920497734092
    yaw_deg: 5.4248740496320496
  swing_mm: 16.188202758684216
- kind: translation
  direction_deg: 145.809
  chromosome:
  - a7389230099d1f0c2bdce38f642a93
  dx_mm: -32.25386434378446
  dy_mm: 21.912191541744942
  yaw_deg: -2.050555400221127
  fitness: 8.919186425320841
  from_initial:
    dx_mm: -34.290211931862544
    dy_mm: 22.62676853775873
    yaw_deg: -2.4192171682473016
  swing_mm: 23.492696060391147
- kind: translation
  direction_deg: 144.741
  chromosome:
  - f6e3988cabbde073c528d90e059670
  dx_mm: -32.29723046397973
  dy_mm: 22.833234915457723
  yaw_deg: 2.426370731594544
  fitness: 5.149413307246427
  from_initial:
    dx_mm: -32.857211866333124
    dy_mm: 22.93202469852194
    yaw_deg: 2.327934125599138
  swing_mm: 51.038928426695215
- kind: translation
  direction_deg: 142.497
  chromosome:
  - ad9b6f01adbecc54bd77fd49afc71b
  dx_mm: -32.53453417326577
  dy_mm: 24.967574039072723
  yaw_deg: 7.552368091083918
  fitness: 26.862529563718887
  from_initial:
    dx_mm: -32.10406478018217
    dy_mm: 23.944157664633757
    yaw_deg: 7.423265452309103
  swing_mm: 25.470580356390606
- kind: translation
  direction_deg: 139.684
  chromosome:
  - 50386488427633ab42fe5241336480
  dx_mm: -32.889455697450686
  dy_mm: 27.907715755138362
  yaw_deg: -6.772441907843872
  fitness: 31.746560999798042
  from_initial:
    dx_mm: -33.00190002657324
    dy_mm: 27.189687955708976
    yaw_deg: -6.715391666585943
  swing_mm: 33.591705946196484
- kind: translation
  direction_deg: 140.175
  chromosome:
  - a7389410099d1f4c2bdce38e642a91
  dx_mm: -33.90544411164825
  dy_mm: 28.27357350298998
  yaw_deg: 0.8588249760789979
  fitness: 8.909790461582231
  from_initial:
    dx_mm: -32.857497056574964
    dy_mm: 27.859470771263705
    yaw_deg: 1.1050995551642526
  swing_mm: 16.527316958406857
- kind: translation
  direction_deg: 131.829
  chromosome:
  - bbe6f1896de03fcd7eb86a1b30ae42
  - c7657b911047a822212f3c1b0d5ad4
  dx_mm: -32.75773160762502
  dy_mm: 36.59963273428936
  yaw_deg: -0.3038996525812874
  fitness: 19.922536969403588
  from_initial:
    dx_mm: -33.972689149900326
    dy_mm: 35.0785440065387
    yaw_deg: -0.3640118292286366
  swing_mm: 39.72327386044186
- kind: translation
  direction_deg: 230.679
  chromosome:
  - 235f008bb32e2b2ad7d33d5a7a6735
  - 451bc08aa23fc75a96c31ea93a6717
  dx_mm: -30.804402900738822
  dy_mm: -37.60699594649708
  yaw_deg: 3.9993841586311687
  fitness: 12.422698292515856
  from_initial:
    dx_mm: -29.65296591226079
    dy_mm: -37.05286226082654
    yaw_deg: 4.810018299888617
  swing_mm: 8.346861833577375
- kind: translation
  direction_deg: 228.497
  chromosome:
  - 67a173fc31bd85b42de5c4ec80522c
  - e975da6a829216b289a4a69127bda4
  dx_mm: -31.77994559600498
  dy_mm: -35.917049084408006
  yaw_deg: 6.837807301282794
  fitness: 26.13042971333164
  from_initial:
    dx_mm: -30.336968682459585
    dy_mm: -34.180453955104525
    yaw_deg: 7.417425141584212
  swing_mm: 24.01725656935977
- kind: translation
  direction_deg: 224.463
  chromosome:
  - f93e2de2a20110d593f9e62a9fac08
  - 2af03f08748f7b4665f9882c8ce543
  dx_mm: -31.37894552726673
  dy_mm: -30.79619187986532
  yaw_deg: -6.699971691267635
  fitness: 53.15760095124546
  from_initial:
    dx_mm: -32.10087326298918
    dy_mm: -30.52317018151532
    yaw_deg: -6.722685655877661
  swing_mm: 51.0748916446157
- kind: translation
  direction_deg: 223.821
  chromosome:
  - 095c67fa698fc727fb5f8e3b515662
  dx_mm: -30.988602149004848
  dy_mm: -29.738838962385504
  yaw_deg: -0.2659444948108414
  fitness: 17.773796836748403
  from_initial:
    dx_mm: -40.053482663344056
    dy_mm: -33.58344901227712
    yaw_deg: -1.334010440142022
  swing_mm: 50.100317636930896
- kind: translation
  direction_deg: 217.916
  chromosome:
  - 808e230f9cd34c87cb83fbd52b0070
  - 2e28d036f13963dcc461200bde5e61
  dx_mm: -31.36872550055383
  dy_mm: -24.433742330279827
  yaw_deg: 1.4914358539910746
  fitness: 16.626538163379102
  from_initial:
    dx_mm: -30.61657860364174
    dy_mm: -31.520969182307386
    yaw_deg: -1.044877786317682
  swing_mm: 39.26841542127814
- kind: translation
  direction_deg: 213.166
  chromosome:
  - 58c75d9bd56e231c70e0f3d4cfe662
  dx_mm: -31.79127626616675
  dy_mm: -20.776498537713692
  yaw_deg: 3.035637275315895
  fitness: 8.347353179705696
  from_initial:
    dx_mm: -32.856683548456495
    dy_mm: -21.76222814485385
    yaw_deg: 2.445631149305531
  swing_mm: 24.177172833313872
- kind: translation
  direction_deg: 208.998
  chromosome:
  - 5a384cbd80d387a5bc48f4f28b3df5
  - b5560a1276f84b253e9466d96f44cf
  dx_mm: -30.631241537624696
  dy_mm: -16.97777252316925
  yaw_deg: -0.9525743305176877
  fitness: 9.449437856462197
  from_initial:
    dx_mm: -30.39565702435612
    dy_mm: -16.424222552371955
    yaw_deg: -1.0911559572112284
  swing_mm: 14.609276955741977
- kind: translation
  direction_deg: 206.273
  chromosome:
  - 059670f6a398aea99da073c538d804
  dx_mm: -31.088635546693848
  dy_mm: -15.346796056249145
  yaw_deg: 0.18993199905762553
  fitness: 6.662431132845443
  from_initial:
    dx_mm: -31.86724028788334
    dy_mm: -16.18134168299408
    yaw_deg: 0.1963640443555862
  swing_mm: 54.893528335589394
- kind: translation
  direction_deg: 201.601
  chromosome:
  - 83dcbcf0bb8200d119e564b07886b2
  dx_mm: -30.448034283986246
  dy_mm: -12.0557419770218
  yaw_deg: 8.313172882350822
  fitness: 4.480733645609249
  from_initial:
    dx_mm: -30.371559160801038
    dy_mm: -12.0841894192431
    yaw_deg: 8.257390939551918
  swing_mm: 4.569649102157115
- kind: translation
  direction_deg: 201.091
  chromosome:
  - 83dcacf0bb7201e018d465b28885c2
  dx_mm: -30.337023904472467
  dy_mm: -11.700685977977791
  yaw_deg: 7.114693694510088
  fitness: 3.320764176757878
  from_initial:
    dx_mm: -24.62459771814515
    dy_mm: -11.1990289772078
    yaw_deg: 6.256698507046375
  swing_mm: 2.5172781220973466
- kind: translation
  direction_deg: 197.656
  chromosome:
  - 66cc45a9b4a3160792e6e8fc59c856
  dx_mm: -30.44859768771356
  dy_mm: -9.691783866080883
  yaw_deg: 4.316639785966174
  fitness: 2.8408197516970315
  from_initial:
    dx_mm: -30.64989971547681
    dy_mm: -9.889068981866076
    yaw_deg: 4.0781669886828125
  swing_mm: 5.273636754900572
- kind: translation
  direction_deg: 194.271
  chromosome:
  - 7c5fa6be2b8c080099fcae3f2c3bd1
  dx_mm: -30.470076352608256
  dy_mm: -7.75015022730469
  yaw_deg: 6.237913370101555
  fitness: 2.900304509049031
  from_initial:
    dx_mm: -30.17048985394697
    dy_mm: -8.085318110486549
    yaw_deg: 6.379402805676475
  swing_mm: 8.221855554582312
- kind: translation
  direction_deg: 189.519
  chromosome:
  - 7d6aa7be2b8c080399fcad3f3e3bd1
  dx_mm: -30.951827326860155
  dy_mm: -5.190182137760072
  yaw_deg: 4.787316124372998
  fitness: 2.9569011026267944
  from_initial:
    dx_mm: -31.592416873809455
    dy_mm: -5.362532569979337
    yaw_deg: 4.563735360813243
  swing_mm: 9.058124600970316
- kind: translation
  direction_deg: 186.65
  chromosome:
  - 7d6ba7be3c8c070199fcae3f3d3be0
  dx_mm: -31.577552560692645
  dy_mm: -3.681740815166581
  yaw_deg: 4.225438074428707
  fitness: 2.417507879393419
  from_initial:
    dx_mm: -31.701314604698467
    dy_mm: -3.3275023507141537
    yaw_deg: 4.350180411291874
  swing_mm: 6.935797381909766
- kind: translation
  direction_deg: 183.119
  chromosome:
  - 94db9df0ab9503f129f66e8777b1e1
  dx_mm: -30.15996885536964
  dy_mm: -1.6436197807265378
  yaw_deg: 3.843080107748329
  fitness: 2.2657136060854848
  from_initial:
    dx_mm: -29.646169774563248
    dy_mm: -1.9780570838690559
    yaw_deg: 3.756972647847044
  swing_mm: 8.226309070600786
- kind: translation
  direction_deg: 179.013
  chromosome:
  - 2cdd14784e1e099188fc0ef60f557c
  dx_mm: -30.25804175970044
  dy_mm: 0.5213600287552141
  yaw_deg: -1.7116920743147253
  fitness: 2.639266257274909
  from_initial:
    dx_mm: -30.091374471330347
    dy_mm: 0.4044638187573091
    yaw_deg: -1.6900736907881224
  swing_mm: 9.71547657323292
- kind: translation
  direction_deg: 173.456
  chromosome:
  - 7c3364884e3c099268fd0fb50f557d
  dx_mm: -30.169021463170303
  dy_mm: 3.4608863575701125
  yaw_deg: -4.634857156477191
  fitness: 3.9142098225883615
  from_initial:
    dx_mm: -29.788965951422632
    dy_mm: 2.5393848478993544
    yaw_deg: -4.4848967660261385
  swing_mm: 5.264512512174564
- kind: translation
  direction_deg: 169.525
  chromosome:
  - 9833baa637a9191713e9f8ed564b4c
  dx_mm: -31.035305931064713
  dy_mm: 5.737853163952784
  yaw_deg: -3.1663491760109537
  fitness: 2.8301289521166226
  from_initial:
    dx_mm: -32.00708833606767
    dy_mm: 6.292974914386125
    yaw_deg: -2.5588223875287364
  swing_mm: 9.64153930392506
- kind: translation
  direction_deg: 166.385
  chromosome:
  - 9833baa647a9191703e8f8ed564b6c
  dx_mm: -30.744015194457738
  dy_mm: 7.446371351409449
  yaw_deg: -2.4466712467854674
  fitness: 2.8476130766935026
  from_initial:
    dx_mm: -31.429382159939205
    dy_mm: 7.6613736720450465
    yaw_deg: -2.529022769292891
  swing_mm: 6.960210658467208
- kind: translation
  direction_deg: 162.64
  chromosome:
  - 9933b9a637a9191703e9f86e564b5d
  dx_mm: -30.643096083813663
  dy_mm: 9.579612043454722
  yaw_deg: -4.077742977598122
  fitness: 2.30752916018704
  from_initial:
    dx_mm: -30.768195585147126
    dy_mm: 9.615372076650626
    yaw_deg: -3.929578717577935
  swing_mm: 5.288632745598903
- kind: translation
  direction_deg: 159.254
  chromosome:
  - 7c2353777a3d2b9a4dfe1fe70f448d
  dx_mm: -30.50272243598154
  dy_mm: 11.554225108165914
  yaw_deg: -6.651600099788822
  fitness: 3.0997431761937544
  from_initial:
    dx_mm: -24.624597822589994
    dy_mm: 11.199029022324943
    yaw_deg: -6.2566985246650155
  swing_mm: 2.4402135618939873
- kind: translation
  direction_deg: 155.768
  chromosome:
  - fa698fc727fb5f8c3b515662095c67
  dx_mm: -30.025483187602124
  dy_mm: 13.514155454237557
  yaw_deg: 0.22370787811062734
  fitness: 8.52345027870443
  from_initial:
    dx_mm: -30.36229226761373
    dy_mm: 14.871709506632698
    yaw_deg: -0.018050457862882847
  swing_mm: 55.29211529583372
- kind: translation
  direction_deg: 151.203
  chromosome:
  - dc7830cb28146c124d8315aa1b0a8e
  dx_mm: -30.877691840625587
  dy_mm: 16.97297459349157
  yaw_deg: -0.3828737014311387
  fitness: 14.162294851214728
  from_initial:
    dx_mm: -30.749729377087636
    dy_mm: 17.541173706973236
    yaw_deg: -0.7452970261310735
  swing_mm: 58.99498043992951
- kind: translation
  direction_deg: 143.844
  chromosome:
  - fa698fc727fb1f8c3a735642091c67
  dx_mm: -30.031142504584835
  dy_mm: 21.944202173641173
  yaw_deg: -1.2264674643315243
  fitness: 6.057404823411975
  from_initial:
    dx_mm: -29.51072167081873
    dy_mm: 22.022735545443552
    yaw_deg: -1.3342272380806552
  swing_mm: 48.76645705708141
- kind: translation
  direction_deg: 144.987
  chromosome:
  - a7389330099d1f0c2bdce38f642a91
  dx_mm: -31.819865069186474
  dy_mm: 22.291209079420263
  yaw_deg: -2.17076917881312
  fitness: 8.595012988218663
  from_initial:
    dx_mm: -32.17616276549353
    dy_mm: 22.18723400583272
    yaw_deg: -2.190121093558418
  swing_mm: 23.34549382460183
- kind: translation
  direction_deg: 137.145
  chromosome:
  - 50386488427633eb42fe4241336480
  dx_mm: -30.369577322469535
  dy_mm: 28.17691082961872
  yaw_deg: -6.379922212645865
  fitness: 36.112852848302566
  from_initial:
    dx_mm: -30.33377892524332
    dy_mm: 27.595968959323354
    yaw_deg: -6.33745397865136
  swing_mm: 35.97394785148159
- kind: translation
  direction_deg: 135.842
  chromosome:
  - 06c1d26053f70619d5ef2a6c1d5dfe
  - d50fc0731abc0677d384b99af78b70
  dx_mm: -31.463814126074073
  dy_mm: 30.552453312974773
  yaw_deg: 6.86452988914165
  fitness: 52.91056147516906
  from_initial:
    dx_mm: -32.10087043459553
    dy_mm: 30.523168778356272
    yaw_deg: 6.7226865079159
  swing_mm: 50.84840909229587
- kind: translation
  direction_deg: 234.28
  chromosome:
  - fe50b04c3fbe4b2e5cd75c2d3a87be
  - 3112304c3fbe4b2e5cd75c2d3a85be
  - 33124172f4905038f48802b633ab42
  dx_mm: -28.15462148383233
  dy_mm: -39.15248409902547
  yaw_deg: -17.378133966597552
  fitness: 22.048140915788338
  from_initial:
    dx_mm: -31.795411744950584
    dy_mm: -39.18305344319662
    yaw_deg: -17.270778684134765
  swing_mm: 19.09659037912929
- kind: translation
  direction_deg: 231.783
  chromosome:
  - cf7d32abaac12062ce0cf1b6bbee65
  dx_mm: -28.99382648525475
  dy_mm: -36.82245228416748
  yaw_deg: 5.460088938999483
  fitness: 70.54689051042561
  from_initial:
    dx_mm: -29.640000682266695
    dy_mm: -34.965307608966285
    yaw_deg: 5.661686974596319
  swing_mm: 75.24207160559759
- kind: translation
  direction_deg: 227.744
  chromosome:
  - fe50b04c3fbe4b2e5cd75c2d3a88be
  - 3112304c3fbe4b2a5cd75c2d3a85be
  - 33124172f490503cf48802b6b3ab42
  dx_mm: -29.930882020489996
  dy_mm: -32.94413972862085
  yaw_deg: -19.731608001023105
  fitness: 13.17405501691918
  from_initial:
    dx_mm: -29.90549908340109
    dy_mm: -34.81416517399039
    yaw_deg: -19.825468844256246
  swing_mm: 10.952909588195135
- kind: translation
  direction_deg: 225.359
  chromosome:
  - 03476d9bc56e231c70e073d4cff662
  dx_mm: -29.022269024858247
  dy_mm: -29.388026910883298
  yaw_deg: -8.396484707724246
  fitness: 15.624120498235449
  from_initial:
    dx_mm: -10.603595771215206
    dy_mm: -9.920933706976074
    yaw_deg: 2.207535648481922
  swing_mm: 10.497802256651465
- kind: translation
  direction_deg: 221.709
  chromosome:
  - 2591d37856671089115614aaff6ad0
  dx_mm: -29.671953386989973
  dy_mm: -26.444667585940657
  yaw_deg: -4.83847710104105
  fitness: 9.900342975153986
  from_initial:
    dx_mm: -28.73998502485722
    dy_mm: -26.638538246904396
    yaw_deg: -4.602374138850281
  swing_mm: 13.983764887128059
- kind: translation
  direction_deg: 221.731
  chromosome:
  - 2591d37856671079115614aaff6ad0
  dx_mm: -28.999397701110812
  dy_mm: -25.866033440316464
  yaw_deg: -5.117820852632246
  fitness: 11.275579408753241
  from_initial:
    dx_mm: -29.606067964328343
    dy_mm: -25.868444512257078
    yaw_deg: -5.1531707070384725
  swing_mm: 14.53157707386407
- kind: translation
  direction_deg: 218.778
  chromosome:
  - 081c67fa698fc717fb1e8c2a735642
  dx_mm: -28.005304802842822
  dy_mm: -22.499376944547773
  yaw_deg: -0.10760268023781179
  fitness: 6.90288891377921
  from_initial:
    dx_mm: -28.64707192408994
    dy_mm: -22.770883769848368
    yaw_deg: -0.13354814977991922
  swing_mm: 47.72804887765121
- kind: translation
  direction_deg: 217.646
  chromosome:
  - 091c67fa698fd726f11f8c4a735641
  dx_mm: -28.06058330114841
  dy_mm: -21.64510852221229
  yaw_deg: -1.3520425807258432
  fitness: 4.511322590948887
  from_initial:
    dx_mm: -28.628597616839333
    dy_mm: -22.33380336095741
    yaw_deg: -1.2149082225927024
  swing_mm: 53.352259494106804
- kind: translation
  direction_deg: 212.828
  chromosome:
  - 58c76d9bd56e231c70e0f3d4bff662
  dx_mm: -28.83899333138605
  dy_mm: -18.60547427323327
  yaw_deg: 2.8717528136017156
  fitness: 8.347122333678872
  from_initial:
    dx_mm: -28.789728519979377
    dy_mm: -19.383470973088134
    yaw_deg: 2.5135674520134756
  swing_mm: 25.407005650424
- kind: translation
  direction_deg: 210.3
  chromosome:
  - 15b57df7d7888cf91de0715f3ad43a
  dx_mm: -29.067554462285262
  dy_mm: -16.98562414887052
  yaw_deg: 0.3127049760238394
  fitness: 11.937144556300197
  from_initial:
    dx_mm: -30.126747172028814
    dy_mm: -17.190807764623813
    yaw_deg: 0.25237068469110435
  swing_mm: 49.34636435795096
- kind: translation
  direction_deg: 206.677
  chromosome:
  - 83dcacf0bb7201d019d565b18885b2
  dx_mm: -28.795988285059714
  dy_mm: -14.46851538181561
  yaw_deg: 8.159484552308161
  fitness: 4.012316806611073
  from_initial:
    dx_mm: -29.519279459798042
    dy_mm: -15.115543159519438
    yaw_deg: 8.22654937083324
  swing_mm: 3.03758260639968
- kind: translation
  direction_deg: 203.729
  chromosome:
  - 83dcacf0bb8200d019e565b28885b2
  dx_mm: -28.833425651133087
  dy_mm: -12.674232591441877
  yaw_deg: 7.957815023358634
  fitness: 4.373500167877974
  from_initial:
    dx_mm: -27.665509232364005
    dy_mm: -12.69070576735297
    yaw_deg: 7.650708484378899
  swing_mm: 4.10967472197277
- kind: translation
  direction_deg: 202.1
  chromosome:
  - 83dcbcf0bb8200d119e564b17885b2
  dx_mm: -28.22559996113965
  dy_mm: -11.461313587347355
  yaw_deg: 8.952884081015624
  fitness: 3.2468063330925716
  from_initial:
    dx_mm: -27.841081126650337
    dy_mm: -11.901388471614018
    yaw_deg: 8.976785442908149
  swing_mm: 4.584793606033993
- kind: translation
  direction_deg: 197.225
  chromosome:
  - 7d6f97bf1b8c08009afcad2e2c3bd0
  dx_mm: -28.681866824348994
  dy_mm: -8.892486347932437
  yaw_deg: 6.0698061945988915
  fitness: 4.003507660276802
  from_initial:
    dx_mm: -28.660891508710048
    dy_mm: -8.970041736023832
    yaw_deg: 6.182380344797147
  swing_mm: 11.007851250072173
- kind: translation
  direction_deg: 193.371
  chromosome:
  - 7c5fa7be2b8c181099fcae3f2c3bd1
  dx_mm: -29.645296687155955
  dy_mm: -7.046884395032897
  yaw_deg: 5.021871263274439
  fitness: 2.759157627468754
  from_initial:
    dx_mm: -29.975514080956163
    dy_mm: -7.156519680839002
    yaw_deg: 5.208973115275689
  swing_mm: 8.326922154735257
- kind: translation
  direction_deg: 189.338
  chromosome:
  - 7d6ba8be3c8c080199fcae3f3d3be0
  dx_mm: -29.13550537364663
  dy_mm: -4.790762532453739
  yaw_deg: 4.75718926076598
  fitness: 3.1477058881194795
  from_initial:
    dx_mm: -29.580205201669052
    dy_mm: -5.049305667562011
    yaw_deg: 4.770616026260233
  swing_mm: 8.452553256621679
- kind: translation
  direction_deg: 185.944
  chromosome:
  - 83cc9bf0a98102f049f66d9767b1c3
  dx_mm: -28.92933330159125
  dy_mm: -3.0119409773845005
  yaw_deg: 4.622786352826161
  fitness: 3.0747339870371957
  from_initial:
    dx_mm: -28.606023426953143
    dy_mm: -3.4954200651576195
    yaw_deg: 4.725565448342648
  swing_mm: 7.175108823299169
- kind: translation
  direction_deg: 183.3
  chromosome:
  - 95db9df0bb8513f129f56e8777b1e1
  dx_mm: -29.028965770506503
  dy_mm: -1.673643356278498
  yaw_deg: 3.9446000517082482
  fitness: 3.7118028542024195
  from_initial:
    dx_mm: -28.064353300323567
    dy_mm: -2.231126834571782
    yaw_deg: 3.9423536178968774
  swing_mm: 8.912736121538744
- kind: translation
  direction_deg: 177.168
  chromosome:
  - 95db9df0ab8503f129f66e8777b1e1
  dx_mm: -29.704226835399353
  dy_mm: 1.469270428545661
  yaw_deg: 3.082036330404531
  fitness: 3.084164071057377
  from_initial:
    dx_mm: -29.594275247721093
    dy_mm: 1.1934160937432834
    yaw_deg: 2.9982219032443185
  swing_mm: 8.580639349705326
- kind: translation
  direction_deg: 176.037
  chromosome:
  - 95dc9df0ab8503f129f66e8677b1e1
  dx_mm: -29.67953106632948
  dy_mm: 2.056391454540593
  yaw_deg: 3.40296913012096
  fitness: 3.654891456652887
  from_initial:
    dx_mm: -29.342571099888623
    dy_mm: 1.770554388868769
    yaw_deg: 3.334364866867514
  swing_mm: 9.756311953362546
- kind: translation
  direction_deg: 170.346
  chromosome:
  - 7c3462784e1e099178fe1ce60f546b
  dx_mm: -28.420875245573914
  dy_mm: 4.834836906740218
  yaw_deg: -4.450119970575604
  fitness: 3.1142232026864045
  from_initial:
    dx_mm: -27.768137230392053
    dy_mm: 5.144208507487356
    yaw_deg: -4.453359212594186
  swing_mm: 2.772056871971661
- kind: translation
  direction_deg: 165.948
  chromosome:
  - 7c3462784e1d099278fe1ee60f546b
  dx_mm: -29.19287324475905
  dy_mm: 7.306525929344924
  yaw_deg: -5.455039756384924
  fitness: 3.3096382631726358
  from_initial:
    dx_mm: -28.378120593029575
    dy_mm: 7.35202472404676
    yaw_deg: -5.585741200658473
  swing_mm: 3.0866207246232626
- kind: translation
  direction_deg: 164.692
  chromosome:
  - 9833baa647a9191714e8f8ed564b6c
  dx_mm: -29.62218294741665
  dy_mm: 8.10790579757154
  yaw_deg: -2.6380599016799597
  fitness: 2.326578410907298
  from_initial:
    dx_mm: -30.284581710118097
    dy_mm: 8.323812277021384
    yaw_deg: -2.6642032035593957
  swing_mm: 7.454265198586158
- kind: translation
  direction_deg: 158.158
  chromosome:
  - 7c1353777a3d2b9a4dfe1fe70f448d
  dx_mm: -29.34853290430013
  dy_mm: 11.763799230903873
  yaw_deg: -5.995254716869934
  fitness: 2.9250539133230022
  from_initial:
    dx_mm: -24.961551643171713
    dy_mm: 11.625845952238523
    yaw_deg: -6.126497925274127
  swing_mm: 2.877997277179228
- kind: translation
  direction_deg: 154.815
  chromosome:
  - 6c2354777a3d2b9a4dfe1fe70f448d
  dx_mm: -28.170381076708267
  dy_mm: 13.24689444893991
  yaw_deg: -6.964540532640582
  fitness: 7.6270478618321915
  from_initial:
    dx_mm: -29.871743237733476
    dy_mm: 14.179501152506885
    yaw_deg: -7.7377418024324545
  swing_mm: 5.552903796339535
- kind: translation
  direction_deg: 153.789
  chromosome:
  - a4c7b374c30ab71b0d785a43467f2c
  - 4ab9f590bb306b99a6b4dac3ed8907
  dx_mm: -29.606301464314274
  dy_mm: 14.575023418514371
  yaw_deg: 3.116017245547029
  fitness: 8.659347760758727
  from_initial:
    dx_mm: -28.855481703483616
    dy_mm: 13.66030621119412
    yaw_deg: 3.1270921409114294
  swing_mm: 8.792156588705176
- kind: translation
  direction_deg: 150.086
  chromosome:
  - ea4a82c52bc51f8ea07306e2082877
  dx_mm: -29.876850870654977
  dy_mm: 17.189801483489305
  yaw_deg: -0.21293087389323156
  fitness: 12.80781315355632
  from_initial:
    dx_mm: -30.121879066030875
    dy_mm: 17.18687360321884
    yaw_deg: -0.25167767214030007
  swing_mm: 49.34623427231529
- kind: translation
  direction_deg: 146.154
  chromosome:
  - fa698fd726f11f8c3a735642091c67
  dx_mm: -29.14826463094441
  dy_mm: 19.547004254506557
  yaw_deg: -1.230207155232585
  fitness: 5.20106759384286
  from_initial:
    dx_mm: -28.850555119339933
    dy_mm: 19.598566586526797
    yaw_deg: -1.3485034912252414
  swing_mm: 53.15147486683704
- kind: translation
  direction_deg: 144.044
  chromosome:
  - da6e2c00952f89eb45ef74ee87a998
  dx_mm: -29.594466171355673
  dy_mm: 21.467114972144408
  yaw_deg: 5.09916801342461
  fitness: 8.955802739377319
  from_initial:
    dx_mm: -29.262656903981455
    dy_mm: 22.140324049859334
    yaw_deg: 5.480236790491935
  swing_mm: 17.011049233579755
- kind: translation
  direction_deg: 139.195
  chromosome:
  - f4e2bfdd211d93e1e234fc6b1394a3
  dx_mm: -28.621525372716803
  dy_mm: 24.70982616564534
  yaw_deg: 0.6584461722297889
  fitness: 7.818175578354734
  from_initial:
    dx_mm: -28.349074768580103
    dy_mm: 24.183307221233395
    yaw_deg: 0.6542636883008324
  swing_mm: 42.20938466009766
- kind: translation
  direction_deg: 137.646
  chromosome:
  - da6e2c00952fa9eb55ef76ee87a998
  dx_mm: -29.510314850407465
  dy_mm: 26.902881908449004
  yaw_deg: 4.975321281970366
  fitness: 10.312696925953968
  from_initial:
    dx_mm: -28.739972538241297
    dy_mm: 26.63867309535557
    yaw_deg: 4.602324272885223
  swing_mm: 13.68656040570838
- kind: translation
  direction_deg: 134.938
  chromosome:
  - 9e7b87a48d3345ad5066f19981d116
  - 980db45106a03b8faad1fde13a389c
  dx_mm: -29.96606004853216
  dy_mm: 30.03069228797196
  yaw_deg: -1.6297061171376563
  fitness: 13.02614327214226
  from_initial:
    dx_mm: -30.19983072473959
    dy_mm: 29.79110260249581
    yaw_deg: -1.6349413671399533
  swing_mm: 30.904284966117103
- kind: translation
  direction_deg: 131.569
  chromosome:
  - 1126f64b407f946949ee7793355613
  dx_mm: -29.416802838097254
  dy_mm: 33.16903633792212
  yaw_deg: -7.382666157705749
  fitness: 48.84924947145364
  from_initial:
    dx_mm: -17.17806033959629
    dy_mm: 14.164174386972984
    yaw_deg: -4.068539508794967
  swing_mm: 47.86445165430644
- kind: translation
  direction_deg: 130.41
  chromosome:
  - 497efac84f4b2b42ea3e82ab148573
  - 5c984c3cdeda3842ea9083a340e66f
  dx_mm: -29.7053679154788
  dy_mm: 34.89107326443323
  yaw_deg: -7.129542583372341
  fitness: 21.05740187064384
  from_initial:
    dx_mm: -29.895034844525913
    dy_mm: 35.84961733719238
    yaw_deg: -7.612878665140191
  swing_mm: 26.374353761151035
- kind: translation
  direction_deg: 127.612
  chromosome:
  - dca0ff8598ca2cc2a5d4d528744cd1
  - bae43fc598e83ce15638a579755dc0
  dx_mm: -28.08872032787214
  dy_mm: 36.45808010126101
  yaw_deg: -4.678959704272504
  fitness: 8.689205733693367
  from_initial:
    dx_mm: -29.34369486668581
    dy_mm: 36.9383057285012
    yaw_deg: -4.812661228382356
  swing_mm: 8.321551846424747
- kind: translation
  direction_deg: 125.326
  chromosome:
  - 01af4fc5784128a3d2b4d1a3b3c041
  - ceedcfc57a4128a3d2b4d1a3b3c041
  - ccedbecc54bd77fd49afc70b8d0b6f
  dx_mm: -28.03281394374622
  dy_mm: 39.55475378994839
  yaw_deg: 18.015553261248456
  fitness: 21.538567757916873
  from_initial:
    dx_mm: -31.797094457187377
    dy_mm: 39.18251807074015
    yaw_deg: 17.2708855832722
  swing_mm: 18.80043139981796
- kind: translation
  direction_deg: 234.57
  chromosome:
  - fe50b04c3fbe4b2e5cd75c2d3a87ba
  - 3254b04c3fbe4b2e5cc75c2d1a87bf
  - 33124172e4905038e48802b633aa42
  dx_mm: -27.799774639871206
  dy_mm: -39.0748463239525
  yaw_deg: -15.332766501779473
  fitness: 22.068837397419596
  from_initial:
    dx_mm: -27.69897268022735
    dy_mm: -38.9904278279469
    yaw_deg: -15.46951802387293
  swing_mm: 19.718334272310354
- kind: translation
  direction_deg: 233.578
  chromosome:
  - 235f008bb32e2b2ad7d34d5a7a6735
  - 451bc08aa23fc75a96c31ea93a6717
  dx_mm: -27.70805222931769
  dy_mm: -37.55154341629664
  yaw_deg: 5.5119053922971855
  fitness: 10.38535180779112
  from_initial:
    dx_mm: -36.0197904351026
    dy_mm: -40.18156523825953
    yaw_deg: 3.2019703415190706
  swing_mm: 8.377877329949362
- kind: translation
  direction_deg: 230.927
  chromosome:
  - 185bf608375e603dbd4d40b03facbf
  - 38bc7e1e525c161a1f862c41f4fccf
  dx_mm: -26.90621977580951
  dy_mm: -33.140362265256044
  yaw_deg: -0.06182383894643939
  fitness: 43.39582673594719
  from_initial:
    dx_mm: -26.937652405345563
    dy_mm: -33.08491684317462
    yaw_deg: -0.11665118489134346
  swing_mm: 41.86823807229251
- kind: translation
  direction_deg: 228.258
  chromosome:
  - 33db32bea7eee838e0c3965d5eab51
  - f27b3e97b0fd5f8027101080ce9fbd
  dx_mm: -27.803876498989876
  dy_mm: -31.16014621135108
  yaw_deg: -4.800888170796178
  fitness: 30.65630786100059
  from_initial:
    dx_mm: -27.01287140173526
    dy_mm: -31.06684989145524
    yaw_deg: -4.522745519978603
  swing_mm: 53.95480433711108
- kind: translation
  direction_deg: 227.666
  chromosome:
  - 7d57b49a931e3c7ef4d17e65395def
  - 7555b49a9b1eac0af4d07ef4395def
  dx_mm: -26.388317597277947
  dy_mm: -28.965673919444555
  yaw_deg: -3.992542546644498
  fitness: 11.24607192936237
  from_initial:
    dx_mm: -26.886185622888362
    dy_mm: -29.387788607935725
    yaw_deg: -3.8674837761891863
  swing_mm: 14.325388080818435
- kind: translation
  direction_deg: 225.019
  chromosome:
  - 051fbc8aa3193a1bd6c30e823a7fbe
  - 141e9e8aa21f9f0b86c30ccf1a777d
  dx_mm: -26.15249263794957
  dy_mm: -26.169909641433158
  yaw_deg: 4.797081613931608
  fitness: 8.47983641760394
  from_initial:
    dx_mm: -25.8770312626982
    dy_mm: -26.296224725525615
    yaw_deg: 4.896500323557273
  swing_mm: 27.47508782551264
- kind: translation
  direction_deg: 224.314
  chromosome:
  - 2591d37856671079115614aafe6ad0
  dx_mm: -26.032035906229474
  dy_mm: -25.416047407260454
  yaw_deg: -4.239200889878802
  fitness: 9.007783549831654
  from_initial:
    dx_mm: -25.249408773999583
    dy_mm: -24.929817529361486
    yaw_deg: -4.174431682567699
  swing_mm: 14.908629917137846
- kind: translation
  direction_deg: 220.598
  chromosome:
  - 0b1d40ec6b5ccb03946c1e1d22dee2
  dx_mm: -27.78114685966822
  dy_mm: -23.809399644958443
  yaw_deg: -0.539760176057246
  fitness: 7.755603215102068
  from_initial:
    dx_mm: -28.349074901042684
    dy_mm: -24.183307112285313
    yaw_deg: -0.6542637372733308
  swing_mm: 42.692568289072966
- kind: translation
  direction_deg: 218.275
  chromosome:
  - 091c67fa698fd726f11f8c3a735642
  dx_mm: -26.57278262039983
  dy_mm: -20.96745787208169
  yaw_deg: -1.3888366483925485
  fitness: 4.819421846842693
  from_initial:
    dx_mm: -27.554656163664017
    dy_mm: -21.382218250443543
    yaw_deg: -1.3485034995535
  swing_mm: 53.80708057630174
- kind: translation
  direction_deg: 216.082
  chromosome:
  - 091c67fa598fd726f11f8c3a735642
  dx_mm: -26.757170163642
  dy_mm: -19.49847939817909
  yaw_deg: -1.3624077885620665
  fitness: 4.3184019452498275
  from_initial:
    dx_mm: -27.617368948501298
    dy_mm: -19.944020463869396
    yaw_deg: -1.3334563896929028
  swing_mm: 53.8107832397993
- kind: translation
  direction_deg: 211.272
  chromosome:
  - 73dbbcf0ab7100e028d275b27884c3
  dx_mm: -27.657651860373882
  dy_mm: -16.797409402463728
  yaw_deg: 8.086620252350306
  fitness: 3.4174747648221158
  from_initial:
    dx_mm: -27.987976676377222
    dy_mm: -16.92649931810186
    yaw_deg: 8.063795498112876
  swing_mm: 2.807181194923328
- kind: translation
  direction_deg: 207.482
  chromosome:
  - 83dcacf0bb7101d019d565b18885b2
  dx_mm: -26.974046387020078
  dy_mm: -14.030768609082038
  yaw_deg: 7.892748447989457
  fitness: 4.329332804581855
  from_initial:
    dx_mm: -29.2676815472835
    dy_mm: -14.817735983524651
    yaw_deg: 8.08300002991277
  swing_mm: 3.052423617502881
- kind: translation
  direction_deg: 205.18
  chromosome:
  - 83ecacf0bb7201d018d465b28885a2
  dx_mm: -27.432315807874485
  dy_mm: -12.896975667710802
  yaw_deg: 7.215095254923948
  fitness: 3.0769221864309215
  from_initial:
    dx_mm: -27.417009939698488
    dy_mm: -13.102269203113549
    yaw_deg: 7.084813429356532
  swing_mm: 5.077865886621794
- kind: translation
  direction_deg: 201.988
  chromosome:
  - 83dcbcf0bb8210d119e564b17885b2
  dx_mm: -26.24811693699761
  dy_mm: -10.598641444328386
  yaw_deg: 8.456429441928858
  fitness: 3.373887445460047
  from_initial:
    dx_mm: -25.873482910667104
    dy_mm: -11.007589871959633
    yaw_deg: 8.477280167843887
  swing_mm: 4.584872797733043
- kind: translation
  direction_deg: 197.331
  chromosome:
  - 83cb9df0ab8401e119f56d8687a1e1
  dx_mm: -27.822444853666987
  dy_mm: -8.682185731269113
  yaw_deg: 5.773170655444497
  fitness: 3.247758028041536
  from_initial:
    dx_mm: -28.3335641853252
    dy_mm: -8.891782061976919
    yaw_deg: 5.449275842859501
  swing_mm: 2.9025558390531896
- kind: translation
  direction_deg: 194.167
  chromosome:
  - 83cb9df0ab8401e119f66e8787b1e2
  dx_mm: -26.08541758655543
  dy_mm: -6.584710597770955
  yaw_deg: 5.548697614978665
  fitness: 3.061863872384047
  from_initial:
    dx_mm: -26.209689754994486
    dy_mm: -6.648026642818218
    yaw_deg: 5.2132386021282775
  swing_mm: 2.749562448145454
- kind: translation
  direction_deg: 188.713
  chromosome:
  - 83db7cf0aaa503e149f66e8677b1e5
  dx_mm: -26.586563449068652
  dy_mm: -4.074509512121347
  yaw_deg: 4.515499014048691
  fitness: 3.2328126532533634
  from_initial:
    dx_mm: -26.562236011278053
    dy_mm: -4.339724765754333
    yaw_deg: 4.543965363768555
  swing_mm: 4.121664345300303
- kind: translation
  direction_deg: 188.197
  chromosome:
  - 7d6aa8be3c8c080199fcae3f3d3be0
  dx_mm: -27.739987119066924
  dy_mm: -3.996055297748568
  yaw_deg: 3.997881563989003
  fitness: 2.4351640312079086
  from_initial:
    dx_mm: -28.412796238321217
    dy_mm: -5.163051596587087
    yaw_deg: 4.003418489513802
  swing_mm: 9.516856947011695
- kind: translation
  direction_deg: 183.585
  chromosome:
  - 95db9df0cb8513f129f56e8777b1f1
  dx_mm: -27.452979431713544
  dy_mm: -1.7197917249509889
  yaw_deg: 4.510569050729234
  fitness: 2.5720492254262446
  from_initial:
    dx_mm: -26.504597116179074
    dy_mm: -2.9754776914254615
    yaw_deg: 4.684379891133011
  swing_mm: 9.954365141332515
- kind: translation
  direction_deg: 176.564
  chromosome:
  - 7c3364884e4c09926afd0eb50f567d
  dx_mm: -26.92718925072562
  dy_mm: 1.6166817002066123
  yaw_deg: -3.324473657168293
  fitness: 3.1930137505752443
  from_initial:
    dx_mm: -26.747284165513438
    dy_mm: 1.5301886822523298
    yaw_deg: -3.341685447855098
  swing_mm: 5.5086943532352075
- kind: translation
  direction_deg: 172.166
  chromosome:
  - 7c3364884e3c099269fd0fc50f567d
  dx_mm: -27.54382133259052
  dy_mm: 3.7895902518437197
  yaw_deg: -4.00631189976224
  fitness: 3.1031480936982705
  from_initial:
    dx_mm: -27.383643843974657
    dy_mm: 3.687956382616058
    yaw_deg: -3.982864613463122
  swing_mm: 5.5865132868494625
- kind: translation
  direction_deg: 169.278
  chromosome:
  - 7c3462784f1e099178fe0ce60f546b
  dx_mm: -26.53352737897528
  dy_mm: 5.024105990478567
  yaw_deg: -4.575261403383344
  fitness: 2.222809783862756
  from_initial:
    dx_mm: -26.419541790519975
    dy_mm: 5.070673731857819
    yaw_deg: -4.514313282431785
  swing_mm: 2.7935715741505134
- kind: translation
  direction_deg: 166.863
  chromosome:
  - 7c3462784e1d099178fe1ee60f556b
  dx_mm: -27.466410448532848
  dy_mm: 6.410502675539163
  yaw_deg: -4.741973515427507
  fitness: 2.974509783046302
  from_initial:
    dx_mm: -27.322086028998957
    dy_mm: 6.387803506567242
    yaw_deg: -4.841561215452767
  swing_mm: 2.5208337341106555
- kind: translation
  direction_deg: 160.773
  chromosome:
  - a833b9a637a9191703d9f86e564b5c
  dx_mm: -27.366714367947914
  dy_mm: 9.544479297172593
  yaw_deg: -3.4547408796389263
  fitness: 2.5486668392844596
  from_initial:
    dx_mm: -27.053043400371894
    dy_mm: 9.814983648493321
    yaw_deg: -3.4718571639292035
  swing_mm: 5.730813192424171
- kind: translation
  direction_deg: 156.872
  chromosome:
  - 7b245377694c0a9c0eee3ed70f446e
  dx_mm: -27.298100633888804
  dy_mm: 11.659502342953722
  yaw_deg: -6.549175078158257
  fitness: 2.8320893627556676
  from_initial:
    dx_mm: -26.945052485189777
    dy_mm: 11.952895654844918
    yaw_deg: -6.807031217494363
  swing_mm: 2.3775954065339744
- kind: translation
  direction_deg: 154.021
  chromosome:
  - 7b245386694c0a9c0eee3ee70f445e
  dx_mm: -27.05787595838997
  dy_mm: 13.184744016254527
  yaw_deg: -6.787931694764556
  fitness: 2.997380867798846
  from_initial:
    dx_mm: -27.122607121093772
    dy_mm: 13.899928815510009
    yaw_deg: -7.111019271250383
  swing_mm: 2.5039526250810664
- kind: translation
  direction_deg: 147.438
  chromosome:
  - a73892b0099d1f0c2bdce38f642a93
  dx_mm: -26.071986707765276
  dy_mm: 16.649092182360942
  yaw_deg: -3.740777333582772
  fitness: 10.794844704433608
  from_initial:
    dx_mm: -22.69768339105934
    dy_mm: 15.480273723549853
    yaw_deg: -3.0858557558239554
  swing_mm: 23.40681239863216
- kind: translation
  direction_deg: 143.939
  chromosome:
  - ff46bf8c5613c95fea1515690d32b0
  - 8f5251c79d174aee2e34aba60bc40f
  dx_mm: -26.919005911484298
  dy_mm: 19.601630273925103
  yaw_deg: -1.9263698873780024
  fitness: 14.340799037601741
  from_initial:
    dx_mm: -26.70800602496517
    dy_mm: 19.639922887494674
    yaw_deg: -1.9591379993908913
  swing_mm: 51.61906456994965
- kind: translation
  direction_deg: 141.956
  chromosome:
  - f6e3988ca9bde073c528d90e059670
  dx_mm: -27.22999742858233
  dy_mm: 21.308482790706222
  yaw_deg: 1.3809199320936563
  fitness: 4.609167488748852
  from_initial:
    dx_mm: -27.554656191900182
    dy_mm: 21.382218283119485
    yaw_deg: 1.3485035025394942
  swing_mm: 53.15147502291366
- kind: translation
  direction_deg: 139.702
  chromosome:
  - b7389410099d1f4c2bdce38e642a91
  dx_mm: -27.940380322147302
  dy_mm: 23.693422023280483
  yaw_deg: 1.2815843266540465
  fitness: 8.71865469480765
  from_initial:
    dx_mm: -28.220604545893266
    dy_mm: 23.46450417318452
    yaw_deg: 1.021782015768905
  swing_mm: 21.90331156470574
- kind: translation
  direction_deg: 138.066
  chromosome:
  - f6e3988ca9bde083c528c90e059670
  dx_mm: -27.177967002180573
  dy_mm: 24.414125278132445
  yaw_deg: 0.49421484334484966
  fitness: 8.684666545631764
  from_initial:
    dx_mm: -26.970705426668683
    dy_mm: 24.799447723353964
    yaw_deg: 0.41717863738079153
  swing_mm: 52.00929439961469
- kind: translation
  direction_deg: 135.079
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161e588823cf33060f479755de0
  dx_mm: -26.215555697592023
  dy_mm: 26.143367760386262
  yaw_deg: -4.504143449777343
  fitness: 8.416604381612565
  from_initial:
    dx_mm: -25.877030501728214
    dy_mm: 26.296224188107118
    yaw_deg: -4.896500428597023
  swing_mm: 27.438604722244456
- kind: translation
  direction_deg: 131.863
  chromosome:
  - 82a84bc6a2102e819ac3810b656ce1
  - 8aaa4bc6a2102f810b53f50b6564e1
  dx_mm: -26.09652358867138
  dy_mm: 29.122647757905398
  yaw_deg: 4.209562429434584
  fitness: 12.324890031538231
  from_initial:
    dx_mm: -26.88618560346025
    dy_mm: 29.38778860636395
    yaw_deg: 3.8674837720274526
  swing_mm: 14.325388046491211
- kind: translation
  direction_deg: 130.509
  chromosome:
  - ea698dc7a7db5f8e39735385092b73
  dx_mm: -27.80078681195323
  dy_mm: 32.53991494953353
  yaw_deg: 0.3808610038212151
  fitness: 39.10460029233503
  from_initial:
    dx_mm: -29.593021737104223
    dy_mm: 34.43835954269116
    yaw_deg: 0.08033041247112604
  swing_mm: 66.86107815186608
- kind: translation
  direction_deg: 234.892
  chromosome:
  - b68105eb7a8cc17d54d5bd1537b0b4
  - a363b3bf19906f7c54c7bd15c32125
  dx_mm: -25.1796864173699
  dy_mm: -35.8159927630866
  yaw_deg: 9.27013328871565
  fitness: 15.93124866308155
  from_initial:
    dx_mm: -24.465612169833065
    dy_mm: -35.96634533478711
    yaw_deg: 10.236203018625378
  swing_mm: 25.21588737228037
- kind: translation
  direction_deg: 233.439
  chromosome:
  - fe50b04c7fbe4b2e5cd75c2d7a87ba
  - 3254b04e3fae4b2e5cc75c2d1a87bf
  - 33124172e4905038e48802b623aa42
  dx_mm: -24.933755980670796
  dy_mm: -33.62173002255318
  yaw_deg: -15.029261235901455
  fitness: 28.61110628168158
  from_initial:
    dx_mm: -26.286723481171524
    dy_mm: -34.97946666014178
    yaw_deg: -15.335260017620408
  swing_mm: 26.318145054261397
- kind: translation
  direction_deg: 229.617
  chromosome:
  - 33db32bea7eee838e0c3965d5eab51
  - f26b3e97b0fd5f8027001080ce9fbd
  dx_mm: -25.741979489086194
  dy_mm: -30.264900697666384
  yaw_deg: -4.54429230718099
  fitness: 30.702358587110822
  from_initial:
    dx_mm: -28.570189614026724
    dy_mm: -34.1489142047626
    yaw_deg: -5.055329782432333
  swing_mm: 52.867866871176275
- kind: translation
  direction_deg: 229.283
  chromosome:
  - 185af608775e603dbd4d40b03facbf
  - 38bc7e1e5a5c169a1f862c41f4fccf
  dx_mm: -24.4055485137492
  dy_mm: -28.357406723945623
  yaw_deg: -0.6883839801317461
  fitness: 36.94574166312475
  from_initial:
    dx_mm: -24.588397083697178
    dy_mm: -27.715732412950853
    yaw_deg: -0.7555797700375352
  swing_mm: 35.50340297355752
- kind: translation
  direction_deg: 227.537
  chromosome:
  - 68fe3f3a62374599fa56e17c9368ad
  - 0d1509dac7ee8f87065d1202c209be
  dx_mm: -24.828234995183866
  dy_mm: -27.1300197672909
  yaw_deg: 2.7472170625687315
  fitness: 18.34766407031069
  from_initial:
    dx_mm: -25.02727584013413
    dy_mm: -26.75716814210157
    yaw_deg: 3.122543812801204
  swing_mm: 40.49528817129203
- kind: translation
  direction_deg: 223.268
  chromosome:
  - 091c57fa698fd726f11e8c4a735641
  dx_mm: -25.542876475302663
  dy_mm: -24.04378044054248
  yaw_deg: -0.7893655036004485
  fitness: 10.905807133041536
  from_initial:
    dx_mm: -26.359886926915227
    dy_mm: -24.234981468123248
    yaw_deg: -0.8018918516127863
  swing_mm: 52.54056070327707
- kind: translation
  direction_deg: 224.238
  chromosome:
  - 0b5d40ec6b5ccb03946c1e1d22dee6
  dx_mm: -24.62704330250166
  dy_mm: -23.980736914946498
  yaw_deg: -1.1919657262611612
  fitness: 9.963641087085287
  from_initial:
    dx_mm: -25.68345978656153
    dy_mm: -24.576610015227914
    yaw_deg: -1.296144621660659
  swing_mm: 43.485797661051436
- kind: translation
  direction_deg: 218.986
  chromosome:
  - 091c66fa698fd726f11f8c3a735642
  dx_mm: -25.88360937360045
  dy_mm: -20.949626098005453
  yaw_deg: -1.6040927846808644
  fitness: 5.438890283366065
  from_initial:
    dx_mm: -26.740734224720704
    dy_mm: -21.435746031453068
    yaw_deg: -1.5819565443507817
  swing_mm: 54.30211133780687
- kind: translation
  direction_deg: 215.888
  chromosome:
  - 0f518c8b2465874a3e2d8a3fff1fd5
  dx_mm: -25.585932457958243
  dy_mm: -18.51285262315652
  yaw_deg: -7.107263560758719
  fitness: 8.344410731536595
  from_initial:
    dx_mm: -23.076753329681075
    dy_mm: -14.579892150899333
    yaw_deg: -6.2924270740329025
  swing_mm: 5.015209665160858
- kind: translation
  direction_deg: 214.29
  chromosome:
  - 73dbbcf0ab8100e028d285b27884c3
  dx_mm: -24.979659953116794
  dy_mm: -17.033541520349786
  yaw_deg: 7.3063439739098275
  fitness: 2.9813165103591603
  from_initial:
    dx_mm: -25.6099202296007
    dy_mm: -17.18425117327984
    yaw_deg: 7.31208511681719
  swing_mm: 3.2271495734011424
- kind: translation
  direction_deg: 213.473
  chromosome:
  - 73dabcf0ab7100e018d275b28885c3
  dx_mm: -24.025347792233024
  dy_mm: -15.885917665628806
  yaw_deg: 6.875403095058031
  fitness: 3.1422626973975296
  from_initial:
    dx_mm: -23.945770703484246
    dy_mm: -15.66658045076354
    yaw_deg: 6.855156593027858
  swing_mm: 2.362169972412798
- kind: translation
  direction_deg: 206.161
  chromosome:
  - 83dcacf0bb8201e018d465b18885b2
  dx_mm: -24.478281966129448
  dy_mm: -12.023974681933145
  yaw_deg: 6.806476983682954
  fitness: 3.839257889146323
  from_initial:
    dx_mm: -24.870497703668224
    dy_mm: -12.443528420527239
    yaw_deg: 6.760755714895029
  swing_mm: 2.990737765596271
- kind: translation
  direction_deg: 202.844
  chromosome:
  - 83ecacf0bb7201e018d465b28875c2
  dx_mm: -24.998263015389874
  dy_mm: -10.530858503852008
  yaw_deg: 6.872836055217865
  fitness: 2.8816852163612117
  from_initial:
    dx_mm: -24.386165884023498
    dy_mm: -10.594264396720378
    yaw_deg: 6.851423621596749
  swing_mm: 4.161735058285761
- kind: translation
  direction_deg: 199.277
  chromosome:
  - 7d6f97bf1b8c080099fcad2e2c3bd1
  dx_mm: -25.6725526498887
  dy_mm: -8.978839532051047
  yaw_deg: 7.463797298141165
  fitness: 3.8938305028038496
  from_initial:
    dx_mm: -25.880060389920956
    dy_mm: -8.970296525826907
    yaw_deg: 7.471215595408901
  swing_mm: 11.007207775790464
- kind: translation
  direction_deg: 194.175
  chromosome:
  - 83cb9df0ab8401f119f66e8787b1e1
  dx_mm: -25.07117172437313
  dy_mm: -6.332382679618309
  yaw_deg: 5.328975386576824
  fitness: 2.9604259425340027
  from_initial:
    dx_mm: -24.946563274684433
    dy_mm: -6.464112542101968
    yaw_deg: 4.95906501563817
  swing_mm: 2.8677249942553225
- kind: translation
  direction_deg: 190.869
  chromosome:
  - 83cb9df0aa8402e129f46f8787b1e2
  dx_mm: -25.984493913345077
  dy_mm: -4.989444786320463
  yaw_deg: 4.438613162023829
  fitness: 2.4243349396321694
  from_initial:
    dx_mm: -26.42068020405978
    dy_mm: -5.303698386398094
    yaw_deg: 4.343129346381192
  swing_mm: 2.0629011397335386
- kind: translation
  direction_deg: 187.69
  chromosome:
  - 83cb7cf0aaa503e149f66e8687b1e5
  dx_mm: -24.98673501228941
  dy_mm: -3.373856610452437
  yaw_deg: 3.108101007286182
  fitness: 2.3049865820532918
  from_initial:
    dx_mm: -25.342242715844282
    dy_mm: -3.3140277068413866
    yaw_deg: 2.699199164988361
  swing_mm: 2.617311619711896
- kind: translation
  direction_deg: 182.279
  chromosome:
  - 93cc9bf0a98102f04af66d9767b1c3
  dx_mm: -25.793867052497177
  dy_mm: -1.0265847584692112
  yaw_deg: 1.8569236875248587
  fitness: 1.7454301800579863
  from_initial:
    dx_mm: -25.911045733811715
    dy_mm: -1.0174493440450343
    yaw_deg: 1.8172261966034784
  swing_mm: 8.901411642484263
- kind: translation
  direction_deg: 175.922
  chromosome:
  - 7c3364884e3c08926afd0eb50f567d
  dx_mm: -25.401184449898725
  dy_mm: 1.811182198772921
  yaw_deg: -3.787863240418675
  fitness: 4.228439091201077
  from_initial:
    dx_mm: -23.81798376702926
    dy_mm: 1.347884217898198
    yaw_deg: -3.6056947164742406
  swing_mm: 5.304180451778687
- kind: translation
  direction_deg: 171.062
  chromosome:
  - 7c3486783e1d099178fc1ed70f553e
  dx_mm: -24.22938787512667
  dy_mm: 3.8104918319182692
  yaw_deg: -3.133715433949013
  fitness: 2.844028754691731
  from_initial:
    dx_mm: -24.027250651117125
    dy_mm: 3.945414214025558
    yaw_deg: -3.34732694260299
  swing_mm: 5.5826102444455215
- kind: translation
  direction_deg: 167.937
  chromosome:
  - 7c3462784e1d099078fe1ee60f557b
  dx_mm: -25.74552178212587
  dy_mm: 5.501847358738363
  yaw_deg: -4.50283661481404
  fitness: 2.7653189593824146
  from_initial:
    dx_mm: -25.116994748530896
    dy_mm: 5.291736626691657
    yaw_deg: -4.549286795697287
  swing_mm: 2.4089660087466287
- kind: translation
  direction_deg: 166.416
  chromosome:
  - 9833baa637a9192713d8e8ef564c4c
  dx_mm: -25.969654098629015
  dy_mm: 6.275208655366082
  yaw_deg: -3.1244322904923614
  fitness: 2.5857545551889807
  from_initial:
    dx_mm: -26.355265357289788
    dy_mm: 6.509046409211425
    yaw_deg: -3.1038415827822994
  swing_mm: 5.849928616559474
- kind: translation
  direction_deg: 158.006
  chromosome:
  - 7c235377793d2c9a4dfe1fe50f44dd
  dx_mm: -24.18085204296294
  dy_mm: 9.766528531396707
  yaw_deg: -5.80212740155771
  fitness: 2.25103779603928
  from_initial:
    dx_mm: -24.18232904247177
    dy_mm: 9.640520953020298
    yaw_deg: -6.210167139454477
  swing_mm: 2.161428340130732
- kind: translation
  direction_deg: 156.693
  chromosome:
  - 7c2353777a3d2c994dfe1fe50f44dd
  dx_mm: -24.459999956135928
  dy_mm: 10.537878913961983
  yaw_deg: -5.638159474331845
  fitness: 2.5319930792173326
  from_initial:
    dx_mm: -24.402907844191624
    dy_mm: 10.666393143277679
    yaw_deg: -5.970902418254476
  swing_mm: 2.264773485162729
- kind: translation
  direction_deg: 152.945
  chromosome:
  - 7b245376694c0b8c1eee3ee70f446e
  dx_mm: -25.82189358288812
  dy_mm: 13.18827901301175
  yaw_deg: -7.127889832320005
  fitness: 3.0115838151193843
  from_initial:
    dx_mm: -25.17356840684004
    dy_mm: 13.631324910141753
    yaw_deg: -7.404094864642169
  swing_mm: 2.3058016856493553
- kind: translation
  direction_deg: 148.584
  chromosome:
  - 7b245376694c0b9c1eee3ee70f446e
  dx_mm: -24.114230118970696
  dy_mm: 14.728420578614767
  yaw_deg: -7.282522290096889
  fitness: 3.8953683090463147
  from_initial:
    dx_mm: -23.994927746350804
    dy_mm: 15.122389663589887
    yaw_deg: -7.6003655407939466
  swing_mm: 3.1783226879067503
- kind: translation
  direction_deg: 147.906
  chromosome:
  - a73892b0099d1f0c2bdce38f643a93
  dx_mm: -25.72805146733939
  dy_mm: 16.135708224978018
  yaw_deg: -3.34559795543478
  fitness: 8.113774971602787
  from_initial:
    dx_mm: -25.08639438602403
    dy_mm: 15.887088623685992
    yaw_deg: -3.4092145503769906
  swing_mm: 21.757703250855727
- kind: translation
  direction_deg: 142.741
  chromosome:
  - da6e2c00952fa9eb55ef77d2b4d1a3
  - b3c241cced4fc5784128a3d2b4d9a3
  - 8d9838d365c17885c173db9bf0bb72
  dx_mm: -25.07431397134111
  dy_mm: 19.07321593600855
  yaw_deg: 10.162891564137816
  fitness: 37.818639711941515
  from_initial:
    dx_mm: -25.096515612934496
    dy_mm: 23.166865319776804
    yaw_deg: 9.088092238180346
  swing_mm: 33.95431842604488
- kind: translation
  direction_deg: 139.707
  chromosome:
  - f6e2998ca9bde073c528d90e059670
  dx_mm: -24.842686483462188
  dy_mm: 21.062955802012656
  yaw_deg: 1.7628811144988255
  fitness: 6.009192347961955
  from_initial:
    dx_mm: -25.120537308482593
    dy_mm: 21.061319507266067
    yaw_deg: 1.7524305394273048
  swing_mm: 53.783583385294435
- kind: translation
  direction_deg: 130.966
  chromosome:
  - 853f22857acc6869c5a029fea5d5f6
  - e5b4767cca74a2c96234f1c97386cc
  dx_mm: -24.035934600408513
  dy_mm: 27.683436898236273
  yaw_deg: -3.1140194657445512
  fitness: 17.23930283577426
  from_initial:
    dx_mm: -25.005502089090474
    dy_mm: 27.48799115245692
    yaw_deg: -3.3622731335325335
  swing_mm: 36.264472506473105
- kind: translation
  direction_deg: 132.288
  chromosome:
  - fa47bcd89d2c9cd4522ad62708379c
  dx_mm: -25.828311547324553
  dy_mm: 28.396603474049925
  yaw_deg: -0.5570475037566154
  fitness: 38.61983499719426
  from_initial:
    dx_mm: -26.439141531319994
    dy_mm: 25.447650505381272
    yaw_deg: -0.38215405786856244
  swing_mm: 80.08974765786162
- kind: translation
  direction_deg: 126.43
  chromosome:
  - c578412c83d2b4d1a3b3c24101ab4f
  - cc54bd77fd49afc71b8d9b6fcce4be
  dx_mm: -25.43218391172764
  dy_mm: 34.457482644065664
  yaw_deg: 0.04797073743401464
  fitness: 20.603818975235967
  from_initial:
    dx_mm: -25.729361317216664
    dy_mm: 34.49811349079491
    yaw_deg: -0.03055614198818289
  swing_mm: 24.584132598369504
- kind: translation
  direction_deg: 239.517
  chromosome:
  - 3a87befe54b04c3dbe4b2e5cd75c2d
  - 3a87be331241726490512e5cd75c2d
  - 3397be3312417664905438c48802b6
  - 33ab423312417264905038e4c802b6
  dx_mm: -22.609902845818795
  dy_mm: -38.40934417401297
  yaw_deg: -5.368548864859967
  fitness: 23.170025318964274
  from_initial:
    dx_mm: -23.355695148519768
    dy_mm: -38.20419786064618
    yaw_deg: -5.61084932077233
  swing_mm: 34.098301835895676
- kind: translation
  direction_deg: 238.702
  chromosome:
  - 3a87befe54b04c3dbe4b2e5cd75c2d
  - 3a87be331241726490512e5cd75c2d
  - 3397be3312417663905438c48802b6
  - 33ab423312417264905038e4c802b6
  dx_mm: -22.321914237534486
  dy_mm: -36.71581888510552
  yaw_deg: -5.551667525619253
  fitness: 22.284377904104442
  from_initial:
    dx_mm: -23.062314734316644
    dy_mm: -36.507856440625304
    yaw_deg: -5.795150648565434
  swing_mm: 35.307036500780036
- kind: translation
  direction_deg: 231.671
  chromosome:
  - 5a1d5caaa7152a19d6c35e823af63f
  - 5a1d578aa715a75fb9c14ec432efbf
  dx_mm: -22.85770540484327
  dy_mm: -28.91244732828541
  yaw_deg: 7.113432926036129
  fitness: 5.315147733393584
  from_initial:
    dx_mm: -23.511404807796115
    dy_mm: -30.080075705943703
    yaw_deg: 6.955135215539984
  swing_mm: 4.4903692247056215
- kind: translation
  direction_deg: 223.73
  chromosome:
  - 7d6ba7be3c8c07019677cd058bb762
  dx_mm: -23.162736526653724
  dy_mm: -22.157816716750347
  yaw_deg: 6.334547636392395
  fitness: 11.204165194764002
  from_initial:
    dx_mm: -25.33401406210808
    dy_mm: -22.38183572606407
    yaw_deg: 6.9307112589868325
  swing_mm: 10.523217508135755
- kind: translation
  direction_deg: 221.122
  chromosome:
  - 191c63fa698fd726751f8c3a735242
  dx_mm: -23.087220230463878
  dy_mm: -20.155615559428995
  yaw_deg: -2.9467569719749545
  fitness: 8.983222622478763
  from_initial:
    dx_mm: -24.05199040451007
    dy_mm: -20.447560398213028
    yaw_deg: -2.932294049538078
  swing_mm: 48.39310519987541
- kind: translation
  direction_deg: 220.279
  chromosome:
  - 0f547d8c2454877a3e3b8a3fff1fd7
  dx_mm: -22.929021185884746
  dy_mm: -19.431041222511364
  yaw_deg: -6.613690656053681
  fitness: 2.4072240366295157
  from_initial:
    dx_mm: -22.461064098066974
    dy_mm: -18.66958107386
    yaw_deg: -6.86473645198296
  swing_mm: 3.8197359742162384
- kind: translation
  direction_deg: 215.385
  chromosome:
  - 73dbbcf09a7100e018d275b27884c3
  dx_mm: -23.754412924892275
  dy_mm: -16.871847408871417
  yaw_deg: 6.8375019903843075
  fitness: 2.832131311595168
  from_initial:
    dx_mm: -22.71776716148757
    dy_mm: -16.74497881970719
    yaw_deg: 6.720520397192685
  swing_mm: 2.2365412152380535
- kind: translation
  direction_deg: 212.533
  chromosome:
  - 73dbbcf0ab7101e029d275b27884d3
  dx_mm: -23.559985705340154
  dy_mm: -15.028213670647535
  yaw_deg: 7.166330989084855
  fitness: 2.7757428028196807
  from_initial:
    dx_mm: -23.767487658698833
    dy_mm: -15.077233591277801
    yaw_deg: 7.052587831711288
  swing_mm: 2.6035724579881365
- kind: translation
  direction_deg: 208.748
  chromosome:
  - 82ecacf0bb7201d018d465b28885a2
  dx_mm: -23.216272229819488
  dy_mm: -12.735877310470794
  yaw_deg: 6.477414253588844
  fitness: 3.157804542223258
  from_initial:
    dx_mm: -23.125908555043154
    dy_mm: -13.009245027631067
    yaw_deg: 6.308935934366402
  swing_mm: 2.609325284021252
- kind: translation
  direction_deg: 206.65
  chromosome:
  - 83dcacf0bb7202d019d565b18884c2
  dx_mm: -23.62131814491662
  dy_mm: -11.85454564317104
  yaw_deg: 7.41132850035268
  fitness: 3.086553810278426
  from_initial:
    dx_mm: -23.76577157082352
    dy_mm: -12.139108378306288
    yaw_deg: 7.256103090391683
  swing_mm: 2.2873663683852947
- kind: translation
  direction_deg: 202.863
  chromosome:
  - 6d6f98be2b5c650397fd9d4c2c88c9
  dx_mm: -22.26071601879519
  dy_mm: -9.386365131201694
  yaw_deg: 0.7810055687990378
  fitness: 2.789339959634996
  from_initial:
    dx_mm: -22.100690325520805
    dy_mm: -9.019386975546082
    yaw_deg: 0.8128684692326532
  swing_mm: 6.81621494774553
- kind: translation
  direction_deg: 198.258
  chromosome:
  - 6d6f98be2b5c550397fc9d4d2d89c9
  dx_mm: -23.164975953857386
  dy_mm: -7.6422184399212085
  yaw_deg: 0.648906972089951
  fitness: 2.9242688058614372
  from_initial:
    dx_mm: -22.85847700183751
    dy_mm: -8.068494592139869
    yaw_deg: 0.7340299072938089
  swing_mm: 7.784707643721581
- kind: translation
  direction_deg: 191.63
  chromosome:
  - 7d6ba7ce3c8d080199fcae3f3c3be0
  dx_mm: -22.05096842060553
  dy_mm: -4.5383907045492125
  yaw_deg: 4.030501948626728
  fitness: 3.4053851814059994
  from_initial:
    dx_mm: -22.055351043124205
    dy_mm: -4.19166477585699
    yaw_deg: 3.743764707475101
  swing_mm: 8.436952701952757
- kind: translation
  direction_deg: 189.975
  chromosome:
  - 83cb9df0a98402e129f46f8787b1e2
  dx_mm: -22.153223734890666
  dy_mm: -3.8964438449110554
  yaw_deg: 3.478476385703101
  fitness: 2.7146628425182686
  from_initial:
    dx_mm: -22.17147135334709
    dy_mm: -3.9755761841101185
    yaw_deg: 3.1433312360589007
  swing_mm: 2.592430614828072
- kind: translation
  direction_deg: 183.668
  chromosome:
  - 95db9df0bb8523f129f56e8777b1e1
  dx_mm: -23.880310620361932
  dy_mm: -1.5309435588138123
  yaw_deg: 3.109316277181316
  fitness: 3.7497417046825046
  from_initial:
    dx_mm: -22.920555493528223
    dy_mm: -2.116822244339963
    yaw_deg: 3.084276835438226
  swing_mm: 8.91300332686039
- kind: translation
  direction_deg: 177.529
  chromosome:
  - 93cc9bf0a98202f14af66d9777b1c3
  dx_mm: -22.048212126158717
  dy_mm: 0.9514712234251048
  yaw_deg: 1.3630336315143898
  fitness: 3.199224416412833
  from_initial:
    dx_mm: -21.845265355109657
    dy_mm: 2.0503833916553007
    yaw_deg: 1.2906274854525412
  swing_mm: 8.385527952191119
- kind: translation
  direction_deg: 170.009
  chromosome:
  - 7c3486784e1d099178fc1ed70f557c
  dx_mm: -22.388001639585088
  dy_mm: 3.9438137640805895
  yaw_deg: -2.4871572083230458
  fitness: 2.943355281272738
  from_initial:
    dx_mm: -22.068515524278354
    dy_mm: 4.034765954959295
    yaw_deg: -2.629242791766994
  swing_mm: 2.4700860871063033
- kind: translation
  direction_deg: 168.39
  chromosome:
  - 7c3462784e1d099178fe1ee60f646b
  dx_mm: -23.948379193398146
  dy_mm: 4.9201699486784936
  yaw_deg: -3.8758567499542265
  fitness: 3.3584766024051342
  from_initial:
    dx_mm: -23.675490043068134
    dy_mm: 4.748521006465144
    yaw_deg: -3.8991518635584135
  swing_mm: 2.949855260096392
- kind: translation
  direction_deg: 161.683
  chromosome:
  - 7c3462784e1d099179fe1ee60f537b
  dx_mm: -23.860708936330916
  dy_mm: 7.899050547684345
  yaw_deg: -5.4599393625057555
  fitness: 2.9557250736312026
  from_initial:
    dx_mm: -24.412501235623637
    dy_mm: 7.999724771192592
    yaw_deg: -5.547966451674807
  swing_mm: 3.410167393407387
- kind: translation
  direction_deg: 157.314
  chromosome:
  - 7b246387694c0a9c0edf3de70e447e
  dx_mm: -22.16440972155602
  dy_mm: 9.265175576603738
  yaw_deg: -6.062309166789339
  fitness: 2.4405016595508586
  from_initial:
    dx_mm: -22.148087455366475
    dy_mm: 9.963613984443887
    yaw_deg: -6.326477781394834
  swing_mm: 4.886124775545338
- kind: translation
  direction_deg: 155.472
  chromosome:
  - 7b246377694c0a9b0eee3de70e447e
  dx_mm: -22.25012179702759
  dy_mm: 10.152982350902285
  yaw_deg: -6.180051091863133
  fitness: 3.2485067885392467
  from_initial:
    dx_mm: -21.95841638113453
    dy_mm: 10.797605470478297
    yaw_deg: -6.481809920759616
  swing_mm: 3.027926392556424
- kind: translation
  direction_deg: 150.415
  chromosome:
  - f0ab8a01e018d165c2789cc063dc9b
  dx_mm: -22.23575098391111
  dy_mm: 12.623985296143337
  yaw_deg: 6.856430898993576
  fitness: 3.1451061738282498
  from_initial:
    dx_mm: -21.934537723283437
    dy_mm: 12.666482999963419
    yaw_deg: 6.749048269912176
  swing_mm: 3.4981267410747967
- kind: translation
  direction_deg: 146.149
  chromosome:
  - f0ab8901e028d165c2789cc063db9b
  dx_mm: -23.401991045358947
  dy_mm: 15.69660176179761
  yaw_deg: 7.635992534472104
  fitness: 2.502242621164546
  from_initial:
    dx_mm: -20.620087392636524
    dy_mm: 12.596624040806713
    yaw_deg: 6.486990461558799
  swing_mm: 2.9886973415983467
- kind: translation
  direction_deg: 142.736
  chromosome:
  - e52062795594e24510ff708d946140
  dx_mm: -22.881030717628306
  dy_mm: 17.40807651252493
  yaw_deg: -6.895218785161258
  fitness: 6.021927169881401
  from_initial:
    dx_mm: -23.07132638217441
    dy_mm: 16.98742829369566
    yaw_deg: -6.751607316977071
  swing_mm: 5.679081361382766
- kind: translation
  direction_deg: 139.693
  chromosome:
  - f0ab7200f028d374c0688dc173dc94
  dx_mm: -22.864217948351357
  dy_mm: 19.395285554779242
  yaw_deg: 6.541882767001258
  fitness: 3.3817851761945033
  from_initial:
    dx_mm: -23.005599266288293
    dy_mm: 19.650953077211074
    yaw_deg: 6.4372333745352615
  swing_mm: 2.9128939955519813
- kind: translation
  direction_deg: 137.398
  chromosome:
  - f0ab7200f028d374c0688dc173dc9c
  dx_mm: -23.07866633701739
  dy_mm: 21.223597719023616
  yaw_deg: 7.324375719132581
  fitness: 2.95438791642435
  from_initial:
    dx_mm: -23.120011717073556
    dy_mm: 21.649735974105056
    yaw_deg: 7.261255693850887
  swing_mm: 3.1051456840556826
- kind: translation
  direction_deg: 135.339
  chromosome:
  - c568412c83d2b4d1a3b3c24101ab4d
  - ccd4bc77fd49afc71b8d9b6fcce4be
  dx_mm: -23.224591035996333
  dy_mm: 22.951664658681636
  yaw_deg: 0.13103674735207446
  fitness: 16.9959707088801
  from_initial:
    dx_mm: -22.491054910758834
    dy_mm: 22.65474481952239
    yaw_deg: 0.313481526661218
  swing_mm: 25.934828007053955
- kind: translation
  direction_deg: 132.122
  chromosome:
  - 3b0070c09e210b9cf14c87cba1fad4
  - 3b8070d607a316eacc63dc44a1fad4
  - 89bce9d3079214cace63dc00655662
  dx_mm: -22.312879641134444
  dy_mm: 24.675337409031968
  yaw_deg: -1.6236999118761521
  fitness: 14.533116059581406
  from_initial:
    dx_mm: -19.308647220654475
    dy_mm: 20.75971067814202
    yaw_deg: -2.6951956044546064
  swing_mm: 12.337472214224656
- kind: translation
  direction_deg: 130.378
  chromosome:
  - f0ba7201e018f465828885c393dcac
  dx_mm: -22.23572916307491
  dy_mm: 26.147203345122463
  yaw_deg: 6.890146766588558
  fitness: 6.404692335712899
  from_initial:
    dx_mm: -22.82631600559881
    dy_mm: 24.961735753139052
    yaw_deg: 7.098984186371213
  swing_mm: 5.961629619419432
- kind: translation
  direction_deg: 128.328
  chromosome:
  - bd35e486dacaa419532e1ef702e23d
  dx_mm: -22.75962867004207
  dy_mm: 28.78929875260021
  yaw_deg: -0.051766264715582544
  fitness: 6.37439698156208
  from_initial:
    dx_mm: -22.141031896388995
    dy_mm: 28.306774714217685
    yaw_deg: 0.2605792635578262
  swing_mm: 30.008654869709922
- kind: translation
  direction_deg: 126.691
  chromosome:
  - a5e2b3c509c03ca17dd5e6295558ea
  - a5e2a8cd10403eb13b58a0567558ea
  dx_mm: -22.39537227569936
  dy_mm: 30.0558491662939
  yaw_deg: -6.383759690835779
  fitness: 5.853666967062513
  from_initial:
    dx_mm: -22.549887609339297
    dy_mm: 31.232791165798123
    yaw_deg: -6.697289487131521
  swing_mm: 4.531694009265177
- kind: translation
  direction_deg: 124.336
  chromosome:
  - 497e7ac84f4b2a52ea3e82ab148573
  - 5c9c4c3cdeca4842ea9083ab40e66f
  dx_mm: -22.870324576630978
  dy_mm: 33.48121150096438
  yaw_deg: -9.734186074040029
  fitness: 14.636725732087362
  from_initial:
    dx_mm: -20.626466543783007
    dy_mm: 37.478260586516015
    yaw_deg: -11.378342210114152
  swing_mm: 22.904753815502655
- kind: translation
  direction_deg: 123.597
  chromosome:
  - 497efac84f4b2a42ea3e82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -23.47907075703504
  dy_mm: 35.34235356410842
  yaw_deg: -9.722573209383738
  fitness: 17.477094820142664
  from_initial:
    dx_mm: -24.744746752938838
    dy_mm: 36.90108031742957
    yaw_deg: -10.236842063815638
  swing_mm: 25.745154168714368
- kind: translation
  direction_deg: 121.808
  chromosome:
  - c5784128a3d2b4d1a3b3c24101ab4f
  - c5784128a3d2aed1a38d9b6fccedbe
  - cc684177fd49abc73b899b6fccedbe
  - cc54bd37fd49afc71b8d9b6fccedbe
  dx_mm: -23.84407744245782
  dy_mm: 38.44500236903042
  yaw_deg: 5.664226393919842
  fitness: 23.335573638204963
  from_initial:
    dx_mm: -23.35570300223858
    dy_mm: 38.20420730205351
    yaw_deg: 5.610842254587031
  swing_mm: 33.028347675701966
- kind: translation
  direction_deg: 239.723
  chromosome:
  - b7810deb7a8cc17d54d5bd1537b0b4
  - a363b3bf19906f7c54c7bd15c32125
  dx_mm: -21.89602076511278
  dy_mm: -37.50510499873941
  yaw_deg: 9.589388155132518
  fitness: 21.07777832375308
  from_initial:
    dx_mm: -21.708142518412668
    dy_mm: -38.269694897303765
    yaw_deg: 9.1212801949615
  swing_mm: 24.57014318998431
- kind: translation
  direction_deg: 234.094
  chromosome:
  - 5a1d4caaa7152a19d6c35e823af63f
  - 5a1d578aa715a75fa9c14ec432efbf
  dx_mm: -21.754837871806096
  dy_mm: -30.04675481978129
  yaw_deg: 6.8149293743641195
  fitness: 6.773967256540719
  from_initial:
    dx_mm: -22.549887622383203
    dy_mm: -31.232791195697583
    yaw_deg: 6.697289492516327
  swing_mm: 4.9361380644599375
- kind: translation
  direction_deg: 233.337
  chromosome:
  - 0f448d7c2453777a4c0b9a1dff1fe7
  dx_mm: -20.733196027689722
  dy_mm: -27.852935185479865
  yaw_deg: -6.810297099308858
  fitness: 5.04394560426515
  from_initial:
    dx_mm: -21.154136825978057
    dy_mm: -27.271433507593944
    yaw_deg: -7.01374745926887
  swing_mm: 4.6198075547484265
- kind: translation
  direction_deg: 229.263
  chromosome:
  - 0f448d7c2453757a4b0c9a1cff1fe6
  dx_mm: -21.64544355059857
  dy_mm: -25.132588820559636
  yaw_deg: -7.869051477964323
  fitness: 3.752955102685605
  from_initial:
    dx_mm: -21.91024499171397
    dy_mm: -24.638245956050916
    yaw_deg: -7.970702738868331
  swing_mm: 3.3721898435808795
- kind: translation
  direction_deg: 226.522
  chromosome:
  - 0f447d7c2453757a4b0c9a1cff1fe6
  dx_mm: -21.364102093301184
  dy_mm: -22.530604085113243
  yaw_deg: -7.7083921143485465
  fitness: 3.2622656176084
  from_initial:
    dx_mm: -21.680776063849777
    dy_mm: -21.905792048294867
    yaw_deg: -7.8649247537959655
  swing_mm: 2.6809986585087073
- kind: translation
  direction_deg: 224.702
  chromosome:
  - 0f447d7c2453757a4b1c9a1cff1fe6
  dx_mm: -21.043728969385413
  dy_mm: -20.826033555002056
  yaw_deg: -7.714108426955519
  fitness: 3.195688740127271
  from_initial:
    dx_mm: -21.183201079487397
    dy_mm: -20.024021753915804
    yaw_deg: -7.809280701231822
  swing_mm: 2.755346991113242
- kind: translation
  direction_deg: 220.67
  chromosome:
  - 0f518d8c2324876a3e1d8a3ffe1fd5
  dx_mm: -21.06616120126106
  dy_mm: -18.100817454641493
  yaw_deg: -6.55963031422222
  fitness: 3.9922657641343937
  from_initial:
    dx_mm: -21.012075536953542
    dy_mm: -17.786186265449352
    yaw_deg: -6.778663199288158
  swing_mm: 3.2127063527977677
- kind: translation
  direction_deg: 219.599
  chromosome:
  - 1f518c8b2465874a3e2d8a3ffe1fc5
  dx_mm: -20.772828333266755
  dy_mm: -17.184185045970416
  yaw_deg: -5.83518221619111
  fitness: 2.3671185224243056
  from_initial:
    dx_mm: -21.075170284695446
    dy_mm: -17.45468422110882
    yaw_deg: -5.952708072262997
  swing_mm: 5.086588683631485
- kind: translation
  direction_deg: 216.209
  chromosome:
  - 73dabbf0aa7100e018d275b28885c3
  dx_mm: -20.56294258209161
  dy_mm: -15.054791898590583
  yaw_deg: 6.393532549525969
  fitness: 3.686046798394076
  from_initial:
    dx_mm: -20.254955494520537
    dy_mm: -14.798456931614496
    yaw_deg: 6.369942507861978
  swing_mm: 2.879021590963063
- kind: translation
  direction_deg: 211.431
  chromosome:
  - 5e6e98be1b5d6403a9fc9e4d2c79bb
  dx_mm: -20.780061042357314
  dy_mm: -12.699759984425025
  yaw_deg: 0.089737875162157
  fitness: 3.3011318212150287
  from_initial:
    dx_mm: -21.309592621819466
    dy_mm: -12.799681990732653
    yaw_deg: 0.14344856533868133
  swing_mm: 8.158674814451556
- kind: translation
  direction_deg: 208.089
  chromosome:
  - 82dcacf0bb7201e019d565b18885b2
  dx_mm: -21.35441818236356
  dy_mm: -11.3968731029416
  yaw_deg: 5.754276004512436
  fitness: 3.1370224932871977
  from_initial:
    dx_mm: -22.0528860503075
    dy_mm: -11.522375080040232
    yaw_deg: 5.388812493522318
  swing_mm: 3.8624439515948814
- kind: translation
  direction_deg: 202.517
  chromosome:
  - 83cc9df1ab8301e11af66e8787a1e2
  dx_mm: -21.144614783263698
  dy_mm: -8.76562461186726
  yaw_deg: 6.166685074392335
  fitness: 2.904254096954927
  from_initial:
    dx_mm: -21.761122676662705
    dy_mm: -8.841662229728357
    yaw_deg: 5.747839474301272
  swing_mm: 4.057534718945174
- kind: translation
  direction_deg: 197.764
  chromosome:
  - 6d6f98be2b5c650397fc9dcc2c89c9
  dx_mm: -20.16316588883377
  dy_mm: -6.459716162571741
  yaw_deg: 2.951187210190678
  fitness: 2.945157749480781
  from_initial:
    dx_mm: -20.05051687633047
    dy_mm: -6.5190698286185595
    yaw_deg: 2.975941487577854
  swing_mm: 5.968257891978653
- kind: translation
  direction_deg: 191.717
  chromosome:
  - 83db9df0ab7503f129f53e7787b1e7
  dx_mm: -20.63010645772254
  dy_mm: -4.278542984833443
  yaw_deg: 3.6296263857392272
  fitness: 2.396599205530779
  from_initial:
    dx_mm: -19.280979374729373
    dy_mm: -4.4829420982143695
    yaw_deg: 3.4884530315127775
  swing_mm: 2.0524369475677386
- kind: translation
  direction_deg: 186.591
  chromosome:
  - 83db9cf0aa8403f229f46fb787a1e1
  dx_mm: -20.377400694945408
  dy_mm: -2.3544541755355652
  yaw_deg: 3.42416753161199
  fitness: 1.7587084624993046
  from_initial:
    dx_mm: -20.420580378257622
    dy_mm: -2.5163558106420076
    yaw_deg: 3.0627048050477383
  swing_mm: 2.8735704094753283
- kind: translation
  direction_deg: 181.58
  chromosome:
  - 93cc9bf0a98212f14af56d9777b1c3
  dx_mm: -21.80742656318202
  dy_mm: -0.6015207786714193
  yaw_deg: 1.5789823687952622
  fitness: 2.3339845915800375
  from_initial:
    dx_mm: -21.488321326194683
    dy_mm: -1.1108811849403168
    yaw_deg: 1.5305273370191737
  swing_mm: 8.036746296791222
- kind: translation
  direction_deg: 179.839
  chromosome:
  - 93cc9bf0a98202f24af66d9777b1c3
  dx_mm: -21.270164002651818
  dy_mm: 0.05959220214322745
  yaw_deg: 1.0582334597156748
  fitness: 1.4748870381538652
  from_initial:
    dx_mm: -18.873184318171653
    dy_mm: -0.4016535266337
    yaw_deg: 0.6144056386856633
  swing_mm: 8.386603537504653
- kind: translation
  direction_deg: 171.734
  chromosome:
  - 7c2462794f0c0a9168fc0ec60f5588
  dx_mm: -21.462692621815492
  dy_mm: 3.1178815742388197
  yaw_deg: -3.2918201857490605
  fitness: 1.3911930560736443
  from_initial:
    dx_mm: -20.859748132375984
    dy_mm: 3.0323581139202958
    yaw_deg: -3.349486844416533
  swing_mm: 3.1671508622920803
- kind: translation
  direction_deg: 168.445
  chromosome:
  - 7c2562774e1d09907afc1ed60f547b
  dx_mm: -21.447862904396082
  dy_mm: 4.385081286396137
  yaw_deg: -3.0902165071541794
  fitness: 2.602972537886851
  from_initial:
    dx_mm: -21.037756777751508
    dy_mm: 4.65962981009678
    yaw_deg: -3.307654566555823
  swing_mm: 2.8306257044910432
- kind: translation
  direction_deg: 163.206
  chromosome:
  - 7b2467787a5c1a9c2efd1ee70f447e
  dx_mm: -20.896856395531017
  dy_mm: 6.306583923988779
  yaw_deg: -6.7827747829418765
  fitness: 3.267068189391229
  from_initial:
    dx_mm: -20.61519190774616
    dy_mm: 6.931588855837902
    yaw_deg: -7.162977660268954
  swing_mm: 5.050713332631831
- kind: translation
  direction_deg: 156.033
  chromosome:
  - 7b246377694c0a9b0eee3de70e457e
  dx_mm: -21.89632851048266
  dy_mm: 9.733661022589077
  yaw_deg: -6.050610898362306
  fitness: 3.0509671455295684
  from_initial:
    dx_mm: -21.787122857633953
    dy_mm: 10.130328993665437
    yaw_deg: -6.27446563476182
  swing_mm: 2.7361194270801494
- kind: translation
  direction_deg: 153.315
  chromosome:
  - a29157d386460361a19bfc5641e4e3
  dx_mm: -20.809340475664246
  dy_mm: 10.458997045487191
  yaw_deg: -0.7152201094121089
  fitness: 2.913697368012835
  from_initial:
    dx_mm: -21.90514750537583
    dy_mm: 10.482249836437042
    yaw_deg: -0.9894131245093131
  swing_mm: 7.702545618736134
- kind: translation
  direction_deg: 148.637
  chromosome:
  - f0ab9a01e028d165c2789cc163db9b
  dx_mm: -20.738719474037396
  dy_mm: 12.640637673588422
  yaw_deg: 6.687883984837999
  fitness: 2.1413704619171567
  from_initial:
    dx_mm: -21.04186004206695
    dy_mm: 12.645876355541807
    yaw_deg: 6.615711554336003
  swing_mm: 3.2853227665764138
- kind: translation
  direction_deg: 143.631
  chromosome:
  - f0ab8a01e028d165c2789cc273db9b
  dx_mm: -20.79648009340699
  dy_mm: 15.315360219638288
  yaw_deg: 7.698013589769974
  fitness: 2.996413712696845
  from_initial:
    dx_mm: -20.65904262491551
    dy_mm: 15.24714483588612
    yaw_deg: 7.5899854073743525
  swing_mm: 2.537920367395847
- kind: translation
  direction_deg: 140.291
  chromosome:
  - f1ab7200e128d375c0788dc173dc9d
  dx_mm: -21.423060531144184
  dy_mm: 17.79156321911289
  yaw_deg: 6.740436632404011
  fitness: 2.2948600874179403
  from_initial:
    dx_mm: -20.976808899046322
    dy_mm: 17.06565941686869
    yaw_deg: 6.868026506113071
  swing_mm: 1.6891532006025576
- kind: translation
  direction_deg: 137.33
  chromosome:
  - f0ab7200f028d375c0788db173dc9b
  dx_mm: -21.44331812517995
  dy_mm: 19.766481455742667
  yaw_deg: 7.387558584506973
  fitness: 2.8367192323429102
  from_initial:
    dx_mm: -21.101605261441506
    dy_mm: 19.0998594964472
    yaw_deg: 7.382474544067097
  swing_mm: 2.2124411049322235
- kind: translation
  direction_deg: 136.685
  chromosome:
  - f0ab7200e127d375b0788dc173dc9c
  dx_mm: -21.736708797611577
  dy_mm: 20.494736000955605
  yaw_deg: 7.577918688915936
  fitness: 2.5332776323720863
  from_initial:
    dx_mm: -21.443467258907535
    dy_mm: 19.90991712907066
    yaw_deg: 7.676251845996596
  swing_mm: 2.036088724049392
- kind: translation
  direction_deg: 131.739
  chromosome:
  - f0bb7201e008d464b17885c293dbab
  dx_mm: -21.120305811332553
  dy_mm: 23.67237568862759
  yaw_deg: 7.356487142598004
  fitness: 5.00320794500243
  from_initial:
    dx_mm: -21.696143105074675
    dy_mm: 24.338927130226995
    yaw_deg: 7.375207970026573
  swing_mm: 5.273252812912891
- kind: translation
  direction_deg: 126.93
  chromosome:
  - f0bb7200f109f465b17877c183dbab
  dx_mm: -20.26448494063783
  dy_mm: 26.959896095377275
  yaw_deg: 7.155625872692828
  fitness: 5.077500801058337
  from_initial:
    dx_mm: -19.641194984794208
    dy_mm: 23.875776616619916
    yaw_deg: 6.710115600935537
  swing_mm: 3.7609512332328747
- kind: translation
  direction_deg: 123.956
  chromosome:
  - 99570962a54c922ef792565a32212f
  - 12a2d8a4a78228bea6eb65da6a9282
  dx_mm: -20.120877781833343
  dy_mm: 29.880233487577144
  yaw_deg: -3.9345319021199034
  fitness: 20.930097344528097
  from_initial:
    dx_mm: -19.4800913069731
    dy_mm: 29.983905781405962
    yaw_deg: -3.66579266455856
  swing_mm: 23.86892953900412
- kind: translation
  direction_deg: 124.921
  chromosome:
  - a9b4a21607a0f6d8fc59c84667cc45
  dx_mm: -20.97494925023843
  dy_mm: 30.043624160765365
  yaw_deg: 4.33394837753489
  fitness: 2.9709749283407385
  from_initial:
    dx_mm: -21.227996734775594
    dy_mm: 30.345231059550105
    yaw_deg: 4.1045978573761115
  swing_mm: 4.355912673770793
- kind: translation
  direction_deg: 124.166
  chromosome:
  - 82a84bc6a2102e819ac3810b656be1
  - 8aaa4bc6b2102f810b53f54b6564e1
  dx_mm: -21.963277719990348
  dy_mm: 32.35894409731464
  yaw_deg: 4.412600150704854
  fitness: 17.81696846550506
  from_initial:
    dx_mm: -23.565764165060543
    dy_mm: 32.067208635703125
    yaw_deg: 4.279455813259285
  swing_mm: 17.584576314258513
- kind: translation
  direction_deg: 120.826
  chromosome:
  - 497efac84f4b2a42ea3f82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -21.345282319516826
  dy_mm: 35.769567771705105
  yaw_deg: -9.041135231156161
  fitness: 21.340053586812765
  from_initial:
    dx_mm: -21.07059212200598
    dy_mm: 40.02559841573068
    yaw_deg: -10.613072755826034
  swing_mm: 27.53078869314221
- kind: translation
  direction_deg: 120.045
  chromosome:
  - c5784068a3d2b4d1a3b3804100af4f
  - cc54bd77bd49afc7498d0b6fccedbe
  dx_mm: -21.083659436852603
  dy_mm: 36.4520288232091
  yaw_deg: 1.0051098784189991
  fitness: 20.818667842955506
  from_initial:
    dx_mm: -21.307065378522744
    dy_mm: 36.012835998840245
    yaw_deg: 0.759978465353897
  swing_mm: 25.12225512565003
- kind: translation
  direction_deg: 119.134
  chromosome:
  - c5784128b2d2b4d1a3b3c24101ab4f
  - c5784128a3d2aed1a38d9b6fccedbe
  - cc684177fd49abc73b899b6dccedbe
  - cc54bd37fd49afc71b8d9b6fccedbe
  dx_mm: -21.64514554733068
  dy_mm: 38.83377113042731
  yaw_deg: 6.559555316463665
  fitness: 24.651690207483647
  from_initial:
    dx_mm: -23.662130727749393
    dy_mm: 38.684186293867725
    yaw_deg: 6.264107163694423
  swing_mm: 33.78402140659778
- kind: translation
  direction_deg: 241.618
  chromosome:
  - 302b937f89af7fb3345822c0d41e06
  - f0514a107f962a8b84338a3885df0e
  dx_mm: -19.676323772498414
  dy_mm: -36.41772814901765
  yaw_deg: 2.2122717333093096
  fitness: 25.700925036004218
  from_initial:
    dx_mm: -19.667497170890577
    dy_mm: -37.15436069264685
    yaw_deg: 2.2170212863288614
  swing_mm: 28.99249972115783
- kind: translation
  direction_deg: 242.125
  chromosome:
  - 3a87beff50b04c3fbe4b2e5c975c2d
  - 33ab4233124172f4905038f68802b6
  dx_mm: -18.1835716328812
  dy_mm: -34.379479822892975
  yaw_deg: -2.730307471256014
  fitness: 18.67718259594529
  from_initial:
    dx_mm: -18.24855276739643
    dy_mm: -34.0373511437214
    yaw_deg: -2.8998996164688413
  swing_mm: 19.466173210562822
- kind: translation
  direction_deg: 241.168
  chromosome:
  - 564b5c9833baa637aa191703f9f86e
  dx_mm: -18.327284763044183
  dy_mm: -33.293124770009264
  yaw_deg: -4.198179790680283
  fitness: 6.579207336496717
  from_initial:
    dx_mm: -17.99678254189607
    dy_mm: -33.01163816400277
    yaw_deg: -4.215713947885584
  swing_mm: 6.714759364576119
- kind: translation
  direction_deg: 237.964
  chromosome:
  - 564b5c9833baa637a9191703e9f86e
  dx_mm: -18.831061035652134
  dy_mm: -30.093453931092487
  yaw_deg: -4.1003643114933395
  fitness: 4.358032530978319
  from_initial:
    dx_mm: -18.53269178754692
    dy_mm: -29.784885402882573
    yaw_deg: -4.074775881855471
  swing_mm: 4.617772978286265
- kind: translation
  direction_deg: 236.809
  chromosome:
  - 564b5c9834baa637a9191703e9f86e
  dx_mm: -18.605192116479124
  dy_mm: -28.441793000085717
  yaw_deg: -4.293639947447181
  fitness: 2.6075881645455894
  from_initial:
    dx_mm: -19.299298031852555
    dy_mm: -28.966778791400525
    yaw_deg: -4.182654695767744
  swing_mm: 3.9893396160488583
- kind: translation
  direction_deg: 236.258
  chromosome:
  - 564b5c9843baa637a9191703e9f86d
  dx_mm: -18.158575657986425
  dy_mm: -27.184342169283227
  yaw_deg: -4.770920123277614
  fitness: 2.6650244813005655
  from_initial:
    dx_mm: -17.925714306265597
    dy_mm: -26.899240586635752
    yaw_deg: -4.661074616011161
  swing_mm: 4.64686009125757
- kind: translation
  direction_deg: 233.624
  chromosome:
  - 0f548d7c2454867a3d1b9a4efe2ff7
  dx_mm: -18.34952262190535
  dy_mm: -24.91013876615658
  yaw_deg: -5.6589081233074285
  fitness: 3.7353438222327324
  from_initial:
    dx_mm: -18.280122691827145
    dy_mm: -23.390332512354995
    yaw_deg: -5.666527264005326
  swing_mm: 3.2627529047210944
- kind: translation
  direction_deg: 229.264
  chromosome:
  - 0f448d7c3453777a3c2b9b4dfe1fe7
  dx_mm: -19.086898286629328
  dy_mm: -22.162161494597434
  yaw_deg: -5.788059148572209
  fitness: 3.160268281558738
  from_initial:
    dx_mm: -14.074049818306813
    dy_mm: -14.022457519282396
    yaw_deg: -4.287814951767091
  swing_mm: 2.3720403883060284
- kind: translation
  direction_deg: 228.891
  chromosome:
  - 0f448c7c3453777a3c2b9b4cfe1fe7
  dx_mm: -18.562024029125592
  dy_mm: -21.271377105339404
  yaw_deg: -5.580391927459978
  fitness: 2.4846359724462097
  from_initial:
    dx_mm: -14.107623223842888
    dy_mm: -13.736358621127778
    yaw_deg: -4.235560741276731
  swing_mm: 2.3148774757142014
- kind: translation
  direction_deg: 225.284
  chromosome:
  - 0f518d7c2324876a3e1d8a3ffe1fd5
  dx_mm: -19.45093547154986
  dy_mm: -19.64489338684325
  yaw_deg: -6.78067125963808
  fitness: 2.544670207210877
  from_initial:
    dx_mm: -19.37825371234442
    dy_mm: -19.213256421798807
    yaw_deg: -6.983091986233751
  swing_mm: 2.7722210868067845
- kind: translation
  direction_deg: 221.543
  chromosome:
  - 0f518d8c2364876a3e1d8a3ffe1fd5
  dx_mm: -18.86987651221382
  dy_mm: -16.72007582586751
  yaw_deg: -5.397056793021637
  fitness: 2.3551608538496938
  from_initial:
    dx_mm: -19.12617047605863
    dy_mm: -16.456121587062288
    yaw_deg: -5.70235493615059
  swing_mm: 2.7750764963990746
- kind: translation
  direction_deg: 219.42
  chromosome:
  - 1f518c8b2464875a3e2d8a3ffe0fd5
  dx_mm: -18.456645390507347
  dy_mm: -15.171362094438896
  yaw_deg: -5.276601510873852
  fitness: 2.3516032278984618
  from_initial:
    dx_mm: -18.376351500219048
    dy_mm: -15.244094969045406
    yaw_deg: -5.381665968116413
  swing_mm: 6.640538678756711
- kind: translation
  direction_deg: 214.926
  chromosome:
  - 73dabcf1ab7100e017d275b28885c3
  dx_mm: -19.578298701938877
  dy_mm: -13.671277925001679
  yaw_deg: 6.098271093698859
  fitness: 3.5921097412340424
  from_initial:
    dx_mm: -19.10197079106163
    dy_mm: -13.370626219653394
    yaw_deg: 6.0450136718176
  swing_mm: 2.4885500322733374
- kind: translation
  direction_deg: 210.429
  chromosome:
  - 72dbacf0ab7201e018d365b28885c1
  dx_mm: -18.887546250048906
  dy_mm: -11.094154033789517
  yaw_deg: 4.949303843945444
  fitness: 2.956699730697312
  from_initial:
    dx_mm: -18.809995429219885
    dy_mm: -11.014960674010272
    yaw_deg: 4.854863328178255
  swing_mm: 2.433197374584174
- kind: translation
  direction_deg: 208.654
  chromosome:
  - 83ccacf0bb7202d109d565a18884c2
  dx_mm: -18.222709730467958
  dy_mm: -9.957733718557495
  yaw_deg: 6.176844882201292
  fitness: 2.5851209997229314
  from_initial:
    dx_mm: -18.56128081912435
    dy_mm: -10.319948910306088
    yaw_deg: 5.943173761252776
  swing_mm: 3.9561872750182214
- kind: translation
  direction_deg: 198.863
  chromosome:
  - 83cb9df1aa8301e11af66e8787b1e2
  dx_mm: -19.463827956114898
  dy_mm: -6.650043479731153
  yaw_deg: 5.023558513676592
  fitness: 2.7797616163137002
  from_initial:
    dx_mm: -19.73726883610836
    dy_mm: -6.67147902454695
    yaw_deg: 4.630984497481232
  swing_mm: 3.1285003373741427
- kind: translation
  direction_deg: 192.804
  chromosome:
  - 83cb9df0ab7503f029f54e8787b1e3
  dx_mm: -19.188374331740167
  dy_mm: -4.361029128287441
  yaw_deg: 3.6947276525907027
  fitness: 3.020668579532997
  from_initial:
    dx_mm: -19.374873022482433
    dy_mm: -4.61217626646448
    yaw_deg: 3.509496600893019
  swing_mm: 3.768177875076399
- kind: translation
  direction_deg: 187.784
  chromosome:
  - 83db9df0ab7503f129f56e8787b2fc
  dx_mm: -18.3102951400308
  dy_mm: -2.5029849920429275
  yaw_deg: 2.9266159570432206
  fitness: 1.4965826111448846
  from_initial:
    dx_mm: -18.584362805729494
    dy_mm: -2.7079739755424943
    yaw_deg: 2.8842586603994333
  swing_mm: 3.9695895676759645
- kind: translation
  direction_deg: 182.27
  chromosome:
  - 6a928202a2d8a4a77127bea6e985db
  dx_mm: -18.87675756692213
  dy_mm: -0.7481079215172053
  yaw_deg: -0.9203228547683268
  fitness: 2.576931511431045
  from_initial:
    dx_mm: -18.889564912351254
    dy_mm: -0.5966744847447601
    yaw_deg: -0.7766804947349274
  swing_mm: 2.416967069397874
- kind: translation
  direction_deg: 176.067
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -18.744332253216562
  dy_mm: 1.288857287457832
  yaw_deg: 0.981902506035689
  fitness: 1.3656111837843459
  from_initial:
    dx_mm: -19.353907130675093
    dy_mm: 1.3348520609143713
    yaw_deg: 0.7146685055174156
  swing_mm: 11.638249468518163
- kind: translation
  direction_deg: 170.824
  chromosome:
  - 7c2462784f0c0a9168fc0ec60f5588
  dx_mm: -19.519060840069173
  dy_mm: 3.1530483418171267
  yaw_deg: -2.549901696251908
  fitness: 1.8266575304533348
  from_initial:
    dx_mm: -18.696527114513135
    dy_mm: 3.0433155845865563
    yaw_deg: -2.602928494049969
  swing_mm: 1.7016767839896565
- kind: translation
  direction_deg: 168.176
  chromosome:
  - 7c2562784e1d09907aec1ed60f547b
  dx_mm: -19.63041825049107
  dy_mm: 4.109718506224658
  yaw_deg: -2.7389782417163606
  fitness: 2.2299882101745117
  from_initial:
    dx_mm: -19.233342972042045
    dy_mm: 4.227475669441385
    yaw_deg: -2.96337243188892
  swing_mm: 3.573599293947126
- kind: translation
  direction_deg: 158.333
  chromosome:
  - 7b246377694c0a9b0eee3de70e567e
  dx_mm: -18.548737281611125
  dy_mm: 7.368993631879101
  yaw_deg: -5.1202616894970925
  fitness: 3.0775026061651363
  from_initial:
    dx_mm: -18.280154233721053
    dy_mm: 7.695788840672544
    yaw_deg: -5.295563083711528
  swing_mm: 2.588300149262315
- kind: translation
  direction_deg: 152.791
  chromosome:
  - 7b246377694c0a9c0ede3de70e447e
  dx_mm: -19.30052458073844
  dy_mm: 9.922997932154082
  yaw_deg: -5.670931822536085
  fitness: 2.572474995328986
  from_initial:
    dx_mm: -18.834233818667226
    dy_mm: 10.628533686436784
    yaw_deg: -5.977245860473511
  swing_mm: 2.432781364930617
- kind: translation
  direction_deg: 151.55
  chromosome:
  - f0ab8901e028d164c2789cc063db9b
  dx_mm: -19.759326441897787
  dy_mm: 10.706312875545066
  yaw_deg: 6.490162284788134
  fitness: 1.6938712519294365
  from_initial:
    dx_mm: -20.261936140360554
    dy_mm: 11.408242206070561
    yaw_deg: 6.582967220685711
  swing_mm: 3.0735526202737304
- kind: translation
  direction_deg: 148.514
  chromosome:
  - f0ab8a01e028d165c1789cc063db9b
  dx_mm: -19.959843977740938
  dy_mm: 12.224934293504987
  yaw_deg: 6.418004082382098
  fitness: 2.032906582423239
  from_initial:
    dx_mm: -20.530127268767732
    dy_mm: 12.674649377505744
    yaw_deg: 6.511193258050369
  swing_mm: 3.541410793131204
- kind: translation
  direction_deg: 142.03
  chromosome:
  - f1ab8a01e028d545c2789cc173db9b
  dx_mm: -18.223476684241295
  dy_mm: 14.222445012328535
  yaw_deg: 7.075913174237563
  fitness: 3.0823086949928955
  from_initial:
    dx_mm: -18.827110856828256
    dy_mm: 14.282831416889453
    yaw_deg: 7.215604159436475
  swing_mm: 2.829317775265324
- kind: translation
  direction_deg: 137.299
  chromosome:
  - f0ab7201e028d365c0788dc073eb9b
  dx_mm: -18.902697337156212
  dy_mm: 17.44350140348449
  yaw_deg: 6.78922230143974
  fitness: 2.857385141222373
  from_initial:
    dx_mm: -18.550228452789284
    dy_mm: 16.795618323947203
    yaw_deg: 6.864002729732352
  swing_mm: 3.019622303965486
- kind: translation
  direction_deg: 135.902
  chromosome:
  - f0ab7201f028d375c0788dc173dc9b
  dx_mm: -19.668592962095985
  dy_mm: 19.058829409490514
  yaw_deg: 6.9646702045729025
  fitness: 2.8482279659338605
  from_initial:
    dx_mm: -19.07040142962081
    dy_mm: 18.31569146039222
    yaw_deg: 6.994379885096459
  swing_mm: 2.340980189553866
- kind: translation
  direction_deg: 130.357
  chromosome:
  - f0ba8201e017f466718885c373dcac
  dx_mm: -18.2560591447741
  dy_mm: 21.483461355676745
  yaw_deg: 5.893676832862388
  fitness: 3.5652103831171447
  from_initial:
    dx_mm: -18.058662440775237
    dy_mm: 20.539321149910926
    yaw_deg: 6.128586231532883
  swing_mm: 3.006397787311387
- kind: translation
  direction_deg: 132.133
  chromosome:
  - f0ba7101e027d365c07885c173db9b
  dx_mm: -19.947779449588268
  dy_mm: 22.050947408870023
  yaw_deg: 6.162182042402952
  fitness: 2.7948525872603
  from_initial:
    dx_mm: -19.808010980130327
    dy_mm: 21.412288314322364
    yaw_deg: 6.433226974683158
  swing_mm: 3.560288366668074
- kind: translation
  direction_deg: 126.753
  chromosome:
  - f0ca7201e018e465828885e383dcac
  dx_mm: -18.613521333660202
  dy_mm: 24.92357787799768
  yaw_deg: 6.827130431121324
  fitness: 2.9061563679404077
  from_initial:
    dx_mm: -19.704885381079844
    dy_mm: 25.268319637984447
    yaw_deg: 7.001537409728785
  swing_mm: 2.723030469642416
- kind: translation
  direction_deg: 125.457
  chromosome:
  - f0ba7201e018f465c28885c383dbac
  dx_mm: -18.606599709234928
  dy_mm: 26.127308613443468
  yaw_deg: 6.315440590168835
  fitness: 3.6477545027949407
  from_initial:
    dx_mm: -19.322681366518285
    dy_mm: 25.734327669903653
    yaw_deg: 6.456763710847154
  swing_mm: 2.939280530435709
- kind: translation
  direction_deg: 123.176
  chromosome:
  - a9c4921607a0e6e8fc59c85667cc43
  dx_mm: -18.60684701258416
  dy_mm: 28.460647660404653
  yaw_deg: 4.579357844685618
  fitness: 3.5985757686716493
  from_initial:
    dx_mm: -18.987083808787048
    dy_mm: 28.339847517773073
    yaw_deg: 4.453163940265781
  swing_mm: 5.285942348103662
- kind: translation
  direction_deg: 121.124
  chromosome:
  - a9c4a21607a0e6e8fc59c85668cd43
  dx_mm: -18.27691423304272
  dy_mm: 30.269295356771362
  yaw_deg: 4.2303882857651125
  fitness: 4.837599584273869
  from_initial:
    dx_mm: -18.172680332525115
    dy_mm: 30.226550265471747
    yaw_deg: 4.04509148784616
  swing_mm: 8.040309327865033
- kind: translation
  direction_deg: 119.518
  chromosome:
  - f0aa9001a11df54d8286b0ad33ddf8
  dx_mm: -18.99191913695045
  dy_mm: 33.54303006274422
  yaw_deg: 2.395141293654288
  fitness: 11.450673569484476
  from_initial:
    dx_mm: -19.09752938791998
    dy_mm: 32.810595858788666
    yaw_deg: 2.357732055314253
  swing_mm: 11.934969913061718
- kind: translation
  direction_deg: 118.339
  chromosome:
  - c5784168a3d2b4d1a3b3c04100af4f
  - cc54bd77fd49afc7098d0b6fccedbe
  dx_mm: -18.48255277858464
  dy_mm: 34.27001263790174
  yaw_deg: 2.8769181993466417
  fitness: 18.088465793565394
  from_initial:
    dx_mm: -18.248551196981857
    dy_mm: 34.037353221869566
    yaw_deg: 2.899899779517439
  swing_mm: 19.24722955215881
- kind: translation
  direction_deg: 244.52
  chromosome:
  - 2aa701b33d822596a871280c0dfa9d
  - e0a601b13da226949c7c3d97297aad
  dx_mm: -17.690910640922038
  dy_mm: -37.12275705353005
  yaw_deg: 6.6864164941194
  fitness: 17.65397027739617
  from_initial:
    dx_mm: -17.347070970201255
    dy_mm: -36.67676924298998
    yaw_deg: 6.476641768735593
  swing_mm: 18.386753190328587
- kind: translation
  direction_deg: 243.821
  chromosome:
  - 564b5c9733bba547a9190603e9fc6d
  dx_mm: -16.845909171560898
  dy_mm: -34.26692010562425
  yaw_deg: -0.7247255034399096
  fitness: 4.417333564583061
  from_initial:
    dx_mm: -17.29511771929555
    dy_mm: -33.144911198281264
    yaw_deg: -0.4003357989080148
  swing_mm: 5.139419449647028
- kind: translation
  direction_deg: 244.366
  chromosome:
  - 564b5c9733bba547a9191703e9fc6d
  dx_mm: -16.0141776933896
  dy_mm: -33.373614746842755
  yaw_deg: -0.7530738392481633
  fitness: 4.622926054439253
  from_initial:
    dx_mm: -16.691417772648958
    dy_mm: -32.2837222064231
    yaw_deg: -0.5400478669648647
  swing_mm: 6.182981715303547
- kind: translation
  direction_deg: 239.828
  chromosome:
  - 574b5c9834bbb637980a1703eaf96d
  dx_mm: -17.468127668618337
  dy_mm: -30.046727878610525
  yaw_deg: -1.618732792205161
  fitness: 2.8384629413105955
  from_initial:
    dx_mm: -18.26567883778287
    dy_mm: -30.042164593006653
    yaw_deg: -1.5459920432991205
  swing_mm: 3.952165059654923
- kind: translation
  direction_deg: 239.854
  chromosome:
  - 564b5d9733bbb547a9191703e9fb6d
  dx_mm: -16.31346229372341
  dy_mm: -28.089930685658913
  yaw_deg: -1.6564596899895432
  fitness: 2.8805711703380013
  from_initial:
    dx_mm: -16.788072995249646
    dy_mm: -27.844094308359058
    yaw_deg: -1.6775097238791505
  swing_mm: 7.70308567881904
- kind: translation
  direction_deg: 236.241
  chromosome:
  - 0f548d7c235486793d1b9a4efe2fe7
  dx_mm: -17.489947184549102
  dy_mm: -26.16625618323036
  yaw_deg: -6.108221947246114
  fitness: 3.3475009078703506
  from_initial:
    dx_mm: -17.690137162085918
    dy_mm: -25.281102291501597
    yaw_deg: -6.367695245008748
  swing_mm: 3.0814272529093563
- kind: translation
  direction_deg: 234.294
  chromosome:
  - 0f548d7c245486793d1b9a4efe2fe7
  dx_mm: -17.621485000150074
  dy_mm: -24.517170800742452
  yaw_deg: -5.975393432868641
  fitness: 3.4586618189257092
  from_initial:
    dx_mm: -17.829590466913906
    dy_mm: -23.805246928380633
    yaw_deg: -6.124849996805778
  swing_mm: 2.998939473659352
- kind: translation
  direction_deg: 232.665
  chromosome:
  - 0f548d7c2454877a3d1b9a4efe1ff7
  dx_mm: -17.562884077739504
  dy_mm: -23.025384318377064
  yaw_deg: -6.759277614035318
  fitness: 3.3211938011708817
  from_initial:
    dx_mm: -17.66513880613098
    dy_mm: -22.10503562480562
    yaw_deg: -6.973270258212449
  swing_mm: 3.363105300196826
- kind: translation
  direction_deg: 232.717
  chromosome:
  - 0f548c7c2454767a3d1b9a4efe2fe7
  dx_mm: -16.747123394460537
  dy_mm: -21.997129872617045
  yaw_deg: -6.001869665283069
  fitness: 3.583535067086221
  from_initial:
    dx_mm: -16.57474787723167
    dy_mm: -21.479824464983988
    yaw_deg: -6.035583781075945
  swing_mm: 3.0383297729780874
- kind: translation
  direction_deg: 227.096
  chromosome:
  - 0f448d8c2464876a3e2c9a3ffe1fc5
  dx_mm: -16.78236617145638
  dy_mm: -18.05775961274663
  yaw_deg: -5.090382875610396
  fitness: 2.8725558703331417
  from_initial:
    dx_mm: -20.192400864858445
    dy_mm: -22.761617324114106
    yaw_deg: -6.317344249115576
  swing_mm: 4.173110442420586
- kind: translation
  direction_deg: 227.77
  chromosome:
  - 0f448d7c2453757a4b0b9a1def0fd6
  dx_mm: -16.29918893259692
  dy_mm: -17.95650606897479
  yaw_deg: -5.228162845390171
  fitness: 3.567641498340783
  from_initial:
    dx_mm: -17.048813265737454
    dy_mm: -17.38938368055282
    yaw_deg: -5.566822887682086
  swing_mm: 2.85153637249752
- kind: translation
  direction_deg: 218.92
  chromosome:
  - 1f518c8b2464875a3e2d8b3ffe0fd5
  dx_mm: -17.579282232587357
  dy_mm: -14.194764712120566
  yaw_deg: -5.145834188581235
  fitness: 2.5871467037422744
  from_initial:
    dx_mm: -17.458314801072746
    dy_mm: -14.100552075065762
    yaw_deg: -5.225678474810717
  swing_mm: 7.388844276906448
- kind: translation
  direction_deg: 219.142
  chromosome:
  - 0f448d7c3453677a3c2b9b4dfe1fd7
  dx_mm: -16.151841498413123
  dy_mm: -13.145968700228389
  yaw_deg: -5.823017001229204
  fitness: 2.5583840099106054
  from_initial:
    dx_mm: -16.357780474729548
    dy_mm: -13.50693915010817
    yaw_deg: -5.978167800631555
  swing_mm: 3.2711484182586448
- kind: translation
  direction_deg: 214.774
  chromosome:
  - 0f618d8d2324876a3e1d8a3ffe1fd5
  dx_mm: -17.196811390378357
  dy_mm: -11.940487656535401
  yaw_deg: -4.547875346408821
  fitness: 2.578612889828996
  from_initial:
    dx_mm: -17.853032357509196
    dy_mm: -12.447511185465144
    yaw_deg: -4.877804911064906
  swing_mm: 3.9415262464863328
- kind: translation
  direction_deg: 210.407
  chromosome:
  - b554230376b84b46199536616f556c
  dx_mm: -16.25355615465672
  dy_mm: -9.538653916827533
  yaw_deg: -0.1782077268823754
  fitness: 2.972339589644341
  from_initial:
    dx_mm: -16.51279090648665
    dy_mm: -9.43147378369686
    yaw_deg: -0.22567254120220961
  swing_mm: 3.0214629666495796
- kind: translation
  direction_deg: 200.833
  chromosome:
  - 5d6f96cc2d5b560398ecad3e2c79ca
  dx_mm: -17.381561593093004
  dy_mm: -6.614215680148379
  yaw_deg: 1.347294290016595
  fitness: 2.7320505349864996
  from_initial:
    dx_mm: -18.27760249967753
    dy_mm: -7.482995452751489
    yaw_deg: 1.4397408907640832
  swing_mm: 8.071778496161155
- kind: translation
  direction_deg: 192.891
  chromosome:
  - 83cb9df0ab7503f029f54e8787b0d3
  dx_mm: -17.75232506101802
  dy_mm: -4.062940271500555
  yaw_deg: 3.9006648329965925
  fitness: 3.15630294273915
  from_initial:
    dx_mm: -18.56442339441114
    dy_mm: -4.278522191299714
    yaw_deg: 3.6839478633158507
  swing_mm: 4.930324771781618
- kind: translation
  direction_deg: 189.09
  chromosome:
  - 83cb8df0aa8303e149f66f7788b1e2
  dx_mm: -17.22719011302251
  dy_mm: -2.7563712133206684
  yaw_deg: 2.0917085885891695
  fitness: 1.698548637442486
  from_initial:
    dx_mm: -18.28717122813754
    dy_mm: -2.823385592368736
    yaw_deg: 2.0176152549499107
  swing_mm: 2.3348566127029113
- kind: translation
  direction_deg: 185.134
  chromosome:
  - 83db8df0ab7503f129f56e878b9078
  dx_mm: -17.858412464430494
  dy_mm: -1.6046420360590656
  yaw_deg: 2.359544174816767
  fitness: 2.033827769781162
  from_initial:
    dx_mm: -17.250146240583078
    dy_mm: -0.8535064435930891
    yaw_deg: 2.2787039582079793
  swing_mm: 4.775900345147982
- kind: translation
  direction_deg: 174.622
  chromosome:
  - 7c2462784d0c0a9168fc0ed60f558a
  dx_mm: -17.616952115801716
  dy_mm: 1.6585208647799219
  yaw_deg: -2.1844580942802176
  fitness: 2.6724029380427767
  from_initial:
    dx_mm: -17.552490542174304
    dy_mm: 1.476612543797369
    yaw_deg: -2.2397963299738874
  swing_mm: 3.835771993079077
- kind: translation
  direction_deg: 170.049
  chromosome:
  - 7c2462694f0c0a9168fc0ec60f5588
  dx_mm: -17.566637243238873
  dy_mm: 3.081995877463002
  yaw_deg: -2.2535393162516204
  fitness: 2.124912806784214
  from_initial:
    dx_mm: -16.622868484688727
    dy_mm: 2.8853626093547993
    yaw_deg: -2.254683731790867
  swing_mm: 1.6841329223055679
- kind: translation
  direction_deg: 161.662
  chromosome:
  - a29068c386340442a189fc5641d4a3
  dx_mm: -16.445586869782083
  dy_mm: 5.450945634126883
  yaw_deg: -0.4373845138165162
  fitness: 3.4411896954278265
  from_initial:
    dx_mm: -15.364692653217352
    dy_mm: 4.820509909662323
    yaw_deg: -0.7456555749685645
  swing_mm: 8.101364464789222
- kind: translation
  direction_deg: 158.058
  chromosome:
  - 4aabdd90aa7169baadb4b9e5fc7968
  dx_mm: -17.91300614780622
  dy_mm: 7.216175790485016
  yaw_deg: -0.5090313150989886
  fitness: 2.1239796559425796
  from_initial:
    dx_mm: -17.905482813241928
    dy_mm: 7.199850046300669
    yaw_deg: -0.6730644101421681
  swing_mm: 2.4832914911885564
- kind: translation
  direction_deg: 149.29
  chromosome:
  - 4aabdc90aa936ac9aeb4b9e6fc8947
  dx_mm: -16.311073992466106
  dy_mm: 9.688673866093534
  yaw_deg: 0.5162506196633627
  fitness: 2.5928347541115566
  from_initial:
    dx_mm: -16.281698731606845
    dy_mm: 9.679889817380872
    yaw_deg: 0.31063012419311653
  swing_mm: 2.427458529887258
- kind: translation
  direction_deg: 147.716
  chromosome:
  - f1ab8a01e028d165c2789cc173db9b
  dx_mm: -16.410441946119043
  dy_mm: 10.367874194550058
  yaw_deg: 5.803300225396056
  fitness: 2.8801797591942213
  from_initial:
    dx_mm: -16.891532679531704
    dy_mm: 10.827173291079404
    yaw_deg: 5.930120414104442
  swing_mm: 2.8509889967387694
- kind: translation
  direction_deg: 142.415
  chromosome:
  - f0ab8a01f028d165c2689cc173da9b
  dx_mm: -16.61530808997417
  dy_mm: 12.788474855240949
  yaw_deg: 5.979300277511574
  fitness: 2.3342094943405103
  from_initial:
    dx_mm: -17.0719659529072
    dy_mm: 12.900467405770911
    yaw_deg: 5.937699226851151
  swing_mm: 3.389449063360082
- kind: translation
  direction_deg: 135.872
  chromosome:
  - f1ba7201e019e465d19885d383dc9c
  dx_mm: -16.09190597263675
  dy_mm: 15.60953261957427
  yaw_deg: 6.611993410143034
  fitness: 2.849327062020189
  from_initial:
    dx_mm: -16.01407474213359
    dy_mm: 13.893778324519394
    yaw_deg: 6.320682138764322
  swing_mm: 2.165282420450155
- kind: translation
  direction_deg: 136.385
  chromosome:
  - f0b97201e038d365c07884c173db9b
  dx_mm: -17.92226461262773
  dy_mm: 17.076101118839016
  yaw_deg: 5.654022172400312
  fitness: 2.3492657497494833
  from_initial:
    dx_mm: -17.913851960226566
    dy_mm: 16.651393126683065
    yaw_deg: 5.911779665697543
  swing_mm: 3.469301173972563
- kind: translation
  direction_deg: 134.883
  chromosome:
  - f0b97201e028d365c07885c173db9b
  dx_mm: -17.99704480133344
  dy_mm: 18.070741615589576
  yaw_deg: 5.103911990023983
  fitness: 2.611811268627399
  from_initial:
    dx_mm: -17.93454417169181
    dy_mm: 17.40058334919792
    yaw_deg: 5.497658106570976
  swing_mm: 3.3728400214350907
- kind: translation
  direction_deg: 130.531
  chromosome:
  - f0bc7200f108f466b17877c183dbab
  dx_mm: -17.790301176207876
  dy_mm: 20.806666768762607
  yaw_deg: 6.021907461772733
  fitness: 2.808680881863091
  from_initial:
    dx_mm: -18.210120515656275
    dy_mm: 20.747520981142987
    yaw_deg: 6.054929360933751
  swing_mm: 3.762368345822533
- kind: translation
  direction_deg: 126.095
  chromosome:
  - f0ba7201e019e465c19885d383dcac
  dx_mm: -16.539861069248214
  dy_mm: 22.68566391766025
  yaw_deg: 6.7072412110788795
  fitness: 3.135415714364708
  from_initial:
    dx_mm: -16.849914297902835
    dy_mm: 22.606046494041188
    yaw_deg: 6.686198932593621
  swing_mm: 2.669555388531142
- kind: translation
  direction_deg: 125.269
  chromosome:
  - f0aa8201e018f465c28885c483dbac
  dx_mm: -17.174673293677444
  dy_mm: 24.284097759469603
  yaw_deg: 5.637960507472996
  fitness: 3.3453543013965312
  from_initial:
    dx_mm: -17.37532414868778
    dy_mm: 23.3276383555779
    yaw_deg: 5.726379773814543
  swing_mm: 2.9404936062450173
- kind: translation
  direction_deg: 122.013
  chromosome:
  - f0ba7201e018f465828885e383dcac
  dx_mm: -17.0924584123659
  dy_mm: 27.33993026137572
  yaw_deg: 6.166908696907721
  fitness: 3.759705884912246
  from_initial:
    dx_mm: -16.548571764962485
    dy_mm: 24.013651871648225
    yaw_deg: 6.103998344137033
  swing_mm: 3.063751587761729
- kind: translation
  direction_deg: 121.797
  chromosome:
  - a9b4a11605a0e6e8ec59c85667cc45
  dx_mm: -17.370620064252776
  dy_mm: 28.018977402981953
  yaw_deg: 3.654333475526909
  fitness: 3.832843714339054
  from_initial:
    dx_mm: -17.48079226877328
    dy_mm: 27.865476004522584
    yaw_deg: 3.484518735530791
  swing_mm: 5.841201924345029
- kind: translation
  direction_deg: 120.133
  chromosome:
  - a9b4a21607a0e6e8fc59c75667cc45
  dx_mm: -17.427104751117792
  dy_mm: 30.023304455150523
  yaw_deg: 4.6423536171608255
  fitness: 5.503102334025878
  from_initial:
    dx_mm: -17.82807834691423
    dy_mm: 30.235764714475984
    yaw_deg: 4.397727618204746
  swing_mm: 5.4268567418231495
- kind: translation
  direction_deg: 118.007
  chromosome:
  - a9b4a21605a0e6ecfc59c85667cc45
  dx_mm: -17.188947558948655
  dy_mm: 32.318252775451086
  yaw_deg: 2.7691234464678214
  fitness: 7.402074156056735
  from_initial:
    dx_mm: -18.200396908942093
    dy_mm: 32.132922120112106
    yaw_deg: 2.9074224545222447
  swing_mm: 6.998966489499588
- kind: translation
  direction_deg: 116.877
  chromosome:
  - 03e14ab0919e7fe237629e9001e54e
  - a6db5731556c8e615d89c546d678eb
  dx_mm: -17.48015117021466
  dy_mm: 34.48991880375603
  yaw_deg: 10.417749741160662
  fitness: 63.22302131277483
  from_initial:
    dx_mm: -17.85566716766666
    dy_mm: 34.67184000998246
    yaw_deg: 10.521497134346845
  swing_mm: 61.80847309543469
- kind: translation
  direction_deg: 115.456
  chromosome:
  - d558fef205628ed7f3da69574cc27d
  - 1f59fed6855283c268d96b634ec25d
  dx_mm: -17.72725682739327
  dy_mm: 37.23955887302644
  yaw_deg: -6.505374963953821
  fitness: 17.609245010088472
  from_initial:
    dx_mm: -17.347070918934772
    dy_mm: 36.67676927265011
    yaw_deg: -6.476641780010191
  swing_mm: 18.342402709932074
- kind: translation
  direction_deg: 249.977
  chromosome:
  - 4df2d625feb9c39ade1892073ed826
  - 83d88db2def8f1aa9021e23dfe1ee2
  dx_mm: -14.160758497856303
  dy_mm: -38.857919431940076
  yaw_deg: 4.077773987685022
  fitness: 12.368381531783534
  from_initial:
    dx_mm: -14.213912298671325
    dy_mm: -38.93602753404361
    yaw_deg: 3.973952261440067
  swing_mm: 11.050800215348858
- kind: translation
  direction_deg: 247.08
  chromosome:
  - 0f456f4d2107794f520ab27dfe1ee2
  dx_mm: -15.460081721135488
  dy_mm: -36.56438115967333
  yaw_deg: -6.540639846024093
  fitness: 8.110453871241255
  from_initial:
    dx_mm: -15.417979873102569
    dy_mm: -35.73538485132314
    yaw_deg: -6.614072914910953
  swing_mm: 11.9089519632244
- kind: translation
  direction_deg: 248.051
  chromosome:
  - 564b5c9733bba546a9180603e9fc6d
  dx_mm: -14.40844532257064
  dy_mm: -35.7530358466219
  yaw_deg: -1.2601624322319749
  fitness: 5.02490434768409
  from_initial:
    dx_mm: -15.143020626718748
    dy_mm: -35.906304715112
    yaw_deg: -1.3450853085817926
  swing_mm: 12.58722071818206
- kind: translation
  direction_deg: 246.634
  chromosome:
  - 564b5c8733bba547a9191703e9fc6d
  dx_mm: -14.01686952440426
  dy_mm: -32.444033418957545
  yaw_deg: -0.4779615190677552
  fitness: 3.963030481220414
  from_initial:
    dx_mm: -15.239224475677743
    dy_mm: -32.73509640929035
    yaw_deg: -0.4806625945078543
  swing_mm: 10.202442637468597
- kind: translation
  direction_deg: 245.665
  chromosome:
  - 85d064a3de7cf0aa8b03e11afd6981
  dx_mm: -14.246503148419343
  dy_mm: -31.500917699181862
  yaw_deg: 0.9797809222849247
  fitness: 2.8500614449728214
  from_initial:
    dx_mm: -14.323351809420188
    dy_mm: -30.51924306607343
    yaw_deg: 0.8486367653373033
  swing_mm: 7.177898047251374
- kind: translation
  direction_deg: 242.013
  chromosome:
  - 564b5c9633bbb547a9191702e9fc6d
  dx_mm: -15.524550386691274
  dy_mm: -29.21391816814457
  yaw_deg: -0.6662815303618529
  fitness: 2.928275662044828
  from_initial:
    dx_mm: -15.527237815783122
    dy_mm: -29.704942561582758
    yaw_deg: -1.2215789970181345
  swing_mm: 10.581136791374442
- kind: translation
  direction_deg: 240.617
  chromosome:
  - 564b5d9733bbb547a9191703e9ec6d
  dx_mm: -15.54249770318998
  dy_mm: -27.60295973446999
  yaw_deg: -1.2361634748663355
  fitness: 2.610053385953156
  from_initial:
    dx_mm: -15.733501503886103
    dy_mm: -27.72959734649756
    yaw_deg: -1.1732653395237556
  swing_mm: 8.784781852580414
- kind: translation
  direction_deg: 237.78
  chromosome:
  - 0f557b7c3472784e3d0bb078fe1ed6
  dx_mm: -15.233551195227655
  dy_mm: -24.172216663076668
  yaw_deg: -5.510452556431818
  fitness: 2.5617618410742864
  from_initial:
    dx_mm: -14.961150184080605
    dy_mm: -23.698833797570572
    yaw_deg: -5.523634684580744
  swing_mm: 2.443140990638841
- kind: translation
  direction_deg: 237.846
  chromosome:
  - 0f543a7b346278470e09a178fc0ee5
  dx_mm: -14.793855685313805
  dy_mm: -23.534571498565477
  yaw_deg: -4.925411926034531
  fitness: 2.6961282949677225
  from_initial:
    dx_mm: -14.817827941929037
    dy_mm: -23.767328352359986
    yaw_deg: -4.997554197941884
  swing_mm: 2.3807351320222754
- kind: translation
  direction_deg: 234.54
  chromosome:
  - 0f648c7c2452867a3d1b9a4efe2ff7
  dx_mm: -14.53801292665252
  dy_mm: -20.411890153372376
  yaw_deg: -4.281859839714843
  fitness: 4.012065155137685
  from_initial:
    dx_mm: -15.475915396379301
    dy_mm: -20.757080366076828
    yaw_deg: -4.850734836630451
  swing_mm: 3.676023003114944
- kind: translation
  direction_deg: 230.045
  chromosome:
  - 0f448d7c245377794c0f9a1ddf1fe7
  dx_mm: -15.349067897251494
  dy_mm: -18.321380905701492
  yaw_deg: -5.18790086522699
  fitness: 4.064522997288047
  from_initial:
    dx_mm: -15.490447256381524
    dy_mm: -18.163587134846203
    yaw_deg: -5.503520215120977
  swing_mm: 3.1984748725069583
- kind: translation
  direction_deg: 228.879
  chromosome:
  - 0f448e7c2453777a4c0f9a1ddf1fe7
  dx_mm: -15.509471908745521
  dy_mm: -17.765906620742697
  yaw_deg: -5.047237003603703
  fitness: 2.7537358626653066
  from_initial:
    dx_mm: -15.263233500749134
    dy_mm: -16.505062981818043
    yaw_deg: -5.153707702917867
  swing_mm: 2.538277461638482
- kind: translation
  direction_deg: 224.903
  chromosome:
  - 0f448d8c2464877a3e2c9b3ffe1f97
  dx_mm: -15.5305736268553
  dy_mm: -15.478342413707422
  yaw_deg: -4.842168749282306
  fitness: 2.0292181050865916
  from_initial:
    dx_mm: -15.370482770714872
    dy_mm: -14.864298622957621
    yaw_deg: -5.0942216900575845
  swing_mm: 3.5473658779025907
- kind: translation
  direction_deg: 219.492
  chromosome:
  - 0f757d8b2463966a3e2c9a3efe1fdd
  dx_mm: -15.825039224893118
  dy_mm: -13.041634362056987
  yaw_deg: -3.989679519493704
  fitness: 1.8369491438163044
  from_initial:
    dx_mm: -16.100716388339993
    dy_mm: -12.900388332457604
    yaw_deg: -4.3078102220344405
  swing_mm: 2.4550946474975404
- kind: translation
  direction_deg: 216.475
  chromosome:
  - 1f518d8c2364776a3e2d8b3ffe0fd4
  dx_mm: -14.877690578609393
  dy_mm: -10.998850603564147
  yaw_deg: -4.800877754729563
  fitness: 2.799062260494889
  from_initial:
    dx_mm: -14.856531419969244
    dy_mm: -11.157413748484123
    yaw_deg: -4.87563287149116
  swing_mm: 8.238935890019896
- kind: translation
  direction_deg: 211.649
  chromosome:
  - b554230376b84b46199536516f556c
  dx_mm: -15.951220667433894
  dy_mm: -9.832150343137052
  yaw_deg: -0.28334791643813806
  fitness: 3.1581987145556862
  from_initial:
    dx_mm: -16.282535704131433
    dy_mm: -9.679445070188985
    yaw_deg: -0.3108780290635204
  swing_mm: 2.638639737160721
- kind: translation
  direction_deg: 204.555
  chromosome:
  - 83cc9bf0aa8203f219a65f7687b2c4
  dx_mm: -15.311587161046516
  dy_mm: -6.995739143942242
  yaw_deg: 4.061978867238451
  fitness: 2.8704691730652687
  from_initial:
    dx_mm: -15.27162889752864
    dy_mm: -7.3241438480351775
    yaw_deg: 3.81394370116304
  swing_mm: 3.481676312772656
- kind: translation
  direction_deg: 198.711
  chromosome:
  - 5d6e9abe2b5c6603abec9d4d3c89c8
  dx_mm: -14.454957246490125
  dy_mm: -4.89570664202172
  yaw_deg: 0.6882704296192547
  fitness: 2.7270605749828363
  from_initial:
    dx_mm: -14.478157352961865
    dy_mm: -5.6740445977109655
    yaw_deg: 0.7231937523556979
  swing_mm: 7.476607531263562
- kind: translation
  direction_deg: 191.017
  chromosome:
  - 83cbacf0aa8303e129f66f9797b1e3
  dx_mm: -14.643056766608805
  dy_mm: -2.8508435822842477
  yaw_deg: 2.704305223457804
  fitness: 2.6606643157669505
  from_initial:
    dx_mm: -15.573369182605244
    dy_mm: -3.3085913609237987
    yaw_deg: 2.7200777845515707
  swing_mm: 2.1879690359542088
- kind: translation
  direction_deg: 180.42
  chromosome:
  - 956d6d168a2dd8425b5b585de94d76
  dx_mm: -14.638254600664451
  dy_mm: -0.1072924173334294
  yaw_deg: 0.6211616891325371
  fitness: 3.2257217962930054
  from_initial:
    dx_mm: -14.95881826133661
    dy_mm: 0.14749648395751386
    yaw_deg: 0.5079034694136272
  swing_mm: 2.8436036131227596
- kind: translation
  direction_deg: 175.767
  chromosome:
  - 956d6d168a2dd7425b5b585de94d76
  dx_mm: -14.680277340347985
  dy_mm: 1.0865152475383648
  yaw_deg: 0.4758396801268801
  fitness: 2.0346603826016567
  from_initial:
    dx_mm: -14.916133658732965
    dy_mm: 1.1477213027135416
    yaw_deg: 0.548599740109035
  swing_mm: 1.9949753436609365
- kind: translation
  direction_deg: 170.088
  chromosome:
  - 957d7e157a23d843675b588fed5c45
  dx_mm: -14.015898439979074
  dy_mm: 2.449236822765927
  yaw_deg: 0.9905430163225093
  fitness: 2.4518652129762204
  from_initial:
    dx_mm: -14.442899703739
    dy_mm: 4.503527897842832
    yaw_deg: 1.8566630276341543
  swing_mm: 2.052035905577272
- kind: translation
  direction_deg: 159.62
  chromosome:
  - a29165c376371362b299fc5441d5a3
  dx_mm: -15.14475147273422
  dy_mm: 5.626158778463848
  yaw_deg: -0.11028557944932735
  fitness: 2.865637182902896
  from_initial:
    dx_mm: -14.758973189017135
    dy_mm: 5.993972989360581
    yaw_deg: -0.6997977345424751
  swing_mm: 7.499705884052423
- kind: translation
  direction_deg: 155.199
  chromosome:
  - 7c2462784d9c4a9168fc0ed60f548e
  dx_mm: -15.283809833080827
  dy_mm: 7.062459124387132
  yaw_deg: -4.455380554682353
  fitness: 2.3617989139981574
  from_initial:
    dx_mm: -14.534412687727508
    dy_mm: 7.157177274452575
    yaw_deg: -4.583401582526005
  swing_mm: 2.61960205980052
- kind: translation
  direction_deg: 148.013
  chromosome:
  - 4aabcea0aa726ab9b9b4bae6fc8956
  dx_mm: -15.060195515247042
  dy_mm: 9.405933313828783
  yaw_deg: 0.06654225015355181
  fitness: 2.7782615691476984
  from_initial:
    dx_mm: -15.03856301122697
    dy_mm: 9.19312676882693
    yaw_deg: -0.1388494654221873
  swing_mm: 3.281831561235324
- kind: translation
  direction_deg: 145.47
  chromosome:
  - f0bb7211e02cd365c06885b173db9b
  dx_mm: -14.940835751958307
  dy_mm: 10.279955681867222
  yaw_deg: 5.875326326242784
  fitness: 2.850660524620484
  from_initial:
    dx_mm: -15.697395378034049
    dy_mm: 10.962123910660848
    yaw_deg: 6.009037028462468
  swing_mm: 5.474282054844161
- kind: translation
  direction_deg: 139.721
  chromosome:
  - f0bb7211e02cd365c07885c173db9b
  dx_mm: -14.593323639804993
  dy_mm: 12.36703039390061
  yaw_deg: 4.156481005274779
  fitness: 2.280110602634749
  from_initial:
    dx_mm: -14.345350926628377
    dy_mm: 12.01284669884419
    yaw_deg: 4.38559420464384
  swing_mm: 3.686205573949704
- kind: translation
  direction_deg: 137.349
  chromosome:
  - f0ba7211e02cd365c17885c173db9b
  dx_mm: -15.469773164400483
  dy_mm: 14.250618671784327
  yaw_deg: 4.349935688753842
  fitness: 2.049677020333034
  from_initial:
    dx_mm: -15.561232170569298
    dy_mm: 13.908205605989401
    yaw_deg: 4.696742773917088
  swing_mm: 3.5645358845940747
- kind: translation
  direction_deg: 131.085
  chromosome:
  - f0bb7201e018d365b17885c283dbab
  dx_mm: -14.820802270018685
  dy_mm: 16.9982154327111
  yaw_deg: 5.921134462528769
  fitness: 2.9151176505338805
  from_initial:
    dx_mm: -14.835105249753362
    dy_mm: 16.524417760143212
    yaw_deg: 5.954309487033153
  swing_mm: 2.7309466802862996
- kind: translation
  direction_deg: 129.88
  chromosome:
  - f0bb7201e018d464b17885c283dbbb
  dx_mm: -15.359863029323332
  dy_mm: 18.383360804410856
  yaw_deg: 6.235871564359805
  fitness: 2.978545542209301
  from_initial:
    dx_mm: -15.497016814791058
    dy_mm: 17.795534701504817
    yaw_deg: 6.241250521967891
  swing_mm: 2.709686100643887
- kind: translation
  direction_deg: 125.601
  chromosome:
  - f0ba7201f008e465c29885c383dcac
  dx_mm: -14.858968988606202
  dy_mm: 20.75437569070798
  yaw_deg: 6.223927121721056
  fitness: 3.3369084845728545
  from_initial:
    dx_mm: -15.228128304142041
    dy_mm: 20.556041576073802
    yaw_deg: 6.188033649032012
  swing_mm: 2.866896427663923
- kind: translation
  direction_deg: 125.47
  chromosome:
  - f0ba7201e019e465d19885d383dc9c
  dx_mm: -15.866150392096696
  dy_mm: 22.26801019930113
  yaw_deg: 6.335073113088827
  fitness: 2.794640705942086
  from_initial:
    dx_mm: -16.505536713727214
    dy_mm: 22.176899064850133
    yaw_deg: 6.39722749498871
  swing_mm: 2.3893069610909863
- kind: translation
  direction_deg: 118.927
  chromosome:
  - a9b4a11605a0e6e8ec58c85667bc45
  dx_mm: -14.306158623749088
  dy_mm: 25.887129033566467
  yaw_deg: 3.7889065637562767
  fitness: 3.2100006034748905
  from_initial:
    dx_mm: -14.619072476936598
    dy_mm: 26.053645072409857
    yaw_deg: 3.4652060049402045
  swing_mm: 4.95270730368071
- kind: translation
  direction_deg: 120.985
  chromosome:
  - b9c4a31607a0e6e8fc59c85667cc44
  dx_mm: -15.890621647683668
  dy_mm: 26.462242460146005
  yaw_deg: 4.54450561166867
  fitness: 5.829273449657268
  from_initial:
    dx_mm: -16.439156638985406
    dy_mm: 26.553567614236773
    yaw_deg: 4.358257615763486
  swing_mm: 7.409963083255539
- kind: translation
  direction_deg: 116.732
  chromosome:
  - a9b4a21605a0e6e8fd5ac85668cc45
  dx_mm: -14.311769161044428
  dy_mm: 28.416741853882485
  yaw_deg: 2.9531689114911646
  fitness: 5.2785517720743025
  from_initial:
    dx_mm: -14.516698196018089
    dy_mm: 27.917865826936797
    yaw_deg: 2.7789811427645694
  swing_mm: 9.434566669012142
- kind: translation
  direction_deg: 112.592
  chromosome:
  - 794f520ab37dfe1ee20f55ef4d2107
  dx_mm: -14.026375100740886
  dy_mm: 33.70967139307652
  yaw_deg: -3.3456716473720793
  fitness: 5.526160452641416
  from_initial:
    dx_mm: -13.477001790008876
    dy_mm: 33.623256607152584
    yaw_deg: -3.6287639509681577
  swing_mm: 9.235592479970116
- kind: translation
  direction_deg: 112.863
  chromosome:
  - f2aaac01e01cff7d0184d1ed95de3c
  dx_mm: -14.3364938853947
  dy_mm: 34.00095829941611
  yaw_deg: 4.190031649563185
  fitness: 3.55359667226442
  from_initial:
    dx_mm: -14.344136850825794
    dy_mm: 34.500857264613714
    yaw_deg: 3.9282300968822232
  swing_mm: 7.070903713051028
- kind: translation
  direction_deg: 110.353
  chromosome:
  - f2aaac02e02cff7d0084d1cc95fe3c
  dx_mm: -14.038095025046898
  dy_mm: 37.8421879575632
  yaw_deg: 4.6325182079914065
  fitness: 4.8132790931387515
  from_initial:
    dx_mm: -14.1022575000917
    dy_mm: 38.37723026478103
    yaw_deg: 4.351147334298352
  swing_mm: 8.506855179431358
- kind: translation
  direction_deg: 251.199
  chromosome:
  - 85e16493de8cf0aa8402e119ee7d80
  dx_mm: -12.89615504261382
  dy_mm: -37.879733183033416
  yaw_deg: 3.454912119619431
  fitness: 5.514285310822717
  from_initial:
    dx_mm: -12.027814279272855
    dy_mm: -36.76125747435778
    yaw_deg: 3.1231090322247708
  swing_mm: 9.381806605157703
- kind: translation
  direction_deg: 249.909
  chromosome:
  - 85d16493de8cf0aa8402e119de7d70
  dx_mm: -12.637752576126834
  dy_mm: -34.55130163257019
  yaw_deg: 4.268013288136813
  fitness: 5.281159194228247
  from_initial:
    dx_mm: -11.493373365941162
    dy_mm: -35.8477252253994
    yaw_deg: 3.664286345705473
  swing_mm: 6.542798194195619
- kind: translation
  direction_deg: 248.398
  chromosome:
  - 564b5c8733bba547a9191703f9ec6d
  dx_mm: -13.178951324130274
  dy_mm: -33.282299839749555
  yaw_deg: -0.3771826490283085
  fitness: 4.848405528832552
  from_initial:
    dx_mm: -13.568181650634767
    dy_mm: -33.16795339558059
    yaw_deg: -0.5185665541868403
  swing_mm: 7.916796824422801
- kind: translation
  direction_deg: 246.569
  chromosome:
  - 85d065a3de7cf0aa8303e10afd6981
  dx_mm: -13.211596343971795
  dy_mm: -30.48458028481955
  yaw_deg: 0.6333457841756529
  fitness: 2.596999498999725
  from_initial:
    dx_mm: -13.540491201428978
    dy_mm: -29.646013081106553
    yaw_deg: 0.6455112895501482
  swing_mm: 7.183038067068373
- kind: translation
  direction_deg: 244.249
  chromosome:
  - 85d064a3de6cf0aa8303e11afd6980
  dx_mm: -13.93925245540748
  dy_mm: -28.897210351195156
  yaw_deg: 0.43347289963725955
  fitness: 2.768180573738492
  from_initial:
    dx_mm: -14.387727025696185
    dy_mm: -28.867244066206247
    yaw_deg: 0.5394011291383092
  swing_mm: 7.314957990971508
- kind: translation
  direction_deg: 245.216
  chromosome:
  - 75d074a3de7cf0ba9404e31aed6880
  dx_mm: -12.09269455271659
  dy_mm: -26.190147084615052
  yaw_deg: 2.07622937716495
  fitness: 3.4734702439098326
  from_initial:
    dx_mm: -12.318439825348712
    dy_mm: -25.707406053666027
    yaw_deg: 2.1519608254334206
  swing_mm: 12.795553501181006
- kind: translation
  direction_deg: 241.491
  chromosome:
  - 574a5c9823bca637a9191703e9ec6d
  dx_mm: -13.826481535221664
  dy_mm: -25.45572155240029
  yaw_deg: -0.7040717804403467
  fitness: 2.977712823400448
  from_initial:
    dx_mm: -13.832226800590883
    dy_mm: -25.299693563935666
    yaw_deg: -0.73573818813875
  swing_mm: 12.431967830922959
- kind: translation
  direction_deg: 240.851
  chromosome:
  - 0f557b7c3462784e1d0b9078fd1ed6
  dx_mm: -13.017823536798804
  dy_mm: -23.34161350244152
  yaw_deg: -4.233679137951784
  fitness: 2.3749844947602763
  from_initial:
    dx_mm: -13.208554838236207
    dy_mm: -23.48867399444287
    yaw_deg: -4.343133832808872
  swing_mm: 2.2092996547753936
- kind: translation
  direction_deg: 236.56
  chromosome:
  - 0f545a7c2462784e3e092578fc0ee5
  dx_mm: -13.988706104285686
  dy_mm: -21.18248895242518
  yaw_deg: -5.011625075280939
  fitness: 2.784704110575676
  from_initial:
    dx_mm: -13.729147685887474
    dy_mm: -20.66326243585775
    yaw_deg: -5.0546308347810545
  swing_mm: 5.578926134428022
- kind: translation
  direction_deg: 236.587
  chromosome:
  - 0f547a7b2462784e1e092178fc0ee5
  dx_mm: -12.69543548358686
  dy_mm: -19.244321375474783
  yaw_deg: -5.396145587460948
  fitness: 2.8170889595186974
  from_initial:
    dx_mm: -13.591476922422807
    dy_mm: -19.811602684956
    yaw_deg: -5.708224137396693
  swing_mm: 3.768002572224448
- kind: translation
  direction_deg: 230.789
  chromosome:
  - 0f458d7c245377794c0f9a1dde1fe7
  dx_mm: -13.193343235322114
  dy_mm: -16.170543691157498
  yaw_deg: -4.750913494880724
  fitness: 2.4844871256796934
  from_initial:
    dx_mm: -10.187488720495717
    dy_mm: -10.420229246964608
    yaw_deg: -4.075495113209698
  swing_mm: 2.106748210545988
- kind: translation
  direction_deg: 227.63
  chromosome:
  - fc89674aabde90aa7169bbadb4baf5
  dx_mm: -13.357040231392185
  dy_mm: -14.643134114734435
  yaw_deg: 0.13456431160570603
  fitness: 1.8613877372624072
  from_initial:
    dx_mm: -13.643324431120407
    dy_mm: -14.615965552067328
    yaw_deg: -0.1319516936946261
  swing_mm: 3.1417920403453747
- kind: translation
  direction_deg: 227.532
  chromosome:
  - 0f448d7c2452777a4c0f9a1dde1fe7
  dx_mm: -12.564941251808058
  dy_mm: -13.727796953657135
  yaw_deg: -4.375688190153033
  fitness: 2.2820927745196835
  from_initial:
    dx_mm: -9.377171336128622
    dy_mm: -7.588176983516162
    yaw_deg: -3.4175681896050927
  swing_mm: 2.3758831733953185
- kind: translation
  direction_deg: 222.399
  chromosome:
  - fc59684aabdb909a7169cba5b4aae7
  dx_mm: -12.760674057890807
  dy_mm: -11.651526152593906
  yaw_deg: 0.3765866116889006
  fitness: 3.2870460514396416
  from_initial:
    dx_mm: -12.81039395517131
    dy_mm: -11.886624790900592
    yaw_deg: 0.05269261364397501
  swing_mm: 4.653061214553833
- kind: translation
  direction_deg: 214.301
  chromosome:
  - 946160d362a26953d4e23510ef608d
  dx_mm: -13.814703631027529
  dy_mm: -9.424164587621782
  yaw_deg: -4.617945534496363
  fitness: 2.5983724366894876
  from_initial:
    dx_mm: -14.346256717243985
    dy_mm: -9.877409090149737
    yaw_deg: -4.811674542727826
  swing_mm: 7.509798445808683
- kind: translation
  direction_deg: 209.762
  chromosome:
  - 946160e362a27953d4e24510ef608d
  dx_mm: -12.004531460679427
  dy_mm: -6.8644130645599795
  yaw_deg: -4.450809245081396
  fitness: 2.3777548421012824
  from_initial:
    dx_mm: -12.126379085923725
    dy_mm: -6.866586688678474
    yaw_deg: -4.6140459984900115
  swing_mm: 8.12127898242455
- kind: translation
  direction_deg: 201.299
  chromosome:
  - 0e51ad8c2464875a3e2d8a3ffe1fd5
  dx_mm: -13.742751537212003
  dy_mm: -5.357702970541136
  yaw_deg: -3.1099154830656675
  fitness: 2.2651793762011048
  from_initial:
    dx_mm: -13.761123231475201
    dy_mm: -5.294871121892916
    yaw_deg: -3.2846560779966993
  swing_mm: 3.592564245505413
- kind: translation
  direction_deg: 191.853
  chromosome:
  - 83db9df0ab7513f129f56e8787b2e3
  dx_mm: -13.998321060814693
  dy_mm: -2.937849603104528
  yaw_deg: 1.9683298087378027
  fitness: 1.8621414870839406
  from_initial:
    dx_mm: -14.001143707430563
    dy_mm: -3.322970826390836
    yaw_deg: 1.8635286199449002
  swing_mm: 4.254611402317592
- kind: translation
  direction_deg: 182.366
  chromosome:
  - 957d6d168a21d8425b5b587ce94d76
  dx_mm: -12.523475266190635
  dy_mm: -0.5174703412174706
  yaw_deg: 1.0176026360341373
  fitness: 2.444109855186055
  from_initial:
    dx_mm: -12.51704848038841
    dy_mm: 0.45950188294227673
    yaw_deg: 1.561688541046678
  swing_mm: 2.256324477221834
- kind: translation
  direction_deg: 179.716
  chromosome:
  - 956d7d168a2dd8425b5b585de94d76
  dx_mm: -13.448279666331487
  dy_mm: 0.06676145489975777
  yaw_deg: 0.7630078014280276
  fitness: 2.377715818719822
  from_initial:
    dx_mm: -13.768649570584143
    dy_mm: 0.28297691785116025
    yaw_deg: 0.6257101396031746
  swing_mm: 1.937633746716183
- kind: translation
  direction_deg: 167.691
  chromosome:
  - 4aabcea0aa726a99b9a4bae2fca956
  dx_mm: -12.707764992176914
  dy_mm: 2.772803966980076
  yaw_deg: -0.8996579662058215
  fitness: 2.8540735316009185
  from_initial:
    dx_mm: -11.864578963206043
    dy_mm: 2.6885350592291073
    yaw_deg: -1.2041092474734476
  swing_mm: 2.2550257434410788
- kind: translation
  direction_deg: 156.951
  chromosome:
  - a29174c376371362b299fc5441d4a3
  dx_mm: -13.523742038180458
  dy_mm: 5.754187587804683
  yaw_deg: -0.3867752101258337
  fitness: 2.544604883648955
  from_initial:
    dx_mm: -13.884247546817958
    dy_mm: 5.472984604857813
    yaw_deg: -0.7004384410596876
  swing_mm: 7.040868135878197
- kind: translation
  direction_deg: 150.241
  chromosome:
  - 6b9e9f109f721dbaef86ac2b1c9d5d
  dx_mm: -12.210354574135376
  dy_mm: 6.9812449736436015
  yaw_deg: 4.753459388818991
  fitness: 2.0849268661849107
  from_initial:
    dx_mm: -12.126379100957859
    dy_mm: 6.86658671431297
    yaw_deg: 4.614046002522458
  swing_mm: 7.884609090371078
- kind: translation
  direction_deg: 146.531
  chromosome:
  - 6a9e9f109f721dbaef86ac2b1c8d5d
  dx_mm: -13.711456737316945
  dy_mm: 9.064677505955613
  yaw_deg: 5.414058964817151
  fitness: 2.302335814381971
  from_initial:
    dx_mm: -13.814426302346169
    dy_mm: 9.011388679224533
    yaw_deg: 5.219863781098449
  swing_mm: 6.6220739524779395
- kind: translation
  direction_deg: 139.48
  chromosome:
  - f1ba7211f018e465c29885c383dcaa
  dx_mm: -12.968084949892443
  dy_mm: 11.083754310375141
  yaw_deg: 5.137906801608764
  fitness: 2.4311295336870304
  from_initial:
    dx_mm: -14.742610696392026
    dy_mm: 14.626332352885242
    yaw_deg: 6.142187504387703
  swing_mm: 2.506467064566319
- kind: translation
  direction_deg: 135.026
  chromosome:
  - be2c5c7602abfc9e4e2c79ca5f6c97
  dx_mm: -13.41436282286926
  dy_mm: 13.402034795569598
  yaw_deg: 0.5088843711714618
  fitness: 2.908594603263246
  from_initial:
    dx_mm: -13.680664877160636
    dy_mm: 13.655131586078026
    yaw_deg: 0.3761097534908217
  swing_mm: 6.22272635745508
- kind: translation
  direction_deg: 132.42
  chromosome:
  - 0376984b450a9644426f558eb55421
  dx_mm: -13.529516147382063
  dy_mm: 14.80651324499327
  yaw_deg: -0.1986959760434145
  fitness: 1.812046226019595
  from_initial:
    dx_mm: -13.738034831933998
    dy_mm: 14.227357424566621
    yaw_deg: -0.18578498098839544
  swing_mm: 2.8870656624309725
- kind: translation
  direction_deg: 128.736
  chromosome:
  - 139f5192d4421ec51a9ead6bd143d6
  dx_mm: -13.988725092523296
  dy_mm: 17.43855540032388
  yaw_deg: -0.07210442694904393
  fitness: 2.5148686661158206
  from_initial:
    dx_mm: -14.184965415432666
    dy_mm: 17.234553072880725
    yaw_deg: -0.06283436622771013
  swing_mm: 7.568746029603093
- kind: translation
  direction_deg: 121.785
  chromosome:
  - f1aa9702e11af66f9287c0e383cc9c
  dx_mm: -12.378099096814307
  dy_mm: 19.97543663123856
  yaw_deg: 4.494466268789282
  fitness: 2.736705674301767
  from_initial:
    dx_mm: -12.65624699342644
    dy_mm: 19.85988669452897
    yaw_deg: 4.466998670618268
  swing_mm: 3.0913673798229175
- kind: translation
  direction_deg: 124.6
  chromosome:
  - f0ba7201f028f467c28885b373dcad
  dx_mm: -13.9847665786149
  dy_mm: 20.27185044723911
  yaw_deg: 4.867864013969632
  fitness: 3.8439539010415342
  from_initial:
    dx_mm: -14.1037219347108
    dy_mm: 19.95936176564586
    yaw_deg: 5.31160136001132
  swing_mm: 3.8014107599656506
- kind: translation
  direction_deg: 119.855
  chromosome:
  - f0ab9503f11af65e8788b1e184cb9d
  dx_mm: -12.79959344903341
  dy_mm: 22.30008130766315
  yaw_deg: 4.149131754652737
  fitness: 2.4340356240137533
  from_initial:
    dx_mm: -12.81461658439549
    dy_mm: 21.671619913928822
    yaw_deg: 4.047024720139732
  swing_mm: 1.8270926593328995
- kind: translation
  direction_deg: 117.075
  chromosome:
  - f0aaa702e11af66f9287c0f293cd3e
  dx_mm: -12.833769068887388
  dy_mm: 25.106141372636714
  yaw_deg: 4.039583094429482
  fitness: 3.0197337062462264
  from_initial:
    dx_mm: -12.835359359524286
    dy_mm: 24.72301347058349
    yaw_deg: 3.966250202871375
  swing_mm: 3.5184111078777933
- kind: translation
  direction_deg: 116.491
  chromosome:
  - f0aaa702e11af66f8287c0e283cd3e
  dx_mm: -13.092735963823383
  dy_mm: 26.270525988351388
  yaw_deg: 4.290125367383368
  fitness: 2.965793545235265
  from_initial:
    dx_mm: -13.036197314730941
    dy_mm: 25.921508974988463
    yaw_deg: 4.256649547428639
  swing_mm: 3.907294219705224
- kind: translation
  direction_deg: 115.362
  chromosome:
  - a9b4a20605a0d6e8fc59c85667cc45
  dx_mm: -13.967329315182866
  dy_mm: 29.465316704001303
  yaw_deg: 3.622145087499896
  fitness: 9.00846392650414
  from_initial:
    dx_mm: -14.462472790117356
    dy_mm: 29.508053841617038
    yaw_deg: 3.599297739526459
  swing_mm: 9.201287474140168
- kind: translation
  direction_deg: 112.229
  chromosome:
  - f2aaac01e01cff6d0184d1ed95dc3c
  dx_mm: -12.502619679351923
  dy_mm: 30.592351931278536
  yaw_deg: 3.1748564686385077
  fitness: 2.5535367896177794
  from_initial:
    dx_mm: -12.519233789152805
    dy_mm: 31.124980788701592
    yaw_deg: 3.032611089665451
  swing_mm: 6.231016553833593
- kind: translation
  direction_deg: 112.002
  chromosome:
  - f2aaac01e01cff6d0184d1ed95dd3c
  dx_mm: -13.560299166403208
  dy_mm: 33.55990384875554
  yaw_deg: 3.42779187904336
  fitness: 3.1011633583957
  from_initial:
    dx_mm: -13.789472340489704
    dy_mm: 33.975788835446906
    yaw_deg: 3.2205100610645445
  swing_mm: 6.723508197813128
- kind: translation
  direction_deg: 111.473
  chromosome:
  - f0ba9303d10afd4ea085c0e4a3dd7c
  dx_mm: -13.771717385464516
  dy_mm: 35.01053143194622
  yaw_deg: 3.851462621320603
  fitness: 3.472747703547324
  from_initial:
    dx_mm: -13.643368782054305
    dy_mm: 35.27043616328536
    yaw_deg: 3.6205915417268657
  swing_mm: 7.142308575174927
- kind: translation
  direction_deg: 109.289
  chromosome:
  - f2a9ac02e01cff7d0184d1cd95fe3c
  dx_mm: -12.823957586466745
  dy_mm: 36.64132045183217
  yaw_deg: 3.975085514755291
  fitness: 4.149234346025952
  from_initial:
    dx_mm: -13.002737485878125
    dy_mm: 36.52200824061817
    yaw_deg: 3.8411772279305048
  swing_mm: 8.137439513967918
- kind: translation
  direction_deg: 109.167
  chromosome:
  - f2a9ac02e01cff7d0184d0cd95fe3c
  dx_mm: -13.446854387684464
  dy_mm: 38.68486928311267
  yaw_deg: 3.6076686393729185
  fitness: 4.094923930243961
  from_initial:
    dx_mm: -13.392580701670656
    dy_mm: 38.26883332735292
    yaw_deg: 3.441134678699439
  swing_mm: 8.159951867790816
- kind: translation
  direction_deg: 255.016
  chromosome:
  - 84d1cd95fd3ce2abac03e01dff7d00
  dx_mm: -10.251814020415136
  dy_mm: -38.30295774922941
  yaw_deg: 4.595304694295486
  fitness: 5.423636087076092
  from_initial:
    dx_mm: -10.737374936619787
    dy_mm: -38.036501085686446
    yaw_deg: 4.746427548095134
  swing_mm: 8.256176206468796
- kind: translation
  direction_deg: 252.641
  chromosome:
  - 85d16393de8cf0aa8402e119de7d72
  dx_mm: -11.345736526033523
  dy_mm: -36.294323746897334
  yaw_deg: 3.4222117273639796
  fitness: 2.763790659290281
  from_initial:
    dx_mm: -11.643122020461961
    dy_mm: -36.797987107735565
    yaw_deg: 3.3519870113845114
  swing_mm: 5.447354920726353
- kind: translation
  direction_deg: 253.107
  chromosome:
  - 85d16493de8cf0aa8403e119ed7d80
  dx_mm: -10.588446090158033
  dy_mm: -34.86515997253749
  yaw_deg: 3.278773592441568
  fitness: 2.7742919495020306
  from_initial:
    dx_mm: -10.75941091786017
    dy_mm: -34.88342472099683
    yaw_deg: 3.06687662245016
  swing_mm: 7.125113750875542
- kind: translation
  direction_deg: 252.328
  chromosome:
  - 85d16493deacf0aa8403e11aee7d80
  dx_mm: -10.236941354100741
  dy_mm: -32.13132575399455
  yaw_deg: 3.3897552772861497
  fitness: 3.2785699108645807
  from_initial:
    dx_mm: -10.42733757249633
    dy_mm: -31.946702989363043
    yaw_deg: 3.2186191829248876
  swing_mm: 7.47794914278999
- kind: translation
  direction_deg: 252.098
  chromosome:
  - 85e16493de8cf1aa8403e11aee7d81
  dx_mm: -10.301787211561845
  dy_mm: -31.891862398623744
  yaw_deg: 3.55540346709522
  fitness: 3.670574799976916
  from_initial:
    dx_mm: -10.539075349232101
    dy_mm: -32.46345369792801
    yaw_deg: 3.4580034821674803
  swing_mm: 7.496692537237989
- kind: translation
  direction_deg: 248.783
  chromosome:
  - 75d064a3de6bf0ba9404e10aed6881
  dx_mm: -11.06099295824791
  dy_mm: -28.491706337821274
  yaw_deg: 2.17486505183568
  fitness: 3.8965964627903027
  from_initial:
    dx_mm: -11.319368658080897
    dy_mm: -28.590400130111302
    yaw_deg: 2.2899460047133093
  swing_mm: 11.347222158242442
- kind: translation
  direction_deg: 249.554
  chromosome:
  - 85c074a3df7cf0ba9403e12aed6880
  dx_mm: -10.134336397227349
  dy_mm: -27.183009559001725
  yaw_deg: 2.7818547873428336
  fitness: 2.500792130094421
  from_initial:
    dx_mm: -10.322118674032886
    dy_mm: -26.705490486658945
    yaw_deg: 2.8651824323461588
  swing_mm: 10.32287076561934
- kind: translation
  direction_deg: 245.751
  chromosome:
  - 85d064a3de7cf0aa8303f11aed6980
  dx_mm: -11.101960861045495
  dy_mm: -24.646389023134777
  yaw_deg: 1.3097132794033808
  fitness: 3.1214968142912443
  from_initial:
    dx_mm: -11.222133468806396
    dy_mm: -24.20877708691033
    yaw_deg: 1.2980970391204218
  swing_mm: 8.074904031942841
- kind: translation
  direction_deg: 243.831
  chromosome:
  - 0f547a7b3462784e1e09a178fc0ee5
  dx_mm: -10.92475958081236
  dy_mm: -22.232755272938476
  yaw_deg: -3.5640728534656274
  fitness: 1.7957621056644866
  from_initial:
    dx_mm: -11.060450648579478
    dy_mm: -22.279531962265484
    yaw_deg: -3.7131659943901507
  swing_mm: 1.5862067543176395
- kind: translation
  direction_deg: 242.989
  chromosome:
  - 0f567f7c3364884e38099268ed0eb5
  dx_mm: -10.37183366327537
  dy_mm: -20.346601123154194
  yaw_deg: -2.5914974320214643
  fitness: 2.8204156218168146
  from_initial:
    dx_mm: -10.872015762164846
    dy_mm: -20.9114885794807
    yaw_deg: -2.654021572689232
  swing_mm: 5.518152391176473
- kind: translation
  direction_deg: 239.17
  chromosome:
  - fc60ae2ebc29627294e13ad66d3cbd
  dx_mm: -11.102420850469791
  dy_mm: -18.60209078036469
  yaw_deg: -0.9287490040743487
  fitness: 3.265621670342234
  from_initial:
    dx_mm: -11.198903280100545
    dy_mm: -18.364655888361998
    yaw_deg: -0.9905073547694008
  swing_mm: 11.419376529341399
- kind: translation
  direction_deg: 237.123
  chromosome:
  - fc60af2ebd29627294e13ad66d3cbd
  dx_mm: -10.688938958686972
  dy_mm: -16.537001280681377
  yaw_deg: -0.7282886209512396
  fitness: 3.174142337370637
  from_initial:
    dx_mm: -10.910584132522098
    dy_mm: -16.941573416185424
    yaw_deg: -0.7998494247982255
  swing_mm: 11.871373281948415
- kind: translation
  direction_deg: 231.273
  chromosome:
  - 33d2a4a29069d386351352c1a9fc67
  dx_mm: -11.707842395195211
  dy_mm: -14.599887019258695
  yaw_deg: -1.2405315127910002
  fitness: 2.899853267227128
  from_initial:
    dx_mm: -12.764313286974174
    dy_mm: -15.071461937773064
    yaw_deg: -1.439423395182825
  swing_mm: 7.935348001953711
- kind: translation
  direction_deg: 232.339
  chromosome:
  - fc89464aabce91aa636ab99ea4bbef
  dx_mm: -10.220881872976147
  dy_mm: -13.242933813911048
  yaw_deg: 0.23423470307078323
  fitness: 2.271202975341289
  from_initial:
    dx_mm: -10.641332733308351
    dy_mm: -12.967766402626427
    yaw_deg: -0.09652529973492589
  swing_mm: 2.3090971279294337
- kind: translation
  direction_deg: 223.845
  chromosome:
  - ec89464aabce90aa636ab99ea4bac6
  dx_mm: -10.892866304855783
  dy_mm: -10.462399305718227
  yaw_deg: 1.102023620775583
  fitness: 2.7921447043652385
  from_initial:
    dx_mm: -10.911337641597617
    dy_mm: -10.064448002731098
    yaw_deg: 0.8892298202694453
  swing_mm: 2.529409155956785
- kind: translation
  direction_deg: 220.637
  chromosome:
  - 849b98f0bb8101e118e564f18884b1
  dx_mm: -10.468769879085151
  dy_mm: -8.984421878510728
  yaw_deg: 3.938958122570541
  fitness: 3.1141491362408757
  from_initial:
    dx_mm: -10.827588867205991
    dy_mm: -9.607518838098278
    yaw_deg: 3.8373949136856718
  swing_mm: 6.249686099175803
- kind: translation
  direction_deg: 210.853
  chromosome:
  - 946160e362a26953d4e24510ef608d
  dx_mm: -11.847238564520303
  dy_mm: -7.0771998097985485
  yaw_deg: -4.664575036853861
  fitness: 3.0713415957421586
  from_initial:
    dx_mm: -12.319968896811865
    dy_mm: -7.643319220865854
    yaw_deg: -4.845334287426527
  swing_mm: 6.548567017046072
- kind: translation
  direction_deg: 205.428
  chromosome:
  - 5d6e9abe2b5c6603aadc9d4c3c89c8
  dx_mm: -11.331274795208401
  dy_mm: -5.387360579170192
  yaw_deg: 1.256927154200922
  fitness: 2.7064740543201125
  from_initial:
    dx_mm: -11.88994294653655
    dy_mm: -6.56264051761468
    yaw_deg: 1.1760271497064065
  swing_mm: 7.703559862202139
- kind: translation
  direction_deg: 193.129
  chromosome:
  - 83db9df0ab7513f129f56e8787bae3
  dx_mm: -10.803212898372049
  dy_mm: -2.519755477828431
  yaw_deg: 1.5857168444374914
  fitness: 3.363840412449633
  from_initial:
    dx_mm: -11.43727380212004
    dy_mm: -2.5632218084930583
    yaw_deg: 1.713320113485997
  swing_mm: 6.625884359912095
- kind: translation
  direction_deg: 189.534
  chromosome:
  - 956e7d149b25d3c15b5b487ded5d27
  dx_mm: -11.683418730988624
  dy_mm: -1.962249191770702
  yaw_deg: -0.2583972808395551
  fitness: 2.804062456696386
  from_initial:
    dx_mm: -9.231366974027193
    dy_mm: -2.274583127935168
    yaw_deg: -0.9985458916269733
  swing_mm: 3.7984567278586217
- kind: translation
  direction_deg: 179.011
  chromosome:
  - 93cc9bf0a98202f34af66d9877b1c3
  dx_mm: -11.653283642297241
  dy_mm: 0.20118195963746016
  yaw_deg: 0.06683859626223337
  fitness: 1.618821798964726
  from_initial:
    dx_mm: -10.783317393890488
    dy_mm: -0.13000848410316176
    yaw_deg: -0.023824644488755837
  swing_mm: 8.503404682439722
- kind: translation
  direction_deg: 168.49
  chromosome:
  - 7c2562784d1c0a9168dc0ed60f548a
  dx_mm: -10.808467645046814
  dy_mm: 2.2010480457884016
  yaw_deg: -0.8088125793248415
  fitness: 2.236109439683659
  from_initial:
    dx_mm: -10.643647166790482
    dy_mm: 1.9502654463101468
    yaw_deg: -0.8639091502600103
  swing_mm: 5.65205287226026
- kind: translation
  direction_deg: 159.825
  chromosome:
  - a29165c376371362b299fc5441c4a3
  dx_mm: -11.741733282770893
  dy_mm: 4.314298330632201
  yaw_deg: -0.556204064719362
  fitness: 2.7263516153105485
  from_initial:
    dx_mm: -11.338574729025233
    dy_mm: 4.945585567473619
    yaw_deg: -0.6929512696773641
  swing_mm: 7.641116099413618
- kind: translation
  direction_deg: 150.588
  chromosome:
  - 6b9e9f109f761dbaee86ac2b1c9d5d
  dx_mm: -11.665610150550094
  dy_mm: 6.576463529785727
  yaw_deg: 4.517671912372387
  fitness: 2.133134954104831
  from_initial:
    dx_mm: -11.227940874461705
    dy_mm: 6.411172148128202
    yaw_deg: 4.312248375362308
  swing_mm: 7.947021498681668
- kind: translation
  direction_deg: 140.474
  chromosome:
  - 4aabdc909a936ac9aeb4b9e4bd886a
  dx_mm: -10.565548918032874
  dy_mm: 8.71767731632409
  yaw_deg: 0.2096066687514182
  fitness: 3.9801934569254835
  from_initial:
    dx_mm: -10.368695209643153
    dy_mm: 8.767693084665103
    yaw_deg: 0.06905308812030177
  swing_mm: 6.399600447091412
- kind: translation
  direction_deg: 137.245
  chromosome:
  - be1b5c7603a8dc9d4d3c89c85d6e97
  dx_mm: -11.568679618474714
  dy_mm: 10.695745178429103
  yaw_deg: 1.0695197624705006
  fitness: 2.911043170528549
  from_initial:
    dx_mm: -11.593512126703613
    dy_mm: 10.48546393606242
    yaw_deg: 0.7974584805983468
  swing_mm: 7.369624976647984
- kind: translation
  direction_deg: 127.746
  chromosome:
  - 0386974b551a9644526f558eb55424
  dx_mm: -10.778059168705441
  dy_mm: 13.922201726583022
  yaw_deg: 0.028241522249979528
  fitness: 2.822097123676647
  from_initial:
    dx_mm: -10.894535209956619
    dy_mm: 13.173111475433023
    yaw_deg: 0.07707466436708031
  swing_mm: 2.7744887050427534
- kind: translation
  direction_deg: 127.545
  chromosome:
  - 0386964b551a9644526f558eb55424
  dx_mm: -11.010101661576286
  dy_mm: 14.325520703555389
  yaw_deg: -0.015701202556905325
  fitness: 2.5707509753725764
  from_initial:
    dx_mm: -10.167139218331432
    dy_mm: 12.52558116991301
    yaw_deg: 0.2244498708322077
  swing_mm: 2.594600676008796
- kind: translation
  direction_deg: 124.348
  chromosome:
  - 139f5192d4421ec51a9dad6bd143d6
  dx_mm: -11.20554667939805
  dy_mm: 16.397269210770403
  yaw_deg: 0.4103927195608913
  fitness: 3.0051277130998875
  from_initial:
    dx_mm: -11.726024482502826
    dy_mm: 16.427245198365085
    yaw_deg: 0.37967692129664327
  swing_mm: 7.743358383987833
- kind: translation
  direction_deg: 120.632
  chromosome:
  - f1aa9302e11af66f9287c0e283cc9c
  dx_mm: -11.700553672707326
  dy_mm: 19.759033944706676
  yaw_deg: 4.236237768452202
  fitness: 2.881771522726433
  from_initial:
    dx_mm: -12.042887377716216
    dy_mm: 19.715377628639352
    yaw_deg: 4.206488933556508
  swing_mm: 3.2316648273953446
- kind: translation
  direction_deg: 118.382
  chromosome:
  - f0ab8503f11af65e8788b1e184cb9f
  dx_mm: -11.085599106533346
  dy_mm: 20.51752306327245
  yaw_deg: 3.3763244487106316
  fitness: 2.1839301983611943
  from_initial:
    dx_mm: -11.132346247183955
    dy_mm: 20.064230045720173
    yaw_deg: 3.2937972944146163
  swing_mm: 1.7851603833599192
- kind: translation
  direction_deg: 115.683
  chromosome:
  - f0ab8503f11af65e8787b1e184cb9c
  dx_mm: -10.903108449194379
  dy_mm: 22.67219114758568
  yaw_deg: 3.5497736468847787
  fitness: 1.8122836700092322
  from_initial:
    dx_mm: -11.209005694771166
    dy_mm: 22.598646284266902
    yaw_deg: 3.6878132805880046
  swing_mm: 1.504282443850255
- kind: translation
  direction_deg: 113.674
  chromosome:
  - f0aa9702e11bf66f9287c0e283cd3e
  dx_mm: -10.973080674413453
  dy_mm: 25.02858025580626
  yaw_deg: 3.8259900491587455
  fitness: 3.0739697781137743
  from_initial:
    dx_mm: -11.213105638463558
    dy_mm: 24.66088239802781
    yaw_deg: 3.7969809509309043
  swing_mm: 4.077433898091863
- kind: translation
  direction_deg: 110.581
  chromosome:
  - f0aa9413e10afd5d8085c0f4a2df7c
  dx_mm: -10.270906733865194
  dy_mm: 27.352260343144014
  yaw_deg: 1.2063590875293673
  fitness: 3.5825216559854995
  from_initial:
    dx_mm: -10.648536104156257
    dy_mm: 28.038926540073746
    yaw_deg: 1.023433025085088
  swing_mm: 6.967619779074136
- kind: translation
  direction_deg: 111.104
  chromosome:
  - f0aaa413d10afc5e8085c0e4a2de7c
  dx_mm: -10.996327917550621
  dy_mm: 28.49201834120692
  yaw_deg: 1.9448386303350906
  fitness: 2.7820856610408176
  from_initial:
    dx_mm: -11.07502793288819
    dy_mm: 28.637053941523945
    yaw_deg: 1.7048413115671155
  swing_mm: 7.435406818202344
- kind: translation
  direction_deg: 110.984
  chromosome:
  - f0ba9413d10afd4d8085c0e4a3dd7c
  dx_mm: -11.69680695878409
  dy_mm: 30.496981727358033
  yaw_deg: 3.090443844919071
  fitness: 3.279962685741875
  from_initial:
    dx_mm: -11.759720317830455
    dy_mm: 30.547522396199838
    yaw_deg: 2.9095751699904597
  swing_mm: 7.322062768069786
- kind: translation
  direction_deg: 107.398
  chromosome:
  - f29aac01e01cff7d0184d2ed95de3c
  dx_mm: -10.607020976261202
  dy_mm: 33.85124850143532
  yaw_deg: 2.659340565523772
  fitness: 3.9163314771903113
  from_initial:
    dx_mm: -10.845184232911564
    dy_mm: 34.425914228141174
    yaw_deg: 2.623732202447418
  swing_mm: 6.695740074985019
- kind: translation
  direction_deg: 108.36
  chromosome:
  - f2a9ac12e01cff7d0184d1cd95fe3c
  dx_mm: -11.451687403481007
  dy_mm: 34.505460319336855
  yaw_deg: 3.2850512978552215
  fitness: 4.797371526653331
  from_initial:
    dx_mm: -11.48622993601896
    dy_mm: 34.54470532648269
    yaw_deg: 3.2114772119413924
  swing_mm: 8.136702314504673
- kind: translation
  direction_deg: 106.638
  chromosome:
  - f0aa9413e10bfe5d8075c0e4a3de7c
  dx_mm: -11.268257171740046
  dy_mm: 37.708198948109555
  yaw_deg: -0.3007622524179411
  fitness: 5.203805275760237
  from_initial:
    dx_mm: -11.604651389964209
    dy_mm: 37.52028004561496
    yaw_deg: -0.39221683094355175
  swing_mm: 7.973527848667131
- kind: translation
  direction_deg: 255.157
  chromosome:
  - 85d16393de8cf0aa8403e119ee7d80
  dx_mm: -9.641042731461514
  dy_mm: -36.37847617417209
  yaw_deg: 2.6244233287622736
  fitness: 2.824468873521449
  from_initial:
    dx_mm: -9.9173772379626
    dy_mm: -36.96393514625375
    yaw_deg: 2.5652690661853894
  swing_mm: 6.302216200026735
- kind: translation
  direction_deg: 255.547
  chromosome:
  - 85d16493ce8cf0aa8402e119ee7d80
  dx_mm: -9.10597222310102
  dy_mm: -35.32931207549476
  yaw_deg: 3.416057857132028
  fitness: 2.4899197102278423
  from_initial:
    dx_mm: -8.910836972957972
    dy_mm: -35.69964601188899
    yaw_deg: 2.8221951484793273
  swing_mm: 5.281453231146619
- kind: translation
  direction_deg: 254.012
  chromosome:
  - 85d16493de8bf0aa8412e119ee7d80
  dx_mm: -9.511428900592806
  dy_mm: -33.196120984823025
  yaw_deg: 3.5327190969274174
  fitness: 2.775961930778418
  from_initial:
    dx_mm: -9.864332856078477
    dy_mm: -33.641060147526346
    yaw_deg: 3.490785188442323
  swing_mm: 7.254990092104024
- kind: translation
  direction_deg: 255.505
  chromosome:
  - 85d06493de8cf0aa8403e11aed7d80
  dx_mm: -8.124825595810234
  dy_mm: -31.42724661032065
  yaw_deg: 3.2317265963654416
  fitness: 3.662947742328409
  from_initial:
    dx_mm: -8.703844158104713
    dy_mm: -31.555092902593355
    yaw_deg: 3.059362023999682
  swing_mm: 7.42908731260974
- kind: translation
  direction_deg: 254.143
  chromosome:
  - 85d06483de8cf0a99403e11bed4cd5
  dx_mm: -8.061096679058462
  dy_mm: -28.3790273660209
  yaw_deg: 2.3634034697715722
  fitness: 3.48571007242618
  from_initial:
    dx_mm: -7.947199122741805
    dy_mm: -28.472209868749893
    yaw_deg: 2.3407910678714576
  swing_mm: 9.574063728427738
- kind: translation
  direction_deg: 251.481
  chromosome:
  - 85d06493de7cf0aa9503e11aed6980
  dx_mm: -9.217704334614911
  dy_mm: -27.517819323734585
  yaw_deg: 3.8125284109292927
  fitness: 2.4219282579977808
  from_initial:
    dx_mm: -9.083923289002703
    dy_mm: -27.83011248148549
    yaw_deg: 3.7936576895116105
  swing_mm: 8.474471451166144
- kind: translation
  direction_deg: 248.671
  chromosome:
  - 75e064a2de7cf0ba9404e119ed6880
  dx_mm: -9.538253039529875
  dy_mm: -24.42826529190151
  yaw_deg: 1.2530343980566316
  fitness: 2.667438508481535
  from_initial:
    dx_mm: -9.66034079797776
    dy_mm: -24.28783803871518
    yaw_deg: 1.2889345273938022
  swing_mm: 11.059915151618693
- kind: translation
  direction_deg: 248.769
  chromosome:
  - 85d064a3de7cf0ba9403e319ec6a80
  dx_mm: -9.317042467993232
  dy_mm: -23.981989134070883
  yaw_deg: 3.587880845629356
  fitness: 3.2711050338872028
  from_initial:
    dx_mm: -9.330683657669143
    dy_mm: -23.765870808149767
    yaw_deg: 3.5503038293956335
  swing_mm: 9.509870593009005
- kind: translation
  direction_deg: 245.965
  chromosome:
  - 0f556a7c2473784e1d09a178fc0eb6
  dx_mm: -9.0310118347553
  dy_mm: -20.250595363844496
  yaw_deg: -2.4860997752372636
  fitness: 1.9205464043525413
  from_initial:
    dx_mm: -9.2006581313635
    dy_mm: -19.082533166087483
    yaw_deg: -2.597421384793063
  swing_mm: 1.7360997359504173
- kind: translation
  direction_deg: 246.692
  chromosome:
  - 0f557b7c2463784e1e0b9068fc1dd6
  dx_mm: -8.383734402928123
  dy_mm: -19.459257169121777
  yaw_deg: -2.8604679820243204
  fitness: 2.302450011851114
  from_initial:
    dx_mm: -8.3206223544758
    dy_mm: -19.237414559564243
    yaw_deg: -3.035613825385562
  swing_mm: 2.1658994753964396
- kind: translation
  direction_deg: 243.957
  chromosome:
  - 0f558b7c2562784e1c09907afc1ed6
  dx_mm: -8.305748266130848
  dy_mm: -16.997195925268734
  yaw_deg: -2.318180681330858
  fitness: 1.6200925608549224
  from_initial:
    dx_mm: -9.365178396349634
    dy_mm: -17.960759669745272
    yaw_deg: -2.7391469901656875
  swing_mm: 1.8496615819722086
- kind: translation
  direction_deg: 242.228
  chromosome:
  - 0f557d7c3365784d3c09a058ec0ec6
  dx_mm: -8.079425255949374
  dy_mm: -15.342274738170406
  yaw_deg: -1.9958132086627898
  fitness: 1.4903507284936448
  from_initial:
    dx_mm: -8.127758765773896
    dy_mm: -14.356545634176491
    yaw_deg: -2.144114916714488
  swing_mm: 2.265975714562541
- kind: translation
  direction_deg: 235.379
  chromosome:
  - fc89464aaace90aa645ab99ea4bac6
  dx_mm: -9.04459109255909
  dy_mm: -13.100464916059597
  yaw_deg: 0.01092259282102706
  fitness: 3.2474425418078248
  from_initial:
    dx_mm: -9.29778731227037
    dy_mm: -12.684693068478484
    yaw_deg: -0.3085146361953579
  swing_mm: 2.5263916411814646
- kind: translation
  direction_deg: 229.205
  chromosome:
  - fc89464aaace90aa646ab99ea4bac7
  dx_mm: -9.861380680039318
  dy_mm: -11.426503830839449
  yaw_deg: 0.8309069598696743
  fitness: 3.1813347650231174
  from_initial:
    dx_mm: -10.130917203539926
    dy_mm: -11.208985111573288
    yaw_deg: 0.5891154634668603
  swing_mm: 3.1011752947717066
- kind: translation
  direction_deg: 227.482
  chromosome:
  - 0f448d7c2452777a4c0f9a1dde1fef
  dx_mm: -8.130509926751381
  dy_mm: -8.867233538114048
  yaw_deg: -2.4328764631364717
  fitness: 2.9438508101477443
  from_initial:
    dx_mm: -8.5064522979529
    dy_mm: -8.468264293508982
    yaw_deg: -2.678933747950895
  swing_mm: 3.9302149790659624
- kind: translation
  direction_deg: 220.543
  chromosome:
  - 849ba8f0bb8101e118e564f18883b1
  dx_mm: -9.1584371542316
  dy_mm: -7.8338769989636265
  yaw_deg: 4.174495476101377
  fitness: 3.4185739448435246
  from_initial:
    dx_mm: -9.393812472388321
    dy_mm: -8.594550375347913
    yaw_deg: 4.161319681771667
  swing_mm: 6.680947125806881
- kind: translation
  direction_deg: 207.267
  chromosome:
  - b574311385c87c25b6a4664c6f64d3
  dx_mm: -8.798880581003054
  dy_mm: -4.5350182184558765
  yaw_deg: 0.897857884980824
  fitness: 1.6590307688579766
  from_initial:
    dx_mm: -9.009533051658618
    dy_mm: -4.941821261125497
    yaw_deg: 0.8525209973416887
  swing_mm: 1.4040937965332296
- kind: translation
  direction_deg: 195.113
  chromosome:
  - b574311385c87c25b6a4664c6f60d3
  dx_mm: -8.60756949414182
  dy_mm: -2.3246411653910837
  yaw_deg: 1.332734259175348
  fitness: 2.4415819694963248
  from_initial:
    dx_mm: -8.99931392821471
    dy_mm: -2.3340436237969002
    yaw_deg: 1.2557550486309923
  swing_mm: 2.3096828522835446
- kind: translation
  direction_deg: 184.802
  chromosome:
  - 6a928402a2d8a4c77225bea6e985dc
  dx_mm: -8.53720391626436
  dy_mm: -0.7172416666181141
  yaw_deg: -0.6801199749565766
  fitness: 2.409070671618631
  from_initial:
    dx_mm: -8.720777101476168
    dy_mm: -1.0298350835814214
    yaw_deg: -0.8081048934344324
  swing_mm: 8.284910926913446
- kind: translation
  direction_deg: 175.587
  chromosome:
  - 93ec9bf0a98202f34af66d9877b1c3
  dx_mm: -9.876350270234347
  dy_mm: 0.7621380301364395
  yaw_deg: 1.0709003829316226
  fitness: 1.6856507974515784
  from_initial:
    dx_mm: -9.237681075550157
    dy_mm: 0.682807420893319
    yaw_deg: 0.7010581677801051
  swing_mm: 8.514452486443028
- kind: translation
  direction_deg: 160.487
  chromosome:
  - 4a8bce909b2c6b993383da49ec7a37
  dx_mm: -8.991601863844654
  dy_mm: 3.1863235484410346
  yaw_deg: -0.6373633612117753
  fitness: 1.4332217193016408
  from_initial:
    dx_mm: -7.746536998213019
    dy_mm: 3.4962105634496328
    yaw_deg: -0.8547354297817722
  swing_mm: 1.3656980955142146
- kind: translation
  direction_deg: 152.603
  chromosome:
  - 4a8bce909b2c5b99b383da49ec7a37
  dx_mm: -9.071581553057573
  dy_mm: 4.7017227936760095
  yaw_deg: -0.7096065322880618
  fitness: 1.672970120355235
  from_initial:
    dx_mm: -9.009533046793385
    dy_mm: 4.941821245565394
    yaw_deg: -0.8525209987717888
  swing_mm: 1.3603053934939418
- kind: translation
  direction_deg: 140.66
  chromosome:
  - 4aabdc909aa36acaaeb4b9e4bd886a
  dx_mm: -9.367745421278816
  dy_mm: 7.678257723171079
  yaw_deg: 0.0500485051244172
  fitness: 4.04262774497828
  from_initial:
    dx_mm: -9.234150422786884
    dy_mm: 7.769739237573625
    yaw_deg: -0.08114516220060944
  swing_mm: 8.260966144240996
- kind: translation
  direction_deg: 138.515
  chromosome:
  - ca2b5c7611a8dc9d4d3c89ca5d6e97
  dx_mm: -9.542938239476584
  dy_mm: 8.438325640014192
  yaw_deg: -0.8657798299341583
  fitness: 2.727622476325083
  from_initial:
    dx_mm: -9.677087541015668
    dy_mm: 8.536651643190288
    yaw_deg: -0.9769341777034635
  swing_mm: 4.985977510975436
- kind: translation
  direction_deg: 132.871
  chromosome:
  - be2b5c7603a9fc9d6e2c79ca5d6f99
  dx_mm: -9.987790553025278
  dy_mm: 10.759148114310811
  yaw_deg: 1.4991804977169614
  fitness: 3.391763906469265
  from_initial:
    dx_mm: -9.442328512921085
    dy_mm: 11.100662480420285
    yaw_deg: 1.418798110757378
  swing_mm: 8.69494350029602
- kind: translation
  direction_deg: 125.899
  chromosome:
  - 139f5192e4421ec51a9d8d6bd143d6
  dx_mm: -9.591837915481424
  dy_mm: 13.251222406892326
  yaw_deg: 0.8423741382088714
  fitness: 2.7172861990531696
  from_initial:
    dx_mm: -9.43148996311708
    dy_mm: 12.641496979803314
    yaw_deg: 1.023043078337775
  swing_mm: 10.583323235078607
- kind: translation
  direction_deg: 122.888
  chromosome:
  - 139f5192e4521ec51a9d8d6bd143d6
  dx_mm: -9.112476092373988
  dy_mm: 14.092276338903734
  yaw_deg: 0.798126410397995
  fitness: 2.4813733574053236
  from_initial:
    dx_mm: -9.618032892149706
    dy_mm: 13.64094246230429
    yaw_deg: 0.7940182625488001
  swing_mm: 10.251045783108738
- kind: translation
  direction_deg: 116.572
  chromosome:
  - f0ab7503f129f56e8787b2e383db9d
  dx_mm: -8.429848643998827
  dy_mm: 16.85468044381005
  yaw_deg: 2.3561978607501994
  fitness: 1.4967520188272563
  from_initial:
    dx_mm: -8.949036596075272
    dy_mm: 16.720772305242534
    yaw_deg: 2.5665150921304307
  swing_mm: 3.0947449564860037
- kind: translation
  direction_deg: 116.904
  chromosome:
  - f0ab7503f129f56e8787b1e383db9d
  dx_mm: -9.534437687481294
  dy_mm: 18.79014180010475
  yaw_deg: 2.6355510870141012
  fitness: 1.4603931483949102
  from_initial:
    dx_mm: -9.771471610943355
    dy_mm: 18.389180329631643
    yaw_deg: 2.780957150681761
  swing_mm: 1.4004864182053252
- kind: translation
  direction_deg: 114.36
  chromosome:
  - f0aa9503f149f65e8787b1e283db8c
  dx_mm: -9.190816136382928
  dy_mm: 20.298480378426454
  yaw_deg: 2.5674239999591917
  fitness: 2.065090480631797
  from_initial:
    dx_mm: -9.200657832562731
    dy_mm: 19.082532972365485
    yaw_deg: 2.5974213382034983
  swing_mm: 1.8797887512322544
- kind: translation
  direction_deg: 112.839
  chromosome:
  - f0aa9702e21af66f9288c0e283cd3e
  dx_mm: -9.856069164899491
  dy_mm: 23.40182528759523
  yaw_deg: 3.86918004933647
  fitness: 2.526686669761224
  from_initial:
    dx_mm: -10.351946307515234
    dy_mm: 23.21500266764144
    yaw_deg: 3.9547378585196227
  swing_mm: 3.563599401096986
- kind: translation
  direction_deg: 110.653
  chromosome:
  - f0aa9413e10afd5c8085c0f4a2df7c
  dx_mm: -9.716022395003524
  dy_mm: 25.77716347539869
  yaw_deg: 1.3087391979312253
  fitness: 3.3488741989452437
  from_initial:
    dx_mm: -10.098210703505211
    dy_mm: 26.79749815267022
    yaw_deg: 1.11925066212008
  swing_mm: 7.025554933353309
- kind: translation
  direction_deg: 107.844
  chromosome:
  - f0aa9413d10aed4d8085c0e4a3dd7c
  dx_mm: -8.476299571229308
  dy_mm: 26.33185499721532
  yaw_deg: 3.176388451495791
  fitness: 3.1672194574025587
  from_initial:
    dx_mm: -8.138586783650744
    dy_mm: 26.135189786597515
    yaw_deg: 2.76660657469196
  swing_mm: 6.2427761375899635
- kind: translation
  direction_deg: 107.874
  chromosome:
  - f0aa9413d10afd4c8085c0e4a3dd7c
  dx_mm: -9.383866136126876
  dy_mm: 29.098226199598116
  yaw_deg: 2.4755943537471063
  fitness: 2.772993711459168
  from_initial:
    dx_mm: -9.58291428126843
    dy_mm: 29.627831529661265
    yaw_deg: 2.3547847177966763
  swing_mm: 6.073704742830175
- kind: translation
  direction_deg: 105.411
  chromosome:
  - f1ab9403e01aed5d7076d063a3dd6c
  dx_mm: -8.540606531588258
  dy_mm: 30.98262866857745
  yaw_deg: 1.5164793252633841
  fitness: 2.8735903460257597
  from_initial:
    dx_mm: -8.472877437453596
    dy_mm: 31.44435664818139
    yaw_deg: 1.326970843818229
  swing_mm: 8.956286990101638
- kind: translation
  direction_deg: 105.645
  chromosome:
  - f2a9ac02e01cfe7d0184d1cd96fe3c
  dx_mm: -9.14617455488346
  dy_mm: 32.65815993575242
  yaw_deg: 1.9872860694803003
  fitness: 4.0469688667135095
  from_initial:
    dx_mm: -9.22218816107539
    dy_mm: 32.69986450949699
    yaw_deg: 1.865899690239343
  swing_mm: 8.6848004049257
- kind: translation
  direction_deg: 102.66
  chromosome:
  - f0ab8503e02aed5d7076d063a3dd7c
  dx_mm: -8.016889657076003
  dy_mm: 35.68897396881816
  yaw_deg: 2.0183333987147725
  fitness: 3.1725083491704686
  from_initial:
    dx_mm: -8.430634032710806
    dy_mm: 36.58938609782474
    yaw_deg: 2.049559840521564
  swing_mm: 8.560327489938752
- kind: translation
  direction_deg: 104.612
  chromosome:
  - f0ab9403e01aed5d7076d063a3dd7c
  dx_mm: -9.41595497023736
  dy_mm: 36.11814189579859
  yaw_deg: 2.2220228700638307
  fitness: 3.3572238504717946
  from_initial:
    dx_mm: -9.661080176292137
    dy_mm: 36.42098730544283
    yaw_deg: 2.1316217683614367
  swing_mm: 8.960450756931099
- kind: translation
  direction_deg: 259.224
  chromosome:
  - 85b2c383dc9af0ba82027139fe5fa6
  dx_mm: -6.88149860386839
  dy_mm: -36.15705511574956
  yaw_deg: 3.2225622982943722
  fitness: 4.530681608040359
  from_initial:
    dx_mm: -6.984769670068444
    dy_mm: -36.193339844488136
    yaw_deg: 3.15946654363138
  swing_mm: 4.719207389936474
- kind: translation
  direction_deg: 257.407
  chromosome:
  - 84d1dd94df3cf2abab03e11cfe6d01
  dx_mm: -7.701850023870573
  dy_mm: -34.47527807237998
  yaw_deg: 4.289465051263377
  fitness: 3.259435164018946
  from_initial:
    dx_mm: -9.072683292711378
    dy_mm: -34.40522402685689
    yaw_deg: 4.008887578626566
  swing_mm: 6.153126570450142
- kind: translation
  direction_deg: 259.266
  chromosome:
  - 85d06693de8bf1aac403e10aed7d80
  dx_mm: -6.137293470824096
  dy_mm: -32.37615760915881
  yaw_deg: 4.5820977549735655
  fitness: 2.3957767258999696
  from_initial:
    dx_mm: -6.119369721592702
    dy_mm: -32.42189263423076
    yaw_deg: 4.47861631665138
  swing_mm: 6.621571380588459
- kind: translation
  direction_deg: 256.951
  chromosome:
  - 85d06493de8cf1aa8403e10aed7d80
  dx_mm: -7.251777174136455
  dy_mm: -31.288868180112303
  yaw_deg: 3.551844694063212
  fitness: 2.5856401374598055
  from_initial:
    dx_mm: -7.3128846135154575
    dy_mm: -31.47768115252178
    yaw_deg: 3.483953784913065
  swing_mm: 6.171083660046137
- kind: translation
  direction_deg: 257.708
  chromosome:
  - 85d06493dd8cf1aa8403e10aed7d80
  dx_mm: -6.447352038421625
  dy_mm: -29.589580903459865
  yaw_deg: 3.4371083831681517
  fitness: 2.376771101174075
  from_initial:
    dx_mm: -6.414043018841471
    dy_mm: -30.014447377508596
    yaw_deg: 3.4416346068182655
  swing_mm: 6.119287240952225
- kind: translation
  direction_deg: 255.284
  chromosome:
  - 85c074a3de7cf0ba9403e01aed6980
  dx_mm: -6.899021220571781
  dy_mm: -26.268172317564826
  yaw_deg: 3.9069666956229945
  fitness: 3.0480670561865923
  from_initial:
    dx_mm: -7.110278279985571
    dy_mm: -26.032175617795033
    yaw_deg: 3.8860758887056708
  swing_mm: 10.007918044595515
- kind: translation
  direction_deg: 255.365
  chromosome:
  - 85d16493d68cf0aa8403e119ed7d80
  dx_mm: -6.523315095030777
  dy_mm: -24.981001004476887
  yaw_deg: 2.6008429290520803
  fitness: 2.16950884313358
  from_initial:
    dx_mm: -6.603525931581499
    dy_mm: -24.907946271170736
    yaw_deg: 2.825959561553887
  swing_mm: 7.5918449659435545
- kind: translation
  direction_deg: 252.544
  chromosome:
  - 85d06483ce8cf0a99403e11bed4d80
  dx_mm: -7.470692730078874
  dy_mm: -23.7572583809337
  yaw_deg: 3.569504698789867
  fitness: 2.3754605326686944
  from_initial:
    dx_mm: -7.438884476559182
    dy_mm: -24.107916260704602
    yaw_deg: 3.4784828832855608
  swing_mm: 7.683081829581131
- kind: translation
  direction_deg: 253.467
  chromosome:
  - 7c31e383da8cf0aa9503f049f66e87
  dx_mm: -6.2639536187355525
  dy_mm: -21.10166874375976
  yaw_deg: 3.9883631741284633
  fitness: 2.7907305547289103
  from_initial:
    dx_mm: -6.565455942382927
    dy_mm: -21.34936436331052
    yaw_deg: 3.886476476176671
  swing_mm: 4.859251676403205
- kind: translation
  direction_deg: 251.247
  chromosome:
  - fd5d27956d7d167a44d841685b588d
  dx_mm: -6.141833839305132
  dy_mm: -18.090325824783164
  yaw_deg: 1.5681565694776234
  fitness: 2.294345945561562
  from_initial:
    dx_mm: -3.6631329851283687
    dy_mm: -15.87283061473747
    yaw_deg: -0.2727821447195366
  swing_mm: 1.9334298883340275
- kind: translation
  direction_deg: 245.492
  chromosome:
  - 0f557b7c2463784e1e0b9068fb1dd6
  dx_mm: -7.8159296060809496
  dy_mm: -17.14405035817309
  yaw_deg: -2.3909376954583217
  fitness: 1.8110226308482924
  from_initial:
    dx_mm: -8.148585473571787
    dy_mm: -16.986002583866398
    yaw_deg: -2.563257757977848
  swing_mm: 1.8611456609288066
- kind: translation
  direction_deg: 243.495
  chromosome:
  - 0f557c7c3472774e1d099088fc1eb6
  dx_mm: -7.737432945315772
  dy_mm: -15.515435665010902
  yaw_deg: -1.8391161861424452
  fitness: 1.3838371891523105
  from_initial:
    dx_mm: -8.336245387260096
    dy_mm: -16.519659550031648
    yaw_deg: -2.0176146111161946
  swing_mm: 2.205057290861975
- kind: translation
  direction_deg: 242.881
  chromosome:
  - 0f557c7c3453684e1c099068fc1ed6
  dx_mm: -6.837920994933372
  dy_mm: -13.351453269030909
  yaw_deg: -2.358256160909481
  fitness: 1.7738454479055545
  from_initial:
    dx_mm: -7.961242866633012
    dy_mm: -13.787519733494557
    yaw_deg: -2.720852996939395
  swing_mm: 1.823476961462346
- kind: translation
  direction_deg: 236.476
  chromosome:
  - 0f557d7c3365774d3c09a058ec0ec6
  dx_mm: -7.3972435389891
  dy_mm: -11.165672541262396
  yaw_deg: -1.7458245515890614
  fitness: 2.2983214605415103
  from_initial:
    dx_mm: -7.680286026655794
    dy_mm: -11.335880212280175
    yaw_deg: -1.9331360129266146
  swing_mm: 2.605391246627638
- kind: translation
  direction_deg: 232.506
  chromosome:
  - 0c8f396b8f9f108f721db2fb86a7ab
  dx_mm: -6.3137640238462325
  dy_mm: -8.230046512882755
  yaw_deg: 2.807980336127618
  fitness: 2.8004338696185482
  from_initial:
    dx_mm: -5.840534892446864
    dy_mm: -8.008281348013275
    yaw_deg: 2.4069546912791058
  swing_mm: 7.045578797106401
- kind: translation
  direction_deg: 230.41
  chromosome:
  - e975de6a829216b189a5b78127bda4
  dx_mm: -6.460002878306016
  dy_mm: -7.811674077524957
  yaw_deg: -1.4552458727689679
  fitness: 3.7260125278950205
  from_initial:
    dx_mm: -5.594704333850215
    dy_mm: -7.970734261019814
    yaw_deg: -1.52594705222733
  swing_mm: 4.933351641038234
- kind: translation
  direction_deg: 215.736
  chromosome:
  - 83ccacf0bb7105e028d465a38985c2
  dx_mm: -7.068924580400947
  dy_mm: -5.086248678972187
  yaw_deg: 2.579890791625872
  fitness: 2.9468896249117496
  from_initial:
    dx_mm: -7.600261818168954
    dy_mm: -5.603079988476968
    yaw_deg: 2.4937290805995262
  swing_mm: 6.663747467594722
- kind: translation
  direction_deg: 205.937
  chromosome:
  - 83ccabf0ab7205e028d465a38885c2
  dx_mm: -7.965071799448513
  dy_mm: -3.874069485304476
  yaw_deg: 1.8315784000883137
  fitness: 4.047687249077246
  from_initial:
    dx_mm: -8.506657941043935
    dy_mm: -4.3326841629745925
    yaw_deg: 1.531244511264804
  swing_mm: 6.166758840317187
- kind: translation
  direction_deg: 182.323
  chromosome:
  - f4b97201e028d365e07885c174db9b
  dx_mm: -6.762080308959947
  dy_mm: -0.27428241478423926
  yaw_deg: 1.6744026038303506
  fitness: 3.4967437151725314
  from_initial:
    dx_mm: -6.657351164800439
    dy_mm: -0.21227396372145843
    yaw_deg: 1.7750249129861855
  swing_mm: 3.7456107797509186
- kind: translation
  direction_deg: 167.787
  chromosome:
  - 4a8bce909b2c6b993383ca49ec7a37
  dx_mm: -6.821009935741121
  dy_mm: 1.4764161543136147
  yaw_deg: -0.7518249038193103
  fitness: 2.1797681615196858
  from_initial:
    dx_mm: -6.308959428586216
    dy_mm: 1.9488759653289032
    yaw_deg: -0.8502190203389113
  swing_mm: 1.9463691189193244
- kind: translation
  direction_deg: 154.406
  chromosome:
  - 4a8bce909b2c6b9b3283ca49ec7a37
  dx_mm: -7.7054501049090245
  dy_mm: 3.69082803764898
  yaw_deg: -0.7033466932590953
  fitness: 1.8998426273714724
  from_initial:
    dx_mm: -7.706390532458688
    dy_mm: 3.30394702963974
    yaw_deg: -1.0582360571038774
  swing_mm: 1.6751845207875633
- kind: translation
  direction_deg: 148.685
  chromosome:
  - f08a8303d128a56f8787a1e283cb9c
  dx_mm: -7.344881866658367
  dy_mm: 4.468417901601443
  yaw_deg: 1.98673084349429
  fitness: 3.0333335956965572
  from_initial:
    dx_mm: -7.599243870204525
    dy_mm: 4.524588300880487
    yaw_deg: 2.055784184124605
  swing_mm: 3.2348258836094876
- kind: translation
  direction_deg: 134.211
  chromosome:
  - f0ab7613f1a8e55e9787b2e383db9d
  dx_mm: -6.511232303355801
  dy_mm: 6.6930302650088125
  yaw_deg: 0.7285097085641066
  fitness: 2.798671392351777
  from_initial:
    dx_mm: -6.190729444318211
    dy_mm: 5.485531977422142
    yaw_deg: 0.6606205749233485
  swing_mm: 6.410417533204206
- kind: translation
  direction_deg: 126.866
  chromosome:
  - f370c6795854e24d04ef708d947060
  dx_mm: -6.371768883407338
  dy_mm: 8.496849815355663
  yaw_deg: -2.628995923487212
  fitness: 2.7634005559611916
  from_initial:
    dx_mm: -5.8405273359361445
    dy_mm: 8.008283018609268
    yaw_deg: -2.406950159967627
  swing_mm: 6.8357292586887874
- kind: translation
  direction_deg: 120.879
  chromosome:
  - f0aa8423e129f56f8789b1e283cb9d
  dx_mm: -6.536560562171779
  dy_mm: 10.930885997074904
  yaw_deg: 1.4771061874205202
  fitness: 2.9533730588866662
  from_initial:
    dx_mm: -6.785837270005686
    dy_mm: 9.878153981647731
    yaw_deg: 1.5826458056740813
  swing_mm: 4.8071139088467785
- kind: translation
  direction_deg: 118.041
  chromosome:
  - f0ab7513f129e56e8787b2e383db9d
  dx_mm: -6.868742633150481
  dy_mm: 12.896129172829758
  yaw_deg: 1.7416750238217298
  fitness: 2.1984967193439755
  from_initial:
    dx_mm: -7.295668695368752
    dy_mm: 12.793633808264817
    yaw_deg: 1.90897665622661
  swing_mm: 3.010641448147544
- kind: translation
  direction_deg: 113.611
  chromosome:
  - f0aa8403f229f44b9787b1e483fb9c
  dx_mm: -6.910775985276535
  dy_mm: 15.80997198752058
  yaw_deg: 3.785584474633911
  fitness: 1.9853112338269416
  from_initial:
    dx_mm: -7.064120904809384
    dy_mm: 15.155954305260463
    yaw_deg: 3.8100955830242658
  swing_mm: 5.220490401616191
- kind: translation
  direction_deg: 114.551
  chromosome:
  - f0aa8403f229f44b9787b1e483db9c
  dx_mm: -7.417727222904551
  dy_mm: 16.23874844098672
  yaw_deg: 2.199086563910739
  fitness: 2.0801134897427924
  from_initial:
    dx_mm: -7.874334722858121
    dy_mm: 15.845271283210984
    yaw_deg: 2.5949696396722652
  swing_mm: 2.0030167368576772
- kind: translation
  direction_deg: 113.255
  chromosome:
  - f0aa8403e229f46b9787b1e483db9c
  dx_mm: -7.753559622469934
  dy_mm: 18.042557508403995
  yaw_deg: 2.7064436005753714
  fitness: 2.756990217550701
  from_initial:
    dx_mm: -7.907451656303016
    dy_mm: 17.40825835332373
    yaw_deg: 2.877663436836955
  swing_mm: 2.5015002926522856
- kind: translation
  direction_deg: 107.911
  chromosome:
  - f09a9403e11aed6d8086c06493de7d
  dx_mm: -6.931066761407573
  dy_mm: 21.445454756015124
  yaw_deg: 4.053456273747756
  fitness: 2.9505057009894937
  from_initial:
    dx_mm: -6.856403658239632
    dy_mm: 20.8687999629922
    yaw_deg: 3.9261328851960386
  swing_mm: 8.488350852801208
- kind: translation
  direction_deg: 108.76
  chromosome:
  - f09a9413d10afd4d8085c0e493dd7c
  dx_mm: -7.677454750337441
  dy_mm: 22.604678087432312
  yaw_deg: 2.6115861099239943
  fitness: 1.6794374430391255
  from_initial:
    dx_mm: -7.701154718074373
    dy_mm: 22.586181047273787
    yaw_deg: 2.4592880606775807
  swing_mm: 5.687064923180964
- kind: translation
  direction_deg: 106.005
  chromosome:
  - f0aa9403e11aed5d8086d064a2de6c
  dx_mm: -7.233659928624467
  dy_mm: 25.21841582072103
  yaw_deg: 2.2959505507807147
  fitness: 2.8882474675690317
  from_initial:
    dx_mm: -7.4407596318436395
    dy_mm: 25.536606635494547
    yaw_deg: 1.8857578683619294
  swing_mm: 6.170901483901831
- kind: translation
  direction_deg: 103.439
  chromosome:
  - f0aa9403e11aed5d8086d064a3de6c
  dx_mm: -6.595775904518229
  dy_mm: 27.602670879423595
  yaw_deg: 2.7398506047206306
  fitness: 4.015475548953287
  from_initial:
    dx_mm: -6.431352233053264
    dy_mm: 27.65985678468815
    yaw_deg: 2.3596556096777164
  swing_mm: 6.3217150815032985
- kind: translation
  direction_deg: 104.459
  chromosome:
  - f0aa9403e01aed5d7086d063a3dd7c
  dx_mm: -7.306433882796815
  dy_mm: 28.33486132888585
  yaw_deg: 2.7960412431661634
  fitness: 4.126431538618925
  from_initial:
    dx_mm: -6.795569496802106
    dy_mm: 28.009245709807647
    yaw_deg: 2.6969039059896307
  swing_mm: 6.137566082847576
- kind: translation
  direction_deg: 101.45
  chromosome:
  - f0aa9001e13df54d828690adb2def8
  dx_mm: -6.657496361045991
  dy_mm: 32.86886898406799
  yaw_deg: 5.71617711438895
  fitness: 5.240874840464823
  from_initial:
    dx_mm: -6.854300702884683
    dy_mm: 32.55084159917686
    yaw_deg: 5.757481878095637
  swing_mm: 11.058576503949174
- kind: translation
  direction_deg: 101.935
  chromosome:
  - bb46ab82780b7bfbf2a9c0c783d59b
  - bb46ae9e4c6f33fc62a9c5c783d59b
  dx_mm: -7.991598391055014
  dy_mm: 37.80918956269312
  yaw_deg: 2.0039205771226882
  fitness: 6.608378638660714
  from_initial:
    dx_mm: -6.102444486519237
    dy_mm: 38.02986763244605
    yaw_deg: 1.5126044708430713
  swing_mm: 4.7419450406166845
- kind: translation
  direction_deg: 101.638
  chromosome:
  - 0f5d7b7c3462784e1d0b9058fd1ed6
  - 1f9eb56674aac45d295c2ef534a7d9
  dx_mm: -7.8269509494649405
  dy_mm: 38.003076390585775
  yaw_deg: -7.428097488264406
  fitness: 14.710828695151896
  from_initial:
    dx_mm: -7.412999851892543
    dy_mm: 38.61544771770581
    yaw_deg: -6.782983516815956
  swing_mm: 15.71679496500281
- kind: translation
  direction_deg: 263.085
  chromosome:
  - 5b875777cd048bb760170791e5f8fc
  dx_mm: -4.376407326686196
  dy_mm: -36.086948443031346
  yaw_deg: 4.576945617997962
  fitness: 4.535838965565791
  from_initial:
    dx_mm: -4.305590468230073
    dy_mm: -35.94589451144117
    yaw_deg: 4.356635452291673
  swing_mm: 6.850028599458523
- kind: translation
  direction_deg: 263.046
  chromosome:
  - 5b784777cd038bb760170791e5f8fb
  dx_mm: -4.315146270835389
  dy_mm: -35.376388413060695
  yaw_deg: 4.615054887068411
  fitness: 5.819178661721141
  from_initial:
    dx_mm: -3.5179836102186797
    dy_mm: -34.724419006198616
    yaw_deg: 4.513303102557267
  swing_mm: 9.163128787087532
- kind: translation
  direction_deg: 260.527
  chromosome:
  - 5b876777cd048bb760171791e5f8fc
  dx_mm: -5.6309027329786865
  dy_mm: -33.74777723210704
  yaw_deg: 3.9663838484636393
  fitness: 5.514369442029712
  from_initial:
    dx_mm: -5.481804726631775
    dy_mm: -34.32918571397025
    yaw_deg: 3.50710219907994
  swing_mm: 7.394577296367325
- kind: translation
  direction_deg: 259.58
  chromosome:
  - 87a1c383cc9af0aa8200f138ff5f27
  dx_mm: -5.785642588581911
  dy_mm: -31.46308511391249
  yaw_deg: 3.4204810295986956
  fitness: 2.8033424830266043
  from_initial:
    dx_mm: -6.171538580517153
    dy_mm: -32.04788859197843
    yaw_deg: 3.074655217591063
  swing_mm: 3.9963182737542584
- kind: translation
  direction_deg: 259.56
  chromosome:
  - 87b1c383cc9af0aa8200f139ff5f26
  dx_mm: -5.339455115062641
  dy_mm: -28.979323466283027
  yaw_deg: 3.5651381325782294
  fitness: 3.2501690545440285
  from_initial:
    dx_mm: -5.202971055473784
    dy_mm: -28.724110299858694
    yaw_deg: 3.718040974460139
  swing_mm: 4.086876836783394
- kind: translation
  direction_deg: 257.753
  chromosome:
  - 85d06493ce7cf0aa9d03e11aed6980
  dx_mm: -5.983455280511645
  dy_mm: -27.56603962743911
  yaw_deg: 4.67135916720499
  fitness: 1.8289028011189972
  from_initial:
    dx_mm: -6.087775428637137
    dy_mm: -27.574664985080403
    yaw_deg: 4.613275656085598
  swing_mm: 6.361112646450097
- kind: translation
  direction_deg: 260.92
  chromosome:
  - 87b1c383cc9af1aa8200f139ff5f16
  dx_mm: -4.082431746994375
  dy_mm: -25.54448267757902
  yaw_deg: 3.7220500443256945
  fitness: 3.0546247660512957
  from_initial:
    dx_mm: -3.8362194505986595
    dy_mm: -25.15042995599724
    yaw_deg: 3.9392560663975362
  swing_mm: 5.22977768727954
- kind: translation
  direction_deg: 256.556
  chromosome:
  - 85d06493d68cf0aa9403e11bed5d80
  dx_mm: -5.605020529444236
  dy_mm: -23.446952361091967
  yaw_deg: 2.308429363901856
  fitness: 2.0227472301758875
  from_initial:
    dx_mm: -5.746657324248274
    dy_mm: -23.26338101076186
    yaw_deg: 2.2926965640062487
  swing_mm: 8.18850519545364
- kind: translation
  direction_deg: 257.894
  chromosome:
  - 85b5e283cda9f0aa8713e139f66f96
  dx_mm: -4.324980517798256
  dy_mm: -20.16467028120661
  yaw_deg: 4.462655447966256
  fitness: 2.7983477673505024
  from_initial:
    dx_mm: -4.789092420218362
    dy_mm: -20.707366767130054
    yaw_deg: 4.123792852863605
  swing_mm: 7.310880742170785
- kind: translation
  direction_deg: 257.487
  chromosome:
  - e985dc6a928212a3b8a4a58238bea7
  dx_mm: -4.095946074508458
  dy_mm: -18.456492883077857
  yaw_deg: -0.8438022359013346
  fitness: 2.0703260936229237
  from_initial:
    dx_mm: -4.547669159948975
    dy_mm: -18.257624007976336
    yaw_deg: -0.7937021386763946
  swing_mm: 2.432313573074175
- kind: translation
  direction_deg: 251.475
  chromosome:
  - 0f567f6c3364884e38099268ed0eb5
  dx_mm: -5.8305399555123065
  dy_mm: -17.400504707022996
  yaw_deg: -0.8596940221344591
  fitness: 2.382530825725572
  from_initial:
    dx_mm: -6.3890953101321895
    dy_mm: -17.296174791723143
    yaw_deg: -0.8375567771982994
  swing_mm: 7.627013303377164
- kind: translation
  direction_deg: 254.201
  chromosome:
  - ed5d17956d7d149a27d741595b587d
  dx_mm: -4.225379778727429
  dy_mm: -14.93306509482434
  yaw_deg: 0.6224016849714148
  fitness: 2.6362109005455534
  from_initial:
    dx_mm: -5.244266119474919
    dy_mm: -15.461524951055623
    yaw_deg: 0.8345728164091998
  swing_mm: 2.131914962290643
- kind: translation
  direction_deg: 250.477
  chromosome:
  - e975da6a829216b289a4a79127bda4
  dx_mm: -4.364489018142711
  dy_mm: -12.309122339480698
  yaw_deg: -0.07029303249494563
  fitness: 1.661591065469041
  from_initial:
    dx_mm: -4.274109910436808
    dy_mm: -12.742657069393859
    yaw_deg: -0.05169730455475876
  swing_mm: 1.5394833809028476
- kind: translation
  direction_deg: 248.158
  chromosome:
  - e975da6a829616b289a4a79127bda4
  dx_mm: -4.60327218999526
  dy_mm: -11.484349629523706
  yaw_deg: -0.20168567173285462
  fitness: 1.812027614621645
  from_initial:
    dx_mm: -4.425598850196329
    dy_mm: -11.815733573593059
    yaw_deg: -0.1335146374912543
  swing_mm: 1.7258142297566832
- kind: translation
  direction_deg: 246.309
  chromosome:
  - e975de6a829216a08995b78127bda4
  dx_mm: -4.3099327773199345
  dy_mm: -9.822639720026537
  yaw_deg: -0.7684397306459523
  fitness: 1.9489561604187498
  from_initial:
    dx_mm: -3.771644184275612
    dy_mm: -9.901477594676646
    yaw_deg: -0.6788906409497084
  swing_mm: 2.7830667679204284
- kind: translation
  direction_deg: 240.605
  chromosome:
  - e875de6a829216c289a5b68127bda4
  dx_mm: -4.003524517748307
  dy_mm: -7.106622719371211
  yaw_deg: -0.4783495215314021
  fitness: 2.341265811038087
  from_initial:
    dx_mm: -3.3509501147028895
    dy_mm: -7.154572057979084
    yaw_deg: -0.42047324428458893
  swing_mm: 5.333331004654138
- kind: translation
  direction_deg: 233.431
  chromosome:
  - e875de6a829216c289a5b78127bda4
  dx_mm: -4.35682565425552
  dy_mm: -5.873140799807075
  yaw_deg: -1.1054805993821168
  fitness: 3.0109569094220276
  from_initial:
    dx_mm: -3.6930800136024646
    dy_mm: -5.79848196032575
    yaw_deg: -0.9828141504527985
  swing_mm: 7.031943962201157
- kind: translation
  direction_deg: 209.133
  chromosome:
  - 83ccabf1ab7205e029d475a38885c2
  dx_mm: -5.376887230281861
  dy_mm: -2.996845442742331
  yaw_deg: 1.7502239895910074
  fitness: 2.761935921861895
  from_initial:
    dx_mm: -5.874828017287646
    dy_mm: -3.2630622101716553
    yaw_deg: 1.43290411802189
  swing_mm: 7.249644935643368
- kind: translation
  direction_deg: 184.303
  chromosome:
  - 7c2562784d1c0a9169dc0dd60d548a
  dx_mm: -5.939772105889581
  dy_mm: -0.4468939716177588
  yaw_deg: -0.6208282343188152
  fitness: 3.3036736184418425
  from_initial:
    dx_mm: -6.111487507796311
    dy_mm: -0.5128924135517374
    yaw_deg: -0.835933963768303
  swing_mm: 6.134154138223736
- kind: translation
  direction_deg: 176.521
  chromosome:
  - 7c2562784d1c0a9169dc0ed60d548a
  dx_mm: -5.585981669492087
  dy_mm: 0.33955468991021864
  yaw_deg: -0.8478948108297463
  fitness: 3.53447878961321
  from_initial:
    dx_mm: -5.697242506424569
    dy_mm: 0.24063307478041313
    yaw_deg: -1.0084926199820723
  swing_mm: 5.90163313243082
- kind: translation
  direction_deg: 151.176
  chromosome:
  - 83f129f67e8688b1f283db9ef0af8e
  dx_mm: -4.744026053875958
  dy_mm: 2.610643551738238
  yaw_deg: 0.34596175025886533
  fitness: 2.040093841900976
  from_initial:
    dx_mm: -5.038103002374444
    dy_mm: 2.762746013336741
    yaw_deg: 0.1867073967101148
  swing_mm: 3.5421943289187148
- kind: translation
  direction_deg: 126.993
  chromosome:
  - f08a8403d129f56e8787b1e283cb9c
  dx_mm: -4.380589416376832
  dy_mm: 5.8147353109728925
  yaw_deg: 0.47258768900850245
  fitness: 2.4201162431510737
  from_initial:
    dx_mm: -5.107652059172723
    dy_mm: 6.203004633830516
    yaw_deg: 0.6529894385302614
  swing_mm: 2.9478600878587664
- kind: translation
  direction_deg: 131.987
  chromosome:
  - f370c6795944e24d20ff708d9470e0
  dx_mm: -5.687633271317185
  dy_mm: 6.319741464047604
  yaw_deg: -2.307836352058859
  fitness: 2.7292040370160833
  from_initial:
    dx_mm: -3.7758854717263137
    dy_mm: 5.647807404179439
    yaw_deg: -1.7323760129043788
  swing_mm: 8.065227368920345
- kind: translation
  direction_deg: 124.781
  chromosome:
  - f0bb7513f1a8e56e8787b2e383db9d
  dx_mm: -5.669688900625105
  dy_mm: 8.163362435080687
  yaw_deg: 0.940051702276264
  fitness: 2.8262043615742973
  from_initial:
    dx_mm: -5.312314401617022
    dy_mm: 5.574958616074931
    yaw_deg: 0.5980212232609925
  swing_mm: 8.775047361852101
- kind: translation
  direction_deg: 113.461
  chromosome:
  - 168a21d8431b5b3d2ee94d6e947d6d
  dx_mm: -4.802672146018162
  dy_mm: 11.065823148945327
  yaw_deg: 1.2157342302718073
  fitness: 2.954794140467177
  from_initial:
    dx_mm: -4.613079667492977
    dy_mm: 11.03469019807284
    yaw_deg: 0.7361774417199053
  swing_mm: 2.7915031019683605
- kind: translation
  direction_deg: 107.053
  chromosome:
  - 883e3c199268dd0db50f557d7c2364
  dx_mm: -4.163741263111024
  dy_mm: 13.574257077396325
  yaw_deg: -2.1850716975461504
  fitness: 5.134487260871623
  from_initial:
    dx_mm: -4.479789800527405
    dy_mm: 14.334592656169152
    yaw_deg: -2.4008204324767775
  swing_mm: 5.893071251000985
- kind: translation
  direction_deg: 107.035
  chromosome:
  - f4ba1503e11aed6d8085d074a3de7c
  dx_mm: -4.47299583333562
  dy_mm: 14.59828224860981
  yaw_deg: 1.353575053903701
  fitness: 2.6001896308891306
  from_initial:
    dx_mm: -4.059318836367961
    dy_mm: 13.604897154724824
    yaw_deg: 0.7098987556865514
  swing_mm: 9.209814316366616
- kind: translation
  direction_deg: 109.02
  chromosome:
  - f4ba1503e11aed6d8185d064a3de7c
  dx_mm: -5.662397358183143
  dy_mm: 16.42642288360193
  yaw_deg: 1.095426596995035
  fitness: 3.0844810550687414
  from_initial:
    dx_mm: -5.164736897241891
    dy_mm: 14.801604430762472
    yaw_deg: 0.24226374019935193
  swing_mm: 8.4468613155631
- kind: translation
  direction_deg: 103.357
  chromosome:
  - 167a23c741585b5a7ded5c47956d7d
  dx_mm: -4.399847140987838
  dy_mm: 18.530473712916788
  yaw_deg: 1.153578530774292
  fitness: 2.230785727354275
  from_initial:
    dx_mm: -4.547577398286054
    dy_mm: 18.25765432441593
    yaw_deg: 0.7937313352762682
  swing_mm: 2.5028421927006583
- kind: translation
  direction_deg: 101.393
  chromosome:
  - 784d1c0a9178fc1ed60f557b7c2464
  dx_mm: -4.118075103571351
  dy_mm: 20.43695657623826
  yaw_deg: -2.6147743979148355
  fitness: 2.939403620196721
  from_initial:
    dx_mm: -3.770375216106609
    dy_mm: 21.437716726558445
    yaw_deg: -2.9167584407731115
  swing_mm: 2.9278904502296292
- kind: translation
  direction_deg: 102.646
  chromosome:
  - 884e3c099268fc0eb50f567d7c3374
  dx_mm: -5.141901380281221
  dy_mm: 22.917314208739455
  yaw_deg: -2.6925004034763074
  fitness: 2.271431168794301
  from_initial:
    dx_mm: -5.2427815756475304
    dy_mm: 23.254759233147222
    yaw_deg: -2.7193150653021445
  swing_mm: 5.4886698455006675
- kind: translation
  direction_deg: 101.533
  chromosome:
  - 884e3c0292e9fd0eb50f567d7c3364
  dx_mm: -5.280951511457518
  dy_mm: 25.88024123350037
  yaw_deg: -3.708324449297591
  fitness: 2.1544822057403494
  from_initial:
    dx_mm: -6.033363602798759
    dy_mm: 26.61345119717127
    yaw_deg: -3.9255362549207393
  swing_mm: 5.55508238169848
- kind: translation
  direction_deg: 101.416
  chromosome:
  - 884e3c0292e9fd0eb50f548eb54423
  dx_mm: -5.520216332903322
  dy_mm: 27.338603527092424
  yaw_deg: -4.143555283327835
  fitness: 1.7351303348194433
  from_initial:
    dx_mm: -6.132635222786462
    dy_mm: 30.149539547138765
    yaw_deg: -4.33657362660819
  swing_mm: 11.781196635863163
- kind: translation
  direction_deg: 101.118
  chromosome:
  - f0aa9403e11aed6d8086d0558e9fbd
  dx_mm: -5.5406170464681495
  dy_mm: 28.19455814331782
  yaw_deg: 0.5140392666487561
  fitness: 11.126181386721646
  from_initial:
    dx_mm: -5.492925284896142
    dy_mm: 28.52386222717586
    yaw_deg: 0.5689249691155085
  swing_mm: 26.092303863404783
- kind: translation
  direction_deg: 100.35
  chromosome:
  - 884e3c0192e9fd0eb50f548eb54423
  dx_mm: -5.736358356272839
  dy_mm: 31.410757160674216
  yaw_deg: -2.600986897873878
  fitness: 1.3958042793217298
  from_initial:
    dx_mm: -5.14847651336667
    dy_mm: 31.354846321227626
    yaw_deg: -2.9426831855515685
  swing_mm: 11.781447098573132
- kind: translation
  direction_deg: 99.019
  chromosome:
  - a378a90a0603e9f86d84389d9831ea
  dx_mm: -5.203389812096635
  dy_mm: 32.782133906861446
  yaw_deg: -4.593242754609539
  fitness: 6.402354297149823
  from_initial:
    dx_mm: -5.1324064436996455
    dy_mm: 32.72252356834984
    yaw_deg: -4.7726107974795955
  swing_mm: 6.887544167624384
- kind: translation
  direction_deg: 96.82
  chromosome:
  - a377a9190603ebf86d74389d9832fa
  dx_mm: -4.124433021926704
  dy_mm: 34.48748495022877
  yaw_deg: -4.211621596256533
  fitness: 5.108230359940855
  from_initial:
    dx_mm: -4.389218579686285
    dy_mm: 34.528278935123815
    yaw_deg: -4.3032914831398905
  swing_mm: 8.505086025750803
- kind: translation
  direction_deg: 98.589
  chromosome:
  - 3c0abcd07e07396fed6d51969aa28c
  - a80af4d07ed4395def7555b49a931e
  dx_mm: -5.734968237675014
  dy_mm: 37.96899626724304
  yaw_deg: 0.9839648784130213
  fitness: 14.239848776320251
  from_initial:
    dx_mm: -6.197584984083691
    dy_mm: 38.510111613224524
    yaw_deg: 0.9752344020401593
  swing_mm: 12.590630068014454
- kind: translation
  direction_deg: 98.169
  chromosome:
  - 3c0ab8d07e07396fed6d51969aa28c
  - a80af4d07ed4395def7555b49a931e
  dx_mm: -5.504135711149491
  dy_mm: 38.34089297534614
  yaw_deg: 1.1531120343772234
  fitness: 14.141104458566213
  from_initial:
    dx_mm: -6.080770525525921
    dy_mm: 38.86276067125664
    yaw_deg: 1.186508395051158
  swing_mm: 12.510510539469932
- kind: translation
  direction_deg: 264.837
  chromosome:
  - 5b885777cd048bb750170791f5f8fc
  dx_mm: -3.5374114791418783
  dy_mm: -39.14632344703477
  yaw_deg: 3.2904523853146914
  fitness: 3.1704807054718014
  from_initial:
    dx_mm: -3.512883128364112
    dy_mm: -39.26240521060051
    yaw_deg: 3.1695188375499064
  swing_mm: 7.852191770165105
- kind: translation
  direction_deg: 266.144
  chromosome:
  - 5b885777cd048bb760170791e5f8fc
  dx_mm: -2.4537067891467337
  dy_mm: -36.40401167764827
  yaw_deg: 4.234369134927446
  fitness: 3.0849141527736044
  from_initial:
    dx_mm: -2.509573671487797
    dy_mm: -36.10052465938389
    yaw_deg: 4.055045258013875
  swing_mm: 6.9912648316013035
- kind: translation
  direction_deg: 264.621
  chromosome:
  - 5b784777cd048bb760170791e5f8fc
  dx_mm: -3.256319167294679
  dy_mm: -34.581355051399804
  yaw_deg: 4.731846328300706
  fitness: 3.2586489553521645
  from_initial:
    dx_mm: -3.3491842852462606
    dy_mm: -34.42853909140514
    yaw_deg: 4.554720560671365
  swing_mm: 8.8460014557764
- kind: translation
  direction_deg: 264.234
  chromosome:
  - 5b885777cd048bb762161890e5f8fc
  dx_mm: -3.3014584085088456
  dy_mm: -32.69394873335473
  yaw_deg: 3.4780758627564508
  fitness: 3.488827377045448
  from_initial:
    dx_mm: -3.3178384988613665
    dy_mm: -31.966230981791696
    yaw_deg: 3.2316525992280223
  swing_mm: 7.698755324562681
- kind: translation
  direction_deg: 266.351
  chromosome:
  - 5b784777cd048bb760270791e5f8fc
  dx_mm: -2.0244565884792207
  dy_mm: -31.74647758683042
  yaw_deg: 4.205771878925802
  fitness: 2.7345677082973925
  from_initial:
    dx_mm: -2.1546844577058906
    dy_mm: -31.568644142130715
    yaw_deg: 4.072882738128372
  swing_mm: 8.75871016553886
- kind: translation
  direction_deg: 264.487
  chromosome:
  - 5b885677cd048bb762261890e5f8fb
  dx_mm: -2.791296763754027
  dy_mm: -28.921382350427805
  yaw_deg: 3.1267538934695676
  fitness: 2.9353579325638917
  from_initial:
    dx_mm: -2.870287149950779
    dy_mm: -28.51783172758
    yaw_deg: 2.908697493751369
  swing_mm: 6.816757686085726
- kind: translation
  direction_deg: 263.034
  chromosome:
  - 87b2c383dc9af0aa8202f139fe5fa6
  dx_mm: -3.205734197690573
  dy_mm: -26.237043946322597
  yaw_deg: 3.3422822570810315
  fitness: 2.677320986024158
  from_initial:
    dx_mm: -3.5917002121959016
    dy_mm: -24.17636800022999
    yaw_deg: 3.0085172881360105
  swing_mm: 3.396659237879963
- kind: translation
  direction_deg: 263.731
  chromosome:
  - 87b1e383cb9df0aa8401e12af66f77
  dx_mm: -2.7590569710987416
  dy_mm: -25.11472479950915
  yaw_deg: 4.253624050755385
  fitness: 2.30797990833423
  from_initial:
    dx_mm: -3.12949498232315
    dy_mm: -25.597318957618583
    yaw_deg: 4.059456029269088
  swing_mm: 3.295496742218298
- kind: translation
  direction_deg: 260.694
  chromosome:
  - 87b1e283cda9f0aa8603e129f66f96
  dx_mm: -3.62183855540668
  dy_mm: -22.10382158281279
  yaw_deg: 3.8221580518188407
  fitness: 2.478156595373002
  from_initial:
    dx_mm: -3.5503928567760714
    dy_mm: -21.713654350967648
    yaw_deg: 3.6593826672822076
  swing_mm: 2.8810470118847675
- kind: translation
  direction_deg: 260.6
  chromosome:
  - 88b1e383da8cf0aa9503f049f66e87
  dx_mm: -3.4699817975576837
  dy_mm: -20.96107845498384
  yaw_deg: 2.9033204323177237
  fitness: 2.0755854535454814
  from_initial:
    dx_mm: -3.1886104547686758
    dy_mm: -21.05317435185528
    yaw_deg: 2.7680085265941723
  swing_mm: 1.7545973909695187
- kind: translation
  direction_deg: 262.556
  chromosome:
  - 87b2c383cc9af0aa8212f139f65fa6
  dx_mm: -2.358106784384514
  dy_mm: -18.047474929699156
  yaw_deg: 2.597119810282204
  fitness: 2.023379914001647
  from_initial:
    dx_mm: -2.482736309252124
    dy_mm: -17.912022785461136
    yaw_deg: 2.3181352215486557
  swing_mm: 2.1637521962520694
- kind: translation
  direction_deg: 260.783
  chromosome:
  - 88b1e283cb8df0aa8303e149f66f77
  dx_mm: -2.777443086809626
  dy_mm: -17.116850416483153
  yaw_deg: 2.123080083831824
  fitness: 1.6695169682213753
  from_initial:
    dx_mm: -2.9658474009477356
    dy_mm: -18.264607766882836
    yaw_deg: 2.0176153319678183
  swing_mm: 2.1528920474825446
- kind: translation
  direction_deg: 258.93
  chromosome:
  - 88b1e283cb8df0aa8303e249f66f77
  dx_mm: -2.8119203197570597
  dy_mm: -14.372912183358638
  yaw_deg: 1.7371703473616047
  fitness: 1.7368245365363606
  from_initial:
    dx_mm: -3.3403258140612935
    dy_mm: -17.536070344926248
    yaw_deg: 1.7687547647306412
  swing_mm: 3.173439826505825
- kind: translation
  direction_deg: 260.259
  chromosome:
  - e94d76957d6d168a10d8425b5b587e
  dx_mm: -2.176844886767618
  dy_mm: -12.680313310281177
  yaw_deg: 0.25130886544899655
  fitness: 1.8583336075719088
  from_initial:
    dx_mm: -2.757659795244209
    dy_mm: -12.260654012764844
    yaw_deg: -0.05168873524521625
  swing_mm: 1.604015181358167
- kind: translation
  direction_deg: 256.457
  chromosome:
  - f9459f6a829215b299a3c3d127bca4
  dx_mm: -2.879862833855001
  dy_mm: -11.955762584803786
  yaw_deg: -0.6272615832270643
  fitness: 2.1798650322686624
  from_initial:
    dx_mm: -3.0894639107758186
    dy_mm: -12.186690848265352
    yaw_deg: -0.7958864291414993
  swing_mm: 2.0471611989297958
- kind: translation
  direction_deg: 248.811
  chromosome:
  - ed1ec60e05797c3256684e1d499069
  dx_mm: -3.3406726398029605
  dy_mm: -8.617890028676063
  yaw_deg: -1.1925786866884844
  fitness: 1.2731863123870488
  from_initial:
    dx_mm: -2.6527075019294126
    dy_mm: -8.863113855778863
    yaw_deg: -1.5275825983375695
  swing_mm: 2.651283297706146
- kind: translation
  direction_deg: 250.612
  chromosome:
  - f9559f6a829316b299a4c3d127bca4
  dx_mm: -2.768967275508671
  dy_mm: -7.868119642636553
  yaw_deg: -0.6364976115273004
  fitness: 2.5219410765518373
  from_initial:
    dx_mm: -2.923993452923465
    dy_mm: -8.060104634166644
    yaw_deg: -0.5403950437543704
  swing_mm: 5.071376211497397
- kind: translation
  direction_deg: 232.15
  chromosome:
  - 0f757b7c3463784e1d099078fc2ed6
  dx_mm: -3.9593089655805223
  dy_mm: -5.095173796559013
  yaw_deg: -0.1822910714685779
  fitness: 2.2973672341013036
  from_initial:
    dx_mm: -3.761966560242801
    dy_mm: -4.21446322759129
    yaw_deg: -0.126230713477921
  swing_mm: 3.651988381778868
- kind: translation
  direction_deg: 221.72
  chromosome:
  - 83ccabf1ab7205e028d465a38885c2
  dx_mm: -3.8188474005338184
  dy_mm: -3.404850796712992
  yaw_deg: 1.2282439748460416
  fitness: 3.974712611938975
  from_initial:
    dx_mm: -4.822289300642
    dy_mm: -3.871020245100537
    yaw_deg: 0.9776389624472419
  swing_mm: 7.171469279273347
- kind: translation
  direction_deg: 138.008
  chromosome:
  - f0ab7513f1a8e56e8787b2e383db9d
  dx_mm: -3.8029937548682513
  dy_mm: 3.4232894377631746
  yaw_deg: 0.262134391473979
  fitness: 3.5299977711370563
  from_initial:
    dx_mm: -3.759148525985007
    dy_mm: 3.0454203096958916
    yaw_deg: 0.15256773327869966
  swing_mm: 10.19473892772837
- kind: translation
  direction_deg: 125.565
  chromosome:
  - f0ab7523f1a8e56e8787b3e383db9d
  dx_mm: -3.368180300208664
  dy_mm: 4.710702800525319
  yaw_deg: 0.22512042689895978
  fitness: 2.500278048425162
  from_initial:
    dx_mm: -2.8026226211368575
    dy_mm: 2.3484399308464403
    yaw_deg: 0.11504412891203263
  swing_mm: 9.444965425146865
- kind: translation
  direction_deg: 117.504
  chromosome:
  - e360c2785944e24d20fe708d9470b0
  dx_mm: -3.663117184608131
  dy_mm: 7.035452846114176
  yaw_deg: -1.6653437192881113
  fitness: 2.5440771663650112
  from_initial:
    dx_mm: -5.114656562424457
    dy_mm: 6.648579928870194
    yaw_deg: -1.801985158961542
  swing_mm: 8.26892369238362
- kind: translation
  direction_deg: 103.133
  chromosome:
  - 16b09aa4c3d127bca4f9559d6a8292
  dx_mm: -2.023564700293077
  dy_mm: 8.673134128378386
  yaw_deg: -0.061338525586521364
  fitness: 2.095960201816003
  from_initial:
    dx_mm: -2.7319498483884166
    dy_mm: 8.379725307745192
    yaw_deg: -0.42071191227659044
  swing_mm: 5.0883436577125885
- kind: translation
  direction_deg: 105.502
  chromosome:
  - 16b289a4a78127bda4e975de6a8292
  dx_mm: -3.3028034383014333
  dy_mm: 11.908187273330427
  yaw_deg: -0.7179512921805042
  fitness: 2.761757503448709
  from_initial:
    dx_mm: -3.4095155339789676
    dy_mm: 12.259002214415965
    yaw_deg: -0.9797904295239648
  swing_mm: 2.5508010838635276
- kind: translation
  direction_deg: 102.641
  chromosome:
  - 883e2c099268fd0cb70f567d7c3324
  dx_mm: -2.9805370535957847
  dy_mm: 13.28950970981823
  yaw_deg: -2.327416709470152
  fitness: 2.7061594656603356
  from_initial:
    dx_mm: -3.367800119785468
    dy_mm: 14.054192124129608
    yaw_deg: -2.460459103456719
  swing_mm: 7.923658659526947
- kind: translation
  direction_deg: 99.779
  chromosome:
  - 793d1c0a9178ec0ed60f567b7c2464
  dx_mm: -2.508580849571476
  dy_mm: 14.554228094786316
  yaw_deg: -2.0568297487001193
  fitness: 2.0645261206285523
  from_initial:
    dx_mm: -2.6171584795286122
    dy_mm: 14.794448142897288
    yaw_deg: -2.0956124178004747
  swing_mm: 4.31229740233706
- kind: translation
  direction_deg: 100.529
  chromosome:
  - 793d1c0a9178ec1ed60f567b7c2464
  dx_mm: -3.235615617308554
  dy_mm: 17.407895233944043
  yaw_deg: -2.4778158753953394
  fitness: 2.026456115950363
  from_initial:
    dx_mm: -3.3571654269866835
    dy_mm: 17.380593673480064
    yaw_deg: -2.5302666912518896
  swing_mm: 4.312268848218345
- kind: translation
  direction_deg: 100.316
  chromosome:
  - 793d1c0a9178ec1ed60f557b7c2463
  dx_mm: -3.6339577073886185
  dy_mm: 19.96379118835135
  yaw_deg: -2.9897824244197784
  fitness: 1.8051944444593988
  from_initial:
    dx_mm: -3.379110406290305
    dy_mm: 20.740269524505003
    yaw_deg: -3.384086694792824
  swing_mm: 3.878876585444061
- kind: translation
  direction_deg: 99.359
  chromosome:
  - 784e1d099069fc1ed60f55797c3256
  dx_mm: -3.5599642292504265
  dy_mm: 21.598819024184124
  yaw_deg: -3.5563729621616798
  fitness: 2.810637662167389
  from_initial:
    dx_mm: -3.5521107404689234
    dy_mm: 21.730605872097744
    yaw_deg: -3.6636317611132543
  swing_mm: 3.2167625953682637
- kind: translation
  direction_deg: 98.581
  chromosome:
  - 784e1d099069fc0ed40f555a7c3256
  dx_mm: -3.5593512863180132
  dy_mm: 23.58770031716213
  yaw_deg: -3.5609020291714137
  fitness: 2.4187161648986546
  from_initial:
    dx_mm: -3.435518001755566
    dy_mm: 23.87530927432518
    yaw_deg: -3.699236847566252
  swing_mm: 3.349277251901907
- kind: translation
  direction_deg: 97.134
  chromosome:
  - 784e1d099069fc0ed60f55597c3256
  dx_mm: -3.067561960187844
  dy_mm: 24.508960067942827
  yaw_deg: -4.0429007206991905
  fitness: 2.481663244937293
  from_initial:
    dx_mm: -3.502261418915253
    dy_mm: 24.88255452186353
    yaw_deg: -4.000247067094609
  swing_mm: 3.152031054973884
- kind: translation
  direction_deg: 95.327
  chromosome:
  - 784e1d099178fe1de60f547b7c3462
  dx_mm: -2.526583714939112
  dy_mm: 27.094536614322315
  yaw_deg: -4.894293111090844
  fitness: 2.7906028392063975
  from_initial:
    dx_mm: -2.655619651355746
    dy_mm: 27.37253915128069
    yaw_deg: -4.841714911847103
  swing_mm: 2.4877464980292308
- kind: translation
  direction_deg: 94.831
  chromosome:
  - 784e1e099287fe1dd60f545b7c3461
  dx_mm: -2.4733592973727676
  dy_mm: 29.267281663528344
  yaw_deg: -5.266422498577187
  fitness: 2.658680369630461
  from_initial:
    dx_mm: -2.4448276857546145
    dy_mm: 29.20565915565278
    yaw_deg: -5.273805026501682
  swing_mm: 2.9226377844638964
- kind: translation
  direction_deg: 97.206
  chromosome:
  - f09a9001e13df55d828690adb2def8
  dx_mm: -3.8464309845395097
  dy_mm: 30.42003362190036
  yaw_deg: 4.268515397423775
  fitness: 6.723423296000986
  from_initial:
    dx_mm: -4.476790558353753
    dy_mm: 30.450661611331206
    yaw_deg: 4.511543161472965
  swing_mm: 10.907111005875375
- kind: translation
  direction_deg: 95.848
  chromosome:
  - a377a80b0603e9f86d74389d9831ea
  dx_mm: -3.4606761381730076
  dy_mm: 33.79100269786868
  yaw_deg: -4.568663613619716
  fitness: 5.343281445826671
  from_initial:
    dx_mm: -3.5695995362880537
    dy_mm: 34.383834184103165
    yaw_deg: -4.753004695626405
  swing_mm: 8.934002350644972
- kind: translation
  direction_deg: 93.281
  chromosome:
  - a377a90a0603e9f86d74389d9831ea
  dx_mm: -2.02937397915571
  dy_mm: 35.4043843989008
  yaw_deg: -4.703137977897999
  fitness: 3.6096956549179118
  from_initial:
    dx_mm: -1.9844621064102883
    dy_mm: 35.21683807029149
    yaw_deg: -4.768151562247866
  swing_mm: 9.714376243683029
- kind: translation
  direction_deg: 94.69
  chromosome:
  - b377a91a0403e9f86f74399d9722fa
  dx_mm: -3.237366673436621
  dy_mm: 39.46026968038116
  yaw_deg: -4.1919888504404765
  fitness: 9.420671378979804
  from_initial:
    dx_mm: -1.902555567554582
    dy_mm: 39.045642129349744
    yaw_deg: -4.27472900096648
  swing_mm: 10.460865102623771
- kind: translation
  direction_deg: 267.602
  chromosome:
  - d289d502d85e5fbca25249b851e0dd
  - 87bae283db8df0ab8513f129f56fa9
  dx_mm: -1.635873637624005
  dy_mm: -39.059234050688175
  yaw_deg: 0.5611472612338733
  fitness: 13.317189726767262
  from_initial:
    dx_mm: -3.7998168257211
    dy_mm: -37.81670847862201
    yaw_deg: 1.1610370836830328
  swing_mm: 13.39478059078879
- kind: translation
  direction_deg: 269.16
  chromosome:
  - 5b885767cd048bb7621607a2f5f9fc
  dx_mm: -0.537826333592073
  dy_mm: -36.687510757338636
  yaw_deg: 4.564087138150029
  fitness: 2.790102378025785
  from_initial:
    dx_mm: -0.61205345646502
    dy_mm: -36.55502055170416
    yaw_deg: 4.469736867098034
  swing_mm: 7.173953761781911
- kind: translation
  direction_deg: 266.838
  chromosome:
  - 5b885768cd058bb762160891e5f8fc
  dx_mm: -1.913151996252579
  dy_mm: -34.63644377139647
  yaw_deg: 3.741564467760959
  fitness: 3.088972183117526
  from_initial:
    dx_mm: -2.314668942197458
    dy_mm: -34.55287402286324
    yaw_deg: 3.526333870431783
  swing_mm: 6.432706145970043
- kind: translation
  direction_deg: 267.936
  chromosome:
  - 5b885768cd058bb762150891e5f8ec
  dx_mm: -1.199095995655565
  dy_mm: -33.27410501951402
  yaw_deg: 3.3923493846576807
  fitness: 2.035884130923889
  from_initial:
    dx_mm: -1.3350543474577152
    dy_mm: -33.116821622484025
    yaw_deg: 3.2297844587447466
  swing_mm: 6.824690520083535
- kind: translation
  direction_deg: 266.426
  chromosome:
  - 5b885777cd059bb752161890e5f8fc
  dx_mm: -1.928399626050719
  dy_mm: -30.876320309993353
  yaw_deg: 4.295276967382698
  fitness: 2.5906237430016725
  from_initial:
    dx_mm: -1.9603443264214755
    dy_mm: -31.20243803472549
    yaw_deg: 4.098183273838098
  swing_mm: 8.681075361536818
- kind: translation
  direction_deg: 266.227
  chromosome:
  - 5b885677cd048bc762261890e5f8fc
  dx_mm: -1.858945477347178
  dy_mm: -28.186031257155335
  yaw_deg: 3.818879147758751
  fitness: 2.9181936929974444
  from_initial:
    dx_mm: -2.168411419861377
    dy_mm: -28.18171998838958
    yaw_deg: 3.6283966614842904
  swing_mm: 8.683571552360664
- kind: translation
  direction_deg: 269.811
  chromosome:
  - 5b884576cd048bb762261890e5f8fc
  dx_mm: -0.08925845455241377
  dy_mm: -27.08163402925252
  yaw_deg: 3.435057371339845
  fitness: 2.8130667316300393
  from_initial:
    dx_mm: -0.6610936170777283
    dy_mm: -26.91780388777898
    yaw_deg: 3.1887246640830518
  swing_mm: 8.083038503418084
- kind: translation
  direction_deg: 266.655
  chromosome:
  - 87b2c384cc9af0aa8202f139fe5fa6
  dx_mm: -1.414537752131872
  dy_mm: -24.199708155716024
  yaw_deg: 2.740555692148575
  fitness: 2.6659228557705092
  from_initial:
    dx_mm: -1.5327132987284382
    dy_mm: -24.408070792470763
    yaw_deg: 3.4341155379911488
  swing_mm: 5.0803667536644745
- kind: translation
  direction_deg: 269.785
  chromosome:
  - 86b1e383cb9df0aa8411e12cf66f57
  dx_mm: -0.08700110361161144
  dy_mm: -23.16784408794202
  yaw_deg: 4.680793216729334
  fitness: 2.6381254367477447
  from_initial:
    dx_mm: -0.40121733911009955
    dy_mm: -22.83770075972354
    yaw_deg: 4.552957150647002
  swing_mm: 4.352702186039269
- kind: translation
  direction_deg: 267.695
  chromosome:
  - 87b1e383cb9df0aa8411e12bf66f77
  dx_mm: -0.880726993505641
  dy_mm: -21.882787735181296
  yaw_deg: 3.654319413819868
  fitness: 2.613190835017529
  from_initial:
    dx_mm: -1.9302559533464865
    dy_mm: -22.499608021639123
    yaw_deg: 3.4939757311868447
  swing_mm: 3.353793189440133
- kind: translation
  direction_deg: 264.317
  chromosome:
  - 87b2e283db9df0ab8613f129f56f89
  dx_mm: -1.8027108398874376
  dy_mm: -18.11361958149783
  yaw_deg: 2.615039804610328
  fitness: 2.3186898606303563
  from_initial:
    dx_mm: -1.8871637725770116
    dy_mm: -18.07880544040798
    yaw_deg: 2.508785075435568
  swing_mm: 4.033599375336594
- kind: translation
  direction_deg: 267.929
  chromosome:
  - 85b1e383cb9df0aa8421e22af66e67
  dx_mm: -0.5864441617054312
  dy_mm: -16.216201079394715
  yaw_deg: 4.0820689529354945
  fitness: 3.5283896256236638
  from_initial:
    dx_mm: -0.7016353541410993
    dy_mm: -17.35253149786187
    yaw_deg: 4.103761999458042
  swing_mm: 5.258017668997682
- kind: translation
  direction_deg: 263.703
  chromosome:
  - 87b2e283db9df0ab7613f129f56f89
  dx_mm: -1.6298103512649151
  dy_mm: -14.769951437976815
  yaw_deg: 1.9864090861190626
  fitness: 2.61128090847846
  from_initial:
    dx_mm: -1.7430135962132285
    dy_mm: -14.803484482772296
    yaw_deg: 1.8977091397604657
  swing_mm: 4.036702328649882
- kind: translation
  direction_deg: 261.112
  chromosome:
  - 88bae283db9ef0ab8513f129f56f89
  dx_mm: -1.9023906840006575
  dy_mm: -12.165451094370622
  yaw_deg: 2.6799969859060235
  fitness: 4.5304101839890425
  from_initial:
    dx_mm: -1.681754260271718
    dy_mm: -11.592902185322982
    yaw_deg: 2.5309049225094236
  swing_mm: 10.292486452210438
- kind: translation
  direction_deg: 261.347
  chromosome:
  - e94d76958d2d168a15d8425b5b587e
  dx_mm: -1.5406491775243198
  dy_mm: -10.123814164575847
  yaw_deg: 0.012833586405580848
  fitness: 2.7958142456390185
  from_initial:
    dx_mm: -2.2061963049899047
    dy_mm: -10.092611892633656
    yaw_deg: -0.1662011011316795
  swing_mm: 2.40190141800876
- kind: translation
  direction_deg: 260.546
  chromosome:
  - ef708c947060f371ce785854e24d14
  dx_mm: -1.5071931829804013
  dy_mm: -9.051344701327817
  yaw_deg: -2.3801488719683124
  fitness: 3.3088796499452
  from_initial:
    dx_mm: -1.449542056877579
    dy_mm: -8.714200673830684
    yaw_deg: -2.3557515060072376
  swing_mm: 3.927334306011997
- kind: translation
  direction_deg: 260.331
  chromosome:
  - f9459f6a829216a299a4c3d127bca4
  dx_mm: -1.1828102932584879
  dy_mm: -6.9423325849117665
  yaw_deg: -0.7268489155300507
  fitness: 3.7008353191132595
  from_initial:
    dx_mm: -0.9236629327026984
    dy_mm: -7.29292752352083
    yaw_deg: -0.9347622363041269
  swing_mm: 5.431307717710798
- kind: translation
  direction_deg: 258.738
  chromosome:
  - f9459f6a839216b299a4c3d127bca4
  dx_mm: -1.1559474860015677
  dy_mm: -5.8050743153726945
  yaw_deg: -0.43466150862139885
  fitness: 2.597140228880512
  from_initial:
    dx_mm: -1.0025953842951374
    dy_mm: -6.298578461667169
    yaw_deg: -0.7094381266856806
  swing_mm: 5.5813761788574405
- kind: translation
  direction_deg: 95.732
  chromosome:
  - 947060f360c6c95854e24d44db588e
  dx_mm: -0.54638762165748
  dy_mm: 5.442884612215778
  yaw_deg: -0.09357691371964785
  fitness: 1.6587524088010979
  from_initial:
    dx_mm: -0.14441891168192786
    dy_mm: 5.443645672383742
    yaw_deg: 0.05538871098346878
  swing_mm: 12.39898896334571
- kind: translation
  direction_deg: 104.838
  chromosome:
  - 16b299a4c3d027bca4f9559f6a82b2
  dx_mm: -1.9480707033812328
  dy_mm: 7.353247154482285
  yaw_deg: -0.4124020084070311
  fitness: 2.215738272030313
  from_initial:
    dx_mm: -2.598336631531513
    dy_mm: 7.203392080887664
    yaw_deg: -0.7212381805528801
  swing_mm: 5.358634798025372
- kind: translation
  direction_deg: 102.668
  chromosome:
  - 16b09aa4c3d127bca4f9559f6a8292
  dx_mm: -1.9746753269585136
  dy_mm: 8.785383595864987
  yaw_deg: -0.000539720933289467
  fitness: 2.013681236942109
  from_initial:
    dx_mm: -2.594013553576082
    dy_mm: 8.550199320469526
    yaw_deg: -0.3111317127927879
  swing_mm: 5.165515188816254
- kind: translation
  direction_deg: 97.19
  chromosome:
  - 783d1c0a9178ec1ed50f567b7c2464
  dx_mm: -1.5041522212659617
  dy_mm: 11.922637449987556
  yaw_deg: -1.3785972205809598
  fitness: 3.249399587643224
  from_initial:
    dx_mm: -2.096276790410109
    dy_mm: 12.591243851574829
    yaw_deg: -1.5551339740238677
  swing_mm: 3.5807993713991273
- kind: translation
  direction_deg: 97.525
  chromosome:
  - 783d1c0a9178ec1ed60f567b7c2464
  dx_mm: -1.7343532669434332
  dy_mm: 13.128732300890587
  yaw_deg: -1.6530426194862606
  fitness: 3.110108251902649
  from_initial:
    dx_mm: -1.8860243473905787
    dy_mm: 12.595998471926954
    yaw_deg: -1.539055020484649
  swing_mm: 3.48777657690741
- kind: translation
  direction_deg: 97.147
  chromosome:
  - 784d1d0a9076ec0ed60f55797c2462
  dx_mm: -1.9848842425135298
  dy_mm: 15.830492374407884
  yaw_deg: -1.8676848875378718
  fitness: 2.95098900933223
  from_initial:
    dx_mm: -1.8689416059652781
    dy_mm: 15.822413472835445
    yaw_deg: -2.0659501091030696
  swing_mm: 3.3198109676507728
- kind: translation
  direction_deg: 91.553
  chromosome:
  - c386331352b088fc5641d4a4a29067
  dx_mm: -0.4644439640649505
  dy_mm: 17.12719145185008
  yaw_deg: -1.005286093287244
  fitness: 2.3349363242513856
  from_initial:
    dx_mm: 0.2484746515628578
    dy_mm: 15.117748199750912
    yaw_deg: -1.032418375136072
  swing_mm: 8.855289837843598
- kind: translation
  direction_deg: 94.515
  chromosome:
  - 794d1c0a9178ec1ed60f557b7c2463
  dx_mm: -1.4489715116574284
  dy_mm: 18.348343686766444
  yaw_deg: -3.1119809758497112
  fitness: 1.947403851285179
  from_initial:
    dx_mm: -1.6787060060786536
    dy_mm: 18.801507268980693
    yaw_deg: -3.393999598757598
  swing_mm: 3.6074593482021413
- kind: translation
  direction_deg: 94.384
  chromosome:
  - 784e1d09907aec1ed60f545b7c2566
  dx_mm: -1.5558842731898954
  dy_mm: 20.29351451152732
  yaw_deg: -3.1974395583807893
  fitness: 2.8626167545600314
  from_initial:
    dx_mm: -1.4317675748446217
    dy_mm: 19.92367895493932
    yaw_deg: -3.443655924142117
  swing_mm: 5.380510248786057
- kind: translation
  direction_deg: 92.765
  chromosome:
  - 784e1d09907aec1ee60f545b7c2546
  dx_mm: -1.0637492747671018
  dy_mm: 22.02598622332288
  yaw_deg: -3.9157017271059966
  fitness: 2.9682198142884393
  from_initial:
    dx_mm: -1.0410585435386763
    dy_mm: 22.05265513033149
    yaw_deg: -4.071995997571914
  swing_mm: 3.8007933885626186
- kind: translation
  direction_deg: 93.451
  chromosome:
  - c277360362b399fc6841d4a2929076
  dx_mm: -1.5244604001062645
  dy_mm: 25.276563336541567
  yaw_deg: 0.03777050670194243
  fitness: 2.6998242751763653
  from_initial:
    dx_mm: -1.54852729989285
    dy_mm: 24.734808999612017
    yaw_deg: 0.06331091142895358
  swing_mm: 9.162960079726943
- kind: translation
  direction_deg: 93.681
  chromosome:
  - 784e1d099178fe1ee60f547b7c3462
  dx_mm: -1.747120921160501
  dy_mm: 27.156581854839473
  yaw_deg: -5.245115035893393
  fitness: 3.064153256859827
  from_initial:
    dx_mm: -1.7765904425673065
    dy_mm: 26.981249475687743
    yaw_deg: -5.213238612728161
  swing_mm: 2.770453444467962
- kind: translation
  direction_deg: 90.358
  chromosome:
  - 784e1d099188fe1ee60f546b7c3462
  dx_mm: -0.17549347363289558
  dy_mm: 28.067936150702362
  yaw_deg: -5.575289922668334
  fitness: 2.9651175627615256
  from_initial:
    dx_mm: -0.04996246489584975
    dy_mm: 27.94338599203019
    yaw_deg: -5.603771839253179
  swing_mm: 3.299577235567479
- kind: translation
  direction_deg: 91.211
  chromosome:
  - a477a90b0603d9f86d74389d9831fa
  dx_mm: -0.655769445229771
  dy_mm: 31.016560465407302
  yaw_deg: -3.490510794333622
  fitness: 3.9578313154318847
  from_initial:
    dx_mm: -0.8454068759467075
    dy_mm: 31.11774353971634
    yaw_deg: -3.7109453377308097
  swing_mm: 8.785953835534148
- kind: translation
  direction_deg: 91.845
  chromosome:
  - a477a90a0603d9f86d74389d9831fa
  dx_mm: -1.0518848342016316
  dy_mm: 32.65416620596805
  yaw_deg: -3.174001891240575
  fitness: 3.2637014988941586
  from_initial:
    dx_mm: -1.2374064077041582
    dy_mm: 32.28260557719321
    yaw_deg: -3.3345440905285426
  swing_mm: 9.3233200349078
- kind: translation
  direction_deg: 90.042
  chromosome:
  - a477a9090603e9f86d74389d9831fa
  dx_mm: -0.0254406732268129
  dy_mm: 34.96970704560904
  yaw_deg: -3.7663172505079574
  fitness: 2.818551757413103
  from_initial:
    dx_mm: -0.36940992727045036
    dy_mm: 34.356301668672494
    yaw_deg: -3.8275980252334114
  swing_mm: 9.366147416424665
- kind: translation
  direction_deg: 90.403
  chromosome:
  - a477990a0603e9f86d75389d9831f9
  dx_mm: -0.25973766056930725
  dy_mm: 36.92999441102941
  yaw_deg: -3.440759580460048
  fitness: 2.9604867924404745
  from_initial:
    dx_mm: -0.31854437336174957
    dy_mm: 36.56941285480459
    yaw_deg: -3.6567585811364594
  swing_mm: 6.820417007047895
- kind: translation
  direction_deg: 272.062
  chromosome:
  - c60d9c15778bf58968abdb3fb6e56d
  dx_mm: 1.3915937795266506
  dy_mm: -38.65960821752421
  yaw_deg: -0.4279289397971578
  fitness: 27.44796428638303
  from_initial:
    dx_mm: 0.957864642490064
    dy_mm: -39.85979863735545
    yaw_deg: -0.4391401883621493
  swing_mm: 37.77592845061127
- kind: translation
  direction_deg: 270.416
  chromosome:
  - 5b885567cf258bb762060792f5f9fc
  dx_mm: 0.2654691650336065
  dy_mm: -36.57556466315105
  yaw_deg: 3.2684269591536204
  fitness: 3.7671281538651735
  from_initial:
    dx_mm: 0.16011368981969232
    dy_mm: -36.366476999162465
    yaw_deg: 3.185911672372088
  swing_mm: 10.840959015367956
- kind: translation
  direction_deg: 270.533
  chromosome:
  - 5b885767cd058bb762160890e5f8fc
  dx_mm: 0.3177279391468589
  dy_mm: -34.14612715923607
  yaw_deg: 4.096601666570624
  fitness: 3.2202242493109345
  from_initial:
    dx_mm: 0.01459261412829346
    dy_mm: -33.97168685562734
    yaw_deg: 3.9078636717310644
  swing_mm: 6.2665638487602555
- kind: translation
  direction_deg: 270.918
  chromosome:
  - 5b885767cd048bb8621607a2e6f9fc
  dx_mm: 0.5232051152016779
  dy_mm: -32.66330266573948
  yaw_deg: 4.58820385851053
  fitness: 2.7672668000824876
  from_initial:
    dx_mm: 0.6723096935583713
    dy_mm: -32.56225685792458
    yaw_deg: 4.39942416094756
  swing_mm: 6.941015539764536
- kind: translation
  direction_deg: 273.027
  chromosome:
  - 5b895467cf268cb762160792e5f9fc
  dx_mm: 1.621101097761906
  dy_mm: -30.655629720135902
  yaw_deg: 3.939984411706289
  fitness: 3.2232482476285296
  from_initial:
    dx_mm: 1.3493015602988707
    dy_mm: -30.705614921117885
    yaw_deg: 3.909577676395412
  swing_mm: 10.9619882101388
- kind: translation
  direction_deg: 270.07
  chromosome:
  - 5b885767cd059bb653161890e5f8fb
  dx_mm: 0.036128969598771016
  dy_mm: -29.58146257318112
  yaw_deg: 4.133198393559768
  fitness: 2.726243745006317
  from_initial:
    dx_mm: -0.2054916404213835
    dy_mm: -29.616997856609338
    yaw_deg: 3.9422610998905774
  swing_mm: 7.514139295846057
- kind: translation
  direction_deg: 271.544
  chromosome:
  - 5b885767cd059bb762161890e5f9ec
  dx_mm: 0.7295024981084334
  dy_mm: -27.072375361368103
  yaw_deg: 3.894922432788107
  fitness: 2.9455845321488234
  from_initial:
    dx_mm: 0.3479219263092038
    dy_mm: -27.776163586798738
    yaw_deg: 3.7615738771991274
  swing_mm: 9.087565899652768
- kind: translation
  direction_deg: 272.873
  chromosome:
  - 86b1e383cb9df0aa8611e02af66f67
  dx_mm: 1.2092156807288297
  dy_mm: -24.091051072511007
  yaw_deg: 5.41582343907906
  fitness: 2.892276943650815
  from_initial:
    dx_mm: 1.0926052586693948
    dy_mm: -24.38097710099658
    yaw_deg: 5.382906113131733
  swing_mm: 4.596648522585343
- kind: translation
  direction_deg: 273.13
  chromosome:
  - 86b1e383cb9ef0aa8411e02bf66f47
  dx_mm: 1.3109203662440434
  dy_mm: -23.97599147491549
  yaw_deg: 5.237784492695184
  fitness: 3.1625009604661405
  from_initial:
    dx_mm: 0.8995435050738176
    dy_mm: -24.402040028429823
    yaw_deg: 5.238949324051187
  swing_mm: 4.003334428589141
- kind: translation
  direction_deg: 274.384
  chromosome:
  - 2c89c96d6e99be2b5d660397fc9d4c
  dx_mm: 1.5658909233436895
  dy_mm: -20.425912816987296
  yaw_deg: 2.0588440006603794
  fitness: 2.8261767865471303
  from_initial:
    dx_mm: 1.5083779687188683
    dy_mm: -22.88003441903795
    yaw_deg: 1.8077358777549324
  swing_mm: 7.568035345433052
- kind: translation
  direction_deg: 274.192
  chromosome:
  - 2c79ca5d6f96cc2d5b560398ecad3e
  dx_mm: 1.3682983756732237
  dy_mm: -18.668933503964812
  yaw_deg: 1.3383463742611088
  fitness: 2.445912380227872
  from_initial:
    dx_mm: 1.4668955189089001
    dy_mm: -19.693258861059142
    yaw_deg: 1.4371820510384639
  swing_mm: 7.935090911673639
- kind: translation
  direction_deg: 271.27
  chromosome:
  - 9d8d5cd143d6149f4092d4421ec51d
  dx_mm: 0.3889760272215893
  dy_mm: -17.539173365535824
  yaw_deg: 0.8892083096189469
  fitness: 2.6708692391096527
  from_initial:
    dx_mm: 1.2088067220337488
    dy_mm: -17.489188793955517
    yaw_deg: 0.5406312733862799
  swing_mm: 10.23889200166982
- kind: translation
  direction_deg: 275.814
  chromosome:
  - 2c79cb5d6f98be2b5b7603a3fc9d3e
  dx_mm: 1.6144654918771728
  dy_mm: -15.854858835216309
  yaw_deg: 1.881064327656988
  fitness: 2.994084684436875
  from_initial:
    dx_mm: 1.8302855590342153
    dy_mm: -16.194560786354778
    yaw_deg: 1.7129672885685496
  swing_mm: 8.898496365562732
- kind: translation
  direction_deg: 274.127
  chromosome:
  - ef608d946560e362a27952d4e26510
  dx_mm: 0.9211743495299074
  dy_mm: -12.765990356813631
  yaw_deg: -3.152360262044674
  fitness: 4.760670216958984
  from_initial:
    dx_mm: 0.34025130309297497
    dy_mm: -11.30501791749599
    yaw_deg: -2.514626399527786
  swing_mm: 8.359125272842514
- kind: translation
  direction_deg: 272.82
  chromosome:
  - ef708c947060f371ce675854e24d05
  dx_mm: 0.5547191399934519
  dy_mm: -11.262637130614253
  yaw_deg: -2.133553423750206
  fitness: 1.9544776924985074
  from_initial:
    dx_mm: 0.22768567159060393
    dy_mm: -10.62168900116078
    yaw_deg: -1.9336829085375322
  swing_mm: 5.496022205593515
- kind: translation
  direction_deg: 276.351
  chromosome:
  - ed1ec60f05797c3256784e1d499069
  dx_mm: 0.9991947600954014
  dy_mm: -8.977077598316264
  yaw_deg: -2.6273284443147262
  fitness: 1.6331890930535315
  from_initial:
    dx_mm: 0.7383980669428665
    dy_mm: -9.130968790738342
    yaw_deg: -2.6630543103316118
  swing_mm: 6.382539162728482
- kind: translation
  direction_deg: 284.144
  chromosome:
  - ee1fe70d4d8d7b2453777a3c0b9a3d
  dx_mm: 1.6255008836474913
  dy_mm: -6.450520754740344
  yaw_deg: -0.5903755403417779
  fitness: 2.5614063192922467
  from_initial:
    dx_mm: -0.6080541627715822
    dy_mm: -5.220580604273457
    yaw_deg: -0.7435102986450438
  swing_mm: 2.8403069037407365
- kind: translation
  direction_deg: 280.824
  chromosome:
  - ee1fe70d4d8d7c2453777a3c0a9a3d
  dx_mm: 1.1123651340576786
  dy_mm: -5.817878841667646
  yaw_deg: -0.8945759278427663
  fitness: 3.0974373063728664
  from_initial:
    dx_mm: 0.7234944215178137
    dy_mm: -5.850742539847549
    yaw_deg: -1.1280118039930604
  swing_mm: 3.6873901315785917
- kind: translation
  direction_deg: 88.112
  chromosome:
  - 947060f370c6c95854e24c45db588d
  dx_mm: 0.18061825580443794
  dy_mm: 5.479024439598426
  yaw_deg: 0.37427816847640216
  fitness: 2.5963109080637814
  from_initial:
    dx_mm: -1.6116223535198406
    dy_mm: 4.967358503688587
    yaw_deg: 0.015121267147233811
  swing_mm: 10.440610120790941
- kind: translation
  direction_deg: 88.931
  chromosome:
  - 947060f370c6c95854e24d44db588e
  dx_mm: 0.11828108941507318
  dy_mm: 6.337284183657469
  yaw_deg: 0.3525703417064658
  fitness: 3.6525747899179217
  from_initial:
    dx_mm: -3.438096083089441
    dy_mm: 5.309846503491848
    yaw_deg: -0.8916713671543457
  swing_mm: 10.428063621943268
- kind: translation
  direction_deg: 88.145
  chromosome:
  - 108f721db1fb86a7a90c8f396b8f9f
  dx_mm: 0.2845773239132783
  dy_mm: 8.785361961481115
  yaw_deg: 2.4317480479464075
  fitness: 2.3497699003769763
  from_initial:
    dx_mm: 0.19366252627123293
    dy_mm: 7.587102559368107
    yaw_deg: 2.0629428691983116
  swing_mm: 8.005217137335752
- kind: translation
  direction_deg: 86.92
  chromosome:
  - 108f721db2fb86a7a90c8f396b8f9f
  dx_mm: 0.551229906111772
  dy_mm: 10.24315316294969
  yaw_deg: 2.7796306634058814
  fitness: 2.194261698502989
  from_initial:
    dx_mm: 0.26481693514682886
    dy_mm: 9.518071694925053
    yaw_deg: 2.4068554028968756
  swing_mm: 7.216184058676896
- kind: translation
  direction_deg: 88.059
  chromosome:
  - 0f5d7c7c3472774e1d099088ec1eb6
  dx_mm: 0.43805433614806516
  dy_mm: 12.925380049495628
  yaw_deg: 1.3387355757072044
  fitness: 2.1882866576617426
  from_initial:
    dx_mm: 0.32352915139839494
    dy_mm: 13.878918545298088
    yaw_deg: 1.3416688962126373
  swing_mm: 6.662471526649046
- kind: translation
  direction_deg: 83.475
  chromosome:
  - d386331352b088fc5641d4a3a29067
  dx_mm: 1.7324988710458742
  dy_mm: 15.146906782145848
  yaw_deg: -1.4532016937223875
  fitness: 3.016463122939293
  from_initial:
    dx_mm: 1.7274868061409183
    dy_mm: 15.501206247069277
    yaw_deg: -1.7232140166640044
  swing_mm: 9.304336779729464
- kind: translation
  direction_deg: 89.303
  chromosome:
  - 6272a3e13ae26d2bbdeb60bf2ebc29
  dx_mm: 0.20757016448483662
  dy_mm: 17.057708068897675
  yaw_deg: -0.6091906539004821
  fitness: 2.0190983470026476
  from_initial:
    dx_mm: 1.2096249753495334
    dy_mm: 17.4901205846916
    yaw_deg: -0.54035997142448
  swing_mm: 9.910780129980795
- kind: translation
  direction_deg: 86.858
  chromosome:
  - d386351352c1a9fc6733d2a4a29069
  dx_mm: 1.0479495788151856
  dy_mm: 19.08856283873582
  yaw_deg: -1.2350141690260437
  fitness: 2.4852836219010435
  from_initial:
    dx_mm: 1.4587717055418434
    dy_mm: 19.698735694868816
    yaw_deg: -1.439298704908726
  swing_mm: 7.935208192239352
- kind: translation
  direction_deg: 89.64
  chromosome:
  - 784e1d09907aec1ef60f545b7c2546
  dx_mm: 0.13591754240882603
  dy_mm: 21.602933010977026
  yaw_deg: -4.3659935601490165
  fitness: 2.6931981984204616
  from_initial:
    dx_mm: 0.025239455322983887
    dy_mm: 21.45743817201146
    yaw_deg: -4.556307490759348
  swing_mm: 3.925888136845382
- kind: translation
  direction_deg: 89.3
  chromosome:
  - d277360362b389fc6841d4a2929076
  dx_mm: 0.2772305386898465
  dy_mm: 22.67473550507841
  yaw_deg: -0.5626845939132998
  fitness: 3.914712008929805
  from_initial:
    dx_mm: 0.5627947791204547
    dy_mm: 22.46796306301175
    yaw_deg: -0.7440766690741196
  swing_mm: 7.9353456678666765
- kind: translation
  direction_deg: 85.831
  chromosome:
  - 877b4d2c9a5efe2fe70f447d7c2454
  dx_mm: 1.8430248142675651
  dy_mm: 25.286088248559984
  yaw_deg: -7.001732222819594
  fitness: 3.1739474566400854
  from_initial:
    dx_mm: 1.7468731866585998
    dy_mm: 24.855702229612
    yaw_deg: -7.125973956647026
  swing_mm: 3.7389994500299273
- kind: translation
  direction_deg: 89.851
  chromosome:
  - 794e1d0990e9fd0ef60f55697c3256
  dx_mm: 0.06912096751061828
  dy_mm: 26.592578549181567
  yaw_deg: -6.1217635464877675
  fitness: 2.7757988192357232
  from_initial:
    dx_mm: 0.2845497243786219
    dy_mm: 26.70226679046264
    yaw_deg: -6.483691709501195
  swing_mm: 4.500590638542132
- kind: translation
  direction_deg: 86.068
  chromosome:
  - 877b3c2c9a5ffe2fe70f448d7c2454
  dx_mm: 1.9637644627175166
  dy_mm: 28.57233679883818
  yaw_deg: -7.2052043469047415
  fitness: 2.9433268452914643
  from_initial:
    dx_mm: 1.9207830869232325
    dy_mm: 28.02517022298486
    yaw_deg: -7.311884412724806
  swing_mm: 3.093699755857216
- kind: translation
  direction_deg: 89.156
  chromosome:
  - a476a90b0503d9f86d74389d9831fa
  dx_mm: 0.46857088519910406
  dy_mm: 31.822406802818662
  yaw_deg: -3.6379946635370866
  fitness: 2.712921631893132
  from_initial:
    dx_mm: 0.517380227516951
    dy_mm: 31.555926656061814
    yaw_deg: -3.777602779550712
  swing_mm: 8.862955692428269
- kind: translation
  direction_deg: 89.887
  chromosome:
  - a477a90a0603e9f76d74389d9831fa
  dx_mm: 0.0669951836164849
  dy_mm: 33.8299345118692
  yaw_deg: -3.7343437960856734
  fitness: 2.7213244027583756
  from_initial:
    dx_mm: -0.05208576048288096
    dy_mm: 33.28975165275119
    yaw_deg: -3.9571178009967327
  swing_mm: 10.320160653005034
- kind: translation
  direction_deg: 89.611
  chromosome:
  - a477a9191603e9f86d74489d9832f9
  dx_mm: 0.23513208326417298
  dy_mm: 34.632698345278165
  yaw_deg: -4.3692474420150536
  fitness: 2.6556364375159722
  from_initial:
    dx_mm: 0.20777461182125145
    dy_mm: 34.534373797009444
    yaw_deg: -4.4501281552334095
  swing_mm: 6.027036187864251
- kind: translation
  direction_deg: 89.763
  chromosome:
  - a477a90a0603e9f85d74389d9831fa
  dx_mm: 0.1499364319440808
  dy_mm: 36.30638813426502
  yaw_deg: -4.161323286437348
  fitness: 2.923997196560961
  from_initial:
    dx_mm: 0.059613572265517514
    dy_mm: 35.78451623761537
    yaw_deg: -4.365647470538441
  swing_mm: 9.552995899203843
- kind: translation
  direction_deg: 87.886
  chromosome:
  - 39f263491a925424c00a7697ea8874
  dx_mm: 1.4424882410439217
  dy_mm: 39.084077093326336
  yaw_deg: 0.4308352854795556
  fitness: 27.481494382558616
  from_initial:
    dx_mm: 0.9606710284491108
    dy_mm: 39.86076760356578
    yaw_deg: 0.4397488932361389
  swing_mm: 37.500686916109274
- kind: translation
  direction_deg: 274.467
  chromosome:
  - 3e1dbf0652b8bf45a686daceb4067e
  dx_mm: 2.745333249630696
  dy_mm: -35.140447756916146
  yaw_deg: -0.07529183133512038
  fitness: 7.3263405487970115
  from_initial:
    dx_mm: 5.106905865905542
    dy_mm: -33.615188110896504
    yaw_deg: 0.37548941236904515
  swing_mm: 29.089397149009248
- kind: translation
  direction_deg: 273.992
  chromosome:
  - 5b895367cf268cb762160792e6f9fc
  dx_mm: 2.1423711992106096
  dy_mm: -30.696834984429408
  yaw_deg: 4.064439272937337
  fitness: 3.4715475675638032
  from_initial:
    dx_mm: 2.148448810177086
    dy_mm: -30.145840457952335
    yaw_deg: 3.7126459162614327
  swing_mm: 10.956504962794641
- kind: translation
  direction_deg: 275.261
  chromosome:
  - 7885c283dbabf0bc7201d018d365b1
  dx_mm: 2.705043525794016
  dy_mm: -29.37760953719021
  yaw_deg: 7.341515167073078
  fitness: 2.833550443380672
  from_initial:
    dx_mm: 3.4260776131629775
    dy_mm: -21.450080753245295
    yaw_deg: 5.961218306089616
  swing_mm: 2.833968322950972
- kind: translation
  direction_deg: 277.898
  chromosome:
  - 7894c284dbabf0bc7101d018d375b2
  dx_mm: 3.876009857672295
  dy_mm: -27.938673708120497
  yaw_deg: 7.858722073988302
  fitness: 3.0124963831399194
  from_initial:
    dx_mm: 3.86180870689322
    dy_mm: -27.977229999278187
    yaw_deg: 7.84381755728657
  swing_mm: 3.1550757980916146
- kind: translation
  direction_deg: 275.903
  chromosome:
  - 2c89d96d6f89bd2b5d660297fc9e3c
  dx_mm: 2.537021129488892
  dy_mm: -24.537159668547066
  yaw_deg: 0.9807539453134393
  fitness: 2.8452483541869187
  from_initial:
    dx_mm: 2.2381727227013393
    dy_mm: -24.251141428627765
    yaw_deg: 0.9285817353874062
  swing_mm: 5.720359442999907
- kind: translation
  direction_deg: 279.668
  chromosome:
  - 8985b184db9cf0bb8011e11ad563f2
  dx_mm: 3.7891157285844375
  dy_mm: -22.242684080233726
  yaw_deg: 6.01016945121221
  fitness: 2.6368492790143367
  from_initial:
    dx_mm: 3.818364277077256
    dy_mm: -22.203980381176244
    yaw_deg: 5.953672733711092
  swing_mm: 2.0363442187595706
- kind: translation
  direction_deg: 277.106
  chromosome:
  - 2c89c96d6f89be2b5d660397fc9e3c
  dx_mm: 2.5855556367089703
  dy_mm: -20.740460852945766
  yaw_deg: 1.4217840896175875
  fitness: 2.1622751495170562
  from_initial:
    dx_mm: 2.329160969695552
    dy_mm: -23.222436991278926
    yaw_deg: 1.3826197919669443
  swing_mm: 6.964547860533313
- kind: translation
  direction_deg: 280.905
  chromosome:
  - 2c89cb5d6f98be2b5c8603a7fc9e3e
  dx_mm: 3.8246745658328534
  dy_mm: -19.8518882309072
  yaw_deg: 1.3603216137219722
  fitness: 2.067195710977712
  from_initial:
    dx_mm: 3.7318450502277485
    dy_mm: -19.272642922923026
    yaw_deg: 1.3141417805962445
  swing_mm: 7.946488029645619
- kind: translation
  direction_deg: 277.098
  chromosome:
  - 2c79cb5d6f98be2b5c8603a3fc9d3e
  dx_mm: 2.136003972343108
  dy_mm: -17.15369470316826
  yaw_deg: 1.8425876163228134
  fitness: 3.4235626195628766
  from_initial:
    dx_mm: 2.142344012946711
    dy_mm: -17.007061654360548
    yaw_deg: 1.6675598447454638
  swing_mm: 9.300172053212467
- kind: translation
  direction_deg: 282.55
  chromosome:
  - ef608d946160e362a27953d0e24510
  dx_mm: 3.1547150809389137
  dy_mm: -14.171150165733948
  yaw_deg: -4.58082846735447
  fitness: 2.006159453255595
  from_initial:
    dx_mm: 3.1518879481087207
    dy_mm: -13.585831070863454
    yaw_deg: -4.592090622868692
  swing_mm: 8.50533112693568
- kind: translation
  direction_deg: 280.519
  chromosome:
  - ef608d946160e362a27953d4e24510
  dx_mm: 2.579761204739591
  dy_mm: -13.893026757835635
  yaw_deg: -4.577858347626868
  fitness: 1.7009718146604578
  from_initial:
    dx_mm: 2.783254804340171
    dy_mm: -13.654763851226715
    yaw_deg: -4.614046000938418
  swing_mm: 7.826031100042858
- kind: translation
  direction_deg: 287.926
  chromosome:
  - ed1ec60d44797c3256784e1d498069
  dx_mm: 3.4274815369660985
  dy_mm: -10.595199070770931
  yaw_deg: -3.181988302419045
  fitness: 2.434072464474837
  from_initial:
    dx_mm: 3.719158810726769
    dy_mm: -10.905156934893437
    yaw_deg: -3.202670805001887
  swing_mm: 7.646776995084162
- kind: translation
  direction_deg: 294.192
  chromosome:
  - 883e3c099268fc0eb40f5e7d7c3374
  dx_mm: 3.6787648065829552
  dy_mm: -8.188602344050928
  yaw_deg: 0.4884140060421932
  fitness: 3.272599689195824
  from_initial:
    dx_mm: 3.545991887026424
    dy_mm: -8.244202016765351
    yaw_deg: 0.4115503784008994
  swing_mm: 8.332478188861991
- kind: translation
  direction_deg: 288.731
  chromosome:
  - fe1fe70d4d8d7c2453777a3c0b9b5d
  dx_mm: 2.6886419444941883
  dy_mm: -7.92889943805148
  yaw_deg: -1.6118692174688354
  fitness: 2.5993384615153152
  from_initial:
    dx_mm: 2.168176039189995
    dy_mm: -7.978951209745994
    yaw_deg: -1.8890898797144093
  swing_mm: 3.3777208953811986
- kind: translation
  direction_deg: 298.076
  chromosome:
  - 883f3c0a9268fc0eb40f5e7d7c3374
  dx_mm: 3.161973285394121
  dy_mm: -5.927722025009974
  yaw_deg: -0.11347498913921764
  fitness: 3.1232292305061344
  from_initial:
    dx_mm: 3.0363390345013856
    dy_mm: -5.8845788936166
    yaw_deg: -0.10778414743544754
  swing_mm: 10.438419424161069
- kind: translation
  direction_deg: 320.273
  chromosome:
  - 4b597ee94b76957d6d179a21c9624b
  dx_mm: 3.86154462835799
  dy_mm: -3.2090357011460937
  yaw_deg: 0.4131229650730378
  fitness: 2.696319294708261
  from_initial:
    dx_mm: 3.575196844707116
    dy_mm: -3.434613334409969
    yaw_deg: 0.12133165838668797
  swing_mm: 7.203011068174755
- kind: translation
  direction_deg: 39.925
  chromosome:
  - 099068fc1ed60f55fc7b3453684e1c
  dx_mm: 3.9996304244025156
  dy_mm: 3.3471726900012464
  yaw_deg: -1.2577879090950859
  fitness: 3.4908079891644266
  from_initial:
    dx_mm: 3.202425029795268
    dy_mm: 1.6371113389681926
    yaw_deg: -0.9330398032912314
  swing_mm: 4.726863636946833
- kind: translation
  direction_deg: 64.958
  chromosome:
  - 0f408d7c26c60f557e7f708c9471e0
  dx_mm: 2.5386643472995374
  dy_mm: 5.433677831911563
  yaw_deg: -1.0293093082364804
  fitness: 3.8546994716609584
  from_initial:
    dx_mm: 2.3283471252458097
    dy_mm: 5.104403381136853
    yaw_deg: -1.012514258227523
  swing_mm: 6.43681488924614
- kind: translation
  direction_deg: 58.882
  chromosome:
  - 92d6441cc51e9d8d7bd142d6139f51
  dx_mm: 3.967505318705535
  dy_mm: 6.57226557278058
  yaw_deg: 0.43257651387971163
  fitness: 2.6341174755752994
  from_initial:
    dx_mm: 3.8206583427049687
    dy_mm: 6.893907210304984
    yaw_deg: 0.1968648423543818
  swing_mm: 10.98592850467382
- kind: translation
  direction_deg: 72.269
  chromosome:
  - 01e028f159b27885c183dbabf1bc72
  dx_mm: 3.1686431487346596
  dy_mm: 9.910102599666478
  yaw_deg: 2.9816883795622466
  fitness: 2.790021794761383
  from_initial:
    dx_mm: 3.06560116620556
    dy_mm: 10.437335847781146
    yaw_deg: 3.201926479118973
  swing_mm: 6.561557826614809
- kind: translation
  direction_deg: 73.639
  chromosome:
  - 01e028f159c37985c183db9bf1bc72
  dx_mm: 3.5164982583945914
  dy_mm: 11.97844488907182
  yaw_deg: 2.872407102872277
  fitness: 2.5686805610047787
  from_initial:
    dx_mm: 3.16262417102611
    dy_mm: 11.937502989121779
    yaw_deg: 2.711761617068381
  swing_mm: 7.055976560366349
- kind: translation
  direction_deg: 79.047
  chromosome:
  - 109f721dbaef86ac2b1c9d5d6b9e9f
  dx_mm: 2.695188642989744
  dy_mm: 13.926806812275366
  yaw_deg: 4.753198236485357
  fitness: 1.716497021534015
  from_initial:
    dx_mm: 2.783254811439046
    dy_mm: 13.654763815304356
    yaw_deg: 4.614046001003003
  swing_mm: 7.766912432979108
- kind: translation
  direction_deg: 78.249
  chromosome:
  - c376362362b289fc5741d4a3a29168
  dx_mm: 3.1533309508670797
  dy_mm: 15.159310942213592
  yaw_deg: -1.440569745944182
  fitness: 2.3785048717829853
  from_initial:
    dx_mm: 3.3849146032889794
    dy_mm: 14.346972466664614
    yaw_deg: -1.471342947701091
  swing_mm: 7.132502100502652
- kind: translation
  direction_deg: 78.231
  chromosome:
  - a0aa746ab9beb4b9e6fc89464aabde
  dx_mm: 3.641888559196743
  dy_mm: 17.479307793976286
  yaw_deg: 0.046551825524461785
  fitness: 3.4031447564128885
  from_initial:
    dx_mm: 3.251721644403638
    dy_mm: 17.353907477140062
    yaw_deg: -0.22862038518152034
  swing_mm: 2.9294958642703834
- kind: translation
  direction_deg: 79.027
  chromosome:
  - d376340362c179fc5841d4a3a29067
  dx_mm: 3.76802562116893
  dy_mm: 19.43289957887643
  yaw_deg: -1.2088957807220142
  fitness: 2.2249497682301773
  from_initial:
    dx_mm: 3.8259086360886725
    dy_mm: 19.118179311572383
    yaw_deg: -1.247264052521567
  swing_mm: 8.904668411265586
- kind: translation
  direction_deg: 83.509
  chromosome:
  - d376360362b399fc6841d4a2929066
  dx_mm: 2.4223072937168797
  dy_mm: 21.29106444831204
  yaw_deg: -1.2026279205388732
  fitness: 2.7732474805661664
  from_initial:
    dx_mm: 2.7445572153320077
    dy_mm: 23.079096375988097
    yaw_deg: -1.4669043169908713
  swing_mm: 7.962395179921802
- kind: translation
  direction_deg: 82.971
  chromosome:
  - d376360362b399fc6841d4a3929066
  dx_mm: 2.759330614730257
  dy_mm: 22.37917222362259
  yaw_deg: -1.1688207412736344
  fitness: 2.9378526394441677
  from_initial:
    dx_mm: 2.604716297260054
    dy_mm: 20.45859531540347
    yaw_deg: -1.406670136509385
  swing_mm: 7.871485065410306
- kind: translation
  direction_deg: 85.431
  chromosome:
  - 877b3d2c9a5ffe2fe70f447d7c2454
  dx_mm: 2.0387669469811915
  dy_mm: 25.51358885608734
  yaw_deg: -7.039906497781844
  fitness: 3.3162018513306104
  from_initial:
    dx_mm: 1.9271674296119412
    dy_mm: 25.07638252091257
    yaw_deg: -7.164453825496376
  swing_mm: 3.2070557669483826
- kind: translation
  direction_deg: 84.942
  chromosome:
  - 877a3c2c9a5ffe2fd70f447d7c2454
  dx_mm: 2.3412549841755963
  dy_mm: 26.449659766620407
  yaw_deg: -6.799776455682512
  fitness: 3.4580766209133893
  from_initial:
    dx_mm: 2.0442520326480484
    dy_mm: 25.949461610099057
    yaw_deg: -6.905453596588854
  swing_mm: 3.233603846788904
- kind: translation
  direction_deg: 85.58
  chromosome:
  - 877a3c2c9a5ffe2fe70f448d7c2454
  dx_mm: 2.2813374630594216
  dy_mm: 29.51239980357075
  yaw_deg: -7.175379338402416
  fitness: 3.3358750830116244
  from_initial:
    dx_mm: 2.0748970434028426
    dy_mm: 28.9277433989012
    yaw_deg: -7.260013571009789
  swing_mm: 3.109573234773409
- kind: translation
  direction_deg: 84.545
  chromosome:
  - 876b3d2c8a5ffe2fe70f448d7c2354
  dx_mm: 2.995298021588467
  dy_mm: 31.362945852196873
  yaw_deg: -7.326082699058722
  fitness: 3.7372470269077844
  from_initial:
    dx_mm: 2.6548700983276623
    dy_mm: 32.70983564079224
    yaw_deg: -7.481107770806482
  swing_mm: 2.7311486997759875
- kind: translation
  direction_deg: 86.088
  chromosome:
  - 867a3d2c8a5ffe2fe70f448d7c2354
  dx_mm: 2.2159810443006567
  dy_mm: 32.401928938974656
  yaw_deg: -6.533593974272933
  fitness: 4.13317653893877
  from_initial:
    dx_mm: 2.5397652258099463
    dy_mm: 29.22684317889779
    yaw_deg: -6.4488777946450115
  swing_mm: 2.553816684585759
- kind: translation
  direction_deg: 83.602
  chromosome:
  - c1e2404bf98179253140ba59f89d47
  dx_mm: 3.8941017997198277
  dy_mm: 34.72535796831498
  yaw_deg: -0.2938775745287173
  fitness: 4.09663658228785
  from_initial:
    dx_mm: 3.9101455345170457
    dy_mm: 35.82753013106739
    yaw_deg: -0.41823942531723196
  swing_mm: 27.95407511401586
- kind: translation
  direction_deg: 277.306
  chromosome:
  - 3e1dbf0662b8bf45a686daceb4067e
  dx_mm: 4.461410795210281
  dy_mm: -34.795733265269966
  yaw_deg: 0.2115961775102462
  fitness: 3.7202692491498053
  from_initial:
    dx_mm: 4.315725053048087
    dy_mm: -35.50576426431786
    yaw_deg: 0.2995363430735438
  swing_mm: 29.697627336778538
- kind: translation
  direction_deg: 278.95
  chromosome:
  - 3e1dbf0662b8bf45a686dabfb4167e
  dx_mm: 5.228567519554036
  dy_mm: -33.19774165741277
  yaw_deg: 0.49102566455094954
  fitness: 2.9722578565431115
  from_initial:
    dx_mm: 5.180666173945992
    dy_mm: -33.93812603239367
    yaw_deg: 0.6013583496799553
  swing_mm: 29.759269599017138
- kind: translation
  direction_deg: 278.452
  chromosome:
  - 7894c283dbabf0bc7201d018d375b2
  dx_mm: 4.472453241013991
  dy_mm: -30.097772812837864
  yaw_deg: 7.408333588773267
  fitness: 2.664118745280323
  from_initial:
    dx_mm: 5.279497914846367
    dy_mm: -22.36852967324478
    yaw_deg: 6.3137287983531145
  swing_mm: 3.0914375301523873
- kind: translation
  direction_deg: 278.376
  chromosome:
  - 3e1dbf0662b8bf45a686caceb4167e
  dx_mm: 4.359357902195063
  dy_mm: -29.606672605521887
  yaw_deg: -0.32507469952175183
  fitness: 2.567035218843823
  from_initial:
    dx_mm: 4.1624710455791005
    dy_mm: -30.02644309332908
    yaw_deg: -0.20521290407960582
  swing_mm: 31.13326712655061
- kind: translation
  direction_deg: 279.392
  chromosome:
  - 7984c283dbabf0bc7201d018d365b2
  dx_mm: 4.354774141052161
  dy_mm: -26.327611251856588
  yaw_deg: 6.35311914621283
  fitness: 6.8508136243162685
  from_initial:
    dx_mm: 4.729081232588102
    dy_mm: -22.123550860696106
    yaw_deg: 5.789322319126441
  swing_mm: 4.168148282244614
- kind: translation
  direction_deg: 279.569
  chromosome:
  - 2c89c96d6f89bd2b5d660397fc9e3c
  dx_mm: 4.228242137671337
  dy_mm: -25.080395488090073
  yaw_deg: 0.5674017276151576
  fitness: 4.007588398797997
  from_initial:
    dx_mm: 3.6619913836833384
    dy_mm: -25.267609789735463
    yaw_deg: 0.6729741919316933
  swing_mm: 5.856179689338647
- kind: translation
  direction_deg: 282.778
  chromosome:
  - 2c89cb5d6fb7be2b7c8603a3fc9d3c
  dx_mm: 5.096040228703895
  dy_mm: -22.471028200121197
  yaw_deg: 1.818205620986646
  fitness: 2.925531338928849
  from_initial:
    dx_mm: 3.8343046433895087
    dy_mm: -25.942907507865392
    yaw_deg: 1.8622502937285215
  swing_mm: 8.549826403115745
- kind: translation
  direction_deg: 282.818
  chromosome:
  - 2c89cb5d6fb8be2b7c8603a7fc9d3c
  dx_mm: 4.7622215628449585
  dy_mm: -20.931354605779816
  yaw_deg: 2.356912791954328
  fitness: 2.694259384024227
  from_initial:
    dx_mm: 4.971303636643775
    dy_mm: -21.61656390524152
    yaw_deg: 2.4006954060496617
  swing_mm: 9.020955733413205
- kind: translation
  direction_deg: 284.843
  chromosome:
  - 9985b174dc9cf0bb8011e11ad463f2
  dx_mm: 5.194265977766632
  dy_mm: -19.600567324183558
  yaw_deg: 5.254846829191347
  fitness: 2.3995850822948754
  from_initial:
    dx_mm: 5.469824192519896
    dy_mm: -19.647045516658274
    yaw_deg: 5.376228217328885
  swing_mm: 2.2519624806257834
- kind: translation
  direction_deg: 286.075
  chromosome:
  - 2c894b5d6f98be2b54870397fcac4e
  dx_mm: 4.776239981457421
  dy_mm: -16.575001397694123
  yaw_deg: 3.521186889071988
  fitness: 3.0641780075363974
  from_initial:
    dx_mm: 5.122112853674075
    dy_mm: -16.295489128030972
    yaw_deg: 3.416847671020623
  swing_mm: 9.78426697148548
- kind: translation
  direction_deg: 287.113
  chromosome:
  - 2c894b5d6f98be2b548603a7fcac4e
  dx_mm: 4.614180545338728
  dy_mm: -14.986365637928165
  yaw_deg: 3.4497779921804783
  fitness: 3.2266970600258893
  from_initial:
    dx_mm: 4.734963007234271
    dy_mm: -14.081975609877409
    yaw_deg: 3.4875843704661125
  swing_mm: 9.874721401388955
- kind: translation
  direction_deg: 294.509
  chromosome:
  - 86ac2b1c9d5d6b9e9f109f721dbaef
  dx_mm: 5.8871555244364355
  dy_mm: -12.912739005128987
  yaw_deg: 4.679449803721134
  fitness: 1.8847822802245011
  from_initial:
    dx_mm: 5.774368344160939
    dy_mm: -12.68289204323452
    yaw_deg: 4.614045987569941
  swing_mm: 7.758260348692859
- kind: translation
  direction_deg: 292.164
  chromosome:
  - 2c894b5d6f979e2b548603a7fcad3e
  dx_mm: 4.594720586173093
  dy_mm: -11.279236122181395
  yaw_deg: 1.6668329621197149
  fitness: 4.332778593851237
  from_initial:
    dx_mm: 4.98184071789664
    dy_mm: -11.809353396761448
    yaw_deg: 1.5701155450051747
  swing_mm: 6.444340704208788
- kind: translation
  direction_deg: 298.859
  chromosome:
  - 86a79c0c8f396b8f9f108f721db2fb
  dx_mm: 4.575050699882011
  dy_mm: -8.30160165961098
  yaw_deg: 2.712944268142987
  fitness: 2.701847642738914
  from_initial:
    dx_mm: 4.660801823429691
    dy_mm: -7.8228821835158895
    yaw_deg: 2.3126285450423074
  swing_mm: 8.157403202716383
- kind: translation
  direction_deg: 305.987
  chromosome:
  - 86a7ac0c8f396b8f9f118f721db2fb
  dx_mm: 4.492465539021241
  dy_mm: -6.186365405087343
  yaw_deg: 2.1715556850712043
  fitness: 2.1556740016193627
  from_initial:
    dx_mm: 4.568065392456982
    dy_mm: -5.687616377888142
    yaw_deg: 1.5951998991354193
  swing_mm: 6.369455757604977
- kind: translation
  direction_deg: 313.936
  chromosome:
  - 8885b184db9cf8bb7121e11ef463f2
  dx_mm: 4.441143131558759
  dy_mm: -4.60918429686858
  yaw_deg: 1.2803245752921097
  fitness: 2.4408004639395853
  from_initial:
    dx_mm: 7.684284757979298
    dy_mm: -10.895948830131568
    yaw_deg: 5.137534557999153
  swing_mm: 2.1655925730650476
- kind: translation
  direction_deg: 326.53
  chromosome:
  - 4b597ee94c76957c6d178a21c9615b
  dx_mm: 5.853015523487182
  dy_mm: -3.8696275726357143
  yaw_deg: 0.2496670490713035
  fitness: 2.1938750273175534
  from_initial:
    dx_mm: 5.635053507631445
    dy_mm: -3.993012641440932
    yaw_deg: -0.11114018823703901
  swing_mm: 5.293838439894671
- kind: translation
  direction_deg: 356.787
  chromosome:
  - b66f7788b1e283cb8df09a8303e149
  dx_mm: 5.714949453514525
  dy_mm: -0.3207911898811972
  yaw_deg: 0.9139261869806342
  fitness: 3.681072557639973
  from_initial:
    dx_mm: 6.290149455839955
    dy_mm: 0.1841561823916878
    yaw_deg: 1.2353520614074718
  swing_mm: 4.701856879900376
- kind: translation
  direction_deg: 1.578
  chromosome:
  - b66f7788b1e283cb7df09a8303e149
  dx_mm: 5.646087014571453
  dy_mm: 0.15550350604578708
  yaw_deg: 0.795069195796737
  fitness: 3.658808957918067
  from_initial:
    dx_mm: 5.631505083341442
    dy_mm: 0.7026164335065205
    yaw_deg: 0.9457233006578921
  swing_mm: 4.593057545401731
- kind: translation
  direction_deg: 29.105
  chromosome:
  - 099068fc1ed60f55fc7b3453694e1c
  dx_mm: 5.951274659002019
  dy_mm: 3.313170509420069
  yaw_deg: -0.5783648428667888
  fitness: 2.700875010407957
  from_initial:
    dx_mm: 5.421965263265762
    dy_mm: 4.272189883291486
    yaw_deg: -1.422011314581072
  swing_mm: 3.6173782095703833
- kind: translation
  direction_deg: 39.108
  chromosome:
  - a4c3d127bba4e955af6a819216b29a
  dx_mm: 5.3499886242829096
  dy_mm: 4.349131243453549
  yaw_deg: -0.5055903368042974
  fitness: 2.9647152187083297
  from_initial:
    dx_mm: 5.229992396215515
    dy_mm: 4.6064960487505635
    yaw_deg: -0.4956373361260498
  swing_mm: 7.1287649369490165
- kind: translation
  direction_deg: 52.351
  chromosome:
  - 7973d4e24510ee608d946160e362a2
  dx_mm: 5.12640512972204
  dy_mm: 6.644926489980172
  yaw_deg: -3.967891376719127
  fitness: 2.8569477340165013
  from_initial:
    dx_mm: 4.786596486604295
    dy_mm: 6.53395542401831
    yaw_deg: -4.010869355631632
  swing_mm: 8.785594688676074
- kind: translation
  direction_deg: 60.19
  chromosome:
  - 7953d4e24510ef607d944160e362a2
  dx_mm: 5.446054734763987
  dy_mm: 9.505333966365527
  yaw_deg: -3.6032067142077038
  fitness: 2.4735694096011707
  from_initial:
    dx_mm: 5.057367136628681
    dy_mm: 9.601543832278344
    yaw_deg: -3.5530210605672456
  swing_mm: 6.757686373434924
- kind: translation
  direction_deg: 65.119
  chromosome:
  - 23f102f65f8787b1e183cb9df1ab85
  dx_mm: 4.652113039330064
  dy_mm: 10.030859929409466
  yaw_deg: 2.1028736697205392
  fitness: 4.881689188392471
  from_initial:
    dx_mm: 4.784571979493402
    dy_mm: 10.1932416994054
    yaw_deg: 2.4035893563218034
  swing_mm: 4.075848983790756
- kind: translation
  direction_deg: 64.985
  chromosome:
  - 7953d4e24510ef608d946160e362a2
  dx_mm: 5.979747370015305
  dy_mm: 12.814953576334013
  yaw_deg: -4.49908111207313
  fitness: 1.7457189302993472
  from_initial:
    dx_mm: 5.774368350679533
    dy_mm: 12.682892045405877
    yaw_deg: -4.614045995029147
  swing_mm: 7.810408845818193
- kind: translation
  direction_deg: 69.582
  chromosome:
  - 01e0a8e365c07885c173db9bf1ba72
  dx_mm: 5.379136586554331
  dy_mm: 14.449932999949562
  yaw_deg: 4.53528422147364
  fitness: 2.9467088698454136
  from_initial:
    dx_mm: -2.4676345606817063
    dy_mm: 5.195564142732661
    yaw_deg: 2.2398790784160743
  swing_mm: 7.328221139201188
- kind: translation
  direction_deg: 74.743
  chromosome:
  - a0aa746ab9aeb4b9e6fb89464aabde
  dx_mm: 4.621994127670413
  dy_mm: 16.945626530805676
  yaw_deg: 0.24509712733178163
  fitness: 3.4831081649904876
  from_initial:
    dx_mm: 4.279339685662667
    dy_mm: 16.85097281786538
    yaw_deg: -0.027285022308196755
  swing_mm: 2.9652916747198983
- kind: translation
  direction_deg: 77.024
  chromosome:
  - a0aa746ab9beb4bae6fc89464aabde
  dx_mm: 4.2145271504130974
  dy_mm: 18.289556579561875
  yaw_deg: 0.10363570003634721
  fitness: 3.1904202463635016
  from_initial:
    dx_mm: 3.7398443276880426
    dy_mm: 18.20496041481793
    yaw_deg: -0.2182654331577027
  swing_mm: 3.1619534363661104
- kind: translation
  direction_deg: 77.903
  chromosome:
  - d376371362b399fc6841d4a3929066
  dx_mm: 4.317233342930585
  dy_mm: 20.143786669160875
  yaw_deg: -1.4543118437234648
  fitness: 3.293779966360438
  from_initial:
    dx_mm: 3.682019747806496
    dy_mm: 19.030905703872314
    yaw_deg: -1.559606873361335
  swing_mm: 7.907037480744807
- kind: translation
  direction_deg: 79.529
  chromosome:
  - 877b3d2c9e5ffe2fe70f447d7c2454
  dx_mm: 4.160297811802356
  dy_mm: 22.510348339214588
  yaw_deg: -6.944884156782347
  fitness: 3.4522380815875673
  from_initial:
    dx_mm: 3.90597592215462
    dy_mm: 22.3145009115975
    yaw_deg: -7.051756852187758
  swing_mm: 3.397307181604732
- kind: translation
  direction_deg: 77.819
  chromosome:
  - 776a4d0a9c0eee1ef70f447e7b3473
  dx_mm: 5.2168879902142695
  dy_mm: 24.16730024613451
  yaw_deg: -5.996809674574587
  fitness: 2.985179565962438
  from_initial:
    dx_mm: 5.428195389878913
    dy_mm: 23.914637061835258
    yaw_deg: -6.2093306686176435
  swing_mm: 2.1958347734599264
- kind: translation
  direction_deg: 81.519
  chromosome:
  - c1e2404bf98079354140bb49e98d47
  dx_mm: 4.11022303867217
  dy_mm: 27.563662196204827
  yaw_deg: -0.5178946984554452
  fitness: 2.597324987748153
  from_initial:
    dx_mm: 3.942664645372295
    dy_mm: 27.875108419828525
    yaw_deg: -0.6642327466680489
  swing_mm: 26.925497874009412
- kind: translation
  direction_deg: 80.53
  chromosome:
  - c1e2404bf98079354140bb49e99d47
  dx_mm: 4.9850985173673195
  dy_mm: 29.88669036730508
  yaw_deg: 0.11681560392540043
  fitness: 3.3883567305139564
  from_initial:
    dx_mm: 4.734468597314926
    dy_mm: 30.23623169414796
    yaw_deg: -0.03450806164091205
  swing_mm: 29.0264361422738
- kind: translation
  direction_deg: 80.166
  chromosome:
  - c2e2404be98079344140bb59e99d47
  dx_mm: 5.253885484167129
  dy_mm: 30.308361676893707
  yaw_deg: -0.4600559358153324
  fitness: 2.7381843399693877
  from_initial:
    dx_mm: 5.307054090940313
    dy_mm: 31.07402695540977
    yaw_deg: -0.5497764471719482
  swing_mm: 31.213756605045855
- kind: translation
  direction_deg: 80.311
  chromosome:
  - c1e3404bf98179353140b95af89d47
  dx_mm: 5.750384822969262
  dy_mm: 33.679672455137066
  yaw_deg: -0.579783525511817
  fitness: 2.5817031625401556
  from_initial:
    dx_mm: 6.580785948384579
    dy_mm: 37.068055374152145
    yaw_deg: -0.4492419960821857
  swing_mm: 26.480308647900458
- kind: translation
  direction_deg: 81.909
  chromosome:
  - c1e2404bf88179253140ba58f89d47
  dx_mm: 4.925616590097146
  dy_mm: 34.648513404980996
  yaw_deg: -0.609825288358442
  fitness: 3.950743543967126
  from_initial:
    dx_mm: 5.1018997949487375
    dy_mm: 35.61192317436634
    yaw_deg: -0.9015616499715354
  swing_mm: 27.753387052830035
- kind: translation
  direction_deg: 81.567
  chromosome:
  - c1e2404bf98179253140b959f89d47
  dx_mm: 5.3932738201376775
  dy_mm: 36.379906838060066
  yaw_deg: -0.07966022291812444
  fitness: 4.3762057285375775
  from_initial:
    dx_mm: 5.3210535462621396
    dy_mm: 37.20650976869744
    yaw_deg: -0.23785039972373434
  swing_mm: 27.467760835112912
- kind: translation
  direction_deg: 279.874
  chromosome:
  - 38d98e059678f7e3988ca9bde073b5
  dx_mm: 6.677302862366483
  dy_mm: -38.36067509407318
  yaw_deg: -0.08811856891443207
  fitness: 11.960215875413617
  from_initial:
    dx_mm: 6.92361226305231
    dy_mm: -39.04102121496853
    yaw_deg: 0.020575693057322448
  swing_mm: 39.53272000164298
- kind: translation
  direction_deg: 279.924
  chromosome:
  - 38d804059670f6a398aea99da073c4
  dx_mm: 6.4427903818359065
  dy_mm: -36.8241961226522
  yaw_deg: 0.3821814132110255
  fitness: 9.533225719632467
  from_initial:
    dx_mm: 5.412167595769978
    dy_mm: -35.118657407964136
    yaw_deg: 0.1720620993300894
  swing_mm: 55.25453965573349
- kind: translation
  direction_deg: 281.286
  chromosome:
  - a8a90ae94d6d068c296434b00ecf44
  dx_mm: 6.938940734879267
  dy_mm: -34.77173177316968
  yaw_deg: -0.5243045296446621
  fitness: 7.8909516028058
  from_initial:
    dx_mm: 7.0579458657948075
    dy_mm: -35.140569636181816
    yaw_deg: -0.5578824144206201
  swing_mm: 35.452191003552024
- kind: translation
  direction_deg: 282.005
  chromosome:
  - a8a90ae94d6d068c296434b00ecf54
  dx_mm: 6.960753162131184
  dy_mm: -32.733988745054496
  yaw_deg: -0.7742504694618302
  fitness: 9.336071943240523
  from_initial:
    dx_mm: 6.2554118409223385
    dy_mm: -32.66664310394567
    yaw_deg: -0.6110981579150474
  swing_mm: 37.958068583571816
- kind: translation
  direction_deg: 282.947
  chromosome:
  - 28d90e059671f5e3988ca9bde073c5
  dx_mm: 6.9974291545178895
  dy_mm: -30.438071560014585
  yaw_deg: 1.6385573520765102
  fitness: 7.257280845161491
  from_initial:
    dx_mm: 6.99643810108629
    dy_mm: -31.206474250978943
    yaw_deg: 1.4788035885227606
  swing_mm: 54.2146618456726
- kind: translation
  direction_deg: 282.2
  chromosome:
  - a8a90ad94d6d059c296444b00ecf44
  dx_mm: 6.209751201079829
  dy_mm: -28.721345846743034
  yaw_deg: 0.39333914224252764
  fitness: 7.87801084234268
  from_initial:
    dx_mm: 5.6583883596617
    dy_mm: -26.17220554409991
    yaw_deg: 0.2797875491177844
  swing_mm: 39.387366364993234
- kind: translation
  direction_deg: 283.237
  chromosome:
  - 7894c283dbabf09c7201d018d375b2
  dx_mm: 6.31113718161267
  dy_mm: -26.829399241151503
  yaw_deg: 6.860302048756358
  fitness: 6.028176545860748
  from_initial:
    dx_mm: 6.36586188141244
    dy_mm: -27.078240388473024
    yaw_deg: 7.125238736617768
  swing_mm: 4.643910520690651
- kind: translation
  direction_deg: 286.48
  chromosome:
  - a885b384db9cf0bb8101c118e163f1
  dx_mm: 7.169161050607746
  dy_mm: -24.234070867081634
  yaw_deg: 7.34525483319663
  fitness: 5.382975447978179
  from_initial:
    dx_mm: 7.148712194653976
    dy_mm: -23.879794459141035
    yaw_deg: 7.273062232117688
  swing_mm: 4.5141285844975965
- kind: translation
  direction_deg: 286.306
  chromosome:
  - 8985b164db9bf0bb9011e11ad463f2
  dx_mm: 6.7634728834115
  dy_mm: -23.120354493435052
  yaw_deg: 4.844450869039568
  fitness: 3.2789617311886357
  from_initial:
    dx_mm: 6.740478177172438
    dy_mm: -22.515721941037473
    yaw_deg: 4.659583406810692
  swing_mm: 2.7981191423514784
- kind: translation
  direction_deg: 285.99
  chromosome:
  - 8985b174db9cf0bb8011e11bd463f2
  dx_mm: 6.046451183380465
  dy_mm: -21.100248819545314
  yaw_deg: 5.888925285712686
  fitness: 3.1224998418784087
  from_initial:
    dx_mm: 6.075374885473392
    dy_mm: -20.750697018491245
    yaw_deg: 5.9203527941312775
  swing_mm: 2.6540242012239883
- kind: translation
  direction_deg: 289.018
  chromosome:
  - 8985b174db9cf0ba8011e11ad453f2
  dx_mm: 6.674043021506103
  dy_mm: -19.362949685671524
  yaw_deg: 5.762688455852907
  fitness: 4.174892994417578
  from_initial:
    dx_mm: 6.765013527195033
    dy_mm: -19.14961425934062
    yaw_deg: 5.7967442306360395
  swing_mm: 3.8059941690529553
- kind: translation
  direction_deg: 293.925
  chromosome:
  - ed1ec70f547e8c3453777a540aac0e
  dx_mm: 7.139926287102736
  dy_mm: -16.093274190941848
  yaw_deg: -4.307821806376692
  fitness: 1.9142108198342012
  from_initial:
    dx_mm: 6.634729167027614
    dy_mm: -16.26842367399005
    yaw_deg: -4.528888396039428
  swing_mm: 3.4610342429296908
- kind: translation
  direction_deg: 294.072
  chromosome:
  - b4aae5dc79684aabdb90aa7169bbad
  dx_mm: 6.595033344392672
  dy_mm: -14.762414116312716
  yaw_deg: 0.6868770770163173
  fitness: 2.974327065142464
  from_initial:
    dx_mm: 6.363473956168803
    dy_mm: -14.653900202626772
    yaw_deg: 0.32887492563885773
  swing_mm: 4.279813107448444
- kind: translation
  direction_deg: 294.61
  chromosome:
  - 86ac2b1c9d5d6b9e9f109f721dbaaf
  dx_mm: 6.085515568930797
  dy_mm: -13.28557529967641
  yaw_deg: 4.168597115034062
  fitness: 1.564441369971929
  from_initial:
    dx_mm: 5.976172816760041
    dy_mm: -12.998588095193826
    yaw_deg: 4.100140752213283
  swing_mm: 9.081879744618996
- kind: translation
  direction_deg: 298.162
  chromosome:
  - 86ac2b1c9d596b9e9f10af721dbaef
  dx_mm: 6.274578929167923
  dy_mm: -11.72048643196038
  yaw_deg: 4.387913007610975
  fitness: 2.5554230022175877
  from_initial:
    dx_mm: 6.012632630023197
    dy_mm: -11.44707487403284
    yaw_deg: 4.247274979554433
  swing_mm: 7.498782334178936
- kind: translation
  direction_deg: 308.5
  chromosome:
  - ef708d947060f370c6795854e10d04
  dx_mm: 7.077104676277382
  dy_mm: -8.897039345594635
  yaw_deg: -4.72384568686544
  fitness: 3.7479463265094957
  from_initial:
    dx_mm: 6.76464952351141
    dy_mm: -8.488782565659172
    yaw_deg: -4.892768725947376
  swing_mm: 11.443983042729897
- kind: translation
  direction_deg: 314.771
  chromosome:
  - fc0ee50f565a7c3462684e1e08a178
  dx_mm: 7.828653786659094
  dy_mm: -7.8914046159844915
  yaw_deg: -1.808847296833997
  fitness: 2.3664240049326493
  from_initial:
    dx_mm: 8.961287450103567
    dy_mm: -9.376875533832383
    yaw_deg: -2.0933209176568006
  swing_mm: 2.421447039043208
- kind: translation
  direction_deg: 329.491
  chromosome:
  - 4b597ee94b76957d7d168a21c9625b
  dx_mm: 7.708441749231931
  dy_mm: -4.542174491235086
  yaw_deg: 1.105873572472055
  fitness: 2.859026835328443
  from_initial:
    dx_mm: 7.710939863881061
    dy_mm: -4.125736978584974
    yaw_deg: 0.40136144024448356
  swing_mm: 4.907360289712967
- kind: translation
  direction_deg: 333.004
  chromosome:
  - 27bca4f9559f6b829216b399a4c3d1
  dx_mm: 7.536003389867141
  dy_mm: -3.8390923815033307
  yaw_deg: -0.5683912548889721
  fitness: 2.149578559953599
  from_initial:
    dx_mm: 7.390279411007043
    dy_mm: -3.8068875858231497
    yaw_deg: -0.7639868704715509
  swing_mm: 3.963217218722083
- kind: translation
  direction_deg: 357.282
  chromosome:
  - b66e7788b1e283cb8df09a9303e149
  dx_mm: 7.395878094357883
  dy_mm: -0.3510908024254299
  yaw_deg: 1.530910194001753
  fitness: 3.0443459818563534
  from_initial:
    dx_mm: 8.376789685198007
    dy_mm: -0.5945019993708153
    yaw_deg: 1.8932547316419808
  swing_mm: 4.031479127286905
- kind: translation
  direction_deg: 7.401
  chromosome:
  - f563f18875a374db9cf1bb8141e108
  dx_mm: 7.145817727553872
  dy_mm: 0.928268701444968
  yaw_deg: 2.5120036119028577
  fitness: 2.103897186210349
  from_initial:
    dx_mm: 7.436793578961801
    dy_mm: 0.5780202201751309
    yaw_deg: 2.51098716494426
  swing_mm: 6.330412966899983
- kind: translation
  direction_deg: 28.308
  chromosome:
  - 099029f41ed60f55797c3256784e4d
  dx_mm: 6.0757583705058185
  dy_mm: 3.2726109848614007
  yaw_deg: 0.15724993474609905
  fitness: 2.53217599749612
  from_initial:
    dx_mm: 6.188493627585477
    dy_mm: 2.37787243506072
    yaw_deg: 0.3391477118846975
  swing_mm: 7.901139855916743
- kind: translation
  direction_deg: 34.761
  chromosome:
  - a4c3d127bcb4f9559f6b729216b299
  dx_mm: 6.809524675188096
  dy_mm: 4.7258514210897715
  yaw_deg: -0.38091924387367426
  fitness: 1.9498894133453581
  from_initial:
    dx_mm: 6.712670186257784
    dy_mm: 4.939769033394773
    yaw_deg: -0.4468401726543678
  swing_mm: 4.481572325871031
- kind: translation
  direction_deg: 44.308
  chromosome:
  - 94c3d127bca4e9559f6a829216b29a
  dx_mm: 7.822723309857277
  dy_mm: 7.635889661151456
  yaw_deg: -0.6237324338792685
  fitness: 1.9113494851762962
  from_initial:
    dx_mm: 7.8583684144846
    dy_mm: 7.212007546186431
    yaw_deg: -0.6108046329456294
  swing_mm: 2.0134753541682535
- kind: translation
  direction_deg: 57.48
  chromosome:
  - 23f101f65e8787b0e184cb9df1ab75
  dx_mm: 6.275171599058
  dy_mm: 9.842575428841032
  yaw_deg: 3.090585922363752
  fitness: 2.4718105233667753
  from_initial:
    dx_mm: 6.492869883460932
    dy_mm: 10.236703370872066
    yaw_deg: 3.005676725448182
  swing_mm: 2.2058179971363994
- kind: translation
  direction_deg: 57.793
  chromosome:
  - 23e102f65e8787b0e184cb9cf1ab85
  dx_mm: 7.39681236498777
  dy_mm: 11.742840466803564
  yaw_deg: 3.6333823425177787
  fitness: 2.0760226442996927
  from_initial:
    dx_mm: 7.615649928576951
    dy_mm: 12.062038188964701
    yaw_deg: 3.497835629092709
  swing_mm: 1.85770612347227
- kind: translation
  direction_deg: 65.61
  chromosome:
  - 7953d4e24511ef608d946160e362a2
  dx_mm: 6.016542225428788
  dy_mm: 13.269753440420097
  yaw_deg: -4.4579701233889235
  fitness: 1.9918171838177554
  from_initial:
    dx_mm: 5.737607630779439
    dy_mm: 12.889413517588991
    yaw_deg: -4.508049729338818
  swing_mm: 8.114434447001406
- kind: translation
  direction_deg: 63.838
  chromosome:
  - 5a551a9644526f558eb55423137697
  dx_mm: 7.284471127758165
  dy_mm: 14.828809775210479
  yaw_deg: -0.8083988776253406
  fitness: 1.8456256539356857
  from_initial:
    dx_mm: 6.916716850849264
    dy_mm: 14.605192555411092
    yaw_deg: -0.6723517746885393
  swing_mm: 1.6354627246845423
- kind: translation
  direction_deg: 65.7
  chromosome:
  - 4b45199546525f558db554310366b9
  dx_mm: 7.552029480399632
  dy_mm: 16.7261040965086
  yaw_deg: 0.27225859334345137
  fitness: 2.514216129675347
  from_initial:
    dx_mm: 7.447586447990578
    dy_mm: 16.473799468520884
    yaw_deg: 0.3181639336690652
  swing_mm: 3.1957128134926243
- kind: translation
  direction_deg: 68.121
  chromosome:
  - 4a551a9644526f558eb55423137697
  dx_mm: 7.5516295192658145
  dy_mm: 18.805336640216453
  yaw_deg: -0.7465699444968047
  fitness: 3.4055365961542075
  from_initial:
    dx_mm: 7.299226846058052
    dy_mm: 18.862181844884407
    yaw_deg: -0.6098324372730402
  swing_mm: 4.9211625816366515
- kind: translation
  direction_deg: 71.531
  chromosome:
  - 90a9726bb9aeb5bad6fc89475aabce
  dx_mm: 7.218037942396448
  dy_mm: 21.611522311032942
  yaw_deg: 1.8459542042470112
  fitness: 6.2038588548263
  from_initial:
    dx_mm: 7.192390629629014
    dy_mm: 21.745856924077366
    yaw_deg: 1.5624154810461466
  swing_mm: 5.623398188011049
- kind: translation
  direction_deg: 72.488
  chromosome:
  - aa81048c329fa3452f1a0899dc792c
  dx_mm: 7.373609110324917
  dy_mm: 23.36898455652185
  yaw_deg: -1.3379382963848652
  fitness: 4.984493956423623
  from_initial:
    dx_mm: 7.328111074907826
    dy_mm: 24.06141580412738
    yaw_deg: -1.345005221612978
  swing_mm: 35.915388875752704
- kind: translation
  direction_deg: 73.916
  chromosome:
  - 7c2d3f2c580efe1ee70f447e7b2463
  dx_mm: 7.001551308180462
  dy_mm: 24.282312789083072
  yaw_deg: -8.683486982248553
  fitness: 1.9874809122505537
  from_initial:
    dx_mm: 6.859628663076384
    dy_mm: 24.128939333442023
    yaw_deg: -8.673561913871927
  swing_mm: 6.032414674236641
- kind: translation
  direction_deg: 75.818
  chromosome:
  - 884e3c499268fd2eb50f56758c3364
  dx_mm: 6.622500113012615
  dy_mm: 26.20729922721613
  yaw_deg: -7.041885937597975
  fitness: 2.4926592534315866
  from_initial:
    dx_mm: 6.9708715168719335
    dy_mm: 26.459495563523394
    yaw_deg: -7.08203296776119
  swing_mm: 6.222323550782911
- kind: translation
  direction_deg: 75.565
  chromosome:
  - 5da11e93e1e230fc6b1394a3f5e3bf
  dx_mm: 7.5710786076916055
  dy_mm: 29.41213411723848
  yaw_deg: -0.3819506815554244
  fitness: 4.6823461353442095
  from_initial:
    dx_mm: 7.83785660521575
    dy_mm: 30.811946529781668
    yaw_deg: -0.4757687996820876
  swing_mm: 36.954447919755395
- kind: translation
  direction_deg: 79.18
  chromosome:
  - c1e2404bf98179253140b959e89d47
  dx_mm: 6.036741010274319
  dy_mm: 31.58450918325722
  yaw_deg: -0.5934926173999526
  fitness: 4.410073196774429
  from_initial:
    dx_mm: 5.953420667044349
    dy_mm: 32.42505092401384
    yaw_deg: -0.7432149416892333
  swing_mm: 25.403166078341666
- kind: translation
  direction_deg: 79.662
  chromosome:
  - c1e2404bf98179253141b859e89d47
  dx_mm: 6.058016030999475
  dy_mm: 33.20892699543771
  yaw_deg: -0.41824910338558186
  fitness: 4.307584959779743
  from_initial:
    dx_mm: 5.991996590132206
    dy_mm: 33.54320532896778
    yaw_deg: -0.6639339247973272
  swing_mm: 25.26490604299012
- kind: translation
  direction_deg: 79.636
  chromosome:
  - c1e3404bf98179353140b959f89d47
  dx_mm: 6.441900408611106
  dy_mm: 35.22497327341183
  yaw_deg: -0.3095428389583026
  fitness: 4.703185055947559
  from_initial:
    dx_mm: 6.811895337255023
    dy_mm: 37.24281111534429
    yaw_deg: -0.43489373864719494
  swing_mm: 26.428623714126914
- kind: translation
  direction_deg: 79.477
  chromosome:
  - c1e2404bf98179253140c859f99d47
  dx_mm: 6.800250192724587
  dy_mm: 36.6100449686424
  yaw_deg: 0.14095783049384727
  fitness: 5.060976492363309
  from_initial:
    dx_mm: 6.761170415228305
    dy_mm: 37.23036704605592
    yaw_deg: -0.015708084956168992
  swing_mm: 30.12850488641353
- kind: translation
  direction_deg: 283.91
  chromosome:
  - 38d90e059670f6e3988bb9bde073b5
  dx_mm: 9.224607480612082
  dy_mm: -37.24650001728449
  yaw_deg: 0.35236515451148653
  fitness: 5.811306705596212
  from_initial:
    dx_mm: 9.46490612480999
    dy_mm: -38.43100235540924
    yaw_deg: 0.1461319263793763
  swing_mm: 42.63813830261738
- kind: translation
  direction_deg: 283.418
  chromosome:
  - 467eeb2387d3e5f7566cdad082cd60
  dx_mm: 8.468383583089157
  dy_mm: -35.49583433922727
  yaw_deg: 2.5922070958202923
  fitness: 5.714450177568631
  from_initial:
    dx_mm: 8.098895961537284
    dy_mm: -35.363279799799024
    yaw_deg: 2.3934753068449472
  swing_mm: 39.96249496226409
- kind: translation
  direction_deg: 286.277
  chromosome:
  - 28d90e059760f6e3988ca9bde073c5
  dx_mm: 9.633508945273443
  dy_mm: -32.99367300514538
  yaw_deg: 1.7201039107347846
  fitness: 4.820935402954798
  from_initial:
    dx_mm: 9.695802676465522
    dy_mm: -34.120184929231925
    yaw_deg: 1.582256466019959
  swing_mm: 52.94247985329795
- kind: translation
  direction_deg: 286.949
  chromosome:
  - 9345ef1908aaeb7a3cbb71147d329f
  dx_mm: 9.208056786308843
  dy_mm: -30.21518956573241
  yaw_deg: 0.45087630103034343
  fitness: 5.19517598736736
  from_initial:
    dx_mm: 9.33132831176257
    dy_mm: -30.817502667648125
    yaw_deg: 0.34813796834502747
  swing_mm: 41.15686035197188
- kind: translation
  direction_deg: 289.08
  chromosome:
  - 9325ff1a08a9dc783cbb81147c349f
  dx_mm: 9.721422124847988
  dy_mm: -28.105090648773338
  yaw_deg: -0.5127483436384151
  fitness: 3.056921842994794
  from_initial:
    dx_mm: 9.790747552379077
    dy_mm: -28.59463700426585
    yaw_deg: -0.6381949248160195
  swing_mm: 42.55674962207819
- kind: translation
  direction_deg: 289.787
  chromosome:
  - a325ef1a08a9dc783cbb82147d349f
  dx_mm: 9.95381405326712
  dy_mm: -27.667301947212792
  yaw_deg: -0.07319492719589683
  fitness: 2.6034049732019033
  from_initial:
    dx_mm: 10.221501541276028
    dy_mm: -28.558468729580326
    yaw_deg: -0.15137112724749993
  swing_mm: 41.43875000958053
- kind: translation
  direction_deg: 291.162
  chromosome:
  - 9325ef1a08a9dc783cbb81147d349f
  dx_mm: 9.979358702907344
  dy_mm: -25.779120303023042
  yaw_deg: -1.0039406452286976
  fitness: 3.084602564965451
  from_initial:
    dx_mm: 10.310767016946677
    dy_mm: -26.167791531720034
    yaw_deg: -1.0101206571389785
  swing_mm: 46.24723902871487
- kind: translation
  direction_deg: 291.725
  chromosome:
  - 8325ef1a08a9dc773cbb81147d349f
  dx_mm: 8.959032978875943
  dy_mm: -22.484399631844898
  yaw_deg: -0.3867323104043344
  fitness: 3.692888132222079
  from_initial:
    dx_mm: 9.162397928505358
    dy_mm: -22.99762570661315
    yaw_deg: -0.4466030773015609
  swing_mm: 51.214710697810844
- kind: translation
  direction_deg: 296.365
  chromosome:
  - fe1fd70f438c7c2444877a3e0ea53d
  dx_mm: 9.951218336833945
  dy_mm: -20.077474859453027
  yaw_deg: -6.068723610390327
  fitness: 2.3878932984526466
  from_initial:
    dx_mm: 8.865880283408924
    dy_mm: -19.34321802033743
    yaw_deg: -6.3339477892978175
  swing_mm: 3.481693595033337
- kind: translation
  direction_deg: 296.715
  chromosome:
  - b4bae6fc99674abbeb90a9826ac9af
  dx_mm: 9.60680351672192
  dy_mm: -19.088891580029355
  yaw_deg: 1.2994087897459674
  fitness: 3.1126119185301633
  from_initial:
    dx_mm: 9.253877765257762
    dy_mm: -19.01940729848909
    yaw_deg: 0.9211791860569118
  swing_mm: 2.8271049042715464
- kind: translation
  direction_deg: 301.373
  chromosome:
  - b4b9e5fc79684aabdd90aa7169bbad
  dx_mm: 9.97257866364339
  dy_mm: -16.354803426241105
  yaw_deg: 0.13105128976188382
  fitness: 1.9655670308179565
  from_initial:
    dx_mm: 9.58274392064943
    dy_mm: -16.24535253322611
    yaw_deg: -0.10569292018771148
  swing_mm: 2.2373619625631407
- kind: translation
  direction_deg: 301.394
  chromosome:
  - fd0ed60f557b7c346a784e1d4b9078
  dx_mm: 9.670025802767203
  dy_mm: -15.845467682623093
  yaw_deg: -3.7720254179820865
  fitness: 1.4123109226619044
  from_initial:
    dx_mm: 10.158185589570934
    dy_mm: -17.435118890657964
    yaw_deg: -4.378539025264162
  swing_mm: 2.5674632087609126
- kind: translation
  direction_deg: 303.515
  chromosome:
  - 86ac3b1c9d5d6b9e9f109b721dbbaf
  dx_mm: 9.166249685662505
  dy_mm: -13.841040709719351
  yaw_deg: 4.24451527938742
  fitness: 2.7192896769382044
  from_initial:
    dx_mm: 9.191825404632322
    dy_mm: -12.268477778409755
    yaw_deg: 3.721449937844565
  swing_mm: 10.064747408170568
- kind: translation
  direction_deg: 313.229
  chromosome:
  - fc1ed60f557c7c3453684e1c099068
  dx_mm: 9.843090762580367
  dy_mm: -10.471192319512657
  yaw_deg: -2.2737315564079124
  fitness: 2.7560766955786478
  from_initial:
    dx_mm: 10.652332970850786
    dy_mm: -11.832386651216947
    yaw_deg: -2.720895617362422
  swing_mm: 2.378348610728464
- kind: translation
  direction_deg: 315.425
  chromosome:
  - fc0ee50f565a7c3462684e1f08a178
  dx_mm: 8.157357382657992
  dy_mm: -8.03732517052915
  yaw_deg: -1.8794023520490057
  fitness: 2.2937874535678446
  from_initial:
    dx_mm: 8.934620100637995
    dy_mm: -9.33568373146601
    yaw_deg: -2.127028145019439
  swing_mm: 2.288173266167165
- kind: translation
  direction_deg: 318.469
  chromosome:
  - fd1ab50f567d7c3364884e3c099268
  dx_mm: 8.65147764297739
  dy_mm: -7.662421813499302
  yaw_deg: -0.517808865365599
  fitness: 2.144690391415628
  from_initial:
    dx_mm: 8.805804313594056
    dy_mm: -8.706120962867216
    yaw_deg: -0.7812874611102298
  swing_mm: 7.627135962039422
- kind: translation
  direction_deg: 335.859
  chromosome:
  - f66b9597b1e383cbacf0aa8303e329
  dx_mm: 9.564829824564406
  dy_mm: -4.286808183825958
  yaw_deg: 1.697153867520317
  fitness: 2.68334375609793
  from_initial:
    dx_mm: 9.533226021586303
    dy_mm: -4.106299393232454
    yaw_deg: 1.8480553670707172
  swing_mm: 4.248408648018978
- kind: translation
  direction_deg: 341.344
  chromosome:
  - a4664c6f64d3b574310385c87c25b7
  dx_mm: 9.675433579269345
  dy_mm: -3.2667284178236793
  yaw_deg: 1.4386661222965929
  fitness: 2.694763762302175
  from_initial:
    dx_mm: 9.469913592279003
    dy_mm: -2.764750726331788
    yaw_deg: 1.4034709325302606
  swing_mm: 2.098650358363947
- kind: translation
  direction_deg: 348.159
  chromosome:
  - a3664c6d64d3b574311385c87c25b7
  dx_mm: 8.814811097265313
  dy_mm: -1.8481094462155212
  yaw_deg: 1.4184554101164526
  fitness: 1.9514181441926794
  from_initial:
    dx_mm: 8.271059999323587
    dy_mm: -1.66206017677884
    yaw_deg: 1.4947745726620427
  swing_mm: 4.041431555149621
- kind: translation
  direction_deg: 3.875
  chromosome:
  - f563f18875b374db9cf1bb8141e108
  dx_mm: 8.173042355250702
  dy_mm: 0.5535340159985426
  yaw_deg: 2.409074532661159
  fitness: 2.106365397307249
  from_initial:
    dx_mm: 8.394129056761882
    dy_mm: 0.17594848425302212
    yaw_deg: 2.458996964133411
  swing_mm: 6.4664337850649565
- kind: translation
  direction_deg: 25.111
  chromosome:
  - 099069fc1cd60f57797c3256784f1d
  dx_mm: 8.427356256887183
  dy_mm: 3.949623234195448
  yaw_deg: -0.900395492298108
  fitness: 1.4358724897562445
  from_initial:
    dx_mm: 6.408024501486039
    dy_mm: 2.9685859762517914
    yaw_deg: -0.8354254107253212
  swing_mm: 3.267612731274201
- kind: translation
  direction_deg: 26.76
  chromosome:
  - 099069fc1cd60f57797c3257784f1d
  dx_mm: 8.106921690728829
  dy_mm: 4.088003243241246
  yaw_deg: -0.7764275566467854
  fitness: 1.4080064569276847
  from_initial:
    dx_mm: 6.489370809452755
    dy_mm: 3.214988993333493
    yaw_deg: -0.7473845892519531
  swing_mm: 3.309405472637838
- kind: translation
  direction_deg: 37.361
  chromosome:
  - d8425b5b587ee94d76957d6d168a20
  dx_mm: 9.77641115575885
  dy_mm: 7.4641567764880214
  yaw_deg: 1.268838688643875
  fitness: 2.5439575073849583
  from_initial:
    dx_mm: 9.812727296573213
    dy_mm: 7.3124195040489415
    yaw_deg: 1.3109846395915437
  swing_mm: 2.6748256746507333
- kind: translation
  direction_deg: 41.671
  chromosome:
  - d8425b5b587ee94d76957d6d168a02
  dx_mm: 9.330595690185024
  dy_mm: 8.30489569912248
  yaw_deg: -0.06438203232997619
  fitness: 1.8699143846238693
  from_initial:
    dx_mm: 9.510462465972473
    dy_mm: 8.215334430617952
    yaw_deg: -0.19821645750980313
  swing_mm: 1.635967338860325
- kind: translation
  direction_deg: 50.164
  chromosome:
  - 02f37af66e8787b1e283cb9ff0ab84
  dx_mm: 9.577462476329895
  dy_mm: 11.480594854611622
  yaw_deg: 1.4202042851679633
  fitness: 2.5824651473547435
  from_initial:
    dx_mm: 6.748176382267716
    dy_mm: 10.429650215704802
    yaw_deg: 0.8875902397593506
  swing_mm: 6.092160640392998
- kind: translation
  direction_deg: 59.269
  chromosome:
  - 23f102f65e8787b0e184cb9df1ab85
  dx_mm: 8.066977001323211
  dy_mm: 13.569613528211327
  yaw_deg: 4.357621352314132
  fitness: 3.0228420277547805
  from_initial:
    dx_mm: 8.455158144016528
    dy_mm: 14.024947862388945
    yaw_deg: 4.192462138175591
  swing_mm: 2.7206824812081183
- kind: translation
  direction_deg: 57.741
  chromosome:
  - 13f102f65e8787b0e184cb9df1ab85
  dx_mm: 9.375510264444406
  dy_mm: 14.854223054294533
  yaw_deg: 4.808565592226255
  fitness: 3.0476010116797143
  from_initial:
    dx_mm: 9.95818835030818
    dy_mm: 15.621474745519714
    yaw_deg: 4.717157532444115
  swing_mm: 2.790288218663524
- kind: translation
  direction_deg: 61.943
  chromosome:
  - 4c351a9546406f55aeb554331275b8
  dx_mm: 9.394951363235108
  dy_mm: 17.627083886560335
  yaw_deg: -0.6428429079586193
  fitness: 2.307991758334855
  from_initial:
    dx_mm: 9.029037494568467
    dy_mm: 17.48386056121964
    yaw_deg: -0.6218732166372133
  swing_mm: 3.221095194810417
- kind: translation
  direction_deg: 65.056
  chromosome:
  - 4b451a9546406f559eb554331276b8
  dx_mm: 8.6173299540826
  dy_mm: 18.527303747035823
  yaw_deg: -0.6304872964934042
  fitness: 1.711420259491511
  from_initial:
    dx_mm: 8.609035141411304
    dy_mm: 18.346443846658957
    yaw_deg: -0.5306447583338905
  swing_mm: 4.328755735390086
- kind: translation
  direction_deg: 65.074
  chromosome:
  - 01e028d365c07885c173db9bf0bb72
  dx_mm: 9.91229371819647
  dy_mm: 21.329344726550204
  yaw_deg: 5.065240456229677
  fitness: 2.875806424404896
  from_initial:
    dx_mm: 9.116242790683
    dy_mm: 20.26109929023699
    yaw_deg: 4.9977346101270985
  swing_mm: 3.7305128079466687
- kind: translation
  direction_deg: 66.765
  chromosome:
  - 01e028d365c07a858173db9bf0bb82
  dx_mm: 9.597489481561624
  dy_mm: 22.355026668403603
  yaw_deg: 6.195112236863674
  fitness: 2.889374239382009
  from_initial:
    dx_mm: 9.311090609628026
    dy_mm: 22.169122182789977
    yaw_deg: 6.282397205225266
  swing_mm: 2.6207089044937324
- kind: translation
  direction_deg: 70.859
  chromosome:
  - aa71047c329ea3462e1a0899cc782c
  dx_mm: 8.902845606533244
  dy_mm: 25.65048926421388
  yaw_deg: -0.5816167100414158
  fitness: 3.8210961382740987
  from_initial:
    dx_mm: 8.79957371913664
    dy_mm: 26.013024023239108
    yaw_deg: -0.646639446831396
  swing_mm: 30.829426654538022
- kind: translation
  direction_deg: 69.728
  chromosome:
  - aa81047c329ea3462f1a0899cc782c
  dx_mm: 9.622505355393184
  dy_mm: 26.051848037110272
  yaw_deg: -0.2528460972530525
  fitness: 4.26932602019324
  from_initial:
    dx_mm: 9.592824575365135
    dy_mm: 26.391298184945555
    yaw_deg: -0.36422699733444913
  swing_mm: 31.99386114138076
- kind: translation
  direction_deg: 72.068
  chromosome:
  - aa81047c329fa3462f1a0899dc782c
  dx_mm: 9.285957188102184
  dy_mm: 28.695784590103386
  yaw_deg: -0.25826023370039525
  fitness: 3.4334485372575867
  from_initial:
    dx_mm: 9.099680819873152
    dy_mm: 28.87240237586076
    yaw_deg: -0.32744152883097394
  swing_mm: 32.64058794561265
- kind: translation
  direction_deg: 73.789
  chromosome:
  - ba81047c329fa4252f1918a9dc782c
  dx_mm: 8.764902346546272
  dy_mm: 30.146926723543466
  yaw_deg: -0.45024451435597523
  fitness: 2.4234405768442233
  from_initial:
    dx_mm: 8.553928694084327
    dy_mm: 30.514529486276643
    yaw_deg: -0.5541026350144672
  swing_mm: 38.23873256671546
- kind: translation
  direction_deg: 74.317
  chromosome:
  - ba81137c329fa3251f1928a9dc781c
  dx_mm: 9.127895655911196
  dy_mm: 32.51121440021374
  yaw_deg: -1.5537003486568928
  fitness: 3.1118376218333603
  from_initial:
    dx_mm: 8.882888250487747
    dy_mm: 32.747498587060655
    yaw_deg: -1.6738828949148234
  swing_mm: 39.82906010295623
- kind: translation
  direction_deg: 75.949
  chromosome:
  - c1e2404bf98179253030b959f89d47
  dx_mm: 8.602904350849476
  dy_mm: 34.3751836637107
  yaw_deg: -0.1171653265393251
  fitness: 5.6999560832836424
  from_initial:
    dx_mm: 8.55699799456953
    dy_mm: 34.91017706829333
    yaw_deg: -0.27954161374634234
  swing_mm: 29.033544078475774
- kind: translation
  direction_deg: 77.064
  chromosome:
  - c1e3404cf98179353140b959f8ad47
  dx_mm: 8.764177267819075
  dy_mm: 38.15661124436227
  yaw_deg: 0.4893635901578548
  fitness: 6.190690605982933
  from_initial:
    dx_mm: 8.309528173943518
    dy_mm: 38.60899884429383
    yaw_deg: 0.6058346390086963
  swing_mm: 26.241695290821788
- kind: translation
  direction_deg: 286.301
  chromosome:
  - 38d90e059670f7e3988ca9bde073b5
  dx_mm: 10.910751774413848
  dy_mm: -37.30900213986124
  yaw_deg: 1.0324781280067097
  fitness: 5.522318339108201
  from_initial:
    dx_mm: 10.758308565259414
    dy_mm: -38.21902921200441
    yaw_deg: 0.9299229417710954
  swing_mm: 45.97574717773324
- kind: translation
  direction_deg: 287.609
  chromosome:
  - 28d90e059670f6e3988cb9bde073b5
  dx_mm: 11.405324029287623
  dy_mm: -35.934399017870575
  yaw_deg: 2.2984829584019026
  fitness: 4.578176945454689
  from_initial:
    dx_mm: 11.931760636916163
    dy_mm: -37.03257580509405
    yaw_deg: 2.108579079543841
  swing_mm: 51.8366731919383
- kind: translation
  direction_deg: 287.501
  chromosome:
  - 28d90e059670f6e3988ca9bde073b5
  dx_mm: 10.705920871376117
  dy_mm: -33.95211698385907
  yaw_deg: 1.601376249576878
  fitness: 4.290144365912502
  from_initial:
    dx_mm: 10.656607895368081
    dy_mm: -35.15417629192336
    yaw_deg: 1.4975719214621532
  swing_mm: 52.94749649032239
- kind: translation
  direction_deg: 289.55
  chromosome:
  - 9335ef1908aaeb793cbb71147d329f
  dx_mm: 10.67533167158808
  dy_mm: -30.063631795325
  yaw_deg: -0.3951278022337119
  fitness: 3.1649157214629895
  from_initial:
    dx_mm: 10.821015273067822
    dy_mm: -30.446486718109536
    yaw_deg: -0.4350832230917561
  swing_mm: 41.4467772018657
- kind: translation
  direction_deg: 289.648
  chromosome:
  - 9336ef1908aaeb793cbb71147d329e
  dx_mm: 10.578906505841712
  dy_mm: -29.630503077482707
  yaw_deg: -0.07435535869667342
  fitness: 2.993344729875522
  from_initial:
    dx_mm: 10.69062432690559
    dy_mm: -30.048684284267317
    yaw_deg: -0.12398120336194936
  swing_mm: 40.36754417358835
- kind: translation
  direction_deg: 290.424
  chromosome:
  - 9325ef1a08a9dc783cba81147d329f
  dx_mm: 10.198686874070047
  dy_mm: -27.38762381451544
  yaw_deg: -1.1109179972868335
  fitness: 3.3550638880544357
  from_initial:
    dx_mm: 10.365428064236443
    dy_mm: -27.736739971016373
    yaw_deg: -1.1848964292113846
  swing_mm: 41.80792349018111
- kind: translation
  direction_deg: 295.366
  chromosome:
  - ed3ec60f44597c3256784e1d499869
  dx_mm: 11.912315542717511
  dy_mm: -25.125951957282624
  yaw_deg: -5.962706237616899
  fitness: 1.8628001851286404
  from_initial:
    dx_mm: 11.446017171595612
    dy_mm: -24.621775129654726
    yaw_deg: -6.102551373298934
  swing_mm: 2.2803448997844984
- kind: translation
  direction_deg: 294.668
  chromosome:
  - fe1ee70f547e8c3453777a540aac0e
  dx_mm: 10.935043735097867
  dy_mm: -23.809795822431507
  yaw_deg: -5.864091111314808
  fitness: 2.0264678088991386
  from_initial:
    dx_mm: 10.226326892680483
    dy_mm: -23.520161948755206
    yaw_deg: -6.063532531113327
  swing_mm: 1.635368193073114
- kind: translation
  direction_deg: 296.525
  chromosome:
  - fe1fd70f438d7c2444877a3e0ea53d
  dx_mm: 10.39227357021202
  dy_mm: -20.820646986481727
  yaw_deg: -6.196506966731848
  fitness: 2.275236021877422
  from_initial:
    dx_mm: 9.173065121063692
    dy_mm: -19.83425307343629
    yaw_deg: -6.406061300894249
  swing_mm: 3.06368370209911
- kind: translation
  direction_deg: 299.805
  chromosome:
  - b4bae7fc99664abbeb90aa826ac99f
  dx_mm: 10.457030513166378
  dy_mm: -18.25509036663007
  yaw_deg: 1.012241988578202
  fitness: 2.878081708794128
  from_initial:
    dx_mm: 9.911617000517452
    dy_mm: -18.21721940608183
    yaw_deg: 0.6429742109813538
  swing_mm: 2.5226773906019946
- kind: translation
  direction_deg: 302.26
  chromosome:
  - b4bad7fc99674abbeb90aa826ac8af
  dx_mm: 11.135025972451185
  dy_mm: -17.64092903504714
  yaw_deg: 0.9828196650822896
  fitness: 2.8190333814927877
  from_initial:
    dx_mm: 10.419543364406023
    dy_mm: -17.345675731206487
    yaw_deg: 0.6667763871184214
  swing_mm: 2.5591899096636115
- kind: translation
  direction_deg: 303.591
  chromosome:
  - b4aae5fc79684aabdb90aa7169bbaf
  dx_mm: 10.098680575395605
  dy_mm: -15.204629593392129
  yaw_deg: 0.16787257585258358
  fitness: 2.1801111734796024
  from_initial:
    dx_mm: 9.445010558898705
    dy_mm: -14.526508520187646
    yaw_deg: -0.24206113349687816
  swing_mm: 2.4180014592410495
- kind: translation
  direction_deg: 311.561
  chromosome:
  - b4b9e5fc79684aabdd90aa7169bb2d
  dx_mm: 11.891937662045837
  dy_mm: -13.412705661274487
  yaw_deg: -1.2956383475852724
  fitness: 2.921059648520896
  from_initial:
    dx_mm: 11.728350281744344
    dy_mm: -15.064365522784554
    yaw_deg: -1.273313885650841
  swing_mm: 4.369127872851953
- kind: translation
  direction_deg: 317.89
  chromosome:
  - fd0eb50e568d7c3364784e3c099169
  dx_mm: 11.674004404048414
  dy_mm: -10.551806067979632
  yaw_deg: -2.1238676859373165
  fitness: 2.8016989016471836
  from_initial:
    dx_mm: 12.50298388680072
    dy_mm: -11.130560051866567
    yaw_deg: -2.2194863416497808
  swing_mm: 3.168249641043537
- kind: translation
  direction_deg: 317.168
  chromosome:
  - ec1dc60f55797c3256784e1d098069
  dx_mm: 10.366426795889087
  dy_mm: -9.61005908343135
  yaw_deg: -3.0511785903533317
  fitness: 2.388119198376246
  from_initial:
    dx_mm: 10.466850322037702
    dy_mm: -9.945189482242775
    yaw_deg: -3.129333436286881
  swing_mm: 3.338465564725156
- kind: translation
  direction_deg: 329.118
  chromosome:
  - 5b587ee94d76957d6d168a01d8425b
  dx_mm: 11.247513173384265
  dy_mm: -6.726705996802976
  yaw_deg: 0.3016097912621109
  fitness: 1.721237460081495
  from_initial:
    dx_mm: 10.680576659950017
    dy_mm: -6.393488016706351
    yaw_deg: -0.13705545421414025
  swing_mm: 1.4541053343192012
- kind: translation
  direction_deg: 336.638
  chromosome:
  - f24d20ff808d966060f370c7695844
  dx_mm: 10.182986400776645
  dy_mm: -4.398506845095712
  yaw_deg: -2.6839561676568557
  fitness: 1.754866184797829
  from_initial:
    dx_mm: 9.653192678900277
    dy_mm: -4.165344684958588
    yaw_deg: -2.549066673474053
  swing_mm: 9.18429967746455
- kind: translation
  direction_deg: 343.328
  chromosome:
  - e24d04ef708d947060f370c6795854
  dx_mm: 10.228590469014225
  dy_mm: -3.063323544761367
  yaw_deg: -2.6162793094304346
  fitness: 2.555268700496134
  from_initial:
    dx_mm: 9.432248224392037
    dy_mm: -3.0458196297301336
    yaw_deg: -2.406954104470212
  swing_mm: 6.758096787714801
- kind: translation
  direction_deg: 350.141
  chromosome:
  - a4664c6f64d3b574311385c87c25b7
  dx_mm: 10.593114542450477
  dy_mm: -1.8410572977359965
  yaw_deg: 0.8875223374697176
  fitness: 1.672310022222871
  from_initial:
    dx_mm: 10.26526900288271
    dy_mm: -1.259347799917223
    yaw_deg: 0.8636724161840105
  swing_mm: 1.6761101881783937
- kind: translation
  direction_deg: 9.283
  chromosome:
  - 5b99b383da49ec7a374a8bce909b2c
  dx_mm: 10.040506461721826
  dy_mm: 1.6410883950175115
  yaw_deg: -0.5837851809289818
  fitness: 1.3704207532405759
  from_initial:
    dx_mm: 10.19359500114952
    dy_mm: 1.297653274254088
    yaw_deg: -0.8525209991975686
  swing_mm: 1.3071621673866098
- kind: translation
  direction_deg: 15.203
  chromosome:
  - 1db2fb86a7ab0c8f396b8f9f108f72
  dx_mm: 10.789456493759285
  dy_mm: 2.931945152878605
  yaw_deg: 2.928360630641854
  fitness: 2.237959161727735
  from_initial:
    dx_mm: 9.432244059751584
    dy_mm: 3.0458455261438035
    yaw_deg: 2.4069530596100845
  swing_mm: 6.475080786446477
- kind: translation
  direction_deg: 27.12
  chromosome:
  - a4a78127beabe975ee6a82f206a289
  dx_mm: 11.038537204188085
  dy_mm: 5.653533267284477
  yaw_deg: -0.14112432870599825
  fitness: 3.430876695550128
  from_initial:
    dx_mm: 11.07200988762312
    dy_mm: 6.045677647378764
    yaw_deg: -0.2094230105249912
  swing_mm: 3.2619570870520547
- kind: translation
  direction_deg: 31.085
  chromosome:
  - a4a79127bda4e975de6a82b206b289
  dx_mm: 11.020075884027232
  dy_mm: 6.643729039227633
  yaw_deg: 0.014862160467147154
  fitness: 2.159535653088031
  from_initial:
    dx_mm: 11.292667062630718
    dy_mm: 6.930679748314596
    yaw_deg: 0.19301355196656245
  swing_mm: 2.1193199483810967
- kind: translation
  direction_deg: 42.594
  chromosome:
  - 03e14af66f8897b1e283cb8df0aa84
  dx_mm: 10.593086733996401
  dy_mm: 9.738940216822208
  yaw_deg: 2.0275287292951636
  fitness: 2.1037546884600515
  from_initial:
    dx_mm: 8.389570846999382
    dy_mm: 6.0886465494545465
    yaw_deg: 1.5759679085761351
  swing_mm: 2.52837878265326
- kind: translation
  direction_deg: 41.906
  chromosome:
  - 03e14af66f7897b1e083cb8df0aa84
  dx_mm: 11.524782659751393
  dy_mm: 10.342759371271395
  yaw_deg: 2.167250249263063
  fitness: 2.0431107245819717
  from_initial:
    dx_mm: 11.025781467178804
    dy_mm: 10.3221479295975
    yaw_deg: 2.0643756533555395
  swing_mm: 2.4282449494330467
- kind: translation
  direction_deg: 46.436
  chromosome:
  - 03e22bf66f8788b1e383cb8ef0aa84
  dx_mm: 11.948642033713853
  dy_mm: 12.563136573863488
  yaw_deg: 2.2873371184883258
  fitness: 1.5972170724879633
  from_initial:
    dx_mm: 12.277538213832111
    dy_mm: 13.008233279716562
    yaw_deg: 2.294530512565073
  swing_mm: 2.1906373693290475
- kind: translation
  direction_deg: 55.795
  chromosome:
  - 4b55199645526f558eb55424038697
  dx_mm: 10.679400375219362
  dy_mm: 15.711380682234285
  yaw_deg: 0.6198464924639107
  fitness: 2.7191705631913106
  from_initial:
    dx_mm: 10.174628709422072
    dy_mm: 15.42482588927613
    yaw_deg: 0.6991981003831237
  swing_mm: 2.5914049732519877
- kind: translation
  direction_deg: 58.049
  chromosome:
  - 4c451a9546406f55aeb554331276b8
  dx_mm: 10.78622278923493
  dy_mm: 17.294626745149706
  yaw_deg: -0.8582210354014466
  fitness: 3.644183135062711
  from_initial:
    dx_mm: 10.243048599449924
    dy_mm: 17.051118032851846
    yaw_deg: -0.7647581758058262
  swing_mm: 3.1002777952674805
- kind: translation
  direction_deg: 61.791
  chromosome:
  - 4b45189536506f557eb54414036698
  dx_mm: 10.054394129130884
  dy_mm: 18.744102900427485
  yaw_deg: -0.9303185614812417
  fitness: 3.0511425638502128
  from_initial:
    dx_mm: 9.875075023201935
    dy_mm: 18.493764292621183
    yaw_deg: -0.8249796881347762
  swing_mm: 2.722709818496265
- kind: translation
  direction_deg: 59.87
  chromosome:
  - 01e018d365c17885c283dcabf0bc72
  dx_mm: 11.980614481653909
  dy_mm: 20.643057624551606
  yaw_deg: 6.44610099686372
  fitness: 2.514064054862965
  from_initial:
    dx_mm: 16.42990309134135
    dy_mm: 25.864123655604406
    yaw_deg: 7.950887137657066
  swing_mm: 2.778278663421904
- kind: translation
  direction_deg: 62.541
  chromosome:
  - 11e028d365c17895c273dcacf0ab72
  dx_mm: 11.696808022729867
  dy_mm: 22.50829765435293
  yaw_deg: 5.223455248785703
  fitness: 2.2212655439755875
  from_initial:
    dx_mm: 11.659633172927796
    dy_mm: 22.42902324385472
    yaw_deg: 5.375403652252912
  swing_mm: 3.782667315667581
- kind: translation
  direction_deg: 64.41
  chromosome:
  - 11e028d367c17895c273dcacf0ab72
  dx_mm: 11.570143185775166
  dy_mm: 24.160072352075993
  yaw_deg: 5.481600251354416
  fitness: 2.436245775035185
  from_initial:
    dx_mm: 11.147308143113827
    dy_mm: 23.814774326810262
    yaw_deg: 5.604337120559206
  swing_mm: 3.580833724721261
- kind: translation
  direction_deg: 67.459
  chromosome:
  - 01e018c465b28885c373dcacf0bb72
  dx_mm: 10.82044546230201
  dy_mm: 26.070203601226368
  yaw_deg: 6.386488932970094
  fitness: 7.80504200790031
  from_initial:
    dx_mm: 8.307258026641026
    dy_mm: 22.96212381868547
    yaw_deg: 6.119965752302691
  swing_mm: 5.346668480289631
- kind: translation
  direction_deg: 69.841
  chromosome:
  - a0aa736ab35afe1fe71e9a21c9625b
  dx_mm: 10.546102388814756
  dy_mm: 28.727161839121912
  yaw_deg: -2.018064496045304
  fitness: 8.246042989324458
  from_initial:
    dx_mm: 9.87760390865006
    dy_mm: 27.92382788518509
    yaw_deg: -2.5654283210972304
  swing_mm: 10.085013853152692
- kind: translation
  direction_deg: 72.166
  chromosome:
  - ba81047c329fa3352f1a0899dc782c
  dx_mm: 10.231747018033776
  dy_mm: 31.80282832266991
  yaw_deg: -0.9352320698392661
  fitness: 3.0895917462711595
  from_initial:
    dx_mm: 10.07972685525589
    dy_mm: 32.129286190654575
    yaw_deg: -1.0171954602837838
  swing_mm: 38.83997281641738
- kind: translation
  direction_deg: 72.308
  chromosome:
  - ba81047c329fa3352f1a0899dc783c
  dx_mm: 10.223672745948964
  dy_mm: 32.05002987426327
  yaw_deg: -1.004284172787854
  fitness: 2.873667266466933
  from_initial:
    dx_mm: 10.086091155972431
    dy_mm: 32.32770152212508
    yaw_deg: -1.0744292529639454
  swing_mm: 38.233469979916904
- kind: translation
  direction_deg: 73.242
  chromosome:
  - aa81047c329fa3252f1918a9dc882c
  dx_mm: 10.329600695238854
  dy_mm: 34.30322658193137
  yaw_deg: -1.1548728689420091
  fitness: 5.801522729708577
  from_initial:
    dx_mm: 10.07349652039822
    dy_mm: 34.39072089464024
    yaw_deg: -1.2342268851500657
  swing_mm: 36.39222043902844
- kind: translation
  direction_deg: 73.071
  chromosome:
  - 30099d1f0c2bdce38f642a91a73892
  dx_mm: 11.56487210855057
  dy_mm: 37.99587840371436
  yaw_deg: -1.9218683446410285
  fitness: 8.89806703820444
  from_initial:
    dx_mm: 11.377616873343007
    dy_mm: 37.38468763197883
    yaw_deg: -1.9551143753336357
  swing_mm: 22.937430868924558
- kind: translation
  direction_deg: 289.702
  chromosome:
  - dccccd5b9ca2b7fb16931c51ae07f9
  dx_mm: 12.891579438353517
  dy_mm: -36.001105375097445
  yaw_deg: 0.06592507471604173
  fitness: 6.3587525267116325
  from_initial:
    dx_mm: 12.91286229341923
    dy_mm: -34.38594671756128
    yaw_deg: -0.14228599958089
  swing_mm: 10.442982459481808
- kind: translation
  direction_deg: 291.729
  chromosome:
  - dccccd5b9ca2b7fb16931851ae07f9
  dx_mm: 13.946569482434601
  dy_mm: -34.993908028196
  yaw_deg: -0.5450837962063521
  fitness: 7.745988300723434
  from_initial:
    dx_mm: 13.341279280179673
    dy_mm: -32.413273225479884
    yaw_deg: -0.34633332240657116
  swing_mm: 10.788116645495709
- kind: translation
  direction_deg: 292.108
  chromosome:
  - dccccd5b9caab7fb569318d9ae07f9
  dx_mm: 13.088419855665045
  dy_mm: -32.220625183613876
  yaw_deg: 0.03118504124308892
  fitness: 6.14468114839175
  from_initial:
    dx_mm: 12.697799155875106
    dy_mm: -31.768162253188923
    yaw_deg: -0.149330710396892
  swing_mm: 12.850482837122302
- kind: translation
  direction_deg: 291.395
  chromosome:
  - a3252f1a0899dc782cb981147d329f
  dx_mm: 12.525570039917486
  dy_mm: -31.970375317268736
  yaw_deg: -2.2754318070623345
  fitness: 6.078806541851135
  from_initial:
    dx_mm: 12.536984134970275
    dy_mm: -32.394048421561536
    yaw_deg: -2.385273398632005
  swing_mm: 37.53804178114799
- kind: translation
  direction_deg: 292.304
  chromosome:
  - 9325ef1908aaeb793cbb71147d329f
  dx_mm: 12.223516856606242
  dy_mm: -29.797352865018603
  yaw_deg: -0.8218401615307107
  fitness: 6.255451249611646
  from_initial:
    dx_mm: 12.42338025581814
    dy_mm: -30.150160130145203
    yaw_deg: -0.8459635046375787
  swing_mm: 43.48429799863187
- kind: translation
  direction_deg: 295.193
  chromosome:
  - ff1fd70f448d7c2434777a2e2ea83f
  dx_mm: 12.414993548854646
  dy_mm: -26.390987739110564
  yaw_deg: -6.540434770068505
  fitness: 9.39917400504185
  from_initial:
    dx_mm: 9.84628699818461
    dy_mm: -23.441885030118563
    yaw_deg: -5.887245537786134
  swing_mm: 5.330822886479369
- kind: translation
  direction_deg: 296.798
  chromosome:
  - ed3ec60f44797c3256784e1d499749
  dx_mm: 12.717508054582446
  dy_mm: -25.178776908444522
  yaw_deg: -6.170273841082489
  fitness: 1.54351410980962
  from_initial:
    dx_mm: 12.117854275545126
    dy_mm: -24.861874725486288
    yaw_deg: -6.381332407520026
  swing_mm: 2.582321112113497
- kind: translation
  direction_deg: 299.257
  chromosome:
  - ed3ec60f54797c3256784e0d499869
  dx_mm: 13.231018386684156
  dy_mm: -23.618956254773586
  yaw_deg: -5.514049491597035
  fitness: 2.122533022387914
  from_initial:
    dx_mm: 12.688058639579715
    dy_mm: -23.21785545317168
    yaw_deg: -5.681558579378741
  swing_mm: 2.5129173561117377
- kind: translation
  direction_deg: 300.783
  chromosome:
  - ee1ee70f447e7b2453777a4d0a9c0e
  dx_mm: 12.772243752308254
  dy_mm: -21.4401259368552
  yaw_deg: -5.935140514019579
  fitness: 2.428474155698213
  from_initial:
    dx_mm: 12.101967567142806
    dy_mm: -21.907586050928995
    yaw_deg: -6.215040847424949
  swing_mm: 2.473529359928278
- kind: translation
  direction_deg: 304.61
  chromosome:
  - fe1ed70f347e7b2563777a4d0a9c0e
  dx_mm: 13.242778257092162
  dy_mm: -19.18957343340348
  yaw_deg: -5.103967445468156
  fitness: 4.168255217378157
  from_initial:
    dx_mm: 12.469369527196747
    dy_mm: -19.237148479677767
    yaw_deg: -5.2466844652563935
  swing_mm: 4.581688730773002
- kind: translation
  direction_deg: 308.457
  chromosome:
  - fd1ee50e548a7c342e694e1e09a178
  dx_mm: 12.715384195268221
  dy_mm: -16.009924825050305
  yaw_deg: -3.8889736342832837
  fitness: 2.4321881594852353
  from_initial:
    dx_mm: 14.468091241530887
    dy_mm: -17.103601338864248
    yaw_deg: -4.253062921809328
  swing_mm: 2.3436857013962658
- kind: translation
  direction_deg: 312.996
  chromosome:
  - ec1ed50f547b7c2562784e1d09907a
  dx_mm: 13.390391229075746
  dy_mm: -14.361377048277667
  yaw_deg: -2.2887527790674906
  fitness: 1.7499153665346978
  from_initial:
    dx_mm: 12.94409053933115
    dy_mm: -14.779762950177014
    yaw_deg: -2.8519366104859682
  swing_mm: 3.845634141954516
- kind: translation
  direction_deg: 313.899
  chromosome:
  - ec1ec60f55797c3256784e1d099069
  dx_mm: 12.087633541918496
  dy_mm: -12.561484648788063
  yaw_deg: -2.454446467664383
  fitness: 1.2507162249621708
  from_initial:
    dx_mm: 12.087018316660709
    dy_mm: -12.821435090702908
    yaw_deg: -2.6549268535900903
  swing_mm: 2.7706958144340943
- kind: translation
  direction_deg: 317.761
  chromosome:
  - fd0eb50f568d7c336c784f38099168
  dx_mm: 13.127273448342663
  dy_mm: -11.919350093060036
  yaw_deg: -1.7981514472546438
  fitness: 2.6389828202731733
  from_initial:
    dx_mm: 11.563554399797246
    dy_mm: -11.500422645739377
    yaw_deg: -1.3548833420650672
  swing_mm: 2.7805929670995644
- kind: translation
  direction_deg: 324.897
  chromosome:
  - fc1eb50f557a7c34726c4d1d0991c1
  dx_mm: 12.259656455205452
  dy_mm: -8.617224576379009
  yaw_deg: -2.34999572024381
  fitness: 2.3462358263661116
  from_initial:
    dx_mm: 11.78790627471365
    dy_mm: -8.967669577612988
    yaw_deg: -2.61177474581178
  swing_mm: 10.035695716943792
- kind: translation
  direction_deg: 333.538
  chromosome:
  - f66f9797b1e383cbacf0aa8303e129
  dx_mm: 13.229071793288467
  dy_mm: -6.584822222732809
  yaw_deg: 2.3150635021582
  fitness: 1.9160430098519143
  from_initial:
    dx_mm: 14.54452126635685
    dy_mm: -6.475865817338578
    yaw_deg: 2.720707631675224
  swing_mm: 1.8895813927718101
- kind: translation
  direction_deg: 339.827
  chromosome:
  - f24d20ff718d966060f370c7595844
  dx_mm: 13.442136668392312
  dy_mm: -4.938680612405769
  yaw_deg: -2.5718120703519896
  fitness: 2.289046521654308
  from_initial:
    dx_mm: 12.252786477667112
    dy_mm: -4.918476481253621
    yaw_deg: -2.470835636401097
  swing_mm: 10.547710048374029
- kind: translation
  direction_deg: 343.044
  chromosome:
  - f24d20ff708e966060f370c7595844
  dx_mm: 12.62968451139229
  dy_mm: -3.8505963820565494
  yaw_deg: -2.293651825893324
  fitness: 2.9524273897581725
  from_initial:
    dx_mm: 11.74590668813688
    dy_mm: -4.023251664673123
    yaw_deg: -2.1072882047209798
  swing_mm: 11.552852619643701
- kind: translation
  direction_deg: 353.122
  chromosome:
  - a4664c6f6453b574311385c87c25b7
  dx_mm: 12.090737446375355
  dy_mm: -1.4584688122857459
  yaw_deg: 1.1633354842081352
  fitness: 1.8659418142543878
  from_initial:
    dx_mm: 12.325351390286555
    dy_mm: -0.6996818601626035
    yaw_deg: 0.7637632242036614
  swing_mm: 1.5705754545428015
- kind: translation
  direction_deg: 6.459
  chromosome:
  - 1dbaef86ac2b1c9d5d5b9e9f109f72
  dx_mm: 13.036851619923898
  dy_mm: 1.4759198223739387
  yaw_deg: 4.822233581544676
  fitness: 2.4865406999097814
  from_initial:
    dx_mm: 12.188685478059814
    dy_mm: 1.282245260344017
    yaw_deg: 4.652063273651897
  swing_mm: 6.712235662687243
- kind: translation
  direction_deg: 11.895
  chromosome:
  - 5b99f383de49ec7a374a8bce909b2c
  dx_mm: 13.683303306083241
  dy_mm: 2.882400312136715
  yaw_deg: -0.7455475748176663
  fitness: 2.725954192426293
  from_initial:
    dx_mm: 13.111921215508115
    dy_mm: 3.0408466924965305
    yaw_deg: -1.1339252083049935
  swing_mm: 7.256992406862614
- kind: translation
  direction_deg: 23.512
  chromosome:
  - 0a9178ec0ed40f548a7c2462784d1c
  dx_mm: 12.579640595460962
  dy_mm: 5.472798184748079
  yaw_deg: -1.003842858224195
  fitness: 1.5602422378395076
  from_initial:
    dx_mm: 13.02850805347287
    dy_mm: 5.292426488542865
    yaw_deg: -1.549714748390859
  swing_mm: 4.143309862967053
- kind: translation
  direction_deg: 24.384
  chromosome:
  - 0a9178ec0ed60f548a7c2462784d1c
  dx_mm: 13.36850152038966
  dy_mm: 6.059721847268389
  yaw_deg: -1.281429838770464
  fitness: 1.6630846391491139
  from_initial:
    dx_mm: 13.280356655177348
    dy_mm: 5.541325901580289
    yaw_deg: -1.8635286843421304
  swing_mm: 4.087579428167711
- kind: translation
  direction_deg: 36.31
  chromosome:
  - d841675b588fed5c45957d76157a22
  dx_mm: 12.18561484160137
  dy_mm: 8.954482053103618
  yaw_deg: 0.051843145146209205
  fitness: 1.748692867395297
  from_initial:
    dx_mm: 12.364899455986055
    dy_mm: 8.85731881589128
    yaw_deg: -0.0727575361230445
  swing_mm: 1.9049717561263242
- kind: translation
  direction_deg: 41.144
  chromosome:
  - 03f229f47f9787b1e283da9cf0aa83
  dx_mm: 13.306986109900446
  dy_mm: 11.626313243492952
  yaw_deg: 2.384484556076878
  fitness: 2.970157223776571
  from_initial:
    dx_mm: 13.33658572209276
    dy_mm: 11.591737013213745
    yaw_deg: 2.3475583043538437
  swing_mm: 2.137620627144099
- kind: translation
  direction_deg: 45.635
  chromosome:
  - 03f129f56e7787b2e383db9df0ab75
  dx_mm: 13.310445392598005
  dy_mm: 13.608905623580338
  yaw_deg: 2.5698783447825466
  fitness: 1.7028283653042846
  from_initial:
    dx_mm: 13.200906511266785
    dy_mm: 13.95067434343567
    yaw_deg: 2.5225056054505206
  swing_mm: 3.226439377665127
- kind: translation
  direction_deg: 47.395
  chromosome:
  - 13e129f66f8587b1e283da9df0ab84
  dx_mm: 13.125451076115583
  dy_mm: 14.271333200182823
  yaw_deg: 2.7918126059842576
  fitness: 2.2604005183451275
  from_initial:
    dx_mm: 13.07525367474297
    dy_mm: 14.725175852547615
    yaw_deg: 2.96337274160736
  swing_mm: 3.966656470847427
- kind: translation
  direction_deg: 51.22
  chromosome:
  - 03f139f67e8688b1f283db9ef0ae85
  dx_mm: 13.661021993950147
  dy_mm: 17.002922581500343
  yaw_deg: 4.1523915844172565
  fitness: 2.715249853491711
  from_initial:
    dx_mm: 13.429595380973524
    dy_mm: 17.602381668134008
    yaw_deg: 4.002997977469419
  swing_mm: 4.167149589870689
- kind: translation
  direction_deg: 56.818
  chromosome:
  - 01e018f563e28865a384db9cf0bb81
  dx_mm: 13.020770523191818
  dy_mm: 19.911512589970144
  yaw_deg: 7.759067952411009
  fitness: 3.634651919745438
  from_initial:
    dx_mm: 12.42365152767916
    dy_mm: 19.924501155506142
    yaw_deg: 7.841257264984217
  swing_mm: 5.944634095057471
- kind: translation
  direction_deg: 59.214
  chromosome:
  - 01e118d365c17885c283dcabe0ab73
  dx_mm: 12.110464234488791
  dy_mm: 20.326530074931135
  yaw_deg: 5.750831062363707
  fitness: 3.494392088035088
  from_initial:
    dx_mm: 11.901476448883873
    dy_mm: 19.976526026989724
    yaw_deg: 5.6482898389079645
  swing_mm: 9.78217021210053
- kind: translation
  direction_deg: 62.094
  chromosome:
  - 01e028d365c07895c073dbabf0bb72
  dx_mm: 12.149338540755748
  dy_mm: 22.94077319295299
  yaw_deg: 5.557528738642987
  fitness: 2.945991874060474
  from_initial:
    dx_mm: 11.364904687129153
    dy_mm: 21.702094476754052
    yaw_deg: 5.407077394827949
  swing_mm: 3.7878188337321603
- kind: translation
  direction_deg: 61.857
  chromosome:
  - 01e018d465b28885c373dbacf0bb72
  dx_mm: 12.892444145199342
  dy_mm: 24.102264352779688
  yaw_deg: 6.007763106072051
  fitness: 5.828351290796676
  from_initial:
    dx_mm: 10.255367653269325
    dy_mm: 21.134181709065626
    yaw_deg: 5.594256446822166
  swing_mm: 3.6349907324121613
- kind: translation
  direction_deg: 69.39
  chromosome:
  - 231c70e0f3d4bff64258c76d9bf56e
  dx_mm: 12.478174845835165
  dy_mm: 33.18053339561327
  yaw_deg: 2.4559793530608616
  fitness: 8.785707058719415
  from_initial:
    dx_mm: 12.066076195854864
    dy_mm: 33.23801612766681
    yaw_deg: 2.1023673677972123
  swing_mm: 20.05491455727073
- kind: translation
  direction_deg: 70.308
  chromosome:
  - 23333251f8066ce3ae4804e9a4635d
  dx_mm: 12.858063273607005
  dy_mm: 35.927124987443094
  yaw_deg: 0.28695645640894374
  fitness: 6.413911896939526
  from_initial:
    dx_mm: 12.912653671780102
    dy_mm: 34.38635365709386
    yaw_deg: 0.14213857695952226
  swing_mm: 10.520492711122513
- kind: translation
  direction_deg: 69.936
  chromosome:
  - 231c70e0f3d4cff66258c76d9bd56e
  dx_mm: 13.44923851497213
  dy_mm: 36.823551798216755
  yaw_deg: 2.391368034638481
  fitness: 8.352444159192942
  from_initial:
    dx_mm: 12.769521991037301
    dy_mm: 36.93246004781349
    yaw_deg: 1.9551242502566333
  swing_mm: 22.753623661116947
- kind: translation
  direction_deg: 71.313
  chromosome:
  - 23337251f8066ce3ae4824e9a4635d
  dx_mm: 13.414342405927986
  dy_mm: 39.66065884782947
  yaw_deg: -1.124253752331299
  fitness: 5.973875695447237
  from_initial:
    dx_mm: 13.400637578894175
    dy_mm: 39.63463701922295
    yaw_deg: -1.2037138927308157
  swing_mm: 11.74925442445483
- kind: translation
  direction_deg: 290.236
  chromosome:
  - 99c3fffa729b2ea1547464a2f008f0
  - cf5f239049d72d7715a759a9c04ed2
  dx_mm: 14.362442167394136
  dy_mm: -38.96064390743793
  yaw_deg: -4.242211229005822
  fitness: 26.50298453145543
  from_initial:
    dx_mm: 10.251135232291345
    dy_mm: -33.50130322851014
    yaw_deg: -2.303348235048715
  swing_mm: 21.772916821225017
- kind: translation
  direction_deg: 293.15
  chromosome:
  - 93252f1a0899dc782cb981147d329f
  dx_mm: 14.553703642068271
  dy_mm: -34.03799486936834
  yaw_deg: -2.2936240556810716
  fitness: 6.55176995099878
  from_initial:
    dx_mm: 14.503989522417577
    dy_mm: -34.51535422705538
    yaw_deg: -2.4090676070617887
  swing_mm: 40.488772874776075
- kind: translation
  direction_deg: 293.486
  chromosome:
  - 93252f1a08a9dc782cb981147d329f
  dx_mm: 14.28504781525041
  dy_mm: -32.8748445786835
  yaw_deg: -2.2609564197528202
  fitness: 6.351753698070458
  from_initial:
    dx_mm: 14.233869161210816
    dy_mm: -33.3699056059547
    yaw_deg: -2.393475552505165
  swing_mm: 41.32462697836057
- kind: translation
  direction_deg: 297.573
  chromosome:
  - 2afe3f5b1d4caaa7152a09d6c25e82
  - 32efbf5a1d469aa715a65fa9c04ed3
  dx_mm: 14.720743901327698
  dy_mm: -28.190225345849043
  yaw_deg: 5.525687955709872
  fitness: 5.674377329972293
  from_initial:
    dx_mm: 14.468958070112489
    dy_mm: -28.770468340824223
    yaw_deg: 5.1851714100040205
  swing_mm: 4.902767550482366
- kind: translation
  direction_deg: 300.316
  chromosome:
  - fe3fe70f448d7c235c877b3d2c9abe
  dx_mm: 15.410110987347345
  dy_mm: -26.354393331216663
  yaw_deg: -7.61697087409974
  fitness: 5.268346461738263
  from_initial:
    dx_mm: 14.685689988266752
    dy_mm: -26.099129114980194
    yaw_deg: -7.774672116638423
  swing_mm: 4.911178297935457
- kind: translation
  direction_deg: 300.68
  chromosome:
  - 3af53f5a1d6daaa7952a19d6c35e82
  - 33efbf5a1d578aa715a65faec14ed4
  dx_mm: 14.722696158629189
  dy_mm: -24.815600424678202
  yaw_deg: 5.917783419770785
  fitness: 4.977879823240633
  from_initial:
    dx_mm: 14.452790031851805
    dy_mm: -25.022070803825446
    yaw_deg: 6.050446380613272
  swing_mm: 3.521975673872547
- kind: translation
  direction_deg: 302.468
  chromosome:
  - fe1fe70f448d7c2354877a3d2c9a3e
  dx_mm: 14.56686726062727
  dy_mm: -22.893490592808252
  yaw_deg: -6.836333119607411
  fitness: 2.4900280397199
  from_initial:
    dx_mm: 13.897922686665053
    dy_mm: -22.15997078128554
    yaw_deg: -6.921345805679067
  swing_mm: 2.8594261915062207
- kind: translation
  direction_deg: 304.17
  chromosome:
  - fe1ee70f347e7b2463777a4d0a9c0e
  dx_mm: 14.797561514502696
  dy_mm: -21.798694436444357
  yaw_deg: -6.186703458894293
  fitness: 3.311764529983222
  from_initial:
    dx_mm: 14.139357424244748
    dy_mm: -21.938769123723667
    yaw_deg: -6.352282490373375
  swing_mm: 4.018199526493212
- kind: translation
  direction_deg: 310.796
  chromosome:
  - fd0ee50f547a7c3462694e1e09a178
  dx_mm: 15.633149740824477
  dy_mm: -18.113429288832982
  yaw_deg: -3.700809055501237
  fitness: 2.1347917911202963
  from_initial:
    dx_mm: 15.639974842406371
    dy_mm: -19.007947302415875
    yaw_deg: -4.055823330520075
  swing_mm: 1.9087105510341524
- kind: translation
  direction_deg: 311.028
  chromosome:
  - fd0ee50f547a7c3462694e1e09a17c
  dx_mm: 15.631340104339888
  dy_mm: -17.96424667752013
  yaw_deg: -3.71046800374464
  fitness: 2.1726363341444035
  from_initial:
    dx_mm: 15.388867193299761
    dy_mm: -18.533279774829886
    yaw_deg: -4.0873199291427005
  swing_mm: 2.0286911641201346
- kind: translation
  direction_deg: 316.458
  chromosome:
  - fc1ed60f55797c3256784e1d099069
  dx_mm: 15.98198216086301
  dy_mm: -15.188418293085128
  yaw_deg: -3.465671588875219
  fitness: 2.2535489586842368
  from_initial:
    dx_mm: 15.64701226373081
    dy_mm: -15.49260859477669
    yaw_deg: -3.6636885724787183
  swing_mm: 2.7707199095446104
- kind: translation
  direction_deg: 321.23
  chromosome:
  - 5b588efe3d17956d6d086b26d84159
  dx_mm: 15.954460840838177
  dy_mm: -12.813851669598659
  yaw_deg: 1.6124806885868246
  fitness: 2.1661964646915717
  from_initial:
    dx_mm: 16.149096601849696
    dy_mm: -12.283518262851757
    yaw_deg: 1.2713016496334257
  swing_mm: 1.9486581459453332
- kind: translation
  direction_deg: 323.742
  chromosome:
  - 5b588efd3d17956d7d086b26d84159
  dx_mm: 15.233282402593481
  dy_mm: -11.17281830638785
  yaw_deg: 1.110769746060445
  fitness: 2.5221125349082043
  from_initial:
    dx_mm: 15.039984066113036
    dy_mm: -12.652150307654127
    yaw_deg: 1.5786960353439081
  swing_mm: 2.1919090887619928
- kind: translation
  direction_deg: 326.454
  chromosome:
  - 5b588efe3d17956d7d086b26d84159
  dx_mm: 15.019401450491415
  dy_mm: -9.958447628746178
  yaw_deg: 0.27587830326446905
  fitness: 3.0753804031346883
  from_initial:
    dx_mm: 16.031296017196606
    dy_mm: -10.623550164907488
    yaw_deg: 0.3006879388064366
  swing_mm: 2.8706922790468985
- kind: translation
  direction_deg: 333.347
  chromosome:
  - f66f7788b1e283cb8df0aa8303e149
  dx_mm: 15.416044393593703
  dy_mm: -7.73756577062934
  yaw_deg: 1.8311410339637333
  fitness: 1.7569752447104374
  from_initial:
    dx_mm: 16.454177805074192
    dy_mm: -8.464762235460945
    yaw_deg: 2.017614761697806
  swing_mm: 2.202886105694533
- kind: translation
  direction_deg: 344.331
  chromosome:
  - f5678887b1e083cb8df1a98412e129
  dx_mm: 15.128586782526483
  dy_mm: -4.243559952213294
  yaw_deg: 3.339412176572461
  fitness: 2.757151194650679
  from_initial:
    dx_mm: 14.828426560504152
    dy_mm: -3.699071912096615
    yaw_deg: 3.640125977901536
  swing_mm: 3.2920917070759317
- kind: translation
  direction_deg: 346.074
  chromosome:
  - e24d20ff708d966060e370c6595844
  dx_mm: 14.769342070749067
  dy_mm: -3.662036204688966
  yaw_deg: -3.700129093124713
  fitness: 2.0109784176324466
  from_initial:
    dx_mm: 13.889106378692752
    dy_mm: -3.5319482858269047
    yaw_deg: -3.716531877152942
  swing_mm: 9.160376440118291
- kind: translation
  direction_deg: 353.843
  chromosome:
  - e24510ef608d946160e362a27953d4
  dx_mm: 14.406271993051607
  dy_mm: -1.554077317295028
  yaw_deg: -4.458874737892207
  fitness: 2.123037181675051
  from_initial:
    dx_mm: 13.846525090369257
    dy_mm: -1.572521467979814
    yaw_deg: -4.6140459807380685
  swing_mm: 7.73610378879546
- kind: translation
  direction_deg: 7.398
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f72
  dx_mm: 14.687860487609694
  dy_mm: 1.9069694250957103
  yaw_deg: 4.8175802211756125
  fitness: 1.9605635215734425
  from_initial:
    dx_mm: 13.846525162198159
    dy_mm: 1.5725214887209957
    yaw_deg: 4.614045991083042
  swing_mm: 8.021503474775383
- kind: translation
  direction_deg: 8.915
  chromosome:
  - 1dbaef86ac2b1d9c5d6b9e9f109f72
  dx_mm: 15.713034691071101
  dy_mm: 2.4647353417258175
  yaw_deg: 4.60349110123102
  fitness: 2.0915463993528074
  from_initial:
    dx_mm: 14.597115165892937
    dy_mm: 2.234640431595802
    yaw_deg: 4.28982942060711
  swing_mm: 7.519345080332207
- kind: translation
  direction_deg: 17.472
  chromosome:
  - 69bb2db4aae4fb79684aabdb90aa71
  dx_mm: 15.97189894615316
  dy_mm: 5.027361819601447
  yaw_deg: -0.6247965923834355
  fitness: 2.1853167108720633
  from_initial:
    dx_mm: 15.985187760024006
    dy_mm: 4.600799592100063
    yaw_deg: -0.7932242428326988
  swing_mm: 4.143167692201638
- kind: translation
  direction_deg: 24.989
  chromosome:
  - 099068fc0eb50f557d7c3364774e2c
  dx_mm: 15.471189613131802
  dy_mm: 7.210780969391016
  yaw_deg: -1.9803400919515761
  fitness: 1.3720037254891693
  from_initial:
    dx_mm: 15.512966858052675
    dy_mm: 7.067749391261734
    yaw_deg: -2.1977926831694816
  swing_mm: 1.6780696496960605
- kind: translation
  direction_deg: 28.313
  chromosome:
  - 099088fc1eb60f557c7c3472774e1d
  dx_mm: 15.48652127982534
  dy_mm: 8.343193933424704
  yaw_deg: -1.6440093690653357
  fitness: 1.7075699627068954
  from_initial:
    dx_mm: 16.454176498312634
    dy_mm: 8.464763167279527
    yaw_deg: -2.017614595822164
  swing_mm: 2.413566278776722
- kind: translation
  direction_deg: 36.661
  chromosome:
  - a4a77027bea6e985db6a928202a2d8
  dx_mm: 15.589177606153626
  dy_mm: 11.603287068497579
  yaw_deg: -0.8979495003556102
  fitness: 2.6322637300537344
  from_initial:
    dx_mm: 15.21763084535425
    dy_mm: 11.714874619782902
    yaw_deg: -0.8127251974917885
  swing_mm: 2.5187348975493653
- kind: translation
  direction_deg: 42.124
  chromosome:
  - 03e229f47f9787b1e183da9bf0aa93
  dx_mm: 15.244537005275996
  dy_mm: 13.786132129143505
  yaw_deg: 2.9885497578479567
  fitness: 2.485488926565602
  from_initial:
    dx_mm: 15.376583437989568
    dy_mm: 14.243732639612894
    yaw_deg: 3.0441323223547774
  swing_mm: 2.38778987377184
- kind: translation
  direction_deg: 45.485
  chromosome:
  - 03f129f66e8687b1e283db9df0ab85
  dx_mm: 15.69747868749025
  dy_mm: 15.965778281073927
  yaw_deg: 3.2656584522107046
  fitness: 1.7305314393416715
  from_initial:
    dx_mm: 15.531556298783668
    dy_mm: 16.67229176460436
    yaw_deg: 3.3994674530606157
  swing_mm: 1.9806470668983178
- kind: translation
  direction_deg: 45.319
  chromosome:
  - 03f129f66e8787b1e283db9df0ab85
  dx_mm: 15.831654662445292
  dy_mm: 16.00908585018286
  yaw_deg: 3.249947946013453
  fitness: 2.0319131745538948
  from_initial:
    dx_mm: 15.534925205681581
    dy_mm: 15.972879339896256
    yaw_deg: 3.0917564863144107
  swing_mm: 2.2231790501194966
- kind: translation
  direction_deg: 53.66
  chromosome:
  - 160792e5fafb5b886677bd059bb962
  dx_mm: 14.071855967452976
  dy_mm: 19.128497834794587
  yaw_deg: 4.450247832025667
  fitness: 2.231066838625459
  from_initial:
    dx_mm: 14.206666542516462
    dy_mm: 18.852726707689822
    yaw_deg: 4.091255816774818
  swing_mm: 11.969481658881392
- kind: translation
  direction_deg: 53.146
  chromosome:
  - 01e028f463f18865a384db9bf0bb80
  dx_mm: 15.215316511384902
  dy_mm: 20.298912135157813
  yaw_deg: 7.23856827007768
  fitness: 4.1257758565977
  from_initial:
    dx_mm: 14.851135392778525
    dy_mm: 20.097698255258116
    yaw_deg: 7.251875959635648
  swing_mm: 5.554232766241523
- kind: translation
  direction_deg: 57.009
  chromosome:
  - 01e018f563f18875b384db9cf0bb81
  dx_mm: 14.731157196233786
  dy_mm: 22.691809719209537
  yaw_deg: 7.5012607372875175
  fitness: 3.198958845140787
  from_initial:
    dx_mm: 14.529395861790892
    dy_mm: 23.06487589337556
    yaw_deg: 7.548704273910731
  swing_mm: 3.357759827778299
- kind: translation
  direction_deg: 58.439
  chromosome:
  - 01e018d365c17885c183dc9bf0ab73
  dx_mm: 15.7763245648967
  dy_mm: 25.682946283268237
  yaw_deg: 7.23714843634813
  fitness: 3.4169547545022776
  from_initial:
    dx_mm: 14.62396284505843
    dy_mm: 24.12795844387176
    yaw_deg: 7.095747858864705
  swing_mm: 3.113104954363193
- kind: translation
  direction_deg: 59.774
  chromosome:
  - 01e018d375c17885c283dcabf0ab73
  dx_mm: 15.307850028655162
  dy_mm: 26.27384734520544
  yaw_deg: 7.660359372708453
  fitness: 3.4392506402226015
  from_initial:
    dx_mm: 14.918898254473197
    dy_mm: 26.012808354187374
    yaw_deg: 7.784260100413065
  swing_mm: 3.307437991350273
- kind: translation
  direction_deg: 65.62
  chromosome:
  - c580c03cb176c5ec29655ce4bac063
  - c580c43cb17d6a2b49755cc0fae061
  - c5caa63cf321582c08751dc8b9e470
  dx_mm: 14.1912756796679
  dy_mm: 31.31286446858791
  yaw_deg: -1.077721037347608
  fitness: 13.141829489457818
  from_initial:
    dx_mm: 14.24735738365551
    dy_mm: 31.67084530201962
    yaw_deg: -1.212421295417246
  swing_mm: 16.673504194248554
- kind: translation
  direction_deg: 67.193
  chromosome:
  - 6cdad082cd60467eeb2387d3e5f756
  dx_mm: 14.162475323654892
  dy_mm: 33.67960450684467
  yaw_deg: 2.5463020959649976
  fitness: 5.482318130894136
  from_initial:
    dx_mm: 14.23386919256172
    dy_mm: 33.369905611190745
    yaw_deg: 2.3934755317133267
  swing_mm: 39.96849334694685
- kind: translation
  direction_deg: 66.557
  chromosome:
  - dd211d93e1e234fc6b1394a3f4e2bf
  dx_mm: 14.834653812998233
  dy_mm: 34.21015696666486
  yaw_deg: 0.5169326181999457
  fitness: 7.573061140766322
  from_initial:
    dx_mm: 14.23934575667534
    dy_mm: 34.43462529420947
    yaw_deg: 0.6542637967033437
  swing_mm: 42.209384676895
- kind: translation
  direction_deg: 68.661
  chromosome:
  - c580c03cb176c5e429655ce0bac063
  - c580c43cb17d682b49755cc0fae061
  - c5caa63cf323582d08751dc8b9e470
  dx_mm: 14.388880811510798
  dy_mm: 36.831037933994395
  yaw_deg: -1.4395022357463367
  fitness: 12.490675999938883
  from_initial:
    dx_mm: 14.106906860744369
    dy_mm: 36.51908821262327
    yaw_deg: -1.5293115228607874
  swing_mm: 15.21407294043028
- kind: translation
  direction_deg: 293.277
  chromosome:
  - ddcccd5b9ca2b7fb16931851ae07f9
  dx_mm: 16.936634216386693
  dy_mm: -39.37014799573326
  yaw_deg: -0.7217988617013562
  fitness: 5.6210703706684475
  from_initial:
    dx_mm: 14.555354425303596
    dy_mm: -34.954262485234544
    yaw_deg: -0.7315450411523821
  swing_mm: 9.412052252617555
- kind: translation
  direction_deg: 295.124
  chromosome:
  - decccd5b9ca2b7fb16931c51ae07f9
  dx_mm: 17.623240776208487
  dy_mm: -37.58114633019965
  yaw_deg: -0.6273778560838077
  fitness: 7.7126741991238275
  from_initial:
    dx_mm: 16.561674086128708
    dy_mm: -36.57992441101068
    yaw_deg: -0.681444708611249
  swing_mm: 9.608921196196913
- kind: translation
  direction_deg: 297.237
  chromosome:
  - ff1fd70f448d7c2044877a3e2ea92f
  dx_mm: 16.62641854092628
  dy_mm: -32.299586717457366
  yaw_deg: -7.562571382607864
  fitness: 6.284701783937763
  from_initial:
    dx_mm: 16.188773334736048
    dy_mm: -31.5137125469424
    yaw_deg: -7.451656952996784
  swing_mm: 5.858476587576068
- kind: translation
  direction_deg: 298.278
  chromosome:
  - 2afe3f5b1d4caaa7152a09d6c25e82
  - 32efbf5a1d468aa715a65fa9c04ed3
  dx_mm: 17.17847701956113
  dy_mm: -31.933763611507395
  yaw_deg: 6.850936581423891
  fitness: 4.5031333402538225
  from_initial:
    dx_mm: 16.96163730581449
    dy_mm: -32.30573694420639
    yaw_deg: 6.5712382079433445
  swing_mm: 3.4254308847232036
- kind: translation
  direction_deg: 301.918
  chromosome:
  - 3af63f5a1d6caaa7952a19d6c35e82
  - 33efbf5a1d568aa715a75fbec14ed4
  dx_mm: 17.55969852459925
  dy_mm: -28.19162755886838
  yaw_deg: 6.376525241409159
  fitness: 4.624146199602206
  from_initial:
    dx_mm: 17.572056987295262
    dy_mm: -28.689231074210664
    yaw_deg: 6.527558244057009
  swing_mm: 3.2524353935902246
- kind: translation
  direction_deg: 302.552
  chromosome:
  - 3af63f5a1d6caaa7952a19d6c35d82
  - 33efbf5a1d578aa715a75faec14ed4
  dx_mm: 17.52369160245278
  dy_mm: -27.45177138564519
  yaw_deg: 6.204485799877195
  fitness: 4.5230543208132445
  from_initial:
    dx_mm: 18.162898557051268
    dy_mm: -28.274666859938893
    yaw_deg: 6.548165908100899
  swing_mm: 3.391153846335925
- kind: translation
  direction_deg: 304.232
  chromosome:
  - fe1fe70f448d7c235487793d2c9a3e
  dx_mm: 16.408492866073928
  dy_mm: -24.115659352606592
  yaw_deg: -6.3781573091556005
  fitness: 2.9970891504034833
  from_initial:
    dx_mm: 15.590481846950116
    dy_mm: -23.08388078874092
    yaw_deg: -6.519079931678473
  swing_mm: 3.2140911164907093
- kind: translation
  direction_deg: 307.372
  chromosome:
  - fe1ee70f458c7c2454776a2c0b9a3e
  dx_mm: 16.876029398145036
  dy_mm: -22.095100907554006
  yaw_deg: -5.697258204303854
  fitness: 3.0569881764030638
  from_initial:
    dx_mm: 15.83035217170002
    dy_mm: -21.97415180237098
    yaw_deg: -5.9298796765927175
  swing_mm: 3.046813013205236
- kind: translation
  direction_deg: 306.998
  chromosome:
  - fd0ee50f54727c3426694e1e09a178
  dx_mm: 16.1261037054143
  dy_mm: -21.40138063215883
  yaw_deg: -5.0981433052152
  fitness: 2.2104851648896413
  from_initial:
    dx_mm: 16.36254175467512
    dy_mm: -21.972325450261934
    yaw_deg: -5.130577136601309
  swing_mm: 2.0482840337604356
- kind: translation
  direction_deg: 311.902
  chromosome:
  - fd0ee50f547a7c3426694e1e09a178
  dx_mm: 17.625622330476403
  dy_mm: -19.64281616742914
  yaw_deg: -4.147187477807174
  fitness: 2.180760704870675
  from_initial:
    dx_mm: 17.537083945219617
    dy_mm: -19.739702605364215
    yaw_deg: -4.32667164834613
  swing_mm: 1.866034417357364
- kind: translation
  direction_deg: 312.977
  chromosome:
  - fc0ed60f546a7c2462784e1d099179
  dx_mm: 16.333037316655584
  dy_mm: -17.52912391893794
  yaw_deg: -3.583565220883368
  fitness: 1.8426125531907869
  from_initial:
    dx_mm: 16.10846655752398
    dy_mm: -17.77617265498906
    yaw_deg: -3.7958668658568806
  swing_mm: 2.6421836974392923
- kind: translation
  direction_deg: 315.078
  chromosome:
  - fc0ed60f547a7c2462784e1d099179
  dx_mm: 16.016268513616417
  dy_mm: -15.972447280135274
  yaw_deg: -2.9311669019521553
  fitness: 1.3106603334330489
  from_initial:
    dx_mm: 15.531556338079488
    dy_mm: -16.672291432526855
    yaw_deg: -3.399467437413801
  swing_mm: 1.8549040368163452
- kind: translation
  direction_deg: 325.371
  chromosome:
  - f65e8785b1e184db9cf0ab8503f21a
  dx_mm: 17.388464337181134
  dy_mm: -12.008637401452908
  yaw_deg: 4.992666932800267
  fitness: 2.992627749843434
  from_initial:
    dx_mm: 17.270309773232682
    dy_mm: -11.821191388214146
    yaw_deg: 4.962985270647298
  swing_mm: 8.070205915909282
- kind: translation
  direction_deg: 326.724
  chromosome:
  - fc1abc0f567d7c3364884e3c099268
  dx_mm: 17.980887235834007
  dy_mm: -11.80026355258411
  yaw_deg: -1.976430956515344
  fitness: 2.666370000449349
  from_initial:
    dx_mm: 16.02040664151446
    dy_mm: -12.087034573367024
    yaw_deg: -2.0524428437823157
  swing_mm: 5.756412396265786
- kind: translation
  direction_deg: 332.046
  chromosome:
  - f66f8587b1e283da9df0aa7403e129
  dx_mm: 16.556302609142982
  dy_mm: -8.786168518039517
  yaw_deg: 2.278558406668977
  fitness: 1.6475427457857
  from_initial:
    dx_mm: 17.972194190950756
    dy_mm: -8.963893253250415
    yaw_deg: 2.704036067215913
  swing_mm: 1.9076322461468562
- kind: translation
  direction_deg: 338.133
  chromosome:
  - f4678887b1e083cb8df0a98412e129
  dx_mm: 17.220387695716475
  dy_mm: -6.9110554021306925
  yaw_deg: 3.174055114900982
  fitness: 3.2889884856254072
  from_initial:
    dx_mm: 17.43467206993059
    dy_mm: -6.018217323095142
    yaw_deg: 3.785089063733066
  swing_mm: 3.2081413657650453
- kind: translation
  direction_deg: 346.647
  chromosome:
  - e24d00ff708d966050e370c6595844
  dx_mm: 17.24640441163401
  dy_mm: -4.093730816707958
  yaw_deg: -4.267875952518665
  fitness: 2.350139342698435
  from_initial:
    dx_mm: 16.331198418773372
    dy_mm: -4.143890319875629
    yaw_deg: -4.250942956489922
  swing_mm: 7.603624067428165
- kind: translation
  direction_deg: 347.765
  chromosome:
  - e24d00ff708d966040e370c6595844
  dx_mm: 17.055229623306467
  dy_mm: -3.6982300819578313
  yaw_deg: -4.345757406891034
  fitness: 1.828624511787786
  from_initial:
    dx_mm: 16.016818060345262
    dy_mm: -3.765478311653708
    yaw_deg: -4.279523310728001
  swing_mm: 7.17894937633331
- kind: translation
  direction_deg: 354.541
  chromosome:
  - fcad3f2c7bbb5e6fa7be2b5c6603b8
  dx_mm: 16.81015495055034
  dy_mm: -1.606525822925108
  yaw_deg: 2.5312314331526093
  fitness: 3.3962274714547376
  from_initial:
    dx_mm: 16.543320286662663
    dy_mm: -1.3494220004431579
    yaw_deg: 2.7229298131557425
  swing_mm: 7.776649454319534
- kind: translation
  direction_deg: 2.29
  chromosome:
  - 1dcaeb86bc2b1d8d5d6b9e9e119f81
  dx_mm: 17.21912834643303
  dy_mm: 0.6886212014311985
  yaw_deg: 5.344818531290452
  fitness: 2.179812492985753
  from_initial:
    dx_mm: 16.78205838982626
    dy_mm: 1.0236988323649414
    yaw_deg: 5.208354995265732
  swing_mm: 7.945975172348265
- kind: translation
  direction_deg: 7.717
  chromosome:
  - 1dbaeb86ac2b1d8d4d6b9e8f119f71
  dx_mm: 16.032681980097994
  dy_mm: 2.172477824221664
  yaw_deg: 3.989378897528093
  fitness: 2.5322598527834117
  from_initial:
    dx_mm: 15.87070015564588
    dy_mm: 2.1403856201241913
    yaw_deg: 3.95311170657034
  swing_mm: 9.996545721500514
- kind: translation
  direction_deg: 16.268
  chromosome:
  - 69bb8db4aae6fc79684aabdb90aa71
  dx_mm: 17.87824572651459
  dy_mm: 5.217045610293134
  yaw_deg: -0.02077021406298426
  fitness: 2.178039422082588
  from_initial:
    dx_mm: 17.28082174526147
    dy_mm: 4.497228727664491
    yaw_deg: -0.3857436786781552
  swing_mm: 2.8859554785031967
- kind: translation
  direction_deg: 22.463
  chromosome:
  - 09903afc1ed60e547b7c2562774d1d
  dx_mm: 16.945467191960297
  dy_mm: 7.006224767099379
  yaw_deg: -3.5402778011996485
  fitness: 1.6750004952241735
  from_initial:
    dx_mm: 16.514711417446804
    dy_mm: 6.390679526970598
    yaw_deg: -3.7697411336377273
  swing_mm: 4.540613291247824
- kind: translation
  direction_deg: 28.952
  chromosome:
  - 0a9178fc0ed60f548a7c2462784d0c
  dx_mm: 16.451199904446177
  dy_mm: 9.101060237461773
  yaw_deg: -2.0117463073254234
  fitness: 1.4316234115852149
  from_initial:
    dx_mm: 16.6861490720557
    dy_mm: 9.089447687047299
    yaw_deg: -2.518004084682728
  swing_mm: 4.593009374992995
- kind: translation
  direction_deg: 33.021
  chromosome:
  - 58bb2db4aac4fc7a684aabdb80aa71
  dx_mm: 16.733162709053616
  dy_mm: 10.875450684494446
  yaw_deg: -0.38033876280407497
  fitness: 2.9909867622439137
  from_initial:
    dx_mm: 15.75887841798694
    dy_mm: 10.06031770515502
    yaw_deg: -0.801614117171708
  swing_mm: 10.167472602794836
- kind: translation
  direction_deg: 35.385
  chromosome:
  - 02f24af66d9777b1c393cc9bf0a982
  dx_mm: 17.175416108731337
  dy_mm: 12.199387764288861
  yaw_deg: 1.0765676523269936
  fitness: 1.8821467673026933
  from_initial:
    dx_mm: 15.032642022255688
    dy_mm: 11.418307033882853
    yaw_deg: 0.6144019090083417
  swing_mm: 8.037753119089404
- kind: translation
  direction_deg: 43.785
  chromosome:
  - 03f11af65e8787b2e184cb9df0ab85
  dx_mm: 16.087054523715526
  dy_mm: 15.418768063251687
  yaw_deg: 3.1514126672187643
  fitness: 2.226416756732269
  from_initial:
    dx_mm: 16.066293763629805
    dy_mm: 15.997770622057192
    yaw_deg: 3.2380536236138386
  swing_mm: 2.033778329857565
- kind: translation
  direction_deg: 43.921
  chromosome:
  - 03f11af65e8787b1e184cb9df0ab85
  dx_mm: 17.470083972886993
  dy_mm: 16.824060962179136
  yaw_deg: 3.6662623567212327
  fitness: 1.8846154553326593
  from_initial:
    dx_mm: 17.771226751902617
    dy_mm: 17.403867722669123
    yaw_deg: 3.713165987294553
  swing_mm: 1.562545336179455
- kind: translation
  direction_deg: 47.781
  chromosome:
  - 02e129f66f8787b1e183cb9df0aa84
  dx_mm: 16.667476561540845
  dy_mm: 18.369118237007196
  yaw_deg: 4.153356686198682
  fitness: 2.7089445946097372
  from_initial:
    dx_mm: 17.153342977393667
    dy_mm: 19.11717444546538
    yaw_deg: 4.036353428190657
  swing_mm: 2.1512881090284575
- kind: translation
  direction_deg: 49.682
  chromosome:
  - 01e119f66e8787b1e283cb9df0ab84
  dx_mm: 17.377570836774343
  dy_mm: 20.47777556932307
  yaw_deg: 5.281904318038242
  fitness: 3.076784955903122
  from_initial:
    dx_mm: 17.296472386371693
    dy_mm: 20.784035611034284
    yaw_deg: 5.213238593195347
  swing_mm: 2.7629013825505107
- kind: translation
  direction_deg: 53.344
  chromosome:
  - 170792e5fafb5b886677cd059bb962
  dx_mm: 17.52556190998666
  dy_mm: 23.550406598510207
  yaw_deg: 5.313296800166224
  fitness: 3.1251636292490472
  from_initial:
    dx_mm: 17.53361294310132
    dy_mm: 23.245228831828523
    yaw_deg: 4.966024777962484
  swing_mm: 10.20105153167318
- kind: translation
  direction_deg: 54.105
  chromosome:
  - 160792e5e9fb4b886667cd058bb862
  dx_mm: 17.46621546570787
  dy_mm: 24.133488414229483
  yaw_deg: 4.425653768322797
  fitness: 3.0866902902704028
  from_initial:
    dx_mm: 16.98996812556418
    dy_mm: 24.31001873225152
    yaw_deg: 4.217982124807452
  swing_mm: 8.01439775289518
- kind: translation
  direction_deg: 58.102
  chromosome:
  - 01e008d365c17885c283dcabf0ab71
  dx_mm: 16.70282489250226
  dy_mm: 26.83639053138432
  yaw_deg: 7.549934707142006
  fitness: 3.133145876816335
  from_initial:
    dx_mm: 15.460439662982228
    dy_mm: 25.419783583616343
    yaw_deg: 7.380610490384646
  swing_mm: 3.4147077384609053
- kind: translation
  direction_deg: 59.394
  chromosome:
  - 28abd2b4d1a392c20301ab4fc5f841
  - 77fd09afc71b8d9b77ccecbecc749c
  dx_mm: 17.565631692584056
  dy_mm: 29.694596163942997
  yaw_deg: 2.994576437745204
  fitness: 15.412178303268329
  from_initial:
    dx_mm: 20.342201476091894
    dy_mm: 32.70029793800995
    yaw_deg: 2.124782571020439
  swing_mm: 30.841490557351623
- kind: translation
  direction_deg: 61.151
  chromosome:
  - 003cd0b7508e4aa32896e9cabb6452
  dx_mm: 17.486122403687382
  dy_mm: 31.742569481820716
  yaw_deg: 9.121209960163398
  fitness: 17.30559302606436
  from_initial:
    dx_mm: 17.075890981689607
    dy_mm: 31.279509476264504
    yaw_deg: 9.026373322028375
  swing_mm: 17.554759924053915
- kind: translation
  direction_deg: 62.196
  chromosome:
  - 003cd0b7509e4aa32896e9cabb6452
  dx_mm: 16.994534365563837
  dy_mm: 32.227743498018484
  yaw_deg: 9.242946398282971
  fitness: 17.13646852329171
  from_initial:
    dx_mm: 16.229668147285977
    dy_mm: 31.365794150892246
    yaw_deg: 8.990356679058177
  swing_mm: 17.646334504354456
- kind: translation
  direction_deg: 66.518
  chromosome:
  - 6c690a8f04f76eab0ebed0a70ca289
  - 4b597ee94b76157d6d169a21d9725b
  dx_mm: 16.429933455784596
  dy_mm: 37.818327389244615
  yaw_deg: -6.883497070914646
  fitness: 19.829470490375293
  from_initial:
    dx_mm: 19.345741253208217
    dy_mm: 45.60352805069757
    yaw_deg: -8.777240467136073
  swing_mm: 14.12749872684169
- kind: translation
  direction_deg: 296.337
  chromosome:
  - dccccd5b9caab7fb56931851ae07f9
  dx_mm: 18.13294480585946
  dy_mm: -36.629351961647345
  yaw_deg: 0.5014225054842311
  fitness: 8.80162299273071
  from_initial:
    dx_mm: 17.92127325188765
    dy_mm: -34.94557661874728
    yaw_deg: 0.3692675140096009
  swing_mm: 10.464125814124552
- kind: translation
  direction_deg: 296.956
  chromosome:
  - dfcccd5b9ca2b7fb16931c51ae07f9
  dx_mm: 18.287218634512797
  dy_mm: -35.958287324912135
  yaw_deg: -0.6064516562509863
  fitness: 4.636236554705981
  from_initial:
    dx_mm: 18.84623917403161
    dy_mm: -37.97930814640008
    yaw_deg: -1.1186695455788265
  swing_mm: 6.915625659755675
- kind: translation
  direction_deg: 300.376
  chromosome:
  - 2afe3f5b1d4caaa7152a09d6c25e82
  - 32efbf5a1d468aa815a75fa9c04ed3
  dx_mm: 19.671873718417352
  dy_mm: -33.56210243045129
  yaw_deg: 7.473284502068658
  fitness: 4.428729997475788
  from_initial:
    dx_mm: 19.38886496586633
    dy_mm: -33.61267375132364
    yaw_deg: 7.1540012647328375
  swing_mm: 4.141395741316185
- kind: translation
  direction_deg: 303.369
  chromosome:
  - 3afe3f5a2d4daaa7162a19d5c25e82
  - 32efbf5a1d568ba715a74fa9c05ed2
  dx_mm: 19.760282801704612
  dy_mm: -30.003666230783885
  yaw_deg: 7.182501717515137
  fitness: 2.6108320084117196
  from_initial:
    dx_mm: 19.914737516956194
    dy_mm: -30.80680923270528
    yaw_deg: 6.929597132630208
  swing_mm: 3.1468024454856343
- kind: translation
  direction_deg: 303.056
  chromosome:
  - 3af63f5a1d6caaa7952a19d6c35e82
  - 33efbf5a1d578aa715a75faec14ed4
  dx_mm: 18.4269590164983
  dy_mm: -28.314880020059242
  yaw_deg: 6.485301171996669
  fitness: 4.293140440737687
  from_initial:
    dx_mm: 18.459569930044793
    dy_mm: -28.762122845935423
    yaw_deg: 6.638412133377186
  swing_mm: 3.2317320142942094
- kind: translation
  direction_deg: 303.614
  chromosome:
  - 3af63f5a1d6daaa7952a19d6c35e82
  - 33efbf5a1d578aa715a75faec14ed4
  dx_mm: 18.595604460542845
  dy_mm: -27.97365011590496
  yaw_deg: 6.372568573707257
  fitness: 4.430370067285439
  from_initial:
    dx_mm: 18.841206402130574
    dy_mm: -28.669837893807795
    yaw_deg: 6.651897056286183
  swing_mm: 3.231602194237296
- kind: translation
  direction_deg: 306.067
  chromosome:
  - fe1fe70f458d7c2454776a3c0b9a3e
  dx_mm: 18.033433668306795
  dy_mm: -24.759593422049033
  yaw_deg: -6.292104697389938
  fitness: 2.8849806497550583
  from_initial:
    dx_mm: 14.792991189258217
    dy_mm: -23.78431755119957
    yaw_deg: -6.0914248301766705
  swing_mm: 2.7291636311755445
- kind: translation
  direction_deg: 309.961
  chromosome:
  - fe1ee70f447e7a2463877a4d0a9c0e
  dx_mm: 19.55526791627598
  dy_mm: -23.337150394249363
  yaw_deg: -7.396507962419244
  fitness: 2.6006049717440978
  from_initial:
    dx_mm: 18.270519832283153
    dy_mm: -23.0785691370267
    yaw_deg: -7.657974504278192
  swing_mm: 6.038550657180553
- kind: translation
  direction_deg: 311.99
  chromosome:
  - fe1ee60f547b7c3463784e2d099278
  dx_mm: 18.729594703454076
  dy_mm: -20.808937306967
  yaw_deg: -5.218948892436606
  fitness: 3.424660411989765
  from_initial:
    dx_mm: 18.449415567758752
    dy_mm: -20.84635148442091
    yaw_deg: -5.35763567835369
  swing_mm: 3.2986264067308313
- kind: translation
  direction_deg: 314.642
  chromosome:
  - fd1ed60f557b7c346a784e1d0b9078
  dx_mm: 18.400098682469753
  dy_mm: -18.631771760652995
  yaw_deg: -3.5622456842152332
  fitness: 2.221834309902616
  from_initial:
    dx_mm: 18.2098432017796
    dy_mm: -19.363492295622816
    yaw_deg: -4.162815440787692
  swing_mm: 2.047920151833218
- kind: translation
  direction_deg: 318.539
  chromosome:
  - fc1ec50f557c7c3363784e3b0b9167
  dx_mm: 18.364230530175064
  dy_mm: -16.224776902037572
  yaw_deg: -3.1766707091656596
  fitness: 2.9096800583759412
  from_initial:
    dx_mm: 18.53947950938147
    dy_mm: -16.451393904618676
    yaw_deg: -3.289164861060985
  swing_mm: 2.60050683347818
- kind: translation
  direction_deg: 319.547
  chromosome:
  - fd0eb50f568e7c3364884e3c099268
  dx_mm: 18.26562457363281
  dy_mm: -15.574372884909026
  yaw_deg: -2.7024624704813154
  fitness: 3.122371006339917
  from_initial:
    dx_mm: 18.34570521940571
    dy_mm: -15.94618202114362
    yaw_deg: -2.8135988770946376
  swing_mm: 5.548427151070668
- kind: translation
  direction_deg: 325.732
  chromosome:
  - fd1abd0f567d7c3374884e3b099268
  dx_mm: 19.59352341058323
  dy_mm: -13.349681717884572
  yaw_deg: -2.66843278524943
  fitness: 3.7998681573039166
  from_initial:
    dx_mm: 19.846917314182345
    dy_mm: -13.811195001645988
    yaw_deg: -2.735750413377339
  swing_mm: 5.4952211261966815
- kind: translation
  direction_deg: 330.763
  chromosome:
  - f66f9687b0e283cda9f0aa8603e129
  dx_mm: 19.631595324338974
  dy_mm: -10.988590086383088
  yaw_deg: 3.8113198983732395
  fitness: 2.1367834412924003
  from_initial:
    dx_mm: 19.50481880749445
    dy_mm: -10.912593106711881
    yaw_deg: 3.6863800746607334
  swing_mm: 2.796514211875113
- kind: translation
  direction_deg: 332.64
  chromosome:
  - f66f8388b1e283cd8cf0aa9303e11a
  dx_mm: 18.67980522709421
  dy_mm: -9.66613140531426
  yaw_deg: 3.711479874151387
  fitness: 1.4750879742867151
  from_initial:
    dx_mm: 19.410861441146597
    dy_mm: -9.45504112994121
    yaw_deg: 3.8998484107666176
  swing_mm: 2.3272457263145725
- kind: translation
  direction_deg: 341.775
  chromosome:
  - f4678787b1e083cb8df0aa8412e129
  dx_mm: 19.46438207143292
  dy_mm: -6.409157796206377
  yaw_deg: 4.016363326868677
  fitness: 3.2814739521976524
  from_initial:
    dx_mm: 19.04331085304851
    dy_mm: -6.2315198804973875
    yaw_deg: 4.281326406719588
  swing_mm: 3.064672873438211
- kind: translation
  direction_deg: 346.619
  chromosome:
  - 9644626f558eb554220386974b461a
  dx_mm: 19.44072824098462
  dy_mm: -4.624491260812555
  yaw_deg: 0.32451677496342357
  fitness: 2.0200521094697796
  from_initial:
    dx_mm: 18.399667361699265
    dy_mm: -4.603629752458483
    yaw_deg: 0.3691976977679038
  swing_mm: 2.646361251051072
- kind: translation
  direction_deg: 351.127
  chromosome:
  - 9546505f458eb554210476b84b4519
  dx_mm: 19.047747847645766
  dy_mm: -2.9736625887475614
  yaw_deg: 0.5446818803978772
  fitness: 2.376192022840299
  from_initial:
    dx_mm: 17.60140545912757
    dy_mm: -2.4552383715455335
    yaw_deg: 0.3368578882535052
  swing_mm: 3.835295900157431
- kind: translation
  direction_deg: 354.72
  chromosome:
  - 9546425f458db554311366b94b4519
  dx_mm: 18.384104059226
  dy_mm: -1.6988373496207068
  yaw_deg: -0.1868464314085346
  fitness: 2.559555484120866
  from_initial:
    dx_mm: 17.239817628816695
    dy_mm: -1.606967245103004
    yaw_deg: -0.1041823614770784
  swing_mm: 3.8494459528782365
- kind: translation
  direction_deg: 5.265
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f32
  dx_mm: 18.115934299839402
  dy_mm: 1.6694346129439221
  yaw_deg: 5.412981277666631
  fitness: 1.6836948024252973
  from_initial:
    dx_mm: 13.050244573167749
    dy_mm: 1.8020865602077913
    yaw_deg: 4.101899347891544
  swing_mm: 7.869517108382037
- kind: translation
  direction_deg: 8.627
  chromosome:
  - 6ab9afb4bae6fb89474aabdea0ba71
  dx_mm: 19.08815181541376
  dy_mm: 2.8958831026518976
  yaw_deg: -0.10273715571144713
  fitness: 2.384184888022524
  from_initial:
    dx_mm: 17.601374482928797
    dy_mm: 2.4552051236216417
    yaw_deg: -0.33684956615042033
  swing_mm: 4.107330084199937
- kind: translation
  direction_deg: 11.723
  chromosome:
  - 69bbadb4b9e5fc79684aabdd909a71
  dx_mm: 19.62061182241508
  dy_mm: 4.0714313026986755
  yaw_deg: 0.3415738000650725
  fitness: 2.2005735726877518
  from_initial:
    dx_mm: 18.769487310934494
    dy_mm: 3.616719791456079
    yaw_deg: 0.0034355730356230223
  swing_mm: 2.6748485785612406
- kind: translation
  direction_deg: 20.805
  chromosome:
  - 09907afc1ed60e547b7c2562774e1d
  dx_mm: 18.714673318850444
  dy_mm: 7.110846102839707
  yaw_deg: -3.9398374272352306
  fitness: 2.648150255075406
  from_initial:
    dx_mm: 18.449567971620805
    dy_mm: 6.566187653011421
    yaw_deg: -4.190322262434121
  swing_mm: 2.907399807047894
- kind: translation
  direction_deg: 24.758
  chromosome:
  - 09907aec1ed60f547b7c2562784e1d
  dx_mm: 18.35022601789382
  dy_mm: 8.462647275483203
  yaw_deg: -2.3220657873635973
  fitness: 2.0983940378039856
  from_initial:
    dx_mm: 18.044950062968837
    dy_mm: 7.884976214548629
    yaw_deg: -2.9633726081730076
  swing_mm: 3.729772759620146
- kind: translation
  direction_deg: 28.354
  chromosome:
  - 099069fc1ed60f55797c3256784e1d
  dx_mm: 19.600667187634766
  dy_mm: 10.577792693977928
  yaw_deg: -3.188673897076196
  fitness: 2.056354022248045
  from_initial:
    dx_mm: 19.569606025081978
    dy_mm: 10.093809609216253
    yaw_deg: -3.663709523301737
  swing_mm: 2.454010089094845
- kind: translation
  direction_deg: 36.276
  chromosome:
  - 02f14af66da776b1c393cc9bf1a982
  dx_mm: 19.03173882187631
  dy_mm: 13.967808948132033
  yaw_deg: 2.380667823960141
  fitness: 2.686338018709907
  from_initial:
    dx_mm: 18.78189568590652
    dy_mm: 14.168609985153232
    yaw_deg: 2.29436179979295
  swing_mm: 8.7821215487285
- kind: translation
  direction_deg: 39.021
  chromosome:
  - 02f14af66da777b1c383cc9bf0a982
  dx_mm: 19.43576786318625
  dy_mm: 15.750686615632958
  yaw_deg: 3.696201226719734
  fitness: 4.888575478133345
  from_initial:
    dx_mm: 20.179721308080047
    dy_mm: 16.485830105868317
    yaw_deg: 3.6941824873229567
  swing_mm: 5.745718124389652
- kind: translation
  direction_deg: 43.055
  chromosome:
  - 260812e6e9fb5b878277be058ba276
  dx_mm: 18.867602472600687
  dy_mm: 17.628419760362714
  yaw_deg: 2.395947227051688
  fitness: 2.200810477316564
  from_initial:
    dx_mm: 18.32229046128242
    dy_mm: 16.914884142626807
    yaw_deg: 2.13415561201572
  swing_mm: 8.91028409681811
- kind: translation
  direction_deg: 46.253
  chromosome:
  - 01e229f66e8687b1e283cb9df0ab84
  dx_mm: 18.80320123382356
  dy_mm: 19.644172870364635
  yaw_deg: 4.566639929295635
  fitness: 2.0442291674770523
  from_initial:
    dx_mm: 18.208467036040496
    dy_mm: 19.59821703262299
    yaw_deg: 4.535954924290894
  swing_mm: 1.8705320440065607
- kind: translation
  direction_deg: 48.057
  chromosome:
  - 01e129f66e8787b1e283cb9df0ab84
  dx_mm: 18.098199179718506
  dy_mm: 20.140121164148503
  yaw_deg: 4.993300601406516
  fitness: 3.024448370151134
  from_initial:
    dx_mm: 18.12441683083318
    dy_mm: 20.46896367270655
    yaw_deg: 4.92831265937008
  swing_mm: 2.5315852855240144
- kind: translation
  direction_deg: 51.76
  chromosome:
  - 160792e5f9fc5b886677cd059bb962
  dx_mm: 18.370084442342744
  dy_mm: 23.31094215278266
  yaw_deg: 4.926930174135729
  fitness: 3.2204353223547764
  from_initial:
    dx_mm: 18.345032049656904
    dy_mm: 23.184784248515715
    yaw_deg: 4.641092562060672
  swing_mm: 9.665194920314251
- kind: translation
  direction_deg: 54.579
  chromosome:
  - 160792e5f9fb4b886667cd058bb862
  dx_mm: 18.050957418336644
  dy_mm: 25.380168869885466
  yaw_deg: 3.938134098228834
  fitness: 3.1442747061567733
  from_initial:
    dx_mm: 17.671249402770638
    dy_mm: 25.596005896553923
    yaw_deg: 3.657483578903593
  swing_mm: 8.150600980794886
- kind: translation
  direction_deg: 55.592
  chromosome:
  - 160792e5e9fb4b896667cd058bb862
  dx_mm: 18.05571678261714
  dy_mm: 26.36220793233953
  yaw_deg: 4.11649246732622
  fitness: 2.754521310767758
  from_initial:
    dx_mm: 17.707454134101962
    dy_mm: 26.521384247948692
    yaw_deg: 3.833998857224635
  swing_mm: 7.024403055314924
- kind: translation
  direction_deg: 56.162
  chromosome:
  - 08039afead2e3c7bd05d6fa7be1cb6
  dx_mm: 19.9550552617764
  dy_mm: 29.765623350852287
  yaw_deg: 3.956353439099669
  fitness: 3.2392526178127987
  from_initial:
    dx_mm: 19.186150131084613
    dy_mm: 29.627386518345332
    yaw_deg: 3.8206260445787628
  swing_mm: 10.173228045883677
- kind: translation
  direction_deg: 56.518
  chromosome:
  - 08039afead2f3c7bd05d6fa7be1cb6
  dx_mm: 19.84518897920919
  dy_mm: 30.003763000873338
  yaw_deg: 3.8562917435837227
  fitness: 3.4648746652437996
  from_initial:
    dx_mm: 18.984396983361457
    dy_mm: 29.550129720744113
    yaw_deg: 3.719063789516641
  swing_mm: 9.41992451630086
- kind: translation
  direction_deg: 61.672
  chromosome:
  - 003cd0b7509e4aa32896fbcabb6452
  dx_mm: 18.39644543171438
  dy_mm: 34.12601899630671
  yaw_deg: 9.483717736657773
  fitness: 17.988841281090046
  from_initial:
    dx_mm: 18.652429601306714
    dy_mm: 34.09883898070622
    yaw_deg: 9.64504204301978
  swing_mm: 19.414075307889874
- kind: translation
  direction_deg: 62.474
  chromosome:
  - c580c03cb176c5e429755ce0bac061
  - c580c43cb17d682949755cc0fae061
  - c5caa63cf223582d08751dc8b9e470
  dx_mm: 19.956413489499077
  dy_mm: 38.293229071010046
  yaw_deg: -3.4342145757734306
  fitness: 10.508112868318094
  from_initial:
    dx_mm: 19.895941045139825
    dy_mm: 38.433491667113586
    yaw_deg: -3.5899561837391327
  swing_mm: 11.939706602226119
- kind: translation
  direction_deg: 297.911
  chromosome:
  - 3a7f3f453f9e8aa31f3a1bd6c34e89
  - 3a7f3b051f9e8aa33f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 20.242098953720113
  dy_mm: -38.21274763262541
  yaw_deg: 3.6976833805012417
  fitness: 10.230007464417682
  from_initial:
    dx_mm: 19.895941034644505
    dy_mm: -38.43349165667677
    yaw_deg: 3.589956191809166
  swing_mm: 11.939706599808869
- kind: translation
  direction_deg: 302.109
  chromosome:
  - 2afe3f5a1d4caaa7152a09d6c25e82
  - 32efbf5a1d468aa715a75fa9c04ed3
  dx_mm: 20.310791094744555
  dy_mm: -32.36667903085035
  yaw_deg: 7.631499313804371
  fitness: 4.733675441920554
  from_initial:
    dx_mm: 20.277323538008133
    dy_mm: -32.69850415205255
    yaw_deg: 7.391585157953995
  swing_mm: 4.203195156675447
- kind: translation
  direction_deg: 305.119
  chromosome:
  - 3afe3f5a1d4caaa7152a09d7c15e82
  - 32efbf5a1d468aa715a75fa9c04ed3
  dx_mm: 21.982411509023713
  dy_mm: -31.255962893983128
  yaw_deg: 7.809921238228108
  fitness: 3.068325788487507
  from_initial:
    dx_mm: 21.972285026166478
    dy_mm: -31.39242749860334
    yaw_deg: 7.601609597931582
  swing_mm: 3.987102571119213
- kind: translation
  direction_deg: 305.562
  chromosome:
  - 39fe3f5b1d4caaa7152a19d6c25e82
  - 32efcf5a1d568aa715a75fa9c04ed3
  dx_mm: 20.982865085738837
  dy_mm: -29.349327865510304
  yaw_deg: 8.319771293186815
  fitness: 3.9500083995976816
  from_initial:
    dx_mm: 21.14501459724669
    dy_mm: -29.731462597811113
    yaw_deg: 8.105014563720886
  swing_mm: 3.9557003473842425
- kind: translation
  direction_deg: 308.326
  chromosome:
  - e9f86d74489d9832faa477a9180603
  dx_mm: 21.144285582064086
  dy_mm: -26.748081694060136
  yaw_deg: -4.406989355771386
  fitness: 2.8303008642851695
  from_initial:
    dx_mm: 20.89340278985748
    dy_mm: -27.143123598433856
    yaw_deg: -4.307568821816107
  swing_mm: 5.896263780641101
- kind: translation
  direction_deg: 309.448
  chromosome:
  - fe1fe70f458d7c2354876a2c0b9a3e
  dx_mm: 21.06815470405033
  dy_mm: -25.60531229995827
  yaw_deg: -6.507951678341865
  fitness: 3.5910996987802055
  from_initial:
    dx_mm: 20.34485630851642
    dy_mm: -25.647386104881985
    yaw_deg: -6.776270302126737
  swing_mm: 3.3753640026214273
- kind: translation
  direction_deg: 310.73
  chromosome:
  - 3af63f5a5d4caae7a52a19d6c35e82
  - 32efbf5a1c578aa715a75fa9c14ec4
  dx_mm: 20.52802318988516
  dy_mm: -23.840547926266463
  yaw_deg: 7.104351505273135
  fitness: 7.447071914889731
  from_initial:
    dx_mm: 20.603033439834658
    dy_mm: -24.279286995098122
    yaw_deg: 6.878224920796378
  swing_mm: 6.069720931537127
- kind: translation
  direction_deg: 316.26
  chromosome:
  - fe2fe20e55737a20c16b2e310082ff
  dx_mm: 21.966319931296553
  dy_mm: -21.020682080791467
  yaw_deg: -5.096504641544263
  fitness: 3.2750392813169955
  from_initial:
    dx_mm: 22.414262190939663
    dy_mm: -21.617867513671417
    yaw_deg: -5.069775317658862
  swing_mm: 5.041014324490608
- kind: translation
  direction_deg: 318.259
  chromosome:
  - fc2fe20e55636b60c17b2e320082ff
  dx_mm: 21.997604025761497
  dy_mm: -19.627278337945846
  yaw_deg: -4.76372496167447
  fitness: 2.9963485283234372
  from_initial:
    dx_mm: 22.023496980178145
    dy_mm: -19.812182477360306
    yaw_deg: -4.669190555223566
  swing_mm: 4.9602294457492935
- kind: translation
  direction_deg: 319.034
  chromosome:
  - fd0eb50f567d7c3364984f3c099279
  dx_mm: 20.049492704380096
  dy_mm: -17.408041671325368
  yaw_deg: -4.345691517632429
  fitness: 3.2129756436092682
  from_initial:
    dx_mm: 19.947552395847577
    dy_mm: -18.38841968180106
    yaw_deg: -4.708724642121689
  swing_mm: 7.162949112055197
- kind: translation
  direction_deg: 326.089
  chromosome:
  - fd0eb50f567d6c3364984f3c099279
  dx_mm: 21.44994822300316
  dy_mm: -14.419578418389047
  yaw_deg: -1.6104734640913176
  fitness: 3.0068250911489813
  from_initial:
    dx_mm: 21.628974271923628
    dy_mm: -15.611908886158828
    yaw_deg: -2.054834646695461
  swing_mm: 9.134183703871136
- kind: translation
  direction_deg: 330.164
  chromosome:
  - f55e8787b1e184cb9df0ab8503f21a
  dx_mm: 21.50378606326552
  dy_mm: -12.333229033928655
  yaw_deg: 3.235226501595373
  fitness: 2.1527553479004125
  from_initial:
    dx_mm: 21.45260293357242
    dy_mm: -11.701856801883508
    yaw_deg: 3.462262800800862
  swing_mm: 2.784953062728833
- kind: translation
  direction_deg: 332.085
  chromosome:
  - f65e8787b1e184cb9df0ab8503f11a
  dx_mm: 21.81178525642545
  dy_mm: -11.556233100939398
  yaw_deg: 3.4937906549508977
  fitness: 1.6546815517021825
  from_initial:
    dx_mm: 22.04367288703889
    dy_mm: -11.523350179670745
    yaw_deg: 3.7131659689432213
  swing_mm: 1.749867830277962
- kind: translation
  direction_deg: 335.241
  chromosome:
  - f46f8787b1e283ca9df0aa8403e129
  dx_mm: 20.571587347109983
  dy_mm: -9.487603442011785
  yaw_deg: 3.1832052570423466
  fitness: 2.5174229802891097
  from_initial:
    dx_mm: 20.87544176615619
    dy_mm: -9.819381179407612
    yaw_deg: 3.367990291382502
  swing_mm: 2.790364129137476
- kind: translation
  direction_deg: 341.692
  chromosome:
  - f45f779883d382dcbbe0bb8201e038
  dx_mm: 21.64003973094109
  dy_mm: -7.160142422263733
  yaw_deg: 4.743574008566856
  fitness: 2.907927765425599
  from_initial:
    dx_mm: 21.120842204553515
    dy_mm: -6.829841289525386
    yaw_deg: 4.853595286287929
  swing_mm: 13.834885294628187
- kind: translation
  direction_deg: 344.999
  chromosome:
  - f45f769882c382dcabf0bb8301e138
  dx_mm: 21.55629957782594
  dy_mm: -5.776264739973142
  yaw_deg: 5.798123311198312
  fitness: 2.0430480077541304
  from_initial:
    dx_mm: 21.351114344090547
    dy_mm: -5.529820707687632
    yaw_deg: 5.9052746509720455
  swing_mm: 6.223217811007728
- kind: translation
  direction_deg: 352.017
  chromosome:
  - f45f769982c382dcbbf0bb8311e038
  dx_mm: 21.222478027197376
  dy_mm: -2.976079868719856
  yaw_deg: 6.127480935329052
  fitness: 2.1547394751202824
  from_initial:
    dx_mm: 21.044513955803435
    dy_mm: -2.7104345698050496
    yaw_deg: 6.215548812934159
  swing_mm: 4.656939247754641
- kind: translation
  direction_deg: 359.755
  chromosome:
  - d157c07885c183dbbbf0bb7201d020
  dx_mm: 21.180739865240476
  dy_mm: -0.09041471619370148
  yaw_deg: 5.928526523116487
  fitness: 2.737431812512063
  from_initial:
    dx_mm: 21.055263202993533
    dy_mm: -0.17228697222047226
    yaw_deg: 5.969638136459766
  swing_mm: 2.5518186313758005
- kind: translation
  direction_deg: 4.762
  chromosome:
  - 1dbaeb86ac2b1d8d5d6b9e9f109f72
  dx_mm: 20.15218531288228
  dy_mm: 1.6787337418079038
  yaw_deg: 4.872687058537117
  fitness: 3.135543417600905
  from_initial:
    dx_mm: 19.02909793664731
    dy_mm: 1.3456244296125306
    yaw_deg: 4.581197953601225
  swing_mm: 8.766052794714502
- kind: translation
  direction_deg: 8.891
  chromosome:
  - 6ac9beb4bae6fc99574abbec90aa92
  dx_mm: 20.854776698185958
  dy_mm: 3.2624823989365073
  yaw_deg: 1.2815300560712157
  fitness: 3.060061365746991
  from_initial:
    dx_mm: 20.583252005472367
    dy_mm: 2.5877186946040136
    yaw_deg: 0.9572280158108657
  swing_mm: 2.648897821606775
- kind: translation
  direction_deg: 11.067
  chromosome:
  - 69bbadb5aae5fc796c4aabdb90aa71
  dx_mm: 20.668935405284103
  dy_mm: 4.0428471157686054
  yaw_deg: 0.12588518943514287
  fitness: 2.645768834765068
  from_initial:
    dx_mm: 19.90984810960394
    dy_mm: 3.2921351015931357
    yaw_deg: -0.19342685156530706
  swing_mm: 4.934966117650216
- kind: translation
  direction_deg: 15.434
  chromosome:
  - 1c9a3efe1ff50e448c7b3454877a3e
  dx_mm: 21.804910221799542
  dy_mm: 6.020164967632253
  yaw_deg: -5.456969421279487
  fitness: 3.122901855051169
  from_initial:
    dx_mm: 20.926299531206485
    dy_mm: 5.516648018587013
    yaw_deg: -5.627427767670419
  swing_mm: 3.1856052517865905
- kind: translation
  direction_deg: 25.076
  chromosome:
  - 09907afc1ed60f547b7c2562774e1d
  dx_mm: 20.01772252743931
  dy_mm: 9.366757624115676
  yaw_deg: -3.004856547021298
  fitness: 2.1727246990367073
  from_initial:
    dx_mm: 19.75876399932297
    dy_mm: 8.59596397533415
    yaw_deg: -3.30765459258489
  swing_mm: 2.6078002560563323
- kind: translation
  direction_deg: 27.906
  chromosome:
  - 09a078fc0ee50f547a7b3462784e1e
  dx_mm: 21.904937311107044
  dy_mm: 11.601029795197379
  yaw_deg: -3.2383772647322413
  fitness: 1.9772167138599883
  from_initial:
    dx_mm: 21.570567235857116
    dy_mm: 11.138258342679931
    yaw_deg: -3.674520748218435
  swing_mm: 1.5709546032856472
- kind: translation
  direction_deg: 28.782
  chromosome:
  - 19170bf9f86d764bac981fb7a57fa9
  dx_mm: 21.9069722277257
  dy_mm: 12.034583478261307
  yaw_deg: -1.6489499918315975
  fitness: 2.178723859122656
  from_initial:
    dx_mm: 21.706418923763962
    dy_mm: 12.034097276861832
    yaw_deg: -1.7061227778826942
  swing_mm: 5.302298677792121
- kind: translation
  direction_deg: 34.295
  chromosome:
  - 02f14af66da776b1b393cc9bf1a982
  dx_mm: 21.922666673042976
  dy_mm: 14.951784212863693
  yaw_deg: 1.985452010010761
  fitness: 2.821278251741852
  from_initial:
    dx_mm: 21.77404672923874
    dy_mm: 15.091465543442398
    yaw_deg: 1.9253350441208523
  swing_mm: 8.441751387864604
- kind: translation
  direction_deg: 40.626
  chromosome:
  - 02f14af66d9777b1c383cc9bf0a992
  dx_mm: 20.886480898906306
  dy_mm: 17.918121204893424
  yaw_deg: 3.901778663672098
  fitness: 3.4033041324340347
  from_initial:
    dx_mm: 21.57131864501201
    dy_mm: 19.477457102034816
    yaw_deg: 3.96627442371175
  swing_mm: 5.517917189991243
- kind: translation
  direction_deg: 41.874
  chromosome:
  - 260712e6e9fb5b878677bd058ba762
  dx_mm: 21.81578279607634
  dy_mm: 19.555995588120247
  yaw_deg: 2.378969801791354
  fitness: 3.90166479601619
  from_initial:
    dx_mm: 21.93832772593502
    dy_mm: 19.960793994427565
    yaw_deg: 2.2249428480403153
  swing_mm: 10.006223399400538
- kind: translation
  direction_deg: 44.262
  chromosome:
  - 160712e5f9fb5b877676cd058ba761
  dx_mm: 21.745440420682748
  dy_mm: 21.192508289037686
  yaw_deg: 2.441779856971171
  fitness: 3.922179759307358
  from_initial:
    dx_mm: 21.05791007777026
    dy_mm: 19.39779377431998
    yaw_deg: 2.1751075285402326
  swing_mm: 13.604652756574959
- kind: translation
  direction_deg: 47.16
  chromosome:
  - 160882e5f9fb5b785677cd058bb762
  dx_mm: 21.81474824145616
  dy_mm: 23.52481731199355
  yaw_deg: 3.8262387467114527
  fitness: 2.4005932965113677
  from_initial:
    dx_mm: 21.83492487529278
    dy_mm: 23.546796008575058
    yaw_deg: 3.641762587012706
  swing_mm: 9.086019508700147
- kind: translation
  direction_deg: 49.496
  chromosome:
  - 260792e5f9fb5b885677cd058bc762
  dx_mm: 20.987747349349
  dy_mm: 24.569881456583346
  yaw_deg: 4.350669607537056
  fitness: 2.3546685443614077
  from_initial:
    dx_mm: 20.691479687988004
    dy_mm: 24.291287983796202
    yaw_deg: 4.083698607482352
  swing_mm: 7.665196795340561
- kind: translation
  direction_deg: 51.589
  chromosome:
  - 160792e6f9fb5b885e67cd058bb752
  dx_mm: 21.8615060758532
  dy_mm: 27.571121715087806
  yaw_deg: 4.2611131496398045
  fitness: 2.6072637556058607
  from_initial:
    dx_mm: 21.705962889861134
    dy_mm: 27.725985253979665
    yaw_deg: 4.055515003580435
  swing_mm: 5.784919324677225
- kind: translation
  direction_deg: 53.224
  chromosome:
  - 160791e5f9fb5b984667cd058bb762
  dx_mm: 21.295320339156863
  dy_mm: 28.491361959441676
  yaw_deg: 4.1807277533439375
  fitness: 3.080632476237472
  from_initial:
    dx_mm: 21.23611796336019
    dy_mm: 28.199037436305588
    yaw_deg: 3.952591200325964
  swing_mm: 4.801850531456222
- kind: translation
  direction_deg: 55.307
  chromosome:
  - 0803aafead2f3c7bd05d6fa7be1cb5
  dx_mm: 21.42784811184546
  dy_mm: 30.95364428446097
  yaw_deg: 4.239698696925471
  fitness: 2.7245092144018113
  from_initial:
    dx_mm: 21.083056177078177
    dy_mm: 31.228142173405494
    yaw_deg: 4.111646370970467
  swing_mm: 8.968364949293411
- kind: translation
  direction_deg: 57.707
  chromosome:
  - 08039afead2e3b7bd05d6fa7ae1cb6
  dx_mm: 20.444071513745776
  dy_mm: 32.34825791249507
  yaw_deg: 3.7893603735611032
  fitness: 4.477661087299456
  from_initial:
    dx_mm: 20.275163274400846
    dy_mm: 32.97813322406724
    yaw_deg: 3.7024379542086647
  swing_mm: 8.147546904245411
- kind: translation
  direction_deg: 61.51
  chromosome:
  - 5d213f229d589f45b1c5a3bb2b5bad
  - bdf4e8161bde032a97a45c85eb19d1
  dx_mm: 21.527979764197354
  dy_mm: 39.666665914628325
  yaw_deg: 2.1819337165306454
  fitness: 48.074597042770876
  from_initial:
    dx_mm: 24.215070895308475
    dy_mm: 39.47764858780418
    yaw_deg: 1.9321814043083725
  swing_mm: 46.156144053470356
- kind: translation
  direction_deg: 301.615
  chromosome:
  - 99c7bffa729b2ea1546464a2f008f0
  - cf5f239049d72d56aca6ecbf378821
  dx_mm: 23.568562819733685
  dy_mm: -38.28830903321138
  yaw_deg: 3.5231664758103807
  fitness: 8.304766308602673
  from_initial:
    dx_mm: 24.79448076715767
    dy_mm: -37.60931497652396
    yaw_deg: 3.586605311748466
  swing_mm: 15.990435295132322
- kind: translation
  direction_deg: 301.472
  chromosome:
  - 3a7e3f453f9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a833f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 22.6625014796398
  dy_mm: -37.02194250867608
  yaw_deg: 3.5266553179456324
  fitness: 10.405628722504686
  from_initial:
    dx_mm: 22.29412807547244
    dy_mm: -37.21377581766902
    yaw_deg: 3.411384307631311
  swing_mm: 12.453200452836267
- kind: translation
  direction_deg: 303.641
  chromosome:
  - 2afe3f5a1d4caaa7152a08d6c25e82
  - 32ffbf5a1d468aa715a75fa9c04ed3
  dx_mm: 23.387424781083496
  dy_mm: -35.14640983148459
  yaw_deg: 7.481829553111538
  fitness: 4.36010029018157
  from_initial:
    dx_mm: 23.52345576754525
    dy_mm: -35.49100215279488
    yaw_deg: 7.43595200913847
  swing_mm: 5.266842768556839
- kind: translation
  direction_deg: 305.192
  chromosome:
  - 3afe3f5a1d4caaa7152a09d6c25e82
  - 32efbf5a1d468aa715a75fa9c04ed3
  dx_mm: 22.64158472011958
  dy_mm: -32.10616850389259
  yaw_deg: 8.362007474207983
  fitness: 3.556161481024693
  from_initial:
    dx_mm: 22.525247544152762
    dy_mm: -32.080015144556306
    yaw_deg: 8.052345587182911
  swing_mm: 4.2022802962805565
- kind: translation
  direction_deg: 305.084
  chromosome:
  - 3afe3f5a1d4caaa7152a09d6c15e82
  - 32efbf5a1d468aa715a75fa9c04ed3
  dx_mm: 22.018405891252822
  dy_mm: -31.347593102149958
  yaw_deg: 7.831003061586831
  fitness: 3.010318870794561
  from_initial:
    dx_mm: 21.975495753745587
    dy_mm: -31.47337548559364
    yaw_deg: 7.639726269310332
  swing_mm: 4.0080209511682
- kind: translation
  direction_deg: 306.588
  chromosome:
  - 3afe3f5a2d4daaa7162a19d5c25e82
  - 32efbf5a1d568aa715a74fa9c05ed2
  dx_mm: 22.139934047690822
  dy_mm: -29.824252975688438
  yaw_deg: 7.8412760375542625
  fitness: 3.600889144972998
  from_initial:
    dx_mm: 22.32013602927862
    dy_mm: -30.17078752537078
    yaw_deg: 7.463089734606819
  swing_mm: 2.8626048211776047
- kind: translation
  direction_deg: 311.205
  chromosome:
  - 3afe3f5a2d4daab7162a19d5c25e82
  - 32efbf5a1d568aa715a74fa9c06ed2
  dx_mm: 22.866255216530718
  dy_mm: -26.114993616313086
  yaw_deg: 6.464586121751104
  fitness: 5.043005536073594
  from_initial:
    dx_mm: 22.55812603026519
    dy_mm: -25.297530195264983
    yaw_deg: 5.713496127135124
  swing_mm: 3.927923639086525
- kind: translation
  direction_deg: 311.367
  chromosome:
  - 3afe3f5a1d4caaa7052b19d6c25e81
  - 32efbf5a1d5689a715a75fa9c04ed3
  dx_mm: 22.034968360314963
  dy_mm: -25.023058813449076
  yaw_deg: 6.696478054471987
  fitness: 5.6214666219563
  from_initial:
    dx_mm: 22.07361687010082
    dy_mm: -25.027660321440617
    yaw_deg: 6.473666719256596
  swing_mm: 4.265698123079971
- kind: translation
  direction_deg: 313.449
  chromosome:
  - fd2ee30e54637a30d27b2e320082ff
  dx_mm: 22.094850065636617
  dy_mm: -23.32452050347829
  yaw_deg: -5.353688251279112
  fitness: 2.1695273368074774
  from_initial:
    dx_mm: 21.873153695334175
    dy_mm: -23.239232466598786
    yaw_deg: -5.334780144425513
  swing_mm: 6.308792143879632
- kind: translation
  direction_deg: 316.562
  chromosome:
  - fd2fe20e55637a20c16c2e310082ff
  dx_mm: 22.53195809594071
  dy_mm: -21.33592467206266
  yaw_deg: -5.589881125630535
  fitness: 3.860209286804188
  from_initial:
    dx_mm: 22.426829069769916
    dy_mm: -21.547676994547974
    yaw_deg: -5.521323503287816
  swing_mm: 6.185628099001995
- kind: translation
  direction_deg: 322.496
  chromosome:
  - fc0ff30d54535b20c17b2d321092ff
  dx_mm: 23.7944170642226
  dy_mm: -18.260490472283596
  yaw_deg: -3.9767989879619283
  fitness: 2.513736120659118
  from_initial:
    dx_mm: 24.014421583496766
    dy_mm: -17.85134914175174
    yaw_deg: -3.7717866972233214
  swing_mm: 7.497911058175415
- kind: translation
  direction_deg: 324.756
  chromosome:
  - fb1fd30d55535b20c17b2d321192ff
  dx_mm: 23.392841337909346
  dy_mm: -16.528734384937938
  yaw_deg: -3.911277463607315
  fitness: 3.127492237598084
  from_initial:
    dx_mm: 22.52521997897685
    dy_mm: -15.798293968795022
    yaw_deg: -3.949153807445209
  swing_mm: 7.5483605248955
- kind: translation
  direction_deg: 326.613
  chromosome:
  - f65ea78591e194db9cf0ab8503f21a
  dx_mm: 23.209964149077955
  dy_mm: -15.29678128489563
  yaw_deg: 3.4762315284334893
  fitness: 2.90264560345266
  from_initial:
    dx_mm: 23.546145051376538
    dy_mm: -15.487071647837299
    yaw_deg: 3.498471704098539
  swing_mm: 10.170304787104682
- kind: translation
  direction_deg: 329.885
  chromosome:
  - f65e8787b1e184cb9cf0ab8503f21a
  dx_mm: 22.115249653084792
  dy_mm: -12.827410882360326
  yaw_deg: 3.1188417551296084
  fitness: 2.0311630699009933
  from_initial:
    dx_mm: 22.091985972610882
    dy_mm: -12.886017875636002
    yaw_deg: 3.0975964813419576
  swing_mm: 1.7535573822605703
- kind: translation
  direction_deg: 335.969
  chromosome:
  - f56f8787b1e383cb9df0aa8402e129
  dx_mm: 23.45088233702583
  dy_mm: -10.456008994059692
  yaw_deg: 3.7562512180271246
  fitness: 1.7630268336827564
  from_initial:
    dx_mm: 24.03985568345503
    dy_mm: -9.958711505426965
    yaw_deg: 4.279104876242382
  swing_mm: 2.160503514326832
- kind: translation
  direction_deg: 340.004
  chromosome:
  - e465d28885c383db9bf0a97200e018
  dx_mm: 22.592327412296346
  dy_mm: -8.221305021756038
  yaw_deg: 4.065511593135771
  fitness: 4.130262488031898
  from_initial:
    dx_mm: 24.235178524809783
    dy_mm: -8.678560503896822
    yaw_deg: 4.400205702014055
  swing_mm: 3.766986528118484
- kind: translation
  direction_deg: 344.571
  chromosome:
  - f45f76a882c382dbbbf0bb8301e038
  dx_mm: 23.971014756067987
  dy_mm: -6.615864943763691
  yaw_deg: 5.899676647176932
  fitness: 2.8637360139877055
  from_initial:
    dx_mm: 23.90884751600549
    dy_mm: -6.374585625542829
    yaw_deg: 6.053534058362791
  swing_mm: 4.1368846233453525
- kind: translation
  direction_deg: 346.148
  chromosome:
  - f45f769882c382dcabf0bb8301e038
  dx_mm: 23.205373922909175
  dy_mm: -5.7219726722604545
  yaw_deg: 6.210858246736651
  fitness: 2.860013312562064
  from_initial:
    dx_mm: 22.74497488966863
    dy_mm: -5.458811809168183
    yaw_deg: 6.206529379072963
  swing_mm: 6.02319489845646
- kind: translation
  direction_deg: 352.789
  chromosome:
  - d763d17776b485db8ef1bb7101e108
  dx_mm: 23.459620106956915
  dy_mm: -2.968308446620517
  yaw_deg: 8.103269581653397
  fitness: 1.824409298019531
  from_initial:
    dx_mm: 23.620213911548696
    dy_mm: -3.1682796291284134
    yaw_deg: 8.21341273948011
  swing_mm: 7.809156933982871
- kind: translation
  direction_deg: 358.152
  chromosome:
  - d167c0788dc183db9bf0bb7201d021
  dx_mm: 23.990861146774662
  dy_mm: -0.7742062370782172
  yaw_deg: 6.244241266363774
  fitness: 2.9952335169071684
  from_initial:
    dx_mm: 23.382360081362872
    dy_mm: -0.6840775545927957
    yaw_deg: 6.094789681170212
  swing_mm: 2.7784548508038305
- kind: translation
  direction_deg: 4.563
  chromosome:
  - d763f18875b374db9cf1bb8101e108
  dx_mm: 23.298773407304715
  dy_mm: 1.8593589224010751
  yaw_deg: 7.637604439688216
  fitness: 2.8563524377976472
  from_initial:
    dx_mm: 23.108151071578497
    dy_mm: 2.0521640906920444
    yaw_deg: 7.564090248122277
  swing_mm: 6.798410597446218
- kind: translation
  direction_deg: 5.137
  chromosome:
  - d763f18875b374db9cf1ba8100e108
  dx_mm: 23.869617874214324
  dy_mm: 2.1460500991920894
  yaw_deg: 7.751641117042082
  fitness: 2.690281217266808
  from_initial:
    dx_mm: 23.97213388221152
    dy_mm: 2.3304811370068124
    yaw_deg: 7.773682589080844
  swing_mm: 6.701108006603881
- kind: translation
  direction_deg: 11.594
  chromosome:
  - 2c9a3eee1fe60f449d7b2454877a3e
  dx_mm: 23.485548398470307
  dy_mm: 4.81830296345421
  yaw_deg: -6.157852130539679
  fitness: 2.9700137464874055
  from_initial:
    dx_mm: 27.323233887824905
    dy_mm: 6.172899992991344
    yaw_deg: -7.270747397023381
  swing_mm: 3.0087448163723582
- kind: translation
  direction_deg: 16.254
  chromosome:
  - 1c9a3efe1ff50e448d7b3555876a3e
  dx_mm: 23.6659097739779
  dy_mm: 6.899744434156069
  yaw_deg: -4.595004626699371
  fitness: 2.919731014369071
  from_initial:
    dx_mm: 22.41957437263253
    dy_mm: 6.164475830741943
    yaw_deg: -4.7390576885944435
  swing_mm: 3.082574031303361
- kind: translation
  direction_deg: 19.507
  chromosome:
  - 0352c0d9fc5641d4a2a29059d38634
  dx_mm: 23.187670160515587
  dy_mm: 8.214532919380515
  yaw_deg: -1.5534961646806393
  fitness: 3.5288912361904066
  from_initial:
    dx_mm: 23.51232031488909
    dy_mm: 8.24843870812537
    yaw_deg: -2.088928875823093
  swing_mm: 8.38479475140667
- kind: translation
  direction_deg: 28.038
  chromosome:
  - 09a178fc0ee50f547a7b3462784e1e
  dx_mm: 22.171664452991077
  dy_mm: 11.807798546788689
  yaw_deg: -3.1781743557559965
  fitness: 2.059324189279527
  from_initial:
    dx_mm: 22.043672880962866
    dy_mm: 11.523350194619004
    yaw_deg: -3.7131659617850015
  swing_mm: 1.5121794961487722
- kind: translation
  direction_deg: 30.548
  chromosome:
  - 09a178fc0de50f547a7b3463784e1e
  dx_mm: 22.202634847337116
  dy_mm: 13.103354215635637
  yaw_deg: -2.7567241733639785
  fitness: 1.6567139892464777
  from_initial:
    dx_mm: 22.091984833719277
    dy_mm: 12.88602154433313
    yaw_deg: -3.0975964415729313
  swing_mm: 1.5246594817680497
- kind: translation
  direction_deg: 33.601
  chromosome:
  - 02f14af66da776b1b393cc9bf0a982
  dx_mm: 23.07069832329752
  dy_mm: 15.328929309704133
  yaw_deg: 1.5345193950825315
  fitness: 3.1116235393475025
  from_initial:
    dx_mm: 23.08264563706505
    dy_mm: 15.651260022864845
    yaw_deg: 1.5817365800798284
  swing_mm: 8.2981836994621
- kind: translation
  direction_deg: 38.518
  chromosome:
  - 160712e5e9fb5b877677bd058b9762
  dx_mm: 22.010201841746387
  dy_mm: 17.518753399774717
  yaw_deg: 2.1251724341128706
  fitness: 2.814217561377196
  from_initial:
    dx_mm: 21.911072275608763
    dy_mm: 18.708328859719902
    yaw_deg: 2.0900606503325
  swing_mm: 7.417618014456918
- kind: translation
  direction_deg: 40.687
  chromosome:
  - 160712e4f9fb5b877677bd158ba762
  dx_mm: 22.597903733265312
  dy_mm: 19.4285947413019
  yaw_deg: 2.8161938361887016
  fitness: 3.681540037232192
  from_initial:
    dx_mm: 21.810341642943353
    dy_mm: 19.165808408688
    yaw_deg: 2.8169462224439026
  swing_mm: 8.706589809044294
- kind: translation
  direction_deg: 42.194
  chromosome:
  - 02f14af66da767b1c383cc9bf0aa82
  dx_mm: 23.150042136632194
  dy_mm: 20.98690978922619
  yaw_deg: 4.799981943386182
  fitness: 2.4131808453586836
  from_initial:
    dx_mm: 23.10815945194294
    dy_mm: 21.71581444604562
    yaw_deg: 4.945868792611348
  swing_mm: 6.547649132282403
- kind: translation
  direction_deg: 45.756
  chromosome:
  - 260812e6e9fb5b878677be058ba666
  dx_mm: 22.28884187266054
  dy_mm: 22.88510417761745
  yaw_deg: 2.9990531977823096
  fitness: 2.44577534826694
  from_initial:
    dx_mm: 21.851504443367922
    dy_mm: 22.92423481229066
    yaw_deg: 2.7875714062649153
  swing_mm: 4.6120349209484965
- kind: translation
  direction_deg: 48.99
  chromosome:
  - 160882e5f9fb5b885677cd058bb762
  dx_mm: 22.129783902051468
  dy_mm: 25.448410932008965
  yaw_deg: 3.4623066341753717
  fitness: 3.1357974293772566
  from_initial:
    dx_mm: 21.92474468188895
    dy_mm: 25.282151194796114
    yaw_deg: 3.1923454586227016
  swing_mm: 7.878692029701442
- kind: translation
  direction_deg: 51.051
  chromosome:
  - 160792e5f9fb5b885767cd058bb662
  dx_mm: 22.344542351100074
  dy_mm: 27.64333558081608
  yaw_deg: 4.218965852696005
  fitness: 2.9824391667430663
  from_initial:
    dx_mm: 22.263371186514902
    dy_mm: 27.985768626328795
    yaw_deg: 3.9876790222212897
  swing_mm: 5.122701345677418
- kind: translation
  direction_deg: 51.724
  chromosome:
  - 08039afeae2f2c7be05d7fa7ce1cb6
  dx_mm: 22.718846009866038
  dy_mm: 28.79182381237625
  yaw_deg: 3.8677594756427727
  fitness: 3.446424299834902
  from_initial:
    dx_mm: 23.328148284694443
    dy_mm: 28.746351706440308
    yaw_deg: 3.5291752701011574
  swing_mm: 9.86086794218423
- kind: translation
  direction_deg: 54.478
  chromosome:
  - c509c03ca17dd5e6295558eaa5e2b3
  - cd10403eb13b58a0567558eaa5e2a8
  dx_mm: 22.078758051524446
  dy_mm: 30.928542939468628
  yaw_deg: -6.432070750972764
  fitness: 6.3846296283445865
  from_initial:
    dx_mm: 22.735850926650706
    dy_mm: 31.097680795795593
    yaw_deg: -6.697289445675701
  swing_mm: 4.569573621459376
- kind: translation
  direction_deg: 55.94
  chromosome:
  - 8b71519e1bea5ecc826b9e93762444
  - 2dad73981dfaceeccc798e9731f344
  dx_mm: 22.92301543548676
  dy_mm: 33.90795380411947
  yaw_deg: 0.061949553250816164
  fitness: 16.12755700552043
  from_initial:
    dx_mm: 22.4282587143639
    dy_mm: 33.44075362164
    yaw_deg: 0.2181897854806627
  swing_mm: 12.612127708635269
- kind: translation
  direction_deg: 57.605
  chromosome:
  - c7a7db5f8e39735385092b73ea698d
  dx_mm: 23.50288716710872
  dy_mm: 37.04129442641299
  yaw_deg: 0.2888413118057411
  fitness: 39.819386175226136
  from_initial:
    dx_mm: 23.608084712758725
    dy_mm: 38.7866739975126
    yaw_deg: 0.0803308617090553
  swing_mm: 67.39368949129744
- kind: translation
  direction_deg: 58.52
  chromosome:
  - 59c76fa2c3664990a9e15396cd3e48
  - 08e6c0c7e57385c6a3e71b8096c7a4
  dx_mm: 23.91422201542375
  dy_mm: 39.0550443874277
  yaw_deg: 2.8359312997534953
  fitness: 18.637037741992724
  from_initial:
    dx_mm: 23.989519301770468
    dy_mm: 39.23430951028736
    yaw_deg: 2.6467807629296574
  swing_mm: 34.99118963348351
- kind: translation
  direction_deg: 303.093
  chromosome:
  - 8ed5f3da69ef9cc27dd15d99522c52
  - 83c268d96b634ec25d1f59fed68552
  dx_mm: 25.26708758893149
  dy_mm: -38.769599014392966
  yaw_deg: -5.869377056122422
  fitness: 52.956016274557584
  from_initial:
    dx_mm: 26.823645330065773
    dy_mm: -38.174771991285674
    yaw_deg: -5.794965306365969
  swing_mm: 52.79000588606909
- kind: translation
  direction_deg: 305.825
  chromosome:
  - 99c3bffa729b2ea1547464a2f008f0
  - cf5f239049d72d56aca6ecbf378821
  dx_mm: 25.49151502190254
  dy_mm: -35.31181044347814
  yaw_deg: 0.6071057408284619
  fitness: 12.753053116809602
  from_initial:
    dx_mm: 25.258783645018546
    dy_mm: -36.62806167897673
    yaw_deg: 0.639876125623509
  swing_mm: 13.21264563129016
- kind: translation
  direction_deg: 309.066
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86771c31333367e205
  dx_mm: 25.410031921593884
  dy_mm: -31.305096253907877
  yaw_deg: -1.0727402161256836
  fitness: 10.775540984800982
  from_initial:
    dx_mm: 26.005437650993393
    dy_mm: -31.47869732859826
    yaw_deg: -0.7350366808932701
  swing_mm: 9.585844173155852
- kind: translation
  direction_deg: 310.028
  chromosome:
  - 39fe3f5a2d4daaa7152a19d6c25e82
  - 32efbf4a1d568aa715a74fa9c05ed3
  dx_mm: 24.647280197462145
  dy_mm: -29.344161414356513
  yaw_deg: 7.97357518385823
  fitness: 5.600447411470797
  from_initial:
    dx_mm: 24.607485691821896
    dy_mm: -29.4316423120858
    yaw_deg: 7.701576250207046
  swing_mm: 4.409346376497756
- kind: translation
  direction_deg: 314.488
  chromosome:
  - fd2ee41e54637a30c07b2e320082ff
  dx_mm: 25.70908950228744
  dy_mm: -26.173162652191962
  yaw_deg: -3.839162572965911
  fitness: 3.678641210162494
  from_initial:
    dx_mm: 25.185291882826725
    dy_mm: -26.309160475112193
    yaw_deg: -3.78902126889538
  swing_mm: 8.800121031688393
- kind: translation
  direction_deg: 315.909
  chromosome:
  - fd2fe30e55637a20d17b2e320082ff
  dx_mm: 25.348358960288618
  dy_mm: -24.556502659550212
  yaw_deg: -4.548800783991114
  fitness: 3.040663670198484
  from_initial:
    dx_mm: 25.00244418952313
    dy_mm: -24.61540928578737
    yaw_deg: -4.490551963180841
  swing_mm: 6.778046102241174
- kind: translation
  direction_deg: 316.516
  chromosome:
  - fd2ed30e54637a20d17b2e320082ff
  dx_mm: 24.418869435569327
  dy_mm: -23.159433270398527
  yaw_deg: -4.837952444931065
  fitness: 3.304383864203254
  from_initial:
    dx_mm: 24.07342623856028
    dy_mm: -22.863101853830994
    yaw_deg: -4.794175614158251
  swing_mm: 7.445587590768716
- kind: translation
  direction_deg: 318.811
  chromosome:
  - fd0eb50f567d7c3364a84e3c099278
  dx_mm: 24.863854717064555
  dy_mm: -21.758550927269297
  yaw_deg: -2.6575252184537765
  fitness: 3.833206301599735
  from_initial:
    dx_mm: 24.70396224775909
    dy_mm: -21.758326842933275
    yaw_deg: -2.6639289528701346
  swing_mm: 7.495409048082086
- kind: translation
  direction_deg: 322.38
  chromosome:
  - fc0fe30d54535b20c17b2d321092ff
  dx_mm: 24.276712123468727
  dy_mm: -18.709397725591362
  yaw_deg: -3.7751141183773678
  fitness: 2.904642486407736
  from_initial:
    dx_mm: 24.3592637661494
    dy_mm: -18.259848999621283
    yaw_deg: -3.7735073077635013
  swing_mm: 7.3477884471759625
- kind: translation
  direction_deg: 326.351
  chromosome:
  - ec2fe20e65636a20c17b3e321072fe
  dx_mm: 24.796971037072588
  dy_mm: -16.505355882062226
  yaw_deg: -1.273475941146093
  fitness: 2.9597498496130954
  from_initial:
    dx_mm: 24.379487733832192
    dy_mm: -16.13175813949508
    yaw_deg: -1.7636597977842894
  swing_mm: 5.926878597260511
- kind: translation
  direction_deg: 330.097
  chromosome:
  - f46e9887b1c483cc9cf0ab9303e13a
  dx_mm: 25.01603122342285
  dy_mm: -14.386874767997414
  yaw_deg: 4.068500581068703
  fitness: 2.635655489677034
  from_initial:
    dx_mm: 13.910937835537208
    dy_mm: -7.452298800562831
    yaw_deg: 2.3672943895549605
  swing_mm: 2.7132945439646012
- kind: translation
  direction_deg: 330.858
  chromosome:
  - f46eb787b1c383cc9cf0ab9704e13a
  dx_mm: 24.250158641563402
  dy_mm: -13.520587027894344
  yaw_deg: 3.854569415016742
  fitness: 2.6135318051483987
  from_initial:
    dx_mm: 25.103610026346097
    dy_mm: -13.581536462534364
    yaw_deg: 3.924225582489643
  swing_mm: 3.5007198420634684
- kind: translation
  direction_deg: 334.797
  chromosome:
  - f46f8787b1e283cb9df0aa8402e129
  dx_mm: 24.055328363041554
  dy_mm: -11.32094693776547
  yaw_deg: 4.045234338354083
  fitness: 2.3233268190363052
  from_initial:
    dx_mm: 24.492259001741644
    dy_mm: -11.238978331150044
    yaw_deg: 4.343118798984479
  swing_mm: 2.092965242983952
- kind: translation
  direction_deg: 340.309
  chromosome:
  - f45f76a883c382dcbbf0bb8201f038
  dx_mm: 25.049071029410783
  dy_mm: -8.964458576972202
  yaw_deg: 4.411754527153896
  fitness: 2.8957636692974305
  from_initial:
    dx_mm: 25.732148947261305
    dy_mm: -8.449848692584638
    yaw_deg: 4.741418897398785
  swing_mm: 2.543564479625814
- kind: translation
  direction_deg: 344.221
  chromosome:
  - f45f76a882c382dbbbf0bb8301e039
  dx_mm: 24.34815084044957
  dy_mm: -6.880190995044377
  yaw_deg: 5.862252774225309
  fitness: 2.5351371711370723
  from_initial:
    dx_mm: 24.31068164744741
    dy_mm: -6.3523004886104415
    yaw_deg: 5.963024443633847
  swing_mm: 3.707222602538136
- kind: translation
  direction_deg: 348.213
  chromosome:
  - f45f759884c382dcbbf0bb9211e039
  dx_mm: 25.604175786484692
  dy_mm: -5.3431241929410795
  yaw_deg: 5.421877246857067
  fitness: 2.097759679746175
  from_initial:
    dx_mm: 25.285259012161436
    dy_mm: -4.901042029469871
    yaw_deg: 5.410907408914769
  swing_mm: 3.5985478825036474
- kind: translation
  direction_deg: 353.683
  chromosome:
  - d763d18776b485db8ef1bb8101e108
  dx_mm: 25.452128385460945
  dy_mm: -2.8176076647315424
  yaw_deg: 8.676988704303838
  fitness: 3.59793770914136
  from_initial:
    dx_mm: 25.206677630947855
    dy_mm: -2.5937288750064593
    yaw_deg: 8.76314556532474
  swing_mm: 7.4736392741540305
- kind: translation
  direction_deg: 357.871
  chromosome:
  - d167c0788dc083db9bf0bb7201d120
  dx_mm: 24.060184641287144
  dy_mm: -0.8943900709605384
  yaw_deg: 6.148637987213814
  fitness: 3.053852418190224
  from_initial:
    dx_mm: 24.749197987256323
    dy_mm: -0.956123111726799
    yaw_deg: 6.307028882757298
  swing_mm: 3.139953940710335
- kind: translation
  direction_deg: 3.97
  chromosome:
  - d763e18776b375cb9ef1ba8001e108
  dx_mm: 25.0557392086935
  dy_mm: 1.7387073066326406
  yaw_deg: 7.789827627699833
  fitness: 2.574656581478229
  from_initial:
    dx_mm: 24.407207111566812
    dy_mm: 1.9239097734797364
    yaw_deg: 7.59268953125454
  swing_mm: 6.893253715353949
- kind: translation
  direction_deg: 7.217
  chromosome:
  - d763d18776b475db8ef1bb8111e108
  dx_mm: 25.74524825685934
  dy_mm: 3.260151769564194
  yaw_deg: 7.473955937249411
  fitness: 3.625597092958687
  from_initial:
    dx_mm: 25.420037013300004
    dy_mm: 3.160686713661365
    yaw_deg: 7.375049575403168
  swing_mm: 8.016225414632057
- kind: translation
  direction_deg: 10.622
  chromosome:
  - d763f18776b474da9ef1cb8100e108
  dx_mm: 25.800803843791783
  dy_mm: 4.838959442887811
  yaw_deg: 7.9495625978027835
  fitness: 3.515950026612177
  from_initial:
    dx_mm: 25.87983512653828
    dy_mm: 4.949187078097173
    yaw_deg: 7.982678644504483
  swing_mm: 9.2564946719574
- kind: translation
  direction_deg: 16.715
  chromosome:
  - 1c9a3efe1ff50f348c7b2454877a3e
  dx_mm: 24.839733348351327
  dy_mm: 7.459526226427187
  yaw_deg: -6.767067323770414
  fitness: 2.725646239970439
  from_initial:
    dx_mm: 23.972530909845613
    dy_mm: 6.932925778505043
    yaw_deg: -6.937044313298763
  swing_mm: 3.4173538099973175
- kind: translation
  direction_deg: 21.852
  chromosome:
  - 09917afc3ed50f547b7c2562774e1d
  dx_mm: 24.604775523622024
  dy_mm: 9.867317871834167
  yaw_deg: -4.2993669367418725
  fitness: 1.681732970278273
  from_initial:
    dx_mm: 24.7155236571112
    dy_mm: 8.96205546321814
    yaw_deg: -4.6658240532968644
  swing_mm: 1.5062154799993461
- kind: translation
  direction_deg: 25.363
  chromosome:
  - 0b9078fd1ed60f557b7c3462784e1d
  dx_mm: 24.294359707536124
  dy_mm: 11.516524508767937
  yaw_deg: -3.802735170287861
  fitness: 2.2879644802715307
  from_initial:
    dx_mm: 24.49226412709424
    dy_mm: 11.238991146398563
    yaw_deg: -4.343125812987025
  swing_mm: 2.1655685078959634
- kind: translation
  direction_deg: 27.719
  chromosome:
  - 19170bf9f86d763bad981fb8a66fa9
  dx_mm: 24.658898736089636
  dy_mm: 12.956910988277178
  yaw_deg: -1.1616035594353993
  fitness: 2.6759084302602356
  from_initial:
    dx_mm: 24.41839945465589
    dy_mm: 13.256383807421283
    yaw_deg: -1.143079968913357
  swing_mm: 7.863666554797429
- kind: translation
  direction_deg: 31.717
  chromosome:
  - 19170bf9f86d764bac982fb8a67fa9
  dx_mm: 25.181858360282476
  dy_mm: 15.562882926313392
  yaw_deg: -0.4557388481152461
  fitness: 2.3676592997989983
  from_initial:
    dx_mm: 25.1574354923335
    dy_mm: 15.584258178219724
    yaw_deg: -0.6120594897473022
  swing_mm: 7.13345219543946
- kind: translation
  direction_deg: 34.888
  chromosome:
  - 19170bf9f86d764bad981fb8a67ea9
  dx_mm: 24.76859289042849
  dy_mm: 17.271152190980324
  yaw_deg: 0.1785238386435113
  fitness: 2.7814017289986297
  from_initial:
    dx_mm: 24.75355425600548
    dy_mm: 17.350302056189694
    yaw_deg: 0.11662618097341261
  swing_mm: 7.196647693045515
- kind: translation
  direction_deg: 37.848
  chromosome:
  - 260712e5f9fb5b878678bd058ba763
  dx_mm: 25.478229529177916
  dy_mm: 19.79713634122578
  yaw_deg: 1.396026920682605
  fitness: 2.5522430855199785
  from_initial:
    dx_mm: 25.313107926859775
    dy_mm: 19.821758539530624
    yaw_deg: 1.485400619512176
  swing_mm: 7.9285558375126515
- kind: translation
  direction_deg: 39.13
  chromosome:
  - 260712e5f9fb5b878678be058ba763
  dx_mm: 25.497327539030376
  dy_mm: 20.743182572829255
  yaw_deg: 1.107691791137341
  fitness: 2.650610175087564
  from_initial:
    dx_mm: 25.22176544144066
    dy_mm: 20.671505290654633
    yaw_deg: 1.271089093782857
  swing_mm: 7.36390091201664
- kind: translation
  direction_deg: 43.19
  chromosome:
  - 170712e5f9fb5b877677bd058ba762
  dx_mm: 24.46014766938736
  dy_mm: 22.961682072013147
  yaw_deg: 3.101892236888795
  fitness: 2.3492508466323816
  from_initial:
    dx_mm: 22.801521180742782
    dy_mm: 22.59805392023237
    yaw_deg: 2.8224444182563895
  swing_mm: 9.557777009924195
- kind: translation
  direction_deg: 45.661
  chromosome:
  - 172712e5f9fb5b877677de058bc752
  dx_mm: 24.147711775977
  dy_mm: 24.71163783005905
  yaw_deg: 3.1701500644519918
  fitness: 3.801370695464701
  from_initial:
    dx_mm: 23.70937646990792
    dy_mm: 24.26625338035291
    yaw_deg: 2.885096845957756
  swing_mm: 10.943688850844723
- kind: translation
  direction_deg: 47.683
  chromosome:
  - 160792e5f9fb5b885677cd058bb762
  dx_mm: 24.404990189481715
  dy_mm: 26.80480675654657
  yaw_deg: 4.072240604790341
  fitness: 3.4569005887330806
  from_initial:
    dx_mm: 24.204409634165334
    dy_mm: 26.835544502537825
    yaw_deg: 3.853159150046112
  swing_mm: 6.359724070845642
- kind: translation
  direction_deg: 49.142
  chromosome:
  - 08039afeae2f3c7be05d6fa7ce1cb6
  dx_mm: 24.577108319993215
  dy_mm: 28.41512778589872
  yaw_deg: 3.7334595440430034
  fitness: 4.805872181094862
  from_initial:
    dx_mm: 23.728155501681695
    dy_mm: 28.778111578822998
    yaw_deg: 3.53765633089987
  swing_mm: 6.859366690119944
- kind: translation
  direction_deg: 52.759
  chromosome:
  - 28abd2b4c1a392b20301ab4fc5f841
  - 77fd09afc71b8d9b77ccecbecc749c
  dx_mm: 24.85557521846223
  dy_mm: 32.69708481333765
  yaw_deg: 1.568717723213496
  fitness: 20.988529986579618
  from_initial:
    dx_mm: 26.414980505199825
    dy_mm: 34.342220582874496
    yaw_deg: 1.1069887396847655
  swing_mm: 31.832320742563404
- kind: translation
  direction_deg: 54.67
  chromosome:
  - 0807aafead2f3c7bd05d6fa7be1cb5
  dx_mm: 25.28248960277363
  dy_mm: 35.667795723800765
  yaw_deg: 6.889813728539657
  fitness: 8.416102160779
  from_initial:
    dx_mm: 24.804112977159278
    dy_mm: 35.94457802415649
    yaw_deg: 6.776212372328283
  swing_mm: 9.123309501601742
- kind: translation
  direction_deg: 56.977
  chromosome:
  - 44119af30e49df9d3154553e3082cd
  dx_mm: 25.955827496207668
  dy_mm: 39.93266278067658
  yaw_deg: -5.3110682126211675
  fitness: 70.2799880862522
  from_initial:
    dx_mm: 24.09224194036427
    dy_mm: 38.99488226443562
    yaw_deg: -5.662155711109702
  swing_mm: 75.23499082595548
- kind: translation
  direction_deg: 304.828
  chromosome:
  - bbee65cf7d32abaac12062ce0cf1b6
  dx_mm: 26.963689308121346
  dy_mm: -38.75483820747561
  yaw_deg: 5.504304635434362
  fitness: 68.56339121943074
  from_initial:
    dx_mm: 24.09601044840738
    dy_mm: -38.99408879522179
    yaw_deg: 5.661567245554149
  swing_mm: 74.29911025675909
- kind: translation
  direction_deg: 305.759
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86716831133367e205
  dx_mm: 26.136807950410656
  dy_mm: -36.294832199839405
  yaw_deg: -0.39631313854362604
  fitness: 11.926854867294029
  from_initial:
    dx_mm: 22.42638284586588
    dy_mm: -33.43897476548171
    yaw_deg: -0.21810007320968244
  swing_mm: 10.589534874699044
- kind: translation
  direction_deg: 309.434
  chromosome:
  - 99c7bffa729b2ea1546474a2f028f0
  - cf5f239049d72d57aca6ecbf378821
  dx_mm: 26.65884263069379
  dy_mm: -32.41591366304354
  yaw_deg: 4.509403517782075
  fitness: 19.439703334354927
  from_initial:
    dx_mm: 24.490758113690614
    dy_mm: -35.37286097182092
    yaw_deg: 4.378734164756659
  swing_mm: 14.839176660888812
- kind: translation
  direction_deg: 312.816
  chromosome:
  - 748eae8b9bbb94616ca1337d61e415
  - d2428cce0dbb86771c31333367e205
  dx_mm: 27.959953895152275
  dy_mm: -30.17675474082426
  yaw_deg: -1.553621930612201
  fitness: 9.590762187994228
  from_initial:
    dx_mm: 27.675019086978544
    dy_mm: -29.822927474660442
    yaw_deg: -1.4783460704902955
  swing_mm: 9.093338116470395
- kind: translation
  direction_deg: 312.232
  chromosome:
  - fd0ee50fdbb994616ca1337d61e415
  - d2528cce0cbb86716835133367e205
  dx_mm: 26.040360586976295
  dy_mm: -28.68664947059971
  yaw_deg: -2.2359064950178063
  fitness: 19.213903069631
  from_initial:
    dx_mm: 25.072057462177348
    dy_mm: -30.128456814085823
    yaw_deg: -2.6948600850606765
  swing_mm: 19.59223246838719
- kind: translation
  direction_deg: 315.556
  chromosome:
  - fe2fe20e55637a20d17b2e310082ff
  dx_mm: 26.660946564943593
  dy_mm: -26.148039031179355
  yaw_deg: -4.908127593234221
  fitness: 2.7086799881237633
  from_initial:
    dx_mm: 26.493301324058333
    dy_mm: -26.618019308537857
    yaw_deg: -4.809165623993364
  swing_mm: 6.7503075034538655
- kind: translation
  direction_deg: 318.862
  chromosome:
  - fd0eb50f567d7c3364a84e3c098278
  dx_mm: 27.7230182762683
  dy_mm: -24.217055966917837
  yaw_deg: -1.7251054255117697
  fitness: 2.2483337357416313
  from_initial:
    dx_mm: 28.0487910766228
    dy_mm: -24.353776124765567
    yaw_deg: -2.153003548025108
  swing_mm: 7.23124642392949
- kind: translation
  direction_deg: 317.668
  chromosome:
  - fd2fe20e55637a20c17b2e310082ff
  dx_mm: 26.34015301305136
  dy_mm: -23.99486579606772
  yaw_deg: -4.413465290031226
  fitness: 3.76929085540965
  from_initial:
    dx_mm: 25.381488886934868
    dy_mm: -23.817150827155352
    yaw_deg: -4.5350606263569855
  swing_mm: 7.033746731808508
- kind: translation
  direction_deg: 324.298
  chromosome:
  - fc0ff30d55535b20c17b2d321091ef
  dx_mm: 27.98961262855087
  dy_mm: -20.113957168085406
  yaw_deg: -2.8495124604007347
  fitness: 3.425266494019039
  from_initial:
    dx_mm: 27.74953509236693
    dy_mm: -20.054941824772403
    yaw_deg: -2.9402471709131692
  swing_mm: 6.142515440662246
- kind: translation
  direction_deg: 323.904
  chromosome:
  - fc0ff30d55535b20c17b2d321092ef
  dx_mm: 26.256721917078835
  dy_mm: -19.143683186809938
  yaw_deg: -3.222819190496489
  fitness: 3.292028710685197
  from_initial:
    dx_mm: 25.685698248694674
    dy_mm: -19.324736704653205
    yaw_deg: -3.4498095784041873
  swing_mm: 6.138374689851628
- kind: translation
  direction_deg: 327.017
  chromosome:
  - ec2fe20e65636a20c17b3e320072ff
  dx_mm: 27.211004218295862
  dy_mm: -17.65958719413004
  yaw_deg: -0.9126702323515877
  fitness: 3.8681746362372538
  from_initial:
    dx_mm: 27.36003364274518
    dy_mm: -18.041655385158265
    yaw_deg: -1.0904615333070362
  swing_mm: 6.209926496688821
- kind: translation
  direction_deg: 330.617
  chromosome:
  - f46eb787b1c383cc9cf0ab9703e13a
  dx_mm: 26.865697453892153
  dy_mm: -15.127440591730213
  yaw_deg: 4.47520088863514
  fitness: 2.8625156796940967
  from_initial:
    dx_mm: 27.243258055870857
    dy_mm: -15.06470742040624
    yaw_deg: 4.5612190209897685
  swing_mm: 3.098423739712361
- kind: translation
  direction_deg: 336.037
  chromosome:
  - f35e958875c384dbbbf0bb7301e029
  dx_mm: 27.610181619618025
  dy_mm: -12.271289570780214
  yaw_deg: 6.6402890383827025
  fitness: 6.55101137271766
  from_initial:
    dx_mm: 27.27687854480549
    dy_mm: -11.310303810130696
    yaw_deg: 6.969730563303549
  swing_mm: 5.944064604262907
- kind: translation
  direction_deg: 339.035
  chromosome:
  - e465c28885c383db9cf0ba7201e019
  dx_mm: 27.123665795273467
  dy_mm: -10.392959629364519
  yaw_deg: 5.166257353912252
  fitness: 3.9939985481609024
  from_initial:
    dx_mm: 29.994012905534227
    dy_mm: -10.701838700156632
    yaw_deg: 5.885903222116224
  swing_mm: 3.4898345377195183
- kind: translation
  direction_deg: 340.86
  chromosome:
  - f45f769883d382dcbbf0bb8201e138
  dx_mm: 26.42442373073319
  dy_mm: -9.170698811389151
  yaw_deg: 5.591162308323339
  fitness: 2.721200891108041
  from_initial:
    dx_mm: 26.271057849965533
    dy_mm: -8.658101086472382
    yaw_deg: 5.757349516160247
  swing_mm: 3.5451434213583073
- kind: translation
  direction_deg: 345.39
  chromosome:
  - f45f7698a3b382dcbaf0bb8201e038
  dx_mm: 27.813448863265748
  dy_mm: -7.249880272439375
  yaw_deg: 5.861999297553031
  fitness: 2.9038004430691924
  from_initial:
    dx_mm: 27.629186455806963
    dy_mm: -6.530072659819724
    yaw_deg: 6.061001597055039
  swing_mm: 2.82216413489952
- kind: translation
  direction_deg: 350.319
  chromosome:
  - d643f18776b485db9ff1bc8100e108
  dx_mm: 26.583898824766315
  dy_mm: -4.535163404027279
  yaw_deg: 7.68238694390853
  fitness: 3.989722946500797
  from_initial:
    dx_mm: 26.42225391287254
    dy_mm: -4.197199920391731
    yaw_deg: 7.583874472765319
  swing_mm: 6.3774524734319
- kind: translation
  direction_deg: 351.976
  chromosome:
  - d653e18776b485db9ff1bc8100e108
  dx_mm: 26.769839863996904
  dy_mm: -3.773484025104887
  yaw_deg: 8.143217476165917
  fitness: 3.26039508842478
  from_initial:
    dx_mm: 26.371376493435637
    dy_mm: -3.4502198321896675
    yaw_deg: 7.992188116573155
  swing_mm: 6.88330350189343
- kind: translation
  direction_deg: 358.673
  chromosome:
  - d663e19776b474eb9ef1cb8000e108
  dx_mm: 27.569770248553965
  dy_mm: -0.6385302206998993
  yaw_deg: 7.546220854401784
  fitness: 3.676320522276101
  from_initial:
    dx_mm: 27.527617047082046
    dy_mm: -0.549915130210648
    yaw_deg: 7.460356596861567
  swing_mm: 7.657073053989977
- kind: translation
  direction_deg: 2.158
  chromosome:
  - d663e18776b474db9ef1cb8000e108
  dx_mm: 27.248861613478642
  dy_mm: 1.0268371640461325
  yaw_deg: 7.8549592108006605
  fitness: 3.0167727494407663
  from_initial:
    dx_mm: 26.984125133476443
    dy_mm: 1.073111538774944
    yaw_deg: 7.8691606692243425
  swing_mm: 8.535553948230946
- kind: translation
  direction_deg: 5.813
  chromosome:
  - d763e18776c474db9ff1bb8110e108
  dx_mm: 27.044398178056646
  dy_mm: 2.753317615570066
  yaw_deg: 7.493754295435119
  fitness: 2.8895202739806516
  from_initial:
    dx_mm: 26.095595337355025
    dy_mm: 2.7011452940564786
    yaw_deg: 7.332520657576425
  swing_mm: 8.647527799497977
- kind: translation
  direction_deg: 9.715
  chromosome:
  - 0a9c0efe2ee70f457e7c3463777a4c
  dx_mm: 27.46815717054408
  dy_mm: 4.702597036392816
  yaw_deg: -5.740952130075518
  fitness: 2.5791847230684137
  from_initial:
    dx_mm: 26.355216513847715
    dy_mm: 3.9412278768525266
    yaw_deg: -5.998575721196873
  swing_mm: 2.207868044100733
- kind: translation
  direction_deg: 12.633
  chromosome:
  - 0b9a1dfe2fd70f448d7c2553777a4c
  dx_mm: 26.907866270331066
  dy_mm: 6.030717950884123
  yaw_deg: -5.038316102066215
  fitness: 2.5859525509029426
  from_initial:
    dx_mm: 25.93462019122939
    dy_mm: 5.139733348930789
    yaw_deg: -5.3360164453467265
  swing_mm: 2.571352448345714
- kind: translation
  direction_deg: 17.989
  chromosome:
  - 0352c0d9fc5641d4a2a29059d28634
  dx_mm: 26.00112743303691
  dy_mm: 8.442563449129572
  yaw_deg: -1.2426557174932584
  fitness: 3.160014918738563
  from_initial:
    dx_mm: 25.27186454294868
    dy_mm: 8.387814104312763
    yaw_deg: -1.5349443288121787
  swing_mm: 8.810895037565048
- kind: translation
  direction_deg: 20.299
  chromosome:
  - 0a9d0efd2ed70f456e7b2463777a4c
  dx_mm: 27.274670043035627
  dy_mm: 10.088759604837989
  yaw_deg: -5.228856839034927
  fitness: 2.6702814317271857
  from_initial:
    dx_mm: 27.14621690421278
    dy_mm: 9.02877626621165
    yaw_deg: -5.681850051416526
  swing_mm: 2.418079783317643
- kind: translation
  direction_deg: 27.434
  chromosome:
  - 0352c0f7ec5541d4a3a39059d3842e
  dx_mm: 26.428474827173208
  dy_mm: 13.719319463077849
  yaw_deg: -3.7634163590700234
  fitness: 3.269274995135961
  from_initial:
    dx_mm: 25.89853295366449
    dy_mm: 13.718884801527677
    yaw_deg: -3.765056599017168
  swing_mm: 7.757362765668092
- kind: translation
  direction_deg: 28.691
  chromosome:
  - 1a1601e9f86d74489d9832fba483b9
  dx_mm: 27.48365999340634
  dy_mm: 15.040998075332443
  yaw_deg: -4.530072363285581
  fitness: 8.080481491332916
  from_initial:
    dx_mm: 27.363877699731603
    dy_mm: 14.841497611021635
    yaw_deg: -4.686861131827908
  swing_mm: 9.028644518697988
- kind: translation
  direction_deg: 32.661
  chromosome:
  - 18170bf9f86d764bad985eb8b67fa9
  dx_mm: 26.087690083532614
  dy_mm: 16.722839268186124
  yaw_deg: 0.42592315562957195
  fitness: 2.7397166080584583
  from_initial:
    dx_mm: 26.29678159225258
    dy_mm: 16.290711780026765
    yaw_deg: 0.534693535675762
  swing_mm: 9.890246315150229
- kind: translation
  direction_deg: 34.018
  chromosome:
  - 0082ffec1fe30d55536a00c47b2e32
  dx_mm: 27.957857890602085
  dy_mm: 18.870871881927922
  yaw_deg: -3.9119593304906477
  fitness: 4.640671764710637
  from_initial:
    dx_mm: 29.197542827670656
    dy_mm: 19.99446085497328
    yaw_deg: -3.542374204882176
  swing_mm: 9.3532641126965
- kind: translation
  direction_deg: 37.268
  chromosome:
  - 260712e5f9fb5b877687cd068bb762
  dx_mm: 26.543196569318276
  dy_mm: 20.19682986663852
  yaw_deg: 1.3264106469490415
  fitness: 3.3030229200519075
  from_initial:
    dx_mm: 26.586585994887855
    dy_mm: 20.928001685182434
    yaw_deg: 1.3251559218782243
  swing_mm: 11.164624126000321
- kind: translation
  direction_deg: 40.323
  chromosome:
  - 160712e5f9fb5b877686cd058ba761
  dx_mm: 26.422023062344994
  dy_mm: 22.42542889892234
  yaw_deg: 1.687932048006664
  fitness: 2.2211839756340885
  from_initial:
    dx_mm: 26.248861995860118
    dy_mm: 22.46927856049445
    yaw_deg: 1.6192552972327887
  swing_mm: 11.561904679837783
- kind: translation
  direction_deg: 42.97
  chromosome:
  - 171712e5f9fb5b877677cd158bc762
  dx_mm: 26.167591122688854
  dy_mm: 24.375812571025158
  yaw_deg: 4.122649163726868
  fitness: 4.950732250425544
  from_initial:
    dx_mm: 23.85574796692544
    dy_mm: 23.177453292348705
    yaw_deg: 4.120166499969898
  swing_mm: 11.702273286005745
- kind: translation
  direction_deg: 45.576
  chromosome:
  - 170712e5f9fb5b877677cd157bc762
  dx_mm: 26.460074273870156
  dy_mm: 26.99763828265601
  yaw_deg: 3.8480918107030493
  fitness: 3.1828891981038616
  from_initial:
    dx_mm: 26.740120170099672
    dy_mm: 27.119792385030497
    yaw_deg: 3.6569861905073218
  swing_mm: 4.91417064802307
- kind: translation
  direction_deg: 47.023
  chromosome:
  - c580c43cf2a5d4d5697555e9aaa55f
  - c589c43cf23058a469755fe0b8e067
  dx_mm: 26.18738921387205
  dy_mm: 28.10536948035127
  yaw_deg: -3.7902604614406803
  fitness: 6.713543771184831
  from_initial:
    dx_mm: 27.273009621057962
    dy_mm: 29.235444514062817
    yaw_deg: -3.906919335724356
  swing_mm: 9.18747083976757
- kind: translation
  direction_deg: 50.055
  chromosome:
  - 8b71519e1bea5ecc826b9e93762444
  - 2dad73981dfacecccc7988e331f344
  dx_mm: 26.24804298384317
  dy_mm: 31.341841611693226
  yaw_deg: 0.9768489077479694
  fitness: 9.31308562737537
  from_initial:
    dx_mm: 26.00746843665382
    dy_mm: 31.47235606154651
    yaw_deg: 0.736830096508451
  swing_mm: 9.263859681799229
- kind: translation
  direction_deg: 50.698
  chromosome:
  - c84f4b2a42ea3e82ab148573497efa
  - 3cdeda3842ea9083ab40e66f5c9c4c
  dx_mm: 27.545383673955172
  dy_mm: 33.65134525838306
  yaw_deg: -9.818856891366236
  fitness: 17.419774916214106
  from_initial:
    dx_mm: 27.29047643479802
    dy_mm: 34.980826542752865
    yaw_deg: -10.237364151784483
  swing_mm: 25.584247989715937
- kind: translation
  direction_deg: 54.784
  chromosome:
  - dfe335f7d8a98ebb41a1401e7ac8c1
  - 163bbc410e5fde98e2ab1c578e2a0e
  dx_mm: 26.34226940216734
  dy_mm: 37.319931944835844
  yaw_deg: -9.659499303266706
  fitness: 70.73035457861188
  from_initial:
    dx_mm: 26.855795846636696
    dy_mm: 34.01398170573073
    yaw_deg: -8.974736745461355
  swing_mm: 89.74355573396059
- kind: translation
  direction_deg: 55.862
  chromosome:
  - 712a0cadd3ad2ea266633d82259610
  - 7c3d97297aade0a601b13da226949c
  dx_mm: 26.52984201726543
  dy_mm: 39.12856620236359
  yaw_deg: 5.839981226686597
  fitness: 52.9109911673945
  from_initial:
    dx_mm: 26.82364598633605
    dy_mm: 38.17477237663488
    yaw_deg: 5.794965310398657
  swing_mm: 51.728016531726446
- kind: translation
  direction_deg: 311.114
  chromosome:
  - d75c2d3a87befe54b04c3dbe4b2e5c
  - d75c2d3a87be331241726490512e5c
  - 8802b63397be3312417664905438c4
  - c802b633ab423312417264905038e4
  dx_mm: 29.02193457508347
  dy_mm: -33.25210553670176
  yaw_deg: -5.5035009131109085
  fitness: 22.37469842704657
  from_initial:
    dx_mm: 29.117040278824742
    dy_mm: -34.018335973844096
    yaw_deg: -5.610845838546743
  swing_mm: 33.79261593342919
- kind: translation
  direction_deg: 313.999
  chromosome:
  - 4c4a1cb8a197006ba2266d0c1e904a
  - fa91dcb8bdc0ee693ceb0b56392625
  dx_mm: 29.611922124614246
  dy_mm: -30.66484731662978
  yaw_deg: 2.6840560035155283
  fitness: 27.051456732596503
  from_initial:
    dx_mm: 30.818720513908232
    dy_mm: -29.469803423371758
    yaw_deg: 2.7854845451448424
  swing_mm: 28.557390783211925
- kind: translation
  direction_deg: 316.728
  chromosome:
  - 0dfa9d2aa701b33d822596a871280c
  - 297aade0a601b13da226949c7c3d97
  dx_mm: 29.915547894524238
  dy_mm: -28.163237828334715
  yaw_deg: 6.73390948853958
  fitness: 17.971369205281263
  from_initial:
    dx_mm: 29.5211408190674
    dy_mm: -27.831789945891405
    yaw_deg: 6.476641760555333
  swing_mm: 18.53461707610435
- kind: translation
  direction_deg: 316.851
  chromosome:
  - fe2fe20e55637a20c17b2e310082ff
  dx_mm: 28.065706382131303
  dy_mm: -26.308903700646965
  yaw_deg: -4.389059895961466
  fitness: 2.502246623206474
  from_initial:
    dx_mm: 27.706693617447378
    dy_mm: -26.802355438533503
    yaw_deg: -4.593053504793844
  swing_mm: 6.959287298538108
- kind: translation
  direction_deg: 319.023
  chromosome:
  - 0dfa9d2aa700b33d822596a871280c
  - 297aade0a601b13d2226949c7c3d97
  dx_mm: 29.835597771723727
  dy_mm: -25.914745642969443
  yaw_deg: 4.946297402661579
  fitness: 16.954466311272764
  from_initial:
    dx_mm: 29.520290373810827
    dy_mm: -25.76578541472986
    yaw_deg: 4.710492519303079
  swing_mm: 17.977832911815664
- kind: translation
  direction_deg: 322.145
  chromosome:
  - fc2fe30d55636a20c17b2e320082ff
  dx_mm: 29.119941253990874
  dy_mm: -22.632348559234096
  yaw_deg: -3.5713364094469155
  fitness: 3.3748565536059787
  from_initial:
    dx_mm: 28.66539299943159
    dy_mm: -22.331467556798483
    yaw_deg: -3.5331855191557033
  swing_mm: 7.273229296313111
- kind: translation
  direction_deg: 324.103
  chromosome:
  - ec2fe20e55636a20c17b3e320072ff
  dx_mm: 28.631837021767044
  dy_mm: -20.724042682916192
  yaw_deg: -2.4971289467343776
  fitness: 3.579336365845123
  from_initial:
    dx_mm: 27.94411472504312
    dy_mm: -21.27476314144568
    yaw_deg: -2.815418460105359
  swing_mm: 6.270070748904834
- kind: translation
  direction_deg: 324.611
  chromosome:
  - fc0ff30d55535b20c27b2d321091ef
  dx_mm: 28.120361984494075
  dy_mm: -19.975895052634964
  yaw_deg: -2.6619244125591024
  fitness: 3.571698047325005
  from_initial:
    dx_mm: 27.55653781731797
    dy_mm: -19.971041116439274
    yaw_deg: -2.8619837228807596
  swing_mm: 6.1322372101910485
- kind: translation
  direction_deg: 330.427
  chromosome:
  - fc1fd30d55535a20c17b2d320092ff
  dx_mm: 28.889011066809655
  dy_mm: -16.393316333250468
  yaw_deg: -1.2492336000516455
  fitness: 3.796278389952827
  from_initial:
    dx_mm: 28.747239388745694
    dy_mm: -16.30745314644
    yaw_deg: -1.2812226537408484
  swing_mm: 7.3401619804498965
- kind: translation
  direction_deg: 330.752
  chromosome:
  - ec1fe30d55435a20c17b2d320091ff
  dx_mm: 28.169339784308544
  dy_mm: -15.774141667942576
  yaw_deg: -0.15401468154790182
  fitness: 4.116718623861723
  from_initial:
    dx_mm: 27.66405104242552
    dy_mm: -15.166104655595198
    yaw_deg: -0.49378906853210197
  swing_mm: 7.457939674204232
- kind: translation
  direction_deg: 336.983
  chromosome:
  - e5f9fc5b884677cd058ab762170792
  dx_mm: 29.95005573176669
  dy_mm: -12.723422916970307
  yaw_deg: 2.5297273144630443
  fitness: 4.971049978148098
  from_initial:
    dx_mm: 29.895230989757476
    dy_mm: -13.1251304029462
    yaw_deg: 2.3076755282505927
  swing_mm: 6.824294287665115
- kind: translation
  direction_deg: 339.525
  chromosome:
  - e465c28885c383db9cf0ba7201e018
  dx_mm: 29.297065635797036
  dy_mm: -10.939293992908777
  yaw_deg: 5.667217553413981
  fitness: 4.143136510632149
  from_initial:
    dx_mm: 25.257290629340382
    dy_mm: -8.609713927451391
    yaw_deg: 4.970680749544059
  swing_mm: 3.5454265849840745
- kind: translation
  direction_deg: 344.295
  chromosome:
  - f55f769883c382dcbbf0bb9201e039
  dx_mm: 29.299451592119024
  dy_mm: -8.23831068489474
  yaw_deg: 6.948177205543953
  fitness: 2.7478281175606916
  from_initial:
    dx_mm: 28.908531778959677
    dy_mm: -7.605925442960959
    yaw_deg: 6.9704068930825045
  swing_mm: 2.985102661311107
- kind: translation
  direction_deg: 346.784
  chromosome:
  - f465e28885b383dbacf0bb7201d118
  dx_mm: 28.001192954791712
  dy_mm: -6.575779234683111
  yaw_deg: 6.0506650070804735
  fitness: 2.9243154534350406
  from_initial:
    dx_mm: 27.245778150359587
    dy_mm: -5.695787815314796
    yaw_deg: 6.156516297366209
  swing_mm: 2.5934974754023017
- kind: translation
  direction_deg: 349.864
  chromosome:
  - a4181a2e1e9f12e338bd35ad86daca
  dx_mm: 28.273173924713426
  dy_mm: -5.054547735029578
  yaw_deg: -0.5714761678849711
  fitness: 5.620241994665413
  from_initial:
    dx_mm: 28.87934768861298
    dy_mm: -5.381271872974647
    yaw_deg: -0.6579615728232479
  swing_mm: 35.56286458784917
- kind: translation
  direction_deg: 355.021
  chromosome:
  - 48f4f28b3df5da384cbd80d387a5bc
  - 9462596f44cfb5560a1276f84b253e
  dx_mm: 29.654153607326194
  dy_mm: -2.583473451192324
  yaw_deg: -1.8575335434631703
  fitness: 58.8593802787709
  from_initial:
    dx_mm: 26.21907764455774
    dy_mm: -15.068730773461244
    yaw_deg: 1.7149456190904018
  swing_mm: 46.92338702555511
- kind: translation
  direction_deg: 359.211
  chromosome:
  - e24510ff708d946140e52062795595
  dx_mm: 29.378495674757996
  dy_mm: -0.4045065582254199
  yaw_deg: -6.724078470752472
  fitness: 6.598699858640743
  from_initial:
    dx_mm: 28.50621191338304
    dy_mm: -0.31771323838685606
    yaw_deg: -6.760286031359557
  swing_mm: 5.84225500358135
- kind: translation
  direction_deg: 3.79
  chromosome:
  - d763e18776b475db9ff1bb8100e108
  dx_mm: 29.99543681116593
  dy_mm: 1.9870512687791106
  yaw_deg: 8.940026983234763
  fitness: 3.641877433600211
  from_initial:
    dx_mm: 29.408982490935074
    dy_mm: 2.148505454085714
    yaw_deg: 8.804685384486305
  swing_mm: 8.154637897922573
- kind: translation
  direction_deg: 7.645
  chromosome:
  - d762e18776c474db9ff1bc8200e108
  dx_mm: 29.731719680447497
  dy_mm: 3.990687584323947
  yaw_deg: 8.286726796399117
  fitness: 2.993910727743229
  from_initial:
    dx_mm: 29.561412248521346
    dy_mm: 3.8468764720451505
    yaw_deg: 8.29461496262945
  swing_mm: 8.422762628822262
- kind: translation
  direction_deg: 11.63
  chromosome:
  - 2c8a3efe1fe70f448d7b2454877a3e
  dx_mm: 28.998763153761416
  dy_mm: 5.968608686739918
  yaw_deg: -7.722059928712969
  fitness: 1.9198638763299507
  from_initial:
    dx_mm: 27.84417044820451
    dy_mm: 5.746338040071697
    yaw_deg: -8.006701080512082
  swing_mm: 2.5839438494580107
- kind: translation
  direction_deg: 11.867
  chromosome:
  - 2c993efe1fd70f448d7b2454877a3e
  dx_mm: 28.581264763735504
  dy_mm: 6.005619555885772
  yaw_deg: -7.436676313507838
  fitness: 2.6760952049554256
  from_initial:
    dx_mm: 27.53449824028751
    dy_mm: 5.792188798008038
    yaw_deg: -7.813421767088957
  swing_mm: 2.926660762626154
- kind: translation
  direction_deg: 15.747
  chromosome:
  - 1c9a1dfe3ee70f448d7c2453877a4c
  dx_mm: 29.15812054799131
  dy_mm: 8.221623577378967
  yaw_deg: -7.335726774809936
  fitness: 2.877133824769012
  from_initial:
    dx_mm: 24.24993606770406
    dy_mm: 6.0356390443199315
    yaw_deg: -6.679762509460481
  swing_mm: 3.4568400441410807
- kind: translation
  direction_deg: 20.814
  chromosome:
  - 1a0623e9f86d75489d9832fba477a1
  dx_mm: 28.165105356994196
  dy_mm: 10.706641713074493
  yaw_deg: -3.3075498680987288
  fitness: 2.7616104417438465
  from_initial:
    dx_mm: 28.25903157786779
    dy_mm: 10.527376970523154
    yaw_deg: -3.3389358292306097
  swing_mm: 7.015442040411335
- kind: translation
  direction_deg: 23.582
  chromosome:
  - 0352c0e7ec5442d4a3a39059d3842e
  dx_mm: 29.48685614248557
  dy_mm: 12.871649893659198
  yaw_deg: -2.3448648201264093
  fitness: 3.7134870642407423
  from_initial:
    dx_mm: 28.81718040735744
    dy_mm: 12.87071398974551
    yaw_deg: -2.310286834219504
  swing_mm: 6.939340556395599
- kind: translation
  direction_deg: 26.959
  chromosome:
  - 0352c0f7ed5542d3b3a39059d3942e
  dx_mm: 29.370867551233935
  dy_mm: 14.939043155176424
  yaw_deg: -2.5503276997892286
  fitness: 2.8746882182010753
  from_initial:
    dx_mm: 28.288599405546957
    dy_mm: 14.43612495037393
    yaw_deg: -2.8343492850501977
  swing_mm: 8.667895610175712
- kind: translation
  direction_deg: 30.59
  chromosome:
  - 0a9065ed4ee60f547f1deb14793f08
  dx_mm: 29.010475457433557
  dy_mm: 17.149743012762737
  yaw_deg: -3.0402744766416676
  fitness: 5.7122988503923136
  from_initial:
    dx_mm: 28.57522912058257
    dy_mm: 16.633921336169195
    yaw_deg: -3.30512196331508
  swing_mm: 9.029681414778747
- kind: translation
  direction_deg: 33.905
  chromosome:
  - 0082fefc1fe30d55536a00c37b3d32
  dx_mm: 29.161942977139994
  dy_mm: 19.599900516969573
  yaw_deg: -4.601622065561503
  fitness: 3.849776981091084
  from_initial:
    dx_mm: 29.020315421894903
    dy_mm: 19.471596679304593
    yaw_deg: -4.682350725988361
  swing_mm: 10.91673617129436
- kind: translation
  direction_deg: 35.449
  chromosome:
  - 0082fffc1fe30e55536a00c37b2e32
  dx_mm: 29.279908807093815
  dy_mm: 20.845491670410304
  yaw_deg: -3.8042212646928517
  fitness: 4.414836947403467
  from_initial:
    dx_mm: 28.95917341220347
    dy_mm: 20.867958651718702
    yaw_deg: -3.8645515032422626
  swing_mm: 10.008647871448469
- kind: translation
  direction_deg: 38.419
  chromosome:
  - 260712e5f9fb5b877687cd068bb752
  dx_mm: 29.017680830786304
  dy_mm: 23.015088611856374
  yaw_deg: 1.9933161862680606
  fitness: 3.1606985606566775
  from_initial:
    dx_mm: 26.622492979955684
    dy_mm: 20.448617676665563
    yaw_deg: 1.2997354820512241
  swing_mm: 9.278938677959768
- kind: translation
  direction_deg: 39.101
  chromosome:
  - 160712e5f9eb5b877687bd068bb752
  dx_mm: 29.773201095769032
  dy_mm: 24.196860374144865
  yaw_deg: 2.7339116210979895
  fitness: 2.959795134220304
  from_initial:
    dx_mm: 30.62717620619376
    dy_mm: 27.69818338550421
    yaw_deg: 2.3734875809482556
  swing_mm: 8.850873690321642
- kind: translation
  direction_deg: 43.4
  chromosome:
  - 172712e5f9fb5b877687dd058bc762
  dx_mm: 29.4064582046176
  dy_mm: 27.808545963788035
  yaw_deg: 2.918927257933089
  fitness: 3.2286141042000653
  from_initial:
    dx_mm: 29.30843186447407
    dy_mm: 27.797741000569406
    yaw_deg: 2.704989198832424
  swing_mm: 9.18118646949133
- kind: translation
  direction_deg: 44.0
  chromosome:
  - f205628ed7f3da69574cc27dd558fe
  - d6855283c268d96b634ec25d1f59fe
  dx_mm: 29.780301479978704
  dy_mm: 28.75866966497813
  yaw_deg: -6.485107968700744
  fitness: 16.75018194281569
  from_initial:
    dx_mm: 29.521140823469647
    dy_mm: 27.831789957384252
    yaw_deg: -6.476641758355309
  swing_mm: 17.924153199063163
- kind: translation
  direction_deg: 50.291
  chromosome:
  - 28a3d2b4d1a3b3c24101ab4fc57841
  - 28a3d2aed1a38d9b6fccedbec57841
  - 77fd49abc73b899b6fccedbecc6841
  - 37fd49afc71b8d9b6fccedbecc54bd
  dx_mm: 29.03225153774507
  dy_mm: 34.95839526608522
  yaw_deg: 6.147370758104547
  fitness: 23.745613303439974
  from_initial:
    dx_mm: 29.117048240860687
    dy_mm: 34.018340506017836
    yaw_deg: 5.610844223057932
  swing_mm: 31.65196575521325
- kind: translation
  direction_deg: 307.411
  chromosome:
  - 392fff7d519e9aa2c83c06fcd05e87
  - 394fef35519a8aa6d8ac3957d06f40
  dx_mm: 30.58160003166944
  dy_mm: -39.98325735091442
  yaw_deg: 0.392809956396875
  fitness: 19.35804408779693
  from_initial:
    dx_mm: 31.286809022227047
    dy_mm: -39.66045207778607
    yaw_deg: 0.04563911757237983
  swing_mm: 18.10818021052561
- kind: translation
  direction_deg: 310.868
  chromosome:
  - e9ba5afe69151e58b905b4c5d5cbc4
  - e93239358833167eed067dd13b9a40
  - 631f34eb887e6f6d1a5e501f463eff
  dx_mm: 30.29767814494304
  dy_mm: -35.01565956455214
  yaw_deg: -7.737853017625758
  fitness: 97.17721576302576
  from_initial:
    dx_mm: 28.11975046442607
    dy_mm: -26.558236590209223
    yaw_deg: -11.624402073706266
  swing_mm: 94.96194996585041
- kind: translation
  direction_deg: 315.226
  chromosome:
  - 3b65f55f1f828aa21f275b96c30fca
  - 3a773b461f838aa21f975ad6c30dcf
  dx_mm: 31.560184525787705
  dy_mm: -31.312068628492412
  yaw_deg: -0.30883222114611997
  fitness: 14.0527390373373
  from_initial:
    dx_mm: 31.604080459081516
    dy_mm: -32.002932197242515
    yaw_deg: -0.514919789975733
  swing_mm: 12.132984214023896
- kind: translation
  direction_deg: 316.731
  chromosome:
  - 6c084b1dc4cd02a6c34ef82749cd1e
  - f98c64d9f9cad9f9f5b96c595cfdba
  dx_mm: 30.81063303724473
  dy_mm: -29.00286360776301
  yaw_deg: 13.021076328582492
  fitness: 38.60586255340087
  from_initial:
    dx_mm: 31.933317339430666
    dy_mm: -24.365535126242158
    yaw_deg: 11.52000226182235
  swing_mm: 33.70568821991701
- kind: translation
  direction_deg: 320.236
  chromosome:
  - ec2fe20e55636a20c17b3e320073ff
  dx_mm: 31.60414108876304
  dy_mm: -26.29799276656358
  yaw_deg: -2.001303009667465
  fitness: 4.2359745654857335
  from_initial:
    dx_mm: 31.12573806797476
    dy_mm: -21.672977575628487
    yaw_deg: -2.3295780552225938
  swing_mm: 6.33205865775565
- kind: translation
  direction_deg: 320.168
  chromosome:
  - fe2fe30d55636a20c17b2e320082ff
  dx_mm: 31.152654809030288
  dy_mm: -25.98444744112128
  yaw_deg: -4.217419998367774
  fitness: 2.1987168152868537
  from_initial:
    dx_mm: 30.434831587481096
    dy_mm: -26.050059246856915
    yaw_deg: -4.443523980695959
  swing_mm: 6.757109276071108
- kind: translation
  direction_deg: 323.536
  chromosome:
  - fc2fe30e55626a20c17b2e320082ff
  dx_mm: 31.393406667266667
  dy_mm: -23.199649170150614
  yaw_deg: -3.063299580752948
  fitness: 3.534905131138784
  from_initial:
    dx_mm: 31.32602066726158
    dy_mm: -23.634572297556236
    yaw_deg: -3.373345347345539
  swing_mm: 7.168514476599439
- kind: translation
  direction_deg: 324.788
  chromosome:
  - ec2fe20e55636a20c17b2e320082ff
  dx_mm: 30.389305861503466
  dy_mm: -21.446513706791492
  yaw_deg: -2.3438405902195525
  fitness: 4.5525974843625665
  from_initial:
    dx_mm: 29.83482634617351
    dy_mm: -21.823495629395303
    yaw_deg: -2.494639241938227
  swing_mm: 7.248196358359107
- kind: translation
  direction_deg: 329.28
  chromosome:
  - fc1fd30d55435a20b17b2d320091ff
  dx_mm: 30.54614213311698
  dy_mm: -18.151704069665456
  yaw_deg: -1.29555606316041
  fitness: 4.587603075553637
  from_initial:
    dx_mm: 31.13243549316078
    dy_mm: -18.23058277914492
    yaw_deg: -1.0417726497636108
  swing_mm: 8.006491988798938
- kind: translation
  direction_deg: 329.658
  chromosome:
  - fc1fd30d55435a20c17b2d320091ff
  dx_mm: 30.50163342409751
  dy_mm: -17.853861917008054
  yaw_deg: -1.0400498891851346
  fitness: 4.190627414890521
  from_initial:
    dx_mm: 31.353225979407444
    dy_mm: -18.128794666418795
    yaw_deg: -0.719043046450128
  swing_mm: 7.724841877590762
- kind: translation
  direction_deg: 334.65
  chromosome:
  - e5f9fc5b885267cd858bb772060596
  dx_mm: 30.276370713161484
  dy_mm: -14.34415235083836
  yaw_deg: 3.5606362024046168
  fitness: 7.651463345470677
  from_initial:
    dx_mm: 30.098295968820544
    dy_mm: -14.647429081437433
    yaw_deg: 3.5357847094942607
  swing_mm: 11.511589827137193
- kind: translation
  direction_deg: 338.309
  chromosome:
  - e5f9fc5b885677cd059bb762160792
  dx_mm: 31.35266570510462
  dy_mm: -12.47099632545877
  yaw_deg: 4.753860474068718
  fitness: 2.511181187756133
  from_initial:
    dx_mm: 32.1088455035693
    dy_mm: -13.358564586278131
    yaw_deg: 4.476183072302012
  swing_mm: 8.306768917398927
- kind: translation
  direction_deg: 339.179
  chromosome:
  - e5f8ec5b884667cd058ab761170792
  dx_mm: 30.539003682731803
  dy_mm: -11.613321668921689
  yaw_deg: 3.2080127083532037
  fitness: 2.6432907837181823
  from_initial:
    dx_mm: 30.56529030238492
    dy_mm: -11.666687113130422
    yaw_deg: 3.064713457433148
  swing_mm: 5.127926318239599
- kind: translation
  direction_deg: 342.873
  chromosome:
  - f5f9fc5a885667cd058bb876160792
  dx_mm: 30.84439003901568
  dy_mm: -9.50513540433857
  yaw_deg: 3.6731890014213513
  fitness: 3.6285017223368694
  from_initial:
    dx_mm: 30.871185957763075
    dy_mm: -9.54418128068242
    yaw_deg: 3.604243359623708
  swing_mm: 9.76889652732059
- kind: translation
  direction_deg: 351.819
  chromosome:
  - 93edb234d7eb2386cfe4f4717cea55
  dx_mm: 31.97857556536242
  dy_mm: -4.597573726004063
  yaw_deg: 1.214725654360311
  fitness: 14.266122469179235
  from_initial:
    dx_mm: 31.691434344853768
    dy_mm: -4.187483167545747
    yaw_deg: 1.2708594903670698
  swing_mm: 57.42536649790449
- kind: translation
  direction_deg: 352.87
  chromosome:
  - d157c08885c183dbbbf0bb7200e028
  dx_mm: 31.579982479206926
  dy_mm: -3.9500406436399853
  yaw_deg: 7.072891079030963
  fitness: 5.390264438680533
  from_initial:
    dx_mm: 23.34028672782173
    dy_mm: -1.2191714380326415
    yaw_deg: 5.237789410592861
  swing_mm: 5.139856009553876
- kind: translation
  direction_deg: 357.82
  chromosome:
  - 1dbaef86ac2b82dcbbf0bb8201e038
  dx_mm: 30.660272991438152
  dy_mm: -1.1672121024990298
  yaw_deg: 6.1332095788242835
  fitness: 7.237632659027609
  from_initial:
    dx_mm: 31.57484003638127
    dy_mm: -1.2547027844496037
    yaw_deg: 6.199850058446139
  swing_mm: 6.922129079352919
- kind: translation
  direction_deg: 3.146
  chromosome:
  - d763e18777b475db9ff1bb8100e108
  dx_mm: 30.20047069828923
  dy_mm: 1.6601813683415576
  yaw_deg: 8.253177531102711
  fitness: 3.1948650899085287
  from_initial:
    dx_mm: 30.511034598471557
    dy_mm: 1.5648971537651717
    yaw_deg: 8.32444598042827
  swing_mm: 7.74588997698552
- kind: translation
  direction_deg: 4.1
  chromosome:
  - d763e18776b475db8ef1cb8100e108
  dx_mm: 30.13582280891613
  dy_mm: 2.1603758029040017
  yaw_deg: 8.90173930567057
  fitness: 4.51248698931039
  from_initial:
    dx_mm: 30.234134691644446
    dy_mm: 2.167117960842629
    yaw_deg: 8.90730627736097
  swing_mm: 9.259985612912175
- kind: translation
  direction_deg: 7.803
  chromosome:
  - d763e18776b465db9ff1bb8100e109
  dx_mm: 31.042817028236534
  dy_mm: 4.254228293474522
  yaw_deg: 7.784999768891585
  fitness: 5.096074892425607
  from_initial:
    dx_mm: 30.924364421305086
    dy_mm: 4.187582875968046
    yaw_deg: 7.73069814348006
  swing_mm: 9.44957917847225
- kind: translation
  direction_deg: 11.582
  chromosome:
  - 0b9a2dfe2fe70f447d7c2454777a4c
  dx_mm: 30.996341087802538
  dy_mm: 6.35243152899243
  yaw_deg: -6.332719745483611
  fitness: 2.633908897311469
  from_initial:
    dx_mm: 29.982498384291638
    dy_mm: 5.596597835747375
    yaw_deg: -6.647405013207796
  swing_mm: 2.40364115148427
- kind: translation
  direction_deg: 17.45
  chromosome:
  - 1c9a3efe1ff50f448c7b3454877a3e
  dx_mm: 31.027699047446557
  dy_mm: 9.75328704352938
  yaw_deg: -7.290390137350052
  fitness: 3.072516958149347
  from_initial:
    dx_mm: 30.159579924692313
    dy_mm: 9.429174031165386
    yaw_deg: -7.491639863603451
  swing_mm: 3.016881439404346
- kind: translation
  direction_deg: 20.236
  chromosome:
  - 1a0623e9f76d74489d9832faa477a1
  dx_mm: 31.048618408498598
  dy_mm: 11.445846725427055
  yaw_deg: -4.065983403408458
  fitness: 2.815945726973319
  from_initial:
    dx_mm: 30.966442908869954
    dy_mm: 11.407541787093574
    yaw_deg: -4.043815741007754
  swing_mm: 6.238988976028548
- kind: translation
  direction_deg: 24.133
  chromosome:
  - 0352c0f7ec5542d4a3a39059d3842e
  dx_mm: 30.558601094695547
  dy_mm: 13.690891117116458
  yaw_deg: -2.746461658837684
  fitness: 3.237615381421769
  from_initial:
    dx_mm: 30.12499890340297
    dy_mm: 13.304706105347408
    yaw_deg: -2.6922142466956567
  swing_mm: 7.007050934421689
- kind: translation
  direction_deg: 26.851
  chromosome:
  - 0351c0f8fb6641d4a3a39058c3843f
  dx_mm: 31.569687633324882
  dy_mm: 15.982598847871763
  yaw_deg: -2.8274014724246865
  fitness: 3.1489750331027286
  from_initial:
    dx_mm: 30.604836116425005
    dy_mm: 16.064065926966336
    yaw_deg: -2.8188185484708943
  swing_mm: 6.417271342736362
- kind: translation
  direction_deg: 28.259
  chromosome:
  - 0352c0f7ec5541d4a3a39058c3842e
  dx_mm: 30.470814753041367
  dy_mm: 16.37860902122837
  yaw_deg: -2.7083417375471193
  fitness: 3.234901442455333
  from_initial:
    dx_mm: 29.931911122503838
    dy_mm: 16.37720990695328
    yaw_deg: -2.6742957227255943
  swing_mm: 8.65077080237593
- kind: translation
  direction_deg: 32.706
  chromosome:
  - 0082fffc1fe30d55536a00c37b2e32
  dx_mm: 30.52301698179427
  dy_mm: 19.59962959258519
  yaw_deg: -4.671287914556446
  fitness: 4.2227632699579285
  from_initial:
    dx_mm: 31.821012930307237
    dy_mm: 20.79725744866447
    yaw_deg: -4.236133720440946
  swing_mm: 9.462456026816659
- kind: translation
  direction_deg: 33.345
  chromosome:
  - 0182fefc1fe40d55536a10c37b2e32
  dx_mm: 30.85649681425039
  dy_mm: 20.303947098935105
  yaw_deg: -4.4728880656477354
  fitness: 3.556176103823097
  from_initial:
    dx_mm: 32.65355780723892
    dy_mm: 22.238547182141723
    yaw_deg: -4.038191619411874
  swing_mm: 8.312147150190961
- kind: translation
  direction_deg: 38.119
  chromosome:
  - 03d01cff7d0084d1bd95ff3bf2a9ac
  dx_mm: 30.158187444962756
  dy_mm: 23.662773725752146
  yaw_deg: 4.549070106346466
  fitness: 5.09984108727651
  from_initial:
    dx_mm: 29.779190851715676
    dy_mm: 23.814253422264482
    yaw_deg: 4.575972092373116
  swing_mm: 8.931617809283635
- kind: translation
  direction_deg: 40.101
  chromosome:
  - 161712e5f9fb5b877687cd068bb762
  dx_mm: 30.654736395801876
  dy_mm: 25.81483737755981
  yaw_deg: 2.6008907050944203
  fitness: 2.9239732189896586
  from_initial:
    dx_mm: 30.51176045186515
    dy_mm: 25.77829167898625
    yaw_deg: 2.4777479118259658
  swing_mm: 9.2297145137332
- kind: translation
  direction_deg: 41.058
  chromosome:
  - 172712e5f9fb5b877e87cd058bc762
  dx_mm: 30.4934894123155
  dy_mm: 26.56202420590064
  yaw_deg: 3.0631351945898047
  fitness: 3.1774787413168335
  from_initial:
    dx_mm: 29.74147029331007
    dy_mm: 26.018375364436146
    yaw_deg: 2.7344218661720334
  swing_mm: 8.106918726560915
- kind: translation
  direction_deg: 42.225
  chromosome:
  - 08039afead2f3c7bd05dcd058bb662
  dx_mm: 31.5568600211755
  dy_mm: 28.639032484094535
  yaw_deg: 0.8676599883070837
  fitness: 7.5355591401867414
  from_initial:
    dx_mm: 30.124455408002806
    dy_mm: 28.082197204677197
    yaw_deg: 0.36372168371725944
  swing_mm: 13.134000465570352
- kind: translation
  direction_deg: 310.366
  chromosome:
  - a63da90b1603e9f86d764b5e9a32fa
  - ef15e27ee8fbc49a64b020b2d42209
  dx_mm: 33.94616231931824
  dy_mm: -39.9350621540743
  yaw_deg: 4.8894920637542345
  fitness: 19.48986910004603
  from_initial:
    dx_mm: 35.16747561482243
    dy_mm: -43.055660959034014
    yaw_deg: 3.899653041492658
  swing_mm: 36.81128834082051
- kind: translation
  direction_deg: 310.79
  chromosome:
  - 7a55b541da18eb3ceec1e7215ae5ad
  - d7ac8b69875469bce6288a151fe315
  dx_mm: 32.202330590996574
  dy_mm: -37.320377214239215
  yaw_deg: -1.253788013977018
  fitness: 16.711618547665317
  from_initial:
    dx_mm: 32.61058611124685
    dy_mm: -37.76518828807573
    yaw_deg: -1.5226074221256982
  swing_mm: 39.361947385059224
- kind: translation
  direction_deg: 312.99
  chromosome:
  - 2ce3fcd4b5e8444ff8aa916fc51efe
  - 3cc3fc6035c86447fc8e916ec55efe
  - 7d9aa0582eb2d06efcad816ec51c86
  dx_mm: 33.31572610497528
  dy_mm: -35.739553316017016
  yaw_deg: -13.199376339777269
  fitness: 16.561066419847375
  from_initial:
    dx_mm: 31.743986338414512
    dy_mm: -36.33817746780297
    yaw_deg: -13.281364776860489
  swing_mm: 23.26272419612251
- kind: translation
  direction_deg: 314.665
  chromosome:
  - 27dd3f804c0b80f650cfd0642be0f9
  - cc7187d6725ceb78918fa5987a61f9
  - 9f5fa149fb7cac767f6f7ad8573b3c
  - 975e3ca9eb55eb76ee56efc7506e21
  dx_mm: 32.28753692215916
  dy_mm: -32.667213029349895
  yaw_deg: 7.935965290875802
  fitness: 58.86023103223442
  from_initial:
    dx_mm: 31.97450006461343
    dy_mm: -33.07048478531786
    yaw_deg: 7.872866567041658
  swing_mm: 55.31574871194074
- kind: translation
  direction_deg: 317.781
  chromosome:
  - fe2fe30e55637a20d18b2e321082ff
  dx_mm: 33.26286204426734
  dy_mm: -30.180718044564692
  yaw_deg: -4.018056687791278
  fitness: 2.890982821961142
  from_initial:
    dx_mm: 34.928695123979765
    dy_mm: -33.025241472028725
    yaw_deg: -3.970360535467908
  swing_mm: 7.710861688720105
- kind: translation
  direction_deg: 318.99
  chromosome:
  - 3a7ff3c71f9c8aa21f3a3bd6c30dcb
  - 3a7ff7471b9c8aa2bba743f6c30dcf
  dx_mm: 33.023940062514384
  dy_mm: -28.716949396918558
  yaw_deg: -4.796495346726793
  fitness: 15.516651334548063
  from_initial:
    dx_mm: 32.31601466856593
    dy_mm: -28.93058755623123
    yaw_deg: -4.697473000512047
  swing_mm: 14.230344309867393
- kind: translation
  direction_deg: 322.469
  chromosome:
  - fd2fe30e55626a20c17b2e330082ff
  dx_mm: 32.06420189758649
  dy_mm: -24.631437437844383
  yaw_deg: -3.5993945392225175
  fitness: 2.988872165108974
  from_initial:
    dx_mm: 32.100028522352375
    dy_mm: -25.34189622238764
    yaw_deg: -3.885265157443324
  swing_mm: 6.626396506091099
- kind: translation
  direction_deg: 323.915
  chromosome:
  - fc2fe20e55636a20c17b2e320082fe
  dx_mm: 32.15097923241667
  dy_mm: -23.432139628680964
  yaw_deg: -3.0135888304034015
  fitness: 3.8401447062163654
  from_initial:
    dx_mm: 31.731985502925138
    dy_mm: -23.84420383082111
    yaw_deg: -3.1448616614856624
  swing_mm: 7.248574747589267
- kind: translation
  direction_deg: 327.099
  chromosome:
  - fc1fd31d55535a20c17b2e320082ff
  dx_mm: 32.66700805783119
  dy_mm: -21.134134444304095
  yaw_deg: -2.492977121632447
  fitness: 5.8408451943990185
  from_initial:
    dx_mm: 31.53792252791246
    dy_mm: -20.94671857469312
    yaw_deg: -2.610889730738183
  swing_mm: 8.220776903229709
- kind: translation
  direction_deg: 332.108
  chromosome:
  - e5f9fc5b886687cc058bb762160792
  dx_mm: 32.56966065693249
  dy_mm: -17.239174404229292
  yaw_deg: 2.913593222889527
  fitness: 4.738630386009363
  from_initial:
    dx_mm: 32.54245079293724
    dy_mm: -17.356692340213375
    yaw_deg: 2.772026779981806
  swing_mm: 6.46848054930429
- kind: translation
  direction_deg: 336.192
  chromosome:
  - e5f9fc5b985677cc058bb762160792
  dx_mm: 32.65682668108157
  dy_mm: -14.409088342513803
  yaw_deg: 3.6624101252062577
  fitness: 2.938776599131962
  from_initial:
    dx_mm: 32.404839193660145
    dy_mm: -14.76581151030807
    yaw_deg: 3.373238288123974
  swing_mm: 5.377401971065653
- kind: translation
  direction_deg: 338.708
  chromosome:
  - f5f9fc5b885667cd058bc566161792
  dx_mm: 32.7493304432589
  dy_mm: -12.763484901463556
  yaw_deg: 4.219116175703543
  fitness: 2.6669689504177954
  from_initial:
    dx_mm: 32.350828345586805
    dy_mm: -13.02913953920618
    yaw_deg: 4.003052355112562
  swing_mm: 8.880589663281135
- kind: translation
  direction_deg: 341.353
  chromosome:
  - f5f9fc5b885667cd058bb766160892
  dx_mm: 32.592707042752785
  dy_mm: -10.998459291691525
  yaw_deg: 3.9164931822493476
  fitness: 2.7763291916346806
  from_initial:
    dx_mm: 32.245664184091495
    dy_mm: -11.01567737605197
    yaw_deg: 3.7923870979984966
  swing_mm: 8.171911312294386
- kind: translation
  direction_deg: 343.131
  chromosome:
  - f5f9fc5b885667cd058bb866160792
  dx_mm: 32.765184050672545
  dy_mm: -9.935244040845504
  yaw_deg: 4.1071849252546615
  fitness: 3.173543252247894
  from_initial:
    dx_mm: 32.45766115913843
    dy_mm: -10.06449553576046
    yaw_deg: 3.9399444914899915
  swing_mm: 8.198366561324496
- kind: translation
  direction_deg: 347.105
  chromosome:
  - b4d1a392c20301ab4fc5f84128abd2
  - afc71b8d9b77ccecbecc749c77fd09
  dx_mm: 33.68945062245902
  dy_mm: -7.713093208404832
  yaw_deg: 2.770967675308748
  fitness: 15.493535203069117
  from_initial:
    dx_mm: 37.386284911849486
    dy_mm: -9.242124029281332
    yaw_deg: 2.125001031673484
  swing_mm: 30.84141301712702
- kind: translation
  direction_deg: 6.308
  chromosome:
  - a4a59127bda4e975988ca9bde073c5
  - 643dad903085309758586a0f82cd72
  dx_mm: 32.90217467248863
  dy_mm: 3.6368619634492054
  yaw_deg: -1.3550583155108689
  fitness: 39.247840452577584
  from_initial:
    dx_mm: 32.6192828774987
    dy_mm: 3.1842698198129686
    yaw_deg: -1.292932592453828
  swing_mm: 38.14631982393699
- kind: translation
  direction_deg: 9.575
  chromosome:
  - 2d993efe1ff70f448d7b2454887a3e
  dx_mm: 32.97631152049491
  dy_mm: 5.562724147554365
  yaw_deg: -7.950120139245072
  fitness: 5.564632310845514
  from_initial:
    dx_mm: 32.739536849018194
    dy_mm: 5.598223478870865
    yaw_deg: -8.030037035107696
  swing_mm: 5.47522695001922
- kind: translation
  direction_deg: 13.56
  chromosome:
  - 2c9a3efe1ff70f448d7b2454887a3e
  dx_mm: 32.18412764388231
  dy_mm: 7.762429437005185
  yaw_deg: -7.371380812641307
  fitness: 4.7387865746619715
  from_initial:
    dx_mm: 32.16174670780213
    dy_mm: 7.584361925180336
    yaw_deg: -7.49411415850556
  swing_mm: 5.616259716074254
- kind: translation
  direction_deg: 15.074
  chromosome:
  - 0b9a2dfe2fe70f448d7c2454777a4c
  dx_mm: 33.10927883455734
  dy_mm: 8.917544512908496
  yaw_deg: -6.690128205346318
  fitness: 3.1127307287711363
  from_initial:
    dx_mm: 32.04468916550847
    dy_mm: 7.686285143020611
    yaw_deg: -6.9926857406572935
  swing_mm: 2.8236860267380455
- kind: translation
  direction_deg: 19.084
  chromosome:
  - 1a0623e9f86d74489e9832faa477a0
  dx_mm: 32.51598965753725
  dy_mm: 11.249478319267656
  yaw_deg: -4.227915493040437
  fitness: 3.1337551452344807
  from_initial:
    dx_mm: 32.49302924754299
    dy_mm: 11.216834402990747
    yaw_deg: -4.237363529037785
  swing_mm: 6.703738079978759
- kind: translation
  direction_deg: 20.379
  chromosome:
  - 1a0623e9f86d74489d9832faa477a1
  dx_mm: 33.12224925027533
  dy_mm: 12.304173003897112
  yaw_deg: -4.234163594999582
  fitness: 3.14183251468534
  from_initial:
    dx_mm: 33.04196645460597
    dy_mm: 12.269179922122156
    yaw_deg: -4.242095067951948
  swing_mm: 5.660414048261672
- kind: translation
  direction_deg: 23.537
  chromosome:
  - 1a0601e9f86d74479f9832fba473b9
  dx_mm: 32.69329806249266
  dy_mm: 14.240371680724994
  yaw_deg: -4.328185811565772
  fitness: 4.345654047061318
  from_initial:
    dx_mm: 32.748673906402146
    dy_mm: 13.8309139740073
    yaw_deg: -4.3086346196589185
  swing_mm: 7.339336633561767
- kind: translation
  direction_deg: 27.927
  chromosome:
  - 0352c0f7fc6641d4a3a39158c3842f
  dx_mm: 32.16602477882355
  dy_mm: 17.050719130264596
  yaw_deg: -2.9702163581154806
  fitness: 4.206366950723904
  from_initial:
    dx_mm: 31.757073413151605
    dy_mm: 16.693411988844957
    yaw_deg: -3.0134425931388975
  swing_mm: 6.748167014890781
- kind: translation
  direction_deg: 30.316
  chromosome:
  - 0351c0f8fb6641c4a3a39058b3843f
  dx_mm: 33.811942524128575
  dy_mm: 19.771067069402378
  yaw_deg: -2.465748862831599
  fitness: 5.248488286525612
  from_initial:
    dx_mm: 33.385133198168866
    dy_mm: 19.985430444430545
    yaw_deg: -2.5961536346645526
  swing_mm: 6.570595222812831
- kind: translation
  direction_deg: 33.676
  chromosome:
  - 0182fefc1fe40d55536a00c37b2e32
  dx_mm: 32.74669085285482
  dy_mm: 21.819246980226694
  yaw_deg: -4.515333025270077
  fitness: 4.028138874927649
  from_initial:
    dx_mm: 32.25797761275742
    dy_mm: 21.47417420949615
    yaw_deg: -4.437824159303939
  swing_mm: 9.684892441087802
- kind: translation
  direction_deg: 34.049
  chromosome:
  - 0182fefc1fe40d55636a00c37b2e32
  dx_mm: 33.528243105053704
  dy_mm: 22.656458894433328
  yaw_deg: -3.8651272740440485
  fitness: 4.0698292513997405
  from_initial:
    dx_mm: 32.581084831122716
    dy_mm: 21.43682200592377
    yaw_deg: -3.955105536195575
  swing_mm: 10.037877943993434
- kind: translation
  direction_deg: 39.638
  chromosome:
  - c5800c3cf234c5c429755de038e063
  - c582083cf23058bc09755d44b8e463
  dx_mm: 32.40812142535791
  dy_mm: 26.84634176018494
  yaw_deg: 4.73826066150951
  fitness: 15.066171408946284
  from_initial:
    dx_mm: 32.021590589524436
    dy_mm: 26.889772351545517
    yaw_deg: 4.510195039921694
  swing_mm: 13.572064859139546
- kind: translation
  direction_deg: 41.374
  chromosome:
  - c5800c3cf234c5c429755de038e063
  - c580083cf23058bc09755d44b8e463
  dx_mm: 32.91085648394947
  dy_mm: 28.988578215330673
  yaw_deg: 5.007051484794202
  fitness: 15.857383814570518
  from_initial:
    dx_mm: 32.31601468140625
    dy_mm: 28.93058757750576
    yaw_deg: 4.697473003182291
  swing_mm: 14.339603296816456
- kind: translation
  direction_deg: 43.179
  chromosome:
  - c5784128a3d2b4d1a3b3c04101af4f
  - c5784128a3d2b4d183b2c041cdaf4f
  - cc54bd77fd48afc70bcd0b6fccedbe
  dx_mm: 33.07064498150601
  dy_mm: 31.0323932816733
  yaw_deg: 18.807219677704254
  fitness: 26.05628599961505
  from_initial:
    dx_mm: 34.363371672877555
    dy_mm: 32.801584734659514
    yaw_deg: 18.460659152368756
  swing_mm: 22.45964036243819
- kind: translation
  direction_deg: 45.237
  chromosome:
  - 6ccd2eaa95708fe0afdadc52522dc8
  - b944022e123e159a05c1c302ce63a5
  dx_mm: 33.51296254925016
  dy_mm: 33.79167427739125
  yaw_deg: 8.682671529123756
  fitness: 20.575490423804368
  from_initial:
    dx_mm: 33.304828559543395
    dy_mm: 33.188394299946495
    yaw_deg: 8.345986670250754
  swing_mm: 23.823753831545062
- kind: translation
  direction_deg: 47.873
  chromosome:
  - 1645a52a343bfa4b3ae1a7460196ea
  - 16cdc6c465bff9822ee98112ca77cc
  - 9ce0cbb9c100a1afe09092e5147781
  dx_mm: 32.22029682026148
  dy_mm: 35.6247870009574
  yaw_deg: 7.925692104351818
  fitness: 95.41239221401163
  from_initial:
    dx_mm: 28.370736416414214
    dy_mm: 27.364865118465495
    yaw_deg: 10.176062488415777
  swing_mm: 94.2388056294785
- kind: translation
  direction_deg: 47.915
  chromosome:
  - d31c033ae101556e90bbb0072b4a17
  - c33c033aa101716e919bb8039fca37
  - 82655f3ae379527e912f9103a7d14d
  dx_mm: 32.611584944720356
  dy_mm: 36.11124752794895
  yaw_deg: 13.478249364336254
  fitness: 17.46689958562169
  from_initial:
    dx_mm: 31.74391711185965
    dy_mm: 36.3382347827326
    yaw_deg: 13.281344841872384
  swing_mm: 23.262726131477613
- kind: translation
  direction_deg: 312.434
  chromosome:
  - 99c8bffa729b2ea1546464a2f008f0
  - cf5f239049d72d56aca4ecbf378821
  dx_mm: 34.167618274313746
  dy_mm: -37.37314972383088
  yaw_deg: 4.58868510604365
  fitness: 14.510736791725602
  from_initial:
    dx_mm: 36.17615107836266
    dy_mm: -39.245194034409835
    yaw_deg: 4.4864572278195505
  swing_mm: 18.431077136355167
- kind: translation
  direction_deg: 314.494
  chromosome:
  - 5dc10d76920764096f107d7f480b48
  - 5dd90d54969568096dc617ff480b6a
  dx_mm: 34.95166403468282
  dy_mm: -35.5744404634855
  yaw_deg: 6.569675136383204
  fitness: 24.013422377168546
  from_initial:
    dx_mm: 34.93098252650142
    dy_mm: -35.97737774938913
    yaw_deg: 5.985770042825661
  swing_mm: 22.586271097941424
- kind: translation
  direction_deg: 317.13
  chromosome:
  - 3b65f55f1f828aa21f275b96c30dca
  - 3a773b461f838aa21f975ad6c30dcf
  dx_mm: 35.0206468647756
  dy_mm: -32.50945860146494
  yaw_deg: 0.7541822849098391
  fitness: 15.412914004643875
  from_initial:
    dx_mm: 35.409413255580525
    dy_mm: -33.43786291228152
    yaw_deg: 0.5643258451946013
  swing_mm: 13.230941008541913
- kind: translation
  direction_deg: 317.865
  chromosome:
  - 3b65f55f1f828aa21d275b96c30dca
  - 3a773f461f838aa21f974ad6c30dcf
  dx_mm: 34.56516936033623
  dy_mm: -31.270924888417127
  yaw_deg: 0.7925589911562252
  fitness: 15.670082478047942
  from_initial:
    dx_mm: 34.550174037434715
    dy_mm: -32.10265892530487
    yaw_deg: 0.6113603299627457
  swing_mm: 13.720606642988804
- kind: translation
  direction_deg: 320.451
  chromosome:
  - 2de3fcd4b5e8444ef8a8916fc51efe
  - 3cc3fc6231c86447fc8e916ec55efe
  - 7d8aa0583eb2d06efe2d816ec51c86
  dx_mm: 35.26204418876382
  dy_mm: -29.11820808623537
  yaw_deg: -11.605499387786406
  fitness: 18.70267834144164
  from_initial:
    dx_mm: 35.52248308430955
    dy_mm: -29.5515617839231
    yaw_deg: -11.693482804309212
  swing_mm: 23.525395791393116
- kind: translation
  direction_deg: 323.765
  chromosome:
  - fc1fd30d55536a10c17b2e320083ff
  dx_mm: 35.150191767300484
  dy_mm: -25.759407715440872
  yaw_deg: -3.3131103789533483
  fitness: 5.810260560207562
  from_initial:
    dx_mm: 34.10096176774793
    dy_mm: -25.822788342308893
    yaw_deg: -3.4682510440212146
  swing_mm: 8.539144541171169
- kind: translation
  direction_deg: 326.69
  chromosome:
  - fc1fd31d55435a20c17a2d320091ff
  dx_mm: 35.49827471458389
  dy_mm: -23.326469173189004
  yaw_deg: -2.4492101563210653
  fitness: 6.035137069413853
  from_initial:
    dx_mm: 34.69046393098824
    dy_mm: -21.895912659515485
    yaw_deg: -2.13172385730525
  swing_mm: 6.578189081330865
- kind: translation
  direction_deg: 328.584
  chromosome:
  - fc1fd31d55535a20c17b2d320092ef
  dx_mm: 35.599850975886184
  dy_mm: -21.744090952426617
  yaw_deg: -1.700597888411785
  fitness: 5.88965060239795
  from_initial:
    dx_mm: 34.65202516707681
    dy_mm: -21.629307060989742
    yaw_deg: -2.341690304711688
  swing_mm: 7.493585654933239
- kind: translation
  direction_deg: 331.777
  chromosome:
  - f5f9fc5b875687dc058bb762160792
  dx_mm: 35.11708772569985
  dy_mm: -18.84799412585867
  yaw_deg: 2.370816453514311
  fitness: 6.256019951611563
  from_initial:
    dx_mm: 35.02952921227987
    dy_mm: -18.95420087570259
    yaw_deg: 2.3049149053786646
  swing_mm: 7.6868100938326265
- kind: translation
  direction_deg: 334.758
  chromosome:
  - e5f9fc5b885678cd059cb562160792
  dx_mm: 34.742739010411285
  dy_mm: -16.380064601322832
  yaw_deg: 4.649074442972071
  fitness: 3.080890176492459
  from_initial:
    dx_mm: 34.57458924577124
    dy_mm: -16.67562088967319
    yaw_deg: 4.358840668344607
  swing_mm: 9.017172488247688
- kind: translation
  direction_deg: 335.836
  chromosome:
  - e5f9fc4b885677cc058bb7f2160812
  dx_mm: 35.274949166308154
  dy_mm: -15.826619761193879
  yaw_deg: 3.4294895571890742
  fitness: 4.162352919099794
  from_initial:
    dx_mm: 35.006069612682374
    dy_mm: -16.212587581155212
    yaw_deg: 3.250276245384697
  swing_mm: 5.945132275942816
- kind: translation
  direction_deg: 339.788
  chromosome:
  - f5f9fc5b885667cd058bb666160792
  dx_mm: 35.30554098380255
  dy_mm: -12.998195889503165
  yaw_deg: 4.291065827785779
  fitness: 2.868353576292078
  from_initial:
    dx_mm: 35.25424888404854
    dy_mm: -13.15073986577029
    yaw_deg: 4.121945658139715
  swing_mm: 6.4948820599918005
- kind: translation
  direction_deg: 341.904
  chromosome:
  - e5f9fc5b895667cd048bb762160792
  dx_mm: 34.36921990615181
  dy_mm: -11.23077277126477
  yaw_deg: 4.453488837403308
  fitness: 2.988140811748987
  from_initial:
    dx_mm: 34.16091367100024
    dy_mm: -11.28113274466993
    yaw_deg: 4.265293984658079
  swing_mm: 5.154186358030786
- kind: translation
  direction_deg: 346.354
  chromosome:
  - 1ecf5c99bc37d35e8f078d0d6412b4
  - 4ecf589bab67c14e0d06890c653c15
  dx_mm: 34.39792273233558
  dy_mm: -8.351082214642924
  yaw_deg: -1.980540064025864
  fitness: 37.020879810171564
  from_initial:
    dx_mm: 34.071862603542264
    dy_mm: -8.159558395133105
    yaw_deg: -2.040378098906067
  swing_mm: 43.13772442397735
- kind: translation
  direction_deg: 352.93
  chromosome:
  - 93edb234d7eb2387cfe4f5717cea55
  dx_mm: 35.4958082202611
  dy_mm: -4.4023482459417185
  yaw_deg: 0.7192091514765552
  fitness: 13.433959544188166
  from_initial:
    dx_mm: 35.187496919166996
    dy_mm: -3.883129818916927
    yaw_deg: 0.7452970003978185
  swing_mm: 57.86002461294576
- kind: translation
  direction_deg: 353.632
  chromosome:
  - 3ce2b6e4d53b744cfd98b5ffc598c8
  - 3ce15038e769755dc0c9e43fc598c8
  dx_mm: 34.74674897409675
  dy_mm: -3.877700796578087
  yaw_deg: -8.75301709510775
  fitness: 11.104133315020434
  from_initial:
    dx_mm: 35.38540301209602
    dy_mm: -4.405851846436333
    yaw_deg: -8.997660912308621
  swing_mm: 14.288765045738801
- kind: translation
  direction_deg: 358.069
  chromosome:
  - e073c528d90e059670f6e3988ca9bd
  dx_mm: 35.30580976424605
  dy_mm: -1.1905020299151712
  yaw_deg: 1.3660074811772762
  fitness: 5.2887306680148525
  from_initial:
    dx_mm: 34.86033788752977
    dy_mm: -1.10235734874256
    yaw_deg: 1.3485034615106173
  swing_mm: 53.15147502552095
- kind: translation
  direction_deg: 0.415
  chromosome:
  - ae07f9dccccd5b9ca2b7fb27931c61
  dx_mm: 34.34176708037543
  dy_mm: 0.24856478781127694
  yaw_deg: -0.1577281278455166
  fitness: 3.845627601048851
  from_initial:
    dx_mm: 32.75502187222506
    dy_mm: 1.9183346273920943
    yaw_deg: -0.06529121561659676
  swing_mm: 11.925477864824206
- kind: translation
  direction_deg: 3.726
  chromosome:
  - ae07f9dccccd6b9ca2b7fb16932c51
  dx_mm: 35.71495344336449
  dy_mm: 2.3255838284890835
  yaw_deg: 0.17388739203822445
  fitness: 7.819371283404242
  from_initial:
    dx_mm: 35.57871846345166
    dy_mm: 1.805412873251407
    yaw_deg: 0.054535572864659196
  swing_mm: 10.59781198069741
- kind: translation
  direction_deg: 6.939
  chromosome:
  - 6c124d8315aa1b0a8edc7830cb2814
  dx_mm: 35.848139978624985
  dy_mm: 4.363076804239386
  yaw_deg: -0.5824279906438075
  fitness: 13.388550042445228
  from_initial:
    dx_mm: 35.18749690460666
    dy_mm: 3.8831297666590703
    yaw_deg: -0.7452969855350052
  swing_mm: 57.22771532576509
- kind: translation
  direction_deg: 14.515
  chromosome:
  - 2c9a3efe1ff70f448d7a2444887a3e
  dx_mm: 34.057533201299286
  dy_mm: 8.817697058900515
  yaw_deg: -7.630271719286874
  fitness: 9.594567760624187
  from_initial:
    dx_mm: 35.69905878409731
    dy_mm: 9.206998404683251
    yaw_deg: -7.97197772660514
  swing_mm: 9.437306841199353
- kind: translation
  direction_deg: 17.876
  chromosome:
  - 190623e9f86d74489d9832faa477a1
  dx_mm: 34.15819650385056
  dy_mm: 11.016847128293179
  yaw_deg: -4.483289609720149
  fitness: 2.7132774982827104
  from_initial:
    dx_mm: 33.944926544993216
    dy_mm: 10.76364350408402
    yaw_deg: -4.533648344741317
  swing_mm: 5.979566075745288
- kind: translation
  direction_deg: 19.056
  chromosome:
  - 0a0623e9f86d74489d9832faa477a1
  dx_mm: 35.97486873875634
  dy_mm: 12.426451827475054
  yaw_deg: -4.064363952772823
  fitness: 2.9769940966684274
  from_initial:
    dx_mm: 35.800393965436506
    dy_mm: 12.353815304999113
    yaw_deg: -4.135542690297532
  swing_mm: 6.659464716212695
- kind: translation
  direction_deg: 24.942
  chromosome:
  - 1a0601e9f86d73489d9822fba473b9
  dx_mm: 35.42300601596061
  dy_mm: 16.47439828364158
  yaw_deg: -3.936489555744899
  fitness: 6.579270274559583
  from_initial:
    dx_mm: 34.8058355044905
    dy_mm: 15.39501668794195
    yaw_deg: -3.6691351471380855
  swing_mm: 8.329794937144285
- kind: translation
  direction_deg: 28.201
  chromosome:
  - 0351c0f8fb6641d4a2a39058b3843f
  dx_mm: 34.20450201631519
  dy_mm: 18.34116387899165
  yaw_deg: -2.2590126516016262
  fitness: 4.5425824898295275
  from_initial:
    dx_mm: 33.29121922779179
    dy_mm: 17.85008558503252
    yaw_deg: -2.5796591230759653
  swing_mm: 7.671515327905987
- kind: translation
  direction_deg: 31.556
  chromosome:
  - 2aa2d395d1b5b3c13201af5ec67841
  - 77fd3eafc7388d0d6eccedbfcc569a
  dx_mm: 34.18437677004305
  dy_mm: 20.994050475860234
  yaw_deg: -0.701320923707313
  fitness: 16.44915916365721
  from_initial:
    dx_mm: 33.537018497251125
    dy_mm: 20.647594012684586
    yaw_deg: -0.41835268837025064
  swing_mm: 14.642679722563951
- kind: translation
  direction_deg: 31.65
  chromosome:
  - 0182fefc2fe40d55536a00c37b2e32
  dx_mm: 35.76912745135719
  dy_mm: 22.048267347943785
  yaw_deg: -5.021598018366033
  fitness: 3.9603993831999564
  from_initial:
    dx_mm: 35.268336675921624
    dy_mm: 21.708740768879327
    yaw_deg: -5.085811163525543
  swing_mm: 9.546523316414474
- kind: translation
  direction_deg: 34.918
  chromosome:
  - 0182fefc1fe51d55636a10c37b2e32
  dx_mm: 35.62725863452397
  dy_mm: 24.870685683731715
  yaw_deg: -3.7653032141873055
  fitness: 4.898036078650641
  from_initial:
    dx_mm: 33.2166199196694
    dy_mm: 22.766995037998647
    yaw_deg: -3.678625214364093
  swing_mm: 7.894219496103541
- kind: translation
  direction_deg: 37.325
  chromosome:
  - 2bfd2d761748e464f7160a801409c3
  - ec28335052ae7b060071974ef9cef1
  dx_mm: 34.201237115051725
  dy_mm: 26.077516161702718
  yaw_deg: 11.580985095203335
  fitness: 63.98803832073549
  from_initial:
    dx_mm: 31.679569001647472
    dy_mm: 25.96495254958024
    yaw_deg: 11.540014076673614
  swing_mm: 62.70484330318337
- kind: translation
  direction_deg: 40.069
  chromosome:
  - b602964b53430768c05980149bd12d
  - 25f10a6c6fd995a1cf9ac42c0482ad
  dx_mm: 35.29323136363012
  dy_mm: 29.686780750481198
  yaw_deg: 1.6600311783520918
  fitness: 24.951421155194204
  from_initial:
    dx_mm: 33.989632247179514
    dy_mm: 29.060220777796378
    yaw_deg: 1.1945165386211394
  swing_mm: 41.72490337896883
- kind: translation
  direction_deg: 42.145
  chromosome:
  - 2305b0da045c03410244b49c78cc9d
  - 1a0602e9f86f74489d9831faa477a9
  dx_mm: 34.22783520038078
  dy_mm: 30.9765048194714
  yaw_deg: 1.081307266732227
  fitness: 24.810817084707466
  from_initial:
    dx_mm: 32.592352538736755
    dy_mm: 30.486515730978045
    yaw_deg: 0.9404383728357655
  swing_mm: 22.597772569072152
- kind: translation
  direction_deg: 42.915
  chromosome:
  - c49a0a3cf235d8a469755de0a0e07d
  - c588c43cf23068a529755de0b9e07c
  dx_mm: 34.965904435459315
  dy_mm: 32.50989456337906
  yaw_deg: -0.4759395115143601
  fitness: 15.38901480523199
  from_initial:
    dx_mm: 35.409413283209965
    dy_mm: 33.43786288873324
    yaw_deg: -0.5643258416025495
  swing_mm: 13.233931223280926
- kind: translation
  direction_deg: 45.78
  chromosome:
  - a23ef2b7f4b7ef82809bf690896df8
  - a226f2b7f49539e80097f692ab696a
  dx_mm: 34.94553254814233
  dy_mm: 35.909888843070334
  yaw_deg: -6.231084823756539
  fitness: 23.713759597686778
  from_initial:
    dx_mm: 34.93098249547583
    dy_mm: 35.97737776382309
    yaw_deg: -5.98577003931722
  swing_mm: 22.340004607067193
- kind: translation
  direction_deg: 46.68
  chromosome:
  - a0a1409b1d6a4689cef481a5087d99
  - 4811172decdd05ab3a0852964de65c
  - 1a62fbf1dedeb1c80440b719fafbfc
  dx_mm: 35.54294604765879
  dy_mm: 37.691510967463216
  yaw_deg: 4.168052158381804
  fitness: 22.256962119991194
  from_initial:
    dx_mm: 37.37874073184115
    dy_mm: 38.397941092576616
    yaw_deg: 2.8533601814222265
  swing_mm: 25.177124344708904
- kind: translation
  direction_deg: 313.778
  chromosome:
  - 5f5ebff782660b7e5ab9763164e295
  - b7eee8b219a7f7ad69fa54c5d21322
  - e59d04050403bf48e64e37fc0e2121
  dx_mm: 37.43278423875792
  dy_mm: -39.06470013872695
  yaw_deg: -2.8249826245964798
  fitness: 20.851947830073108
  from_initial:
    dx_mm: 37.241279381235536
    dy_mm: -37.80430125311029
    yaw_deg: -2.8031633543164585
  swing_mm: 24.156847174848124
- kind: translation
  direction_deg: 317.282
  chromosome:
  - 7bd9e06f216cc51810cdd17302f1c7
  - ecd6c3cc7b32e83d3ed653860e0b1c
  - b249cf6a8ad7bca13c6213fbbf2a2f
  dx_mm: 36.2168744374609
  dy_mm: -33.44053837219285
  yaw_deg: 9.624050420787654
  fitness: 49.75530732155096
  from_initial:
    dx_mm: 36.16463519606153
    dy_mm: -28.36317047004883
    yaw_deg: 10.084974138568914
  swing_mm: 65.4139082234426
- kind: translation
  direction_deg: 324.577
  chromosome:
  - fc1fd30d55526a10c17c2e320082ff
  dx_mm: 36.84625849910212
  dy_mm: -26.207071878347364
  yaw_deg: -2.588699617589028
  fitness: 5.460333154054677
  from_initial:
    dx_mm: 36.55276577219302
    dy_mm: -25.76116503035952
    yaw_deg: -2.5764052241176394
  swing_mm: 8.664131242128459
- kind: translation
  direction_deg: 324.773
  chromosome:
  - d41f06302b9b4f09af7fb3f4d822c0
  - ab91d37846d8966fa0c730763383e2
  - ac95d37947f9b577241e613768d1e3
  dx_mm: 36.25454798740792
  dy_mm: -25.600256031649256
  yaw_deg: -7.016262223852819
  fitness: 25.17421412433281
  from_initial:
    dx_mm: 36.15118548129132
    dy_mm: -24.80069810351284
    yaw_deg: -6.790313396041884
  swing_mm: 37.551206321296775
- kind: translation
  direction_deg: 327.254
  chromosome:
  - d402d2ebf63ce9f57f1b9b0889e8b7
  - 13d7cc06310e8e68b184f9ffafad51
  dx_mm: 36.61045123934755
  dy_mm: -23.54486614136587
  yaw_deg: -12.00427253684467
  fitness: 67.79735144054162
  from_initial:
    dx_mm: 31.680268298664917
    dy_mm: -25.962184833519828
    yaw_deg: -11.540287057361487
  swing_mm: 63.599919051795894
- kind: translation
  direction_deg: 329.822
  chromosome:
  - 3cb17dd5e4297558eabdf069c4b0c4
  - 3cb17d48a006754da2bde070c590c5
  - 3c543458a00863598ab9e340c593d0
  dx_mm: 36.10723119421519
  dy_mm: -20.996634585986623
  yaw_deg: -8.513120289961556
  fitness: 13.610347298100514
  from_initial:
    dx_mm: 35.85736591842273
    dy_mm: -22.093128344577355
    yaw_deg: -8.951448087259061
  swing_mm: 19.48643433901255
- kind: translation
  direction_deg: 332.326
  chromosome:
  - e5f9fc5b885678cd059cb552060792
  dx_mm: 37.34531042328706
  dy_mm: -19.585013523834295
  yaw_deg: 5.0891639609789845
  fitness: 4.20606281457681
  from_initial:
    dx_mm: 37.16421267823776
    dy_mm: -19.73554176041672
    yaw_deg: 4.932354867927023
  swing_mm: 8.505006958241369
- kind: translation
  direction_deg: 337.229
  chromosome:
  - 0dfa9d28a701b33d822596a871280c
  - 197aade0a601b13da226949c7cbd93
  dx_mm: 37.047846719395736
  dy_mm: -15.551688813888486
  yaw_deg: 5.342290616057083
  fitness: 42.703344535387465
  from_initial:
    dx_mm: 35.1883987461475
    dy_mm: -21.06210574938486
    yaw_deg: 4.193470850735534
  swing_mm: 38.67532526668366
- kind: translation
  direction_deg: 340.8
  chromosome:
  - f5f9fc5b885667cd058bb766160792
  dx_mm: 37.1013879016152
  dy_mm: -12.92027850442341
  yaw_deg: 4.304258373839275
  fitness: 3.3232704070964063
  from_initial:
    dx_mm: 44.056656156940406
    dy_mm: -18.280825275631976
    yaw_deg: 4.765802402534892
  swing_mm: 7.198444085098462
- kind: translation
  direction_deg: 347.887
  chromosome:
  - edf9fd5b885667cd058bb762160792
  dx_mm: 36.2393441037071
  dy_mm: -7.777629784562404
  yaw_deg: 4.857769347306453
  fitness: 8.92251602803753
  from_initial:
    dx_mm: 35.71993211290671
    dy_mm: -6.018581336278743
    yaw_deg: 4.184943716792016
  swing_mm: 8.10763506514204
- kind: translation
  direction_deg: 354.722
  chromosome:
  - 93e1e234fc6b1394a3f4e2bfdd211d
  dx_mm: 37.34974580013238
  dy_mm: -3.4502970494078937
  yaw_deg: 0.5440897585605826
  fitness: 7.6090498331413245
  from_initial:
    dx_mm: 37.14947473443297
    dy_mm: -2.901538363050815
    yaw_deg: 0.6542637047035774
  swing_mm: 42.20938466793093
- kind: translation
  direction_deg: 358.913
  chromosome:
  - 51f8066ce3ae4804e9a4637d233332
  dx_mm: 36.77288966776257
  dy_mm: -0.6978988696561608
  yaw_deg: 0.08499918342065571
  fitness: 5.799772741534617
  from_initial:
    dx_mm: 36.740936959041974
    dy_mm: -0.5412401709136354
    yaw_deg: 0.042327666178707674
  swing_mm: 9.939288666787462
- kind: translation
  direction_deg: 1.778
  chromosome:
  - ae07f9dccccd5b9ca2b7fb27931c51
  dx_mm: 36.37190756504928
  dy_mm: 1.129186350493999
  yaw_deg: -0.3576163809849332
  fitness: 3.2623500161666676
  from_initial:
    dx_mm: 33.74601690517786
    dy_mm: 1.8205089442883824
    yaw_deg: -0.18471076428339608
  swing_mm: 10.834460378718667
- kind: translation
  direction_deg: 5.241
  chromosome:
  - 6c1e1d22dee20b1d40ec6b5ccb0394
  dx_mm: 37.55666855047295
  dy_mm: 3.44473416482053
  yaw_deg: -0.41385695922361954
  fitness: 7.4616704935655305
  from_initial:
    dx_mm: 37.14947467939283
    dy_mm: 2.9015385251669947
    yaw_deg: -0.6542636639108412
  swing_mm: 42.20938461551681
- kind: translation
  direction_deg: 17.502
  chromosome:
  - 4b2e5cd754293a07befe54b06d3dfc
  - 5038e48902f6338b63331341726488
  dx_mm: 36.44150994958491
  dy_mm: 11.491248560580711
  yaw_deg: -1.3090305195536693
  fitness: 19.820924443054185
  from_initial:
    dx_mm: 38.10988600775836
    dy_mm: 10.712647532486931
    yaw_deg: -0.9958739905691771
  swing_mm: 31.473434144378885
- kind: translation
  direction_deg: 20.412
  chromosome:
  - f30278e11bc6db7e0a28c77511c18e
  dx_mm: 37.471086853744794
  dy_mm: 13.94408348398518
  yaw_deg: -0.9545133274278901
  fitness: 19.301746140733226
  from_initial:
    dx_mm: 37.24596356106113
    dy_mm: 14.161169655192529
    yaw_deg: -1.026872951640497
  swing_mm: 23.0986710852754
- kind: translation
  direction_deg: 21.486
  chromosome:
  - c5784128a3d2aed1a28d9b6fccedbc
  - cc684177fd49abc73b899b6fccedbe
  - cc5cbd37fd4927c61f8d9b6fccedbe
  dx_mm: 37.47204684321998
  dy_mm: 14.750197516346027
  yaw_deg: -2.632900162621066
  fitness: 47.70500253752654
  from_initial:
    dx_mm: 37.2777296996684
    dy_mm: 14.479593883493797
    yaw_deg: -2.6038107994444353
  swing_mm: 49.84689865680921
- kind: translation
  direction_deg: 27.904
  chromosome:
  - e130879bed4bf872f22eb1706647c8
  - f130a79ac3eaf976f33eb1f2645498
  dx_mm: 36.85991588339326
  dy_mm: 19.5192052664844
  yaw_deg: -1.3019078090848102
  fitness: 6.711593451737562
  from_initial:
    dx_mm: 37.11444493899589
    dy_mm: 19.330215573133522
    yaw_deg: -1.3841281288053804
  swing_mm: 27.772490663340058
- kind: translation
  direction_deg: 30.068
  chromosome:
  - 0352c0f6fc6641d4a7a39158b3842f
  dx_mm: 36.27174544144118
  dy_mm: 20.998792306280507
  yaw_deg: -3.4504300487516115
  fitness: 5.159161353393344
  from_initial:
    dx_mm: 35.92931526555664
    dy_mm: 21.057655616355483
    yaw_deg: -3.644470522163933
  swing_mm: 6.088594031689256
- kind: translation
  direction_deg: 35.368
  chromosome:
  - 2be0f927dd3f804c0bb0f650cfd464
  - 546e2ccc7c1d38cf8969905f87b927
  - 536a2c972e1ce19ec84a88db86b806
  dx_mm: 36.121081199060285
  dy_mm: 25.639609249085094
  yaw_deg: 7.130762438433637
  fitness: 24.87452145818838
  from_initial:
    dx_mm: 36.15118089720435
    dy_mm: 24.800705425728697
    yaw_deg: 6.790316129519935
  swing_mm: 37.55120632956738
- kind: translation
  direction_deg: 46.082
  chromosome:
  - a0a1409b1d6a4689cef481a5087d99
  - 4811172decdd05ab3a0852964de658
  - 1a62fbf1dedeb1c80340b719fafbfc
  dx_mm: 36.81699393252545
  dy_mm: 38.23421800138816
  yaw_deg: 3.257039289324328
  fitness: 23.153775539396577
  from_initial:
    dx_mm: 37.23946757713965
    dy_mm: 37.80104797351444
    yaw_deg: 2.8041824673104987
  swing_mm: 24.167809718649455
- kind: translation
  direction_deg: 319.137
  chromosome:
  - fe2fe30e55637a20d18b2e321082bf
  dx_mm: 39.28017390126789
  dy_mm: -33.98071293257992
  yaw_deg: -3.0173769876202075
  fitness: 3.713252379262676
  from_initial:
    dx_mm: 38.388533349079204
    dy_mm: -34.528437556667875
    yaw_deg: -3.091335812882953
  swing_mm: 8.066223286322144
- kind: translation
  direction_deg: 328.944
  chromosome:
  - 4b53430768c05980149bd12db60296
  - 6c6fd995a1cf9ac42c0482ad25f10a
  dx_mm: 39.41814516780451
  dy_mm: -23.736958931367944
  yaw_deg: 1.5902235882920264
  fitness: 24.24642352092853
  from_initial:
    dx_mm: 38.220600618098096
    dy_mm: -23.20107252564575
    yaw_deg: 1.1864045189293324
  swing_mm: 41.93885884586909
- kind: translation
  direction_deg: 336.148
  chromosome:
  - 3cb17dd5e4297558eab9f069c4b0c4
  - 3cb17d48a006754da2bde070c590c5
  - 3c543458a00863598ab9e330c593d0
  dx_mm: 39.68632282711909
  dy_mm: -17.54643019716496
  yaw_deg: -7.289793320463784
  fitness: 9.222477128736804
  from_initial:
    dx_mm: 39.7112042353764
    dy_mm: -18.57846996524626
    yaw_deg: -7.669161159644411
  swing_mm: 17.40612002871299
- kind: translation
  direction_deg: 339.483
  chromosome:
  - edf9fd5b885667cd858bb762160792
  dx_mm: 38.57205976322077
  dy_mm: -14.434821061903381
  yaw_deg: 4.500572878613351
  fitness: 11.956899584259357
  from_initial:
    dx_mm: 38.33982805689712
    dy_mm: -14.313679587133523
    yaw_deg: 4.385829237956923
  swing_mm: 11.767691278271903
- kind: translation
  direction_deg: 343.79
  chromosome:
  - b6e56dc60d9c15778bf58968abdb3f
  dx_mm: 38.36399082123151
  dy_mm: -11.15309286615004
  yaw_deg: -0.6123041587158782
  fitness: 27.338998035032805
  from_initial:
    dx_mm: 38.20475957145529
    dy_mm: -11.407173837169218
    yaw_deg: -0.4390276925730553
  swing_mm: 37.16339678544267
- kind: translation
  direction_deg: 348.139
  chromosome:
  - 48f4f28b3df55a384cbd80d387a5bc
  - 9466596f44cfb5560a1276f84b253e
  dx_mm: 39.83316292004857
  dy_mm: -8.36556481304897
  yaw_deg: -1.5960279652814
  fitness: 9.464250475478417
  from_initial:
    dx_mm: 38.39144391212112
    dy_mm: -9.124566057421461
    yaw_deg: -2.0892789564270746
  swing_mm: 13.879414985604344
- kind: translation
  direction_deg: 354.439
  chromosome:
  - de56fe6c9c853fe60cf4e1388fb702
  - bb03ed5dada170cb02a6ac410a9048
  - 488f73641307ba6ae938962a793325
  - 146378ef6ae6793e7dc156a762918c
  dx_mm: 39.776237480689375
  dy_mm: -3.8729495549393564
  yaw_deg: -0.48142702631644996
  fitness: 62.231847617425046
  from_initial:
    dx_mm: 38.00346507651937
    dy_mm: 3.612255577703009
    yaw_deg: -0.6455731604189268
  swing_mm: 68.65479892949068
- kind: translation
  direction_deg: 359.222
  chromosome:
  - 51f8066ce3ae4804e9a4635d233332
  dx_mm: 38.97928629943955
  dy_mm: -0.5290310566470755
  yaw_deg: 0.30985854593277806
  fitness: 5.492190287465897
  from_initial:
    dx_mm: 36.69374485881345
    dy_mm: -1.6545266396092668
    yaw_deg: 0.1420641999721531
  swing_mm: 9.581968609072545
- kind: translation
  direction_deg: 0.736
  chromosome:
  - ae07f9dccccd5b9ca2b7fb16931c51
  dx_mm: 39.29704764573609
  dy_mm: 0.5046256826065281
  yaw_deg: -0.25692894612570566
  fitness: 4.415679317480011
  from_initial:
    dx_mm: 36.6934522338247
    dy_mm: 1.6548490101450037
    yaw_deg: -0.14220711745892128
  swing_mm: 9.263941571906557
- kind: translation
  direction_deg: 5.987
  chromosome:
  - b70b8c785a43427f2ca5c7b374c20a
  - 6b9da6b4dac1ed89074aa9f590bb30
  dx_mm: 38.37195861164615
  dy_mm: 4.024186300001666
  yaw_deg: 4.387620475498642
  fitness: 14.344989707844528
  from_initial:
    dx_mm: 37.06065916255728
    dy_mm: 4.0825355127148875
    yaw_deg: 4.4352889981193355
  swing_mm: 14.853441089535885
- kind: translation
  direction_deg: 12.585
  chromosome:
  - b70b0d785a43427f2ca5c7b374c20a
  - 6b99a6b4dac1ed89074aa9f590bb30
  dx_mm: 39.31107986336697
  dy_mm: 8.776095858799266
  yaw_deg: 1.8955267793172825
  fitness: 10.406507587608818
  from_initial:
    dx_mm: 38.39147789039277
    dy_mm: 9.124592771190603
    yaw_deg: 2.089272661819895
  swing_mm: 14.983154145764656
- kind: translation
  direction_deg: 16.315
  chromosome:
  - 491a925424c00a7697ea887439f263
  dx_mm: 38.04232763841064
  dy_mm: 11.13533574620541
  yaw_deg: 0.616272670110516
  fitness: 27.366341001209637
  from_initial:
    dx_mm: 38.20461962827166
    dy_mm: 11.404137032767201
    yaw_deg: 0.4395148469837719
  swing_mm: 37.16325874804558
- kind: translation
  direction_deg: 24.005
  chromosome:
  - a0a1409b196a4689cef481a5087d99
  - 4811172decdd01ab3a0852964de418
  - 1a62fbf1dedea1c80340b719fafbfc
  dx_mm: 38.58885144288046
  dy_mm: 17.18508879471426
  yaw_deg: 6.456148059393957
  fitness: 24.899918574757923
  from_initial:
    dx_mm: 35.492883268503114
    dy_mm: 18.611277668535035
    yaw_deg: 6.307106473677287
  swing_mm: 28.060133061393998
- kind: translation
  direction_deg: 25.166
  chromosome:
  - c34e823b4f3b460f968aa7152a1bd6
  - c34e823a6f3a421f8f8ab25db75ff9
  - c3abcb3a6c2f461ccf9ca675a75ff7
  dx_mm: 39.036850718949935
  dy_mm: 18.341437027515013
  yaw_deg: 7.620351603951361
  fitness: 11.535349287895329
  from_initial:
    dx_mm: 39.71120422266064
    dy_mm: 18.578469944615247
    yaw_deg: 7.669161155690567
  swing_mm: 17.406120014496828
- kind: translation
  direction_deg: 31.724
  chromosome:
  - b4acbc49fd69642ed2a67febf8973f
  - 939026da0ef5fb7d52653bd36a5e30
  dx_mm: 38.967616691046814
  dy_mm: 24.08977078023843
  yaw_deg: -1.429461678714536
  fitness: 24.93769515744274
  from_initial:
    dx_mm: 38.283518760145824
    dy_mm: 23.648418706503065
    yaw_deg: -1.2428127576613064
  swing_mm: 41.72457286945603
- kind: rotation
  rotation: cw
  chromosome:
  - d4ea0a9d47e610f1dfd57926919072
  - cbe0c4fcd2a600fac1d579240fb072
  - 3087bdbbbf650a4f518820ae449ca3
  dx_mm: 2.256380227640205
  dy_mm: 1.5457689002329917
  yaw_deg: -13.066179398722932
  fitness: 30.727187358819844
  from_initial:
    dx_mm: 2.834492020223582
    dy_mm: 3.1350972259896515
    yaw_deg: -11.753809287148547
  swing_mm: 26.2177545556583
- kind: rotation
  rotation: cw
  chromosome:
  - fd1abd0f167d7c3364883e3c099268
  - 63315e38dfdc550bfd1dea4ef0daea
  dx_mm: -1.0866359874930671
  dy_mm: -1.7932977961367937
  yaw_deg: -11.134380195311515
  fitness: 38.13672542472721
  from_initial:
    dx_mm: 2.821921862614866
    dy_mm: -0.9777380438573489
    yaw_deg: -12.499461576117865
  swing_mm: 33.178596228953545
- kind: rotation
  rotation: cw
  chromosome:
  - d222d5c6b83d643ccad7b259b15c85
  dx_mm: 0.7343266579321366
  dy_mm: -0.09005239876339309
  yaw_deg: -4.012437250089495
  fitness: 4.398467220998315
  from_initial:
    dx_mm: -0.16027557387324864
    dy_mm: -0.41637475978678945
    yaw_deg: -4.249722715834908
  swing_mm: 3.6101509891499486
- kind: rotation
  rotation: cw
  chromosome:
  - 07448d7c3453f77a3c1b9a4dfe1fef
  dx_mm: 2.4021103845414347
  dy_mm: -1.4033496391249236
  yaw_deg: -2.3275240751484705
  fitness: 9.17049993909955
  from_initial:
    dx_mm: 0.6402931808234276
    dy_mm: -0.8652885551946145
    yaw_deg: -2.9242957551652395
  swing_mm: 5.699525611827453
- kind: rotation
  rotation: cw
  chromosome:
  - 0f408d7c26b50f557e783364774e2c
  dx_mm: -1.2926312304784664
  dy_mm: -0.6128779992121105
  yaw_deg: -0.07553146803518893
  fitness: 7.8567047735714866
  from_initial:
    dx_mm: -1.829430298751252
    dy_mm: -0.9525130939468648
    yaw_deg: 0.0035308204173102905
  swing_mm: 5.8680937015439385
- kind: rotation
  rotation: ccw
  chromosome:
  - 4990687c0eb50f557d7c3364774d2c
  dx_mm: 0.8004339761431639
  dy_mm: -1.4238042272353182
  yaw_deg: 0.16934921476055462
  fitness: 4.479617424951265
  from_initial:
    dx_mm: -0.08144205685073583
    dy_mm: -1.629478116214672
    yaw_deg: -0.23494447561099002
  swing_mm: 2.754690406394153
- kind: rotation
  rotation: ccw
  chromosome:
  - 96fd5256fd76b84d314fe7e2b0c444
  dx_mm: -1.0053052692604574
  dy_mm: 0.11924461119316192
  yaw_deg: 2.4149057780662524
  fitness: 4.640451856619263
  from_initial:
    dx_mm: -1.7090068550560757
    dy_mm: -0.34680809968923265
    yaw_deg: 2.234742574821022
  swing_mm: 3.5976230666217295
- kind: rotation
  rotation: ccw
  chromosome:
  - 2ddd2a4ea37a284da69bc3353947c2
  dx_mm: 0.35966033902331973
  dy_mm: 0.3393951049239291
  yaw_deg: 4.173322091992172
  fitness: 4.321936462329077
  from_initial:
    dx_mm: -0.16028821011261513
    dy_mm: 0.416376477325063
    yaw_deg: 4.249735030735897
  swing_mm: 3.629056447987495
- kind: rotation
  rotation: ccw
  chromosome:
  - d909fe7ec9f81fd5346b6e3e769735
  - 108f721db2fb86a7ab0c8f387b8f9f
  dx_mm: 2.0677839655351713
  dy_mm: 4.464632037093498
  yaw_deg: 6.555302560197021
  fitness: 31.712035657906277
  from_initial:
    dx_mm: 2.063651946903194
    dy_mm: 4.474856529871254
    yaw_deg: 6.319056144731788
  swing_mm: 25.30410227348174
- kind: rotation
  rotation: ccw
  chromosome:
  - 83db9df0ab7503f129f56e87879735
  - 108f721fb2ea86a7ab0c8f387b8f9f
  dx_mm: 2.3346648371874066
  dy_mm: -0.5486798703617731
  yaw_deg: 9.940713302622232
  fitness: 22.629182661791226
  from_initial:
    dx_mm: 3.129304899250415
    dy_mm: 1.9842501593187687
    yaw_deg: 9.372451939893478
  swing_mm: 18.585187582911615
- kind: rotation
  rotation: ccw
  chromosome:
  - 2b15f56e6f8d2a86d9ef0e2062b819
  - 341f3bf04f8d2a86dbff053e032d59
  - cf7842bb635c77df51f5b0ae44409a
  dx_mm: -3.020927081194004
  dy_mm: 1.26454579786234
  yaw_deg: 13.075042986779035
  fitness: 37.216706239210275
  from_initial:
    dx_mm: 2.8346686067992204
    dy_mm: -3.1359193119534106
    yaw_deg: 11.753974028303384
  swing_mm: 27.2563737507355
