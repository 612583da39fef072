source: 'studies/results/robustness/primitives.yaml chosen again in world
  leg3_base_locked by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 20.34802515916983
  dy_mm: -2.9588651391942973
  yaw_deg: 2.435939253980949
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 17.276850389345903
  dy_mm: 21.780418311531548
  yaw_deg: -1.2633747692659898
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 0.7903639471532418
  dy_mm: 24.264001296962444
  yaw_deg: -2.753892067807082
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -14.619858277781791
  dy_mm: 11.028939906259538
  yaw_deg: -3.2255899700000303
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -20.04594873854787
  dy_mm: 3.466942122958459
  yaw_deg: 0.763203118742932
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -18.172845181722302
  dy_mm: -13.776705033025019
  yaw_deg: -2.9927515579412747
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -2.8966524240549294
  dy_mm: -20.135980253956298
  yaw_deg: -0.7634612187539567
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 17.571544808720468
  dy_mm: -20.565709319920963
  yaw_deg: -5.43085913410887
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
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
  dx_mm: 8.654181348989738
  dy_mm: -0.4307341215211148
  yaw_deg: 0.9096538807843448
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 17.57952898274098
  dy_mm: 15.220111363568313
  yaw_deg: 3.7270283567539098
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 5.6838368246288375
  dy_mm: 9.55834959442312
  yaw_deg: 1.415830360576512
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -5.563554150826639
  dy_mm: 10.253918356041297
  yaw_deg: 0.5245744636426197
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -17.603078445014862
  dy_mm: 1.4844749376950264
  yaw_deg: 0.06551461027159627
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -7.108523610898203
  dy_mm: -10.204835836444346
  yaw_deg: -1.1334303673087065
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.6576458882098546
  dy_mm: -11.75155504889704
  yaw_deg: -0.6289568061711652
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 17.70191093850825
  dy_mm: -18.264628950818377
  yaw_deg: -3.702688633063333
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 1.8108788110084526
  dy_mm: 7.4473683696131525
  yaw_deg: -1.152023005178846
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -15.278239839812283
  dy_mm: -12.470207908152457
  yaw_deg: -0.4573834024418993
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 4.969949727056357
  dy_mm: -2.8484629418431773
  yaw_deg: 0.2823980062366014
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 7.6424605912016
  dy_mm: -0.5791152398685764
  yaw_deg: 1.152023006631436
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 2.2646366429018956
  dy_mm: 8.363719718390845
  yaw_deg: -0.9096538834266951
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -1.1732512712715126
  dy_mm: 5.6069249408065955
  yaw_deg: -0.28239883929370346
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -16.58110823606712
  dy_mm: -10.67696331664269
  yaw_deg: 0.4573834087286454
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 5.971360450166008
  dy_mm: -17.312441234652027
  yaw_deg: 3.225589956591989
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -10.46688375854552
  dy_mm: 20.392794832261135
  yaw_deg: 4.583285874380612
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -21.03234595764808
  dy_mm: -6.733926490892998
  yaw_deg: 5.93917335312264
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: 3.592159261821149
  dy_mm: 3.296799093049888
  yaw_deg: 0.2691985694892359
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: -14.207323200846416
  dy_mm: 4.382510196949081
  yaw_deg: -2.436348688423524
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 16.160255448252393
  dy_mm: -16.256318216531223
  yaw_deg: -4.5832858620671795
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 19.907768183541492
  dy_mm: 12.015981916867968
  yaw_deg: -3.7271145754466954
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -0.22226038234294926
  dy_mm: -14.866274227566462
  yaw_deg: 2.436336442432486
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: 4.24548044224769
  dy_mm: 2.3975795073458492
  yaw_deg: -0.26919856356548155
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -12.903716749861172
  dy_mm: -17.922207612827386
  yaw_deg: -5.938820317064222
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -11.688262074701147
  dy_mm: 2.0548406342187784
  yaw_deg: 0.628906710741612
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -8.663962296831532
  dy_mm: -8.617662369363355
  yaw_deg: 1.9958165914182153
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 7.3231599344223675
  dy_mm: -6.0793621508337425
  yaw_deg: -0.8665262663090847
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.6576458882098546
  dy_mm: -11.75155504889704
  yaw_deg: -0.6289568061711652
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 10.847516877813316
  dy_mm: 2.455180916547741
  yaw_deg: -1.4168150225010208
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 3.4738765127638445
  dy_mm: 20.26651407086588
  yaw_deg: -2.4359530536473173
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -3.5196323471411617
  dy_mm: 8.843554370717117
  yaw_deg: 0.8663560375708619
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -10.873189978361419
  dy_mm: -5.576885601349023
  yaw_deg: -1.9958061208777793
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -10.01308663594691
  dy_mm: -3.8577099839129456
  yaw_deg: 1.4289792716114444
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 0.42565050886274214
  dy_mm: -6.143981818914769
  yaw_deg: 0.27236101011294833
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 4.6746613370598595
  dy_mm: 0.19833301294247746
  yaw_deg: -0.7254077382160506
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -6.763114182267705
  dy_mm: -8.330913370789396
  yaw_deg: -1.4289792655850162
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 8.032742655281119
  dy_mm: -8.459909409717177
  yaw_deg: -0.5245631760963059
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 26.054020526013282
  dy_mm: 9.699593980593278
  yaw_deg: 1.263669188941678
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 1.6331756793486822
  dy_mm: 4.384578899396368
  yaw_deg: 0.7254077393511189
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -5.71174637980523
  dy_mm: 2.30348203153869
  yaw_deg: -0.27237287724638737
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 9.387325617994584
  dy_mm: -6.122285893732808
  yaw_deg: -1.773603798799788
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 20.311403055322558
  dy_mm: 8.328370217143863
  yaw_deg: -0.2834812554757531
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -7.558947601233113
  dy_mm: 8.582020907771598
  yaw_deg: 0.05727708847793271
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -4.027398581190798
  dy_mm: -17.200622955551303
  yaw_deg: -0.06563010496570426
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 5.826185298089666
  dy_mm: -9.841028027126903
  yaw_deg: -0.057272888524599164
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 14.197319308342081
  dy_mm: 16.74368334486372
  yaw_deg: 0.2834816547613151
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -2.0733063755652257
  dy_mm: 11.94390037518447
  yaw_deg: 2.309670607857808
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 6.5689271789831105
  dy_mm: -9.059487547154138
  yaw_deg: -1.088317529060423
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 24.587460201385234
  dy_mm: 7.632304407423247
  yaw_deg: 0.6621144554750764
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 4.343547261583623
  dy_mm: 5.72006760877275
  yaw_deg: 0.4757279991511405
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -6.178188627941237
  dy_mm: 1.8215485665439393
  yaw_deg: 0.3598643704294874
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -6.591062305020133
  dy_mm: 9.047622072123264
  yaw_deg: 1.0868194243983083
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -11.90203021080065
  dy_mm: -3.6071399726122726
  yaw_deg: 1.1334303959959942
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -0.17676968160479997
  dy_mm: -6.438696168607425
  yaw_deg: -0.3598643938432537
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 6.782337434410623
  dy_mm: 2.3633609232590516
  yaw_deg: -0.47572801058962033
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 14.853155423717975
  dy_mm: 21.0282148733682
  yaw_deg: -0.6624492774828487
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 10.847516877813316
  dy_mm: 2.455180916547741
  yaw_deg: -1.4168150225010208
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 3.4738765127638445
  dy_mm: 20.26651407086588
  yaw_deg: -2.4359530536473173
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -3.5196323471411617
  dy_mm: 8.843554370717117
  yaw_deg: 0.8663560375708619
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -10.873189978361419
  dy_mm: -5.576885601349023
  yaw_deg: -1.9958061208777793
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 5.6838368246288375
  dy_mm: 9.55834959442312
  yaw_deg: 1.415830360576512
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -11.688262074701147
  dy_mm: 2.0548406342187784
  yaw_deg: 0.628906710741612
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -8.663962296831532
  dy_mm: -8.617662369363355
  yaw_deg: 1.9958165914182153
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 7.3231599344223675
  dy_mm: -6.0793621508337425
  yaw_deg: -0.8665262663090847
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 18.958656614032357
  dy_mm: 10.436851936760558
  yaw_deg: -3.2455841738095357
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -0.1102110398254349
  dy_mm: -12.942441941967402
  yaw_deg: 1.9423618290242133
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: 3.669643713020541
  dy_mm: 4.868096133055018
  yaw_deg: -1.5973236716016324
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -9.181205999534354
  dy_mm: -14.633258875990311
  yaw_deg: -4.978737314382862
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 15.784583040222206
  dy_mm: 14.805590763768965
  yaw_deg: 3.245584180936765
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -11.90050338916808
  dy_mm: 22.479598973000556
  yaw_deg: 3.702688678146679
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -16.75420474170146
  dy_mm: -4.209920056575232
  yaw_deg: 4.978737234976185
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 5.763816775501812
  dy_mm: 1.9857141978954755
  yaw_deg: 1.5973236684720051
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: -12.343050750591306
  dy_mm: 3.8946173665585833
  yaw_deg: -1.9423618654221686
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 4.265603918396284
  dy_mm: 0.5095084515015668
  yaw_deg: 0.4037042766807696
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 17.274824951509913
  dy_mm: 16.834144621116636
  yaw_deg: 5.333703113449511
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: 5.13274353240794
  dy_mm: 11.215043223838357
  yaw_deg: -0.2732735744800813
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -3.5727386373900707
  dy_mm: 13.69642640848912
  yaw_deg: -0.41107351845825724
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -14.636378127916824
  dy_mm: -2.1654068255204217
  yaw_deg: 0.7475959892845991
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: -1.0037478080072817
  dy_mm: 8.43903069167921
  yaw_deg: -0.45061303669494956
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: 4.721620964029495
  dy_mm: 1.7606336098537758
  yaw_deg: 0.22326476274720933
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -12.426830343082226
  dy_mm: -8.077250232862557
  yaw_deg: 1.292419190921299
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 5.596534046724865
  dy_mm: -16.296048030591848
  yaw_deg: 1.1585682439145413
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 7.7158199912742695
  dy_mm: -3.5624248143292685
  yaw_deg: 0.450613041576776
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 1.802715422803911
  dy_mm: 3.8993837090547725
  yaw_deg: -0.40370427286994004
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -13.769038595523009
  dy_mm: 10.358376008507115
  yaw_deg: -1.1585682507072748
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -11.522023179736912
  dy_mm: -9.32261031483656
  yaw_deg: -1.2924191866241967
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 3.133523348382396
  dy_mm: 3.94646202828523
  yaw_deg: -0.22326463780477862
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -14.129186610232152
  dy_mm: 23.066638080505854
  yaw_deg: 5.430848657374964
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -14.75310398233924
  dy_mm: -7.752599744347457
  yaw_deg: 6.565393443289635
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: 11.901648312381779
  dy_mm: 1.6357849067761785
  yaw_deg: 1.8715322679471162
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: -13.38873398802735
  dy_mm: 4.585278612665711
  yaw_deg: -2.9323953985663875
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 21.34843551116013
  dy_mm: 11.227298025358433
  yaw_deg: -5.333702589461961
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: 0.2283688498786335
  dy_mm: -14.09662308270364
  yaw_deg: 2.9244046046338026
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: 5.233535221040329
  dy_mm: 10.81365476778869
  yaw_deg: -1.8715322746957017
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -11.932118140515112
  dy_mm: -11.6353492150873
  yaw_deg: -6.5653927939070895
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -16.475696404577185
  dy_mm: 3.0410152290670203
  yaw_deg: -0.10531037543086316
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -1.8014287042399542
  dy_mm: -11.520070265698136
  yaw_deg: -0.9263220007491035
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 9.18420183543489
  dy_mm: -6.253913005618223
  yaw_deg: -1.396082186362381
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 13.417443292225542
  dy_mm: 11.195226284259817
  yaw_deg: -2.2549436888030416
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -2.1990927828689317
  dy_mm: -16.60904387032311
  yaw_deg: 0.10531038991566058
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 12.252244863060893
  dy_mm: 1.4158900581722311
  yaw_deg: 0.2732735826226219
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 14.793516797084102
  dy_mm: 9.301230650845213
  yaw_deg: 2.254945129741749
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -3.1097502478376384
  dy_mm: 10.667260456063332
  yaw_deg: 1.3960821918317992
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -11.512909917221334
  dy_mm: 1.8466369691815767
  yaw_deg: 0.926322013895253
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -13.364063165668059
  dy_mm: -0.053947035677412825
  yaw_deg: -0.024799567281115646
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: 3.015445968400037
  dy_mm: -11.990471402700942
  yaw_deg: -1.2609759305589803
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 5.845721577060477
  dy_mm: -0.750761123648736
  yaw_deg: -2.2658170329864435
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 14.904902005409776
  dy_mm: 13.422387258463193
  yaw_deg: -1.1349359461268222
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -4.180977979617127
  dy_mm: -12.693316013164212
  yaw_deg: 0.024784649978626727
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 11.922383178476462
  dy_mm: -7.630685328809323
  yaw_deg: 0.411090030137065
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 17.37131639632237
  dy_mm: 10.02765532843944
  yaw_deg: 1.134936806779824
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: 1.0924110368845181
  dy_mm: 5.791609538945851
  yaw_deg: 2.265817025545776
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -10.471679282532751
  dy_mm: 6.573001920467773
  yaw_deg: 1.2609465613295896
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: -1.3325828465263125
  dy_mm: -2.140774402151433
  yaw_deg: 2.0860354278126385
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 4.258451635976014
  dy_mm: -11.55588806746595
  yaw_deg: -2.4493866545235603
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 9.592145624441175
  dy_mm: 8.903831353027119
  yaw_deg: 0.05715620289814606
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -7.173999776665928
  dy_mm: 2.247092614815652
  yaw_deg: 0.11222321929083029
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -2.43726392682939
  dy_mm: -0.5940219984118347
  yaw_deg: -2.089007609137854
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -6.582309929009023
  dy_mm: -13.250874169900303
  yaw_deg: -0.7475971592859749
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: -0.07977777773064461
  dy_mm: -7.517267409321245
  yaw_deg: -0.11222258157735367
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 11.432182581242289
  dy_mm: 6.371237540540363
  yaw_deg: -0.05715616788779139
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: -9.67470243083641
  dy_mm: 7.620893558718629
  yaw_deg: 2.449478278098332
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 10.760629039025655
  dy_mm: 15.44084313073824
  yaw_deg: -1.0805598310186513
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -5.792329620043763
  dy_mm: 6.102461826738857
  yaw_deg: 0.8589836464941967
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -13.560697973582133
  dy_mm: 3.646881358172341
  yaw_deg: 2.469445227676332
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -8.84077207162606
  dy_mm: 6.3260773372802515
  yaw_deg: -0.005348157603991612
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -9.700697273500307
  dy_mm: -3.95714832209742
  yaw_deg: 0.5889408103897114
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 1.9441845054519051
  dy_mm: -13.654148393764233
  yaw_deg: -0.2998770355036507
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 5.296360316132548
  dy_mm: 0.49271014713229033
  yaw_deg: -0.9500735563106429
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 3.2843751228055513
  dy_mm: -10.36261856223783
  yaw_deg: 0.0052683320351202476
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 18.010331797093762
  dy_mm: 5.462483408262124
  yaw_deg: 1.080559835359645
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 2.105260552907408
  dy_mm: 4.88488211717889
  yaw_deg: 0.9500735401157236
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -12.385013146697297
  dy_mm: 6.068245297723392
  yaw_deg: 0.2998576436705743
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -6.76119776973785
  dy_mm: -8.002620831579147
  yaw_deg: -0.5887468700597267
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -17.762147107853067
  dy_mm: -1.6692717465572748
  yaw_deg: 2.336103516818275
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -4.2110462526780115
  dy_mm: -15.551131257732926
  yaw_deg: -0.33844585768330643
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 10.240198658241134
  dy_mm: -6.546543277838911
  yaw_deg: -1.4957398090841818
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 12.545711715199722
  dy_mm: 16.152872010655294
  yaw_deg: 0.6745966941545588
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -7.4017645208151714
  dy_mm: -16.303656068831067
  yaw_deg: -2.232245693806135
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 4.013846268111172
  dy_mm: -7.3946068777793315
  yaw_deg: -0.8589782751954635
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 19.23913312242012
  dy_mm: 6.940170125365303
  yaw_deg: -0.6745960654315227
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -3.0617371921210443
  dy_mm: 11.762000802037683
  yaw_deg: 1.495739836185031
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -16.091613326274924
  dy_mm: 0.8020644549948462
  yaw_deg: 0.33886958684876856
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -18.71978660777377
  dy_mm: -13.029665525976078
  yaw_deg: 2.9939368112806912
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 3.2811642716075866
  dy_mm: -10.142842917494628
  yaw_deg: 0.8073937740815238
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 23.320597371603363
  dy_mm: -6.746620776445296
  yaw_deg: 2.753843727384811
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 5.141485686014425
  dy_mm: 16.380795705563113
  yaw_deg: 3.4864842456460323
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: -0.7220963936724257
  dy_mm: -14.023939224011194
  yaw_deg: -2.469445296496933
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 17.167867906425627
  dy_mm: -0.1721077930795634
  yaw_deg: -3.4864861065418102
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -8.632550429753866
  dy_mm: 6.254839471624928
  yaw_deg: -0.8073963734377836
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
