source: 'studies/results/robustness/primitives.yaml chosen again in world
  sample_02 by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: 15.912070289059121
  dy_mm: -1.3732243526657881
  yaw_deg: -0.3007057091481848
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: 7.0418350845318685
  dy_mm: 7.595265980842301
  yaw_deg: 1.0814522706765928
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -1.8133876930917543
  dy_mm: 8.082210832249721
  yaw_deg: 2.298616639368459
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: -8.818460742556569
  dy_mm: 3.302439965871217
  yaw_deg: -0.7911564675194054
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: -10.15823547945211
  dy_mm: 2.0070641898596944
  yaw_deg: -1.0638769259799759
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: -12.06105587597328
  dy_mm: -10.465193291169005
  yaw_deg: 0.3001936385902049
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: 2.746276298985544
  dy_mm: -13.498524436458519
  yaw_deg: -0.11623134112893932
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: 5.711882525384108
  dy_mm: -12.534353573589968
  yaw_deg: 0.1180427937181978
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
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
  dx_mm: -5.304446315746071
  dy_mm: -0.4156211886487965
  yaw_deg: -0.2769642963996598
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 4.052762119194845
  dy_mm: 3.107641455453078
  yaw_deg: 0.7314386735553613
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 2.247141064585875
  dy_mm: 3.631729583566121
  yaw_deg: -1.0741580728001399
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: 1.9931338594839145
  dy_mm: -0.04731566141902077
  yaw_deg: 0.7916739878079219
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -7.360734753164079
  dy_mm: -1.1880783743137562
  yaw_deg: -1.4499773409540426
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: 4.243149198660457
  dy_mm: -0.8073687906288687
  yaw_deg: -2.028027725799437
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 1.2562627567952191
  dy_mm: -1.2215253334074763
  yaw_deg: -0.01068676273739215
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 2.0562127888788924
  dy_mm: -1.8353588001759267
  yaw_deg: -0.40563860055889533
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: -1.0283031335410318
  dy_mm: 1.029413386607154
  yaw_deg: -1.6422109378039988
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: 0.0555560365165137
  dy_mm: -1.4512798346223104
  yaw_deg: -0.1644261984748437
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: 2.3439361189995394
  dy_mm: -0.6253906725073878
  yaw_deg: -0.5177523546640034
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 0.6836838968556934
  dy_mm: -0.10333762609789438
  yaw_deg: -0.05761903155971598
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: -1.5274770400981494
  dy_mm: -1.8839046153845411
  yaw_deg: 0.5175470665460302
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 0.7978132329390082
  dy_mm: -1.204909838629922
  yaw_deg: 0.16078763702287735
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: 0.18450187191255008
  dy_mm: 1.410108754804468
  yaw_deg: 1.6148777691020104
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: 4.5302854583210115
  dy_mm: 2.779447304955673
  yaw_deg: 0.27661834213918207
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: -0.4933004648358176
  dy_mm: -0.4865226355253137
  yaw_deg: 0.057941583936120575
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -1.0056717691645678
  dy_mm: 3.3772236656282932
  yaw_deg: -0.1430075456122317
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -1.4371419657837767
  dy_mm: 0.13856092093298733
  yaw_deg: 0.40027503713754353
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -0.9602138331881025
  dy_mm: -5.251513232924033
  yaw_deg: 0.4849161783865037
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 4.4153663657273015
  dy_mm: -1.0934998915750243
  yaw_deg: 0.0666745383278072
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 3.8706617494984
  dy_mm: -3.6827064543943537
  yaw_deg: -0.48135470655264406
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 1.0767317006284487
  dy_mm: 0.9528181751901594
  yaw_deg: -0.400485158576273
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -1.1732225593331247
  dy_mm: 3.3230544178994323
  yaw_deg: 0.1426832613362526
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -5.103503107559295
  dy_mm: 0.13047690955387442
  yaw_deg: -0.7307009633001855
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -3.13916911724749
  dy_mm: -3.722887662866257
  yaw_deg: -0.13271714261077616
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -3.3584670378920958
  dy_mm: 0.4378887724810146
  yaw_deg: -1.2307534983791815
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -5.621314620442076
  dy_mm: -0.3081182793650249
  yaw_deg: 0.0727796252486258
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -0.2911441466139843
  dy_mm: -1.7238844824609643
  yaw_deg: 0.007471298700399795
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 3.313016214754658
  dy_mm: -0.17958010923775614
  yaw_deg: -0.4863063332347577
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 1.2562627567952191
  dy_mm: -1.2215253334074763
  yaw_deg: -0.01068676273739215
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 4.739938679348177
  dy_mm: 3.05056453304916
  yaw_deg: -0.07257830832499523
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 2.4859967746243563
  dy_mm: 2.335377539151443
  yaw_deg: 1.2372558143648302
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -3.9527265204771087
  dy_mm: 1.6170104974866926
  yaw_deg: 1.0741037469333616
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -2.5694192324439165
  dy_mm: -2.0891545781704215
  yaw_deg: 0.4882114282723838
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -1.5995410341455023
  dy_mm: 2.4935398726901687
  yaw_deg: 0.2753311739104166
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -4.689881003572001
  dy_mm: -2.0140187657746136
  yaw_deg: 1.2491744069480966
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: -1.9236815371552556
  dy_mm: -2.844933120225306
  yaw_deg: 1.6680825914685367
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: -0.07664055583493479
  dy_mm: -1.627807783086171
  yaw_deg: 0.41035070847859473
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: 3.2270631182772203
  dy_mm: -1.1795011226541723
  yaw_deg: -1.6679418339769474
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 4.976416496022187
  dy_mm: 1.1278369492849927
  yaw_deg: -1.2483465390636856
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: -0.1820333345267977
  dy_mm: 2.9606119587389155
  yaw_deg: -0.28012277687312337
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -1.5843971326991886
  dy_mm: -1.2101877252412023
  yaw_deg: -0.7915958888551677
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: 1.0516705253210925
  dy_mm: -1.2543963200944486
  yaw_deg: -0.3997631894206258
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -1.6369215105721704
  dy_mm: -6.8860576826283175
  yaw_deg: -1.5077056780503353
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 7.0877846012082575
  dy_mm: -4.033246457514574
  yaw_deg: -1.6834435303439808
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 2.274122940621556
  dy_mm: 3.8718019394473164
  yaw_deg: -2.0720386686362193
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -4.237566966366961
  dy_mm: 6.253012291528115
  yaw_deg: -1.4999542748171302
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -4.101841180054747
  dy_mm: 1.8100639138774341
  yaw_deg: 2.076708974124909
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -3.369165583823386
  dy_mm: -7.4239257031348265
  yaw_deg: 1.6878421450666887
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 5.375479980366836
  dy_mm: -4.601866938680908
  yaw_deg: 1.506806798910569
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 6.649607703508082
  dy_mm: 3.364186412003598
  yaw_deg: 1.4489170989141424
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -0.24698097029095464
  dy_mm: 7.550224143427533
  yaw_deg: 1.5012678300912652
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 5.258866195595297
  dy_mm: 2.0591918687916
  yaw_deg: -1.3955252087748504
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: -1.2661678204265154
  dy_mm: 2.598963820221004
  yaw_deg: -0.6546442479400045
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -0.7576079110627371
  dy_mm: -1.4652134116661581
  yaw_deg: -1.019797637281399
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: 1.7923585020288257
  dy_mm: -1.6370393348256376
  yaw_deg: -0.723642466594594
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: 1.474163840861507
  dy_mm: -0.7393320168020404
  yaw_deg: 1.0198701777955461
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -0.512985709488712
  dy_mm: 2.8405457734565958
  yaw_deg: 0.6515882760351804
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -5.4677634888889814
  dy_mm: -1.4282991402673106
  yaw_deg: 1.3981755079819884
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: -2.971044589255011
  dy_mm: -3.134951094015446
  yaw_deg: 2.025142856373809
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: -0.44521123834785215
  dy_mm: -2.3727925117855926
  yaw_deg: 0.7340781967729555
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 4.739938679348177
  dy_mm: 3.05056453304916
  yaw_deg: -0.07257830832499523
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 2.4859967746243563
  dy_mm: 2.335377539151443
  yaw_deg: 1.2372558143648302
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -3.9527265204771087
  dy_mm: 1.6170104974866926
  yaw_deg: 1.0741037469333616
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -2.5694192324439165
  dy_mm: -2.0891545781704215
  yaw_deg: 0.4882114282723838
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 2.247141064585875
  dy_mm: 3.631729583566121
  yaw_deg: -1.0741580728001399
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -3.3584670378920958
  dy_mm: 0.4378887724810146
  yaw_deg: -1.2307534983791815
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -5.621314620442076
  dy_mm: -0.3081182793650249
  yaw_deg: 0.0727796252486258
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: -0.2911441466139843
  dy_mm: -1.7238844824609643
  yaw_deg: 0.007471298700399795
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 3.313016214754658
  dy_mm: -0.17958010923775614
  yaw_deg: -0.4863063332347577
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 0.26993818266194103
  dy_mm: 0.22838408424054862
  yaw_deg: -0.524874261222654
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: -1.040071150252368
  dy_mm: 1.881080402046564
  yaw_deg: -0.6006450228712399
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -5.0580868990501795
  dy_mm: 0.42048426748921713
  yaw_deg: -1.116381657108703
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -4.048850062122217
  dy_mm: -5.50107280770507
  yaw_deg: -1.3813924193625668
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 3.8460090207124953
  dy_mm: 3.3154046611988206
  yaw_deg: 1.117362544608765
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -0.26718110259068717
  dy_mm: 2.1318790496247852
  yaw_deg: 0.5999919255386044
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -0.35628694210233325
  dy_mm: 0.029613715725394184
  yaw_deg: 0.5206134772023326
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -0.5831780748396634
  dy_mm: -2.6926269317173803
  yaw_deg: 0.4045250878534966
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 7.630402518331353
  dy_mm: -2.3803708319227717
  yaw_deg: 1.8026454601594664
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: -2.796056023847383
  dy_mm: -2.100108476668419
  yaw_deg: 0.8211589034400211
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 4.164704327570566
  dy_mm: 3.6380413704967927
  yaw_deg: 1.0415740579450412
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: 5.204208396043191
  dy_mm: 2.698190289727737
  yaw_deg: 1.740789445516123
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: 1.3124806183933306
  dy_mm: 0.7521501553569311
  yaw_deg: 0.46704000023901804
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 0.9582589113705999
  dy_mm: -3.944531013068257
  yaw_deg: 0.31157547301333555
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: 5.639152634709577
  dy_mm: 0.01930052413175384
  yaw_deg: 0.5246753231155744
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: -3.3150569476736633
  dy_mm: 1.1390274081594118
  yaw_deg: 0.5323359800181309
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: -4.579504494297224
  dy_mm: -3.291868875115398
  yaw_deg: -0.5308760985033358
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: 1.543279817752917
  dy_mm: -3.766540848687275
  yaw_deg: -0.3174380594331795
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: 3.496772296149987
  dy_mm: -0.05614553192820658
  yaw_deg: -0.8215555223420177
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 2.0125881960130623
  dy_mm: 2.8691453269531135
  yaw_deg: -0.5355478778922427
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -1.0280427012719664
  dy_mm: 4.343517135247245
  yaw_deg: 1.3955863603513605
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -2.232950935858073
  dy_mm: 0.14640886997986952
  yaw_deg: 0.3723968761834867
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -0.6332112197291854
  dy_mm: -5.78779644074951
  yaw_deg: 0.9487789863396623
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 2.304925275930185
  dy_mm: -1.8916991104053396
  yaw_deg: 0.3220144187942202
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 3.9128400047066565
  dy_mm: -4.309601763328106
  yaw_deg: -0.9509911409098437
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 1.7229509901125806
  dy_mm: 1.431568394628842
  yaw_deg: -0.3734215246599224
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: -1.7235733840153613
  dy_mm: 4.1181738585655365
  yaw_deg: -1.3953353129883492
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -5.504221825293467
  dy_mm: 0.49299240452038773
  yaw_deg: -1.04005951860448
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -1.117838533875222
  dy_mm: -3.010819458231876
  yaw_deg: -0.3767328224778306
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -5.338928381601212
  dy_mm: 0.5711366389257092
  yaw_deg: -0.49128027761060156
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -5.524162854320781
  dy_mm: 1.1152133349647706
  yaw_deg: -0.299950033798011
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: -3.911790379534592
  dy_mm: -5.750911717384654
  yaw_deg: 1.5142815623949701
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 3.9291459482592987
  dy_mm: -4.482708868035574
  yaw_deg: 1.189225508888728
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: 6.541745492881336
  dy_mm: -2.356451176128531
  yaw_deg: -1.5137312218406265
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 3.81040477639121
  dy_mm: 4.1468515413954234
  yaw_deg: 0.3023407609837944
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 3.9822823331336537
  dy_mm: 3.5968239026648776
  yaw_deg: 0.48934110879908194
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -5.79749248186897
  dy_mm: -0.875650024209095
  yaw_deg: -1.7419082118863844
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -0.5426067072769077
  dy_mm: -5.939489101818049
  yaw_deg: -1.191819598299785
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -0.23762932137642334
  dy_mm: 1.421547593201525
  yaw_deg: -0.0683026799750819
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -3.81903456890685
  dy_mm: 0.16075849046025276
  yaw_deg: 0.9803891383001224
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: -2.013624471606641
  dy_mm: -2.829590316872298
  yaw_deg: 0.6069866090173832
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 1.3839667665503128
  dy_mm: -1.4107941817987548
  yaw_deg: 0.22532289762089833
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: 3.2885648527613696
  dy_mm: -1.0998003904597642
  yaw_deg: -0.6046482845945202
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 2.994605655771501
  dy_mm: 2.3755707273940327
  yaw_deg: -0.979842589140087
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: -0.6567683360700085
  dy_mm: 1.293213632539356
  yaw_deg: 0.062415987823026514
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -1.504016387248633
  dy_mm: -0.16359234972986342
  yaw_deg: -0.46726076718988807
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -0.3056611337991493
  dy_mm: -1.9707459508348182
  yaw_deg: -0.23269798914496637
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 5.178514439658404
  dy_mm: 7.8489518931665145
  yaw_deg: 0.7878813384311876
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: -15.437471207800382
  dy_mm: 7.700879935179147
  yaw_deg: -0.6275998900552954
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: -13.230383941976706
  dy_mm: -8.827869118992433
  yaw_deg: 0.1394876452247859
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: 15.902972180826604
  dy_mm: 0.6426511980568834
  yaw_deg: -0.13662907401680516
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: 7.962810456545355
  dy_mm: 15.301770115215074
  yaw_deg: 0.62628837384815
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: -3.2432051853821084
  dy_mm: 3.904306771015059
  yaw_deg: -0.5416801073554157
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -8.557116278925538
  dy_mm: -1.2810625598966505
  yaw_deg: -0.5921303206502765
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -4.5818904069516275
  dy_mm: -1.2025471123890323
  yaw_deg: -0.06867492799130469
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -2.018106081234352
  dy_mm: -4.7791555910169095
  yaw_deg: -1.1856585585988437
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 1.1242153884507902
  dy_mm: 1.174344396787885
  yaw_deg: 0.47650430694060436
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: -1.1307496458675952
  dy_mm: -1.9232088533467233
  yaw_deg: 0.029066358870875754
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: -1.613604508057416
  dy_mm: 0.2804102695509284
  yaw_deg: -0.4667579840460657
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 4.431959245206666
  dy_mm: -2.682152808516565
  yaw_deg: 1.181693609679571
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 4.413460843626538
  dy_mm: 1.7200331754750546
  yaw_deg: 0.06811488170546588
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: 0.32662960833864063
  dy_mm: 5.065633782554981
  yaw_deg: 0.5423183321957852
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: 2.041970466704286
  dy_mm: -0.8875030500448878
  yaw_deg: -0.027225934247318895
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -6.503209320354814
  dy_mm: 0.9683811176640972
  yaw_deg: 2.1993926859861004
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -2.521496366725511
  dy_mm: -7.382473472848008
  yaw_deg: 2.275881539831998
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 6.210891733703263
  dy_mm: -5.014458529939008
  yaw_deg: 1.7167973593272319
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 7.50645453748429
  dy_mm: 5.126652844908611
  yaw_deg: 1.997378034561216
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -2.0628721694553005
  dy_mm: -7.7073909936454434
  yaw_deg: -1.711665534293481
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 6.369688042301803
  dy_mm: -4.503830713489554
  yaw_deg: -2.274310057134349
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 4.715167062634212
  dy_mm: 4.598592139110621
  yaw_deg: -2.196738174857091
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -3.2820718842241474
  dy_mm: 7.606407010213051
  yaw_deg: -2.2971044903038402
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -9.07835620504957
  dy_mm: -0.2629393213120948
  yaw_deg: -1.9961739087717263
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -5.254337911162899
  dy_mm: -5.3626839368433625
  yaw_deg: 0.004911318715425328
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 3.268391931964915
  dy_mm: -1.7098835253395364
  yaw_deg: 0.25845941175840526
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 4.960178973450784
  dy_mm: 4.369015928947788
  yaw_deg: -0.22553110521578462
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: -1.8944783105931786
  dy_mm: 5.710029811037916
  yaw_deg: -0.3896077392392844
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -6.577719797320154
  dy_mm: 0.6198856382760481
  yaw_deg: 0.22571535851857358
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: -1.6353468056095148
  dy_mm: -3.3034068924579616
  yaw_deg: -0.2618567807510983
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 7.403953834619359
  dy_mm: -1.2626578377523447
  yaw_deg: -0.0006924112388547732
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 7.694032252464459
  dy_mm: 3.991235080207683
  yaw_deg: 0.5995956122943971
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -1.823393360686771
  dy_mm: 5.733266874187838
  yaw_deg: 0.38970993178544955
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
