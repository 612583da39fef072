source: 'studies/results/robustness/primitives.yaml chosen again in world
  leg2_base_limp by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 17.24410936540795
  dy_mm: 0.3141349282883314
  yaw_deg: 4.484926268156574
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 23.376848035395817
  dy_mm: 17.982854548857045
  yaw_deg: 4.040266194789353
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -4.876046621979929
  dy_mm: 26.834517254607086
  yaw_deg: -0.6797570783267155
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -14.061884119960848
  dy_mm: 20.616091933776787
  yaw_deg: -8.475533561458516
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -27.435824123331123
  dy_mm: 0.5787204985263827
  yaw_deg: 0.862366415321234
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -10.84630385943413
  dy_mm: -15.005860465719424
  yaw_deg: -0.7130616673561954
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -3.5320557539970032
  dy_mm: -20.859405613460268
  yaw_deg: -3.0514026616384893
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 18.270843211387458
  dy_mm: -14.37940698715742
  yaw_deg: -2.7704196469735343
  fitness: 0.9678487958599022
  run: ../../beyond/direction_315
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
  dx_mm: 7.639314890451274
  dy_mm: 1.444486904960018
  yaw_deg: -2.092640781631861
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 18.74725669081866
  dy_mm: 9.805221634129273
  yaw_deg: 3.0513460121211766
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -1.7491815206347043
  dy_mm: 14.273955791637434
  yaw_deg: -1.544546356172186
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -9.170413054653288
  dy_mm: 25.29588258107178
  yaw_deg: -0.959086485543803
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -19.168969857262766
  dy_mm: -6.580755532571025
  yaw_deg: -1.4156069364641035
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -1.5304830452932534
  dy_mm: -8.58750058538686
  yaw_deg: -2.4652093848834378
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 2.7698522931110627
  dy_mm: -9.372660158719004
  yaw_deg: -1.7595052494718595
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 1.5926542939268444
  dy_mm: 9.22542986223553
  yaw_deg: -0.2476861545990956
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -11.785035750837729
  dy_mm: 7.706744634240343
  yaw_deg: -0.3766514239598633
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -6.300017230899699
  dy_mm: -6.8228280244232025
  yaw_deg: -1.256037571632207
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 2.457142314180735
  dy_mm: -2.8393717310475264
  yaw_deg: 1.4183758009736283
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 3.4597016882760783
  dy_mm: -1.4594670083325731
  yaw_deg: -1.418375799353603
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 4.542078049629069
  dy_mm: 8.10003625429642
  yaw_deg: 1.2560390096589529
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -10.971326149953214
  dy_mm: 8.82672008788701
  yaw_deg: 0.3766514013469381
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -8.281748065507145
  dy_mm: -4.365518955130559
  yaw_deg: 0.24768618657606375
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 0.9868893360138087
  dy_mm: -7.711791203610306
  yaw_deg: 2.0926407863658074
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -19.523964692091205
  dy_mm: 12.561755178360157
  yaw_deg: 5.768992204996697
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: 1.0912300028445292
  dy_mm: 8.48852281204982
  yaw_deg: -1.6111148017067916
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: 3.330636604214794
  dy_mm: 9.807122994187303
  yaw_deg: -1.3373788306377692
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 18.205674851522346
  dy_mm: -12.616627048534358
  yaw_deg: 2.7274209418280355
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 17.625635028798033
  dy_mm: -13.416071961577952
  yaw_deg: -2.727602702582562
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -8.2979049919741
  dy_mm: -6.198191349854028
  yaw_deg: 1.3373788349791687
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -7.7358563360270605
  dy_mm: -3.660919247893011
  yaw_deg: 1.6111148073176023
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -17.980175233149403
  dy_mm: 14.686602862978091
  yaw_deg: -5.768993368833629
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -17.255593271530216
  dy_mm: 6.006570736707536
  yaw_deg: 0.17248332225675356
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -6.739151459096355
  dy_mm: -9.655713053580518
  yaw_deg: -1.097392982880387
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 11.741168478619405
  dy_mm: -12.686844487128136
  yaw_deg: -0.7278065415417847
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 9.794093289005634
  dy_mm: 0.2086522503638482
  yaw_deg: 1.7850795135620223
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 2.7698522931110627
  dy_mm: -9.372660158719004
  yaw_deg: -1.7595052494718595
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 15.694125958615764
  dy_mm: -7.246064942460313
  yaw_deg: 0.7278068879875721
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 7.100616452083509
  dy_mm: 9.393093366470175
  yaw_deg: 1.0973929728428158
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -11.043016415233408
  dy_mm: 14.549611789023405
  yaw_deg: -0.17024758134346726
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -14.116122999958268
  dy_mm: -2.7474023756469377
  yaw_deg: 1.5444576024075447
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -16.19793428822902
  dy_mm: -8.885882352889356
  yaw_deg: -0.10971564227253158
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 2.064950830406522
  dy_mm: -1.9163103884667936
  yaw_deg: -1.6716506169936296
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 15.003126124130505
  dy_mm: -8.618980798658788
  yaw_deg: 0.2906499707407032
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 8.106306292442863
  dy_mm: 5.003472952096843
  yaw_deg: 1.8404534043582768
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -2.2536097720628585
  dy_mm: -9.255714632157822
  yaw_deg: -1.8404543946899836
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 12.833409641610416
  dy_mm: -11.605531967646966
  yaw_deg: -0.2906169487638649
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 2.4606242755211536
  dy_mm: -1.3717124750922292
  yaw_deg: 1.6716506014764183
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 3.4454308411444723
  dy_mm: 18.15095183228585
  yaw_deg: 0.1095939643892899
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -26.891627393771373
  dy_mm: 0.9047234337544987
  yaw_deg: 0.959086484606175
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -6.337770044018269
  dy_mm: -7.829263933661508
  yaw_deg: -2.829012942267547
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 12.018047329369725
  dy_mm: -10.131219112057313
  yaw_deg: -0.6522909056222532
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 4.927148618986903
  dy_mm: 10.459997017281736
  yaw_deg: -0.13572365880882617
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -5.083608311808015
  dy_mm: 17.680822301937106
  yaw_deg: 0.42425669814456257
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -18.388768579190852
  dy_mm: -0.6313729996095366
  yaw_deg: -0.42511125076891715
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -8.425262087898226
  dy_mm: -7.910037122385754
  yaw_deg: 0.1350019968888923
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 13.349140308416983
  dy_mm: -8.299139005702706
  yaw_deg: 0.6522964922742946
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 5.4915640233926695
  dy_mm: 8.447265887677045
  yaw_deg: 2.830078150610989
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: 0.3350421675014066
  dy_mm: 20.264259915550902
  yaw_deg: 1.415536807696033
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 12.189272934704192
  dy_mm: -13.522044078134087
  yaw_deg: -0.34961368029443557
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 3.0502118774807263
  dy_mm: -3.5671938177488007
  yaw_deg: 1.6568495197682411
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 3.516367497635205
  dy_mm: 19.930179135340744
  yaw_deg: 0.10559048945462271
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -9.028526070384071
  dy_mm: 25.914196955674388
  yaw_deg: -0.8623673062202127
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -17.868123315067265
  dy_mm: -9.503025902159186
  yaw_deg: -0.10559708668723872
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 4.335170193030558
  dy_mm: -1.798600453557318
  yaw_deg: -1.6568495437744257
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 16.627265222402407
  dy_mm: -7.420493452524035
  yaw_deg: 0.35081779853244893
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 7.694270919256699
  dy_mm: 4.109268624692412
  yaw_deg: 2.4652176279631908
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 15.694125958615764
  dy_mm: -7.246064942460313
  yaw_deg: 0.7278068879875721
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 7.100616452083509
  dy_mm: 9.393093366470175
  yaw_deg: 1.0973929728428158
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -11.043016415233408
  dy_mm: 14.549611789023405
  yaw_deg: -0.17024758134346726
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -14.116122999958268
  dy_mm: -2.7474023756469377
  yaw_deg: 1.5444576024075447
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -1.7491815206347043
  dy_mm: 14.273955791637434
  yaw_deg: -1.544546356172186
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -17.255593271530216
  dy_mm: 6.006570736707536
  yaw_deg: 0.17248332225675356
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -6.739151459096355
  dy_mm: -9.655713053580518
  yaw_deg: -1.097392982880387
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 11.741168478619405
  dy_mm: -12.686844487128136
  yaw_deg: -0.7278065415417847
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 9.794093289005634
  dy_mm: 0.2086522503638482
  yaw_deg: 1.7850795135620223
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -7.858370819170249
  dy_mm: -5.634011693981849
  yaw_deg: 0.8871572596494541
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -6.133765803458094
  dy_mm: -3.264148773374632
  yaw_deg: 1.379252658209814
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -13.174157821660085
  dy_mm: 11.63637136903692
  yaw_deg: -4.61228036455522
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -7.166889419569924
  dy_mm: -20.898951842187124
  yaw_deg: -3.4985392628716285
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 17.661393542073803
  dy_mm: 13.274248203650131
  yaw_deg: 3.498538536952166
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -15.137908431505405
  dy_mm: 8.933547382705392
  yaw_deg: 4.6122876336402765
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 1.20895198468836
  dy_mm: 6.842235418240204
  yaw_deg: -1.3792526573381956
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 2.9298934609435627
  dy_mm: 9.214760090139077
  yaw_deg: -0.8871572550872093
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 19.32163082218856
  dy_mm: -12.933122924593782
  yaw_deg: 2.7704194499160733
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 1.1026826221571229
  dy_mm: 2.83690490458505
  yaw_deg: -1.3250653596149906
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: 0.3616676712453549
  dy_mm: 20.37839446568377
  yaw_deg: -2.745274077900329
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -7.57009026055559
  dy_mm: 21.942829957369746
  yaw_deg: -1.2786798608587717
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -2.5214225798711545
  dy_mm: 7.648597720837188
  yaw_deg: -0.7597368119005914
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 1.5023603390278124
  dy_mm: 5.467087733975523
  yaw_deg: -0.39222431505178423
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -17.16864094824487
  dy_mm: 10.803997380726239
  yaw_deg: 2.1509044631609466
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -7.923031236529553
  dy_mm: -4.15146889616228
  yaw_deg: 1.195138149717946
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 0.06366447670478836
  dy_mm: -7.522277079737718
  yaw_deg: 1.2680539024715944
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 7.173784167786867
  dy_mm: 2.2639627856823363
  yaw_deg: -1.2680538904147585
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 1.4999301936269755
  dy_mm: 8.818124770233855
  yaw_deg: -1.1951381314396676
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -15.580613898649407
  dy_mm: 12.989729090353784
  yaw_deg: -2.1509044902320573
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -4.735254493001783
  dy_mm: -3.118252522625617
  yaw_deg: 0.3922243272626701
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: -2.3573090905732075
  dy_mm: -1.925365346441195
  yaw_deg: 1.3250653452034138
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -23.952336153396796
  dy_mm: 7.0028362525321475
  yaw_deg: 8.475483410755047
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -0.66000646577437
  dy_mm: 1.0515511130562172
  yaw_deg: -1.6745450489991756
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -0.7581177644931618
  dy_mm: 4.052753779205798
  yaw_deg: -1.2720988266220379
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 17.789254951532914
  dy_mm: -7.382191698823255
  yaw_deg: 5.806385434374464
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 12.51820911738654
  dy_mm: -14.63739803889244
  yaw_deg: -5.806351423848928
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: -3.974634707861708
  dy_mm: 0.1768307938713699
  yaw_deg: 1.1809328995956436
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: -1.2040377474300392
  dy_mm: 0.30275624093065706
  yaw_deg: 1.6745450495268288
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -9.882588261473348
  dy_mm: -27.785819917365696
  yaw_deg: -4.041075760363569
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -27.027923645060824
  dy_mm: -3.654925889419737
  yaw_deg: 0.6797570683039165
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -2.410096087348718
  dy_mm: -7.910970851907479
  yaw_deg: -0.2578409775905307
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 14.182178312269649
  dy_mm: -8.975687581018677
  yaw_deg: -1.786607012464955
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 9.11044742918758
  dy_mm: -1.7091077818022775
  yaw_deg: -0.5943178318374538
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: 4.440741261676317
  dy_mm: -8.136406969367869
  yaw_deg: 0.5943178146265605
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 12.918918831582825
  dy_mm: -10.714414666421735
  yaw_deg: 1.786607556882983
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 6.779019701538878
  dy_mm: 4.736762020417588
  yaw_deg: 0.25784098548588047
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -19.269243399855284
  dy_mm: -6.641236598064225
  yaw_deg: 2.7452740956740778
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -19.349760030667383
  dy_mm: -7.029634563442672
  yaw_deg: -0.4165717397376987
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: 0.4047839796502041
  dy_mm: -4.898666718763412
  yaw_deg: -2.630747199430802
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 17.144891858809913
  dy_mm: -9.834210171504054
  yaw_deg: 0.10502158841937259
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 11.295158519088304
  dy_mm: 7.790262727033451
  yaw_deg: 1.9537120934630758
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -3.918533377822599
  dy_mm: -13.149573924875584
  yaw_deg: -1.9536875787287364
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 14.650956790919375
  dy_mm: -13.266935072370574
  yaw_deg: -0.10500412072320449
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 4.783994063488335
  dy_mm: 1.1287988520113916
  yaw_deg: 2.6307472014608546
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: 0.7059876125764699
  dy_mm: 20.575006385408138
  yaw_deg: 0.4165992467844971
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -23.207872946678794
  dy_mm: 0.4180407378604802
  yaw_deg: 1.2785054013191555
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: -2.3356214495596057
  dy_mm: -4.930040930404955
  yaw_deg: -2.4639167782917397
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 9.247243601289888
  dy_mm: -4.2826640963264655
  yaw_deg: 0.9169928468960775
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: -0.1034700569810067
  dy_mm: 3.8615767039227418
  yaw_deg: -1.4454880927002258
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -2.357018788394231
  dy_mm: -4.252111084682155
  yaw_deg: 0.94966110991893
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: 3.315635414353384
  dy_mm: 3.5556293512720885
  yaw_deg: -0.9496601642717801
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -3.704550250312761
  dy_mm: -1.0948863119300203
  yaw_deg: 1.4454887967500523
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 6.9306203801183335
  dy_mm: -7.471239447296474
  yaw_deg: -0.9169948182869121
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 3.972150770117208
  dy_mm: 3.7681924316553586
  yaw_deg: 2.465572072557843
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: -8.05341112069711
  dy_mm: 0.03446869842633568
  yaw_deg: 0.7597368103553148
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 8.99541494222709
  dy_mm: 5.497576120842487
  yaw_deg: 2.2656817756959207
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -2.6955704056216208
  dy_mm: 22.914425695253236
  yaw_deg: 1.1752053928910846
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -21.86849312189205
  dy_mm: 8.744515393493932
  yaw_deg: 3.8671812028478962
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -10.978849301261633
  dy_mm: 16.577424327911565
  yaw_deg: 0.5117977272776577
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -20.400689324821524
  dy_mm: -4.824506770186279
  yaw_deg: -0.30632719065603486
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 2.289737625230681
  dy_mm: -4.228730906707074
  yaw_deg: -2.6727421676585257
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 13.247910002179239
  dy_mm: -7.651428909317074
  yaw_deg: 0.8721930315210538
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 11.370770563736242
  dy_mm: -10.235089627941129
  yaw_deg: -0.8721929920020299
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 4.7293299994590265
  dy_mm: -0.8709201340017643
  yaw_deg: 2.6727421814397996
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: -1.715676738261081
  dy_mm: 20.893194181901627
  yaw_deg: 0.306444048713977
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -19.158795099606177
  dy_mm: 5.3188370069705355
  yaw_deg: -0.5117748656023764
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -2.4487771237513067
  dy_mm: -10.254012918144992
  yaw_deg: -2.2656869754461852
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -17.17229477578747
  dy_mm: 0.16288706329480607
  yaw_deg: 0.9879344187215263
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 13.664775931819165
  dy_mm: -11.872760652817949
  yaw_deg: 1.8503690366231704
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 0.958479174514397
  dy_mm: 3.0583541380970436
  yaw_deg: 1.1062670657068643
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -2.6124827960009958
  dy_mm: -1.8566481286232746
  yaw_deg: -1.1062675899845034
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 15.514132843384344
  dy_mm: -9.32738958677309
  yaw_deg: -1.8502549384715725
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 10.919729532986114
  dy_mm: 14.952513390734726
  yaw_deg: 0.7130618059824435
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -5.4614462298031725
  dy_mm: 16.281486009868548
  yaw_deg: -0.9879337356930868
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -22.62589156291427
  dy_mm: -4.517319093654207
  yaw_deg: -1.1752057756895171
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -5.980259168842189
  dy_mm: -9.284405246999222
  yaw_deg: -1.2079463748009904
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 14.9508764765208
  dy_mm: -13.799885914609
  yaw_deg: -1.3902890062238562
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 3.767203619818658
  dy_mm: 21.53126633175932
  yaw_deg: 0.4435450669163865
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -19.313321607496356
  dy_mm: -10.236351127939333
  yaw_deg: -0.4435452626383196
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 5.023467804218554
  dy_mm: -16.503222631999865
  yaw_deg: -4.484379420576554
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 17.748616697888853
  dy_mm: -9.953934518283964
  yaw_deg: 1.3887413576086862
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 6.9819922724659556
  dy_mm: 8.556603548430921
  yaw_deg: 1.2079463557440842
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -15.074273159560764
  dy_mm: 18.095965548056817
  yaw_deg: -3.8671854369869116
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
