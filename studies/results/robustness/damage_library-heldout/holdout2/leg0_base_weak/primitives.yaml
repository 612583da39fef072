source: 'studies/results/robustness/primitives.yaml chosen again in world
  leg0_base_weak by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 23.720941683832237
  dy_mm: 4.773556611098879
  yaw_deg: -4.818251026778542
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 19.665056467003748
  dy_mm: 14.957184473153312
  yaw_deg: 0.4680483357919445
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: 2.9007364106449955
  dy_mm: 21.988612009790465
  yaw_deg: 0.8064173228445369
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -9.884601392435641
  dy_mm: 14.60543530147632
  yaw_deg: -2.465566100470801
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -26.2947122782399
  dy_mm: -3.0165836318823347
  yaw_deg: 2.909886246631931
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -9.88461257094829
  dy_mm: -14.605439886366032
  yaw_deg: 2.465570942301356
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: 2.900736282551666
  dy_mm: -21.988605416993877
  yaw_deg: -0.8064170649879556
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 19.66505645661778
  dy_mm: -14.957184462711215
  yaw_deg: -0.4680483335376185
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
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
  dx_mm: 19.13425373065305
  dy_mm: -0.04640164335423537
  yaw_deg: -1.1274818029021008
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 7.018762078343305
  dy_mm: 2.2647518805905498
  yaw_deg: 0.8531860721828742
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 4.22763728090396
  dy_mm: 14.318144760100719
  yaw_deg: -0.3510663461447223
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: 0.9741130326579774
  dy_mm: 5.022809007576451
  yaw_deg: 0.47713805118927116
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -18.082668406883975
  dy_mm: 0.35118661630691306
  yaw_deg: -0.8013088162528144
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -1.621290782243235
  dy_mm: -5.101874298193293
  yaw_deg: -0.3915111288305566
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 4.227637285723182
  dy_mm: -14.318144763164007
  yaw_deg: 0.3510663433390009
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 7.885988799813454
  dy_mm: -3.7998959189863646
  yaw_deg: -0.9194025819057087
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 4.92770723493067
  dy_mm: 17.884053856067275
  yaw_deg: -1.2386188472780226
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -5.950983928853005
  dy_mm: -1.3533969245889916
  yaw_deg: -1.0759480099715337
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -6.145602892051461
  dy_mm: -1.0417281094028765
  yaw_deg: -0.5205224241553241
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 5.2169740029799465
  dy_mm: -13.861984106732315
  yaw_deg: -0.40006059323586063
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 19.134253735678396
  dy_mm: 0.04640161332044451
  yaw_deg: 1.1274818089256509
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 5.216974006626858
  dy_mm: 13.861984106668476
  yaw_deg: 0.4000605898300531
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -6.145602896782663
  dy_mm: 1.0417281084303076
  yaw_deg: 0.5205224211769655
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -5.950983920622717
  dy_mm: 1.3533969173401856
  yaw_deg: 1.075948009411309
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 4.92770724755975
  dy_mm: -17.8840538877849
  yaw_deg: 1.2386188494293298
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -0.31071786553502023
  dy_mm: -6.609615072825908
  yaw_deg: -0.7600370707435699
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -22.99360153677471
  dy_mm: -3.004329848252332
  yaw_deg: 3.3532420130317018
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -6.9246878434988925
  dy_mm: -19.47324032497081
  yaw_deg: 2.671960242195942
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 23.720932238902055
  dy_mm: -4.773551916096583
  yaw_deg: 4.818251282463594
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 7.0187620828103015
  dy_mm: -2.2647518811870433
  yaw_deg: -0.8531860727968612
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -6.9242929934344275
  dy_mm: 19.472764991863677
  yaw_deg: -2.6719459303866357
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -22.99420572826854
  dy_mm: 3.00437686997414
  yaw_deg: -3.3533262229773806
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -0.3214412420686209
  dy_mm: 6.61049619353922
  yaw_deg: 0.7595815706545339
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -13.573340469796056
  dy_mm: 2.526173035767938
  yaw_deg: -1.133459979554435
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -4.157767080635695
  dy_mm: -10.95420810781869
  yaw_deg: 0.7287773141462188
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 6.852735537180687
  dy_mm: -4.384742533767781
  yaw_deg: -1.039735041982009
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 14.018661189592384
  dy_mm: 5.381555976755564
  yaw_deg: -0.7586128692826406
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 4.227637285723182
  dy_mm: -14.318144763164007
  yaw_deg: 0.3510663433390009
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 14.018279655035961
  dy_mm: -5.381743380407982
  yaw_deg: 0.7587381885225535
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 6.852817645154699
  dy_mm: 4.384639667121576
  yaw_deg: 1.0398539208977065
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -4.1578617654505585
  dy_mm: 10.954054053987267
  yaw_deg: -0.7289172874993951
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -13.573519415737508
  dy_mm: -2.5258257860395856
  yaw_deg: 1.1335868383342727
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -18.204695773894763
  dy_mm: -5.358785593567128
  yaw_deg: -0.7269497196117978
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 0.3007944128559286
  dy_mm: -12.859232040313994
  yaw_deg: 0.42174060796775414
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 23.31144494648612
  dy_mm: -8.29955439659745
  yaw_deg: -0.592259895645076
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 7.354660688402143
  dy_mm: 18.47587585694466
  yaw_deg: -0.7841298659112996
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: 0.9741130477796037
  dy_mm: -5.0228089897884995
  yaw_deg: -0.4771380533063104
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 7.354847647832495
  dy_mm: -18.475814852176306
  yaw_deg: 0.7841388755701809
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 23.311562580636565
  dy_mm: 8.299517474390484
  yaw_deg: 0.5922635854740638
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 0.3008046739435908
  dy_mm: 12.859222608045886
  yaw_deg: -0.4217344915303198
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -18.20735721838796
  dy_mm: 5.312996867991709
  yaw_deg: 0.7255640928248761
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: 4.475206204890572
  dy_mm: -16.604669728601444
  yaw_deg: -1.7363912028739668
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 16.10244305393654
  dy_mm: -9.812286744230548
  yaw_deg: -0.7558043632416122
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 14.500115816421882
  dy_mm: 11.257395383728166
  yaw_deg: -1.3426738722148137
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: 6.163390931976025
  dy_mm: 16.097365749408798
  yaw_deg: 0.02261223820037822
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -18.08252176400453
  dy_mm: -0.35131414568819613
  yaw_deg: 0.8012633360618622
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: 6.162961722894186
  dy_mm: -16.097524485328158
  yaw_deg: -0.02249050381159165
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 14.500115876879136
  dy_mm: -11.257400087069236
  yaw_deg: 1.3426713428709567
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 16.10243210457282
  dy_mm: 9.812244645430482
  yaw_deg: 0.7558059156039878
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: 4.4752039563310735
  dy_mm: 16.604661249476855
  yaw_deg: 1.7363881871866622
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 7.974708707714244
  dy_mm: -18.92346522973415
  yaw_deg: 0.5547730679924672
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 22.89280970293352
  dy_mm: 8.700044858234122
  yaw_deg: 0.16444144204300468
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 0.42615497473725983
  dy_mm: 12.253104183655113
  yaw_deg: -0.7854251819665568
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -18.809309223618143
  dy_mm: 7.118970713908174
  yaw_deg: 0.5973805259803453
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -1.6212907999178898
  dy_mm: 5.101874320972442
  yaw_deg: 0.3915111218771429
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -18.811259054730357
  dy_mm: -7.123713942201386
  yaw_deg: -0.59846158538264
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 0.42618405317431185
  dy_mm: -12.253090473428447
  yaw_deg: 0.785422128348195
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 22.892818314303526
  dy_mm: -8.700048383676798
  yaw_deg: -0.16444387282606687
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 7.974734720696615
  dy_mm: 18.923459377006647
  yaw_deg: -0.5547770595782121
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 14.018279655035961
  dy_mm: -5.381743380407982
  yaw_deg: 0.7587381885225535
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 6.852817645154699
  dy_mm: 4.384639667121576
  yaw_deg: 1.0398539208977065
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -4.1578617654505585
  dy_mm: 10.954054053987267
  yaw_deg: -0.7289172874993951
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -13.573519415737508
  dy_mm: -2.5258257860395856
  yaw_deg: 1.1335868383342727
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 4.22763728090396
  dy_mm: 14.318144760100719
  yaw_deg: -0.3510663461447223
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -13.573340469796056
  dy_mm: 2.526173035767938
  yaw_deg: -1.133459979554435
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -4.157767080635695
  dy_mm: -10.95420810781869
  yaw_deg: 0.7287773141462188
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 6.852735537180687
  dy_mm: -4.384742533767781
  yaw_deg: -1.039735041982009
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 14.018661189592384
  dy_mm: 5.381555976755564
  yaw_deg: -0.7586128692826406
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 18.949555347112778
  dy_mm: 3.2456178382156073
  yaw_deg: -4.298619707333579
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -4.409520208784105
  dy_mm: 20.60532444655602
  yaw_deg: -2.964676826100715
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -26.294660655865872
  dy_mm: 3.0165749605326644
  yaw_deg: -2.9098891200547117
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -0.47070885923855943
  dy_mm: 7.904637446924716
  yaw_deg: 0.4151790396115204
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 7.885988798943522
  dy_mm: 3.7998959154500986
  yaw_deg: 0.9194025810528954
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -0.4323525540664762
  dy_mm: -7.880202992816034
  yaw_deg: -0.41679909704565327
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -4.409519665850289
  dy_mm: -20.605319698723846
  yaw_deg: 2.9646809764079682
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 18.949564325566882
  dy_mm: -3.245618427368085
  yaw_deg: 4.298621284674145
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 16.29459607052407
  dy_mm: -0.7394458684552163
  yaw_deg: 0.46436788714027233
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 6.457079105256023
  dy_mm: 8.164982269712457
  yaw_deg: 1.4478027260322994
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -3.5171934369153774
  dy_mm: 7.39089687894315
  yaw_deg: -1.439966330819087
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -0.6974062256098327
  dy_mm: 6.130419494033706
  yaw_deg: -0.9634524954806626
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -11.694143142272093
  dy_mm: -1.5268262104821901
  yaw_deg: 0.0350150029641982
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 2.24042115905975
  dy_mm: 9.614760610732322
  yaw_deg: 0.45688003946941835
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -2.0690531121523046
  dy_mm: -1.3124466871938882
  yaw_deg: -0.637031471856064
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: 0.24186322706598862
  dy_mm: -1.2634572013939966
  yaw_deg: 1.4417401385807032
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 4.433357110062158
  dy_mm: -14.435987754090965
  yaw_deg: -0.2788125531092585
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 16.294596091836105
  dy_mm: 0.7394457996313679
  yaw_deg: -0.4643678749010289
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 4.433357124432808
  dy_mm: 14.435987704521917
  yaw_deg: 0.27881255854545933
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: 0.24186322556596554
  dy_mm: 1.2634571917797968
  yaw_deg: -1.441740140051917
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -2.069053096229013
  dy_mm: 1.3124466856428647
  yaw_deg: 0.6370314728253389
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 2.2404211505467018
  dy_mm: -9.614760624452632
  yaw_deg: -0.45688004070450516
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -2.7366625090736294
  dy_mm: 2.516911914719051
  yaw_deg: 0.07136187452992593
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -19.734168229620334
  dy_mm: -6.56872502840562
  yaw_deg: 5.019202883947198
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -9.409393577691453
  dy_mm: -25.958810396285635
  yaw_deg: 3.3345670783980914
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 21.450299020920852
  dy_mm: -1.3232976618562957
  yaw_deg: 5.752100001802862
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 6.457079095751345
  dy_mm: -8.164982274133845
  yaw_deg: -1.4478027240841933
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 21.450298726205055
  dy_mm: 1.323297978919478
  yaw_deg: -5.752099750426807
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: -9.409296812846703
  dy_mm: 25.95864047312648
  yaw_deg: -3.3345265990276896
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -19.734199717734356
  dy_mm: 6.568718634405908
  yaw_deg: -5.019198156496833
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -2.7363692129307955
  dy_mm: -2.516742069438247
  yaw_deg: -0.07115517483286318
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -17.303862736394954
  dy_mm: 4.182885130381095
  yaw_deg: -2.3218388995546677
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -9.500828031010109
  dy_mm: -6.850843756575864
  yaw_deg: -0.7818321476733934
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 10.03115549625409
  dy_mm: -13.664818899045871
  yaw_deg: -1.084301155419264
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -3.517193423374009
  dy_mm: -7.39089686322535
  yaw_deg: 1.439966332868837
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 10.031155505250592
  dy_mm: 13.664818885255333
  yaw_deg: 1.0843011531616904
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -9.500827979635417
  dy_mm: 6.850843771751229
  yaw_deg: 0.781832142808122
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -17.303862729971904
  dy_mm: -4.182885120370878
  yaw_deg: 2.321838901058263
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -17.55298116819737
  dy_mm: -3.143948285618758
  yaw_deg: -0.751498493441097
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -1.7876167150524593
  dy_mm: -15.372362492770275
  yaw_deg: 0.7368221637718007
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 20.082447503970116
  dy_mm: -7.642432604868608
  yaw_deg: -0.7504014556133809
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 12.364142398356435
  dy_mm: 15.67963063638924
  yaw_deg: -0.7908367456322142
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -0.6974062072932161
  dy_mm: -6.130419477431289
  yaw_deg: 0.9634524929586401
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 12.364498216096365
  dy_mm: -15.679892213155195
  yaw_deg: 0.7908132914693913
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 20.082594528069464
  dy_mm: 7.642798649737159
  yaw_deg: 0.7503651469908628
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -1.7875298198719647
  dy_mm: 15.372373705313809
  yaw_deg: -0.7367597405147354
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -17.552385749868186
  dy_mm: 3.1432820584813346
  yaw_deg: 0.7513726909886824
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 2.4517784144240675
  dy_mm: -6.797653633527727
  yaw_deg: 3.003985893373974
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 1.1171367526509826
  dy_mm: 3.5388044297849612
  yaw_deg: 0.1122041596769167
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 4.952537744935445
  dy_mm: 1.299648630011025
  yaw_deg: 0.897850267530393
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -0.29968853273157303
  dy_mm: 6.734937436310467
  yaw_deg: -5.3866624387319835
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -11.694143180342696
  dy_mm: 1.5268263529250676
  yaw_deg: -0.03501503538199692
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -0.29944043374498386
  dy_mm: -6.734947171765033
  yaw_deg: 5.386702425054461
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 4.952537772337414
  dy_mm: -1.299648648057868
  yaw_deg: -0.8978502640074544
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 1.1171475521104839
  dy_mm: -3.5387904734639903
  yaw_deg: -0.1121973854483172
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: 2.451779919020157
  dy_mm: 6.797650400730317
  yaw_deg: -3.0039855322849975
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 9.537546603646417
  dy_mm: 11.083282989699558
  yaw_deg: 0.13922346077107733
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -16.71172673514549
  dy_mm: 7.85853956886907
  yaw_deg: 0.4661547449655796
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -2.5034878937258265
  dy_mm: 3.5213415189840473
  yaw_deg: -0.5793504576058534
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -14.143716915289042
  dy_mm: -4.159296408719865
  yaw_deg: -0.2986897462174879
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: -0.339946331447586
  dy_mm: -12.208424845030912
  yaw_deg: 1.180747398196058
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 15.230857581499073
  dy_mm: -3.773647233344066
  yaw_deg: -0.19951547005276138
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 9.536090732972017
  dy_mm: -11.083536817936022
  yaw_deg: -0.13971994039893482
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 15.23086846008468
  dy_mm: 3.7734082922602754
  yaw_deg: 0.19957098862937078
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: -0.33995677768375954
  dy_mm: 12.208344786539232
  yaw_deg: -1.1807571335037454
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -14.143375875770797
  dy_mm: 4.15915737777443
  yaw_deg: 0.29868592958327034
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -2.503487893178078
  dy_mm: -3.5213414971038786
  yaw_deg: 0.579350454602782
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -16.58939078327156
  dy_mm: 2.877497339500466
  yaw_deg: 1.8475238749483927
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: 6.020212398063885
  dy_mm: -11.867682040416838
  yaw_deg: -1.0148133969055115
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 15.174835224293053
  dy_mm: -12.904515264824045
  yaw_deg: 1.9713415493070774
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 15.830996000516997
  dy_mm: 6.062468259253504
  yaw_deg: 0.9773694313778178
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 15.83099500254726
  dy_mm: -6.062470679815765
  yaw_deg: -0.9773687307991981
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 15.17484926181081
  dy_mm: 12.90451916106839
  yaw_deg: -1.971377407781152
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: 6.020218292970474
  dy_mm: 11.86767927979015
  yaw_deg: 1.0148154480668385
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -16.58936397617817
  dy_mm: -2.8774940547883414
  yaw_deg: -1.8475167194996769
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 9.09734859104767
  dy_mm: -17.869333912175215
  yaw_deg: 1.7992885285064093
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 21.515304987133234
  dy_mm: 3.1501266176811695
  yaw_deg: 1.7211780641817864
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 2.2840587489440454
  dy_mm: 11.617144371894367
  yaw_deg: -0.6096514398038219
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -16.711726596416526
  dy_mm: -7.85853965481156
  yaw_deg: -0.4661547012539895
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 2.284058735898542
  dy_mm: -11.6171444053013
  yaw_deg: 0.6096514365004222
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 21.515305656697514
  dy_mm: -3.1501265636065714
  yaw_deg: -1.7211781447469159
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 9.097348729984837
  dy_mm: 17.869334566369496
  yaw_deg: -1.7992887388148167
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
