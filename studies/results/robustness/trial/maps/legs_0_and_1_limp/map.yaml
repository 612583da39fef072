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
  step_cells: 164
  good_step_cells: 1
  turn_cells: 11
  qd_score: 1943.112
  commit: f13ea0a
  command: bsdrake map --out studies/results/robustness/trial/maps/legs_0_and_1_limp
    --workers 2 --profile map-damaged --world studies/worlds/damage_classes.yaml legs_0_and_1_limp
    --from studies/results/map
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - f66f8288b1e283cd8cf0aa9303e11a
  dx_mm: 17.735537429613807
  dy_mm: 0.6661813600081107
  yaw_deg: 10.469426426928353
  fitness: 7.533289164608547
  from_initial:
    dx_mm: 18.893373053560616
    dy_mm: 1.0668223212452725
    yaw_deg: 11.168110331499872
  swing_mm: 5.000575062643975
- kind: translation
  direction_deg: 45.0
  chromosome:
  - a477a91a0603e9f86d74489d9832fa
  dx_mm: 13.750994728856154
  dy_mm: 16.09632936649869
  yaw_deg: -10.037912228798394
  fitness: 12.237660577193335
  from_initial:
    dx_mm: 13.990959891602918
    dy_mm: 15.297554027524336
    yaw_deg: -10.605533271782624
  swing_mm: 9.363407304766406
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 01e119f76e8787b1e283db9df57ce6
  - ebe121e788823cf33060f47b755de0
  dx_mm: 3.0446528776031396
  dy_mm: 19.858845763649093
  yaw_deg: 6.384435690858262
  fitness: 24.19874333882285
  from_initial:
    dx_mm: 8.648609914077301
    dy_mm: 24.62672221916163
    yaw_deg: 8.298468916102001
  swing_mm: 29.69169030375777
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 497efac84f4b2a42ea3f82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -14.756760198248116
  dy_mm: 13.346654462626047
  yaw_deg: -13.644520113995595
  fitness: 20.63498604529001
  from_initial:
    dx_mm: -8.076028525137922
    dy_mm: 17.524938527523656
    yaw_deg: -12.3629823321118
  swing_mm: 19.683850233839074
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7b2463777d4c0a9c0eee1ee70f447e
  dx_mm: -19.901080772971444
  dy_mm: 2.15355107162219
  yaw_deg: -1.6724842599765957
  fitness: 11.057342063094946
  from_initial:
    dx_mm: -12.393114310521659
    dy_mm: 2.0359545543771542
    yaw_deg: -2.516461759311529
  swing_mm: 14.514285707477827
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 5b473cd0b74d9e13632ad6270936ce
  - 9bc81cbd92d9e8c93b5eaef4796726
  dx_mm: -15.67514267112373
  dy_mm: -15.561760984505916
  yaw_deg: -2.0456246118898087
  fitness: 24.232743554388424
  from_initial:
    dx_mm: -5.596023250763044
    dy_mm: -9.588506425387864
    yaw_deg: -1.7138291099893752
  swing_mm: 20.567114476231033
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86771c31333367e205
  dx_mm: -0.9072877207330511
  dy_mm: -16.105311317718606
  yaw_deg: 7.042958564276706
  fitness: 12.81638188648036
  from_initial:
    dx_mm: -0.05159715291940077
    dy_mm: -12.480551242526948
    yaw_deg: 7.515088114242498
  swing_mm: 8.33922801310628
- kind: translation
  direction_deg: 315.0
  chromosome:
  - b4d1a393c64103ab47c5784128bbd2
  - afc79b8d9b7fcce5bccc50bd77bd89
  dx_mm: 14.024480643965047
  dy_mm: -16.423711271463127
  yaw_deg: 11.258000986352183
  fitness: 35.85252764481363
  from_initial:
    dx_mm: 22.446130351841685
    dy_mm: -12.008363036164587
    yaw_deg: 8.805093396609891
  swing_mm: 27.26699661847957
- kind: rotation
  rotation: ccw
  chromosome:
  - 86b0ad92def8f0aa9001e27dbe1ee2
  dx_mm: 0.5411303025454242
  dy_mm: 0.017552611255553074
  yaw_deg: 11.167559842491382
  fitness: 50.51366575389265
  from_initial:
    dx_mm: 4.628937999232898
    dy_mm: 8.676397934362349
    yaw_deg: 9.009575803437277
  swing_mm: 37.746937141895756
- kind: rotation
  rotation: cw
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161e588823cf33060f479755de0
  dx_mm: -1.7907448640880732
  dy_mm: 4.3876434184114155
  yaw_deg: -12.173979985484634
  fitness: 16.342976447305745
  from_initial:
    dx_mm: 0.2590450587522968
    dy_mm: 2.362005528402164
    yaw_deg: -12.906689923648502
  swing_mm: 10.196329901981082
repertoire:
- kind: translation
  direction_deg: 167.117
  chromosome:
  - c568412c83d2b4d1a3b3c24101ab4d
  - ccd4bc77fd49afc71b8d9b6fcce4be
  dx_mm: -35.30185912973184
  dy_mm: 8.074251106622613
  yaw_deg: 0.77428293680792
  fitness: 35.17433481313499
  from_initial:
    dx_mm: -34.87159967268909
    dy_mm: 25.06746776240856
    yaw_deg: 1.1577791500458214
  swing_mm: 27.85243931011986
- kind: translation
  direction_deg: 193.205
  chromosome:
  - a28157d386460361a19bfc5641e4e3
  dx_mm: -20.34244185038128
  dy_mm: -4.773283253252098
  yaw_deg: 0.05852704812748055
  fitness: 27.244068663355765
  from_initial:
    dx_mm: -12.960007530451536
    dy_mm: 14.771542872446881
    yaw_deg: 2.6327635084178533
  swing_mm: 17.737011178858694
- kind: translation
  direction_deg: 170.528
  chromosome:
  - 7b246377694c0a9c0eee3ee70f447e
  dx_mm: -21.907287031794556
  dy_mm: 3.6548750389527855
  yaw_deg: -2.6334128760421276
  fitness: 9.842350577337275
  from_initial:
    dx_mm: -14.479104912037501
    dy_mm: 2.3552961695602916
    yaw_deg: -3.2663087489447435
  swing_mm: 15.156695326912748
- kind: translation
  direction_deg: 150.231
  chromosome:
  - a4664c6f64d3b574311385c87c26c4
  - ce1143ceb6e32140cd69a297debd95
  dx_mm: -20.6522400771938
  dy_mm: 11.812746015339455
  yaw_deg: -15.612972276338763
  fitness: 45.3279243971228
  from_initial:
    dx_mm: 10.757964470486241
    dy_mm: 4.424233058430706
    yaw_deg: -24.218399284553534
  swing_mm: 42.12716543920746
- kind: translation
  direction_deg: 215.793
  chromosome:
  - 3a87befe54b04c3dbe4b2e5cd75c2d
  - 3a87be331241726490512e5cd75c2d
  - 3397be3312417663905438c48802b6
  - 33ab423312417264905038e4c802b6
  dx_mm: -18.893012225080646
  dy_mm: -13.622799035370932
  yaw_deg: -0.41499768387986063
  fitness: 27.212609310104575
  from_initial:
    dx_mm: 0.058981116207086466
    dy_mm: -7.7755581460801135
    yaw_deg: -0.19939801038614907
  swing_mm: 37.97928862056798
- kind: translation
  direction_deg: 173.824
  chromosome:
  - 7b2463777d4c0a9c0eee1ee70f447e
  dx_mm: -19.901080772971444
  dy_mm: 2.15355107162219
  yaw_deg: -1.6724842599765957
  fitness: 11.057342063094946
  from_initial:
    dx_mm: -12.393114310521659
    dy_mm: 2.0359545543771542
    yaw_deg: -2.516461759311529
  swing_mm: 14.514285707477827
- kind: translation
  direction_deg: 139.334
  chromosome:
  - a29178d200c6814ac87ffc6641d2b3
  dx_mm: -18.15495388332978
  dy_mm: 15.596958208130342
  yaw_deg: -10.634686773514705
  fitness: 19.739930715483837
  from_initial:
    dx_mm: -17.997418242252625
    dy_mm: 14.512545784428584
    yaw_deg: -9.341829842895905
  swing_mm: 13.359409787874183
- kind: translation
  direction_deg: 167.472
  chromosome:
  - 742444876a3f0da44bfe1fd71f447d
  dx_mm: -16.656474546673135
  dy_mm: 3.7012611005276748
  yaw_deg: -4.28582799638888
  fitness: 7.131059623459035
  from_initial:
    dx_mm: -6.385053650485464
    dy_mm: 2.7638640730543833
    yaw_deg: -5.874012501548337
  swing_mm: 20.29901029631279
- kind: translation
  direction_deg: 154.741
  chromosome:
  - 7c2353777a3d2b9a4dfe0fe70f448d
  dx_mm: -16.287605732721076
  dy_mm: 7.68474939476946
  yaw_deg: -8.286021363378772
  fitness: 6.089635160824704
  from_initial:
    dx_mm: -10.088731264604823
    dy_mm: 5.8689621271693815
    yaw_deg: -8.128727075819645
  swing_mm: 5.69478809341842
- kind: translation
  direction_deg: 149.786
  chromosome:
  - a5c7b374c20ab74b0d785a43427f2d
  - 4aa9f590bb306b99a6b4dac1ed8907
  dx_mm: -17.31971680289902
  dy_mm: 10.086171385628788
  yaw_deg: 2.476960807106133
  fitness: 46.21118908818847
  from_initial:
    dx_mm: -8.230865469481863
    dy_mm: 14.446607320214135
    yaw_deg: 2.0718333379859066
  swing_mm: 40.794996947840566
- kind: translation
  direction_deg: 133.528
  chromosome:
  - a29178d200c6815ac87ffc6641d2b3
  dx_mm: -17.00490857253117
  dy_mm: 17.902051322887814
  yaw_deg: -8.84550197185749
  fitness: 21.63847974494372
  from_initial:
    dx_mm: -15.984542593824019
    dy_mm: 14.597972005866762
    yaw_deg: -9.744130441915019
  swing_mm: 14.023004259721345
- kind: translation
  direction_deg: 224.792
  chromosome:
  - 5b473cd0b74d9e13632ad6270936ce
  - 9bc81cbd92d9e8c93b5eaef4796726
  dx_mm: -15.67514267112373
  dy_mm: -15.561760984505916
  yaw_deg: -2.0456246118898087
  fitness: 24.232743554388424
  from_initial:
    dx_mm: -5.596023250763044
    dy_mm: -9.588506425387864
    yaw_deg: -1.7138291099893752
  swing_mm: 20.567114476231033
- kind: translation
  direction_deg: 181.88
  chromosome:
  - 496efac84f4b2852ea3f82ab148573
  - 5c9c4c3cdeda6ab9b9b4bae6fc8956
  dx_mm: -15.14040953338901
  dy_mm: -0.49697357539119125
  yaw_deg: 2.596461132086372
  fitness: 40.61911508973172
  from_initial:
    dx_mm: -8.765114980153774
    dy_mm: 35.25933828116111
    yaw_deg: 10.434644108644775
  swing_mm: 31.71123550892129
- kind: translation
  direction_deg: 165.837
  chromosome:
  - 7b2444778a2c0ca16afe1fd70f448e
  dx_mm: -14.868833991454162
  dy_mm: 3.752160156622072
  yaw_deg: -2.985956799047723
  fitness: 9.630023713501192
  from_initial:
    dx_mm: -2.042247887437823
    dy_mm: -0.17074340451175654
    yaw_deg: -4.694262137187143
  swing_mm: 16.83504545636766
- kind: translation
  direction_deg: 148.613
  chromosome:
  - 497e7ac84f4b2942ea3f82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -15.86643999869782
  dy_mm: 9.679923956712363
  yaw_deg: -14.07334195619326
  fitness: 13.387213692992585
  from_initial:
    dx_mm: -14.174127296355
    dy_mm: 19.40262627151507
    yaw_deg: -12.968975312233741
  swing_mm: 18.61788026694318
- kind: translation
  direction_deg: 137.872
  chromosome:
  - 497efac84f4b2a42ea3f82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -14.756760198248116
  dy_mm: 13.346654462626047
  yaw_deg: -13.644520113995595
  fitness: 20.63498604529001
  from_initial:
    dx_mm: -8.076028525137922
    dy_mm: 17.524938527523656
    yaw_deg: -12.3629823321118
  swing_mm: 19.683850233839074
- kind: translation
  direction_deg: 248.263
  chromosome:
  - d289d502fd8225968871280c0dfa9d
  - e0a601b13da226949c7c3d97297aad
  dx_mm: -13.486007538314507
  dy_mm: -33.82569553954805
  yaw_deg: 3.276999563023481
  fitness: 26.184517017500145
  from_initial:
    dx_mm: -2.237499841068234
    dy_mm: -39.7729491429422
    yaw_deg: 0.31275917430874806
  swing_mm: 22.017111328283534
- kind: translation
  direction_deg: 246.65
  chromosome:
  - 2aa701b33d822596a871280c0dfa9d
  - e0a601b13da226949c7c3d97297aad
  dx_mm: -13.61344142216991
  dy_mm: -31.534694566776018
  yaw_deg: 5.154568088257236
  fitness: 24.074602419135587
  from_initial:
    dx_mm: -3.448839812524883
    dy_mm: -38.271549799233185
    yaw_deg: 2.194502506915496
  swing_mm: 19.9760529419899
- kind: translation
  direction_deg: 192.506
  chromosome:
  - fc60ae2ebc29627294e13ae56d2bbd
  dx_mm: -13.479181487236561
  dy_mm: -2.9897648243364126
  yaw_deg: 1.7565264808144256
  fitness: 14.523740814195058
  from_initial:
    dx_mm: -15.276422069851153
    dy_mm: 3.0198985050456244
    yaw_deg: 3.6782383385507593
  swing_mm: 27.848037030086864
- kind: translation
  direction_deg: 182.391
  chromosome:
  - fc99474aabfd90aa926ab9aeb4bae7
  dx_mm: -13.606837654561382
  dy_mm: -0.5681326401556864
  yaw_deg: 4.016957630704891
  fitness: 18.792123790588484
  from_initial:
    dx_mm: -10.450510962154514
    dy_mm: 1.5827530590528043
    yaw_deg: 4.3267941087078805
  swing_mm: 21.10157735542817
- kind: translation
  direction_deg: 139.233
  chromosome:
  - 4aabcea0aa726ab9b9b4bae6fc8956
  dx_mm: -12.851874324050538
  dy_mm: 11.080665500553348
  yaw_deg: 0.05751024871864768
  fitness: 32.236102798224124
  from_initial:
    dx_mm: -3.9491592418752646
    dy_mm: 10.340802062752191
    yaw_deg: -0.49821204634524136
  swing_mm: 29.7606758986782
- kind: translation
  direction_deg: 244.595
  chromosome:
  - d289d502d85e5fbc225249b851e0dd
  - 87bae283db8df0ab8513f12bf46fe9
  dx_mm: -11.125179788102777
  dy_mm: -23.424267962462437
  yaw_deg: 8.049870661325778
  fitness: 28.474298625906258
  from_initial:
    dx_mm: -6.928189398928872
    dy_mm: 4.306889534435939
    yaw_deg: 10.56620206017991
  swing_mm: 25.591040760799526
- kind: translation
  direction_deg: 225.219
  chromosome:
  - 3287befe54b24c3dbe4b2e5cd75c2d
  - 3a87be331241f26490512e5cd75c2f
  - 3397be3312417663905478c48802b6
  - 33ab423332617264905038e4c802b6
  dx_mm: -10.179567564253242
  dy_mm: -10.257832396931565
  yaw_deg: 1.3350493488625197
  fitness: 17.017142026986114
  from_initial:
    dx_mm: 1.5478051782185578
    dy_mm: -2.7645456792277514
    yaw_deg: 1.684605942078474
  swing_mm: 40.383021999301526
- kind: translation
  direction_deg: 188.226
  chromosome:
  - 9e7b87a48d3345ad5066f19981d116
  - 980db45106a03b8faad1fde13a389c
  dx_mm: -11.432019649530515
  dy_mm: -1.6527657175214219
  yaw_deg: -4.332085538167352
  fitness: 14.453901578992074
  from_initial:
    dx_mm: -10.09481555570231
    dy_mm: -1.6479219648352985
    yaw_deg: -3.946240376036628
  swing_mm: 9.656030393960217
- kind: translation
  direction_deg: 133.493
  chromosome:
  - 497efac84f4b2a42ea3e82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -10.100810312317908
  dy_mm: 10.646490951427328
  yaw_deg: -11.304815626361144
  fitness: 18.288254126706935
  from_initial:
    dx_mm: -6.724711712218564
    dy_mm: 21.125651548366356
    yaw_deg: -10.620187670364361
  swing_mm: 16.73164884203079
- kind: translation
  direction_deg: 246.94
  chromosome:
  - ff1fd30f45029644426f558e299268
  - 63314e38dfdc550bfd1dea4ef2daea
  dx_mm: -8.619590146508491
  dy_mm: -20.247646081336917
  yaw_deg: 3.5829467536167563
  fitness: 23.61078866758213
  from_initial:
    dx_mm: 4.671597380737328
    dy_mm: -13.171384724196217
    yaw_deg: 2.2775849808828457
  swing_mm: 37.870063706908255
- kind: translation
  direction_deg: 245.788
  chromosome:
  - ff1fd32f45029664426f558e299268
  - 63314638dfdc550bfd1dea4ef2daea
  dx_mm: -8.09879981986928
  dy_mm: -18.01080773154059
  yaw_deg: 4.282242378444879
  fitness: 23.57894636877493
  from_initial:
    dx_mm: 10.170739829660468
    dy_mm: -13.225241031369578
    yaw_deg: 2.4389189357918966
  swing_mm: 36.581940681793284
- kind: translation
  direction_deg: 234.229
  chromosome:
  - d289d502d85e5fbca25249b851e0dd
  - 87bae283db8df0ab8513f129f56fa9
  dx_mm: -8.023652944254456
  dy_mm: -11.137047990690332
  yaw_deg: 8.784133279295734
  fitness: 25.4017296470895
  from_initial:
    dx_mm: 3.9007378520849136
    dy_mm: 2.0663039041087203
    yaw_deg: 14.423877918275405
  swing_mm: 21.693896926546646
- kind: translation
  direction_deg: 222.284
  chromosome:
  - a29067d386330362b099fc5641d4a3
  dx_mm: -9.769607959451669
  dy_mm: -8.884743616333118
  yaw_deg: 1.86820108939042
  fitness: 22.768855314993534
  from_initial:
    dx_mm: -11.10143766205938
    dy_mm: 9.165077508228375
    yaw_deg: 6.521046708522668
  swing_mm: 19.394082423590508
- kind: translation
  direction_deg: 200.819
  chromosome:
  - fc60ae2ebc296272a4e13ae56d2bbd
  dx_mm: -9.406331282035207
  dy_mm: -3.5767545129070566
  yaw_deg: 1.2404121006698274
  fitness: 10.252285118381582
  from_initial:
    dx_mm: -14.622521904336036
    dy_mm: 3.001024857163193
    yaw_deg: 3.7835966712377878
  swing_mm: 32.41661758179382
- kind: translation
  direction_deg: 174.562
  chromosome:
  - 3af63f5a5d4caae7a52f82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -9.799541128169384
  dy_mm: 0.9328359297794788
  yaw_deg: -7.145089876515909
  fitness: 10.512223288897145
  from_initial:
    dx_mm: 1.396643162298277
    dy_mm: 1.0878527696156828
    yaw_deg: -9.100516290760636
  swing_mm: 32.83321257264463
- kind: translation
  direction_deg: 157.555
  chromosome:
  - b70b8e785a4342849c7c3d97bb7aad
  dx_mm: -9.588124814350808
  dy_mm: 3.960689654437984
  yaw_deg: 1.769462344636655
  fitness: 34.90629014255069
  from_initial:
    dx_mm: 5.079235605556007
    dy_mm: 17.953779032802988
    yaw_deg: 3.6176782614987486
  swing_mm: 34.44581541262008
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 86b0adb2def8f0aa9001e27dfe1ee2
  dx_mm: -8.935290641981542
  dy_mm: 4.111657928196274
  yaw_deg: 4.189671809148619
  fitness: 39.978606655188756
  from_initial:
    dx_mm: 1.04708848834512
    dy_mm: 3.93571606221835
    yaw_deg: 0.8221756509594064
  swing_mm: 40.688979761159054
- kind: translation
  direction_deg: 147.223
  chromosome:
  - fd1abd0f167d7c3364883e3c099268
  - 63315e38dfdc550bfd1dea4ef0daea
  dx_mm: -9.506922962119994
  dy_mm: 6.1215086851023734
  yaw_deg: -0.8589611666763026
  fitness: 43.328976385914984
  from_initial:
    dx_mm: 10.77729872322788
    dy_mm: 7.629249601848584
    yaw_deg: -3.458189932074541
  swing_mm: 39.28713501334506
- kind: translation
  direction_deg: 131.525
  chromosome:
  - ff1fd30f450a9644426f558e354421
  dx_mm: -8.853470078553965
  dy_mm: 9.998136895313088
  yaw_deg: -2.4390140193040413
  fitness: 15.626062246478568
  from_initial:
    dx_mm: -4.81020665363937
    dy_mm: 9.903341670520277
    yaw_deg: -2.0207280558660403
  swing_mm: 11.964898036283126
- kind: translation
  direction_deg: 127.539
  chromosome:
  - a7389410099d1f4c2bdce38e642a91
  dx_mm: -8.308738200905472
  dy_mm: 10.812948597056351
  yaw_deg: -3.656749598703195
  fitness: 10.517561508321936
  from_initial:
    dx_mm: -4.321605725902831
    dy_mm: 12.804016313894351
    yaw_deg: -3.766431641941368
  swing_mm: 10.598313470105133
- kind: translation
  direction_deg: 233.961
  chromosome:
  - 946040e362a27153d4e24510ef608d
  dx_mm: -6.492447115180746
  dy_mm: -8.92329114627144
  yaw_deg: -2.18384171529588
  fitness: 30.23313170802084
  from_initial:
    dx_mm: 12.620035035614375
    dy_mm: -6.620857044694364
    yaw_deg: -4.231863513407601
  swing_mm: 44.85223506103509
- kind: translation
  direction_deg: 204.36
  chromosome:
  - 67fc6641d2b3aa9278d204c6014ac8
  dx_mm: -6.409485415766483
  dy_mm: -2.9020248933757538
  yaw_deg: 0.33003194297099303
  fitness: 12.376659285576782
  from_initial:
    dx_mm: -1.5674607354239378
    dy_mm: -0.4941214413147977
    yaw_deg: 1.1341956074466721
  swing_mm: 23.80124200162584
- kind: translation
  direction_deg: 185.575
  chromosome:
  - 87b1e283cda9f0aa8603e129f66f96
  dx_mm: -6.155904363885854
  dy_mm: -0.6008915591989696
  yaw_deg: 0.7328241500868773
  fitness: 33.531877484375
  from_initial:
    dx_mm: -4.7416530395958585
    dy_mm: 11.096940447080852
    yaw_deg: 1.1835129656334522
  swing_mm: 30.52704260675424
- kind: translation
  direction_deg: 169.575
  chromosome:
  - f6a398aea99da071c438da044596e0
  dx_mm: -6.093578681886068
  dy_mm: 1.1211597497194925
  yaw_deg: 0.7322298938443267
  fitness: 13.866424885736542
  from_initial:
    dx_mm: -3.6084075948356777
    dy_mm: -0.3956702070305846
    yaw_deg: 0.22869019894837506
  swing_mm: 10.497514632288931
- kind: translation
  direction_deg: 139.512
  chromosome:
  - 7d6ba7be2b8c080199fcad3f3e3bd0
  dx_mm: -7.118548670034716
  dy_mm: 6.077258101194245
  yaw_deg: 1.2289917697299713
  fitness: 28.988569227205037
  from_initial:
    dx_mm: -10.65779810436565
    dy_mm: 18.096414414251374
    yaw_deg: 3.076865247194612
  swing_mm: 33.45095889809144
- kind: translation
  direction_deg: 113.439
  chromosome:
  - a4b8c3f6d931d529d861ec9cae48b2
  - 6437e38698d9a1510b173684436d26
  dx_mm: -7.512366303100173
  dy_mm: 17.327501865458544
  yaw_deg: -3.32783736124007
  fitness: 30.17493283955517
  from_initial:
    dx_mm: -1.9941733357621543
    dy_mm: 29.274530683356453
    yaw_deg: -0.8905458357921923
  swing_mm: 29.48652382770197
- kind: translation
  direction_deg: 110.969
  chromosome:
  - 6d35fc4b2e5cd7146d3a07bcfe54b0
  - 7264885038e48842f6238b63331341
  dx_mm: -7.63581761868787
  dy_mm: 19.923696906482732
  yaw_deg: -13.853703149176972
  fitness: 40.41625662447089
  from_initial:
    dx_mm: -1.6811602703051651
    dy_mm: 17.086596444458173
    yaw_deg: -14.60852664290824
  swing_mm: 31.13426953916889
- kind: translation
  direction_deg: 262.517
  chromosome:
  - 2591d37856671079115614aafe6ad0
  dx_mm: -4.269915821603699
  dy_mm: -32.50652696985068
  yaw_deg: 1.0459151233253123
  fitness: 65.80616865966492
  from_initial:
    dx_mm: 0.9342599114390492
    dy_mm: -24.209169049878412
    yaw_deg: 0.4003145700283779
  swing_mm: 56.81202061957825
- kind: translation
  direction_deg: 228.389
  chromosome:
  - 87b1e183dbdcf0aa8403e129f46e97
  dx_mm: -5.280561586843483
  dy_mm: -5.945271702619957
  yaw_deg: 1.66874140166433
  fitness: 15.28569846974018
  from_initial:
    dx_mm: -3.1542811671643576
    dy_mm: 6.234007241366041
    yaw_deg: 1.3769473142263118
  swing_mm: 23.759520708399346
- kind: translation
  direction_deg: 217.946
  chromosome:
  - fc60ae2ebc296a72a4e13ae56d2bbd
  dx_mm: -4.810334140777577
  dy_mm: -3.7509302938222433
  yaw_deg: 0.1317888399478197
  fitness: 5.577392324472772
  from_initial:
    dx_mm: -2.9303318607534217
    dy_mm: -1.452228752992271
    yaw_deg: -0.087540578224245
  swing_mm: 14.946171614284728
- kind: translation
  direction_deg: 182.302
  chromosome:
  - a4b8c3f6c931d529d861ed9c2e48b2
  - 6437e38698d9a1510b173684436d26
  dx_mm: -5.69101131989305
  dy_mm: -0.22876927207691722
  yaw_deg: -9.473018878469324
  fitness: 34.32032773038076
  from_initial:
    dx_mm: -9.61094790234487
    dy_mm: -0.7630728806141664
    yaw_deg: -8.311540339560931
  swing_mm: 29.985640484138493
- kind: translation
  direction_deg: 171.848
  chromosome:
  - 0f557c7c3453684e1c099068fc1ed6
  dx_mm: -5.906416184868345
  dy_mm: 0.8460750351775388
  yaw_deg: 0.722445376657154
  fitness: 48.97673603691012
  from_initial:
    dx_mm: 15.480141153985985
    dy_mm: 0.4637662545651139
    yaw_deg: -1.656783898560919
  swing_mm: 48.938464725134956
- kind: translation
  direction_deg: 159.402
  chromosome:
  - f6a398aea99da071c438da044596f0
  dx_mm: -5.546258199091413
  dy_mm: 2.084472369487046
  yaw_deg: 0.8434318741720693
  fitness: 13.338638495893125
  from_initial:
    dx_mm: -3.6577857446040416
    dy_mm: -0.49669576967763424
    yaw_deg: 0.3699748017324486
  swing_mm: 10.30254260162828
- kind: translation
  direction_deg: 137.588
  chromosome:
  - f6a398aea99da071c438da044590cc
  dx_mm: -4.970667834280896
  dy_mm: 4.540770241241467
  yaw_deg: 0.035097995418376875
  fitness: 14.074702650137262
  from_initial:
    dx_mm: -5.414638400812687
    dy_mm: 2.4970816937464955
    yaw_deg: -0.43789842129878764
  swing_mm: 11.123648010635979
- kind: translation
  direction_deg: 121.494
  chromosome:
  - 080199fcad3f2c3bd07d6da7be2b8d
  dx_mm: -4.474945806014627
  dy_mm: 7.304223824022694
  yaw_deg: 1.7050550579175363
  fitness: 53.31627916704729
  from_initial:
    dx_mm: -4.295897245973818
    dy_mm: -1.0188888345421474
    yaw_deg: 0.5521341097366477
  swing_mm: 48.41487951828836
- kind: translation
  direction_deg: 116.933
  chromosome:
  - 883e3c099268dd0cb50f557d7c3364
  dx_mm: -4.671156233132986
  dy_mm: 9.19423488927157
  yaw_deg: -2.8167270095628045
  fitness: 16.177471642451827
  from_initial:
    dx_mm: -2.154957509619732
    dy_mm: 9.343648524832021
    yaw_deg: -3.0021005363895106
  swing_mm: 12.472177162750846
- kind: translation
  direction_deg: 98.326
  chromosome:
  - 6d3dfc4b2e5cd7542d3a07befe54b0
  - 7264885038e48802f6338b63331341
  dx_mm: -4.078691696033608
  dy_mm: 27.868869663694895
  yaw_deg: -10.972510390613515
  fitness: 34.055960061366115
  from_initial:
    dx_mm: 6.745298014018178
    dy_mm: 26.759196847456767
    yaw_deg: -10.96292528889574
  swing_mm: 32.45236711423658
- kind: translation
  direction_deg: 258.997
  chromosome:
  - 302b9b7f09af7fb3f4d822c0d41f06
  - 9085a7134b80b7048370e01ea944c3
  - 65eb0ba1f88c29fa3bab20fc693126
  dx_mm: -3.9760265815125506
  dy_mm: -20.450074386351172
  yaw_deg: 1.3525109728552165
  fitness: 29.64786589195748
  from_initial:
    dx_mm: -0.5715321237308205
    dy_mm: -16.015915900176243
    yaw_deg: 0.8763560873006493
  swing_mm: 20.51998661196914
- kind: translation
  direction_deg: 258.314
  chromosome:
  - 8885b184db9cf0bb8111e11af563f2
  dx_mm: -3.7163779845195437
  dy_mm: -17.967034493081336
  yaw_deg: 1.529286002308698
  fitness: 9.00236612600903
  from_initial:
    dx_mm: -2.3581314983897195
    dy_mm: -12.650251503073763
    yaw_deg: 2.1076541154284274
  swing_mm: 14.123378331799557
- kind: translation
  direction_deg: 250.828
  chromosome:
  - 7931017a394f09140bfc1ee70f452b
  dx_mm: -3.6857410499310737
  dy_mm: -10.600910258578445
  yaw_deg: -7.608207927435856
  fitness: 60.78991263696906
  from_initial:
    dx_mm: -13.015834880007496
    dy_mm: -0.1366548964536075
    yaw_deg: -2.6848347711539073
  swing_mm: 48.18104892228969
- kind: translation
  direction_deg: 231.104
  chromosome:
  - 0b3d40ec6b5dcb03946c1e1d22ffe2
  dx_mm: -3.9767178354356645
  dy_mm: -4.929055279744981
  yaw_deg: 0.07037481625501821
  fitness: 7.008108423730846
  from_initial:
    dx_mm: -1.416510237818953
    dy_mm: -4.830235763022451
    yaw_deg: 0.04942103089233596
  swing_mm: 7.343402778719199
- kind: translation
  direction_deg: 129.563
  chromosome:
  - f6a398aea99da071c438d8040596f0
  dx_mm: -3.254859786948021
  dy_mm: 3.939615823876668
  yaw_deg: -1.0713914437139502
  fitness: 19.674544965841
  from_initial:
    dx_mm: -2.3111382640860674
    dy_mm: 12.063199096737739
    yaw_deg: -0.43239582572144
  swing_mm: 15.59242300088272
- kind: translation
  direction_deg: 115.666
  chromosome:
  - a0aa736ab9beb4bae6fc89464aabde
  dx_mm: -3.616333572453361
  dy_mm: 7.525519784042364
  yaw_deg: -2.287577565341293
  fitness: 11.135837053770004
  from_initial:
    dx_mm: -2.88313404053539
    dy_mm: 7.605330469101337
    yaw_deg: -2.684680044763994
  swing_mm: 7.73408173364892
- kind: translation
  direction_deg: 108.551
  chromosome:
  - a7389410199d3f4c2bdcc38e642a91
  dx_mm: -2.8616001986085293
  dy_mm: 8.526983171646638
  yaw_deg: 0.5815143239038494
  fitness: 9.549377545439715
  from_initial:
    dx_mm: -0.13523434441529975
    dy_mm: 13.984725117419552
    yaw_deg: 1.221361325891285
  swing_mm: 9.425189413188765
- kind: translation
  direction_deg: 100.851
  chromosome:
  - 8aa31b393bd6c30debba7ff5471ab0
  - 8aa31fa77bd6c30dcf3a25d5571f80
  dx_mm: -2.2094025723130932
  dy_mm: 11.52665992854022
  yaw_deg: -9.909127621492535
  fitness: 16.26854258120046
  from_initial:
    dx_mm: -1.4471973750703822
    dy_mm: 7.305962753370921
    yaw_deg: -10.39472229979832
  swing_mm: 11.170538539746643
- kind: translation
  direction_deg: 100.225
  chromosome:
  - 8aa31b393bd6c30debba7df5471ab0
  - 8aa31fa77bd6c30dcf3a25d5571f80
  dx_mm: -2.2107201750392207
  dy_mm: 12.255975014097867
  yaw_deg: -10.108586089965353
  fitness: 16.295191106256322
  from_initial:
    dx_mm: -1.0901483374892764
    dy_mm: 6.564951789930941
    yaw_deg: -10.104808200669833
  swing_mm: 10.661196210423835
- kind: translation
  direction_deg: 266.776
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86771c31333367e205
  dx_mm: -0.9072877207330511
  dy_mm: -16.105311317718606
  yaw_deg: 7.042958564276706
  fitness: 12.81638188648036
  from_initial:
    dx_mm: -0.05159715291940077
    dy_mm: -12.480551242526948
    yaw_deg: 7.515088114242498
  swing_mm: 8.33922801310628
- kind: translation
  direction_deg: 267.399
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -0.3939933431558922
  dy_mm: -8.672785066276731
  yaw_deg: -2.56503360821746
  fitness: 53.9392950821589
  from_initial:
    dx_mm: 3.927010605736159
    dy_mm: 6.497001483621824
    yaw_deg: -1.5506586376724563
  swing_mm: 44.34424617943271
- kind: translation
  direction_deg: 253.366
  chromosome:
  - 8aa31b393bd6c30debba7ef5471ab0
  - 8aa31fa73bd6430debba7ff54712b0
  - 8aa30fa77bd4c30dcf7a25d5571f80
  dx_mm: -1.562130497647384
  dy_mm: -5.228630421520925
  yaw_deg: 0.36389091722969963
  fitness: 47.08114334421745
  from_initial:
    dx_mm: 11.207757385028879
    dy_mm: -13.115314641452514
    yaw_deg: -1.9919114118977488
  swing_mm: 40.2541934448596
- kind: translation
  direction_deg: 103.288
  chromosome:
  - fe1fe70f448d66849c7c3d97297aad
  dx_mm: -1.283722628124841
  dy_mm: 5.435540071949651
  yaw_deg: 0.2414220980061349
  fitness: 3.4677440810097906
  from_initial:
    dx_mm: -1.2448909451398718
    dy_mm: 5.715675770181613
    yaw_deg: 0.3561838421993849
  swing_mm: 4.174286508601456
- kind: translation
  direction_deg: 97.801
  chromosome:
  - 90a9736bb92eb4beeefd89475a8bce
  dx_mm: -1.0052491638522092
  dy_mm: 7.337355555148713
  yaw_deg: -4.863342278677691
  fitness: 13.202201165191967
  from_initial:
    dx_mm: 0.4090006131020799
    dy_mm: 5.692453672059253
    yaw_deg: -4.999281622942131
  swing_mm: 10.512692243808365
- kind: translation
  direction_deg: 97.663
  chromosome:
  - a73c9410199d4f4c2bdcc38e642a91
  dx_mm: -1.0900388350535004
  dy_mm: 8.101097492096388
  yaw_deg: 0.8672924912039159
  fitness: 9.088511317631367
  from_initial:
    dx_mm: -0.0961000550130544
    dy_mm: 12.089462198135443
    yaw_deg: 1.233151616268351
  swing_mm: 11.290598869152204
- kind: translation
  direction_deg: 95.755
  chromosome:
  - 712a0cadd3ad2ea266633d82259610
  - 7c3d97297aade0a601b13da226949c
  dx_mm: -1.115101553259299
  dy_mm: 11.065228471639003
  yaw_deg: 0.8420894835877047
  fitness: 37.1211628701061
  from_initial:
    dx_mm: 1.774775099165887
    dy_mm: 13.915288790856836
    yaw_deg: 1.2031974020119356
  swing_mm: 30.466369102197532
- kind: translation
  direction_deg: 97.056
  chromosome:
  - 487208d55d4a58fdf9f6e6b8e98e03
  dx_mm: -1.683637143368899
  dy_mm: 13.60260440837093
  yaw_deg: 0.2124778055024765
  fitness: 61.87880394656249
  from_initial:
    dx_mm: 8.450636969950274
    dy_mm: 5.890564797370735
    yaw_deg: -1.4088646721788332
  swing_mm: 54.31714822002363
- kind: translation
  direction_deg: 274.882
  chromosome:
  - 8885b184db9cf0bb8111e11ad563f2
  dx_mm: 1.180855558270281
  dy_mm: -13.824219644666911
  yaw_deg: 6.211077788256032
  fitness: 6.394527331456647
  from_initial:
    dx_mm: 2.397393893820981
    dy_mm: -8.375723293251198
    yaw_deg: 6.222288820833976
  swing_mm: 7.48383816215632
- kind: translation
  direction_deg: 271.257
  chromosome:
  - 03629189fc5641d5a3a29057d38535
  dx_mm: 0.24284661211027458
  dy_mm: -11.068600454124034
  yaw_deg: -0.7869357486935676
  fitness: 45.76990655456874
  from_initial:
    dx_mm: 3.7991060319520082
    dy_mm: -1.446015407929661
    yaw_deg: 0.9324675479437778
  swing_mm: 40.851508448054965
- kind: translation
  direction_deg: 284.866
  chromosome:
  - 41d4a3a29059d3863903548eb55421
  dx_mm: 1.8487019212626714
  dy_mm: -6.964489169036996
  yaw_deg: 2.5665049295962614
  fitness: 6.820099288805196
  from_initial:
    dx_mm: 2.2063034141208457
    dy_mm: -5.57525566758633
    yaw_deg: 2.242468663431004
  swing_mm: 5.807952904905054
- kind: translation
  direction_deg: 285.341
  chromosome:
  - c4ff8f5e052bb37834f4630e3f61de
  - c47f8f5e052b9c23bbe9153329f85c
  - 7643169aa99d9c23ffeb35312cf86d
  dx_mm: 1.3393129050864436
  dy_mm: -4.881895027665535
  yaw_deg: 4.3038777448923415
  fitness: 18.481683810726395
  from_initial:
    dx_mm: -0.5724984043157846
    dy_mm: -3.385714110681106
    yaw_deg: 4.018583392461488
  swing_mm: 14.633439955019192
- kind: translation
  direction_deg: 78.706
  chromosome:
  - 96fd5256fd76b84d314fe7e2b0c444
  dx_mm: 1.0631674942014475
  dy_mm: 5.323573415890126
  yaw_deg: 1.9927344247195486
  fitness: 2.5580746606020655
  from_initial:
    dx_mm: 2.730561964067753
    dy_mm: 4.874907401891672
    yaw_deg: 1.3132685416628371
  swing_mm: 3.4029497210868187
- kind: translation
  direction_deg: 89.947
  chromosome:
  - 90a9736bb92eb4bee6fc89475aabce
  dx_mm: 0.007090049115703323
  dy_mm: 7.672822163534807
  yaw_deg: -2.170714754399598
  fitness: 17.75908679842059
  from_initial:
    dx_mm: 2.3810412653628217
    dy_mm: 7.138043626110461
    yaw_deg: -2.469877961459888
  swing_mm: 12.522705038255015
- kind: translation
  direction_deg: 79.117
  chromosome:
  - 41d4a3a28059d386390352c089fc35
  dx_mm: 1.7933328410134668
  dy_mm: 9.3277018045151
  yaw_deg: 1.728829887405787
  fitness: 9.891567751397002
  from_initial:
    dx_mm: 3.4516869347207
    dy_mm: 7.571204609996315
    yaw_deg: 0.6615262831888824
  swing_mm: 21.803793758464703
- kind: translation
  direction_deg: 80.993
  chromosome:
  - 41d4a3a29059d386390352c089fc36
  dx_mm: 1.602182507039341
  dy_mm: 10.107535203394516
  yaw_deg: 1.643149900703537
  fitness: 10.4279075526287
  from_initial:
    dx_mm: 3.200240884821265
    dy_mm: 7.994781595497177
    yaw_deg: 0.5414991043486774
  swing_mm: 21.745673930858583
- kind: translation
  direction_deg: 83.576
  chromosome:
  - 8a2f9b12917ffc1ee50f556b5c2103
  dx_mm: 1.6525997129281351
  dy_mm: 14.678616003086427
  yaw_deg: -7.37476340831406
  fitness: 14.591738109324094
  from_initial:
    dx_mm: 3.7877174323830705
    dy_mm: 16.860679651998407
    yaw_deg: -7.409528630600305
  swing_mm: 13.726952689170862
- kind: translation
  direction_deg: 290.774
  chromosome:
  - fe54b05274c05038c48802f633ab42
  dx_mm: 3.6565255507742624
  dy_mm: -9.63882915099986
  yaw_deg: -1.124288717202888
  fitness: 28.538990396768053
  from_initial:
    dx_mm: -3.185748189620067
    dy_mm: -5.227793760289997
    yaw_deg: 1.9185416294250883
  swing_mm: 29.350818140054784
- kind: translation
  direction_deg: 290.079
  chromosome:
  - 41d4a3a29059d3863903558eb55421
  dx_mm: 2.4242998494285217
  dy_mm: -6.632187836262071
  yaw_deg: 2.3255015846490665
  fitness: 8.269645489727267
  from_initial:
    dx_mm: 2.5544796799853637
    dy_mm: -5.186188681639734
    yaw_deg: 2.104196289190228
  swing_mm: 7.22305594705972
- kind: translation
  direction_deg: 296.09
  chromosome:
  - 2ce3fcd4b5e8444ff8aa916fc51efe
  - 3cc3fc6035c86447fc8e916ec55efe
  - 7d9aa0582eb2d06efcad816ec51c86
  dx_mm: 2.7961001948006228
  dy_mm: -5.710138131743843
  yaw_deg: -4.53709790303278
  fitness: 42.40053711269666
  from_initial:
    dx_mm: 7.3266372503914825
    dy_mm: -6.608986594482982
    yaw_deg: -3.5971611667386676
  swing_mm: 38.54118305254195
- kind: translation
  direction_deg: 40.13
  chromosome:
  - 8b71519e1bea5ecc826b9e93762444
  - 2dad73981dfaceeccc798e9731f344
  dx_mm: 3.912627473625068
  dy_mm: 3.298258833350176
  yaw_deg: 0.8944923059534401
  fitness: 11.751742623974474
  from_initial:
    dx_mm: 10.819588099153952
    dy_mm: 6.968609919119953
    yaw_deg: 0.34155220655415636
  swing_mm: 26.67921825154626
- kind: translation
  direction_deg: 65.722
  chromosome:
  - 149a25d741595f587ced5d27956d0f
  dx_mm: 2.3555237848787383
  dy_mm: 5.222172405104558
  yaw_deg: -0.6383583255860605
  fitness: 16.072102362704445
  from_initial:
    dx_mm: 5.012884714769664
    dy_mm: 2.1463614532712123
    yaw_deg: -1.1639849464575318
  swing_mm: 14.20048885869965
- kind: translation
  direction_deg: 65.304
  chromosome:
  - 77fc7641d4a3b29087d3863f0352c0
  dx_mm: 3.166929050135666
  dy_mm: 6.886696289869887
  yaw_deg: 0.36028473929439186
  fitness: 9.855160545550609
  from_initial:
    dx_mm: 1.1162563193953996
    dy_mm: 2.2536780953597577
    yaw_deg: 0.35957956029089283
  swing_mm: 11.345174171870532
- kind: translation
  direction_deg: 66.296
  chromosome:
  - 77fc7641d4a3b29087d3873f0352c0
  dx_mm: 3.6131842244405696
  dy_mm: 8.229326642277684
  yaw_deg: -0.6709599399784756
  fitness: 10.063071848067924
  from_initial:
    dx_mm: 1.9037908151478509
    dy_mm: 2.444572287103627
    yaw_deg: -0.5567932387629322
  swing_mm: 9.488343998776253
- kind: translation
  direction_deg: 76.146
  chromosome:
  - 957d6d168a2dd8425b5b585de94d76
  dx_mm: 2.7422054991779117
  dy_mm: 11.11862100671707
  yaw_deg: 0.2621051600022758
  fitness: 11.867074285567005
  from_initial:
    dx_mm: 0.9373190818237643
    dy_mm: -0.02712428366568275
    yaw_deg: -1.558993988321331
  swing_mm: 18.261361397326695
- kind: translation
  direction_deg: 73.005
  chromosome:
  - 784e1d099069fc0ed60f55597c3256
  dx_mm: 3.8771750472187976
  dy_mm: 12.686013170964767
  yaw_deg: -9.336055897438484
  fitness: 6.1113087688836005
  from_initial:
    dx_mm: 5.221762458935956
    dy_mm: 16.280098787161947
    yaw_deg: -9.842509949974165
  swing_mm: 8.691366190285242
- kind: translation
  direction_deg: 82.189
  chromosome:
  - 7a2f9b12917ffc1ee50f556b5c2183
  dx_mm: 2.0368789237381013
  dy_mm: 14.84826546339795
  yaw_deg: -8.15396318964583
  fitness: 8.454946555890794
  from_initial:
    dx_mm: 3.1629928134482093
    dy_mm: 13.620728002724038
    yaw_deg: -7.9903862747893575
  swing_mm: 8.29054975382849
- kind: translation
  direction_deg: 81.284
  chromosome:
  - 01e119f76e8787b1e283db9df57ce6
  - ebe121e788823cf33060f47b755de0
  dx_mm: 3.0446528776031396
  dy_mm: 19.858845763649093
  yaw_deg: 6.384435690858262
  fitness: 24.19874333882285
  from_initial:
    dx_mm: 8.648609914077301
    dy_mm: 24.62672221916163
    yaw_deg: 8.298468916102001
  swing_mm: 29.69169030375777
- kind: translation
  direction_deg: 294.263
  chromosome:
  - 5d6e98be1b5c6403a9fc9e5e2c79bb
  dx_mm: 4.74877047494612
  dy_mm: -10.535487500666877
  yaw_deg: -1.1079143588312865
  fitness: 35.81215632352519
  from_initial:
    dx_mm: 6.692953393060755
    dy_mm: 0.11450290059540064
    yaw_deg: -0.24231107123457946
  swing_mm: 32.62048869741914
- kind: translation
  direction_deg: 294.541
  chromosome:
  - 3af63f5a1d4caaa7952a19d6c35e82
  - 32efbf5a1d578aa715a75fadc14ec4
  dx_mm: 4.097570521986926
  dy_mm: -8.97426462864966
  yaw_deg: 10.7397348979616
  fitness: 7.57227726913608
  from_initial:
    dx_mm: 3.8962631078392103
    dy_mm: -1.8376114539268242
    yaw_deg: 11.900857432070548
  swing_mm: 6.184044478114819
- kind: translation
  direction_deg: 310.558
  chromosome:
  - 302b9b7f09af7fb3f4d802c0d41f06
  - 9285a7134b80b7248370e01ea944c3
  - 65eb0ba1d88c29fa3bab20fc293326
  dx_mm: 5.457311060927445
  dy_mm: -6.376602108282485
  yaw_deg: 1.6904159209359926
  fitness: 34.45977103386684
  from_initial:
    dx_mm: 3.7743464315699415
    dy_mm: -10.315685628757075
    yaw_deg: 2.121332704723686
  swing_mm: 28.61117721675603
- kind: translation
  direction_deg: 335.209
  chromosome:
  - f563f18885b384db9cf0bb8109e118
  dx_mm: 5.493131931178507
  dy_mm: -2.5371020360263112
  yaw_deg: 6.367721902982948
  fitness: 20.387660830639003
  from_initial:
    dx_mm: 12.563994034425633
    dy_mm: 2.28691746391208
    yaw_deg: 7.608606261704031
  swing_mm: 15.29747682512524
- kind: translation
  direction_deg: 350.694
  chromosome:
  - a4664c6f64d3b574311385c87c25b7
  dx_mm: 5.178039550330827
  dy_mm: -0.8484864325831771
  yaw_deg: 2.1333129512791844
  fitness: 8.434397812636748
  from_initial:
    dx_mm: 5.296514214845546
    dy_mm: -0.7625649889919847
    yaw_deg: 1.773750289637133
  swing_mm: 7.638963874814461
- kind: translation
  direction_deg: 16.238
  chromosome:
  - f0aa9001e13df54d828690adb2def8
  dx_mm: 4.823460738434946
  dy_mm: 1.404802258733497
  yaw_deg: 0.39404406894148336
  fitness: 12.329373618193598
  from_initial:
    dx_mm: 6.359258284747543
    dy_mm: 2.2917741140284424
    yaw_deg: 0.006928384369290229
  swing_mm: 9.521503526709525
- kind: translation
  direction_deg: 37.463
  chromosome:
  - 64a77027bea6e985db6a928202a2d8
  dx_mm: 4.429345223183309
  dy_mm: 3.3941556230262497
  yaw_deg: -1.0716764133239982
  fitness: 3.946748242712692
  from_initial:
    dx_mm: 4.247804324873408
    dy_mm: 3.4021674019461683
    yaw_deg: -0.41377328574019123
  swing_mm: 13.070591600235497
- kind: translation
  direction_deg: 49.561
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f32
  dx_mm: 4.884677571978088
  dy_mm: 5.731594229382052
  yaw_deg: 2.2930957437034927
  fitness: 4.822413032590035
  from_initial:
    dx_mm: 2.7989136561183625
    dy_mm: 3.804461822338518
    yaw_deg: 1.6190582480711844
  swing_mm: 6.507597529478315
- kind: translation
  direction_deg: 57.571
  chromosome:
  - 1dbaef86bc2b1c9d5d6c9e9f109f32
  dx_mm: 4.964446981248733
  dy_mm: 7.814032010043613
  yaw_deg: 2.370310335980121
  fitness: 6.213243697790244
  from_initial:
    dx_mm: 4.494854942333722
    dy_mm: 5.492743801769251
    yaw_deg: 3.5876041767624876
  swing_mm: 5.574440565945547
- kind: translation
  direction_deg: 59.282
  chromosome:
  - 6cdad082cd60467eeb2387d3e5f756
  dx_mm: 4.82577979160287
  dy_mm: 8.121732531863064
  yaw_deg: 0.963956532176324
  fitness: 11.276585054725485
  from_initial:
    dx_mm: 16.316611864438133
    dy_mm: 6.3457634390457835
    yaw_deg: -0.1656533963950168
  swing_mm: 57.91465241033844
- kind: translation
  direction_deg: 60.41
  chromosome:
  - 149a25d741595b587ded5d27956d0f
  dx_mm: 5.972483389328653
  dy_mm: 10.517705758870687
  yaw_deg: 1.5974869780981082
  fitness: 9.89360087064463
  from_initial:
    dx_mm: 4.864428590918903
    dy_mm: 9.288983210937598
    yaw_deg: 1.0141985409447662
  swing_mm: 11.193911177926372
- kind: translation
  direction_deg: 73.133
  chromosome:
  - c34e823b4f3b460f968aa7152a1bd6
  - c34e801a6f3a421f8f8ab25db75ff9
  - c3abcb3a6c2f461e9f109f721dbaef
  dx_mm: 4.840663308397328
  dy_mm: 15.965468063396546
  yaw_deg: 12.123075918484886
  fitness: 25.734229346819482
  from_initial:
    dx_mm: 17.866876242804533
    dy_mm: 28.11077234848589
    yaw_deg: 11.572464958629403
  swing_mm: 27.52131519522683
- kind: translation
  direction_deg: 81.479
  chromosome:
  - 28abd2b4c1a392b20301ab4fc5f841
  - 77fd09afc71b8d9b77ccecbecc749c
  dx_mm: 4.374293861377262
  dy_mm: 29.196152144236017
  yaw_deg: 6.391152164425988
  fitness: 28.651843231915237
  from_initial:
    dx_mm: 12.29786455631359
    dy_mm: 37.46607244113971
    yaw_deg: 7.086828657663857
  swing_mm: 55.796588415398375
- kind: translation
  direction_deg: 301.219
  chromosome:
  - fe54b04c3dbe4b2e5cd75c2d3a87be
  - 3314b04c3dbe4b2e5cd55c2d3a85be
  - 33124173648050386488527633a942
  dx_mm: 6.372772984414155
  dy_mm: -10.514677638654913
  yaw_deg: 2.529367778772711
  fitness: 26.321001306471494
  from_initial:
    dx_mm: 7.655487971333863
    dy_mm: -5.066058029322389
    yaw_deg: 4.3279245758436105
  swing_mm: 15.891080818613263
- kind: translation
  direction_deg: 313.711
  chromosome:
  - 5d6f96cc2d5b560398ecad3e2c79ca
  dx_mm: 7.160453318176698
  dy_mm: -7.490055831837599
  yaw_deg: -1.0449982670230924
  fitness: 31.226935243987327
  from_initial:
    dx_mm: 10.013320270655445
    dy_mm: 0.42306605026365884
    yaw_deg: 0.32081440406841344
  swing_mm: 33.30352916339091
- kind: translation
  direction_deg: 329.442
  chromosome:
  - 3a7e3f453f9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a833f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 7.028694647883771
  dy_mm: -4.149805013139637
  yaw_deg: 12.152506821529375
  fitness: 13.670583113223664
  from_initial:
    dx_mm: 4.422379674180889
    dy_mm: -0.7798497559029427
    yaw_deg: 12.389551365719775
  swing_mm: 7.767195989905139
- kind: translation
  direction_deg: 328.578
  chromosome:
  - 83cc9bf0a98202f14af66d9777b1c3
  dx_mm: 6.433361705965048
  dy_mm: -3.9304009438619767
  yaw_deg: -0.18021313767455388
  fitness: 35.24597750154129
  from_initial:
    dx_mm: 7.409959716359305
    dy_mm: 9.120554987495401
    yaw_deg: 1.1649524771271453
  swing_mm: 47.64389243620194
- kind: translation
  direction_deg: 359.783
  chromosome:
  - d222d5c6b83d643ccad7b259b15c85
  dx_mm: 7.472591478036318
  dy_mm: -0.028361302603588767
  yaw_deg: -2.8856359796910365
  fitness: 9.211931108063759
  from_initial:
    dx_mm: 3.455609019349979
    dy_mm: 1.6464378691661163
    yaw_deg: -2.472653917719705
  swing_mm: 21.426756279153608
- kind: translation
  direction_deg: 1.569
  chromosome:
  - a477b93a0603e9f86d74489d98b2fa
  dx_mm: 7.055332736692749
  dy_mm: 0.19327724287072354
  yaw_deg: -4.406905965737251
  fitness: 6.625816810651565
  from_initial:
    dx_mm: 7.651225973468931
    dy_mm: 1.0762726145691797
    yaw_deg: -5.901131113507601
  swing_mm: 11.771612051284809
- kind: translation
  direction_deg: 25.675
  chromosome:
  - a477a91a4603e9f86d74489d9872fa
  dx_mm: 6.464766207186349
  dy_mm: 3.1078742490847824
  yaw_deg: -4.733085463440402
  fitness: 6.4254626181543495
  from_initial:
    dx_mm: 7.8144122569889545
    dy_mm: 4.18851072293846
    yaw_deg: -5.0531670828053
  swing_mm: 13.415111925887695
- kind: translation
  direction_deg: 47.325
  chromosome:
  - 4a45189536406f557eb55434036618
  dx_mm: 6.431550583859265
  dy_mm: 6.976023590883947
  yaw_deg: -0.7403502404769298
  fitness: 5.415844936951389
  from_initial:
    dx_mm: 7.352974748155074
    dy_mm: 8.339245576965446
    yaw_deg: -0.13208938415173754
  swing_mm: 8.119621263350458
- kind: translation
  direction_deg: 50.383
  chromosome:
  - 3a7f3f453f9e8aa31f3a1bd6c34e89
  - 3a7f3b051f9e8ea33f97d6b6c34e82
  - 3a3558461b8f8ae237a7d2f7c30ddc
  dx_mm: 7.447392296912305
  dy_mm: 8.996887408550595
  yaw_deg: 7.342201500932883
  fitness: 9.646104458524166
  from_initial:
    dx_mm: 6.040083310531041
    dy_mm: 7.350742434620306
    yaw_deg: 7.03373319689474
  swing_mm: 8.623317679894367
- kind: translation
  direction_deg: 56.38
  chromosome:
  - 77fc6641d2b3a29278d224c6014ac8
  dx_mm: 7.194183728141981
  dy_mm: 10.820096600302067
  yaw_deg: 4.6284116217341955
  fitness: 14.125406586651053
  from_initial:
    dx_mm: 15.999265261401652
    dy_mm: 14.135787883434261
    yaw_deg: 4.9697371802422525
  swing_mm: 12.879122847678628
- kind: translation
  direction_deg: 60.385
  chromosome:
  - 01e119f76e8787b1e283db9df57ce6
  - ebe12167c8823ce32068f57b755de0
  dx_mm: 7.990746878552089
  dy_mm: 14.057924722033432
  yaw_deg: 2.8381980331376053
  fitness: 19.46718268650834
  from_initial:
    dx_mm: 6.151026016674206
    dy_mm: 14.267726409913836
    yaw_deg: 2.86611544798888
  swing_mm: 29.25807088842758
- kind: translation
  direction_deg: 69.255
  chromosome:
  - c34e823b4f3b460f968ba7152a1bd6
  - c34e801a4f3a421f8f8ab25db75ff9
  - c3abcb3a6c2f461e9f109f721dbaef
  dx_mm: 6.781422088502461
  dy_mm: 17.903786078880522
  yaw_deg: 13.326010029825422
  fitness: 31.040068117307833
  from_initial:
    dx_mm: 22.377912951650536
    dy_mm: 33.40188563670172
    yaw_deg: 13.607983862968847
  swing_mm: 30.384145810436927
- kind: translation
  direction_deg: 72.642
  chromosome:
  - 28a3d2b4d1a3b3c24101ab4fc57841
  - 28a3d2aed1a38d9b6fccedbec57841
  - 77fd49abc73b899b6fccedbecc6841
  - 37fd49afc71b8d9b6fccedbecc54bd
  dx_mm: 7.443712240007731
  dy_mm: 23.81390194203278
  yaw_deg: 13.325175206405593
  fitness: 30.297843076285083
  from_initial:
    dx_mm: 20.8421902187862
    dy_mm: 37.77468604204429
    yaw_deg: 16.844043799765025
  swing_mm: 24.994461403818836
- kind: translation
  direction_deg: 317.67
  chromosome:
  - fe54b04c3dbe4b2e5cd75c2d3a87be
  - 3314b04c3dbe4b2e5cd75c2d3a87be
  - 33124173648050386488027633a942
  dx_mm: 9.525755368000665
  dy_mm: -8.676905424220074
  yaw_deg: 2.763472658313621
  fitness: 16.486773774665515
  from_initial:
    dx_mm: 17.394139173414295
    dy_mm: -6.21597212212028
    yaw_deg: 4.160293618938727
  swing_mm: 11.8062100043439
- kind: translation
  direction_deg: 321.328
  chromosome:
  - 235f008bb32e2b2ad7d34d5a7a6735
  - 451bc08aa23fc75a96c31ea93a6717
  dx_mm: 8.965022495368315
  dy_mm: -7.175025663245042
  yaw_deg: 3.443232952749103
  fitness: 27.619521885998147
  from_initial:
    dx_mm: 14.363213831471542
    dy_mm: -5.250093835188928
    yaw_deg: 3.5851851672139223
  swing_mm: 25.642743876284257
- kind: translation
  direction_deg: 331.577
  chromosome:
  - 3a7e3f453d9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a833f97d6b6c34e82
  - 3a3559561b8f8aea37a7d2f7c70ddc
  dx_mm: 9.931891738776951
  dy_mm: -5.375335879210169
  yaw_deg: 12.786700557727375
  fitness: 15.489889946717607
  from_initial:
    dx_mm: 8.88295557508471
    dy_mm: 0.10541116903658546
    yaw_deg: 13.109139473775198
  swing_mm: 8.969506457602948
- kind: translation
  direction_deg: 348.189
  chromosome:
  - 3a7f3f453f9e8aa31f3a1bd6c34e89
  - 3a7f3b051f9e8aa33f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 9.368888044543922
  dy_mm: -1.959152349133058
  yaw_deg: 12.65452532451048
  fitness: 12.060913596853961
  from_initial:
    dx_mm: 4.774033845289686
    dy_mm: 0.03758478538097352
    yaw_deg: 12.729030939320563
  swing_mm: 7.5949204848047
- kind: translation
  direction_deg: 6.745
  chromosome:
  - 3a3e3f453d9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a833f96d6b6c34e12
  - 3a3d7156128fcaea37a7d2f7c70ddc
  dx_mm: 9.175372823232207
  dy_mm: 1.0851488705213694
  yaw_deg: 11.21641356418075
  fitness: 11.949065035590063
  from_initial:
    dx_mm: 11.736142417411005
    dy_mm: 2.627234116496547
    yaw_deg: 10.192487453806113
  swing_mm: 8.234048870899937
- kind: translation
  direction_deg: 31.366
  chromosome:
  - 1dbaff86ac2b589d5d6b9e9f109f32
  dx_mm: 8.89038273691477
  dy_mm: 5.419517219857482
  yaw_deg: 4.693348809788515
  fitness: 6.781493218535845
  from_initial:
    dx_mm: 7.300204724562031
    dy_mm: 7.651936172150558
    yaw_deg: 6.692864758730529
  swing_mm: 17.798085756554656
- kind: translation
  direction_deg: 50.515
  chromosome:
  - 4a45189536406f557eb54434036698
  dx_mm: 8.176020836572253
  dy_mm: 9.923424514121356
  yaw_deg: -0.03850697825094197
  fitness: 5.0235300828575316
  from_initial:
    dx_mm: 10.150121778147936
    dy_mm: 10.649770100301904
    yaw_deg: 0.05542516944481971
  swing_mm: 10.290971246561647
- kind: translation
  direction_deg: 53.833
  chromosome:
  - 4b45189536406f557eb54414036698
  dx_mm: 8.61533839205134
  dy_mm: 11.785484093940951
  yaw_deg: -0.33387659229140826
  fitness: 5.01646122542205
  from_initial:
    dx_mm: 7.8749531217531095
    dy_mm: 11.799576603524173
    yaw_deg: 0.3207852484035056
  swing_mm: 4.633379839288846
- kind: translation
  direction_deg: 56.59
  chromosome:
  - 4b45189536416f556db54413036698
  dx_mm: 8.111832043220488
  dy_mm: 12.297695178982348
  yaw_deg: 0.1093496036844508
  fitness: 6.629784923603269
  from_initial:
    dx_mm: 8.425554328224552
    dy_mm: 11.664345014858934
    yaw_deg: 0.4418036063341505
  swing_mm: 5.7907061308266545
- kind: translation
  direction_deg: 64.418
  chromosome:
  - 605325afbb97abf6fb7c9c763f6c4b
  - a477b93a0603e9f86d74489d90b2fb
  dx_mm: 9.857341437619867
  dy_mm: 20.590272018015433
  yaw_deg: 0.046032083557326985
  fitness: 24.988671086409347
  from_initial:
    dx_mm: 17.967548667440326
    dy_mm: 23.3997583455219
    yaw_deg: -0.21937618448441054
  swing_mm: 21.906603872819634
- kind: translation
  direction_deg: 297.87
  chromosome:
  - 5dc10d76920764096f107d7f480b48
  - 5dd90d54969568096dc617ff480b6a
  dx_mm: 11.390794244704919
  dy_mm: -21.541165249637046
  yaw_deg: 15.23170904619527
  fitness: 17.720139049651994
  from_initial:
    dx_mm: 14.600172185776469
    dy_mm: -0.18333678095351114
    yaw_deg: 15.64866526217258
  swing_mm: 19.497412660674165
- kind: translation
  direction_deg: 306.016
  chromosome:
  - 38f63f5a1d4caaa7952a98d6c35e82
  - 22efbcd4b5e8444ff8aa906fe51efe
  - 3cc3fc6035c86457fc8e916ec55efe
  - 7d9aa0582eb2d06efcad816ec51c86
  dx_mm: 10.925465566220673
  dy_mm: -15.028842610352065
  yaw_deg: -8.747784873217046
  fitness: 40.330910102953375
  from_initial:
    dx_mm: 26.144083816585994
    dy_mm: -10.376179517630971
    yaw_deg: -10.251744025181848
  swing_mm: 33.864457758834966
- kind: translation
  direction_deg: 339.021
  chromosome:
  - f65e8787b1e184cb9cf0ab8503f21a
  dx_mm: 11.48457397886441
  dy_mm: -4.403663086282055
  yaw_deg: 7.482786973614905
  fitness: 12.207579509664555
  from_initial:
    dx_mm: 14.707393694913657
    dy_mm: -1.241177130519762
    yaw_deg: 8.533481098010082
  swing_mm: 8.936506575048098
- kind: translation
  direction_deg: 355.046
  chromosome:
  - b66f7788b1e283cb8df09a8303e149
  dx_mm: 10.778705310681069
  dy_mm: -0.9342632718733201
  yaw_deg: 6.672698857762068
  fitness: 6.052076311825342
  from_initial:
    dx_mm: 12.061445317641608
    dy_mm: -2.5075054040637403
    yaw_deg: 6.887868700817473
  swing_mm: 7.209263117140355
- kind: translation
  direction_deg: 3.979
  chromosome:
  - 712a0cadd3ad2ea266633d86259610
  - 7c3d97297aade09d5d6c9e9f109f32
  dx_mm: 10.09386275397707
  dy_mm: 0.7020709102349008
  yaw_deg: 4.5400834578088505
  fitness: 29.232223716919094
  from_initial:
    dx_mm: 12.023425435771946
    dy_mm: 3.4252514721627976
    yaw_deg: 7.253530357512034
  swing_mm: 32.87345460062646
- kind: translation
  direction_deg: 16.848
  chromosome:
  - ed1ec60f45797c1258c3842f035348
  dx_mm: 11.594854129375992
  dy_mm: 3.51132489966439
  yaw_deg: 2.5487824124366334
  fitness: 11.825998329641688
  from_initial:
    dx_mm: 14.220822284923008
    dy_mm: 4.164834268659603
    yaw_deg: 3.0004994263490907
  swing_mm: 11.893125923275125
- kind: translation
  direction_deg: 23.679
  chromosome:
  - ed1ec60f45797c1258c3842f035340
  dx_mm: 11.780798190973453
  dy_mm: 5.166273473930458
  yaw_deg: 2.9053757031563645
  fitness: 7.703911230095268
  from_initial:
    dx_mm: 12.128282437691585
    dy_mm: 4.773277578773535
    yaw_deg: 3.1802341453791256
  swing_mm: 10.399738452572745
- kind: translation
  direction_deg: 33.299
  chromosome:
  - 8885b184df9df0bb8191e11ac35e8a
  - 32e7bf5a1c578aa715a75fa9c14ec4
  dx_mm: 11.414773204142797
  dy_mm: 7.497699807994001
  yaw_deg: -0.5185155414580812
  fitness: 13.995428681613934
  from_initial:
    dx_mm: 12.575262867265362
    dy_mm: 3.9909844703329136
    yaw_deg: -0.9351323764875549
  swing_mm: 10.826808187336928
- kind: translation
  direction_deg: 38.729
  chromosome:
  - 4b45289536406f757eb54414026698
  dx_mm: 11.362522677329153
  dy_mm: 9.112446990039238
  yaw_deg: -0.65005578773389
  fitness: 4.542428457028851
  from_initial:
    dx_mm: 11.269189270728784
    dy_mm: 7.13577170762554
    yaw_deg: -0.7489283015058416
  swing_mm: 4.207986029567782
- kind: translation
  direction_deg: 57.623
  chromosome:
  - d277360362b399fc6841d4a2929066
  dx_mm: 10.515758848429074
  dy_mm: 16.584681637431693
  yaw_deg: -2.2535926504516937
  fitness: 15.032248608907501
  from_initial:
    dx_mm: 10.52501719788779
    dy_mm: 19.256967629391983
    yaw_deg: -2.2696202827410312
  swing_mm: 15.258806256906666
- kind: translation
  direction_deg: 351.89
  chromosome:
  - b70b8c785a43427f2ca5c7b374c20a
  - 6b9da6b4dac1ed89074aa9f590bb30
  dx_mm: 12.693732945429161
  dy_mm: -1.8089192477206766
  yaw_deg: 11.875279627207556
  fitness: 25.439452289328738
  from_initial:
    dx_mm: 9.80118677052525
    dy_mm: 3.2052562632359716
    yaw_deg: 15.012393462356956
  swing_mm: 20.90875465660356
- kind: translation
  direction_deg: 29.106
  chromosome:
  - 77fc6641d2b3a29278d204c6014ac8
  dx_mm: 12.655508930878524
  dy_mm: 7.045779761294468
  yaw_deg: 6.809488000021576
  fitness: 11.926976646347843
  from_initial:
    dx_mm: 18.24527889310371
    dy_mm: 14.096723914110411
    yaw_deg: 8.069710306286382
  swing_mm: 12.848170989439035
- kind: translation
  direction_deg: 38.808
  chromosome:
  - 44b9547c2a645639e283db9df574e6
  - ebe321e788823cf33060f473755de0
  dx_mm: 12.486131273156936
  dy_mm: 10.041886157956137
  yaw_deg: 6.598241278868732
  fitness: 10.046313515120808
  from_initial:
    dx_mm: 15.040168542670948
    dy_mm: 5.962770552691719
    yaw_deg: 5.869193502684836
  swing_mm: 29.240196721272696
- kind: translation
  direction_deg: 49.493
  chromosome:
  - a477a91a0603e9f86d74489d9832fa
  dx_mm: 13.750994728856154
  dy_mm: 16.09632936649869
  yaw_deg: -10.037912228798394
  fitness: 12.237660577193335
  from_initial:
    dx_mm: 13.990959891602918
    dy_mm: 15.297554027524336
    yaw_deg: -10.605533271782624
  swing_mm: 9.363407304766406
- kind: translation
  direction_deg: 55.531
  chromosome:
  - d277360362b399fc6841d4a2929076
  dx_mm: 13.587522190696841
  dy_mm: 19.792666094408272
  yaw_deg: -3.9434207830808012
  fitness: 13.022763432770581
  from_initial:
    dx_mm: 13.427128910639853
    dy_mm: 23.049103165690525
    yaw_deg: -4.169071578324662
  swing_mm: 14.438932180179545
- kind: translation
  direction_deg: 310.495
  chromosome:
  - b4d1a393c64103ab47c5784128bbd2
  - afc79b8d9b7fcce5bccc50bd77bd89
  dx_mm: 14.024480643965047
  dy_mm: -16.423711271463127
  yaw_deg: 11.258000986352183
  fitness: 35.85252764481363
  from_initial:
    dx_mm: 22.446130351841685
    dy_mm: -12.008363036164587
    yaw_deg: 8.805093396609891
  swing_mm: 27.26699661847957
- kind: translation
  direction_deg: 350.656
  chromosome:
  - 99c3bffa709b2ea16464f4a2f068f4
  - cf5f239049d72d57aca6ecbf378821
  dx_mm: 15.46183049239107
  dy_mm: -2.544274635997166
  yaw_deg: 0.5925328067973394
  fitness: 25.375545569213028
  from_initial:
    dx_mm: 13.966318482010703
    dy_mm: -10.393099047771914
    yaw_deg: 0.23512670506370179
  swing_mm: 23.501915094609476
- kind: translation
  direction_deg: 354.032
  chromosome:
  - 3a7e3f453d9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a833f97d6b6c34e82
  - 3a3d5156128fcaea37a7d2f7c70ddc
  dx_mm: 15.282454442216835
  dy_mm: -1.5976381615119615
  yaw_deg: 14.377151487329272
  fitness: 12.894112039276564
  from_initial:
    dx_mm: 11.874219443195235
    dy_mm: 2.1031334216279207
    yaw_deg: 13.867823863959277
  swing_mm: 8.847610420691934
- kind: translation
  direction_deg: 9.241
  chromosome:
  - f6ebe585c6b086cffef0bad403e11a
  dx_mm: 14.843627307448827
  dy_mm: 2.4151062158617087
  yaw_deg: 9.423418178685173
  fitness: 21.29301649935999
  from_initial:
    dx_mm: 22.58040397148077
    dy_mm: 1.8537787641273649
    yaw_deg: 9.952946779336715
  swing_mm: 20.674133377749875
- kind: translation
  direction_deg: 21.773
  chromosome:
  - e5f9fc5b885667ed058bb762160792
  dx_mm: 14.910005670212465
  dy_mm: 5.955481136371736
  yaw_deg: 8.025531484294902
  fitness: 16.446559513872813
  from_initial:
    dx_mm: 23.297721433907615
    dy_mm: 6.397605591074848
    yaw_deg: 8.596517794195243
  swing_mm: 13.502749271826499
- kind: translation
  direction_deg: 37.978
  chromosome:
  - d41f06302b9b4f09af7fb3f4d82240
  - ab91d37846d8966f20c7307633c3e2
  - ac95d37947f9c5772c1e693768d1e3
  dx_mm: 15.656109282705327
  dy_mm: 12.22227159747391
  yaw_deg: 0.946895389540934
  fitness: 23.00726409241124
  from_initial:
    dx_mm: 14.917622918979015
    dy_mm: 12.062421181589128
    yaw_deg: 2.1259177324106275
  swing_mm: 31.263978695722
- kind: translation
  direction_deg: 53.008
  chromosome:
  - b563f18887b384db9cf0bba080e06d
  - c588c43cf23068a509755de0b9e07c
  dx_mm: 15.016812626715819
  dy_mm: 19.933587025798364
  yaw_deg: 4.767196518937263
  fitness: 13.002438934258379
  from_initial:
    dx_mm: 11.593688178040654
    dy_mm: 13.564646897296193
    yaw_deg: 3.624603791347858
  swing_mm: 18.441444037502198
- kind: translation
  direction_deg: 2.151
  chromosome:
  - f66f8288b1e283cd8cf0aa9303e11a
  dx_mm: 17.735537429613807
  dy_mm: 0.6661813600081107
  yaw_deg: 10.469426426928353
  fitness: 7.533289164608547
  from_initial:
    dx_mm: 18.893373053560616
    dy_mm: 1.0668223212452725
    yaw_deg: 11.168110331499872
  swing_mm: 5.000575062643975
- kind: translation
  direction_deg: 11.08
  chromosome:
  - f563e18885b784db9cf1bb8101e118
  dx_mm: 16.18375764705497
  dy_mm: 3.1691550177339702
  yaw_deg: 9.54425680772442
  fitness: 12.359625310780666
  from_initial:
    dx_mm: 17.93596816865124
    dy_mm: 3.2237836746624575
    yaw_deg: 9.905023472745034
  swing_mm: 9.211321082539806
- kind: translation
  direction_deg: 20.447
  chromosome:
  - d41f06302b934f09af7eb3f4d822c8
  - ab91d37846d8966fa0c730763383e2
  - ac95d37907f9b577241e613768d1e3
  dx_mm: 17.800830884367247
  dy_mm: 6.6368673371895675
  yaw_deg: 6.519863638381466
  fitness: 16.963790642374896
  from_initial:
    dx_mm: 21.29278827154875
    dy_mm: 6.904587307108375
    yaw_deg: 5.5348018314585765
  swing_mm: 32.8529377751891
- kind: translation
  direction_deg: 52.151
  chromosome:
  - a477b93a0603e9f86d74489d90b2fa
  dx_mm: 16.566328403470322
  dy_mm: 21.319840037725253
  yaw_deg: -3.810507001557335
  fitness: 8.332257003869021
  from_initial:
    dx_mm: 13.88663535198677
    dy_mm: 20.014346663888
    yaw_deg: -4.097236780560249
  swing_mm: 9.889913929434872
- kind: translation
  direction_deg: 333.021
  chromosome:
  - 0dfa9d2aa701b33d822596a771280c
  - 297aade0a601b13da226949c7c3d9f
  dx_mm: 18.390441528179142
  dy_mm: -9.361833040329778
  yaw_deg: 10.257427308332614
  fitness: 45.02239042045932
  from_initial:
    dx_mm: 27.738455651629973
    dy_mm: 4.166056643752192
    yaw_deg: 11.785999490525905
  swing_mm: 37.776903064376825
- kind: translation
  direction_deg: 10.76
  chromosome:
  - f65e8787b1e286cb9cf0ab8503d21a
  dx_mm: 19.936895481481333
  dy_mm: 3.788893067116246
  yaw_deg: 10.959406393146768
  fitness: 17.484325092897294
  from_initial:
    dx_mm: 24.237363531848626
    dy_mm: 2.042847995703321
    yaw_deg: 10.578481881088978
  swing_mm: 11.92632281089635
- kind: translation
  direction_deg: 23.786
  chromosome:
  - d41f06302b9b4f09af7fb3f4d822c0
  - ab91d37846d8966fa0c730763383e2
  - ac95d37947f9b577241e613768d1e3
  dx_mm: 19.66571921536821
  dy_mm: 8.66777749814804
  yaw_deg: 7.710674714077268
  fitness: 19.201662996642547
  from_initial:
    dx_mm: 25.132998820853448
    dy_mm: 10.47778592354357
    yaw_deg: 6.966054407063614
  swing_mm: 32.69392766609511
- kind: translation
  direction_deg: 16.295
  chromosome:
  - f66f8288b1e283dd8cf0aa9303c20a
  - 699da6b4dac1ed89074aa9f590bb30
  dx_mm: 20.383923449961248
  dy_mm: 5.958757610965378
  yaw_deg: 4.748787173804915
  fitness: 15.328808888909887
  from_initial:
    dx_mm: 25.14109014473381
    dy_mm: 6.252857203287116
    yaw_deg: 3.9700232409496006
  swing_mm: 16.36028516608841
- kind: translation
  direction_deg: 24.776
  chromosome:
  - 4542af76ab96cc0ac32465902505f2
  dx_mm: 22.11217240997388
  dy_mm: 10.206061272950254
  yaw_deg: -9.038515494543923
  fitness: 45.4621459162084
  from_initial:
    dx_mm: 32.548745184505215
    dy_mm: 18.535301499992357
    yaw_deg: -9.431608406809904
  swing_mm: 34.95227318808756
- kind: translation
  direction_deg: 40.59
  chromosome:
  - c49a0a3cf235d8a469755de0a0e07d
  - c588c43cf23068a529755de0b9e07c
  dx_mm: 22.597364764253847
  dy_mm: 19.3615554291071
  yaw_deg: 0.6977729267320838
  fitness: 14.965659654669945
  from_initial:
    dx_mm: 19.299431299515312
    dy_mm: 19.26664487995776
    yaw_deg: -0.09739520348349
  swing_mm: 12.312803505005679
- kind: translation
  direction_deg: 53.127
  chromosome:
  - 282bd2b491a3b3c24101ab4fc57841
  - 28a3d2aed1a38d9b6fccedbec57841
  - 77fd49abc73b899b6fccedbecc6841
  - 37fd49afc71b8d9b6fcc6d9ecc54bd
  dx_mm: 23.685212029823944
  dy_mm: 31.576432705888223
  yaw_deg: 12.47970133957752
  fitness: 28.375738758607746
  from_initial:
    dx_mm: 31.91239643979197
    dy_mm: 44.198808252456345
    yaw_deg: 15.201237758211471
  swing_mm: 25.258782097629556
- kind: translation
  direction_deg: 6.397
  chromosome:
  - d157c05885c183fcbbf0bb7200e028
  dx_mm: 25.29579516202423
  dy_mm: 2.8360387746707287
  yaw_deg: 13.72165743379383
  fitness: 9.988234994544094
  from_initial:
    dx_mm: 25.164226447548145
    dy_mm: 4.234290594360879
    yaw_deg: 13.96508405350632
  swing_mm: 6.392641705358119
- kind: translation
  direction_deg: 13.768
  chromosome:
  - d157c07885c183dbbbf0bb7200e028
  dx_mm: 25.54983839906159
  dy_mm: 6.260596322687215
  yaw_deg: 12.421305098392654
  fitness: 9.622807706668404
  from_initial:
    dx_mm: 21.267711440133763
    dy_mm: 6.6778791932461425
    yaw_deg: 12.842608877836454
  swing_mm: 5.990408309598741
- kind: translation
  direction_deg: 324.052
  chromosome:
  - 83db9df0ab7503f129f56e87879735
  - 108f721fb2ea86a7ab0c8f387b8f9f
  dx_mm: 27.76800929600563
  dy_mm: -20.136115959381414
  yaw_deg: -7.491617382010407
  fitness: 25.796151305093193
  from_initial:
    dx_mm: 44.18020325945193
    dy_mm: -31.35909764076604
    yaw_deg: -11.551269885603215
  swing_mm: 46.262057063423306
- kind: translation
  direction_deg: 9.967
  chromosome:
  - f66f8288b1e283cd8cf0aa9301e10a
  dx_mm: 26.34104056215355
  dy_mm: 4.6291548773640505
  yaw_deg: 12.922487026470293
  fitness: 6.40886886747435
  from_initial:
    dx_mm: 22.398247450300662
    dy_mm: 3.814691318137355
    yaw_deg: 12.965836078095341
  swing_mm: 4.514076690881384
- kind: translation
  direction_deg: 17.603
  chromosome:
  - f563f18885b384db9cf0bb8101e118
  dx_mm: 26.853000838769127
  dy_mm: 8.519628916567648
  yaw_deg: 14.12020231785376
  fitness: 9.173767629669037
  from_initial:
    dx_mm: 23.962295694724
    dy_mm: 5.72063090577293
    yaw_deg: 13.363656928665053
  swing_mm: 6.1938047023563065
- kind: rotation
  rotation: cw
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161e588823cf33060f479755de0
  dx_mm: -1.7907448640880732
  dy_mm: 4.3876434184114155
  yaw_deg: -12.173979985484634
  fitness: 16.342976447305745
  from_initial:
    dx_mm: 0.2590450587522968
    dy_mm: 2.362005528402164
    yaw_deg: -12.906689923648502
  swing_mm: 10.196329901981082
- kind: rotation
  rotation: cw
  chromosome:
  - 883e3c3a394f49140bfc1ee70f452b
  dx_mm: -4.897448028763051
  dy_mm: 0.850877882430684
  yaw_deg: -10.392160526439262
  fitness: 44.835540331955514
  from_initial:
    dx_mm: -1.0493980561808476
    dy_mm: 5.3534866960623715
    yaw_deg: -10.152248311896647
  swing_mm: 31.630225599870617
- kind: rotation
  rotation: cw
  chromosome:
  - d4ea4a9d47e610d1dfd57926919072
  - dbe0c4fcd2a600fac1d569240fb072
  - 3087b9bbbf650a4f518820be4c9ca3
  dx_mm: 3.5010444860464514
  dy_mm: -0.23127127724961838
  yaw_deg: -4.885464940851591
  fitness: 58.41355338339723
  from_initial:
    dx_mm: 3.3504191003163997
    dy_mm: 18.079854144977134
    yaw_deg: -1.5385508894028628
  swing_mm: 50.707072267777704
- kind: rotation
  rotation: cw
  chromosome:
  - 0376984b450a9644426f558eb55425
  dx_mm: 0.7487207153831982
  dy_mm: 0.997593766279259
  yaw_deg: -3.525605243443544
  fitness: 13.579271985487546
  from_initial:
    dx_mm: 1.4919831016859109
    dy_mm: 0.27020274133035194
    yaw_deg: -3.288563795848576
  swing_mm: 11.730429227797215
- kind: rotation
  rotation: cw
  chromosome:
  - ff1fd70f448d7c2444877a3e2ea83f
  dx_mm: -0.1085211791100516
  dy_mm: -0.7083078924284222
  yaw_deg: -0.44850589659529083
  fitness: 2.996901945058263
  from_initial:
    dx_mm: 0.07839270872642211
    dy_mm: -0.5512053667850517
    yaw_deg: -0.48659575539143113
  swing_mm: 2.063002571607069
- kind: rotation
  rotation: ccw
  chromosome:
  - f0bb7203e008d465b17885c283dbab
  dx_mm: -0.3067152196223249
  dy_mm: -0.15549025145279652
  yaw_deg: 0.7157568783061701
  fitness: 3.489546840122043
  from_initial:
    dx_mm: -0.06853939417122175
    dy_mm: -0.10890066971607541
    yaw_deg: 0.7718603532895103
  swing_mm: 2.5990147350811057
- kind: rotation
  rotation: ccw
  chromosome:
  - f0aa9001e12df509828690adb2def8
  dx_mm: 0.5727043523111229
  dy_mm: 3.317253927075236
  yaw_deg: 2.7300627075649704
  fitness: 10.83875685723368
  from_initial:
    dx_mm: 0.9369570015957274
    dy_mm: 1.558078187551325
    yaw_deg: 2.3028300320568196
  swing_mm: 7.054814625809639
- kind: rotation
  rotation: ccw
  chromosome:
  - 1dfaef86ac2b1c9d5d6b9e9f109f72
  dx_mm: 4.077726806979973
  dy_mm: 1.944289472733785
  yaw_deg: 4.0550939357696185
  fitness: 24.2463130328018
  from_initial:
    dx_mm: 3.1577402330195654
    dy_mm: 3.151475574433159
    yaw_deg: 3.923907573565957
  swing_mm: 17.329061127542143
- kind: rotation
  rotation: ccw
  chromosome:
  - 3af63f5a5d4caae7a52a19d6c35e82
  - 32efbf5a1c578aa715a75fa9c14ec4
  dx_mm: 3.9957714773628332
  dy_mm: -1.190012889306393
  yaw_deg: 6.994483793504317
  fitness: 19.364544312384666
  from_initial:
    dx_mm: 6.5161865102060705
    dy_mm: -0.09536196986306705
    yaw_deg: 7.245587167807673
  swing_mm: 11.766002209801012
- kind: rotation
  rotation: ccw
  chromosome:
  - 1dbaff86ac2b5cbd5d6b9e9f109f32
  dx_mm: 1.6870659928514162
  dy_mm: 0.45126898583779607
  yaw_deg: 8.705096214780104
  fitness: 44.15158098879002
  from_initial:
    dx_mm: 9.47555446084653
    dy_mm: 4.574440621108301
    yaw_deg: 11.180229247041197
  swing_mm: 29.9938778299034
- kind: rotation
  rotation: ccw
  chromosome:
  - 86b0ad92def8f0aa9001e27dbe1ee2
  dx_mm: 0.5411303025454242
  dy_mm: 0.017552611255553074
  yaw_deg: 11.167559842491382
  fitness: 50.51366575389265
  from_initial:
    dx_mm: 4.628937999232898
    dy_mm: 8.676397934362349
    yaw_deg: 9.009575803437277
  swing_mm: 37.746937141895756
