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
  step_cells: 154
  good_step_cells: 2
  turn_cells: 9
  qd_score: 1925.958
  commit: f13ea0a
  command: bsdrake map --out studies/results/robustness/trial/maps/legs_0_and_2_limp
    --workers 2 --profile map-damaged --world studies/worlds/damage_classes.yaml legs_0_and_2_limp
    --from studies/results/map
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 1cbaef86aa6a9adf9d6b9ebf008f72
  dx_mm: 18.059960206605254
  dy_mm: 2.303510450422295
  yaw_deg: 9.398419000346241
  fitness: 5.987352838372265
  from_initial:
    dx_mm: 12.087339818767754
    dy_mm: 3.743205027610765
    yaw_deg: 9.454945157099596
  swing_mm: 8.588416074302168
- kind: translation
  direction_deg: 45.0
  chromosome:
  - c49a0a3cf235d8a469755de0a0e07d
  - c588c43cf23068a529755de0b9e07c
  dx_mm: 13.956740185495816
  dy_mm: 15.2264210743336
  yaw_deg: 9.014984996077397
  fitness: 3.8624458915244517
  from_initial:
    dx_mm: 8.140381575355649
    dy_mm: 13.32670445437245
    yaw_deg: 7.638027327620585
  swing_mm: 6.20748617649989
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 90a9736bb92eb4bee6fc89475aabce
  dx_mm: -0.5407046814686072
  dy_mm: 17.209938427972403
  yaw_deg: -2.9905152755241198
  fitness: 10.79480826061649
  from_initial:
    dx_mm: -2.6088809213566084
    dy_mm: 20.68226574686904
    yaw_deg: -4.377375426511616
  swing_mm: 9.382540854161697
- kind: translation
  direction_deg: 135.0
  chromosome:
  - d277360362b399a0c07b2e320082ff
  dx_mm: -12.590582379057949
  dy_mm: 15.699605351466166
  yaw_deg: -10.412225020095011
  fitness: 17.28564141932664
  from_initial:
    dx_mm: -2.479516463753421
    dy_mm: 13.886708639416373
    yaw_deg: -11.891411357317615
  swing_mm: 40.02493211126984
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 8aa31b393bd6c30debba7ff5471ab0
  - 8aa31fa77bd6c30dcf3a25d5571f80
  dx_mm: -17.011205663792087
  dy_mm: 6.169427962223196
  yaw_deg: -3.1292180703637387
  fitness: 26.30427806834855
  from_initial:
    dx_mm: -28.955642612617144
    dy_mm: 14.331426493769909
    yaw_deg: -2.272130408165075
  swing_mm: 23.185897208627683
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 302b9b7f09af7fb3f4d822c0d41f06
  - 9085a7134b80b7048370e01ea944c3
  - 65eb0ba1f88c29fa3bab20fc693126
  dx_mm: -17.692577887082376
  dy_mm: -13.788839508723505
  yaw_deg: -5.909553624739579
  fitness: 34.86529744987325
  from_initial:
    dx_mm: -21.8398725321339
    dy_mm: -4.928880851571234
    yaw_deg: -3.6930409977788115
  swing_mm: 27.02145951997776
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 5b885467cd148bb362160796e5f9fc
  dx_mm: -2.9882662467281427
  dy_mm: -21.776357443712463
  yaw_deg: 3.0419707883512004
  fitness: 19.86043132015728
  from_initial:
    dx_mm: 23.961836279092466
    dy_mm: 5.500658071971076
    yaw_deg: 13.119854212774348
  swing_mm: 40.45361835727196
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 712a0cadd3ad2ea266633582259611
  - 7c3d97297aade0a603b13da226949c
  dx_mm: 16.133227498263558
  dy_mm: -8.994193798315315
  yaw_deg: -1.0109450778177145
  fitness: 24.685831683281698
  from_initial:
    dx_mm: 29.772043508628716
    dy_mm: 2.947019214086174
    yaw_deg: -6.869871658609028
  swing_mm: 36.292227588382595
- kind: rotation
  rotation: ccw
  chromosome:
  - c4ff8f5e052bb37834f4630e3f61de
  - e47f8f5e052b9c23bbe9153309f85c
  - 7643169aa99d9c23ffeb35312cf86d
  dx_mm: -1.1546095666098377
  dy_mm: -0.234292580334163
  yaw_deg: 8.025680737156746
  fitness: 18.50070155725824
  from_initial:
    dx_mm: -6.781436524596314
    dy_mm: -7.726699774005318
    yaw_deg: 10.284347812449852
  swing_mm: 15.142232169788334
- kind: rotation
  rotation: cw
  chromosome:
  - 2ce3fcd4b5e8444ff8aa916fc51efe
  - 3cc3fc6035c86447fc8e916ec55efe
  - 7d9aa0582eb2d06efcad816ec51c86
  dx_mm: -3.439548207823334
  dy_mm: 2.6644887106538757
  yaw_deg: -11.535880773971819
  fitness: 57.687685986821144
  from_initial:
    dx_mm: 7.713329393528492
    dy_mm: 5.290333062919243
    yaw_deg: -13.062857727637876
  swing_mm: 46.532826415124845
repertoire:
- kind: translation
  direction_deg: 200.122
  chromosome:
  - 5b473cd0b74d9e13632ad6270936ce
  - 9bc81cbd92d9e8c93b5eaef4796726
  dx_mm: -39.358794009341196
  dy_mm: -14.420191809263198
  yaw_deg: -0.09705469766932986
  fitness: 19.26335204227831
  from_initial:
    dx_mm: -46.02812026438497
    dy_mm: -14.191207782389348
    yaw_deg: 3.552920232936927
  swing_mm: 26.46752761796538
- kind: translation
  direction_deg: 198.201
  chromosome:
  - a4b8c3f6c931d529d861ed9c2e48b2
  - 6437e38698d9a1510b173684436d26
  dx_mm: -29.534357289322344
  dy_mm: -9.711201512255201
  yaw_deg: 5.388960937185561
  fitness: 28.50819390710858
  from_initial:
    dx_mm: -52.72260669768608
    dy_mm: -5.1742721444594855
    yaw_deg: 8.53160817619586
  swing_mm: 32.03667518799923
- kind: translation
  direction_deg: 143.585
  chromosome:
  - 0f136fdc92790eebe513f965b4698f
  - 4aabcea0aa626ab9b9b4bbe6fc8916
  dx_mm: -27.726968533020703
  dy_mm: 20.453304186386262
  yaw_deg: -5.250393709766518
  fitness: 50.904367501446536
  from_initial:
    dx_mm: -26.403557764636826
    dy_mm: 29.387357677899953
    yaw_deg: -3.2373043998359794
  swing_mm: 40.31484411855232
- kind: translation
  direction_deg: 149.608
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161e588823cf33060f479755de0
  dx_mm: -19.849144070753052
  dy_mm: 11.64152543184397
  yaw_deg: -4.576762037938978
  fitness: 11.838013900172685
  from_initial:
    dx_mm: -17.80147148447456
    dy_mm: 4.74123885654591
    yaw_deg: -5.284547237793223
  swing_mm: 9.786132681300748
- kind: translation
  direction_deg: 217.931
  chromosome:
  - 302b9b7f09af7fb3f4d822c0d41f06
  - 9085a7134b80b7048370e01ea944c3
  - 65eb0ba1f88c29fa3bab20fc693126
  dx_mm: -17.692577887082376
  dy_mm: -13.788839508723505
  yaw_deg: -5.909553624739579
  fitness: 34.86529744987325
  from_initial:
    dx_mm: -21.8398725321339
    dy_mm: -4.928880851571234
    yaw_deg: -3.6930409977788115
  swing_mm: 27.02145951997776
- kind: translation
  direction_deg: 160.066
  chromosome:
  - 8aa31b393bd6c30debba7ff5471ab0
  - 8aa31fa77bd6c30dcf3a25d5571f80
  dx_mm: -17.011205663792087
  dy_mm: 6.169427962223196
  yaw_deg: -3.1292180703637387
  fitness: 26.30427806834855
  from_initial:
    dx_mm: -28.955642612617144
    dy_mm: 14.331426493769909
    yaw_deg: -2.272130408165075
  swing_mm: 23.185897208627683
- kind: translation
  direction_deg: 230.622
  chromosome:
  - 2904b09ae300f8c0c9d94a0cd5bb47
  - f7ebe585c6b087b362160796e5f9fc
  dx_mm: -15.129579277964528
  dy_mm: -18.43369770753968
  yaw_deg: -0.15027157785655623
  fitness: 29.223985766067003
  from_initial:
    dx_mm: -17.310096562085203
    dy_mm: -27.250220768532564
    yaw_deg: -2.0489946626917757
  swing_mm: 33.425586981138935
- kind: translation
  direction_deg: 202.698
  chromosome:
  - 564b5c9833baa637a9191703e9f86d
  dx_mm: -15.846720281434415
  dy_mm: -6.628145201861859
  yaw_deg: -3.7789830846724692
  fitness: 35.47498226499739
  from_initial:
    dx_mm: -6.995520025426373
    dy_mm: -4.001827703741846
    yaw_deg: -5.517227698114367
  swing_mm: 40.54718404056919
- kind: translation
  direction_deg: 133.443
  chromosome:
  - a5c7b374c20ab74b0d785a43427f2d
  - 4aa9f590bb306b99a6b4dac1ed8907
  dx_mm: -15.32399389720915
  dy_mm: 16.180286513751177
  yaw_deg: 7.723848829228551
  fitness: 28.715262455021474
  from_initial:
    dx_mm: -10.907652749500489
    dy_mm: 7.452343409411962
    yaw_deg: 7.195424265621809
  swing_mm: 21.571995117518743
- kind: translation
  direction_deg: 214.883
  chromosome:
  - 7a928112a3baa4a77827be88ea85dc
  dx_mm: -13.517098304605422
  dy_mm: -9.42385695684216
  yaw_deg: 0.8721908926025616
  fitness: 12.459318445322943
  from_initial:
    dx_mm: -9.130036941022185
    dy_mm: -9.49409714820813
    yaw_deg: -0.17761243857677197
  swing_mm: 10.968157334014256
- kind: translation
  direction_deg: 188.312
  chromosome:
  - 5b473cd0b74d9e13632ad6270936ce
  - fa928112a3baa4a77027be98ea85dc
  dx_mm: -12.552205399062338
  dy_mm: -1.8339616135325258
  yaw_deg: 1.5928019518982939
  fitness: 21.790327178436378
  from_initial:
    dx_mm: -21.37061751045591
    dy_mm: -3.9916895421083396
    yaw_deg: 0.6306025242301071
  swing_mm: 27.078375629775024
- kind: translation
  direction_deg: 173.306
  chromosome:
  - 946160e362a27953d4e2456fcce4be
  dx_mm: -12.080910699539512
  dy_mm: 1.4178448982445107
  yaw_deg: -4.1050755654862865
  fitness: 31.026681156125743
  from_initial:
    dx_mm: -3.379553004866128
    dy_mm: 8.034052558149384
    yaw_deg: -3.6046896128923827
  swing_mm: 26.444828246753374
- kind: translation
  direction_deg: 154.802
  chromosome:
  - 5aabbe90aa736bb9aeb4bae6fc8947
  dx_mm: -12.737783023622267
  dy_mm: 5.993426718284048
  yaw_deg: -1.1929517501854612
  fitness: 13.414269326420175
  from_initial:
    dx_mm: -16.260193275919953
    dy_mm: 4.0172248908287695
    yaw_deg: -1.524123121464761
  swing_mm: 11.635420669512188
- kind: translation
  direction_deg: 149.725
  chromosome:
  - 4aabcea0aa726ab9b9b4bae6fc8956
  dx_mm: -12.819747508418473
  dy_mm: 7.483641977403298
  yaw_deg: -1.3921605957207457
  fitness: 13.810799432982881
  from_initial:
    dx_mm: -15.901640191568418
    dy_mm: 5.531104082734126
    yaw_deg: -1.8355337903263824
  swing_mm: 12.395566893059065
- kind: translation
  direction_deg: 128.729
  chromosome:
  - d277360362b399a0c07b2e320082ff
  dx_mm: -12.590582379057949
  dy_mm: 15.699605351466166
  yaw_deg: -10.412225020095011
  fitness: 17.28564141932664
  from_initial:
    dx_mm: -2.479516463753421
    dy_mm: 13.886708639416373
    yaw_deg: -11.891411357317615
  swing_mm: 40.02493211126984
- kind: translation
  direction_deg: 227.024
  chromosome:
  - b4d1a393c64103ab47c5784128bbd2
  - afc79b8d9b7fcce5bccc50bd77bd89
  dx_mm: -10.419129017611793
  dy_mm: -11.182635364938868
  yaw_deg: 3.4717937659079863
  fitness: 12.30456305733586
  from_initial:
    dx_mm: -2.228344336219565
    dy_mm: -14.460282794008961
    yaw_deg: 3.2509081875416035
  swing_mm: 10.650072761969934
- kind: translation
  direction_deg: 219.13
  chromosome:
  - 7a928112a3baa4a77027be98ea85dc
  dx_mm: -10.506546730676948
  dy_mm: -8.547656489263927
  yaw_deg: 0.623996847419968
  fitness: 12.367480734955489
  from_initial:
    dx_mm: -9.121681098621885
    dy_mm: -9.714025484032192
    yaw_deg: 0.5055083348650146
  swing_mm: 13.174726299010494
- kind: translation
  direction_deg: 152.859
  chromosome:
  - c49a0a3cf235d8a469755de0a8e07d
  - c588a377694c0a9c0eee3ee70f447e
  dx_mm: -10.832298610038391
  dy_mm: 5.553031350105925
  yaw_deg: -7.525085143022016
  fitness: 14.381419850454199
  from_initial:
    dx_mm: -5.14761797324747
    dy_mm: 0.6329216209076792
    yaw_deg: -6.221983517411716
  swing_mm: 11.71323989657236
- kind: translation
  direction_deg: 143.374
  chromosome:
  - a29178d200c6815ac87ffc663152b3
  dx_mm: -11.596859438280909
  dy_mm: 8.620649038351248
  yaw_deg: -11.961034500759592
  fitness: 8.571259613642809
  from_initial:
    dx_mm: -4.426786788164151
    dy_mm: 14.837380760033499
    yaw_deg: -12.58177590625925
  swing_mm: 14.015946119691574
- kind: translation
  direction_deg: 129.492
  chromosome:
  - fd1abd8f167d7c3364883e3c099268
  - 6b315eb8dfdc550bfd1dea4ef0daea
  dx_mm: -10.907049072252603
  dy_mm: 13.235089861899842
  yaw_deg: 2.1280432626771493
  fitness: 24.361801945803112
  from_initial:
    dx_mm: -14.255408058215373
    dy_mm: 21.697132239271596
    yaw_deg: 2.980318765748551
  swing_mm: 23.62506781948789
- kind: translation
  direction_deg: 127.281
  chromosome:
  - fd1abd8f167d7c336c883e38099268
  - 6b315eb8dfdc540bfd1dea4ef1daea
  dx_mm: -10.71443831631571
  dy_mm: 14.074267865718404
  yaw_deg: 2.5381876688032867
  fitness: 22.914962218580797
  from_initial:
    dx_mm: -13.39661476030178
    dy_mm: 24.718027617279073
    yaw_deg: 3.857086327882317
  swing_mm: 25.050421887474595
- kind: translation
  direction_deg: 122.95
  chromosome:
  - a7389410099d1f4c2bdce38e642a91
  dx_mm: -11.672021343145024
  dy_mm: 18.007552093508753
  yaw_deg: -5.009127575867686
  fitness: 22.676004728250827
  from_initial:
    dx_mm: -16.00723992043922
    dy_mm: 32.518862586722406
    yaw_deg: -0.08187652452249124
  swing_mm: 33.175069934401776
- kind: translation
  direction_deg: 254.433
  chromosome:
  - d289d502d85e5fbca25249b851e0dd
  - 87bae283db8df0ab8513f129f56fa9
  dx_mm: -8.642800764178478
  dy_mm: -31.024352733552792
  yaw_deg: -0.8670960809727228
  fitness: 30.59603206284592
  from_initial:
    dx_mm: -4.157050708333933
    dy_mm: -40.45788437504173
    yaw_deg: 0.8541567912978381
  swing_mm: 38.771649968153376
- kind: translation
  direction_deg: 245.075
  chromosome:
  - 3a87befe54b04c3dbe4b2e5cd75c2d
  - 3a87be331241726490512e5cd75c2d
  - 3397be3312417663905438c48802b6
  - 33ab423312417264905038e4c802b6
  dx_mm: -8.792939388986774
  dy_mm: -18.921032048667954
  yaw_deg: -10.953839601368372
  fitness: 33.286400593717
  from_initial:
    dx_mm: -6.38689612066937
    dy_mm: -16.930159362092702
    yaw_deg: -19.822486609778974
  swing_mm: 36.10053560867861
- kind: translation
  direction_deg: 218.513
  chromosome:
  - d4ea0a9d47e610f1dfd57926919072
  - cbe0c4fcd2a600fac1d579240fb072
  - 3087bdbbbf650a4f518820ae449ca3
  dx_mm: -9.068334186868793
  dy_mm: -7.216630846550768
  yaw_deg: -7.1159444491247
  fitness: 30.246561144943033
  from_initial:
    dx_mm: -14.968405852558858
    dy_mm: -6.732687591626048
    yaw_deg: -9.275994845613477
  swing_mm: 28.420845053063786
- kind: translation
  direction_deg: 207.948
  chromosome:
  - 7a928112a3b8a4b7f027be98ea85dc
  dx_mm: -8.640754388787629
  dy_mm: -4.584277563454117
  yaw_deg: 0.9864025999454972
  fitness: 11.301020610012895
  from_initial:
    dx_mm: -9.59859481862683
    dy_mm: -8.208090841047353
    yaw_deg: 0.1086483133249937
  swing_mm: 17.246759408530547
- kind: translation
  direction_deg: 198.399
  chromosome:
  - 5b473cd0b74d9e13632ad6250936ce
  - fa928512a3baa4a77127be98ea85dc
  dx_mm: -9.459298814358611
  dy_mm: -3.146579871204663
  yaw_deg: 0.7594890893066637
  fitness: 11.636685008266488
  from_initial:
    dx_mm: -21.469474982823648
    dy_mm: -2.8652017433427943
    yaw_deg: 0.6301840167281497
  swing_mm: 27.147470367890275
- kind: translation
  direction_deg: 191.926
  chromosome:
  - e3c3d3646ce18aae69c6901b2f81fc
  - 53f50be56ce18aba5bc6a2102f810b
  dx_mm: -8.83326657223329
  dy_mm: -1.8656855523800706
  yaw_deg: 6.419689604848023
  fitness: 13.506407620603671
  from_initial:
    dx_mm: -6.57130467935505
    dy_mm: -7.537105385910544
    yaw_deg: 8.10068706388652
  swing_mm: 28.531110495878604
- kind: translation
  direction_deg: 164.494
  chromosome:
  - d277360362b3b9ec6941d5a2929066
  dx_mm: -8.770929041443448
  dy_mm: 2.433329185993512
  yaw_deg: 1.6388518966875996
  fitness: 16.3406678302685
  from_initial:
    dx_mm: -10.608986893505442
    dy_mm: 10.649446789499828
    yaw_deg: 3.629158066414033
  swing_mm: 26.046074466736794
- kind: translation
  direction_deg: 149.221
  chromosome:
  - 7a2f9b12927ffc1ee50f556b5c2183
  dx_mm: -9.083719729727793
  dy_mm: 5.410373706729434
  yaw_deg: 2.355624706355014
  fitness: 7.950277700619292
  from_initial:
    dx_mm: -7.042561300678845
    dy_mm: 8.830022936796968
    yaw_deg: 3.243743472292929
  swing_mm: 19.197740478241183
- kind: translation
  direction_deg: 125.479
  chromosome:
  - 7b2444778a2c0ca16afe1fd70f448e
  dx_mm: -8.379016087469557
  dy_mm: 11.756004074513939
  yaw_deg: -4.664394218903003
  fitness: 4.470251553050094
  from_initial:
    dx_mm: -5.202653512251946
    dy_mm: 9.440330812536503
    yaw_deg: -4.7784256928730136
  swing_mm: 11.052450414554128
- kind: translation
  direction_deg: 121.577
  chromosome:
  - c568412c83d2b4d1a3b3c24101ab4d
  - ccd4bc77fd49afc71b8d9b6fcce4be
  dx_mm: -8.220550353522787
  dy_mm: 13.374317725919077
  yaw_deg: 2.0749986547502544
  fitness: 33.34531059089382
  from_initial:
    dx_mm: -3.3891885075900823
    dy_mm: 13.799281318372099
    yaw_deg: 1.0902743203808867
  swing_mm: 29.182048200733153
- kind: translation
  direction_deg: 112.271
  chromosome:
  - 712a0cadd3a92ea2ea3e82ab148573
  - 5c9c483cdeda3842ea908bab00e66f
  dx_mm: -8.5043104952151
  dy_mm: 20.76601296454075
  yaw_deg: -4.859850518337284
  fitness: 32.99467730959255
  from_initial:
    dx_mm: -10.781317335024532
    dy_mm: 18.852754608946263
    yaw_deg: -5.191410525862167
  swing_mm: 28.817162073698462
- kind: translation
  direction_deg: 109.126
  chromosome:
  - 497efac84f4b2a42ea3e82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -9.640795498798425
  dy_mm: 27.799917380681343
  yaw_deg: -12.574023338963503
  fitness: 33.349212138726486
  from_initial:
    dx_mm: -6.611458979714495
    dy_mm: 24.780269573330308
    yaw_deg: -17.93687486520081
  swing_mm: 35.19565216949824
- kind: translation
  direction_deg: 106.586
  chromosome:
  - 497efac84f4b2a42ea3f82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -9.939400369094038
  dy_mm: 33.371287036386605
  yaw_deg: -14.35947666583943
  fitness: 36.46426800683016
  from_initial:
    dx_mm: -5.675061607668839
    dy_mm: 34.22789596233729
    yaw_deg: -21.641222859444778
  swing_mm: 38.46341672773497
- kind: translation
  direction_deg: 230.32
  chromosome:
  - a477a91a0603e9f86d74489d9832fa
  dx_mm: -7.572227989861646
  dy_mm: -9.127127914408916
  yaw_deg: 0.6788775904317885
  fitness: 18.68155387567936
  from_initial:
    dx_mm: -3.603760081340678
    dy_mm: -4.746567372641247
    yaw_deg: 0.8773811837513341
  swing_mm: 17.611230097198337
- kind: translation
  direction_deg: 223.116
  chromosome:
  - 87b1e283cb9df0ab8301e119f66e87
  dx_mm: -7.436792344393935
  dy_mm: -6.963119197858376
  yaw_deg: 0.05743397675370021
  fitness: 24.172331735425693
  from_initial:
    dx_mm: -0.2004416761011323
    dy_mm: 19.687800001058886
    yaw_deg: 7.808119526227292
  swing_mm: 42.44573220922909
- kind: translation
  direction_deg: 213.401
  chromosome:
  - c376362362b289fc5741d4a3a29168
  dx_mm: -7.074309380010098
  dy_mm: -4.664910326869866
  yaw_deg: 1.6114656614283103
  fitness: 25.00275501690471
  from_initial:
    dx_mm: -8.770480901529341
    dy_mm: 3.6934315746670014
    yaw_deg: 2.9627498634020344
  swing_mm: 23.47940193640917
- kind: translation
  direction_deg: 193.484
  chromosome:
  - 956d6d168a2dd8425b5b585de94d76
  dx_mm: -7.70444970714968
  dy_mm: -1.8473580669177827
  yaw_deg: 0.509183071839039
  fitness: 5.671261102225565
  from_initial:
    dx_mm: -7.107175397167158
    dy_mm: -5.461134013379372
    yaw_deg: 0.1605293478028347
  swing_mm: 9.327355599094137
- kind: translation
  direction_deg: 170.859
  chromosome:
  - d277360362b399fc6841d4a2929066
  dx_mm: -7.406549349597671
  dy_mm: 1.1917346602534393
  yaw_deg: 1.5383708605381132
  fitness: 19.91571148829979
  from_initial:
    dx_mm: -7.905451900094328
    dy_mm: 6.70983384555011
    yaw_deg: 3.411585457495799
  swing_mm: 27.10139167049693
- kind: translation
  direction_deg: 150.917
  chromosome:
  - 946160e362a27953d4e24510ef608d
  dx_mm: -7.246719221848336
  dy_mm: 4.030574561547109
  yaw_deg: -5.079729881178593
  fitness: 28.169995737665538
  from_initial:
    dx_mm: -7.762513622857486
    dy_mm: 2.3436555605482283
    yaw_deg: -7.213913182355509
  swing_mm: 26.255435647335236
- kind: translation
  direction_deg: 132.946
  chromosome:
  - 9e7b87a48d3345ad5066f19981d116
  - 980db45106a03b8faad1fde13a389c
  dx_mm: -7.934970141207436
  dy_mm: 8.525453242438743
  yaw_deg: -9.982766485060813
  fitness: 21.02560928734455
  from_initial:
    dx_mm: -1.338420454681136
    dy_mm: 18.713875418938688
    yaw_deg: -5.449234834425289
  swing_mm: 33.06567849313541
- kind: translation
  direction_deg: 119.034
  chromosome:
  - 7b246377694c0a9c0eee3ee70f447e
  dx_mm: -7.17217015886871
  dy_mm: 12.920909676627286
  yaw_deg: -5.714016292556933
  fitness: 4.571949806278074
  from_initial:
    dx_mm: -6.3868241173777776
    dy_mm: 11.683747727799
    yaw_deg: -5.770557313626577
  swing_mm: 13.224267451839019
- kind: translation
  direction_deg: 235.204
  chromosome:
  - a4664c6f64d3b574210385c87c25b7
  dx_mm: -5.977999488549301
  dy_mm: -8.602543346946046
  yaw_deg: 3.563739727706798
  fitness: 7.167527653309877
  from_initial:
    dx_mm: -8.549571681597774
    dy_mm: -8.5112827854995
    yaw_deg: 3.984587863442194
  swing_mm: 9.039592399170854
- kind: translation
  direction_deg: 236.323
  chromosome:
  - 856d6d168a0dd8425b5b485de94d76
  dx_mm: -4.4892073636212535
  dy_mm: -6.737255139663263
  yaw_deg: -0.19731625886063248
  fitness: 14.608344691711219
  from_initial:
    dx_mm: -4.701266212461734
    dy_mm: -9.012434744152598
    yaw_deg: -0.6062418960873672
  swing_mm: 12.852793431358108
- kind: translation
  direction_deg: 226.554
  chromosome:
  - 0b448d8c2464877a3e2c9b3fee1f97
  dx_mm: -4.344086997241743
  dy_mm: -4.58632932796097
  yaw_deg: -4.05155492838347
  fitness: 7.522056010782638
  from_initial:
    dx_mm: -4.189783201410827
    dy_mm: -2.5952605049744677
    yaw_deg: -3.888725912304728
  swing_mm: 14.21325964283496
- kind: translation
  direction_deg: 214.195
  chromosome:
  - fe54b04c3dbe4b2e5cd75c2d3a87be
  - 3314b04c3dbe4b2e5cd75c2d3a87be
  - 33124173648050386488027633a942
  dx_mm: -4.271896796941293
  dy_mm: -2.902635667384599
  yaw_deg: -3.175403018364886
  fitness: 20.37224175529393
  from_initial:
    dx_mm: -9.453590730577776
    dy_mm: -8.850363013604145
    yaw_deg: -2.7385161008844814
  swing_mm: 15.540554481112226
- kind: translation
  direction_deg: 144.999
  chromosome:
  - 7c2561784e1c0b907aec1ed60f547b
  dx_mm: -4.907024272700529
  dy_mm: 3.436057109402828
  yaw_deg: -1.979214513375956
  fitness: 7.042428667851188
  from_initial:
    dx_mm: -4.030111327261735
    dy_mm: 4.1544888668206825
    yaw_deg: -2.1858347612369426
  swing_mm: 11.142722658586047
- kind: translation
  direction_deg: 121.734
  chromosome:
  - 7931017a394f09140bfc1ee70f452b
  dx_mm: -4.3389511191213215
  dy_mm: 7.016032775015601
  yaw_deg: -3.467145651830887
  fitness: 5.672590457175077
  from_initial:
    dx_mm: -6.519086965935298
    dy_mm: 6.5783857074896215
    yaw_deg: -3.6114714242824566
  swing_mm: 11.942418891802866
- kind: translation
  direction_deg: 126.066
  chromosome:
  - 7c2462784d0c0a9168fc0ed60f578a
  dx_mm: -5.922760838451277
  dy_mm: 8.132387693372927
  yaw_deg: -4.559570283775113
  fitness: 5.493266862322044
  from_initial:
    dx_mm: -2.784065852839197
    dy_mm: 6.61519430124437
    yaw_deg: -3.8478786237648634
  swing_mm: 5.555159686732809
- kind: translation
  direction_deg: 119.83
  chromosome:
  - 7c2353777a3d6b9a4dfe0fe70f448d
  dx_mm: -5.873184250877426
  dy_mm: 10.242769399898812
  yaw_deg: -2.991481238627453
  fitness: 3.9143633794401644
  from_initial:
    dx_mm: -5.106878465869541
    dy_mm: 8.74436840332618
    yaw_deg: -2.9342098547721838
  swing_mm: 10.623652132020258
- kind: translation
  direction_deg: 115.939
  chromosome:
  - c568412c83e2b4d1a3b3c24101ab4d
  - ccd4bc77fd49afc71b8d9b6fcca0be
  dx_mm: -5.99282812435925
  dy_mm: 12.320405688872405
  yaw_deg: 0.7837368363881676
  fitness: 32.74544975636311
  from_initial:
    dx_mm: 4.606150357704243
    dy_mm: 19.953876786018014
    yaw_deg: 0.9489990223946732
  swing_mm: 29.496125731299156
- kind: translation
  direction_deg: 262.186
  chromosome:
  - 5b885467cd148bb362160796e5f9fc
  dx_mm: -2.9882662467281427
  dy_mm: -21.776357443712463
  yaw_deg: 3.0419707883512004
  fitness: 19.86043132015728
  from_initial:
    dx_mm: 23.961836279092466
    dy_mm: 5.500658071971076
    yaw_deg: 13.119854212774348
  swing_mm: 40.45361835727196
- kind: translation
  direction_deg: 260.951
  chromosome:
  - 5b897467cd1483b362160796e5f9fc
  dx_mm: -2.8513916079886332
  dy_mm: -17.90358251141636
  yaw_deg: 3.0137127990357295
  fitness: 30.73253308405869
  from_initial:
    dx_mm: 23.975978483247847
    dy_mm: 5.504168139695926
    yaw_deg: 13.12368465460632
  swing_mm: 40.75558355024494
- kind: translation
  direction_deg: 256.151
  chromosome:
  - 8aa31b393bd6c30febbb3ff1471a90
  - 8aa31fa77bd6d30266633582259631
  - 7c3d97287aadc8a603b13da226949c
  dx_mm: -3.0398738473283613
  dy_mm: -12.330641128251365
  yaw_deg: 2.4543168295844153
  fitness: 46.03617865836023
  from_initial:
    dx_mm: 1.46171852216391
    dy_mm: -5.984615110113715
    yaw_deg: -3.4732335830565537
  swing_mm: 31.270271041302713
- kind: translation
  direction_deg: 259.573
  chromosome:
  - 33ab403392417224905038e4cc02b2
  dx_mm: -2.094558139208035
  dy_mm: -11.38235760110578
  yaw_deg: -0.7272835091308496
  fitness: 35.8366972248292
  from_initial:
    dx_mm: -3.8509380350425553
    dy_mm: -18.693913781815354
    yaw_deg: -2.3132292939953474
  swing_mm: 49.78426152365213
- kind: translation
  direction_deg: 249.229
  chromosome:
  - 160792e5f9bb5b885667cd058bb862
  dx_mm: -3.357701930291917
  dy_mm: -8.85247621228404
  yaw_deg: -0.5719634354114499
  fitness: 25.20415241661354
  from_initial:
    dx_mm: -1.7635620661163023
    dy_mm: -6.610873705566619
    yaw_deg: -1.590965072446166
  swing_mm: 21.668051770598943
- kind: translation
  direction_deg: 241.77
  chromosome:
  - 7d6fa5fd2b9c080199f9a58ef55421
  dx_mm: -3.8890357452269004
  dy_mm: -7.244051437565705
  yaw_deg: -2.0720776223318884
  fitness: 19.07049606472386
  from_initial:
    dx_mm: -5.935119721625733
    dy_mm: -9.676390887699865
    yaw_deg: -3.4625274431083803
  swing_mm: 32.47323626637848
- kind: translation
  direction_deg: 238.777
  chromosome:
  - cf7d32abaac12062ce0cf1b6bbee65
  dx_mm: -3.4259977020746506
  dy_mm: -5.6518759071430065
  yaw_deg: 3.427880546203419
  fitness: 47.754497374674074
  from_initial:
    dx_mm: 6.748676867599608
    dy_mm: -6.492497945689247
    yaw_deg: 1.836014694399334
  swing_mm: 58.87489363202379
- kind: translation
  direction_deg: 227.06
  chromosome:
  - a4664c6f64d3b574311385c87c25b7
  dx_mm: -3.512249706834021
  dy_mm: -3.7743601455778926
  yaw_deg: 1.888491355272957
  fitness: 7.637733953259135
  from_initial:
    dx_mm: -4.986006750299189
    dy_mm: -3.933554176792679
    yaw_deg: 2.040504019533504
  swing_mm: 11.93594280398109
- kind: translation
  direction_deg: 130.551
  chromosome:
  - 67cc45a9b4a3160792e6e8fc59c856
  dx_mm: -3.2928932318213553
  dy_mm: 3.848487961247658
  yaw_deg: -4.008082502186706
  fitness: 10.784107526665789
  from_initial:
    dx_mm: -0.6888769439959296
    dy_mm: 7.886272572019219
    yaw_deg: -3.908956786921024
  swing_mm: 10.2742625475892
- kind: translation
  direction_deg: 117.652
  chromosome:
  - fb70c6795854e24d04ef608d947060
  dx_mm: -2.51960051677015
  dy_mm: 4.80897773911667
  yaw_deg: -3.829938950920583
  fitness: 3.6864742934706647
  from_initial:
    dx_mm: -1.1996384923028718
    dy_mm: 3.3406982674524413
    yaw_deg: -3.6614764916105593
  swing_mm: 10.624003641288695
- kind: translation
  direction_deg: 122.08
  chromosome:
  - fb70c6795854e24d04ef708d947060
  dx_mm: -3.9440361455374173
  dy_mm: 6.292119718371107
  yaw_deg: -4.5591598875362935
  fitness: 3.604152279354545
  from_initial:
    dx_mm: -2.38160660399835
    dy_mm: 4.647427735442814
    yaw_deg: -4.393609214062561
  swing_mm: 11.592997740654791
- kind: translation
  direction_deg: 102.383
  chromosome:
  - 7b2463777d4c0a9c0eee1ee70f447e
  dx_mm: -2.192752240891231
  dy_mm: 9.987549917535594
  yaw_deg: -2.2516850597357165
  fitness: 5.989317707010556
  from_initial:
    dx_mm: -1.1214929373019065
    dy_mm: 6.506010253545749
    yaw_deg: -2.2183310629357735
  swing_mm: 9.434983194192922
- kind: translation
  direction_deg: 104.467
  chromosome:
  - 149a25d741595b587ded5d27956d0f
  dx_mm: -2.9259283129075975
  dy_mm: 11.340575140478595
  yaw_deg: -2.9771448993236493
  fitness: 5.11602037988747
  from_initial:
    dx_mm: -2.3144767036323746
    dy_mm: 10.371768421813583
    yaw_deg: -2.74332620283823
  swing_mm: 7.43201314145838
- kind: translation
  direction_deg: 104.457
  chromosome:
  - 9029736bb96eb4bee6fca9475aaace
  dx_mm: -3.8204568067008644
  dy_mm: 14.818206067172163
  yaw_deg: -3.2341440790051
  fitness: 10.30920379605693
  from_initial:
    dx_mm: -6.459822679839574
    dy_mm: 18.796444618139354
    yaw_deg: -4.902768044729976
  swing_mm: 10.376580218280397
- kind: translation
  direction_deg: 99.91
  chromosome:
  - 752a0cadd3a92ea2ea3e82ab148573
  - 5c9c483cdeda3842ea908bab00a6ef
  dx_mm: -3.347303728672168
  dy_mm: 19.160355293705123
  yaw_deg: -5.307060918757175
  fitness: 30.193579955715574
  from_initial:
    dx_mm: -2.3506885749637445
    dy_mm: 20.407058006040526
    yaw_deg: -7.439720627755369
  swing_mm: 25.45051098751731
- kind: translation
  direction_deg: 100.627
  chromosome:
  - 752a4cadd3a92ea2ea3e82ab148573
  - 5c9cc83cdeda3842ea908bab00a7ef
  dx_mm: -3.9407928742239267
  dy_mm: 21.003593019469996
  yaw_deg: -6.01321000679812
  fitness: 31.28882451041144
  from_initial:
    dx_mm: -5.067825537344682
    dy_mm: 23.4395558950935
    yaw_deg: -8.263804133046404
  swing_mm: 27.324144764614434
- kind: translation
  direction_deg: 264.431
  chromosome:
  - 5b885467cd148b3362160796e5f9fc
  dx_mm: -1.4830211372967517
  dy_mm: -15.210625990887321
  yaw_deg: 2.888158759439279
  fitness: 35.23405569894719
  from_initial:
    dx_mm: 23.976475593983004
    dy_mm: 5.504303203470914
    yaw_deg: 13.123828615947133
  swing_mm: 43.77578609420272
- kind: translation
  direction_deg: 264.619
  chromosome:
  - 160792e5f9bb5b885667cd058bb762
  dx_mm: -0.77486095131422
  dy_mm: -8.22614231796533
  yaw_deg: -0.5031385083872153
  fitness: 22.263212865215586
  from_initial:
    dx_mm: 1.1996536123449135
    dy_mm: -6.37132826110323
    yaw_deg: -1.4439642842732356
  swing_mm: 19.258875805708655
- kind: translation
  direction_deg: 251.171
  chromosome:
  - 0b448d8c346487fa3f2c9b3fee1f97
  dx_mm: -1.8160328323074775
  dy_mm: -5.325816600365914
  yaw_deg: -2.824199659455736
  fitness: 8.002115145817058
  from_initial:
    dx_mm: -2.50292649927213
    dy_mm: -5.7761312011373755
    yaw_deg: -3.1280319308104714
  swing_mm: 14.900833417210668
- kind: translation
  direction_deg: 103.657
  chromosome:
  - 83cc9bf0a99202f15af66d9777b1c3
  dx_mm: -1.3788959208284264
  dy_mm: 5.675102464641501
  yaw_deg: -0.06195781642823099
  fitness: 11.306620944139965
  from_initial:
    dx_mm: -1.1635827265307606
    dy_mm: 4.558326394516373
    yaw_deg: -0.2039040472560195
  swing_mm: 10.372281723517746
- kind: translation
  direction_deg: 97.627
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -0.8803998759683752
  dy_mm: 6.574270886836096
  yaw_deg: 0.1330094225363456
  fitness: 7.366047757823493
  from_initial:
    dx_mm: -0.913896074621462
    dy_mm: 7.448947227009079
    yaw_deg: -0.2709237592190504
  swing_mm: 5.961848672225348
- kind: translation
  direction_deg: 100.064
  chromosome:
  - 83db8cf0aa9503e149f66e8787b1e6
  dx_mm: -1.4217549521444957
  dy_mm: 8.0108376970191
  yaw_deg: 0.03369350906243837
  fitness: 8.156967164604048
  from_initial:
    dx_mm: -1.9591347694061056
    dy_mm: 7.9381529414761385
    yaw_deg: 0.024515817824061086
  swing_mm: 8.823827199264032
- kind: translation
  direction_deg: 92.431
  chromosome:
  - a29178d200c6814ac87ffc6641d2b3
  dx_mm: -0.4984654585310239
  dy_mm: 11.740451021768811
  yaw_deg: -5.10588363690816
  fitness: 7.158913770765966
  from_initial:
    dx_mm: -0.5699399121493519
    dy_mm: 12.149914573544686
    yaw_deg: -6.476765989658758
  swing_mm: 9.439980747669718
- kind: translation
  direction_deg: 91.253
  chromosome:
  - 0476984b450a9644426f558e354421
  dx_mm: -0.2778888155468003
  dy_mm: 12.702031256643657
  yaw_deg: -2.4111505307156875
  fitness: 9.227027447483493
  from_initial:
    dx_mm: 0.24587981683282117
    dy_mm: 13.962669081782009
    yaw_deg: -1.95230482947466
  swing_mm: 8.01644007841936
- kind: translation
  direction_deg: 96.264
  chromosome:
  - fd1abd0f167d7c3364883e3c099268
  - 63315e38dfdc550bfd1dea4ef0daea
  dx_mm: -1.7106366471631858
  dy_mm: 15.584062496228274
  yaw_deg: 8.78447519687529
  fitness: 19.406946141307483
  from_initial:
    dx_mm: 2.74226087825159
    dy_mm: 18.64304860638149
    yaw_deg: 9.53552520902131
  swing_mm: 18.69519341087976
- kind: translation
  direction_deg: 91.8
  chromosome:
  - 90a9736bb92eb4bee6fc89475aabce
  dx_mm: -0.5407046814686072
  dy_mm: 17.209938427972403
  yaw_deg: -2.9905152755241198
  fitness: 10.79480826061649
  from_initial:
    dx_mm: -2.6088809213566084
    dy_mm: 20.68226574686904
    yaw_deg: -4.377375426511616
  swing_mm: 9.382540854161697
- kind: translation
  direction_deg: 94.308
  chromosome:
  - 7c2562784e1c0b907aec1ed60f547b
  - e52a61a36ebf4f8b1d41cb93c7c98a
  dx_mm: -1.4069417418147951
  dy_mm: 18.67777234941419
  yaw_deg: -0.3093741084820146
  fitness: 20.76564104866481
  from_initial:
    dx_mm: 3.3145473791338644
    dy_mm: 21.69292899233277
    yaw_deg: -0.4194885673113667
  swing_mm: 18.205710419579905
- kind: translation
  direction_deg: 273.45
  chromosome:
  - 3a7f3f453f9e8aa31f3a1bd6c34e89
  - 3a7f3b051f9e8aa33f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 0.8316355445249957
  dy_mm: -13.795463086473923
  yaw_deg: 1.0089026484384402
  fitness: 31.0090543334391
  from_initial:
    dx_mm: -5.311941208884554
    dy_mm: -15.011836832208493
    yaw_deg: 1.6700879218613582
  swing_mm: 27.416437322954792
- kind: translation
  direction_deg: 277.454
  chromosome:
  - 170712e5f9fb5b877677cd058bb762
  dx_mm: 1.2445011251463192
  dy_mm: -9.5124567823574
  yaw_deg: 0.5126581590823576
  fitness: 18.330327343725145
  from_initial:
    dx_mm: 7.0298160043276985
    dy_mm: -3.0026447537130823
    yaw_deg: -0.94674263130512
  swing_mm: 18.776670144938574
- kind: translation
  direction_deg: 76.899
  chromosome:
  - 849b98f0bb8101e118e563f18884b1
  dx_mm: 1.1523047122992562
  dy_mm: 4.9511981426324105
  yaw_deg: 0.6887566983638997
  fitness: 6.2912146507019635
  from_initial:
    dx_mm: 0.8008562158295044
    dy_mm: 4.53589753897297
    yaw_deg: 0.5065331242765355
  swing_mm: 7.900792870051965
- kind: translation
  direction_deg: 86.042
  chromosome:
  - 0f557c7c3453684e1c099068fc1ed6
  dx_mm: 0.5077120939437091
  dy_mm: 7.33814512412326
  yaw_deg: 0.11674162992912535
  fitness: 9.709961233232532
  from_initial:
    dx_mm: 8.426170958906146
    dy_mm: 4.821783828283539
    yaw_deg: -1.1131210710250694
  swing_mm: 45.267406102377706
- kind: translation
  direction_deg: 81.99
  chromosome:
  - 5d6f96cc2d5b560398ecad3e2c79ca
  dx_mm: 1.1494646609857089
  dy_mm: 8.168703329989789
  yaw_deg: 0.6381820782783291
  fitness: 14.982752768571
  from_initial:
    dx_mm: -0.9539222068889814
    dy_mm: 16.126248513658794
    yaw_deg: -0.33726007626796023
  swing_mm: 13.149366078526278
- kind: translation
  direction_deg: 83.411
  chromosome:
  - 0f558b7c2463784e1e0b9068fc1dd6
  dx_mm: 1.5526823640647183
  dy_mm: 13.442034160312835
  yaw_deg: -0.7334504716171522
  fitness: 7.3819144751428185
  from_initial:
    dx_mm: 9.580489397477347
    dy_mm: 10.218194667969582
    yaw_deg: -3.0908496178531353
  swing_mm: 43.473180293379414
- kind: translation
  direction_deg: 288.957
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86771c31333367e205
  dx_mm: 3.9710026605650954
  dy_mm: -11.560646161615129
  yaw_deg: -1.6030967853257079
  fitness: 39.56029544340992
  from_initial:
    dx_mm: 9.402050677156653
    dy_mm: -8.530607282956996
    yaw_deg: -3.1404493163966083
  swing_mm: 32.02420255659088
- kind: translation
  direction_deg: 283.676
  chromosome:
  - 160792e5f9eb5b885667cd058bf762
  dx_mm: 2.3779789917669634
  dy_mm: -9.772584647471625
  yaw_deg: -0.27695356641582247
  fitness: 18.375472620670234
  from_initial:
    dx_mm: 0.03856411393551355
    dy_mm: -3.0964602301727235
    yaw_deg: -0.8855270854657766
  swing_mm: 22.49469339569735
- kind: translation
  direction_deg: 47.219
  chromosome:
  - f0ba7201e018f465828885c383dcac
  dx_mm: 3.5813589595415065
  dy_mm: 3.870156052894576
  yaw_deg: -0.7926041466470519
  fitness: 25.426112886683107
  from_initial:
    dx_mm: -2.1378301773977153
    dy_mm: 9.041274726334567
    yaw_deg: 3.904720645418893
  swing_mm: 24.25123523149857
- kind: translation
  direction_deg: 61.566
  chromosome:
  - fd0e350f567d7c3364884e3c198268
  dx_mm: 2.5143135404705537
  dy_mm: 4.643618149985226
  yaw_deg: 0.8833045341001722
  fitness: 2.7377916078587266
  from_initial:
    dx_mm: 3.7401761744823783
    dy_mm: 3.5686447608744247
    yaw_deg: 0.5782931778329984
  swing_mm: 9.356277462934226
- kind: translation
  direction_deg: 61.453
  chromosome:
  - fe1fc70d4d8d7c2453777a3c099a3d
  dx_mm: 3.7067581265428835
  dy_mm: 6.8137885840555725
  yaw_deg: 2.005152797383487
  fitness: 4.841205747703204
  from_initial:
    dx_mm: 5.472093143497062
    dy_mm: 6.813742791551946
    yaw_deg: 2.254419771841916
  swing_mm: 7.314386902972768
- kind: translation
  direction_deg: 67.783
  chromosome:
  - fe1fc70d4f8d7c2453777a3c099a3d
  dx_mm: 3.3558320037380582
  dy_mm: 8.216101228457006
  yaw_deg: 1.9621174578567282
  fitness: 2.1123174756845557
  from_initial:
    dx_mm: 5.228476789957626
    dy_mm: 7.687682422487592
    yaw_deg: 2.3820172959841246
  swing_mm: 6.334770177326581
- kind: translation
  direction_deg: 77.719
  chromosome:
  - 7d6fa5bd2b9c080199f9ad3f2c3bd0
  dx_mm: 2.475808019885583
  dy_mm: 11.373471254453822
  yaw_deg: 2.5644434398950446
  fitness: 10.469678913379186
  from_initial:
    dx_mm: -0.08884777291399526
    dy_mm: 18.554090410532858
    yaw_deg: 1.7942014092486873
  swing_mm: 9.745011361022575
- kind: translation
  direction_deg: 81.553
  chromosome:
  - 90a9736b992ec4bee6fc89475aabce
  dx_mm: 2.1605575983797407
  dy_mm: 14.549357747225283
  yaw_deg: -0.850359959395033
  fitness: 9.157609956350317
  from_initial:
    dx_mm: 1.0872303763083744
    dy_mm: 14.25426576463392
    yaw_deg: -1.8385489994808146
  swing_mm: 8.564886542064162
- kind: translation
  direction_deg: 80.914
  chromosome:
  - 9129736bb96eb4bfe6fca9077aa2ce
  dx_mm: 2.7470560133626707
  dy_mm: 17.176770338123834
  yaw_deg: -0.5948278869409118
  fitness: 15.507648465083493
  from_initial:
    dx_mm: 3.326729283423034
    dy_mm: 13.482785374471211
    yaw_deg: -1.1124374682509086
  swing_mm: 15.219873697127356
- kind: translation
  direction_deg: 82.461
  chromosome:
  - 39f263491a925424c00a7697ea8874
  dx_mm: 2.4263517124585405
  dy_mm: 18.333481078158037
  yaw_deg: 0.7063584613600544
  fitness: 32.27553718205062
  from_initial:
    dx_mm: 12.778685552903362
    dy_mm: 16.95421341123254
    yaw_deg: 0.6716686330253645
  swing_mm: 45.00077593583217
- kind: translation
  direction_deg: 293.767
  chromosome:
  - 0b3d40ec6b5dcb03946c1e1d22ffe2
  dx_mm: 4.073812779420493
  dy_mm: -9.251119518969297
  yaw_deg: -5.543278851663391
  fitness: 29.922259629729496
  from_initial:
    dx_mm: -3.5911211620418904
    dy_mm: 2.1948431148390384
    yaw_deg: -5.826003959799281
  swing_mm: 28.53402774284346
- kind: translation
  direction_deg: 308.867
  chromosome:
  - 01e119f76e8787b1e283db9df57ce6
  - ebe121e788823cf33060f47b755de0
  dx_mm: 4.720835237810041
  dy_mm: -5.857499569004074
  yaw_deg: -1.8820006438854207
  fitness: 28.449143664231446
  from_initial:
    dx_mm: 9.367054141110406
    dy_mm: -1.9221760398824883
    yaw_deg: -2.514270749330707
  swing_mm: 36.21607952788279
- kind: translation
  direction_deg: 352.398
  chromosome:
  - c4ef8f5e052bb3f834f4630e3f61de
  - 847f8f5e052b9c22bbe9153329f85c
  - 7643169aa99d9c23ffeb35302cf86d
  dx_mm: 5.432457102976048
  dy_mm: -0.7250344444576113
  yaw_deg: 10.338509680269288
  fitness: 13.028722618639193
  from_initial:
    dx_mm: -2.9715188380231523
    dy_mm: -6.510036494573844
    yaw_deg: 12.84003979166041
  swing_mm: 16.599129047897982
- kind: translation
  direction_deg: 7.765
  chromosome:
  - 0f54797a2462884e1d0a9178fe0ed5
  dx_mm: 5.547654098068293
  dy_mm: 0.7564404442716035
  yaw_deg: -1.4568681801918422
  fitness: 57.06826803871716
  from_initial:
    dx_mm: 16.67351837937814
    dy_mm: 16.964333663129295
    yaw_deg: -3.4400027855644333
  swing_mm: 55.6989809061255
- kind: translation
  direction_deg: 32.011
  chromosome:
  - 0376984b450a9644436f558ef5540d
  dx_mm: 4.764266011786261
  dy_mm: 2.9782619106558528
  yaw_deg: 1.5066342464387517
  fitness: 21.300010167384215
  from_initial:
    dx_mm: 6.937474770846818
    dy_mm: 2.4509629157156185
    yaw_deg: 1.3551857618211283
  swing_mm: 24.3042196011767
- kind: translation
  direction_deg: 46.581
  chromosome:
  - fd0ee50f547a7c3462694e1e09a178
  dx_mm: 4.698717396366243
  dy_mm: 4.96543890488071
  yaw_deg: -0.08217460829997417
  fitness: 6.218200337100585
  from_initial:
    dx_mm: 4.663396698760745
    dy_mm: 4.709041417602709
    yaw_deg: -0.2614009792273474
  swing_mm: 7.999630527534357
- kind: translation
  direction_deg: 53.285
  chromosome:
  - fe1fc71d4f8d742453777a3c099a3d
  dx_mm: 5.405175567286607
  dy_mm: 7.247663613220844
  yaw_deg: 3.068468508415215
  fitness: 4.334872878929987
  from_initial:
    dx_mm: 6.557432519634803
    dy_mm: 7.011961282178222
    yaw_deg: 3.32138999290571
  swing_mm: 3.5929880715354883
- kind: translation
  direction_deg: 54.516
  chromosome:
  - ed1ec60f45797c1258c3842f035340
  dx_mm: 5.923508726157561
  dy_mm: 8.309434136776918
  yaw_deg: -0.22085534195337808
  fitness: 6.105391144621123
  from_initial:
    dx_mm: 9.098403234085424
    dy_mm: 10.601623958637328
    yaw_deg: -0.1676481617426209
  swing_mm: 7.4038386929865965
- kind: translation
  direction_deg: 68.691
  chromosome:
  - fc1fd30d55536a20c17b2e320082ff
  dx_mm: 4.353488547378447
  dy_mm: 11.161045989419833
  yaw_deg: 2.2314849663596723
  fitness: 8.193564052866659
  from_initial:
    dx_mm: 6.603786004813399
    dy_mm: 11.486504207145446
    yaw_deg: 2.6550390928759997
  swing_mm: 7.985698003683381
- kind: translation
  direction_deg: 76.086
  chromosome:
  - 85c6b086cffef0bad403e118f6ebf5
  dx_mm: 5.267502025820022
  dy_mm: 21.262828297803207
  yaw_deg: 4.799532765607548
  fitness: 25.859663858249725
  from_initial:
    dx_mm: 7.875479111570437
    dy_mm: -5.314628415746085
    yaw_deg: 3.6659202576429553
  swing_mm: 50.57072460075131
- kind: translation
  direction_deg: 77.836
  chromosome:
  - 85c7b086cffef0bad403e118f6ebf5
  dx_mm: 4.86774787569349
  dy_mm: 22.58362475545055
  yaw_deg: 5.5098066535665495
  fitness: 25.281251096578533
  from_initial:
    dx_mm: 7.8756226179000475
    dy_mm: -5.314550741238247
    yaw_deg: 3.6659087251998
  swing_mm: 50.57073330445409
- kind: translation
  direction_deg: 319.631
  chromosome:
  - b3c333c5dfbf9d6a16a818f5ea113a
  dx_mm: 7.855474652106662
  dy_mm: -6.678244229455609
  yaw_deg: -0.982656085148636
  fitness: 5.709473833987345
  from_initial:
    dx_mm: 9.268249263482184
    dy_mm: -9.079755545779124
    yaw_deg: -1.6496712787653438
  swing_mm: 8.778303240760788
- kind: translation
  direction_deg: 330.595
  chromosome:
  - c568c12c83e2b4d1a3b3c24101ab4d
  - ccd4bc77fd49afc71b8d9b1d22ffa2
  dx_mm: 7.333917817349292
  dy_mm: -4.133338644247974
  yaw_deg: 5.563940225979607
  fitness: 24.550984210047094
  from_initial:
    dx_mm: 5.381441345769362
    dy_mm: 1.240629481377749
    yaw_deg: 4.7739690143632645
  swing_mm: 21.81460451539733
- kind: translation
  direction_deg: 336.792
  chromosome:
  - 712a0cadd3ad2ea266633d82259610
  - 7c3d97297aade0a601b13da226949c
  dx_mm: 7.68872022280272
  dy_mm: -3.296612292182986
  yaw_deg: -3.5587033062942837
  fitness: 15.300635541227415
  from_initial:
    dx_mm: 19.16221956335896
    dy_mm: 8.177000779495728
    yaw_deg: -7.950104836727763
  swing_mm: 41.36870326456745
- kind: translation
  direction_deg: 350.205
  chromosome:
  - f65e8787b1e184cb1cf0ab8503f21a
  dx_mm: 6.397912774092658
  dy_mm: -1.104553475320403
  yaw_deg: 2.191236454856726
  fitness: 7.315803802981527
  from_initial:
    dx_mm: 6.217298681926613
    dy_mm: 0.0616785545659906
    yaw_deg: 2.3750063057589257
  swing_mm: 9.957555112677152
- kind: translation
  direction_deg: 8.748
  chromosome:
  - a738941009ad1f4c2bdce38a64aa91
  dx_mm: 7.435230395132731
  dy_mm: 1.1441874425987428
  yaw_deg: 0.10770888768537779
  fitness: 17.91296362012701
  from_initial:
    dx_mm: 13.253695795571982
    dy_mm: 12.73654279927729
    yaw_deg: 6.723942612971225
  swing_mm: 21.744835795959084
- kind: translation
  direction_deg: 22.455
  chromosome:
  - b66f7788b1e283cb8df09a8303e149
  dx_mm: 7.183618187112394
  dy_mm: 2.9690001405065782
  yaw_deg: 2.384564490676044
  fitness: 4.757952612268241
  from_initial:
    dx_mm: 5.881088595943196
    dy_mm: 2.163564917115049
    yaw_deg: 2.4266957603856074
  swing_mm: 5.510724841100242
- kind: translation
  direction_deg: 40.471
  chromosome:
  - c49a0abcf335d8a469755de0b0e07d
  - c5a8c43cf63068a5a9755de0b9e07c
  dx_mm: 7.498587403257435
  dy_mm: 6.397904707513501
  yaw_deg: 0.9044481340218289
  fitness: 22.652000649004925
  from_initial:
    dx_mm: 23.652675481178196
    dy_mm: 6.892245812669796
    yaw_deg: -0.29847579971338145
  swing_mm: 17.48283769381512
- kind: translation
  direction_deg: 49.598
  chromosome:
  - f5ebe581c6b086cefef0bad403e11a
  dx_mm: 6.862946575507991
  dy_mm: 8.063274760531279
  yaw_deg: 2.7128228971023045
  fitness: 3.173113809999362
  from_initial:
    dx_mm: 5.572324385100583
    dy_mm: 6.5951223526639104
    yaw_deg: 2.4707791632950604
  swing_mm: 3.0292536704629303
- kind: translation
  direction_deg: 59.537
  chromosome:
  - 4b45189536416f556db54413036698
  dx_mm: 6.618886716622505
  dy_mm: 11.2534452890086
  yaw_deg: 2.7509277449887484
  fitness: 9.967371841684274
  from_initial:
    dx_mm: 13.891419742656362
    dy_mm: 14.675471964499026
    yaw_deg: 4.450608527735302
  swing_mm: 9.660862381702787
- kind: translation
  direction_deg: 295.951
  chromosome:
  - 5b588efe3d17956d7d086b26d84159
  dx_mm: 8.856693220201183
  dy_mm: -18.198418898547914
  yaw_deg: -0.037768394232760794
  fitness: 7.353970449788392
  from_initial:
    dx_mm: 5.781898986366616
    dy_mm: -12.651726352416336
    yaw_deg: -0.9879357635679293
  swing_mm: 7.316721893940086
- kind: translation
  direction_deg: 308.357
  chromosome:
  - 5dc10d36920764096f147f7f480b48
  - 5dd90d54969568096dc617ff480b6a
  dx_mm: 8.546447325716667
  dy_mm: -10.79965384503295
  yaw_deg: 7.981617343699691
  fitness: 16.854454528380042
  from_initial:
    dx_mm: 6.330083865258412
    dy_mm: -5.087393956309743
    yaw_deg: 7.65569587883318
  swing_mm: 10.992143748568976
- kind: translation
  direction_deg: 355.631
  chromosome:
  - a33c9410099d1f4c2bdce38a64aa91
  dx_mm: 9.56781028934452
  dy_mm: -0.731068341517065
  yaw_deg: -0.6734659063547158
  fitness: 15.71064836592068
  from_initial:
    dx_mm: 11.866998107197269
    dy_mm: 15.740245318949794
    yaw_deg: 7.383499197941913
  swing_mm: 21.081633422654363
- kind: translation
  direction_deg: 8.279
  chromosome:
  - f5ef8787b1e283c99dd0aa8402e12b
  dx_mm: 8.825503133903766
  dy_mm: 1.2842252863871497
  yaw_deg: 3.459634818224346
  fitness: 5.053286244703564
  from_initial:
    dx_mm: 8.522836813834557
    dy_mm: 1.8470951891116358
    yaw_deg: 3.531000104381074
  swing_mm: 13.342345477536433
- kind: translation
  direction_deg: 12.515
  chromosome:
  - 1dbaff86ac2b5c9d596b9e9f109f32
  dx_mm: 9.057813333128703
  dy_mm: 2.0106078898721433
  yaw_deg: 6.627626942242728
  fitness: 4.208277422176481
  from_initial:
    dx_mm: 6.226038899894827
    dy_mm: 2.437597133075905
    yaw_deg: 6.142729497686185
  swing_mm: 12.775034365262783
- kind: translation
  direction_deg: 27.422
  chromosome:
  - f563e19885b784db9cf1bb8101e118
  dx_mm: 9.045982324174554
  dy_mm: 4.693447778834382
  yaw_deg: 3.1139190562219285
  fitness: 3.640620493065068
  from_initial:
    dx_mm: 9.041658742515374
    dy_mm: 3.4597332467520814
    yaw_deg: 2.805798902368269
  swing_mm: 6.437566129391124
- kind: translation
  direction_deg: 38.115
  chromosome:
  - a738941009ad1f4c2cdce38a64aa91
  - d471459a6c3d0eea437277e6636f0f
  dx_mm: 9.005879159730629
  dy_mm: 7.0653079703686785
  yaw_deg: 1.1526218260465553
  fitness: 75.1753570717074
  from_initial:
    dx_mm: 8.491693477420714
    dy_mm: 36.658529737698345
    yaw_deg: 7.184132551168116
  swing_mm: 59.287388274104806
- kind: translation
  direction_deg: 330.944
  chromosome:
  - 5dc10d76820764096f1c7f7f480b48
  - 5dd90d54979568096dc617ff480b6a
  dx_mm: 11.138372406040961
  dy_mm: -6.188232140104709
  yaw_deg: 3.3940817139650274
  fitness: 8.895433019694433
  from_initial:
    dx_mm: 10.103984125539696
    dy_mm: -7.203157799138789
    yaw_deg: 2.798421740159171
  swing_mm: 5.817123233739307
- kind: translation
  direction_deg: 346.076
  chromosome:
  - 3ce2b6e4d53b744cfd98b5ffc598c8
  - 3ce15038a769755dc0b8e47fc598c8
  dx_mm: 11.738105359620501
  dy_mm: -2.910162706795756
  yaw_deg: -0.5472553255049851
  fitness: 11.508878767554844
  from_initial:
    dx_mm: 14.918797605264965
    dy_mm: 1.3460516212674496
    yaw_deg: -0.9541768131189358
  swing_mm: 24.92019934492609
- kind: translation
  direction_deg: 9.546
  chromosome:
  - f5ef8787b1e283c99df0a88402e12a
  dx_mm: 10.121323715713814
  dy_mm: 1.7020691135890815
  yaw_deg: 4.281545874613709
  fitness: 5.322084668604347
  from_initial:
    dx_mm: 8.488659824652082
    dy_mm: 2.174949098608079
    yaw_deg: 3.698884650341118
  swing_mm: 7.222530387290299
- kind: translation
  direction_deg: 16.979
  chromosome:
  - f6ebe585c6b086cffef0bad403e11a
  dx_mm: 10.313561205994793
  dy_mm: 3.1491200818111276
  yaw_deg: 4.454268479120212
  fitness: 5.258177052017171
  from_initial:
    dx_mm: 9.881130490548003
    dy_mm: 1.3053859480667538
    yaw_deg: 4.038499769562094
  swing_mm: 10.69697855562375
- kind: translation
  direction_deg: 29.161
  chromosome:
  - ed79fc5b885027ed058bbf62160792
  dx_mm: 10.799993922537288
  dy_mm: 6.026385978323564
  yaw_deg: 4.3554927219800055
  fitness: 7.1225493314752555
  from_initial:
    dx_mm: 8.135535001656086
    dy_mm: 7.110027110488247
    yaw_deg: 2.7002567022146526
  swing_mm: 13.762503448624054
- kind: translation
  direction_deg: 39.833
  chromosome:
  - 86b0adb2def8f0aa9001e27dfe1ee2
  dx_mm: 11.21968171668063
  dy_mm: 9.358729418500904
  yaw_deg: 5.371818940394769
  fitness: 50.893315877431725
  from_initial:
    dx_mm: 16.83577231510536
    dy_mm: 4.618816648979135
    yaw_deg: 4.7833406740940525
  swing_mm: 70.14234665213257
- kind: translation
  direction_deg: 43.791
  chromosome:
  - a4a77027bea6e985db6a928202a2d8
  dx_mm: 11.159108109141844
  dy_mm: 10.697910193614943
  yaw_deg: 5.384123851888303
  fitness: 7.172755915486397
  from_initial:
    dx_mm: 13.852414483298277
    dy_mm: 11.053380412431618
    yaw_deg: 6.376713839057267
  swing_mm: 4.803924972873854
- kind: translation
  direction_deg: 53.655
  chromosome:
  - 87b1e2c3cb95f0ab8301e119f66e87
  dx_mm: 11.097807639643223
  dy_mm: 15.08305372009647
  yaw_deg: 0.08266538483695762
  fitness: 28.984895679806677
  from_initial:
    dx_mm: -10.737642161998961
    dy_mm: 12.452315831108281
    yaw_deg: 4.8265387746597925
  swing_mm: 58.97301509487436
- kind: translation
  direction_deg: 329.781
  chromosome:
  - 19170bf9f86d764bac981fb8a67fa9
  dx_mm: 13.875941022177406
  dy_mm: -8.082040594430476
  yaw_deg: -2.5454967713525716
  fitness: 13.441447421039399
  from_initial:
    dx_mm: 7.735318153516346
    dy_mm: -2.2643485335688154
    yaw_deg: -4.2964923120042995
  swing_mm: 24.454312526786335
- kind: translation
  direction_deg: 332.034
  chromosome:
  - 748eae8b9bbb94616ca1337d61e415
  - d2428cce0dbb86771c31333367e205
  dx_mm: 12.927641027754735
  dy_mm: -6.863987033537975
  yaw_deg: -4.241505026552666
  fitness: 28.808206345640606
  from_initial:
    dx_mm: 13.336220672496992
    dy_mm: -9.539772332851085
    yaw_deg: -5.77077386071884
  swing_mm: 25.784330851204935
- kind: translation
  direction_deg: 7.431
  chromosome:
  - da6e2c80952fa9eb54ef7efe86a998
  dx_mm: 13.327182399551468
  dy_mm: 1.7383058670669231
  yaw_deg: 4.147688331476411
  fitness: 11.3798631340576
  from_initial:
    dx_mm: 17.208038801234224
    dy_mm: -2.6531160355251435
    yaw_deg: 4.309368181210116
  swing_mm: 14.072593167625396
- kind: translation
  direction_deg: 16.535
  chromosome:
  - dca13fbbe3a314f4a91196c3d5e23f
  dx_mm: 12.026150152864453
  dy_mm: 3.570307612526549
  yaw_deg: 0.2028708206095724
  fitness: 60.220006851722204
  from_initial:
    dx_mm: -1.721233892249784
    dy_mm: -7.569202148587535
    yaw_deg: 4.88920904730172
  swing_mm: 49.55079217193831
- kind: translation
  direction_deg: 20.275
  chromosome:
  - 4b90618885b384db9cf0bb8101e118
  dx_mm: 13.226155006296743
  dy_mm: 4.8858672232587494
  yaw_deg: 4.25590662739769
  fitness: 4.771070719931758
  from_initial:
    dx_mm: 10.253475453541174
    dy_mm: 4.492763047156702
    yaw_deg: 3.662096936798268
  swing_mm: 11.23647609646749
- kind: translation
  direction_deg: 27.456
  chromosome:
  - e579fc5b885627ed058bb762160792
  dx_mm: 12.623148279982532
  dy_mm: 6.558975507456103
  yaw_deg: 5.747306219134108
  fitness: 6.150823700942562
  from_initial:
    dx_mm: 9.75759924295173
    dy_mm: 5.841952973400033
    yaw_deg: 5.501137196637834
  swing_mm: 11.695450899531622
- kind: translation
  direction_deg: 47.491
  chromosome:
  - c49a0a3cf235d8a469755de0a0e07d
  - c588c43cf23068a529755de0b9e07c
  dx_mm: 13.956740185495816
  dy_mm: 15.2264210743336
  yaw_deg: 9.014984996077397
  fitness: 3.8624458915244517
  from_initial:
    dx_mm: 8.140381575355649
    dy_mm: 13.32670445437245
    yaw_deg: 7.638027327620585
  swing_mm: 6.20748617649989
- kind: translation
  direction_deg: 60.333
  chromosome:
  - 2b15f56e6f8d2a86d9ef0e2062b819
  - 341f3bf04f8d2a86dbff053e032d59
  - cf7842bb635c77df51f5b0ae44409a
  dx_mm: 13.287923396350903
  dy_mm: 23.327426845410518
  yaw_deg: 2.331287084216599
  fitness: 23.243102406715046
  from_initial:
    dx_mm: 9.768344385977137
    dy_mm: 25.366996580133005
    yaw_deg: 1.5911260539617542
  swing_mm: 18.70475545383269
- kind: translation
  direction_deg: 341.753
  chromosome:
  - 748eae8b9bbb90616ca1237d61a415
  - d26a8cce0cbb86771c31333367e205
  dx_mm: 15.560460451841553
  dy_mm: -5.130152286980317
  yaw_deg: -3.216608037458267
  fitness: 32.26342334650187
  from_initial:
    dx_mm: 14.213715779773116
    dy_mm: -8.182980020485218
    yaw_deg: -3.114669777325864
  swing_mm: 27.602771131954416
- kind: translation
  direction_deg: 4.811
  chromosome:
  - f5ef8787b1e283c99df0aa8402e129
  dx_mm: 14.777748076651804
  dy_mm: 1.2437388400109135
  yaw_deg: 6.369168404557243
  fitness: 4.4689744661565625
  from_initial:
    dx_mm: 11.261016043098122
    dy_mm: 1.44870886626888
    yaw_deg: 6.06206622029598
  swing_mm: 8.807173113046955
- kind: translation
  direction_deg: 330.861
  chromosome:
  - 712a0cadd3ad2ea266633582259611
  - 7c3d97297aade0a603b13da226949c
  dx_mm: 16.133227498263558
  dy_mm: -8.994193798315315
  yaw_deg: -1.0109450778177145
  fitness: 24.685831683281698
  from_initial:
    dx_mm: 29.772043508628716
    dy_mm: 2.947019214086174
    yaw_deg: -6.869871658609028
  swing_mm: 36.292227588382595
- kind: translation
  direction_deg: 350.366
  chromosome:
  - 080199fcad3f2c3bd07d6fa7be2b8c
  dx_mm: 16.766204879308884
  dy_mm: -2.845901615712
  yaw_deg: -1.7919216993492213
  fitness: 13.075681720705392
  from_initial:
    dx_mm: 4.152515245243326
    dy_mm: 4.605814119251855
    yaw_deg: -1.811464958579017
  swing_mm: 27.126771992755245
- kind: translation
  direction_deg: 343.584
  chromosome:
  - 080199fcad3f2c3bd07d6da7be2b8d
  dx_mm: 19.56514343775651
  dy_mm: -5.764143907702119
  yaw_deg: -3.3091332168987275
  fitness: 15.032325906739839
  from_initial:
    dx_mm: 9.080647481566821
    dy_mm: 3.519365722117857
    yaw_deg: -2.9623503814966146
  swing_mm: 22.653255852757873
- kind: translation
  direction_deg: 351.212
  chromosome:
  - 2be0f927dd3f804c0bb0f650cfd464
  - 546e2ccc7c1d38cf8969905f87b927
  - 536a2c972e1ce19ec84a88db86b806
  dx_mm: 18.163342523805255
  dy_mm: -2.8077918264803596
  yaw_deg: 1.3786388118262534
  fitness: 34.23114644960895
  from_initial:
    dx_mm: 19.097598736201366
    dy_mm: 2.14414442604584
    yaw_deg: 1.2558553760503055
  swing_mm: 31.663541799701463
- kind: translation
  direction_deg: 7.269
  chromosome:
  - 1cbaef86aa6a9adf9d6b9ebf008f72
  dx_mm: 18.059960206605254
  dy_mm: 2.303510450422295
  yaw_deg: 9.398419000346241
  fitness: 5.987352838372265
  from_initial:
    dx_mm: 12.087339818767754
    dy_mm: 3.743205027610765
    yaw_deg: 9.454945157099596
  swing_mm: 8.588416074302168
- kind: translation
  direction_deg: 12.733
  chromosome:
  - d157c07885c183dbbbf0bb7200e028
  dx_mm: 19.011158914841623
  dy_mm: 4.295895311675327
  yaw_deg: 7.126223294568836
  fitness: 5.450240695454564
  from_initial:
    dx_mm: 11.43169761464936
    dy_mm: 2.771896923673366
    yaw_deg: 5.490427363217646
  swing_mm: 8.037362803173538
- kind: translation
  direction_deg: 28.581
  chromosome:
  - 72928112a3b8a4b77037be98ea85dc
  - 6b37c48dc497b6098624461e1fbc57
  dx_mm: 18.433737996353646
  dy_mm: 10.042504013458805
  yaw_deg: 0.5654552862285027
  fitness: 55.17099887837418
  from_initial:
    dx_mm: -6.451633958479316
    dy_mm: -21.87095419499852
    yaw_deg: 11.161707852044405
  swing_mm: 39.57765030115148
- kind: translation
  direction_deg: 35.602
  chromosome:
  - c5800c3cf234c5c429755de038e063
  - c580083cf23058bc09755d44b8a463
  dx_mm: 19.4318831651276
  dy_mm: 13.91311066094355
  yaw_deg: 12.555098191116505
  fitness: 10.145406172203456
  from_initial:
    dx_mm: 13.032761915540465
    dy_mm: 15.766461308164583
    yaw_deg: 13.21442599294142
  swing_mm: 7.293663820276383
- kind: translation
  direction_deg: 36.761
  chromosome:
  - 28a3d2b4d1e3b3ca4101ab4fc53841
  - 2ca3d2aed1a38d9b6fccedbec57841
  - 77fd49abc73b899b6fccaa8202e129
  dx_mm: 19.996744193017506
  dy_mm: 14.938095107408977
  yaw_deg: 15.83825039611432
  fitness: 40.95675195928778
  from_initial:
    dx_mm: -3.071593628658806
    dy_mm: 34.31039866356454
    yaw_deg: 10.689046118352481
  swing_mm: 32.17808346402012
- kind: translation
  direction_deg: 45.308
  chromosome:
  - c5800c3cf234c5c429755de038e063
  - c580083cf23058bc09755d44b8e463
  dx_mm: 18.380434763009568
  dy_mm: 18.579160920266375
  yaw_deg: 13.260289938164709
  fitness: 12.837030306882152
  from_initial:
    dx_mm: 13.937433892591129
    dy_mm: 18.37004036931575
    yaw_deg: 14.001440375422598
  swing_mm: 9.145779167433004
- kind: translation
  direction_deg: 321.536
  chromosome:
  - 0dfa9d2aa701b33d822596a771280c
  - 297aade0a601b13da226949c7c3d9f
  dx_mm: 21.837804230377778
  dy_mm: -17.348485050823868
  yaw_deg: 14.002163396761045
  fitness: 22.902704882277067
  from_initial:
    dx_mm: 13.796891348119953
    dy_mm: -10.750773909361476
    yaw_deg: 14.486864100249182
  swing_mm: 25.500305065725033
- kind: translation
  direction_deg: 48.304
  chromosome:
  - 28a3d2b4d1a3b3c24101ab4fc57841
  - 28a3d2aed1a38d9b6fccedbec57841
  - 77fd49abc73b899b6fccedbecc6841
  - 37fd49afc71b8d9b6fccedbecc54bd
  dx_mm: 20.82266096608074
  dy_mm: 23.373928392438824
  yaw_deg: 9.590637639827149
  fitness: 23.033897778612648
  from_initial:
    dx_mm: 13.884698329025792
    dy_mm: 36.62536385831801
    yaw_deg: 9.724633122142166
  swing_mm: 25.41523390445866
- kind: translation
  direction_deg: 315.104
  chromosome:
  - 5dc10d76920764096f107d7f480b48
  - 5dd90d54969568096dc617ff480b6a
  dx_mm: 22.756968339871015
  dy_mm: -22.674877894344462
  yaw_deg: 10.105630593329263
  fitness: 24.924606190820622
  from_initial:
    dx_mm: 17.22711370883181
    dy_mm: -23.530068402751514
    yaw_deg: 9.483132016077354
  swing_mm: 14.333254424273264
- kind: translation
  direction_deg: 330.923
  chromosome:
  - 5dc10d76920764096f107d7f480b48
  - 5dd90d54969568096dce16ff480b4a
  dx_mm: 29.87792489971887
  dy_mm: -16.614120878011356
  yaw_deg: 11.516775973574184
  fitness: 22.4004615971418
  from_initial:
    dx_mm: 27.74862453742986
    dy_mm: -21.40134311141243
    yaw_deg: 10.595869798842333
  swing_mm: 16.791947804838944
- kind: translation
  direction_deg: 46.629
  chromosome:
  - 28abd2b4c1a392b20301ab4fc5f841
  - 77fd09afc71b8d9b77ccecbecc749c
  dx_mm: 32.905584897045415
  dy_mm: 34.83205666546007
  yaw_deg: 9.432947865919456
  fitness: 27.704903360407506
  from_initial:
    dx_mm: 20.601260818599158
    dy_mm: 54.01865895637808
    yaw_deg: 12.219649742229311
  swing_mm: 37.912744189733125
- kind: translation
  direction_deg: 0.02
  chromosome:
  - d41f06302b9b4f09af7fb3f4d822c0
  - ab91d37846d8966fa0c730763383e2
  - ac95d37947f9b577241e613768d1e3
  dx_mm: 38.65769617104394
  dy_mm: 0.013706902698993662
  yaw_deg: 3.6207948170362787
  fitness: 27.731129296765936
  from_initial:
    dx_mm: 55.938691515001814
    dy_mm: 6.025603471482978
    yaw_deg: 3.5171132849043643
  swing_mm: 29.768105944481178
- kind: rotation
  rotation: cw
  chromosome:
  - 2ce3fcd4b5e8444ff8aa916fc51efe
  - 3cc3fc6035c86447fc8e916ec55efe
  - 7d9aa0582eb2d06efcad816ec51c86
  dx_mm: -3.439548207823334
  dy_mm: 2.6644887106538757
  yaw_deg: -11.535880773971819
  fitness: 57.687685986821144
  from_initial:
    dx_mm: 7.713329393528492
    dy_mm: 5.290333062919243
    yaw_deg: -13.062857727637876
  swing_mm: 46.532826415124845
- kind: rotation
  rotation: cw
  chromosome:
  - 091c67fa698fc727fb1f8c3a735642
  dx_mm: -4.438850565613439
  dy_mm: 0.41331365742975046
  yaw_deg: -4.472250918498937
  fitness: 31.636665459634404
  from_initial:
    dx_mm: -0.39665960291829694
    dy_mm: 13.18103938186512
    yaw_deg: -5.195565337806014
  swing_mm: 26.77321725915208
- kind: rotation
  rotation: cw
  chromosome:
  - 0376984b450a9644426f558eb55425
  dx_mm: 1.7604014844576819
  dy_mm: 2.6503804818905956
  yaw_deg: -3.6389472106121286
  fitness: 19.284078925109196
  from_initial:
    dx_mm: -1.0389968754694339
    dy_mm: 1.5744402246685938
    yaw_deg: -2.6557089479790887
  swing_mm: 16.262508624624793
- kind: rotation
  rotation: cw
  chromosome:
  - 4990687c0eb50f557d7c3364774d2c
  dx_mm: -1.3125046534073859
  dy_mm: 0.3221378512870066
  yaw_deg: -0.055904094068370415
  fitness: 6.493825275212564
  from_initial:
    dx_mm: -1.3608652186110812
    dy_mm: 0.2323679647544563
    yaw_deg: -0.2978068090158195
  swing_mm: 4.8445617898080355
- kind: rotation
  rotation: ccw
  chromosome:
  - f6ebe585c6b086cffef13da22694dc
  dx_mm: 1.3248682627550554
  dy_mm: 0.25683375519009116
  yaw_deg: 1.1438149948611946
  fitness: 5.6355063899156885
  from_initial:
    dx_mm: 0.7716223117174453
    dy_mm: -0.2191660550926624
    yaw_deg: 1.1712459055479678
  swing_mm: 4.009425498122917
- kind: rotation
  rotation: ccw
  chromosome:
  - 235f009ba32e2b2ad7d34d5a7a6735
  - 451bc08aa23fc75a96c31ea93a6717
  dx_mm: -3.6375751042925795
  dy_mm: -2.3400618955492396
  yaw_deg: 3.1340534647067932
  fitness: 13.044929299407238
  from_initial:
    dx_mm: -2.4277868615011955
    dy_mm: -4.028759439246955
    yaw_deg: 3.056275003644775
  swing_mm: 7.303230773549859
- kind: rotation
  rotation: ccw
  chromosome:
  - 3af63f5a5d4caaa7a52a1996c35e82
  - 32efbf5a1c578aaf15a75fa9c14ec4
  dx_mm: 1.6055665510993513
  dy_mm: 1.93954454220687
  yaw_deg: 5.024517476912224
  fitness: 19.998056311257134
  from_initial:
    dx_mm: 2.031972912571766
    dy_mm: 0.9770116290606777
    yaw_deg: 5.556091740923494
  swing_mm: 16.75984476625671
- kind: rotation
  rotation: ccw
  chromosome:
  - 3af63f5a1d4caaa7952a19d6c35e82
  - 32efbf5a1d578aa715a75fadc14ec4
  dx_mm: 0.8821268200282565
  dy_mm: -4.4748119906546515
  yaw_deg: 7.593791651186272
  fitness: 22.382251141897544
  from_initial:
    dx_mm: 0.8197286865330743
    dy_mm: -5.3440922368786286
    yaw_deg: 8.31179155236492
  swing_mm: 16.082382911156447
- kind: rotation
  rotation: ccw
  chromosome:
  - c4ff8f5e052bb37834f4630e3f61de
  - e47f8f5e052b9c23bbe9153309f85c
  - 7643169aa99d9c23ffeb35312cf86d
  dx_mm: -1.1546095666098377
  dy_mm: -0.234292580334163
  yaw_deg: 8.025680737156746
  fitness: 18.50070155725824
  from_initial:
    dx_mm: -6.781436524596314
    dy_mm: -7.726699774005318
    yaw_deg: 10.284347812449852
  swing_mm: 15.142232169788334
