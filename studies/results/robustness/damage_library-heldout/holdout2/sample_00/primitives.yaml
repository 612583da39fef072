source: 'studies/results/robustness/primitives.yaml chosen again in world
  sample_00 by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: 11.597963058115639
  dy_mm: -3.0935449776254424
  yaw_deg: 0.31562290603262133
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 45.0
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 10.476877831328192
  dy_mm: 10.720320342244243
  yaw_deg: -2.417991140115732
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -2.1747259621199424
  dy_mm: 14.831075546550707
  yaw_deg: 2.4179911516659054
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -8.190580476229467
  dy_mm: 12.13937683033101
  yaw_deg: 5.033085390454653
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 180.0
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -14.777218512866066
  dy_mm: -2.514767189185676
  yaw_deg: -2.417991131523703
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -8.1905804715199
  dy_mm: -12.13937681743483
  yaw_deg: -5.033085381973015
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -2.174725958127657
  dy_mm: -14.831075549508846
  yaw_deg: -2.417991158276396
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 10.476877805362955
  dy_mm: -10.720320368795393
  yaw_deg: 2.417991133869865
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
  dx_mm: 7.427722589500287
  dy_mm: -1.2063444776685603
  yaw_deg: -0.9209271019544403
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 6.068094949959555
  dy_mm: 3.026415661323635
  yaw_deg: 1.103040368943012
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 1.505120446317113
  dy_mm: 9.038957533788729
  yaw_deg: 1.8316025474679116
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: 6.550885370306043
  dy_mm: -1.9516639229746695
  yaw_deg: 2.8547256347703973
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -1.3657862245805255
  dy_mm: -0.003867315789476633
  yaw_deg: -0.4625240711863534
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: 5.544353803720838
  dy_mm: 3.8464322487829694
  yaw_deg: -2.596628638852079
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 1.505120458024264
  dy_mm: -9.038960846911479
  yaw_deg: -1.831602955041428
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 5.959010706030109
  dy_mm: -4.216535147144308
  yaw_deg: -1.636058392338487
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 3.4425942260955282
  dy_mm: 6.691402933842518
  yaw_deg: -0.9209271281583353
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -5.300082254209936
  dy_mm: 5.341858875591807
  yaw_deg: -0.9209271191797379
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -6.718225204098923
  dy_mm: -3.389952573167747
  yaw_deg: -0.9209271334350149
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 1.147990742202609
  dy_mm: -7.436964777456112
  yaw_deg: -0.9209271342311706
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 7.427722575135034
  dy_mm: 1.2063444495104383
  yaw_deg: 0.920927107576998
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 1.1479907546957326
  dy_mm: 7.43696478520532
  yaw_deg: 0.9209271333619966
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -6.7182252117816414
  dy_mm: 3.3899525833589506
  yaw_deg: 0.9209271222383791
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -5.300082286845093
  dy_mm: -5.341858912596107
  yaw_deg: 0.9209271165074946
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 3.4425942221453014
  dy_mm: -6.691402947493659
  yaw_deg: 0.9209271372535492
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -1.0029094565283132
  dy_mm: 6.705991763907527
  yaw_deg: 1.102941565321849
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -6.688038235307307
  dy_mm: 1.1183184554196124
  yaw_deg: 1.1030377345744506
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -3.13030933881341
  dy_mm: -6.014855130332207
  yaw_deg: 1.1029773874013546
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 4.753077574336903
  dy_mm: -4.835781363621844
  yaw_deg: 1.102952766861423
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 6.068161893888341
  dy_mm: -3.0265608679689273
  yaw_deg: -1.1030656648051385
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 4.753620905930532
  dy_mm: 4.83593153865219
  yaw_deg: -1.1030998083840582
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -3.1303008856982766
  dy_mm: 6.014919616301896
  yaw_deg: -1.102966317889021
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -6.687357258046202
  dy_mm: -1.1185612223373411
  yaw_deg: -1.102821782492244
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -1.002972442560229
  dy_mm: -6.7060742766893835
  yaw_deg: -1.1029260005377086
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -8.131454456570513
  dy_mm: 4.224646739986044
  yaw_deg: 1.83160279365524
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -6.530645678764026
  dy_mm: -6.428001526902014
  yaw_deg: 1.8316057734746174
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 4.09529729232758
  dy_mm: -8.19735790229613
  yaw_deg: 1.831602567321528
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 9.061670614140349
  dy_mm: 1.3617385811559704
  yaw_deg: 1.8316029126354076
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 1.505120458024264
  dy_mm: -9.038960846911479
  yaw_deg: -1.831602955041428
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 9.061670659755773
  dy_mm: -1.3617386098393442
  yaw_deg: -1.8316029319071658
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 4.0953045273975945
  dy_mm: 8.197365299198433
  yaw_deg: -1.8316036862961655
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.530635664237351
  dy_mm: 6.427985950958837
  yaw_deg: -1.8316029057840444
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -8.131453970471256
  dy_mm: -4.224646320913565
  yaw_deg: -1.8316025910869005
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: 3.880477691401871
  dy_mm: 5.627164888166305
  yaw_deg: 2.854725670151863
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -4.152618346439711
  dy_mm: 5.429443151885413
  yaw_deg: 2.8547256450648275
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: -6.446936851044655
  dy_mm: -2.271584522439458
  yaw_deg: 2.854725648555469
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 0.16819217880604997
  dy_mm: -6.833359608902352
  yaw_deg: 2.854725659320434
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: 6.550885348778193
  dy_mm: 1.9516639429926261
  yaw_deg: -2.8547256346052934
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 0.1681921585374135
  dy_mm: 6.833359599539101
  yaw_deg: -2.8547256576319553
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: -6.44693683992146
  dy_mm: 2.2715845315888132
  yaw_deg: -2.854725646732008
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -4.152618342798352
  dy_mm: -5.4294431432981405
  yaw_deg: -2.8547256451426124
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: 3.880477699991096
  dy_mm: -5.6271649110632165
  yaw_deg: -2.8547256759502497
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -0.4183729397761062
  dy_mm: -1.300135107950057
  yaw_deg: -0.4625241283381393
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 1.1072175622248612
  dy_mm: -0.7996601028749969
  yaw_deg: -0.4625241622985085
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 1.1026711298646221
  dy_mm: 0.8059178082124862
  yaw_deg: -0.4625240762643646
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -0.4257294115325772
  dy_mm: 1.2977448377947056
  yaw_deg: -0.4625241552397691
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -1.3657862305823039
  dy_mm: 0.0038673388502463713
  yaw_deg: 0.462524080495174
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -0.42572937904106933
  dy_mm: -1.2977448386913135
  yaw_deg: 0.4625241425932569
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 1.1026711391436899
  dy_mm: -0.8059178061714798
  yaw_deg: 0.46252406961954284
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 1.107217549015332
  dy_mm: 0.7996601040595768
  yaw_deg: 0.4625241611917021
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -0.4183729665609022
  dy_mm: 1.3001350822842257
  yaw_deg: 0.46252411826413464
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: -1.944874888812421
  dy_mm: 6.461606726405476
  yaw_deg: -2.5966286204321456
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: -6.746352620106681
  dy_mm: 0.1470603135214175
  yaw_deg: -2.596628651999353
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -2.224600318155229
  dy_mm: -6.370718405905718
  yaw_deg: -2.5966286119580846
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: 5.371474105567978
  dy_mm: -4.084380929583943
  yaw_deg: -2.5966286612840204
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: 5.544353804152172
  dy_mm: -3.8464322570657163
  yaw_deg: 2.596628636858637
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: 5.371474089376237
  dy_mm: 4.084380920182642
  yaw_deg: 2.596628656017275
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -2.224600317101058
  dy_mm: 6.370718424700518
  yaw_deg: 2.596628612153664
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: -6.746352638763031
  dy_mm: -0.14706032107257422
  yaw_deg: 2.5966286551146673
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: -1.944874901947414
  dy_mm: -6.461606717813423
  yaw_deg: 2.5966286229383044
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 9.061670659755773
  dy_mm: -1.3617386098393442
  yaw_deg: -1.8316029319071658
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 4.0953045273975945
  dy_mm: 8.197365299198433
  yaw_deg: -1.8316036862961655
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.530635664237351
  dy_mm: 6.427985950958837
  yaw_deg: -1.8316029057840444
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -8.131453970471256
  dy_mm: -4.224646320913565
  yaw_deg: -1.8316025910869005
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 1.505120446317113
  dy_mm: 9.038957533788729
  yaw_deg: 1.8316025474679116
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -8.131454456570513
  dy_mm: 4.224646739986044
  yaw_deg: 1.83160279365524
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -6.530645678764026
  dy_mm: -6.428001526902014
  yaw_deg: 1.8316057734746174
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 4.09529729232758
  dy_mm: -8.19735790229613
  yaw_deg: 1.831602567321528
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 9.061670614140349
  dy_mm: 1.3617385811559704
  yaw_deg: 1.8316029126354076
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 5.8515988524605005
  dy_mm: 4.3643750395962195
  yaw_deg: -1.6360583908400863
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -2.342523801416692
  dy_mm: 6.913867196823243
  yaw_deg: -1.6360583880299315
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -7.299358114649965
  dy_mm: -0.09137007901388627
  yaw_deg: -1.636058365472512
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -2.168727616788309
  dy_mm: -6.970337088077873
  yaw_deg: -1.6360583865599447
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 5.959010685842447
  dy_mm: 4.216535101688615
  yaw_deg: 1.6360583763907246
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -2.168727596604383
  dy_mm: 6.970337063584402
  yaw_deg: 1.636058383807394
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -7.299358184584429
  dy_mm: 0.09137005362854489
  yaw_deg: 1.6360583852251125
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -2.3425238016982943
  dy_mm: -6.913867168472128
  yaw_deg: 1.6360583739789223
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 5.851598824013587
  dy_mm: -4.364375029112786
  yaw_deg: 1.6360583772980717
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 6.025236744496771
  dy_mm: 2.9933547613243072
  yaw_deg: 0.6571061766616264
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 3.9300487166334825
  dy_mm: 8.257699414221639
  yaw_deg: 2.9133327123456407
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: 3.1831121343595674
  dy_mm: -2.197803266277849
  yaw_deg: 1.414196930447944
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: -0.9849491598491491
  dy_mm: 6.655338021405019
  yaw_deg: 0.6571062254391954
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -6.63396869126662
  dy_mm: 1.1198704153273804
  yaw_deg: 0.6571061586297485
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -3.1150690496798115
  dy_mm: -5.9632201499392625
  yaw_deg: 0.6571061974469201
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 4.708750124571392
  dy_mm: -4.805343009050222
  yaw_deg: 0.657106198174748
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 6.025236784881432
  dy_mm: -2.993354762425154
  yaw_deg: -0.657106172266806
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 4.708750137341729
  dy_mm: 4.805342980739949
  yaw_deg: -0.6571061969610533
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -3.115069041768363
  dy_mm: 5.963220147561318
  yaw_deg: -0.6571061983279975
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -6.633968686774262
  dy_mm: -1.1198704049797636
  yaw_deg: -0.6571061637095963
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: -0.9849491312181782
  dy_mm: -6.655338056471937
  yaw_deg: -0.6571062305514552
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -6.639086936791685
  dy_mm: 6.289467932597964
  yaw_deg: 2.9133327043951933
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -8.033230188443621
  dy_mm: -4.370594452762685
  yaw_deg: 2.9133326873814918
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: 1.6742777125951287
  dy_mm: -8.990643856640775
  yaw_deg: 2.9133327254161454
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 9.067990697866714
  dy_mm: -1.1859290525412902
  yaw_deg: 2.9133326836673543
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 3.9300487000970232
  dy_mm: -8.257699404953264
  yaw_deg: -2.913332715627841
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 9.067990672297789
  dy_mm: 1.185929052972278
  yaw_deg: -2.9133326893476896
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: 1.6742777171317322
  dy_mm: 8.990643851317802
  yaw_deg: -2.9133327264839286
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -8.033230187105255
  dy_mm: 4.370594461748825
  yaw_deg: -2.9133326854953454
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -6.639086943554469
  dy_mm: -6.289467944434089
  yaw_deg: -2.9133327016312522
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -14.777218505914782
  dy_mm: 2.5147671759201393
  yaw_deg: 2.417991125015318
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -6.958097280489738
  dy_mm: -13.276864128644409
  yaw_deg: 2.417991150182437
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 13.43316405950563
  dy_mm: 6.651341910111109
  yaw_deg: 2.4179911204885425
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 13.433164064346439
  dy_mm: -6.651341911234351
  yaw_deg: -2.417991113187537
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -6.958097234437817
  dy_mm: 13.276864126212839
  yaw_deg: -2.417991158963754
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: 3.0738709017932604
  dy_mm: 2.3481610860462894
  yaw_deg: 1.4141969552734033
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -1.2833554362165387
  dy_mm: 3.64904655906997
  yaw_deg: 1.4141969261833893
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: -3.867028180624157
  dy_mm: -0.09292624425718385
  yaw_deg: 1.414196963609561
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: -1.1065994386304547
  dy_mm: -3.706478164807759
  yaw_deg: 1.414196923077251
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: 3.1831121344192734
  dy_mm: 2.197803245470136
  yaw_deg: -1.4141969329523598
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: -1.1065994104533932
  dy_mm: 3.706478163307513
  yaw_deg: -1.4141969260582172
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: -3.867028211997817
  dy_mm: 0.09292623278333265
  yaw_deg: -1.4141969568663275
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -1.2833554345375349
  dy_mm: -3.6490465857399057
  yaw_deg: -1.414196921922624
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: 3.073870898261861
  dy_mm: -2.3481610786220415
  yaw_deg: -1.4141969625471704
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 6.526103793146233
  dy_mm: 10.074360365988255
  yaw_deg: 0.3156228782241321
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: -7.56460914580466
  dy_mm: 9.31984221492668
  yaw_deg: 0.3156229502250088
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: -11.201289189472512
  dy_mm: -4.314381038843284
  yaw_deg: 0.31562285881465424
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: 0.6418315911125305
  dy_mm: -11.986276478368794
  yaw_deg: 0.3156229468254771
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: 11.597963046165715
  dy_mm: 3.0935449711031966
  yaw_deg: -0.31562289357501927
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: 0.6418316330793858
  dy_mm: 11.986276510631575
  yaw_deg: -0.31562295719868627
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: -11.201289245559057
  dy_mm: 4.31438108188473
  yaw_deg: -0.3156228744213696
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: -7.5646091030288325
  dy_mm: -9.31984219892332
  yaw_deg: -0.3156229542521981
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: 6.5261037998597695
  dy_mm: -10.074360356376943
  yaw_deg: -0.315622883985372
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 0.621641792303345
  dy_mm: 4.0026465614635995
  yaw_deg: 3.156818430689486
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -1.714373766776348
  dy_mm: 0.9127970647808106
  yaw_deg: 0.5495991685532235
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -3.6146328453785244
  dy_mm: 1.8282897914617289
  yaw_deg: 3.156973738252348
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -2.855516509611862
  dy_mm: -2.87290600988738
  yaw_deg: 3.1566915173368235
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 1.8495514796420234
  dy_mm: -3.6039039474983205
  yaw_deg: 3.15711466094891
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 3.9988890936231005
  dy_mm: 0.6456531436269614
  yaw_deg: 3.156838868625681
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 0.6216628421895898
  dy_mm: -4.002696005940054
  yaw_deg: -3.1568145298197043
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 3.9988421817724076
  dy_mm: -0.6456832205635971
  yaw_deg: -3.1568011206257465
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 1.8498485750159932
  dy_mm: 3.6035908601836013
  yaw_deg: -3.1567428879751276
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -2.855633872544432
  dy_mm: 2.8728373982525888
  yaw_deg: -3.156803013146072
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -3.614642282028691
  dy_mm: -1.8282021782265723
  yaw_deg: -3.156887195034807
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -1.3978925134960472
  dy_mm: -1.3483970121597657
  yaw_deg: 0.5495988682658925
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: 0.850428749329718
  dy_mm: -1.7461520022054096
  yaw_deg: 0.5495991826402056
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 1.9234862315144672
  dy_mm: 0.26921518959529944
  yaw_deg: 0.5495991618760576
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 0.3383512156120853
  dy_mm: 1.9125363473699855
  yaw_deg: 0.5495990361199377
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -1.7143740817100306
  dy_mm: -0.912797085250683
  yaw_deg: -0.5495989899425132
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 0.33835109053022905
  dy_mm: -1.9125364394751143
  yaw_deg: -0.5495989955588841
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 1.9234864794123576
  dy_mm: -0.26921532029799744
  yaw_deg: -0.5495990109953881
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: 0.8504291315956712
  dy_mm: 1.7461522156647178
  yaw_deg: -0.5495989607224927
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -1.3978924288955368
  dy_mm: 1.3483968017363368
  yaw_deg: -0.5495990263014248
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -14.076262030496766
  dy_mm: -4.038431251689846
  yaw_deg: 5.033085407507821
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: -0.5090278819499138
  dy_mm: -14.635264536181724
  yaw_deg: 5.033085383207367
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 13.761665532885532
  dy_mm: -5.006659752880014
  yaw_deg: 5.033085396339574
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 9.014204888896856
  dy_mm: 11.54097865562662
  yaw_deg: 5.033085390540901
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 9.014204906100586
  dy_mm: -11.540978688378772
  yaw_deg: -5.033085392508157
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 13.761665543764437
  dy_mm: 5.00665974328123
  yaw_deg: -5.033085400462932
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: -0.5090278984555536
  dy_mm: 14.635264517444316
  yaw_deg: -5.033085384048292
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -14.076262070034463
  dy_mm: 4.038431237188069
  yaw_deg: -5.033085412184552
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
