source: 'studies/results/robustness/no-lunge/primitives.yaml chosen again in world
  leg2_limp by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 13.270234514227607
  dy_mm: -2.3243955819617534
  yaw_deg: -0.015723721443170503
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 14.898698801983631
  dy_mm: 13.004059994605207
  yaw_deg: 3.0145312975844236
  fitness: 1.0539299348502509
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -3.7254834909586716
  dy_mm: 22.688719586957145
  yaw_deg: 0.4944554203298488
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -17.322385538653137
  dy_mm: 12.947143700397824
  yaw_deg: -5.545014896702529
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -22.62650948768854
  dy_mm: -3.6990062042237333
  yaw_deg: -0.6143736291792504
  fitness: 1.6244796944550695
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -15.26634482579875
  dy_mm: -8.972046282534556
  yaw_deg: -0.37923001116311805
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -0.8971177575011081
  dy_mm: -7.4042061711252645
  yaw_deg: -1.3002104962083953
  fitness: 1.3640549618170654
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 14.814639402240225
  dy_mm: -10.77914060571632
  yaw_deg: -2.248530905209629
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
  dx_mm: 2.2653073496703904
  dy_mm: 2.425815282398702
  yaw_deg: -2.0579418721079543
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -1.5700433140913415
  dy_mm: 9.34942697121282
  yaw_deg: -1.369185549815815
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -6.011821068342579
  dy_mm: 17.868137787825017
  yaw_deg: -0.4903075841911795
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -5.525691015882439
  dy_mm: -8.324743769215402
  yaw_deg: -1.9591320800958367
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 0.28734306611084315
  dy_mm: 8.500585681979706
  yaw_deg: -0.41485552678918053
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -13.674330349926848
  dy_mm: 8.168930539399994
  yaw_deg: -0.384206472398402
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -3.074214536702128
  dy_mm: 0.2780383604029146
  yaw_deg: -1.435818563840337
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 1.9248119146193787
  dy_mm: -0.36946079138562793
  yaw_deg: 1.3841235145378934
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 0.946177779652768
  dy_mm: -1.7164351949780778
  yaw_deg: -1.3841235318800171
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: -1.2144144293746355
  dy_mm: 2.8378325371846174
  yaw_deg: 1.4358186260894488
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -11.994715238298223
  dy_mm: 10.48072274247421
  yaw_deg: 0.3842064704732919
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -7.995743639024635
  dy_mm: -2.9001049173807623
  yaw_deg: 0.41485554652748163
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: -1.6070690083433092
  dy_mm: -2.9040534658411588
  yaw_deg: 2.057941880402648
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -17.667598812989784
  dy_mm: 12.475940866075423
  yaw_deg: 5.545447613682054
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -2.4973083433068908
  dy_mm: 8.24588853979045
  yaw_deg: -1.350800265052774
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -0.051072179999049006
  dy_mm: 5.692460273756936
  yaw_deg: -1.2728840228222378
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 12.981216530973333
  dy_mm: -10.026250080425337
  yaw_deg: 2.4693725708902647
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 13.546539149490659
  dy_mm: -9.24758170135051
  yaw_deg: -2.4693346776756497
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -5.4295807460820456
  dy_mm: -1.7103064561662247
  yaw_deg: 1.2728657273458794
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -8.614016699137908
  dy_mm: -0.17303843330870328
  yaw_deg: 1.3508002705771762
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -7.764291942699743
  dy_mm: -18.189872926616385
  yaw_deg: -3.014339335950213
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -11.154076247449126
  dy_mm: 2.058568924679817
  yaw_deg: -0.1794860216332787
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -10.758914273475732
  dy_mm: -5.7976777440938365
  yaw_deg: -0.4265014997150819
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 10.71203055381074
  dy_mm: -14.154872533050971
  yaw_deg: 0.013745283391301261
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 6.764447881781813
  dy_mm: 3.141950973153482
  yaw_deg: 1.2998959124386253
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 16.772282991750156
  dy_mm: -5.8136514219515405
  yaw_deg: -0.013745102866720994
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 2.1892317507225414
  dy_mm: 12.023916279268766
  yaw_deg: 0.42650157450853965
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -5.404328912943788
  dy_mm: 9.970782978079217
  yaw_deg: 0.1798679555367648
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -9.377863403889386
  dy_mm: -1.3957356778909593
  yaw_deg: 1.3694036544386332
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -1.528985845059824
  dy_mm: 0.8938826334003436
  yaw_deg: -1.274243681780049
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 10.546100215906351
  dy_mm: -3.3114630523940227
  yaw_deg: -0.4145637066354789
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 6.059774391948668
  dy_mm: 8.049720071038932
  yaw_deg: 1.3913538685250513
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -5.783168083828493
  dy_mm: -8.250691829289286
  yaw_deg: -1.391354322737563
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 6.408312875698197
  dy_mm: -9.006639497822832
  yaw_deg: 0.4145637812255698
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: -1.322618930539962
  dy_mm: 1.1779289566154636
  yaw_deg: 1.2742434683987742
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 3.815365420408142
  dy_mm: 17.29167561699453
  yaw_deg: 0.3792278938761917
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -18.85137332232624
  dy_mm: 0.1960200076295521
  yaw_deg: 0.49030302504003487
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -10.987958369763794
  dy_mm: -2.8992489745075654
  yaw_deg: -1.2558230545587146
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 5.846461693648532
  dy_mm: -6.322015566288258
  yaw_deg: -0.13992705358857777
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 4.436696591513932
  dy_mm: 12.043266725956782
  yaw_deg: -0.5012393787694557
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -4.678330081089276
  dy_mm: 15.088671855952835
  yaw_deg: -0.0491271091164248
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -15.795870382372982
  dy_mm: -0.21331836587630143
  yaw_deg: 0.04912062040467844
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -10.071452729801585
  dy_mm: -7.937393475836626
  yaw_deg: 0.49742405986298976
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 7.8186918266780605
  dy_mm: -3.60652766874227
  yaw_deg: 0.13966150343279427
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: -0.6382865032023051
  dy_mm: 11.34599748694233
  yaw_deg: 1.2558308926774924
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 6.3113547045247085
  dy_mm: -11.90246186926958
  yaw_deg: 0.015724219773396973
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 0.10751232254978049
  dy_mm: -1.3722649248046215
  yaw_deg: 1.1350316441073605
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 3.3696546789039
  dy_mm: 19.69268142639666
  yaw_deg: 0.015968324330401438
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -19.737343641939567
  dy_mm: -0.7072012930424809
  yaw_deg: 0.5650954441134892
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -5.426586210063989
  dy_mm: 18.989866565267768
  yaw_deg: -0.5650954615252342
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -17.687796677261584
  dy_mm: -9.29009737973081
  yaw_deg: -0.01600459367171998
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 1.3383262468047739
  dy_mm: 0.3218014146454311
  yaw_deg: -1.1350317942632122
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 6.209892687257698
  dy_mm: 7.827659012170892
  yaw_deg: 1.9591468428136036
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 16.772282991750156
  dy_mm: -5.8136514219515405
  yaw_deg: -0.013745102866720994
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 2.1892317507225414
  dy_mm: 12.023916279268766
  yaw_deg: 0.42650157450853965
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -5.404328912943788
  dy_mm: 9.970782978079217
  yaw_deg: 0.1798679555367648
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -9.377863403889386
  dy_mm: -1.3957356778909593
  yaw_deg: 1.3694036544386332
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: -1.5700433140913415
  dy_mm: 9.34942697121282
  yaw_deg: -1.369185549815815
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -11.154076247449126
  dy_mm: 2.058568924679817
  yaw_deg: -0.1794860216332787
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -10.758914273475732
  dy_mm: -5.7976777440938365
  yaw_deg: -0.4265014997150819
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 10.71203055381074
  dy_mm: -14.154872533050971
  yaw_deg: 0.013745283391301261
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 6.764447881781813
  dy_mm: 3.141950973153482
  yaw_deg: 1.2998959124386253
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -8.640685497374946
  dy_mm: -3.177577663392677
  yaw_deg: 1.2380244895124974
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -10.150205446836924
  dy_mm: 0.4787142335316007
  yaw_deg: 1.4897899436505975
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -12.959657498701178
  dy_mm: 10.332805286441772
  yaw_deg: -4.410514906523559
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -8.686488055947486
  dy_mm: -16.843558340550683
  yaw_deg: -3.8295345403569847
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 13.334933791603703
  dy_mm: 13.466278953066107
  yaw_deg: 3.8295406275075288
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -13.831836182665782
  dy_mm: 9.13235402123209
  yaw_deg: 4.410514944914526
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -3.5918705228521404
  dy_mm: 9.505488202754538
  yaw_deg: -1.4897899403296893
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 0.3519864661818156
  dy_mm: 9.199717439918022
  yaw_deg: -1.238026369738178
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 14.829539607399852
  dy_mm: -10.758607608506377
  yaw_deg: 2.2485349122128664
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
