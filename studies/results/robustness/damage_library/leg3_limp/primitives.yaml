source: 'studies/results/robustness/no-lunge/primitives.yaml chosen again in world
  leg3_limp by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 13.270236318658085
  dy_mm: 2.3243954904247888
  yaw_deg: 0.015724169341112957
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 14.814614072938651
  dy_mm: 10.779123205591926
  yaw_deg: 2.248535468598244
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -0.8980842809418935
  dy_mm: 7.404907844365179
  yaw_deg: 1.3002324904058198
  fitness: 1.364054972564562
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -15.266347227452183
  dy_mm: 8.972047983536537
  yaw_deg: 0.379230964274031
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -22.629340883771548
  dy_mm: 3.693727006542821
  yaw_deg: 0.6118630414782142
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -17.32397796263507
  dy_mm: -12.948850144381552
  yaw_deg: 5.545525321209093
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -3.4781327384066927
  dy_mm: -22.662726118899627
  yaw_deg: -0.6123549887641592
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 14.905681056873767
  dy_mm: -13.00783928142954
  yaw_deg: -3.013923457367844
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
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
  dx_mm: 0.9461777602091084
  dy_mm: 1.7164351952192622
  yaw_deg: 1.384123529799305
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 13.54795431415924
  dy_mm: 9.247689789147508
  yaw_deg: 2.469537245657806
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -5.783168989329476
  dy_mm: 8.250693496930978
  yaw_deg: 1.3913545664985676
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -15.79585527866383
  dy_mm: 0.21328759688800394
  yaw_deg: -0.049128689320029395
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -5.426586207094841
  dy_mm: -18.989866557839825
  yaw_deg: 0.565095462962625
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.5699186662756448
  dy_mm: -9.35025844519669
  yaw_deg: 1.3691713554635843
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 13.334867417302487
  dy_mm: -13.466294275982051
  yaw_deg: -3.829527976973503
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: -1.607068988951955
  dy_mm: 2.9040534676540064
  yaw_deg: -2.05794188270083
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -7.995743619176903
  dy_mm: 2.9001048999293273
  yaw_deg: -0.4148555434485439
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -11.99471522767005
  dy_mm: -10.480722744856175
  yaw_deg: -0.38420647434019317
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: -1.2144144586242196
  dy_mm: -2.837832584538255
  yaw_deg: -1.4358186184480255
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 2.265307326510957
  dy_mm: -2.4258152699289495
  yaw_deg: 2.057941872945046
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 1.9248119248706763
  dy_mm: 0.36946078473092403
  yaw_deg: -1.3841235153985336
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -3.0742144633731185
  dy_mm: -0.27803838062858
  yaw_deg: 1.4358185635398208
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -13.67433035965649
  dy_mm: -8.168930540211662
  yaw_deg: 0.38420647261897267
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 0.287343045052376
  dy_mm: -8.500585695150857
  yaw_deg: 0.4148555276332123
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -7.765801424076747
  dy_mm: 18.199530267813046
  yaw_deg: 3.013646328131368
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -8.614016686651635
  dy_mm: 0.17303841473819342
  yaw_deg: -1.3508002688040026
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: -5.429659715580431
  dy_mm: 1.710685695039201
  yaw_deg: -1.2728990902367299
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 12.981278179021253
  dy_mm: 10.026459418485693
  yaw_deg: -2.4693984615098543
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -0.050956038318629104
  dy_mm: -5.6923904137035315
  yaw_deg: 1.2728775240099302
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -2.4973083625307186
  dy_mm: -8.245888521984243
  yaw_deg: 1.3508002635124976
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -17.666833924758762
  dy_mm: -12.474888626876517
  yaw_deg: -5.545193295747002
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -9.37743250846718
  dy_mm: 1.3957360241442054
  yaw_deg: -1.3693403382550196
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -5.404546049958489
  dy_mm: -9.971675014174908
  yaw_deg: -0.1795699013084984
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 2.1892316840332624
  dy_mm: -12.023916284806997
  yaw_deg: -0.42650156446604953
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 16.772283973707797
  dy_mm: 5.813651396902227
  yaw_deg: 0.013745126198989559
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.5699186662756448
  dy_mm: -9.35025844519669
  yaw_deg: 1.3691713554635843
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 6.765486478234947
  dy_mm: -3.1422379966439156
  yaw_deg: -1.3004220559438502
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 10.712030609455386
  dy_mm: 14.154872280422921
  yaw_deg: -0.01374523314203034
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -10.75891429647383
  dy_mm: 5.7976776780255355
  yaw_deg: 0.42650151143402826
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -11.151500317228576
  dy_mm: -2.0583248924307314
  yaw_deg: 0.1802109296622832
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -18.85137448160053
  dy_mm: -0.19605180693537497
  yaw_deg: -0.49029778495668636
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 3.8153657558379144
  dy_mm: -17.29167444372531
  yaw_deg: -0.37923059305513424
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: -1.322618905737102
  dy_mm: -1.1779289423446706
  yaw_deg: -1.2742434711178687
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 6.408312110257203
  dy_mm: 9.006638336409782
  yaw_deg: -0.41456369592173853
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -6.011799776245384
  dy_mm: -17.868166349984552
  yaw_deg: 0.4903065438194329
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 6.059774882734544
  dy_mm: -8.049721171170447
  yaw_deg: -1.391353966467899
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 10.546102393447253
  dy_mm: 3.3114630571665202
  yaw_deg: 0.4145639389552337
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -1.528985880807306
  dy_mm: -0.8938826809387719
  yaw_deg: 1.274243681775945
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: -0.6375793615230937
  dy_mm: -11.345383236119066
  yaw_deg: -1.255790021953226
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 7.818722943375169
  dy_mm: 3.606634780404584
  yaw_deg: -0.13988205961557232
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -10.094586416844525
  dy_mm: 7.945539482892347
  yaw_deg: -0.5058638269309048
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -4.678321531317802
  dy_mm: -15.08867769459647
  yaw_deg: 0.049121503173950906
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 4.4291301289667695
  dy_mm: -12.059932955558592
  yaw_deg: 0.5093579972400674
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 5.846018449889124
  dy_mm: 6.322341720113636
  yaw_deg: 0.1399893880909599
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -10.987617268800662
  dy_mm: 2.899645193097631
  yaw_deg: 1.25583496785379
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 6.209823826859891
  dy_mm: -7.8276905845077
  yaw_deg: -1.9591410733224528
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 1.3383262234489037
  dy_mm: -0.3218014309738386
  yaw_deg: 1.1350317963588523
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -17.687795376364306
  dy_mm: 9.290075604061284
  yaw_deg: 0.01600597667995755
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -5.525710759958981
  dy_mm: 8.32472528541792
  yaw_deg: 1.9591302359861134
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -19.737343639451762
  dy_mm: 0.7072012890575028
  yaw_deg: -0.5650954478255867
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 3.36954886272897
  dy_mm: -19.692891406151297
  yaw_deg: -0.01601160072784251
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 0.10751233931602355
  dy_mm: 1.3722649343476978
  yaw_deg: -1.1350316465156227
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 6.31135469386496
  dy_mm: 11.902461843872903
  yaw_deg: -0.015724215222807727
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 6.765486478234947
  dy_mm: -3.1422379966439156
  yaw_deg: -1.3004220559438502
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 10.712030609455386
  dy_mm: 14.154872280422921
  yaw_deg: -0.01374523314203034
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -10.75891429647383
  dy_mm: 5.7976776780255355
  yaw_deg: 0.42650151143402826
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -11.151500317228576
  dy_mm: -2.0583248924307314
  yaw_deg: 0.1802109296622832
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -9.37743250846718
  dy_mm: 1.3957360241442054
  yaw_deg: -1.3693403382550196
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -5.404546049958489
  dy_mm: -9.971675014174908
  yaw_deg: -0.1795699013084984
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 2.1892316840332624
  dy_mm: -12.023916284806997
  yaw_deg: -0.42650156446604953
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 16.772283973707797
  dy_mm: 5.813651396902227
  yaw_deg: 0.013745126198989559
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 14.829545529195084
  dy_mm: 10.758624513426257
  yaw_deg: -2.2485338628174634
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 0.3519059816267305
  dy_mm: -9.199695737426456
  yaw_deg: 1.2380231422318684
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -3.5918705223399288
  dy_mm: -9.505488195880385
  yaw_deg: 1.4897899420896268
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -13.831835409229742
  dy_mm: -9.132354462612911
  yaw_deg: -4.410514569226667
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -8.686473068433259
  dy_mm: 16.843594826324882
  yaw_deg: 3.8295421744266314
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -12.959657743058637
  dy_mm: -10.332805689330087
  yaw_deg: 4.410515053261296
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -10.150205440464951
  dy_mm: -0.47871427049058174
  yaw_deg: -1.489789942613952
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: -8.640688236794492
  dy_mm: 3.177578803108188
  yaw_deg: -1.2380247204530253
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
