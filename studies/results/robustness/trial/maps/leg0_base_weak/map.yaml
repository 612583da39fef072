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
  step_cells: 143
  good_step_cells: 13
  turn_cells: 4
  qd_score: 2934.053
  commit: f4e765d
  command: bsdrake map --out studies/results/robustness/trial/maps/leg0_base_weak
    --workers 2 --profile map-damaged --world studies/worlds/damage_classes.yaml leg0_base_weak
    --from studies/results/map
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 1dbaeb86ac2b1d8d5d6b9e9f109f72
  dx_mm: 18.16812797940385
  dy_mm: -0.6668207214342818
  yaw_deg: 5.544193272288101
  fitness: 1.510805004230855
  from_initial:
    dx_mm: 17.49811371407335
    dy_mm: -0.7917752272839423
    yaw_deg: 5.383918239730579
  swing_mm: 7.87963045975542
- kind: translation
  direction_deg: 45.0
  chromosome:
  - a4a77027bea6e985db6a928202a2d8
  dx_mm: 15.451012481407316
  dy_mm: 10.6683049398763
  yaw_deg: -1.446761180903239
  fitness: 6.256628143367921
  from_initial:
    dx_mm: 14.196881465067401
    dy_mm: 10.764364387283429
    yaw_deg: -1.4097574778998456
  swing_mm: 5.443597862072714
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 785e15199078ee1fd60f545b7c3567
  dx_mm: 2.1743560151148635
  dy_mm: 21.772661285202144
  yaw_deg: -5.0588958327115705
  fitness: 5.727138410638093
  from_initial:
    dx_mm: 2.24494127153153
    dy_mm: 21.129805252686793
    yaw_deg: -5.272793341794119
  swing_mm: 4.814215392971114
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 4aabcea0aa726ab9b9b4bae6fc8952
  dx_mm: -16.49414398958102
  dy_mm: 9.225228747748389
  yaw_deg: -0.3236254472517307
  fitness: 9.486309743118817
  from_initial:
    dx_mm: -17.257150972501346
    dy_mm: 10.310964578796968
    yaw_deg: -0.21452471484706587
  swing_mm: 8.624091152653726
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -19.259846931363494
  dy_mm: -0.10041848389994404
  yaw_deg: 0.8489173086724437
  fitness: 1.8193847686501714
  from_initial:
    dx_mm: -19.745454766467244
    dy_mm: -0.1764553313081049
    yaw_deg: 0.7261177290090787
  swing_mm: 11.930160012113479
- kind: translation
  direction_deg: 225.0
  chromosome:
  - e3c3d3646ce18aae69c6901b2f81fc
  - 53f50be56ce18aba5bc6a2102f810b
  dx_mm: -16.875962009767328
  dy_mm: -15.548074922826697
  yaw_deg: 1.9585624996556201
  fitness: 14.626636524310564
  from_initial:
    dx_mm: -17.202177095324366
    dy_mm: -15.387574271318183
    yaw_deg: 2.0251724814014107
  swing_mm: 15.199469186757112
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 5b885465cd148bb361160796e5f9fc
  dx_mm: -0.7815956628818119
  dy_mm: -17.05974619317855
  yaw_deg: 5.361864894284914
  fitness: 9.123124898845031
  from_initial:
    dx_mm: -1.0946579410223165
    dy_mm: -16.6882551627525
    yaw_deg: 5.394688940273855
  swing_mm: 20.547686895999497
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 5b588eff3d17976d7d086b26d8415a
  dx_mm: 13.02795311275824
  dy_mm: -11.832827995438223
  yaw_deg: 1.304305857074152
  fitness: 2.6630150699725923
  from_initial:
    dx_mm: 12.876045842338062
    dy_mm: -11.763017375437828
    yaw_deg: 1.0606099349219693
  swing_mm: 2.5487363370942693
- kind: rotation
  rotation: ccw
  chromosome:
  - 96fd5256fd76b84d314fe7e2b0c444
  dx_mm: -0.725056235930464
  dy_mm: -1.8009097893069508
  yaw_deg: 4.118750381617086
  fitness: 17.096426270105983
  from_initial:
    dx_mm: -0.9986977459804712
    dy_mm: -2.5050929295396247
    yaw_deg: 3.9129398452469575
  swing_mm: 15.113821390391422
- kind: rotation
  rotation: cw
  chromosome:
  - 7b24637f7d4c0a9c0eed1ee70f447e
  dx_mm: -0.9847691254532799
  dy_mm: 1.165902240645458
  yaw_deg: -2.1176711871392757
  fitness: 18.81527113825843
  from_initial:
    dx_mm: -0.716375806635677
    dy_mm: 1.8947608197892944
    yaw_deg: -2.1343904388804744
  swing_mm: 16.908351617604822
repertoire:
- kind: translation
  direction_deg: 173.4
  chromosome:
  - 7931017a394f09140bfc1ee70f452b
  dx_mm: -36.64890952757348
  dy_mm: 4.240550621324216
  yaw_deg: -6.338247752543147
  fitness: 9.005188966864143
  from_initial:
    dx_mm: -36.792697700209
    dy_mm: 4.005317494491089
    yaw_deg: -6.353786887383073
  swing_mm: 8.768465847052791
- kind: translation
  direction_deg: 197.205
  chromosome:
  - 67cc45a9b4a3160792e6e8fc59c856
  dx_mm: -32.033060696189295
  dy_mm: -9.919018647889697
  yaw_deg: 4.5721011246959335
  fitness: 3.8357793564280698
  from_initial:
    dx_mm: -32.44881832033257
    dy_mm: -9.453842867958317
    yaw_deg: 4.24274443845702
  swing_mm: 7.512305836033052
- kind: translation
  direction_deg: 193.525
  chromosome:
  - 67cc45a9b4a31607b2e6e8fc59c386
  dx_mm: -33.06827923756343
  dy_mm: -7.954279365220722
  yaw_deg: 3.5705666457115983
  fitness: 5.40339621852932
  from_initial:
    dx_mm: -32.20571031265189
    dy_mm: -7.168779390177333
    yaw_deg: 2.4908214741276136
  swing_mm: 5.633716430395324
- kind: translation
  direction_deg: 200.043
  chromosome:
  - 83dcadf0bb7701e018d475b28885c2
  dx_mm: -30.66810200830325
  dy_mm: -11.188516520667442
  yaw_deg: 6.8574102195300135
  fitness: 4.486174907500964
  from_initial:
    dx_mm: -30.515933713978775
    dy_mm: -11.79611226859932
    yaw_deg: 6.9568576583500965
  swing_mm: 3.6459904736653597
- kind: translation
  direction_deg: 197.824
  chromosome:
  - 67cc45a9b4a31607b2e6e8fc59c856
  dx_mm: -30.59844289969106
  dy_mm: -9.83818666458031
  yaw_deg: 4.598690841243093
  fitness: 4.9800399335221535
  from_initial:
    dx_mm: -30.55750137317751
    dy_mm: -9.476399946473627
    yaw_deg: 4.227905527677193
  swing_mm: 8.220189823769113
- kind: translation
  direction_deg: 182.247
  chromosome:
  - 7d6ba7be2b8c080199fcad3f3e3bd0
  dx_mm: -30.442563788922524
  dy_mm: -1.194427354214201
  yaw_deg: 5.230516255570249
  fitness: 5.002644774892369
  from_initial:
    dx_mm: -30.889576436739592
    dy_mm: -1.6872891760005457
    yaw_deg: 5.032974530195224
  swing_mm: 10.22330574304553
- kind: translation
  direction_deg: 154.396
  chromosome:
  - 28829a1a94fb10d61d2b10108c3dfd
  - a477a91a0603e9f86d74489db832fa
  dx_mm: -31.897897292626762
  dy_mm: 15.285859958166249
  yaw_deg: -0.514707297406924
  fitness: 50.298171897104126
  from_initial:
    dx_mm: -32.7671223900428
    dy_mm: 14.56510425089168
    yaw_deg: -0.506298692977184
  swing_mm: 48.02035547046765
- kind: translation
  direction_deg: 215.545
  chromosome:
  - 3a87befe54b04c3dbe4b2e5cd75c2d
  - 3a87be331241726490512e5cd75c2d
  - 3397be3312417663905438c48802b6
  - 33ab423312417264905038e4c802b6
  dx_mm: -29.11624245404785
  dy_mm: -20.802711518512684
  yaw_deg: -6.626712012242869
  fitness: 24.685174887703536
  from_initial:
    dx_mm: -28.245840149156678
    dy_mm: -16.123226835192924
    yaw_deg: -6.14433837456883
  swing_mm: 26.25479873064654
- kind: translation
  direction_deg: 204.596
  chromosome:
  - 67cc44a9b48b16079387b1e483db9c
  dx_mm: -29.06006164382446
  dy_mm: -13.302421016442473
  yaw_deg: 5.171831689812391
  fitness: 4.431354676700997
  from_initial:
    dx_mm: -20.59987380545939
    dy_mm: -10.815187092708202
    yaw_deg: 3.674446062021239
  swing_mm: 4.658772404133463
- kind: translation
  direction_deg: 194.801
  chromosome:
  - 83ddbbf0bb7201e028f36ac37885c1
  dx_mm: -29.056997749818137
  dy_mm: -7.677490775491831
  yaw_deg: 7.125162943059737
  fitness: 6.421005047594789
  from_initial:
    dx_mm: -28.801502231831503
    dy_mm: -8.263611093578195
    yaw_deg: 7.313627073517685
  swing_mm: 7.222031996726782
- kind: translation
  direction_deg: 168.588
  chromosome:
  - 7b2444778a2c0ca16afe1fd70f448e
  dx_mm: -29.913005281487585
  dy_mm: 6.038214171368214
  yaw_deg: -6.0246512820286515
  fitness: 6.6856943442743475
  from_initial:
    dx_mm: -29.794137095561727
    dy_mm: 6.619724259145799
    yaw_deg: -6.169623950638739
  swing_mm: 6.027796136330627
- kind: translation
  direction_deg: 211.76
  chromosome:
  - 0f136fdc92790eebe513f965b4698f
  - 84db9cf0bb9101e118e564f18885f1
  dx_mm: -27.210890156917568
  dy_mm: -16.845501472269444
  yaw_deg: 5.628282446934433
  fitness: 16.517441828347245
  from_initial:
    dx_mm: -26.858909238081665
    dy_mm: -15.607419423490507
    yaw_deg: 4.89807148194466
  swing_mm: 19.386175750787494
- kind: translation
  direction_deg: 196.365
  chromosome:
  - 84db9cf0bb8101e118e563f18885b1
  dx_mm: -26.41995012065259
  dy_mm: -7.7580406522845795
  yaw_deg: 5.461594844005589
  fitness: 5.5271663871185455
  from_initial:
    dx_mm: -26.302869416736463
    dy_mm: -8.631348875014044
    yaw_deg: 5.498758702203312
  swing_mm: 4.560070283849753
- kind: translation
  direction_deg: 156.293
  chromosome:
  - 7b246377694c0a9c0eee3ee70f447e
  dx_mm: -27.027743629734122
  dy_mm: 11.868201013306855
  yaw_deg: -6.07273307388967
  fitness: 3.631897142522535
  from_initial:
    dx_mm: -26.763966520548266
    dy_mm: 12.43433210116873
    yaw_deg: -6.447335316548609
  swing_mm: 3.0461510982021713
- kind: translation
  direction_deg: 135.962
  chromosome:
  - a5c7b374c20ab74b0d785a43427f2d
  - 4aa9f590bb306b99a6b4dac1ed8907
  dx_mm: -26.925754947226224
  dy_mm: 26.036661268506705
  yaw_deg: 6.891594871243157
  fitness: 16.68636000040646
  from_initial:
    dx_mm: -24.957266454291577
    dy_mm: 16.06996474600994
    yaw_deg: 4.2771231790267565
  swing_mm: 15.222348250791358
- kind: translation
  direction_deg: 204.665
  chromosome:
  - 84dcadf0bb7601e018d475b28885c2
  dx_mm: -24.38395587012591
  dy_mm: -11.19731425251275
  yaw_deg: 6.691237009619966
  fitness: 2.8725532727524676
  from_initial:
    dx_mm: -24.113588471712745
    dy_mm: -11.447430778495846
    yaw_deg: 6.74074343049736
  swing_mm: 4.916801581536157
- kind: translation
  direction_deg: 200.927
  chromosome:
  - 84db9cf0bb8101e118e562918885b1
  dx_mm: -24.07116710387672
  dy_mm: -9.204937033765718
  yaw_deg: 5.917040804433358
  fitness: 3.7898628172238262
  from_initial:
    dx_mm: -24.22487835053054
    dy_mm: -9.82203741925772
    yaw_deg: 5.939334260847674
  swing_mm: 2.9116517809828943
- kind: translation
  direction_deg: 197.435
  chromosome:
  - 67cc45a994a3260792e6e8fc59c856
  dx_mm: -24.404445575919524
  dy_mm: -7.664090739115265
  yaw_deg: 2.782008508652307
  fitness: 4.7045379235293225
  from_initial:
    dx_mm: -24.02095191900182
    dy_mm: -7.058193389727172
    yaw_deg: 2.414286199331019
  swing_mm: 9.245211096522402
- kind: translation
  direction_deg: 183.123
  chromosome:
  - 83cc9bf0a98202f14af66d9777b1c3
  dx_mm: -24.429687953028534
  dy_mm: -1.3327162106250976
  yaw_deg: 2.275355932820875
  fitness: 3.756557496354381
  from_initial:
    dx_mm: -24.363542215840194
    dy_mm: -1.1701001281158896
    yaw_deg: 2.2127389283627257
  swing_mm: 7.624005490734293
- kind: translation
  direction_deg: 207.735
  chromosome:
  - 84dcaff0bb7601e018d475c28981c2
  dx_mm: -22.852285983034843
  dy_mm: -12.015377559475102
  yaw_deg: 6.886615458656703
  fitness: 4.722898481596637
  from_initial:
    dx_mm: -21.613311045229388
    dy_mm: -12.140527062738833
    yaw_deg: 7.289423394645659
  swing_mm: 7.333581633283156
- kind: translation
  direction_deg: 203.256
  chromosome:
  - 83dcadf0bb7601e018d475b28885c2
  dx_mm: -23.801729370950643
  dy_mm: -10.22893528396401
  yaw_deg: 6.012360230881556
  fitness: 4.384589282221878
  from_initial:
    dx_mm: -30.214082167346472
    dy_mm: -11.66193100630372
    yaw_deg: 6.92279132366397
  swing_mm: 3.6782870313883995
- kind: translation
  direction_deg: 185.258
  chromosome:
  - a29278d204c6114ac877fc6241d2b1
  dx_mm: -23.434246344103897
  dy_mm: -2.1565437131822556
  yaw_deg: -0.1811488933669576
  fitness: 5.17333709179065
  from_initial:
    dx_mm: -23.68348160351615
    dy_mm: -1.951427942428758
    yaw_deg: -0.22810478476247
  swing_mm: 14.770996241457697
- kind: translation
  direction_deg: 182.713
  chromosome:
  - 83db8cf0aa9503e149f66e8787b1e6
  dx_mm: -23.10323943065582
  dy_mm: -1.0947331145301682
  yaw_deg: 2.375863796849415
  fitness: 2.6678123616503253
  from_initial:
    dx_mm: -23.48522026632005
    dy_mm: -1.250499427739861
    yaw_deg: 2.2914972284973136
  swing_mm: 4.075191538069903
- kind: translation
  direction_deg: 179.174
  chromosome:
  - 839f8cf0aa9103e149f66e8787b1e6
  dx_mm: -22.49662437401154
  dy_mm: 0.32435926021784034
  yaw_deg: 1.7623857204049478
  fitness: 2.7482387162442765
  from_initial:
    dx_mm: -23.484190638479834
    dy_mm: 0.5831731298087078
    yaw_deg: 1.5994465287296553
  swing_mm: 8.613354354597352
- kind: translation
  direction_deg: 163.927
  chromosome:
  - a4b8c3f6c931d529d861ed9c2e48b2
  - 6437e38698d9a1510b173684436d26
  dx_mm: -22.43082676581797
  dy_mm: 6.462961218496055
  yaw_deg: -1.9035385839736463
  fitness: 10.541463091651792
  from_initial:
    dx_mm: -23.01887102314478
    dy_mm: 7.79047308350203
    yaw_deg: -1.7314679611256523
  swing_mm: 37.69773662952366
- kind: translation
  direction_deg: 156.59
  chromosome:
  - 7c2353777a3d2b9a4dfe0fe70f448d
  dx_mm: -23.791668166434246
  dy_mm: 10.300593841776026
  yaw_deg: -5.739243710473188
  fitness: 3.700401244236358
  from_initial:
    dx_mm: -23.666500026721657
    dy_mm: 10.742669414593628
    yaw_deg: -5.890478167959743
  swing_mm: 2.9781267475861566
- kind: translation
  direction_deg: 157.222
  chromosome:
  - 7b2463776acc0a9c0eee3ee70f447e
  dx_mm: -20.656144729668725
  dy_mm: 8.673747195738345
  yaw_deg: -6.883001926326051
  fitness: 3.903131507276157
  from_initial:
    dx_mm: -19.927240907692987
    dy_mm: 8.995055525712369
    yaw_deg: -6.9639593946902725
  swing_mm: 6.5016623805115366
- kind: translation
  direction_deg: 198.309
  chromosome:
  - 85da9cf19a8901e118e563f18885b1
  dx_mm: -18.52018227313495
  dy_mm: -6.128190573676001
  yaw_deg: 6.0899078428407165
  fitness: 3.6301130019668837
  from_initial:
    dx_mm: -19.698912602148315
    dy_mm: -6.966591453229426
    yaw_deg: 6.470441172002369
  swing_mm: 3.560374453872075
- kind: translation
  direction_deg: 180.299
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -19.259846931363494
  dy_mm: -0.10041848389994404
  yaw_deg: 0.8489173086724437
  fitness: 1.8193847686501714
  from_initial:
    dx_mm: -19.745454766467244
    dy_mm: -0.1764553313081049
    yaw_deg: 0.7261177290090787
  swing_mm: 11.930160012113479
- kind: translation
  direction_deg: 177.888
  chromosome:
  - 7c3562784e1c09907aec1ed60f547b
  dx_mm: -19.83840324232696
  dy_mm: 0.7316676763424137
  yaw_deg: -2.079127049742625
  fitness: 4.006898765572376
  from_initial:
    dx_mm: -20.579752525151346
    dy_mm: 0.2375660262347815
    yaw_deg: -2.4274179516254084
  swing_mm: 8.25191632103137
- kind: translation
  direction_deg: 155.484
  chromosome:
  - 7b2463777d4c0a9c0eee1ee70f447e
  dx_mm: -19.058818873455248
  dy_mm: 8.692088521548243
  yaw_deg: -5.6822514501305434
  fitness: 3.402489464135468
  from_initial:
    dx_mm: -18.82828077917715
    dy_mm: 9.472787112069
    yaw_deg: -5.922935353246965
  swing_mm: 8.042912095463333
- kind: translation
  direction_deg: 222.655
  chromosome:
  - e3c3d3646ce18aae69c6901b2f81fc
  - 53f50be56ce18aba5bc6a2102f810b
  dx_mm: -16.875962009767328
  dy_mm: -15.548074922826697
  yaw_deg: 1.9585624996556201
  fitness: 14.626636524310564
  from_initial:
    dx_mm: -17.202177095324366
    dy_mm: -15.387574271318183
    yaw_deg: 2.0251724814014107
  swing_mm: 15.199469186757112
- kind: translation
  direction_deg: 183.597
  chromosome:
  - 82db9cf0aa8403f221f46fb783a0e1
  dx_mm: -17.563796282261574
  dy_mm: -1.104064355216954
  yaw_deg: -0.10716029606680831
  fitness: 3.10773097468057
  from_initial:
    dx_mm: -16.83262272384479
    dy_mm: -0.7681679729336822
    yaw_deg: -0.19366881298784083
  swing_mm: 11.807762524322403
- kind: translation
  direction_deg: 179.036
  chromosome:
  - 83db9cf0aa8403f221f46fb783e0e1
  dx_mm: -16.12903465671274
  dy_mm: 0.27139693307449286
  yaw_deg: 3.784761219192478
  fitness: 2.8780197843395974
  from_initial:
    dx_mm: -16.344012618449085
    dy_mm: 0.21896527298826232
    yaw_deg: 3.6377143634496587
  swing_mm: 7.629177172757132
- kind: translation
  direction_deg: 170.889
  chromosome:
  - 7b2444778a2c0ca16afe1f570f448e
  dx_mm: -16.886486528926596
  dy_mm: 2.708035146113609
  yaw_deg: -3.384673084959548
  fitness: 7.386162931185364
  from_initial:
    dx_mm: -20.339337079118625
    dy_mm: 3.0541978307016926
    yaw_deg: -4.235106466543741
  swing_mm: 8.74397886653747
- kind: translation
  direction_deg: 158.658
  chromosome:
  - 4aabceb0aa706ab9b9b4bae6fc8952
  dx_mm: -17.027840251665765
  dy_mm: 6.653365884150665
  yaw_deg: -0.8485333585330102
  fitness: 8.940254440642704
  from_initial:
    dx_mm: -16.486544567565186
    dy_mm: 8.49110957029406
    yaw_deg: -0.7959525826724728
  swing_mm: 7.801696320270498
- kind: translation
  direction_deg: 150.782
  chromosome:
  - 4aabcea0aa726ab9b9b4bae6fc8952
  dx_mm: -16.49414398958102
  dy_mm: 9.225228747748389
  yaw_deg: -0.3236254472517307
  fitness: 9.486309743118817
  from_initial:
    dx_mm: -17.257150972501346
    dy_mm: 10.310964578796968
    yaw_deg: -0.21452471484706587
  swing_mm: 8.624091152653726
- kind: translation
  direction_deg: 186.64
  chromosome:
  - 82db9cf0aa8403f221f36fa783a0e1
  dx_mm: -14.584592185852117
  dy_mm: -1.6977042782963017
  yaw_deg: 1.0483694522005538
  fitness: 3.140045879393268
  from_initial:
    dx_mm: -14.395661900323311
    dy_mm: -1.635682583255584
    yaw_deg: 1.1209974933188285
  swing_mm: 11.811823838776984
- kind: translation
  direction_deg: 176.678
  chromosome:
  - 2ceb395d6a726ab9b9b4bae6fc8952
  dx_mm: -14.274355873309187
  dy_mm: 0.8285523133231749
  yaw_deg: -1.8369416764243778
  fitness: 9.804553597347914
  from_initial:
    dx_mm: -14.191659397115687
    dy_mm: 0.8470960191187619
    yaw_deg: -1.9783234242803438
  swing_mm: 11.360825855961737
- kind: translation
  direction_deg: 157.974
  chromosome:
  - 7a2f9b12917ffc1ee50f556b5c2183
  dx_mm: -14.76045847431692
  dy_mm: 5.971536688761958
  yaw_deg: -3.6149127484728263
  fitness: 19.899447793759418
  from_initial:
    dx_mm: -14.832998864626973
    dy_mm: 6.0271996910763574
    yaw_deg: -3.7617022439505887
  swing_mm: 19.17580748091681
- kind: translation
  direction_deg: 155.388
  chromosome:
  - 7a2f9b12927ffc1ee50f556b5c2183
  dx_mm: -14.73332898335125
  dy_mm: 6.749089975445623
  yaw_deg: -3.162534930895311
  fitness: 18.553776431558482
  from_initial:
    dx_mm: -15.18701984858352
    dy_mm: 7.44368003304293
    yaw_deg: -3.4518000183445405
  swing_mm: 18.056440165540423
- kind: translation
  direction_deg: 180.077
  chromosome:
  - 81db9cf0aa8403f221f46fb783a0e1
  dx_mm: -13.260272139492844
  dy_mm: -0.017894131502632193
  yaw_deg: 0.2657229336607927
  fitness: 4.9623647191702185
  from_initial:
    dx_mm: -12.598467879187783
    dy_mm: 0.6339362723983198
    yaw_deg: 0.305825865105034
  swing_mm: 15.313363926564273
- kind: translation
  direction_deg: 178.561
  chromosome:
  - 81db8cf0aa8403f221f46fb783a0e1
  dx_mm: -12.829678280545028
  dy_mm: 0.32224733282766127
  yaw_deg: 0.0772099471622526
  fitness: 5.843537656888348
  from_initial:
    dx_mm: -12.491892977532023
    dy_mm: 1.1378499108742777
    yaw_deg: 0.19126741861597799
  swing_mm: 15.090724712953675
- kind: translation
  direction_deg: 165.264
  chromosome:
  - bd295c7203a9fc9c6e2c79ca5c6f99
  dx_mm: -12.23658319081698
  dy_mm: 3.2183441911846877
  yaw_deg: -5.381488319090931
  fitness: 17.88740552927719
  from_initial:
    dx_mm: -13.539736328554891
    dy_mm: 4.919545010859789
    yaw_deg: -5.134599109669047
  swing_mm: 17.61000998404425
- kind: translation
  direction_deg: 240.493
  chromosome:
  - 2591d37856671079115614aafe6ad0
  dx_mm: -10.94542257901154
  dy_mm: -19.340292999856008
  yaw_deg: 7.842131046294126
  fitness: 15.46257302688029
  from_initial:
    dx_mm: -10.81537131081426
    dy_mm: -18.297257753740364
    yaw_deg: 8.368432054454047
  swing_mm: 31.651453010180923
- kind: translation
  direction_deg: 197.457
  chromosome:
  - 748eae8b9b53f77a3c1b9a4dfe1fef
  dx_mm: -10.638192600913957
  dy_mm: -3.345526983561003
  yaw_deg: -1.290156572732041
  fitness: 18.15053083990777
  from_initial:
    dx_mm: -10.168826597701749
    dy_mm: -2.9647753639778296
    yaw_deg: -2.1471430875397237
  swing_mm: 15.78439224973393
- kind: translation
  direction_deg: 181.221
  chromosome:
  - 957d6d168a2dd8425b5b585de94d76
  dx_mm: -11.551853314174124
  dy_mm: -0.24619374742179775
  yaw_deg: 0.5386576385224792
  fitness: 2.5011959984697434
  from_initial:
    dx_mm: -11.726985970488979
    dy_mm: 0.08335674489528963
    yaw_deg: 0.40334136850980223
  swing_mm: 2.2017397452853595
- kind: translation
  direction_deg: 177.172
  chromosome:
  - 7c2462784c0c0a9168fc0ed60e578a
  dx_mm: -10.714072865096547
  dy_mm: 0.5292062468173088
  yaw_deg: -1.3249401502259568
  fitness: 3.180921380024676
  from_initial:
    dx_mm: -11.498306128068434
    dy_mm: 0.36209177883860894
    yaw_deg: -1.5504888310230682
  swing_mm: 5.429466363767898
- kind: translation
  direction_deg: 163.108
  chromosome:
  - 7c2462784c0c0a1168fc0ed60e578a
  dx_mm: -10.905530789229655
  dy_mm: 3.3116195811563505
  yaw_deg: -2.237703851015495
  fitness: 4.671093112005664
  from_initial:
    dx_mm: -14.011894854293757
    dy_mm: 2.7545864858842806
    yaw_deg: -2.7172676921197327
  swing_mm: 8.488012543518067
- kind: translation
  direction_deg: 235.158
  chromosome:
  - 84db9cf0bb8101e118e5e2918885b0
  - 3ce154388569755dc4b8e47f9598c8
  dx_mm: -9.144093563014174
  dy_mm: -13.135979550856163
  yaw_deg: 1.26951743397783
  fitness: 29.312323366322516
  from_initial:
    dx_mm: -8.849024483301793
    dy_mm: -13.535835616820982
    yaw_deg: 1.261896164994641
  swing_mm: 30.526153505228372
- kind: translation
  direction_deg: 231.06
  chromosome:
  - 85c6b086cffef0bad403e118f6ebf5
  dx_mm: -9.67125643181981
  dy_mm: -11.968776867702577
  yaw_deg: 5.922081934746414
  fitness: 21.48551072044017
  from_initial:
    dx_mm: -9.191658647133213
    dy_mm: -11.242755780297351
    yaw_deg: 6.047729608024873
  swing_mm: 26.240655303237723
- kind: translation
  direction_deg: 190.883
  chromosome:
  - 957d6d168a2dd8025b5b585df94d76
  dx_mm: -8.072594761430063
  dy_mm: -1.5520920381125662
  yaw_deg: -1.2361462140411676
  fitness: 7.290101524577509
  from_initial:
    dx_mm: -8.34005717998137
    dy_mm: -1.6566636969609272
    yaw_deg: -1.2235894712998652
  swing_mm: 13.986245076120126
- kind: translation
  direction_deg: 173.322
  chromosome:
  - 7c2462784d0c0a9168fc0ed60f578a
  dx_mm: -9.38560441784822
  dy_mm: 1.0988329707020406
  yaw_deg: -0.45562666778961836
  fitness: 3.380506787465473
  from_initial:
    dx_mm: -8.075923771082744
    dy_mm: 0.8347225922923018
    yaw_deg: -0.3937546247826673
  swing_mm: 4.543748710441343
- kind: translation
  direction_deg: 167.333
  chromosome:
  - be2b5c7603a8dc9d4d3c89c95d6e97
  dx_mm: -9.005893261864122
  dy_mm: 2.0240462983849494
  yaw_deg: -0.3840409842176451
  fitness: 15.9152273745883
  from_initial:
    dx_mm: -8.830503730518785
    dy_mm: 1.6498093027190506
    yaw_deg: -0.5816129659556476
  swing_mm: 15.177906788623513
- kind: translation
  direction_deg: 256.689
  chromosome:
  - 2dfb395d6d87be2d4c880399feb537
  dx_mm: -7.161766642221444
  dy_mm: -30.270993579540566
  yaw_deg: 1.1983175752001212
  fitness: 6.296919333455998
  from_initial:
    dx_mm: -6.659727620870534
    dy_mm: -30.29693713178517
    yaw_deg: 1.29209170597945
  swing_mm: 13.290568672866355
- kind: translation
  direction_deg: 251.847
  chromosome:
  - 87b1e283cdb9f0aa9603e129f66f96
  dx_mm: -7.07273067856844
  dy_mm: -21.57101134999828
  yaw_deg: 3.6138934840169563
  fitness: 7.533908062033549
  from_initial:
    dx_mm: -6.864818330727573
    dy_mm: -21.438585094494304
    yaw_deg: 4.162708022333926
  swing_mm: 6.33776524602966
- kind: translation
  direction_deg: 251.956
  chromosome:
  - 87b1e283cda9f0aa8603e129f66f96
  dx_mm: -6.490547614592011
  dy_mm: -19.924099465626036
  yaw_deg: 3.187543400917341
  fitness: 6.597123343525982
  from_initial:
    dx_mm: -6.419461135612003
    dy_mm: -20.41475182862035
    yaw_deg: 3.6841024291692714
  swing_mm: 5.720526233799295
- kind: translation
  direction_deg: 245.51
  chromosome:
  - 87b1e183dbdcf0aa8403e129f46e97
  dx_mm: -7.899468354636412
  dy_mm: -17.342210543989033
  yaw_deg: 3.171314734132223
  fitness: 10.408920907181688
  from_initial:
    dx_mm: -8.171337027754818
    dy_mm: -17.747941515847348
    yaw_deg: 3.561927423121919
  swing_mm: 9.550693740886238
- kind: translation
  direction_deg: 199.134
  chromosome:
  - 7c2462780d0c0a9168fc0ed60f578a
  dx_mm: -7.772106024818615
  dy_mm: -2.696569633080748
  yaw_deg: -0.13283297877202618
  fitness: 7.633773870447037
  from_initial:
    dx_mm: -7.192498308544188
    dy_mm: -3.2366875160228825
    yaw_deg: 0.01168502234803157
  swing_mm: 19.434180796065714
- kind: translation
  direction_deg: 195.104
  chromosome:
  - 957d6d168a2dd8025b5b585de94d76
  dx_mm: -6.329550844798008
  dy_mm: -1.708299752742196
  yaw_deg: -0.986585976358362
  fitness: 5.0170149105847335
  from_initial:
    dx_mm: -6.637436248574486
    dy_mm: -1.7731804534605304
    yaw_deg: -0.9665594291156621
  swing_mm: 15.108099887346587
- kind: translation
  direction_deg: 124.239
  chromosome:
  - 0b448d8c2464877a3e2c9b3fee1f97
  dx_mm: -6.322468014661913
  dy_mm: 9.289618645874743
  yaw_deg: 1.186565196504647
  fitness: 10.698246973963682
  from_initial:
    dx_mm: -6.024703776469565
    dy_mm: 10.2626950313527
    yaw_deg: 0.985494259716679
  swing_mm: 9.776866354546588
- kind: translation
  direction_deg: 105.697
  chromosome:
  - a477a91a0603e9f86d74489d9832fa
  dx_mm: -7.968468306753326
  dy_mm: 28.354963821018067
  yaw_deg: -7.118501513235893
  fitness: 9.609663340165111
  from_initial:
    dx_mm: -7.875150440486678
    dy_mm: 29.970326734698514
    yaw_deg: -7.239810574864778
  swing_mm: 9.896391910744349
- kind: translation
  direction_deg: 258.663
  chromosome:
  - 2ceb395d6d87be2d4c880399feb537
  dx_mm: -5.354029914542281
  dy_mm: -26.70425957187972
  yaw_deg: 2.3307671064028095
  fitness: 8.351426620509542
  from_initial:
    dx_mm: -5.409241367190714
    dy_mm: -25.72824460465843
    yaw_deg: 2.2156842904898366
  swing_mm: 21.134087411502524
- kind: translation
  direction_deg: 258.071
  chromosome:
  - 7c31e383cd29f0aa8603e129f66f96
  dx_mm: -4.15538548223891
  dy_mm: -19.668777341431074
  yaw_deg: 4.214423762457033
  fitness: 3.66656270885157
  from_initial:
    dx_mm: -4.613719710089875
    dy_mm: -20.030068340886434
    yaw_deg: 4.1052694156861556
  swing_mm: 4.7344874338705445
- kind: translation
  direction_deg: 253.121
  chromosome:
  - 7c31e382da8cf0aa9503f049f66e87
  dx_mm: -4.754930505218248
  dy_mm: -15.671226363529929
  yaw_deg: 3.8394619957420373
  fitness: 3.996663847576413
  from_initial:
    dx_mm: -5.197328777048193
    dy_mm: -15.887574682656583
    yaw_deg: 3.666818195973594
  swing_mm: 9.90736874037361
- kind: translation
  direction_deg: 237.33
  chromosome:
  - 5b885467cd148bb362160796e5f9fc
  dx_mm: -5.416853280422297
  dy_mm: -8.447200051339578
  yaw_deg: 3.7285330862267023
  fitness: 17.155871904553877
  from_initial:
    dx_mm: -5.948706366831629
    dy_mm: -9.045465402916687
    yaw_deg: 3.7694777900156526
  swing_mm: 23.477810188621586
- kind: translation
  direction_deg: 140.909
  chromosome:
  - 7c2353777a3d2bf7576cdad082cd60
  dx_mm: -5.021201842799439
  dy_mm: 4.079246695798036
  yaw_deg: -0.6445605700518652
  fitness: 7.2974975841751295
  from_initial:
    dx_mm: -5.331086510876221
    dy_mm: 4.521344755429227
    yaw_deg: -0.9149319838198194
  swing_mm: 11.033783031538164
- kind: translation
  direction_deg: 98.677
  chromosome:
  - a477a91a0403e9f86d74489d9832fa
  dx_mm: -4.393998076717665
  dy_mm: 28.791589804633123
  yaw_deg: -7.006360173472396
  fitness: 9.611031559337276
  from_initial:
    dx_mm: -4.691178665475344
    dy_mm: 31.17195668418115
    yaw_deg: -6.806800328793068
  swing_mm: 12.342520482398887
- kind: translation
  direction_deg: 263.419
  chromosome:
  - 87b1e283cb9df0ab8301e119f66e87
  dx_mm: -2.99081374594354
  dy_mm: -25.922387964616757
  yaw_deg: 4.8755194956773185
  fitness: 5.183750927671475
  from_initial:
    dx_mm: -2.9056463403981883
    dy_mm: -25.65483557185919
    yaw_deg: 5.043719041503562
  swing_mm: 4.521286905163677
- kind: translation
  direction_deg: 257.142
  chromosome:
  - 87b16183d3dcf0aa8403e129f46e97
  dx_mm: -3.139830937076501
  dy_mm: -13.755176225192187
  yaw_deg: 3.013006147748558
  fitness: 3.852526270971311
  from_initial:
    dx_mm: -3.397750137291008
    dy_mm: -13.844131063488053
    yaw_deg: 2.985981101107917
  swing_mm: 7.355711222498526
- kind: translation
  direction_deg: 250.283
  chromosome:
  - 87b16183d3dcf0aa0403e129f46e97
  dx_mm: -3.308806630606985
  dy_mm: -9.232372724430187
  yaw_deg: 1.1105333301899378
  fitness: 4.457860300458788
  from_initial:
    dx_mm: -3.1590230796071905
    dy_mm: -8.987130955266315
    yaw_deg: 1.12287251092806
  swing_mm: 9.409554692831284
- kind: translation
  direction_deg: 113.073
  chromosome:
  - 881c3c099268dd0cb50f557d7c3364
  dx_mm: -3.5109125720629075
  dy_mm: 8.24190500702633
  yaw_deg: -2.068220621642734
  fitness: 5.198658030930864
  from_initial:
    dx_mm: -3.6470120676640434
    dy_mm: 7.321599971156725
    yaw_deg: -1.883488125731776
  swing_mm: 19.606287291421324
- kind: translation
  direction_deg: 101.119
  chromosome:
  - f0aa9001e13df54d828690adb2def8
  dx_mm: -2.6021141107903247
  dy_mm: 13.239347750643812
  yaw_deg: 0.5683107131146047
  fitness: 5.472561651000622
  from_initial:
    dx_mm: -2.314421752936073
    dy_mm: 12.317220982710328
    yaw_deg: 0.20702363929838596
  swing_mm: 21.74940293995061
- kind: translation
  direction_deg: 267.377
  chromosome:
  - 5b885465cd148bb361160796e5f9fc
  dx_mm: -0.7815956628818119
  dy_mm: -17.05974619317855
  yaw_deg: 5.361864894284914
  fitness: 9.123124898845031
  from_initial:
    dx_mm: -1.0946579410223165
    dy_mm: -16.6882551627525
    yaw_deg: 5.394688940273855
  swing_mm: 20.547686895999497
- kind: translation
  direction_deg: 267.87
  chromosome:
  - f0aa8403e229f46a9787b1e483db9c
  dx_mm: -0.40768063431403406
  dy_mm: -10.963162507561766
  yaw_deg: -0.7456845320387697
  fitness: 4.264812079900574
  from_initial:
    dx_mm: -0.7956695270735433
    dy_mm: -12.468287712243171
    yaw_deg: -0.6457825171959233
  swing_mm: 8.641185197965802
- kind: translation
  direction_deg: 257.69
  chromosome:
  - f0ab8503f11af65e8788b1e184cb9f
  dx_mm: -1.5243882793349421
  dy_mm: -6.985786725081278
  yaw_deg: -1.0121963508471112
  fitness: 10.344937142529416
  from_initial:
    dx_mm: -0.9232441757028196
    dy_mm: -10.10301801908333
    yaw_deg: -1.4412788817384399
  swing_mm: 13.890507388177364
- kind: translation
  direction_deg: 269.385
  chromosome:
  - f0aa8003e229f46b9787b1ec83db9c
  dx_mm: -0.06419981415824491
  dy_mm: -5.9768322558668565
  yaw_deg: 0.009818545904156616
  fitness: 4.681285661127266
  from_initial:
    dx_mm: 0.1809187918216073
    dy_mm: -8.136691451690412
    yaw_deg: 0.12973780724021894
  swing_mm: 10.686580727150288
- kind: translation
  direction_deg: 103.521
  chromosome:
  - 883e3c099268dd0cb50f557d7c3364
  dx_mm: -1.2003648033251086
  dy_mm: 4.9919061232864745
  yaw_deg: -0.9474494621517111
  fitness: 3.4209501232924238
  from_initial:
    dx_mm: -2.1322329576488257
    dy_mm: 7.470656528432309
    yaw_deg: -1.4337977109378597
  swing_mm: 9.414793810379296
- kind: translation
  direction_deg: 99.59
  chromosome:
  - 87b16183d3dcf0aa1477fc6a41d2b1
  dx_mm: -1.1183159291501856
  dy_mm: 6.618997820042654
  yaw_deg: -0.2894023427611681
  fitness: 8.0045066481576
  from_initial:
    dx_mm: -0.9310275200997965
    dy_mm: 6.247690331753027
    yaw_deg: -0.33260228198016933
  swing_mm: 10.68914280838496
- kind: translation
  direction_deg: 95.063
  chromosome:
  - 784e1d09907aec1ed60f545b7c3566
  dx_mm: -1.4680639003718787
  dy_mm: 16.569348664091795
  yaw_deg: -2.9191569567921363
  fitness: 3.506661061906766
  from_initial:
    dx_mm: -1.448076137759625
    dy_mm: 16.554190814228402
    yaw_deg: -2.9909457154390444
  swing_mm: 8.716097021425501
- kind: translation
  direction_deg: 91.018
  chromosome:
  - 39f263491a925424c00a7697ea8874
  dx_mm: -0.6235311497500204
  dy_mm: 35.0873574192567
  yaw_deg: 0.9585492200592871
  fitness: 28.24120563176589
  from_initial:
    dx_mm: -0.9537910922945695
    dy_mm: 36.91213577413436
    yaw_deg: 0.8670508739573338
  swing_mm: 43.465799417322856
- kind: translation
  direction_deg: 274.468
  chromosome:
  - f0aa8403e229f46b9787b1e483db9c
  dx_mm: 0.8269552259061572
  dy_mm: -10.582414134309388
  yaw_deg: -1.0358045201881945
  fitness: 3.9973067990053135
  from_initial:
    dx_mm: 0.5044678769113954
    dy_mm: -11.263490290681961
    yaw_deg: -0.8641800996270832
  swing_mm: 9.646548924955482
- kind: translation
  direction_deg: 277.298
  chromosome:
  - f0aa8403e229f46b9787b16483db9e
  dx_mm: 0.7486586689785671
  dy_mm: -5.845899579898749
  yaw_deg: -1.0076613409900093
  fitness: 3.3602667230938845
  from_initial:
    dx_mm: 0.9458996689023685
    dy_mm: -7.000009826913591
    yaw_deg: -1.1911489789926617
  swing_mm: 11.986737278928203
- kind: translation
  direction_deg: 87.275
  chromosome:
  - 948c65a6244bf8931d592b1d657343
  - f0ab8503f11af65e8787a1e184cb9c
  dx_mm: 0.7231990723656397
  dy_mm: 15.196320169984517
  yaw_deg: -2.6697457980012027
  fitness: 19.403569342595826
  from_initial:
    dx_mm: 1.4356751824968026
    dy_mm: 14.240632352918567
    yaw_deg: -2.816338097507404
  swing_mm: 43.76924608186109
- kind: translation
  direction_deg: 86.947
  chromosome:
  - b981147d329f91252f1a08a8dc782c
  dx_mm: 1.2938048288554138
  dy_mm: 24.258692155549802
  yaw_deg: -2.203930574087578
  fitness: 19.442896339497864
  from_initial:
    dx_mm: 1.178628416510919
    dy_mm: 25.623486533650116
    yaw_deg: -2.186949312578934
  swing_mm: 60.906133603972954
- kind: translation
  direction_deg: 281.442
  chromosome:
  - f0aa9503f149f65e8787b1e283db8c
  dx_mm: 3.741062889911303
  dy_mm: -18.483860522033687
  yaw_deg: -2.5398765010933104
  fitness: 2.581118563171226
  from_initial:
    dx_mm: 4.104602772800876
    dy_mm: -19.990161329733972
    yaw_deg: -2.562267013048415
  swing_mm: 9.148870069330778
- kind: translation
  direction_deg: 66.031
  chromosome:
  - 7c2462784c0c0a1168fc0ed60e5f9a
  dx_mm: 2.0859352789785874
  dy_mm: 4.691869653103465
  yaw_deg: -0.5158655253540354
  fitness: 23.916681115149235
  from_initial:
    dx_mm: 1.5685864163133887
    dy_mm: 4.448624733117511
    yaw_deg: -0.6318978585395643
  swing_mm: 23.713804350343
- kind: translation
  direction_deg: 68.251
  chromosome:
  - 784e1d09907ae81ed20f545b7c3567
  dx_mm: 2.451494750652686
  dy_mm: 6.145017568126844
  yaw_deg: -0.1147553361264774
  fitness: 10.693183522130106
  from_initial:
    dx_mm: 2.2133824030604625
    dy_mm: 5.257071280375597
    yaw_deg: 0.09453501209910099
  swing_mm: 14.840838955789973
- kind: translation
  direction_deg: 84.297
  chromosome:
  - 785e15199078ee1fd60f545b7c3567
  dx_mm: 2.1743560151148635
  dy_mm: 21.772661285202144
  yaw_deg: -5.0588958327115705
  fitness: 5.727138410638093
  from_initial:
    dx_mm: 2.24494127153153
    dy_mm: 21.129805252686793
    yaw_deg: -5.272793341794119
  swing_mm: 4.814215392971114
- kind: translation
  direction_deg: 282.005
  chromosome:
  - 467eeb2387d3e5f7566cdad082cd60
  dx_mm: 5.843753356773224
  dy_mm: -27.48038774756828
  yaw_deg: 3.1247790805393376
  fitness: 6.185440555884799
  from_initial:
    dx_mm: 5.257103155713355
    dy_mm: -27.6849013512151
    yaw_deg: 2.788680942271324
  swing_mm: 58.5428797463826
- kind: translation
  direction_deg: 281.291
  chromosome:
  - 467eeb2387d3e5f7566bdad082cd60
  dx_mm: 5.182630588404978
  dy_mm: -25.958496994426163
  yaw_deg: 2.0151402859744243
  fitness: 7.990090086374648
  from_initial:
    dx_mm: 4.769157902734247
    dy_mm: -26.68236369308539
    yaw_deg: 1.672964967788292
  swing_mm: 57.74960166674989
- kind: translation
  direction_deg: 312.717
  chromosome:
  - 7c2462784c040a1168fc243fc598c8
  dx_mm: 4.521173666252335
  dy_mm: -4.896616686039771
  yaw_deg: -0.3863003307361483
  fitness: 48.53193781314982
  from_initial:
    dx_mm: 3.974033064456907
    dy_mm: -4.880798337668957
    yaw_deg: -0.3709219519679814
  swing_mm: 70.56077761864002
- kind: translation
  direction_deg: 316.558
  chromosome:
  - 4aabcea0aa9503e149f66e8787b1e6
  dx_mm: 4.0639995256442365
  dy_mm: -3.848732486328805
  yaw_deg: -0.16164367153011494
  fitness: 40.71551290517764
  from_initial:
    dx_mm: 3.558555708962982
    dy_mm: -4.366080377848937
    yaw_deg: -0.3613493967192968
  swing_mm: 54.06127211489171
- kind: translation
  direction_deg: 35.608
  chromosome:
  - 4542af76ab96cc0ac32465902505f2
  dx_mm: 5.841339461362759
  dy_mm: 4.183208580697352
  yaw_deg: -0.7596428334977203
  fitness: 40.18873645436494
  from_initial:
    dx_mm: 5.342531989213774
    dy_mm: 5.029977274250234
    yaw_deg: -0.5379241377779789
  swing_mm: 58.78115531586058
- kind: translation
  direction_deg: 77.779
  chromosome:
  - b981147d329f93252f1a08a9dc782c
  dx_mm: 5.750897672894826
  dy_mm: 26.5521536028999
  yaw_deg: -2.9622564698942973
  fitness: 5.046013381543486
  from_initial:
    dx_mm: 5.2571031083180095
    dy_mm: 27.68490130566437
    yaw_deg: -2.7886809440623983
  swing_mm: 58.54287977814552
- kind: translation
  direction_deg: 78.311
  chromosome:
  - 7b246477694c0a9c0eee3ee70f447e
  - e52a61a36ebf4f8b1d41cb93c7c98a
  dx_mm: 5.953594050518799
  dy_mm: 28.777410224291728
  yaw_deg: -6.6293243087412
  fitness: 15.054731829065231
  from_initial:
    dx_mm: 5.734089530379274
    dy_mm: 28.514682822103957
    yaw_deg: -6.564521796343402
  swing_mm: 13.265694674067133
- kind: translation
  direction_deg: 80.073
  chromosome:
  - b981147d329f93252f1a08a9ec782c
  dx_mm: 5.278538188114316
  dy_mm: 30.160112782997928
  yaw_deg: -3.054548862752775
  fitness: 8.706148637605454
  from_initial:
    dx_mm: 4.758017498326286
    dy_mm: 32.4623662824978
    yaw_deg: -2.7498105628497824
  swing_mm: 60.701026268181856
- kind: translation
  direction_deg: 312.656
  chromosome:
  - 348eae8b9bbb94616da1b37d61e455
  - d2428cc60dbb86771c31333367e205
  dx_mm: 7.6787231208044515
  dy_mm: -8.334172885049666
  yaw_deg: -0.3744024034224813
  fitness: 21.404716093367362
  from_initial:
    dx_mm: 7.104864873668781
    dy_mm: -8.439783935385913
    yaw_deg: -0.5160293980422683
  swing_mm: 19.864086656524993
- kind: translation
  direction_deg: 12.032
  chromosome:
  - 7c3162784e1c09907aec0ed60f5c7b
  dx_mm: 7.99049709731201
  dy_mm: 1.7030513029011927
  yaw_deg: 0.3592660137260937
  fitness: 3.474523826947866
  from_initial:
    dx_mm: 8.59467250084428
    dy_mm: 1.636787725729673
    yaw_deg: 0.2638393979072188
  swing_mm: 8.420431968707172
- kind: translation
  direction_deg: 66.621
  chromosome:
  - 4947189536406f557eb54414036699
  dx_mm: 7.976292545548223
  dy_mm: 18.450735338453498
  yaw_deg: -0.9463634091022357
  fitness: 8.213030246588332
  from_initial:
    dx_mm: 8.141121606316256
    dy_mm: 19.16045739317627
    yaw_deg: -0.6499515402399322
  swing_mm: 14.685102297021054
- kind: translation
  direction_deg: 344.602
  chromosome:
  - a4664c6f64d3b574311385c87c25b7
  dx_mm: 9.060739873657528
  dy_mm: -2.495409183119855
  yaw_deg: 0.4340676942263018
  fitness: 4.439417334204169
  from_initial:
    dx_mm: 8.640446552652445
    dy_mm: -1.3136063290447537
    yaw_deg: 0.5043664599237501
  swing_mm: 3.957301002040725
- kind: translation
  direction_deg: 49.742
  chromosome:
  - 5b45189536406f557eb54c14036698
  dx_mm: 8.181775687667596
  dy_mm: 9.66198874157913
  yaw_deg: -0.03225896744667
  fitness: 11.169681384797617
  from_initial:
    dx_mm: 8.14690361016163
    dy_mm: 9.732826984948629
    yaw_deg: 0.10314487504860004
  swing_mm: 12.517894827350501
- kind: translation
  direction_deg: 61.535
  chromosome:
  - 4b45189537416f546db54613036698
  dx_mm: 9.7994382160261
  dy_mm: 18.074688356556802
  yaw_deg: -0.21921632984076891
  fitness: 2.5846785329028017
  from_initial:
    dx_mm: 8.985155234669437
    dy_mm: 17.929106140673532
    yaw_deg: -0.24734845491189547
  swing_mm: 5.842219602773969
- kind: translation
  direction_deg: 65.981
  chromosome:
  - 4b45189536416f556db54413036698
  dx_mm: 9.23109578621294
  dy_mm: 20.71518764512333
  yaw_deg: -1.034619245062061
  fitness: 4.258249380876656
  from_initial:
    dx_mm: 9.239131852014921
    dy_mm: 20.65650406180667
    yaw_deg: -0.8262375424012767
  swing_mm: 4.19756658945391
- kind: translation
  direction_deg: 63.642
  chromosome:
  - 4b45189536406f557eb54414036698
  dx_mm: 10.155536209833139
  dy_mm: 20.495967972379262
  yaw_deg: -1.087292388034751
  fitness: 3.6017417605249644
  from_initial:
    dx_mm: 10.117097667573978
    dy_mm: 20.50593491825569
    yaw_deg: -0.8904774666380465
  swing_mm: 3.781146350854368
- kind: translation
  direction_deg: 317.236
  chromosome:
  - 5b588eff3d17976d7d086b26d84159
  dx_mm: 13.056147766576526
  dy_mm: -12.074779959614283
  yaw_deg: 1.327185624213734
  fitness: 2.9297888421674534
  from_initial:
    dx_mm: 12.667680646726557
    dy_mm: -12.21244198941049
    yaw_deg: 1.147069866702091
  swing_mm: 2.774023340333766
- kind: translation
  direction_deg: 317.752
  chromosome:
  - 5b588eff3d17976d7d086b26d8415a
  dx_mm: 13.02795311275824
  dy_mm: -11.832827995438223
  yaw_deg: 1.304305857074152
  fitness: 2.6630150699725923
  from_initial:
    dx_mm: 12.876045842338062
    dy_mm: -11.763017375437828
    yaw_deg: 1.0606099349219693
  swing_mm: 2.5487363370942693
- kind: translation
  direction_deg: 351.44
  chromosome:
  - 3ce2b6e4d53f744cfd9c35ffc598c8
  - 3ce15038a569755dc0b8e47f9598c8
  dx_mm: 13.345294730000463
  dy_mm: -2.008654741745361
  yaw_deg: -6.752563712709519
  fitness: 12.49176538665075
  from_initial:
    dx_mm: 13.589718991435245
    dy_mm: -2.521784705452275
    yaw_deg: -6.935489266407112
  swing_mm: 18.79803640220259
- kind: translation
  direction_deg: 19.616
  chromosome:
  - a4a77027bea6a985db6a928202a2d8
  dx_mm: 12.332433417269584
  dy_mm: 4.395161800638147
  yaw_deg: -0.0836632362245422
  fitness: 8.31967705633998
  from_initial:
    dx_mm: 11.73343025946633
    dy_mm: 3.6691154723886994
    yaw_deg: 0.01186107496397773
  swing_mm: 7.856295733578581
- kind: translation
  direction_deg: 324.877
  chromosome:
  - 5b588efe3d17956d7d086b26d84159
  dx_mm: 14.532305223199726
  dy_mm: -10.222370359591764
  yaw_deg: 0.8829270293738691
  fitness: 5.717580641775424
  from_initial:
    dx_mm: 14.363647743629215
    dy_mm: -9.441313752991228
    yaw_deg: 0.7928375838513477
  swing_mm: 5.240985146200868
- kind: translation
  direction_deg: 337.525
  chromosome:
  - b7c323c5dfbf9d6a16a818f5ea113a
  dx_mm: 15.697658471443457
  dy_mm: -6.494136866402428
  yaw_deg: -0.12626451891220208
  fitness: 6.743580677538164
  from_initial:
    dx_mm: 15.121143735213332
    dy_mm: -5.102977720623713
    yaw_deg: -0.21416650738263457
  swing_mm: 10.686634455639442
- kind: translation
  direction_deg: 346.436
  chromosome:
  - 1cbaef86aa6a1acf956b9ebf208b9f
  dx_mm: 14.507686630598421
  dy_mm: -3.500140163986975
  yaw_deg: 2.7053998331091607
  fitness: 6.45740326632241
  from_initial:
    dx_mm: 12.484423120343102
    dy_mm: -2.9563645478383878
    yaw_deg: 2.5652122629664302
  swing_mm: 9.946942305609168
- kind: translation
  direction_deg: 357.629
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f72
  dx_mm: 15.234004124064448
  dy_mm: -0.6307299770894444
  yaw_deg: 5.269172877763024
  fitness: 2.9388720216367075
  from_initial:
    dx_mm: 14.139770444267409
    dy_mm: -0.788699361910061
    yaw_deg: 5.111148754763326
  swing_mm: 7.859931259779379
- kind: translation
  direction_deg: 32.933
  chromosome:
  - a4a77027bea6e9a5db6a928213a2d8
  dx_mm: 14.869822957745217
  dy_mm: 9.631819247252677
  yaw_deg: -0.6752775302685564
  fitness: 6.846078746276815
  from_initial:
    dx_mm: 14.414773092893757
    dy_mm: 9.03798096036233
    yaw_deg: -1.1802152313899388
  swing_mm: 5.71188202175198
- kind: translation
  direction_deg: 34.624
  chromosome:
  - a4a77027bea6e985db6a928202a2d8
  dx_mm: 15.451012481407316
  dy_mm: 10.6683049398763
  yaw_deg: -1.446761180903239
  fitness: 6.256628143367921
  from_initial:
    dx_mm: 14.196881465067401
    dy_mm: 10.764364387283429
    yaw_deg: -1.4097574778998456
  swing_mm: 5.443597862072714
- kind: translation
  direction_deg: 356.701
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f32
  dx_mm: 17.75470005637647
  dy_mm: -1.0234185789326669
  yaw_deg: 5.7347603459675085
  fitness: 2.6352176487762655
  from_initial:
    dx_mm: 16.989295605078095
    dy_mm: -1.0903884480322652
    yaw_deg: 5.663138786620906
  swing_mm: 8.052226440492603
- kind: translation
  direction_deg: 20.373
  chromosome:
  - 2dad73981dfaceecc8798e9731f344
  dx_mm: 17.553668017852797
  dy_mm: 6.51888970449801
  yaw_deg: 1.9045796336711212
  fitness: 14.744597589546549
  from_initial:
    dx_mm: 18.689708778361467
    dy_mm: 7.977134290932142
    yaw_deg: 1.968848990752708
  swing_mm: 12.369973226937287
- kind: translation
  direction_deg: 28.549
  chromosome:
  - a4a77027bea6e9a5db6a928202a2d8
  dx_mm: 16.090333399753252
  dy_mm: 8.754016013282005
  yaw_deg: -0.312927276105447
  fitness: 7.403987827791411
  from_initial:
    dx_mm: 16.71282204173385
    dy_mm: 8.599266908603829
    yaw_deg: -0.6346856331147642
  swing_mm: 6.330534341991215
- kind: translation
  direction_deg: 307.987
  chromosome:
  - 74ceae8b9bbb94616ca1337d61e415
  - d2429ece0dbb86f71c31333367e205
  dx_mm: 18.764039635623618
  dy_mm: -24.028303777136117
  yaw_deg: -4.655766191870356
  fitness: 21.396103520545733
  from_initial:
    dx_mm: 18.473566328432447
    dy_mm: -24.005461679916685
    yaw_deg: -4.413482127711527
  swing_mm: 21.26046572116961
- kind: translation
  direction_deg: 357.898
  chromosome:
  - 1dbaeb86ac2b1d8d5d6b9e9f109f72
  dx_mm: 18.16812797940385
  dy_mm: -0.6668207214342818
  yaw_deg: 5.544193272288101
  fitness: 1.510805004230855
  from_initial:
    dx_mm: 17.49811371407335
    dy_mm: -0.7917752272839423
    yaw_deg: 5.383918239730579
  swing_mm: 7.87963045975542
- kind: translation
  direction_deg: 10.787
  chromosome:
  - 2dad73981dfbcee4c8798e8202a2d8
  dx_mm: 19.352965903087842
  dy_mm: 3.687209654253287
  yaw_deg: 2.899766828139015
  fitness: 16.518208261639266
  from_initial:
    dx_mm: 19.58036919803829
    dy_mm: 4.261625946475884
    yaw_deg: 2.860799562923618
  swing_mm: 15.880208704754002
- kind: translation
  direction_deg: 298.888
  chromosome:
  - 748eae0b9abb94617ca1337d71e415
  - d2228cce09bb86779c31333367f105
  dx_mm: 20.442501425025206
  dy_mm: -37.049215202920465
  yaw_deg: -2.931835387364609
  fitness: 15.68721150527881
  from_initial:
    dx_mm: 19.915008751915263
    dy_mm: -36.543247764252726
    yaw_deg: -3.0254002956541464
  swing_mm: 14.240143628822594
- kind: translation
  direction_deg: 302.642
  chromosome:
  - 748eae0b9abb94616ca1337d71e415
  - d2628cce09bb86779c31333367e205
  dx_mm: 20.31109252503537
  dy_mm: -31.708357570413902
  yaw_deg: 0.10936765125362154
  fitness: 8.733804568438877
  from_initial:
    dx_mm: 19.682526563162682
    dy_mm: -31.853782653332058
    yaw_deg: 0.08722860722236926
  swing_mm: 9.886792878488118
- kind: translation
  direction_deg: 353.723
  chromosome:
  - d157c07885c183dbbbf0bb7200e028
  dx_mm: 21.160982255946426
  dy_mm: -2.3275309474860375
  yaw_deg: 5.441684555442679
  fitness: 6.352951473373604
  from_initial:
    dx_mm: 27.02194674086011
    dy_mm: -2.302105138727107
    yaw_deg: 7.37204015995564
  swing_mm: 5.75292818848325
- kind: translation
  direction_deg: 359.324
  chromosome:
  - f563e18885b784db9cf1bb8101e118
  dx_mm: 20.53220197589126
  dy_mm: -0.2421904222071235
  yaw_deg: 4.117588981353077
  fitness: 7.5833587165972745
  from_initial:
    dx_mm: 20.58200848761792
    dy_mm: -0.2486907298523367
    yaw_deg: 4.233365681061087
  swing_mm: 7.203366895421377
- kind: translation
  direction_deg: 8.216
  chromosome:
  - 1dbaff86ac2b5c9d5d6b9e9f109f32
  dx_mm: 21.405544477752073
  dy_mm: 3.090754399508651
  yaw_deg: 5.388383233237011
  fitness: 9.574061795020945
  from_initial:
    dx_mm: 21.443544667256702
    dy_mm: 2.8507292344878996
    yaw_deg: 5.495838090422584
  swing_mm: 8.73451700289722
- kind: translation
  direction_deg: 349.163
  chromosome:
  - 1cbaef86aa6a1acf956b9ebf008b9f
  dx_mm: 23.162055493827904
  dy_mm: -4.434004051599151
  yaw_deg: 4.370433236266644
  fitness: 5.966147342874228
  from_initial:
    dx_mm: 21.915960308497837
    dy_mm: -4.00905631476809
    yaw_deg: 4.275493248372456
  swing_mm: 9.315015176017946
- kind: translation
  direction_deg: 352.475
  chromosome:
  - 1cbaef86aa6a0adf956b9ebf008b9f
  dx_mm: 22.77697471352763
  dy_mm: -3.0088903014486075
  yaw_deg: 3.2677372020423032
  fitness: 4.07570838846482
  from_initial:
    dx_mm: 21.664947717810442
    dy_mm: -2.721222097353391
    yaw_deg: 3.2312434421614413
  swing_mm: 8.403329699762132
- kind: translation
  direction_deg: 0.989
  chromosome:
  - 1b9a1dfe2fe70f448d7c2453777a4c
  dx_mm: 23.994504512536388
  dy_mm: 0.4143447420717763
  yaw_deg: -4.684678477504667
  fitness: 7.488838149027406
  from_initial:
    dx_mm: 27.30318104735305
    dy_mm: 1.8397853192090092
    yaw_deg: -5.769091188972551
  swing_mm: 5.830060201140189
- kind: translation
  direction_deg: 349.234
  chromosome:
  - 1dbaef8eaa7a1ad79d6b9ebf008f72
  dx_mm: 25.547416059028585
  dy_mm: -4.857735206364422
  yaw_deg: 6.566397447332422
  fitness: 7.906367338725827
  from_initial:
    dx_mm: 24.849698091087774
    dy_mm: -5.717268413250129
    yaw_deg: 6.140063375870071
  swing_mm: 8.620715502788348
- kind: translation
  direction_deg: 356.36
  chromosome:
  - f563f18885b384db9cf0bb8101e118
  dx_mm: 25.072456988262353
  dy_mm: -1.5949285262378126
  yaw_deg: 5.744304703482197
  fitness: 7.477297048560046
  from_initial:
    dx_mm: 24.422871897339945
    dy_mm: -1.6150399019177657
    yaw_deg: 5.737649935615624
  swing_mm: 7.105122055993295
- kind: translation
  direction_deg: 1.088
  chromosome:
  - 1b9a1dfe2fe50f44cd7c245377784c
  dx_mm: 25.90331166191673
  dy_mm: 0.49198838380766674
  yaw_deg: -5.057237669134258
  fitness: 3.2275070633809495
  from_initial:
    dx_mm: 25.448352096834903
    dy_mm: 0.356039469277933
    yaw_deg: -5.260098049983217
  swing_mm: 2.5586326674835025
- kind: translation
  direction_deg: 356.005
  chromosome:
  - 8b9cf34c87cba3fad43b0060c08e21
  - 16eace63dc4483fad489bc71d60792
  - 16eace63dc44655662899ce9d60792
  dx_mm: 26.460424676454444
  dy_mm: -1.8478471432406445
  yaw_deg: 0.9218827903373314
  fitness: 32.48342073478143
  from_initial:
    dx_mm: 25.513572849085627
    dy_mm: -8.304748537094891
    yaw_deg: 4.917326978977091
  swing_mm: 24.19185630330431
- kind: translation
  direction_deg: 48.592
  chromosome:
  - 8b71519e1bea5ecc826b9e93762444
  - 2dad73981dfaceeccc798e9731f344
  dx_mm: 27.921745797650807
  dy_mm: 31.66155738809899
  yaw_deg: -0.610887911476304
  fitness: 11.233423190544068
  from_initial:
    dx_mm: 28.002434029297223
    dy_mm: 31.49699709335632
    yaw_deg: -0.6453044022483186
  swing_mm: 9.747683694366769
- kind: translation
  direction_deg: 315.557
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2529cce0cbb86771c31333367e205
  dx_mm: 29.071248907007487
  dy_mm: -28.511479626139252
  yaw_deg: -0.12023772141619511
  fitness: 10.118001297636514
  from_initial:
    dx_mm: 28.54853261925548
    dy_mm: -28.071069319504403
    yaw_deg: -0.3209275687954196
  swing_mm: 8.732803763765038
- kind: translation
  direction_deg: 39.961
  chromosome:
  - e32278e11bc4db7e0a38c76511c18e
  dx_mm: 29.543412815259735
  dy_mm: 24.75570146721044
  yaw_deg: -0.30745874803794665
  fitness: 25.683009286589364
  from_initial:
    dx_mm: 28.822805540839553
    dy_mm: 24.10116765746049
    yaw_deg: -0.12599240880533633
  swing_mm: 24.94551586141362
- kind: translation
  direction_deg: 317.593
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86771c31333367e205
  dx_mm: 30.964274795037397
  dy_mm: -28.281179479877512
  yaw_deg: -1.1150057877848143
  fitness: 9.32630805034881
  from_initial:
    dx_mm: 29.233625166121335
    dy_mm: -27.903583124557862
    yaw_deg: -0.061006051861026714
  swing_mm: 7.729448966088822
- kind: translation
  direction_deg: 318.082
  chromosome:
  - 748eae8b9b9b94616ca1337d61e415
  - d2428cce0dbb86771c31333367e205
  dx_mm: 30.701294633279836
  dy_mm: -27.56405051515321
  yaw_deg: -2.2374213566005445
  fitness: 7.419945206132039
  from_initial:
    dx_mm: 31.014039800747916
    dy_mm: -27.598755398863403
    yaw_deg: -2.7923670035952592
  swing_mm: 6.695570588441032
- kind: translation
  direction_deg: 356.992
  chromosome:
  - 1dbaef86aa6a1adf9d6b9ebf008f72
  dx_mm: 30.115871463015463
  dy_mm: -1.5826429417971315
  yaw_deg: 6.236871625044866
  fitness: 5.048008692733296
  from_initial:
    dx_mm: 28.52373820613765
    dy_mm: -1.7027301711893565
    yaw_deg: 6.025634156389693
  swing_mm: 5.908488814247864
- kind: translation
  direction_deg: 335.401
  chromosome:
  - 3ce2b6e4d53b744cfd98b5ffc598c8
  - 3ce15038a769755dc0b8e47fc598c8
  dx_mm: 33.8508218910857
  dy_mm: -15.497274365119608
  yaw_deg: -8.165926753370778
  fitness: 12.092320958465915
  from_initial:
    dx_mm: 34.27994355920984
    dy_mm: -15.50051966271149
    yaw_deg: -8.18393210837537
  swing_mm: 17.088533488068734
- kind: translation
  direction_deg: 339.338
  chromosome:
  - b6e56dc60d9c15778bf58968abdb3f
  dx_mm: 32.6097831842676
  dy_mm: -12.297672413269305
  yaw_deg: -0.5289477687332358
  fitness: 29.11892635021129
  from_initial:
    dx_mm: 32.43349239334209
    dy_mm: -13.16214774527952
    yaw_deg: -0.37927278822090077
  swing_mm: 40.15152748812492
- kind: translation
  direction_deg: 349.115
  chromosome:
  - 1dbaef8eaa7a1adf9d6b9ebf008f72
  dx_mm: 33.79158211380102
  dy_mm: -6.498174380580004
  yaw_deg: 4.927066580128251
  fitness: 17.8307576234164
  from_initial:
    dx_mm: 32.4852443928201
    dy_mm: -6.688800941225325
    yaw_deg: 4.841765120368304
  swing_mm: 17.66073314113312
- kind: translation
  direction_deg: 359.126
  chromosome:
  - b60b0d785a43427f2ca5c7b274c20a
  - 6b99a6b4dac1dd81054aa9f590bb30
  dx_mm: 32.03058129197553
  dy_mm: -0.48889459205609126
  yaw_deg: 3.350637312071512
  fitness: 15.148081029844022
  from_initial:
    dx_mm: 32.392299607192506
    dy_mm: -0.82845170007188
    yaw_deg: 3.6709988326615024
  swing_mm: 19.833932009052297
- kind: translation
  direction_deg: 4.829
  chromosome:
  - 6c1e1d22dee20b1d40dc6b5ccb0394
  dx_mm: 33.77827049732137
  dy_mm: 2.853813172947488
  yaw_deg: -0.7600840805042738
  fitness: 11.148858139769755
  from_initial:
    dx_mm: 33.4954882947972
    dy_mm: 3.0542371608323338
    yaw_deg: -0.8265801792754826
  swing_mm: 40.90837619972778
- kind: translation
  direction_deg: 1.832
  chromosome:
  - b70b0d785a43427f2ca5c7b274c20a
  - 6b99a6b4dac1ed81074aa9f590bb30
  dx_mm: 34.63965723201602
  dy_mm: 1.107941748452915
  yaw_deg: 3.5987973314726927
  fitness: 13.010055034094439
  from_initial:
    dx_mm: 35.16925476339212
    dy_mm: 1.0366435946933399
    yaw_deg: 3.945757226159912
  swing_mm: 14.813789030371824
- kind: translation
  direction_deg: 3.485
  chromosome:
  - b70b0d785a43427f2ca5c7b274c20a
  - 6b9ba6b4dac1ed81074aa9fd90bb30
  dx_mm: 35.34170556812828
  dy_mm: 2.1524765501911096
  yaw_deg: 4.388642448190099
  fitness: 10.142371375401634
  from_initial:
    dx_mm: 36.14435773204459
    dy_mm: 1.9942932289455055
    yaw_deg: 4.717339507289037
  swing_mm: 14.381613636523712
- kind: translation
  direction_deg: 355.302
  chromosome:
  - 3ce2b6e4d53f744cfd9c35ffc598c8
  - 3ce15038a569555dc0b8e47f9598c8
  dx_mm: 36.729515130527396
  dy_mm: -3.0186504805221333
  yaw_deg: -8.933269981636272
  fitness: 8.328235282688595
  from_initial:
    dx_mm: 36.89285802369355
    dy_mm: -3.670097347797484
    yaw_deg: -9.18673682063135
  swing_mm: 15.126364929727304
- kind: translation
  direction_deg: 5.804
  chromosome:
  - 6c1e1d22dee20b1d40ec6b5ccb0394
  dx_mm: 36.441684835874995
  dy_mm: 3.7044710834480434
  yaw_deg: -0.7765082667291634
  fitness: 7.034441813623622
  from_initial:
    dx_mm: 36.27213775038253
    dy_mm: 3.8606750486455788
    yaw_deg: -0.8472990086776351
  swing_mm: 41.54964418492407
- kind: rotation
  rotation: cw
  chromosome:
  - 7b24637f7d4c0a9c0eed1ee70f447e
  dx_mm: -0.9847691254532799
  dy_mm: 1.165902240645458
  yaw_deg: -2.1176711871392757
  fitness: 18.81527113825843
  from_initial:
    dx_mm: -0.716375806635677
    dy_mm: 1.8947608197892944
    yaw_deg: -2.1343904388804744
  swing_mm: 16.908351617604822
- kind: rotation
  rotation: cw
  chromosome:
  - 883e3c09926add0cb50f557d7c3364
  dx_mm: -0.4436019459570655
  dy_mm: 2.7663357963444284
  yaw_deg: -0.8782116433434046
  fitness: 17.075351198865512
  from_initial:
    dx_mm: -1.3818522918089662
    dy_mm: 7.294529852933482
    yaw_deg: -1.808969936999532
  swing_mm: 13.91153280507105
- kind: rotation
  rotation: ccw
  chromosome:
  - b70b0d785a43427d68bc0ed607578a
  dx_mm: -1.7602268119316116
  dy_mm: 0.46808176937501333
  yaw_deg: 0.4975050380051908
  fitness: 7.0326592061324025
  from_initial:
    dx_mm: -2.619834488019578
    dy_mm: 0.7496132546327106
    yaw_deg: 0.6576440521413464
  swing_mm: 5.218377167870439
- kind: rotation
  rotation: ccw
  chromosome:
  - 96fd5256fd76b84d314fe7e2b0c444
  dx_mm: -0.725056235930464
  dy_mm: -1.8009097893069508
  yaw_deg: 4.118750381617086
  fitness: 17.096426270105983
  from_initial:
    dx_mm: -0.9986977459804712
    dy_mm: -2.5050929295396247
    yaw_deg: 3.9129398452469575
  swing_mm: 15.113821390391422
