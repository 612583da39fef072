source: 'studies/results/robustness/primitives.yaml chosen again in world
  leg1_base_weak by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 21.947799250773446
  dy_mm: -4.119187085409685
  yaw_deg: -0.928477337219447
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 16.540417265329218
  dy_mm: 19.74801979341047
  yaw_deg: -0.2769519605252966
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -1.7738838754512978
  dy_mm: 25.69869693649825
  yaw_deg: 0.27695195254098864
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -15.67550443180756
  dy_mm: 13.401474522050188
  yaw_deg: -0.7194807997153694
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -26.40353780330309
  dy_mm: -0.6854489493992276
  yaw_deg: -3.3206666982158133
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -12.22393196188591
  dy_mm: -15.30313292705625
  yaw_deg: -4.809646138791674
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -4.582998856000616
  dy_mm: -22.438960933170026
  yaw_deg: 3.0164148311867
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 20.958008568750152
  dy_mm: -16.074146529784677
  yaw_deg: 3.3206606649649153
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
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
  dx_mm: 12.251417026280837
  dy_mm: 0.7951086220778567
  yaw_deg: -0.2502326029133573
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 10.736904635454625
  dy_mm: 19.68579076087469
  yaw_deg: 4.215468029675661
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.1647378995749975
  dy_mm: 14.715698563886587
  yaw_deg: -0.7019276829324914
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -15.45136454225487
  dy_mm: 12.223569243140346
  yaw_deg: -0.7976896969326472
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -11.996962325060704
  dy_mm: 9.851096641115074
  yaw_deg: 0.20197478039756384
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -8.255776307574113
  dy_mm: -13.246027273043804
  yaw_deg: 0.7514214988412874
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.8689680424183117
  dy_mm: -12.90214053015442
  yaw_deg: 1.1342875299838744
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: -12.835790692534305
  dy_mm: 5.331425595050251
  yaw_deg: 0.9882142047269276
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 6.09634282904739
  dy_mm: 16.598101105393354
  yaw_deg: -1.1350398262789954
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -14.229611274226196
  dy_mm: 8.581155558685285
  yaw_deg: -1.1953318828687554
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: 0.6416359396183912
  dy_mm: -6.492401121484308
  yaw_deg: -1.1126120968404594
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: -1.7858153904352512
  dy_mm: -6.643067414593812
  yaw_deg: -0.40317140569251536
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 16.555873956300708
  dy_mm: -1.421654961103981
  yaw_deg: 1.195331879481786
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 4.824074111697859
  dy_mm: 17.01148626934339
  yaw_deg: 1.1350398248685878
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -9.44425147030725
  dy_mm: 7.844458595829764
  yaw_deg: 0.25023261349810655
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -2.4599419991259444
  dy_mm: -6.424030382778271
  yaw_deg: 0.4031714096243619
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: -4.33523205070422
  dy_mm: -4.8753186900122785
  yaw_deg: 1.1126121006749432
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: 0.12643070896027664
  dy_mm: 6.7472893175471285
  yaw_deg: 0.9026320009915253
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: 14.477793499465061
  dy_mm: -2.26678945166467
  yaw_deg: -2.1979142250625605
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 13.745793879536073
  dy_mm: -12.306219713659008
  yaw_deg: 2.173655401119958
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: -13.331536506612013
  dy_mm: 6.976019965501836
  yaw_deg: 2.2506900807794303
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 3.863672584375885
  dy_mm: 5.53298586437676
  yaw_deg: -0.9026319955475819
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: 2.884679691680019
  dy_mm: 22.237123370654913
  yaw_deg: -4.21546636146353
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -18.353736116848278
  dy_mm: -1.876264486057605
  yaw_deg: -2.173782059922213
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -9.481745294697081
  dy_mm: -20.843710735084606
  yaw_deg: -3.0158608314039226
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -14.1383465851114
  dy_mm: 9.162211305511532
  yaw_deg: 0.7125351844971198
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -6.069678819854036
  dy_mm: -11.536953606313105
  yaw_deg: -1.1350102878664647
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 8.298924954719414
  dy_mm: -7.587236396780143
  yaw_deg: 0.1817593761881944
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 6.998080028813395
  dy_mm: 5.118504256389379
  yaw_deg: -0.38257535702449685
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -1.8689680424183117
  dy_mm: -12.90214053015442
  yaw_deg: 1.1342875299838744
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 16.823575404790002
  dy_mm: -0.8979270756927258
  yaw_deg: -0.7125351572784665
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 8.516942352154778
  dy_mm: 11.99925264481963
  yaw_deg: 0.7028097743357424
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -2.6507608411296024
  dy_mm: 8.253676850910667
  yaw_deg: 0.38275175523965344
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -11.172260045561824
  dy_mm: -1.2621114768038035
  yaw_deg: -0.18225148708404398
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -4.700384204463835
  dy_mm: 2.565583076071016
  yaw_deg: 0.8238520364772097
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -3.807969216784407
  dy_mm: -16.390186322301183
  yaw_deg: -0.3619919887241413
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 12.569835804340123
  dy_mm: -3.774334272426528
  yaw_deg: -0.22824036562003844
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -6.51911513507596
  dy_mm: -15.489638565915174
  yaw_deg: 0.36370699309524873
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 5.310702595839418
  dy_mm: -0.6872162690042676
  yaw_deg: -0.8238520201782231
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 19.685218416569228
  dy_mm: 0.8070498003428379
  yaw_deg: 0.7976758851875987
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -12.38770967405165
  dy_mm: 4.33486683961289
  yaw_deg: 0.2282412537777519
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -6.334463015644203
  dy_mm: -16.62913836724462
  yaw_deg: -0.7995307528333788
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 17.275019566169995
  dy_mm: -0.525086937693128
  yaw_deg: -1.8373822574429994
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 13.827009055875116
  dy_mm: 11.932461678614526
  yaw_deg: -0.32140573000197104
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -5.072874766328731
  dy_mm: 17.37408725718027
  yaw_deg: -0.6936305231299655
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -14.284304803781868
  dy_mm: 9.729188115448837
  yaw_deg: 1.8373311314214607
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -4.649633234519032
  dy_mm: -17.17649437523891
  yaw_deg: 0.7995267172938665
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 15.500820837510593
  dy_mm: 0.9173173776132832
  yaw_deg: -0.2008320249072062
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 14.316659415066837
  dy_mm: 11.075255899990932
  yaw_deg: 0.6942788048976397
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -4.1723825434746304
  dy_mm: 17.78071486728103
  yaw_deg: 0.3214125341878972
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 4.0282980730364715
  dy_mm: -2.9752249588669253
  yaw_deg: -0.6914086425622773
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 20.558939663360555
  dy_mm: 1.62819098234931
  yaw_deg: 0.7194808369406224
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -2.2662962175108707
  dy_mm: 25.117365741507385
  yaw_deg: -0.07045087749184442
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -11.662760218040084
  dy_mm: 4.366991160403005
  yaw_deg: -0.22031424121443277
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -5.007754902928773
  dy_mm: -0.03923331874620223
  yaw_deg: 0.6914086558199362
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -1.1067372676182683
  dy_mm: -15.56885234312805
  yaw_deg: -0.7513957928228541
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 12.002222615760378
  dy_mm: -3.3222327566098313
  yaw_deg: 0.2203107534653432
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 16.597140136757403
  dy_mm: 18.988236153608
  yaw_deg: 0.07045624464658426
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 16.823575404790002
  dy_mm: -0.8979270756927258
  yaw_deg: -0.7125351572784665
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 8.516942352154778
  dy_mm: 11.99925264481963
  yaw_deg: 0.7028097743357424
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -2.6507608411296024
  dy_mm: 8.253676850910667
  yaw_deg: 0.38275175523965344
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -11.172260045561824
  dy_mm: -1.2621114768038035
  yaw_deg: -0.18225148708404398
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.1647378995749975
  dy_mm: 14.715698563886587
  yaw_deg: -0.7019276829324914
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -14.1383465851114
  dy_mm: 9.162211305511532
  yaw_deg: 0.7125351844971198
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -6.069678819854036
  dy_mm: -11.536953606313105
  yaw_deg: -1.1350102878664647
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 8.298924954719414
  dy_mm: -7.587236396780143
  yaw_deg: 0.1817593761881944
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 6.998080028813395
  dy_mm: 5.118504256389379
  yaw_deg: -0.38257535702449685
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 5.550971727731362
  dy_mm: 5.375720513177759
  yaw_deg: -0.9514296453771599
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 3.252135949399164
  dy_mm: 17.526020263382303
  yaw_deg: -3.8752453699562306
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -20.980575152449422
  dy_mm: 1.334739501396096
  yaw_deg: -2.9420461156491444
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -10.468860130304476
  dy_mm: -23.71065689737474
  yaw_deg: -2.5699139134442426
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 7.67050346604514
  dy_mm: 16.09040687566525
  yaw_deg: 3.8752456561640676
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -1.331061227008734
  dy_mm: 7.611828551824861
  yaw_deg: 0.9514296410861127
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 13.640178733433617
  dy_mm: -3.2512257172176993
  yaw_deg: -0.9989618115348817
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -5.467289959522754
  dy_mm: -25.33577260576699
  yaw_deg: 2.5699136615211664
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 17.758177227816105
  dy_mm: -11.252240743555692
  yaw_deg: 2.942045345051141
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 12.403809518775827
  dy_mm: 0.15279177459348808
  yaw_deg: -0.3687348197872532
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 6.8979408149031425
  dy_mm: 18.554313605709737
  yaw_deg: 5.427071332229067
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -8.677489940766131
  dy_mm: 23.14922800650661
  yaw_deg: 0.20489576723472883
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -11.124598371550771
  dy_mm: 15.369085921220893
  yaw_deg: -0.6620016073902091
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -3.746279821780492
  dy_mm: 1.5813152394215453
  yaw_deg: -5.082448618955072
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 5.5335135297563
  dy_mm: 15.304370354461348
  yaw_deg: 0.4139979740480998
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -5.162462320361745
  dy_mm: 2.348585301736711
  yaw_deg: 0.43629971547621804
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: 0.11957473229987806
  dy_mm: -3.145693829189657
  yaw_deg: -1.0186717830214542
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 0.642239998844128
  dy_mm: 0.8638816683359525
  yaw_deg: 1.1967339458578437
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 5.556983487349202
  dy_mm: -1.134373778309063
  yaw_deg: -0.43629971785248717
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 4.51897668295529
  dy_mm: 15.634013332774725
  yaw_deg: -0.41399798070346105
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -9.945083945871517
  dy_mm: 7.414387475300015
  yaw_deg: 0.3687348100316924
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -0.01180619122905685
  dy_mm: 1.076394160630978
  yaw_deg: -1.1967339416730618
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: -1.9457304167099498
  dy_mm: -2.47463547103452
  yaw_deg: 1.018671778081816
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -6.999115707455162
  dy_mm: 7.80026834440264
  yaw_deg: 1.6356505100591399
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: 3.5674015404884205
  dy_mm: -3.046222221681796
  yaw_deg: -1.8510921393275224
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: 0.8945117058394695
  dy_mm: -19.565580011258266
  yaw_deg: 4.809531115939965
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: -4.676436897952636
  dy_mm: -0.36774098762146623
  yaw_deg: 1.8510339997584448
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 10.247286311560332
  dy_mm: 2.1965726973520607
  yaw_deg: -1.6356504947429034
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: 5.325408446487989
  dy_mm: 19.065267670815047
  yaw_deg: -5.427072992167291
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -8.765223993794455
  dy_mm: -0.08324829661781727
  yaw_deg: -0.5413037843062622
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -7.502721821733483
  dy_mm: -14.94906237485598
  yaw_deg: -2.3072113182163103
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 4.2036524792557115
  dy_mm: -11.2793127263134
  yaw_deg: -1.0302851131583821
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 15.79280779094643
  dy_mm: 5.645175727051685
  yaw_deg: -1.2914531855858473
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -2.7170089487489064
  dy_mm: -16.504034670769002
  yaw_deg: 2.307211331352951
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 7.042283058789538
  dy_mm: -5.219418725453464
  yaw_deg: 0.5413037795761251
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 20.627011635730106
  dy_mm: 13.627618284041024
  yaw_deg: -0.20489576567886608
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -9.458498869196095
  dy_mm: 13.849822557211152
  yaw_deg: 1.2914531663151658
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -10.030640046542912
  dy_mm: -6.654310683498393
  yaw_deg: 1.0302851099393162
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -6.399265759521155
  dy_mm: 1.392625412603791
  yaw_deg: -0.6217531761525136
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -2.4108156244370136
  dy_mm: -18.806609569269515
  yaw_deg: -0.8921193883078609
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 15.10761177681262
  dy_mm: -6.425676660353263
  yaw_deg: 0.4151176506364364
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 13.553673502963099
  dy_mm: 16.051199237314698
  yaw_deg: -0.2898001639604199
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -9.103855132790006
  dy_mm: -16.63190330767855
  yaw_deg: 0.8921184188915965
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 5.995679418154983
  dy_mm: -2.6347363987165195
  yaw_deg: 0.621753175926215
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 18.031053317443998
  dy_mm: 5.896813278148926
  yaw_deg: 0.6612839819233255
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -1.5252059524016006
  dy_mm: 20.94316705065505
  yaw_deg: 0.2906730422367896
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -15.999206335236913
  dy_mm: 3.681618542782214
  yaw_deg: -0.4150847366899544
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: -1.8851071980810477
  dy_mm: -10.769660787028508
  yaw_deg: 0.12099891717524228
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 7.405327527691449
  dy_mm: 1.5465043242743464
  yaw_deg: 3.0684273709981023
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: -6.492102916755426
  dy_mm: 2.9462573861350143
  yaw_deg: 1.5297492562287374
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: 1.4367913663592446
  dy_mm: 0.2630505674937855
  yaw_deg: 1.20220320385679
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -5.082021236663866
  dy_mm: 5.603890217501273
  yaw_deg: -3.068427377708779
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -4.805164183009763
  dy_mm: -9.820876924221842
  yaw_deg: -0.12099898579298363
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 3.9600144915603908
  dy_mm: -0.9228891230279755
  yaw_deg: 5.082487544948059
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: -1.0077710687621582
  dy_mm: 1.0573370923747487
  yaw_deg: -1.2022032977725325
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: 6.983988163259671
  dy_mm: -1.4323900415459372
  yaw_deg: -1.529749264831341
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 10.116749511455865
  dy_mm: 13.7835915320999
  yaw_deg: 0.06647740965889377
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -1.9609956902921004
  dy_mm: 16.41038884555498
  yaw_deg: 0.6102468477313947
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -12.73477457220793
  dy_mm: 10.289060968015947
  yaw_deg: 0.9422901301142411
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -6.470306142254199
  dy_mm: 11.894328104135274
  yaw_deg: -0.8258857399386648
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -4.849748362030482
  dy_mm: -1.0453567618654942
  yaw_deg: -0.21310752403367186
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: -0.2333350912043753
  dy_mm: -14.3809353392104
  yaw_deg: -0.30548142861132027
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 11.63790020773287
  dy_mm: -4.692972871690051
  yaw_deg: 1.0740542141028946
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 3.30908348506812
  dy_mm: -3.6963219817858124
  yaw_deg: 0.21310753117106596
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 12.226856266862004
  dy_mm: 5.820118825508167
  yaw_deg: 0.8259572521552313
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: -0.08249041812944462
  dy_mm: 17.097542714373546
  yaw_deg: -0.06638039728815133
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -12.173612896941727
  dy_mm: 3.0438458109993567
  yaw_deg: -1.0740686941709752
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -8.264128645985293
  dy_mm: -11.771582815029284
  yaw_deg: 0.30548831981136443
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -20.177276262114894
  dy_mm: 9.567986068788207
  yaw_deg: 0.9284210013365101
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -7.9392963443757285
  dy_mm: -14.925861456063146
  yaw_deg: 1.6159279625782546
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 11.291604001292157
  dy_mm: 1.5232396949628701
  yaw_deg: -1.4471606062586975
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 17.669896343001106
  dy_mm: 9.93732761205634
  yaw_deg: 1.8843159744589186
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -2.350201108412849
  dy_mm: -16.741880658327972
  yaw_deg: -1.615928864252962
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 11.232266955701196
  dy_mm: 12.123638421283419
  yaw_deg: -0.6102468711788795
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -8.449377297551738
  dy_mm: 18.424015919880567
  yaw_deg: -1.8830556980543753
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -8.239763190649688
  dy_mm: 7.869364824561591
  yaw_deg: 1.447161262294078
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -10.61177560025434
  dy_mm: -16.070625090663263
  yaw_deg: -0.3164616768450721
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 10.247461831410405
  dy_mm: -14.57668221077122
  yaw_deg: 2.3638335636073826
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 19.151519339998607
  dy_mm: 3.1083553270895363
  yaw_deg: 1.3962020318658204
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 4.625145655341338
  dy_mm: 21.043465205849298
  yaw_deg: 1.6425457198999676
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -16.858329610636602
  dy_mm: -5.769476706117215
  yaw_deg: -2.3638335602471185
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: -0.8609650403849485
  dy_mm: -19.238852539703057
  yaw_deg: 0.31645988580557866
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 16.350407399485924
  dy_mm: 0.8387124146772744
  yaw_deg: -0.9422901201151586
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 8.627217247428034
  dy_mm: 19.743113674267285
  yaw_deg: -1.6425457481425183
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -13.666920743003896
  dy_mm: 13.771713598456301
  yaw_deg: -1.396212144677106
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
