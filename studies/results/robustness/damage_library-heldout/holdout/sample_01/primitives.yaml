source: 'studies/results/robustness/primitives.yaml chosen again in world
  sample_01 by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 22.04421881493258
  dy_mm: 1.7739600642627893
  yaw_deg: -1.3389565023710945
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 19.126312805972066
  dy_mm: 20.731503234004933
  yaw_deg: 5.360417035733193
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -1.0532177840288355
  dy_mm: 17.145130792325993
  yaw_deg: 0.4674876778408191
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 135.0
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -9.246975754047643
  dy_mm: 12.534325885775726
  yaw_deg: 1.7807982395940156
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -20.15742423753146
  dy_mm: 1.6975232679555428
  yaw_deg: -5.604734775702177
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -22.791776539156146
  dy_mm: -15.935511070238299
  yaw_deg: 1.510888802769264
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -1.2608431866694874
  dy_mm: -12.239595611581159
  yaw_deg: -0.4488135163817908
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 17.360145652358245
  dy_mm: -14.235932986844801
  yaw_deg: -5.012742279706275
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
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
  dx_mm: 7.283573869169459
  dy_mm: -1.2416064490865186
  yaw_deg: -0.4886477681805008
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 19.123210656835273
  dy_mm: 18.013123723116344
  yaw_deg: 5.589852383109121
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 1.1416754486935297
  dy_mm: 3.762496696872942
  yaw_deg: 0.7410757292638742
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -11.025039163066037
  dy_mm: 5.6672896353317554
  yaw_deg: 0.8253556066909962
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -15.238822958240068
  dy_mm: -2.5235948279370817
  yaw_deg: 0.4758242649547633
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -11.497098867369573
  dy_mm: -5.790743949247808
  yaw_deg: -0.2044860261581099
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 8.341940048219238
  dy_mm: -5.461794596974955
  yaw_deg: -0.11801523658513943
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 16.221523678074114
  dy_mm: -13.875482397069314
  yaw_deg: -3.8504233870870497
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 8.112528578761506
  dy_mm: 26.600624777091284
  yaw_deg: -1.510889364735636
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -12.004792537521285
  dy_mm: 6.04670146981204
  yaw_deg: -0.7944189400194979
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -1.4364523666253532
  dy_mm: -4.609697902611284
  yaw_deg: 0.8338823245035359
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 2.939983030988581
  dy_mm: -4.737355161875116
  yaw_deg: 0.6816175963750448
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 5.413997192180412
  dy_mm: -1.3321668011952676
  yaw_deg: -0.6816176084140833
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 3.941301008100901
  dy_mm: 2.78885279537322
  yaw_deg: -0.8343178961000866
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -9.460281319662151
  dy_mm: 9.54848720364599
  yaw_deg: 0.7944256001706169
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 3.431594765649707
  dy_mm: -6.54340620647623
  yaw_deg: 0.488646274957211
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -7.84273921626884
  dy_mm: 18.64669846500476
  yaw_deg: 5.604627474705831
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: 4.533326574175614
  dy_mm: -4.225400211572487
  yaw_deg: 1.2529986881987139
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -2.8612793733869575
  dy_mm: 12.665922802107584
  yaw_deg: -2.2284146732523333
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 18.902896552274726
  dy_mm: -12.1091274170536
  yaw_deg: 5.013172897727946
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -12.930126654089992
  dy_mm: -1.1926155358023525
  yaw_deg: 2.228412803138159
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: 5.419469481243001
  dy_mm: -3.0057295904966157
  yaw_deg: -1.2529988671457786
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -11.222160851757625
  dy_mm: -23.7539970897715
  yaw_deg: -5.5899389922179346
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -8.883722678616492
  dy_mm: 4.044396248754833
  yaw_deg: 0.6688010230536074
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -2.734606903690088
  dy_mm: -2.1472397167609607
  yaw_deg: -0.7115089637648108
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 9.212757213513477
  dy_mm: -15.26206292959304
  yaw_deg: 0.30091954154831263
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 7.772276743721024
  dy_mm: -6.245867269982906
  yaw_deg: 0.11801509668325097
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 8.341940048219238
  dy_mm: -5.461794596974955
  yaw_deg: -0.11801523658513943
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 17.36202679553613
  dy_mm: -4.045618012028502
  yaw_deg: -0.30092861768637297
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 1.1971062254309155
  dy_mm: 3.2642992933085138
  yaw_deg: 0.7115090265351501
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.591670752533082
  dy_mm: 7.19913501190095
  yaw_deg: -0.6688008858600376
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -3.240633565507488
  dy_mm: -2.270083311549305
  yaw_deg: -0.7383546319069945
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 4.549458900217677
  dy_mm: -4.640210084595159
  yaw_deg: -0.465597607472921
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 15.373157467785763
  dy_mm: -4.448072240120874
  yaw_deg: -0.6038963279220928
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 3.649832533340944
  dy_mm: 12.782351315254612
  yaw_deg: -0.162685364121061
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -11.070711907101186
  dy_mm: -7.456551310977202
  yaw_deg: 0.16610789953261448
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 8.980782759040485
  dy_mm: -13.246034536816513
  yaw_deg: 0.6038846558919448
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 5.818962158136251
  dy_mm: -2.892888797504877
  yaw_deg: 0.465597599554749
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 11.251030657532187
  dy_mm: 4.981354274237361
  yaw_deg: 0.44874538437735734
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -8.796843782699455
  dy_mm: 8.734150012487337
  yaw_deg: -0.8253574322333315
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: 0.4101776387371343
  dy_mm: -4.580793489282037
  yaw_deg: -0.4168500239609768
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 9.795190749208455
  dy_mm: -8.308193851993597
  yaw_deg: -0.012429203021004073
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 4.205014016628393
  dy_mm: 9.913825974971905
  yaw_deg: -0.5748045452041665
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -16.63174941155049
  dy_mm: -4.296346200400117
  yaw_deg: -0.46752491245524386
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -8.129801579985603
  dy_mm: -7.062100144720475
  yaw_deg: 0.5749573910032112
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 10.929918717196532
  dy_mm: -6.748050864673488
  yaw_deg: 0.012332078934484396
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 4.463384856833064
  dy_mm: 1.0016092494234092
  yaw_deg: 0.40456579589669495
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -2.3093589629670404
  dy_mm: 15.271782926574677
  yaw_deg: -0.47628328151705474
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 5.567878947193634
  dy_mm: -11.543324853877754
  yaw_deg: 0.18549229325382394
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 6.22386669371555
  dy_mm: -4.055070169917024
  yaw_deg: 0.14291935573540854
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 7.274472404058583
  dy_mm: 3.709268384004814
  yaw_deg: 1.3077174139169805
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -7.850496313070882
  dy_mm: 8.562657605021041
  yaw_deg: -0.5208246817422277
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -10.56944218919577
  dy_mm: 4.820168915139945
  yaw_deg: 0.5207814551116082
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -1.2797893620174683
  dy_mm: -8.064661737391603
  yaw_deg: -1.3077155905744622
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 5.7798813120946235
  dy_mm: -4.666163451277384
  yaw_deg: -0.14291936388014487
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 12.698218595381343
  dy_mm: -1.7294525320130907
  yaw_deg: -0.18430545087705602
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 1.9546371862874958
  dy_mm: 12.72386919564276
  yaw_deg: 0.20450108848163345
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 17.36202679553613
  dy_mm: -4.045618012028502
  yaw_deg: -0.30092861768637297
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 1.1971062254309155
  dy_mm: 3.2642992933085138
  yaw_deg: 0.7115090265351501
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.591670752533082
  dy_mm: 7.19913501190095
  yaw_deg: -0.6688008858600376
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -3.240633565507488
  dy_mm: -2.270083311549305
  yaw_deg: -0.7383546319069945
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 1.1416754486935297
  dy_mm: 3.762496696872942
  yaw_deg: 0.7410757292638742
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -8.883722678616492
  dy_mm: 4.044396248754833
  yaw_deg: 0.6688010230536074
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -2.734606903690088
  dy_mm: -2.1472397167609607
  yaw_deg: -0.7115089637648108
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 9.212757213513477
  dy_mm: -15.26206292959304
  yaw_deg: 0.30091954154831263
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 7.772276743721024
  dy_mm: -6.245867269982906
  yaw_deg: 0.11801509668325097
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -11.030186366049202
  dy_mm: 0.3441410708514327
  yaw_deg: 2.06613404022327
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 8.450742815092934
  dy_mm: 1.3658723555350893
  yaw_deg: -0.6421134957845585
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -12.208213484620988
  dy_mm: -2.532512400900014
  yaw_deg: -2.7419617563509324
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -10.40683074122937
  dy_mm: -22.28277546256649
  yaw_deg: -3.2167137875824205
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 17.9762906826182
  dy_mm: 16.783242346688105
  yaw_deg: 3.216714286018931
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -1.3640714214684773
  dy_mm: 12.393327891814454
  yaw_deg: 2.741968101473031
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 1.3124014108409159
  dy_mm: -8.45921176115396
  yaw_deg: 0.6421135075724496
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -3.735812592734038
  dy_mm: 10.38398495408638
  yaw_deg: -2.06613400066325
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 18.209094734987758
  dy_mm: -11.139826039347085
  yaw_deg: 3.850423371906798
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 4.707713648305124
  dy_mm: -2.4471556568525346
  yaw_deg: -0.45670199590888155
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -2.9442927372821437
  dy_mm: 12.7757287197509
  yaw_deg: 0.36859133421473245
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -6.494519211852639
  dy_mm: 3.895049121726514
  yaw_deg: -0.70143122699226
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -9.541762711658967
  dy_mm: 0.3145831524285765
  yaw_deg: 1.43995928845032
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: -0.6520578672672102
  dy_mm: 0.8952387644252809
  yaw_deg: -0.7343325173364024
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -2.647235052938653
  dy_mm: 7.691560164854456
  yaw_deg: 0.37077471528784
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -11.0297767189458
  dy_mm: -8.962323060799203
  yaw_deg: 2.3213219434569012
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 2.8769374865801516
  dy_mm: -4.997823518398473
  yaw_deg: -0.0010987731070803584
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 5.642235247658441
  dy_mm: -1.1917176580673818
  yaw_deg: 0.0010987986488450012
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 5.11528718052028
  dy_mm: 13.259451109313808
  yaw_deg: -2.321321949146856
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -8.133148976325494
  dy_mm: 0.14084734712446467
  yaw_deg: -0.3707747408783231
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -1.0530057486908966
  dy_mm: 0.3432061488289355
  yaw_deg: 0.7343302610426191
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 3.782146861885146
  dy_mm: -3.7210890929612797
  yaw_deg: 0.45670200550793527
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -5.788209547064993
  dy_mm: 12.200316084164914
  yaw_deg: 4.850420717839688
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -0.9469854076411296
  dy_mm: -3.765493267224628
  yaw_deg: 0.024729543137029818
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -6.93270620138196
  dy_mm: 7.015524253177645
  yaw_deg: -4.925849983788046
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 17.9823579186677
  dy_mm: -7.038500511852929
  yaw_deg: 5.90570497942003
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 12.250865626979646
  dy_mm: -14.927222252120284
  yaw_deg: -5.9057050621895035
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: -8.811423107382764
  dy_mm: 4.445511009802477
  yaw_deg: 4.925325422694124
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: 3.2885624776910625
  dy_mm: 2.064238098120251
  yaw_deg: -0.02472957768921189
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -13.391919412614104
  dy_mm: 1.7348500722503428
  yaw_deg: -4.850439416412561
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -13.806480057521313
  dy_mm: -24.5965864510565
  yaw_deg: -5.360417779748387
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -12.073322770820855
  dy_mm: -3.163599539220626
  yaw_deg: -0.5408553939547245
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -3.4911836476023446
  dy_mm: -8.82570092617156
  yaw_deg: -0.9758230527745826
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 6.216438771734579
  dy_mm: -2.956472218844694
  yaw_deg: -3.0226766257801785
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 8.033962358104446
  dy_mm: -3.320408975332525
  yaw_deg: -0.49228521131906666
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: 5.640527554802269
  dy_mm: -6.614689357863984
  yaw_deg: 0.492285236007167
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 4.732738889951614
  dy_mm: -4.998595543454125
  yaw_deg: 3.022676363662428
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 7.314905287399178
  dy_mm: 6.047604535420193
  yaw_deg: 0.9758230473952945
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -0.7220999057750066
  dy_mm: 12.460018404495592
  yaw_deg: 0.5408553824432949
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -13.060276510733285
  dy_mm: -1.1477284388068418
  yaw_deg: -0.3685913363154889
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -1.5320617315586365
  dy_mm: -6.038784923524352
  yaw_deg: -0.9083747935234283
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: 1.1442208955663733
  dy_mm: -2.915296907014024
  yaw_deg: -2.012900150659309
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 4.618046933222191
  dy_mm: -4.371936610177006
  yaw_deg: -0.7287752777766561
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 3.2699154323635273
  dy_mm: 6.700432346181268
  yaw_deg: 0.42766114122332777
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -5.362199732673997
  dy_mm: -5.180927489569804
  yaw_deg: -0.4276817395002109
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 5.585020378183977
  dy_mm: -3.041049747961295
  yaw_deg: 0.7287794861716836
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 3.1261958548964612
  dy_mm: -0.18734248431646738
  yaw_deg: 2.012900147564319
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: 5.262438874790819
  dy_mm: 3.3129646329724762
  yaw_deg: 0.90771758559665
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -5.71136425818627
  dy_mm: 4.9729379015792485
  yaw_deg: 0.7013944471033906
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: -6.456166163947405
  dy_mm: -10.539003235585074
  yaw_deg: -0.7959037348229101
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 17.76986311319528
  dy_mm: 0.0598039694140967
  yaw_deg: 1.8177303984379711
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 8.088088686517313
  dy_mm: 6.20692392294511
  yaw_deg: -0.6447497059631455
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -14.817001467194768
  dy_mm: 4.931756574513254
  yaw_deg: -1.7830954521152247
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -3.4036147169818722
  dy_mm: -9.610469460913698
  yaw_deg: 0.6445938499296696
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 5.434070287432867
  dy_mm: -16.918510312500977
  yaw_deg: -1.8177405148245944
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 8.028083643172483
  dy_mm: 9.396755636492294
  yaw_deg: 0.795874015368237
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: -3.2469469382616216
  dy_mm: 8.978625675852452
  yaw_deg: -1.4401629734733885
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 2.6680089341379913
  dy_mm: 6.701086110311733
  yaw_deg: -0.06604367922042739
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -2.1018407309211136
  dy_mm: 5.138362447840068
  yaw_deg: 0.7519901457877067
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -9.333278285639345
  dy_mm: 9.015746819421679
  yaw_deg: 2.415117914492715
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -6.04898909122087
  dy_mm: 5.3501025881957744
  yaw_deg: 0.5155864944990529
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -0.5991993735959124
  dy_mm: -4.429787466539057
  yaw_deg: -1.1216056896453965
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 1.797759362723998
  dy_mm: -2.3781312220792765
  yaw_deg: -1.0262343923406678
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 8.341221946603836
  dy_mm: -0.002846430545421126
  yaw_deg: -1.1892409903433339
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 2.580285377731771
  dy_mm: -7.9320939092895175
  yaw_deg: 1.1892410506418065
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 2.8172754242918754
  dy_mm: -0.9748878037098128
  yaw_deg: 1.0262343932392004
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 4.074337299318069
  dy_mm: 1.9496505441869645
  yaw_deg: 1.1225393680472067
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -6.957994340774237
  dy_mm: 4.100289387528786
  yaw_deg: -0.515541771958856
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -5.548907371927619
  dy_mm: -4.608023166521477
  yaw_deg: 0.06607671945148988
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -17.144268300618947
  dy_mm: -1.8741895967679825
  yaw_deg: -0.4012421653045253
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -3.6773014746603803
  dy_mm: -7.732149185868133
  yaw_deg: 0.3401289506591456
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 8.62412646021879
  dy_mm: -4.910175895517277
  yaw_deg: -0.48481906872449837
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 2.509382170785451
  dy_mm: -1.7525324502238235
  yaw_deg: -0.23084665395529236
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: 2.4421988648281814
  dy_mm: -1.8450016558518434
  yaw_deg: 0.23084677021280497
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 7.33488190565337
  dy_mm: -6.684754124825162
  yaw_deg: 0.4848207718891478
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 6.217362131911027
  dy_mm: 5.886687093945795
  yaw_deg: -0.340129007342228
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -3.5124746626477696
  dy_mm: 16.88256834070181
  yaw_deg: 0.39836198502639153
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -5.536379698394915
  dy_mm: 0.4111280218911598
  yaw_deg: -0.7519907798273737
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -6.648441091284612
  dy_mm: 0.6306398348222846
  yaw_deg: -0.4766667300885241
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 5.124859776435718
  dy_mm: -21.51334419251421
  yaw_deg: 1.3389125464070166
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 14.0768802064415
  dy_mm: -1.1446401542744837
  yaw_deg: 1.5425142704311905
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 0.8046812841331796
  dy_mm: 8.109022763025017
  yaw_deg: 2.9396161768445115
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -7.464417018255867
  dy_mm: -3.271572759884942
  yaw_deg: -2.9399452910925534
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 5.441467172335345
  dy_mm: -13.038970836368621
  yaw_deg: -1.543720317405087
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: -2.654253987643222
  dy_mm: 6.128163116497054
  yaw_deg: 0.47666700801692696
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -11.458700647169131
  dy_mm: 6.090369704787575
  yaw_deg: -2.4151582114822556
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
