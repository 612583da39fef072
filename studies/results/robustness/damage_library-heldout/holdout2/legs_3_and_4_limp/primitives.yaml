source: 'studies/results/robustness/primitives.yaml chosen again in world
  legs_3_and_4_limp by the repeated moves there (studies/experiments/damage_library.py): an upper
  bound, the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 13.374672132789467
  dy_mm: -0.641226651261555
  yaw_deg: -0.8297545720231685
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 8.633810522306195
  dy_mm: 2.8022920679430197
  yaw_deg: -1.0295611425739526
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -3.644737281288082
  dy_mm: 6.873663448208468
  yaw_deg: -0.3840139133518182
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -9.668165735726076
  dy_mm: 9.031495724251467
  yaw_deg: 0.8459771850628763
  fitness: 1.2873426124112188
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -12.982586545314117
  dy_mm: 2.012617572864816
  yaw_deg: 0.22792357373950076
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -14.642885806707397
  dy_mm: -15.644774217060032
  yaw_deg: 11.703133245929735
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.0
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 2.650571819685859
  dy_mm: -21.263755138395936
  yaw_deg: -11.703124042133956
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 11.686119434182942
  dy_mm: -6.002732298774448
  yaw_deg: -0.2279233129270129
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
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
  dx_mm: -3.4734605115018518
  dy_mm: -4.718378830685783
  yaw_deg: 2.3604946666907534
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: -2.457846847093252
  dy_mm: -3.8425009020634375
  yaw_deg: -0.6500901205810783
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.7603196287155225
  dy_mm: -2.5165263194177614
  yaw_deg: -0.057702557894650064
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -6.1646772513965225
  dy_mm: -8.78214690620853
  yaw_deg: 1.0991673861794133
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -3.250827318416146
  dy_mm: -12.860797304653175
  yaw_deg: -0.4415178483316766
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -0.7279202703944243
  dy_mm: -3.560597134095519
  yaw_deg: 1.8171898213775475
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: 4.145812371991265
  dy_mm: -10.912312915230949
  yaw_deg: -7.280250331698393
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 0.2910508668282661
  dy_mm: 1.0844029531532091
  yaw_deg: 0.1737458326658367
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -5.5751435187897265
  dy_mm: -3.9312284623931335
  yaw_deg: -1.1229495445319004
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -1.6170616931126216
  dy_mm: -5.525136370074451
  yaw_deg: 0.0897916013019206
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: -0.2970828538947141
  dy_mm: -3.434051373487403
  yaw_deg: -0.8660898894334854
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 2.199667805295242
  dy_mm: -6.457417742873426
  yaw_deg: 1.122949535866662
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 0.40193097925962884
  dy_mm: 1.0483758471327267
  yaw_deg: -0.17374583231278407
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: 0.036695089017139255
  dy_mm: -5.858897582262547
  yaw_deg: -2.360494662271708
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -1.778139963490892
  dy_mm: -2.9528271044909986
  yaw_deg: 0.8660898431437498
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: -1.9393626851101826
  dy_mm: -5.42041522211248
  yaw_deg: -0.08979139095587713
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: 4.8855358947577745
  dy_mm: -2.534894452892089
  yaw_deg: 0.7643167758874939
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -13.25033179733603
  dy_mm: -10.231021219717501
  yaw_deg: 10.203353592484927
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: 1.8960911575623058
  dy_mm: 1.0065556629554093
  yaw_deg: -0.1589499183731069
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: -0.1995406506194929
  dy_mm: -1.4506517542251176
  yaw_deg: -0.32282114990985966
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 4.710153248602825
  dy_mm: -16.0684273949742
  yaw_deg: -10.203961542449726
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -5.442423503268283
  dy_mm: 0.8210134243567746
  yaw_deg: -0.7642959309466856
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -0.2701284581801562
  dy_mm: -4.553439366674079
  yaw_deg: 0.6501005144017131
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -0.6912399265895686
  dy_mm: -1.2908889916390827
  yaw_deg: 0.3228211616341782
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -0.9423313867315275
  dy_mm: 1.9288149972067012
  yaw_deg: 0.15894992124490562
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -3.8201434539760104
  dy_mm: -2.433867557635988
  yaw_deg: 1.5595065088072133
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -1.5040256589524392
  dy_mm: -3.30863667582761
  yaw_deg: -1.8173395600000193
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 1.1371504000758412
  dy_mm: -12.80110616867795
  yaw_deg: -1.0677513326997548
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 5.351462364643557
  dy_mm: -4.530181658958489
  yaw_deg: 0.09033666762627224
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: -0.7279202703944243
  dy_mm: -3.560597134095519
  yaw_deg: 1.8171898213775475
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 1.64375489857015
  dy_mm: -4.217549173314287
  yaw_deg: -1.5603820587315504
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: -2.094280461049542
  dy_mm: -1.5890322631933493
  yaw_deg: 0.057708212567120554
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.992198360991539
  dy_mm: -0.5194834683353051
  yaw_deg: -0.0903367303054079
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -8.44427542001476
  dy_mm: -9.687912382484402
  yaw_deg: 1.0677513761809725
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -8.605806417496847
  dy_mm: -0.04474611393908377
  yaw_deg: 1.422409968571706
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -4.531955650657981
  dy_mm: -11.878273162713569
  yaw_deg: 0.5147365623352695
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: -3.5681325051485295
  dy_mm: -0.49096017739125364
  yaw_deg: -1.8314968603744213
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: -4.790228208023345
  dy_mm: 0.35394260369478947
  yaw_deg: -1.5050926352978022
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -3.316369484775257
  dy_mm: -12.264974753946683
  yaw_deg: -0.5145922228123861
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 6.9359378277324595
  dy_mm: -5.094565111349028
  yaw_deg: -1.4224107318120915
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 13.13029006481373
  dy_mm: 1.6238274846253777
  yaw_deg: -0.84597709492254
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 4.083417939385658
  dy_mm: -2.529280438807601
  yaw_deg: 1.5050925403796014
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: 2.598100993646118
  dy_mm: -2.494491855030644
  yaw_deg: 1.8314968997104173
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -2.3034006807088954
  dy_mm: -5.8484354174976705
  yaw_deg: -0.5940681473560046
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: -2.281685802465223
  dy_mm: -13.13818988268093
  yaw_deg: -3.42836291243549
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 5.0352787989076155
  dy_mm: -6.122208988452279
  yaw_deg: -2.0781711199176476
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -11.45567474603699
  dy_mm: -0.5458020009573722
  yaw_deg: 0.165875121807042
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -5.8758158939606515
  dy_mm: -11.97141928461329
  yaw_deg: 3.4265162198233914
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -1.574126331257728
  dy_mm: -6.085407632555884
  yaw_deg: 0.594072643867505
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: -0.19431365711478732
  dy_mm: -10.777325101432837
  yaw_deg: -1.0957135540736291
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 8.947020916927174
  dy_mm: -7.175045632028031
  yaw_deg: -0.16587431847369435
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -7.672170702830255
  dy_mm: -1.9933081005350735
  yaw_deg: 2.0781716068378326
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 8.435806556083385
  dy_mm: -3.2696522253148217
  yaw_deg: -2.3601970514563613
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 4.59026857281322
  dy_mm: -3.95159872209123
  yaw_deg: 1.4393656120697247
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: 2.3289725747557046
  dy_mm: -3.0297993667836813
  yaw_deg: 1.4470935269927008
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -11.197249170461486
  dy_mm: 7.342666853416123
  yaw_deg: 0.8297523251354876
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -8.746563818584821
  dy_mm: 2.3132370374859663
  yaw_deg: 2.3601969453277425
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: -4.929412394327441
  dy_mm: -12.315391844570632
  yaw_deg: 0.4415178505759222
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: -3.6650485813208076
  dy_mm: -1.082222566901326
  yaw_deg: -1.4470934750453943
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: -6.036296627677832
  dy_mm: -0.49881747592279346
  yaw_deg: -1.439365773022908
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 1.64375489857015
  dy_mm: -4.217549173314287
  yaw_deg: -1.5603820587315504
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: -2.094280461049542
  dy_mm: -1.5890322631933493
  yaw_deg: 0.057708212567120554
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.992198360991539
  dy_mm: -0.5194834683353051
  yaw_deg: -0.0903367303054079
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -8.44427542001476
  dy_mm: -9.687912382484402
  yaw_deg: 1.0677513761809725
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.7603196287155225
  dy_mm: -2.5165263194177614
  yaw_deg: -0.057702557894650064
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -3.8201434539760104
  dy_mm: -2.433867557635988
  yaw_deg: 1.5595065088072133
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 236.65
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -1.5040256589524392
  dy_mm: -3.30863667582761
  yaw_deg: -1.8173395600000193
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 1.1371504000758412
  dy_mm: -12.80110616867795
  yaw_deg: -1.0677513326997548
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 5.351462364643557
  dy_mm: -4.530181658958489
  yaw_deg: 0.09033666762627224
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: -0.3153030140021227
  dy_mm: 2.6956855092456826
  yaw_deg: -1.2564519321222638
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 0.24777829812897778
  dy_mm: -5.711915931111892
  yaw_deg: 0.643975580928048
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -1.1247956698008315
  dy_mm: -3.139765580725884
  yaw_deg: 0.801407318847768
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -1.3563393599163898
  dy_mm: 1.7410235159020002
  yaw_deg: 0.3076207180140863
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: -3.5578364700114675
  dy_mm: -4.475396381519433
  yaw_deg: -0.6439755445656814
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: 1.8395741928044198
  dy_mm: 1.9955244022455678
  yaw_deg: 1.256452174236697
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: -9.768126443080522
  dy_mm: -6.391372831003565
  yaw_deg: 7.280238072844687
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: 2.1206494911237224
  dy_mm: 0.6112810834751152
  yaw_deg: -0.3076206862880182
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: -0.9355291081649597
  dy_mm: -3.2012620362649216
  yaw_deg: -0.8014073186036383
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 4.952299635992337
  dy_mm: -3.7647107583893975
  yaw_deg: 1.3656138069955523
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: -3.6975068746721877
  dy_mm: -0.8279448784808001
  yaw_deg: -1.9278690328711148
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -5.6588566548982975
  dy_mm: 1.6714822505257778
  yaw_deg: -2.592668510903273
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -5.337753366645856
  dy_mm: 7.341928686222792
  yaw_deg: 1.0295611596322873
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -0.5922989535971819
  dy_mm: -13.322824655861258
  yaw_deg: -0.13370190727352488
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: -0.2018545959876903
  dy_mm: 0.31949410718735444
  yaw_deg: 0.3648008084312052
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 138.43
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -0.2657309039462992
  dy_mm: -3.8778641977497434
  yaw_deg: -1.8676616192446576
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -4.004770595040799
  dy_mm: -4.914853311087598
  yaw_deg: 0.0004096600012769569
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 0.5138825025302467
  dy_mm: -5.0703599968910495
  yaw_deg: -0.5734409539398739
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 5.57
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: -2.0643705168799036
  dy_mm: -3.2934507082442908
  yaw_deg: 1.8676616267919508
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 0.3510977412864182
  dy_mm: 0.13982900938030735
  yaw_deg: -0.36480079737897986
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -6.219336155278977
  dy_mm: -0.13482633127610044
  yaw_deg: -1.3656138231804724
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -3.396024193535432
  dy_mm: -3.799955824737314
  yaw_deg: 0.5734407634712253
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 0.3510492596521595
  dy_mm: -6.3301443089200955
  yaw_deg: -0.0004097480460121261
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -1.130984407663925
  dy_mm: 3.7760899848417724
  yaw_deg: -0.5747386967622935
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: 2.7499880340141387
  dy_mm: -2.282471394022191
  yaw_deg: 0.45780239173724124
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 1.4655753169538879
  dy_mm: -1.0357830476331187
  yaw_deg: -0.6712837444242208
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: 3.134512001068036
  dy_mm: 2.3901422274239175
  yaw_deg: 0.5747377884581811
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: 2.5044748694268026
  dy_mm: -2.846111953146513
  yaw_deg: 1.928146057646888
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -1.7944932808695704
  dy_mm: 0.02347748229879046
  yaw_deg: 0.6712837571322317
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -3.566390031690183
  dy_mm: -0.2301557152166001
  yaw_deg: -0.45780239118941257
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -10.576519910519016
  dy_mm: 3.8527575513364045
  yaw_deg: -1.4240029416330342
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -2.696989914351661
  dy_mm: -17.522653823784132
  yaw_deg: 1.2812250030779206
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: -2.117161904940804
  dy_mm: -8.665747951687901
  yaw_deg: -1.9145816011697763
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 18.8
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: -3.5256715648622423
  dy_mm: -3.346510429912734
  yaw_deg: -0.8999996772090704
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -8.117647482359619
  dy_mm: -15.761375476518317
  yaw_deg: -1.2812250706944923
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 10.82117828982756
  dy_mm: -3.0997763406402123
  yaw_deg: 1.4240029276477886
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 5.560583757847871
  dy_mm: -1.9739349051990096
  yaw_deg: 2.5926684533220508
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: 0.8852988872918564
  dy_mm: -4.779721721386197
  yaw_deg: 0.899999666342339
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -3.3807790865895164
  dy_mm: -8.255173781130328
  yaw_deg: 1.9145815684798313
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -11.63741017929907
  dy_mm: -1.873858855772103
  yaw_deg: 2.050940455847382
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 260.66
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -3.388216635045943
  dy_mm: -8.97781130404806
  yaw_deg: 0.12105652412438267
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 332.66
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: -3.6213303663658736
  dy_mm: -5.031128968984654
  yaw_deg: -5.638645098800632
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: -4.746944738947413
  dy_mm: 0.18228183782005924
  yaw_deg: -2.041282016303856
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -2.536076822942886
  dy_mm: -9.254256225779034
  yaw_deg: -0.12092775514522192
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 8.313145403914751
  dy_mm: -8.356483876797347
  yaw_deg: -2.050696269797897
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: 3.9475012822673077
  dy_mm: -2.642715469076248
  yaw_deg: 2.041281948405511
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 171.35
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -0.027505626866857896
  dy_mm: -6.198833525007702
  yaw_deg: 5.638645240893968
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 4.050044161238276
  dy_mm: -0.5576124153486728
  yaw_deg: 0.35069355921415035
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: -6.048717051809715
  dy_mm: -6.6726870765529
  yaw_deg: 0.070996634244758
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: -2.4266794066203654
  dy_mm: -15.939276078199889
  yaw_deg: 1.5608139066906812
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -4.515779158498706
  dy_mm: -3.10617266861367
  yaw_deg: -3.096601244093966
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 173.36
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: 0.9714078707297007
  dy_mm: -8.953663746730008
  yaw_deg: -0.07099660187315027
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -3.604310997897045
  dy_mm: 1.9294323805844948
  yaw_deg: -0.3506932112188089
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: -7.351778603147668
  dy_mm: -11.126541127715665
  yaw_deg: 0.13370221821017422
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: 1.8274173589181144
  dy_mm: -5.169438922646396
  yaw_deg: 3.0964538843513645
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: -9.24439501119296
  dy_mm: -17.299837572908167
  yaw_deg: -1.6399366955914032
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: -4.553652234524812
  dy_mm: 1.079407871492095
  yaw_deg: -2.2491880427306623
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -5.244516721397269
  dy_mm: -6.5196611325230505
  yaw_deg: 1.3390313600340387
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -9.573991140285308
  dy_mm: 2.056040508968671
  yaw_deg: 6.299529741923383
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -2.736357577243477
  dy_mm: -1.8891975080247114
  yaw_deg: 1.4774228389361268
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: -3.499416683720203
  dy_mm: -8.539612630863765
  yaw_deg: -0.31517060224476745
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: -3.776903069343599
  dy_mm: -2.516013910090807
  yaw_deg: -2.1979208085732544
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 1.1031207272625374
  dy_mm: -3.1359068728219963
  yaw_deg: -1.4775244968808274
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 6.988892269198126
  dy_mm: 3.418587533508134
  yaw_deg: 0.3840140083658013
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 4.318441683655365
  dy_mm: -1.803313824180223
  yaw_deg: 2.249188073786075
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: 1.5767026283746755
  dy_mm: -4.255505352519128
  yaw_deg: 2.1979207570621915
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -2.1879744813225597
  dy_mm: -8.966794623991548
  yaw_deg: 0.31438045814631266
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -0.8944547783249029
  dy_mm: -9.025631835576041
  yaw_deg: 2.908724713910548
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: 0.780501885936767
  dy_mm: -6.061704861770249
  yaw_deg: 0.4847128494181443
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 2.419037209561007
  dy_mm: -13.151501077590934
  yaw_deg: -1.199623091182127
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -4.194436107010004
  dy_mm: -4.445264239959116
  yaw_deg: -0.4847115407721866
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: -4.581507390775967
  dy_mm: -7.827640608866465
  yaw_deg: -2.9087145833526926
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 0.41074359385667447
  dy_mm: -8.357167244421323
  yaw_deg: -1.3390311629639364
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -9.687300672036212
  dy_mm: -9.217910560460107
  yaw_deg: 1.1996221381516023
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -4.204878112714979
  dy_mm: -5.428327758631743
  yaw_deg: -0.34477137455119833
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: -1.1953810420497006
  dy_mm: -11.669503174443836
  yaw_deg: -1.503816207245631
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 5.021979670952305
  dy_mm: -7.358611724413142
  yaw_deg: -0.845560418587819
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: -0.27195372449087707
  dy_mm: 5.4602167996012305
  yaw_deg: 0.814059125862395
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -5.892078591585795
  dy_mm: -10.143454887174176
  yaw_deg: 1.5038159869767582
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: 0.2111267893911408
  dy_mm: -6.863174714236952
  yaw_deg: 0.34477135881418886
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 8.954033115621709
  dy_mm: -3.9640817359710043
  yaw_deg: -6.299532738412912
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 3.4294502608042245
  dy_mm: 4.257559240232337
  yaw_deg: -0.8140594808366693
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -8.388150255933116
  dy_mm: -3.0013967501656102
  yaw_deg: 0.845560410814795
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
