source: 'studies/results/robustness/primitives.yaml chosen again in world
  leg1_base_locked_at_0.3rad by the repeated moves there (studies/experiments/damage_library.py):
  an upper bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 22.059910080287718
  dy_mm: 3.000752460541112
  yaw_deg: -3.492777567438745
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 14.354524888029442
  dy_mm: 19.519046082021177
  yaw_deg: 6.275642680329865
  fitness: 1.0539299348502509
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: -0.07716495222877896
  dy_mm: 24.296070358824743
  yaw_deg: -1.5926476366051872
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -16.731965609185284
  dy_mm: 17.728666687216588
  yaw_deg: 0.837431045393402
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -24.16701376102373
  dy_mm: 1.821455083022587
  yaw_deg: -5.235018983135332
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -21.437033491670064
  dy_mm: -21.579340161226433
  yaw_deg: 2.2401740580342917
  fitness: 1.1677202918528817
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 2.3679127247540523
  dy_mm: -26.382649315938536
  yaw_deg: -2.1305174005392544
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 7.293077913122689
  dy_mm: -11.789857244579444
  yaw_deg: -1.100666556748646
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: rotation
  rotation: cw
  chromosome:
  - 9373ca8b73d3bc9f6b46c4339ae4ae
  - a472dc6b64c19e9e6b6987109bd5cf
  - a472ce6b64b29e9f6c6787009be6ad
  dx_mm: -0.0038935084442917266
  dy_mm: -0.9395353451531365
  yaw_deg: -10.861607942922177
  fitness: 7.755623657690938
  rank: 0
  run: ../../beyond/chained/rotation_cw
  from_initial:
    dx_mm: -0.22744675569734984
    dy_mm: -0.841993038182158
    yaw_deg: -10.752308388542437
- kind: rotation
  rotation: ccw
  chromosome:
  - 6c8c35651b51b93bdf337093748c3d
  - 5b8c33642a309678ef616193949c3d
  - 5b8d236419429689ff625095949a4c
  dx_mm: 1.0017891772320706
  dy_mm: 0.1896764547393972
  yaw_deg: 10.800250863538455
  fitness: 7.405768506292021
  rank: 5
  run: ../../beyond/chained/stage2/rotation_ccw
  from_initial:
    dx_mm: 0.4357545408739224
    dy_mm: 0.055551077536419254
    yaw_deg: 10.915524602565046
repertoire:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d126fc334cd3a0899c96c87b90823
  dx_mm: 17.505226405940476
  dy_mm: -2.386258940429568
  yaw_deg: -3.0491661982528453
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -0.17756043448808437
  dy_mm: 12.016761791008413
  yaw_deg: 1.965283029218572
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -4.794686037745558
  dy_mm: 6.283587131768421
  yaw_deg: 0.3030873331869687
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -11.604886941778549
  dy_mm: 0.05211739510234781
  yaw_deg: -1.571260482856058
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 0.44213315035797585
  dy_mm: -5.428934403613217
  yaw_deg: -0.017151678807388663
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: -7.206803290464832
  dy_mm: 9.3134016810093
  yaw_deg: 1.8329771522955394
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 4.702572483204392
  dy_mm: 19.831306539779195
  yaw_deg: -0.3233714013535992
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -2.2149940620581403
  dy_mm: 0.12449182499567085
  yaw_deg: 0.029700479577506152
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -7.286612419652571
  dy_mm: -5.361660514784309
  yaw_deg: 0.9041986405591749
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 3.870660882577888
  dy_mm: -5.606209142385635
  yaw_deg: -1.2279586956448671
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 5.056066970070283
  dy_mm: -3.5725825471180777
  yaw_deg: -0.7879203254490537
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 6.065830524035537
  dy_mm: 17.11883130914531
  yaw_deg: 0.6152261179883449
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -5.604745507273826
  dy_mm: -4.801893551383706
  yaw_deg: 1.0308534606028399
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 3.3451120660986238
  dy_mm: -7.005494124388053
  yaw_deg: -0.9643129607678198
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -0.3199429063715249
  dy_mm: -5.178012410341292
  yaw_deg: -0.09968279548409449
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: 11.576698522951876
  dy_mm: 6.4893099811143955
  yaw_deg: -2.914138257643847
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -5.161969465635973
  dy_mm: -20.586382028898925
  yaw_deg: 3.378571843237351
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 22.57656730433382
  dy_mm: -10.126067852079697
  yaw_deg: 4.080319250589117
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: -6.34017204091185
  dy_mm: 10.034226103368036
  yaw_deg: 2.2321883944502225
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -0.7220853540431461
  dy_mm: -6.941623003463377
  yaw_deg: -1.8574223773509577
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -0.18454964931423984
  dy_mm: 19.952903795934095
  yaw_deg: -5.487428859231455
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -9.350634917531531
  dy_mm: -21.77040460604934
  yaw_deg: -3.9259484976471493
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -7.050043116487868
  dy_mm: 3.8725955162729147
  yaw_deg: 0.11588777208312118
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -20.75046475971928
  dy_mm: -6.722118638076507
  yaw_deg: 3.0497321300453395
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 1.363239257797415
  dy_mm: -11.097421761273383
  yaw_deg: 1.244936887475844
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 11.425402560845274
  dy_mm: 6.175101499286611
  yaw_deg: 0.7296344140007627
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 0.44213315035797585
  dy_mm: -5.428934403613217
  yaw_deg: -0.017151678807388663
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 14.410932227501863
  dy_mm: -2.2500029432937145
  yaw_deg: -0.88383069615022
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 3.4015636867029886
  dy_mm: 11.076285235393412
  yaw_deg: -2.1190079943938342
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -5.3352172824686965
  dy_mm: 8.785681484396044
  yaw_deg: -0.5290434920747042
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -7.71177007865238
  dy_mm: -7.655957586146398
  yaw_deg: -1.4333995229263774
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -4.227190914172333
  dy_mm: -3.115627894896577
  yaw_deg: -0.7119143711413585
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 8.668024009633072
  dy_mm: -4.310818035318895
  yaw_deg: 0.6017170444650222
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 5.393490187976566
  dy_mm: 6.378619133890843
  yaw_deg: 1.4946433077236243
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -18.498553164686705
  dy_mm: -25.73366403922489
  yaw_deg: 2.41930393828632
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 0.600493030042185
  dy_mm: -4.581108205460818
  yaw_deg: 0.7155210666718617
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 5.4738778244583175
  dy_mm: 0.5854067319440504
  yaw_deg: -0.1855786145910278
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 0.8610195570943201
  dy_mm: 13.73316345997781
  yaw_deg: -1.1124350247720207
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -12.76619986975635
  dy_mm: 1.3587931786002654
  yaw_deg: -0.9236541860290375
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -9.976980531068747
  dy_mm: -18.31920030980833
  yaw_deg: -0.41318448874466773
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 10.673846778508477
  dy_mm: -2.544959126097954
  yaw_deg: -0.10287117052468903
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 14.898749030040735
  dy_mm: 8.97809414923253
  yaw_deg: 0.37236146598981856
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -4.089999869153262
  dy_mm: 15.11050535964781
  yaw_deg: 0.14995673100626022
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -10.996150723887597
  dy_mm: 4.581462170502592
  yaw_deg: -0.20717964547933954
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -2.6187820658157066
  dy_mm: -21.740747359163834
  yaw_deg: -0.33233729359587283
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 7.800885768677113
  dy_mm: -8.998370235475676
  yaw_deg: 2.6482669482863717
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 19.092494849056624
  dy_mm: 9.60468880208209
  yaw_deg: 1.004868130386524
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -8.098966324108117
  dy_mm: 15.175002240015461
  yaw_deg: -0.27365659327159664
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: -0.6404012008133185
  dy_mm: -7.117300296187405
  yaw_deg: 0.5602867534050198
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 5.664423681035393
  dy_mm: 1.5135581045542468
  yaw_deg: 0.5477110020097089
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 0.6866282446772349
  dy_mm: 15.187718942342027
  yaw_deg: -0.9051291143675095
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -13.040652784192673
  dy_mm: 2.623814800627623
  yaw_deg: -1.2990475615148298
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -3.2291335511245993
  dy_mm: 6.564735219738895
  yaw_deg: -0.3450958959321046
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -4.602276505688366
  dy_mm: -5.6637458629486375
  yaw_deg: -0.46870099616522887
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 5.636792062550488
  dy_mm: -24.94904008251978
  yaw_deg: -1.8589879703744234
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 10.379791789311104
  dy_mm: -2.5059288023439183
  yaw_deg: 0.7348683600367492
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 7.615839758043806
  dy_mm: 7.47752950207971
  yaw_deg: 1.2617327432543517
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 14.410932227501863
  dy_mm: -2.2500029432937145
  yaw_deg: -0.88383069615022
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 3.4015636867029886
  dy_mm: 11.076285235393412
  yaw_deg: -2.1190079943938342
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -5.3352172824686965
  dy_mm: 8.785681484396044
  yaw_deg: -0.5290434920747042
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -7.71177007865238
  dy_mm: -7.655957586146398
  yaw_deg: -1.4333995229263774
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -0.17756043448808437
  dy_mm: 12.016761791008413
  yaw_deg: 1.965283029218572
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -7.050043116487868
  dy_mm: 3.8725955162729147
  yaw_deg: 0.11588777208312118
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -20.75046475971928
  dy_mm: -6.722118638076507
  yaw_deg: 3.0497321300453395
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 1.363239257797415
  dy_mm: -11.097421761273383
  yaw_deg: 1.244936887475844
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 11.425402560845274
  dy_mm: 6.175101499286611
  yaw_deg: 0.7296344140007627
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -0.6937099487914488
  dy_mm: -6.7197028604032285
  yaw_deg: -1.524193726064499
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -1.6637219105146563
  dy_mm: 14.01748966481806
  yaw_deg: -4.407278585365976
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -23.47620661465851
  dy_mm: 2.8592812354536017
  yaw_deg: -4.278729670349872
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -9.694427984890185
  dy_mm: -20.89509045880306
  yaw_deg: -3.4158918576201573
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 12.337640936848352
  dy_mm: 16.255087555591444
  yaw_deg: 5.479240963356059
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -3.2276841183144613
  dy_mm: -5.556228781356982
  yaw_deg: 1.2183536347347368
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 13.71006644577978
  dy_mm: 5.122456406245726
  yaw_deg: -2.5873694773264937
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -3.4942984590662802
  dy_mm: -19.90295267629944
  yaw_deg: 3.061624607713636
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 23.900522032528354
  dy_mm: -10.116046957241899
  yaw_deg: 3.64228055895811
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 0.4586150812625932
  dy_mm: -0.7817633715862213
  yaw_deg: -0.638310955027825
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 7.511462332857212
  dy_mm: 17.18089799551922
  yaw_deg: 7.008589312368284
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -4.178052653389376
  dy_mm: 10.260596539927649
  yaw_deg: -0.9742788507585365
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -9.621121557297633
  dy_mm: 8.810538181343983
  yaw_deg: -0.8839094651238931
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -9.19315077129298
  dy_mm: 5.489015259056138
  yaw_deg: -2.17834849195798
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 4.401970007706333
  dy_mm: 13.994554570612891
  yaw_deg: 1.0842154121361882
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -14.689905960818491
  dy_mm: 10.25853390698838
  yaw_deg: 1.4042588950923487
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -1.8712833270153966
  dy_mm: -3.1299938674627192
  yaw_deg: 0.41474614611081334
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 5.637252773497999
  dy_mm: -6.771026691787164
  yaw_deg: -0.43205828300281884
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 17.65385060587981
  dy_mm: -0.7878523712514842
  yaw_deg: -0.9921355335817175
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 3.0790681919998297
  dy_mm: 14.260999030174654
  yaw_deg: -1.3946621275001894
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: 1.0685577205287156
  dy_mm: -5.877231055128922
  yaw_deg: -0.06491240878076739
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -7.809327304481034
  dy_mm: -0.84121094336569
  yaw_deg: 0.524350460280768
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 2.0951141066592562
  dy_mm: -3.4638170054761286
  yaw_deg: -0.4891551925569607
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -3.9279036559250273
  dy_mm: -6.499613100990772
  yaw_deg: -0.21724325716843063
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: 6.088455793277138
  dy_mm: 4.350233026687788
  yaw_deg: -1.1572840758827954
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -3.5501991755801408
  dy_mm: -22.23394946502888
  yaw_deg: 5.1395385585363
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 26.418518948304204
  dy_mm: -9.33141872255193
  yaw_deg: 5.372393275435017
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: -6.867429841683624
  dy_mm: 10.488130633748632
  yaw_deg: 2.1992453199882265
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 5.930549756937987
  dy_mm: -7.611228262445746
  yaw_deg: -2.633932750418977
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: 1.774115187254757
  dy_mm: 15.045458394538612
  yaw_deg: -6.316325654148088
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -18.110415825179032
  dy_mm: 3.401293019527111
  yaw_deg: -6.301931716641671
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -11.48721693374613
  dy_mm: -22.87002880732883
  yaw_deg: -5.703464896538514
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -11.240986077375457
  dy_mm: -0.5421238983001779
  yaw_deg: -1.2551590271110018
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -5.5815234010413635
  dy_mm: -18.40070774707098
  yaw_deg: -2.195320884924983
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 14.370401217599266
  dy_mm: 8.095200361632472
  yaw_deg: -0.26486068875542634
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -1.1160363216750069
  dy_mm: -17.135671055785792
  yaw_deg: 1.1520460021331278
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 8.806544427131087
  dy_mm: -6.340322918576568
  yaw_deg: 1.4692995094673391
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 11.873622647135443
  dy_mm: 3.9383255235222974
  yaw_deg: 0.7674486398165925
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -8.099956153694912
  dy_mm: 13.464328479623727
  yaw_deg: -0.137954470378151
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -10.004587376931228
  dy_mm: -5.149979836889311
  yaw_deg: 0.5613010146744707
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -5.713342181095044
  dy_mm: -3.799559308799408
  yaw_deg: -2.337490220227169
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -0.19340757286578386
  dy_mm: -20.065865122626548
  yaw_deg: -2.150964598663032
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 9.563592214998533
  dy_mm: -8.7189130305321
  yaw_deg: -0.0347637492478862
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 10.854977211082744
  dy_mm: 5.927896429380336
  yaw_deg: 0.14428951704557308
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -14.048776928105534
  dy_mm: -20.902407786702618
  yaw_deg: 3.6601306106341194
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 2.3233222403942495
  dy_mm: -4.397149376737335
  yaw_deg: 2.258920085065728
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 10.693126614491511
  dy_mm: 1.0321645532045505
  yaw_deg: 1.174182683058277
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -3.1379119979528936
  dy_mm: 13.780054011689923
  yaw_deg: 0.04332803211637867
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -14.684176084389726
  dy_mm: -1.6979246331641624
  yaw_deg: 0.07510173911377552
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: -1.8093160674768403
  dy_mm: -12.683863091886192
  yaw_deg: -0.020197041020075534
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 6.248197587582736
  dy_mm: 1.2327974810044005
  yaw_deg: -0.4739243883080072
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 2.741253109083466
  dy_mm: 5.009825155147288
  yaw_deg: 0.6582656522843655
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: 0.051126551801733665
  dy_mm: 1.1084095709717157
  yaw_deg: 2.0794080480844936
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -3.795705511418058
  dy_mm: 6.25900778299562
  yaw_deg: -0.12477875479189257
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -6.056384791877193
  dy_mm: -12.588017781078793
  yaw_deg: -0.3487209964252973
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 14.014904404064744
  dy_mm: 0.8351728154889713
  yaw_deg: 2.8343629957879415
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 0.9413084759609908
  dy_mm: 0.28442606634576145
  yaw_deg: -0.8914941428050569
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 5.803474298146675
  dy_mm: 7.333561099242515
  yaw_deg: 0.9354132024896701
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -4.115482670038628
  dy_mm: 13.9681375639195
  yaw_deg: 0.13431329369633896
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -5.409225263102395
  dy_mm: -1.6121763048050979
  yaw_deg: -0.8762664936226623
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -9.994740991758974
  dy_mm: 9.635818118768881
  yaw_deg: -0.14500348197897295
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -4.901145492743916
  dy_mm: -4.113519164765238
  yaw_deg: -0.9704877490194423
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 2.279007039867403
  dy_mm: -19.941057060726138
  yaw_deg: -1.6261733000132064
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 9.52872220303049
  dy_mm: 1.3081901217094507
  yaw_deg: -0.15510120556144097
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 0.47296371995649267
  dy_mm: -4.4632677381147605
  yaw_deg: 0.9307406917802046
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 13.023297029950683
  dy_mm: 3.008255028500141
  yaw_deg: 0.47813069481041465
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 1.282782809807538
  dy_mm: 11.310564133089546
  yaw_deg: -0.35267874668973576
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -10.834707380783847
  dy_mm: 5.3349609325734555
  yaw_deg: -0.21465142547651644
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -13.271321617862256
  dy_mm: -17.342746307154712
  yaw_deg: 1.552120776329188
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -12.035311450084988
  dy_mm: -1.0318526162378965
  yaw_deg: -1.6569271334556348
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -3.5393769348997353
  dy_mm: -17.44827454463895
  yaw_deg: -0.9121255196984657
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 7.215478661616564
  dy_mm: -1.6377616896558607
  yaw_deg: 0.9339892974278179
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 13.004645041187567
  dy_mm: 12.710541948477537
  yaw_deg: 2.208934072296195
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -11.248511447628678
  dy_mm: -13.996858345464945
  yaw_deg: 0.20729789588509556
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 9.378275839349495
  dy_mm: -7.423327632050248
  yaw_deg: 1.2536412593874273
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 14.465430570196755
  dy_mm: 8.707466115619631
  yaw_deg: 0.7890603070640881
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -3.9610201987308242
  dy_mm: 15.685740728605012
  yaw_deg: -2.032553102289953
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -8.470772611870558
  dy_mm: 3.850181533324947
  yaw_deg: -0.9008875559160499
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -17.747794088116066
  dy_mm: -6.870419035725556
  yaw_deg: 2.231973873340741
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 6.1145032035699565
  dy_mm: -17.173603686322352
  yaw_deg: 3.5629669614508632
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 13.960926424176993
  dy_mm: 5.798786978306397
  yaw_deg: 2.5372894355705595
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 7.475269917976364
  dy_mm: 21.304990623124873
  yaw_deg: 2.6958318020206553
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -14.474324794572087
  dy_mm: -10.022101736066208
  yaw_deg: -3.648771906002071
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 14.941453508259789
  dy_mm: -25.15925212111416
  yaw_deg: -3.314893764955107
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 8.17870324922754
  dy_mm: 25.736914746666088
  yaw_deg: -4.693514677427989
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -6.228401807426364
  dy_mm: 10.261972941109128
  yaw_deg: -2.150123671269044
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
