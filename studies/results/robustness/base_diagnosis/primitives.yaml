source: studies/results/robustness/library.yaml, naming its damage maps (studies/damage_maps.py)
damage_maps: damage_maps.yaml
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d126fc334cd3a0899c96c87b90823
  dx_mm: 20.398819111955618
  dy_mm: 0.18360455310303475
  yaw_deg: -0.45902855985441415
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
  from_initial:
    dx_mm: 20.16943317532161
    dy_mm: -0.11326607200533848
    yaw_deg: -0.6596838186875393
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 15.03815974368071
  dy_mm: 13.614251067075958
  yaw_deg: 2.734376440739845
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
  from_initial:
    dx_mm: 14.3699003703047
    dy_mm: 14.068177808516799
    yaw_deg: 2.819936472769209
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -0.8929053829395044
  dy_mm: 19.26538401434528
  yaw_deg: -0.46372438643955827
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
  from_initial:
    dx_mm: -0.009644085919207889
    dy_mm: 19.982949795832123
    yaw_deg: -0.5538892710713609
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -13.801197178731318
  dy_mm: 13.370200526280296
  yaw_deg: -0.5613646753620818
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
  from_initial:
    dx_mm: -13.847262289879911
    dy_mm: 14.190788857923982
    yaw_deg: -0.604785146836053
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -19.788541441875658
  dy_mm: 0.10153610292288262
  yaw_deg: -1.6684756668719567
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
  from_initial:
    dx_mm: -19.86956341870507
    dy_mm: 0.12840657124461483
    yaw_deg: -1.4388597664409521
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -14.014565276547685
  dy_mm: -13.751246406769344
  yaw_deg: 0.0060197063790980235
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
  from_initial:
    dx_mm: -14.058321557349327
    dy_mm: -14.216083601741786
    yaw_deg: -0.08999920607412293
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -0.8915221417783179
  dy_mm: -19.269342866810014
  yaw_deg: 0.46284878887780223
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
  from_initial:
    dx_mm: -0.009644097266928858
    dy_mm: -19.9829497938792
    yaw_deg: 0.5538892697235628
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 15.507460335718143
  dy_mm: -14.953106557719355
  yaw_deg: -2.462655539150785
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
  from_initial:
    dx_mm: 14.092939855223234
    dy_mm: -14.246147312569668
    yaw_deg: -2.360050413348318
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
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 6.128963464124659
  dy_mm: 19.457166768304962
  yaw_deg: -0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -16.61091137532028
  dy_mm: 11.841585834484386
  yaw_deg: -0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -16.395071278184858
  dy_mm: -12.138664241894325
  yaw_deg: -0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 6.478200077424856
  dy_mm: -19.343692913998055
  yaw_deg: -0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 20.398819111955618
  dy_mm: -0.18360455310303475
  yaw_deg: 0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 6.4782000774248605
  dy_mm: 19.34369291399805
  yaw_deg: 0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -16.395071278184854
  dy_mm: 12.13866424189433
  yaw_deg: 0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -16.610911375320285
  dy_mm: -11.84158583448438
  yaw_deg: 0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 6.128963464124655
  dy_mm: -19.457166768304965
  yaw_deg: 0.45902855985441415
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -8.300875266898295
  dy_mm: 18.50917476272873
  yaw_deg: 2.734376440739845
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -20.16838279499721
  dy_mm: -2.174951959997829
  yaw_deg: 2.734376440739845
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -4.1638707985285865
  dy_mm: -19.85336899790559
  yaw_deg: 2.734376440739845
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 17.59496911674338
  dy_mm: -10.095104871901267
  yaw_deg: 2.734376440739845
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 15.03815974368071
  dy_mm: -13.614251067075958
  yaw_deg: -2.734376440739845
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 17.594969116743382
  dy_mm: 10.09510487190126
  yaw_deg: -2.734376440739845
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -4.163870798528581
  dy_mm: 19.85336899790559
  yaw_deg: -2.734376440739845
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -20.168382794997214
  dy_mm: 2.174951959997836
  yaw_deg: -2.734376440739845
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -8.300875266898299
  dy_mm: -18.509174762728726
  yaw_deg: -2.734376440739845
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -18.59839194346874
  dy_mm: 5.104127580712503
  yaw_deg: -0.46372438643955827
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -10.601532974216392
  dy_mm: -16.11085968654918
  yaw_deg: -0.46372438643955827
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 12.046284232550247
  dy_mm: -15.061186454980376
  yaw_deg: -0.46372438643955827
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 18.046546068074385
  dy_mm: 6.802534546471769
  yaw_deg: -0.46372438643955827
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -0.8929053829395044
  dy_mm: -19.26538401434528
  yaw_deg: 0.46372438643955827
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 18.046546068074385
  dy_mm: -6.802534546471773
  yaw_deg: 0.46372438643955827
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 12.046284232550251
  dy_mm: 15.061186454980373
  yaw_deg: 0.46372438643955827
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -10.601532974216388
  dy_mm: 16.110859686549183
  yaw_deg: 0.46372438643955827
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -18.59839194346874
  dy_mm: -5.104127580712499
  yaw_deg: 0.46372438643955827
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -16.980620805639322
  dy_mm: -8.99409932868523
  yaw_deg: -0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 3.306596370772591
  dy_mm: -18.92885960960038
  yaw_deg: -0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 19.02420974985384
  dy_mm: -2.704579278322873
  yaw_deg: -0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 8.451011863744213
  dy_mm: 17.257337690328185
  yaw_deg: -0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -13.801197178731318
  dy_mm: -13.370200526280296
  yaw_deg: 0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 8.45101186374421
  dy_mm: -17.257337690328185
  yaw_deg: 0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 19.024209749853835
  dy_mm: 2.704579278322866
  yaw_deg: 0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 3.3065963707725974
  dy_mm: 18.92885960960038
  yaw_deg: 0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -16.980620805639322
  dy_mm: 8.994099328685234
  yaw_deg: 0.5613646753620818
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -6.211562171756528
  dy_mm: -18.788644904926763
  yaw_deg: -1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 15.949584896497011
  dy_mm: -11.713557256720161
  yaw_deg: -1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 16.06894774424366
  dy_mm: 11.549268391105727
  yaw_deg: -1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -6.0184290271084775
  dy_mm: 18.851397667618315
  yaw_deg: -1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -19.788541441875658
  dy_mm: -0.10153610292288262
  yaw_deg: 1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -6.018429027108482
  dy_mm: -18.851397667618315
  yaw_deg: 1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 16.068947744243655
  dy_mm: -11.54926839110573
  yaw_deg: 1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 15.949584896497015
  dy_mm: 11.713557256720158
  yaw_deg: 1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -6.2115621717565235
  dy_mm: 18.788644904926763
  yaw_deg: 1.6684756668719567
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 8.747473663108028
  dy_mm: -17.578012462833623
  yaw_deg: 0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 19.420801316042997
  dy_mm: 2.8874372500689134
  yaw_deg: 0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 3.2552416389652326
  dy_mm: 19.36254682375875
  yaw_deg: 0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -17.408951341568567
  dy_mm: 9.079274795775312
  yaw_deg: 0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -14.014565276547685
  dy_mm: 13.751246406769344
  yaw_deg: -0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -17.40895134156857
  dy_mm: -9.079274795775309
  yaw_deg: -0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 3.2552416389652254
  dy_mm: -19.362546823758745
  yaw_deg: -0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 19.420801316042997
  dy_mm: -2.8874372500689187
  yaw_deg: -0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 8.747473663108035
  dy_mm: 17.578012462833623
  yaw_deg: -0.0060197063790980235
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 18.050738605534146
  dy_mm: -6.8024423586416445
  yaw_deg: 0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 12.047492122038305
  dy_mm: 15.065202282657474
  yaw_deg: 0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -10.604978994917879
  dy_mm: 16.113249416716467
  yaw_deg: 0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -18.601729590876253
  dy_mm: -5.106666473922279
  yaw_deg: 0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -0.8915221417783179
  dy_mm: 19.269342866810014
  yaw_deg: -0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -18.60172959087625
  dy_mm: 5.1066664739222825
  yaw_deg: -0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -10.604978994917884
  dy_mm: -16.113249416716464
  yaw_deg: -0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 12.0474921220383
  dy_mm: -15.065202282657477
  yaw_deg: -0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 18.05073860553415
  dy_mm: 6.802442358641641
  yaw_deg: -0.46284878887780223
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 19.01331821390712
  dy_mm: 10.127707158438618
  yaw_deg: -2.462655539150785
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -3.7565834406060965
  dy_mm: 21.212373809740036
  yaw_deg: -2.462655539150785
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -21.335014461776712
  dy_mm: 2.982260838048825
  yaw_deg: -2.462655539150785
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -9.429180647242456
  dy_mm: -19.36923524850812
  yaw_deg: -2.462655539150785
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 15.507460335718143
  dy_mm: 14.953106557719355
  yaw_deg: 2.462655539150785
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -9.42918064724245
  dy_mm: 19.369235248508122
  yaw_deg: 2.462655539150785
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -21.335014461776712
  dy_mm: -2.982260838048818
  yaw_deg: 2.462655539150785
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -3.7565834406061036
  dy_mm: -21.212373809740036
  yaw_deg: 2.462655539150785
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 19.01331821390712
  dy_mm: -10.127707158438621
  yaw_deg: 2.462655539150785
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 14.744683385140704
  dy_mm: -1.4375970627846901
  yaw_deg: 0.6991508581861807
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 13.983633086506321
  dy_mm: 17.202710604399048
  yaw_deg: 5.362865485750853
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -0.2523594340126825
  dy_mm: 18.00437008836369
  yaw_deg: -1.0347134131374858
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -8.133604339497614
  dy_mm: 16.206149066890163
  yaw_deg: -0.501040286734943
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -14.879591895236905
  dy_mm: -1.7299158629098843
  yaw_deg: 0.367205646436994
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 5.923593815234297
  dy_mm: 13.57878534223874
  yaw_deg: 0.6991508487027628
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -11.083701107605046
  dy_mm: 9.829747855382914
  yaw_deg: 0.6991508478733272
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -12.773697784783119
  dy_mm: -7.5036670208023715
  yaw_deg: 0.6991508511616857
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 3.189121676837456
  dy_mm: -14.4672691300134
  yaw_deg: 0.6991508557655893
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 14.744683388621668
  dy_mm: 1.4375970047112254
  yaw_deg: -0.6991508499391713
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 3.189121673740412
  dy_mm: 14.467269115130106
  yaw_deg: -0.6991508545511601
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -12.773697793584947
  dy_mm: 7.503667016487658
  yaw_deg: -0.6991508496069285
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -11.083701085458593
  dy_mm: -9.829747843902807
  yaw_deg: -0.6991508531947838
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 5.9235937872892555
  dy_mm: -13.57878535264161
  yaw_deg: -0.6991508495890482
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -11.988396983210226
  dy_mm: 18.611284882405542
  yaw_deg: 5.346610488889297
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -21.415103126646805
  dy_mm: -5.68922022282772
  yaw_deg: 5.359935412620031
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -1.2146701959688808
  dy_mm: -22.113278676744024
  yaw_deg: 5.35570561628941
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 20.68389553782788
  dy_mm: -7.982529450158208
  yaw_deg: 5.363318390163627
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 13.98949803501729
  dy_mm: -17.16020789113734
  yaw_deg: -5.349139113996396
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 20.682813900157626
  dy_mm: 7.983027603835794
  yaw_deg: -5.363053755555277
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: -1.2505685283493173
  dy_mm: 22.099025899694933
  yaw_deg: -5.344478247261935
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -21.41430688054664
  dy_mm: 5.688407169265575
  yaw_deg: -5.359626525803329
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -11.992352058226011
  dy_mm: -18.610269540804097
  yaw_deg: -5.34742770426925
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -17.201156876015954
  dy_mm: 5.323648217324387
  yaw_deg: -1.0347134066368162
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -10.378540159925587
  dy_mm: -14.714174582160744
  yaw_deg: -1.0347134082062124
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 10.786866257191171
  dy_mm: -14.417508227244651
  yaw_deg: -1.0347134160184388
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 17.045190171347322
  dy_mm: 5.803664510299825
  yaw_deg: -1.0347134119028498
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -0.2523594341300529
  dy_mm: -18.004370067250647
  yaw_deg: 1.0347134120640842
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 17.04519018113789
  dy_mm: -5.803664516882228
  yaw_deg: 1.0347134154396673
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 10.786866285527822
  dy_mm: 14.417508205312968
  yaw_deg: 1.0347134149793047
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -10.378540109337534
  dy_mm: 14.7141745712034
  yaw_deg: 1.0347134070795991
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -17.20115684555605
  dy_mm: -5.323648230593753
  yaw_deg: 1.034713403991638
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -17.92574709628881
  dy_mm: -2.727727737010057
  yaw_deg: -0.5010303101732284
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -2.944049970943128
  dy_mm: -17.892581014923415
  yaw_deg: -0.5013631677254609
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 16.107578575343034
  dy_mm: -8.328717162679848
  yaw_deg: -0.5014552914845101
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 12.898876921761259
  dy_mm: 12.74426183534813
  yaw_deg: -0.5012135424083213
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -8.13508857136104
  dy_mm: -16.204953228976944
  yaw_deg: 0.5013040548362783
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 12.899705477566647
  dy_mm: -12.743393864067748
  yaw_deg: 0.5010197652180503
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 16.10726429427078
  dy_mm: 8.328792707339565
  yaw_deg: 0.5014066325325545
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -2.943798144976618
  dy_mm: 17.89224855124497
  yaw_deg: 0.5013498851403585
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -17.926433750730332
  dy_mm: 2.7271796619114483
  yaw_deg: 0.5009756283415124
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: -2.951930879560072
  dy_mm: -14.685623895370899
  yaw_deg: 0.3672882404751201
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 13.054655764338424
  dy_mm: -7.34587861732084
  yaw_deg: 0.367260493782301
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 11.019638721044982
  dy_mm: 10.145992004627088
  yaw_deg: 0.36733737280551393
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -6.243537101819553
  dy_mm: 13.61644294566713
  yaw_deg: 0.3672407957269827
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -14.878956225672367
  dy_mm: 1.7308007624145574
  yaw_deg: -0.36730577928370617
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -6.2436564662862315
  dy_mm: -13.616249220822507
  yaw_deg: -0.3672620291572336
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 11.019683423970683
  dy_mm: -10.14597766028818
  yaw_deg: -0.3673339741138989
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 13.054672943764162
  dy_mm: 7.346131818185544
  yaw_deg: -0.3672357846612292
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: -2.9533016851989484
  dy_mm: 14.686064965123961
  yaw_deg: -0.3671591910377389
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 8.704512088361101
  dy_mm: 12.095228885096509
  yaw_deg: 0.25468989248090457
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -2.7891471075576306
  dy_mm: 17.17994018795786
  yaw_deg: 1.5758409208830222
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -20.13647358039846
  dy_mm: 9.263899679495347
  yaw_deg: 2.2553614789482817
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -8.813624789883791
  dy_mm: 12.016149481292489
  yaw_deg: 0.2546336877492964
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -14.151422730413348
  dy_mm: -4.668852586594494
  yaw_deg: 0.25465951710263773
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 0.06736889823269596
  dy_mm: -14.901736727324991
  yaw_deg: 0.25465543590848383
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 14.193711001683491
  dy_mm: -4.540627430939175
  yaw_deg: 0.25457481076694327
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 8.704509751214864
  dy_mm: -12.095379422088465
  yaw_deg: -0.25464824452476276
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 14.193744388208165
  dy_mm: 4.540625079417436
  yaw_deg: -0.25457119630454145
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 0.06744035498425248
  dy_mm: 14.901778324041125
  yaw_deg: -0.2546414675057462
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -14.151591830996626
  dy_mm: 4.669043900497108
  yaw_deg: -0.2546407056620402
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -8.813960184599276
  dy_mm: -12.016256296857145
  yaw_deg: -0.2545829886541121
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -17.19934468296275
  dy_mm: 2.654686442171963
  yaw_deg: 1.5751442459538716
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -7.838008486660428
  dy_mm: -15.53631702884063
  yaw_deg: 1.5745724797191383
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 12.353844617228832
  dy_mm: -12.255411965357078
  yaw_deg: 1.5745841201539197
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 15.4729455233366
  dy_mm: 7.962095844572274
  yaw_deg: 1.5745304802295415
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -2.789144227938039
  dy_mm: -17.179943077417033
  yaw_deg: -1.575842514672494
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 15.475445114795528
  dy_mm: -7.961764520352795
  yaw_deg: -1.5752964408847427
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 12.354177387648742
  dy_mm: 12.257200971011182
  yaw_deg: -1.5751417728406976
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -7.839767526236203
  dy_mm: 15.537264688099473
  yaw_deg: -1.575183550169345
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -17.199167207740985
  dy_mm: -2.654519664359229
  yaw_deg: -1.5750744622254822
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -15.033004591489172
  dy_mm: -16.28822194599775
  yaw_deg: 2.255361455123656
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 10.845565723723338
  dy_mm: -19.330574465291555
  yaw_deg: 2.255361471959861
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 21.73593283280729
  dy_mm: 4.341269948089175
  yaw_deg: 2.255361458706666
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 2.587979642745126
  dy_mm: 22.013626756960512
  yaw_deg: 2.255361464111021
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -20.136473671062763
  dy_mm: -9.263899684229267
  yaw_deg: -2.255361493323332
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 2.5879796753321855
  dy_mm: -22.013626713398196
  yaw_deg: -2.255361459428299
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 21.735932695490586
  dy_mm: -4.341269978558269
  yaw_deg: -2.2553614231108283
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 10.845565721278755
  dy_mm: 19.330574524519452
  yaw_deg: -2.2553615010209245
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -15.033004596982954
  dy_mm: 16.288221898525794
  yaw_deg: -2.255361452264328
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
