source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 0->270
  - 90->135
  - 90->270
  - 270->90
  - 315->270
  max_error_mm: 5.43640097242251
  max_error_deg: 0.6312218481128644
  rounds: 61
robust:
  criterion: mean move error over the worlds, plus F
  worlds:
  - sample_00
  - sample_01
  - sample_02
  - sample_03
  - sample_04
  - sample_05
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d129eb336dd1b0898ca4e67b90917
  dx_mm: 20.5294250291422
  dy_mm: 0.33010459922817553
  yaw_deg: -0.6013938293104608
  fitness: 1.9055765436766685
  rank: 0
  run: ../../beyond/steady/direction_000
  from_initial:
    dx_mm: 20.237126388915645
    dy_mm: 0.15561424250735123
    yaw_deg: -0.8355407692628185
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 15.035352203392687
  dy_mm: 13.614877882105482
  yaw_deg: 2.7354980171967584
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/steady/direction_045
  from_initial:
    dx_mm: 14.3699003703047
    dy_mm: 14.068177808516799
    yaw_deg: 2.819936472769209
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 2a2050483bdc15eec657e70a6295d7
  dx_mm: -0.8626534240382135
  dy_mm: 22.133823723359434
  yaw_deg: 0.6687448563000769
  fitness: 2.3470874789172274
  rank: 0
  run: ../../beyond/steady/direction_090
  from_initial:
    dx_mm: 0.054859014879028174
    dy_mm: 19.945322298149215
    yaw_deg: 0.7619651315494341
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -13.802574301133346
  dy_mm: 13.368175080440135
  yaw_deg: -0.5614523787268482
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/steady/direction_135
  from_initial:
    dx_mm: -13.847262289879911
    dy_mm: 14.190788857923982
    yaw_deg: -0.604785146836053
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7a5587f96a2f8ce5402ae01c0885a0
  dx_mm: -19.79017976458303
  dy_mm: 0.34119376309051863
  yaw_deg: 0.15291308569338596
  fitness: 0.9318056478976409
  rank: 0
  run: ../../beyond/steady/direction_180
  from_initial:
    dx_mm: -19.961313554717567
    dy_mm: 0.051348787961467704
    yaw_deg: 0.13036183966277312
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -14.016294335890022
  dy_mm: -13.74810717351912
  yaw_deg: 0.0056328800053858305
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/steady/direction_225
  from_initial:
    dx_mm: -14.058321557349327
    dy_mm: -14.216083601741786
    yaw_deg: -0.08999920607412293
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e5cfad9d691ba808f3ea023ab7c21b
  dx_mm: -0.3311116748456294
  dy_mm: -22.27856870974751
  yaw_deg: 0.21296769343440597
  fitness: 2.109277364339073
  rank: 0
  run: ../../beyond/steady/direction_270
  from_initial:
    dx_mm: 0.01648126311948844
    dy_mm: -19.988679495772274
    yaw_deg: 0.09705730055424117
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0eb60f556a7c2572784e1d099178
  dx_mm: 16.188617033870457
  dy_mm: -15.114956940407637
  yaw_deg: -2.193059173235397
  fitness: 1.077355497868159
  rank: 0
  run: ../../beyond/steady/direction_315
  from_initial:
    dx_mm: 14.483564336096622
    dy_mm: -14.0841129848807
    yaw_deg: -2.0278325599938394
repertoire:
- kind: translation
  direction_deg: 72.92
  chromosome:
  - b909177d129eb336dd1b0898ca4e67
  dx_mm: 6.029993088596385
  dy_mm: 19.62665138084135
  yaw_deg: -0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.92
  chromosome:
  - ca4e67b909177d129eb336dd1b0898
  dx_mm: -16.802684348462677
  dy_mm: 11.799833039476837
  yaw_deg: -0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.92
  chromosome:
  - 1b0898ca4e67b909177d129eb336dd
  dx_mm: -16.414623118182202
  dy_mm: -12.333953500870683
  yaw_deg: -0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.92
  chromosome:
  - b336dd1b0898ca4e67b909177d129e
  dx_mm: 6.657889348906293
  dy_mm: -19.422635518675676
  yaw_deg: -0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.08
  chromosome:
  - 82ed6146f6e835b198e4f7674cc922
  dx_mm: 20.5294250291422
  dy_mm: -0.33010459922817553
  yaw_deg: 0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.08
  chromosome:
  - 4cc92282ed6146f6e835b198e4f767
  dx_mm: 6.657889348906297
  dy_mm: 19.422635518675673
  yaw_deg: 0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.08
  chromosome:
  - e4f7674cc92282ed6146f6e835b198
  dx_mm: -16.4146231181822
  dy_mm: 12.333953500870688
  yaw_deg: 0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.08
  chromosome:
  - 35b198e4f7674cc92282ed6146f6e8
  dx_mm: -16.80268434846268
  dy_mm: -11.799833039476832
  yaw_deg: 0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.08
  chromosome:
  - 46f6e835b198e4f7674cc92282ed61
  dx_mm: 6.029993088596379
  dy_mm: -19.626651380841352
  yaw_deg: 0.6013938293104608
  fitness: 1.9055765436766685
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.16
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -8.302338981078027
  dy_mm: 18.506698329739496
  yaw_deg: 2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.16
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -20.166479879822077
  dy_mm: -2.177109294785561
  yaw_deg: 2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.16
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -4.161231018092915
  dy_mm: -19.85222587114029
  yaw_deg: 2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.16
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 17.59469767560033
  dy_mm: -10.092241045919128
  yaw_deg: 2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.84
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 15.035352203392687
  dy_mm: -13.614877882105482
  yaw_deg: -2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.84
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: 17.59469767560033
  dy_mm: 10.092241045919124
  yaw_deg: -2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.84
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -4.161231018092909
  dy_mm: 19.85222587114029
  yaw_deg: -2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.84
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -20.166479879822077
  dy_mm: 2.177109294785568
  yaw_deg: -2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.84
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -8.30233898107803
  dy_mm: -18.506698329739496
  yaw_deg: -2.7354980171967584
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.23
  chromosome:
  - 6295d72a2050483bdc15eec657e70a
  dx_mm: -21.317091850912792
  dy_mm: 6.019295520781571
  yaw_deg: 0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 236.23
  chromosome:
  - 57e70a6295d72a2050483bdc15eec6
  dx_mm: -12.312033881129302
  dy_mm: -18.413694503186424
  yaw_deg: 0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 308.23
  chromosome:
  - 15eec657e70a6295d72a2050483bdc
  dx_mm: 13.707836441734601
  dy_mm: -17.399584582207893
  yaw_deg: 0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.23
  chromosome:
  - 483bdc15eec657e70a6295d72a2050
  dx_mm: 20.783942714345706
  dy_mm: 7.660159841253305
  yaw_deg: 0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.77
  chromosome:
  - d5dfaf9d6a28a818f5ea1139b7c423
  dx_mm: -0.8626534240382135
  dy_mm: -22.133823723359434
  yaw_deg: -0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.77
  chromosome:
  - b7c423d5dfaf9d6a28a818f5ea1139
  dx_mm: 20.783942714345702
  dy_mm: -7.66015984125331
  yaw_deg: -0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.77
  chromosome:
  - ea1139b7c423d5dfaf9d6a28a818f5
  dx_mm: 13.707836441734607
  dy_mm: 17.39958458220789
  yaw_deg: -0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.77
  chromosome:
  - a818f5ea1139b7c423d5dfaf9d6a28
  dx_mm: -12.312033881129297
  dy_mm: 18.413694503186427
  yaw_deg: -0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.77
  chromosome:
  - 9d6a28a818f5ea1139b7c423d5dfaf
  dx_mm: -21.317091850912796
  dy_mm: -6.019295520781567
  yaw_deg: -0.6687448563000769
  fitness: 2.3470874789172274
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.92
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -16.979120046400197
  dy_mm: -8.99603494710521
  yaw_deg: -0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.92
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: 3.3089010133933288
  dy_mm: -18.92803044173302
  yaw_deg: -0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.92
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 19.024133338086248
  dy_mm: -2.7021312059784837
  yaw_deg: -0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.92
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 8.448659996053966
  dy_mm: 17.258021514376573
  yaw_deg: -0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.08
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -13.802574301133346
  dy_mm: -13.368175080440135
  yaw_deg: 0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.08
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 8.448659996053962
  dy_mm: -17.258021514376573
  yaw_deg: 0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.08
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 19.024133338086248
  dy_mm: 2.7021312059784766
  yaw_deg: 0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.08
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: 3.308901013393336
  dy_mm: 18.92803044173302
  yaw_deg: 0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.08
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -16.979120046400194
  dy_mm: 8.996034947105215
  yaw_deg: 0.5614523787268482
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.01
  chromosome:
  - 0885a07a5587f96a2f8ce5402ae01c
  dx_mm: -6.439996420697855
  dy_mm: -18.716144752589468
  yaw_deg: 0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.01
  chromosome:
  - 2ae01c0885a07a5587f96a2f8ce540
  dx_mm: 15.810043089164088
  dy_mm: -11.908407358553804
  yaw_deg: 0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.01
  chromosome:
  - 8ce5402ae01c0885a07a5587f96a2f
  dx_mm: 16.211140413401647
  dy_mm: 11.356344253123861
  yaw_deg: 0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.01
  chromosome:
  - f96a2f8ce5402ae01c0885a07a5587
  dx_mm: -5.791007317284846
  dy_mm: 18.92701409492889
  yaw_deg: 0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.99
  chromosome:
  - 85aa78f77a5fd51fe3731abf0695d0
  dx_mm: -19.79017976458303
  dy_mm: -0.34119376309051863
  yaw_deg: -0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.99
  chromosome:
  - 0695d085aa78f77a5fd51fe3731abf
  dx_mm: -5.79100731728485
  dy_mm: -18.92701409492889
  yaw_deg: -0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.99
  chromosome:
  - 731abf0695d085aa78f77a5fd51fe3
  dx_mm: 16.211140413401644
  dy_mm: -11.356344253123867
  yaw_deg: -0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.99
  chromosome:
  - d51fe3731abf0695d085aa78f77a5f
  dx_mm: 15.810043089164092
  dy_mm: 11.908407358553799
  yaw_deg: -0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.99
  chromosome:
  - f77a5fd51fe3731abf0695d085aa78
  dx_mm: -6.439996420697851
  dy_mm: 18.716144752589468
  yaw_deg: -0.15291308569338596
  fitness: 0.9318056478976409
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.45
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 8.74395376614817
  dy_mm: -17.578686819564588
  yaw_deg: 0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.45
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 19.420354959427243
  dy_mm: 2.883881241438411
  yaw_deg: 0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.45
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: 3.2584856723654543
  dy_mm: 19.36102344629177
  yaw_deg: 0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.45
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -17.40650006205084
  dy_mm: 9.081889305353528
  yaw_deg: 0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.55
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -14.016294335890022
  dy_mm: 13.74810717351912
  yaw_deg: -0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.55
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -17.40650006205084
  dy_mm: -9.081889305353524
  yaw_deg: -0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.55
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 3.258485672365447
  dy_mm: -19.361023446291775
  yaw_deg: -0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.55
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 19.420354959427243
  dy_mm: -2.8838812414384165
  yaw_deg: -0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.55
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 8.743953766148174
  dy_mm: 17.578686819564588
  yaw_deg: -0.0056328800053858305
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 341.15
  chromosome:
  - b7c21be5cfad9d691ba808f3ea023a
  dx_mm: 21.085858810571427
  dy_mm: -7.199362257645264
  yaw_deg: 0.21296769343440597
  fitness: 2.109277364339073
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 53.15
  chromosome:
  - ea023ab7c21be5cfad9d691ba808f3
  dx_mm: 13.362889101760207
  dy_mm: 17.829118137199558
  yaw_deg: 0.21296769343440597
  fitness: 2.109277364339073
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 125.15
  chromosome:
  - a808f3ea023ab7c21be5cfad9d691b
  dx_mm: -12.82713915778807
  dy_mm: 18.218363255871807
  yaw_deg: 0.21296769343440597
  fitness: 2.109277364339073
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 197.15
  chromosome:
  - 9d691ba808f3ea023ab7c21be5cfad
  dx_mm: -21.290497079697936
  dy_mm: -6.569550425678584
  yaw_deg: 0.21296769343440597
  fitness: 2.109277364339073
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 90.85
  chromosome:
  - 1a3052483de415fdc557f70c6296e4
  dx_mm: -0.3311116748456294
  dy_mm: 22.27856870974751
  yaw_deg: -0.21296769343440597
  fitness: 2.109277364339073
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 162.85
  chromosome:
  - 6296e41a3052483de415fdc557f70c
  dx_mm: -21.290497079697932
  dy_mm: 6.569550425678589
  yaw_deg: -0.21296769343440597
  fitness: 2.109277364339073
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 234.85
  chromosome:
  - 57f70c6296e41a3052483de415fdc5
  dx_mm: -12.827139157788075
  dy_mm: -18.2183632558718
  yaw_deg: -0.21296769343440597
  fitness: 2.109277364339073
  run: 270 mirrored, turned 2 legs
- kind: translation
  direction_deg: 306.85
  chromosome:
  - 15fdc557f70c6296e41a3052483de4
  dx_mm: 13.362889101760201
  dy_mm: -17.829118137199565
  yaw_deg: -0.21296769343440597
  fitness: 2.109277364339073
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 18.85
  chromosome:
  - 483de415fdc557f70c6296e41a3052
  dx_mm: 21.08585881057143
  dy_mm: 7.19936225764526
  yaw_deg: -0.21296769343440597
  fitness: 2.109277364339073
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.96
  chromosome:
  - 099178fc0eb60f556a7c2572784e1d
  dx_mm: 19.377736070589066
  dy_mm: 10.725511156037697
  yaw_deg: -2.193059173235397
  fitness: 1.077355497868159
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.96
  chromosome:
  - 784e1d099178fc0eb60f556a7c2572
  dx_mm: -4.212517517221579
  dy_mm: 21.743687381555112
  yaw_deg: -2.193059173235397
  fitness: 1.077355497868159
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.96
  chromosome:
  - 7c2572784e1d099178fc0eb60f556a
  dx_mm: -21.981215074436328
  dy_mm: 2.7128266865155677
  yaw_deg: -2.193059173235397
  fitness: 1.077355497868159
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.96
  chromosome:
  - 0f556a7c2572784e1d099178fc0eb6
  dx_mm: -9.37262051280162
  dy_mm: -20.067068283700735
  yaw_deg: -2.193059173235397
  fitness: 1.077355497868159
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.04
  chromosome:
  - 03f149f66e8787b1e283da8df0aa95
  dx_mm: 16.188617033870457
  dy_mm: 15.114956940407637
  yaw_deg: 2.193059173235397
  fitness: 1.077355497868159
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.04
  chromosome:
  - f0aa9503f149f66e8787b1e283da8d
  dx_mm: -9.372620512801614
  dy_mm: 20.06706828370074
  yaw_deg: 2.193059173235397
  fitness: 1.077355497868159
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.04
  chromosome:
  - 83da8df0aa9503f149f66e8787b1e2
  dx_mm: -21.981215074436328
  dy_mm: -2.7128266865155606
  yaw_deg: 2.193059173235397
  fitness: 1.077355497868159
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.04
  chromosome:
  - 87b1e283da8df0aa9503f149f66e87
  dx_mm: -4.2125175172215865
  dy_mm: -21.743687381555112
  yaw_deg: 2.193059173235397
  fitness: 1.077355497868159
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.04
  chromosome:
  - f66e8787b1e283da8df0aa9503f149
  dx_mm: 19.377736070589066
  dy_mm: -10.725511156037705
  yaw_deg: 2.193059173235397
  fitness: 1.077355497868159
  run: 315 mirrored, turned 4 legs
