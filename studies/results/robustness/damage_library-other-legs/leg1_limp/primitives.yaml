source: 'studies/results/robustness/no-lunge/primitives.yaml chosen again in world
  leg1_limp by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 19.770255474653002
  dy_mm: 2.88074916106
  yaw_deg: 0.015996913668538316
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 16.383528973315062
  dy_mm: 11.029181699464528
  yaw_deg: -0.5650954580814256
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 4.411112650757331
  dy_mm: 15.976908870044591
  yaw_deg: 4.41051431052784
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -14.301231705142353
  dy_mm: 13.951275783463009
  yaw_deg: -0.01599948115691002
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -19.698584018661737
  dy_mm: 1.7626647409985265
  yaw_deg: -3.0144134686443476
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -10.15188351627355
  dy_mm: -14.56184321579713
  yaw_deg: 0.01374512063129507
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -0.34618998574583115
  dy_mm: -17.747906011953788
  yaw_deg: -0.013745186158979787
  fitness: 1.3640549618170654
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 16.971869370655646
  dy_mm: -10.151214561014264
  yaw_deg: 3.0144871778241025
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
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
  dx_mm: 8.173331318508888
  dy_mm: 2.353546023713759
  yaw_deg: -0.41485552585953284
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 6.411322741661227
  dy_mm: 20.68384712522159
  yaw_deg: 5.551278235760537
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -1.4884126457620739
  dy_mm: 11.242365688172733
  yaw_deg: -0.18003699174797852
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -13.250488128766738
  dy_mm: 11.746642884189988
  yaw_deg: -0.37922926926611444
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -6.15287646754713
  dy_mm: 9.554120454391956
  yaw_deg: -1.2558102982181647
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -9.369601593255183
  dy_mm: -9.68052768477019
  yaw_deg: 0.0157235733544231
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: -5.692143952956519
  dy_mm: 7.235868704084316
  yaw_deg: 1.2380233344272573
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 3.543514211606186
  dy_mm: 15.529399419691552
  yaw_deg: -0.3842064805238709
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -0.6855543283824514
  dy_mm: 3.0096699311790793
  yaw_deg: -1.4358185883490546
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: 0.24342138892756204
  dy_mm: -1.9447746054584194
  yaw_deg: 1.3841235182075668
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 3.0071059342407525
  dy_mm: -1.4048171803890108
  yaw_deg: -2.0579418992195864
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 2.3236649322726652
  dy_mm: 2.0319155442306323
  yaw_deg: 1.4358185658123688
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 6.261188725933028
  dy_mm: 14.646373385216226
  yaw_deg: 0.384206478571789
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -5.22898437959523
  dy_mm: 6.708222339075737
  yaw_deg: 0.41485553025612637
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -3.258530600071762
  dy_mm: 0.6310115166847814
  yaw_deg: 2.0579418959018208
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: -1.3400419210441736
  dy_mm: -1.4302761536475064
  yaw_deg: -1.3841235152005078
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: 7.070595323868017
  dy_mm: 4.923200972458588
  yaw_deg: -1.3508002581212233
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: 5.398082914945831
  dy_mm: 1.8075494694299685
  yaw_deg: -1.272884389493734
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -5.524430032144022
  dy_mm: -15.44429430659002
  yaw_deg: 2.4694150303402163
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: -3.304765044701254
  dy_mm: 4.6353649213491295
  yaw_deg: 1.2729021663001083
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -2.826446818833648
  dy_mm: 8.138944931000145
  yaw_deg: 1.350800250593934
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: 6.960404659243768
  dy_mm: 20.477607958708703
  yaw_deg: -5.545401961124475
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -4.608553416069386
  dy_mm: -15.742675126348578
  yaw_deg: -2.4695408585121017
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -8.838606448514224
  dy_mm: 8.440754534766768
  yaw_deg: -0.4265015410196886
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 5.079164438011686
  dy_mm: -5.462963339639656
  yaw_deg: 1.3003777768120108
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 8.407312133250002
  dy_mm: 4.382611933256297
  yaw_deg: -1.369235548658103
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 12.111933883372448
  dy_mm: 1.6335113089528401
  yaw_deg: 0.4265015212270321
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 7.812247078956043
  dy_mm: 8.220637105389734
  yaw_deg: 0.18000463982254572
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -4.225511577031268
  dy_mm: 8.487040794842146
  yaw_deg: 1.3691959863064114
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -7.319911113639135
  dy_mm: -1.4348030470144852
  yaw_deg: -1.3002752833762918
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: 0.37765146019421225
  dy_mm: 1.7303794382967552
  yaw_deg: -1.274243549273095
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 0.1095348320884722
  dy_mm: -11.053232136665743
  yaw_deg: -0.4145633664860913
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 9.52831786168832
  dy_mm: -3.275690221741863
  yaw_deg: 1.3913546288654315
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 15.135829790056043
  dy_mm: 11.239156603001721
  yaw_deg: -0.49029287706646985
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -6.585541840714201
  dy_mm: -8.877869534793899
  yaw_deg: 0.4145632690707825
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 0.711564701915028
  dy_mm: 1.6218826878128967
  yaw_deg: 1.2742436514578297
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 17.624368427982347
  dy_mm: 1.7147961370703697
  yaw_deg: 0.37922878988040276
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -5.638912084790393
  dy_mm: 17.989306218824403
  yaw_deg: 0.49030685032046184
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -9.633969826247068
  dy_mm: 2.950515302773332
  yaw_deg: -1.391354139599528
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -4.205953900102337
  dy_mm: -7.513392322302662
  yaw_deg: -0.139855851411709
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 12.82028198292826
  dy_mm: -0.5029101147580393
  yaw_deg: -0.4982944849172601
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 12.904339194091772
  dy_mm: 9.112100064752658
  yaw_deg: -0.049172840939402204
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -10.320848695085388
  dy_mm: 20.54578003463023
  yaw_deg: -0.4935672951798822
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -10.668871097562004
  dy_mm: 7.1522320890356745
  yaw_deg: 0.5087267395437393
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -1.0135229192956492
  dy_mm: -8.551396511132854
  yaw_deg: 0.13992670498920357
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 10.593230450734819
  dy_mm: 4.112589033004106
  yaw_deg: 1.2558602256873328
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 20.479566146447702
  dy_mm: 10.30689064778852
  yaw_deg: 0.6142525778213594
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -5.084068779751783
  dy_mm: 14.95684571954581
  yaw_deg: 0.049119832441583314
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: -1.2718787136735372
  dy_mm: -0.5263050320393186
  yaw_deg: 1.1350317719297391
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -6.7717630122880905
  dy_mm: 18.552792096156114
  yaw_deg: 0.5650954629066147
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -9.624851517569827
  dy_mm: 2.682712393758654
  yaw_deg: -1.9591377450840013
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: 0.7196175502804294
  dy_mm: -1.1733804311932607
  yaw_deg: -1.1350317051721268
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 1.890095130433886
  dy_mm: -13.339024012190936
  yaw_deg: -0.01572331913389786
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 9.363498983460051
  dy_mm: -3.487053137173162
  yaw_deg: 1.9591467912702667
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 12.111933883372448
  dy_mm: 1.6335113089528401
  yaw_deg: 0.4265015212270321
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 7.812247078956043
  dy_mm: 8.220637105389734
  yaw_deg: 0.18000463982254572
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -4.225511577031268
  dy_mm: 8.487040794842146
  yaw_deg: 1.3691959863064114
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -7.319911113639135
  dy_mm: -1.4348030470144852
  yaw_deg: -1.3002752833762918
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -1.4884126457620739
  dy_mm: 11.242365688172733
  yaw_deg: -0.18003699174797852
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -8.838606448514224
  dy_mm: 8.440754534766768
  yaw_deg: -0.4265015410196886
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 5.079164438011686
  dy_mm: -5.462963339639656
  yaw_deg: 1.3003777768120108
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 8.407312133250002
  dy_mm: 4.382611933256297
  yaw_deg: -1.369235548658103
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -2.681301545384836
  dy_mm: 9.801349950710286
  yaw_deg: 1.4897899293567736
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 5.822327061337587
  dy_mm: 15.51837838498687
  yaw_deg: -4.410514811757546
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -18.703471854780652
  dy_mm: 3.056362064224878
  yaw_deg: -3.829543819108601
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -5.673588087348286
  dy_mm: -17.42047224832973
  yaw_deg: -2.248534702589324
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: 7.930307490965051
  dy_mm: 6.3534291057499175
  yaw_deg: -1.4897899344417151
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 8.858200913952043
  dy_mm: 2.5081509089778384
  yaw_deg: -1.2380249803332806
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -5.649472979659473
  dy_mm: -17.4283420168179
  yaw_deg: 2.248530393957771
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 16.927904919026005
  dy_mm: -8.520974006943915
  yaw_deg: 3.8295434799902877
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
