source: 'studies/results/robustness/no-lunge/primitives.yaml chosen again in world
  leg1_base_limp by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 20.041360862589016
  dy_mm: 2.8145153052586105
  yaw_deg: 0.10559741989955417
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 21.85589348390122
  dy_mm: 16.594566418700843
  yaw_deg: -0.8623669914698902
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.38170696508299945
  dy_mm: 18.2614395889216
  yaw_deg: 0.17014137195975623
  fitness: 1.364054972564562
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -14.559468191749172
  dy_mm: 14.05699835076938
  yaw_deg: -0.10559664846854655
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -22.090774366733573
  dy_mm: 0.3579837986513629
  yaw_deg: -3.498537771087709
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -9.089555990068732
  dy_mm: -15.776543340111342
  yaw_deg: -0.3509116809440878
  fitness: 1.1677202918528817
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -1.9145039341044097
  dy_mm: -18.104367791395518
  yaw_deg: 0.34986675367673736
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 315.0
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 18.08223231146362
  dy_mm: -12.695014730367758
  yaw_deg: 3.4985389747333935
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
  direction_deg: 0.0
  chromosome:
  - 7d126fc334cd3a0899c96c87b90823
  dx_mm: 9.266062488961683
  dy_mm: 1.336110300714444
  yaw_deg: -0.24768614922086635
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 5.913704087341657
  dy_mm: 22.450189490730338
  yaw_deg: 5.768991510499352
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -13.45574758539264
  dy_mm: 12.659264227603892
  yaw_deg: -0.1091440419164607
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -9.401540262804687
  dy_mm: 3.6103609365016975
  yaw_deg: -2.827897672782025
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -2.0416646525642186
  dy_mm: -17.165158329058226
  yaw_deg: 0.7278064710856476
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: -7.786633765731822
  dy_mm: 5.732749395729977
  yaw_deg: 0.8871572483131953
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 3.6877733844737977
  dy_mm: 13.589750116432814
  yaw_deg: -0.3766514156860955
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -8.435743045303461
  dy_mm: 3.8833318475882628
  yaw_deg: -1.2560316136979182
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -1.9411042781090027
  dy_mm: -3.2142952459092955
  yaw_deg: 1.4183757896610276
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 3.734466873955259
  dy_mm: -6.819049153500407
  yaw_deg: -2.092640808924834
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 9.107205984088
  dy_mm: -1.8167292821780472
  yaw_deg: 1.2560350837474314
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 5.004383359977276
  dy_mm: 13.161957599628332
  yaw_deg: 0.3766514180164939
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -6.7110560966002115
  dy_mm: 6.527390847179838
  yaw_deg: 0.24768615404503164
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -7.029383678505162
  dy_mm: -3.321662121483659
  yaw_deg: 2.092640804623935
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: -0.31892904581686043
  dy_mm: -3.741371959178221
  yaw_deg: -1.4183757919808173
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: 8.4102735834387
  dy_mm: 1.585276371775182
  yaw_deg: -1.6111147992327568
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: 10.356351832620327
  dy_mm: -0.13705599292176154
  yaw_deg: -1.3373788621258758
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -6.373513263985151
  dy_mm: -21.213737271011077
  yaw_deg: 2.727533036255643
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 15.117546478260667
  dy_mm: -14.799428106274718
  yaw_deg: 3.0512623806376213
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: -8.459023960474251
  dy_mm: 5.976430126860132
  yaw_deg: 1.3373788337728358
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -5.872252167170969
  dy_mm: 6.2259503065756086
  yaw_deg: 1.6111147913422474
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: 8.411605240069646
  dy_mm: 21.63857219979993
  yaw_deg: -5.768992219732333
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -20.930216963332885
  dy_mm: -3.0862592547419982
  yaw_deg: -3.051597748345589
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -7.3128184859218095
  dy_mm: -20.909398530084403
  yaw_deg: -2.7277703838184206
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -11.26564109786052
  dy_mm: 3.425534480322602
  yaw_deg: -1.0973929761220813
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -8.437685590771892
  dy_mm: -15.086965295491087
  yaw_deg: -0.7278064494154509
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 3.2294397071536247
  dy_mm: -9.247819888376995
  yaw_deg: 1.7834376043449378
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 13.03502111045944
  dy_mm: 6.0747301185267615
  yaw_deg: -1.5445155466681848
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -2.0416646525642186
  dy_mm: -17.165158329058226
  yaw_deg: 0.7278064710856476
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 11.1275737249108
  dy_mm: -3.85046217994421
  yaw_deg: 1.097393001456631
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 10.584397928750988
  dy_mm: 15.1752521761325
  yaw_deg: -0.24222552551419646
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.974882685674563
  dy_mm: 12.576393072224352
  yaw_deg: 1.5445615991895076
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -8.029567779611611
  dy_mm: -5.520936056035167
  yaw_deg: -1.7508544728667466
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -1.1844145138943771
  dy_mm: -2.556057377287855
  yaw_deg: -1.671650623022029
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -3.5609229288211766
  dy_mm: -16.932204990719995
  yaw_deg: 0.29065713753720535
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 7.263589579973304
  dy_mm: -6.163386911946821
  yaw_deg: 1.8404552877655898
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 21.224000509976477
  dy_mm: 16.538438746574542
  yaw_deg: -0.9590865080938462
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -7.071685216089236
  dy_mm: -15.791529282460944
  yaw_deg: -0.29064619231279926
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: -0.5442013708420076
  dy_mm: -2.7640753156879567
  yaw_deg: 1.6716506469259973
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 18.327215004531617
  dy_mm: 2.3322595354629714
  yaw_deg: 0.10943819248827583
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -7.449526639029241
  dy_mm: 25.855032473046087
  yaw_deg: 0.9590864953746275
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -9.4991042499655
  dy_mm: -0.7168784377896036
  yaw_deg: -1.8404528174396286
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -5.921578229545799
  dy_mm: -14.560565413714517
  yaw_deg: -0.6522938387655492
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 11.4706551736505
  dy_mm: -1.4537017913156718
  yaw_deg: -0.13574656543024888
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 15.245396891301347
  dy_mm: 10.29863458547153
  yaw_deg: 0.42441315944167124
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -12.180457889713074
  dy_mm: 16.19822472965002
  yaw_deg: -1.414745873134931
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -10.126465337257887
  dy_mm: 5.5685632035086225
  yaw_deg: 0.1350096944014913
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -3.767836115627039
  dy_mm: -15.260366259741492
  yaw_deg: 0.6522954898991193
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 9.730625076235043
  dy_mm: -2.615505474217147
  yaw_deg: 2.8310141812465535
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 19.375965190200745
  dy_mm: 5.943417385936547
  yaw_deg: 1.4155164623065202
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -6.152074733186504
  dy_mm: 17.599242118779785
  yaw_deg: -0.36405500717582784
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: -2.4500355862440344
  dy_mm: -4.003247465678725
  yaw_deg: 1.6568495646161825
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -7.9277462749067595
  dy_mm: 26.2718572862677
  yaw_deg: 0.8623669217043334
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -8.640151939446529
  dy_mm: -1.1981079890664381
  yaw_deg: -2.465221785350912
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -0.37092932831147263
  dy_mm: -4.678789994573343
  yaw_deg: -1.6568495457024768
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 6.285786294264769
  dy_mm: -6.047813666427105
  yaw_deg: 2.46519592992421
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 11.1275737249108
  dy_mm: -3.85046217994421
  yaw_deg: 1.097393001456631
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 10.584397928750988
  dy_mm: 15.1752521761325
  yaw_deg: -0.24222552551419646
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.974882685674563
  dy_mm: 12.576393072224352
  yaw_deg: 1.5445615991895076
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -8.029567779611611
  dy_mm: -5.520936056035167
  yaw_deg: -1.7508544728667466
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -11.26564109786052
  dy_mm: 3.425534480322602
  yaw_deg: -1.0973929761220813
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -8.437685590771892
  dy_mm: -15.086965295491087
  yaw_deg: -0.7278064494154509
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 3.2294397071536247
  dy_mm: -9.247819888376995
  yaw_deg: 1.7834376043449378
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 13.03502111045944
  dy_mm: 6.0747301185267615
  yaw_deg: -1.5445155466681848
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -4.999827782852657
  dy_mm: 4.824880553433941
  yaw_deg: 1.3792526498696573
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 6.995777336865618
  dy_mm: 16.125122548513136
  yaw_deg: -4.6122571017875025
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -8.029629092066772
  dy_mm: -21.820085448171618
  yaw_deg: -2.7704195067830626
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 3.818458049535464
  dy_mm: 17.157693382711546
  yaw_deg: 4.612306996466347
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: 6.880939273216558
  dy_mm: 0.9645852886903148
  yaw_deg: -1.379252653794838
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 9.669144771537418
  dy_mm: 0.061023298811336196
  yaw_deg: -0.8871573001650375
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -6.329418435831822
  dy_mm: -22.372517356684973
  yaw_deg: 2.7704194167965652
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
