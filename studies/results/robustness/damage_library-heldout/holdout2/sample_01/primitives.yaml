source: 'studies/results/robustness/primitives.yaml chosen again in world
  sample_01 by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d126fc334cd3a0899c96c87b90823
  dx_mm: 15.296590788203108
  dy_mm: 0.37992062525746606
  yaw_deg: 0.3461981103497116
  fitness: 0.7581190690192778
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 11.064670593144351
  dy_mm: 13.416595732229819
  yaw_deg: -0.9505064679641226
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -1.0654302903890414
  dy_mm: 17.357901967711705
  yaw_deg: 0.9505076972573571
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -9.340769038840069
  dy_mm: 14.669082803328449
  yaw_deg: -0.9505059418491475
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -17.046256970537037
  dy_mm: 1.1893067994632789
  yaw_deg: 2.9760934604693086
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -9.340769443101266
  dy_mm: -14.66908313260451
  yaw_deg: 0.9505063757687012
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -1.065429184111687
  dy_mm: -17.357904024526995
  yaw_deg: -0.9505064107735599
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 11.06467061751913
  dy_mm: -13.416596213207296
  yaw_deg: 0.9505067395655913
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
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
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 11.547084285599448
  dy_mm: 6.848956071990368
  yaw_deg: 3.831867362926144
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.6204085411029401
  dy_mm: -0.48659221571274824
  yaw_deg: -0.9275687230598536
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -1.5010444972275403
  dy_mm: 9.928416550468928
  yaw_deg: 1.8383010668734716
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -3.4375731759381853
  dy_mm: 0.3898682931599393
  yaw_deg: 1.3609570713202346
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -1.5444194235701023
  dy_mm: -6.970508196255409
  yaw_deg: -1.52298872775006
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 0.6202532093787926
  dy_mm: 0.4868230891612867
  yaw_deg: 0.9276590605845765
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 16.179112088770275
  dy_mm: -6.377170352912356
  yaw_deg: -0.9505065737195356
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 4.365580457824956
  dy_mm: 14.665324253808013
  yaw_deg: 0.3461980872210436
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -12.598513604630094
  dy_mm: 8.683748175497655
  yaw_deg: 0.34619807620195797
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -12.15189013517771
  dy_mm: -9.298472728760071
  yaw_deg: 0.3461981009982536
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 5.088232512073702
  dy_mm: -14.430520376000445
  yaw_deg: 0.3461980738874909
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 15.296590758839987
  dy_mm: -0.37992064813011284
  yaw_deg: -0.34619810452598154
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 5.088232517923253
  dy_mm: 14.430520360275725
  yaw_deg: -0.3461980779800501
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -12.151890155683098
  dy_mm: 9.298472732440985
  yaw_deg: -0.34619810649073923
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -12.598513612937067
  dy_mm: -8.683748164319777
  yaw_deg: -0.34619807602353675
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 4.365580460454268
  dy_mm: -14.665324255355317
  yaw_deg: -0.34619808355735404
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -2.9453233000894294
  dy_mm: 13.099935972504237
  yaw_deg: 3.8320749538611247
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -13.368964340186501
  dy_mm: 1.2469384327626147
  yaw_deg: 3.8320784419402294
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -5.315944644362686
  dy_mm: -12.327999048754382
  yaw_deg: 3.8318488386263736
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 10.082764388190748
  dy_mm: -8.866857917837404
  yaw_deg: 3.8320738052465417
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 11.546954621463147
  dy_mm: -6.848949195887395
  yaw_deg: -3.8318536963537557
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 10.082792092593067
  dy_mm: 8.866894144545103
  yaw_deg: -3.832080300133316
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -5.317137140519751
  dy_mm: 12.329320019545488
  yaw_deg: -3.8320776285548575
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -13.367702452149329
  dy_mm: -1.2463549738783082
  yaw_deg: -3.831899314587886
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -2.945512764742749
  dy_mm: -13.098200030437994
  yaw_deg: -3.8318492498872523
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: 0.6540350454860087
  dy_mm: 0.44079783473276213
  yaw_deg: -0.9271975513059986
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -0.2150575390305647
  dy_mm: 0.7584294424128712
  yaw_deg: -0.9278367584666427
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -0.7883626508814752
  dy_mm: 0.02762768316221326
  yaw_deg: -0.927120291407195
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: -0.27046372617361847
  dy_mm: -0.740845923503372
  yaw_deg: -0.9273402735333605
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 0.6202532093787926
  dy_mm: 0.4868230891612867
  yaw_deg: 0.9276590605845765
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: -0.27229555547133144
  dy_mm: 0.7397333437745155
  yaw_deg: 0.9280133124211621
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: -0.7876987884558357
  dy_mm: -0.03006434281061316
  yaw_deg: 0.9278987504384155
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -0.21507448690301173
  dy_mm: -0.7584847983747052
  yaw_deg: 0.9278306814541748
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: 0.6543486070091422
  dy_mm: -0.4400622656763994
  yaw_deg: 0.927455814687067
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -9.906336582980721
  dy_mm: 1.640451328382791
  yaw_deg: 1.83829789267347
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -4.621405581370251
  dy_mm: -8.914559222887899
  yaw_deg: 1.8383006440768317
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 7.050154413911191
  dy_mm: -7.14994570708906
  yaw_deg: 1.8382987828198498
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 8.978620694424
  dy_mm: 4.495646479326554
  yaw_deg: 1.8382977839465386
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -1.501043443186457
  dy_mm: -9.928407451119998
  yaw_deg: -1.8383024278138937
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 8.978617855351942
  dy_mm: -4.495643414710912
  yaw_deg: -1.8382962145330313
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 7.050146994503282
  dy_mm: 7.149988077018758
  yaw_deg: -1.8383050477801643
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -4.621401907431501
  dy_mm: 8.914566733978607
  yaw_deg: -1.8382975739896579
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -9.906327697760023
  dy_mm: -1.6404770341767492
  yaw_deg: -1.838303733189988
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -2.1753292725339537
  dy_mm: -3.171587761587512
  yaw_deg: 1.329763888112078
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 2.4735130356993933
  dy_mm: -2.3664231377579634
  yaw_deg: 1.3643164924795022
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 3.002181127791735
  dy_mm: 1.6903199804470557
  yaw_deg: 1.356647246478435
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -0.10776938277656598
  dy_mm: 3.832880321585276
  yaw_deg: 1.3310293024003161
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -3.682135442320136
  dy_mm: -1.0781590417418099
  yaw_deg: -1.3305788222518529
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -0.11256179488906018
  dy_mm: -3.834672451125602
  yaw_deg: -1.3305134364526991
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 3.0060248721487963
  dy_mm: -1.702670635567229
  yaw_deg: -1.360377264016511
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 2.3246632106505993
  dy_mm: 2.431744924276313
  yaw_deg: -1.3807240954415096
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -2.1717078472762332
  dy_mm: 3.174597720804521
  yaw_deg: -1.3286372633041568
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 6.152072231161493
  dy_mm: -3.6227089327113626
  yaw_deg: -1.5230103784439395
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 5.346497042044124
  dy_mm: 4.731479057243722
  yaw_deg: -1.523007896733506
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -2.8477530321253415
  dy_mm: 6.5469842786995125
  yaw_deg: -1.5230194954232608
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -7.106568041976621
  dy_mm: -0.6852088928977105
  yaw_deg: -1.522990536397589
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -1.5441986932484448
  dy_mm: 6.970383871910938
  yaw_deg: 1.5230444636991962
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -7.106565576906062
  dy_mm: 0.6851842955913107
  yaw_deg: 1.5229851094997888
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -2.8476809556990093
  dy_mm: -6.547054925074191
  yaw_deg: 1.5229772228089453
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 5.3464549775150525
  dy_mm: -4.7314772048258815
  yaw_deg: 1.5230168729948683
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 6.152081880214165
  dy_mm: 3.6226527451419095
  yaw_deg: 1.5230357947344975
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: -0.27229555547133144
  dy_mm: 0.7397333437745155
  yaw_deg: 0.9280133124211621
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: -0.7876987884558357
  dy_mm: -0.03006434281061316
  yaw_deg: 0.9278987504384155
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -0.21507448690301173
  dy_mm: -0.7584847983747052
  yaw_deg: 0.9278306814541748
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: 0.6543486070091422
  dy_mm: -0.4400622656763994
  yaw_deg: 0.927455814687067
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.6204085411029401
  dy_mm: -0.48659221571274824
  yaw_deg: -0.9275687230598536
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: 0.6540350454860087
  dy_mm: 0.44079783473276213
  yaw_deg: -0.9271975513059986
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -0.2150575390305647
  dy_mm: 0.7584294424128712
  yaw_deg: -0.9278367584666427
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -0.7883626508814752
  dy_mm: 0.02762768316221326
  yaw_deg: -0.927120291407195
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: -0.27046372617361847
  dy_mm: -0.740845923503372
  yaw_deg: -0.9273402735333605
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -16.8375832652128
  dy_mm: -4.35060382798536
  yaw_deg: -0.9505061383061189
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 16.17911209857316
  dy_mm: 6.37717050428714
  yaw_deg: 0.9505065993361739
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -16.837583152164004
  dy_mm: 4.350603190395253
  yaw_deg: 0.9505058110065698
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 11.513268212079609
  dy_mm: -5.055462099558685
  yaw_deg: 0.0769321802234397
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 14.489818935889609
  dy_mm: 9.057427635063135
  yaw_deg: 2.9761100203457262
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -0.22784549501478923
  dy_mm: 6.475858820028845
  yaw_deg: -1.5575035451275108
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -3.055246055147469
  dy_mm: 8.65615758155499
  yaw_deg: 0.9457785007186643
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -10.05855458404439
  dy_mm: -3.6876841094380417
  yaw_deg: -0.07444245526595981
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 8.365825681619214
  dy_mm: 9.387545046530683
  yaw_deg: 0.07693221239207326
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -6.342903630555303
  dy_mm: 10.857283997247354
  yaw_deg: 0.07693217689839038
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -12.285955680625811
  dy_mm: -2.6773744853825683
  yaw_deg: 0.07693220163588668
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: -1.250234613648706
  dy_mm: -12.511992431324728
  yaw_deg: 0.07693220215086197
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 11.513268225273663
  dy_mm: 5.05546206858598
  yaw_deg: -0.07693217509632037
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: -1.2502346235573383
  dy_mm: 12.51199242372328
  yaw_deg: -0.07693220475715946
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -12.28595568549261
  dy_mm: 2.6773744940792508
  yaw_deg: -0.07693220100637022
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -6.342903603757113
  dy_mm: -10.857283991966984
  yaw_deg: -0.07693218215744962
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 8.365825679331362
  dy_mm: -9.387545058738555
  yaw_deg: -0.07693221257018973
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -4.1365502295946435
  dy_mm: 16.579580499476
  yaw_deg: 2.9761211178792415
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -6.398681671407228
  dy_mm: -15.844434767037523
  yaw_deg: 2.97609072178428
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 13.09161971629257
  dy_mm: -10.98169434494039
  yaw_deg: 2.9760833970731455
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 14.489715205622014
  dy_mm: -9.057305033047282
  yaw_deg: -2.9760730037311616
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 13.091667436705496
  dy_mm: 10.981712916742017
  yaw_deg: -2.976095383444045
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: -6.398683312801774
  dy_mm: 15.844496822882116
  yaw_deg: -2.976108701323174
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -17.04623929590959
  dy_mm: -1.1893107017934037
  yaw_deg: -2.976088134916374
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -4.1365363003086575
  dy_mm: -16.579554005273067
  yaw_deg: -2.976113732329866
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -6.229315860577708
  dy_mm: 1.7844564386526278
  yaw_deg: -1.5575035497922025
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -3.622083484035251
  dy_mm: -5.373004078723058
  yaw_deg: -1.55750354291194
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 3.990745171055005
  dy_mm: -5.105155586091114
  yaw_deg: -1.557503555762366
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 6.088499631431329
  dy_mm: 2.217844434386139
  yaw_deg: -1.5575035459756892
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -0.2278454769202421
  dy_mm: -6.475858810939423
  yaw_deg: 1.5575035473826515
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 6.088499633761637
  dy_mm: -2.2178444330094353
  yaw_deg: 1.5575035460907154
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 3.9907451909831053
  dy_mm: 5.1051555824340955
  yaw_deg: 1.5575035529584182
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -3.622083464925325
  dy_mm: 5.373004092789392
  yaw_deg: 1.5575035386838132
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -6.2293158398122
  dy_mm: -1.7844564467920407
  yaw_deg: 1.5575035473478882
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -9.174453342113562
  dy_mm: -0.2351039720677604
  yaw_deg: 0.9448051944285573
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -2.622764837884363
  dy_mm: -8.79832883921419
  yaw_deg: 0.947280578136313
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 7.560623765700862
  dy_mm: -5.198725158221714
  yaw_deg: 0.9440209949142118
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 7.284581994371591
  dy_mm: 5.582417482489458
  yaw_deg: 0.9448892820221904
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -3.0502214473017517
  dy_mm: -8.660151467186608
  yaw_deg: -0.9470651464604782
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 7.2890466585115785
  dy_mm: -5.580142858807939
  yaw_deg: -0.9459119148972037
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 7.558660526635421
  dy_mm: 5.212116156856853
  yaw_deg: -0.946805651797709
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -2.612907667088082
  dy_mm: 8.798121404120113
  yaw_deg: -0.9450763786772582
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -9.176945319791258
  dy_mm: 0.22998997895538834
  yaw_deg: -0.945998954447394
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 0.9573396397217131
  dy_mm: -10.56920925269613
  yaw_deg: -0.08564915458525761
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 7.625141451692848
  dy_mm: -2.215561896169286
  yaw_deg: -0.14721540662976995
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: 5.517477650737199
  dy_mm: 9.023505611231732
  yaw_deg: -0.0980172508818819
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -4.964892176784047
  dy_mm: 6.343989922922139
  yaw_deg: -0.1469754086405764
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: -7.575872359362048
  dy_mm: 2.7811292880286205
  yaw_deg: 0.14153904830663286
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -4.865975867505095
  dy_mm: -6.261030577881545
  yaw_deg: 0.14263319438351965
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 4.556937357307955
  dy_mm: -6.739744198025461
  yaw_deg: 0.12886221645741538
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 7.339603159784238
  dy_mm: 2.2732555793992226
  yaw_deg: 0.1424974357799671
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: 0.27488818217128047
  dy_mm: 8.021815779946282
  yaw_deg: 0.15022204980815937
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 2.25376585519784
  dy_mm: 4.044573704586673
  yaw_deg: 1.0563200744243875
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: 0.6656960768652693
  dy_mm: -0.1699877507953509
  yaw_deg: 0.18560342815816766
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -3.5122575899200337
  dy_mm: 6.452862217458355
  yaw_deg: 0.8965326658264811
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -3.1498938378095405
  dy_mm: 3.393288859595669
  yaw_deg: 1.056309343738849
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -4.200712197959904
  dy_mm: -1.9473953777606756
  yaw_deg: 1.0562941806248367
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 0.554531704578106
  dy_mm: -4.597345225432429
  yaw_deg: 1.0562787597720233
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 4.54311331291998
  dy_mm: -0.8935565733279137
  yaw_deg: 1.0562898081592629
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 2.253473478044606
  dy_mm: -4.045322662400363
  yaw_deg: -1.056203521128705
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 4.543174662500981
  dy_mm: 0.8937764817081416
  yaw_deg: -1.056425489053348
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 0.554358633510886
  dy_mm: 4.5971957513057955
  yaw_deg: -1.0562943550577462
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -4.200950722245329
  dy_mm: 1.9481065756869058
  yaw_deg: -1.0562461102795655
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -3.1508953508961643
  dy_mm: -3.393401166745681
  yaw_deg: -1.056294599205685
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: 0.36732337961967776
  dy_mm: 0.5806367208992891
  yaw_deg: 0.18560545517640076
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -0.43865353866109114
  dy_mm: 0.5288071428057926
  yaw_deg: 0.18560587675773788
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: -0.6384754469756697
  dy_mm: -0.2537122851387138
  yaw_deg: 0.1855997741530943
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 0.04407573776786802
  dy_mm: -0.6856570716294612
  yaw_deg: 0.18561266020454512
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: 0.6657175624020775
  dy_mm: 0.16996062658107092
  yaw_deg: -0.18561190181090537
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 0.043992213097321736
  dy_mm: 0.6856393960504477
  yaw_deg: -0.1856098264268431
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: -0.6385027481476976
  dy_mm: 0.2537276583903457
  yaw_deg: -0.18561821473520754
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -0.43865840614067064
  dy_mm: -0.5287821214095471
  yaw_deg: -0.18559742138854504
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: 0.36734146526921385
  dy_mm: -0.5806311088575421
  yaw_deg: -0.18560984801941005
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -7.222389969148615
  dy_mm: -1.346335936765898
  yaw_deg: 0.8965321752122057
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: -0.9514387193521321
  dy_mm: -7.284918800167052
  yaw_deg: 0.8965327977417545
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 6.634403761960819
  dy_mm: -3.155995526178943
  yaw_deg: 0.8965320276895768
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: 5.0516898065016065
  dy_mm: 5.3343998745707015
  yaw_deg: 0.8965325025169351
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -3.5122678240667367
  dy_mm: -6.452861789580586
  yaw_deg: -0.8965324152389331
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 5.051669378797024
  dy_mm: -5.334446165628822
  yaw_deg: -0.8965320514971333
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 6.634385179513015
  dy_mm: 3.1560121702239714
  yaw_deg: -0.8965323476213398
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: -0.9514204920373375
  dy_mm: 7.2849290924954495
  yaw_deg: -0.8965325686534262
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -7.222382177390847
  dy_mm: 1.3463012506885246
  yaw_deg: -0.8965326870759558
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
