source: 'studies/results/robustness/primitives.yaml chosen again in world
  sample_01 by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 24.701619935762267
  dy_mm: -2.9961868249574133
  yaw_deg: -0.3190922111582955
  fitness: 1.0539299348502509
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 10.35120980770943
  dy_mm: 7.142559095800807
  yaw_deg: 0.4628528061096753
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -4.183244218990254
  dy_mm: 16.28105849077489
  yaw_deg: 3.0157518177722733
  fitness: 1.2873426124112188
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 135.0
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -13.8954809235743
  dy_mm: 8.716787852045709
  yaw_deg: -0.17026201307735395
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -12.572908792419874
  dy_mm: -0.30605515848281684
  yaw_deg: -0.4626958867263148
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -18.224898343721716
  dy_mm: -16.850405136206795
  yaw_deg: 0.5079311189072979
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: -0.5375696037859743
  dy_mm: -14.077685088616688
  yaw_deg: -0.7218920270566197
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 8.709558589404757
  dy_mm: -11.073111118155474
  yaw_deg: 0.7218920049600887
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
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
  dx_mm: 17.41191102832486
  dy_mm: -2.26997424000837
  yaw_deg: 1.305809179444656
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 6.894390897748754
  dy_mm: 6.84888460829352
  yaw_deg: 0.6575022400234467
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -6.828733749026871
  dy_mm: -8.227804053179932
  yaw_deg: 0.8703797513349507
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -1.473488969559665
  dy_mm: -9.56709862387596
  yaw_deg: -1.8550528143153802
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 2.4980493473856593
  dy_mm: 2.410527949882182
  yaw_deg: 1.1118513488385484
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 1.9577207910636927
  dy_mm: -8.577362464561968
  yaw_deg: -2.9189978890156087
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 3.744227936659436
  dy_mm: 13.935388000613585
  yaw_deg: 0.5221071313715917
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -8.233185208784715
  dy_mm: -8.150989752017624
  yaw_deg: 0.30531619196178483
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 7.508062069945554
  dy_mm: -19.238050286681922
  yaw_deg: 0.37601124122539636
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 11.451818282313244
  dy_mm: -1.7549444217193482
  yaw_deg: -0.3053161975469938
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 6.11808085867373
  dy_mm: 15.219588294278712
  yaw_deg: 0.17026201374008715
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -11.220159567811077
  dy_mm: 9.073163762233516
  yaw_deg: -0.5221071359476988
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -12.75227454485529
  dy_mm: -12.070912263906116
  yaw_deg: -1.305809163914856
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 5.233692657961331
  dy_mm: -19.977030424276947
  yaw_deg: -0.3760116197625637
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -1.933715108509796
  dy_mm: 1.9454064117135075
  yaw_deg: -0.3331436333461675
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -7.431028243460964
  dy_mm: 2.7606009184897378
  yaw_deg: -0.7207736818029107
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: 2.8401192551910555
  dy_mm: 2.822708653169685
  yaw_deg: 1.9210378560821142
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 0.052660924571808425
  dy_mm: -10.610240515250322
  yaw_deg: -1.162687206704522
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: -3.957732199157424
  dy_mm: 0.6146755643314894
  yaw_deg: -1.9207599550637247
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 4.379736047979175
  dy_mm: 6.717696825192087
  yaw_deg: 0.7142658681952224
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: 0.4284703528889575
  dy_mm: 2.730157163913047
  yaw_deg: 0.3351797927716209
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: 6.193939373781838
  dy_mm: -8.614818193779636
  yaw_deg: 1.1626872745384327
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -0.35651274164474117
  dy_mm: 1.0656740579313495
  yaw_deg: -0.028218764751826476
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -2.5911078650316135
  dy_mm: 1.6585584637564028
  yaw_deg: -1.9965684645255344
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -3.43782593819112
  dy_mm: 0.482132856556149
  yaw_deg: -1.1118631461736057
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: -0.23360726702396634
  dy_mm: -2.604280872518002
  yaw_deg: -1.078421750912998
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 2.4980493473856593
  dy_mm: 2.410527949882182
  yaw_deg: 1.1118513488385484
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 1.118578804483887
  dy_mm: 2.8585786311937023
  yaw_deg: 1.996300508214158
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: -0.30803216353554486
  dy_mm: 1.054505195711525
  yaw_deg: 0.042561209863747326
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -9.603336752215963
  dy_mm: 1.4884394703506536
  yaw_deg: -0.657499469879847
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: 1.7197500819934914
  dy_mm: -1.9695965869737053
  yaw_deg: 1.078421755519332
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -9.895422939297973
  dy_mm: 0.984002386140641
  yaw_deg: 1.8990345297150668
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -4.912749586092893
  dy_mm: -5.0575193291425995
  yaw_deg: 1.4145730903368117
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 6.35046681933588
  dy_mm: -7.727520342458929
  yaw_deg: 1.4037259131164
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 3.6125229562700536
  dy_mm: 6.212700022418961
  yaw_deg: 0.20029891143960737
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -0.5955131231212225
  dy_mm: -9.984406037227313
  yaw_deg: -1.403725934106487
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 6.94569168722283
  dy_mm: -1.206365010639255
  yaw_deg: -1.4150617985520686
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 7.427210416312672
  dy_mm: 6.612469724893735
  yaw_deg: -1.8990376298620202
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -6.185446702481704
  dy_mm: 15.630505047883226
  yaw_deg: -3.015758783214476
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -6.574325915568348
  dy_mm: 2.902792139697544
  yaw_deg: -0.20029891715147335
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: 2.940107637141236
  dy_mm: -5.630282410547096
  yaw_deg: 1.0069538004178786
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 6.033392599340876
  dy_mm: 2.3911381393227793
  yaw_deg: 2.3979577821878224
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 4.067184360476514
  dy_mm: 0.00534482590378588
  yaw_deg: 1.9819744080759842
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -7.841076348671172
  dy_mm: 6.624698481173688
  yaw_deg: 1.656474859059177
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -3.2943775079372877
  dy_mm: -2.385503021834102
  yaw_deg: -1.981988548750308
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -6.287377084017013
  dy_mm: -1.6110504120516183
  yaw_deg: -2.397924095003483
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 0.930788722311628
  dy_mm: -6.283249800708698
  yaw_deg: -1.0069736188464016
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 10.360742031965792
  dy_mm: -2.6426011128766893
  yaw_deg: -0.8703823169464748
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -0.157417292413506
  dy_mm: 8.818603608224432
  yaw_deg: -1.7536998961171864
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 5.240453290187366
  dy_mm: -1.0761498881420422
  yaw_deg: -1.3995306576340165
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 5.879645846361043
  dy_mm: 6.103892943165212
  yaw_deg: -1.9175736737702453
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -5.639585524455137
  dy_mm: 15.551324403991062
  yaw_deg: -3.399969759618461
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -5.524108610308144
  dy_mm: 3.0973718637930197
  yaw_deg: -0.24916310357340582
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -4.578268887141749
  dy_mm: 15.896107450517214
  yaw_deg: 3.3999837527728927
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -8.344506141753886
  dy_mm: 1.482204555540232
  yaw_deg: 1.917572629210312
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -3.6070583883047758
  dy_mm: -3.950909443705819
  yaw_deg: 1.3995532761348737
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 6.815459501909277
  dy_mm: -6.87381944662973
  yaw_deg: 1.855044632226012
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 2.648508293485545
  dy_mm: 5.75281607085617
  yaw_deg: 0.24916309410649606
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 1.118578804483887
  dy_mm: 2.8585786311937023
  yaw_deg: 1.996300508214158
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: -0.30803216353554486
  dy_mm: 1.054505195711525
  yaw_deg: 0.042561209863747326
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -9.603336752215963
  dy_mm: 1.4884394703506536
  yaw_deg: -0.657499469879847
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: 1.7197500819934914
  dy_mm: -1.9695965869737053
  yaw_deg: 1.078421755519332
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 6.894390897748754
  dy_mm: 6.84888460829352
  yaw_deg: 0.6575022400234467
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -0.35651274164474117
  dy_mm: 1.0656740579313495
  yaw_deg: -0.028218764751826476
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -2.5911078650316135
  dy_mm: 1.6585584637564028
  yaw_deg: -1.9965684645255344
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -3.43782593819112
  dy_mm: 0.482132856556149
  yaw_deg: -1.1118631461736057
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: -0.23360726702396634
  dy_mm: -2.604280872518002
  yaw_deg: -1.078421750912998
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -6.627291876204705
  dy_mm: 7.184953843471429
  yaw_deg: -0.3098952227898908
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -8.588537760326494
  dy_mm: -3.6052138234768787
  yaw_deg: -0.8146337149298037
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -17.818176247297515
  dy_mm: -14.094649070044003
  yaw_deg: -0.2834997090899268
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: 1.107319546851189
  dy_mm: -10.963810360181382
  yaw_deg: 0.1927557193506206
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 22.699824662936976
  dy_mm: -0.9295329767237601
  yaw_deg: 0.28350628258412514
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: 9.067382695364877
  dy_mm: 2.1314781621735883
  yaw_deg: 0.8146274265024693
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 1.1920986480070352
  dy_mm: 9.6458240267821
  yaw_deg: 0.35944133401799794
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 3.4449174310884887
  dy_mm: -8.11546211059138
  yaw_deg: 2.920966872841949
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 5.548527614210278
  dy_mm: -9.520766128679863
  yaw_deg: -0.19275601360613562
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 10.317415350387778
  dy_mm: -3.84771357855927
  yaw_deg: -0.9303036357322665
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 1.518004890475049
  dy_mm: -3.877914676870155
  yaw_deg: -0.2868178458131959
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -6.368921140315187
  dy_mm: -0.10129489869141162
  yaw_deg: -3.0102312133348037
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -1.3866867655872321
  dy_mm: 9.090061266447293
  yaw_deg: 1.0957522555572627
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 6.410789574578011
  dy_mm: 14.814437455283683
  yaw_deg: -2.9568728360300067
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -11.412512357616112
  dy_mm: 3.3421045675346335
  yaw_deg: -2.1648686947146536
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -12.390765265358354
  dy_mm: -6.894811339702541
  yaw_deg: -1.041190658752483
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 14.07701722901389
  dy_mm: 1.7050822309895552
  yaw_deg: 1.0411950864549564
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 7.26847668335164
  dy_mm: 9.411925876740579
  yaw_deg: 2.1648686820091294
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -13.89414505818986
  dy_mm: 8.216963274454445
  yaw_deg: 2.9568730921489363
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -6.08533519311861
  dy_mm: -9.177290343463937
  yaw_deg: 0.9303036294156994
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -0.8004391720552317
  dy_mm: 4.398094885659668
  yaw_deg: 0.8768427245415373
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -6.0410546300132735
  dy_mm: 3.3385614344487555
  yaw_deg: 3.1213813703782716
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -3.24708858017879
  dy_mm: -10.954337960391577
  yaw_deg: 3.9115587245063113
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 3.462188980757251
  dy_mm: -2.221743807925793
  yaw_deg: 0.914516446002342
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 9.065617006653703
  dy_mm: -6.953815923396663
  yaw_deg: -3.9116795294274938
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 2.927139033681657
  dy_mm: 6.251009234157882
  yaw_deg: -3.1220212753221093
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: -1.937455756717222
  dy_mm: 4.028379742937503
  yaw_deg: -0.8768401256097784
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: 1.145882584775625
  dy_mm: -4.153603732098182
  yaw_deg: 0.35330906247776644
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -1.4837271377396521
  dy_mm: -3.8460621911356756
  yaw_deg: -0.9093472172455175
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -4.768508897835083
  dy_mm: 1.4512280135030757
  yaw_deg: -1.0605002261456864
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -4.160754640648984
  dy_mm: -5.7092089574809854
  yaw_deg: -0.6633912391203245
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 4.529322967437507
  dy_mm: -5.402039659255312
  yaw_deg: -0.7461760069855747
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 1.966150437339656
  dy_mm: 1.1838250857891728
  yaw_deg: -1.6409395546560424
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -0.48905998753595736
  dy_mm: -7.032611144343984
  yaw_deg: 0.7461760018960895
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 6.7219099943049
  dy_mm: -2.173216902948244
  yaw_deg: 0.66339124199069
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 3.004794292823699
  dy_mm: 3.9769273040451285
  yaw_deg: 1.0605002230972875
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: 5.212104929757079
  dy_mm: 3.661608306676091
  yaw_deg: 3.010231262619759
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -2.286483899720673
  dy_mm: -0.1979395427169087
  yaw_deg: 1.6409395502799562
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -8.62480921151386
  dy_mm: -0.7806589623437894
  yaw_deg: 1.1612765094541775
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -2.826920746627955
  dy_mm: -9.010681604779396
  yaw_deg: 0.3517387064538724
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 5.6039989548577545
  dy_mm: -4.53286841926332
  yaw_deg: -0.17401657265227555
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 2.6328967551082574
  dy_mm: 5.400892291684798
  yaw_deg: -0.5009602098917032
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -1.8694646719737382
  dy_mm: -6.961114917174077
  yaw_deg: 0.1740154268855219
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 7.583426853768106
  dy_mm: -5.628176109292678
  yaw_deg: -0.3517509132930784
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 7.4367543854633436
  dy_mm: 4.437675922134347
  yaw_deg: -1.1611863103786026
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -4.221151164813994
  dy_mm: 8.169087464154824
  yaw_deg: -1.0957522554528263
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -5.304623045881961
  dy_mm: 2.8218357421894114
  yaw_deg: 0.5009602000955279
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 0.664967015724227
  dy_mm: -1.0046568129810962
  yaw_deg: 0.046359902142630485
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 7.672189878173482
  dy_mm: 2.659173755873022
  yaw_deg: -1.0221012318164249
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 5.116541132617051
  dy_mm: 6.011179545373303
  yaw_deg: -0.3450743091903965
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -5.2894978585484544
  dy_mm: 5.857862430536965
  yaw_deg: 1.4966612546239426
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -7.672681517658299
  dy_mm: 1.85572995414876
  yaw_deg: 0.34507189188336046
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -7.9484630451256315
  dy_mm: -2.518093717927016
  yaw_deg: 0.9569534341214982
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 0.05255280532311388
  dy_mm: -1.203642179804035
  yaw_deg: -0.04635990763362186
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: 0.8363533385256356
  dy_mm: 7.848211248616195
  yaw_deg: -1.4966988757405169
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 0.2546912714610645
  dy_mm: 0.358808514754271
  yaw_deg: -0.8349745883603625
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: 2.112907812896678
  dy_mm: 3.4697076901107287
  yaw_deg: 0.02873839878838685
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -1.793120706226166
  dy_mm: 5.819090004693249
  yaw_deg: -0.10777732718157407
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -1.103205725202212
  dy_mm: 4.294991201868164
  yaw_deg: -0.17181644264216606
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -4.951402180580697
  dy_mm: -0.751877235479788
  yaw_deg: 1.4014610475863094
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: -5.039784015895717
  dy_mm: -5.342079328663923
  yaw_deg: 0.34919425187863806
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 8.354515383089787
  dy_mm: -8.001343710897679
  yaw_deg: 0.5672141172553506
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 7.217203415625929
  dy_mm: -1.3595247140545346
  yaw_deg: -0.349184717226378
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 4.447790614649849
  dy_mm: 2.3020483489140653
  yaw_deg: -1.4014554659442369
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: -1.6320202623059246
  dy_mm: 4.123168980216663
  yaw_deg: 0.1718164755756167
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -0.4169519394580341
  dy_mm: 0.1405783929588897
  yaw_deg: 0.8349745841468075
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -2.0554902372785415
  dy_mm: -11.38374247078836
  yaw_deg: -0.5672890858856631
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -1.2308765327690012
  dy_mm: -6.3486385999417845
  yaw_deg: -0.9067058848767311
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -2.2474062251771016
  dy_mm: 3.100937537213299
  yaw_deg: -0.806630093166694
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: -3.1472279105492045
  dy_mm: -0.8947211030495901
  yaw_deg: 0.833533741975929
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 6.073867594228616
  dy_mm: -3.7560709112663524
  yaw_deg: 0.48443479186882266
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: 3.0720642540131857
  dy_mm: 1.1260495897589742
  yaw_deg: -0.8335338940724808
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: -0.004442717710571437
  dy_mm: 3.8297017210862343
  yaw_deg: 0.8065547107450908
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 4.727622013247617
  dy_mm: -4.412843652154876
  yaw_deg: 0.9068063301292857
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -3.7457859600331176
  dy_mm: 1.5672868000538895
  yaw_deg: -0.028921269530783878
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -2.7052506162931067
  dy_mm: -6.608369842833168
  yaw_deg: -0.4842652302092393
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -5.774474782140336
  dy_mm: -8.125470877312148
  yaw_deg: -0.27104499227121004
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 3.3607327906523174
  dy_mm: 0.6311148381617734
  yaw_deg: -0.21097030081813603
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: -5.318559035014992
  dy_mm: -2.870814516710948
  yaw_deg: -0.6214081708979251
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 8.398162091831505
  dy_mm: 2.019108549456265
  yaw_deg: 0.9382550408269275
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: 5.9902343267548535
  dy_mm: 0.8036368684909336
  yaw_deg: 0.621409467413867
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: -3.0898488548992322
  dy_mm: -1.4648078553910988
  yaw_deg: 0.210970047831759
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 9.758384938189819
  dy_mm: -3.3633670103652324
  yaw_deg: 0.21421994825172586
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: -1.9696632207940588
  dy_mm: 5.7617025940693605
  yaw_deg: 0.10777354248241469
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -7.981058009161676
  dy_mm: -3.302822339160958
  yaw_deg: -0.938254837256107
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
