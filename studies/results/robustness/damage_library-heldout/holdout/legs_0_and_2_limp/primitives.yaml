source: 'studies/results/robustness/primitives.yaml chosen again in world
  legs_0_and_2_limp by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 11.320207900355934
  dy_mm: -0.6126645008804403
  yaw_deg: 4.3409130757079275
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 8.660844862148995
  dy_mm: 14.769424587668837
  yaw_deg: 2.400902387032257
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: 1.6744793377067828
  dy_mm: 17.03943227732139
  yaw_deg: -2.400902353231624
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -9.518174886368264
  dy_mm: 6.158184309761488
  yaw_deg: -4.340846151536466
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -10.685591943248374
  dy_mm: 0.29793009263462256
  yaw_deg: 0.5807383022117851
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -11.525167498251545
  dy_mm: -6.039200513735887
  yaw_deg: 0.6797713439361889
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 2.6351170165801623
  dy_mm: -10.54526369832228
  yaw_deg: -1.331512427872601
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 12.878624033834683
  dy_mm: -16.51153071850837
  yaw_deg: -2.5167155420283076
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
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
  dx_mm: 2.5654418705753734
  dy_mm: 4.218333039983101
  yaw_deg: -1.123703664853458
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 1.755741219922471
  dy_mm: -1.992746733282869
  yaw_deg: -0.4839336176064581
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 1.161761579610276
  dy_mm: 8.203823176913541
  yaw_deg: -1.5126225832448323
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: 1.4789544574116347
  dy_mm: 4.141915849957941
  yaw_deg: -2.392443201658863
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -9.357804881149237
  dy_mm: -3.984984540819603
  yaw_deg: 0.22954946466092416
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: 0.09055003299516429
  dy_mm: 7.651692304303497
  yaw_deg: -1.1242654716924776
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 1.165934298285407
  dy_mm: -0.4441770000690489
  yaw_deg: -0.9133778824304077
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 3.6459301401552633
  dy_mm: 6.631140689743798
  yaw_deg: -0.41157967200312423
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 1.3926297084064216
  dy_mm: 2.2641946235850834
  yaw_deg: -0.1149099207857425
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -1.1498224807173894
  dy_mm: 2.1624980528562476
  yaw_deg: 1.149221386713244
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: 0.0945222983292796
  dy_mm: 1.6217203690176585
  yaw_deg: -1.3830975036933062
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 4.733992335036638
  dy_mm: 3.4555222381923985
  yaw_deg: 1.4033826138162562
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 2.201310274783535
  dy_mm: 1.0736489857552165
  yaw_deg: -1.14922141602447
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 0.20419811829346424
  dy_mm: 2.6503376906211393
  yaw_deg: 0.1149098113180729
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: 0.4039874877438559
  dy_mm: 4.920632278391272
  yaw_deg: 1.1237036755367469
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -1.7987759893549193
  dy_mm: 5.57814791127746
  yaw_deg: -1.403382615520626
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 0.8767530024676768
  dy_mm: 1.3675580264048766
  yaw_deg: 1.3830974668142952
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: 1.1423034904653186
  dy_mm: -1.4438178309107703
  yaw_deg: -0.2609224401237674
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -1.077059203125391
  dy_mm: 7.99276527227014
  yaw_deg: -0.07303560830414582
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -0.6341779679655062
  dy_mm: 4.5810517062243195
  yaw_deg: -0.09880573797401604
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 5.569388731936977
  dy_mm: 5.833203455766373
  yaw_deg: 0.07303562038324612
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -1.7618674045982265
  dy_mm: -0.49265672084085355
  yaw_deg: 0.2580013033225055
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -2.591732112600104
  dy_mm: -0.5801673218419078
  yaw_deg: 0.4839336665939468
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: 3.196245569831128
  dy_mm: 3.3223834272534534
  yaw_deg: 0.09744785054131874
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -6.242488984972553
  dy_mm: 0.6268964239034448
  yaw_deg: 0.27268668868742796
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -1.204341343276695
  dy_mm: 0.32597224084104404
  yaw_deg: 0.9133778843309923
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -0.5059774872633525
  dy_mm: -7.753702941002
  yaw_deg: -0.5169966474302436
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 4.8583379725482905
  dy_mm: 4.005917895405247
  yaw_deg: 3.175615258792105
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 1.165934298285407
  dy_mm: -0.4441770000690489
  yaw_deg: -0.9133778824304077
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 5.418760066903366
  dy_mm: -3.162073181038944
  yaw_deg: -0.27268665610721243
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 3.8821975067650403
  dy_mm: 7.319899950154514
  yaw_deg: 1.5126220601179146
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -1.5781229924771223
  dy_mm: 6.09834343631427
  yaw_deg: -3.1809455108722435
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -4.148168390137705
  dy_mm: -6.570283574499863
  yaw_deg: 0.5169966854080048
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -20.124260350115797
  dy_mm: -5.788243541081222
  yaw_deg: 2.516715527993603
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 4.251958522079874
  dy_mm: 6.533338792478078
  yaw_deg: 0.8932297709591692
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 3.9702799718606396
  dy_mm: -4.3658611138503
  yaw_deg: 1.3650065468735813
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 9.285583722069287
  dy_mm: 13.944120334629023
  yaw_deg: 2.1738562052306394
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: 0.40029337627031214
  dy_mm: 7.784820662106046
  yaw_deg: -0.8932297870146582
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 1.2380589679621483
  dy_mm: 4.220188080179888
  yaw_deg: 2.3924432458312754
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 0.6839476683692243
  dy_mm: 16.738952219836996
  yaw_deg: -2.173855144933468
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -5.77821295418782
  dy_mm: -1.198383850215897
  yaw_deg: -1.365006556159433
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -1.52325922804391
  dy_mm: -4.167101986202573
  yaw_deg: -0.932910069958854
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 0.7259265168356155
  dy_mm: -9.812148450689634
  yaw_deg: 0.9924047915355194
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 11.494021836509784
  dy_mm: 10.224426165122697
  yaw_deg: 4.2421611668965635
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: 0.4223230245291506
  dy_mm: 8.228353861176462
  yaw_deg: -1.5397635458662922
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -6.352169713951453
  dy_mm: -7.504310954737769
  yaw_deg: -0.9919642275830918
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -1.2170185140476728
  dy_mm: -4.266605587487922
  yaw_deg: 0.9329100676408689
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 5.554256453424319
  dy_mm: -9.007750381933313
  yaw_deg: -0.15929645808773701
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 4.494905224536852
  dy_mm: 6.905407571704779
  yaw_deg: 1.5396041133033211
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -3.2890920098987886
  dy_mm: 15.02775099241164
  yaw_deg: -4.242161075426794
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 12.173331558623083
  dy_mm: -15.926766881579056
  yaw_deg: -3.03674236144559
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 1.7072089548358826
  dy_mm: 4.006145753832746
  yaw_deg: 1.9919240735509565
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 0.588541122720081
  dy_mm: 16.176779033936423
  yaw_deg: -2.3897125062178404
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -5.458534360345645
  dy_mm: -2.2682045664974546
  yaw_deg: -1.2925207126538192
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: 0.9735926926308544
  dy_mm: 4.244511797058323
  yaw_deg: -1.9919241211541105
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -19.209950507458004
  dy_mm: -5.729720100502242
  yaw_deg: 3.036742370279147
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 4.4242952738296095
  dy_mm: 6.24357307665133
  yaw_deg: 1.124265459547273
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 3.082829831529959
  dy_mm: -5.043462262427816
  yaw_deg: 1.292520766779523
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 9.032313468439002
  dy_mm: 13.433193693564396
  yaw_deg: 2.389707088806804
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 5.418760066903366
  dy_mm: -3.162073181038944
  yaw_deg: -0.27268665610721243
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 3.8821975067650403
  dy_mm: 7.319899950154514
  yaw_deg: 1.5126220601179146
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -1.5781229924771223
  dy_mm: 6.09834343631427
  yaw_deg: -3.1809455108722435
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -4.148168390137705
  dy_mm: -6.570283574499863
  yaw_deg: 0.5169966854080048
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 1.161761579610276
  dy_mm: 8.203823176913541
  yaw_deg: -1.5126225832448323
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -6.242488984972553
  dy_mm: 0.6268964239034448
  yaw_deg: 0.27268668868742796
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -1.204341343276695
  dy_mm: 0.32597224084104404
  yaw_deg: 0.9133778843309923
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -0.5059774872633525
  dy_mm: -7.753702941002
  yaw_deg: -0.5169966474302436
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 4.8583379725482905
  dy_mm: 4.005917895405247
  yaw_deg: 3.175615258792105
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 1.2047516789670596
  dy_mm: 2.2890732549102135
  yaw_deg: -0.5768288818734049
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -0.8040406021540762
  dy_mm: -0.8089116106822578
  yaw_deg: -0.0015720665910872178
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -7.751189408488633
  dy_mm: 4.812223940936827
  yaw_deg: -3.1752172411800696
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: 2.9871113896926156
  dy_mm: 4.912519979649832
  yaw_deg: 0.19233572450916414
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 0.17501586347171694
  dy_mm: -1.1270261669858834
  yaw_deg: 0.0015721457775811354
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: 0.3708342480937662
  dy_mm: 2.5600232589627128
  yaw_deg: 0.5768249535880473
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 0.9480672176490146
  dy_mm: 7.507729472235592
  yaw_deg: 0.4115796701378974
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 0.47087927214110215
  dy_mm: 5.730090018870902
  yaw_deg: -0.19233597192955593
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 9.09939742120569
  dy_mm: -0.6628664817416651
  yaw_deg: 3.1752171887329212
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 0.8987613155241958
  dy_mm: -0.2084655772976475
  yaw_deg: -1.0238411082165721
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 0.04884999668526979
  dy_mm: -2.032445854814348
  yaw_deg: -0.3219290111912265
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: 2.4990160854715393
  dy_mm: 7.6308711235591815
  yaw_deg: 0.28312215439312405
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: 2.0219221311224245
  dy_mm: 0.9871858539249392
  yaw_deg: -4.632151292305352
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -5.506946597706643
  dy_mm: -7.493058945793403
  yaw_deg: -0.17336429453057134
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 2.1754286645582424
  dy_mm: 0.032475946367974684
  yaw_deg: -0.8650584905775665
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: 2.5735006781834175
  dy_mm: 6.590696466523768
  yaw_deg: 0.8228827771110336
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -1.0886441655676469
  dy_mm: 2.71079826553985
  yaw_deg: -0.928008382806176
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 2.8531841223954078
  dy_mm: 1.2243413389502247
  yaw_deg: 1.240147650767759
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 1.7919078604274583
  dy_mm: 6.844651336515734
  yaw_deg: -0.8228827846731214
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: -1.7408693690404955
  dy_mm: 1.3050089567478516
  yaw_deg: 0.8650557148323039
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -0.84964619324777
  dy_mm: 0.3596263918198734
  yaw_deg: 1.023841111510674
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -1.5886246223455853
  dy_mm: 2.667572599272569
  yaw_deg: -1.2401476523681727
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 2.4740988782026694
  dy_mm: 1.5531927797780303
  yaw_deg: 0.9280083274563169
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -2.1485849811053064
  dy_mm: 0.3542512221987648
  yaw_deg: 0.22910815324756728
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -4.8158878202480135
  dy_mm: -0.2236806771879839
  yaw_deg: -0.23266909380417305
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -3.0883280985326884
  dy_mm: -3.1958418490228695
  yaw_deg: 0.6673248248948459
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 10.755137463458457
  dy_mm: 7.979446351492716
  yaw_deg: 5.847230558981197
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 3.7646587137527723
  dy_mm: -3.0116693403385435
  yaw_deg: 0.23266910458086254
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 1.9462944397605744
  dy_mm: -0.97653695478086
  yaw_deg: -0.22906955203608237
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: -1.234161811591226
  dy_mm: -1.6155698333516706
  yaw_deg: 0.32192893990037835
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -4.010889644088915
  dy_mm: 12.777180131144245
  yaw_deg: -5.8471984501595315
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: 0.6200803496725655
  dy_mm: -4.400761530015783
  yaw_deg: -0.6673217978394178
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -9.88820085063626
  dy_mm: -5.169012263892353
  yaw_deg: -0.8596818741551087
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -4.156752749232304
  dy_mm: 2.285833844542866
  yaw_deg: 0.2634539076725293
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 8.819928960796823
  dy_mm: -6.039781007015916
  yaw_deg: -0.5807381820624582
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 10.61066616238598
  dy_mm: 8.982270559209649
  yaw_deg: 0.2723550068800113
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: 4.706462921222322
  dy_mm: -0.5939996321395852
  yaw_deg: -0.2634539225174374
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 4.961453599393696
  dy_mm: -9.99395778655081
  yaw_deg: 0.8596818367249253
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 2.463567070488724
  dy_mm: 7.642389179376629
  yaw_deg: -0.283122141027536
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -3.3045634968042803
  dy_mm: 13.503602610194605
  yaw_deg: -0.2723550282761565
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -16.54659527662238
  dy_mm: -7.892808498771085
  yaw_deg: 1.725373904257935
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -1.8601623132863057
  dy_mm: 1.5540883967271544
  yaw_deg: 0.2095079844493054
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 8.023261166630661
  dy_mm: -2.2715924913905376
  yaw_deg: 0.32984630051510316
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 9.449117248603812
  dy_mm: 12.371107287958157
  yaw_deg: 2.8576019807225737
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: 2.418373032768694
  dy_mm: 0.16390786520242054
  yaw_deg: -0.2095080169459338
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 8.747201073355116
  dy_mm: -16.111261272226457
  yaw_deg: -1.7253739861875217
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: -1.0555156056535235
  dy_mm: 1.987105656046161
  yaw_deg: 4.632152224986299
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -0.3729153334790012
  dy_mm: 15.562495421214056
  yaw_deg: -2.8575976205405595
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -7.826163788872986
  dy_mm: 2.878197753275305
  yaw_deg: -0.32984626185714505
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 0.8637259508501994
  dy_mm: 2.991857989183071
  yaw_deg: -0.154642440809209
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 2.711582869467154
  dy_mm: 4.579056252972526
  yaw_deg: 3.6199623260907403
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -3.9447808552780996
  dy_mm: -2.6144920141778236
  yaw_deg: 0.4135166863275435
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: 0.498034248123847
  dy_mm: 5.298305536038626
  yaw_deg: -3.6199964746387225
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: 1.0598062632733463
  dy_mm: 2.9281371407802466
  yaw_deg: 0.1546466984057223
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 0.05090442729444278
  dy_mm: -9.298911769854795
  yaw_deg: 0.17336440208954418
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 1.65463513722004
  dy_mm: -4.433852792956079
  yaw_deg: -0.4135167573945348
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: -8.33020463135186
  dy_mm: -6.982414451034942
  yaw_deg: 1.3315123990499713
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 7.19227136596417
  dy_mm: 11.402436533018108
  yaw_deg: 2.6040375253101113
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -3.5101690074617338
  dy_mm: -6.061095307975843
  yaw_deg: -1.681412177181146
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: 2.2528365787301827
  dy_mm: -2.2494993132904884
  yaw_deg: -0.07358421233309276
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 1.3809885186792368
  dy_mm: 2.7587095557516887
  yaw_deg: 0.6546898738779623
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 2.987933269098402
  dy_mm: -2.5055956744961154
  yaw_deg: -0.27734796640678755
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 5.774304999476503
  dy_mm: -11.66013938962027
  yaw_deg: -0.6797715326288128
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: -3.1448057429083063
  dy_mm: -0.49569896538804936
  yaw_deg: 0.07358418623668155
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 0.883803144886876
  dy_mm: 13.452297419265621
  yaw_deg: -2.603933600753119
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -3.890042925020222
  dy_mm: -0.27080575325518486
  yaw_deg: 0.27734823364231825
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: 0.5042854613827009
  dy_mm: 3.0435674853251533
  yaw_deg: -0.6546898845907618
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -3.18090756539137
  dy_mm: -2.2233918680287914
  yaw_deg: -0.49063304491549076
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -0.8755954227926048
  dy_mm: -2.888437141180839
  yaw_deg: 0.045686207651209905
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 10.675608164133525
  dy_mm: -16.69582155776237
  yaw_deg: -0.06573459172357068
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 4.231030328940072
  dy_mm: 6.790078163284694
  yaw_deg: 1.5397828294633662
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -0.9894093219843447
  dy_mm: -2.851456783093415
  yaw_deg: -0.04568622031470773
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 1.2654542917131224
  dy_mm: -3.6716599986698473
  yaw_deg: 0.4915360034152888
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: 0.5681333704379244
  dy_mm: 7.9802260146371315
  yaw_deg: -1.5397823969998319
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -16.771819558596437
  dy_mm: -7.014527310047775
  yaw_deg: 0.08122916794707485
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: 0.13733203506838954
  dy_mm: 0.24538915826489477
  yaw_deg: 0.7226807951632362
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 3.9615826173954436
  dy_mm: -9.8019451492351
  yaw_deg: -1.2859150508383355
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 12.289722158511555
  dy_mm: 9.269104647006365
  yaw_deg: 5.457423197869026
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 2.0494899786050382
  dy_mm: 9.859721411030861
  yaw_deg: -2.3480021516094918
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -8.966314168003617
  dy_mm: -5.601556516328673
  yaw_deg: 1.2859738448552602
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 0.03313218079376908
  dy_mm: 0.27924574714123507
  yaw_deg: -0.722680799060015
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: -0.7340726914292339
  dy_mm: -6.968012878251374
  yaw_deg: 1.6842091967350878
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 4.137325195742686
  dy_mm: 9.181342137899101
  yaw_deg: 2.3480018593997674
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -4.494347252419756
  dy_mm: 14.722577096156606
  yaw_deg: -5.457419609105031
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
