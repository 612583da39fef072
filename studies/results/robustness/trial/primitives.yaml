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
  simulations: 4606
  seeds: 1606
  step_cells: 995
  good_step_cells: 268
  turn_cells: 11
  qd_score: 24004.698
  commit: '2193147'
  command: bsdrake map --resume --out studies/results/map --workers 2 --simulations
    4606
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
  - 784d1c0a9178fc0ed60f54897c2462
  dx_mm: -2.7386166758586485
  dy_mm: 19.368426605626176
  yaw_deg: -2.5775779637668883
  fitness: 1.9301011606058882
  from_initial:
    dx_mm: -2.7696064874019704
    dy_mm: 19.440425850412474
    yaw_deg: -2.639033996270843
  swing_mm: 3.300687603663809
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
  direction_deg: 270.0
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
  direction_deg: 151.668
  chromosome:
  - e2a20110d593f9e62a9fac08f93e2d
  - 08748f7b4665f9882c8ce5432af03f
  dx_mm: -39.13748638017597
  dy_mm: 21.101723407861737
  yaw_deg: -6.583123222177223
  fitness: 51.857579809378414
  from_initial:
    dx_mm: -38.9489727641946
    dy_mm: 21.097563749438333
    yaw_deg: -6.722686527681941
  swing_mm: 50.48127231147506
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
  direction_deg: 141.663
  chromosome:
  - 10641d95239902376310cb33290d56
  - fe2b74cc3c0e64e0c348d069927e13
  dx_mm: -38.29460112519499
  dy_mm: 30.283365474997034
  yaw_deg: 3.641551700971534
  fitness: 14.596814401404524
  from_initial:
    dx_mm: -38.940945772545945
    dy_mm: 29.713399166217812
    yaw_deg: 3.3526940193659893
  swing_mm: 26.939504848418974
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
  direction_deg: 187.597
  chromosome:
  - 7d6ba7be2b8c080199fcad3f3e3bd0
  dx_mm: -34.12545502392436
  dy_mm: -4.551416564763612
  yaw_deg: 5.4569052776179126
  fitness: 4.149166482669214
  from_initial:
    dx_mm: -34.25836645802368
    dy_mm: -4.670253077559587
    yaw_deg: 5.359286067599595
  swing_mm: 8.730972574977791
- kind: translation
  direction_deg: 180.355
  chromosome:
  - a3de7cf0aa9603e11bed6d8085d064
  dx_mm: -35.33341229320821
  dy_mm: -0.2188451969756646
  yaw_deg: 2.153346504913107
  fitness: 5.471758141679421
  from_initial:
    dx_mm: -35.107221625601234
    dy_mm: -0.04829238334420988
    yaw_deg: 2.178712344320519
  swing_mm: 7.51593938924852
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
  direction_deg: 176.005
  chromosome:
  - 2ddd04784e1f099178fd1ed70f557c
  dx_mm: -34.97208933988361
  dy_mm: 2.442473836750792
  yaw_deg: -1.9604433128453074
  fitness: 2.799541358772126
  from_initial:
    dx_mm: -34.89176043467744
    dy_mm: 2.3594264567652394
    yaw_deg: -1.9955661653526753
  swing_mm: 12.26927803165594
- kind: translation
  direction_deg: 170.464
  chromosome:
  - 7f093fdfb3f5d822c0541f06302b9b
  - 14876c298dab338efa859e86705867
  dx_mm: -34.14043905354311
  dy_mm: 5.735476127509558
  yaw_deg: 6.127674839931906
  fitness: 26.041358740656094
  from_initial:
    dx_mm: -34.717548771992355
    dy_mm: 4.333269003620062
    yaw_deg: 6.099990702052277
  swing_mm: 58.28629453255877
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
  direction_deg: 150.065
  chromosome:
  - 01e119f76e8787b1e2a3db9df57ce6
  - ebe121e788823df33160f47b755de0
  dx_mm: -35.662975482235154
  dy_mm: 20.536062924120227
  yaw_deg: 10.961881249143921
  fitness: 15.99257048247347
  from_initial:
    dx_mm: -37.42323130334386
    dy_mm: 22.253399610229614
    yaw_deg: 11.267372054145893
  swing_mm: 25.64364360023549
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
  direction_deg: 219.711
  chromosome:
  - afc79bcc9b7f01adbecc54bd77bd89
  dx_mm: -32.904490203348985
  dy_mm: -27.328965528813377
  yaw_deg: 7.128910521626097
  fitness: 31.67040081794367
  from_initial:
    dx_mm: -33.0016672093631
    dy_mm: -27.189268551646194
    yaw_deg: 6.715353862941279
  swing_mm: 34.102541724848635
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
  direction_deg: 200.292
  chromosome:
  - 7d6fa7bd2b8c080199fcad3f2c3bd0
  dx_mm: -32.771891659835674
  dy_mm: -12.117701914923362
  yaw_deg: 4.800487226081481
  fitness: 9.447694405788296
  from_initial:
    dx_mm: -33.03510128846261
    dy_mm: -12.289087868276841
    yaw_deg: 4.908525023347196
  swing_mm: 10.6185513564981
- kind: translation
  direction_deg: 199.54
  chromosome:
  - 7d6fa7bd2b8c080199fbad773c3bd0
  dx_mm: -32.063562461841414
  dy_mm: -11.379705717127468
  yaw_deg: 5.203669012073331
  fitness: 9.272894075338382
  from_initial:
    dx_mm: -31.86298004474051
    dy_mm: -12.144335591144591
    yaw_deg: 5.417448573475054
  swing_mm: 11.122264504305148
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
  direction_deg: 192.212
  chromosome:
  - 86cffef0bad403e118f6ebf585c6b0
  dx_mm: -32.143105118597816
  dy_mm: -6.9566317774571855
  yaw_deg: 5.23168945857129
  fitness: 5.495808874657656
  from_initial:
    dx_mm: -31.695783674898838
    dy_mm: -6.445485971334233
    yaw_deg: 5.016131541984985
  swing_mm: 10.490705279393415
- kind: translation
  direction_deg: 189.105
  chromosome:
  - 7d6ba7be2b8c080399fcad3f3e3bd0
  dx_mm: -32.389531088854994
  dy_mm: -5.190958208157243
  yaw_deg: 5.409544009904624
  fitness: 3.9845203630597092
  from_initial:
    dx_mm: -32.60842798648212
    dy_mm: -5.228683290779823
    yaw_deg: 5.180156613950841
  swing_mm: 9.164798277893237
- kind: translation
  direction_deg: 180.642
  chromosome:
  - 2ddd03784e1f099178fd9ed70f557c
  dx_mm: -33.09390443962535
  dy_mm: -0.370887044742395
  yaw_deg: -0.17806817855923912
  fitness: 7.437146801608898
  from_initial:
    dx_mm: -33.02869728724508
    dy_mm: -0.3574619410329228
    yaw_deg: -0.28996318569773544
  swing_mm: 10.301838970166067
- kind: translation
  direction_deg: 176.301
  chromosome:
  - ec2d69b645a58b3a05fa6fb7779ed7
  - 84dbbbf0bb7301e028f35e958875cb
  dx_mm: -33.15633442545785
  dy_mm: 2.1434504588363863
  yaw_deg: 5.780120225879792
  fitness: 17.897291013233104
  from_initial:
    dx_mm: -34.71447869307488
    dy_mm: 2.5315477054237068
    yaw_deg: 5.240639472437153
  swing_mm: 25.364101234403858
- kind: translation
  direction_deg: 173.174
  chromosome:
  - 7931017a394f09140bfc1ee70f452b
  dx_mm: -33.87994582328833
  dy_mm: 4.055791628233472
  yaw_deg: -5.331166432017825
  fitness: 8.566729574912864
  from_initial:
    dx_mm: -34.00793255340222
    dy_mm: 3.9297277249385556
    yaw_deg: -5.327018330539925
  swing_mm: 10.738724504540889
- kind: translation
  direction_deg: 167.861
  chromosome:
  - 9833baa637a9191703e8f8ed564b5c
  dx_mm: -33.838909925413475
  dy_mm: 7.278777670573939
  yaw_deg: -2.8231080157226907
  fitness: 3.712524372336741
  from_initial:
    dx_mm: -34.91383143441745
    dy_mm: 6.560793462076294
    yaw_deg: -2.708208504754015
  swing_mm: 5.401645790746452
- kind: translation
  direction_deg: 165.755
  chromosome:
  - 9833baa637a9191703e9f86d564b5c
  dx_mm: -33.91723502536013
  dy_mm: 8.611038826251956
  yaw_deg: -4.208906548171964
  fitness: 4.780118021624671
  from_initial:
    dx_mm: -34.21047637916742
    dy_mm: 8.656396497286874
    yaw_deg: -4.186695662577146
  swing_mm: 4.8963155973117445
- kind: translation
  direction_deg: 162.636
  chromosome:
  - f99c1fc1e3085bd8e379253160ba4c
  dx_mm: -33.191565261174645
  dy_mm: 10.378981079474933
  yaw_deg: 1.1018580226961454
  fitness: 8.055316454953426
  from_initial:
    dx_mm: -31.373073436538895
    dy_mm: 9.430740249046792
    yaw_deg: 0.5288768469306855
  swing_mm: 27.71380892936375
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
  direction_deg: 151.118
  chromosome:
  - a5c7b374c20ab74b0d785a43427f2d
  - 4aa9f590bb306b99a6b4dac1ed8907
  dx_mm: -32.82679438323163
  dy_mm: 18.108127823717076
  yaw_deg: 5.357642303871413
  fitness: 11.628893217771415
  from_initial:
    dx_mm: -31.65166819795387
    dy_mm: 16.921688995260705
    yaw_deg: 5.469703647048739
  swing_mm: 16.188280063189897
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
  direction_deg: 145.712
  chromosome:
  - 5038e48802b633ab42fe5241526490
  dx_mm: -33.892282355783124
  dy_mm: 23.10953295600799
  yaw_deg: -7.188839278214553
  fitness: 27.67033244836532
  from_initial:
    dx_mm: -32.692996999997824
    dy_mm: 23.133712165868225
    yaw_deg: -7.423281542899844
  swing_mm: 26.956612531753287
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
  direction_deg: 205.165
  chromosome:
  - b3c24101ab4fc5784128a3d2b4d1a3
  - b3c241cced4fc5784128a3d2b4d9a3
  - 8d9828d365c17885c173db9bf0bb72
  dx_mm: -30.22997314519095
  dy_mm: -14.202664764828668
  yaw_deg: 14.400835728357603
  fitness: 30.898638819314854
  from_initial:
    dx_mm: -30.031965177056982
    dy_mm: -14.294528824978409
    yaw_deg: 14.594520351867114
  swing_mm: 33.56324604611325
- kind: translation
  direction_deg: 202.386
  chromosome:
  - 7d6fa5bd2b9c080199f9ad3f2c3bd0
  dx_mm: -30.877246045628326
  dy_mm: -12.717626533958493
  yaw_deg: 4.857477981451823
  fitness: 7.436191517620502
  from_initial:
    dx_mm: -31.14711818293873
    dy_mm: -12.711352481882487
    yaw_deg: 4.997267482874822
  swing_mm: 12.724818212861294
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
  direction_deg: 186.315
  chromosome:
  - 83cb9df0ab8401e018f66e8787c1e3
  dx_mm: -30.47243552274685
  dy_mm: -3.3722352998024516
  yaw_deg: 5.247621565203122
  fitness: 7.226994175071388
  from_initial:
    dx_mm: -29.615393363456164
    dy_mm: -3.769965957110138
    yaw_deg: 5.060367964363987
  swing_mm: 5.711676804545442
- kind: translation
  direction_deg: 179.042
  chromosome:
  - a29278d204c6014ac877fc6641d2b3
  dx_mm: -30.275449085643864
  dy_mm: 0.5064014190573224
  yaw_deg: -0.13532192194947126
  fitness: 5.883643088040141
  from_initial:
    dx_mm: -29.62384821259758
    dy_mm: 0.20649979754034353
    yaw_deg: -0.21240824991879306
  swing_mm: 9.228148093723535
- kind: translation
  direction_deg: 169.658
  chromosome:
  - 742444876a3f0da44bfe1fd71f447d
  dx_mm: -31.79690629942585
  dy_mm: 5.802388679660183
  yaw_deg: -5.975464840553565
  fitness: 11.28087230705284
  from_initial:
    dx_mm: -31.679536160088354
    dy_mm: 6.040112143930558
    yaw_deg: -6.228682937508296
  swing_mm: 24.95958926575117
- kind: translation
  direction_deg: 167.726
  chromosome:
  - 7930017a394f09140afc1ee70f452b
  dx_mm: -31.78977217134659
  dy_mm: 6.916238567244835
  yaw_deg: -4.9342449247606215
  fitness: 5.952962145134381
  from_initial:
    dx_mm: -31.624659396054675
    dy_mm: 6.44406272774122
    yaw_deg: -5.036860199543386
  swing_mm: 10.706137493981373
- kind: translation
  direction_deg: 161.82
  chromosome:
  - fd1dc2d1e1085be7ad79253542ca5b
  dx_mm: -30.153053861503267
  dy_mm: 9.902277592322523
  yaw_deg: 0.00991447342682883
  fitness: 8.64287448973618
  from_initial:
    dx_mm: -29.5290850607978
    dy_mm: 9.640265527175869
    yaw_deg: 0.07843401852709446
  swing_mm: 34.93930650863366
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
  direction_deg: 144.747
  chromosome:
  - a7389230099d1f0c2bdce38f642a91
  dx_mm: -31.670680750240948
  dy_mm: 22.385454006321645
  yaw_deg: -1.9349052971003742
  fitness: 9.412147320564227
  from_initial:
    dx_mm: -32.03912381378113
    dy_mm: 22.373245734827105
    yaw_deg: -1.955128378708207
  swing_mm: 23.307370576512294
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
  direction_deg: 216.658
  chromosome:
  - 091c67fa698fc727fb1f8c3a735642
  dx_mm: -28.931190366049485
  dy_mm: -21.53196930194747
  yaw_deg: -1.2835074067795091
  fitness: 6.07812822031786
  from_initial:
    dx_mm: -30.064180414472542
    dy_mm: -21.260964575294985
    yaw_deg: -1.334227262550576
  swing_mm: 49.42212287938086
- kind: translation
  direction_deg: 212.026
  chromosome:
  - 58c76d8bd56c231c70e1f3d4cef662
  dx_mm: -29.059393338487855
  dy_mm: -18.17648853284537
  yaw_deg: 3.2910482218705694
  fitness: 11.202198834646895
  from_initial:
    dx_mm: -29.397908021213713
    dy_mm: -18.24242225235993
    yaw_deg: 2.9833462580839454
  swing_mm: 25.98057560158704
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
  direction_deg: 198.947
  chromosome:
  - 7d6fa7bd2b8c080199fcad673c33d1
  dx_mm: -29.80498117555824
  dy_mm: -10.231575228688515
  yaw_deg: 3.437515311987222
  fitness: 8.65611049668769
  from_initial:
    dx_mm: -29.92872638076928
    dy_mm: -10.010433917617984
    yaw_deg: 3.449656021512503
  swing_mm: 26.261312921106875
- kind: translation
  direction_deg: 197.975
  chromosome:
  - 7d6fa7be2b8c080199fcad3f2c3bd0
  dx_mm: -28.47284250323215
  dy_mm: -9.237433249864093
  yaw_deg: 6.546871581652344
  fitness: 4.5771326996656505
  from_initial:
    dx_mm: -28.746856958289115
    dy_mm: -9.2414177198976
    yaw_deg: 6.449099158803091
  swing_mm: 11.453865330288783
- kind: translation
  direction_deg: 195.75
  chromosome:
  - 83ddbbf0bb7201e028f36ac37885c1
  dx_mm: -28.32295137581592
  dy_mm: -7.988035631171323
  yaw_deg: 7.834184451585914
  fitness: 7.077533008575852
  from_initial:
    dx_mm: -27.592102278333595
    dy_mm: -8.871411444363453
    yaw_deg: 8.124717449718231
  swing_mm: 6.817542663970277
- kind: translation
  direction_deg: 191.804
  chromosome:
  - 84dbbbf0bb7301e028f35e958875c3
  dx_mm: -28.283679232120747
  dy_mm: -5.910666477101495
  yaw_deg: 6.857236789972838
  fitness: 6.685644752867022
  from_initial:
    dx_mm: -27.888017429963732
    dy_mm: -6.808637798168688
    yaw_deg: 6.972785136481445
  swing_mm: 5.757655402540499
- kind: translation
  direction_deg: 180.664
  chromosome:
  - 85db9df0ab8603f129f56e8777b1e2
  dx_mm: -28.61489801396398
  dy_mm: -0.3315745434414926
  yaw_deg: 4.482069863753605
  fitness: 4.992740155177798
  from_initial:
    dx_mm: -28.863806169554998
    dy_mm: -1.324455845119085
    yaw_deg: 4.5014295645683156
  swing_mm: 7.2454879601801325
- kind: translation
  direction_deg: 179.773
  chromosome:
  - a29278d204c6014ac877fc5641d2b3
  dx_mm: -29.565867316146097
  dy_mm: 0.1169201872800683
  yaw_deg: -0.27200449415571437
  fitness: 5.387413026741202
  from_initial:
    dx_mm: -29.463474656710538
    dy_mm: 0.42593256902809973
    yaw_deg: -0.42582432657173463
  swing_mm: 10.222924333793232
- kind: translation
  direction_deg: 176.026
  chromosome:
  - 7c3366884e3c099268fe0eb50f567d
  dx_mm: -28.988997518093193
  dy_mm: 2.0139164638236293
  yaw_deg: -3.9144973771129052
  fitness: 5.347034545876128
  from_initial:
    dx_mm: -28.795330052627943
    dy_mm: 1.906757152469814
    yaw_deg: -3.8966945309956342
  swing_mm: 5.393698068858838
- kind: translation
  direction_deg: 168.905
  chromosome:
  - 7b2444778a2c0ca16afe1fd70f448e
  dx_mm: -29.951287268379126
  dy_mm: 5.873690085169867
  yaw_deg: -6.300236309763174
  fitness: 6.627036389215265
  from_initial:
    dx_mm: -29.705552245254772
    dy_mm: 6.276603168414502
    yaw_deg: -6.5481170392581625
  swing_mm: 5.967328781434686
- kind: translation
  direction_deg: 167.846
  chromosome:
  - 7b2444778a3c0ca16afe1fd70f448c
  dx_mm: -28.690517696665413
  dy_mm: 6.178824960437395
  yaw_deg: -6.5212492406562514
  fitness: 6.606566560579666
  from_initial:
    dx_mm: -27.88791123241833
    dy_mm: 6.808414164743063
    yaw_deg: -6.972731384154134
  swing_mm: 5.946250976957819
- kind: translation
  direction_deg: 163.837
  chromosome:
  - 7b246377794c0a9c0efe1ee70f447e
  dx_mm: -28.230163141341016
  dy_mm: 8.182057218736594
  yaw_deg: -5.780019272120095
  fitness: 3.5814743339052484
  from_initial:
    dx_mm: -27.62907657213465
    dy_mm: 8.665621371129319
    yaw_deg: -6.117376799489835
  swing_mm: 3.1282456155147127
- kind: translation
  direction_deg: 161.253
  chromosome:
  - 8930017a394f09140afc1ee70f452b
  dx_mm: -29.98632427332439
  dy_mm: 10.177047720844019
  yaw_deg: -4.668603636074165
  fitness: 8.763836639423033
  from_initial:
    dx_mm: -30.662899866004228
    dy_mm: 10.62997682955193
    yaw_deg: -4.514622264311851
  swing_mm: 10.121848974818139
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
  direction_deg: 144.041
  chromosome:
  - f6e3988ca9bde073c538d80405a670
  dx_mm: -29.74903433290806
  dy_mm: 21.581559399986848
  yaw_deg: 1.5139597416064023
  fitness: 5.444439186581848
  from_initial:
    dx_mm: -29.842202533461997
    dy_mm: 21.301213675200675
    yaw_deg: 1.4914908361662682
  swing_mm: 49.293685603219956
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
  direction_deg: 215.752
  chromosome:
  - 00b940f2cd4feaea9636a01573a9ec
  - 70adaef43bf0cb5459b511d13862e8
  dx_mm: -27.27823707874942
  dy_mm: -19.63903300342043
  yaw_deg: 2.2867141787995817
  fitness: 14.12745304505853
  from_initial:
    dx_mm: -26.975757994625756
    dy_mm: -19.82390861988025
    yaw_deg: 2.012922357010443
  swing_mm: 51.482791208007484
- kind: translation
  direction_deg: 211.983
  chromosome:
  - 059670e6e39c8cadbde073c528d98a
  dx_mm: -26.507401976452083
  dy_mm: -16.553001099651553
  yaw_deg: 2.9903141373613913
  fitness: 9.150517405501793
  from_initial:
    dx_mm: -26.879258293482742
    dy_mm: -16.556158592910354
    yaw_deg: 2.9322943209955485
  swing_mm: 48.39310577026589
- kind: translation
  direction_deg: 201.522
  chromosome:
  - 83dcadf0bb7601e018d475b28885c2
  dx_mm: -27.099476085337947
  dy_mm: -10.686593775177741
  yaw_deg: 6.588011165894323
  fitness: 5.577323703226667
  from_initial:
    dx_mm: -30.187131474011686
    dy_mm: -11.432641415491831
    yaw_deg: 7.011683858416888
  swing_mm: 3.3771400702830294
- kind: translation
  direction_deg: 198.667
  chromosome:
  - 84db9cf0bb8101e118f563f18885b3
  dx_mm: -26.315011937690095
  dy_mm: -8.890202898977382
  yaw_deg: 6.321867367708858
  fitness: 4.559041396287988
  from_initial:
    dx_mm: -26.55633614432615
    dy_mm: -9.21125362731301
    yaw_deg: 6.17062678286972
  swing_mm: 3.586690192142697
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
  direction_deg: 191.525
  chromosome:
  - 83cbddf0ab8401e118f66e8787b1e3
  dx_mm: -26.637352209480778
  dy_mm: -5.431572911955341
  yaw_deg: 6.014053842681706
  fitness: 5.506059423467265
  from_initial:
    dx_mm: -27.064788579803693
    dy_mm: -5.723324342495081
    yaw_deg: 5.7780509230092605
  swing_mm: 4.898391988252156
- kind: translation
  direction_deg: 187.03
  chromosome:
  - 83cb9df0ab8401e119f66e8787b4e1
  dx_mm: -27.02589901408212
  dy_mm: -3.332703021917097
  yaw_deg: 4.990290539342558
  fitness: 5.582311296874228
  from_initial:
    dx_mm: -26.57974824384864
    dy_mm: -3.402837345440834
    yaw_deg: 4.935567366798387
  swing_mm: 5.777746756359212
- kind: translation
  direction_deg: 183.997
  chromosome:
  - 83cc9bf0a98202f14af66d9777b1c3
  dx_mm: -26.582254855164003
  dy_mm: -1.857299314365752
  yaw_deg: 3.7891433409091517
  fitness: 3.3625524639869755
  from_initial:
    dx_mm: -26.48452388933276
    dy_mm: -1.6774137886783194
    yaw_deg: 3.4647299663926456
  swing_mm: 5.666231581275759
- kind: translation
  direction_deg: 176.28
  chromosome:
  - 7c3364884e3c099268fd0eb50f567d
  dx_mm: -26.731002069842503
  dy_mm: 1.7378797366690695
  yaw_deg: -3.4527920106155996
  fitness: 3.5771293279776586
  from_initial:
    dx_mm: -26.48452809149312
    dy_mm: 1.677412040144132
    yaw_deg: -3.4647267906706527
  swing_mm: 5.603844160342415
- kind: translation
  direction_deg: 169.119
  chromosome:
  - 7c3462784e1d0b9078fd1ed60f557b
  dx_mm: -26.570717305403516
  dy_mm: 5.107421621971254
  yaw_deg: -4.074785228989777
  fitness: 2.297814082224913
  from_initial:
    dx_mm: -26.420786017590256
    dy_mm: 5.3036503701356486
    yaw_deg: -4.343116432003069
  swing_mm: 2.0552620719860712
- kind: translation
  direction_deg: 165.823
  chromosome:
  - 7c3462784e1d099178fe1ee60f547b
  dx_mm: -26.432491719133317
  dy_mm: 6.677151484096212
  yaw_deg: -5.156553401634593
  fitness: 3.066539183910911
  from_initial:
    dx_mm: -26.209689782700604
    dy_mm: 6.648026649527237
    yaw_deg: -5.213238594624095
  swing_mm: 2.8248800499982485
- kind: translation
  direction_deg: 161.953
  chromosome:
  - 7b2463777a4c0a9c0efe1ee70f447e
  dx_mm: -26.74870163896865
  dy_mm: 8.715532447055452
  yaw_deg: -5.906666936597631
  fitness: 3.8743526892441027
  from_initial:
    dx_mm: -26.556336164932453
    dy_mm: 9.211253529794474
    yaw_deg: -6.170626773891883
  swing_mm: 3.3385636223047572
- kind: translation
  direction_deg: 157.679
  chromosome:
  - 7b246377694c0a9c0eee3ee70f447e
  dx_mm: -26.148321573575764
  dy_mm: 10.735523750184651
  yaw_deg: -6.368844854122567
  fitness: 3.2477139606658825
  from_initial:
    dx_mm: -25.509858828593238
    dy_mm: 11.050822167815662
    yaw_deg: -6.5625901122836
  swing_mm: 2.8680291894382597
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
  direction_deg: 136.227
  chromosome:
  - 497ef9c84f4b2242ea3e82ab148573
  - 5c9c4c3cdeda384eea9083ab40e63e
  - 4ac93e72667ed95a2f523dd9bbb9fc
  dx_mm: -26.968311039597832
  dy_mm: 25.836868635373598
  yaw_deg: 0.6198757647327645
  fitness: 29.056494161973866
  from_initial:
    dx_mm: -30.895364439197444
    dy_mm: 26.911362658847533
    yaw_deg: 0.50833002386051
  swing_mm: 18.173074563339828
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
  direction_deg: 223.835
  chromosome:
  - 05b843f7c863d529d8632bad2762d3
  dx_mm: -25.695586390687176
  dy_mm: -24.671070037810168
  yaw_deg: 0.5328851490617657
  fitness: 28.983716690789347
  from_initial:
    dx_mm: -26.43915612140432
    dy_mm: -25.44766754218796
    yaw_deg: 0.38215757544533197
  swing_mm: 80.40864392837594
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
  direction_deg: 221.07
  chromosome:
  - 44190ecf59bd4795e4c0328176921f
  - 389a84f2a52bd0c3e457ddde6eefb8
  dx_mm: -24.746652318379965
  dy_mm: -21.564972076969035
  yaw_deg: -2.2203892183139624
  fitness: 15.418090483766719
  from_initial:
    dx_mm: -19.44949657384095
    dy_mm: -18.79598726678199
    yaw_deg: -4.851383575847562
  swing_mm: 49.82056079368683
- kind: translation
  direction_deg: 216.87
  chromosome:
  - 0b3d40ec6b5dcb03946c1e1d22ffe2
  dx_mm: -24.738628792772047
  dy_mm: -18.55371466781872
  yaw_deg: 0.14539066907735226
  fitness: 14.06944010440118
  from_initial:
    dx_mm: -25.326348561221483
    dy_mm: -18.11237396549665
    yaw_deg: -0.044184565264513254
  swing_mm: 40.35991725799178
- kind: translation
  direction_deg: 215.0
  chromosome:
  - 946140e52062795594d24510fff085
  dx_mm: -24.752690983030586
  dy_mm: -17.331713237768454
  yaw_deg: -5.921052022101144
  fitness: 5.488699549216214
  from_initial:
    dx_mm: -24.11032610548904
    dy_mm: -16.935019504845503
    yaw_deg: -5.93628751670082
  swing_mm: 4.630125804897847
- kind: translation
  direction_deg: 210.247
  chromosome:
  - 7d6fa7bd2b8c0801a4e975de6a8292
  dx_mm: -24.697615828979053
  dy_mm: -14.401529614135809
  yaw_deg: 5.164717644371759
  fitness: 6.687461476275693
  from_initial:
    dx_mm: -24.980966350533308
    dy_mm: -15.324556162149598
    yaw_deg: 4.988975258788422
  swing_mm: 10.98885037429793
- kind: translation
  direction_deg: 209.722
  chromosome:
  - 77dbacf0abf201e018d361b28885c1
  dx_mm: -24.49366675000762
  dy_mm: -13.983350898871443
  yaw_deg: 6.0659248928397735
  fitness: 13.154139275031275
  from_initial:
    dx_mm: -24.69541347799087
    dy_mm: -13.97105855232242
    yaw_deg: 5.844293669657735
  swing_mm: 12.35426859205245
- kind: translation
  direction_deg: 205.011
  chromosome:
  - 73dbacf0ab7201e018d465b28885c3
  dx_mm: -24.91605129612338
  dy_mm: -11.624395654041201
  yaw_deg: 6.184697393575818
  fitness: 4.134915527017545
  from_initial:
    dx_mm: -21.466918058804694
    dy_mm: -11.34040094485401
    yaw_deg: 5.640508802748272
  swing_mm: 3.5860779991080345
- kind: translation
  direction_deg: 198.833
  chromosome:
  - 84db9cf0bb8101e118e563f18885b1
  dx_mm: -25.168998889237088
  dy_mm: -8.584642760175043
  yaw_deg: 6.074602153578319
  fitness: 4.899684090629751
  from_initial:
    dx_mm: -25.512882158876153
    dy_mm: -9.133497413423713
    yaw_deg: 5.926929657388157
  swing_mm: 3.9032368809743554
- kind: translation
  direction_deg: 194.813
  chromosome:
  - 83cb9df0ab8401e118f66e8787b1e3
  dx_mm: -25.63856473288798
  dy_mm: -6.78032064644822
  yaw_deg: 5.596159124557161
  fitness: 3.155211871738959
  from_initial:
    dx_mm: -25.583417081111296
    dy_mm: -7.03253886359547
    yaw_deg: 5.336305859305175
  swing_mm: 2.870069211480572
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
  direction_deg: 186.569
  chromosome:
  - 83da9df0ab8403e14af66d9777b1c3
  dx_mm: -24.77986393947175
  dy_mm: -2.853362871601199
  yaw_deg: 4.267897738112314
  fitness: 2.6138006070024806
  from_initial:
    dx_mm: -24.833835999477454
    dy_mm: -3.07686793162408
    yaw_deg: 3.965311131955308
  swing_mm: 5.2318448759752885
- kind: translation
  direction_deg: 184.328
  chromosome:
  - 85db9df1ab8603f129f56e8777b1e3
  dx_mm: -24.358399046241754
  dy_mm: -1.843630886198906
  yaw_deg: 5.104060156007845
  fitness: 4.263917295110489
  from_initial:
    dx_mm: -23.591622577204554
    dy_mm: -2.4401494559608836
    yaw_deg: 5.11016051316525
  swing_mm: 7.336310109442539
- kind: translation
  direction_deg: 176.904
  chromosome:
  - a29278d204c6114ac877fc6241d2b1
  dx_mm: -24.278340992342162
  dy_mm: 1.313261152964826
  yaw_deg: -0.5956036577347626
  fitness: 5.515629333203534
  from_initial:
    dx_mm: -25.542748684776644
    dy_mm: 2.1565519938330966
    yaw_deg: -0.8533263039802308
  swing_mm: 10.985365793290736
- kind: translation
  direction_deg: 173.607
  chromosome:
  - 6b246377794c0a1c0efe1ee70f547e
  dx_mm: -25.30646864744493
  dy_mm: 2.8356103321522017
  yaw_deg: -5.754627847777407
  fitness: 5.92858577710421
  from_initial:
    dx_mm: -24.982971205393635
    dy_mm: 3.1905174344746565
    yaw_deg: -6.0041913703928005
  swing_mm: 5.740096146238293
- kind: translation
  direction_deg: 170.081
  chromosome:
  - 7c3484784e1d099178fd1ed70f557c
  dx_mm: -24.780230794927515
  dy_mm: 4.333207320836091
  yaw_deg: -3.3130719656922967
  fitness: 3.1685175828410346
  from_initial:
    dx_mm: -24.562209649052882
    dy_mm: 4.34229250582981
    yaw_deg: -3.394243693511355
  swing_mm: 2.578993017926147
- kind: translation
  direction_deg: 165.714
  chromosome:
  - 7c3462784e3d099178fe1ee50f547b
  dx_mm: -25.405412646194456
  dy_mm: 6.469180643530373
  yaw_deg: -5.508124453967039
  fitness: 3.41858876229307
  from_initial:
    dx_mm: -25.155359774987648
    dy_mm: 6.313906886247253
    yaw_deg: -5.509764328882345
  swing_mm: 3.144887068894307
- kind: translation
  direction_deg: 160.115
  chromosome:
  - 7b2467777a5c0a9c2efe1ef70f447e
  dx_mm: -24.428352200623806
  dy_mm: 8.835491131286851
  yaw_deg: -6.013735380818801
  fitness: 3.7723113915752746
  from_initial:
    dx_mm: -24.419306628224675
    dy_mm: 9.243630625983192
    yaw_deg: -6.316661036605976
  swing_mm: 3.3919419900152894
- kind: translation
  direction_deg: 157.277
  chromosome:
  - 7c2353777a3d2b9a4dfe0fe70f448d
  dx_mm: -24.12876925718392
  dy_mm: 10.104572909773543
  yaw_deg: -5.721447565245732
  fitness: 3.038521558067944
  from_initial:
    dx_mm: -24.082683053615163
    dy_mm: 10.409947051188382
    yaw_deg: -6.01690294683633
  swing_mm: 2.4514608256777626
- kind: translation
  direction_deg: 153.346
  chromosome:
  - 058d2470391a0fd5569aab3be9f86d
  dx_mm: -25.250206415324442
  dy_mm: 12.67436695945803
  yaw_deg: -1.4042886807109007
  fitness: 19.071938556835235
  from_initial:
    dx_mm: -26.541995884810277
    dy_mm: 9.171143175397313
    yaw_deg: -2.9979772781995098
  swing_mm: 32.82001314804153
- kind: translation
  direction_deg: 149.009
  chromosome:
  - 698334b55cd748be61ffc32f449fad
  dx_mm: -24.33010309705293
  dy_mm: 14.613657552940179
  yaw_deg: -7.324161116597855
  fitness: 9.193633284128461
  from_initial:
    dx_mm: -24.51103563894649
    dy_mm: 14.257172090979816
    yaw_deg: -7.413292722357029
  swing_mm: 9.339677003349975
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
  direction_deg: 139.611
  chromosome:
  - 0476984b450a9644426f558e354421
  dx_mm: -25.448342736003646
  dy_mm: 21.650049406842058
  yaw_deg: -3.3345666251128234
  fitness: 41.374310823609996
  from_initial:
    dx_mm: -24.407317133874606
    dy_mm: 20.808452231707797
    yaw_deg: -3.1053703316213586
  swing_mm: 40.341561373262344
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
  direction_deg: 215.708
  chromosome:
  - 946140e52062795594e24510ff708d
  dx_mm: -23.434363820182117
  dy_mm: -16.844163683469954
  yaw_deg: -6.743867148605535
  fitness: 6.560248288111047
  from_initial:
    dx_mm: -23.27777056963062
    dy_mm: -16.706442246361753
    yaw_deg: -6.753638953989244
  swing_mm: 5.876031039168633
- kind: translation
  direction_deg: 214.469
  chromosome:
  - 63dbbbf0bb8201e028f25bbc7885c2
  dx_mm: -22.096582786439775
  dy_mm: -15.16886738192202
  yaw_deg: 6.257016202997853
  fitness: 5.660316213329143
  from_initial:
    dx_mm: -22.342775799451374
    dy_mm: -15.78559093220222
    yaw_deg: 6.088406809956486
  swing_mm: 6.3648732712420895
- kind: translation
  direction_deg: 211.573
  chromosome:
  - 63dbbbf0bb8201e028f25bb47885c2
  dx_mm: -22.532144733402383
  dy_mm: -13.847083632495655
  yaw_deg: 5.6182448669075455
  fitness: 6.181837598195969
  from_initial:
    dx_mm: -22.581837630310243
    dy_mm: -14.237970462991246
    yaw_deg: 5.45532186466507
  swing_mm: 6.685107084506325
- kind: translation
  direction_deg: 205.644
  chromosome:
  - 5d6e98be1b5c6403a9fc9e5e2c79bb
  dx_mm: -22.32285643081645
  dy_mm: -10.716509693985811
  yaw_deg: 0.9584866584083055
  fitness: 4.313398850157229
  from_initial:
    dx_mm: -22.54817063188371
    dy_mm: -11.149419825975846
    yaw_deg: 0.9318262042479715
  swing_mm: 6.966755387079212
- kind: translation
  direction_deg: 200.208
  chromosome:
  - 74db9cf0bb8101e108f563f18875b3
  dx_mm: -22.631700842400974
  dy_mm: -8.330390922148364
  yaw_deg: 5.390019094852711
  fitness: 5.520459212994761
  from_initial:
    dx_mm: -22.34283459233474
    dy_mm: -8.573372892155833
    yaw_deg: 5.199793650473493
  swing_mm: 5.70027954903631
- kind: translation
  direction_deg: 196.121
  chromosome:
  - 83cb9df0ab8401e118f66e8787b163
  dx_mm: -22.82865075386198
  dy_mm: -6.598167620902103
  yaw_deg: 6.840382901324842
  fitness: 4.486593360892639
  from_initial:
    dx_mm: -22.78800383732474
    dy_mm: -6.694397866202796
    yaw_deg: 6.609784045802621
  swing_mm: 4.161005539603785
- kind: translation
  direction_deg: 192.89
  chromosome:
  - 6a928202a2d8a0a77127bea6e985db
  dx_mm: -23.020868518073513
  dy_mm: -5.2681448122258345
  yaw_deg: -1.0899277131160734
  fitness: 8.080027970114353
  from_initial:
    dx_mm: -22.53418639984451
    dy_mm: -6.233925969417688
    yaw_deg: -1.6839042776235764
  swing_mm: 14.88145245268619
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
  direction_deg: 182.887
  chromosome:
  - 7a928112a3baa4a77027be98ea85dc
  dx_mm: -23.247621069481575
  dy_mm: -1.1722310291116538
  yaw_deg: -1.715038540741409
  fitness: 10.207387406280581
  from_initial:
    dx_mm: -23.28113974753763
    dy_mm: 0.08408319219248604
    yaw_deg: -1.5599311775552376
  swing_mm: 9.78807405317107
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
  direction_deg: 169.634
  chromosome:
  - a3de7cf0aa9404e11aed2d8085d064
  dx_mm: -22.481055217304487
  dy_mm: 4.112393755129281
  yaw_deg: 2.8734230939331225
  fitness: 5.851560672837659
  from_initial:
    dx_mm: -22.528513328371528
    dy_mm: 3.5836389933567805
    yaw_deg: 2.962487030464038
  swing_mm: 8.70589700329381
- kind: translation
  direction_deg: 161.537
  chromosome:
  - 8b2563778a4c0a9c0eff1ef70f447e
  dx_mm: -23.434830962504744
  dy_mm: 7.8244212187844004
  yaw_deg: -4.829213503268104
  fitness: 5.907158695249149
  from_initial:
    dx_mm: -22.96696301643371
    dy_mm: 8.05598664163201
    yaw_deg: -5.033483152127882
  swing_mm: 6.530902150849786
- kind: translation
  direction_deg: 156.14
  chromosome:
  - 7a0562884f0d4a9179fc0ed60f5479
  dx_mm: -22.185945316033248
  dy_mm: 9.812847494942153
  yaw_deg: -6.328371683639629
  fitness: 4.1858826819952215
  from_initial:
    dx_mm: -22.32429203106706
    dy_mm: 10.061903043653118
    yaw_deg: -6.471062237560599
  swing_mm: 6.91900348531008
- kind: translation
  direction_deg: 155.981
  chromosome:
  - a28157d386460361a19bfc5641e4e3
  dx_mm: -23.893965109213987
  dy_mm: 10.647542605967768
  yaw_deg: -0.04805115296630652
  fitness: 4.115598865576635
  from_initial:
    dx_mm: -23.82129583015668
    dy_mm: 9.817910094422087
    yaw_deg: -0.5363995584167334
  swing_mm: 10.266827309164604
- kind: translation
  direction_deg: 144.909
  chromosome:
  - e7f7467c1a1083dc40467afe31e1da
  dx_mm: -22.12691193062502
  dy_mm: 15.545699120543329
  yaw_deg: 1.1527557293741346
  fitness: 3.7972752541322095
  from_initial:
    dx_mm: -21.90434692358754
    dy_mm: 15.251645416636924
    yaw_deg: 0.8499085823633438
  swing_mm: 32.922986831383355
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
  direction_deg: 140.67
  chromosome:
  - ea698fd726f11f8c3a735642091c67
  dx_mm: -22.190785570334015
  dy_mm: 18.182186783234123
  yaw_deg: -1.1973748483408464
  fitness: 5.9143565345256555
  from_initial:
    dx_mm: -21.86433470284993
    dy_mm: 18.189471130550114
    yaw_deg: -1.2981569891336275
  swing_mm: 52.4071891399231
- kind: translation
  direction_deg: 139.248
  chromosome:
  - a29178d204c6814ac87ffc6641d2b3
  dx_mm: -23.323767951227715
  dy_mm: 20.098543064134283
  yaw_deg: -5.183555099770324
  fitness: 10.228119266011257
  from_initial:
    dx_mm: -21.52655915915435
    dy_mm: 20.6702217174368
    yaw_deg: -4.832478030011638
  swing_mm: 7.9141603956490485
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
  direction_deg: 131.89
  chromosome:
  - 0e647e0ad4508b4f4a7ab28555d312
  - a739933009dd5f0c2bdce38f642a93
  dx_mm: -23.77895774591694
  dy_mm: 26.51121229428967
  yaw_deg: -0.11959849695241254
  fitness: 33.43536012322604
  from_initial:
    dx_mm: -25.080482879239465
    dy_mm: 26.559356356439373
    yaw_deg: -0.10062084638346892
  swing_mm: 31.8506462296498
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
  direction_deg: 228.649
  chromosome:
  - c4ff8f5e052bb37834f4630e3f61de
  - c47f8f5e052b9c23bbe9153329f85c
  - 7643169aa99d9c23ffeb35312cf86d
  dx_mm: -20.859767883724572
  dy_mm: -23.7017379528168
  yaw_deg: 2.0294759472182906
  fitness: 16.284200707083155
  from_initial:
    dx_mm: -19.308829763329623
    dy_mm: -20.75872479040702
    yaw_deg: 2.6948675543587366
  swing_mm: 12.434634837907524
- kind: translation
  direction_deg: 220.757
  chromosome:
  - 68be3f3a62374599fa56e15cd368ad
  - 0d1509dac7ee8f87065d2202c249be
  dx_mm: -21.743619746457995
  dy_mm: -18.740136343924163
  yaw_deg: 1.8856813567662427
  fitness: 11.105006568969724
  from_initial:
    dx_mm: -22.056513592457996
    dy_mm: -18.573111853504855
    yaw_deg: 1.641328814713412
  swing_mm: 48.56513552831911
- kind: translation
  direction_deg: 219.165
  chromosome:
  - 191c63fa698fd72675d8425b5b587e
  dx_mm: -20.56884490346556
  dy_mm: -16.75449589261169
  yaw_deg: 1.6559164201907626
  fitness: 7.387965975105063
  from_initial:
    dx_mm: -21.813298218764263
    dy_mm: -17.27934946189351
    yaw_deg: 1.304491420277297
  swing_mm: 33.972262214181775
- kind: translation
  direction_deg: 214.343
  chromosome:
  - 1808b9ce1e25b985017c23bf83e5ed
  dx_mm: -21.52923072886218
  dy_mm: -14.710136015307764
  yaw_deg: -0.7469265268953877
  fitness: 3.4578317751977243
  from_initial:
    dx_mm: -21.737405645904865
    dy_mm: -14.716133635135822
    yaw_deg: -0.7876050359961049
  swing_mm: 32.93733699671019
- kind: translation
  direction_deg: 211.293
  chromosome:
  - 72dbacf0ab7201e018d365b38a85c1
  dx_mm: -20.388876580163785
  dy_mm: -12.393241664291988
  yaw_deg: 5.882359067988059
  fitness: 5.75652845730221
  from_initial:
    dx_mm: -20.329274455966
    dy_mm: -12.33621048158511
    yaw_deg: 5.7834757030435515
  swing_mm: 4.452562255095972
- kind: translation
  direction_deg: 209.165
  chromosome:
  - 73dbacf0ab7201e018d365b28885c1
  dx_mm: -20.823072167430283
  dy_mm: -11.620905687864052
  yaw_deg: 5.6730096543332
  fitness: 3.700280689250981
  from_initial:
    dx_mm: -20.28860147938332
    dy_mm: -11.445589919033027
    yaw_deg: 5.689116064404756
  swing_mm: 2.815059870532046
- kind: translation
  direction_deg: 202.644
  chromosome:
  - 6d6f98be2b5c650397fc9d4c2c89c9
  dx_mm: -20.01567442525723
  dy_mm: -8.349615920415914
  yaw_deg: 0.8190102426903535
  fitness: 3.401517077319468
  from_initial:
    dx_mm: -19.691695946260303
    dy_mm: -7.947328074342945
    yaw_deg: 0.7020034686663091
  swing_mm: 7.699068587080973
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
  direction_deg: 191.55
  chromosome:
  - 83da9df0ab8403e129f66f8588b1e2
  dx_mm: -21.302971379688667
  dy_mm: -4.353576016617993
  yaw_deg: 3.4387621389117173
  fitness: 2.6781235048890037
  from_initial:
    dx_mm: -21.037754175759122
    dy_mm: -4.659629262773173
    yaw_deg: 3.307654726504516
  swing_mm: 2.9773991551591554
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
  direction_deg: 184.629
  chromosome:
  - 83db8cf0aa9503e149f66e8787b1e6
  dx_mm: -21.799803328302442
  dy_mm: -1.7652236652554723
  yaw_deg: 3.117226216924086
  fitness: 3.073865121552473
  from_initial:
    dx_mm: -21.79880591439241
    dy_mm: -1.7348845977595537
    yaw_deg: 2.893238182533672
  swing_mm: 2.8913886611563884
- kind: translation
  direction_deg: 176.074
  chromosome:
  - 66cc45a9b4a3160792e6e8b26ac9be
  dx_mm: -20.074813147368065
  dy_mm: 1.3777273081759813
  yaw_deg: 4.711921983157169
  fitness: 12.09892740980554
  from_initial:
    dx_mm: -20.938841235002002
    dy_mm: 1.4012921680183168
    yaw_deg: 4.4674797275462135
  swing_mm: 20.48787531942495
- kind: translation
  direction_deg: 174.366
  chromosome:
  - 7c2463784e1e0b9068fc1dd60f557b
  dx_mm: -21.072202173337885
  dy_mm: 2.0787734556488804
  yaw_deg: -2.8801192893081407
  fitness: 2.911897007214978
  from_initial:
    dx_mm: -20.867081961167482
    dy_mm: 1.9686942603695028
    yaw_deg: -3.03561378419445
  swing_mm: 2.7847640648108487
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
  direction_deg: 160.389
  chromosome:
  - 8b2563778a4c0a9c0efe1ef70f447e
  dx_mm: -21.871763070116266
  dy_mm: 7.793048576553003
  yaw_deg: -4.580774957812739
  fitness: 5.4513460236076705
  from_initial:
    dx_mm: -21.652184635631812
    dy_mm: 8.26676435336127
    yaw_deg: -4.926334837654527
  swing_mm: 6.051042959872623
- kind: translation
  direction_deg: 156.093
  chromosome:
  - 7b2463777d4c0a9c0eee1ee70f447e
  dx_mm: -20.19178903634987
  dy_mm: 8.950817424766932
  yaw_deg: -5.852898608720368
  fitness: 3.110616599222389
  from_initial:
    dx_mm: -20.243789983299045
    dy_mm: 9.310761606408725
    yaw_deg: -5.984765755025049
  swing_mm: 6.768855894088345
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
  direction_deg: 146.496
  chromosome:
  - fc0ed60f547a7c0462784e1d099179
  - 6174d4436eb87de761ae5c83e84021
  dx_mm: -20.20549126622719
  dy_mm: 13.375635236562257
  yaw_deg: -6.036615215479431
  fitness: 37.38212690712845
  from_initial:
    dx_mm: -21.422246730429418
    dy_mm: 14.27318655537824
    yaw_deg: -5.982751415900774
  swing_mm: 64.53615652804122
- kind: translation
  direction_deg: 142.706
  chromosome:
  - ce1e25b985017c23bf83e5ef1808b9
  dx_mm: -21.709058133794493
  dy_mm: 16.534403192069597
  yaw_deg: -1.030047667153158
  fitness: 3.8234700343475017
  from_initial:
    dx_mm: -19.827742422706116
    dy_mm: 14.946691582793045
    yaw_deg: -0.5884839719933227
  swing_mm: 32.69251227691768
- kind: translation
  direction_deg: 139.82
  chromosome:
  - f7d7888cf91de0715f3ac07915b57d
  dx_mm: -21.950433117473956
  dy_mm: 18.53653484511453
  yaw_deg: 1.1154398658880074
  fitness: 12.692704285833415
  from_initial:
    dx_mm: -23.407694434204753
    dy_mm: 19.149391703173258
    yaw_deg: 1.2157887047444706
  swing_mm: 57.05418898046548
- kind: translation
  direction_deg: 133.757
  chromosome:
  - a29178d200c6814ac87ffc6641d2b3
  dx_mm: -20.560968303482888
  dy_mm: 21.47274708467167
  yaw_deg: -5.092699729901913
  fitness: 7.929360634690001
  from_initial:
    dx_mm: -20.41920507194705
    dy_mm: 21.684653363829444
    yaw_deg: -5.265281704760879
  swing_mm: 7.972319383749791
- kind: translation
  direction_deg: 127.199
  chromosome:
  - f0bb7202f108f465f17987c287dbab
  dx_mm: -20.594444438328512
  dy_mm: 27.132933118927276
  yaw_deg: 5.934270337268655
  fitness: 11.497423146144877
  from_initial:
    dx_mm: -20.621687302995692
    dy_mm: 26.564542551408994
    yaw_deg: 5.835209945529995
  swing_mm: 11.126370192954026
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
  direction_deg: 124.386
  chromosome:
  - 9dbaef86ac2b5c9d5d6b9e8f109f32
  - 3d30680afe04b7f0fefe6de7566f86
  dx_mm: -21.625221933559395
  dy_mm: 31.599875132288755
  yaw_deg: -5.285345674995316
  fitness: 35.135574468435976
  from_initial:
    dx_mm: -21.160916625872535
    dy_mm: 31.002952585065888
    yaw_deg: -5.665978243167008
  swing_mm: 47.40881489822582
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
  direction_deg: 238.358
  chromosome:
  - 564b5c9833baa637a9191703e9f86d
  dx_mm: -18.53927010348682
  dy_mm: -30.08517163739826
  yaw_deg: -4.079650929682106
  fitness: 4.794183790242853
  from_initial:
    dx_mm: -18.805064482943724
    dy_mm: -29.861435403638986
    yaw_deg: -4.186550212840119
  swing_mm: 4.942688378337018
- kind: translation
  direction_deg: 236.721
  chromosome:
  - 564b5c9834baa637a9191703e9f86d
  dx_mm: -18.724714498315983
  dy_mm: -28.528880213583676
  yaw_deg: -4.3755048884217
  fitness: 3.090722626279276
  from_initial:
    dx_mm: -19.18732825805202
    dy_mm: -28.33570974121911
    yaw_deg: -4.361841987465534
  swing_mm: 4.239778049702677
- kind: translation
  direction_deg: 234.172
  chromosome:
  - 0f458d7c2453777a3c0b9a3dfe1fe7
  dx_mm: -18.91620971660778
  dy_mm: -26.20099585268717
  yaw_deg: -6.215283048169144
  fitness: 3.6251192228351043
  from_initial:
    dx_mm: -19.322681306415625
    dy_mm: -25.73432751032844
    yaw_deg: -6.45676371720303
  swing_mm: 2.9567155451971567
- kind: translation
  direction_deg: 232.96
  chromosome:
  - 42ca5bfd1dc2d1e1085be6ad792535
  dx_mm: -19.42521101621943
  dy_mm: -25.74043958879041
  yaw_deg: 0.4629619009513876
  fitness: 8.755818074352337
  from_initial:
    dx_mm: -19.9886289338487
    dy_mm: -26.850740858097804
    yaw_deg: -0.2942739132798487
  swing_mm: 32.59099080755739
- kind: translation
  direction_deg: 229.544
  chromosome:
  - 0f448d7c3453777a3c2b9a4dfe1fe7
  dx_mm: -19.65829108383556
  dy_mm: -23.052634061659006
  yaw_deg: -5.938959803932132
  fitness: 3.6807232830341547
  from_initial:
    dx_mm: -14.906156657668589
    dy_mm: -15.453081953615511
    yaw_deg: -4.517654366425754
  swing_mm: 2.6855185486042563
- kind: translation
  direction_deg: 227.232
  chromosome:
  - 0f448d7c2453757a4c1b9a1dff1fe7
  dx_mm: -19.156573644398456
  dy_mm: -20.710200642577043
  yaw_deg: -6.7824110586309185
  fitness: 4.104575181220422
  from_initial:
    dx_mm: -19.466203937147174
    dy_mm: -20.059557753812815
    yaw_deg: -6.978139404469357
  swing_mm: 3.5844618494340157
- kind: translation
  direction_deg: 225.481
  chromosome:
  - 0f448d6c3453776a3c2b9a4dfe1fe7
  dx_mm: -18.621140399059335
  dy_mm: -18.9365672311789
  yaw_deg: -4.817562472732262
  fitness: 8.97998789372771
  from_initial:
    dx_mm: -16.83635331553036
    dy_mm: -15.46929742807785
    yaw_deg: -4.093275437957488
  swing_mm: 5.475077817571924
- kind: translation
  direction_deg: 223.777
  chromosome:
  - 0f448d8c2464877a3e2c9a3fff1fd7
  dx_mm: -18.09197300929192
  dy_mm: -17.335780093242164
  yaw_deg: -5.2241810307240115
  fitness: 3.1961122815294014
  from_initial:
    dx_mm: -17.927719058928318
    dy_mm: -16.670718619603416
    yaw_deg: -5.526733777709477
  swing_mm: 4.357884946265976
- kind: translation
  direction_deg: 215.465
  chromosome:
  - 2387cfe4f5713cea5593edb234d7eb
  dx_mm: -19.97894974853733
  dy_mm: -14.232660524736568
  yaw_deg: 0.8544023185798132
  fitness: 5.6335169250738515
  from_initial:
    dx_mm: -21.068543050297322
    dy_mm: -14.89597695155635
    yaw_deg: 0.7108149233083734
  swing_mm: 47.15718918186475
- kind: translation
  direction_deg: 213.066
  chromosome:
  - a554410376b84b35199446516f558c
  dx_mm: -19.082759799540554
  dy_mm: -12.42392596723361
  yaw_deg: -0.9147549906935133
  fitness: 6.6729519522528635
  from_initial:
    dx_mm: -19.640401366102555
    dy_mm: -12.259885993185238
    yaw_deg: -0.9674107296171471
  swing_mm: 6.098016195748438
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
  direction_deg: 206.785
  chromosome:
  - 6d6e99bd2c6a7603a9fcad3c1c8ac9
  dx_mm: -19.356425431508363
  dy_mm: -9.771339963326348
  yaw_deg: 2.2455866003622678
  fitness: 3.8935632449456987
  from_initial:
    dx_mm: -18.42986243293554
    dy_mm: -9.021177805968662
    yaw_deg: 2.279406053068882
  swing_mm: 5.883681721197262
- kind: translation
  direction_deg: 200.711
  chromosome:
  - 83cb9df1ab8401e119f66e8787b1e2
  dx_mm: -18.890457002521657
  dy_mm: -7.142259221281445
  yaw_deg: 5.618904789812854
  fitness: 3.1243521073767635
  from_initial:
    dx_mm: -19.518606061639172
    dy_mm: -7.226492162569968
    yaw_deg: 5.211039006647474
  swing_mm: 3.0986462767645917
- kind: translation
  direction_deg: 192.085
  chromosome:
  - 83db9df0ab7503f129f54e8787b1e3
  dx_mm: -19.75361097003011
  dy_mm: -4.229427266023384
  yaw_deg: 3.423656336960403
  fitness: 3.2082691880750556
  from_initial:
    dx_mm: -20.418704407260165
    dy_mm: -4.444415416982079
    yaw_deg: 3.312999579900285
  swing_mm: 1.9421370238779625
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
  direction_deg: 156.95
  chromosome:
  - 4aabcc90aa516ab9bfb3bae7ed8947
  dx_mm: -18.664295583942685
  dy_mm: 7.9417952972388015
  yaw_deg: 0.8766379326789457
  fitness: 3.180363767611794
  from_initial:
    dx_mm: -18.214216578374778
    dy_mm: 7.890102902105846
    yaw_deg: 0.7410176924537457
  swing_mm: 3.3962247809759556
- kind: translation
  direction_deg: 152.488
  chromosome:
  - 7c3453777a3c2a9a4dfe1fe70f449d
  dx_mm: -18.72856137605691
  dy_mm: 9.754659562081681
  yaw_deg: -4.573721537189309
  fitness: 3.2951032556171818
  from_initial:
    dx_mm: -25.69632659978447
    dy_mm: 12.011827647403345
    yaw_deg: -5.950739690383771
  swing_mm: 3.634626058509667
- kind: translation
  direction_deg: 151.032
  chromosome:
  - 5aabbe90aa736bb9aeb4bae6fc8947
  dx_mm: -18.23319067163218
  dy_mm: 10.093650285652046
  yaw_deg: 1.2645242213729921
  fitness: 4.051463499259509
  from_initial:
    dx_mm: -18.22655186550564
    dy_mm: 10.189784982874345
    yaw_deg: 1.013281952882256
  swing_mm: 3.698889843412753
- kind: translation
  direction_deg: 144.698
  chromosome:
  - f0ab7a01e028d165c0789cc173db9b
  dx_mm: -19.374346695845023
  dy_mm: 13.718583785508956
  yaw_deg: 7.082775654836141
  fitness: 3.115745640679069
  from_initial:
    dx_mm: -19.245515413115992
    dy_mm: 13.69779867892276
    yaw_deg: 6.981011918823772
  swing_mm: 2.9015264054014867
- kind: translation
  direction_deg: 138.576
  chromosome:
  - 82a84bd6a2102e819a43810b656be1
  - 8a8a4bc6b2102f810b53f54b6564e1
  dx_mm: -19.956744309505396
  dy_mm: 17.609242941519028
  yaw_deg: 3.1353684454032456
  fitness: 7.136448335004061
  from_initial:
    dx_mm: -21.311938858639742
    dy_mm: 18.09845244496548
    yaw_deg: 2.745797045991279
  swing_mm: 21.479709429612708
- kind: translation
  direction_deg: 135.886
  chromosome:
  - f0ab7201e028d365c0788dc173db9b
  dx_mm: -18.91843121945721
  dy_mm: 18.34225864785322
  yaw_deg: 7.109414981125468
  fitness: 3.134333900273932
  from_initial:
    dx_mm: -18.74188418830316
    dy_mm: 17.7145676940294
    yaw_deg: 7.1653069607374205
  swing_mm: 2.6668985042655424
- kind: translation
  direction_deg: 129.69
  chromosome:
  - f0bb7200e018e455e28885b383dbac
  dx_mm: -19.02631231335244
  dy_mm: 22.925141669413335
  yaw_deg: 6.375954894421614
  fitness: 6.13525596376075
  from_initial:
    dx_mm: -21.206115783928382
    dy_mm: 24.61163678557177
    yaw_deg: 6.907737938995358
  swing_mm: 4.166460353033776
- kind: translation
  direction_deg: 128.289
  chromosome:
  - f0bb7200e018f465e28885b383dbac
  dx_mm: -19.852321281494973
  dy_mm: 25.14698220899316
  yaw_deg: 6.646180243725695
  fitness: 6.8884192421263934
  from_initial:
    dx_mm: -21.15413680566687
    dy_mm: 27.27143209005946
    yaw_deg: 7.013747390659807
  swing_mm: 4.4853090219937375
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
  direction_deg: 122.028
  chromosome:
  - a9b4a21607a0e6e8fc59c85667cc45
  dx_mm: -18.45175820042531
  dy_mm: 29.49647768136255
  yaw_deg: 4.399222512135577
  fitness: 4.268305871851245
  from_initial:
    dx_mm: -18.528718958173084
    dy_mm: 29.55186168932539
    yaw_deg: 4.198805951526337
  swing_mm: 4.819906853236441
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
  direction_deg: 238.678
  chromosome:
  - 574b5c9834aaa637a9191703e9f86d
  dx_mm: -16.61697604049965
  dy_mm: -27.306303028318872
  yaw_deg: -3.548812931500453
  fitness: 4.76613388703726
  from_initial:
    dx_mm: -16.822930522262805
    dy_mm: -26.347535921635956
    yaw_deg: -3.524552239999156
  swing_mm: 6.4668276522017125
- kind: translation
  direction_deg: 236.268
  chromosome:
  - 0f448d7c2244877a3e0c953cfe1fd5
  dx_mm: -16.705545430019804
  dy_mm: -25.01894772505743
  yaw_deg: -7.803608375408782
  fitness: 7.194298928018485
  from_initial:
    dx_mm: -17.146785183933538
    dy_mm: -24.56444602426797
    yaw_deg: -8.18900936001644
  swing_mm: 6.778248674349146
- kind: translation
  direction_deg: 232.908
  chromosome:
  - 0f448d7c2454877a3d1b9a4efe1ff7
  dx_mm: -16.80744865471847
  dy_mm: -22.22974997000494
  yaw_deg: -6.630464038319653
  fitness: 4.661862821548155
  from_initial:
    dx_mm: -15.379246021694499
    dy_mm: -19.87000034063716
    yaw_deg: -6.2495254187981555
  swing_mm: 3.6142589082363923
- kind: translation
  direction_deg: 229.48
  chromosome:
  - 0f448d7c2454877a3d2b9a4efe1ff7
  dx_mm: -17.54092551605123
  dy_mm: -20.52362671930934
  yaw_deg: -6.742011088157349
  fitness: 4.297978491011792
  from_initial:
    dx_mm: -15.796933801827802
    dy_mm: -18.151530420198156
    yaw_deg: -6.316409088741177
  swing_mm: 3.4421149509087066
- kind: translation
  direction_deg: 229.567
  chromosome:
  - 0f457e8c2563778a4c0a9c0eff1ef7
  dx_mm: -16.88856905127676
  dy_mm: -19.820577510274436
  yaw_deg: -5.391101375533484
  fitness: 5.292064864638766
  from_initial:
    dx_mm: -17.721205091870367
    dy_mm: -19.888246051281012
    yaw_deg: -5.746998477572766
  swing_mm: 5.170785827624721
- kind: translation
  direction_deg: 225.464
  chromosome:
  - 42d4a3929067d376360362b289fc67
  dx_mm: -16.168166996608623
  dy_mm: -16.432058488962497
  yaw_deg: -0.29233900264567103
  fitness: 6.267650700347076
  from_initial:
    dx_mm: -18.710403899851332
    dy_mm: -17.89169504999447
    yaw_deg: -0.15602460749941252
  swing_mm: 6.325439909728111
- kind: translation
  direction_deg: 223.195
  chromosome:
  - 0f448d8c2464877a3e2c9a3ffe1fd7
  dx_mm: -16.835769119929378
  dy_mm: -15.807202671618406
  yaw_deg: -4.750173804845282
  fitness: 3.24211721407228
  from_initial:
    dx_mm: -16.452360658788844
    dy_mm: -14.93106326026191
    yaw_deg: -4.997727578716006
  swing_mm: 3.6646270957440277
- kind: translation
  direction_deg: 209.953
  chromosome:
  - a554410376b84b45199446516f558c
  dx_mm: -17.532212204824276
  dy_mm: -10.102863668170716
  yaw_deg: -0.9714411203743603
  fitness: 5.041924059019845
  from_initial:
    dx_mm: -18.22610717062224
    dy_mm: -10.189484485382602
    yaw_deg: -1.0131100673650286
  swing_mm: 3.989031976914389
- kind: translation
  direction_deg: 209.187
  chromosome:
  - 6d6f98be2b5c660397fc8d4c2b89c9
  dx_mm: -17.489923138748743
  dy_mm: -9.769488988416246
  yaw_deg: 2.151905104811325
  fitness: 3.307375940295087
  from_initial:
    dx_mm: -17.406169424818433
    dy_mm: -9.371289016476387
    yaw_deg: 1.251385629657235
  swing_mm: 8.569894677457505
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
  direction_deg: 195.243
  chromosome:
  - 5d6fa7be2b5c7603a9fbad5e3c79cb
  dx_mm: -16.688895838914192
  dy_mm: -4.5477273691651785
  yaw_deg: 0.4388512632111285
  fitness: 3.5855049122834783
  from_initial:
    dx_mm: -17.619703108108535
    dy_mm: -5.907635581773547
    yaw_deg: 0.2520099750787485
  swing_mm: 9.557123545704792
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
  direction_deg: 168.078
  chromosome:
  - 7c3562784e1c09907aec1ed60f547b
  dx_mm: -16.87593953683706
  dy_mm: 3.5630908400133237
  yaw_deg: -2.3622115587402175
  fitness: 2.8784613338771483
  from_initial:
    dx_mm: -16.324850194165062
    dy_mm: 3.446033961611187
    yaw_deg: -2.522576330103665
  swing_mm: 6.993064386032924
- kind: translation
  direction_deg: 163.632
  chromosome:
  - a29058c386340452a189fc5641d4a3
  dx_mm: -16.387285333089217
  dy_mm: 4.813207281039117
  yaw_deg: -0.46167525803281434
  fitness: 3.4422234903538973
  from_initial:
    dx_mm: -17.62207062643729
    dy_mm: 5.909723378958029
    yaw_deg: -0.251937471240317
  swing_mm: 8.772629182998418
- kind: translation
  direction_deg: 157.245
  chromosome:
  - 4aabdd90aa7169bbadb4b9e5fc7968
  dx_mm: -17.429701098785078
  dy_mm: 7.3105144173950105
  yaw_deg: 0.04412870470911337
  fitness: 2.184912256726732
  from_initial:
    dx_mm: -17.30140218315542
    dy_mm: 7.5101515826478265
    yaw_deg: -0.1056963978439359
  swing_mm: 2.428245558334711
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
  direction_deg: 150.228
  chromosome:
  - 4aabcea0aa726ab9bdb5bae6fc994e
  dx_mm: -17.923008341113253
  dy_mm: 10.25295790857968
  yaw_deg: 0.2512629570776434
  fitness: 4.7055767132032145
  from_initial:
    dx_mm: -18.049591201639817
    dy_mm: 9.789340570902528
    yaw_deg: -0.026463339073258128
  swing_mm: 7.106912690425299
- kind: translation
  direction_deg: 144.758
  chromosome:
  - da6e2c80952fa9eb55ef7eee87a998
  dx_mm: -17.214835114928604
  dy_mm: 12.162596380383654
  yaw_deg: 1.1867562758598218
  fitness: 14.875660954596219
  from_initial:
    dx_mm: -17.97862063861122
    dy_mm: 12.114399925648142
    yaw_deg: 1.1975502843759656
  swing_mm: 20.384002791900073
- kind: translation
  direction_deg: 136.999
  chromosome:
  - f0bb7201e028d365c07885c173db9b
  dx_mm: -17.04400268869853
  dy_mm: 15.89455415378863
  yaw_deg: 4.871343020906977
  fitness: 3.056521444682486
  from_initial:
    dx_mm: -16.45237696786064
    dy_mm: 14.931076474853636
    yaw_deg: 4.997731465319959
  swing_mm: 3.5649197191788105
- kind: translation
  direction_deg: 137.179
  chromosome:
  - f0bb7201e028d365c08885c173db9b
  dx_mm: -17.65292898716326
  dy_mm: 16.358631976157707
  yaw_deg: 5.41508400259347
  fitness: 4.870764042912633
  from_initial:
    dx_mm: -16.208828029382055
    dy_mm: 14.260650828100063
    yaw_deg: 5.161357563026007
  swing_mm: 2.742784831324683
- kind: translation
  direction_deg: 130.036
  chromosome:
  - f0ba8100e108f563f18875b373da9c
  dx_mm: -16.581406326436795
  dy_mm: 19.735744255579306
  yaw_deg: 5.440259946037885
  fitness: 5.466934605675737
  from_initial:
    dx_mm: -17.721191802050612
    dy_mm: 19.888258344830845
    yaw_deg: 5.746999096034637
  swing_mm: 5.18552791842938
- kind: translation
  direction_deg: 128.927
  chromosome:
  - f0bb7201f108f465b17887c283dbab
  dx_mm: -17.14030663694565
  dy_mm: 21.221962397873853
  yaw_deg: 5.919386629513461
  fitness: 3.331767786210998
  from_initial:
    dx_mm: -17.175843109742708
    dy_mm: 21.373702422177452
    yaw_deg: 5.849462474838761
  swing_mm: 2.6869220842357495
- kind: translation
  direction_deg: 127.586
  chromosome:
  - f0ba7201e018f465828885c383dcac
  dx_mm: -17.678467994573232
  dy_mm: 22.967279007744853
  yaw_deg: 5.976145022972149
  fitness: 3.5664414081754847
  from_initial:
    dx_mm: -19.574396827658816
    dy_mm: 25.6911339437656
    yaw_deg: 6.525181502092444
  swing_mm: 2.8894181989649774
- kind: translation
  direction_deg: 123.489
  chromosome:
  - f0ba7201e028f467c28885c383dbac
  dx_mm: -16.040066448309286
  dy_mm: 24.243583172448112
  yaw_deg: 5.2003612657254
  fitness: 4.082777257757813
  from_initial:
    dx_mm: -16.349657674342666
    dy_mm: 23.744190853048707
    yaw_deg: 5.405652790453322
  swing_mm: 3.2979593992981875
- kind: translation
  direction_deg: 121.539
  chromosome:
  - a9b4a21605a0e6e8fc59c85667cc45
  dx_mm: -17.696775738421103
  dy_mm: 28.834441949820327
  yaw_deg: 3.645628488835839
  fitness: 4.17513710262216
  from_initial:
    dx_mm: -18.11490135831294
    dy_mm: 28.887574198305405
    yaw_deg: 3.4889715791917113
  swing_mm: 4.730744589142848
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
  direction_deg: 246.895
  chromosome:
  - 0f456f4d2107794f500ab27dfe1ef2
  dx_mm: -15.165250985249612
  dy_mm: -35.545864544147406
  yaw_deg: -6.380808383743555
  fitness: 8.01105595194096
  from_initial:
    dx_mm: -15.70698026514659
    dy_mm: -35.0598442722878
    yaw_deg: -6.72081001301913
  swing_mm: 11.952535069254795
- kind: translation
  direction_deg: 241.686
  chromosome:
  - 564b5c9833baa637a9191703e9fc6d
  dx_mm: -15.907662775327466
  dy_mm: -29.52623976594889
  yaw_deg: -2.35345362373766
  fitness: 3.919038843902391
  from_initial:
    dx_mm: -16.319040708921282
    dy_mm: -30.364104748659322
    yaw_deg: -2.373637459548928
  swing_mm: 13.104264888147473
- kind: translation
  direction_deg: 238.197
  chromosome:
  - 0f557b7c3462784e1d0bb078ff1ed6
  dx_mm: -15.680626650112096
  dy_mm: -25.28775341167133
  yaw_deg: -5.194371801204999
  fitness: 4.235184535420463
  from_initial:
    dx_mm: -16.5838017286732
    dy_mm: -25.210929629978025
    yaw_deg: -5.509830175069047
  swing_mm: 3.850311930318489
- kind: translation
  direction_deg: 237.159
  chromosome:
  - 0f543a7b3462784e1e09a178fc0ee5
  dx_mm: -14.422967944078664
  dy_mm: -22.34475020234408
  yaw_deg: -4.925599086953071
  fitness: 2.913218155322372
  from_initial:
    dx_mm: -14.213749097407506
    dy_mm: -22.193031951787756
    yaw_deg: -4.968892004130058
  swing_mm: 2.967444117859113
- kind: translation
  direction_deg: 234.729
  chromosome:
  - 564b5cb833baa637a9191713e9f86d
  dx_mm: -14.98408716830404
  dy_mm: -21.18517832975504
  yaw_deg: -4.111436431412095
  fitness: 5.193852090717293
  from_initial:
    dx_mm: -15.57908991648736
    dy_mm: -20.993343929440005
    yaw_deg: -4.214312793709244
  swing_mm: 15.661128064439978
- kind: translation
  direction_deg: 233.612
  chromosome:
  - 0f44c87c3453777a3c2b924dfe1fe7
  dx_mm: -14.004853817170993
  dy_mm: -19.00412283855613
  yaw_deg: -4.70585292619237
  fitness: 4.614844076188959
  from_initial:
    dx_mm: -14.419682111979194
    dy_mm: -19.092383295639657
    yaw_deg: -4.876131196504873
  swing_mm: 4.345009563317929
- kind: translation
  direction_deg: 228.567
  chromosome:
  - 0f448d7c2453777a4c0f9a1ddf1fe7
  dx_mm: -15.139019649844201
  dy_mm: -17.15192863814717
  yaw_deg: -4.91654558387643
  fitness: 3.254476224302505
  from_initial:
    dx_mm: -15.236706869956254
    dy_mm: -16.385657082197206
    yaw_deg: -5.120754922821848
  swing_mm: 2.498985762608448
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
  direction_deg: 222.885
  chromosome:
  - 0f448d8c2464877a4e2c9b3ffe1f96
  dx_mm: -14.86805369019184
  dy_mm: -13.809228318249973
  yaw_deg: -4.912526494254747
  fitness: 2.1238762544117846
  from_initial:
    dx_mm: -14.864000847086809
    dy_mm: -11.590350593801402
    yaw_deg: -5.546946738530842
  swing_mm: 3.892700070700593
- kind: translation
  direction_deg: 220.192
  chromosome:
  - fc99474aabfd90aa926ab9aeb4bae7
  dx_mm: -14.167325605106132
  dy_mm: -11.969007068430404
  yaw_deg: 0.18325210505376557
  fitness: 5.008579050808564
  from_initial:
    dx_mm: -14.06697807546486
    dy_mm: -12.05504739533437
    yaw_deg: 0.056376040618246664
  swing_mm: 4.487729186627425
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
  direction_deg: 175.115
  chromosome:
  - 957d7e157a23d841675b588fed5c45
  dx_mm: -15.438754177096099
  dy_mm: 1.3195329999471188
  yaw_deg: 0.602101262528882
  fitness: 3.4511639303427457
  from_initial:
    dx_mm: -16.255720186407313
    dy_mm: 3.276501654681258
    yaw_deg: 1.3373434205398869
  swing_mm: 2.6782791487779014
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
  direction_deg: 159.083
  chromosome:
  - a29165c376371362b299fc5441d4a3
  dx_mm: -14.461657221313498
  dy_mm: 5.527431461910233
  yaw_deg: -0.3122169477562128
  fitness: 3.0168909038092373
  from_initial:
    dx_mm: -14.478160566504275
    dy_mm: 5.674034341384351
    yaw_deg: -0.7231930217671829
  swing_mm: 7.476607109455065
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
  direction_deg: 147.821
  chromosome:
  - e53062795594e24510ff700d946140
  dx_mm: -15.983521757334323
  dy_mm: 10.057201545554005
  yaw_deg: -4.098511843013117
  fitness: 3.9517920343457225
  from_initial:
    dx_mm: -16.10508751958438
    dy_mm: 9.684059767691176
    yaw_deg: -3.912213490112956
  swing_mm: 6.457466834350981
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
  direction_deg: 133.768
  chromosome:
  - bc2d5c5603a8ecad4e2c7aca5d6f97
  dx_mm: -14.03853431047549
  dy_mm: 14.6555926717629
  yaw_deg: 1.0903120481663122
  fitness: 4.857829468084137
  from_initial:
    dx_mm: -14.186142079472118
    dy_mm: 14.597293248231072
    yaw_deg: 1.0327021449197635
  swing_mm: 5.8432471012273215
- kind: translation
  direction_deg: 130.726
  chromosome:
  - 0376c74b45189545616f458eb45435
  dx_mm: -14.310863060319253
  dy_mm: 16.622908805291495
  yaw_deg: -0.5573968517023689
  fitness: 3.0391505582861655
  from_initial:
    dx_mm: -13.506535104866678
    dy_mm: 16.258245867665728
    yaw_deg: -0.3288165013449388
  swing_mm: 2.8862904238316105
- kind: translation
  direction_deg: 130.017
  chromosome:
  - f0bb7201e008d465b17885c283dbab
  dx_mm: -15.718844087596324
  dy_mm: 18.72200080826481
  yaw_deg: 6.286336927113327
  fitness: 3.0821997237279812
  from_initial:
    dx_mm: -15.796932548244019
    dy_mm: 18.151528861523875
    yaw_deg: 6.3164087161071105
  swing_mm: 3.5405560042404627
- kind: translation
  direction_deg: 124.511
  chromosome:
  - f0ab7c03f129f5ee8787b2ea23dd8d
  dx_mm: -14.234935874345567
  dy_mm: 20.70335218288445
  yaw_deg: 5.155200785327468
  fitness: 9.214805232819138
  from_initial:
    dx_mm: -14.144705927350145
    dy_mm: 20.447967427388374
    yaw_deg: 5.119013842747548
  swing_mm: 20.30610353703806
- kind: translation
  direction_deg: 122.074
  chromosome:
  - f0bb7201e128f36ac38885c183ddbb
  dx_mm: -14.071453023289472
  dy_mm: 22.454657119051916
  yaw_deg: 6.704197770023114
  fitness: 4.168712013948684
  from_initial:
    dx_mm: -14.367931693685469
    dy_mm: 22.328911690546875
    yaw_deg: 6.872637105555996
  swing_mm: 4.001037841139149
- kind: translation
  direction_deg: 119.719
  chromosome:
  - f0bb7301e028f35e918875c483dcbb
  dx_mm: -14.585243098002358
  dy_mm: 25.55138774551405
  yaw_deg: 6.573658764966285
  fitness: 6.712570087392373
  from_initial:
    dx_mm: -15.183697633642494
    dy_mm: 25.019682643916987
    yaw_deg: 6.9196268320528045
  swing_mm: 5.9011937197335875
- kind: translation
  direction_deg: 119.949
  chromosome:
  - f0bb7301e028f35e958875c383dcbb
  dx_mm: -15.140997821250698
  dy_mm: 26.278560270688033
  yaw_deg: 6.910836975717109
  fitness: 7.197525701861767
  from_initial:
    dx_mm: -15.066137598327934
    dy_mm: 24.248188669596896
    yaw_deg: 7.10424677810784
  swing_mm: 6.467495692188494
- kind: translation
  direction_deg: 119.022
  chromosome:
  - f0bad403e118f6ebf685c6b086cffc
  dx_mm: -15.853752986812275
  dy_mm: 28.57550369222549
  yaw_deg: 5.175764630840886
  fitness: 6.373035308401746
  from_initial:
    dx_mm: -16.234402679643214
    dy_mm: 28.764351126543602
    yaw_deg: 5.059061598216789
  swing_mm: 9.94695683683479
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
  direction_deg: 112.723
  chromosome:
  - 794f520ab38dfe1ee20f55ef4d2107
  dx_mm: -14.243414182158066
  dy_mm: 34.01222504677575
  yaw_deg: -3.302047279453097
  fitness: 5.751080685801874
  from_initial:
    dx_mm: -13.626596251033723
    dy_mm: 33.84887975067866
    yaw_deg: -3.602892839217324
  swing_mm: 9.597201374869952
- kind: translation
  direction_deg: 112.371
  chromosome:
  - 4c3ecd6a2e4ad55d2c3987befe50a1
  - 72f2915038c78802c233a961331240
  dx_mm: -15.041879305109015
  dy_mm: 36.5471804704203
  yaw_deg: 0.93050173035167
  fitness: 15.947509890900383
  from_initial:
    dx_mm: -15.231154057328357
    dy_mm: 35.853589049036515
    yaw_deg: 0.3658760223823323
  swing_mm: 14.099004341943706
- kind: translation
  direction_deg: 250.09
  chromosome:
  - 0f556f4d2107794f520ab27dfe1ee2
  dx_mm: -13.272652391064161
  dy_mm: -36.6444049372994
  yaw_deg: -4.924658493957635
  fitness: 8.12518256270091
  from_initial:
    dx_mm: -13.885057818171378
    dy_mm: -36.31346270834279
    yaw_deg: -5.473056499537394
  swing_mm: 11.485241051270402
- kind: translation
  direction_deg: 248.715
  chromosome:
  - 86b0adb2def8f0aa9001e27dfe1ee2
  dx_mm: -12.554813458601362
  dy_mm: -32.225698248614286
  yaw_deg: 3.4186689995790163
  fitness: 9.329151384960637
  from_initial:
    dx_mm: -12.95304227164763
    dy_mm: -30.588218933899316
    yaw_deg: 3.178866422484975
  swing_mm: 8.417724555828842
- kind: translation
  direction_deg: 240.042
  chromosome:
  - 574b5c9833baa637a9191703e9e86d
  dx_mm: -13.96869531093464
  dy_mm: -24.235838281339745
  yaw_deg: -2.8434543730030732
  fitness: 5.718780301288265
  from_initial:
    dx_mm: -14.368147270258998
    dy_mm: -24.326662988286344
    yaw_deg: -2.796372189228053
  swing_mm: 8.683285214686455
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
  direction_deg: 235.635
  chromosome:
  - 564a5cb833baa637a9191713e9f86d
  dx_mm: -13.913830544621657
  dy_mm: -20.347561397652086
  yaw_deg: -4.107860565141395
  fitness: 4.972053504043234
  from_initial:
    dx_mm: -14.466242867037327
    dy_mm: -20.217756575568345
    yaw_deg: -4.193057810170569
  swing_mm: 15.364605238516296
- kind: translation
  direction_deg: 235.649
  chromosome:
  - 0f457e8b2463778a6c0a9c0efe1ef7
  dx_mm: -12.785178170770248
  dy_mm: -18.706679099686934
  yaw_deg: -5.441536792910546
  fitness: 5.476347344346271
  from_initial:
    dx_mm: -12.875146414208857
    dy_mm: -18.324713082541763
    yaw_deg: -5.675686841579802
  swing_mm: 6.1014953422114635
- kind: translation
  direction_deg: 235.082
  chromosome:
  - fe418a2eab49647294f03bc16d3bbb
  dx_mm: -12.29617928573791
  dy_mm: -17.61439590909059
  yaw_deg: -1.2622867103751259
  fitness: 6.2338538916958415
  from_initial:
    dx_mm: -12.108028100690907
    dy_mm: -17.294207286261518
    yaw_deg: -1.2807815260502209
  swing_mm: 12.822261941852872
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
  direction_deg: 222.193
  chromosome:
  - 0f448d8c2464877a3e2c9b3ffe0f97
  dx_mm: -13.750857582312188
  dy_mm: -12.465365703440963
  yaw_deg: -4.446520413619286
  fitness: 2.382563756765904
  from_initial:
    dx_mm: -14.485110683354376
    dy_mm: -11.524715693668046
    yaw_deg: -5.45797147801849
  swing_mm: 4.153752235110345
- kind: translation
  direction_deg: 223.378
  chromosome:
  - fc59684aabdb909a7169bba5b4aae7
  dx_mm: -12.14027598782538
  dy_mm: -11.47173538786934
  yaw_deg: 0.16620122593231657
  fitness: 3.3580630756249015
  from_initial:
    dx_mm: -12.066532693229664
    dy_mm: -11.424487365918232
    yaw_deg: -0.22773142874165728
  swing_mm: 3.7718443529660974
- kind: translation
  direction_deg: 211.023
  chromosome:
  - 5e6f98be2b5c7603a9fcad4e2c79c8
  dx_mm: -13.883561194303354
  dy_mm: -8.349616351551319
  yaw_deg: 1.1232301534658797
  fitness: 4.502569674883566
  from_initial:
    dx_mm: -14.022753646888612
    dy_mm: -8.427860456906688
    yaw_deg: 1.1140452963694114
  swing_mm: 10.282129074110552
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
  direction_deg: 206.259
  chromosome:
  - 5d6e9abe2b5c6603abdc9d4d3c89c8
  dx_mm: -12.078945620354737
  dy_mm: -5.959129116827565
  yaw_deg: 1.1620818341602444
  fitness: 2.50968328929388
  from_initial:
    dx_mm: -12.15829631785152
    dy_mm: -6.357305037698103
    yaw_deg: 1.0256723825496878
  swing_mm: 7.546992660391628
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
  direction_deg: 179.373
  chromosome:
  - 6a829216b289a4a78127bda4e975de
  dx_mm: -12.478664205677386
  dy_mm: 0.13648401124803256
  yaw_deg: -1.1570587761571256
  fitness: 3.6338917920702682
  from_initial:
    dx_mm: -12.71259969120966
    dy_mm: 0.545597274397272
    yaw_deg: -0.9797932121940579
  swing_mm: 3.1518106230010865
- kind: translation
  direction_deg: 167.82
  chromosome:
  - 9325e7bd2b8c080199fcad773c3bd0
  dx_mm: -12.854632135343646
  dy_mm: 2.774483826975705
  yaw_deg: -0.07000951924694848
  fitness: 12.133653386261987
  from_initial:
    dx_mm: -14.207994697031463
    dy_mm: 2.3870411143391523
    yaw_deg: -0.36605217188093847
  swing_mm: 18.153231169330144
- kind: translation
  direction_deg: 155.962
  chromosome:
  - a29067d386330362b099fc5641d4a3
  dx_mm: -13.200517237827636
  dy_mm: 5.887663923804336
  yaw_deg: -0.9243159768593331
  fitness: 3.6053863660958774
  from_initial:
    dx_mm: -12.319981299755982
    dy_mm: 5.022230231390206
    yaw_deg: -1.2090670537837136
  swing_mm: 9.068580845256397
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
  direction_deg: 144.139
  chromosome:
  - 6a9e9f109f721dbaef86ac2b1c9d5d
  dx_mm: -12.232698772724046
  dy_mm: 8.84243524949116
  yaw_deg: 4.975043490314281
  fitness: 2.4364305613222292
  from_initial:
    dx_mm: -11.781359711465338
    dy_mm: 6.056849486369463
    yaw_deg: 4.118601969967733
  swing_mm: 7.022230229203107
- kind: translation
  direction_deg: 137.872
  chromosome:
  - be2c5c7602aaec9e4e2c79ca5f6c93
  dx_mm: -12.399959020256716
  dy_mm: 11.215254665661202
  yaw_deg: 0.1126274078466832
  fitness: 3.0809374057366647
  from_initial:
    dx_mm: -11.6223060130367
    dy_mm: 10.695520553433688
    yaw_deg: -0.12800860277246157
  swing_mm: 6.416596761861592
- kind: translation
  direction_deg: 134.164
  chromosome:
  - be2c5c7602aafc9e4e2c79ca5f6c97
  dx_mm: -13.250303792172009
  dy_mm: 13.64286883340831
  yaw_deg: 0.5758340682068841
  fitness: 3.3409676512425674
  from_initial:
    dx_mm: -13.425716311657025
    dy_mm: 13.792301753675275
    yaw_deg: 0.39551152080413865
  swing_mm: 6.299831949879077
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
  direction_deg: 127.265
  chromosome:
  - 0376984b450a9644426e558eb55421
  dx_mm: -12.280990487274675
  dy_mm: 16.141617205320287
  yaw_deg: -0.04266499510282587
  fitness: 2.624707641110953
  from_initial:
    dx_mm: -12.53023602684647
    dy_mm: 15.579170660269728
    yaw_deg: 0.020421829510930148
  swing_mm: 3.2882595626220144
- kind: translation
  direction_deg: 123.64
  chromosome:
  - 058d2472391a0fd5569aab3bd14ebc
  dx_mm: -12.060748515454252
  dy_mm: 18.125174552323223
  yaw_deg: 1.6857696035463894
  fitness: 8.691638906936156
  from_initial:
    dx_mm: -13.058348630897557
    dy_mm: 18.510985713030706
    yaw_deg: 1.818821472480836
  swing_mm: 40.59860858382131
- kind: translation
  direction_deg: 122.881
  chromosome:
  - f0bb8301e038f45f769882c383dcbb
  dx_mm: -13.693699195964271
  dy_mm: 21.182419801042524
  yaw_deg: 6.939731518303964
  fitness: 6.673519459134235
  from_initial:
    dx_mm: -14.244442838831342
    dy_mm: 21.04326143176417
    yaw_deg: 7.092254906287727
  swing_mm: 6.789282776907102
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
  direction_deg: 115.828
  chromosome:
  - 948c65a6244bf8931d592b1d657343
  - f0ab8503f11af65e8787a1e184cb9c
  dx_mm: -12.495345266690304
  dy_mm: 25.815967156283072
  yaw_deg: 1.8832811053793233
  fitness: 19.456770838400313
  from_initial:
    dx_mm: -12.85968423063265
    dy_mm: 26.173962555070997
    yaw_deg: 1.9447211174067112
  swing_mm: 19.59406537738195
- kind: translation
  direction_deg: 115.592
  chromosome:
  - f0aa9111a11df54d8286b0adb3ddb8
  dx_mm: -12.919351034692122
  dy_mm: 26.974848757832298
  yaw_deg: 4.596251410567926
  fitness: 7.016257082828729
  from_initial:
    dx_mm: -13.357458335065875
    dy_mm: 26.378249977346673
    yaw_deg: 4.739135275366985
  swing_mm: 9.673651879701024
- kind: translation
  direction_deg: 110.782
  chromosome:
  - f0aa9001a11df54d8286b0adb3ddf8
  dx_mm: -12.37127699573982
  dy_mm: 32.59820303561816
  yaw_deg: 5.178371261013016
  fitness: 6.243233247425095
  from_initial:
    dx_mm: -11.630532518560074
    dy_mm: 32.471805595265415
    yaw_deg: 5.163938811461396
  swing_mm: 10.221583409392833
- kind: translation
  direction_deg: 110.973
  chromosome:
  - f2aaac03e01cff7d0084d1cd95ff3c
  dx_mm: -13.232031729267598
  dy_mm: 34.518747806689575
  yaw_deg: 4.82129707924013
  fitness: 4.720678939682225
  from_initial:
    dx_mm: -13.519419018606614
    dy_mm: 35.52925693032089
    yaw_deg: 4.236133710177768
  swing_mm: 9.579274654443038
- kind: translation
  direction_deg: 110.015
  chromosome:
  - f0aa9001e11df54d8286b0adb2def8
  dx_mm: -13.276602072307652
  dy_mm: 36.44693897599461
  yaw_deg: 5.189039984453682
  fitness: 8.251175395575478
  from_initial:
    dx_mm: -13.885061146344896
    dy_mm: 36.31346861476794
    yaw_deg: 5.473050878127197
  swing_mm: 11.584498722973333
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
  direction_deg: 254.281
  chromosome:
  - 84d1cd95ff3ce2abac03e01dff7d00
  dx_mm: -10.631679354790833
  dy_mm: -37.77536408425715
  yaw_deg: 4.71808217439366
  fitness: 5.6005857343101
  from_initial:
    dx_mm: -10.805720193857127
    dy_mm: -36.975272834795206
    yaw_deg: 5.07228032031681
  swing_mm: 12.668379482473096
- kind: translation
  direction_deg: 252.278
  chromosome:
  - 84d1cd95df3cf2aaac03e11cff7d00
  dx_mm: -10.885628760154184
  dy_mm: -34.06504165043515
  yaw_deg: 2.9757061001440492
  fitness: 4.425941027874318
  from_initial:
    dx_mm: -10.76331585742527
    dy_mm: -34.08506551033267
    yaw_deg: 3.234161631284904
  swing_mm: 7.283281593693278
- kind: translation
  direction_deg: 253.003
  chromosome:
  - 85d064a3de7cf0aa9403e11aed6d80
  dx_mm: -10.193540082283832
  dy_mm: -33.34834953394403
  yaw_deg: 2.0484919941874082
  fitness: 5.776575052624986
  from_initial:
    dx_mm: -10.278644357709
    dy_mm: -33.27720445212705
    yaw_deg: 2.0856202947401363
  swing_mm: 7.07914610864808
- kind: translation
  direction_deg: 252.177
  chromosome:
  - 0f556f4d2107894f521ab27dfe1ae2
  dx_mm: -10.007029812073764
  dy_mm: -31.12499024514011
  yaw_deg: -3.941020178804343
  fitness: 8.045996219750831
  from_initial:
    dx_mm: -10.763200917716656
    dy_mm: -31.974731811611854
    yaw_deg: -3.9435938808021835
  swing_mm: 13.75640615344636
- kind: translation
  direction_deg: 249.129
  chromosome:
  - 0f54797a2462884e1d0a9178fe0ed5
  dx_mm: -10.78878767364965
  dy_mm: -28.295363491417266
  yaw_deg: -4.8839797707233945
  fitness: 7.232923436942417
  from_initial:
    dx_mm: -11.211237410201447
    dy_mm: -28.240997650826223
    yaw_deg: -5.09920651240763
  swing_mm: 7.11962047306875
- kind: translation
  direction_deg: 247.217
  chromosome:
  - 85d064a3de7cf0aa9403e11aed6980
  dx_mm: -11.095665482764046
  dy_mm: -26.417389275666597
  yaw_deg: 2.2627468660312218
  fitness: 3.480023945501284
  from_initial:
    dx_mm: -11.200247044708457
    dy_mm: -26.667784867124386
    yaw_deg: 2.3861874783624466
  swing_mm: 8.575291809751702
- kind: translation
  direction_deg: 247.823
  chromosome:
  - 0f567d7c3364884e3c099268fd0eb5
  dx_mm: -10.16422315544601
  dy_mm: -24.9356356523699
  yaw_deg: -3.5447328228535566
  fitness: 4.0042380078399935
  from_initial:
    dx_mm: -9.779482202399352
    dy_mm: -24.66993498194096
    yaw_deg: -3.4647260964406774
  swing_mm: 5.603844203748954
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
  direction_deg: 243.45
  chromosome:
  - 42d4a3929167d176360362b289ec67
  dx_mm: -10.97045435397542
  dy_mm: -21.955186827754957
  yaw_deg: 1.3687027170034118
  fitness: 5.779338688068779
  from_initial:
    dx_mm: -11.43021949995537
    dy_mm: -22.04761760560324
    yaw_deg: 1.242135660810252
  swing_mm: 7.747991238452166
- kind: translation
  direction_deg: 238.576
  chromosome:
  - fc60ae2ebc29627294e13ae56d2bbd
  dx_mm: -11.002033836083244
  dy_mm: -18.006932408901186
  yaw_deg: -0.9386297220252425
  fitness: 4.06218139094226
  from_initial:
    dx_mm: -11.03771310360777
    dy_mm: -17.88356255741852
    yaw_deg: -1.1208126045679088
  swing_mm: 8.851006747584107
- kind: translation
  direction_deg: 235.271
  chromosome:
  - 564b5c98339aa637a9191703e1f9bb
  dx_mm: -11.500542585029311
  dy_mm: -16.590639425253457
  yaw_deg: -2.569886678164447
  fitness: 5.306935225344467
  from_initial:
    dx_mm: -13.643760301984448
    dy_mm: -19.657751611822302
    yaw_deg: -2.852498387133048
  swing_mm: 5.417029411396396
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
  direction_deg: 230.621
  chromosome:
  - fc79684aabdb90aa7169bbadb4aae5
  dx_mm: -11.225232619124725
  dy_mm: -13.67621448569762
  yaw_deg: 0.34797961063710703
  fitness: 2.672991958456665
  from_initial:
    dx_mm: -10.894602731897852
    dy_mm: -13.173179596488604
    yaw_deg: -0.07706124020384461
  swing_mm: 2.461998911602619
- kind: translation
  direction_deg: 226.6
  chromosome:
  - 41d592a29067d376341362b08add56
  dx_mm: -11.331592576180032
  dy_mm: -11.982633700986689
  yaw_deg: -0.9439891430515126
  fitness: 2.9436604274044673
  from_initial:
    dx_mm: -11.601150062796904
    dy_mm: -12.353762065098955
    yaw_deg: -0.9704219936986349
  swing_mm: 7.472742631328392
- kind: translation
  direction_deg: 220.512
  chromosome:
  - 849b98f0bb8101e118e563f18884b1
  dx_mm: -10.038711114827612
  dy_mm: -8.577468089186688
  yaw_deg: 3.9000618974218035
  fitness: 3.3733188156300713
  from_initial:
    dx_mm: -10.772763943528497
    dy_mm: -9.277227634291593
    yaw_deg: 3.84120234333642
  swing_mm: 6.161325224020462
- kind: translation
  direction_deg: 207.761
  chromosome:
  - 946160e462a27953d4e24510ef608d
  dx_mm: -11.47045647108521
  dy_mm: -6.037734799427907
  yaw_deg: -4.079708919410497
  fitness: 4.266398153416598
  from_initial:
    dx_mm: -11.87500223308179
    dy_mm: -6.371612168602603
    yaw_deg: -4.401945090963603
  swing_mm: 8.473058992092414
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
  direction_deg: 178.912
  chromosome:
  - 957d6d168a2dd8425b5b585de94d76
  dx_mm: -11.443231213599086
  dy_mm: 0.2174010902339893
  yaw_deg: 0.5809323237883846
  fitness: 1.9929009863700653
  from_initial:
    dx_mm: -11.649979741800164
    dy_mm: 0.48138985071616486
    yaw_deg: 0.4045073379943627
  swing_mm: 2.236793274234109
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
  direction_deg: 152.478
  chromosome:
  - 4aabdc91aa936ac9ae94b9e6fc8947
  dx_mm: -11.398989764911168
  dy_mm: 5.939439501539148
  yaw_deg: -0.3483998306241262
  fitness: 3.4952997616333974
  from_initial:
    dx_mm: -11.929214930910893
    dy_mm: 6.247797962071463
    yaw_deg: -0.3890530665372117
  swing_mm: 3.020306338513265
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
  direction_deg: 142.724
  chromosome:
  - 4aabdc90aa936ac9aeb4b9e4bc8858
  dx_mm: -10.610865574217193
  dy_mm: 8.076195329356286
  yaw_deg: 0.3341758257186749
  fitness: 4.44136001983679
  from_initial:
    dx_mm: -10.378298962143182
    dy_mm: 8.132348283343122
    yaw_deg: 0.19043538909277544
  swing_mm: 8.53180448127509
- kind: translation
  direction_deg: 136.913
  chromosome:
  - be2b5c7603a8dc9d4d3c89c95d6e97
  dx_mm: -10.765309040209164
  dy_mm: 10.069384044416292
  yaw_deg: 1.748163597209764
  fitness: 3.3369265446089926
  from_initial:
    dx_mm: -11.171408512717393
    dy_mm: 9.617406306436195
    yaw_deg: 1.4713390662622863
  swing_mm: 7.132500544073515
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
  direction_deg: 127.461
  chromosome:
  - cc2d59560398ecad3e2c79ca5d6f96
  dx_mm: -11.392364786820798
  dy_mm: 14.867739363758332
  yaw_deg: 1.139641375888766
  fitness: 2.804335676986346
  from_initial:
    dx_mm: -12.165423759685272
    dy_mm: 15.405979949532394
    yaw_deg: 1.1802519559193558
  swing_mm: 7.740513814309746
- kind: translation
  direction_deg: 123.501
  chromosome:
  - f0ab7503f121f6678789b1e283cb9d
  dx_mm: -10.773079874348959
  dy_mm: 16.275566517820913
  yaw_deg: 3.993645164693292
  fitness: 6.029625318821189
  from_initial:
    dx_mm: -11.237130210484638
    dy_mm: 15.484314414272687
    yaw_deg: 4.144692292781444
  swing_mm: 5.453240020689607
- kind: translation
  direction_deg: 121.053
  chromosome:
  - 039f5192d4421ec51a9d8d6bd143d6
  dx_mm: -10.892266584661378
  dy_mm: 18.089704197621057
  yaw_deg: 1.0631091917358833
  fitness: 3.6490791289665374
  from_initial:
    dx_mm: -11.037784392261777
    dy_mm: 17.883670279836256
    yaw_deg: 1.1207945770839316
  swing_mm: 8.885781703160388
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
  direction_deg: 112.797
  chromosome:
  - f0aa9302e11af66f8287c0e283cd9c
  dx_mm: -10.163352685589835
  dy_mm: 24.181593111002663
  yaw_deg: 4.271027417464001
  fitness: 3.5793240070919916
  from_initial:
    dx_mm: -10.412572386117356
    dy_mm: 24.201984714389763
    yaw_deg: 4.42520450981656
  swing_mm: 3.657583408990522
- kind: translation
  direction_deg: 111.738
  chromosome:
  - 082756601cea8577bf5ebfe17144be
  dx_mm: -11.010664893516473
  dy_mm: 27.615816109222926
  yaw_deg: -1.9688206732144027
  fitness: 32.76066447078126
  from_initial:
    dx_mm: -10.70155555664441
    dy_mm: 26.617361742723944
    yaw_deg: -2.1474391954569754
  swing_mm: 41.98164520750916
- kind: translation
  direction_deg: 108.202
  chromosome:
  - f0aa9413e10afd5d8085c0e4a3de7c
  dx_mm: -10.099024774694275
  dy_mm: 30.711967020708112
  yaw_deg: 1.43685199056026
  fitness: 4.354901640481082
  from_initial:
    dx_mm: -10.266484528592155
    dy_mm: 30.662179479473487
    yaw_deg: 1.2627511969891367
  swing_mm: 6.7272252156718935
- kind: translation
  direction_deg: 109.454
  chromosome:
  - 7a2f9b12917ffc1ee50f556b5c2183
  dx_mm: -11.906022806037647
  dy_mm: 33.70784767174287
  yaw_deg: -1.4267208655153474
  fitness: 5.047794104599546
  from_initial:
    dx_mm: -11.738436833229695
    dy_mm: 33.33895201990314
    yaw_deg: -1.6226286558959286
  swing_mm: 6.959643705181924
- kind: translation
  direction_deg: 108.7
  chromosome:
  - f0aa9403e11afd6d8085c064a3de7c
  dx_mm: -11.641769285549302
  dy_mm: 34.39351649883825
  yaw_deg: 0.6983605297198914
  fitness: 6.366714927571437
  from_initial:
    dx_mm: -11.622958908556141
    dy_mm: 34.169109526564554
    yaw_deg: 0.5628737132035556
  swing_mm: 6.850695380434837
- kind: translation
  direction_deg: 105.201
  chromosome:
  - 794f520ab37dfe1ee20f556f4d2107
  dx_mm: -10.207373307803714
  dy_mm: 37.56609011345803
  yaw_deg: -5.329085701007231
  fitness: 8.033296119147796
  from_initial:
    dx_mm: -9.354259904317942
    dy_mm: 36.990754182209216
    yaw_deg: -5.473926903115113
  swing_mm: 11.23197681929087
- kind: translation
  direction_deg: 255.172
  chromosome:
  - 84d1cd95ff3ce2abac03e01cff7d00
  dx_mm: -9.965408868912665
  dy_mm: -37.644087669738845
  yaw_deg: 4.956614587239702
  fitness: 5.225082764687119
  from_initial:
    dx_mm: -10.505142908441561
    dy_mm: -36.96520277080711
    yaw_deg: 5.240028929589995
  swing_mm: 12.362884823730502
- kind: translation
  direction_deg: 255.601
  chromosome:
  - 84d1cd95ff3cf2aaac03e01cff7d00
  dx_mm: -9.006264365668315
  dy_mm: -35.079161291742466
  yaw_deg: 4.806922028997263
  fitness: 4.714366736110994
  from_initial:
    dx_mm: -9.946133458009955
    dy_mm: -36.690287862186445
    yaw_deg: 4.236133735518853
  swing_mm: 9.462456072076185
- kind: translation
  direction_deg: 254.504
  chromosome:
  - 85d06493de7cf0aa9403e11aed6d80
  dx_mm: -9.017119935543914
  dy_mm: -32.52428961518883
  yaw_deg: 3.406359961455993
  fitness: 3.440949630963554
  from_initial:
    dx_mm: -9.131166932824868
    dy_mm: -32.508332875190774
    yaw_deg: 3.34621556670301
  swing_mm: 8.091566225206453
- kind: translation
  direction_deg: 252.657
  chromosome:
  - 2dfb395d6d87be2d4c880399feb537
  dx_mm: -8.914687900384433
  dy_mm: -28.54573634112686
  yaw_deg: 0.235899565435516
  fitness: 5.76939885279313
  from_initial:
    dx_mm: -8.957893158781749
    dy_mm: -28.237728640223086
    yaw_deg: 0.2123963099691642
  swing_mm: 9.755598919093586
- kind: translation
  direction_deg: 250.9
  chromosome:
  - 0f54797a2462884e1d0a9178fc0ed6
  dx_mm: -9.151578855739725
  dy_mm: -26.427599448301024
  yaw_deg: -4.395649834125386
  fitness: 5.460083442509752
  from_initial:
    dx_mm: -10.179035978534646
    dy_mm: -27.041837990486805
    yaw_deg: -4.50142970712286
  swing_mm: 7.245487842652867
- kind: translation
  direction_deg: 250.964
  chromosome:
  - 0f54797a2462884e1d099378fc0ed6
  dx_mm: -8.624366911525417
  dy_mm: -24.995874206064762
  yaw_deg: -4.371042890000426
  fitness: 6.516338423371321
  from_initial:
    dx_mm: -8.98551927861928
    dy_mm: -25.208906399073506
    yaw_deg: -4.4237531042837706
  swing_mm: 8.247915061995805
- kind: translation
  direction_deg: 246.802
  chromosome:
  - 0f558b7c2562784e1d09907afd5ed6
  dx_mm: -9.68182539671119
  dy_mm: -22.59113465624853
  yaw_deg: -3.5185149285687345
  fitness: 4.5541882592503145
  from_initial:
    dx_mm: -9.964484461888219
    dy_mm: -22.574788021578872
    yaw_deg: -3.7153934773801733
  swing_mm: 4.376526184492807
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
  direction_deg: 243.987
  chromosome:
  - 0f558b7c2562784e1d09907afc1ed6
  dx_mm: -8.23944911712982
  dy_mm: -16.883383484886288
  yaw_deg: -2.3052564786663945
  fitness: 1.6492182733366643
  from_initial:
    dx_mm: -9.269407912538234
    dy_mm: -17.826711218725368
    yaw_deg: -2.701479622539045
  swing_mm: 2.000565985222366
- kind: translation
  direction_deg: 239.493
  chromosome:
  - 0f557d7c3365774d3c09a058fc0ec6
  dx_mm: -8.493342621141224
  dy_mm: -14.414818586842514
  yaw_deg: -2.339116280619538
  fitness: 1.8077628073112642
  from_initial:
    dx_mm: -8.852591291214571
    dy_mm: -14.572069258689048
    yaw_deg: -2.4746593233021454
  swing_mm: 1.7330127036800975
- kind: translation
  direction_deg: 232.94
  chromosome:
  - fc89464aabce90aa636ab99ea4bac6
  dx_mm: -9.14580791311823
  dy_mm: -12.110298073699196
  yaw_deg: 0.7218387237569017
  fitness: 3.653450795725913
  from_initial:
    dx_mm: -9.477663990664583
    dy_mm: -11.757223523166516
    yaw_deg: 0.47333205348920177
  swing_mm: 2.7419204219446622
- kind: translation
  direction_deg: 232.512
  chromosome:
  - fa1fe70f458d7c24c373dbbbf09b73
  dx_mm: -8.108613528704522
  dy_mm: -10.57205189315518
  yaw_deg: -2.27242029337586
  fitness: 4.48148752436772
  from_initial:
    dx_mm: -8.12081626051919
    dy_mm: -11.056234679214633
    yaw_deg: -2.686844307697629
  swing_mm: 13.268742074164841
- kind: translation
  direction_deg: 227.078
  chromosome:
  - 41d4a3a29059d386390352c089fc36
  dx_mm: -8.436630300066817
  dy_mm: -9.071848864748716
  yaw_deg: -1.5667264779482686
  fitness: 3.985932609441374
  from_initial:
    dx_mm: -9.453438206677971
    dy_mm: -8.942221750755994
    yaw_deg: -1.6253421214322166
  swing_mm: 8.60141024205608
- kind: translation
  direction_deg: 219.589
  chromosome:
  - be1fe70d458d7c24c473dbbbf09b73
  dx_mm: -8.753976530788323
  dy_mm: -7.239004496665976
  yaw_deg: -0.5453752809279654
  fitness: 5.729945610645569
  from_initial:
    dx_mm: -8.925920248983218
    dy_mm: -6.32488561170103
    yaw_deg: -1.0204855391935597
  swing_mm: 14.213914353130955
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
  direction_deg: 187.276
  chromosome:
  - 6a928402a2d8a4c77225bea6e985db
  dx_mm: -9.207465119509514
  dy_mm: -1.1755217815582248
  yaw_deg: -1.0990704872259385
  fitness: 3.0323865306483144
  from_initial:
    dx_mm: -9.089777083962968
    dy_mm: -0.873545480453638
    yaw_deg: -0.8237962268296714
  swing_mm: 7.947858635032267
- kind: translation
  direction_deg: 167.158
  chromosome:
  - 7c2462784d0c0a9168fc0ed60f578a
  dx_mm: -8.538672480298178
  dy_mm: 1.9465712327447384
  yaw_deg: -0.6296735639741728
  fitness: 2.6825450579685817
  from_initial:
    dx_mm: -7.392648189590319
    dy_mm: 1.3019928036343107
    yaw_deg: -0.6081805498983064
  swing_mm: 3.7167994727473435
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
  direction_deg: 141.169
  chromosome:
  - ba2b5c7611a8dc9d4d3c89c95d6e97
  dx_mm: -8.86961528578244
  dy_mm: 7.139222876393079
  yaw_deg: -2.078500744278249
  fitness: 4.118578250179015
  from_initial:
    dx_mm: -9.020508442512975
    dy_mm: 7.4973673728404675
    yaw_deg: -1.9924726776863309
  swing_mm: 7.3578483385387985
- kind: translation
  direction_deg: 133.884
  chromosome:
  - be2b5c7613a8dc9d4d3c89c95d6e97
  dx_mm: -8.63666553760751
  dy_mm: 8.979844241725687
  yaw_deg: 1.5742624588118324
  fitness: 3.049609585902907
  from_initial:
    dx_mm: -8.409230690344572
    dy_mm: 9.50132869722518
    yaw_deg: 1.2058588989602297
  swing_mm: 6.9535071263053965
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
  direction_deg: 126.403
  chromosome:
  - 0376b95b45399546616f559cb55431
  dx_mm: -9.320746743141445
  dy_mm: 12.641178673029955
  yaw_deg: -0.48269040317747053
  fitness: 2.944225170322824
  from_initial:
    dx_mm: -9.477664020366818
    dy_mm: 11.757223551703255
    yaw_deg: -0.47333205435481757
  swing_mm: 2.590969676892995
- kind: translation
  direction_deg: 119.707
  chromosome:
  - f0aa8203f139f65fa788b2c383cc9a
  dx_mm: -8.673275068714432
  dy_mm: 15.201781149694387
  yaw_deg: 2.523741926830449
  fitness: 2.7931416461089977
  from_initial:
    dx_mm: -8.8528383010318
    dy_mm: 14.572563647622363
    yaw_deg: 2.4747770147109645
  swing_mm: 2.072589820529963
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
  direction_deg: 113.009
  chromosome:
  - f0aa8403e229f46f9787b1e183db9c
  dx_mm: -8.395064194566896
  dy_mm: 19.76874682502206
  yaw_deg: 2.8939118796687877
  fitness: 2.5378575508282815
  from_initial:
    dx_mm: -8.320622279435534
    dy_mm: 19.237414349812973
    yaw_deg: 3.0356137890010673
  swing_mm: 2.2708177973745793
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
  direction_deg: 112.282
  chromosome:
  - f0aa9302e11af66f9287c0e283cd9c
  dx_mm: -9.66939736325617
  dy_mm: 23.597501658358382
  yaw_deg: 4.137517941253735
  fitness: 3.693880541624479
  from_initial:
    dx_mm: -10.099036245462536
    dy_mm: 23.508903972285474
    yaw_deg: 4.319314322708988
  swing_mm: 3.975288236028837
- kind: translation
  direction_deg: 108.111
  chromosome:
  - f0ab7503f129f5ee8787b2e2a3dd8d
  dx_mm: -8.096528744630026
  dy_mm: 24.755177450560424
  yaw_deg: 3.319287645062471
  fitness: 6.161707402942453
  from_initial:
    dx_mm: -8.93338810046924
    dy_mm: 23.794342960827326
    yaw_deg: 3.162868351123523
  swing_mm: 5.57614649422792
- kind: translation
  direction_deg: 109.057
  chromosome:
  - 884e7c099268fd0e950f567d7c3364
  dx_mm: -9.260445066390918
  dy_mm: 26.80771153563412
  yaw_deg: -3.093940199917559
  fitness: 5.370807119041013
  from_initial:
    dx_mm: -9.503336868960933
    dy_mm: 27.959388763211322
    yaw_deg: -3.4964735568647822
  swing_mm: 6.497165480501043
- kind: translation
  direction_deg: 106.06
  chromosome:
  - f0aa9403e01aed5d8086d064a3de7c
  dx_mm: -8.274295574227187
  dy_mm: 28.74267144323099
  yaw_deg: 2.8379113495838286
  fitness: 4.748574871252584
  from_initial:
    dx_mm: -8.47639576775749
    dy_mm: 29.315636591502972
    yaw_deg: 2.5900214099614227
  swing_mm: 6.341163109941441
- kind: translation
  direction_deg: 106.377
  chromosome:
  - 7a2f9b12927ffc1ee50f556b5c2183
  dx_mm: -9.997655719695913
  dy_mm: 34.0187417948397
  yaw_deg: -1.9073813710244845
  fitness: 5.845884984675895
  from_initial:
    dx_mm: -10.278653616649953
    dy_mm: 33.27720127281883
    yaw_deg: -2.085619465858238
  swing_mm: 6.8919289746937284
- kind: translation
  direction_deg: 259.34
  chromosome:
  - 44b9547c2a64563f3884040d7d87f4
  - 44b9517c2a64563a38cc039d61b390
  dx_mm: -7.13791372565735
  dy_mm: -37.91993355594727
  yaw_deg: -1.7495459568668599
  fitness: 6.508229750214739
  from_initial:
    dx_mm: -6.102446493476951
    dy_mm: -38.02986847619835
    yaw_deg: -1.5126041277429205
  swing_mm: 4.827952053182162
- kind: translation
  direction_deg: 259.677
  chromosome:
  - 44b9547c2a64563f3884040d7d87f4
  - 44b9517c2a24563a38cc039d61b390
  dx_mm: -6.298582017238976
  dy_mm: -34.578903289449606
  yaw_deg: -1.6569903040978824
  fitness: 6.714030057576392
  from_initial:
    dx_mm: -4.515744598753339
    dy_mm: -35.16934661373819
    yaw_deg: -1.878317770656192
  swing_mm: 4.959080740716079
- kind: translation
  direction_deg: 256.633
  chromosome:
  - 0f556f5d2107896f521ab27dfe1af1
  dx_mm: -6.553733233945124
  dy_mm: -27.579809343909076
  yaw_deg: -4.375501312171398
  fitness: 6.240645090265132
  from_initial:
    dx_mm: -7.377449552812426
    dy_mm: -27.427364681143526
    yaw_deg: -4.537544954372388
  swing_mm: 12.64839571441787
- kind: translation
  direction_deg: 252.842
  chromosome:
  - 86b5e283cda9f0aa8603e129f66f96
  dx_mm: -7.631124157979313
  dy_mm: -24.71688571746601
  yaw_deg: 3.979858405088497
  fitness: 3.538224030163458
  from_initial:
    dx_mm: -7.628641552031889
    dy_mm: -25.109047889401346
    yaw_deg: 3.8833642182526087
  swing_mm: 5.545588628622132
- kind: translation
  direction_deg: 253.167
  chromosome:
  - 87b1e183dbdcf0aa8403e129f46e97
  dx_mm: -6.703496739532609
  dy_mm: -22.15700285457255
  yaw_deg: 4.263555728908937
  fitness: 6.242489417688941
  from_initial:
    dx_mm: -6.7967392112503715
    dy_mm: -21.72282616757302
    yaw_deg: 4.070072498491205
  swing_mm: 5.610039984574667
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
  direction_deg: 250.047
  chromosome:
  - ed5c47956d7d167b24c741585b5a7d
  dx_mm: -6.304899808962439
  dy_mm: -17.367026238921724
  yaw_deg: 1.2329126962534298
  fitness: 2.789900681192523
  from_initial:
    dx_mm: -3.5266179995162137
    dy_mm: -16.24148008354349
    yaw_deg: -0.17866794104899636
  swing_mm: 2.311431310808812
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
  direction_deg: 235.397
  chromosome:
  - fc89464aabce90aa636a999ea4bac6
  dx_mm: -7.805447607621917
  dy_mm: -11.313539597956346
  yaw_deg: -0.3664891059852365
  fitness: 2.4144991613326874
  from_initial:
    dx_mm: -8.350327053392041
    dy_mm: -11.482887640419722
    yaw_deg: -0.5276075486361368
  swing_mm: 2.6282580062286907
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
  direction_deg: 230.345
  chromosome:
  - e975de6a829216b289a5b78127bda4
  dx_mm: -6.195750099910136
  dy_mm: -7.474650256777532
  yaw_deg: -1.3092862605395212
  fitness: 4.250033964153765
  from_initial:
    dx_mm: -5.4190325464056155
    dy_mm: -7.907609078040532
    yaw_deg: -1.7061058850412791
  swing_mm: 5.112397879340928
- kind: translation
  direction_deg: 208.339
  chromosome:
  - 83cc9bf0aa8a23f219a65f6687b2c4
  dx_mm: -7.722208103912308
  dy_mm: -4.164731498507692
  yaw_deg: 2.094718385798415
  fitness: 3.306343850894483
  from_initial:
    dx_mm: -7.188860136096023
    dy_mm: -4.338442266571008
    yaw_deg: 1.6609401737293514
  swing_mm: 5.150977812198862
- kind: translation
  direction_deg: 203.215
  chromosome:
  - 0f448d8c2454877a3e2c9b3efe0797
  dx_mm: -6.913907242599729
  dy_mm: -2.965418757548963
  yaw_deg: -2.5641943793315285
  fitness: 5.088228581281598
  from_initial:
    dx_mm: -7.216134275536149
    dy_mm: -3.334349902167783
    yaw_deg: -2.699526764497133
  swing_mm: 9.284355251921788
- kind: translation
  direction_deg: 183.986
  chromosome:
  - 4d6e9abe2b5c6603aadc8d4c3c89c8
  dx_mm: -6.335548497975435
  dy_mm: -0.4414272334029483
  yaw_deg: 0.8572400454793735
  fitness: 6.333181744615008
  from_initial:
    dx_mm: -7.683570236185734
    dy_mm: -0.7357218611668044
    yaw_deg: 0.5509140345942992
  swing_mm: 7.531415706271344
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
  direction_deg: 162.81
  chromosome:
  - f0bb7211e02cd365c06805c173db9b
  dx_mm: -7.674418777116893
  dy_mm: 2.3741375784611725
  yaw_deg: 4.931674559742948
  fitness: 6.400695499289762
  from_initial:
    dx_mm: -7.918543157982461
    dy_mm: 1.9774394135384536
    yaw_deg: 4.79552652844668
  swing_mm: 6.262162326289484
- kind: translation
  direction_deg: 151.704
  chromosome:
  - f08a8403d129a66f8787b1e283cb9c
  dx_mm: -7.474334787008782
  dy_mm: 4.023843032359282
  yaw_deg: 1.4598311121207512
  fitness: 3.824039173909294
  from_initial:
    dx_mm: -7.963023580740417
    dy_mm: 4.309448401396548
    yaw_deg: 1.6760858770289653
  swing_mm: 3.851568632665607
- kind: translation
  direction_deg: 136.175
  chromosome:
  - e370c6795944e24d20ff708d9470e0
  dx_mm: -6.460774625209572
  dy_mm: 6.201180161927569
  yaw_deg: -2.8473069341107706
  fitness: 3.25066003835175
  from_initial:
    dx_mm: -5.427221499597213
    dy_mm: 5.5039075332995395
    yaw_deg: -2.5945347709552267
  swing_mm: 9.43147946924164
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
  direction_deg: 109.002
  chromosome:
  - f0ab7503f129f5fe838792e2a3d58d
  dx_mm: -7.388519054919074
  dy_mm: 21.455374752001653
  yaw_deg: 3.0549959962222055
  fitness: 3.965147676148148
  from_initial:
    dx_mm: -7.392479643455391
    dy_mm: 21.503862441876908
    yaw_deg: 2.5844960629766236
  swing_mm: 3.7167425091278368
- kind: translation
  direction_deg: 104.035
  chromosome:
  - 884e3c099268fd0eb50f567d7c3364
  dx_mm: -6.286453088491092
  dy_mm: 25.148425422069124
  yaw_deg: -3.1923562360915274
  fitness: 3.6813146409421833
  from_initial:
    dx_mm: -6.588862699401775
    dy_mm: 25.706636347968146
    yaw_deg: -3.4647210185139636
  swing_mm: 5.875892883484564
- kind: translation
  direction_deg: 106.848
  chromosome:
  - 422b47bc48c97037ae96afcd3ddb27
  - f0bb7301e028f35fb58875c473dcba
  dx_mm: -7.910533362985735
  dy_mm: 26.12253607227875
  yaw_deg: 2.997793829183665
  fitness: 9.916082836355267
  from_initial:
    dx_mm: -9.847562276743952
    dy_mm: 28.24429473195137
    yaw_deg: 3.2373567117478603
  swing_mm: 6.697615982420709
- kind: translation
  direction_deg: 105.754
  chromosome:
  - f0aa9403e11aed6d8086d064a3de7c
  dx_mm: -7.975535989940409
  dy_mm: 28.272176150633346
  yaw_deg: 2.5260545077134857
  fitness: 4.445273396434216
  from_initial:
    dx_mm: -8.72441482917287
    dy_mm: 28.97746223989581
    yaw_deg: 2.5304621048283753
  swing_mm: 6.871948179988583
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
  direction_deg: 261.375
  chromosome:
  - c3f543655d7392ae69c690122f81f8
  - 57f50b656ce18aaa4bc6a2102f812b
  dx_mm: -5.71671192252529
  dy_mm: -37.687696212739226
  yaw_deg: -0.7308136851919855
  fitness: 13.949687445731053
  from_initial:
    dx_mm: -6.197585011984855
    dy_mm: -38.51011161598466
    yaw_deg: -0.9752344025233195
  swing_mm: 12.578861536794548
- kind: translation
  direction_deg: 261.277
  chromosome:
  - 44b9547c2a64563f3884040d7d87f4
  - 44b9517c2a64563a38cc1ede10ab39
  dx_mm: -4.786013152237583
  dy_mm: -31.193946963256202
  yaw_deg: 1.4636135033748836
  fitness: 7.336262805667502
  from_initial:
    dx_mm: -6.744101630200598
    dy_mm: -29.018891516591033
    yaw_deg: 1.0195324549136444
  swing_mm: 5.656567240529651
- kind: translation
  direction_deg: 259.821
  chromosome:
  - 86d1cd95ff3ce2abac03e01cff7d00
  dx_mm: -5.143157125920926
  dy_mm: -28.6434872202545
  yaw_deg: 6.237882161710501
  fitness: 5.835969163342097
  from_initial:
    dx_mm: -4.9793191541982
    dy_mm: -28.397568407145783
    yaw_deg: 6.08215026346526
  swing_mm: 12.314122191170727
- kind: translation
  direction_deg: 261.558
  chromosome:
  - 5b885467cd148bb362160796e5f9fc
  dx_mm: -4.058539868050568
  dy_mm: -27.34564314051002
  yaw_deg: 2.1313370705168158
  fitness: 5.1370675852417245
  from_initial:
    dx_mm: -4.243707507527917
    dy_mm: -26.97350187935413
    yaw_deg: 2.006060123038224
  swing_mm: 5.878601082921832
- kind: translation
  direction_deg: 260.663
  chromosome:
  - 77b1e283db9cf0aa8403e129f46f97
  dx_mm: -4.139823104183561
  dy_mm: -25.17824829817922
  yaw_deg: 4.921821229557805
  fitness: 4.827196252724046
  from_initial:
    dx_mm: -4.6713388334710615
    dy_mm: -25.47504560391279
    yaw_deg: 4.774278471295191
  swing_mm: 4.126696513295315
- kind: translation
  direction_deg: 259.492
  chromosome:
  - 87b2c383cc9af0aa8202f139f65fa6
  dx_mm: -4.145627788625415
  dy_mm: -22.349786259097215
  yaw_deg: 3.2472994167934788
  fitness: 2.183600808880707
  from_initial:
    dx_mm: -4.26017319139332
    dy_mm: -22.426156413920218
    yaw_deg: 3.0187972822521494
  swing_mm: 2.163589190345903
- kind: translation
  direction_deg: 255.882
  chromosome:
  - 86b5e283cda9f1aa8603e129f66f96
  dx_mm: -5.274901272711306
  dy_mm: -20.971945732432133
  yaw_deg: 4.340493496288168
  fitness: 3.682919153852982
  from_initial:
    dx_mm: -5.242376991256492
    dy_mm: -20.880627264281248
    yaw_deg: 4.1816384295004605
  swing_mm: 6.198365000427329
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
  direction_deg: 255.696
  chromosome:
  - 7c31e382da8cf0aa9503f049f66e87
  dx_mm: -4.165430851452319
  dy_mm: -16.33723354275015
  yaw_deg: 3.853638961326883
  fitness: 3.252912153435135
  from_initial:
    dx_mm: -4.6497310650269466
    dy_mm: -16.797183450967225
    yaw_deg: 3.5505653769845065
  swing_mm: 11.515419071925894
- kind: translation
  direction_deg: 254.41
  chromosome:
  - ed5d27956e7d149a25d741595b587d
  dx_mm: -4.0130731172346294
  dy_mm: -14.382726454169381
  yaw_deg: 0.2744073760234137
  fitness: 4.156149655109455
  from_initial:
    dx_mm: -4.32569113215428
    dy_mm: -13.627544764375964
    yaw_deg: 0.03777297722262926
  swing_mm: 3.8510266467630396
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
  direction_deg: 249.132
  chromosome:
  - e975de6a829216b289a4a78127bda4
  dx_mm: -4.464328411281718
  dy_mm: -11.71030746005667
  yaw_deg: -0.8826251936235463
  fitness: 2.2702266772370296
  from_initial:
    dx_mm: -4.447302861453737
    dy_mm: -11.921803036777971
    yaw_deg: -0.9797927043763482
  swing_mm: 2.2947561926608455
- kind: translation
  direction_deg: 236.953
  chromosome:
  - 0f557b7c3462764e1d099078dc1ed6
  dx_mm: -5.686299423238967
  dy_mm: -8.740489931598196
  yaw_deg: -1.291974134753517
  fitness: 3.6789597689947398
  from_initial:
    dx_mm: -5.778039005863804
    dy_mm: -7.629442092221486
    yaw_deg: -1.5499949728185112
  swing_mm: 6.315199676809983
- kind: translation
  direction_deg: 238.723
  chromosome:
  - fd5d27956d7d367a44dc61685b589d
  dx_mm: -4.742210977667938
  dy_mm: -7.8065284713817285
  yaw_deg: -1.3570058626524197
  fitness: 5.633720845703108
  from_initial:
    dx_mm: -5.591982513389244
    dy_mm: -8.444846891622678
    yaw_deg: -1.5206603807434365
  swing_mm: 8.593362954568352
- kind: translation
  direction_deg: 225.511
  chromosome:
  - ec60ae2ebd29627284e33ae16d29bb
  dx_mm: -5.440513782681975
  dy_mm: -5.538415557318435
  yaw_deg: -0.1404369825961215
  fitness: 3.4249862075123905
  from_initial:
    dx_mm: -5.376595442561258
    dy_mm: -5.7639025644653445
    yaw_deg: -0.19659737612184802
  swing_mm: 10.819874983202228
- kind: translation
  direction_deg: 214.313
  chromosome:
  - 83ccacf0bb7205e018d465b38885c2
  dx_mm: -5.498013199802898
  dy_mm: -3.7522604870724354
  yaw_deg: 1.8228784529226054
  fitness: 3.6822129219011464
  from_initial:
    dx_mm: -6.472287432013656
    dy_mm: -4.24813824660622
    yaw_deg: 1.575212104968364
  swing_mm: 7.7132161498836505
- kind: translation
  direction_deg: 187.444
  chromosome:
  - f35e958a75c384dbbbf0bb7301e030
  - 8e5251c78d174aee2e34aba60bc40f
  dx_mm: -5.4930889910635665
  dy_mm: -0.7177606418866607
  yaw_deg: 4.980672279016357
  fitness: 29.911876152604894
  from_initial:
    dx_mm: -6.042036056688312
    dy_mm: 1.6650141686090312
    yaw_deg: 5.016490143297053
  swing_mm: 54.52449995187581
- kind: translation
  direction_deg: 177.01
  chromosome:
  - 7c2562784d1c0a9168dc0ed60d548a
  dx_mm: -5.708621419927322
  dy_mm: 0.2981304584029825
  yaw_deg: -0.881531675000057
  fitness: 3.5379570861078284
  from_initial:
    dx_mm: -5.7415542556621
    dy_mm: 0.1827815559998627
    yaw_deg: -1.007503308031315
  swing_mm: 5.950493389447358
- kind: translation
  direction_deg: 151.673
  chromosome:
  - 0b448d8c2464877a3e2c9b3fee1f97
  dx_mm: -5.087459190587154
  dy_mm: 2.742402415498563
  yaw_deg: -0.9223907265540536
  fitness: 2.6243877914512983
  from_initial:
    dx_mm: -5.010321478600669
    dy_mm: 2.767722000354649
    yaw_deg: -1.059822572736868
  swing_mm: 2.3729438452989235
- kind: translation
  direction_deg: 136.456
  chromosome:
  - 139f5192d6441dc50e958d7bd142d6
  dx_mm: -4.970990948720472
  dy_mm: 4.72451414022524
  yaw_deg: 0.7678314873650351
  fitness: 9.803546605160427
  from_initial:
    dx_mm: -4.174012750138774
    dy_mm: 3.7593761227661577
    yaw_deg: 0.7573573645594763
  swing_mm: 14.997414097752758
- kind: translation
  direction_deg: 126.41
  chromosome:
  - f370c6795854e24d04ef708d947064
  dx_mm: -5.631861955351116
  dy_mm: 7.635982450529057
  yaw_deg: -2.6125858707970453
  fitness: 2.8562424630767698
  from_initial:
    dx_mm: -5.858592157121875
    dy_mm: 7.592128089215434
    yaw_deg: -2.649225939392712
  swing_mm: 7.59845226741079
- kind: translation
  direction_deg: 123.937
  chromosome:
  - f370c6795854e24d04ef708d947063
  dx_mm: -5.423031369803445
  dy_mm: 8.059037858980393
  yaw_deg: -2.4318381485440277
  fitness: 3.1658811385491314
  from_initial:
    dx_mm: -5.46299987677578
    dy_mm: 7.660817146542438
    yaw_deg: -2.5227250727107178
  swing_mm: 6.999500537662621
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
  direction_deg: 108.317
  chromosome:
  - f0aa8403e229f46f978a394f09142a
  dx_mm: -4.442656068718545
  dy_mm: 13.420074687352129
  yaw_deg: 0.5283840961009414
  fitness: 10.173434238050287
  from_initial:
    dx_mm: -4.120993767310255
    dy_mm: 13.212386441218344
    yaw_deg: 0.7411000340502606
  swing_mm: 22.29179856526369
- kind: translation
  direction_deg: 105.334
  chromosome:
  - 883e3c099268fd0cb70f567d7c3324
  dx_mm: -4.14988295139539
  dy_mm: 15.133841115285762
  yaw_deg: -2.6866170891022696
  fitness: 3.462297642967193
  from_initial:
    dx_mm: -4.688755985976544
    dy_mm: 16.03191051829295
    yaw_deg: -2.8686340753195485
  swing_mm: 7.9238626910863745
- kind: translation
  direction_deg: 107.228
  chromosome:
  - f4aa1403e11aed6d8085d064a3de7c
  dx_mm: -5.153518189307967
  dy_mm: 16.6197733717793
  yaw_deg: -0.22691706575937837
  fitness: 4.288446191094641
  from_initial:
    dx_mm: -5.299485962614804
    dy_mm: 15.930684137523455
    yaw_deg: -0.7247152251630519
  swing_mm: 7.962455282723284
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
  direction_deg: 101.325
  chromosome:
  - 784d1c0a9178fc1ed60f557b7c2463
  dx_mm: -4.168616607892384
  dy_mm: 20.815003163401798
  yaw_deg: -2.7803614824519407
  fitness: 3.662974545038115
  from_initial:
    dx_mm: -3.915670052755567
    dy_mm: 21.29139391725917
    yaw_deg: -3.017040055400116
  swing_mm: 3.12809803560689
- kind: translation
  direction_deg: 101.123
  chromosome:
  - 44b9547c2a645639e283db9df574e6
  - ebe321e788823cf33060f473755de0
  dx_mm: -4.49014958394571
  dy_mm: 22.837866077694915
  yaw_deg: -0.19736823272814968
  fitness: 54.40513519100508
  from_initial:
    dx_mm: -4.191367280010867
    dy_mm: 22.911811577004734
    yaw_deg: -0.5882996630510977
  swing_mm: 64.19354812939429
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
  direction_deg: 101.057
  chromosome:
  - 884e3c0292e9fd0eb50f548eb54421
  dx_mm: -5.218081284891854
  dy_mm: 26.70291908975338
  yaw_deg: -4.203167115005389
  fitness: 1.820517679108507
  from_initial:
    dx_mm: -5.795289239307313
    dy_mm: 28.973421269370867
    yaw_deg: -4.272584800054518
  swing_mm: 11.781078608634735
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
  direction_deg: 264.065
  chromosome:
  - 85c6b086cffef0bad403e118f6ebf5
  dx_mm: -3.3933675115356063
  dy_mm: -32.64179734678061
  yaw_deg: 4.998305235315762
  fitness: 5.578666862564409
  from_initial:
    dx_mm: -3.6619901224702764
    dy_mm: -32.12681578786935
    yaw_deg: 5.0185190059151115
  swing_mm: 10.022437033880413
- kind: translation
  direction_deg: 264.295
  chromosome:
  - 44b9547c2a64563f3884040d7c87f4
  - 45b9517c2a60563a38cc1ede10ab39
  dx_mm: -3.1657544434228306
  dy_mm: -31.690809110295064
  yaw_deg: 2.5761118974114803
  fitness: 10.750059842355288
  from_initial:
    dx_mm: -4.418583498129587
    dy_mm: -31.181620263665916
    yaw_deg: 2.1763121266965766
  swing_mm: 9.609319771048341
- kind: translation
  direction_deg: 265.31
  chromosome:
  - 3e1dad0662b8bf41a686faceb4067f
  dx_mm: -2.39887326204644
  dy_mm: -29.23857030355712
  yaw_deg: -1.9917101856512702
  fitness: 14.322105876711662
  from_initial:
    dx_mm: -2.7020469265454032
    dy_mm: -29.93622424437523
    yaw_deg: -1.8357766961201505
  swing_mm: 34.04045177727437
- kind: translation
  direction_deg: 261.686
  chromosome:
  - 87b1c383cc9af0aa8200f139fe5f26
  dx_mm: -3.8009606940324705
  dy_mm: -26.009496917204338
  yaw_deg: 3.6484131189749913
  fitness: 3.474109555880122
  from_initial:
    dx_mm: -3.7820847297523406
    dy_mm: -25.75026519504946
    yaw_deg: 3.4281886187393495
  swing_mm: 3.5564202012914583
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
  direction_deg: 256.207
  chromosome:
  - ed5d27956d7d149a25d741595b587d
  dx_mm: -3.7872345654623647
  dy_mm: -15.426877234238727
  yaw_deg: 0.5527141251122417
  fitness: 3.092789615304396
  from_initial:
    dx_mm: -3.0262306157753187
    dy_mm: -14.801003221222539
    yaw_deg: -0.024033970182794902
  swing_mm: 2.437310275769658
- kind: translation
  direction_deg: 256.307
  chromosome:
  - e94d76957d6d168a21d8425b5b587e
  dx_mm: -2.9859901614657316
  dy_mm: -12.25566192717867
  yaw_deg: 1.151987942244866
  fitness: 2.444409562740775
  from_initial:
    dx_mm: -3.4095165651566375
    dy_mm: -12.258999764873396
    yaw_deg: 0.9797932794000197
  swing_mm: 2.392420645144266
- kind: translation
  direction_deg: 250.944
  chromosome:
  - e94d76958d6d168a21d8425b5b587e
  dx_mm: -3.872403405100039
  dy_mm: -11.210431810562751
  yaw_deg: 0.22071880028793597
  fitness: 2.6425585438427333
  from_initial:
    dx_mm: -4.854009610352674
    dy_mm: -11.14801524574012
    yaw_deg: -0.06981484799075338
  swing_mm: 2.430819156335765
- kind: translation
  direction_deg: 248.818
  chromosome:
  - e975de6b829216b299a4c2d127bca4
  dx_mm: -3.826485563520719
  dy_mm: -9.87447993037691
  yaw_deg: -0.45618448010784146
  fitness: 2.267808975417306
  from_initial:
    dx_mm: -3.7644784068166337
    dy_mm: -10.017128985105568
    yaw_deg: -0.49365102450093623
  swing_mm: 2.8203157247810213
- kind: translation
  direction_deg: 245.26
  chromosome:
  - f9559f6a829216b299a4c3d127bca4
  dx_mm: -3.5768887006754833
  dy_mm: -7.762600960088138
  yaw_deg: -0.34596736922486976
  fitness: 3.029762793722537
  from_initial:
    dx_mm: -3.4797387248826985
    dy_mm: -7.980796354364585
    yaw_deg: -0.3136668385555355
  swing_mm: 5.3431743596316235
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
  direction_deg: 131.292
  chromosome:
  - e360c2795944e24d20fe708d9470a0
  dx_mm: -3.421887160528131
  dy_mm: 3.896100337283464
  yaw_deg: -1.9490510892688993
  fitness: 3.7120029591320134
  from_initial:
    dx_mm: -2.733149784826767
    dy_mm: 2.857499798807895
    yaw_deg: -1.3761906074212904
  swing_mm: 11.267120627031375
- kind: translation
  direction_deg: 132.355
  chromosome:
  - f08a8403d129f66f8787b1e283cb9c
  dx_mm: -3.7602038909623214
  dy_mm: 4.124472266878079
  yaw_deg: 0.12843895611733472
  fitness: 3.110986047957324
  from_initial:
    dx_mm: -3.767506838768181
    dy_mm: 4.214228717425976
    yaw_deg: 0.13298644656574396
  swing_mm: 4.694220734149373
- kind: translation
  direction_deg: 118.673
  chromosome:
  - e360c2785944e24d20fe708d9470a0
  dx_mm: -3.7337059785212547
  dy_mm: 6.8273176788618235
  yaw_deg: -1.4968425666288456
  fitness: 3.368128784570056
  from_initial:
    dx_mm: 0.9642275698305929
    dy_mm: 6.107948302814981
    yaw_deg: 0.5481550532087511
  swing_mm: 8.701495034228412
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
  direction_deg: 98.868
  chromosome:
  - 684e1d099077fc1eb50f557b7c3472
  dx_mm: -2.0828657772856842
  dy_mm: 13.34978282900829
  yaw_deg: -1.9746162770096078
  fitness: 2.8213791798377317
  from_initial:
    dx_mm: -3.208488460375592
    dy_mm: 9.857083689083002
    yaw_deg: -1.5759678434122186
  swing_mm: 2.9570300380791417
- kind: translation
  direction_deg: 102.284
  chromosome:
  - 149a25d741595b587ded5d27956d0f
  dx_mm: -3.361311255578132
  dy_mm: 15.437478265801719
  yaw_deg: 1.9424014068545155
  fitness: 3.4401651916420684
  from_initial:
    dx_mm: -3.373082522898281
    dy_mm: 15.710785037243582
    yaw_deg: 1.5912620292019932
  swing_mm: 3.1670292918245937
- kind: translation
  direction_deg: 101.638
  chromosome:
  - a4baf51352c1a9fc6733d2a4a29069
  dx_mm: -3.556064854594902
  dy_mm: 17.265077010643054
  yaw_deg: 0.8785020149651145
  fitness: 5.201607016036725
  from_initial:
    dx_mm: -4.109901986064997
    dy_mm: 16.209560279973722
    yaw_deg: 0.6845624158587158
  swing_mm: 9.909178106281399
- kind: translation
  direction_deg: 98.048
  chromosome:
  - 784d1c0a9178fc0ed60f54897c2462
  dx_mm: -2.7386166758586485
  dy_mm: 19.368426605626176
  yaw_deg: -2.5775779637668883
  fitness: 1.9301011606058882
  from_initial:
    dx_mm: -2.7696064874019704
    dy_mm: 19.440425850412474
    yaw_deg: -2.639033996270843
  swing_mm: 3.300687603663809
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
  direction_deg: 96.693
  chromosome:
  - 777a3c0ca35afe1fe70f548d7c2444
  dx_mm: -3.4340142590478737
  dy_mm: 29.262859096169688
  yaw_deg: -4.95566295773836
  fitness: 5.8710900814020786
  from_initial:
    dx_mm: -3.2424298117432806
    dy_mm: 29.22693239602571
    yaw_deg: -5.170939719880744
  swing_mm: 5.3197406737076935
- kind: translation
  direction_deg: 95.362
  chromosome:
  - 0f447e8b2463778a4c0b9c0b656be1
  - 8aaa4bc6b2102f810b53f54b6764e1
  dx_mm: -2.904845504872435
  dy_mm: 30.948500385134324
  yaw_deg: -4.606525658629151
  fitness: 26.854751440763362
  from_initial:
    dx_mm: -2.9842334655650333
    dy_mm: 31.40913411990829
    yaw_deg: -4.843754577559654
  swing_mm: 24.836302721442003
- kind: translation
  direction_deg: 95.649
  chromosome:
  - 5ed62fca2408bc213fb50aa23060b4
  - f0aa9503f149f65e16a818f5ea113a
  dx_mm: -3.212894159285077
  dy_mm: 32.4804069210226
  yaw_deg: 6.819728111898298
  fitness: 38.0689821612866
  from_initial:
    dx_mm: -5.458722967678602
    dy_mm: 39.82723867946813
    yaw_deg: 8.593494550255057
  swing_mm: 37.6988445600183
- kind: translation
  direction_deg: 95.752
  chromosome:
  - 6f56cca564351376b84b4509944651
  - 3d249127cd843cb8d2dc5b3de5a2c2
  dx_mm: -3.9023606461531335
  dy_mm: 38.742112458341154
  yaw_deg: -6.1449014974355105
  fitness: 44.39740208952353
  from_initial:
    dx_mm: -3.6635451686169653
    dy_mm: 38.44474926286144
    yaw_deg: -6.21803701399204
  swing_mm: 46.11291648350055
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
  direction_deg: 268.407
  chromosome:
  - 5b885767cd058bb762160792e5f9fc
  dx_mm: -0.979499118746574
  dy_mm: -35.22674484765318
  yaw_deg: 4.344294939587799
  fitness: 3.369490526741883
  from_initial:
    dx_mm: -1.054485184009672
    dy_mm: -35.24828636887879
    yaw_deg: 4.220604020505888
  swing_mm: 5.6252211597966095
- kind: translation
  direction_deg: 268.448
  chromosome:
  - 8875b37bda9cf0bc8300e108f563f1
  dx_mm: -0.9052039058363488
  dy_mm: -33.40583831961493
  yaw_deg: 7.9630080669150916
  fitness: 11.136643160562357
  from_initial:
    dx_mm: -0.6859686706910906
    dy_mm: -33.347820440713456
    yaw_deg: 7.809160189808096
  swing_mm: 11.452063644317771
- kind: translation
  direction_deg: 268.899
  chromosome:
  - 88759373da9cf0bc8100e108f5de7c
  dx_mm: -0.613680167935281
  dy_mm: -31.924458630070394
  yaw_deg: 5.9474514261756015
  fitness: 6.802593958969246
  from_initial:
    dx_mm: -0.9060696146782182
    dy_mm: -31.940419859165694
    yaw_deg: 5.8237118596242174
  swing_mm: 6.710783336916286
- kind: translation
  direction_deg: 269.282
  chromosome:
  - 8885b384db9cf0bb8101e11af563f2
  dx_mm: -0.36072659266247226
  dy_mm: -28.799636672590005
  yaw_deg: 5.944549151429837
  fitness: 4.685109634487665
  from_initial:
    dx_mm: -0.33411139448474086
    dy_mm: -29.4301469407204
    yaw_deg: 6.156961130784742
  swing_mm: 3.853437167059283
- kind: translation
  direction_deg: 266.255
  chromosome:
  - 87b1e283cb9df0ab8301e119f66e87
  dx_mm: -1.781110295916016
  dy_mm: -27.211676267753393
  yaw_deg: 5.3870979842928675
  fitness: 3.1747413400575795
  from_initial:
    dx_mm: -1.8620554136768028
    dy_mm: -27.153801989590207
    yaw_deg: 5.196974100468614
  swing_mm: 2.8363934976806013
- kind: translation
  direction_deg: 265.89
  chromosome:
  - 87b2c383cc9af0aa8202f139fe5fa6
  dx_mm: -1.765926868676648
  dy_mm: -24.578715539255054
  yaw_deg: 3.4538757639638598
  fitness: 3.375613561692864
  from_initial:
    dx_mm: -1.4982638408024378
    dy_mm: -24.155024312479732
    yaw_deg: 3.658185605273381
  swing_mm: 3.9992939136333185
- kind: translation
  direction_deg: 267.967
  chromosome:
  - 9b9d6bd154b601be7592c4440fc43f
  dx_mm: -0.7819076553038944
  dy_mm: -22.03031029103211
  yaw_deg: 1.6778022477930397
  fitness: 7.4396105460695425
  from_initial:
    dx_mm: -1.0664435963418697
    dy_mm: -22.14899808085634
    yaw_deg: 1.3884209161928447
  swing_mm: 13.297920689732752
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
  direction_deg: 266.056
  chromosome:
  - 0f557c783453683c1c099068fc1ed6
  dx_mm: -1.1116561341622808
  dy_mm: -16.123955362050072
  yaw_deg: -1.6560938951205482
  fitness: 9.730207938670137
  from_initial:
    dx_mm: -1.3341173390101393
    dy_mm: -15.978500899710784
    yaw_deg: -1.7624836044868377
  swing_mm: 9.452628478897191
- kind: translation
  direction_deg: 262.161
  chromosome:
  - 87bae283db9df0ab8513f129f56f89
  dx_mm: -1.9801798742245444
  dy_mm: -14.383333834692086
  yaw_deg: 2.3517373677810314
  fitness: 4.279143988369717
  from_initial:
    dx_mm: -1.684958182751476
    dy_mm: -13.81063467338952
    yaw_deg: 2.075137909422146
  swing_mm: 5.044494346492738
- kind: translation
  direction_deg: 262.665
  chromosome:
  - 0f556f4d2207894f521ab27df60ae6
  dx_mm: -1.7142129201074343
  dy_mm: -13.317517819261843
  yaw_deg: -1.2737313549929454
  fitness: 6.12926698824124
  from_initial:
    dx_mm: -2.5568009989474594
    dy_mm: -13.32004465012003
    yaw_deg: -1.651339159838321
  swing_mm: 14.436724406703428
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
  direction_deg: 261.353
  chromosome:
  - e977de6b809216f099a4c2d127bca4
  dx_mm: -1.2520846285264602
  dy_mm: -8.233472418855804
  yaw_deg: -0.9086921802954897
  fitness: 3.996217921208643
  from_initial:
    dx_mm: -0.7072655186878912
    dy_mm: -6.1129923179100505
    yaw_deg: -0.7566597566510767
  swing_mm: 5.932845268302181
- kind: translation
  direction_deg: 259.962
  chromosome:
  - f9459f6a829216b299a4c3d127bca4
  dx_mm: -1.3080696909120717
  dy_mm: -7.3894848562802755
  yaw_deg: -0.7264283985030064
  fitness: 3.8321181766213765
  from_initial:
    dx_mm: -1.0457119812167615
    dy_mm: -7.663350912373842
    yaw_deg: -0.897448280412242
  swing_mm: 5.604866798284698
- kind: translation
  direction_deg: 264.526
  chromosome:
  - a955da6a839616b699a5a68127bda4
  dx_mm: -0.5055949647682225
  dy_mm: -5.275890116923147
  yaw_deg: 0.8565672682076317
  fitness: 6.961614203728639
  from_initial:
    dx_mm: 0.5081482776953788
    dy_mm: -5.606832814018606
    yaw_deg: 0.5272156308602028
  swing_mm: 7.375007862183581
- kind: translation
  direction_deg: 111.283
  chromosome:
  - 05e018d465b28885c373dbacf2d43a
  dx_mm: -1.9335369564268108
  dy_mm: 4.963601817519817
  yaw_deg: 1.546621399283321
  fitness: 4.542643864235203
  from_initial:
    dx_mm: -1.3871653211810058
    dy_mm: 5.692377055720832
    yaw_deg: 1.461358162403958
  swing_mm: 4.446728655518121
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
  direction_deg: 96.492
  chromosome:
  - 883e3c099268dd0cb50f557d7c3364
  dx_mm: -1.284267085100906
  dy_mm: 11.28549499354044
  yaw_deg: -1.8831492685970694
  fitness: 4.070965417968598
  from_initial:
    dx_mm: -1.7228776733173623
    dy_mm: 8.639238293636465
    yaw_deg: -1.2765693540726737
  swing_mm: 8.189512378900414
- kind: translation
  direction_deg: 90.394
  chromosome:
  - d386351252c1a9f4673392a4a28069
  dx_mm: -0.09171884748101984
  dy_mm: 13.337267186089772
  yaw_deg: -3.2903098086403406
  fitness: 7.733005294532987
  from_initial:
    dx_mm: 0.36625311121136106
    dy_mm: 13.177482929703661
    yaw_deg: -4.020110245693364
  swing_mm: 11.066928973400634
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
  direction_deg: 94.897
  chromosome:
  - 784d1d0a9076ec0ed60f54797c2462
  dx_mm: -1.5281264577919524
  dy_mm: 17.837030649618203
  yaw_deg: -2.4660213887821727
  fitness: 2.848070937165441
  from_initial:
    dx_mm: -1.8871607056021131
    dy_mm: 18.078811513363974
    yaw_deg: -2.5087855742686487
  swing_mm: 4.365029112013941
- kind: translation
  direction_deg: 95.533
  chromosome:
  - 784e1d09907aec1ed60f547b7c2562
  dx_mm: -1.893721581300564
  dy_mm: 19.54846344219729
  yaw_deg: -2.7262303636121583
  fitness: 2.5581692640055156
  from_initial:
    dx_mm: -1.922861464612647
    dy_mm: 19.598358710777756
    yaw_deg: -2.963372726658208
  swing_mm: 3.7570065157268644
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
  direction_deg: 93.098
  chromosome:
  - 784e1d0990e9fc0ef60f55697c3256
  dx_mm: -1.2178611696342092
  dy_mm: 22.505245795170985
  yaw_deg: -4.215076859537181
  fitness: 3.689761330041855
  from_initial:
    dx_mm: -0.6280057947457373
    dy_mm: 22.35216320331978
    yaw_deg: -4.597464358516104
  swing_mm: 3.6864513421575893
- kind: translation
  direction_deg: 92.58
  chromosome:
  - d157b60362b399fc6841d4a3929076
  dx_mm: -1.1023981519898336
  dy_mm: 24.46263873694611
  yaw_deg: -0.14519566794616987
  fitness: 3.8198169929660235
  from_initial:
    dx_mm: -1.0311019708396276
    dy_mm: 24.130780617984726
    yaw_deg: -0.28938347018725663
  swing_mm: 7.269613601002678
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
  direction_deg: 91.178
  chromosome:
  - 877a3e0c953cfe1fd70f448d7c2244
  dx_mm: -0.6118522642508653
  dy_mm: 29.757467036597113
  yaw_deg: -7.7999460714785
  fitness: 7.340019489631629
  from_initial:
    dx_mm: -0.08921676536471296
    dy_mm: 28.983070355125523
    yaw_deg: -8.124718152414722
  swing_mm: 6.796888167502265
- kind: translation
  direction_deg: 92.881
  chromosome:
  - 777a3c0ca35afe1fe70f448d7c2444
  dx_mm: -1.550488021827026
  dy_mm: 30.810181668926234
  yaw_deg: -5.870946038702073
  fitness: 7.253643141000373
  from_initial:
    dx_mm: -1.950799226004978
    dy_mm: 33.29694796816926
    yaw_deg: -6.513436809288831
  swing_mm: 5.346442339057323
- kind: translation
  direction_deg: 92.106
  chromosome:
  - a477a91a0603e9f86d74489d9832fa
  dx_mm: -1.2916887866687607
  dy_mm: 35.130657186538066
  yaw_deg: -4.0310499564490385
  fitness: 3.3874470771419047
  from_initial:
    dx_mm: -1.243232705633089
    dy_mm: 34.93472267685673
    yaw_deg: -4.099556866535249
  swing_mm: 5.629850952917854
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
  direction_deg: 270.868
  chromosome:
  - 5b885567cf258bb762160792e5f9fc
  dx_mm: 0.4586370994579525
  dy_mm: -30.273026604788743
  yaw_deg: 3.440556831653515
  fitness: 3.7297081550925104
  from_initial:
    dx_mm: 0.46582487341968465
    dy_mm: -30.190338726448893
    yaw_deg: 3.297164044601698
  swing_mm: 9.969050716481185
- kind: translation
  direction_deg: 270.985
  chromosome:
  - 8885b384db9cf0bb8101e118f563f1
  dx_mm: 0.48328086911184864
  dy_mm: -28.09626216736307
  yaw_deg: 6.118153635106321
  fitness: 4.7573055252653385
  from_initial:
    dx_mm: 0.5540634506914422
    dy_mm: -28.10301039285442
    yaw_deg: 6.1706268031040725
  swing_mm: 3.770725397373168
- kind: translation
  direction_deg: 270.611
  chromosome:
  - 8885b384db9cf0bb8101e118e563f1
  dx_mm: 0.2881818302585394
  dy_mm: -27.00281150637815
  yaw_deg: 5.82845987604037
  fitness: 5.217189734830223
  from_initial:
    dx_mm: 0.4679377601258945
    dy_mm: -27.176093592229797
    yaw_deg: 5.886273174292034
  swing_mm: 4.157134064551577
- kind: translation
  direction_deg: 274.522
  chromosome:
  - 8885b184db9cf0bb8111e11af563f2
  dx_mm: 1.9572952965861852
  dy_mm: -24.750292707755314
  yaw_deg: 5.498288965494791
  fitness: 3.5373721754490264
  from_initial:
    dx_mm: 2.074599332475393
    dy_mm: -25.690822198924227
    yaw_deg: 5.770876309941079
  swing_mm: 2.849741473420822
- kind: translation
  direction_deg: 274.152
  chromosome:
  - 8875b374cf9ce1bb8901e108f563d1
  dx_mm: 1.6386207114998879
  dy_mm: -22.572489638472895
  yaw_deg: 5.351647734681313
  fitness: 4.7845412620938355
  from_initial:
    dx_mm: 1.4472772439578812
    dy_mm: -22.542392539383663
    yaw_deg: 5.279885784477244
  swing_mm: 9.884561116633904
- kind: translation
  direction_deg: 271.983
  chromosome:
  - 2c79cb5d6f96cc2d5b540398ecad3e
  dx_mm: 0.7356035126359672
  dy_mm: -21.242012382211886
  yaw_deg: 1.504473615108658
  fitness: 5.112779853977157
  from_initial:
    dx_mm: 1.0022137665945765
    dy_mm: -20.19309766919179
    yaw_deg: 1.350802138178842
  swing_mm: 8.011208405725483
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
  direction_deg: 276.484
  chromosome:
  - 85b1e383cb9df0aa8421e12af66f67
  dx_mm: 1.6797378907724216
  dy_mm: -14.778420996243046
  yaw_deg: 5.32030901565547
  fitness: 3.3386972169426725
  from_initial:
    dx_mm: 1.2003002643066818
    dy_mm: -16.11217993619389
    yaw_deg: 5.332746512624726
  swing_mm: 4.735176599652291
- kind: translation
  direction_deg: 273.57
  chromosome:
  - f66f828031e283cc8cf0aa9303e11a
  dx_mm: 0.7820538080147447
  dy_mm: -12.535475897623682
  yaw_deg: 1.1617119430265128
  fitness: 9.317508485168986
  from_initial:
    dx_mm: -1.7376752287590151
    dy_mm: -10.084637972186103
    yaw_deg: 2.2329744082252594
  swing_mm: 12.607957664470398
- kind: translation
  direction_deg: 271.815
  chromosome:
  - ef708d947060f370c6795854e24d04
  dx_mm: 0.3390616948174146
  dy_mm: -10.699299047180478
  yaw_deg: -2.5779545822818974
  fitness: 2.3791216072576264
  from_initial:
    dx_mm: 0.01795062723656915
    dy_mm: -9.911813723803283
    yaw_deg: -2.4069535294933924
  swing_mm: 6.709291980187042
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
  direction_deg: 273.12
  chromosome:
  - e94c72957d6d168a21c9625b4b597e
  dx_mm: 0.3778626194007605
  dy_mm: -6.931282151285851
  yaw_deg: -0.10629349060561288
  fitness: 7.3757036886970715
  from_initial:
    dx_mm: -0.9380237435189585
    dy_mm: -8.519059595919094
    yaw_deg: 0.3515583241091834
  swing_mm: 6.8927095636617715
- kind: translation
  direction_deg: 288.105
  chromosome:
  - fe1fc70d4d8d7c2453777a3c099a3d
  dx_mm: 1.8483675130987123
  dy_mm: -5.653342250736793
  yaw_deg: -1.0420284981758445
  fitness: 3.333710002422177
  from_initial:
    dx_mm: 1.5203549949239583
    dy_mm: -5.718035657520863
    yaw_deg: -1.2371554974908405
  swing_mm: 4.730211182794143
- kind: translation
  direction_deg: 88.224
  chromosome:
  - 16b299a4c7c027bca4b9559e6a82b2
  dx_mm: 0.17765325980012725
  dy_mm: 5.727914740177937
  yaw_deg: 0.5605512501817012
  fitness: 5.0819019597380315
  from_initial:
    dx_mm: -0.9268008129394242
    dy_mm: 4.983744145350089
    yaw_deg: 0.06243116695580127
  swing_mm: 10.147461967655628
- kind: translation
  direction_deg: 87.109
  chromosome:
  - 947060f370c6c95854e24d44db588d
  dx_mm: 0.31428588518167533
  dy_mm: 6.223242109332721
  yaw_deg: 0.3645640994321193
  fitness: 4.174003373828496
  from_initial:
    dx_mm: -3.4424948896854914
    dy_mm: 5.230711436083214
    yaw_deg: -0.8939663761424589
  swing_mm: 10.614964253704837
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
  direction_deg: 86.917
  chromosome:
  - 784e1d099178fe1ee60e547b7c3462
  dx_mm: 1.1075909883621777
  dy_mm: 20.56154530584091
  yaw_deg: -5.349712898896664
  fitness: 3.167184207193968
  from_initial:
    dx_mm: 0.8412214349422945
    dy_mm: 20.796406453134853
    yaw_deg: -5.211039018474362
  swing_mm: 3.132352816933424
- kind: translation
  direction_deg: 89.234
  chromosome:
  - d277360362b399fc6841d4a2929066
  dx_mm: 0.31422712044018797
  dy_mm: 23.495435664837775
  yaw_deg: -0.6175170404256426
  fitness: 4.329104339666445
  from_initial:
    dx_mm: 0.6051704192375611
    dy_mm: 23.08663389004638
    yaw_deg: -0.8419869318634193
  swing_mm: 8.560755688062333
- kind: translation
  direction_deg: 87.729
  chromosome:
  - 778a4c0a9c0efe1ef70f447e8b2463
  dx_mm: 0.9696189229687876
  dy_mm: 24.45417677638266
  yaw_deg: -5.2646087837245705
  fitness: 5.315654787603913
  from_initial:
    dx_mm: 1.0697050510800727
    dy_mm: 24.348999216692032
    yaw_deg: -5.3667146779290755
  swing_mm: 5.71918374175476
- kind: translation
  direction_deg: 86.374
  chromosome:
  - 677d3c0ba089fe1fc70f445c7d2344
  dx_mm: 1.733969807053317
  dy_mm: 27.359667340556534
  yaw_deg: -6.928536701825415
  fitness: 2.8371342054157207
  from_initial:
    dx_mm: 1.5964884720026513
    dy_mm: 27.26601384879121
    yaw_deg: -7.004114480330205
  swing_mm: 4.720724695922293
- kind: translation
  direction_deg: 89.078
  chromosome:
  - 776a4c0a9c0efe1ee70f447e7b2463
  dx_mm: 0.4511967552298167
  dy_mm: 28.029341832039684
  yaw_deg: -6.113955684627708
  fitness: 4.648211583204634
  from_initial:
    dx_mm: 0.8718805530570981
    dy_mm: 27.801861097563734
    yaw_deg: -6.3419746043717495
  swing_mm: 3.7894367012455867
- kind: translation
  direction_deg: 89.424
  chromosome:
  - 9386351312c1a9fc6733d2a4a29068
  dx_mm: 0.3025893239123907
  dy_mm: 30.11937094616362
  yaw_deg: -1.6441292198948059
  fitness: 6.590975665270639
  from_initial:
    dx_mm: 0.27905371745233876
    dy_mm: 29.94059975182414
    yaw_deg: -1.8573274020234956
  swing_mm: 15.243433961550286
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
  direction_deg: 275.415
  chromosome:
  - 44b1547c2a64563f1884040d7d87f4
  - 44b9517c2b24563a38cc039d61b390
  dx_mm: 3.2466210291626716
  dy_mm: -34.2504712193475
  yaw_deg: -0.5176474414610843
  fitness: 16.126685899279604
  from_initial:
    dx_mm: 2.129984758013859
    dy_mm: -33.222065515003614
    yaw_deg: -0.678832011391721
  swing_mm: 14.80531467093091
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
  direction_deg: 276.999
  chromosome:
  - 7884c283dbabf0bc7201d018d365b1
  dx_mm: 3.3775329308060407
  dy_mm: -27.51279432337418
  yaw_deg: 7.576592001713296
  fitness: 3.4716441768298245
  from_initial:
    dx_mm: 4.0286413883258145
    dy_mm: -20.684198569954525
    yaw_deg: 6.465068646829264
  swing_mm: 3.1940723304384444
- kind: translation
  direction_deg: 275.341
  chromosome:
  - 2ca9c96d6f98bd2b5c760398fc8d5d
  dx_mm: 2.340728325714637
  dy_mm: -25.0373797876509
  yaw_deg: -0.22455560124606025
  fitness: 4.129150539205811
  from_initial:
    dx_mm: 1.3912188742924454
    dy_mm: -22.62918955927437
    yaw_deg: 0.16068295769622182
  swing_mm: 5.041524707186761
- kind: translation
  direction_deg: 277.39
  chromosome:
  - 8885b184db9cf0bb8111e11ad563f2
  dx_mm: 2.991447032244916
  dy_mm: -23.06300167581732
  yaw_deg: 5.443918880880312
  fitness: 3.0061989812949728
  from_initial:
    dx_mm: 3.26500854613752
    dy_mm: -23.542299311091522
    yaw_deg: 5.617798050384211
  swing_mm: 2.4072033512939535
- kind: translation
  direction_deg: 277.829
  chromosome:
  - 2c89c96d6f99be2b5c660397fc9d4c
  dx_mm: 3.0190377861224666
  dy_mm: -21.95764947153594
  yaw_deg: 1.466263951322106
  fitness: 3.2707906342357522
  from_initial:
    dx_mm: 2.6047687141112092
    dy_mm: -20.458669212088694
    yaw_deg: 1.4066724112531916
  swing_mm: 7.871499569284291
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
  direction_deg: 279.999
  chromosome:
  - 3c89c95d6e97ae2b5c7603a8dc9d4d
  dx_mm: 2.5707946498797694
  dy_mm: -14.581914547830497
  yaw_deg: 0.019632059608637467
  fitness: 2.849305986848089
  from_initial:
    dx_mm: 2.5099187532882783
    dy_mm: -13.83764374078089
    yaw_deg: 0.08824038073569812
  swing_mm: 7.320229244980294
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
  direction_deg: 289.887
  chromosome:
  - fe1fe70d4d8d7c2453777a3c0b9a3d
  dx_mm: 3.024075218441397
  dy_mm: -8.360001714305557
  yaw_deg: -1.3940126091898957
  fitness: 3.302517859585641
  from_initial:
    dx_mm: 2.1245347909466794
    dy_mm: -7.9868413086532275
    yaw_deg: -1.7050078223502267
  swing_mm: 3.4055988825131895
- kind: translation
  direction_deg: 302.264
  chromosome:
  - 6d29bbec60ae2ebd29627284e33ae1
  dx_mm: 3.955542040500923
  dy_mm: -6.265812544260095
  yaw_deg: -0.20656846586866004
  fitness: 2.8606897745054485
  from_initial:
    dx_mm: 3.822345043440899
    dy_mm: -6.894868551131384
    yaw_deg: -0.1976629577759082
  swing_mm: 11.09307212044719
- kind: translation
  direction_deg: 293.142
  chromosome:
  - 7885c283dbabf0bb7241e108d465b1
  dx_mm: 2.502505942382709
  dy_mm: -5.855059162174905
  yaw_deg: 2.2691275257839654
  fitness: 3.767948623619808
  from_initial:
    dx_mm: 2.851276915548356
    dy_mm: -2.7975629647278457
    yaw_deg: 1.0780016805011439
  swing_mm: 5.5262951280183215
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
  direction_deg: 58.305
  chromosome:
  - 9373dc8b65c29c9f6b55b8209bd6af
  dx_mm: 3.0011904044063114
  dy_mm: 4.860269755692887
  yaw_deg: 0.17984242863886174
  fitness: 5.109161777619117
  from_initial:
    dx_mm: 3.459422724592895
    dy_mm: 4.252740047042271
    yaw_deg: 0.15781160616981957
  swing_mm: 4.817243712833264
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
  direction_deg: 66.839
  chromosome:
  - 5b480a9526707f565aa564450376ab
  dx_mm: 3.928156954420074
  dy_mm: 9.182262399788634
  yaw_deg: -0.15857243141761895
  fitness: 5.297107242378548
  from_initial:
    dx_mm: 4.439215002947697
    dy_mm: 9.485745169346325
    yaw_deg: -0.10122063279652842
  swing_mm: 7.686145868778493
- kind: translation
  direction_deg: 74.484
  chromosome:
  - 01e028f159c27885c183db9bf1bc72
  dx_mm: 2.9835838044191947
  dy_mm: 10.746752342264346
  yaw_deg: 3.113236924310213
  fitness: 3.5376763896437637
  from_initial:
    dx_mm: 2.540463181554923
    dy_mm: 10.770729860831997
    yaw_deg: 3.121361040032337
  swing_mm: 7.129507768588876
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
  direction_deg: 78.639
  chromosome:
  - d377340362c179fc5841d4a3a29067
  dx_mm: 3.5167286520224965
  dy_mm: 17.502055516704395
  yaw_deg: -1.3032682879534174
  fitness: 4.38884867805286
  from_initial:
    dx_mm: 4.611701101488061
    dy_mm: 18.62300055912462
    yaw_deg: -1.2280884513032526
  swing_mm: 8.41890007034055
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
  direction_deg: 81.34
  chromosome:
  - 487208d55d4a58fdf9f6e6b8e98e03
  dx_mm: 3.7240363905598253
  dy_mm: 24.449409278584397
  yaw_deg: 3.203633477067552
  fitness: 47.81987377335601
  from_initial:
    dx_mm: 3.2744621000012106
    dy_mm: 23.515674107909273
    yaw_deg: 3.034190946160464
  swing_mm: 46.97370408041361
- kind: translation
  direction_deg: 84.584
  chromosome:
  - 877a3d2b9a4efe1ff70f448d7c2454
  dx_mm: 2.562116567332848
  dy_mm: 27.024592094878322
  yaw_deg: -6.767009349390816
  fitness: 5.025942485462728
  from_initial:
    dx_mm: 2.1107860152833746
    dy_mm: 23.970100318418243
    yaw_deg: -6.316408931509796
  swing_mm: 3.4789789267243396
- kind: translation
  direction_deg: 84.929
  chromosome:
  - 877a3d2c9a4efe2fe70f448d7c2454
  dx_mm: 2.6424398067142314
  dy_mm: 29.780266282906133
  yaw_deg: -7.24411039602111
  fitness: 3.5038666171875414
  from_initial:
    dx_mm: 2.44149973597405
    dy_mm: 29.13448542723899
    yaw_deg: -7.335517075903615
  swing_mm: 3.14482043196725
- kind: translation
  direction_deg: 82.64
  chromosome:
  - 87723d2c9a4efe2fe70f448d7c2454
  dx_mm: 3.9643953211618825
  dy_mm: 30.690985325698183
  yaw_deg: -7.911492444440315
  fitness: 6.3034589461038735
  from_initial:
    dx_mm: 3.5793517980099168
    dy_mm: 31.38442792597188
    yaw_deg: -8.354189765684112
  swing_mm: 5.0468600549442195
- kind: translation
  direction_deg: 83.509
  chromosome:
  - 837a3d2c9a4efe2fe70f448d7c2354
  dx_mm: 3.755370970647021
  dy_mm: 33.00857845362185
  yaw_deg: -7.0892402115476045
  fitness: 5.937867882778171
  from_initial:
    dx_mm: 3.7232572368843186
    dy_mm: 32.492347191593225
    yaw_deg: -7.228121741261985
  swing_mm: 5.8502783118832875
- kind: translation
  direction_deg: 83.886
  chromosome:
  - 6d3dfc4b2e5cd7542d3a07befe54b0
  - 7264885038e48802f6338b63331341
  dx_mm: 3.68701963284886
  dy_mm: 34.42352837135341
  yaw_deg: -2.624705698990123
  fitness: 16.117779769233067
  from_initial:
    dx_mm: 2.763224497470542
    dy_mm: 38.412319477073005
    yaw_deg: -2.1251459026866617
  swing_mm: 30.841580295796078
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
  direction_deg: 278.433
  chromosome:
  - a8a90ad94d6d068c296434b00ecf44
  dx_mm: 4.281848136525041
  dy_mm: -28.880431598659193
  yaw_deg: 0.690207257516434
  fitness: 4.676938446768467
  from_initial:
    dx_mm: 4.603354314637982
    dy_mm: -29.48948790665761
    yaw_deg: 0.40389280404727573
  swing_mm: 41.63937627924728
- kind: translation
  direction_deg: 280.819
  chromosome:
  - 2c89c96d6f98bd2b5c760398fc9d5d
  dx_mm: 4.7168259447260805
  dy_mm: -24.683109188415358
  yaw_deg: 0.1865196029451407
  fitness: 5.393846890699533
  from_initial:
    dx_mm: 3.9068337436969776
    dy_mm: -24.125856452606477
    yaw_deg: 0.26974760549346233
  swing_mm: 6.144844477803262
- kind: translation
  direction_deg: 281.571
  chromosome:
  - 2c89cb5d6fb8be2b6c8603a7fc9d3c
  dx_mm: 4.5701361151393165
  dy_mm: -22.321582807878862
  yaw_deg: 2.0660739512569206
  fitness: 4.513932140750296
  from_initial:
    dx_mm: 4.629795393465778
    dy_mm: -22.206774950792603
    yaw_deg: 1.8901120617159133
  swing_mm: 9.04783835127336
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
  direction_deg: 281.856
  chromosome:
  - 2c89cb5d6f98be2b5c8603a7fc9d3e
  dx_mm: 4.062884761211422
  dy_mm: -19.35415742297458
  yaw_deg: 1.405069555975809
  fitness: 2.4821903391908897
  from_initial:
    dx_mm: 3.825879691905196
    dy_mm: -19.118182489673277
    yaw_deg: 1.247262203388837
  swing_mm: 8.904668051528695
- kind: translation
  direction_deg: 282.719
  chromosome:
  - 2c89cb5d6f98be2adc8603a7fc9d3e
  dx_mm: 4.055424582215876
  dy_mm: -17.967939487097357
  yaw_deg: 2.294913977982884
  fitness: 3.6454444578645155
  from_initial:
    dx_mm: 3.4526725851095392
    dy_mm: -17.97545197951804
    yaw_deg: 2.0785561922413387
  swing_mm: 10.338784027461877
- kind: translation
  direction_deg: 287.816
  chromosome:
  - 2c894b5d6f98be2b548603a7fcad3e
  dx_mm: 5.112784493294546
  dy_mm: -15.90876057810501
  yaw_deg: 3.5519675213226742
  fitness: 3.4451946299360596
  from_initial:
    dx_mm: 0.002894124856758556
    dy_mm: -18.577112943953566
    yaw_deg: 3.064989643151595
  swing_mm: 8.716154744276038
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
  direction_deg: 295.467
  chromosome:
  - 77fc7641d4a3b29087d3863f0352c0
  dx_mm: 5.514483123591088
  dy_mm: -11.578562039412237
  yaw_deg: -1.5438509646179481
  fitness: 6.218793302275642
  from_initial:
    dx_mm: 5.045892904759283
    dy_mm: -12.26070122669418
    yaw_deg: -1.610545620371838
  swing_mm: 11.308289383443213
- kind: translation
  direction_deg: 304.434
  chromosome:
  - 86a7ab0c8f396b8f9f108f721db2fb
  dx_mm: 5.714157459310914
  dy_mm: -8.334710060173608
  yaw_deg: 2.85603260469646
  fitness: 3.0454554455510543
  from_initial:
    dx_mm: 5.811511698862947
    dy_mm: -8.029370734955172
    yaw_deg: 2.406954930813687
  swing_mm: 7.302713377036327
- kind: translation
  direction_deg: 300.963
  chromosome:
  - 8885b184db9cf8bb8111e11ef563f2
  dx_mm: 4.18871064269552
  dy_mm: -6.981516102767607
  yaw_deg: 2.355083465770304
  fitness: 4.414898900703761
  from_initial:
    dx_mm: 4.246106891059458
    dy_mm: -7.102852146895671
    yaw_deg: 2.323698134249941
  swing_mm: 4.034731593575499
- kind: translation
  direction_deg: 314.941
  chromosome:
  - f65e8787b1e184cb9cf8ab8503f22a
  dx_mm: 4.894400821278441
  dy_mm: -4.904511217278195
  yaw_deg: 0.5164204481448161
  fitness: 6.411786139368423
  from_initial:
    dx_mm: 5.588242037835702
    dy_mm: -4.780360362430053
    yaw_deg: 0.4358121549165079
  swing_mm: 5.427816073854992
- kind: translation
  direction_deg: 335.128
  chromosome:
  - 4b597ee94b76957d6d169a21c9625b
  dx_mm: 5.939015921582729
  dy_mm: -2.7532260556354133
  yaw_deg: -0.04145772583114161
  fitness: 3.204100431445825
  from_initial:
    dx_mm: 5.695648248502249
    dy_mm: -2.8734940855103965
    yaw_deg: -0.42614391752229974
  swing_mm: 6.362399995808845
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
  direction_deg: 15.932
  chromosome:
  - 02e129f46f8787b1e283cb9df479bb
  dx_mm: 4.815012322134205
  dy_mm: 1.3745264412054723
  yaw_deg: -0.7487288490589946
  fitness: 5.577707161130682
  from_initial:
    dx_mm: 5.646300079248313
    dy_mm: 1.6291796079789032
    yaw_deg: -0.4972057898364529
  swing_mm: 4.68190916306197
- kind: translation
  direction_deg: 33.268
  chromosome:
  - 795854e24d84ef548d946060f370c6
  dx_mm: 4.988416481224794
  dy_mm: 3.2727507655594184
  yaw_deg: -1.3105993930232804
  fitness: 3.25143382071552
  from_initial:
    dx_mm: 4.845005265662962
    dy_mm: 4.791913115556934
    yaw_deg: -1.5187302849343334
  swing_mm: 4.359676472042463
- kind: translation
  direction_deg: 39.405
  chromosome:
  - a4c3d127bca4e9559f6a829216b299
  dx_mm: 5.171869503043046
  dy_mm: 4.24905249469322
  yaw_deg: -0.6262845953112304
  fitness: 3.728685325823742
  from_initial:
    dx_mm: 5.001145370917868
    dy_mm: 4.5437038706275805
    yaw_deg: -0.7136523083201743
  swing_mm: 5.727429007027016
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
  direction_deg: 58.121
  chromosome:
  - 01e018d466f2808dc373d3acf0bb72
  dx_mm: 5.777975165646594
  dy_mm: 9.290182481570014
  yaw_deg: 1.3728221819529405
  fitness: 7.012165009131322
  from_initial:
    dx_mm: 8.577492233076873
    dy_mm: 14.982713703466242
    yaw_deg: 2.2220821048688117
  swing_mm: 8.64389759436417
- kind: translation
  direction_deg: 64.713
  chromosome:
  - 03e109f66f8587b1e293da9df2ab84
  dx_mm: 5.570638399853371
  dy_mm: 11.791796629926509
  yaw_deg: 3.0702159769660957
  fitness: 5.190368374510218
  from_initial:
    dx_mm: 5.514202612643663
    dy_mm: 12.061608818242192
    yaw_deg: 2.9774592947066463
  swing_mm: 5.10970421414084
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
  direction_deg: 70.659
  chromosome:
  - 01e0a8e365c07885c173db9bf0ba72
  dx_mm: 5.069759992373233
  dy_mm: 14.443753830181127
  yaw_deg: 4.629784892115137
  fitness: 3.6350275975618476
  from_initial:
    dx_mm: 5.1344321684712995
    dy_mm: 15.099993350212019
    yaw_deg: 4.634547615648716
  swing_mm: 6.188406958077132
- kind: translation
  direction_deg: 74.193
  chromosome:
  - 7953d4e24510ef608d946160e36222
  dx_mm: 5.065691967651794
  dy_mm: 17.893704440545157
  yaw_deg: -5.0251827248214544
  fitness: 5.358265684362244
  from_initial:
    dx_mm: 4.714623217305234
    dy_mm: 17.435370140870628
    yaw_deg: -4.938282820400034
  swing_mm: 7.224143437791493
- kind: translation
  direction_deg: 76.824
  chromosome:
  - a0aa736ab9beb4bae6fc89464aabde
  dx_mm: 4.2656088331636415
  dy_mm: 18.221216356405915
  yaw_deg: 0.09273913432698998
  fitness: 3.229760703122218
  from_initial:
    dx_mm: 3.7970181134650742
    dy_mm: 18.152990855784974
    yaw_deg: -0.22184515068918717
  swing_mm: 3.166546847660747
- kind: translation
  direction_deg: 76.149
  chromosome:
  - 90a9736bb9aeb4bae6fc89475aabce
  dx_mm: 4.98972793430336
  dy_mm: 20.236559202083768
  yaw_deg: 1.3957728783039667
  fitness: 4.710902908426969
  from_initial:
    dx_mm: 4.767294380068132
    dy_mm: 20.330518597435905
    yaw_deg: 1.0812155827405603
  swing_mm: 4.228604648260967
- kind: translation
  direction_deg: 79.501
  chromosome:
  - d376360362b289fc6742d4a3929067
  dx_mm: 4.47110763406992
  dy_mm: 24.125419092228675
  yaw_deg: -0.02738748724772208
  fitness: 5.5760896084331595
  from_initial:
    dx_mm: 3.2054828908415343
    dy_mm: 22.707338748718087
    yaw_deg: -0.4536086678101681
  swing_mm: 6.499912544222859
- kind: translation
  direction_deg: 81.275
  chromosome:
  - 5756f5f130bb9bcb4ff973d626b292
  dx_mm: 4.28223091301172
  dy_mm: 27.90285570459946
  yaw_deg: -0.4264688488045093
  fitness: 5.295941780598239
  from_initial:
    dx_mm: 4.60336621998173
    dy_mm: 29.48948975771042
    yaw_deg: -0.4038995047080047
  swing_mm: 42.61552872256094
- kind: translation
  direction_deg: 79.611
  chromosome:
  - 6cdad080cd60467eeb2387d3e5f757
  dx_mm: 5.464918359225579
  dy_mm: 29.80839887138078
  yaw_deg: 5.707973104724873
  fitness: 14.345695716449747
  from_initial:
    dx_mm: 5.4442652400786855
    dy_mm: 29.14266199494684
    yaw_deg: 5.242144861649401
  swing_mm: 44.12264401647768
- kind: translation
  direction_deg: 82.854
  chromosome:
  - c1e2404bf98179253140ba59f99d47
  dx_mm: 4.3591905652931695
  dy_mm: 34.77179705677116
  yaw_deg: -0.12576905001149546
  fitness: 3.7174418450462188
  from_initial:
    dx_mm: 4.315724706375484
    dy_mm: 35.5057671633083
    yaw_deg: -0.29953548791555373
  swing_mm: 29.59180318687329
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
  direction_deg: 283.427
  chromosome:
  - 28d98a059670e6e39c8cadbde073c5
  dx_mm: 7.072446682747703
  dy_mm: -29.624782920835543
  yaw_deg: 3.032902363486399
  fitness: 9.100368834944428
  from_initial:
    dx_mm: 7.439694886516397
    dy_mm: -30.679828708294277
    yaw_deg: 2.932294192248996
  swing_mm: 48.569749287177174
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
  direction_deg: 288.925
  chromosome:
  - d3252e1a08a9cc7d2cbb81147d329f
  dx_mm: 6.96357402317809
  dy_mm: -20.309649329991338
  yaw_deg: 0.7597127237074881
  fitness: 5.194641755624061
  from_initial:
    dx_mm: 7.328159824131587
    dy_mm: -21.39069898431139
    yaw_deg: 0.6337891555217586
  swing_mm: 35.267188683264216
- kind: translation
  direction_deg: 292.156
  chromosome:
  - fd0eb50f567d7c3354884e3c89926a
  dx_mm: 7.349183326245992
  dy_mm: -18.048384966248104
  yaw_deg: -4.1151207827338006
  fitness: 12.048352437336375
  from_initial:
    dx_mm: 6.6722134871043615
    dy_mm: -17.544058264045322
    yaw_deg: -4.149018885579167
  swing_mm: 11.856201666255917
- kind: translation
  direction_deg: 293.981
  chromosome:
  - b4bae6fc99464aabcea0aa726ab9bd
  dx_mm: 7.432764739827965
  dy_mm: -16.70910788864378
  yaw_deg: 0.25166772514014396
  fitness: 3.408798564131954
  from_initial:
    dx_mm: 7.25678004324843
    dy_mm: -16.605040171425586
    yaw_deg: -0.028949653004832262
  swing_mm: 3.336576533007494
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
  direction_deg: 300.17
  chromosome:
  - 89ec6741d4a3a29067d586230352b1
  dx_mm: 6.24741714055184
  dy_mm: -10.746917003023562
  yaw_deg: -2.4573775736871397
  fitness: 3.0551553291772446
  from_initial:
    dx_mm: 6.325748936665167
    dy_mm: -11.716911695756288
    yaw_deg: -2.434283422945841
  swing_mm: 8.534136325501947
- kind: translation
  direction_deg: 312.977
  chromosome:
  - f45f6e1a08a9dc780cbb81147d329f
  dx_mm: 7.5383581578645185
  dy_mm: -8.090540978355289
  yaw_deg: -0.2747919352152761
  fitness: 12.611095933986817
  from_initial:
    dx_mm: 6.7945424426805126
    dy_mm: -8.433655601631642
    yaw_deg: -0.3681976600764901
  swing_mm: 15.065458759815236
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
  direction_deg: 318.153
  chromosome:
  - 27bca4f9559f6a829216b299a4c3d1
  dx_mm: 6.52997452651779
  dy_mm: -5.848021105403204
  yaw_deg: -0.21412458481055124
  fitness: 3.058400518342569
  from_initial:
    dx_mm: 6.514885527332848
    dy_mm: -5.77563125912941
    yaw_deg: -0.31366714073314617
  swing_mm: 5.511738569036159
- kind: translation
  direction_deg: 343.312
  chromosome:
  - 83db9cf0a28403f129f46fb787a1e1
  dx_mm: 7.631308194327794
  dy_mm: -2.287698604070278
  yaw_deg: 0.30608738535592495
  fitness: 2.9116429178474337
  from_initial:
    dx_mm: 8.569001065524601
    dy_mm: -2.5744528630836867
    yaw_deg: -0.030174198847244923
  swing_mm: 8.854711410057401
- kind: translation
  direction_deg: 349.737
  chromosome:
  - fea57725fb315d6cc7bf2b488819be
  dx_mm: 6.691760512794507
  dy_mm: -1.2115890891007626
  yaw_deg: -2.1499152739206115
  fitness: 9.512753928727719
  from_initial:
    dx_mm: 6.751847931687081
    dy_mm: -1.1981730722816522
    yaw_deg: -2.141111283104848
  swing_mm: 17.885160049123847
- kind: translation
  direction_deg: 10.043
  chromosome:
  - d466b288858383dbacf0bb6241e017
  dx_mm: 6.491018269946547
  dy_mm: 1.1495375962590868
  yaw_deg: 2.536969149761511
  fitness: 2.6945589146613047
  from_initial:
    dx_mm: 3.720132973260709
    dy_mm: 2.9346028213899986
    yaw_deg: 1.4011690797129646
  swing_mm: 4.194958226645869
- kind: translation
  direction_deg: 17.755
  chromosome:
  - 099029f41ed60f55797c3256784e3d
  dx_mm: 7.034648151426456
  dy_mm: 2.252434926891225
  yaw_deg: 0.498234073410102
  fitness: 3.7115234978481535
  from_initial:
    dx_mm: 6.261544883411396
    dy_mm: 2.407802108131347
    yaw_deg: 0.2293702475714319
  swing_mm: 7.157015709927001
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
  direction_deg: 43.654
  chromosome:
  - a4c3d127bca4f9559f6b829216b299
  dx_mm: 6.318555887847326
  dy_mm: 6.028385412024408
  yaw_deg: -0.7695831459950804
  fitness: 2.1032062747642843
  from_initial:
    dx_mm: 6.282783744864448
    dy_mm: 5.975633337400674
    yaw_deg: -0.779683233168804
  swing_mm: 3.528991156493952
- kind: translation
  direction_deg: 54.495
  chromosome:
  - 795854e24d04ef708d947060f370c6
  dx_mm: 6.185522586692282
  dy_mm: 8.670245068621627
  yaw_deg: -2.501349723529581
  fitness: 2.8718750122768446
  from_initial:
    dx_mm: 5.811469362918425
    dy_mm: 8.029389718413247
    yaw_deg: -2.406955598508875
  swing_mm: 6.8263929150846305
- kind: translation
  direction_deg: 55.388
  chromosome:
  - 795854e24d04ef748d947060f370c6
  dx_mm: 7.491167060870474
  dy_mm: 10.854141709075712
  yaw_deg: -3.3006760230837298
  fitness: 3.2250558449378093
  from_initial:
    dx_mm: 6.91164874508417
    dy_mm: 4.306731498721472
    yaw_deg: -0.8291282472809497
  swing_mm: 5.959112514656845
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
  direction_deg: 66.066
  chromosome:
  - 7504a9fdad4e2b79ca5d6f93be2b5c
  dx_mm: 6.30341838006539
  dy_mm: 14.20162423349845
  yaw_deg: 2.3136368711993587
  fitness: 3.2576087074098603
  from_initial:
    dx_mm: 5.893445614241548
    dy_mm: 14.40128132797417
    yaw_deg: 2.2242498334323075
  swing_mm: 6.930002645011515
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
  direction_deg: 71.679
  chromosome:
  - 4b45189536416f556db54413036798
  dx_mm: 6.301465391053934
  dy_mm: 19.030649441395596
  yaw_deg: -1.042873237735421
  fitness: 5.31811774779912
  from_initial:
    dx_mm: 6.239646447707747
    dy_mm: 18.810587786280394
    yaw_deg: -0.9675849238023323
  swing_mm: 5.107620862358554
- kind: translation
  direction_deg: 70.209
  chromosome:
  - fcad7e2c7bcb5d6fa7be2b5c6603a9
  - fd8b68adc79ab7a2607a4274f0dfc7
  dx_mm: 7.775911482693017
  dy_mm: 21.60861236639741
  yaw_deg: -1.0162540282161192
  fitness: 64.9900331645537
  from_initial:
    dx_mm: 9.015619177379934
    dy_mm: 19.973707387434914
    yaw_deg: -1.1891668764841021
  swing_mm: 63.531773214030615
- kind: translation
  direction_deg: 74.427
  chromosome:
  - 90a9736bb92eb4bee6fc89475aabce
  dx_mm: 6.4404089303401015
  dy_mm: 23.10829611118529
  yaw_deg: -0.2963427053275082
  fitness: 11.77832981685561
  from_initial:
    dx_mm: 6.180989620051312
    dy_mm: 22.909723823862336
    yaw_deg: -0.5551579820529264
  swing_mm: 11.61409264386754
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
  direction_deg: 75.106
  chromosome:
  - 5da11e93e1e230fc6b1394a3f5e2bf
  dx_mm: 7.692809631583538
  dy_mm: 28.92456621602627
  yaw_deg: -0.5192753568622492
  fitness: 4.743982721993518
  from_initial:
    dx_mm: 7.749062596637754
    dy_mm: 30.427617459651252
    yaw_deg: -0.5025369608276556
  swing_mm: 37.774702089638765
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
  direction_deg: 286.358
  chromosome:
  - 28d90e059670f6e3988ca9bde073c5
  dx_mm: 9.475645326587454
  dy_mm: -32.28325348873918
  yaw_deg: 1.5408599877602662
  fitness: 4.625143113584444
  from_initial:
    dx_mm: 9.72403243711549
    dy_mm: -33.49479840738434
    yaw_deg: 1.348503528137913
  swing_mm: 53.81359983804968
- kind: translation
  direction_deg: 289.368
  chromosome:
  - 9325ef1a08a9dc782cbb81147d329f
  dx_mm: 9.90903633113521
  dy_mm: -28.188805715395876
  yaw_deg: -0.6923672515611057
  fitness: 3.3342981718347726
  from_initial:
    dx_mm: 10.026157423941363
    dy_mm: -28.53126926237028
    yaw_deg: -0.7896159234622117
  swing_mm: 44.74426716603752
- kind: translation
  direction_deg: 290.409
  chromosome:
  - 28d98a059670e6e39c8cbdbde073c5
  dx_mm: 9.687474135654412
  dy_mm: -26.035628897574327
  yaw_deg: 2.765359943063931
  fitness: 6.576408219517832
  from_initial:
    dx_mm: 9.601981428092282
    dy_mm: -28.076064491781633
    yaw_deg: 2.9927294905838795
  swing_mm: 48.95866765156754
- kind: translation
  direction_deg: 289.117
  chromosome:
  - d7543d3a07befe54b06d3dfc4b0e5c
  - 8802f6338b633313417264885038e4
  dx_mm: 8.5161976810728
  dy_mm: -24.569769958218735
  yaw_deg: -4.868722799913519
  fitness: 15.833517839098818
  from_initial:
    dx_mm: 8.478024425706666
    dy_mm: -25.354351596334293
    yaw_deg: -5.0447666274051715
  swing_mm: 34.81454054579615
- kind: translation
  direction_deg: 292.061
  chromosome:
  - ff1fd70f448d7c2444877a3e2ea83f
  dx_mm: 8.415137253060763
  dy_mm: -20.764057337358615
  yaw_deg: -6.039679754425654
  fitness: 4.791756035401609
  from_initial:
    dx_mm: 8.37191544823086
    dy_mm: -20.624255088170962
    yaw_deg: -5.998129500055142
  swing_mm: 4.302031591398867
- kind: translation
  direction_deg: 296.784
  chromosome:
  - b4bae7fc99674abbec90aa926ac9be
  dx_mm: 9.414814788863199
  dy_mm: -18.651088899407377
  yaw_deg: 1.2514052469247878
  fitness: 3.3824341734607435
  from_initial:
    dx_mm: 9.201962584330378
    dy_mm: -18.515365012963265
    yaw_deg: 0.8819916129393406
  swing_mm: 3.1164371765592773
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
  direction_deg: 303.101
  chromosome:
  - b4aae5fc79684aabdb90aa7169bbad
  dx_mm: 9.824296125063483
  dy_mm: -15.06973478422342
  yaw_deg: 0.31895397819423754
  fitness: 2.0653746294607687
  from_initial:
    dx_mm: 9.161773390203612
    dy_mm: -14.43203042395192
    yaw_deg: -0.07707513738852367
  swing_mm: 2.2613394973080156
- kind: translation
  direction_deg: 306.274
  chromosome:
  - a4bac6fc89474aabce90aa636ab99e
  dx_mm: 9.134667790291683
  dy_mm: -12.447343760897297
  yaw_deg: 0.8055067853368559
  fitness: 3.278504784935542
  from_initial:
    dx_mm: 8.3522504423661
    dy_mm: -12.37137761024487
    yaw_deg: 0.5024478915149925
  swing_mm: 2.7751685437936393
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
  direction_deg: 340.562
  chromosome:
  - 4b597ee94b76957d6d168a21c9625b
  dx_mm: 8.467434767746884
  dy_mm: -2.9882090014681832
  yaw_deg: 0.4391961924016049
  fitness: 4.488121134357782
  from_initial:
    dx_mm: 8.156166543970496
    dy_mm: -3.3883125710058977
    yaw_deg: 0.3827537069167607
  swing_mm: 5.064695603672336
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
  direction_deg: 27.17
  chromosome:
  - b4a68136ada4e965de6a829216b48d
  dx_mm: 8.35356525748077
  dy_mm: 4.287616330848101
  yaw_deg: -0.13389566278778806
  fitness: 3.1044704986100737
  from_initial:
    dx_mm: 7.838695000873353
    dy_mm: 4.665882521729799
    yaw_deg: -0.13034204192742047
  swing_mm: 4.767175508869355
- kind: translation
  direction_deg: 37.667
  chromosome:
  - d8425b5b587ee94d76957d6d168a21
  dx_mm: 9.931755271209886
  dy_mm: 7.667043226717741
  yaw_deg: 1.1990411537339123
  fitness: 3.1820085812995575
  from_initial:
    dx_mm: 9.96401785849029
    dy_mm: 7.913676560120918
    yaw_deg: 0.9797915892847863
  swing_mm: 2.9545998034474557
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
  direction_deg: 52.983
  chromosome:
  - 03f129f66e8587b1e283db9df0af85
  dx_mm: 9.007867227655748
  dy_mm: 11.946302802899412
  yaw_deg: 3.4935708542847994
  fitness: 3.3534864627428855
  from_initial:
    dx_mm: 8.728881800237465
    dy_mm: 13.394918787109342
    yaw_deg: 3.6964807093051086
  swing_mm: 4.645807434104219
- kind: translation
  direction_deg: 55.481
  chromosome:
  - 5b45399546616f559cb554310376b9
  dx_mm: 8.794938160405074
  dy_mm: 12.78771563646627
  yaw_deg: -0.582212469256271
  fitness: 3.4394859068582395
  from_initial:
    dx_mm: 8.253024845096013
    dy_mm: 12.646976041398544
    yaw_deg: -0.47333206941400685
  swing_mm: 2.788009215354865
- kind: translation
  direction_deg: 57.54
  chromosome:
  - 4b551a9644526f558eb55424038697
  dx_mm: 9.328578680345295
  dy_mm: 14.66573564909432
  yaw_deg: -0.05121708013030017
  fitness: 3.5037607278346106
  from_initial:
    dx_mm: 9.16180728961739
    dy_mm: 14.432103271698281
    yaw_deg: 0.07706391631317752
  swing_mm: 2.7360439557924003
- kind: translation
  direction_deg: 59.126
  chromosome:
  - 4b461a9644526f558eb55422038697
  dx_mm: 9.789797199063958
  dy_mm: 16.374528580069615
  yaw_deg: 0.029992674395246166
  fitness: 2.5150087671896393
  from_initial:
    dx_mm: 9.582718955903902
    dy_mm: 16.245356146926756
    yaw_deg: 0.1056902043062543
  swing_mm: 2.213172022989352
- kind: translation
  direction_deg: 63.889
  chromosome:
  - 4b45189536416f556db54413036698
  dx_mm: 9.266412253057542
  dy_mm: 18.906125537614805
  yaw_deg: -1.0468317441745367
  fitness: 2.9738137337615114
  from_initial:
    dx_mm: 9.115787545065157
    dy_mm: 18.517514849967668
    yaw_deg: -0.8935147474389713
  swing_mm: 2.7800693973520736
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
  direction_deg: 70.297
  chromosome:
  - 5da11e93e1e131fc4b1394a3f4e2bf
  dx_mm: 8.584978281999646
  dy_mm: 23.973502932760177
  yaw_deg: -0.5105692115064475
  fitness: 3.376448607130465
  from_initial:
    dx_mm: 8.582643370362954
    dy_mm: 24.79163094144176
    yaw_deg: -0.5550688750871395
  swing_mm: 40.68932480533479
- kind: translation
  direction_deg: 71.308
  chromosome:
  - 5da11e93e1e130fc6b1394a3f4e2bf
  dx_mm: 8.639851964736202
  dy_mm: 25.53695004034376
  yaw_deg: -0.8551058436996595
  fitness: 2.890959196625481
  from_initial:
    dx_mm: 8.725502460036742
    dy_mm: 26.488383305123925
    yaw_deg: -0.9996997477904931
  swing_mm: 39.34766624638084
- kind: translation
  direction_deg: 73.638
  chromosome:
  - d726f11f8c3a735642091c67fa698f
  dx_mm: 9.639350339862151
  dy_mm: 32.83264969274285
  yaw_deg: -1.3823158548389154
  fitness: 4.317767279700235
  from_initial:
    dx_mm: 9.724032419555975
    dy_mm: 33.49479835625002
    yaw_deg: -1.348503516948964
  swing_mm: 53.15147510914392
- kind: translation
  direction_deg: 76.664
  chromosome:
  - b981147d329f93252f1a08a9dc782c
  dx_mm: 8.301538243647746
  dy_mm: 35.01930139579594
  yaw_deg: -2.2899565154078214
  fitness: 6.318597600567891
  from_initial:
    dx_mm: 8.098896264454737
    dy_mm: 35.36327910786679
    yaw_deg: -2.3934755457033865
  swing_mm: 40.9149754458933
- kind: translation
  direction_deg: 285.482
  chromosome:
  - 735642091c67ea698dc727fb1f8c7a
  dx_mm: 10.108272959064081
  dy_mm: -36.49363521243339
  yaw_deg: -1.586356246041844
  fitness: 8.389247413077646
  from_initial:
    dx_mm: 10.228141872744345
    dy_mm: -36.897130366749714
    yaw_deg: -1.6907154300742824
  swing_mm: 48.355127824671655
- kind: translation
  direction_deg: 287.969
  chromosome:
  - 735642091c67fa698fc727fb1f8c3a
  dx_mm: 11.416570716516706
  dy_mm: -35.20225078331709
  yaw_deg: -1.2610288386014425
  fitness: 5.644196952694776
  from_initial:
    dx_mm: 10.930036442779286
    dy_mm: -35.16273379622282
    yaw_deg: -1.3342271715360499
  swing_mm: 48.76645694855433
- kind: translation
  direction_deg: 288.381
  chromosome:
  - 38d804059670f6e3988ca9bde073c5
  dx_mm: 11.293583703967126
  dy_mm: -33.98641490848402
  yaw_deg: 1.490436849382814
  fitness: 6.363805021772384
  from_initial:
    dx_mm: 11.825550870692403
    dy_mm: -34.87176323419201
    yaw_deg: 1.3342272114055749
  swing_mm: 49.83752610594227
- kind: translation
  direction_deg: 291.001
  chromosome:
  - 7306e2082877ea4a82c53f861f8ea0
  dx_mm: 10.034355744716652
  dy_mm: -26.13951249661408
  yaw_deg: -1.1670838543262416
  fitness: 10.741755002965183
  from_initial:
    dx_mm: 10.981053744996633
    dy_mm: -28.180375078634086
    yaw_deg: -1.2158815301281114
  swing_mm: 57.05444411100575
- kind: translation
  direction_deg: 295.831
  chromosome:
  - 89fc6742d4a3929067d376360362b2
  dx_mm: 10.851577874561185
  dy_mm: -22.416132742162063
  yaw_deg: -0.10424744134885189
  fitness: 5.906838987295007
  from_initial:
    dx_mm: 10.874406196002417
    dy_mm: -20.316856945108256
    yaw_deg: -0.505289028805266
  swing_mm: 6.5194697609813925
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
  direction_deg: 299.557
  chromosome:
  - b4bae7fc99674abbeb90aa816ac9bf
  dx_mm: 10.486487855532701
  dy_mm: -18.491549939768614
  yaw_deg: 1.365936050433544
  fitness: 3.0602312813193504
  from_initial:
    dx_mm: 10.24084353767531
    dy_mm: -18.350890502632936
    yaw_deg: 0.9657240599901283
  swing_mm: 2.7927532620667423
- kind: translation
  direction_deg: 302.917
  chromosome:
  - b3bae5ed89474aabcc90aa516ab9bf
  dx_mm: 11.009506426835397
  dy_mm: -17.006858132906572
  yaw_deg: 1.0922418144518597
  fitness: 2.833548347178531
  from_initial:
    dx_mm: 10.243045572255472
    dy_mm: -17.05112138678348
    yaw_deg: 0.7647486950535453
  swing_mm: 3.058493852748633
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
  direction_deg: 314.661
  chromosome:
  - fe1fe70f448d66849c7c3d97297aad
  dx_mm: 10.21349828409587
  dy_mm: -10.335002681671323
  yaw_deg: -4.539923912905078
  fitness: 3.2888642323210626
  from_initial:
    dx_mm: 10.015595209419171
    dy_mm: -10.305076637153794
    yaw_deg: -4.593898839435983
  swing_mm: 8.68621329439384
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
  direction_deg: 335.696
  chromosome:
  - 9546616f559cb554310376b95b45bd
  dx_mm: 11.099107243637228
  dy_mm: -5.0122596801715495
  yaw_deg: -0.35509259963277917
  fitness: 4.567121751551927
  from_initial:
    dx_mm: 9.671187360474146
    dy_mm: -5.047133397972118
    yaw_deg: -0.458369466508484
  swing_mm: 3.978174041383919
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
  direction_deg: 27.351
  chromosome:
  - a4a79127bdace975ee6a82f206a289
  dx_mm: 10.668209192093403
  dy_mm: 5.518291233056816
  yaw_deg: -0.08429111872498479
  fitness: 3.9785991868429704
  from_initial:
    dx_mm: 10.453907008493227
    dy_mm: 6.017831961027918
    yaw_deg: -0.17275822759933943
  swing_mm: 3.6734516621915936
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
  direction_deg: 55.907
  chromosome:
  - 4b551a9645526f558eb55424038697
  dx_mm: 10.439417111966087
  dy_mm: 15.423154926097517
  yaw_deg: 0.5919258149398402
  fitness: 3.047949533807857
  from_initial:
    dx_mm: 10.209264341717946
    dy_mm: 15.402097582800602
    yaw_deg: 0.6611807136656671
  swing_mm: 2.624338674439426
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
  direction_deg: 61.779
  chromosome:
  - 4b45189536406f557eb54414036698
  dx_mm: 10.006801761175577
  dy_mm: 18.645809891762347
  yaw_deg: -1.1557933893865902
  fitness: 3.2060912621497386
  from_initial:
    dx_mm: 10.240603171319805
    dy_mm: 18.353936050196697
    yaw_deg: -0.9666021584839143
  swing_mm: 2.654463417204736
- kind: translation
  direction_deg: 62.518
  chromosome:
  - 01e028f159c27885c183dbbbf0bc72
  dx_mm: 10.585746133526792
  dy_mm: 20.350597917438165
  yaw_deg: 6.195840540282944
  fitness: 3.214657638309486
  from_initial:
    dx_mm: 8.90457100469414
    dy_mm: 18.30618879416753
    yaw_deg: 5.829234012592103
  swing_mm: 4.233146351622092
- kind: translation
  direction_deg: 62.628
  chromosome:
  - 01e028d365c07895c073db9bf0bb72
  dx_mm: 11.567278941958755
  dy_mm: 22.342575542593167
  yaw_deg: 5.294640386064373
  fitness: 2.982251496461544
  from_initial:
    dx_mm: 11.407195037767533
    dy_mm: 22.195984109167103
    yaw_deg: 5.350656877477204
  swing_mm: 4.072078036483606
- kind: translation
  direction_deg: 66.811
  chromosome:
  - 01e028d365c07a85c173db9bf0bb72
  dx_mm: 10.417866883923342
  dy_mm: 24.319828808263296
  yaw_deg: 6.9520975697147565
  fitness: 2.969163356791163
  from_initial:
    dx_mm: 10.074500696082628
    dy_mm: 23.984355837238866
    yaw_deg: 6.942246389116088
  swing_mm: 2.43532970040003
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
  direction_deg: 70.704
  chromosome:
  - b981147e32bf93252f1a08a9dc782c
  dx_mm: 10.578955680705564
  dy_mm: 30.215361325378307
  yaw_deg: -3.546234978804241
  fitness: 11.122059716163733
  from_initial:
    dx_mm: 10.117014728894544
    dy_mm: 30.22754916177751
    yaw_deg: -3.596900780143104
  swing_mm: 44.059744126622235
- kind: translation
  direction_deg: 72.436
  chromosome:
  - b981047c329f93252f1a08a9dc782c
  dx_mm: 10.331387430482785
  dy_mm: 32.63992414852808
  yaw_deg: -3.1326146782419633
  fitness: 4.532175390374653
  from_initial:
    dx_mm: 10.462061091953224
    dy_mm: 32.89764636804906
    yaw_deg: -3.451998312236173
  swing_mm: 42.15835969334471
- kind: translation
  direction_deg: 71.97
  chromosome:
  - 8ca9bde073c538d804059670f6e398
  dx_mm: 11.226632900582718
  dy_mm: 34.49109403928608
  yaw_deg: 1.4761631790813687
  fitness: 5.602737567916409
  from_initial:
    dx_mm: 10.930036416090271
    dy_mm: 35.162734110485154
    yaw_deg: 1.3342272780108793
  swing_mm: 48.86555031830146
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
  direction_deg: 291.882
  chromosome:
  - 93252e1a08a9dc782cbb81147d329f
  dx_mm: 12.979276708123354
  dy_mm: -32.31673348573294
  yaw_deg: -2.0853050738607113
  fitness: 5.056384631082233
  from_initial:
    dx_mm: 13.110180691501869
    dy_mm: -32.931197049909414
    yaw_deg: -2.1518650997026407
  swing_mm: 47.83605564009422
- kind: translation
  direction_deg: 298.064
  chromosome:
  - ed3ec60f44797c3256784e1d499869
  dx_mm: 13.06308982537503
  dy_mm: -24.502060502573332
  yaw_deg: -5.920924138058542
  fitness: 1.6228235858382904
  from_initial:
    dx_mm: 12.944323829617625
    dy_mm: -25.034452911162596
    yaw_deg: -6.26725947401142
  swing_mm: 2.079040140366709
- kind: translation
  direction_deg: 300.402
  chromosome:
  - fe1fe70f448d7c3453777a3c2b9a4d
  dx_mm: 13.467154701458025
  dy_mm: -22.952665224144752
  yaw_deg: -5.349165347663069
  fitness: 7.432802637277275
  from_initial:
    dx_mm: 10.090498501418047
    dy_mm: -18.951862638837895
    yaw_deg: -4.517654446392451
  swing_mm: 5.899356910000388
- kind: translation
  direction_deg: 300.678
  chromosome:
  - ff1ef70f437e8c2562778a4c0a9c0e
  dx_mm: 12.451053505802708
  dy_mm: -20.988541765202662
  yaw_deg: -5.223097804193268
  fitness: 5.492310392873165
  from_initial:
    dx_mm: 11.912316133894658
    dy_mm: -20.97389442129095
    yaw_deg: -5.451305433623137
  swing_mm: 6.636986570825405
- kind: translation
  direction_deg: 306.797
  chromosome:
  - 89fe6743d4a3929067d176340362b2
  dx_mm: 13.500811708037443
  dy_mm: -18.04894216092822
  yaw_deg: 2.82349671249757
  fitness: 5.399125224007889
  from_initial:
    dx_mm: 13.176760947061737
    dy_mm: -18.219808702042016
    yaw_deg: 3.0774084470060292
  swing_mm: 13.390061289194007
- kind: translation
  direction_deg: 306.559
  chromosome:
  - ed1ec60f45797c3256784e1d499069
  dx_mm: 12.693396534592608
  dy_mm: -17.117525708786218
  yaw_deg: -4.71303881947143
  fitness: 2.8722715850274314
  from_initial:
    dx_mm: 12.641819011815226
    dy_mm: -17.773190738595407
    yaw_deg: -5.042041623036895
  swing_mm: 3.1187847022708532
- kind: translation
  direction_deg: 313.02
  chromosome:
  - ec1ed60f547b7c2562784e1d09907a
  dx_mm: 13.458855203685989
  dy_mm: -14.422646948577743
  yaw_deg: -2.4991806336560947
  fitness: 1.815249863439971
  from_initial:
    dx_mm: 13.075253468640135
    dy_mm: -14.725174926161293
    yaw_deg: -2.9633724295185697
  swing_mm: 3.624024605862486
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
  direction_deg: 320.06
  chromosome:
  - fd0e350f567d7c3364884e3c198268
  dx_mm: 12.523355508881387
  dy_mm: -10.485866355031128
  yaw_deg: -1.4045622423133866
  fitness: 4.861445350069962
  from_initial:
    dx_mm: 13.090083538207669
    dy_mm: -10.50955989548908
    yaw_deg: -1.6255723498582413
  swing_mm: 5.540841832763441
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
  direction_deg: 335.315
  chromosome:
  - f37e958975c3845bbbf0bb7301f028
  dx_mm: 12.12370734942521
  dy_mm: -5.572440732338011
  yaw_deg: 2.38782023327066
  fitness: 7.1390089731580195
  from_initial:
    dx_mm: 11.71684180121095
    dy_mm: -5.432757712128253
    yaw_deg: 2.471344842455945
  swing_mm: 14.21893526974666
- kind: translation
  direction_deg: 346.08
  chromosome:
  - e24d20ff708d966060f370c6595844
  dx_mm: 13.387038904999027
  dy_mm: -3.3180346788365576
  yaw_deg: -3.00702143468619
  fitness: 3.655063650640768
  from_initial:
    dx_mm: 12.744092052583749
    dy_mm: -3.559420873955589
    yaw_deg: -2.8993811002463277
  swing_mm: 8.045144801974816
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
  direction_deg: 13.529
  chromosome:
  - 1db2dfa6a7fb0c8f39699f8f008f72
  dx_mm: 13.06420252838712
  dy_mm: 3.143349891321293
  yaw_deg: 2.8786384504673337
  fitness: 4.090556254694976
  from_initial:
    dx_mm: 11.20357946549666
    dy_mm: 3.63588010093974
    yaw_deg: 2.28607065124552
  swing_mm: 8.993411587395741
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
  direction_deg: 32.924
  chromosome:
  - d841675b588fed5c45957d7e157a23
  dx_mm: 12.808510537719817
  dy_mm: 8.293703816031364
  yaw_deg: 0.166237864839687
  fitness: 2.4983925272686833
  from_initial:
    dx_mm: 15.076885830238849
    dy_mm: 6.903886743863422
    yaw_deg: 1.337402276902388
  swing_mm: 2.3486644048058216
- kind: translation
  direction_deg: 40.891
  chromosome:
  - 03e01cff753084d1cd957f3cf2aaac
  dx_mm: 12.614704322855083
  dy_mm: 10.923655328641113
  yaw_deg: 2.7992502178056666
  fitness: 4.952059607256556
  from_initial:
    dx_mm: 12.724822240773156
    dy_mm: 11.012332595346022
    yaw_deg: 2.6315363410234496
  swing_mm: 7.157831501959522
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 03f129f56e8787b2e383db9df0ab75
  dx_mm: 13.233794537870946
  dy_mm: 13.072931516130097
  yaw_deg: 2.4378525081233726
  fitness: 1.7161591337712279
  from_initial:
    dx_mm: 13.136994849237743
    dy_mm: 13.678042482821969
    yaw_deg: 2.5665151354102695
  swing_mm: 3.32012483772655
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
  direction_deg: 52.642
  chromosome:
  - 080199fcad3f243b507d69a7be3a8d
  dx_mm: 13.091198481925485
  dy_mm: 17.148823502891446
  yaw_deg: 6.7056694231646805
  fitness: 5.194978340359077
  from_initial:
    dx_mm: 14.014948573899037
    dy_mm: 18.255030447023138
    yaw_deg: 5.415259601936108
  swing_mm: 9.476301804891666
- kind: translation
  direction_deg: 54.512
  chromosome:
  - 8603cbfcad4e3c89cb6d6f98be2b6c
  dx_mm: 13.809954263447903
  dy_mm: 19.369709966229372
  yaw_deg: 0.26744429411513215
  fitness: 6.586374317978347
  from_initial:
    dx_mm: 13.005830217746283
    dy_mm: 19.541281659214466
    yaw_deg: 0.4572471957046853
  swing_mm: 6.512419909793773
- kind: translation
  direction_deg: 58.582
  chromosome:
  - 01e028e365c07885c173db9bf0bb72
  dx_mm: 12.576170043911446
  dy_mm: 20.58891326426581
  yaw_deg: 4.6965924450701895
  fitness: 3.92739872679892
  from_initial:
    dx_mm: 11.764925657870087
    dy_mm: 19.344212358442064
    yaw_deg: 4.557965187268224
  swing_mm: 4.656255117322957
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
  direction_deg: 68.473
  chromosome:
  - 231c70e0f3d4bff66258c76d9bd56e
  dx_mm: 12.680834375835763
  dy_mm: 32.148500337049
  yaw_deg: 3.0214043168584466
  fitness: 7.99783827731615
  from_initial:
    dx_mm: 11.898058163902702
    dy_mm: 32.60373128242052
    yaw_deg: 2.5135656015356465
  swing_mm: 25.295375665051225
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
  direction_deg: 290.885
  chromosome:
  - fe52415264905038e48802b633ab42
  dx_mm: 14.68597132448015
  dy_mm: -38.489758122898145
  yaw_deg: -7.1744528504157765
  fitness: 26.41411182208074
  from_initial:
    dx_mm: 12.851603104618922
    dy_mm: -37.93205243307823
    yaw_deg: -7.4232935002927425
  swing_mm: 25.396917644757476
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
  direction_deg: 296.14
  chromosome:
  - fe54b05274c05038c48802f633ab42
  dx_mm: 14.44835603259974
  dy_mm: -29.440956124284988
  yaw_deg: -6.07156523768879
  fitness: 29.67394235317663
  from_initial:
    dx_mm: 14.764874508395486
    dy_mm: -29.92450714754148
    yaw_deg: -6.393202542714947
  swing_mm: 28.26661385657836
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
  direction_deg: 300.007
  chromosome:
  - fe1fe70f448d7c235c877b3d2c9abe
  dx_mm: 14.496456151117483
  dy_mm: -25.10104528900644
  yaw_deg: -7.2928544208698725
  fitness: 5.175118518737208
  from_initial:
    dx_mm: 13.79748320365163
    dy_mm: -24.925457781008472
    yaw_deg: -7.5205859013966
  swing_mm: 4.857088287765003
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
  direction_deg: 305.242
  chromosome:
  - fe1ee70f447e8b2463777a440a9c0e
  dx_mm: 15.293862851475325
  dy_mm: -21.647017475661585
  yaw_deg: -4.675518636608874
  fitness: 4.430037945123003
  from_initial:
    dx_mm: 14.65856611874491
    dy_mm: -21.731908699499744
    yaw_deg: -5.020291304640888
  swing_mm: 3.8989617701116224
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
  direction_deg: 316.462
  chromosome:
  - 4b5c8efe3d17956c7d086b26d84159
  dx_mm: 14.102188022519616
  dy_mm: -13.40042931551346
  yaw_deg: 1.331464641299195
  fitness: 3.551386042518156
  from_initial:
    dx_mm: 13.821890723746295
    dy_mm: -14.308283212878502
    yaw_deg: 1.5652082188766459
  swing_mm: 3.0463424511820194
- kind: translation
  direction_deg: 324.538
  chromosome:
  - 5b588efe3d07956d7d086b26d84159
  dx_mm: 14.353819996586136
  dy_mm: -10.223937769966792
  yaw_deg: 0.4558206516271144
  fitness: 2.705171310070127
  from_initial:
    dx_mm: 14.372034570279931
    dy_mm: -10.222860103435602
    yaw_deg: 0.2317585190999004
  swing_mm: 2.573341066750362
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
  direction_deg: 343.228
  chromosome:
  - 9546616f559cb554310376b95b4539
  dx_mm: 15.361480832756072
  dy_mm: -4.62958862463576
  yaw_deg: -0.505222495515841
  fitness: 3.142705205082068
  from_initial:
    dx_mm: 14.578313840648793
    dy_mm: -3.940962524368546
    yaw_deg: -0.47333205238334713
  swing_mm: 2.8265354377419443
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
  direction_deg: 9.827
  chromosome:
  - 1dbaef86ac2b1c8d5d6b9e9f109f72
  dx_mm: 15.547024838108747
  dy_mm: 2.692955496372953
  yaw_deg: 5.069752255373222
  fitness: 2.7197525870850465
  from_initial:
    dx_mm: 15.126787876444705
    dy_mm: 2.406176266426283
    yaw_deg: 4.921667095153323
  swing_mm: 8.183435639305248
- kind: translation
  direction_deg: 16.509
  chromosome:
  - 6ab99ea4bac6fc89464aabce90aa63
  dx_mm: 15.462911950936443
  dy_mm: 4.583097227545238
  yaw_deg: 0.8628701370096636
  fitness: 3.324095205560625
  from_initial:
    dx_mm: 14.578313862218721
    dy_mm: 3.9409625078955886
    yaw_deg: 0.4733320506434114
  swing_mm: 2.925641876754024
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
  direction_deg: 40.229
  chromosome:
  - 03e129f47f9787b1e283da9cf0aa84
  dx_mm: 15.482851962233166
  dy_mm: 13.097389392510525
  yaw_deg: 2.8975688984903742
  fitness: 3.9235161066210873
  from_initial:
    dx_mm: 15.608343824395254
    dy_mm: 13.856486459588897
    yaw_deg: 3.0506569263320253
  swing_mm: 3.7604862104531627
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
  direction_deg: 49.618
  chromosome:
  - 03e109f66f8587b1e283dabdf0ab84
  dx_mm: 14.397499378797487
  dy_mm: 16.92798689533213
  yaw_deg: 4.611223271758179
  fitness: 2.2527587379271687
  from_initial:
    dx_mm: 14.207455477260938
    dy_mm: 17.2962309616182
    yaw_deg: 4.6129318481694
  swing_mm: 3.533082961139381
- kind: translation
  direction_deg: 50.435
  chromosome:
  - 01e038f45f849874c373dbbbf0bb73
  dx_mm: 15.415030990113026
  dy_mm: 18.65660046629144
  yaw_deg: 4.887077921690891
  fitness: 7.39546981612815
  from_initial:
    dx_mm: 14.634200890251167
    dy_mm: 18.549793152660055
    yaw_deg: 5.100540712553131
  swing_mm: 6.637663763878975
- kind: translation
  direction_deg: 55.066
  chromosome:
  - 160792e5f9eb5b885667cd058bf762
  dx_mm: 14.653050146480307
  dy_mm: 20.977920802618318
  yaw_deg: 4.148388106205274
  fitness: 5.3345717069164005
  from_initial:
    dx_mm: 14.352575336537509
    dy_mm: 21.56709552202362
    yaw_deg: 3.8588011032231226
  swing_mm: 5.525863455509278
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
  direction_deg: 57.316
  chromosome:
  - 01e018d365c17885c283dcabf0bb72
  dx_mm: 15.97775015112426
  dy_mm: 24.90279882963517
  yaw_deg: 7.462689771368467
  fitness: 4.569548684748775
  from_initial:
    dx_mm: 13.897922661700632
    dy_mm: 22.15997074036853
    yaw_deg: 6.92134579922768
  swing_mm: 2.911183859496964
- kind: translation
  direction_deg: 60.098
  chromosome:
  - 01e018d466f2888dc373dbacf0bb72
  dx_mm: 15.207122773088606
  dy_mm: 26.443564299232065
  yaw_deg: 7.74577974545231
  fitness: 5.917203089504725
  from_initial:
    dx_mm: 13.543397058919075
    dy_mm: 24.716624214060115
    yaw_deg: 7.380186616708815
  swing_mm: 3.7475497854922772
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
  direction_deg: 293.239
  chromosome:
  - ba7ff5471ab08aa31b393bd6c30deb
  - 3a25d5571f808aa31fa77bd6c30dcf
  dx_mm: 16.78897124211446
  dy_mm: -39.09724040639868
  yaw_deg: 0.5274545251154642
  fitness: 10.185951163790415
  from_initial:
    dx_mm: 17.41117655587575
    dy_mm: -38.0255751816901
    yaw_deg: 0.709834174395757
  swing_mm: 6.347670115309107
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
  direction_deg: 300.391
  chromosome:
  - 3af63f5a1d4caaa7152a19c6e35682
  - 32efbf581d578aa715a71fa9c14ec4
  dx_mm: 16.99821705912332
  dy_mm: -28.983576463079046
  yaw_deg: 8.437505891568945
  fitness: 8.503502312538355
  from_initial:
    dx_mm: 17.24134694454692
    dy_mm: -29.180898140368097
    yaw_deg: 8.51849203945259
  swing_mm: 6.943363890924912
- kind: translation
  direction_deg: 302.863
  chromosome:
  - fe9f570f538d7c2444877a29c14ec4
  dx_mm: 16.39822493967625
  dy_mm: -25.38404046604225
  yaw_deg: -6.729002154532789
  fitness: 7.23368186083937
  from_initial:
    dx_mm: 16.266640547890397
    dy_mm: -25.160383277019143
    yaw_deg: -6.9220598600138095
  swing_mm: 6.875684134816259
- kind: translation
  direction_deg: 305.972
  chromosome:
  - fe1ee70f447e7b2463777a4d0a9c0e
  dx_mm: 16.37406564398491
  dy_mm: -22.56029064242487
  yaw_deg: -5.9159646326671815
  fitness: 3.2651932062517823
  from_initial:
    dx_mm: 15.683075151549174
    dy_mm: -23.208689694831527
    yaw_deg: -6.211873028983973
  swing_mm: 2.991801287138298
- kind: translation
  direction_deg: 310.439
  chromosome:
  - fe1ee60f547b7c3462784e1d099178
  dx_mm: 17.71246076263703
  dy_mm: -20.78366550710399
  yaw_deg: -5.067087614866482
  fitness: 2.855536637084465
  from_initial:
    dx_mm: 17.296472372618176
    dy_mm: -20.784035604523453
    yaw_deg: -5.2132385943213935
  swing_mm: 2.702798038905424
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
  direction_deg: 316.399
  chromosome:
  - fc0ee50f547a7b3462784e1e09a178
  dx_mm: 17.742319210021655
  dy_mm: -16.89624954887327
  yaw_deg: -3.321961859098427
  fitness: 1.8476649937637097
  from_initial:
    dx_mm: 17.77122676027695
    dy_mm: -17.403867718887785
    yaw_deg: -3.713165997251495
  swing_mm: 1.610683244705484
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
  direction_deg: 326.494
  chromosome:
  - fe1ee60f547b7c346279ce1d099178
  dx_mm: 16.802709347131398
  dy_mm: -11.12420836581615
  yaw_deg: -1.2752540080657218
  fitness: 4.1163483633475355
  from_initial:
    dx_mm: 16.19504368413484
    dy_mm: -11.033077619405345
    yaw_deg: -1.6857379943718505
  swing_mm: 19.572515101603397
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
  direction_deg: 336.626
  chromosome:
  - b7c323c5dfbf9d6a16a818f5ea113a
  dx_mm: 16.006519241790983
  dy_mm: -6.917856477660059
  yaw_deg: -0.23739316294635138
  fitness: 4.782450163276845
  from_initial:
    dx_mm: 14.922936319141723
    dy_mm: -6.193975066736829
    yaw_deg: -0.35885674372124193
  swing_mm: 9.936516895838224
- kind: translation
  direction_deg: 345.452
  chromosome:
  - fcad3f2c7bcb5d6fa7be2b5c6603a9
  dx_mm: 16.452283501766978
  dy_mm: -4.26945618627155
  yaw_deg: 1.854575175715278
  fitness: 3.926380782431167
  from_initial:
    dx_mm: 14.919198367681197
    dy_mm: -4.483310859272848
    yaw_deg: 2.0112094720849987
  swing_mm: 7.545695614882414
- kind: translation
  direction_deg: 349.891
  chromosome:
  - fc9d3f2c79cb5d6fa7be2b5c6603a9
  dx_mm: 16.266899768944267
  dy_mm: -2.9001798094742646
  yaw_deg: 1.3473175979774152
  fitness: 4.605588608269879
  from_initial:
    dx_mm: 13.818850887425972
    dy_mm: -3.1328907341200076
    yaw_deg: 1.3437611992540024
  swing_mm: 8.941786964997762
- kind: translation
  direction_deg: 356.559
  chromosome:
  - fcad4f2c79c85e6f9cbe2b5c7603a9
  dx_mm: 17.94532007562661
  dy_mm: -1.0791508625797324
  yaw_deg: 1.4255002920449793
  fitness: 5.095293073385009
  from_initial:
    dx_mm: 16.039937364081972
    dy_mm: -1.3858236362186038
    yaw_deg: 1.22163239740768
  swing_mm: 10.542186016440002
- kind: translation
  direction_deg: 4.476
  chromosome:
  - 0352b189fc5641d4a3a19067d38637
  dx_mm: 17.008146653475215
  dy_mm: 1.3314212998488864
  yaw_deg: -1.0137774276737974
  fitness: 5.32267239464932
  from_initial:
    dx_mm: 16.297884435097174
    dy_mm: 1.403112683554081
    yaw_deg: -1.121383116766457
  swing_mm: 10.281669823321385
- kind: translation
  direction_deg: 13.367
  chromosome:
  - 03629189fc5641d5a3a29057d38535
  dx_mm: 16.590907725907876
  dy_mm: 3.942466039101766
  yaw_deg: -1.7313898508496934
  fitness: 2.803542808878041
  from_initial:
    dx_mm: 16.671785800601004
    dy_mm: 3.7719500616377815
    yaw_deg: -1.9397009685134332
  swing_mm: 7.701851683839318
- kind: translation
  direction_deg: 15.219
  chromosome:
  - 69bbadb4aae5fc79684aabdb90aa71
  dx_mm: 17.439177052424593
  dy_mm: 4.744387008962045
  yaw_deg: 0.3386882836941738
  fitness: 2.6712121336570647
  from_initial:
    dx_mm: 16.55680611364584
    dy_mm: 4.253620494884485
    yaw_deg: -0.07707813682034319
  swing_mm: 2.4846881854123524
- kind: translation
  direction_deg: 20.686
  chromosome:
  - 68bb2db4aae4fc79684aabdb90aa71
  dx_mm: 17.019140649284562
  dy_mm: 6.42629302899952
  yaw_deg: -0.6277230273553527
  fitness: 4.439582362470162
  from_initial:
    dx_mm: 15.290407536937474
    dy_mm: 5.827233309767184
    yaw_deg: -1.1331075625751033
  swing_mm: 4.727995414960258
- kind: translation
  direction_deg: 27.179
  chromosome:
  - 0a9178fc0ed60f548a7c2462784d1c
  dx_mm: 17.016343137532115
  dy_mm: 8.737157698769215
  yaw_deg: -2.019519480348469
  fitness: 1.6415459541468427
  from_initial:
    dx_mm: 17.06814622769423
    dy_mm: 8.267277074732386
    yaw_deg: -2.566515151900696
  swing_mm: 3.2979081681593154
- kind: translation
  direction_deg: 32.388
  chromosome:
  - 58bb2db4aac4fc79684aabdb80aa71
  dx_mm: 16.26181886778197
  dy_mm: 10.31518604422482
  yaw_deg: -0.4852173507392543
  fitness: 3.093588138646702
  from_initial:
    dx_mm: 15.265350322176785
    dy_mm: 9.509830792712997
    yaw_deg: -0.8924489170048431
  swing_mm: 10.89505275823587
- kind: translation
  direction_deg: 36.323
  chromosome:
  - 4542af76ab96cc0ac32465902505f2
  dx_mm: 16.910946427743326
  dy_mm: 12.43276006197454
  yaw_deg: -2.982599294786776
  fitness: 42.195280114524074
  from_initial:
    dx_mm: 16.4447529501011
    dy_mm: 12.756577508184428
    yaw_deg: -3.41206023958
  swing_mm: 64.39873896237282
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
  direction_deg: 52.753
  chromosome:
  - 080199fcad3f2c3bd07d6da7be2b8d
  dx_mm: 17.8387608684085
  dy_mm: 23.461406579557746
  yaw_deg: 7.964565694023087
  fitness: 3.770610011473264
  from_initial:
    dx_mm: 17.688548185067013
    dy_mm: 23.201982515318015
    yaw_deg: 7.894943010697157
  swing_mm: 10.018369548453467
- kind: translation
  direction_deg: 55.73
  chromosome:
  - 01e018f465f28885c383dbacf0ba72
  dx_mm: 16.703604052081637
  dy_mm: 24.514348514783084
  yaw_deg: 5.815923723200602
  fitness: 3.299635955578732
  from_initial:
    dx_mm: 16.44714463866046
    dy_mm: 24.484740367602484
    yaw_deg: 5.888424367518751
  swing_mm: 2.6458203858150933
- kind: translation
  direction_deg: 57.586
  chromosome:
  - 28a3d2b4d1b3b3c24001ab4fc57861
  - 28a3d2aed1a38d9b6fccedbec57841
  - 78ff49afc73b899b6fccedbecc6841
  - 37fd498fc71b8d9b6fccedbecc54bd
  dx_mm: 16.620401051577137
  dy_mm: 26.17527222013894
  yaw_deg: 5.432980572914945
  fitness: 20.64897367295631
  from_initial:
    dx_mm: 17.886400377235372
    dy_mm: 26.66084963536723
    yaw_deg: 4.620965045435869
  swing_mm: 42.87035564523815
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
  direction_deg: 299.497
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2538cc60cbb86771c31333367e205
  dx_mm: 19.367074875391403
  dy_mm: -34.23499430583304
  yaw_deg: 2.7981205038779944
  fitness: 16.44615444723457
  from_initial:
    dx_mm: 15.223250885297622
    dy_mm: -29.39194997564871
    yaw_deg: 2.2219359835654795
  swing_mm: 13.85844770975439
- kind: translation
  direction_deg: 301.809
  chromosome:
  - 3af63f5a1d6caaa7952a19d6c35e82
  - 32efbf5a1d578aa715a75fadc14ec4
  dx_mm: 18.6301374714074
  dy_mm: -30.036303031226776
  yaw_deg: 6.3350070518621475
  fitness: 4.813615826859303
  from_initial:
    dx_mm: 18.654150297202015
    dy_mm: -31.03463341810234
    yaw_deg: 6.502908784614409
  swing_mm: 3.4684602935808355
- kind: translation
  direction_deg: 303.366
  chromosome:
  - 3af63f5a1d4caaa7952a19d6c35e82
  - 32efbf5a1d578aa715a75fadc14ec4
  dx_mm: 19.39716476595877
  dy_mm: -29.455708234029792
  yaw_deg: 5.4586103623917435
  fitness: 6.37995904735169
  from_initial:
    dx_mm: 16.943648912488825
    dy_mm: -24.94177092595016
    yaw_deg: 3.4344440562846215
  swing_mm: 4.511541452312766
- kind: translation
  direction_deg: 303.969
  chromosome:
  - 3af63f5a1d4caaa7152a19d6e35682
  - 32efbf5a1d578aa715a75fa9c14ec4
  dx_mm: 18.372751091206418
  dy_mm: -27.270962165235524
  yaw_deg: 5.965230105846784
  fitness: 7.712071805970286
  from_initial:
    dx_mm: 18.370020057138532
    dy_mm: -27.791710829912173
    yaw_deg: 6.099969837377716
  swing_mm: 6.208409520806458
- kind: translation
  direction_deg: 305.598
  chromosome:
  - fe1fe70f458d7c2453777a3c0b9a3d
  dx_mm: 18.03865167660823
  dy_mm: -25.1976517230923
  yaw_deg: -5.927963932585141
  fitness: 4.895711323527497
  from_initial:
    dx_mm: 18.503763277047234
    dy_mm: -26.329306687581486
    yaw_deg: -6.456763733930808
  swing_mm: 2.983404777249435
- kind: translation
  direction_deg: 308.883
  chromosome:
  - f7fc6641d4a3a29058c3842f0352c0
  dx_mm: 18.59550465923136
  dy_mm: -23.059944048447633
  yaw_deg: -2.6333945424052994
  fitness: 5.0943957421791985
  from_initial:
    dx_mm: 17.99267470612284
    dy_mm: -22.912796808819603
    yaw_deg: -2.7919832342325326
  swing_mm: 12.556268979821649
- kind: translation
  direction_deg: 312.176
  chromosome:
  - fe1ee60f547b7c3462784e1d099278
  dx_mm: 19.07446830033485
  dy_mm: -21.054254721305554
  yaw_deg: -5.023114890376607
  fitness: 3.717369718173154
  from_initial:
    dx_mm: 18.574994779782397
    dy_mm: -20.862834646593054
    yaw_deg: -5.17963233473553
  swing_mm: 3.572315700221476
- kind: translation
  direction_deg: 313.68
  chromosome:
  - fd1ed60f557b7c3462784e1d0b9078
  dx_mm: 18.301650419360016
  dy_mm: -19.164979677084546
  yaw_deg: -3.874530797664934
  fitness: 2.7114610063079096
  from_initial:
    dx_mm: 18.257388000639963
    dy_mm: -19.820479682374845
    yaw_deg: -4.343130083626085
  swing_mm: 2.3082580301568982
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
  direction_deg: 320.644
  chromosome:
  - fd1ed60f557b7c3422784e9d0b9078
  dx_mm: 19.244782773492055
  dy_mm: -15.78286972374645
  yaw_deg: -5.578296816408212
  fitness: 3.864768461428205
  from_initial:
    dx_mm: 18.91491997848006
    dy_mm: -16.06946311390412
    yaw_deg: -6.033373621857104
  swing_mm: 3.970021040010799
- kind: translation
  direction_deg: 326.069
  chromosome:
  - fd1abd0f567d7c3364884e3c099268
  dx_mm: 19.905216455745055
  dy_mm: -13.391616766143988
  yaw_deg: -2.810134663901628
  fitness: 4.311294175284452
  from_initial:
    dx_mm: 20.375539435381274
    dy_mm: -13.789028968195536
    yaw_deg: -2.9038266034270555
  swing_mm: 5.756430511057009
- kind: translation
  direction_deg: 331.717
  chromosome:
  - f66f9687b1e283cda9f0aa8603e129
  dx_mm: 19.403547253992006
  dy_mm: -10.440130052452629
  yaw_deg: 3.513721113106187
  fitness: 2.1667728299646165
  from_initial:
    dx_mm: 19.55404499705552
    dy_mm: -10.086258008476621
    yaw_deg: 3.6594388948745142
  swing_mm: 2.795816363631711
- kind: translation
  direction_deg: 333.484
  chromosome:
  - f66f8288b1e283cd8cf0aa9303e11a
  dx_mm: 19.206097601279595
  dy_mm: -9.582320549376103
  yaw_deg: 3.9284769416375593
  fitness: 2.180823443946935
  from_initial:
    dx_mm: 19.43123728307906
    dy_mm: -9.29205148605747
    yaw_deg: 3.952626681738353
  swing_mm: 2.8263865487009485
- kind: translation
  direction_deg: 340.26
  chromosome:
  - 0fc43e9b8d6bd154b601be7592c444
  dx_mm: 19.79086997536762
  dy_mm: -7.101711726679683
  yaw_deg: 1.3587178002835447
  fitness: 6.2602219756327955
  from_initial:
    dx_mm: 19.960881523015136
    dy_mm: -6.874386135806728
    yaw_deg: 1.2807812540591328
  swing_mm: 13.301150426536461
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
  direction_deg: 32.11
  chromosome:
  - 0b9168fc1ed60f557b7c2463784e1e
  dx_mm: 19.21064479915637
  dy_mm: 12.05533961839599
  yaw_deg: -2.6358840371750576
  fitness: 4.090407380704477
  from_initial:
    dx_mm: 20.1211546204083
    dy_mm: 11.833109977085835
    yaw_deg: -3.45939785880012
  swing_mm: 3.6951394101635566
- kind: translation
  direction_deg: 38.748
  chromosome:
  - 01e119f66e8787b1e2c3cb9df0aaaf
  dx_mm: 18.794523885010797
  dy_mm: 15.082948376443326
  yaw_deg: 4.600000374461886
  fitness: 9.711438976596114
  from_initial:
    dx_mm: 18.02715878240834
    dy_mm: 15.516168479171036
    yaw_deg: 4.565327526255117
  swing_mm: 10.48433128569978
- kind: translation
  direction_deg: 41.952
  chromosome:
  - 02e129f66f8785b1e193cb9df0aa84
  dx_mm: 18.613067311300263
  dy_mm: 16.731346095782726
  yaw_deg: 3.6907106069865088
  fitness: 3.075029770889561
  from_initial:
    dx_mm: 18.178747428569654
    dy_mm: 16.722931294014344
    yaw_deg: 3.799963275428231
  swing_mm: 6.657532510654399
- kind: translation
  direction_deg: 46.289
  chromosome:
  - 02e129f46f8787b1e283cb9df0aa84
  dx_mm: 18.268086716118624
  dy_mm: 19.10941794011407
  yaw_deg: 4.200095337386935
  fitness: 2.7825452671274764
  from_initial:
    dx_mm: 18.257385184503025
    dy_mm: 19.82047985373485
    yaw_deg: 4.343123025568994
  swing_mm: 2.322970567738967
- kind: translation
  direction_deg: 51.721
  chromosome:
  - 080399fcad3f3c7bd05d6fa7be2b5c
  dx_mm: 18.685436511026968
  dy_mm: 23.678045163889923
  yaw_deg: 3.058136069758133
  fitness: 4.377603795537934
  from_initial:
    dx_mm: 17.99269755638412
    dy_mm: 22.91282430869596
    yaw_deg: 2.791986618264049
  swing_mm: 12.981640176331046
- kind: translation
  direction_deg: 53.822
  chromosome:
  - 080199fcad3f2c3bd07d6fa7be2b8c
  dx_mm: 18.08677386863312
  dy_mm: 24.732695459417286
  yaw_deg: 6.438274078354738
  fitness: 4.614169460250977
  from_initial:
    dx_mm: 17.82472603063182
    dy_mm: 24.373442896128548
    yaw_deg: 6.449098897014743
  swing_mm: 10.840710329842674
- kind: translation
  direction_deg: 55.317
  chromosome:
  - c509c03ca17fd5e62d5558eaa5f3b3
  - cd10403eb13b58a0d67558eaa5e2a8
  dx_mm: 19.165611733847733
  dy_mm: 27.695889856638033
  yaw_deg: -6.171094528678752
  fitness: 6.940167758588637
  from_initial:
    dx_mm: 18.885105423161296
    dy_mm: 27.96717442218811
    yaw_deg: -6.335839578595139
  swing_mm: 5.127928307293861
- kind: translation
  direction_deg: 56.158
  chromosome:
  - c51c8a2c81a4d6356b504cd1cea04e
  - c598c83ce150597768745dc0b8e47f
  dx_mm: 19.544573765111796
  dy_mm: 29.149589864410146
  yaw_deg: -5.5702409503768555
  fitness: 10.078369055086949
  from_initial:
    dx_mm: 20.788973023690364
    dy_mm: 30.342413633025846
    yaw_deg: -5.847893560008567
  swing_mm: 29.37895689234486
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
  direction_deg: 305.294
  chromosome:
  - 3af63f5a1d4caaa7152a19d6c35e82
  - 32efbf5a1d578aa715a75fa9c14ec4
  dx_mm: 21.92816480897185
  dy_mm: -30.977259775333025
  yaw_deg: 6.692619404631733
  fitness: 5.7424763719572995
  from_initial:
    dx_mm: 22.73585090699038
    dy_mm: -31.097680829785887
    yaw_deg: 6.6972894543006225
  swing_mm: 4.531694043085406
- kind: translation
  direction_deg: 305.752
  chromosome:
  - 3afe3f5a1d4caaa7152a19d6c25e82
  - 32efbf5a1d568aa715a75fa9c04ed3
  dx_mm: 21.576868261312832
  dy_mm: -29.96964130565943
  yaw_deg: 7.643651694160829
  fitness: 4.699475037975524
  from_initial:
    dx_mm: 21.737198554143834
    dy_mm: -30.082108872359555
    yaw_deg: 7.360662731593392
  swing_mm: 4.174494510982162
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
  direction_deg: 312.079
  chromosome:
  - fc1ee70f452b7930017a394f09140a
  dx_mm: 21.841282175939725
  dy_mm: -24.18998136747809
  yaw_deg: -4.955683578985787
  fitness: 5.785169100574501
  from_initial:
    dx_mm: 21.881187077754163
    dy_mm: -23.873718901108514
    yaw_deg: -5.00293741272272
  swing_mm: 10.111137600478907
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
  direction_deg: 320.94
  chromosome:
  - fd0eb50f567d7c3364884e3c099268
  dx_mm: 20.507794768008257
  dy_mm: -16.642545730477924
  yaw_deg: -3.3255644496544816
  fitness: 3.458645644275853
  from_initial:
    dx_mm: 20.440468819704133
    dy_mm: -16.924267650993674
    yaw_deg: -3.464731311939803
  swing_mm: 5.662180739684442
- kind: translation
  direction_deg: 323.242
  chromosome:
  - 0dfa9d2aa701b33d822596a871280c
  - 297aade0a601b13da267949c7c3d97
  dx_mm: 21.345750107948
  dy_mm: -15.944169298436876
  yaw_deg: 0.07576390963508797
  fitness: 10.816382119769985
  from_initial:
    dx_mm: 21.35090975896955
    dy_mm: -15.6612651907298
    yaw_deg: -0.08737643360334595
  swing_mm: 20.146683799143513
- kind: translation
  direction_deg: 329.35
  chromosome:
  - f46e9887b1c483cc9cf0aa8303e13a
  dx_mm: 21.2469938703315
  dy_mm: -12.590301059543663
  yaw_deg: 3.3042691541385647
  fitness: 3.328493740349328
  from_initial:
    dx_mm: 21.375220063958825
    dy_mm: -12.548332677659793
    yaw_deg: 3.289164910085575
  swing_mm: 3.1711322363474577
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
  direction_deg: 338.482
  chromosome:
  - f56f8787b1e283c99df0aa8402e129
  dx_mm: 21.24016321323449
  dy_mm: -8.374515374930319
  yaw_deg: 3.930879133489549
  fitness: 3.6784317156905177
  from_initial:
    dx_mm: 21.115166618590788
    dy_mm: -8.34136342019994
    yaw_deg: 3.8214227120099706
  swing_mm: 3.845552922302966
- kind: translation
  direction_deg: 343.521
  chromosome:
  - f563f18875b374db9cf1bb8101e108
  dx_mm: 21.227342761049442
  dy_mm: -6.279460823062829
  yaw_deg: 5.601645461363013
  fitness: 4.088215555577196
  from_initial:
    dx_mm: 21.145118675785938
    dy_mm: -6.72757834656533
    yaw_deg: 5.63685315308494
  swing_mm: 6.1523060869269495
- kind: translation
  direction_deg: 348.079
  chromosome:
  - fc9d4c2c89c96d6f98be2b5c750397
  dx_mm: 21.546154770479028
  dy_mm: -4.548577399029387
  yaw_deg: 1.014470214650505
  fitness: 3.669001830764497
  from_initial:
    dx_mm: 20.602161425452945
    dy_mm: -5.144787272984267
    yaw_deg: 0.7025307971617455
  swing_mm: 7.698888432688907
- kind: translation
  direction_deg: 351.653
  chromosome:
  - 9536416f556db544130366984b4518
  dx_mm: 21.1795348502121
  dy_mm: -3.1073607302634385
  yaw_deg: -0.9701230610822065
  fitness: 2.90962382633224
  from_initial:
    dx_mm: 20.42873781828246
    dy_mm: -2.950533659268315
    yaw_deg: -0.8927855782347939
  swing_mm: 2.649159246223271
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
  direction_deg: 9.352
  chromosome:
  - 6ac9beb4bae7fc99674abbec90aa92
  dx_mm: 20.89677095971509
  dy_mm: 3.4413879505960683
  yaw_deg: 1.2041483825321158
  fitness: 3.1254488538264917
  from_initial:
    dx_mm: 20.4529568938648
    dy_mm: 3.0297653323241174
    yaw_deg: 0.8821638293876047
  swing_mm: 2.824203155246666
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
  direction_deg: 18.48
  chromosome:
  - 6ac9beb4bae7fc99674abbec80aa92
  dx_mm: 20.88408150858394
  dy_mm: 6.9796356491442255
  yaw_deg: 1.5270434676200848
  fitness: 4.886780626429323
  from_initial:
    dx_mm: 20.251102357257597
    dy_mm: 6.676756518435667
    yaw_deg: 1.221270548466853
  swing_mm: 4.491790856848802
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
  direction_deg: 30.336
  chromosome:
  - 0b9167fc1ec50f557c7c3363784e3b
  dx_mm: 21.569025054562836
  dy_mm: 12.622239459004422
  yaw_deg: -2.9425569497653985
  fitness: 2.799471383490795
  from_initial:
    dx_mm: 21.375219883338843
    dy_mm: 12.548332709944614
    yaw_deg: -3.289164869037778
  swing_mm: 2.614370824593293
- kind: translation
  direction_deg: 34.004
  chromosome:
  - 0b9a1dfe2fe70f448d7c2453377a4c
  dx_mm: 21.15324280991429
  dy_mm: 14.27038093317466
  yaw_deg: -3.8170216034168423
  fitness: 4.62505053957512
  from_initial:
    dx_mm: 21.037078200031935
    dy_mm: 13.47527675025325
    yaw_deg: -4.032886721673696
  swing_mm: 12.771047924758019
- kind: translation
  direction_deg: 39.268
  chromosome:
  - 02f14af66d9777b1c383cc9bf0a982
  dx_mm: 20.00159408823245
  dy_mm: 16.352380912731505
  yaw_deg: 3.4866534417116064
  fitness: 3.6458880402549907
  from_initial:
    dx_mm: 20.44048331203633
    dy_mm: 16.924271587727578
    yaw_deg: 3.4647209147207203
  swing_mm: 5.603844466556436
- kind: translation
  direction_deg: 40.077
  chromosome:
  - 191703f9f86d764bbc981fb8a67fa9
  dx_mm: 21.9115268200064
  dy_mm: 18.435984646705595
  yaw_deg: -1.2988949929812386
  fitness: 9.354012299786232
  from_initial:
    dx_mm: 19.7203700500175
    dy_mm: 19.61013258062615
    yaw_deg: -1.1860149414453272
  swing_mm: 8.969836057530497
- kind: translation
  direction_deg: 50.389
  chromosome:
  - 160792e5f9bb5b885667cd058bb762
  dx_mm: 21.509262337888266
  dy_mm: 25.99021365411467
  yaw_deg: 4.812139450900439
  fitness: 3.590134516268991
  from_initial:
    dx_mm: 21.200381824327344
    dy_mm: 26.249196795659554
    yaw_deg: 4.6028940866458115
  swing_mm: 5.235679608134234
- kind: translation
  direction_deg: 51.619
  chromosome:
  - 160792e5f9fc5b885667cd058bb762
  dx_mm: 21.849354160804605
  dy_mm: 27.586245627287784
  yaw_deg: 4.327954962810198
  fitness: 3.2812191430590283
  from_initial:
    dx_mm: 21.53991120765773
    dy_mm: 27.532030428042113
    yaw_deg: 4.099556864118475
  swing_mm: 5.629554646757958
- kind: translation
  direction_deg: 53.382
  chromosome:
  - 080399fead3f3c7bd05d6fa7be1eb6
  dx_mm: 21.26331563376643
  dy_mm: 28.61280899962106
  yaw_deg: 3.754111432667374
  fitness: 5.929952711112721
  from_initial:
    dx_mm: 21.401915240466597
    dy_mm: 28.839380488162746
    yaw_deg: 3.654472154122816
  swing_mm: 7.125578061883604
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
  direction_deg: 305.433
  chromosome:
  - 3a7e3f453f9e8aa31f3a1b96c34e88
  - 3a7f3b051f9c8a837f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30fdc
  dx_mm: 23.684391869833387
  dy_mm: -33.28680346854641
  yaw_deg: 4.143822171092513
  fitness: 8.322118421950748
  from_initial:
    dx_mm: 23.40450409644591
    dy_mm: -33.83260533703907
    yaw_deg: 4.025492311203421
  swing_mm: 14.73085982145863
- kind: translation
  direction_deg: 305.878
  chromosome:
  - 3af6375a1d4caaa7152a19d6c35e92
  - 32efbf5a1d578aa715a75fa9c14ec4
  dx_mm: 22.201197180197816
  dy_mm: -30.694596272291363
  yaw_deg: 6.97790695483307
  fitness: 5.678079572374727
  from_initial:
    dx_mm: 23.07222120897683
    dy_mm: -30.64964630599962
    yaw_deg: 6.981753053264599
  swing_mm: 5.21757229191936
- kind: translation
  direction_deg: 308.228
  chromosome:
  - 3af63f5a1d4caaa7152a19d6c35e82
  - 32efbf5a1d578aa715a75fa9c04ed4
  dx_mm: 22.883910044377007
  dy_mm: -29.050543853910668
  yaw_deg: 7.104409957576252
  fitness: 7.554635181998613
  from_initial:
    dx_mm: 23.343977307218154
    dy_mm: -29.01971441882667
    yaw_deg: 7.07235709129612
  swing_mm: 6.305245484669575
- kind: translation
  direction_deg: 313.18
  chromosome:
  - fc1ee70f452b7930117a394f091409
  dx_mm: 22.626964819036054
  dy_mm: -24.112057237190484
  yaw_deg: -5.1501243177841065
  fitness: 6.41936004430676
  from_initial:
    dx_mm: 22.76129961036295
    dy_mm: -23.726625604032165
    yaw_deg: -5.111207066286692
  swing_mm: 10.049842251023984
- kind: translation
  direction_deg: 316.06
  chromosome:
  - 99c3bffa709b2ea16464f4a2f068f4
  - cf5f239049d72d57aca6ecbf378821
  dx_mm: 23.16573265250505
  dy_mm: -22.323933212640846
  yaw_deg: -1.912291248299447
  fitness: 22.209598513656527
  from_initial:
    dx_mm: 23.66030910673261
    dy_mm: -23.241036960725825
    yaw_deg: -2.3323489680892995
  swing_mm: 20.935060607791495
- kind: translation
  direction_deg: 318.286
  chromosome:
  - fc1ee70f452b7920017a394f09140b
  dx_mm: 23.102915922200097
  dy_mm: -20.594322542275712
  yaw_deg: -5.7326270267669095
  fitness: 9.13649897027661
  from_initial:
    dx_mm: 23.17638699469927
    dy_mm: -20.727157668406566
    yaw_deg: -5.626219035792111
  swing_mm: 11.871021264074404
- kind: translation
  direction_deg: 319.171
  chromosome:
  - 9fe315f7d8a98ebb41a1401e7a8840
  dx_mm: 22.306152043101324
  dy_mm: -19.27357412547273
  yaw_deg: 2.4130978749652554
  fitness: 34.34834977769507
  from_initial:
    dx_mm: 22.007651482859284
    dy_mm: -18.402994094632653
    yaw_deg: 2.1474407084095026
  swing_mm: 42.456278639330506
- kind: translation
  direction_deg: 323.749
  chromosome:
  - ec1ee50f556b5c22837a2f9b12927f
  dx_mm: 23.566788499404545
  dy_mm: -17.280713325691874
  yaw_deg: -1.1277749769111036
  fitness: 5.088432370227906
  from_initial:
    dx_mm: 23.18729806688028
    dy_mm: -17.037639770111028
    yaw_deg: -1.079810812298785
  swing_mm: 6.851242900847001
- kind: translation
  direction_deg: 325.701
  chromosome:
  - fc1ed60f5579783256784e1d09909c
  dx_mm: 22.110284203045545
  dy_mm: -15.081776370900485
  yaw_deg: -2.4962736216125703
  fitness: 7.043662274229668
  from_initial:
    dx_mm: 21.53181477833251
    dy_mm: -15.607648550685944
    yaw_deg: -2.599270535831137
  swing_mm: 9.74740373140022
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
  direction_deg: 336.043
  chromosome:
  - f56f8787b1e283cb9df0aa8402e129
  dx_mm: 23.45823373329295
  dy_mm: -10.423377493372357
  yaw_deg: 3.8583215859400974
  fitness: 1.777414642903822
  from_initial:
    dx_mm: 24.074816763136504
    dy_mm: -10.043083605944155
    yaw_deg: 4.320457617207019
  swing_mm: 2.1607296762940407
- kind: translation
  direction_deg: 338.697
  chromosome:
  - f45f769882c383dcbbf0bb8301e038
  dx_mm: 23.690408029753677
  dy_mm: -9.238008793600168
  yaw_deg: 6.764062230226189
  fitness: 6.450645980543038
  from_initial:
    dx_mm: 23.89284498615529
    dy_mm: -8.651690784237967
    yaw_deg: 7.092242724186271
  swing_mm: 6.759402538296691
- kind: translation
  direction_deg: 344.914
  chromosome:
  - f45f769882c382dcbbf0bb8301e038
  dx_mm: 23.829810265596855
  dy_mm: -6.4234815743547315
  yaw_deg: 6.538400017131603
  fitness: 3.0873896799849483
  from_initial:
    dx_mm: 23.406737928423563
    dy_mm: -6.139601139608815
    yaw_deg: 6.5433653859133285
  swing_mm: 5.589502687982829
- kind: translation
  direction_deg: 347.156
  chromosome:
  - d465b28885c383dbacf0bb7201e017
  dx_mm: 23.850581591875297
  dy_mm: -5.438063837017648
  yaw_deg: 5.2422701842740995
  fitness: 3.6298260954146198
  from_initial:
    dx_mm: 29.283656023210476
    dy_mm: -6.812132840448444
    yaw_deg: 6.5356654385095325
  swing_mm: 3.1191036788017215
- kind: translation
  direction_deg: 354.689
  chromosome:
  - d157c0788dc183dbabf0bb7201d020
  dx_mm: 22.886984584149694
  dy_mm: -2.127427797050859
  yaw_deg: 6.034356752149657
  fitness: 4.462306062141316
  from_initial:
    dx_mm: 21.648344192040017
    dy_mm: -1.7022566367741696
    yaw_deg: 5.710747164786147
  swing_mm: 3.889875748904706
- kind: translation
  direction_deg: 356.014
  chromosome:
  - d157c07885c183dbbbf0bb7200e028
  dx_mm: 22.592996090469295
  dy_mm: -1.5744543347774311
  yaw_deg: 6.190855508719123
  fitness: 5.006500055108984
  from_initial:
    dx_mm: 22.20189376132594
    dy_mm: -1.5889103304585055
    yaw_deg: 5.998128423633861
  swing_mm: 4.295550461035133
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
  direction_deg: 10.859
  chromosome:
  - 2c9a3efe1fe51f448d7b2454877a3e
  dx_mm: 22.702894979302947
  dy_mm: 4.354918458762267
  yaw_deg: -6.075185373817385
  fitness: 3.7621088269513066
  from_initial:
    dx_mm: 22.650907941907263
    dy_mm: 4.157021611773782
    yaw_deg: -6.4542918517814885
  swing_mm: 11.09134784847248
- kind: translation
  direction_deg: 17.133
  chromosome:
  - 0a9c0efe1ef70f447e8b2463778a4c
  dx_mm: 23.800131444924478
  dy_mm: 7.336892737107091
  yaw_deg: -4.879154706431935
  fitness: 4.617121185960929
  from_initial:
    dx_mm: 23.554369524301162
    dy_mm: 6.550323707187495
    yaw_deg: -5.394990680068331
  swing_mm: 5.721960929172158
- kind: translation
  direction_deg: 19.738
  chromosome:
  - 0352c0d9fc5641d4a2a29058d38634
  dx_mm: 23.01737603343539
  dy_mm: 8.25879099092045
  yaw_deg: -1.5442729879083945
  fitness: 3.7131106670667555
  from_initial:
    dx_mm: 23.600448633352496
    dy_mm: 8.137348261827682
    yaw_deg: -2.091814069741793
  swing_mm: 8.52850246583886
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
  direction_deg: 34.399
  chromosome:
  - 881399fea5772dfb315d6cc7bf2b4c
  dx_mm: 23.09299153206505
  dy_mm: 15.811403001948541
  yaw_deg: -0.9221493716652802
  fitness: 5.5904239581766
  from_initial:
    dx_mm: 22.812257775829703
    dy_mm: 15.452668444497192
    yaw_deg: -0.9768305854389951
  swing_mm: 7.956632115766797
- kind: translation
  direction_deg: 40.179
  chromosome:
  - c509c03ca17fd5e62d5558eaa5f3b3
  - cd11403cb13b58a0d67158eaa5e2a8
  dx_mm: 22.427593478181162
  dy_mm: 18.93899552594572
  yaw_deg: -4.217216695374201
  fitness: 16.282343351962105
  from_initial:
    dx_mm: 20.198319311821244
    dy_mm: 16.979464602174467
    yaw_deg: -3.4830077763002
  swing_mm: 19.43688898550539
- kind: translation
  direction_deg: 41.806
  chromosome:
  - 160712e5f9fb5b877677cd058bb762
  dx_mm: 22.45197497917404
  dy_mm: 20.078692637990713
  yaw_deg: 2.1485550014766828
  fitness: 4.392694863426086
  from_initial:
    dx_mm: 22.00263567331761
    dy_mm: 20.373882929673243
    yaw_deg: 2.0711183072105372
  swing_mm: 15.306197035469623
- kind: translation
  direction_deg: 45.683
  chromosome:
  - 170712e5e9fb5b877677cd058bb762
  dx_mm: 22.364981024677803
  dy_mm: 22.90484712154248
  yaw_deg: 4.592321774872389
  fitness: 4.586712088317882
  from_initial:
    dx_mm: 22.249326371693247
    dy_mm: 23.20070806777572
    yaw_deg: 4.485271520628945
  swing_mm: 8.121599567210467
- kind: translation
  direction_deg: 51.107
  chromosome:
  - 160792e5f9fb5b885667cd058bb762
  dx_mm: 22.057979822411127
  dy_mm: 27.34379918671455
  yaw_deg: 4.314199068149798
  fitness: 3.395344925976025
  from_initial:
    dx_mm: 21.87987011196658
    dy_mm: 27.47169863638025
    yaw_deg: 4.125746651965666
  swing_mm: 5.469655990699664
- kind: translation
  direction_deg: 53.187
  chromosome:
  - c509d03ca17dd5f6295558eaa5e2b3
  - cd10403eb13b58a05675586aa5e2a8
  dx_mm: 22.156120355568
  dy_mm: 29.602538355733703
  yaw_deg: -5.361853655091583
  fitness: 9.551548879757608
  from_initial:
    dx_mm: 22.38440250511223
    dy_mm: 29.744132541442966
    yaw_deg: -5.567798702177909
  swing_mm: 7.838364938307341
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
  direction_deg: 306.798
  chromosome:
  - 2ce3fcd4b5e8444ef8a8916fc51efe
  - 3cc3fc6031c86447fc8e916ec55efe
  - 7d9aa0582eb2d06efead816ec51c86
  dx_mm: 25.858988721743877
  dy_mm: -34.568834310101565
  yaw_deg: -14.649193155036036
  fitness: 20.593228315433137
  from_initial:
    dx_mm: 23.068607562791748
    dy_mm: -35.544146223311174
    yaw_deg: -14.570759073350597
  swing_mm: 24.094718802919758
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
  direction_deg: 311.129
  chromosome:
  - 03cc440662b8de5a66e328d024a53d
  dx_mm: 24.893426899139037
  dy_mm: -28.506915055103683
  yaw_deg: 3.3922165256859085
  fitness: 60.336312619163174
  from_initial:
    dx_mm: 26.27416279461594
    dy_mm: -30.97293122212749
    yaw_deg: 3.8544694269161353
  swing_mm: 85.13815848296127
- kind: translation
  direction_deg: 314.818
  chromosome:
  - 3a7f3b555aa08aaa162b2a96c32d5a
  - 3a762f471f988aa01fa75a96c30dcf
  dx_mm: 25.44468306131413
  dy_mm: -25.606958033192193
  yaw_deg: 4.484849471301424
  fitness: 6.867821073302714
  from_initial:
    dx_mm: 26.008268092083814
    dy_mm: -26.98628543462565
    yaw_deg: 4.308617488269021
  swing_mm: 11.885962564456841
- kind: translation
  direction_deg: 321.127
  chromosome:
  - fc1ec70f452b7932017a394b09141a
  dx_mm: 25.39882800753758
  dy_mm: -20.474474237105767
  yaw_deg: -5.55964258633858
  fitness: 6.401245430871649
  from_initial:
    dx_mm: 25.884894660476174
    dy_mm: -21.643426683668473
    yaw_deg: -5.659975783392418
  swing_mm: 10.2366833295416
- kind: translation
  direction_deg: 323.288
  chromosome:
  - ec1ee50f556b5c21837a2f9b12927f
  dx_mm: 24.522569052488414
  dy_mm: -18.286223547521956
  yaw_deg: -1.2255944191247754
  fitness: 5.631001626113854
  from_initial:
    dx_mm: 24.256990167485984
    dy_mm: -18.088448704322154
    yaw_deg: -1.3245715621447567
  swing_mm: 6.945932080612617
- kind: translation
  direction_deg: 323.618
  chromosome:
  - 77fc6641d2b3a29278d204c6014ac8
  dx_mm: 24.248098951809766
  dy_mm: -17.86565000335859
  yaw_deg: -0.1531852429791084
  fitness: 5.848452468902258
  from_initial:
    dx_mm: 23.84479527108783
    dy_mm: -17.579524495334653
    yaw_deg: -0.21242531844109666
  swing_mm: 9.5048338298121
- kind: translation
  direction_deg: 327.211
  chromosome:
  - fe1e958874c384dbbbf0bb7301e028
  dx_mm: 24.611767326144502
  dy_mm: -15.854306926122305
  yaw_deg: 7.179248028622471
  fitness: 7.1198481257346105
  from_initial:
    dx_mm: 23.86034125803094
    dy_mm: -15.61982567358423
    yaw_deg: 7.320917956133908
  swing_mm: 7.632457587914759
- kind: translation
  direction_deg: 333.185
  chromosome:
  - f46e8787b1e283cb9df0aa8402e129
  dx_mm: 24.081711761396317
  dy_mm: -12.172689395012915
  yaw_deg: 3.782835604583553
  fitness: 2.821866584889091
  from_initial:
    dx_mm: 24.666095804647888
    dy_mm: -12.042123129463334
    yaw_deg: 4.221107462568334
  swing_mm: 2.6613823276403887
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
  direction_deg: 341.743
  chromosome:
  - e465b28885c383dbadf0bb7201e017
  dx_mm: 24.780695536983213
  dy_mm: -8.174957087915041
  yaw_deg: 5.119709058869901
  fitness: 4.133786160535683
  from_initial:
    dx_mm: 29.936048329898295
    dy_mm: -9.074072546703466
    yaw_deg: 6.349248990706017
  swing_mm: 3.6232543130669397
- kind: translation
  direction_deg: 342.817
  chromosome:
  - f563e18885b784db9cf1bb8101e118
  dx_mm: 24.001228800498552
  dy_mm: -7.422030897322541
  yaw_deg: 5.909593402000747
  fitness: 3.7392667489073688
  from_initial:
    dx_mm: 24.33385791015442
    dy_mm: -6.58087444201637
    yaw_deg: 6.108290587831667
  swing_mm: 3.4288009771571923
- kind: translation
  direction_deg: 346.136
  chromosome:
  - f563f18885b384db9cf0bb8111e118
  dx_mm: 24.14767944380178
  dy_mm: -5.960051798453267
  yaw_deg: 5.48964642341941
  fitness: 2.920100048726738
  from_initial:
    dx_mm: 24.05395420846572
    dy_mm: -5.341474707580994
    yaw_deg: 5.695138616365234
  swing_mm: 2.494097964329928
- kind: translation
  direction_deg: 353.564
  chromosome:
  - d157c07885c183dbbbf0bb7201d028
  dx_mm: 25.150881844675844
  dy_mm: -2.836936502072344
  yaw_deg: 6.7234932230277344
  fitness: 7.915223749573938
  from_initial:
    dx_mm: 28.282663289180746
    dy_mm: -3.89906865529729
    yaw_deg: 7.6227233693837455
  swing_mm: 4.39021306052385
- kind: translation
  direction_deg: 0.82
  chromosome:
  - d763e19875b375db9ef1bb8101e108
  dx_mm: 24.835644550155365
  dy_mm: 0.3554394259964414
  yaw_deg: 7.190602620623239
  fitness: 3.9872825805658327
  from_initial:
    dx_mm: 25.048034676005365
    dy_mm: 0.3453930781036767
    yaw_deg: 7.189937760385451
  swing_mm: 3.9859157142459796
- kind: translation
  direction_deg: 7.349
  chromosome:
  - 0361a19bfc5641e4a3a29067d38644
  dx_mm: 25.427278782277696
  dy_mm: 3.2793956925420966
  yaw_deg: -0.5009587844598937
  fitness: 4.1722168561935415
  from_initial:
    dx_mm: 26.254478074729196
    dy_mm: 3.0817493475743554
    yaw_deg: -0.41393329888162655
  swing_mm: 7.168716297869422
- kind: translation
  direction_deg: 10.101
  chromosome:
  - 0361a18bfc5641e4a3a29167d38644
  dx_mm: 25.544619896977856
  dy_mm: 4.550666969600558
  yaw_deg: -0.7878094581622881
  fitness: 4.083110658900828
  from_initial:
    dx_mm: 24.795745207313395
    dy_mm: 4.233299521142272
    yaw_deg: -0.9322929484048101
  swing_mm: 6.593955554181178
- kind: translation
  direction_deg: 13.709
  chromosome:
  - 0a9c0eff1ef70f457e8c2563778a4c
  dx_mm: 25.50191311945728
  dy_mm: 6.220936199694599
  yaw_deg: -5.2249897432611405
  fitness: 5.123630375013999
  from_initial:
    dx_mm: 26.026773994891542
    dy_mm: 5.673666044181873
    yaw_deg: -5.746998495681076
  swing_mm: 5.170785932987386
- kind: translation
  direction_deg: 21.482
  chromosome:
  - 09917afc3ed60f547b7c2562774e1d
  dx_mm: 24.140782942267958
  dy_mm: 9.500709835454312
  yaw_deg: -4.328118139965742
  fitness: 1.9415847520015257
  from_initial:
    dx_mm: 24.128596694059688
    dy_mm: 8.676703698519413
    yaw_deg: -4.703752400162066
  swing_mm: 1.7164374238462576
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
  direction_deg: 25.805
  chromosome:
  - 140792e5f9fc5b885677cd058bb763
  - 20b37bbe180ab36cf8087784a9569e
  dx_mm: 25.47613555165092
  dy_mm: 12.318213857236087
  yaw_deg: 6.156770775874556
  fitness: 8.23981801699545
  from_initial:
    dx_mm: 25.930946832085144
    dy_mm: 11.73554989604512
    yaw_deg: 5.640731478148115
  swing_mm: 28.937017473961856
- kind: translation
  direction_deg: 34.871
  chromosome:
  - 19170bf9f86d764bac981fb8a67fa9
  dx_mm: 24.340886172210226
  dy_mm: 16.96196938636853
  yaw_deg: -0.19518521894862723
  fitness: 3.3003166456179303
  from_initial:
    dx_mm: 24.443635982957247
    dy_mm: 16.6450707290822
    yaw_deg: -0.25988599228179954
  swing_mm: 5.41566880966186
- kind: translation
  direction_deg: 37.906
  chromosome:
  - f4630e3fe1dec4ff8f5e052bb37834
  - e9153329f86d67478e7c242a9c23bb
  - c915b12df86f764b169aa99d9c23bb
  dx_mm: 25.287264700548086
  dy_mm: 19.6896502418251
  yaw_deg: -2.519367004204969
  fitness: 26.179602638637988
  from_initial:
    dx_mm: 36.03717770018262
    dy_mm: 32.52341709296178
    yaw_deg: -9.472181096860512
  swing_mm: 14.145520866622496
- kind: translation
  direction_deg: 43.46
  chromosome:
  - 060712e5f9fb5b877667cd058bb762
  dx_mm: 25.52243900635731
  dy_mm: 24.186084094999572
  yaw_deg: 3.2708821208779044
  fitness: 6.582096030899507
  from_initial:
    dx_mm: 24.64254363134948
    dy_mm: 23.66418204545701
    yaw_deg: 3.051282368559688
  swing_mm: 10.187374052681006
- kind: translation
  direction_deg: 48.177
  chromosome:
  - 060792e5f9fb5b885667cd058bb762
  dx_mm: 25.02086200269762
  dy_mm: 27.961705508257815
  yaw_deg: 4.593558230501835
  fitness: 5.413887719686629
  from_initial:
    dx_mm: 25.03426239708199
    dy_mm: 27.958619874686402
    yaw_deg: 4.476762289303907
  swing_mm: 6.838233328273486
- kind: translation
  direction_deg: 47.724
  chromosome:
  - f205628ee7f7da69574cc27dd558fe
  - d6855283c268d96b634ec25d1f59fe
  dx_mm: 25.695625902319392
  dy_mm: 28.26310278933633
  yaw_deg: -6.063985436042039
  fitness: 16.200324088065738
  from_initial:
    dx_mm: 26.826741495629474
    dy_mm: 28.531883849307558
    yaw_deg: -6.386212128536039
  swing_mm: 18.024721425523634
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
  direction_deg: 55.746
  chromosome:
  - 6638400fd70f9b8b5dd15eab058d64
  - 30a0dcc877de591340d2a8536fb628
  dx_mm: 24.04743907076579
  dy_mm: 35.31367355112927
  yaw_deg: -4.528564638164081
  fitness: 12.845907210363748
  from_initial:
    dx_mm: 24.490778749433826
    dy_mm: 35.372749082906545
    yaw_deg: -4.378641272068588
  swing_mm: 15.643429334428843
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
  direction_deg: 313.465
  chromosome:
  - 434ec02a1c6aef693ceb12554c1c58
  dx_mm: 27.683423166538944
  dy_mm: -29.208176104446604
  yaw_deg: 2.3526274296540217
  fitness: 30.72317193721588
  from_initial:
    dx_mm: 27.781447124928203
    dy_mm: -31.326548312014495
    yaw_deg: 1.9950182488356663
  swing_mm: 54.139557438732865
- kind: translation
  direction_deg: 313.843
  chromosome:
  - 3a7f3b555aa08aaa162b2a96c30d5a
  - 3a763b471f988aa01fa75b96c30dcf
  dx_mm: 26.730140312878497
  dy_mm: -27.832146026851813
  yaw_deg: 4.138619729377921
  fitness: 6.416347485733442
  from_initial:
    dx_mm: 27.273009608891865
    dy_mm: -29.23544454942648
    yaw_deg: 3.9069193364453194
  swing_mm: 9.187470818828986
- kind: translation
  direction_deg: 318.552
  chromosome:
  - 0dfa9d2aa704b33d8225962871280c
  - 297aade0a601b13d2626949c7c3d97
  dx_mm: 27.939172677059794
  dy_mm: -24.673686153365388
  yaw_deg: 3.131417521444247
  fitness: 16.779160772284307
  from_initial:
    dx_mm: 27.634567733601404
    dy_mm: -24.73842337220802
    yaw_deg: 2.9001061625554314
  swing_mm: 17.39178230806644
- kind: translation
  direction_deg: 318.271
  chromosome:
  - 45a6ed4bff8f7c042a938a8d7b4f03
  - 23f86d764b169a11b19c23bbc91701
  dx_mm: 26.754304414908503
  dy_mm: -23.86150962032431
  yaw_deg: -8.127702894613464
  fitness: 20.104931485871802
  from_initial:
    dx_mm: 27.647003141184904
    dy_mm: -24.817259148776994
    yaw_deg: -8.357115420247123
  swing_mm: 19.422820792369237
- kind: translation
  direction_deg: 322.148
  chromosome:
  - ed1ec60f45797c1258c3842f035340
  dx_mm: 27.995296242873998
  dy_mm: -21.756100000186706
  yaw_deg: -2.949672525363068
  fitness: 3.7638677142490398
  from_initial:
    dx_mm: 28.148284829608187
    dy_mm: -21.29849093528507
    yaw_deg: -3.055377110816686
  swing_mm: 8.58483236766237
- kind: translation
  direction_deg: 323.631
  chromosome:
  - 0b9cf14c87cba1fad43b0070c01e21
  - 16eacc63dc4483dbd598b871d60792
  - 36ea4e63dc4465566289b4e9d20790
  dx_mm: 26.143814648887535
  dy_mm: -19.252838385321887
  yaw_deg: 3.027790793716382
  fitness: 27.930183729647034
  from_initial:
    dx_mm: 36.39744026156402
    dy_mm: -32.49450536292118
    yaw_deg: 9.568337689795191
  swing_mm: 14.692922174825489
- kind: translation
  direction_deg: 327.88
  chromosome:
  - f56f9a86c2e7e214ebf0ab8012b119
  dx_mm: 26.11766876238032
  dy_mm: -16.39618903687635
  yaw_deg: 2.9515733781187494
  fitness: 6.305477686634246
  from_initial:
    dx_mm: 26.12068316215487
    dy_mm: -16.53877185839459
    yaw_deg: 3.0061166503147465
  swing_mm: 10.939235159162411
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
  direction_deg: 336.241
  chromosome:
  - f35e958875c384dbbbf0bb7301e028
  dx_mm: 26.988256101265193
  dy_mm: -11.880323752704147
  yaw_deg: 6.659431583638943
  fitness: 6.620905768349392
  from_initial:
    dx_mm: 26.563584170278585
    dy_mm: -10.8843380160944
    yaw_deg: 6.972644663653177
  swing_mm: 5.996159744190839
- kind: translation
  direction_deg: 341.936
  chromosome:
  - f563f18885b384db9cf0bb8101e118
  dx_mm: 26.93594752130574
  dy_mm: -8.785521343940882
  yaw_deg: 5.9748920585580905
  fitness: 3.7273864764864277
  from_initial:
    dx_mm: 26.898766221445417
    dy_mm: -8.15736222160752
    yaw_deg: 6.170626781826499
  swing_mm: 3.2836941688031662
- kind: translation
  direction_deg: 346.718
  chromosome:
  - d365c17885c184dbabf0bb7201e018
  dx_mm: 27.421606629807826
  dy_mm: -6.4731411480648315
  yaw_deg: 7.441428433920828
  fitness: 3.41193253716795
  from_initial:
    dx_mm: 26.38173133893577
    dy_mm: -6.40463644282251
    yaw_deg: 7.408955129071371
  swing_mm: 3.2580059680845315
- kind: translation
  direction_deg: 350.879
  chromosome:
  - d165c17885c184dbabf0bb7200f018
  dx_mm: 27.04697293413874
  dy_mm: -4.342583847799568
  yaw_deg: 7.094720263241278
  fitness: 8.512894959713108
  from_initial:
    dx_mm: 28.882485983470726
    dy_mm: -4.85818012942307
    yaw_deg: 7.504300797240029
  swing_mm: 6.064112701715384
- kind: translation
  direction_deg: 351.419
  chromosome:
  - d165c17885c184dbabf0bb7201e018
  dx_mm: 26.19493029426784
  dy_mm: -3.9525152559776098
  yaw_deg: 6.899198854993979
  fitness: 8.882299908351147
  from_initial:
    dx_mm: 28.33390615481505
    dy_mm: -4.429687674848057
    yaw_deg: 7.348368954072482
  swing_mm: 6.225239623964291
- kind: translation
  direction_deg: 4.523
  chromosome:
  - ae07f9dccccd5b98a2b7fb16931c51
  dx_mm: 26.141219554783923
  dy_mm: 2.0681084969827284
  yaw_deg: 0.9821867414736907
  fitness: 9.526627699588188
  from_initial:
    dx_mm: 26.68626337121505
    dy_mm: 1.92416669488219
    yaw_deg: 0.8495444093965556
  swing_mm: 13.863003214177914
- kind: translation
  direction_deg: 8.813
  chromosome:
  - 1dbaff86ac2b5c9d5d6b9e9f109f32
  dx_mm: 27.677945974605457
  dy_mm: 4.291114536929387
  yaw_deg: 6.3956163845684655
  fitness: 11.06220460737224
  from_initial:
    dx_mm: 26.94920138454844
    dy_mm: 4.129472279267898
    yaw_deg: 6.2431768514568216
  swing_mm: 10.618546330277368
- kind: translation
  direction_deg: 13.594
  chromosome:
  - 2c9a3efe1fe70f448d7b2454877a3e
  dx_mm: 27.476380782193196
  dy_mm: 6.644227554340384
  yaw_deg: -7.166319485888289
  fitness: 3.1956026319844644
  from_initial:
    dx_mm: 26.381731243353254
    dy_mm: 6.404636372992897
    yaw_deg: -7.408955101280842
  swing_mm: 3.1190707413908996
- kind: translation
  direction_deg: 19.789
  chromosome:
  - 0a9c0efe2ee70f457e7b2463777a4c
  dx_mm: 27.2618846596184
  dy_mm: 9.809114057831518
  yaw_deg: -5.37175809944085
  fitness: 3.386199726536696
  from_initial:
    dx_mm: 26.84571406523213
    dy_mm: 9.083632685480628
    yaw_deg: -5.867223137031728
  swing_mm: 3.0383856765564015
- kind: translation
  direction_deg: 23.483
  chromosome:
  - 0ca16afe1fd70f448c7b2444778a3c
  dx_mm: 27.183875881467767
  dy_mm: 11.810384488944006
  yaw_deg: -6.360613796910206
  fitness: 6.842455099570552
  from_initial:
    dx_mm: 26.563405329876993
    dy_mm: 10.884528630136224
    yaw_deg: -6.9725736667468174
  swing_mm: 6.125767259482498
- kind: translation
  direction_deg: 25.108
  chromosome:
  - c31d593a6737674a008bb7021b2ac4
  - c31eaf3a6737471b808aa23fc75896
  dx_mm: 27.831474033819248
  dy_mm: 13.041889498325746
  yaw_deg: 7.516420998198563
  fitness: 8.058852508876745
  from_initial:
    dx_mm: 28.939932907882188
    dy_mm: 13.11959911129983
    yaw_deg: 7.536243663824206
  swing_mm: 20.57942465723642
- kind: translation
  direction_deg: 28.187
  chromosome:
  - c34e823b4f3b460f968aa7152a1bd6
  - c34e801a6f3a421f8f8ab25db75ff9
  - c3abcb3a6c2f461e9f109f721dbaef
  dx_mm: 27.57687370667559
  dy_mm: 14.77823116589624
  yaw_deg: 8.719565014606875
  fitness: 43.34155222969984
  from_initial:
    dx_mm: 27.79815007327854
    dy_mm: 14.61192515675152
    yaw_deg: 8.625706836814642
  swing_mm: 40.320006490415295
- kind: translation
  direction_deg: 32.401
  chromosome:
  - 1a0602e9f86f74489d9831fa8477a9
  dx_mm: 27.064497543935232
  dy_mm: 17.176403275587717
  yaw_deg: -4.1325304199326665
  fitness: 8.15429163272913
  from_initial:
    dx_mm: 26.64511100635261
    dy_mm: 16.731790208101923
    yaw_deg: -4.362658181461092
  swing_mm: 7.949886725494745
- kind: translation
  direction_deg: 36.463
  chromosome:
  - 03e11aed6d8085d064a3de7cf0aa94
  dx_mm: 27.945702975356774
  dy_mm: 20.65067182576563
  yaw_deg: 2.0003201903874808
  fitness: 5.933519100516584
  from_initial:
    dx_mm: 27.87545558418257
    dy_mm: 20.880186895985286
    yaw_deg: 2.0856203379162452
  swing_mm: 6.89192891498335
- kind: translation
  direction_deg: 39.68
  chromosome:
  - c580c43df2a5d4d5697555e9aaa55f
  - c589c43cf21058a469755fe0b8e067
  dx_mm: 27.17031446110958
  dy_mm: 22.54140539350228
  yaw_deg: -4.346098158956204
  fitness: 10.541006017386886
  from_initial:
    dx_mm: 28.09793630462152
    dy_mm: 23.718632071460107
    yaw_deg: -4.3890448368829125
  swing_mm: 13.975196420314715
- kind: translation
  direction_deg: 42.559
  chromosome:
  - ba591284b0fc6c757283fbd5b40070
  - dc079236e8fe63dc4465ee4e89b4e9
  dx_mm: 27.65626487108579
  dy_mm: 25.39473819489776
  yaw_deg: 8.801252196663885
  fitness: 20.97848091659678
  from_initial:
    dx_mm: 27.64674120901149
    dy_mm: 24.817515378809833
    yaw_deg: 8.357056220646824
  swing_mm: 19.422818080546914
- kind: translation
  direction_deg: 44.326
  chromosome:
  - 170712e5f9fb5b877677cd058bb762
  dx_mm: 26.63749904907924
  dy_mm: 26.017764858510624
  yaw_deg: 3.848276112502862
  fitness: 3.533798320352209
  from_initial:
    dx_mm: 25.49911333133385
    dy_mm: 24.978013378607574
    yaw_deg: 3.6466336644877053
  swing_mm: 8.025987303559951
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
  direction_deg: 322.513
  chromosome:
  - fc1fd30d55536a20c17b2e320082ff
  dx_mm: 29.17606870364352
  dy_mm: -22.376784672922987
  yaw_deg: -3.512175862758735
  fitness: 3.915545112797392
  from_initial:
    dx_mm: 28.670976747050666
    dy_mm: -22.53005304770254
    yaw_deg: -3.594266470576015
  swing_mm: 7.535494108037323
- kind: translation
  direction_deg: 323.221
  chromosome:
  - fc1ee50f556b5c21837a2f9b12927f
  dx_mm: 28.22829414640549
  dy_mm: -21.10117214879025
  yaw_deg: -1.9921753650218728
  fitness: 5.4915944517283
  from_initial:
    dx_mm: 27.8754577766607
    dy_mm: -20.88017854055939
    yaw_deg: -2.0856192345784974
  swing_mm: 6.945974246281675
- kind: translation
  direction_deg: 329.474
  chromosome:
  - f56f9a86c0f7e214ebf0ab8012b119
  dx_mm: 28.266398354833314
  dy_mm: -16.667640941693243
  yaw_deg: 3.229162850667145
  fitness: 5.164912115636738
  from_initial:
    dx_mm: 28.57519186521652
    dy_mm: -16.633896384321766
    yaw_deg: 3.3051159124445215
  swing_mm: 8.485543692778094
- kind: translation
  direction_deg: 333.07
  chromosome:
  - fc9ee51f556b5c21837a2f9b10927f
  dx_mm: 29.37816252263102
  dy_mm: -14.923721333227547
  yaw_deg: 1.9991921652568456
  fitness: 4.316621928984446
  from_initial:
    dx_mm: 30.248715477988576
    dy_mm: -15.096508394803996
    yaw_deg: 1.7176699716520032
  swing_mm: 16.523904783078134
- kind: translation
  direction_deg: 336.318
  chromosome:
  - f6ebf585c6b086cffef0bad403e118
  dx_mm: 29.96439369087302
  dy_mm: -13.14222370076384
  yaw_deg: 5.005239429165372
  fitness: 5.882607864795838
  from_initial:
    dx_mm: 29.300908416028562
    dy_mm: -13.349449460785436
    yaw_deg: 5.05962757432591
  swing_mm: 10.219278307557186
- kind: translation
  direction_deg: 338.052
  chromosome:
  - f6ebe585c6b086cffef0bad403e11a
  dx_mm: 28.30319999692734
  dy_mm: -11.405277132123064
  yaw_deg: 5.767399936208913
  fitness: 5.915691094982675
  from_initial:
    dx_mm: 28.434873886472516
    dy_mm: -11.643206474306153
    yaw_deg: 5.66108296351458
  swing_mm: 10.225709343500439
- kind: translation
  direction_deg: 344.393
  chromosome:
  - b3e3a714edaa1196c3d5e397dcb13f
  dx_mm: 29.996212799172746
  dy_mm: -8.378977184989594
  yaw_deg: -0.9747623203656495
  fitness: 29.12898022112206
  from_initial:
    dx_mm: 28.40577250171646
    dy_mm: -8.751999032235227
    yaw_deg: -0.8462507433342081
  swing_mm: 58.99432393720727
- kind: translation
  direction_deg: 346.749
  chromosome:
  - d465b28885c383cbacf0bb7201e018
  dx_mm: 29.8375544497193
  dy_mm: -7.026355020998544
  yaw_deg: 6.085417450260987
  fitness: 3.367349448789417
  from_initial:
    dx_mm: 21.142427629710372
    dy_mm: -3.7401867363011925
    yaw_deg: 4.517654345643476
  swing_mm: 2.6923760136714723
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
  direction_deg: 1.542
  chromosome:
  - 1dbaef86aa6a1adf9d6b9ebf008f72
  dx_mm: 29.58263248301629
  dy_mm: 0.796253236435372
  yaw_deg: 7.132340329222766
  fitness: 6.4022021956263035
  from_initial:
    dx_mm: 28.47239111518889
    dy_mm: 0.3523850260453074
    yaw_deg: 6.749715352194295
  swing_mm: 5.6745176881967945
- kind: translation
  direction_deg: 6.409
  chromosome:
  - 2c9a3efe1fe70f458d7b241487452b
  dx_mm: 29.882107819373747
  dy_mm: 3.3563505109983565
  yaw_deg: -7.401558164700798
  fitness: 7.431377909858301
  from_initial:
    dx_mm: 29.482015575087697
    dy_mm: 3.0956234332602404
    yaw_deg: -7.569616966417456
  swing_mm: 7.328753057513374
- kind: translation
  direction_deg: 11.55
  chromosome:
  - 5be7e579253542ca52ed1cc7d1e160
  dx_mm: 28.571461294540285
  dy_mm: 5.838682268460492
  yaw_deg: 0.7169282629622381
  fitness: 4.629013728674728
  from_initial:
    dx_mm: 28.880923876427538
    dy_mm: 5.382801520397365
    yaw_deg: 0.6576239553105102
  swing_mm: 35.56308668421921
- kind: translation
  direction_deg: 14.474
  chromosome:
  - 0a9c0efe2ee70f457e7c2463777a4c
  dx_mm: 29.24282705415428
  dy_mm: 7.5484940950096
  yaw_deg: -5.785707418462641
  fitness: 3.222748609477346
  from_initial:
    dx_mm: 29.058981949601577
    dy_mm: 6.5794498963249275
    yaw_deg: -6.4013875163403
  swing_mm: 2.8371267796531683
- kind: translation
  direction_deg: 17.594
  chromosome:
  - 0b9a3dfe1fe70f458d7c2453777a3c
  dx_mm: 29.863423655446958
  dy_mm: 9.469622230238066
  yaw_deg: -5.748566511112793
  fitness: 4.602852415796198
  from_initial:
    dx_mm: 30.75863595029731
    dy_mm: 9.461921323779332
    yaw_deg: -6.456763703610586
  swing_mm: 2.9836200519717773
- kind: translation
  direction_deg: 20.106
  chromosome:
  - 0352c0f7fc6641d4a3a29058c3842f
  dx_mm: 28.207318382660382
  dy_mm: 10.325732181127254
  yaw_deg: -2.794350517142301
  fitness: 4.835453902255059
  from_initial:
    dx_mm: 27.35144774868172
    dy_mm: 10.031632706555172
    yaw_deg: -2.791990731084873
  swing_mm: 12.58049147859082
- kind: translation
  direction_deg: 25.874
  chromosome:
  - 09140afc1ee70f452b7930017a394f
  dx_mm: 29.23012872885046
  dy_mm: 14.1767027751361
  yaw_deg: -4.690105030730682
  fitness: 7.396154083019066
  from_initial:
    dx_mm: 29.443693220941036
    dy_mm: 13.422043673111837
    yaw_deg: -5.011057080940864
  swing_mm: 9.824843373015431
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
  direction_deg: 38.578
  chromosome:
  - 03e01cff7d0084d1bd95ff3bf2aaac
  dx_mm: 28.536670859956992
  dy_mm: 22.762660042156032
  yaw_deg: 4.890918746560143
  fitness: 4.563621758221672
  from_initial:
    dx_mm: 28.255433089620894
    dy_mm: 22.629787412000695
    yaw_deg: 4.855718559545442
  swing_mm: 9.202375343487871
- kind: translation
  direction_deg: 41.706
  chromosome:
  - 93f7b4b632e1b107d8fd593ce23b32
  - 06739ba302454693a626060a260635
  dx_mm: 28.112870971051656
  dy_mm: 25.053008944424022
  yaw_deg: -12.247453505840923
  fitness: 29.899115685286983
  from_initial:
    dx_mm: 32.01058831715404
    dy_mm: 24.377089866267777
    yaw_deg: -11.5192097362207
  swing_mm: 33.70448991255121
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
  direction_deg: 319.906
  chromosome:
  - 0dfa9d2aa701b33d822596a771280c
  - 297aade0a601b13da226949c7c3d9f
  dx_mm: 31.4881545703397
  dy_mm: -26.51002020434135
  yaw_deg: 7.712973961280303
  fitness: 18.989925315981154
  from_initial:
    dx_mm: 31.10885220357866
    dy_mm: -26.224729676161605
    yaw_deg: 7.4330144999068555
  swing_mm: 19.06605865940276
- kind: translation
  direction_deg: 321.139
  chromosome:
  - ed1ec60f45797c3258c3842f035240
  dx_mm: 31.626971866640496
  dy_mm: -25.484074557571255
  yaw_deg: -3.1463012486312807
  fitness: 4.0711961408883965
  from_initial:
    dx_mm: 31.554918300130595
    dy_mm: -25.60260117298285
    yaw_deg: -3.244181533537317
  swing_mm: 4.722273109273753
- kind: translation
  direction_deg: 325.294
  chromosome:
  - fc1fd20d55536a20817b2f320082ff
  dx_mm: 30.627649510212898
  dy_mm: -21.212255535924903
  yaw_deg: -2.4813769026467387
  fitness: 5.053905008602852
  from_initial:
    dx_mm: 26.8830206967961
    dy_mm: -19.814488296295348
    yaw_deg: -3.353467637853738
  swing_mm: 8.561937874575056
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
  direction_deg: 341.784
  chromosome:
  - f465c28885c383dbacf0ba7201e018
  dx_mm: 30.909599441088062
  dy_mm: -10.171843570689735
  yaw_deg: 6.283539222208167
  fitness: 3.5027202030322773
  from_initial:
    dx_mm: 30.758635786007655
    dy_mm: -9.461921259877782
    yaw_deg: 6.4567637073861555
  swing_mm: 2.9546792658191565
- kind: translation
  direction_deg: 342.46
  chromosome:
  - e5f9fc5b885667ed058bb762160792
  dx_mm: 30.249338248224177
  dy_mm: -9.560906496968993
  yaw_deg: 3.1998404327098786
  fitness: 4.152322860745154
  from_initial:
    dx_mm: 30.075460816108485
    dy_mm: -9.705209662959334
    yaw_deg: 3.0889193280028135
  swing_mm: 10.65869020233208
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
  direction_deg: 0.423
  chromosome:
  - c11d493a6737674a008bb3021b2ac4
  - c31eaf3a6737471867d176340362b2
  dx_mm: 31.48299238186932
  dy_mm: 0.23240562059117714
  yaw_deg: 4.039893453422829
  fitness: 15.760338997881412
  from_initial:
    dx_mm: 32.34587328029983
    dy_mm: 0.7469306755350917
    yaw_deg: 4.157836141714422
  swing_mm: 13.476956432550134
- kind: translation
  direction_deg: 13.534
  chromosome:
  - 2b9a4dfe1fe70f448d7c3453777a3c
  dx_mm: 30.700091712605865
  dy_mm: 7.389811964783482
  yaw_deg: -6.012562657636062
  fitness: 2.9831715640135
  from_initial:
    dx_mm: 21.142427648902363
    dy_mm: 3.740186651954931
    yaw_deg: -4.517654372210131
  swing_mm: 2.6857469614781118
- kind: translation
  direction_deg: 16.486
  chromosome:
  - 1b9a1dfe2fe70f448d7c2453777a4c
  dx_mm: 31.132391581633133
  dy_mm: 9.213769444582987
  yaw_deg: -6.274677851636184
  fitness: 4.3919667780027645
  from_initial:
    dx_mm: 30.05661840926918
    dy_mm: 8.173255859574065
    yaw_deg: -6.496400386534598
  swing_mm: 4.016302511030005
- kind: translation
  direction_deg: 19.04
  chromosome:
  - 0b9a1dff2fe70f448d7c2453773a4c
  dx_mm: 30.822774178202337
  dy_mm: 10.637313787113333
  yaw_deg: -7.3740455097426025
  fitness: 4.738922639813854
  from_initial:
    dx_mm: 30.673807807459625
    dy_mm: 9.304417329274825
    yaw_deg: -7.7270021270791345
  swing_mm: 4.472399577551442
- kind: translation
  direction_deg: 22.937
  chromosome:
  - 1a070be9f86d74489d9831faa477a9
  dx_mm: 30.036357839630345
  dy_mm: 12.710938645541392
  yaw_deg: -4.3143051477497245
  fitness: 5.480480992926139
  from_initial:
    dx_mm: 29.853203020481896
    dy_mm: 12.64143724705491
    yaw_deg: -4.426679629458487
  swing_mm: 6.070943256422868
- kind: translation
  direction_deg: 26.517
  chromosome:
  - d822c0541f06302b9b7f093fdfb3f5
  - 338efa859e8670586714876c298dab
  dx_mm: 31.377976016432573
  dy_mm: 15.65607457470134
  yaw_deg: 6.07870543670299
  fitness: 26.37020172454055
  from_initial:
    dx_mm: 30.63393327199056
    dy_mm: 16.90079166796717
    yaw_deg: 6.099831265937436
  swing_mm: 58.28648224737346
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
  direction_deg: 35.017
  chromosome:
  - dca13fbbe3a314f4a91196c3d5e23f
  dx_mm: 31.691564295217162
  dy_mm: 22.205026232310175
  yaw_deg: -2.7856201492064336
  fitness: 60.11484748182715
  from_initial:
    dx_mm: 31.792672920660493
    dy_mm: 23.588700211759562
    yaw_deg: -3.2108056975821264
  swing_mm: 68.11057452211293
- kind: translation
  direction_deg: 40.663
  chromosome:
  - 47c11b5a03dc2e48b2908261bef794
  - a1510f173684436d262437e38698d9
  dx_mm: 30.536153954691244
  dy_mm: 26.23126232296218
  yaw_deg: -2.341527671912754
  fitness: 11.773623553953335
  from_initial:
    dx_mm: 29.56396845675937
    dy_mm: 24.52308945512898
    yaw_deg: -2.218490797721696
  swing_mm: 14.078968648488377
- kind: translation
  direction_deg: 42.595
  chromosome:
  - ba593284b0fc6c557283fbd5b40070
  - cc079236e8fe63dc4465ee4e89b4e9
  dx_mm: 31.19907977321747
  dy_mm: 28.68367166092881
  yaw_deg: 9.56674243778227
  fitness: 21.577335930323493
  from_initial:
    dx_mm: 31.42895901029339
    dy_mm: 30.30515096876523
    yaw_deg: 9.103224587747098
  swing_mm: 20.386193734287286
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
  direction_deg: 316.194
  chromosome:
  - 3a87befe50b04c3fbe4b2e5cd75c2d
  - 3a87be3250b04d3fbe4b2e7cd75c2d
  - 33ab4233124132f4905038f48802b7
  dx_mm: 33.107122336289436
  dy_mm: -31.755634185402222
  yaw_deg: -18.72983859478809
  fitness: 25.35367592415789
  from_initial:
    dx_mm: 34.36490637876775
    dy_mm: -32.81668449958555
    yaw_deg: -18.46144347888823
  swing_mm: 22.32354459052715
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
  direction_deg: 325.233
  chromosome:
  - 2cfd87ee3e71c7389a2481f51ee43b
  dx_mm: 33.03097691673473
  dy_mm: -22.928876975424423
  yaw_deg: 0.5478246076361208
  fitness: 22.986942064175036
  from_initial:
    dx_mm: 32.09294356024
    dy_mm: -23.537729163333786
    yaw_deg: 0.16735448531948266
  swing_mm: 24.064164183462687
- kind: translation
  direction_deg: 332.806
  chromosome:
  - 3ce2b6e4d53b744cfd98b5ffc598c8
  - 3ce15038a769755dc0b8e47fc598c8
  dx_mm: 33.30770788159955
  dy_mm: -17.11350985695023
  yaw_deg: -9.51478195427159
  fitness: 9.261489577715071
  from_initial:
    dx_mm: 33.99101513091436
    dy_mm: -17.63170433484853
    yaw_deg: -9.735876154004956
  swing_mm: 14.289887735307767
- kind: translation
  direction_deg: 336.003
  chromosome:
  - 0b9cf14c87cba1fad43b0070c01e21
  - 16eacc73dc4483dbd598b873d60792
  - 36ea4e43dc4465566289f6e9d20790
  dx_mm: 33.05997625482567
  dy_mm: -14.71738480027172
  yaw_deg: 8.003618827422827
  fitness: 49.60434802253845
  from_initial:
    dx_mm: 20.393622696520723
    dy_mm: -3.6268794762951764
    yaw_deg: 2.1873851945285967
  swing_mm: 35.49124799654831
- kind: translation
  direction_deg: 340.205
  chromosome:
  - e5f9fc5b885667cd058bb762160792
  dx_mm: 33.150119289562056
  dy_mm: -11.931402629858479
  yaw_deg: 4.3960985039294025
  fitness: 3.579962086135234
  from_initial:
    dx_mm: 32.84071570044039
    dy_mm: -11.97780767019446
    yaw_deg: 4.099556867822461
  swing_mm: 5.7629028674965435
- kind: translation
  direction_deg: 343.723
  chromosome:
  - f465e28885b383dbacf0bb7201d018
  dx_mm: 32.379206106839526
  dy_mm: -9.454325057918112
  yaw_deg: 6.847288931168613
  fitness: 4.763049524568474
  from_initial:
    dx_mm: 31.633455649044357
    dy_mm: -8.588150133951563
    yaw_deg: 6.874691799320511
  swing_mm: 4.351444111642886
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
  direction_deg: 7.31
  chromosome:
  - b70b0d785a43427f2ca5c7b274c20a
  - 6b99a6b4dac1ed81074aa9f590bb30
  dx_mm: 33.53913123498867
  dy_mm: 4.302665195974272
  yaw_deg: 2.43383899959697
  fitness: 10.390122630844049
  from_initial:
    dx_mm: 32.47614060184956
    dy_mm: 4.761029192828477
    yaw_deg: 2.6053757034273737
  swing_mm: 14.818382459090941
- kind: translation
  direction_deg: 12.996
  chromosome:
  - 4b2e5cd7542d3a07befe54b06d3dfc
  - 5038e48802f6338b63331341726488
  dx_mm: 33.78703090644271
  dy_mm: 7.797569372507007
  yaw_deg: -2.654259532191353
  fitness: 15.637036041802608
  from_initial:
    dx_mm: 37.38544166572485
    dy_mm: 9.240922207973385
    yaw_deg: -2.124483395634328
  swing_mm: 30.84147282788694
- kind: translation
  direction_deg: 16.737
  chromosome:
  - 0b9a1dfe2fe70f448d7c2453777a4c
  dx_mm: 32.63110960273727
  dy_mm: 9.812533246944392
  yaw_deg: -6.568547148565255
  fitness: 4.418546663531388
  from_initial:
    dx_mm: 31.63345563050107
    dy_mm: 8.588149839859906
    yaw_deg: -6.8746918177098895
  swing_mm: 4.0831314846400595
- kind: translation
  direction_deg: 17.63
  chromosome:
  - 0b9a1dff1fe70f448d7c2453777a4c
  dx_mm: 33.702666047353
  dy_mm: 10.71085997462787
  yaw_deg: -6.6489165497092735
  fitness: 5.00535609188259
  from_initial:
    dx_mm: 33.14380196446362
    dy_mm: 9.628962428942925
    yaw_deg: -7.013747409443226
  swing_mm: 4.591867180411515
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
  direction_deg: 25.1
  chromosome:
  - 1a0601e9f86d74489d9832fba473b9
  dx_mm: 32.70291195823437
  dy_mm: 15.319028524553591
  yaw_deg: -4.082335492542283
  fitness: 4.434913140896898
  from_initial:
    dx_mm: 32.47001883199405
    dy_mm: 14.920338198549953
    yaw_deg: -4.143252552024998
  swing_mm: 7.084337851285902
- kind: translation
  direction_deg: 28.091
  chromosome:
  - c31d493a6737674a008bb3021b2ac4
  - c31eaf3a6737471b808aa23fc75896
  dx_mm: 33.02747383343505
  dy_mm: 17.62865969359173
  yaw_deg: 9.745474273495562
  fitness: 9.463618762002955
  from_initial:
    dx_mm: 33.99093557186109
    dy_mm: 17.631629717068154
    yaw_deg: 9.735850227157746
  swing_mm: 14.289940159026951
- kind: translation
  direction_deg: 31.305
  chromosome:
  - 2aa2d395d1b5b3c13201af5ec67841
  - 77fd3dafc7388d0d6eccedbfcc569e
  dx_mm: 33.88642410319751
  dy_mm: 20.607031413051537
  yaw_deg: -0.7149073181587653
  fitness: 16.424342965163305
  from_initial:
    dx_mm: 33.523752267880674
    dy_mm: 20.133503259101555
    yaw_deg: -0.3148284602692222
  swing_mm: 14.640433737340436
- kind: translation
  direction_deg: 35.87
  chromosome:
  - d30278e11bc4db7e0a38c76511c18e
  dx_mm: 32.48324205547208
  dy_mm: 23.487952767679396
  yaw_deg: -0.21135507797071945
  fitness: 23.38976961907775
  from_initial:
    dx_mm: 32.092993395532716
    dy_mm: 23.536518611330447
    yaw_deg: -0.16701512427882184
  swing_mm: 24.279378966880557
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
  direction_deg: 319.784
  chromosome:
  - 49fd69642ed2a67febf8973fb4acbc
  - da0ef5fb7d52653bd36a5e30939026
  dx_mm: 35.63199116950633
  dy_mm: -30.12856173031186
  yaw_deg: -1.2094938155051884
  fitness: 24.742119473906826
  from_initial:
    dx_mm: 33.849805351318665
    dy_mm: -29.112513749027908
    yaw_deg: -1.1772921481484668
  swing_mm: 41.72501509202173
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
  direction_deg: 328.924
  chromosome:
  - d55d2c3987befe50a14c3ecd6a2e4a
  - 8802c233a96133124072f2915038c7
  dx_mm: 34.13662089285312
  dy_mm: -20.573076800585305
  yaw_deg: 1.098398395130578
  fitness: 16.09061954060296
  from_initial:
    dx_mm: 33.52422911823429
    dy_mm: -20.132863472718324
    yaw_deg: 0.3135048073623077
  swing_mm: 14.4705309518469
- kind: translation
  direction_deg: 338.267
  chromosome:
  - b4d1a393c64103ab47c5784128bbd2
  - afc79b8d9b7fcce5bccc50bd77bd89
  dx_mm: 34.544753427385295
  dy_mm: -13.770085624792035
  yaw_deg: -0.07984314618183572
  fitness: 29.306766570311893
  from_initial:
    dx_mm: 38.73454563549704
    dy_mm: -16.86125682168681
    yaw_deg: -0.9358460720672481
  swing_mm: 29.756023888300085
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
  direction_deg: 2.489
  chromosome:
  - 1f8c3a735642091c67fa698fd726f1
  dx_mm: 34.611097526996424
  dy_mm: 1.5045741996625792
  yaw_deg: -1.2557666774911085
  fitness: 5.059552925177709
  from_initial:
    dx_mm: 34.86033790015377
    dy_mm: 1.1023572977026581
    yaw_deg: -1.3485034667899993
  swing_mm: 53.15147501335864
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
  direction_deg: 25.818
  chromosome:
  - e32278e11bc4db7e0a38c76511c18e
  dx_mm: 34.041557406041406
  dy_mm: 16.469511904065637
  yaw_deg: -1.345821626136653
  fitness: 19.09615245860463
  from_initial:
    dx_mm: 33.8035103674207
    dy_mm: 17.11443805211692
    yaw_deg: -1.4876138194332627
  swing_mm: 21.05086339471632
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
  direction_deg: 332.395
  chromosome:
  - 1ecf7899b837d14e8f078d0d6412b4
  - 0ecf589bab67c14e0d06890c653c15
  dx_mm: 36.89459040430601
  dy_mm: -19.29185767890003
  yaw_deg: 1.59411144942406
  fitness: 7.430040783545108
  from_initial:
    dx_mm: 37.11444497598412
    dy_mm: -19.33021550935146
    yaw_deg: 1.3841281192294264
  swing_mm: 27.045315896969424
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
  direction_deg: 339.003
  chromosome:
  - 8b9cf34c87cba3fad43b0060c08e21
  - 16eace63dc4483fad489bc71d60792
  - 16eace63dc44655662899ce9d60792
  dx_mm: 36.45172434206856
  dy_mm: -13.99039840221539
  yaw_deg: 0.8883486718369639
  fitness: 25.418391880714818
  from_initial:
    dx_mm: 40.337266157576295
    dy_mm: -19.71012298395433
    yaw_deg: 2.3760334072181677
  swing_mm: 20.990034682168556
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
  direction_deg: 0.409
  chromosome:
  - e073c538d804059670f6e3988ca9bd
  dx_mm: 37.46993879228461
  dy_mm: 0.2675843337411439
  yaw_deg: 1.3534413521897077
  fitness: 6.554607954407038
  from_initial:
    dx_mm: 36.81931455525061
    dy_mm: 0.470800630906109
    yaw_deg: 1.3342271738316542
  swing_mm: 48.766457262483414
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
  - 9377dc8b65c29c9f6b55b8209bd6af
  dx_mm: 0.9581449583339915
  dy_mm: 2.622391487709061
  yaw_deg: -0.5268246349654051
  fitness: 8.475273256655369
  from_initial:
    dx_mm: 0.26037967751367685
    dy_mm: 2.753485629437531
    yaw_deg: -0.5281658017921487
  swing_mm: 4.828359768453147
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
damaged_maps:
- name: leg0_limp
  modules:
  - [0, 0]
  - [0, 1]
  - [0, 2]
  - [0, 3]
  - [0, 4]
  - [0, 5]
  map: maps/leg0_limp/map.yaml
- name: legs_0_and_1_limp
  modules:
  - [0, 0]
  - [0, 1]
  - [0, 2]
  - [0, 3]
  - [0, 4]
  - [0, 5]
  - [1, 0]
  - [1, 1]
  - [1, 2]
  - [1, 3]
  - [1, 4]
  - [1, 5]
  map: maps/legs_0_and_1_limp/map.yaml
- name: legs_0_and_2_limp
  modules:
  - [0, 0]
  - [0, 1]
  - [0, 2]
  - [0, 3]
  - [0, 4]
  - [0, 5]
  - [2, 0]
  - [2, 1]
  - [2, 2]
  - [2, 3]
  - [2, 4]
  - [2, 5]
  map: maps/legs_0_and_2_limp/map.yaml
- name: leg0_base_limp
  modules:
  - [0, 0]
  map: maps/leg0_base_limp/map.yaml
- name: leg0_base_locked
  modules:
  - [0, 0]
  map: maps/leg0_base_locked/map.yaml
- name: leg0_base_weak
  modules:
  - [0, 0]
  map: maps/leg0_base_weak/map.yaml
