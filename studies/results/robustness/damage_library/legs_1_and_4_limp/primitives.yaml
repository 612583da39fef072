source: 'studies/results/robustness/no-lunge/primitives.yaml chosen again in world
  legs_1_and_4_limp by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 16.13106084525598
  dy_mm: -4.522132708990476
  yaw_deg: 2.1738616982848926
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 13.275855269197272
  dy_mm: 7.771942931426471
  yaw_deg: -4.242161271811352
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: 2.9156513414987026
  dy_mm: 10.95508044325437
  yaw_deg: -4.340769945546285
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -11.723685243968037
  dy_mm: 17.35064334962013
  yaw_deg: 2.5167155376306245
  fitness: 1.2873426124112188
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -9.107545874393981
  dy_mm: -3.7231660832953493
  yaw_deg: 0.9922794339808085
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -11.72368524887461
  dy_mm: -17.35064332999014
  yaw_deg: -2.5167155424389023
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: 2.9141494659360996
  dy_mm: -10.958059918254417
  yaw_deg: 4.341933590864441
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 13.275855274001852
  dy_mm: -7.7719429741559
  yaw_deg: 4.242161288975774
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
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
  dx_mm: 2.5837213075850505
  dy_mm: -0.6247957140486965
  yaw_deg: -0.11490973378850922
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: -1.0207933250903176
  dy_mm: -1.5425076366780468
  yaw_deg: -0.2623958535313582
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -1.3328213417940384
  dy_mm: 6.130681301603199
  yaw_deg: 0.2726866369026444
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -4.433862487140163
  dy_mm: 0.1610002773203268
  yaw_deg: -0.9329100677456958
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -11.385488614816554
  dy_mm: -16.499167432600196
  yaw_deg: -3.03674235516693
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.3328213607419181
  dy_mm: -6.1306812980104795
  yaw_deg: -0.27268663691960776
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 2.5493271085170166
  dy_mm: -0.4384256408771954
  yaw_deg: -0.5768291601254338
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 1.7013430453483034
  dy_mm: 1.7617946256140669
  yaw_deg: 1.14922138353473
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: 1.5715568588215778
  dy_mm: 0.4112430982549074
  yaw_deg: -1.3830974907545839
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: 4.749280626991102
  dy_mm: -3.434478760376685
  yaw_deg: 1.403382642517954
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 4.8046382747090615
  dy_mm: -1.1363435415131788
  yaw_deg: -1.123703672267503
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 2.583721351363778
  dy_mm: 0.6247956893891856
  yaw_deg: 0.1149097258410222
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 4.804638261260003
  dy_mm: 1.1363435255128431
  yaw_deg: 1.1237036674047167
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: 4.749280634677645
  dy_mm: 3.4344787536930994
  yaw_deg: -1.4033826476991749
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: 1.5715568728078195
  dy_mm: -0.4112431019420252
  yaw_deg: 1.3830974882147364
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 1.7013430719823333
  dy_mm: -1.7617946309777721
  yaw_deg: -1.1492213795599318
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: 7.268741917099618
  dy_mm: 3.494244433204645
  yaw_deg: -0.07303560776911938
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: 3.357181199081931
  dy_mm: 1.8452835793951756
  yaw_deg: -0.1463810865562971
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: -1.3526610345155117
  dy_mm: -2.285602423958017
  yaw_deg: -0.48393369722901897
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: -1.0219879921976904
  dy_mm: 1.5344891254990056
  yaw_deg: 0.26157638638301484
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -1.3526610662369853
  dy_mm: 2.2856024134786614
  yaw_deg: 0.4839336930336712
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: 4.121593309252484
  dy_mm: -2.0302356646631847
  yaw_deg: 0.1086064005266261
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: 7.268741964031905
  dy_mm: -3.4942444116089026
  yaw_deg: 0.07303560778869263
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -0.0621439131254214
  dy_mm: 1.2461276776513937
  yaw_deg: 0.9133778963508263
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -7.530565520164227
  dy_mm: -1.9148128443731878
  yaw_deg: -0.5169967153160826
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 5.229076901456049
  dy_mm: -3.3363956986389947
  yaw_deg: 2.9495400155965514
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 8.161303632108794
  dy_mm: 1.4302229902277424
  yaw_deg: -1.5126229628614016
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.3328213607419181
  dy_mm: -6.1306812980104795
  yaw_deg: -0.27268663691960776
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 8.161303650363886
  dy_mm: -1.4302211834230798
  yaw_deg: 1.5126227120961986
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 5.313822919193334
  dy_mm: 3.38351756915436
  yaw_deg: -3.1756870525292564
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -7.530565679070998
  dy_mm: 1.9148130292260777
  yaw_deg: 0.5169967103730723
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -0.06214391790788021
  dy_mm: -1.2461276826948318
  yaw_deg: -0.9133778956691768
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: 7.527501898686722
  dy_mm: -2.0249403392336087
  yaw_deg: 0.893229770039738
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -2.9252967640607412
  dy_mm: -5.125086172213576
  yaw_deg: 1.3650065632478976
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 4.396218026891212
  dy_mm: -0.12664760658095503
  yaw_deg: -2.392443176582643
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 4.396218039159229
  dy_mm: 0.12664760958814117
  yaw_deg: 2.392443171821424
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 16.131043128565018
  dy_mm: 4.522151689933933
  yaw_deg: -2.1738541563528333
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -2.9252967178637523
  dy_mm: 5.125086150094696
  yaw_deg: -1.3650065558210316
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: 7.527501907668255
  dy_mm: 2.0249403313593293
  yaw_deg: -0.8932297677123886
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 8.481360946059223
  dy_mm: 3.59942423253142
  yaw_deg: -2.1727702333266885
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -6.696627210662799
  dy_mm: 7.694998689616617
  yaw_deg: 0.2296965246779885
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -4.433862493109865
  dy_mm: -0.16100027343687878
  yaw_deg: 0.9329100715734884
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -6.699806191561926
  dy_mm: -7.653608243631068
  yaw_deg: -0.2269463515141587
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 7.956058120465374
  dy_mm: -2.1406450535950134
  yaw_deg: 1.5397572162480118
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -9.107414394578818
  dy_mm: 3.723053496214039
  yaw_deg: -0.9923170359652869
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 4.337627268582069
  dy_mm: -0.38568401365082033
  yaw_deg: 1.9919241014402904
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 15.566867908464571
  dy_mm: 4.4391326942088245
  yaw_deg: -2.389700946015795
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -3.8439707298073937
  dy_mm: 4.490460986437466
  yaw_deg: -1.2925207018525948
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: 7.305173415698778
  dy_mm: 2.278384820228658
  yaw_deg: -1.124265456263644
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -11.385488578360508
  dy_mm: 16.499167382914983
  yaw_deg: 3.036742344489765
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: 7.305173408915448
  dy_mm: -2.2783848294721
  yaw_deg: 1.1242654577357505
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -3.843970766604655
  dy_mm: -4.490460981192931
  yaw_deg: 1.2925206977868366
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 15.566858442498702
  dy_mm: -4.439132217780932
  yaw_deg: 2.3897124287921776
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 4.337627271684128
  dy_mm: 0.38568402916212624
  yaw_deg: -1.9919241010867796
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 8.161303650363886
  dy_mm: -1.4302211834230798
  yaw_deg: 1.5126227120961986
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 5.313822919193334
  dy_mm: 3.38351756915436
  yaw_deg: -3.1756870525292564
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -7.530565679070998
  dy_mm: 1.9148130292260777
  yaw_deg: 0.5169967103730723
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -0.06214391790788021
  dy_mm: -1.2461276826948318
  yaw_deg: -0.9133778956691768
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -1.3328213417940384
  dy_mm: 6.130681301603199
  yaw_deg: 0.2726866369026444
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -0.0621439131254214
  dy_mm: 1.2461276776513937
  yaw_deg: 0.9133778963508263
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -7.530565520164227
  dy_mm: -1.9148128443731878
  yaw_deg: -0.5169967153160826
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 5.229076901456049
  dy_mm: -3.3363956986389947
  yaw_deg: 2.9495400155965514
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 8.161303632108794
  dy_mm: 1.4302229902277424
  yaw_deg: -1.5126229628614016
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -1.0177826188220622
  dy_mm: 0.5147210147687336
  yaw_deg: -0.001572040928398022
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 2.181441542682966
  dy_mm: 8.858878067397082
  yaw_deg: -3.175216947111465
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: 5.595148391673936
  dy_mm: -1.3228633995493304
  yaw_deg: 0.1923361455792139
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: 7.433243931527036
  dy_mm: -1.4183504670718796
  yaw_deg: -0.41157968313220405
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 2.549326876523385
  dy_mm: 0.4384242484555041
  yaw_deg: 0.5768288742952978
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: 7.433243920928245
  dy_mm: 1.4183504613657547
  yaw_deg: 0.41157968513278076
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 5.595148605022674
  dy_mm: 1.3228633049972423
  yaw_deg: -0.19233614893786224
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 2.181443990848945
  dy_mm: -8.858877894858857
  yaw_deg: 3.1752170075253874
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: -1.0177826079875116
  dy_mm: -0.5147210355724021
  yaw_deg: 0.0015720353845777857
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
