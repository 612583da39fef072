source: 'studies/results/robustness/no-lunge/primitives.yaml chosen again in world
  leg0_limp by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 21.62484468784888
  dy_mm: 0.2922743162885303
  yaw_deg: 5.545126179420096
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 16.13432111430454
  dy_mm: 16.29089046878503
  yaw_deg: -0.6126949967430558
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -4.4097359991677205
  dy_mm: 19.278019056654973
  yaw_deg: -3.0144984075052355
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -12.102086798615908
  dy_mm: 5.919571584213145
  yaw_deg: 0.015723503037242736
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -18.32110254670192
  dy_mm: -0.01268477014820063
  yaw_deg: 2.2485330132157886
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -12.102093612884758
  dy_mm: -5.919573780475941
  yaw_deg: -0.01572404499732252
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -4.410250017149362
  dy_mm: -19.278660363039435
  yaw_deg: 3.0144717600740023
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 16.347422604792683
  dy_mm: -16.168992482626056
  yaw_deg: 0.4968171735230935
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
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
  dx_mm: 15.864342661078446
  dy_mm: 1.4287660881242688
  yaw_deg: -0.3842064767387239
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 6.867176497018769
  dy_mm: -5.203182973202885
  yaw_deg: -1.350800263484017
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 5.296355026586822
  dy_mm: 11.014350809260016
  yaw_deg: -0.42650156382549287
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: 1.7623884711117022
  dy_mm: 0.17554887027991228
  yaw_deg: -1.2742435726985692
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -8.445721240792597
  dy_mm: 1.6777397710481792
  yaw_deg: -0.1399407001689182
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -0.8935774921730719
  dy_mm: 1.0469913888567959
  yaw_deg: 1.1350317000570427
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 5.296355033464748
  dy_mm: -11.01435088103213
  yaw_deg: 0.42650152563865107
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 8.493069969145392
  dy_mm: 5.578853048549851
  yaw_deg: 1.4897899396862653
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 2.6505183543272883
  dy_mm: 1.5820400401535581
  yaw_deg: -1.4358185994471953
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -1.7743691766744805
  dy_mm: -0.8324759177578314
  yaw_deg: 1.3841235229239042
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -0.4068136654638327
  dy_mm: -3.294040076799611
  yaw_deg: -2.0579418766586093
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 4.7640535335465195
  dy_mm: -7.046014294767712
  yaw_deg: -0.41485553411454296
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 15.864342640528426
  dy_mm: -1.4287661012037742
  yaw_deg: 0.3842064808393322
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 4.764053518822692
  dy_mm: 7.046014255364842
  yaw_deg: 0.41485552651754454
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -0.4068136733232248
  dy_mm: 3.2940400722272827
  yaw_deg: 2.0579418734626254
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -1.7743691698795778
  dy_mm: 0.832475920103957
  yaw_deg: -1.3841235177402722
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 2.650518349720473
  dy_mm: -1.5820400474971321
  yaw_deg: 1.4358186004199642
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: 3.3873255152770936
  dy_mm: -4.575542627957023
  yaw_deg: -1.272919686808438
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -16.395589819576045
  dy_mm: 0.4813553099216507
  yaw_deg: 2.469410479981472
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 6.86717649945709
  dy_mm: 5.203182982046509
  yaw_deg: 1.350800264410939
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 21.612644713729708
  dy_mm: -0.2609122727915395
  yaw_deg: -5.546677605668874
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -16.395259335318826
  dy_mm: -0.4811874283019142
  yaw_deg: -2.4693882114159154
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: 3.3873134550788047
  dy_mm: 4.575360141183429
  yaw_deg: 1.2728970402615123
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -16.986239604805434
  dy_mm: 5.155158520535392
  yaw_deg: 0.013745242574930636
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -3.6259655798259134
  dy_mm: -6.517524691520018
  yaw_deg: 1.300032275800816
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 6.766859753288248
  dy_mm: -6.642081600983227
  yaw_deg: -1.3694147431118031
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 10.232873395081306
  dy_mm: 4.889943043699158
  yaw_deg: -0.1798490544728823
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 5.296355033464748
  dy_mm: -11.01435088103213
  yaw_deg: 0.42650152563865107
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 10.233663740943808
  dy_mm: -4.890775324628773
  yaw_deg: 0.1794755312372308
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 6.7660283768571325
  dy_mm: 6.640941416855883
  yaw_deg: 1.3693181511188977
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -3.6266337323852147
  dy_mm: 6.517867023278978
  yaw_deg: -1.30021829396971
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -16.986240759233674
  dy_mm: -5.155157557311665
  yaw_deg: -0.013744975761488866
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -10.478398032723351
  dy_mm: -3.5198088392140185
  yaw_deg: -0.4145630894759598
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -0.17095405976171874
  dy_mm: -10.074215114331775
  yaw_deg: 1.391354853466006
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 15.366254688927457
  dy_mm: -10.921995860715676
  yaw_deg: -0.49030654615842123
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 7.077097509781332
  dy_mm: 16.23186864923462
  yaw_deg: -0.37923124370847705
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: 1.7623884791700397
  dy_mm: -0.17554886491323451
  yaw_deg: 1.274243565265435
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 7.07709751029877
  dy_mm: -16.231869273667293
  yaw_deg: 0.3792301450452716
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 15.366297234778958
  dy_mm: 10.921986920161345
  yaw_deg: 0.4903007491936868
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -0.1709539612605841
  dy_mm: 10.074203435905524
  yaw_deg: -1.391353622178356
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -10.478399647646626
  dy_mm: 3.5198100625655715
  yaw_deg: 0.41456331717253825
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: 3.4843373538045066
  dy_mm: -12.346719046327479
  yaw_deg: -0.49853597815858347
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 12.65374630638121
  dy_mm: -9.457132931732435
  yaw_deg: -0.04912705456375957
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: 7.185226283012502
  dy_mm: 8.803992786432499
  yaw_deg: -1.2557839727111881
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -8.445051484512032
  dy_mm: -1.677632158936781
  yaw_deg: 0.13993424460340156
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: 7.18592755394698
  dy_mm: -8.803739923853543
  yaw_deg: 1.2557218323368144
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 12.653778458383982
  dy_mm: 9.45698130074505
  yaw_deg: 0.04916884998084674
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: 3.514826854966802
  dy_mm: 12.366887376889826
  yaw_deg: 0.5142776950336677
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 8.84949072045746
  dy_mm: -17.91258652399756
  yaw_deg: 0.01608698987211313
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 15.552163971086589
  dy_mm: 12.173457376414163
  yaw_deg: 0.565095452648537
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -0.4227736967335899
  dy_mm: 9.98278214566831
  yaw_deg: -1.95913011171824
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -0.8935775060495965
  dy_mm: -1.046991370053389
  yaw_deg: -1.135031709385177
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -0.42282630813145833
  dy_mm: -9.98277670071224
  yaw_deg: 1.9591379459649674
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 15.552163961199447
  dy_mm: -12.173457385798224
  yaw_deg: -0.5650954509950489
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 8.848878011648418
  dy_mm: 17.912354881847612
  yaw_deg: -0.015942852932125978
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 10.233663740943808
  dy_mm: -4.890775324628773
  yaw_deg: 0.1794755312372308
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 6.7660283768571325
  dy_mm: 6.640941416855883
  yaw_deg: 1.3693181511188977
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -3.6266337323852147
  dy_mm: 6.517867023278978
  yaw_deg: -1.30021829396971
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -16.986240759233674
  dy_mm: -5.155157557311665
  yaw_deg: -0.013744975761488866
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 5.296355026586822
  dy_mm: 11.014350809260016
  yaw_deg: -0.42650156382549287
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -16.986239604805434
  dy_mm: 5.155158520535392
  yaw_deg: 0.013745242574930636
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -3.6259655798259134
  dy_mm: -6.517524691520018
  yaw_deg: 1.300032275800816
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 6.766859753288248
  dy_mm: -6.642081600983227
  yaw_deg: -1.3694147431118031
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 10.232873395081306
  dy_mm: 4.889943043699158
  yaw_deg: -0.1798490544728823
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 16.55805586818373
  dy_mm: -0.7419202103554249
  yaw_deg: -4.4105154736227234
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -2.8728284185122073
  dy_mm: 18.732502013759678
  yaw_deg: -3.8295235077137617
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -18.32109581025999
  dy_mm: 0.012687125358232798
  yaw_deg: -2.2485349197154036
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: 5.1227261955468775
  dy_mm: 7.649581492821671
  yaw_deg: 1.238024417024921
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 8.493069957117978
  dy_mm: -5.578853040078481
  yaw_deg: -1.489789937432711
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: 5.122750481072787
  dy_mm: -7.649557653964916
  yaw_deg: -1.2380233814525874
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -2.8728429011730916
  dy_mm: -18.73249289043396
  yaw_deg: 3.8295279250746583
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 16.55805111884296
  dy_mm: 0.7419187484511856
  yaw_deg: 4.410514126003529
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
