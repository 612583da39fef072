source: 'studies/results/robustness/primitives.yaml chosen again in world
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
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -27.020283592973513
  dy_mm: -4.182352218142993
  yaw_deg: 4.814422861589028
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -13.051369975928196
  dy_mm: -15.683708030590756
  yaw_deg: 0.37277784628402344
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: -0.8880787741961889
  dy_mm: -22.345398345386208
  yaw_deg: -8.125603230156985
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: 13.85276245073443
  dy_mm: -17.555803762462116
  yaw_deg: 8.12560254033285
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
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
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -14.30119717774913
  dy_mm: -13.951195535772762
  yaw_deg: 0.01599029975336423
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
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
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 4.411112349668883
  dy_mm: -15.976909422333534
  yaw_deg: -4.410514657096392
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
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
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -19.707130430201055
  dy_mm: -1.762020602427933
  yaw_deg: 3.0137564115859554
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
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
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 16.383528942374863
  dy_mm: -11.029181693198023
  yaw_deg: 0.5650954624497326
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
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
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 4.84781649260249
  dy_mm: -1.0640398139468064
  yaw_deg: 1.0616096748680313
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 3.391365572091982
  dy_mm: -4.234820152564572
  yaw_deg: -0.8594923525752387
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -4.39069042280267
  dy_mm: 11.687322670218467
  yaw_deg: -2.2405887675547387
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -7.640474920001964
  dy_mm: 10.48834118419133
  yaw_deg: -0.573812803489226
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -4.774420556550448
  dy_mm: -2.9715741510598743
  yaw_deg: -0.7773005609045678
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 4.020694845014136
  dy_mm: 1.193203130553349
  yaw_deg: 1.1535741674736053
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -1.4814989215988321
  dy_mm: -0.40344250353961025
  yaw_deg: -1.3577215349568554
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -2.9395155582940458
  dy_mm: -4.669283153032711
  yaw_deg: -0.3365056809621564
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 5.325920494326775
  dy_mm: -17.050615150436666
  yaw_deg: 1.6392827769126161
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 5.122653814037353
  dy_mm: -2.049725592981872
  yaw_deg: 0.33650570183975215
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 1.435695345199971
  dy_mm: 0.5444115889522607
  yaw_deg: 1.3577215334465436
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -3.954153888190438
  dy_mm: -1.3979870248791297
  yaw_deg: -1.1535740568120625
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -3.29653893368214
  dy_mm: -3.710301138293588
  yaw_deg: -1.0616096511332627
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 5.713339913951765
  dy_mm: -16.924734973259376
  yaw_deg: -1.639282785024174
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -6.114609727915276
  dy_mm: 8.553404365858205
  yaw_deg: 5.588114967783021
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 4.025937981998267
  dy_mm: -4.062528168931893
  yaw_deg: -0.8450317874422804
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 24.3236418680386
  dy_mm: 12.50167991893122
  yaw_deg: -4.813463236540256
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: -0.10171968799016018
  dy_mm: 10.533740434689296
  yaw_deg: -5.582987690028059
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: 1.066335430033819
  dy_mm: -5.5730730309006855
  yaw_deg: 1.0122537883472922
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -0.8691580775816815
  dy_mm: -5.653041158685387
  yaw_deg: 0.8450317868378274
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -7.639420282433484
  dy_mm: 2.0806552082871033
  yaw_deg: -1.1788370573820017
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -12.004913726158854
  dy_mm: -14.777836825923774
  yaw_deg: -2.1923652180282716
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 17.552807040319628
  dy_mm: -10.825094384802032
  yaw_deg: -0.1677373667183894
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 6.1574538205479
  dy_mm: -3.2630727292084694
  yaw_deg: -0.699900154411905
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -7.837688411427891
  dy_mm: -19.074966391486917
  yaw_deg: 0.16773735860753547
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 18.39837372764628
  dy_mm: -4.899210021534108
  yaw_deg: 2.1923652275813152
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 4.957441521189747
  dy_mm: 6.173625933657087
  yaw_deg: 1.1788369516817623
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -3.3174894820112604
  dy_mm: 12.036023853000598
  yaw_deg: 2.240589209972338
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -3.0634987031907257
  dy_mm: -6.259141871876092
  yaw_deg: 0.6999001599611778
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -14.81007712302263
  dy_mm: -2.3669171848880897
  yaw_deg: 1.9389288209001994
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -5.050577356430811
  dy_mm: -14.89113867078597
  yaw_deg: -0.8769973703831544
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 19.776931822186437
  dy_mm: -5.018865806482107
  yaw_deg: -0.37254426240647626
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 1.6858509908647363
  dy_mm: 4.441950550765695
  yaw_deg: -2.6874779732691376
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 12.83863495288039
  dy_mm: -9.079694101512942
  yaw_deg: 0.8770655706926361
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 13.376606265713894
  dy_mm: 6.806499267874578
  yaw_deg: -1.9395578492029117
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: 0.01638168385628952
  dy_mm: 12.976204425861749
  yaw_deg: 0.5738127876946635
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -3.974796014986879
  dy_mm: 2.6026995166552744
  yaw_deg: 2.687478518458086
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 4.623852370748341
  dy_mm: -0.7812827356019085
  yaw_deg: 0.5898899710528556
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: -3.5235433604877997
  dy_mm: -3.938878557815184
  yaw_deg: 0.17711080101327284
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 7.537208662401197
  dy_mm: 3.911249210959105
  yaw_deg: -2.202213005779061
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -4.772206376386024
  dy_mm: 8.177748213351654
  yaw_deg: 0.3537304411234825
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -8.396709883310372
  dy_mm: -1.2659929641649197
  yaw_deg: 2.2022176197170324
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: 5.165822243786699
  dy_mm: -1.1155287354558479
  yaw_deg: -0.17711019200694014
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: -3.2815631799744542
  dy_mm: -3.349895622526474
  yaw_deg: -0.5898913074407066
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 5.609234809861346
  dy_mm: 0.40227948996079826
  yaw_deg: 0.7773005230510395
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: -0.945977699008257
  dy_mm: 9.420841094278224
  yaw_deg: -0.3537135266260444
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 0.6493475468932335
  dy_mm: 0.021119126997382942
  yaw_deg: -2.2525136396091643
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -0.6172818869117047
  dy_mm: 4.6921809968553125
  yaw_deg: 1.2104661516036956
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -13.237472096645071
  dy_mm: 5.922047788215483
  yaw_deg: 4.197839806886716
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -7.777949526051231
  dy_mm: 10.18595489694594
  yaw_deg: 0.10610997880208899
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -8.069164269023542
  dy_mm: -5.99478674071796
  yaw_deg: 1.3182525482058787
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 1.910769049144955
  dy_mm: -4.80987284857145
  yaw_deg: 0.9370868006783711
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 16.633517203214712
  dy_mm: -6.0714289547890115
  yaw_deg: -0.4691251198261557
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 1.2813091383125061
  dy_mm: -5.014313675262021
  yaw_deg: -0.9373458449699614
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 10.051822658135821
  dy_mm: -0.10654907022713678
  yaw_deg: -1.318327977453237
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 0.30533840783227295
  dy_mm: 12.812374021987969
  yaw_deg: -0.10611014212565513
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -0.537746664580679
  dy_mm: -0.36459148960307686
  yaw_deg: 2.252513629531343
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -9.889437108064264
  dy_mm: -14.692561781568632
  yaw_deg: 0.4699067550148537
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -1.5654132822949203
  dy_mm: -5.502537138662681
  yaw_deg: 0.4070808590345827
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -10.009062984103199
  dy_mm: -22.606434749930933
  yaw_deg: 1.1784604322335965
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 13.612537323025219
  dy_mm: -10.561123575842036
  yaw_deg: 0.78799820320439
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 18.758009007425088
  dy_mm: 3.9214955244325376
  yaw_deg: -0.7346615967298729
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -4.801854231905953
  dy_mm: -16.535332718846274
  yaw_deg: -0.7859596475641559
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 21.38524713844944
  dy_mm: -12.405788147852203
  yaw_deg: -1.1784715465918592
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 4.500758647751968
  dy_mm: -3.5315221678746958
  yaw_deg: -0.40707892974880383
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -2.258506276885758
  dy_mm: 4.158253125959846
  yaw_deg: -1.2104861145705788
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -17.480568077136013
  dy_mm: -7.853137647525035
  yaw_deg: 0.7346558214041112
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -11.89898094000552
  dy_mm: -16.28653959397695
  yaw_deg: 0.36614322716285475
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 8.405617171363573
  dy_mm: -9.94890691484071
  yaw_deg: 3.048129644175128
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 11.220252232015092
  dy_mm: -3.100498264175001
  yaw_deg: -0.014986217270328672
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 0.09342202314320619
  dy_mm: 15.838655052139986
  yaw_deg: -0.01144500112570826
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -7.2549477489747565
  dy_mm: -9.103454678500787
  yaw_deg: 0.014986239947880967
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: -0.9524682490182492
  dy_mm: -12.98953418946842
  yaw_deg: -3.048133167996691
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 19.199465838052923
  dy_mm: -6.182042041888714
  yaw_deg: -0.36614326012510756
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 7.22585993566934
  dy_mm: 12.621223860092552
  yaw_deg: -4.198997623628879
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -9.385195263768054
  dy_mm: 12.758779843561776
  yaw_deg: 0.011463158314540867
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
