source: 'studies/results/robustness/primitives.yaml chosen again in world
  legs_1_and_2_limp by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 13.374672071231995
  dy_mm: 0.6412266402009159
  yaw_deg: 0.8297545772625927
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 11.686119403510858
  dy_mm: 6.002732286570119
  yaw_deg: 0.22792330984094017
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 2.6505767057962335
  dy_mm: 21.263758863295152
  yaw_deg: 11.703138167375506
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -14.642877166368105
  dy_mm: 15.644766918786928
  yaw_deg: -11.703133550479404
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 180.0
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -12.982586528903319
  dy_mm: -2.0126176380143934
  yaw_deg: -0.22792358385290049
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -9.668165724887462
  dy_mm: -9.031495769057722
  yaw_deg: -0.8459771894735926
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -3.644737282101439
  dy_mm: -6.873663457127984
  yaw_deg: 0.38401391593039536
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 8.633810543188394
  dy_mm: -2.8022921190666032
  yaw_deg: 1.0295611456916904
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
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
  dx_mm: 2.199667800520862
  dy_mm: 6.457417735600391
  yaw_deg: -1.1229495350737402
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 4.705743556067063
  dy_mm: 16.067186886743055
  yaw_deg: 10.203819463589793
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -0.7280171844440482
  dy_mm: 3.5606870029354925
  yaw_deg: -1.8172800228754746
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -3.3151155765691556
  dy_mm: 12.275811491515242
  yaw_deg: 0.5149476374460082
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -5.876766725876206
  dy_mm: 11.96941271019054
  yaw_deg: -3.4285956746672275
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -11.197249721127168
  dy_mm: -7.342666422890925
  yaw_deg: -0.8297521770603541
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 0.7603201240701687
  dy_mm: 2.5165259731091556
  yaw_deg: 0.05770242502984391
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: -3.5578364753410474
  dy_mm: 4.475396391541904
  yaw_deg: 0.6439755497993337
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: -1.939362692187173
  dy_mm: 5.420415062286894
  yaw_deg: 0.08979141538690188
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -1.7781399802402909
  dy_mm: 2.9528271006218842
  yaw_deg: -0.8660898412481425
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: 0.03669508096129854
  dy_mm: 5.858897566648128
  yaw_deg: 2.360494663821693
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 0.401930984425067
  dy_mm: -1.0483758465729638
  yaw_deg: 0.17374583059381252
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: -3.4734605111315062
  dy_mm: 4.718378819776069
  yaw_deg: -2.360494668978494
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: -0.2970828379569457
  dy_mm: 3.4340513851065326
  yaw_deg: 0.8660898898857616
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -1.6170616724272797
  dy_mm: 5.525136370715709
  yaw_deg: -0.08979160864528685
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -5.575143534839439
  dy_mm: 3.9312284551970818
  yaw_deg: 1.1229495456732448
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 0.2910508644383217
  dy_mm: -1.0844029566199533
  yaw_deg: -0.1737458320109413
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -0.9423313913484168
  dy_mm: -1.9288149976781859
  yaw_deg: -0.15894992032377736
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -0.6912399185795557
  dy_mm: 1.2908889789039195
  yaw_deg: -0.3228211577227974
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -0.2701319702449285
  dy_mm: 4.553418031579099
  yaw_deg: -0.6500983179524489
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: -5.442435807307327
  dy_mm: -0.8209731943556127
  yaw_deg: 0.7642967664146529
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: -2.4578561258782976
  dy_mm: 3.842618084876943
  yaw_deg: 0.6500981757899031
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -0.1995406396673493
  dy_mm: 1.4506517359455517
  yaw_deg: 0.3228211414290483
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: 1.8960911554346698
  dy_mm: -1.0065556768183872
  yaw_deg: 0.1589499179795849
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -13.252106110235083
  dy_mm: 10.23183679461371
  yaw_deg: -10.203793682734483
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: 4.885635921952943
  dy_mm: 2.534639548650105
  yaw_deg: -0.7642742004745973
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -8.444275417396895
  dy_mm: 9.687912359882656
  yaw_deg: -1.0677513787789987
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -6.99219835860623
  dy_mm: 0.5194834542388924
  yaw_deg: 0.09033673016648602
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -2.094280570216206
  dy_mm: 1.5890319854658537
  yaw_deg: -0.05770815208290608
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 1.648606606834092
  dy_mm: 4.225078751696299
  yaw_deg: 1.560102772944793
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 0.7603201240701687
  dy_mm: 2.5165259731091556
  yaw_deg: 0.05770242502984391
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 5.3514623609152885
  dy_mm: 4.530181613271965
  yaw_deg: -0.09033666059482437
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 1.1371504501867717
  dy_mm: 12.801106128907929
  yaw_deg: 1.06775136713995
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -1.5039522115223076
  dy_mm: 3.3083863444915877
  yaw_deg: 1.8174008692704895
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -3.8064166084628352
  dy_mm: 2.401263220720533
  yaw_deg: -1.5615642071153635
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: 2.5981009944233917
  dy_mm: 2.4944918201901647
  yaw_deg: -1.8314969124361509
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 4.083417946830904
  dy_mm: 2.529280430883375
  yaw_deg: -1.5050925382986358
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 13.130290053622609
  dy_mm: -1.623827539985394
  yaw_deg: 0.8459771028666623
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 6.935811811770528
  dy_mm: 5.094527756922323
  yaw_deg: 1.4224333568733807
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: -4.7902281749552325
  dy_mm: -0.35394266730807034
  yaw_deg: 1.505092650142632
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: -3.5681324292168664
  dy_mm: 0.4909601247292025
  yaw_deg: 1.831496856867752
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -4.526057182602118
  dy_mm: 11.871755410590755
  yaw_deg: -0.5146130758681309
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -8.605833797601093
  dy_mm: 0.044744331132809935
  yaw_deg: -1.4224048173585904
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -7.672170693047312
  dy_mm: 1.9933080692015217
  yaw_deg: -2.078171640509382
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 8.94702088430092
  dy_mm: 7.175045548742119
  yaw_deg: 0.16587433370817942
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: -0.18842679682953356
  dy_mm: 10.760374840943173
  yaw_deg: 1.0952945441175035
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -1.5741086148780878
  dy_mm: 6.085393994833314
  yaw_deg: -0.5940714700169089
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -6.179446063099635
  dy_mm: 8.837013103754014
  yaw_deg: -1.095012464064018
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -11.455674550421506
  dy_mm: 0.5458015599474262
  yaw_deg: -0.16587518532833415
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 5.0352787712545926
  dy_mm: 6.1222089529854555
  yaw_deg: 2.0781711228038438
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: -2.282432897137828
  dy_mm: 13.13842784845658
  yaw_deg: 3.4269459365396657
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -2.3034031923029765
  dy_mm: 5.8484393811861395
  yaw_deg: 0.5940689176158291
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: -6.0362965822559165
  dy_mm: 0.4988173756594947
  yaw_deg: 1.4393657917770601
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: -3.665048553718125
  dy_mm: 1.0822225439542417
  yaw_deg: 1.4470934751236346
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -4.929412366706108
  dy_mm: 12.315391874698816
  yaw_deg: -0.4415178583361967
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -8.746563827054757
  dy_mm: -2.313237034875112
  yaw_deg: -2.3601969481382463
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -3.2508273175580427
  dy_mm: 12.860797319267991
  yaw_deg: 0.44151784710358677
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: 2.32897256064137
  dy_mm: 3.029799330516192
  yaw_deg: -1.4470935395958473
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 4.590268571426821
  dy_mm: 3.951598677928475
  yaw_deg: -1.4393656131892936
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 8.435806652510337
  dy_mm: 3.269652133210987
  yaw_deg: 2.360197068963532
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 5.3514623609152885
  dy_mm: 4.530181613271965
  yaw_deg: -0.09033666059482437
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 1.1371504501867717
  dy_mm: 12.801106128907929
  yaw_deg: 1.06775136713995
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -1.5039522115223076
  dy_mm: 3.3083863444915877
  yaw_deg: 1.8174008692704895
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -3.8064166084628352
  dy_mm: 2.401263220720533
  yaw_deg: -1.5615642071153635
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -0.7280171844440482
  dy_mm: 3.5606870029354925
  yaw_deg: -1.8172800228754746
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -8.444275417396895
  dy_mm: 9.687912359882656
  yaw_deg: -1.0677513787789987
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -6.99219835860623
  dy_mm: 0.5194834542388924
  yaw_deg: 0.09033673016648602
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -2.094280570216206
  dy_mm: 1.5890319854658537
  yaw_deg: -0.05770815208290608
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 1.648606606834092
  dy_mm: 4.225078751696299
  yaw_deg: 1.560102772944793
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -0.9355291061388084
  dy_mm: 3.20126203125887
  yaw_deg: 0.801407317499252
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 2.1206494768666757
  dy_mm: -0.6112810960506793
  yaw_deg: 0.30762068512242524
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -9.768127908527653
  dy_mm: 6.3913799432695075
  yaw_deg: -7.280241331649222
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: 1.8395743390985435
  dy_mm: -1.9955255076572769
  yaw_deg: -1.2564522055395015
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 4.145819651011545
  dy_mm: 10.912310683523048
  yaw_deg: 7.280247671268736
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -1.3563393546216909
  dy_mm: -1.741023517371472
  yaw_deg: -0.3076207188490461
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -1.1247956657289375
  dy_mm: 3.139765581591222
  yaw_deg: -0.8014073193998291
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 0.24777820481987156
  dy_mm: 5.711915741332525
  yaw_deg: -0.6439755613868948
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: -0.31530604000371376
  dy_mm: -2.695687482480237
  yaw_deg: 1.2564517342027843
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: -2.064370522297651
  dy_mm: 3.293450704100593
  yaw_deg: -1.8676616259380032
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -8.117647312860043
  dy_mm: 15.76137532667515
  yaw_deg: 1.2812250624458328
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -2.535751565562061
  dy_mm: 9.25447709224006
  yaw_deg: 0.12105878624810992
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: 0.9714078877361829
  dy_mm: 8.953663741428185
  yaw_deg: 0.07099660096615235
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 0.3510492437240511
  dy_mm: 6.330144246002798
  yaw_deg: 0.0004097571608451256
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -3.396024319931944
  dy_mm: 3.799955894687323
  yaw_deg: -0.5734407518284572
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -6.219336165270343
  dy_mm: 0.13482632674248218
  yaw_deg: 1.365613822741257
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 0.35109774632837654
  dy_mm: -0.13982901674922044
  yaw_deg: 0.36480079695852113
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 4.952299639818342
  dy_mm: 3.7647107640703776
  yaw_deg: -1.3656138043529236
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 0.5138825510783402
  dy_mm: 5.070360065029429
  yaw_deg: 0.5734409525958042
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -4.004770574202541
  dy_mm: 4.914853290546252
  yaw_deg: -0.0004096601010834533
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -0.2657309119785214
  dy_mm: 3.8778641888256042
  yaw_deg: 1.8676616199750846
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: -0.20185459729524022
  dy_mm: -0.31949410581668614
  yaw_deg: -0.3648008096077937
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -3.56639002912829
  dy_mm: 0.23015571429099418
  yaw_deg: 0.4578023913352924
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -1.794493268152241
  dy_mm: -0.023477479547473284
  yaw_deg: -0.6712837597447212
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: 2.504623936441835
  dy_mm: 2.83917488520873
  yaw_deg: -1.9274618469132823
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 3.1345203883220796
  dy_mm: -2.390148611182147
  yaw_deg: -0.5747398976650064
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: -3.699166169445672
  dy_mm: 0.8301381485589785
  yaw_deg: 1.9281439004149266
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 1.4655753195196608
  dy_mm: 1.0357830610589946
  yaw_deg: 0.6712837424343538
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: 2.7499880318178462
  dy_mm: 2.282471372715415
  yaw_deg: -0.4578023906469433
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -1.1309851630377437
  dy_mm: -3.77609245685876
  yaw_deg: 0.5747392101559503
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -3.380779100506699
  dy_mm: 8.255173774981017
  yaw_deg: -1.9145815671577235
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: 0.8852988964661385
  dy_mm: 4.779721712750126
  yaw_deg: -0.8999996686153445
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 5.560583773441493
  dy_mm: 1.9739349551560497
  yaw_deg: -2.592668467412027
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 10.82117828681557
  dy_mm: 3.0997763448038476
  yaw_deg: -1.4240029304632975
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -5.658856716865773
  dy_mm: -1.6714822684400534
  yaw_deg: 2.5926685171464268
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: -3.5256715376708745
  dy_mm: 3.3465104223540605
  yaw_deg: 0.8999996782708815
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: -2.1171619077723283
  dy_mm: 8.665747948725855
  yaw_deg: 1.9145815965079989
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -2.696989919687096
  dy_mm: 17.52265403725135
  yaw_deg: -1.2812250088833101
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -10.576519924912873
  dy_mm: -3.852757556411349
  yaw_deg: 1.4240029390667253
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -0.027505614051492072
  dy_mm: 6.198833517948009
  yaw_deg: -5.638645244270661
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: 3.947501284142679
  dy_mm: 2.6427154528005485
  yaw_deg: -2.041281950699975
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 8.313299624086323
  dy_mm: 8.356449454102142
  yaw_deg: 2.050845418642232
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -5.337753357825151
  dy_mm: -7.341928721445025
  yaw_deg: -1.029561163828089
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: -4.746944724837661
  dy_mm: -0.18228188427497583
  yaw_deg: 2.0412820246406174
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: -3.6213303572950086
  dy_mm: 5.031128953625273
  yaw_deg: 5.638645100351875
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -3.388189235561132
  dy_mm: 8.977743318984142
  yaw_deg: -0.12097215526342539
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -11.637542944508489
  dy_mm: 1.8736887480538345
  yaw_deg: -2.051037282701642
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: -7.420107981766527
  dy_mm: 14.336501849526616
  yaw_deg: 1.5640709600465565
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 1.8273903361030803
  dy_mm: 5.168844290535411
  yaw_deg: -3.0965379320672017
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: -7.351778617638935
  dy_mm: 11.126541239862364
  yaw_deg: -0.133702220966218
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -3.604314047554226
  dy_mm: -1.929433160882828
  yaw_deg: 0.3506939618945003
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -0.5922988760433234
  dy_mm: 13.322824606527849
  yaw_deg: 0.13370190992995154
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -4.516084078635692
  dy_mm: 3.1065999339566606
  yaw_deg: 3.0965734555850215
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: -2.701303949801358
  dy_mm: 19.423873966410778
  yaw_deg: -1.6358610733456378
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: -6.048717079857771
  dy_mm: 6.672687088548604
  yaw_deg: -0.07099662913572602
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: 4.050041897705312
  dy_mm: 0.5576140362813885
  yaw_deg: -0.35069317720525905
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 1.103281797711835
  dy_mm: 3.1379503167716503
  yaw_deg: 1.4772785742561243
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -4.194424251923986
  dy_mm: 4.445269972677023
  yaw_deg: 0.4847225461243314
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -5.892078819793911
  dy_mm: 10.143455200525375
  yaw_deg: -1.5038159636726807
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -2.188623814084772
  dy_mm: 8.964387406247129
  yaw_deg: -0.3155307775563916
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: 1.57670264255787
  dy_mm: 4.255505354852094
  yaw_deg: -2.1979207695778507
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 4.31844167620298
  dy_mm: 1.8033136775958072
  yaw_deg: -2.2491880795420176
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 6.988892270515345
  dy_mm: -3.4185875510997783
  yaw_deg: -0.3840140057363861
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: -4.553652107002878
  dy_mm: -1.0794080913283366
  yaw_deg: 2.2491880448858064
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: -3.7769030790906095
  dy_mm: 2.516013905359105
  yaw_deg: 2.197920811705411
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: -3.4997306418682763
  dy_mm: 8.540223356245036
  yaw_deg: 0.3146309384929504
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -2.7365571385015146
  dy_mm: 1.8897079606361924
  yaw_deg: -1.477336337334708
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -9.687298506585591
  dy_mm: 9.217926356161437
  yaw_deg: -1.1996292572576772
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 0.41074360387514547
  dy_mm: 8.357167177649073
  yaw_deg: 1.3390311552692937
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: -4.581490805176253
  dy_mm: 7.827625488434716
  yaw_deg: 2.9087667841692673
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -5.24451664816509
  dy_mm: 6.519661086969544
  yaw_deg: -1.3390313711462511
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 2.419037195520554
  dy_mm: 13.151501032107664
  yaw_deg: 1.1996230968318895
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: 0.7805115928574822
  dy_mm: 6.061728641964999
  yaw_deg: -0.48472100107361527
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -0.8944594244748632
  dy_mm: 9.025614638905685
  yaw_deg: -2.908758946236059
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -8.38815021982338
  dy_mm: 3.001396782289975
  yaw_deg: -0.8455604123166147
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 3.429449940398955
  dy_mm: -4.257557395091631
  yaw_deg: 0.8140590387051005
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 8.954028269238758
  dy_mm: 3.964070670771119
  yaw_deg: 6.299526604512776
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 0.21112681488626553
  dy_mm: 6.8631751676994135
  yaw_deg: -0.3447714396422473
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -9.573981317640946
  dy_mm: -2.0560464456452623
  yaw_deg: -6.2995271927760665
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: -0.2719536969807542
  dy_mm: -5.4602169589145575
  yaw_deg: -0.8140591574106549
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 5.021979694906279
  dy_mm: 7.358611712460194
  yaw_deg: 0.8455604222185165
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: -1.195380985523308
  dy_mm: 11.66950262019457
  yaw_deg: 1.503816245593899
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -4.204878058750122
  dy_mm: 5.428327648334721
  yaw_deg: 0.344771394721498
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
