source: 'the map of moves (bsdrake map): per Table 2 direction the best cell within
  3 mm of its 20 mm move, the largest turn each way; every cell in the repertoire'
scenario:
  robot:
    leg_bumpers: true
map:
  cell_mm: 2.0
  max_move_mm: 40.0
  min_move_mm: 5.0
  yaw_cell_deg: 2.0
  simulations: 400
  seeds: 240
  step_cells: 251
  good_step_cells: 10
  turn_cells: 5
  qd_score: 4099.286
  commit: f4e765d
  command: bsdrake map --out studies/results/robustness/trial/maps/leg0_base_locked
    --workers 2 --profile map-damaged --world studies/worlds/damage_classes.yaml leg0_base_locked
    --from studies/results/map
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - e5f9fc5b885667ed058bb86236079b
  dx_mm: 18.16613246872798
  dy_mm: 0.2046276950058109
  yaw_deg: 4.237963571993898
  fitness: 10.696600203224637
  from_initial:
    dx_mm: 17.7582802021515
    dy_mm: 0.6028026422989787
    yaw_deg: 4.092850208401737
  swing_mm: 10.48468812165507
- kind: translation
  direction_deg: 45.0
  chromosome:
  - a0aa736ab35afe1fe71e9a21c9625b
  dx_mm: 11.283337385177521
  dy_mm: 15.00176453436774
  yaw_deg: -0.8165612939459203
  fitness: 8.75697851630488
  from_initial:
    dx_mm: 11.029205084812828
    dy_mm: 14.756084432343972
    yaw_deg: -0.7504774767710088
  swing_mm: 11.632636083058248
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 784e1d09907aec1ed60f545b7c2566
  dx_mm: -0.23467637345771486
  dy_mm: 20.268439571185628
  yaw_deg: -3.491253282329872
  fitness: 2.8074922638155444
  from_initial:
    dx_mm: -0.1868172150210195
    dy_mm: 20.932619233795812
    yaw_deg: -3.811596382635306
  swing_mm: 5.918788171282413
- kind: translation
  direction_deg: 135.0
  chromosome:
  - f370c6795854e24d04ef708d947060
  dx_mm: -15.26427844774572
  dy_mm: 15.06837254581549
  yaw_deg: -4.121155453175601
  fitness: 21.18562853026184
  from_initial:
    dx_mm: -15.89055331771292
    dy_mm: 14.989225748383435
    yaw_deg: -4.1371274728177045
  swing_mm: 20.683858429009774
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -17.028967107940666
  dy_mm: -0.27801558626982054
  yaw_deg: 1.123072004766041
  fitness: 1.8595529058801221
  from_initial:
    dx_mm: -17.49272957255833
    dy_mm: -0.2720929220339572
    yaw_deg: 0.7803531325089814
  swing_mm: 11.62256739723874
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 73dbace0a372017a4c1b9a1fff1fe7
  dx_mm: -15.208552784493467
  dy_mm: -16.116871010641795
  yaw_deg: -0.31522998837127625
  fitness: 20.069388573413224
  from_initial:
    dx_mm: -15.184871883994317
    dy_mm: -16.523722873630437
    yaw_deg: -0.490042178714409
  swing_mm: 35.308032111532164
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 87b1e283cd29f0aa8603e129f66f96
  dx_mm: -1.4240865513561642
  dy_mm: -21.428776330180014
  yaw_deg: 3.573408467237496
  fitness: 3.1469914146972293
  from_initial:
    dx_mm: -1.8106337497581222
    dy_mm: -21.425277584669423
    yaw_deg: 3.439924989933944
  swing_mm: 3.9777719822624515
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 5b588efe3d17956d7d086b26d84159
  dx_mm: 15.495222767714907
  dy_mm: -11.982471072974342
  yaw_deg: 0.31635619778293056
  fitness: 18.757596268659654
  from_initial:
    dx_mm: 15.41459460645654
    dy_mm: -12.176615333475398
    yaw_deg: 0.09362615708165245
  swing_mm: 18.761304693696776
- kind: rotation
  rotation: ccw
  chromosome:
  - d909fe7ec9f81fd5346b6e3e769735
  - 108f721db2fb86a7ab0c8f387b8f9f
  dx_mm: 3.8665811219856696
  dy_mm: 2.750829672569019
  yaw_deg: 6.03748483658398
  fitness: 28.079150040444674
  from_initial:
    dx_mm: 4.192130422693076
    dy_mm: 3.541087184421995
    yaw_deg: 5.810363641979249
  swing_mm: 21.650674880004196
- kind: rotation
  rotation: cw
  chromosome:
  - a477a91a0623e9f86d744049f66e83
  dx_mm: -1.8523790446854298
  dy_mm: 1.2098497170787061
  yaw_deg: -3.38141900308613
  fitness: 25.761667083841065
  from_initial:
    dx_mm: -0.6352453219609534
    dy_mm: -0.6470027379880388
    yaw_deg: -6.475120449724346
  swing_mm: 22.91738636255981
repertoire:
- kind: translation
  direction_deg: 169.803
  chromosome:
  - a4b8c3f6c931d529d861ed9c2e48b2
  - 6437e38698d9a1510b173684436d26
  dx_mm: -39.4807190160075
  dy_mm: 7.101413465003791
  yaw_deg: -1.785064251663444
  fitness: 28.699623839757553
  from_initial:
    dx_mm: -39.05737932462261
    dy_mm: 7.16442472144417
    yaw_deg: -2.1208540352346072
  swing_mm: 31.969394594520992
- kind: translation
  direction_deg: 186.911
  chromosome:
  - 7d6ba7be2b8c080199fcad3f3e3bd0
  dx_mm: -37.40142576255677
  dy_mm: -4.533159761722187
  yaw_deg: 5.159687000289585
  fitness: 3.1994480841798407
  from_initial:
    dx_mm: -38.37639390593468
    dy_mm: -4.594591247825317
    yaw_deg: 4.832034941003526
  swing_mm: 9.602164014555138
- kind: translation
  direction_deg: 154.217
  chromosome:
  - fc7a9410091d1f4c2bdce38e646a90
  dx_mm: -36.372782260686144
  dy_mm: 17.570023523002362
  yaw_deg: -1.31594625044764
  fitness: 9.516288137785587
  from_initial:
    dx_mm: -37.23980954318171
    dy_mm: 17.839480573431214
    yaw_deg: -1.3286204438655596
  swing_mm: 22.673618381573593
- kind: translation
  direction_deg: 135.744
  chromosome:
  - a7389410099d1f4c2bdce38e642a91
  dx_mm: -36.09816611788578
  dy_mm: 35.17242017170162
  yaw_deg: -2.6466958604136726
  fitness: 10.162665779636756
  from_initial:
    dx_mm: -34.67130321839327
    dy_mm: 36.030109982485094
    yaw_deg: -2.295635032274498
  swing_mm: 9.991725212792222
- kind: translation
  direction_deg: 185.81
  chromosome:
  - 7d2ba7be2b8c08019bfcad3f3e3bd0
  dx_mm: -34.55566703474022
  dy_mm: -3.5160321400630625
  yaw_deg: 2.4656292783242684
  fitness: 6.306772398637359
  from_initial:
    dx_mm: -34.809820238597
    dy_mm: -3.1724340667911237
    yaw_deg: 2.4130303244969924
  swing_mm: 10.36442853937281
- kind: translation
  direction_deg: 165.886
  chromosome:
  - 742444876a3f0da44bfe1fd71f447d
  dx_mm: -35.141578310046526
  dy_mm: 8.835860981365139
  yaw_deg: -6.154760705786298
  fitness: 12.744016952799575
  from_initial:
    dx_mm: -34.761215467546585
    dy_mm: 9.32420668363134
    yaw_deg: -6.48671379965279
  swing_mm: 26.28272195253151
- kind: translation
  direction_deg: 190.484
  chromosome:
  - 67cc45a9b4a3160792e6e8fc59c856
  dx_mm: -32.838265993125106
  dy_mm: -6.076673985282461
  yaw_deg: 2.4414545407585178
  fitness: 6.970640617308823
  from_initial:
    dx_mm: -32.9638841526505
    dy_mm: -6.037549134385729
    yaw_deg: 2.0916880852992894
  swing_mm: 8.407899738932132
- kind: translation
  direction_deg: 186.591
  chromosome:
  - 7d1ba7be2b8c08019bfcad3f3e3bd0
  dx_mm: -32.03899293054206
  dy_mm: -3.702191728295105
  yaw_deg: 2.057789175296427
  fitness: 6.489728919974919
  from_initial:
    dx_mm: -33.09992862121408
    dy_mm: -3.37170009806349
    yaw_deg: 1.9882662409284115
  swing_mm: 11.225393478024516
- kind: translation
  direction_deg: 167.191
  chromosome:
  - 7931017a394f09140bfc1ee70f452b
  dx_mm: -32.255549604260025
  dy_mm: 7.333325118372636
  yaw_deg: -5.071147967433358
  fitness: 9.729936138656663
  from_initial:
    dx_mm: -32.74538499411666
    dy_mm: 6.907188991728125
    yaw_deg: -4.922760323663725
  swing_mm: 10.451444854944736
- kind: translation
  direction_deg: 166.487
  chromosome:
  - 7931017a3a4f09140bfc1ee70f442b
  dx_mm: -33.57646446463881
  dy_mm: 8.069328470665306
  yaw_deg: -5.535067982484986
  fitness: 6.983844611084517
  from_initial:
    dx_mm: -33.41522865257646
    dy_mm: 9.22961213232676
    yaw_deg: -5.590989783608003
  swing_mm: 10.596608161144767
- kind: translation
  direction_deg: 140.393
  chromosome:
  - a5c7b374c20ab74b0d785a43427f2d
  - 4aa9f590bb306b99a6b4dac1ed8907
  dx_mm: -33.71014873730546
  dy_mm: 27.89459211365019
  yaw_deg: 6.238700638551288
  fitness: 17.246295750846155
  from_initial:
    dx_mm: -33.622133688898025
    dy_mm: 27.523819011868493
    yaw_deg: 6.179938772397533
  swing_mm: 15.794712405995796
- kind: translation
  direction_deg: 134.535
  chromosome:
  - a53a9410099d1f4c2bdce38e642a90
  dx_mm: -33.05206216865746
  dy_mm: 33.592484849708214
  yaw_deg: -3.6257328823612616
  fitness: 17.09513907015301
  from_initial:
    dx_mm: -32.22375444634714
    dy_mm: 33.34544106013933
    yaw_deg: -3.668344483071783
  swing_mm: 16.589952731091426
- kind: translation
  direction_deg: 214.413
  chromosome:
  - 302b9b7f09af7fb3f4d822c0d41f06
  - 9085a7134b80b7048370e01ea944c3
  - 65eb0ba1f88c29fa3bab20fc693126
  dx_mm: -30.06894941566358
  dy_mm: -20.59877990496495
  yaw_deg: -1.2272968152510453
  fitness: 24.59802601834109
  from_initial:
    dx_mm: -30.550186690606353
    dy_mm: -20.799121294881854
    yaw_deg: -1.3064793953068379
  swing_mm: 29.072372381507922
- kind: translation
  direction_deg: 204.969
  chromosome:
  - 7d6fa5bd2b9c080199f9ad3f2c3bd0
  dx_mm: -28.128146686843692
  dy_mm: -13.097992333150252
  yaw_deg: 4.2150358728234885
  fitness: 9.449350052680513
  from_initial:
    dx_mm: -28.00025845572271
    dy_mm: -12.765509293895057
    yaw_deg: 4.168940089205774
  swing_mm: 14.739543853487296
- kind: translation
  direction_deg: 168.178
  chromosome:
  - 7b2444778a2c0ca16afe1fd70f448e
  dx_mm: -28.523293442076994
  dy_mm: 5.970495550667068
  yaw_deg: -5.869535901576987
  fitness: 5.824756526898745
  from_initial:
    dx_mm: -27.91363467421862
    dy_mm: 6.451138159005721
    yaw_deg: -6.113919958008156
  swing_mm: 5.269520110626906
- kind: translation
  direction_deg: 139.274
  chromosome:
  - a6389410099d1f4c2bdce38e646a90
  dx_mm: -29.207615708401356
  dy_mm: 25.145387265457842
  yaw_deg: -1.001860315344572
  fitness: 15.634530049992806
  from_initial:
    dx_mm: -29.391495731193427
    dy_mm: 25.400860435826388
    yaw_deg: -1.3684195931647054
  swing_mm: 14.912740986787803
- kind: translation
  direction_deg: 204.481
  chromosome:
  - 73dbecf0ab7201e018d365b27885c1
  dx_mm: -26.067483919657498
  dy_mm: -11.869000823131891
  yaw_deg: 6.43767307465311
  fitness: 3.4842615337687066
  from_initial:
    dx_mm: -26.17617732832498
    dy_mm: -11.620482181851768
    yaw_deg: 6.372682539594559
  swing_mm: 4.166326698949915
- kind: translation
  direction_deg: 199.009
  chromosome:
  - 83ddbbf0bb7201e028f36ac37885c1
  dx_mm: -26.47474368721255
  dy_mm: -9.120625613540314
  yaw_deg: 7.46042495122565
  fitness: 7.230280961234701
  from_initial:
    dx_mm: -25.796972084409823
    dy_mm: -9.728848102219798
    yaw_deg: 7.564842687064843
  swing_mm: 7.606519868837655
- kind: translation
  direction_deg: 194.127
  chromosome:
  - 7d6fadbd2b1c080199f9ad3f2c3bd0
  dx_mm: -27.320297539699983
  dy_mm: -6.87599099138608
  yaw_deg: 2.7929939681972806
  fitness: 13.072485897949381
  from_initial:
    dx_mm: -25.466775033937726
    dy_mm: -9.656714447406863
    yaw_deg: 2.096410565944972
  swing_mm: 19.604914753105348
- kind: translation
  direction_deg: 190.181
  chromosome:
  - 84db9cf0bb8101e118e563f18c85f1
  dx_mm: -27.28160448615699
  dy_mm: -4.899438790808809
  yaw_deg: 4.872311463362353
  fitness: 2.7192560432551045
  from_initial:
    dx_mm: -27.70190201585032
    dy_mm: -5.163369606734764
    yaw_deg: 4.889607291240725
  swing_mm: 3.626631007655455
- kind: translation
  direction_deg: 184.984
  chromosome:
  - 83cc9bf0a98202f14af66d9777b1c3
  dx_mm: -27.041960016112338
  dy_mm: -2.358018766197589
  yaw_deg: 3.9592798737549577
  fitness: 4.282360691004139
  from_initial:
    dx_mm: -26.943034685226937
    dy_mm: -2.329634663922488
    yaw_deg: 3.5651761395185484
  swing_mm: 4.567692049744444
- kind: translation
  direction_deg: 159.738
  chromosome:
  - 5aabbe90aa736bb9aeb4bae6fc8947
  dx_mm: -27.656225799330073
  dy_mm: 10.209270349307728
  yaw_deg: 0.6442499236739949
  fitness: 15.856475239604002
  from_initial:
    dx_mm: -28.046345623179853
    dy_mm: 11.017119097029829
    yaw_deg: 0.5244031600730226
  swing_mm: 15.27125699303436
- kind: translation
  direction_deg: 186.305
  chromosome:
  - a29278d204c6114ac877fc6241d2b1
  dx_mm: -24.28110834057324
  dy_mm: -2.682876387793113
  yaw_deg: 0.765231359188318
  fitness: 10.641686785053713
  from_initial:
    dx_mm: -24.864476209176203
    dy_mm: -2.4948915350260914
    yaw_deg: 0.46222988110648006
  swing_mm: 14.296793101945891
- kind: translation
  direction_deg: 179.41
  chromosome:
  - 7a928012a3ba94a77027be98ea85dc
  dx_mm: -25.23001597187307
  dy_mm: 0.2598612344102741
  yaw_deg: -1.1784556361465577
  fitness: 20.658003531196673
  from_initial:
    dx_mm: -25.2210142316374
    dy_mm: 2.043567185643549
    yaw_deg: -1.1148759450932704
  swing_mm: 19.96806468627432
- kind: translation
  direction_deg: 160.724
  chromosome:
  - a28157d386460361a19bfc5641e4e3
  dx_mm: -25.497859290837756
  dy_mm: 8.917112354830998
  yaw_deg: 3.5210090780444085
  fitness: 11.700157174583858
  from_initial:
    dx_mm: -40.88689608106283
    dy_mm: 0.8142956902188464
    yaw_deg: -3.0510399225159346
  swing_mm: 12.18330308012654
- kind: translation
  direction_deg: 155.685
  chromosome:
  - 7b246377694c0a9c0eee3ee70f447e
  dx_mm: -24.40720236831639
  dy_mm: 11.028208671914037
  yaw_deg: -5.650656992580627
  fitness: 4.520201522680064
  from_initial:
    dx_mm: -23.91407002477324
    dy_mm: 11.505164631482803
    yaw_deg: -5.906142966346701
  swing_mm: 4.050104808631638
- kind: translation
  direction_deg: 139.413
  chromosome:
  - a29178d200c6814ac87ffc6641d2b3
  dx_mm: -24.45590696915569
  dy_mm: 20.951835755772187
  yaw_deg: -5.7106573221121515
  fitness: 18.103929040553275
  from_initial:
    dx_mm: -23.99501381286653
    dy_mm: 19.89590268538221
    yaw_deg: -5.408144760595649
  swing_mm: 16.43245324207415
- kind: translation
  direction_deg: 136.511
  chromosome:
  - a51a9410099d1f4c2bef5cae354421
  dx_mm: -25.084340083973842
  dy_mm: 23.79483661509027
  yaw_deg: -1.576402057300049
  fitness: 23.008370502494852
  from_initial:
    dx_mm: -24.466470308100575
    dy_mm: 23.091670131616
    yaw_deg: -1.5660400514248372
  swing_mm: 23.742159248591356
- kind: translation
  direction_deg: 130.376
  chromosome:
  - 9e7b87a48d3345ad5066f19981d116
  - 980db45106a03b8faad1fde13a389c
  dx_mm: -25.1896059253538
  dy_mm: 29.622787135655532
  yaw_deg: -3.267103378047949
  fitness: 13.90358292227848
  from_initial:
    dx_mm: -24.52964163590716
    dy_mm: 28.970459860696163
    yaw_deg: -3.4247065631253406
  swing_mm: 30.888181181312458
- kind: translation
  direction_deg: 123.326
  chromosome:
  - 497efac84f4b2a42ea3f82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -24.688376079653253
  dy_mm: 37.54710892194683
  yaw_deg: -8.354904479271305
  fitness: 18.273062626338128
  from_initial:
    dx_mm: -25.407748635329384
    dy_mm: 35.10033719464336
    yaw_deg: -7.320659606298693
  swing_mm: 32.86116240880082
- kind: translation
  direction_deg: 208.648
  chromosome:
  - 25609220dfa014c3b28bb21076bf98
  - 87b5e283cb9df28b8301e139f66e86
  dx_mm: -22.714450639636308
  dy_mm: -12.409265685022515
  yaw_deg: -1.3018092282082558
  fitness: 32.35919632285864
  from_initial:
    dx_mm: -23.07103219488659
    dy_mm: -12.91426386069506
    yaw_deg: -1.2302126893524716
  swing_mm: 38.75093093527824
- kind: translation
  direction_deg: 204.764
  chromosome:
  - 73dbacf0ab7201e018d365b28885c1
  dx_mm: -22.654704792527625
  dy_mm: -10.450690583486336
  yaw_deg: 5.877719714423334
  fitness: 3.2347500191424694
  from_initial:
    dx_mm: -22.666502737785304
    dy_mm: -10.25191641550951
    yaw_deg: 5.798713538942667
  swing_mm: 2.7217759981370087
- kind: translation
  direction_deg: 199.789
  chromosome:
  - 84db9cf0bb8101e118e563f18885b1
  dx_mm: -23.758090903213237
  dy_mm: -8.548398219902605
  yaw_deg: 5.632489284305233
  fitness: 4.057089801194902
  from_initial:
    dx_mm: -24.110035634074467
    dy_mm: -8.954124221320303
    yaw_deg: 5.435650459042294
  swing_mm: 3.604714499409559
- kind: translation
  direction_deg: 196.924
  chromosome:
  - a29278d204c6114ac877fc6241fab1
  dx_mm: -22.666814962483322
  dy_mm: -6.897175952809808
  yaw_deg: 0.4831348865839774
  fitness: 13.371661186989497
  from_initial:
    dx_mm: -23.07072082355789
    dy_mm: -6.855516772503782
    yaw_deg: 0.40059534959636245
  swing_mm: 26.630709023627496
- kind: translation
  direction_deg: 186.783
  chromosome:
  - 65cc45a9b4a3160792e6e0fc59c856
  dx_mm: -23.13698109475201
  dy_mm: -2.7518965591407865
  yaw_deg: 3.789148734372348
  fitness: 9.982680089534767
  from_initial:
    dx_mm: -23.2936615115399
    dy_mm: -2.8895173364570477
    yaw_deg: 3.575962854334342
  swing_mm: 10.603250368453438
- kind: translation
  direction_deg: 178.468
  chromosome:
  - 7a928112a3baa4a77027be98ea85dc
  dx_mm: -23.497844644188238
  dy_mm: 0.6286116093407212
  yaw_deg: -1.5477626545764884
  fitness: 13.59910384028385
  from_initial:
    dx_mm: -24.098316028875022
    dy_mm: 1.3879614827250024
    yaw_deg: -1.451206320133404
  swing_mm: 13.403909085095009
- kind: translation
  direction_deg: 171.11
  chromosome:
  - 080199fcad3f2c3bd17d6fa7be2b8c
  - 7615e8a995f89205b2131c2d9ff678
  dx_mm: -23.593834288217792
  dy_mm: 3.6905125334994153
  yaw_deg: -6.317634206482328
  fitness: 58.912268526657925
  from_initial:
    dx_mm: -25.920155195532534
    dy_mm: -5.687442457223328
    yaw_deg: -8.728822352212564
  swing_mm: 57.07100011247577
- kind: translation
  direction_deg: 154.944
  chromosome:
  - 7c2353777a3d2b9a4dfe0fe70f448d
  dx_mm: -22.78202795425468
  dy_mm: 10.650733049359218
  yaw_deg: -5.8976626029210735
  fitness: 3.087162978463941
  from_initial:
    dx_mm: -22.60583747287106
    dy_mm: 10.739350128631386
    yaw_deg: -6.0695307571342285
  swing_mm: 2.7639148721743534
- kind: translation
  direction_deg: 229.571
  chromosome:
  - 2ab701b33d822596a871280c0dfa9d
  - e0a601b13da226949c7c3d9733c241
  - ccedbecc46bd77fd89afc79b8cbb7f
  dx_mm: -20.956988841792572
  dy_mm: -24.59928608770363
  yaw_deg: 12.420419527346318
  fitness: 32.20357783975433
  from_initial:
    dx_mm: -21.30748490977434
    dy_mm: -23.683592225767253
    yaw_deg: 12.34997315745052
  swing_mm: 38.29234534563717
- kind: translation
  direction_deg: 217.067
  chromosome:
  - 5164905038e48802b633ab42fe5241
  dx_mm: -20.36042879945454
  dy_mm: -15.380319751898053
  yaw_deg: -6.141636940670873
  fitness: 17.60908097853349
  from_initial:
    dx_mm: -19.461895639328908
    dy_mm: -14.648108088214858
    yaw_deg: -5.971339678033746
  swing_mm: 16.469558455330887
- kind: translation
  direction_deg: 198.563
  chromosome:
  - e3c3d3646ce18aae69c6901b2f81fc
  - 53f50be56ce18aba5bc6a2102f810b
  dx_mm: -20.116666336863155
  dy_mm: -6.755481502131886
  yaw_deg: 6.704783247285162
  fitness: 35.07039970267628
  from_initial:
    dx_mm: -21.29619136212557
    dy_mm: -6.686288479732777
    yaw_deg: 6.312602659203907
  swing_mm: 33.39568484573737
- kind: translation
  direction_deg: 194.389
  chromosome:
  - 5d6f96cc2d5b560398ecad3e2c79ca
  dx_mm: -21.670540384816334
  dy_mm: -5.559772031345364
  yaw_deg: 0.189347600184313
  fitness: 7.398354830267885
  from_initial:
    dx_mm: -21.92120544281989
    dy_mm: -5.504420581438083
    yaw_deg: 0.06490278119676872
  swing_mm: 13.062447104052541
- kind: translation
  direction_deg: 180.527
  chromosome:
  - 83db8cf0aa9503e149f66e8787b1e6
  dx_mm: -21.40467575848308
  dy_mm: -0.19685085811824865
  yaw_deg: 3.36523095709664
  fitness: 6.2444104070148505
  from_initial:
    dx_mm: -21.573654742285278
    dy_mm: -0.20683060705664646
    yaw_deg: 3.0357633573989213
  swing_mm: 5.8012565788168855
- kind: translation
  direction_deg: 167.583
  chromosome:
  - 7931017a394f09940bfc1ee70f452b
  dx_mm: -21.966315823757697
  dy_mm: 4.836500944166673
  yaw_deg: -5.477174126921826
  fitness: 8.626956056955873
  from_initial:
    dx_mm: -21.417122906383224
    dy_mm: 5.038974769519542
    yaw_deg: -5.616860392966129
  swing_mm: 12.828956692610758
- kind: translation
  direction_deg: 155.353
  chromosome:
  - 7b2463777d4c0a9c0eee1ee70f447e
  dx_mm: -20.006821706066177
  dy_mm: 9.179741500442589
  yaw_deg: -5.474792261714604
  fitness: 4.208199623854437
  from_initial:
    dx_mm: -20.087126911002237
    dy_mm: 10.118009838129913
    yaw_deg: -5.723394483973604
  swing_mm: 6.13238064947473
- kind: translation
  direction_deg: 120.704
  chromosome:
  - 497efac84f4b2a42ea3e82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -21.898973862983656
  dy_mm: 36.87578619243971
  yaw_deg: -7.968380343065693
  fitness: 16.191573979530588
  from_initial:
    dx_mm: -22.137917661003314
    dy_mm: 37.99496007339721
    yaw_deg: -8.406132502468038
  swing_mm: 33.32198066675878
- kind: translation
  direction_deg: 243.576
  chromosome:
  - fe54b04c3dbe4b2e5cd75c2d3a87be
  - 3314b04c3dbe4b2e5cd75c2d3a87be
  - 33124173648050386488027633a942
  dx_mm: -19.4475828680465
  dy_mm: -39.13641664099833
  yaw_deg: -11.687768374286964
  fitness: 17.61998577581502
  from_initial:
    dx_mm: -19.941644386049692
    dy_mm: -39.129081959847674
    yaw_deg: -11.631870505242054
  swing_mm: 15.320941924652535
- kind: translation
  direction_deg: 201.235
  chromosome:
  - 6fcc45a9b4a1160792e6e8fc59c856
  dx_mm: -19.825032921450962
  dy_mm: -7.703598268665695
  yaw_deg: -4.148393794673516
  fitness: 16.095048378958737
  from_initial:
    dx_mm: -21.095846823053957
    dy_mm: -7.698942834502154
    yaw_deg: -4.166447373499997
  swing_mm: 29.30553330611178
- kind: translation
  direction_deg: 166.532
  chromosome:
  - a29067d386330362b099fc5641d4a3
  dx_mm: -18.48202019367723
  dy_mm: 4.426235551026681
  yaw_deg: 1.3873500313970806
  fitness: 10.137035896183253
  from_initial:
    dx_mm: -17.232986782856095
    dy_mm: 3.940567426059314
    yaw_deg: 1.7553759114722278
  swing_mm: 14.337329920953586
- kind: translation
  direction_deg: 116.358
  chromosome:
  - 01ab4fc5784128a3d2b4d1a3b3c241
  - cceb4fc5784128a3d2b4d1a3b3c241
  - ccedbecc56bd77fd89afc79b8c9b7f
  dx_mm: -19.315441825377597
  dy_mm: 38.982208851564195
  yaw_deg: 11.872960765466665
  fitness: 17.718905631827646
  from_initial:
    dx_mm: -19.94164437039451
    dy_mm: 39.12908190957611
    yaw_deg: 11.63187050050278
  swing_mm: 15.305003440706104
- kind: translation
  direction_deg: 210.497
  chromosome:
  - 6d6e99bd2c6a7603a9fcad3c1c8ac9
  dx_mm: -16.342560529146354
  dy_mm: -9.625494771324576
  yaw_deg: 0.6699932151022588
  fitness: 12.6848219203076
  from_initial:
    dx_mm: -15.354876689294429
    dy_mm: -11.094649155467582
    yaw_deg: 0.6915954670382729
  swing_mm: 12.285397314723763
- kind: translation
  direction_deg: 204.546
  chromosome:
  - 946160e362a27943d4e24510ef608d
  dx_mm: -16.30564786295252
  dy_mm: -7.446556026993058
  yaw_deg: -4.157038872950344
  fitness: 5.929933913525555
  from_initial:
    dx_mm: -15.51092848366624
    dy_mm: -7.552161257597528
    yaw_deg: -4.190810189801239
  swing_mm: 12.054788209749054
- kind: translation
  direction_deg: 180.935
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -17.028967107940666
  dy_mm: -0.27801558626982054
  yaw_deg: 1.123072004766041
  fitness: 1.8595529058801221
  from_initial:
    dx_mm: -17.49272957255833
    dy_mm: -0.2720929220339572
    yaw_deg: 0.7803531325089814
  swing_mm: 11.62256739723874
- kind: translation
  direction_deg: 166.654
  chromosome:
  - 7c3562784e1c09907aec1ed60f547b
  dx_mm: -17.70530489858541
  dy_mm: 4.200302735280765
  yaw_deg: -3.1605871348592363
  fitness: 3.6138523256327626
  from_initial:
    dx_mm: -16.97719175603509
    dy_mm: 4.141657670112476
    yaw_deg: -3.3168815276037473
  swing_mm: 4.008691327782585
- kind: translation
  direction_deg: 137.527
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161e588823cf33060f479755de0
  dx_mm: -17.95106014209934
  dy_mm: 16.43330100159701
  yaw_deg: -3.91157798563406
  fitness: 8.315858207978023
  from_initial:
    dx_mm: -18.259892543194198
    dy_mm: 16.699368830398267
    yaw_deg: -4.095524486054694
  swing_mm: 7.490701480537209
- kind: translation
  direction_deg: 114.865
  chromosome:
  - 7a2f9b12917ffc9ec50f556b5c3183
  dx_mm: -16.95343587185022
  dy_mm: 36.58108595545911
  yaw_deg: -0.4796780637456292
  fitness: 3.1563860150868233
  from_initial:
    dx_mm: -16.56351335595549
    dy_mm: 36.627080833840594
    yaw_deg: -0.8028545434519283
  swing_mm: 8.734091045536323
- kind: translation
  direction_deg: 237.465
  chromosome:
  - 564b5cb833baa637a9191713e9f86d
  dx_mm: -15.895108515499963
  dy_mm: -24.917156148712564
  yaw_deg: -2.040967880235895
  fitness: 5.227879934356405
  from_initial:
    dx_mm: -16.464025189960815
    dy_mm: -24.214538365678784
    yaw_deg: -2.065489070305594
  swing_mm: 11.740903769426536
- kind: translation
  direction_deg: 233.151
  chromosome:
  - c4ff8f5e052bb37834f4630e3f61de
  - c47f8f5e052b9c23bbe9153329f85c
  - 7643169aa99d9c23ffeb35312cf86d
  dx_mm: -15.352715955015949
  dy_mm: -20.485908070644363
  yaw_deg: 4.122100451578006
  fitness: 20.469853216769938
  from_initial:
    dx_mm: -15.136195484110974
    dy_mm: -20.718294337761826
    yaw_deg: 3.9593388560801817
  swing_mm: 17.945606018644376
- kind: translation
  direction_deg: 226.661
  chromosome:
  - 73dbace0a372017a4c1b9a1fff1fe7
  dx_mm: -15.208552784493467
  dy_mm: -16.116871010641795
  yaw_deg: -0.31522998837127625
  fitness: 20.069388573413224
  from_initial:
    dx_mm: -15.184871883994317
    dy_mm: -16.523722873630437
    yaw_deg: -0.490042178714409
  swing_mm: 35.308032111532164
- kind: translation
  direction_deg: 225.331
  chromosome:
  - 73dbace0a372017a6c1b9a0fff1fe7
  dx_mm: -15.389930881201177
  dy_mm: -15.568797337795054
  yaw_deg: -0.27754429983107615
  fitness: 22.063462523950932
  from_initial:
    dx_mm: -12.692226719000832
    dy_mm: -14.928190360993858
    yaw_deg: -1.4442903750709637
  swing_mm: 36.6689616804861
- kind: translation
  direction_deg: 200.721
  chromosome:
  - 946160e362a27953d4e24510ef608d
  dx_mm: -14.287822156576674
  dy_mm: -5.404939257462189
  yaw_deg: -3.091064171483716
  fitness: 7.12051010117355
  from_initial:
    dx_mm: -14.85032005263383
    dy_mm: -5.8985674337885765
    yaw_deg: -3.6571519755421353
  swing_mm: 14.801133673331172
- kind: translation
  direction_deg: 193.819
  chromosome:
  - 82cc8bf0a98212f14af66d9777b1c3
  dx_mm: -15.266256603150936
  dy_mm: -3.7549825943312003
  yaw_deg: 2.6505692679633466
  fitness: 6.054151296691635
  from_initial:
    dx_mm: -15.987266447918941
    dy_mm: -4.194105756053562
    yaw_deg: 2.2838185844533867
  swing_mm: 7.872718594800189
- kind: translation
  direction_deg: 135.37
  chromosome:
  - f370c6795854e24d04ef708d947060
  dx_mm: -15.26427844774572
  dy_mm: 15.06837254581549
  yaw_deg: -4.121155453175601
  fitness: 21.18562853026184
  from_initial:
    dx_mm: -15.89055331771292
    dy_mm: 14.989225748383435
    yaw_deg: -4.1371274728177045
  swing_mm: 20.683858429009774
- kind: translation
  direction_deg: 117.115
  chromosome:
  - 3a2f9b12917ffc9ee50f556b5c2183
  dx_mm: -15.650852516113249
  dy_mm: 30.56439871077827
  yaw_deg: 0.7519091568051792
  fitness: 3.437828762361005
  from_initial:
    dx_mm: -15.370289847895325
    dy_mm: 30.72047808293018
    yaw_deg: 0.45181706616764405
  swing_mm: 9.058862944476502
- kind: translation
  direction_deg: 251.552
  chromosome:
  - 86b0adb2def8f0aa9001e27dfe1ee2
  dx_mm: -13.23288859881768
  dy_mm: -39.668681186606236
  yaw_deg: 3.228248523010049
  fitness: 8.026712962078344
  from_initial:
    dx_mm: -14.286369733216446
    dy_mm: -39.83317736859409
    yaw_deg: 3.307487182033277
  swing_mm: 11.747926207226538
- kind: translation
  direction_deg: 239.512
  chromosome:
  - 33db32bea7eee838e0c3965d5eab51
  - f26b3e97b0fd5f8027001080ce9fbd
  dx_mm: -12.456093247316593
  dy_mm: -21.15606164104573
  yaw_deg: 1.3483379911944042
  fitness: 15.187073904723029
  from_initial:
    dx_mm: -11.687277445423938
    dy_mm: -21.216911496537758
    yaw_deg: 1.4151886133909746
  swing_mm: 36.01902502982891
- kind: translation
  direction_deg: 236.089
  chromosome:
  - 564b5c9833baa637a9191703e9f86d
  dx_mm: -13.043423919159405
  dy_mm: -19.40276896383024
  yaw_deg: -1.9200736819141049
  fitness: 2.6357976607436555
  from_initial:
    dx_mm: -13.116947772245988
    dy_mm: -18.05887787742888
    yaw_deg: -2.1354837314491784
  swing_mm: 15.706209655653721
- kind: translation
  direction_deg: 222.076
  chromosome:
  - ff1ef70f437e8c2562778a4c0a9c0e
  - 8af47c4bf873232f42064fe15865b2
  dx_mm: -13.110072493008467
  dy_mm: -11.83598230852252
  yaw_deg: -4.2594039885399075
  fitness: 35.16275696129683
  from_initial:
    dx_mm: -10.100858518261662
    dy_mm: -5.849557183486957
    yaw_deg: -5.404764958160252
  swing_mm: 35.93219964385836
- kind: translation
  direction_deg: 205.791
  chromosome:
  - 849b98f0bb8101e118e563f18884b1
  dx_mm: -13.675377896421173
  dy_mm: -6.608233601758875
  yaw_deg: 4.434564476257011
  fitness: 6.635399483404573
  from_initial:
    dx_mm: -14.265365494729949
    dy_mm: -7.1060229742138885
    yaw_deg: 4.310871662005937
  swing_mm: 6.188295572262779
- kind: translation
  direction_deg: 190.504
  chromosome:
  - 01e119f76e8787b1e283db9df57ce6
  - ebe121e788823cf33060f47b755de0
  dx_mm: -12.258823141009259
  dy_mm: -2.272993710090061
  yaw_deg: 4.592806917923843
  fitness: 25.825878813575233
  from_initial:
    dx_mm: -12.762141245699821
    dy_mm: -3.440763852341218
    yaw_deg: 4.572631197960324
  swing_mm: 24.515190605235848
- kind: translation
  direction_deg: 182.294
  chromosome:
  - 73dbecf2ab7201e40bfc1ec70f552b
  dx_mm: -12.331023698326222
  dy_mm: -0.4939668213399204
  yaw_deg: 1.7379050718199283
  fitness: 3.0633022397498837
  from_initial:
    dx_mm: -12.48234459987128
    dy_mm: -0.38245702897366896
    yaw_deg: 1.5714963380285754
  swing_mm: 16.111346618802678
- kind: translation
  direction_deg: 137.517
  chromosome:
  - b4718e7534eaab0483e5efcfaaa18c
  - 65cd45a994a3160792e6e0fc59c856
  dx_mm: -12.770541960518543
  dy_mm: 11.695026013969272
  yaw_deg: 9.666750625528937
  fitness: 40.52304624159184
  from_initial:
    dx_mm: -19.169595873033384
    dy_mm: 14.574066809909338
    yaw_deg: 8.561235388138684
  swing_mm: 49.9492690042699
- kind: translation
  direction_deg: 115.218
  chromosome:
  - 7a2f1b12917ffb9ee50f556b5c2183
  dx_mm: -12.964970275177532
  dy_mm: 27.52985247171198
  yaw_deg: -0.5120413928850751
  fitness: 4.687298301773525
  from_initial:
    dx_mm: -12.908620934366823
    dy_mm: 27.359515432401277
    yaw_deg: -0.8335919763696253
  swing_mm: 9.43362652108789
- kind: translation
  direction_deg: 110.998
  chromosome:
  - 7a2f9b12927ffc1ec50f556b5c2183
  dx_mm: -12.534969041366217
  dy_mm: 32.65836134388068
  yaw_deg: -1.6626664629975687
  fitness: 5.134553934587304
  from_initial:
    dx_mm: -12.370374706465396
    dy_mm: 32.537547844681036
    yaw_deg: -1.9576987567691329
  swing_mm: 11.710631672422885
- kind: translation
  direction_deg: 109.505
  chromosome:
  - 7a2f9b12927ffc1ee50f556b5c2183
  dx_mm: -12.539441337843211
  dy_mm: 35.40024747273674
  yaw_deg: -2.0182782582655214
  fitness: 4.723912402793029
  from_initial:
    dx_mm: -12.458135283157551
    dy_mm: 35.216549969571815
    yaw_deg: -2.319554071115824
  swing_mm: 11.313241043034646
- kind: translation
  direction_deg: 110.504
  chromosome:
  - 7a2f9b12917ffc1ee50f556b5c2183
  dx_mm: -13.582061426565945
  dy_mm: 36.320096716554346
  yaw_deg: -1.6965602123463692
  fitness: 5.410473589136746
  from_initial:
    dx_mm: -13.10396473337686
    dy_mm: 35.8141033224168
    yaw_deg: -1.8382185711530457
  swing_mm: 11.31320989028906
- kind: translation
  direction_deg: 239.651
  chromosome:
  - 2591d37856671079115614aafe6ad0
  dx_mm: -10.520978039674496
  dy_mm: -17.969235445625223
  yaw_deg: 0.6745259242829652
  fitness: 14.835902606249917
  from_initial:
    dx_mm: -13.223338101913704
    dy_mm: -20.00943756969828
    yaw_deg: 0.7710093636164466
  swing_mm: 33.16922870133822
- kind: translation
  direction_deg: 229.804
  chromosome:
  - 059670f6a398aea99da073c438d804
  dx_mm: -11.14753065424242
  dy_mm: -13.192969177785773
  yaw_deg: 2.763772444257379
  fitness: 26.878257658236073
  from_initial:
    dx_mm: -11.00383668046519
    dy_mm: -10.377792437720762
    yaw_deg: 2.5245894343866206
  swing_mm: 40.73048020544751
- kind: translation
  direction_deg: 221.689
  chromosome:
  - 73dbecf0ab7201e410d365b27805c1
  dx_mm: -11.352536788870928
  dy_mm: -10.110844358164666
  yaw_deg: 6.134576247885571
  fitness: 9.353999481906026
  from_initial:
    dx_mm: -9.467867314919888
    dy_mm: -9.567207106275601
    yaw_deg: 5.625382751919837
  swing_mm: 9.536499577647373
- kind: translation
  direction_deg: 214.56
  chromosome:
  - 73dbace0a37201e01cd365b28805c1
  dx_mm: -10.337621315675388
  dy_mm: -7.120908626175657
  yaw_deg: 3.1599864455663775
  fitness: 8.78864744766118
  from_initial:
    dx_mm: -10.86952333458322
    dy_mm: -7.2312823853149615
    yaw_deg: 3.29688888529516
  swing_mm: 10.819816661003676
- kind: translation
  direction_deg: 206.299
  chromosome:
  - fc60ae2ebc29627294e13ae56d2bbd
  dx_mm: -11.097444286078039
  dy_mm: -5.484553915221521
  yaw_deg: 1.560425644817386
  fitness: 2.901296046394649
  from_initial:
    dx_mm: -11.225603604608251
    dy_mm: -5.5277386884225725
    yaw_deg: 1.5892048485115695
  swing_mm: 12.895326263838738
- kind: translation
  direction_deg: 191.846
  chromosome:
  - 84db9df0bb8101e118e563f18c85f1
  - e52a61a36ebf4f8b1d41cb93c7c98a
  dx_mm: -10.295562352485126
  dy_mm: -2.15957296312948
  yaw_deg: 1.1062213062991852
  fitness: 31.21628509550415
  from_initial:
    dx_mm: -10.658217397246965
    dy_mm: -2.551326324890015
    yaw_deg: 0.9758973244331528
  swing_mm: 32.523640018083526
- kind: translation
  direction_deg: 172.425
  chromosome:
  - 7c2462784d0c0a9168fc0ed60f578a
  dx_mm: -10.711975257237256
  dy_mm: 1.4245215694925126
  yaw_deg: -0.4783638184856688
  fitness: 5.000510376145118
  from_initial:
    dx_mm: -9.931064333648717
    dy_mm: 1.1287907086347666
    yaw_deg: -0.4996278593311269
  swing_mm: 4.513657739318979
- kind: translation
  direction_deg: 170.399
  chromosome:
  - dc7830cb28146c124d8315aa1b0a8e
  dx_mm: -11.941262962723478
  dy_mm: 2.0198496022923034
  yaw_deg: 2.0750531749771195
  fitness: 22.1773346756998
  from_initial:
    dx_mm: -13.372726045456618
    dy_mm: 1.5598986005258475
    yaw_deg: 2.023084192365388
  swing_mm: 49.02354817745295
- kind: translation
  direction_deg: 144.582
  chromosome:
  - be2b5c7603a9fc9d6e2c79ca5d6f99
  dx_mm: -10.491344864687953
  dy_mm: 7.460857130715532
  yaw_deg: -0.732423214748469
  fitness: 11.714709408828694
  from_initial:
    dx_mm: -10.668420043003053
    dy_mm: 7.8622487029297465
    yaw_deg: -0.9343259240675771
  swing_mm: 11.419606482375206
- kind: translation
  direction_deg: 252.976
  chromosome:
  - fe54b04c3dbe4b2658d71c2d7a87be
  - 3314b04c3dbe4b2e5cd75c2d3a87be
  - 33124173648050386488027633a942
  dx_mm: -8.686576141737767
  dy_mm: -28.36953706863582
  yaw_deg: -8.58029438532676
  fitness: 24.08046823335013
  from_initial:
    dx_mm: -9.317519650794628
    dy_mm: -28.294822279220536
    yaw_deg: -8.408897443674066
  swing_mm: 21.421427426015917
- kind: translation
  direction_deg: 247.422
  chromosome:
  - 235f008bb32e2b2ad7d34d5a7a6735
  - 451bc08aa23fc75a96c31ea93a6717
  dx_mm: -9.575592700267364
  dy_mm: -23.02863730865274
  yaw_deg: 6.20833891454159
  fitness: 12.187563481778842
  from_initial:
    dx_mm: -10.198142924787675
    dy_mm: -23.3191863300071
    yaw_deg: 6.3957994147121235
  swing_mm: 12.540166776634079
- kind: translation
  direction_deg: 245.942
  chromosome:
  - 5b885467cd148bb362160796e5f9fc
  dx_mm: -8.126070451474284
  dy_mm: -18.201739386740947
  yaw_deg: 2.133200544193671
  fitness: 10.511764131188919
  from_initial:
    dx_mm: -8.137872070150333
    dy_mm: -17.97211116614988
    yaw_deg: 2.193403351062408
  swing_mm: 11.61573572530425
- kind: translation
  direction_deg: 241.354
  chromosome:
  - 564b5cb833baa62b7c8603a7fc9d3c
  dx_mm: -9.043808436050803
  dy_mm: -16.555798428177436
  yaw_deg: -0.10207489047564025
  fitness: 11.509279745294956
  from_initial:
    dx_mm: -9.030832268466995
    dy_mm: -15.72790923565737
    yaw_deg: -0.020582577302451863
  swing_mm: 21.118621394866047
- kind: translation
  direction_deg: 233.821
  chromosome:
  - 73dbecf1ab7a01e410d265b27805c1
  dx_mm: -8.37619294128438
  dy_mm: -11.453402085715183
  yaw_deg: 6.36917311823777
  fitness: 9.894622381105934
  from_initial:
    dx_mm: -6.3423763443034185
    dy_mm: -9.887710192235335
    yaw_deg: 4.93819959358607
  swing_mm: 9.557407814151171
- kind: translation
  direction_deg: 208.28
  chromosome:
  - 849b98f0bb8103e118e563f18884b1
  dx_mm: -8.398417304170986
  dy_mm: -4.518297802648929
  yaw_deg: 2.9456353091782725
  fitness: 6.6777387589681405
  from_initial:
    dx_mm: -8.815563092645082
    dy_mm: -5.151836897135046
    yaw_deg: 2.948889232556312
  swing_mm: 6.36019706608555
- kind: translation
  direction_deg: 193.443
  chromosome:
  - fc0ee50f547a7b3462784e1e09a178
  dx_mm: -9.088004139026406
  dy_mm: -2.1723360014228463
  yaw_deg: -1.4083452517290824
  fitness: 8.644556987085375
  from_initial:
    dx_mm: -8.964454961287467
    dy_mm: -2.817946692277918
    yaw_deg: -1.4384405396250013
  swing_mm: 9.673345150676067
- kind: translation
  direction_deg: 165.952
  chromosome:
  - 83d39cf0aa8403f221f46fb78395dc
  dx_mm: -9.32352586172219
  dy_mm: 2.33291132388418
  yaw_deg: 0.9921476161336306
  fitness: 10.325866084612557
  from_initial:
    dx_mm: -7.618666293317406
    dy_mm: 1.9138488126875681
    yaw_deg: 0.8949388598557169
  swing_mm: 9.946850618927702
- kind: translation
  direction_deg: 118.2
  chromosome:
  - 7c4a1d09907aec1ed60f54db7c2566
  dx_mm: -8.655942898015585
  dy_mm: 16.143407104889082
  yaw_deg: -0.3440043688283191
  fitness: 4.793398903347356
  from_initial:
    dx_mm: -8.65934344636691
    dy_mm: 15.979844919276443
    yaw_deg: -0.7300988093584393
  swing_mm: 13.971193370818643
- kind: translation
  direction_deg: 113.379
  chromosome:
  - da6e2c82912fa9eb15ef7eef87a999
  dx_mm: -9.280287044138499
  dy_mm: 21.467536632269294
  yaw_deg: -2.0550310606682083
  fitness: 10.327880173796158
  from_initial:
    dx_mm: -9.6768989859448
    dy_mm: 21.77451514790858
    yaw_deg: -2.052498838435247
  swing_mm: 20.679261597184404
- kind: translation
  direction_deg: 104.822
  chromosome:
  - a477a91a0603e9f86d74489d9832fa
  dx_mm: -8.210786452962363
  dy_mm: 31.027626363468137
  yaw_deg: -4.19484087762529
  fitness: 8.488930814051134
  from_initial:
    dx_mm: -8.778794662441861
    dy_mm: 31.558570554925524
    yaw_deg: -4.4004142259111765
  swing_mm: 7.418840588255114
- kind: translation
  direction_deg: 258.22
  chromosome:
  - cf7d32abaac12062ce0cf1b6bbee65
  dx_mm: -6.291384746915546
  dy_mm: -30.167233962739253
  yaw_deg: 0.9144702095979633
  fitness: 41.38363372515916
  from_initial:
    dx_mm: -21.22617323819548
    dy_mm: -31.685336923165643
    yaw_deg: 4.554442271750745
  swing_mm: 44.526276704848804
- kind: translation
  direction_deg: 254.829
  chromosome:
  - 87b1e183dbddf0aa8403e139f46e97
  dx_mm: -6.455206606165277
  dy_mm: -23.80670836834269
  yaw_deg: 3.8475298028476947
  fitness: 6.638472431688583
  from_initial:
    dx_mm: -6.5137791971286205
    dy_mm: -24.139368806471797
    yaw_deg: 3.94874415024483
  swing_mm: 5.881151460792655
- kind: translation
  direction_deg: 248.645
  chromosome:
  - 87b1e183dbdef0aa0403e129f46e97
  dx_mm: -6.442634527893006
  dy_mm: -16.477897352154642
  yaw_deg: 1.7913266264319154
  fitness: 6.266596632018402
  from_initial:
    dx_mm: -7.095928253379585
    dy_mm: -17.54637155665475
    yaw_deg: 1.9283973657000728
  swing_mm: 7.019209387270992
- kind: translation
  direction_deg: 243.624
  chromosome:
  - 87b1e2a3cb9df08b7301e139f66e86
  dx_mm: -6.747346083035269
  dy_mm: -13.60691789990417
  yaw_deg: 0.4940436806718005
  fitness: 5.7272005181843175
  from_initial:
    dx_mm: -6.415814582372849
    dy_mm: -13.861905495982626
    yaw_deg: 0.43516135567700637
  swing_mm: 7.531716784221641
- kind: translation
  direction_deg: 231.584
  chromosome:
  - ff1ef70f436ecc256277ca4c0a9c0e
  dx_mm: -6.411529556791951
  dy_mm: -8.084708655383327
  yaw_deg: 0.3862733348449238
  fitness: 7.962410270017663
  from_initial:
    dx_mm: -7.037207887298206
    dy_mm: -6.826386727574529
    yaw_deg: 0.46197946416357444
  swing_mm: 16.719354736757023
- kind: translation
  direction_deg: 226.245
  chromosome:
  - ff1ef70f437e8e2562778a5c0a9c0e
  dx_mm: -6.981644901126258
  dy_mm: -7.291944859062299
  yaw_deg: -2.9073928437797445
  fitness: 4.374658215640557
  from_initial:
    dx_mm: -7.721570606996248
    dy_mm: -7.473599629178173
    yaw_deg: -2.980029451090733
  swing_mm: 6.297329642396902
- kind: translation
  direction_deg: 213.642
  chromosome:
  - fe418a2eab49647294f03bc16d3bbb
  dx_mm: -6.15009928892471
  dy_mm: -4.092544499631415
  yaw_deg: 0.7055183143795294
  fitness: 2.5020945016009914
  from_initial:
    dx_mm: -6.58187311108772
    dy_mm: -4.046289083797536
    yaw_deg: 0.7114928672552447
  swing_mm: 19.938470270829587
- kind: translation
  direction_deg: 200.75
  chromosome:
  - fd1ed60f556b7c3472784e1d0b9078
  dx_mm: -6.685480865813819
  dy_mm: -2.5329095405541047
  yaw_deg: -0.3018314542026621
  fitness: 6.489523351324218
  from_initial:
    dx_mm: -6.666877309520202
    dy_mm: -2.7399814697565446
    yaw_deg: -0.5168974618000345
  swing_mm: 7.600379900279726
- kind: translation
  direction_deg: 190.88
  chromosome:
  - 0b448d8c2464877a3e2c9b3fee1f97
  dx_mm: -7.911592558011563
  dy_mm: -1.5206336648524776
  yaw_deg: -0.9018956040329461
  fitness: 7.940200502565999
  from_initial:
    dx_mm: -8.209906341118364
    dy_mm: -0.6321935724265884
    yaw_deg: -0.9576948258757682
  swing_mm: 7.843569614726937
- kind: translation
  direction_deg: 149.238
  chromosome:
  - 0376984b450a9644426f558eb55421
  dx_mm: -7.128815376741441
  dy_mm: 4.243271692333998
  yaw_deg: -1.22222641183332
  fitness: 4.553814243729581
  from_initial:
    dx_mm: -6.318554708179361
    dy_mm: 3.4633518611342313
    yaw_deg: -1.063022062862942
  swing_mm: 13.543328296871907
- kind: translation
  direction_deg: 116.581
  chromosome:
  - ea4a82c52bc51f8ea07306e2082877
  dx_mm: -7.960389801335248
  dy_mm: 15.90965289334726
  yaw_deg: -1.3569768505300883
  fitness: 24.01610966860943
  from_initial:
    dx_mm: -8.467021793582555
    dy_mm: 15.977473479851056
    yaw_deg: -1.1871537613081593
  swing_mm: 31.774245976668844
- kind: translation
  direction_deg: 115.55
  chromosome:
  - a0aa736ab9beb4bae6fc89464aabde
  dx_mm: -7.656772149416213
  dy_mm: 16.016452026946062
  yaw_deg: -0.3057992029258616
  fitness: 21.84502334023879
  from_initial:
    dx_mm: -7.694934933992701
    dy_mm: 16.838485739547135
    yaw_deg: -0.515006918753582
  swing_mm: 23.708081274102838
- kind: translation
  direction_deg: 108.136
  chromosome:
  - da6e2c81912fa9eb55ef7eee87a999
  dx_mm: -6.007985941873446
  dy_mm: 18.342529566014242
  yaw_deg: -1.40131037162451
  fitness: 12.455838210782208
  from_initial:
    dx_mm: -5.463394978466634
    dy_mm: 17.008410622473594
    yaw_deg: -1.223867192889422
  swing_mm: 26.94910091536796
- kind: translation
  direction_deg: 256.283
  chromosome:
  - 87b1e183dbdcf0aa8403e129f46e97
  dx_mm: -5.999424094304127
  dy_mm: -24.57977385405147
  yaw_deg: 4.161156480741091
  fitness: 6.529703769482501
  from_initial:
    dx_mm: -6.004480176348139
    dy_mm: -24.849861196430204
    yaw_deg: 4.2820533118371795
  swing_mm: 5.610767787938743
- kind: translation
  direction_deg: 242.119
  chromosome:
  - 0744cd7c3453f77a3c1b9a4dfe1fef
  dx_mm: -4.759614697144299
  dy_mm: -8.99643833594329
  yaw_deg: -5.7838834003842186
  fitness: 9.25508881916786
  from_initial:
    dx_mm: -5.181643016643202
    dy_mm: -8.092705046768144
    yaw_deg: -6.137530934917288
  swing_mm: 9.926247858011235
- kind: translation
  direction_deg: 229.158
  chromosome:
  - ff1ef70f437e8c2562778a4c0a9c0e
  dx_mm: -5.422583083948092
  dy_mm: -6.272735579527426
  yaw_deg: -1.6505742651245994
  fitness: 2.219076251800623
  from_initial:
    dx_mm: -5.894570478645077
    dy_mm: -6.402490905090453
    yaw_deg: -1.7280779194188076
  swing_mm: 4.728726678288316
- kind: translation
  direction_deg: 224.435
  chromosome:
  - fc99474aabfd92aa826ab9aeb4bae7
  dx_mm: -4.375109032761055
  dy_mm: -4.2897100908454044
  yaw_deg: 0.17367723713115288
  fitness: 6.574918675805909
  from_initial:
    dx_mm: -4.1709946702815754
    dy_mm: -3.327101961199367
    yaw_deg: -0.159795492492374
  swing_mm: 14.738346159545218
- kind: translation
  direction_deg: 208.828
  chromosome:
  - fc99474aabfd90aa926ab9aeb4bae7
  dx_mm: -5.256387597153692
  dy_mm: -2.8930508000310966
  yaw_deg: 0.23471121278003193
  fitness: 4.519338243074473
  from_initial:
    dx_mm: -5.229809247950851
    dy_mm: -2.3061795056272705
    yaw_deg: 0.04055458098040494
  swing_mm: 13.417873346967411
- kind: translation
  direction_deg: 197.116
  chromosome:
  - fd1ed60f557b7c3462784e1f0b9078
  dx_mm: -5.7434302994026964
  dy_mm: -1.7687089251535981
  yaw_deg: 0.04452718344790226
  fitness: 7.059148318926938
  from_initial:
    dx_mm: -5.790293386473589
    dy_mm: -2.3078474103552415
    yaw_deg: -0.22250480992431895
  swing_mm: 8.439412513810808
- kind: translation
  direction_deg: 176.921
  chromosome:
  - 01e018d466f2808dc373d3acf0bb72
  dx_mm: -5.149999529857555
  dy_mm: 0.277051830391394
  yaw_deg: -0.967602918356675
  fitness: 17.56278915848159
  from_initial:
    dx_mm: -5.330314378435402
    dy_mm: 1.8628270956182171
    yaw_deg: -0.9825674204275315
  swing_mm: 16.205854280660827
- kind: translation
  direction_deg: 110.588
  chromosome:
  - a1aa736ab9beb4bae6fc89066aa3de
  dx_mm: -4.2666603835573795
  dy_mm: 11.358558292265355
  yaw_deg: 0.19662711755484588
  fitness: 18.568117855512654
  from_initial:
    dx_mm: -5.08367052224065
    dy_mm: 11.630114466959915
    yaw_deg: -0.11249185143720145
  swing_mm: 25.574785947893705
- kind: translation
  direction_deg: 112.965
  chromosome:
  - da6e2c80952fa9eb55ef7eee87a998
  dx_mm: -5.265573925686709
  dy_mm: 12.426077344901966
  yaw_deg: -0.8797004849480576
  fitness: 13.377866767734607
  from_initial:
    dx_mm: -6.268769888378937
    dy_mm: 16.836367963637787
    yaw_deg: -1.449442587724056
  swing_mm: 32.7116378722427
- kind: translation
  direction_deg: 102.824
  chromosome:
  - 784e1d099069fc0ed61f55597c1256
  dx_mm: -4.7092902677507205
  dy_mm: 20.68801621578432
  yaw_deg: -4.456765358307823
  fitness: 3.479360768883384
  from_initial:
    dx_mm: -4.519154054088242
    dy_mm: 21.883709926049853
    yaw_deg: -4.427807921889159
  swing_mm: 20.39270921015013
- kind: translation
  direction_deg: 262.867
  chromosome:
  - 87b1e283cda9f0aa8603e129f66f96
  dx_mm: -2.8542474276237435
  dy_mm: -22.80841149388223
  yaw_deg: 4.861347475853069
  fitness: 3.2155704517205677
  from_initial:
    dx_mm: -3.3141575303909265
    dy_mm: -22.86230527309597
    yaw_deg: 4.727214380855017
  swing_mm: 4.719081523741978
- kind: translation
  direction_deg: 257.44
  chromosome:
  - 7c31e382da8cf0aa9503f049f66e87
  dx_mm: -3.7258697691652234
  dy_mm: -16.723360766042155
  yaw_deg: 3.9131513466520085
  fitness: 2.8423922857562625
  from_initial:
    dx_mm: -4.088688801275371
    dy_mm: -17.642747524008033
    yaw_deg: 3.4804264770234994
  swing_mm: 9.652663955060794
- kind: translation
  direction_deg: 258.698
  chromosome:
  - 87b1e283cb9df08b8301e139f66e86
  dx_mm: -2.9586860084354605
  dy_mm: -14.804152565489607
  yaw_deg: 1.774001041584447
  fitness: 3.707956392186409
  from_initial:
    dx_mm: -3.493971737614047
    dy_mm: -14.588182355216547
    yaw_deg: 1.594757360863267
  swing_mm: 5.4859229031435754
- kind: translation
  direction_deg: 255.478
  chromosome:
  - 2aa701b33d822796a871280d0dfa9d
  - e0a601b13da226b49c5c3d97297aad
  dx_mm: -3.5045796188249008
  dy_mm: -13.529958535462335
  yaw_deg: 1.4796728616769732
  fitness: 17.025465171996185
  from_initial:
    dx_mm: -3.58800036345027
    dy_mm: -12.766763103851767
    yaw_deg: 1.5914017009987254
  swing_mm: 49.732067426110945
- kind: translation
  direction_deg: 239.221
  chromosome:
  - 0f448d8c2454877a3e2c9b3efe0797
  dx_mm: -3.728353441137655
  dy_mm: -6.259654633014829
  yaw_deg: -1.9478299643865074
  fitness: 7.595167603210861
  from_initial:
    dx_mm: -3.9297576642820418
    dy_mm: -6.437070277167083
    yaw_deg: -2.14854708535267
  swing_mm: 32.42176809671882
- kind: translation
  direction_deg: 245.384
  chromosome:
  - fe1fc70d4d8d7c2453777a3c099a3d
  dx_mm: -2.3179111997837802
  dy_mm: -5.059081381281439
  yaw_deg: -0.10638325124493392
  fitness: 5.708211916668119
  from_initial:
    dx_mm: -2.6774180503822547
    dy_mm: -5.775794194016198
    yaw_deg: -0.2688686756731283
  swing_mm: 10.706884839601567
- kind: translation
  direction_deg: 121.583
  chromosome:
  - be2b5c7603a8dc9d4d3c89c95d6e97
  dx_mm: -3.8538457937996053
  dy_mm: 6.268567091555177
  yaw_deg: -0.5237198276269227
  fitness: 5.343899876457116
  from_initial:
    dx_mm: -2.138025070487056
    dy_mm: 17.873213617941452
    yaw_deg: -0.05212869467874801
  swing_mm: 11.008633031088454
- kind: translation
  direction_deg: 106.291
  chromosome:
  - 0476984b650aa644426f558e354421
  dx_mm: -3.413140844053356
  dy_mm: 11.678615360250326
  yaw_deg: -1.2674450815380407
  fitness: 9.518956342753249
  from_initial:
    dx_mm: -0.7087252750747872
    dy_mm: 10.723861603007615
    yaw_deg: -0.4735454497200085
  swing_mm: 9.366838336457361
- kind: translation
  direction_deg: 104.936
  chromosome:
  - 0476984b450a9644426f558e354421
  dx_mm: -3.3125720089112782
  dy_mm: 12.417859895209148
  yaw_deg: -1.16415265540692
  fitness: 7.273671268517755
  from_initial:
    dx_mm: -3.418890191007663
    dy_mm: 12.66690903536953
    yaw_deg: -0.8832158536944117
  swing_mm: 7.061433187672787
- kind: translation
  direction_deg: 94.616
  chromosome:
  - 784e1d099069fc0ed60f55597c3256
  dx_mm: -2.012245075420267
  dy_mm: 24.92283964736091
  yaw_deg: -5.237607903352435
  fitness: 2.498822876594211
  from_initial:
    dx_mm: -2.18228843353479
    dy_mm: 24.55457769887915
    yaw_deg: -5.254836685007518
  swing_mm: 5.258937501067064
- kind: translation
  direction_deg: 267.284
  chromosome:
  - 87b1e283cb9df0ab8301e119f66e87
  dx_mm: -1.3427846050170966
  dy_mm: -28.305623232921274
  yaw_deg: 6.0313668739764115
  fitness: 4.306524963490167
  from_initial:
    dx_mm: -1.7919776984635287
    dy_mm: -28.609389078754436
    yaw_deg: 5.926406333019416
  swing_mm: 4.049937184575984
- kind: translation
  direction_deg: 267.635
  chromosome:
  - 2aa701b33d822596a871280c0dfa9d
  - e0a601b13da226949c7c3d97297aad
  dx_mm: -1.0779615685152315
  dy_mm: -26.099094287221682
  yaw_deg: 4.240720165364101
  fitness: 18.918265266853947
  from_initial:
    dx_mm: -1.2408149647064752
    dy_mm: -24.949024190516944
    yaw_deg: 4.248023630808962
  swing_mm: 41.8806896954327
- kind: translation
  direction_deg: 266.198
  chromosome:
  - 87b1e283cd29f0aa8603e129f66f96
  dx_mm: -1.4240865513561642
  dy_mm: -21.428776330180014
  yaw_deg: 3.573408467237496
  fitness: 3.1469914146972293
  from_initial:
    dx_mm: -1.8106337497581222
    dy_mm: -21.425277584669423
    yaw_deg: 3.439924989933944
  swing_mm: 3.9777719822624515
- kind: translation
  direction_deg: 266.295
  chromosome:
  - 2c9bcbdd6fb8be2b7c8603a7fc9d1e
  dx_mm: -0.9869699217960893
  dy_mm: -15.242241918576171
  yaw_deg: 1.471134957896857
  fitness: 10.471070244257461
  from_initial:
    dx_mm: 0.0011805823742786247
    dy_mm: -13.474983045960798
    yaw_deg: 1.30710805561271
  swing_mm: 30.689568453802735
- kind: translation
  direction_deg: 268.121
  chromosome:
  - fe54b05274c05038c48802f633ab42
  dx_mm: -0.39014933518527817
  dy_mm: -11.894815005317934
  yaw_deg: -1.143780763859902
  fitness: 25.049448432252404
  from_initial:
    dx_mm: -3.1312735529968396
    dy_mm: -13.476284678907856
    yaw_deg: -1.3271002140406198
  swing_mm: 24.564088240820222
- kind: translation
  direction_deg: 266.461
  chromosome:
  - 0f448d882455877a3e2c9b3efe0793
  dx_mm: -0.5416300408055572
  dy_mm: -8.757686874675038
  yaw_deg: -1.9816809227275094
  fitness: 15.640945846575402
  from_initial:
    dx_mm: -1.093626031681123
    dy_mm: -9.371512120547283
    yaw_deg: -1.98736177500063
  swing_mm: 30.76152868943408
- kind: translation
  direction_deg: 99.389
  chromosome:
  - 7a4e1d0990793cf17dc5e429755ce6
  - ebe161e588823cf33060f479755de0
  dx_mm: -1.8270925229973978
  dy_mm: 11.049975194847828
  yaw_deg: -7.327643153038246
  fitness: 18.26320633468764
  from_initial:
    dx_mm: -2.6695810722077256
    dy_mm: 11.045441677628533
    yaw_deg: -7.522860825858954
  swing_mm: 23.391975569669018
- kind: translation
  direction_deg: 97.631
  chromosome:
  - 883e3c099268dd0cc50f557d7c3364
  dx_mm: -1.8520669226938407
  dy_mm: 13.823973837458642
  yaw_deg: -1.6199629465021963
  fitness: 3.088549382999489
  from_initial:
    dx_mm: -2.063584774052901
    dy_mm: 14.369108094466524
    yaw_deg: -1.5674522710212977
  swing_mm: 7.2473018146239925
- kind: translation
  direction_deg: 95.381
  chromosome:
  - 784e1d09907aec1ed60f54db7c2566
  dx_mm: -1.3667591941980568
  dy_mm: 14.510672135861562
  yaw_deg: -0.9561835522343602
  fitness: 3.10919999613213
  from_initial:
    dx_mm: -1.8451102120350715
    dy_mm: 15.040471516957156
    yaw_deg: -1.1725821670976908
  swing_mm: 4.210473568847487
- kind: translation
  direction_deg: 93.638
  chromosome:
  - 90a9736bb92eb4bee6fc89475aabce
  dx_mm: -1.096205275722368
  dy_mm: 17.241500694235803
  yaw_deg: -0.7645479045420138
  fitness: 7.315778054983138
  from_initial:
    dx_mm: -0.9783493194255258
    dy_mm: 18.716442366856587
    yaw_deg: -0.8050993238658524
  swing_mm: 19.26689255883236
- kind: translation
  direction_deg: 90.663
  chromosome:
  - 784e1d09907aec1ed60f545b7c2566
  dx_mm: -0.23467637345771486
  dy_mm: 20.268439571185628
  yaw_deg: -3.491253282329872
  fitness: 2.8074922638155444
  from_initial:
    dx_mm: -0.1868172150210195
    dy_mm: 20.932619233795812
    yaw_deg: -3.811596382635306
  swing_mm: 5.918788171282413
- kind: translation
  direction_deg: 93.026
  chromosome:
  - 5c887667cd1489b362160796e5f9fc
  - a3dfae320d7cd870e1f5bcab23d0be
  dx_mm: -1.9181914088369836
  dy_mm: 36.29042984355459
  yaw_deg: 0.0279094733111116
  fitness: 18.72666706562871
  from_initial:
    dx_mm: 2.306314633333562
    dy_mm: 30.777063943340252
    yaw_deg: 2.7986739734998682
  swing_mm: 33.86504015612229
- kind: translation
  direction_deg: 270.652
  chromosome:
  - d289d502d85e5fbca25249b851e0dd
  - 87bae283db8df0ab8513f129f56fa9
  dx_mm: 0.4010624465646112
  dy_mm: -35.245911501812174
  yaw_deg: 2.868918918944847
  fitness: 14.454255985403922
  from_initial:
    dx_mm: -2.3935097206259726
    dy_mm: -37.85357864452405
    yaw_deg: 2.629319983952441
  swing_mm: 14.24083317767973
- kind: translation
  direction_deg: 272.77
  chromosome:
  - 8885b184db9df0bb8111e11af563f2
  dx_mm: 1.2399934427780832
  dy_mm: -25.62810961288241
  yaw_deg: 6.861594642877475
  fitness: 3.765710649120425
  from_initial:
    dx_mm: 1.1890094788538796
    dy_mm: -25.691332972502906
    yaw_deg: 6.891202275167772
  swing_mm: 3.8127886300233493
- kind: translation
  direction_deg: 274.944
  chromosome:
  - 85b1e383cb9df0aa8421e12af66f67
  dx_mm: 1.48503450329058
  dy_mm: -17.165524308634865
  yaw_deg: 5.159858075598278
  fitness: 4.903461666985756
  from_initial:
    dx_mm: 0.9325157843663404
    dy_mm: -17.827643267534675
    yaw_deg: 5.084018623549705
  swing_mm: 7.572780548829647
- kind: translation
  direction_deg: 276.736
  chromosome:
  - e94d76958d6d168a21d8425b5b587e
  dx_mm: 0.8998043768317696
  dy_mm: -7.618608175432904
  yaw_deg: 1.3020830750713026
  fitness: 6.988402305736827
  from_initial:
    dx_mm: 0.6338940582355244
    dy_mm: -7.3943145248466395
    yaw_deg: 1.0560099228288198
  swing_mm: 6.718950506345005
- kind: translation
  direction_deg: 288.847
  chromosome:
  - 095c67fa698fc727fb5f8e3b515662
  dx_mm: 1.7462762349998946
  dy_mm: -5.115786749662198
  yaw_deg: 0.1306213883971434
  fitness: 25.08125390864152
  from_initial:
    dx_mm: 2.4475925031158394
    dy_mm: -4.657908986139979
    yaw_deg: -0.0978847759038962
  swing_mm: 24.351164990083028
- kind: translation
  direction_deg: 83.733
  chromosome:
  - 170752e5f9fb5b877677cd058ba762
  dx_mm: 0.8271413900547238
  dy_mm: 7.531899588307069
  yaw_deg: 2.622487648418494
  fitness: 11.275188357687426
  from_initial:
    dx_mm: 0.6342584329648163
    dy_mm: 7.27954818054866
    yaw_deg: 2.2921115363992577
  swing_mm: 10.81155312577952
- kind: translation
  direction_deg: 85.887
  chromosome:
  - 139a21d741595b587ded5d27956d0f
  dx_mm: 0.7045159293747849
  dy_mm: 9.798004658430663
  yaw_deg: 1.1589968910049948
  fitness: 7.84244398412255
  from_initial:
    dx_mm: 1.4300056099197713
    dy_mm: 8.828588464282422
    yaw_deg: 1.1035022210657985
  swing_mm: 7.415993731203912
- kind: translation
  direction_deg: 81.248
  chromosome:
  - d277360362b399fc6841d4a2929066
  dx_mm: 1.8599660949960501
  dy_mm: 12.08114054465487
  yaw_deg: -3.5211662101401284
  fitness: 10.64319445224119
  from_initial:
    dx_mm: 2.294214531688059
    dy_mm: 13.0895092106063
    yaw_deg: -3.745562193040913
  swing_mm: 30.53366959528755
- kind: translation
  direction_deg: 88.238
  chromosome:
  - 39f263491a925424c00a7697ea8874
  dx_mm: 0.8194107849402497
  dy_mm: 26.629266396749724
  yaw_deg: -1.3667309914146966
  fitness: 29.97475029409111
  from_initial:
    dx_mm: 0.899540757616563
    dy_mm: 27.29476934202414
    yaw_deg: -1.3201756517504277
  swing_mm: 57.55918528703709
- kind: translation
  direction_deg: 276.401
  chromosome:
  - 8885b184db9cf0bb8111e11ad563f2
  dx_mm: 2.758707343900094
  dy_mm: -24.591867532959327
  yaw_deg: 6.896768126580527
  fitness: 4.0021491374499965
  from_initial:
    dx_mm: 2.9383015664994514
    dy_mm: -24.62161875185223
    yaw_deg: 6.978872805213039
  swing_mm: 3.743268517192098
- kind: translation
  direction_deg: 277.5
  chromosome:
  - 2c89cb5d6fb8be2b7c8603a7fc9d3c
  dx_mm: 2.8189401584745433
  dy_mm: -21.413083689529877
  yaw_deg: 5.236348423900857
  fitness: 13.879876243198854
  from_initial:
    dx_mm: 2.176038625545156
    dy_mm: -20.980888944127365
    yaw_deg: 5.024219116566383
  swing_mm: 21.522211321787857
- kind: translation
  direction_deg: 293.053
  chromosome:
  - e94d75858d6d168a21d8425b5b587e
  dx_mm: 3.311102153882728
  dy_mm: -7.780265862374353
  yaw_deg: 1.5382975936664534
  fitness: 11.299872584598225
  from_initial:
    dx_mm: 3.2028676517361605
    dy_mm: -7.70545310004296
    yaw_deg: 1.2129797965134772
  swing_mm: 11.058632963184316
- kind: translation
  direction_deg: 311.346
  chromosome:
  - f9459f6a829216b299a4c3d127bca4
  dx_mm: 3.507183352639004
  dy_mm: -3.985669807790198
  yaw_deg: -0.4775222572606488
  fitness: 5.7833270113604
  from_initial:
    dx_mm: 3.2726280130946277
    dy_mm: -4.224817264059584
    yaw_deg: -0.45623172982228044
  swing_mm: 5.606151676633941
- kind: translation
  direction_deg: 62.896
  chromosome:
  - f0bb7201e008d465b17885c283dbab
  dx_mm: 3.0351909988631367
  dy_mm: 5.930217973268891
  yaw_deg: -0.547462879201769
  fitness: 27.17059475507526
  from_initial:
    dx_mm: 3.220185824040145
    dy_mm: 6.3111915468325
    yaw_deg: -0.5207583480422763
  swing_mm: 40.472000549397364
- kind: translation
  direction_deg: 73.949
  chromosome:
  - 3af63f5a1d4ca2a7952a19c6c35e82
  - 32efbf5a1d578aa715a75fadc14ec4
  dx_mm: 2.3470359818888022
  dy_mm: 8.157568604723442
  yaw_deg: 0.007282183073886006
  fitness: 14.691154627916735
  from_initial:
    dx_mm: 2.2941243064031474
    dy_mm: 7.822430911977684
    yaw_deg: -0.06700954923608131
  swing_mm: 26.402676034409026
- kind: translation
  direction_deg: 72.093
  chromosome:
  - 149a25d741595b587ded5d27956d0f
  dx_mm: 3.2732275427856097
  dy_mm: 10.12986433796236
  yaw_deg: 1.4115677782095084
  fitness: 7.18173721425933
  from_initial:
    dx_mm: 2.7004601184733645
    dy_mm: 9.981452170703694
    yaw_deg: 0.8044821155125615
  swing_mm: 6.812883243172602
- kind: translation
  direction_deg: 81.03
  chromosome:
  - c376362362b289fc5741d4a3a29168
  dx_mm: 2.243393967923182
  dy_mm: 14.212545907323376
  yaw_deg: -4.126767741327564
  fitness: 14.602740795927069
  from_initial:
    dx_mm: 2.223124361570894
    dy_mm: 14.923143858434695
    yaw_deg: -4.213906765798693
  swing_mm: 20.656008505674983
- kind: translation
  direction_deg: 80.738
  chromosome:
  - c376362362b289fd5741d4a3a29168
  dx_mm: 3.0451714516416155
  dy_mm: 18.67391640949166
  yaw_deg: -4.056903115625355
  fitness: 15.976246561051344
  from_initial:
    dx_mm: 2.3447355895620765
    dy_mm: 16.53920873034588
    yaw_deg: -4.184376995371839
  swing_mm: 18.808038550790066
- kind: translation
  direction_deg: 83.437
  chromosome:
  - b981147d329f93052f1a08a9dc782c
  dx_mm: 3.177279883146597
  dy_mm: 27.617954056162827
  yaw_deg: -1.1510758874070033
  fitness: 13.383998055596686
  from_initial:
    dx_mm: 3.0053054058937905
    dy_mm: 27.16307342364671
    yaw_deg: -1.5606663004096257
  swing_mm: 32.67113040481385
- kind: translation
  direction_deg: 279.605
  chromosome:
  - 3af63f5a1d4caaa7950a19d6c34e82
  - 32efbf5a1d578aa715a75fedc14ec4
  dx_mm: 4.694433906475159
  dy_mm: -27.741831755366697
  yaw_deg: 8.067348187765482
  fitness: 11.5639893319678
  from_initial:
    dx_mm: 3.9368321154784867
    dy_mm: -28.399719774461733
    yaw_deg: 7.585946857891967
  swing_mm: 8.893113354748298
- kind: translation
  direction_deg: 284.76
  chromosome:
  - 467eeb2387d3e5f7566cdad082cd60
  dx_mm: 4.862197082613085
  dy_mm: -18.45482344628156
  yaw_deg: 2.7117365872687307
  fitness: 9.43236201419587
  from_initial:
    dx_mm: 4.082538175368616
    dy_mm: -17.906807997657623
    yaw_deg: 2.884794487886704
  swing_mm: 37.5419588050531
- kind: translation
  direction_deg: 289.066
  chromosome:
  - f45f6e1a08a9dc780cbb83147d329f
  dx_mm: 5.876595531303476
  dy_mm: -17.002880649547855
  yaw_deg: 2.0595723300492943
  fitness: 3.5692390195997756
  from_initial:
    dx_mm: 5.652269600697652
    dy_mm: -17.466865763028032
    yaw_deg: 1.9968800404106175
  swing_mm: 43.164069567087054
- kind: translation
  direction_deg: 298.749
  chromosome:
  - d157c0f885c183dbbbf0bb7230e028
  dx_mm: 4.523002155886912
  dy_mm: -8.244823799586696
  yaw_deg: 1.491436439303488
  fitness: 37.725503036052615
  from_initial:
    dx_mm: 5.3928698701985915
    dy_mm: -4.301845365831401
    yaw_deg: 0.19338591875888
  swing_mm: 37.62121645111078
- kind: translation
  direction_deg: 313.059
  chromosome:
  - f955975a829014b399a4c3d127bca4
  dx_mm: 5.892394200694234
  dy_mm: -6.305888166225633
  yaw_deg: -0.2504239630470392
  fitness: 7.838335162935647
  from_initial:
    dx_mm: 5.368153147858893
    dy_mm: -6.916302888051506
    yaw_deg: -0.15378621456744332
  swing_mm: 7.974149177315488
- kind: translation
  direction_deg: 316.238
  chromosome:
  - de4ccd5b8c82b7fb16971c51ae02e9
  dx_mm: 4.538648991819145
  dy_mm: -4.346677032975821
  yaw_deg: -0.506021985968878
  fitness: 4.254336859047554
  from_initial:
    dx_mm: 3.5579909535965424
    dy_mm: -4.006099391391072
    yaw_deg: -0.8228540241012249
  swing_mm: 13.558201799972958
- kind: translation
  direction_deg: 328.237
  chromosome:
  - 73dbecf45e960f55797c2463784e1e
  dx_mm: 5.785462613916279
  dy_mm: -3.5820322792914046
  yaw_deg: -0.4037774499286432
  fitness: 3.7843972564180275
  from_initial:
    dx_mm: 4.954663897389882
    dy_mm: -3.6352304147488916
    yaw_deg: -0.41856526437006825
  swing_mm: 5.6229922895135545
- kind: translation
  direction_deg: 12.184
  chromosome:
  - 0f448d7c2453757a4c1b9a1dff1fe7
  dx_mm: 4.968528051962114
  dy_mm: 1.0727440308375562
  yaw_deg: 1.4717609105711396
  fitness: 45.13982117596278
  from_initial:
    dx_mm: 4.115685099505447
    dy_mm: -0.17274986707692103
    yaw_deg: 1.1343818691100693
  swing_mm: 47.091430615274376
- kind: translation
  direction_deg: 42.793
  chromosome:
  - f0bb7200e018f465e28885b383dbac
  dx_mm: 5.381649950138755
  dy_mm: 4.98222296835951
  yaw_deg: -2.047750617518998
  fitness: 39.68359004310143
  from_initial:
    dx_mm: 6.923540101679265
    dy_mm: 3.6642147040911235
    yaw_deg: -2.3310921641036506
  swing_mm: 42.082123631042776
- kind: translation
  direction_deg: 59.469
  chromosome:
  - 231c70e0f3d4cff66258876d9bd52e
  dx_mm: 5.685893666061055
  dy_mm: 9.64070759337419
  yaw_deg: -1.232799398209564
  fitness: 8.435571017197205
  from_initial:
    dx_mm: 5.0258725123752885
    dy_mm: 9.662369614706275
    yaw_deg: -1.3324854862431812
  swing_mm: 20.55362898952747
- kind: translation
  direction_deg: 65.606
  chromosome:
  - a5c7b374c20ab7490d791a47427f0d
  - 4aa9f590bb307b9eeb2387d3e5f776
  dx_mm: 5.02961906236103
  dy_mm: 11.090981629498781
  yaw_deg: 9.334404642418615
  fitness: 18.175016763957238
  from_initial:
    dx_mm: 5.192893251628863
    dy_mm: 11.175904661850353
    yaw_deg: 9.181657600748355
  swing_mm: 22.530879630831553
- kind: translation
  direction_deg: 66.861
  chromosome:
  - fd1abd0f167d7c3364883e3c099268
  - 63315e38dfdc550bfd1dea4ef0daea
  dx_mm: 5.946525950428321
  dy_mm: 13.914856998552418
  yaw_deg: -3.691100208214466
  fitness: 18.649364841573764
  from_initial:
    dx_mm: 6.491908754387432
    dy_mm: 14.447246693902535
    yaw_deg: -3.6911522861868447
  swing_mm: 16.99626256222925
- kind: translation
  direction_deg: 69.064
  chromosome:
  - 4b45189536416f556db54413036698
  dx_mm: 5.870614799166713
  dy_mm: 15.344288263729364
  yaw_deg: -1.1392901754291929
  fitness: 6.395649358391024
  from_initial:
    dx_mm: 5.849565398363546
    dy_mm: 15.165603567637406
    yaw_deg: -0.9996155775894188
  swing_mm: 6.4904462943851735
- kind: translation
  direction_deg: 74.904
  chromosome:
  - b981147d329f93252f1a08a9dc782c
  dx_mm: 4.856230846441931
  dy_mm: 18.002417385317095
  yaw_deg: -2.569998039789176
  fitness: 9.715850556973617
  from_initial:
    dx_mm: 4.083312410886107
    dy_mm: 17.9059429591818
    yaw_deg: -2.885010298743601
  swing_mm: 38.387281045478765
- kind: translation
  direction_deg: 286.213
  chromosome:
  - 3af63f5a1d4caaa7952a19d6c35e82
  - 32efbf5a1d578aa715a75fadc14ec4
  dx_mm: 7.63734272984718
  dy_mm: -26.266496620845096
  yaw_deg: 7.166210312145078
  fitness: 11.32425200716873
  from_initial:
    dx_mm: 7.502848902401816
    dy_mm: -26.844832928483196
    yaw_deg: 6.827560576738898
  swing_mm: 8.475901548869887
- kind: translation
  direction_deg: 299.038
  chromosome:
  - f0ab8503f11af65e8788b1e184cb9f
  dx_mm: 7.704100533607949
  dy_mm: -13.877069039369564
  yaw_deg: -1.7192962661197475
  fitness: 11.867572100718773
  from_initial:
    dx_mm: 7.817293880145373
    dy_mm: -14.65500210678799
    yaw_deg: -1.7341463453952541
  swing_mm: 43.91282969454427
- kind: translation
  direction_deg: 297.915
  chromosome:
  - f0aa8403e229f46b9787b1e483db9c
  dx_mm: 6.250364417793621
  dy_mm: -11.797256083175991
  yaw_deg: -0.8078408029922324
  fitness: 12.39381426836328
  from_initial:
    dx_mm: 6.276085823794125
    dy_mm: -11.801856277353224
    yaw_deg: -0.7848971497845246
  swing_mm: 47.12597497895508
- kind: translation
  direction_deg: 304.358
  chromosome:
  - 3af63f5a5d4caae7a52a19d6c35e82
  - 32efbf5a1c578aa715a75fa9c14ec4
  dx_mm: 6.156639285130325
  dy_mm: -9.005641842381802
  yaw_deg: 3.8353364106014105
  fitness: 8.517978381800098
  from_initial:
    dx_mm: 5.0446252455243945
    dy_mm: -6.087402892029738
    yaw_deg: 2.6976138812338313
  swing_mm: 6.516106216376719
- kind: translation
  direction_deg: 317.977
  chromosome:
  - b7c323c5dfbf9d6a16a818f5ea113a
  dx_mm: 7.544778854246621
  dy_mm: -6.798893727617152
  yaw_deg: -0.3949351189848036
  fitness: 20.873385333781556
  from_initial:
    dx_mm: 6.514849428730387
    dy_mm: -6.7955393744322645
    yaw_deg: -0.6829644638824863
  swing_mm: 20.056120542856497
- kind: translation
  direction_deg: 325.906
  chromosome:
  - 84db9cf0bb8119fc6841d4a2929066
  dx_mm: 6.161681442949573
  dy_mm: -4.170780691098244
  yaw_deg: 1.9594773142128254
  fitness: 8.397850119589627
  from_initial:
    dx_mm: 6.034412136348569
    dy_mm: -4.261356723005072
    yaw_deg: 1.9218182180669514
  swing_mm: 36.84106015737777
- kind: translation
  direction_deg: 337.026
  chromosome:
  - ed1ec60f45797c1258c3842f035340
  dx_mm: 6.410685814136251
  dy_mm: -2.717777113593879
  yaw_deg: -0.08203602232672688
  fitness: 11.347113652109762
  from_initial:
    dx_mm: 5.996519979833668
    dy_mm: -2.74960310885239
    yaw_deg: -0.08438649149220301
  swing_mm: 11.812911298293212
- kind: translation
  direction_deg: 353.387
  chromosome:
  - f0aa8403e229f46f978a394f09142a
  dx_mm: 7.012969676135926
  dy_mm: -0.8129983731558104
  yaw_deg: -0.8400466127984457
  fitness: 61.36280615098712
  from_initial:
    dx_mm: 6.787329605658764
    dy_mm: -0.4165202715853477
    yaw_deg: -1.0520702996150395
  swing_mm: 61.09872621299283
- kind: translation
  direction_deg: 22.336
  chromosome:
  - 2ddd2a4ea37a284da69bc3353947c2
  dx_mm: 7.9543695028531385
  dy_mm: 3.268124658294183
  yaw_deg: 5.577845353148849
  fitness: 14.858755488607928
  from_initial:
    dx_mm: 8.858185565799417
    dy_mm: 3.0267444530984617
    yaw_deg: 5.523430475154896
  swing_mm: 14.403577002068179
- kind: translation
  direction_deg: 55.639
  chromosome:
  - 0f557b7c2463784e1e0b9068fc1dd6
  dx_mm: 6.76007206565272
  dy_mm: 9.887297623780789
  yaw_deg: 1.0498616075567893
  fitness: 16.66032882886546
  from_initial:
    dx_mm: 6.576783812109007
    dy_mm: 9.639976349429215
    yaw_deg: 0.9644937832249055
  swing_mm: 47.47567212462431
- kind: translation
  direction_deg: 59.935
  chromosome:
  - 170712e5f9fb5b877677cd058bb762
  dx_mm: 6.96515305897227
  dy_mm: 12.032574581624946
  yaw_deg: 3.1701993150019265
  fitness: 10.497033620036307
  from_initial:
    dx_mm: 12.403438031675327
    dy_mm: 13.88357804736655
    yaw_deg: 3.565550487151293
  swing_mm: 9.65455376468042
- kind: translation
  direction_deg: 64.611
  chromosome:
  - 7953d4e24511ef608d946160e362a2
  dx_mm: 7.2229592272212715
  dy_mm: 15.219304766861214
  yaw_deg: -4.319748867651668
  fitness: 2.726370165647279
  from_initial:
    dx_mm: 6.629921525474403
    dy_mm: 14.912170190835441
    yaw_deg: -4.255288708337774
  swing_mm: 8.272051745849947
- kind: translation
  direction_deg: 66.434
  chromosome:
  - 080199fcad3f2c3bd07d6da7be2b8d
  dx_mm: 7.1782717319834015
  dy_mm: 16.457131961591372
  yaw_deg: 4.492872936971266
  fitness: 15.323444872805549
  from_initial:
    dx_mm: 6.739504556833217
    dy_mm: 15.923976707503684
    yaw_deg: 4.070199712199941
  swing_mm: 13.297250693624301
- kind: translation
  direction_deg: 68.737
  chromosome:
  - 0f557c7c3453684e1c099068fc1ed6
  dx_mm: 7.529335059437445
  dy_mm: 19.348578282442688
  yaw_deg: 1.530334942583945
  fitness: 6.944626283692028
  from_initial:
    dx_mm: 7.367144293188979
    dy_mm: 19.769597251732304
    yaw_deg: 1.4119260836505931
  swing_mm: 49.763293196779635
- kind: translation
  direction_deg: 70.003
  chromosome:
  - 0f557c7c3453684e1c099268fc1ed7
  dx_mm: 7.855119293569148
  dy_mm: 21.58563333490636
  yaw_deg: 1.5978015358473057
  fitness: 7.502107105579922
  from_initial:
    dx_mm: 7.707985708147548
    dy_mm: 22.208896989703856
    yaw_deg: 1.5364243025645772
  swing_mm: 49.04534959170087
- kind: translation
  direction_deg: 290.336
  chromosome:
  - dccccd5b9ca2b7fb16931c51ae07f9
  dx_mm: 8.688102939448868
  dy_mm: -23.441828015905795
  yaw_deg: -0.22725851779233774
  fitness: 4.40880693966465
  from_initial:
    dx_mm: 8.047204866576026
    dy_mm: -20.966731612213398
    yaw_deg: -0.4926826510428626
  swing_mm: 12.90214901421402
- kind: translation
  direction_deg: 292.604
  chromosome:
  - 3a7f3f453f9e8aa31f3a1bd6c34e89
  - 3a7f3b051f9e8aa33f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 8.89721608187319
  dy_mm: -21.370073584214158
  yaw_deg: 6.35363503587646
  fitness: 12.811109829541468
  from_initial:
    dx_mm: 8.279732693169636
    dy_mm: -22.67984429841002
    yaw_deg: 5.971177424294268
  swing_mm: 10.920441098949349
- kind: translation
  direction_deg: 296.267
  chromosome:
  - 3a7e3f453f9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a833f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 9.377314712029854
  dy_mm: -19.00140356806119
  yaw_deg: 6.893575100093587
  fitness: 13.145136888009027
  from_initial:
    dx_mm: 8.632916775348082
    dy_mm: -20.04669250727548
    yaw_deg: 6.582981348063851
  swing_mm: 12.074237788506489
- kind: translation
  direction_deg: 300.011
  chromosome:
  - de4cdd5b8ca2b7eb16931c51ae06e9
  dx_mm: 9.529782396986416
  dy_mm: -16.499016237635637
  yaw_deg: 1.3573685904598674
  fitness: 6.325605592931962
  from_initial:
    dx_mm: 8.425550329370395
    dy_mm: -15.623610889130198
    yaw_deg: 1.0971493220515145
  swing_mm: 11.675225373323297
- kind: translation
  direction_deg: 302.209
  chromosome:
  - f08a8403d129f66f8787b1e283cb9c
  dx_mm: 9.632600991221711
  dy_mm: -15.290936806446972
  yaw_deg: -2.216845782168465
  fitness: 17.317211971965378
  from_initial:
    dx_mm: 9.830951473359868
    dy_mm: -15.770547383476579
    yaw_deg: -2.2992654547703713
  swing_mm: 45.72356116555165
- kind: translation
  direction_deg: 306.002
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f32
  dx_mm: 9.013603816256921
  dy_mm: -12.405105080712858
  yaw_deg: 3.2824404823378397
  fitness: 20.411583218040484
  from_initial:
    dx_mm: 2.9692143719768693
    dy_mm: -6.539590739624145
    yaw_deg: 0.7988504930084442
  swing_mm: 20.329218074808892
- kind: translation
  direction_deg: 331.168
  chromosome:
  - d222d5c7b83d663ccad7b259b15c85
  dx_mm: 8.755677970363928
  dy_mm: -4.819806490990792
  yaw_deg: -4.805569668405642
  fitness: 22.776018127038142
  from_initial:
    dx_mm: 9.389864552605406
    dy_mm: -4.663900093430121
    yaw_deg: -4.9774448791371455
  swing_mm: 22.81231031577031
- kind: translation
  direction_deg: 338.269
  chromosome:
  - d222d5c6b83d643ccad7b259b15c85
  dx_mm: 8.309711732481205
  dy_mm: -3.312017349531122
  yaw_deg: -5.351113978385262
  fitness: 15.20816540748678
  from_initial:
    dx_mm: 8.858185550452175
    dy_mm: -3.0267444707859683
    yaw_deg: -5.523430481465066
  swing_mm: 14.494698087667393
- kind: translation
  direction_deg: 6.73
  chromosome:
  - beb9340bf0427386675822e7ab0fd3
  - 7c39e382da8cff608d946160e362a0
  dx_mm: 9.967985224466512
  dy_mm: 1.1761921198381213
  yaw_deg: -6.977514277157075
  fitness: 40.6833394683939
  from_initial:
    dx_mm: 9.74521595217262
    dy_mm: 0.6396067177723846
    yaw_deg: -7.0519011771896265
  swing_mm: 45.02924192374284
- kind: translation
  direction_deg: 46.67
  chromosome:
  - d8425b5b587ee94d76957d6d168a02
  dx_mm: 9.668220727730318
  dy_mm: 10.248777218941044
  yaw_deg: -0.39868139299999306
  fitness: 9.148463602414104
  from_initial:
    dx_mm: 9.912473882304502
    dy_mm: 10.344614403458161
    yaw_deg: 0.0009711344412541013
  swing_mm: 13.938370441094182
- kind: translation
  direction_deg: 56.524
  chromosome:
  - 7c39e382da8cff608d946160e362a2
  dx_mm: 8.658794322261727
  dy_mm: 13.09387608020219
  yaw_deg: -4.2756346777144305
  fitness: 14.13154656433349
  from_initial:
    dx_mm: 8.470905584678201
    dy_mm: 12.90652584749476
    yaw_deg: -4.393245625973315
  swing_mm: 15.343094096788542
- kind: translation
  direction_deg: 62.603
  chromosome:
  - 231c70e0f3d4cff66258c76d9bd56e
  dx_mm: 9.247867103674029
  dy_mm: 17.843224109164616
  yaw_deg: -1.844432082488617
  fitness: 6.067380284335645
  from_initial:
    dx_mm: 8.121014681856382
    dy_mm: 17.256243119085198
    yaw_deg: -2.180485148443029
  swing_mm: 20.587902426985977
- kind: translation
  direction_deg: 63.625
  chromosome:
  - 231c71e0f3d4cff66258c76d9bd56e
  dx_mm: 9.142527646129043
  dy_mm: 18.437852786633215
  yaw_deg: -1.8231933695744975
  fitness: 6.5998951377266275
  from_initial:
    dx_mm: 8.289121646664748
    dy_mm: 16.48129865267673
    yaw_deg: -2.1947612835354118
  swing_mm: 20.031378690031442
- kind: translation
  direction_deg: 67.649
  chromosome:
  - 080199fcad3f2c3bd07d6fa7be2b8c
  dx_mm: 8.671560751230476
  dy_mm: 21.09015913476817
  yaw_deg: 4.415540603532273
  fitness: 14.023305867054356
  from_initial:
    dx_mm: 9.418468572639703
    dy_mm: 22.48791267369018
    yaw_deg: 4.4745860409593075
  swing_mm: 13.368374098610692
- kind: translation
  direction_deg: 303.514
  chromosome:
  - de4ccd5b8ca2b7fb16931c51ae06f9
  dx_mm: 10.267125227419779
  dy_mm: -15.503426280023067
  yaw_deg: 0.8388143797132512
  fitness: 6.812311723154322
  from_initial:
    dx_mm: 9.369141267507771
    dy_mm: -15.392339905965557
    yaw_deg: 0.7370556226376925
  swing_mm: 10.093533354581139
- kind: translation
  direction_deg: 312.53
  chromosome:
  - 1dbaeb86ac2b1d8d5d6b9e9f109f72
  dx_mm: 11.799721275333555
  dy_mm: -12.863682690206328
  yaw_deg: 4.664860294535256
  fitness: 18.93402084357989
  from_initial:
    dx_mm: 10.864636612288955
    dy_mm: -13.229018673428634
    yaw_deg: 4.479047885495182
  swing_mm: 18.685642992589365
- kind: translation
  direction_deg: 319.526
  chromosome:
  - a477a91a470a9644426f558eb54421
  - c338a023dc565834df9668a957229e
  dx_mm: 11.916190314532788
  dy_mm: -10.168122870615043
  yaw_deg: 1.4076874919539055
  fitness: 13.998155288722584
  from_initial:
    dx_mm: 13.685917413870033
    dy_mm: -13.338816399959775
    yaw_deg: 1.7491764400673822
  swing_mm: 21.568408402839623
- kind: translation
  direction_deg: 18.125
  chromosome:
  - f563e18885b784db9cf1bb8101e118
  dx_mm: 11.187827980343574
  dy_mm: 3.6622423566983446
  yaw_deg: 2.9111619717866644
  fitness: 9.002255069570943
  from_initial:
    dx_mm: 11.037325595384914
    dy_mm: 4.1047651574444135
    yaw_deg: 2.7677795741280575
  swing_mm: 8.601367987793703
- kind: translation
  direction_deg: 19.746
  chromosome:
  - 099068fc1ed60f55fc7b3453684e1c
  dx_mm: 11.912580472701439
  dy_mm: 4.275999334833829
  yaw_deg: -3.1685682275550047
  fitness: 7.868494286546459
  from_initial:
    dx_mm: 11.552071514691907
    dy_mm: 3.4153999382054008
    yaw_deg: -3.3777648528598454
  swing_mm: 7.53920769473257
- kind: translation
  direction_deg: 37.712
  chromosome:
  - 19170bf9f86d764bac981fb8a67fa9
  dx_mm: 10.96001492364276
  dy_mm: 8.474560909141763
  yaw_deg: -2.5161660694533756
  fitness: 11.097072256520772
  from_initial:
    dx_mm: 10.729380661362443
    dy_mm: 7.482778908431858
    yaw_deg: -2.753145749751585
  swing_mm: 10.992852614349212
- kind: translation
  direction_deg: 53.052
  chromosome:
  - a0aa736ab35afe1fe71e9a21c9625b
  dx_mm: 11.283337385177521
  dy_mm: 15.00176453436774
  yaw_deg: -0.8165612939459203
  fitness: 8.75697851630488
  from_initial:
    dx_mm: 11.029205084812828
    dy_mm: 14.756084432343972
    yaw_deg: -0.7504774767710088
  swing_mm: 11.632636083058248
- kind: translation
  direction_deg: 337.109
  chromosome:
  - b66f7788b1c283cb8df09a8303e149
  dx_mm: 12.16425359479021
  dy_mm: -5.136106080784446
  yaw_deg: 4.333386747834665
  fitness: 8.620064545472031
  from_initial:
    dx_mm: 12.106389041718394
    dy_mm: -5.359307713863121
    yaw_deg: 4.459996117048846
  swing_mm: 8.290153935877768
- kind: translation
  direction_deg: 347.498
  chromosome:
  - 2b15f56e6f8d2a86d9ef0e2062b819
  - 341f3bf04f8d2a86dbff053e032d59
  - cf7842bb635c77df51f5b0ae44409a
  dx_mm: 12.226296824562422
  dy_mm: -2.710938765890347
  yaw_deg: 7.599138878024496
  fitness: 15.428970870897398
  from_initial:
    dx_mm: 10.89863248962096
    dy_mm: -5.965471814417071
    yaw_deg: 9.512820948520616
  swing_mm: 21.89343840219872
- kind: translation
  direction_deg: 352.919
  chromosome:
  - d157c07885c183dbbbf0bb7200e028
  dx_mm: 12.069667737613038
  dy_mm: -1.4993632477188399
  yaw_deg: 3.513673775234646
  fitness: 16.862759475633133
  from_initial:
    dx_mm: 13.981470982558003
    dy_mm: -3.8833501340138237
    yaw_deg: 3.690368985893166
  swing_mm: 17.116085651724955
- kind: translation
  direction_deg: 3.005
  chromosome:
  - d4ea0a9d47e610f1dfd57926919072
  - cbe0c4fcd2a600fac1d579240fb072
  - 3087bdbbbf650a4f518820ae449ca3
  dx_mm: 13.550668371714295
  dy_mm: 0.7113639176033035
  yaw_deg: -9.740129874179107
  fitness: 15.886788535298278
  from_initial:
    dx_mm: 9.000962400997786
    dy_mm: 5.673685184267122
    yaw_deg: -8.925183420179936
  swing_mm: 23.500396555525974
- kind: translation
  direction_deg: 28.574
  chromosome:
  - 09a078fc0ee50f547a7c3462584e1e
  dx_mm: 13.70422590262407
  dy_mm: 7.463864978400455
  yaw_deg: -3.797405011569717
  fitness: 10.078419813086926
  from_initial:
    dx_mm: 13.46434943479699
    dy_mm: 7.090355791020455
    yaw_deg: -3.952039989957299
  swing_mm: 9.697285035360924
- kind: translation
  direction_deg: 40.544
  chromosome:
  - d841675b588fed5c45957d7e157a23
  dx_mm: 13.51824572699196
  dy_mm: 11.563807144582318
  yaw_deg: 0.15694091358016887
  fitness: 13.08680227790407
  from_initial:
    dx_mm: 14.147431315267589
    dy_mm: 10.45097777348738
    yaw_deg: 0.49062124466035617
  swing_mm: 14.013009786102916
- kind: translation
  direction_deg: 297.953
  chromosome:
  - 3a7e3f653f9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a823fa7d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 14.945790495971718
  dy_mm: -28.164947154871932
  yaw_deg: 5.936105463792121
  fitness: 12.720126054698781
  from_initial:
    dx_mm: 14.582005423612951
    dy_mm: -29.049062136005244
    yaw_deg: 5.747568719255517
  swing_mm: 9.92924586969847
- kind: translation
  direction_deg: 319.621
  chromosome:
  - 497efac84f4b2a43ea1e1bd6c34e88
  - 3a7f3b050f9e8a833f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30d5c
  dx_mm: 14.937261770245673
  dy_mm: -12.70298381892999
  yaw_deg: -2.9254465879386347
  fitness: 33.13112547406535
  from_initial:
    dx_mm: 14.625434644995503
    dy_mm: -15.625020379119027
    yaw_deg: -3.077979379471246
  swing_mm: 26.210181954472255
- kind: translation
  direction_deg: 322.285
  chromosome:
  - 5b588efe3d17956d7d086b26d84159
  dx_mm: 15.495222767714907
  dy_mm: -11.982471072974342
  yaw_deg: 0.31635619778293056
  fitness: 18.757596268659654
  from_initial:
    dx_mm: 15.41459460645654
    dy_mm: -12.176615333475398
    yaw_deg: 0.09362615708165245
  swing_mm: 18.761304693696776
- kind: translation
  direction_deg: 343.637
  chromosome:
  - f65e8787b1e184cb9cf0ab8503f21a
  dx_mm: 15.28040798239657
  dy_mm: -4.486505678353875
  yaw_deg: 4.760539108048858
  fitness: 9.534779700603886
  from_initial:
    dx_mm: 15.419754000750633
    dy_mm: -4.571311015574555
    yaw_deg: 4.788993293843574
  swing_mm: 9.153800249504126
- kind: translation
  direction_deg: 346.292
  chromosome:
  - f56f8787b1e283c99df0aa8402e129
  dx_mm: 15.730333567091378
  dy_mm: -3.837017947069188
  yaw_deg: 4.21993946619062
  fitness: 7.718227708001503
  from_initial:
    dx_mm: 15.881878848457191
    dy_mm: -4.050514419101574
    yaw_deg: 4.2700864016540345
  swing_mm: 7.435033981015455
- kind: translation
  direction_deg: 13.301
  chromosome:
  - f0aa9001e13df54d828690adb2def8
  dx_mm: 15.3550324298943
  dy_mm: 3.6301993182274233
  yaw_deg: -0.9222463235951006
  fitness: 54.398625988100186
  from_initial:
    dx_mm: 15.62829543495255
    dy_mm: 2.2468847645120285
    yaw_deg: -0.8296671407370335
  swing_mm: 52.50024833184532
- kind: translation
  direction_deg: 18.785
  chromosome:
  - 09b078fc0ee50f547a7b3462784e1e
  dx_mm: 15.323458192043713
  dy_mm: 5.211970599985082
  yaw_deg: -4.418612573082893
  fitness: 10.771125298688155
  from_initial:
    dx_mm: 15.237261009218823
    dy_mm: 5.308004770249199
    yaw_deg: -4.626296952289774
  swing_mm: 10.399919156264128
- kind: translation
  direction_deg: 33.624
  chromosome:
  - d841675b588fec5c45953d7e157a63
  dx_mm: 15.040960632642332
  dy_mm: 10.002160731521762
  yaw_deg: 0.7069678979655598
  fitness: 5.402895492046966
  from_initial:
    dx_mm: 14.607831160066032
    dy_mm: 9.966133279930009
    yaw_deg: 0.5909594627004607
  swing_mm: 7.606236760750635
- kind: translation
  direction_deg: 38.175
  chromosome:
  - d841675b588eef5c45957d7e155a23
  dx_mm: 15.936381330397488
  dy_mm: 12.529310645530249
  yaw_deg: 0.9251086194578447
  fitness: 14.752530421557259
  from_initial:
    dx_mm: 16.456305583353338
    dy_mm: 11.62809284110334
    yaw_deg: 0.9843531397431619
  swing_mm: 14.27035289565374
- kind: translation
  direction_deg: 53.711
  chromosome:
  - 1dbaef86aa6a1bb362160796e5f9fc
  dx_mm: 14.452233875932912
  dy_mm: 19.6819732045993
  yaw_deg: 5.987123647794257
  fitness: 34.864267790972015
  from_initial:
    dx_mm: 14.441221548173614
    dy_mm: 21.512520366194572
    yaw_deg: 6.273515059668671
  swing_mm: 70.51260473314218
- kind: translation
  direction_deg: 62.85
  chromosome:
  - 6cdad082cd60467eeb2387d3e5f756
  dx_mm: 15.17090289002651
  dy_mm: 29.58258108702424
  yaw_deg: 1.0621730456585126
  fitness: 12.07634683484288
  from_initial:
    dx_mm: 14.449709553629566
    dy_mm: 28.539604568140255
    yaw_deg: 1.135118493373701
  swing_mm: 38.46494238048132
- kind: translation
  direction_deg: 333.296
  chromosome:
  - b6e56dc60d9c15778bf58968abdb3f
  dx_mm: 17.135469065066154
  dy_mm: -8.61960071511497
  yaw_deg: 1.3383159027239695
  fitness: 34.382365130122444
  from_initial:
    dx_mm: 17.191561825035404
    dy_mm: -8.85874653466314
    yaw_deg: 1.1657220607300232
  swing_mm: 51.73780618462467
- kind: translation
  direction_deg: 351.703
  chromosome:
  - 94ea0a9d47e610f1dfd57926919072
  - cbe0c4fcd2a600fac1d579240bb872
  - 3087bdbbbf650a4f518920ae449ca2
  dx_mm: 17.292698783919555
  dy_mm: -2.5217213772887046
  yaw_deg: -10.376853921675615
  fitness: 14.1505261114011
  from_initial:
    dx_mm: 18.823268434819937
    dy_mm: -2.4720517949024297
    yaw_deg: -10.797911508906516
  swing_mm: 17.681066134769083
- kind: translation
  direction_deg: 356.126
  chromosome:
  - f563f18885b384db9cf0bb8101e118
  dx_mm: 16.024325271736448
  dy_mm: -1.0852069998398068
  yaw_deg: 3.592831236714453
  fitness: 13.034555469643717
  from_initial:
    dx_mm: 16.09788164146757
    dy_mm: -0.8810540173143965
    yaw_deg: 3.5188381875582118
  swing_mm: 12.632855065529695
- kind: translation
  direction_deg: 12.143
  chromosome:
  - 0b9168fc1ed60f557b7c2463784e1e
  dx_mm: 17.08650327359874
  dy_mm: 3.6765510384902855
  yaw_deg: -5.014186279103437
  fitness: 11.608084891517112
  from_initial:
    dx_mm: 17.267511903690885
    dy_mm: 3.951858839457951
    yaw_deg: -5.230514660185046
  swing_mm: 10.759608472671784
- kind: translation
  direction_deg: 17.686
  chromosome:
  - 09a078fc0ee50f547a7b3462784e1e
  dx_mm: 17.43324623983166
  dy_mm: 5.558985156131804
  yaw_deg: -5.00769739203468
  fitness: 9.891900241775879
  from_initial:
    dx_mm: 16.74964402451494
    dy_mm: 5.787658606862635
    yaw_deg: -5.060370400958788
  swing_mm: 9.461771883986827
- kind: translation
  direction_deg: 34.559
  chromosome:
  - d841675b588fec5c35853d7e157a63
  dx_mm: 17.910212682185794
  dy_mm: 12.336474167135496
  yaw_deg: 0.7097170100606104
  fitness: 7.4793197050218225
  from_initial:
    dx_mm: 19.13142663734199
    dy_mm: 12.008755607401028
    yaw_deg: 1.1585707785709674
  swing_mm: 10.407988028597018
- kind: translation
  direction_deg: 50.018
  chromosome:
  - c49a0a3cf235d8a469755de0a0e07d
  - c588c43cf23068a529755de0b9e07c
  dx_mm: 17.603281548072943
  dy_mm: 20.992375591411303
  yaw_deg: -2.1213379086844038
  fitness: 6.668739196182621
  from_initial:
    dx_mm: 17.72760111506495
    dy_mm: 20.809973024235923
    yaw_deg: -2.1986281178708023
  swing_mm: 4.9622590835509905
- kind: translation
  direction_deg: 305.978
  chromosome:
  - 3a7f3f453b9e8aa31f3a1bd6c34e89
  - 3a7b3b051f9e8aa33f97d6b6c34e82
  - 3a3558661b8f8aea37a7d2f7c30ddc
  dx_mm: 19.75876186448982
  dy_mm: -27.21770907811259
  yaw_deg: 5.167459558008679
  fitness: 13.526105249192375
  from_initial:
    dx_mm: 18.50649768750803
    dy_mm: -30.174701202833543
    yaw_deg: 4.413802234086633
  swing_mm: 18.376814863301238
- kind: translation
  direction_deg: 327.602
  chromosome:
  - 99c3bffa709b2ea16464f4a2f068f4
  - cf5f239049d72d57aca6ecbf378821
  dx_mm: 19.195088091566824
  dy_mm: -12.180413142658125
  yaw_deg: -4.135783455248639
  fitness: 32.489196288757036
  from_initial:
    dx_mm: 23.837552560480486
    dy_mm: -9.168963927470484
    yaw_deg: -4.782988256956266
  swing_mm: 24.59347697021533
- kind: translation
  direction_deg: 345.48
  chromosome:
  - f66f8288b1e283cd8cf0aa9303e11a
  dx_mm: 19.144375241182082
  dy_mm: -4.9581591467666595
  yaw_deg: 6.454700271603558
  fitness: 8.053789263160489
  from_initial:
    dx_mm: 19.359376580827018
    dy_mm: -4.770622486128898
    yaw_deg: 6.539888513930062
  swing_mm: 7.661025348194819
- kind: translation
  direction_deg: 0.645
  chromosome:
  - e5f9fc5b885667ed058bb86236079b
  dx_mm: 18.16613246872798
  dy_mm: 0.2046276950058109
  yaw_deg: 4.237963571993898
  fitness: 10.696600203224637
  from_initial:
    dx_mm: 17.7582802021515
    dy_mm: 0.6028026422989787
    yaw_deg: 4.092850208401737
  swing_mm: 10.48468812165507
- kind: translation
  direction_deg: 22.351
  chromosome:
  - 4542af76ab96cc0ac32465902505f2
  dx_mm: 19.564814669800434
  dy_mm: 8.044309806942318
  yaw_deg: -0.8749539485600748
  fitness: 30.335056742245087
  from_initial:
    dx_mm: 18.718287621045004
    dy_mm: 8.159671580370762
    yaw_deg: -0.899818264974692
  swing_mm: 42.75450009642296
- kind: translation
  direction_deg: 316.536
  chromosome:
  - 0dfa9d2aa701b33d822596a771280c
  - 297aade0a601b13da226949c7c3d9f
  dx_mm: 20.851543849819215
  dy_mm: -19.76269947620902
  yaw_deg: 4.928127533186147
  fitness: 27.563950768328255
  from_initial:
    dx_mm: 21.446562708599505
    dy_mm: -16.5674813153262
    yaw_deg: 5.281734020624946
  swing_mm: 38.44454248455617
- kind: translation
  direction_deg: 344.333
  chromosome:
  - 1dbaef86aa6a1adf9d6b9ebf008f72
  dx_mm: 21.34422435330847
  dy_mm: -5.986449512811113
  yaw_deg: 6.765218282377305
  fitness: 14.379842094065303
  from_initial:
    dx_mm: 20.949847718132638
    dy_mm: -6.508431615511362
    yaw_deg: 6.605951458194294
  swing_mm: 15.442615654284296
- kind: translation
  direction_deg: 350.223
  chromosome:
  - 0352c0d9fc5641d4a2a29058d38634
  dx_mm: 21.238800779281235
  dy_mm: -3.659922838173539
  yaw_deg: -4.0881852836012325
  fitness: 16.23247732319806
  from_initial:
    dx_mm: 20.385380936351233
    dy_mm: -2.7924730996636518
    yaw_deg: -4.318155307435532
  swing_mm: 16.00207864209993
- kind: translation
  direction_deg: 357.908
  chromosome:
  - 748eaecb9bbb94616ca1237d61e415
  - d2428cce0dbb86771c31333367e205
  dx_mm: 23.67276650970341
  dy_mm: -0.8647211671125424
  yaw_deg: 1.393405757200319
  fitness: 28.11255420881463
  from_initial:
    dx_mm: 24.37463437373252
    dy_mm: -0.28209300892510325
    yaw_deg: 1.4388348819779666
  swing_mm: 27.02996663821658
- kind: translation
  direction_deg: 2.927
  chromosome:
  - 748eae8b9bbb94616ca1337d61e415
  - d2428cce0dbb86771c31333367e205
  dx_mm: 23.211610694077564
  dy_mm: 1.1866946290550975
  yaw_deg: 1.2882174356398624
  fitness: 29.213961088782426
  from_initial:
    dx_mm: 24.16368108737375
    dy_mm: -0.21480472171237744
    yaw_deg: 2.100844028263328
  swing_mm: 27.97123614704324
- kind: translation
  direction_deg: 8.861
  chromosome:
  - 1a0601e9f8ed74489d9832fba473b9
  dx_mm: 22.607959407434898
  dy_mm: 3.5245529038365055
  yaw_deg: -3.387964369066191
  fitness: 11.210305685305068
  from_initial:
    dx_mm: 25.988611876775742
    dy_mm: 3.8001195804922876
    yaw_deg: -4.31036743010945
  swing_mm: 10.481840931117944
- kind: translation
  direction_deg: 47.246
  chromosome:
  - c5800c3cf234c5c429755de038e063
  - c580083cf23058bc09755d44b8e463
  dx_mm: 23.66087656770393
  dy_mm: 25.592192555486882
  yaw_deg: 2.77148074957272
  fitness: 8.996256292347873
  from_initial:
    dx_mm: 23.84439797693374
    dy_mm: 25.18775965890119
    yaw_deg: 2.750436040712748
  swing_mm: 7.070743015652871
- kind: translation
  direction_deg: 349.389
  chromosome:
  - d41f06302b9b4f09af7fb3f4d822c0
  - ab91d37846d8966fa0c730763383e2
  - ac95d37947f9b577241e613768d1e3
  dx_mm: 25.51525427351958
  dy_mm: -4.780240478850342
  yaw_deg: -2.987228645881931
  fitness: 36.73496097810708
  from_initial:
    dx_mm: 24.91920204576815
    dy_mm: -4.919606833175256
    yaw_deg: -2.9179044791699686
  swing_mm: 49.72037694262826
- kind: translation
  direction_deg: 351.468
  chromosome:
  - f463e18885b78cdb9cf1bb8101e118
  dx_mm: 24.339410284577703
  dy_mm: -3.651508354218292
  yaw_deg: 4.715931461368334
  fitness: 30.70351029593819
  from_initial:
    dx_mm: 24.522267034219297
    dy_mm: -3.5870821360998404
    yaw_deg: 4.599349892515182
  swing_mm: 30.036708258262802
- kind: translation
  direction_deg: 11.632
  chromosome:
  - 2be0f927dd3f804c0bb0f650cfd464
  - 546e2ccc7c1d38cf8969905f87b927
  - 536a2c972e1ce19ec84a88db86b806
  dx_mm: 25.08499685839632
  dy_mm: 5.163867819628964
  yaw_deg: 3.171315636488191
  fitness: 37.11437567513158
  from_initial:
    dx_mm: 24.918712115422284
    dy_mm: 4.919279830895218
    yaw_deg: 2.9180089244378347
  swing_mm: 49.61318921804206
- kind: translation
  direction_deg: 354.611
  chromosome:
  - e5f9fc5b885667ed058bb762160792
  dx_mm: 27.284781178027288
  dy_mm: -2.574026545946225
  yaw_deg: 5.199453633363552
  fitness: 9.380181465342961
  from_initial:
    dx_mm: 27.18080399806201
    dy_mm: -2.534169978725583
    yaw_deg: 5.05550315723356
  swing_mm: 9.449102664786178
- kind: translation
  direction_deg: 3.301
  chromosome:
  - 44b9547c2a645639e383db9df574e6
  - ebe321e788823cfb3060f473755de0
  dx_mm: 27.424113964322927
  dy_mm: 1.581979764529496
  yaw_deg: 1.865853972211541
  fitness: 13.488507791577184
  from_initial:
    dx_mm: 27.259151499326965
    dy_mm: 1.134546036115253
    yaw_deg: 1.6375864707038699
  swing_mm: 37.7977599087505
- kind: translation
  direction_deg: 10.913
  chromosome:
  - 1a0601e9f86d74489d9832fba473b9
  dx_mm: 27.66939219170125
  dy_mm: 5.334952164220087
  yaw_deg: -5.147673429403518
  fitness: 8.247270006282367
  from_initial:
    dx_mm: 27.6009505228167
    dy_mm: 4.99563801216511
    yaw_deg: -5.220212061313886
  swing_mm: 8.180566230143521
- kind: translation
  direction_deg: 34.775
  chromosome:
  - e32278e11bc4db7e0a38c76511c18e
  dx_mm: 27.182169619124977
  dy_mm: 18.874784687118414
  yaw_deg: -1.3867707727669831
  fitness: 19.70728763491494
  from_initial:
    dx_mm: 26.767497996323495
    dy_mm: 18.485441999702058
    yaw_deg: -1.4031523290114485
  swing_mm: 35.69434379907518
- kind: translation
  direction_deg: 55.095
  chromosome:
  - 28abd2b4c1a392b20301ab4fc5f841
  - 77fd09afc71b8d9b77ccecbecc749c
  dx_mm: 26.314423415445738
  dy_mm: 37.71326661593216
  yaw_deg: 3.633143500873351
  fitness: 20.964019076926785
  from_initial:
    dx_mm: 26.72977340118036
    dy_mm: 38.8481283661141
    yaw_deg: 3.072899660864546
  swing_mm: 39.43134743895775
- kind: translation
  direction_deg: 355.258
  chromosome:
  - f6ebe585c6b086cffef0bad403e11a
  dx_mm: 28.155365920510523
  dy_mm: -2.3353556927897703
  yaw_deg: 7.30078323323717
  fitness: 9.18622742758521
  from_initial:
    dx_mm: 27.932892117930237
    dy_mm: -2.787433668417549
    yaw_deg: 7.110934031672593
  swing_mm: 11.834769878281787
- kind: translation
  direction_deg: 1.266
  chromosome:
  - 6c1e1d22dee20b1d40ec6b5ccb0394
  dx_mm: 28.818403226444126
  dy_mm: 0.6368181376916481
  yaw_deg: -0.7180335919390144
  fitness: 6.6501019018705625
  from_initial:
    dx_mm: 28.155983150442545
    dy_mm: 0.8765994501281698
    yaw_deg: -1.0621029337349097
  swing_mm: 51.73314027713732
- kind: translation
  direction_deg: 337.831
  chromosome:
  - 8b9cf34c87cba3fad43b0060c08e21
  - 16eace63dc4483fad489bc71d60792
  - 16eace63dc44655662899ce9d60792
  dx_mm: 31.094592519219567
  dy_mm: -12.669533953257183
  yaw_deg: -2.3186771743031436
  fitness: 31.68471776115546
  from_initial:
    dx_mm: 36.089585345720295
    dy_mm: -17.90381823086757
    yaw_deg: -1.8941975447181922
  swing_mm: 21.290078695259748
- kind: translation
  direction_deg: 354.581
  chromosome:
  - 0352c0f7fc6641d4a3a29058c3842f
  dx_mm: 30.17004455340487
  dy_mm: -2.862250440022282
  yaw_deg: -6.06370358380302
  fitness: 12.666177427858196
  from_initial:
    dx_mm: 28.709893066569872
    dy_mm: -3.4136975461421044
    yaw_deg: -6.1043014562032525
  swing_mm: 11.873613196536263
- kind: translation
  direction_deg: 12.754
  chromosome:
  - 44b9547c2a645639e283db9df574e6
  - ebe321e788823cf33060f473755de0
  dx_mm: 31.186086576764986
  dy_mm: 7.05904215462548
  yaw_deg: 1.2540782666824843
  fitness: 23.03761712362741
  from_initial:
    dx_mm: 31.583331775068945
    dy_mm: 7.055078997365352
    yaw_deg: 1.079214316970135
  swing_mm: 31.768864603789567
- kind: translation
  direction_deg: 344.708
  chromosome:
  - 3ce2b6e4d53b744cfd98b5ffc598c8
  - 3ce15038a769755dc0b8e47fc598c8
  dx_mm: 32.23186264207092
  dy_mm: -8.812747592244554
  yaw_deg: -6.060686414120242
  fitness: 21.07209088532297
  from_initial:
    dx_mm: 32.17939585038769
    dy_mm: -8.767030373080635
    yaw_deg: -6.038898594724546
  swing_mm: 22.554454937113167
- kind: translation
  direction_deg: 32.548
  chromosome:
  - c34e823b4f3b460f968aa7152a1bd6
  - c34e801a6f3a421f8f8ab25db75ff9
  - c3abcb3a6c2f461e9f109f721dbaef
  dx_mm: 33.22855102937689
  dy_mm: 21.20833756797507
  yaw_deg: 9.184610261822245
  fitness: 30.233421637807943
  from_initial:
    dx_mm: 32.980315121950824
    dy_mm: 20.675925863939398
    yaw_deg: 9.090531125511928
  swing_mm: 31.32057449493148
- kind: translation
  direction_deg: 321.713
  chromosome:
  - 5dc10d76920764096f107d7f480b48
  - 5dd90d54969568096dc617ff480b6a
  dx_mm: 35.56416066565686
  dy_mm: -28.073742994398685
  yaw_deg: 10.635882437599049
  fitness: 30.829862963767063
  from_initial:
    dx_mm: 35.38390710064731
    dy_mm: -27.54790172289472
    yaw_deg: 10.25267498227134
  swing_mm: 29.41480695520209
- kind: translation
  direction_deg: 0.51
  chromosome:
  - b70b0d785a43427f2ca5c7b274c20a
  - 6b99a6b4dac1ed81074aa9f590bb30
  dx_mm: 35.85424399471252
  dy_mm: 0.31939820030999516
  yaw_deg: 0.924623088637116
  fitness: 20.054579628379994
  from_initial:
    dx_mm: 35.397007738264875
    dy_mm: -0.6159807027897213
    yaw_deg: 0.9656852903504645
  swing_mm: 23.123681913288905
- kind: translation
  direction_deg: 359.135
  chromosome:
  - b70b8c785a43427f2ca5c7b374c20a
  - 6b9da6b4dac1ed89074aa9f590bb30
  dx_mm: 39.406133496042756
  dy_mm: -0.5950503317833686
  yaw_deg: 1.622894546951954
  fitness: 22.558945447497653
  from_initial:
    dx_mm: 39.53699987509765
    dy_mm: -1.1903468559774906
    yaw_deg: 1.394623385206976
  swing_mm: 28.693349220871525
- kind: rotation
  rotation: cw
  chromosome:
  - a477a91a0623e9f86d744049f66e83
  dx_mm: -1.8523790446854298
  dy_mm: 1.2098497170787061
  yaw_deg: -3.38141900308613
  fitness: 25.761667083841065
  from_initial:
    dx_mm: -0.6352453219609534
    dy_mm: -0.6470027379880388
    yaw_deg: -6.475120449724346
  swing_mm: 22.91738636255981
- kind: rotation
  rotation: cw
  chromosome:
  - be1fd50f438d7c2444877a3e0ea53d
  dx_mm: -0.5417098742173552
  dy_mm: -1.7261008770302209
  yaw_deg: -0.14760339031126446
  fitness: 5.440742896098994
  from_initial:
    dx_mm: -0.6309253011196708
    dy_mm: -1.781309565272379
    yaw_deg: -0.47830985286882444
  swing_mm: 3.7600941927153855
- kind: rotation
  rotation: ccw
  chromosome:
  - be1fd50f438d7c2446977a3e0ea53d
  dx_mm: 0.7340225626782781
  dy_mm: -0.35596822452864546
  yaw_deg: 0.014866686191939047
  fitness: 5.98834626706516
  from_initial:
    dx_mm: 1.1417776705008527
    dy_mm: -0.23978538770418634
    yaw_deg: -0.16820599330989308
  swing_mm: 5.151551869921181
- kind: rotation
  rotation: ccw
  chromosome:
  - 96fd5256fd76b84d314fe7e2b0c444
  dx_mm: -1.3965099555173486
  dy_mm: 0.5723869116636393
  yaw_deg: 3.587843489791603
  fitness: 11.792968191238291
  from_initial:
    dx_mm: -0.8041810536306518
    dy_mm: 0.7882056386593866
    yaw_deg: 3.533047205307681
  swing_mm: 10.566642305848617
- kind: rotation
  rotation: ccw
  chromosome:
  - d909fe7ec9f81fd5346b6e3e769735
  - 108f721db2fb86a7ab0c8f387b8f9f
  dx_mm: 3.8665811219856696
  dy_mm: 2.750829672569019
  yaw_deg: 6.03748483658398
  fitness: 28.079150040444674
  from_initial:
    dx_mm: 4.192130422693076
    dy_mm: 3.541087184421995
    yaw_deg: 5.810363641979249
  swing_mm: 21.650674880004196
