scenario:
  robot:
    leg_bumpers: true
source: studies/results/robustness/no-lunge/primitives.yaml, naming its damage maps
  (studies/damage_maps.py)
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
