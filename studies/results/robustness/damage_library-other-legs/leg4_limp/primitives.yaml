source: 'studies/results/robustness/no-lunge/primitives.yaml chosen again in world
  leg4_limp by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 19.770369158309073
  dy_mm: -2.8809099149618347
  yaw_deg: -0.01603733404855271
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 16.972523936550242
  dy_mm: 10.152662752947332
  yaw_deg: -3.0144586824481543
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -0.3461905203435053
  dy_mm: 17.747905883048407
  yaw_deg: 0.013745065314207185
  fitness: 1.364054972564562
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -10.151882931081811
  dy_mm: 14.56184403783249
  yaw_deg: -0.013744946059676492
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -19.707130430201055
  dy_mm: -1.762020602427933
  yaw_deg: 3.0137564115859554
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -14.30119717774913
  dy_mm: -13.951195535772762
  yaw_deg: 0.01599029975336423
  fitness: 1.1677202918528817
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 4.411112349668883
  dy_mm: -15.976909422333534
  yaw_deg: -4.410514657096392
  fitness: 0.9678487958599022
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 315.0
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 16.383528942374863
  dy_mm: -11.029181693198023
  yaw_deg: 0.5650954624497326
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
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
  dx_mm: 2.323664899537258
  dy_mm: -2.0319155542719134
  yaw_deg: -1.4358185646938493
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: -3.304687413682283
  dy_mm: -4.635187017300751
  yaw_deg: -1.2728779627702687
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -6.585544284696516
  dy_mm: 8.877870536706814
  yaw_deg: -0.4145636577518722
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -10.655902491988844
  dy_mm: -7.119343359126296
  yaw_deg: -0.4937668457000836
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.488319643742622
  dy_mm: -11.243332502713926
  yaw_deg: 0.17976614427439017
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: -1.3400419466290718
  dy_mm: 1.4302761532011872
  yaw_deg: 1.3841235157471277
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -3.258530584533715
  dy_mm: -0.6310115044668508
  yaw_deg: -2.0579418983589206
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -5.228984386968588
  dy_mm: -6.70822236165038
  yaw_deg: -0.4148555370359587
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 6.261188726692215
  dy_mm: -14.646373391062545
  yaw_deg: -0.38420648268607605
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 8.17333129557523
  dy_mm: -2.353546030195061
  yaw_deg: 0.4148555270148683
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 3.0071059081401175
  dy_mm: 1.404817185510615
  yaw_deg: 2.0579418954155018
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: 0.24342140490742697
  dy_mm: 1.944774601648661
  yaw_deg: -1.3841235210897387
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -0.6855542981064221
  dy_mm: -3.0096699300907046
  yaw_deg: 1.4358185860772426
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 3.543514195001957
  dy_mm: -15.529399424065588
  yaw_deg: 0.38420648210103603
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -4.608417042602122
  dy_mm: 15.742118216368569
  yaw_deg: 2.4694221405652
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: 6.960726537815229
  dy_mm: -20.475801582935127
  yaw_deg: 5.545109599651292
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: -2.826446805610839
  dy_mm: -8.138944931244948
  yaw_deg: -1.350800255065586
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 6.406133481730626
  dy_mm: -20.65821263901974
  yaw_deg: -5.54548598618563
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -5.524210529874248
  dy_mm: 15.444203055194373
  yaw_deg: -2.469417962726827
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: 5.398379104033166
  dy_mm: -1.8075589764501765
  yaw_deg: 1.2729237824888886
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: 7.070595314529488
  dy_mm: -4.923200980935583
  yaw_deg: 1.3508002585470757
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -7.319222964835134
  dy_mm: 1.4344232141362725
  yaw_deg: 1.3001934950703569
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -4.225682952756396
  dy_mm: -8.487990783225932
  yaw_deg: -1.3694160680459413
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 7.811988620429838
  dy_mm: -8.220394065905795
  yaw_deg: -0.18009213411345318
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 12.111934014434308
  dy_mm: -1.633511346003223
  yaw_deg: -0.4265014845296001
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.488319643742622
  dy_mm: -11.243332502713926
  yaw_deg: 0.17976614427439017
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 8.40761333832647
  dy_mm: -4.383152326750826
  yaw_deg: 1.36942916744106
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 5.077835113136512
  dy_mm: 5.4630272982610295
  yaw_deg: -1.3001464353650922
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -8.838606399523062
  dy_mm: -8.440754519586951
  yaw_deg: 0.4265015505655855
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -9.633969021013005
  dy_mm: -2.9505151001110326
  yaw_deg: 1.3913540971337808
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -5.63895272116701
  dy_mm: -17.98929270165853
  yaw_deg: -0.49029590407861223
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 17.624369182597132
  dy_mm: -1.7147940423836414
  yaw_deg: -0.3792299314376835
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 0.7115647013286674
  dy_mm: -1.621882702877561
  yaw_deg: -1.2742436493559768
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -13.250487156472484
  dy_mm: -11.746643474052767
  yaw_deg: 0.37923097651303084
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 15.135842836594435
  dy_mm: -11.23918481429153
  yaw_deg: 0.4903069354552865
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 9.528313246680824
  dy_mm: 3.275688141862066
  yaw_deg: -1.3913540428891094
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 0.10953436673511541
  dy_mm: 11.053233140814836
  yaw_deg: 0.41456332772029625
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: 0.37765149253342845
  dy_mm: -1.7303794272471897
  yaw_deg: 1.2742435433143933
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -5.08416161859624
  dy_mm: -14.956847184801077
  yaw_deg: -0.049090759259451805
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 20.479010781774818
  dy_mm: -10.310008528587566
  yaw_deg: -0.6126216169226995
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 10.593436217849831
  dy_mm: -4.114147703483685
  yaw_deg: -1.2556995924369785
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -1.0137519246444247
  dy_mm: 8.551587399948627
  yaw_deg: -0.1398084136132836
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -6.15250569427212
  dy_mm: -9.554227323608442
  yaw_deg: 1.2558519675815702
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -10.505066394488413
  dy_mm: -20.381047209729683
  yaw_deg: 0.6112409351218127
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 12.904607299005335
  dy_mm: -9.111944505413419
  yaw_deg: 0.0490876802000358
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 12.843841043808254
  dy_mm: 0.48101575877373426
  yaw_deg: 0.5124315081702251
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -4.206309684831105
  dy_mm: 7.513809717271785
  yaw_deg: 0.13977913826029767
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 9.363533738297786
  dy_mm: 3.486978974878641
  yaw_deg: -1.9591364742314008
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 1.8900966566031054
  dy_mm: 13.339026748458782
  yaw_deg: 0.015724295711990615
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: 0.7196175751790854
  dy_mm: 1.173380419998946
  yaw_deg: 1.1350316951815378
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -9.369601520682568
  dy_mm: 9.680528039165265
  yaw_deg: -0.01572347058798654
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -9.624818438935556
  dy_mm: -2.6827988627528025
  yaw_deg: 1.9591290959620333
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -6.77176305231438
  dy_mm: -18.552792094896244
  yaw_deg: -0.5650954732612019
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: -1.2718787104599203
  dy_mm: 0.5263050202288104
  yaw_deg: -1.1350317693391367
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 8.40761333832647
  dy_mm: -4.383152326750826
  yaw_deg: 1.36942916744106
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 5.077835113136512
  dy_mm: 5.4630272982610295
  yaw_deg: -1.3001464353650922
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -8.838606399523062
  dy_mm: -8.440754519586951
  yaw_deg: 0.4265015505655855
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -7.319222964835134
  dy_mm: 1.4344232141362725
  yaw_deg: 1.3001934950703569
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -4.225682952756396
  dy_mm: -8.487990783225932
  yaw_deg: -1.3694160680459413
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 7.811988620429838
  dy_mm: -8.220394065905795
  yaw_deg: -0.18009213411345318
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 12.111934014434308
  dy_mm: -1.633511346003223
  yaw_deg: -0.4265014845296001
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 16.927899733000956
  dy_mm: 8.520946627928332
  yaw_deg: -3.829538628819851
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -5.649467791774511
  dy_mm: 17.42829729749228
  yaw_deg: -2.2485369345409607
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: 8.858195655167332
  dy_mm: -2.508151914783646
  yaw_deg: 1.2380245693408105
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: 7.930307479122984
  dy_mm: -6.353429120581204
  yaw_deg: 1.4897899361072375
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: -5.692114423900142
  dy_mm: -7.235863525764669
  yaw_deg: -1.2380213963888318
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -5.673584977110627
  dy_mm: 17.420469484312186
  yaw_deg: 2.248535282302918
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -18.703441895870874
  dy_mm: -3.056406061252427
  yaw_deg: 3.829533735218674
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 5.822326155254267
  dy_mm: -15.518377280450181
  yaw_deg: 4.410514308140345
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: -2.6813015386189933
  dy_mm: -9.801349942621936
  yaw_deg: -1.4897899350423742
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
