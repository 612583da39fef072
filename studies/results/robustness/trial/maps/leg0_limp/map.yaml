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
  step_cells: 231
  good_step_cells: 3
  turn_cells: 6
  qd_score: 3778.363
  commit: 6ccad91
  command: bsdrake map --out studies/results/robustness/trial/maps/leg0_limp --workers
    2 --profile map-damaged --world studies/worlds/damage_classes.yaml leg0_limp --from
    studies/results/map
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - f56f8787b1e283c99df0aa8402e129
  dx_mm: 18.61794073427482
  dy_mm: 2.0729291072165927
  yaw_deg: 5.012811459918554
  fitness: 4.039645865468188
  from_initial:
    dx_mm: 15.977293751056491
    dy_mm: 0.3232040988409475
    yaw_deg: 4.757708980468469
  swing_mm: 8.946248497391148
- kind: translation
  direction_deg: 45.0
  chromosome:
  - fc1fd30d55536a20c17b2e320082ff
  dx_mm: 15.015915067177431
  dy_mm: 10.505573472510523
  yaw_deg: 4.083436526939314
  fitness: 19.66024083682564
  from_initial:
    dx_mm: 20.47533259359097
    dy_mm: 11.01038813285459
    yaw_deg: 4.180764119796397
  swing_mm: 17.861701279095783
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 784e1d09907aec1ed60f545b7c2566
  dx_mm: -0.06289231090690262
  dy_mm: 17.48686436484184
  yaw_deg: -4.089729310657486
  fitness: 11.261106818423086
  from_initial:
    dx_mm: -0.34694925495477436
    dy_mm: 20.66830666916531
    yaw_deg: -3.9261157294273032
  swing_mm: 17.337951349778436
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 5aabbe90aa736bb9aeb4bae6fc8947
  dx_mm: -14.382390667139319
  dy_mm: 8.540377725072101
  yaw_deg: -0.31889774438441065
  fitness: 18.492796456165053
  from_initial:
    dx_mm: -16.14937132752879
    dy_mm: 7.480740652183067
    yaw_deg: -0.5506301810921507
  swing_mm: 17.113743616136773
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 83cc9bf0a98202f14af66d9777b1c3
  dx_mm: -19.60385126352677
  dy_mm: 0.8599198999211733
  yaw_deg: 2.74039085428772
  fitness: 6.258561591983607
  from_initial:
    dx_mm: -20.332168298196727
    dy_mm: 1.4538568878097113
    yaw_deg: 2.800507974332381
  swing_mm: 5.301701516277753
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 0f136fdc92790eebe513f965b4698f
  - 83db8cf0aa8503e149f66f8787b1a6
  dx_mm: -15.26618681657886
  dy_mm: -11.164523178593885
  yaw_deg: 12.361505775347185
  fitness: 20.680931147903426
  from_initial:
    dx_mm: 11.58354293893234
    dy_mm: -1.348357082017928
    yaw_deg: 10.731323158559146
  swing_mm: 18.879314491865745
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 8885b184db9cf0bb8111e11ad563f2
  dx_mm: -0.8650730911096566
  dy_mm: -22.775701867507316
  yaw_deg: 7.632857817168
  fitness: 7.432468963048963
  from_initial:
    dx_mm: 1.0572811802010922
    dy_mm: -22.970212249387668
    yaw_deg: 7.781093814337122
  swing_mm: 6.670686656400427
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 5b588efe3d17956d7d086b26d84159
  dx_mm: 13.552370311381813
  dy_mm: -18.454183750045566
  yaw_deg: 0.28892909336229583
  fitness: 14.135307090222648
  from_initial:
    dx_mm: 10.863581700107849
    dy_mm: -18.286593211980858
    yaw_deg: 0.24495649699141936
  swing_mm: 11.778177143433672
- kind: rotation
  rotation: ccw
  chromosome:
  - d909fe7ec9f81fd5346b6e3e769735
  - 108f721db2fb86a7ab0c8f387b8f9f
  dx_mm: 4.662469926324372
  dy_mm: -1.4198641518999116
  yaw_deg: 6.617112954636147
  fitness: 20.60504288637961
  from_initial:
    dx_mm: 4.3338404223880485
    dy_mm: -0.6861515512986247
    yaw_deg: 6.643716614670685
  swing_mm: 14.208873677637682
- kind: rotation
  rotation: cw
  chromosome:
  - 5d6f96cc2d5b560398ccad3e2c79c8
  dx_mm: -2.206946308913939
  dy_mm: -1.3571254725451958
  yaw_deg: -2.1650487269879903
  fitness: 5.597284341612097
  from_initial:
    dx_mm: -1.8527967034149129
    dy_mm: -0.8507343607591713
    yaw_deg: -1.8707873039564777
  swing_mm: 2.8166514286866633
repertoire:
- kind: translation
  direction_deg: 219.57
  chromosome:
  - 3a87befe54b04c3dbe4b2e5cd75c2d
  - 3a87be331241726490512e5cd75c2d
  - 3397be3312417663905438c48802b6
  - 33ab423312417264905038e4c802b6
  dx_mm: -34.01178414074896
  dy_mm: -28.106632708348997
  yaw_deg: -8.10601532599291
  fitness: 31.747073843413748
  from_initial:
    dx_mm: -8.405415174644693
    dy_mm: -16.454112768065567
    yaw_deg: -8.982882945750807
  swing_mm: 24.878663748940387
- kind: translation
  direction_deg: 200.255
  chromosome:
  - 5b473cd0b74d9e13632ad6270936ce
  - 9bc81cbd92d9e8c93b5eaef4796726
  dx_mm: -34.27825531344022
  dy_mm: -12.649367381214182
  yaw_deg: 2.5532712811108156
  fitness: 25.463433173954876
  from_initial:
    dx_mm: -36.90384044683819
    dy_mm: -12.90661526566072
    yaw_deg: 3.091302075245715
  swing_mm: 31.545464118134
- kind: translation
  direction_deg: 164.405
  chromosome:
  - a4b8c3f6c931d529d861ed9c2e48b2
  - 6437e38698d9a1510b173684436d26
  dx_mm: -34.52675196994918
  dy_mm: 9.636904625035935
  yaw_deg: 0.09640808208619563
  fitness: 25.124448378705313
  from_initial:
    dx_mm: -37.597997402096055
    dy_mm: 9.540127330178134
    yaw_deg: -0.6108031873531171
  swing_mm: 31.518085997730047
- kind: translation
  direction_deg: 158.771
  chromosome:
  - c568412c83d2b4d1a3b3c24101ab4d
  - ccd4bc77fd49afc71b8d9b6fcce4be
  dx_mm: -33.703255377389226
  dy_mm: 13.092276802010883
  yaw_deg: 1.661032024472987
  fitness: 34.138652548551505
  from_initial:
    dx_mm: -20.664018022047543
    dy_mm: 9.521401093839902
    yaw_deg: 1.4113674293289795
  swing_mm: 28.029274404076446
- kind: translation
  direction_deg: 176.274
  chromosome:
  - 7931017a394f09140bfc1ee70f452b
  dx_mm: -28.5880125178029
  dy_mm: 1.8615058487802005
  yaw_deg: -5.630785320222937
  fitness: 8.201211692524423
  from_initial:
    dx_mm: -26.29672954395505
    dy_mm: 0.4564806969517368
    yaw_deg: -6.3467132716887535
  swing_mm: 6.368904096105078
- kind: translation
  direction_deg: 156.674
  chromosome:
  - 223435fa92468bd85fce8de4fdc0e8
  - 96fd5256fd7eb84d314ee7e2b0c44c
  dx_mm: -29.668164887689574
  dy_mm: 12.793176369777182
  yaw_deg: 0.9051536449346155
  fitness: 54.388995476905
  from_initial:
    dx_mm: -19.772398863557743
    dy_mm: 16.197965401111404
    yaw_deg: 0.8757156364494605
  swing_mm: 49.66965194293479
- kind: translation
  direction_deg: 141.309
  chromosome:
  - a7389410099d1f4c2bdce38e642a91
  dx_mm: -27.582338165057152
  dy_mm: 22.09012845057969
  yaw_deg: -6.326540504021198
  fitness: 30.952260528892918
  from_initial:
    dx_mm: -27.425867063108658
    dy_mm: 34.73043627073565
    yaw_deg: -4.296700820575266
  swing_mm: 23.57361211779962
- kind: translation
  direction_deg: 134.236
  chromosome:
  - a5c7b374c20ab74b0d785a43427f2d
  - 4aa9f590bb306b99a6b4dac1ed8907
  dx_mm: -25.098031569201453
  dy_mm: 25.776673787664393
  yaw_deg: 8.611199143027532
  fitness: 30.164053482732108
  from_initial:
    dx_mm: -14.729408048214234
    dy_mm: 28.265580737945747
    yaw_deg: 9.28841533162059
  swing_mm: 22.79838743770662
- kind: translation
  direction_deg: 194.835
  chromosome:
  - 7d6fa5bd2a9c080191fdad7f2c7bd0
  dx_mm: -22.671880398688813
  dy_mm: -6.005011103940718
  yaw_deg: 0.9869486944618031
  fitness: 11.492529776312438
  from_initial:
    dx_mm: -26.14961166540637
    dy_mm: -5.001289304956478
    yaw_deg: 1.7447113787245676
  swing_mm: 22.090808697807773
- kind: translation
  direction_deg: 191.734
  chromosome:
  - 67cc45a9b4a3160792e6e8fc59c846
  dx_mm: -22.223878422502203
  dy_mm: -4.615940594611756
  yaw_deg: 4.389809785599379
  fitness: 6.077104780251202
  from_initial:
    dx_mm: -24.450565218255246
    dy_mm: -2.583053984259076
    yaw_deg: 4.726890923158228
  swing_mm: 12.743151897533792
- kind: translation
  direction_deg: 196.124
  chromosome:
  - 84db9cf0bb8101e118e563f18885b1
  dx_mm: -21.263835424530956
  dy_mm: -6.146980267335415
  yaw_deg: 5.192720701231972
  fitness: 4.438597659542085
  from_initial:
    dx_mm: -20.337449884507574
    dy_mm: -5.16789272407703
    yaw_deg: 5.45024109939256
  swing_mm: 3.5275005821069114
- kind: translation
  direction_deg: 191.438
  chromosome:
  - 83ddbbf0bb7201e028f36ac37885c1
  dx_mm: -21.35775050602627
  dy_mm: -4.32104703088379
  yaw_deg: 5.065943477127456
  fitness: 5.866577487872343
  from_initial:
    dx_mm: -18.442106940576345
    dy_mm: -3.3673009982092634
    yaw_deg: 5.5186634155722665
  swing_mm: 5.521391432929228
- kind: translation
  direction_deg: 207.02
  chromosome:
  - 73dbacf0aa7201e018d365b28885c1
  dx_mm: -18.6361526967047
  dy_mm: -9.503983382132988
  yaw_deg: 5.311982564139426
  fitness: 3.4657732028557366
  from_initial:
    dx_mm: -15.826496435658655
    dy_mm: -7.6949265029069185
    yaw_deg: 5.105048847514202
  swing_mm: 2.602182785579444
- kind: translation
  direction_deg: 193.562
  chromosome:
  - 7d6fa5bd3a9c080191fdad7f2c7bd0
  dx_mm: -18.994147642658483
  dy_mm: -4.581663594801749
  yaw_deg: 0.5250009065373831
  fitness: 8.54428290092994
  from_initial:
    dx_mm: -20.746641199454896
    dy_mm: -3.208860292500365
    yaw_deg: 1.2829016295735183
  swing_mm: 21.651103151465964
- kind: translation
  direction_deg: 186.436
  chromosome:
  - 7d6ba7be2b8c080199fcad3f3e3bd0
  dx_mm: -19.125071901487786
  dy_mm: -2.1573333023577854
  yaw_deg: 4.7652128958988555
  fitness: 9.403496914262593
  from_initial:
    dx_mm: -20.18713227995619
    dy_mm: 3.055465381825343
    yaw_deg: 5.459057107047901
  swing_mm: 15.738727252741734
- kind: translation
  direction_deg: 177.488
  chromosome:
  - 83cc9bf0a98202f14af66d9777b1c3
  dx_mm: -19.60385126352677
  dy_mm: 0.8599198999211733
  yaw_deg: 2.74039085428772
  fitness: 6.258561591983607
  from_initial:
    dx_mm: -20.332168298196727
    dy_mm: 1.4538568878097113
    yaw_deg: 2.800507974332381
  swing_mm: 5.301701516277753
- kind: translation
  direction_deg: 173.71
  chromosome:
  - 83db8cf0aa9503e149f66e8787b1e6
  dx_mm: -18.368991899259278
  dy_mm: 2.0247620291773707
  yaw_deg: 2.3420951151771576
  fitness: 6.6462985360864675
  from_initial:
    dx_mm: -13.466995500873967
    dy_mm: 3.7323924101444237
    yaw_deg: 2.048618142533762
  swing_mm: 4.825163347475951
- kind: translation
  direction_deg: 154.935
  chromosome:
  - 7b2c6377694c0a9c0eee3ee70f447e
  dx_mm: -19.53564359012512
  dy_mm: 9.136436668659588
  yaw_deg: -6.543651498137753
  fitness: 3.2847294081433724
  from_initial:
    dx_mm: -18.375711632846816
    dy_mm: 7.921862281021456
    yaw_deg: -6.666895258510495
  swing_mm: 2.810829767147998
- kind: translation
  direction_deg: 147.871
  chromosome:
  - 8aa31b393bd6c30debba7ff5471ab0
  - 8aa31fa77bd6c30dcf3a25d5571f80
  dx_mm: -19.50761477369148
  dy_mm: 12.250840338977088
  yaw_deg: 0.34184508819946396
  fitness: 23.14269080264104
  from_initial:
    dx_mm: -20.122150552823246
    dy_mm: 13.183261277340918
    yaw_deg: -0.3290569897068647
  swing_mm: 16.23764028549481
- kind: translation
  direction_deg: 240.008
  chromosome:
  - 2ae701b33d822596aa71280c0dfa9d
  - e0a601b13db226149c7c3d97297aad
  dx_mm: -16.010890715978434
  dy_mm: -27.74027381216122
  yaw_deg: 9.30884290440139
  fitness: 19.755702365373967
  from_initial:
    dx_mm: -12.955278087565821
    dy_mm: -26.88920883374442
    yaw_deg: 9.20929119777239
  swing_mm: 24.394825688406335
- kind: translation
  direction_deg: 204.503
  chromosome:
  - 83dcadf0bb7601e018d475b28885c2
  dx_mm: -16.396746059879103
  dy_mm: -7.4736013338930825
  yaw_deg: 5.273779103594572
  fitness: 3.1465520162470577
  from_initial:
    dx_mm: -15.112711396312001
    dy_mm: -6.540541315125661
    yaw_deg: 5.44047883652567
  swing_mm: 3.0729197206034344
- kind: translation
  direction_deg: 159.715
  chromosome:
  - 7b246377494d0a9c0eee1ee70f447e
  dx_mm: -16.503130016102517
  dy_mm: 6.099819217270792
  yaw_deg: -5.594012906983224
  fitness: 6.824627522096901
  from_initial:
    dx_mm: -15.603644041978347
    dy_mm: 4.356774033143492
    yaw_deg: -5.613184902851515
  swing_mm: 6.091329634253437
- kind: translation
  direction_deg: 216.179
  chromosome:
  - 0f136fdc92790eebe513f965b4698f
  - 83db8cf0aa8503e149f66f8787b1a6
  dx_mm: -15.26618681657886
  dy_mm: -11.164523178593885
  yaw_deg: 12.361505775347185
  fitness: 20.680931147903426
  from_initial:
    dx_mm: 11.58354293893234
    dy_mm: -1.348357082017928
    yaw_deg: 10.731323158559146
  swing_mm: 18.879314491865745
- kind: translation
  direction_deg: 202.874
  chromosome:
  - 849b88f0bb8101e118e563f18884b1
  dx_mm: -15.043216852475139
  dy_mm: -6.346520745104268
  yaw_deg: 6.530463398955847
  fitness: 4.793948169318238
  from_initial:
    dx_mm: -15.291837356727372
    dy_mm: -5.2672077392492165
    yaw_deg: 6.6870634752315725
  swing_mm: 6.171477182730249
- kind: translation
  direction_deg: 181.826
  chromosome:
  - 7c3562784e1c09907aec1ed60f547b
  dx_mm: -14.86051433074877
  dy_mm: -0.4737406357793751
  yaw_deg: -2.1469247372461524
  fitness: 3.465862273037004
  from_initial:
    dx_mm: -12.57725609760358
    dy_mm: -0.8104149204343795
    yaw_deg: -1.848444842640593
  swing_mm: 3.037964867814715
- kind: translation
  direction_deg: 149.298
  chromosome:
  - 5aabbe90aa736bb9aeb4bae6fc8947
  dx_mm: -14.382390667139319
  dy_mm: 8.540377725072101
  yaw_deg: -0.31889774438441065
  fitness: 18.492796456165053
  from_initial:
    dx_mm: -16.14937132752879
    dy_mm: 7.480740652183067
    yaw_deg: -0.5506301810921507
  swing_mm: 17.113743616136773
- kind: translation
  direction_deg: 245.287
  chromosome:
  - 2aa701b33d822596a871280c0dfa9d
  - e0a601b13da226949c7c3d97297aad
  dx_mm: -13.139151230837168
  dy_mm: -28.549805642889904
  yaw_deg: 3.8379093309214882
  fitness: 17.15657718139269
  from_initial:
    dx_mm: -11.315504451675402
    dy_mm: -31.299758907672768
    yaw_deg: 3.3278102096039044
  swing_mm: 23.260231328400206
- kind: translation
  direction_deg: 222.636
  chromosome:
  - 7d6fa5bd2b9c08019979ad3e2c3bd0
  dx_mm: -12.078751725158035
  dy_mm: -11.120956949763734
  yaw_deg: 5.448775681799625
  fitness: 9.061997630719192
  from_initial:
    dx_mm: -8.652851151027079
    dy_mm: -11.210712926450958
    yaw_deg: 5.12459797687847
  swing_mm: 9.262957385858469
- kind: translation
  direction_deg: 211.412
  chromosome:
  - 83dcadf0bb7601e018d475b29885c2
  dx_mm: -13.680997381159159
  dy_mm: -8.355002470365834
  yaw_deg: 5.708719873520051
  fitness: 3.156249052263861
  from_initial:
    dx_mm: -13.685192569798772
    dy_mm: -7.342290626569717
    yaw_deg: 6.168537657403657
  swing_mm: 4.702355844530415
- kind: translation
  direction_deg: 197.133
  chromosome:
  - 849b88e0bb8101e118e463f1a884b1
  dx_mm: -13.17044672658227
  dy_mm: -4.060164289511846
  yaw_deg: 4.260202738141115
  fitness: 8.67200641155351
  from_initial:
    dx_mm: -12.04812706775144
    dy_mm: -1.69912176400779
    yaw_deg: 3.6391438141851076
  swing_mm: 7.699409576392589
- kind: translation
  direction_deg: 176.064
  chromosome:
  - 5d6e98be1b5c6403a9fc9e5e2c79bb
  dx_mm: -12.944502341289674
  dy_mm: 0.8907293233202709
  yaw_deg: 1.4876292405252123
  fitness: 10.70700888826181
  from_initial:
    dx_mm: -5.284184379741656
    dy_mm: -6.919106719371671
    yaw_deg: -4.169749373705868
  swing_mm: 17.977430756247966
- kind: translation
  direction_deg: 155.839
  chromosome:
  - 742444876a3f0da44bfe1fd71f447d
  dx_mm: -12.862004568418712
  dy_mm: 5.769876485917553
  yaw_deg: -5.08997099558545
  fitness: 5.553509534958613
  from_initial:
    dx_mm: -12.064510193543686
    dy_mm: 5.902797054503845
    yaw_deg: -5.159211443934153
  swing_mm: 14.802604104865631
- kind: translation
  direction_deg: 152.518
  chromosome:
  - 7c2353777a3d2b9a4dfe0fe80f44ad
  dx_mm: -12.405731929563963
  dy_mm: 6.4530455679368055
  yaw_deg: -3.757868999227358
  fitness: 3.2201315620008293
  from_initial:
    dx_mm: -12.666316422760005
    dy_mm: 6.184418462062586
    yaw_deg: -4.202679876340308
  swing_mm: 3.7268224083780814
- kind: translation
  direction_deg: 220.989
  chromosome:
  - 73dbadf0ab7201e018d365b28c85c1
  dx_mm: -10.904248647384662
  dy_mm: -9.4752403433805
  yaw_deg: 6.285968678699221
  fitness: 7.685080715726481
  from_initial:
    dx_mm: -9.215588865759795
    dy_mm: -7.606471507422802
    yaw_deg: 6.1221288870509
  swing_mm: 6.751958202503956
- kind: translation
  direction_deg: 211.877
  chromosome:
  - fc60ae2ebc29627294e13ae56d2bbd
  dx_mm: -10.029267311209374
  dy_mm: -6.23717452251001
  yaw_deg: 2.0526568944621193
  fitness: 11.684449330238719
  from_initial:
    dx_mm: -8.38240565469972
    dy_mm: -6.926583515361157
    yaw_deg: 1.8832326337337741
  swing_mm: 14.746131491394648
- kind: translation
  direction_deg: 198.911
  chromosome:
  - 7d6fa5bd2b9c080199f9ad3f2c3bd0
  dx_mm: -11.75240691049995
  dy_mm: -4.026277483696772
  yaw_deg: 1.8520545167871996
  fitness: 14.448558072749488
  from_initial:
    dx_mm: -19.541895572339786
    dy_mm: -3.9673745878605087
    yaw_deg: 1.9256042969446303
  swing_mm: 23.118075528753113
- kind: translation
  direction_deg: 192.071
  chromosome:
  - 7c2462784d0c0a9168fc0ed60f578a
  dx_mm: -10.395214408599864
  dy_mm: -2.2230554715861395
  yaw_deg: 0.20940519588863415
  fitness: 7.101733809135446
  from_initial:
    dx_mm: -3.7265863339749568
    dy_mm: -2.125281272232877
    yaw_deg: 0.19239491787871343
  swing_mm: 5.748820089595994
- kind: translation
  direction_deg: 184.777
  chromosome:
  - 7d6fa5bd2b9c001198f9ad3f2c3bd8
  dx_mm: -11.529728336199462
  dy_mm: -0.9635669014904511
  yaw_deg: 4.184379901767045
  fitness: 11.877922746500484
  from_initial:
    dx_mm: -12.738753532466834
    dy_mm: 0.1284117871029312
    yaw_deg: 3.7217135603456346
  swing_mm: 15.193844972520928
- kind: translation
  direction_deg: 178.607
  chromosome:
  - 81d98cf0ea9503e149f66e8787b1e7
  dx_mm: -10.21842847157701
  dy_mm: 0.2485278888759863
  yaw_deg: 4.437863040953929
  fitness: 7.797153520890177
  from_initial:
    dx_mm: -9.258161563150816
    dy_mm: 0.976625627023995
    yaw_deg: 4.883885483144747
  swing_mm: 15.657738352405055
- kind: translation
  direction_deg: 152.011
  chromosome:
  - 7b2463776acc0a9c0eee3ee70f447e
  dx_mm: -11.225214233363062
  dy_mm: 5.965758182542231
  yaw_deg: -7.638784920402562
  fitness: 5.374898270203138
  from_initial:
    dx_mm: -18.728174944307582
    dy_mm: 7.205074964827587
    yaw_deg: -8.272135740269734
  swing_mm: 9.092937922915908
- kind: translation
  direction_deg: 237.364
  chromosome:
  - 524b5c9933baa637a9191503e9f86d
  dx_mm: -9.196705662303998
  dy_mm: -14.360568802414086
  yaw_deg: -4.105450775965799
  fitness: 5.074839918719861
  from_initial:
    dx_mm: -2.731959377836439
    dy_mm: -12.626641289751936
    yaw_deg: -4.458677117334789
  swing_mm: 25.81123273017672
- kind: translation
  direction_deg: 226.058
  chromosome:
  - 7c6fa5bd2b9c08019978ad3f2c3bc0
  dx_mm: -9.515929862964025
  dy_mm: -9.873926425372385
  yaw_deg: 5.097555058997949
  fitness: 7.253866300449758
  from_initial:
    dx_mm: -6.221315859273702
    dy_mm: -10.23770129846163
    yaw_deg: 4.7034685121259905
  swing_mm: 8.756676740875209
- kind: translation
  direction_deg: 219.271
  chromosome:
  - 73dbacf0ab7200e458d365b28885c1
  dx_mm: -8.562806596569098
  dy_mm: -7.001426981865549
  yaw_deg: 3.9359871539371682
  fitness: 5.280373200456156
  from_initial:
    dx_mm: -7.121185542101115
    dy_mm: -5.786079845888572
    yaw_deg: 4.1366684162756275
  swing_mm: 5.809367696351602
- kind: translation
  direction_deg: 188.053
  chromosome:
  - dc7730c928146c124da315971f447d
  dx_mm: -8.998499471009143
  dy_mm: -1.2732178618388696
  yaw_deg: -2.152289472188908
  fitness: 21.549776657166873
  from_initial:
    dx_mm: -7.97533762996755
    dy_mm: -1.3422669452735203
    yaw_deg: -2.079051975981732
  swing_mm: 26.81112943416781
- kind: translation
  direction_deg: 177.055
  chromosome:
  - a1d98cf0ea9503e149f66e8f87b1e7
  dx_mm: -9.045216664593793
  dy_mm: 0.46527131306504704
  yaw_deg: 5.104888340527953
  fitness: 9.314469233352547
  from_initial:
    dx_mm: -8.137623932136579
    dy_mm: 2.0483006937465444
    yaw_deg: 5.648841181098599
  swing_mm: 14.78383409398673
- kind: translation
  direction_deg: 162.013
  chromosome:
  - 7a928112a3baa4a77027be98ea85dc
  dx_mm: -9.481863952872523
  dy_mm: 3.078406176548047
  yaw_deg: 0.09736984350508807
  fitness: 11.294007477885877
  from_initial:
    dx_mm: -6.591890791081154
    dy_mm: 0.7122413049176858
    yaw_deg: -0.7235625728155397
  swing_mm: 8.024887697049797
- kind: translation
  direction_deg: 146.936
  chromosome:
  - 7b2463777d4c0a9c0eee1ee70f447e
  dx_mm: -8.289445215763102
  dy_mm: 5.396398030962022
  yaw_deg: -4.867049560396756
  fitness: 7.022933699730926
  from_initial:
    dx_mm: -7.94681552828618
    dy_mm: 5.423205426089653
    yaw_deg: -5.2702477207505405
  swing_mm: 14.627337501572528
- kind: translation
  direction_deg: 136.581
  chromosome:
  - 742444876a3f0da4cbfe1fd71f447d
  dx_mm: -8.383467238415
  dy_mm: 7.93313745113638
  yaw_deg: -3.7283263626608534
  fitness: 13.473512123713206
  from_initial:
    dx_mm: -9.860264787440954
    dy_mm: 8.354438871202586
    yaw_deg: -3.637609865560342
  swing_mm: 16.348865007774457
- kind: translation
  direction_deg: 135.786
  chromosome:
  - 1dbaef86aa6a19df9d639ebf008f72
  dx_mm: -9.04958789851316
  dy_mm: 8.80470974575462
  yaw_deg: 0.4237633305043692
  fitness: 19.79489712664064
  from_initial:
    dx_mm: -8.194252473924632
    dy_mm: 8.007630573464114
    yaw_deg: 0.5053877771854199
  swing_mm: 21.550582235494396
- kind: translation
  direction_deg: 128.708
  chromosome:
  - 7a2f9b12927ffc1ee50f556b5c2183
  dx_mm: -9.198575929006656
  dy_mm: 11.478569701022018
  yaw_deg: -0.13314352425716056
  fitness: 25.60622322017931
  from_initial:
    dx_mm: -3.0022652165935386
    dy_mm: 12.144525991056975
    yaw_deg: -0.8306680068184126
  swing_mm: 23.594732271597
- kind: translation
  direction_deg: 250.7
  chromosome:
  - 2c89cb5d4fb8ceab7c8603a7fc9d3c
  dx_mm: -7.074852517634751
  dy_mm: -20.20216041417676
  yaw_deg: 3.2341467502719454
  fitness: 22.626320359634867
  from_initial:
    dx_mm: 1.6534390925452278
    dy_mm: -24.764562547668433
    yaw_deg: 2.0037401559973627
  swing_mm: 19.235788500812067
- kind: translation
  direction_deg: 244.577
  chromosome:
  - 564b5c9833baa637a9191703e9f86d
  dx_mm: -6.923798280861646
  dy_mm: -14.566672565556814
  yaw_deg: -3.706617932247097
  fitness: 8.276280774552799
  from_initial:
    dx_mm: -2.794835822071988
    dy_mm: -17.627146476511488
    yaw_deg: -5.118573440029542
  swing_mm: 24.13707122935207
- kind: translation
  direction_deg: 240.864
  chromosome:
  - 86b0adb2def8f0aa9001e27dfe1ee2
  dx_mm: -6.813717128212223
  dy_mm: -12.223587659697586
  yaw_deg: 5.112347218779081
  fitness: 25.630836594612127
  from_initial:
    dx_mm: 0.8659126046404324
    dy_mm: -1.4258593971853448
    yaw_deg: 3.402929437530041
  swing_mm: 31.49625386247045
- kind: translation
  direction_deg: 211.042
  chromosome:
  - 0f457e8c2563778a4c0a9c0eff16e7
  dx_mm: -6.982472363398967
  dy_mm: -4.2025377391935494
  yaw_deg: -1.6512751445419505
  fitness: 19.297816015652977
  from_initial:
    dx_mm: -3.7491833884665726
    dy_mm: -0.7698363261791334
    yaw_deg: -1.7417036509209474
  swing_mm: 19.78046710671111
- kind: translation
  direction_deg: 199.846
  chromosome:
  - 0f448d8c2454877a3e2c9b3efe0797
  dx_mm: -6.9021551449148015
  dy_mm: -2.491179938104054
  yaw_deg: -1.303579727305132
  fitness: 19.431591524523515
  from_initial:
    dx_mm: -7.32165665177198
    dy_mm: -1.7056421034939218
    yaw_deg: -1.6757670051550426
  swing_mm: 19.998976248788523
- kind: translation
  direction_deg: 181.37
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -7.287659600005625
  dy_mm: -0.17427964660437018
  yaw_deg: -0.7971158264551512
  fitness: 1.8894630135605448
  from_initial:
    dx_mm: -6.738569623912543
    dy_mm: 0.19594967829017024
    yaw_deg: -0.9299664276844336
  swing_mm: 12.202870891727224
- kind: translation
  direction_deg: 176.026
  chromosome:
  - 946160e362a27953d4e24510ef608d
  dx_mm: -6.512995237142759
  dy_mm: 0.452429363624849
  yaw_deg: -3.1589536127101674
  fitness: 32.74474399639644
  from_initial:
    dx_mm: -6.283927750615396
    dy_mm: -3.842580952030093
    yaw_deg: -4.32290022582293
  swing_mm: 31.616945824592456
- kind: translation
  direction_deg: 155.555
  chromosome:
  - be235c7603a9fc9d6e2c79ca5e85dc
  dx_mm: -6.662450071933684
  dy_mm: 3.028521844586179
  yaw_deg: 1.0334345596151877
  fitness: 10.381821151458531
  from_initial:
    dx_mm: -7.398887058328945
    dy_mm: 3.401367206757525
    yaw_deg: 0.849477292521219
  swing_mm: 9.939741357886357
- kind: translation
  direction_deg: 139.079
  chromosome:
  - ea4a82c52bc51f8ea07306e2082877
  dx_mm: -7.614584768808848
  dy_mm: 6.600794175301819
  yaw_deg: -0.19843648797983793
  fitness: 25.65072159237003
  from_initial:
    dx_mm: -2.041938001706929
    dy_mm: 1.4420359858691696
    yaw_deg: -0.664002206658476
  swing_mm: 31.3949418145279
- kind: translation
  direction_deg: 117.389
  chromosome:
  - 7a2f9b12917ffc1ee50f556b5c2183
  dx_mm: -7.214624058786755
  dy_mm: 13.924712238458532
  yaw_deg: -0.5654645019671493
  fitness: 21.40023827396898
  from_initial:
    dx_mm: -3.0430626397191087
    dy_mm: 15.593339712855153
    yaw_deg: -0.8554198900458124
  swing_mm: 21.92965945346311
- kind: translation
  direction_deg: 258.639
  chromosome:
  - 8885b184db9cf0bb8111e11af563f2
  dx_mm: -5.467931224572418
  dy_mm: -27.21416928797659
  yaw_deg: 5.809192123398539
  fitness: 4.924016595405684
  from_initial:
    dx_mm: -4.430521112009954
    dy_mm: -26.758035704904206
    yaw_deg: 5.9843388588420074
  swing_mm: 6.422460354373957
- kind: translation
  direction_deg: 258.676
  chromosome:
  - 84d1cd95fd3ce2abac03e01dff7d00
  dx_mm: -4.17654646571633
  dy_mm: -20.85683919081935
  yaw_deg: 4.691830022940807
  fitness: 18.910050568917214
  from_initial:
    dx_mm: -0.9326616262915253
    dy_mm: -26.241465637785836
    yaw_deg: 3.6448481282844956
  swing_mm: 31.707837733626324
- kind: translation
  direction_deg: 254.187
  chromosome:
  - 87b1e283cb9df0ab8301e119f66e87
  dx_mm: -5.514799377004961
  dy_mm: -19.47222619779378
  yaw_deg: 6.33463485497119
  fitness: 10.276095117559386
  from_initial:
    dx_mm: -3.253892566928454
    dy_mm: -17.630799069439597
    yaw_deg: 7.030094952396897
  swing_mm: 15.21409702430231
- kind: translation
  direction_deg: 253.414
  chromosome:
  - 87b1e283cda9f0aa8603e129f66f96
  dx_mm: -5.212496365344661
  dy_mm: -17.500604034616316
  yaw_deg: 3.6145517864272403
  fitness: 9.558955644049393
  from_initial:
    dx_mm: -5.648868070741074
    dy_mm: -20.194371241879015
    yaw_deg: 3.308405422484733
  swing_mm: 13.854601412587618
- kind: translation
  direction_deg: 252.02
  chromosome:
  - 87b1e183dbdcf0aa8403e129f46e97
  dx_mm: -5.17288453317185
  dy_mm: -15.93926874646488
  yaw_deg: 3.988913647321761
  fitness: 11.428042243212255
  from_initial:
    dx_mm: -5.112402395515566
    dy_mm: -18.888024593554928
    yaw_deg: 3.8422272471991827
  swing_mm: 15.71456144230153
- kind: translation
  direction_deg: 244.705
  chromosome:
  - 73dbadf2ab7201e018d365928c94c1
  dx_mm: -4.084032446627783
  dy_mm: -8.641847691126628
  yaw_deg: 3.483962382872015
  fitness: 5.477378260240695
  from_initial:
    dx_mm: -4.654566691068694
    dy_mm: -7.738284074687969
    yaw_deg: 4.046245545074929
  swing_mm: 6.292792898917514
- kind: translation
  direction_deg: 237.776
  chromosome:
  - 87b1e293cda9f0aa8603e129f66f96
  dx_mm: -4.785067528834406
  dy_mm: -7.591474920846556
  yaw_deg: 2.795811458778232
  fitness: 8.664225525786486
  from_initial:
    dx_mm: -5.621307775398633
    dy_mm: -11.096287669047015
    yaw_deg: 2.6242946029629954
  swing_mm: 15.007509343652544
- kind: translation
  direction_deg: 222.62
  chromosome:
  - 5c6f96cd0d53560398ecad3e2c79ca
  dx_mm: -4.503825008560961
  dy_mm: -4.1443482719120635
  yaw_deg: -1.754664156033078
  fitness: 6.783394383581574
  from_initial:
    dx_mm: -4.558552923034909
    dy_mm: -4.317961400071827
    yaw_deg: -1.7539356053513917
  swing_mm: 6.386943019374937
- kind: translation
  direction_deg: 209.859
  chromosome:
  - fe418a2eab49647294f03bc16d3bbb
  dx_mm: -5.785939762077058
  dy_mm: -3.3215037530419003
  yaw_deg: 0.8598775190679152
  fitness: 11.832699560296884
  from_initial:
    dx_mm: -6.072377520177127
    dy_mm: -5.600098033401821
    yaw_deg: 0.855136119448521
  swing_mm: 23.458603421668844
- kind: translation
  direction_deg: 156.109
  chromosome:
  - be2b5c7603a9fc9d6e2c79ca5d6f99
  dx_mm: -5.483480665360867
  dy_mm: 2.4289494755395253
  yaw_deg: -0.9840210025413214
  fitness: 10.920372446326343
  from_initial:
    dx_mm: -5.730413089149375
    dy_mm: 2.8039913939577716
    yaw_deg: -1.214804969969675
  swing_mm: 10.286850939597125
- kind: translation
  direction_deg: 121.61
  chromosome:
  - 497efac84f4b2a42ea3e82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -4.0166995077074175
  dy_mm: 6.526590607410242
  yaw_deg: -12.71500942145986
  fitness: 17.873277657739646
  from_initial:
    dx_mm: -5.753829804796095
    dy_mm: 7.456646782060042
    yaw_deg: -12.911502675202007
  swing_mm: 33.499892162550886
- kind: translation
  direction_deg: 114.574
  chromosome:
  - 3a90575dc9be9efb52d732b1f6d1e0
  - e94d769d8d6d168a21d8425b5b587e
  dx_mm: -4.266475214693724
  dy_mm: 9.329987256796123
  yaw_deg: -2.620428015308761
  fitness: 18.860582854092378
  from_initial:
    dx_mm: -1.7052455587943192
    dy_mm: 6.343889466743667
    yaw_deg: -3.869508429078875
  swing_mm: 14.516377028258772
- kind: translation
  direction_deg: 103.158
  chromosome:
  - 784e1d099069fc0ed60f55597c3256
  dx_mm: -4.150131588168888
  dy_mm: 17.752106852916633
  yaw_deg: -4.271027419207372
  fitness: 10.887645119068905
  from_initial:
    dx_mm: -4.451128069649298
    dy_mm: 21.706078826466335
    yaw_deg: -4.239900566754069
  swing_mm: 15.24005002257891
- kind: translation
  direction_deg: 100.399
  chromosome:
  - 6d3dfc4b2e5cd7542d3a07befe54b0
  - 7264885038e48802f6338b63331341
  dx_mm: -5.256088508328951
  dy_mm: 28.641612145285553
  yaw_deg: -4.53161601537308
  fitness: 25.559168435610133
  from_initial:
    dx_mm: 10.870006782026591
    dy_mm: 25.014402657382117
    yaw_deg: -4.902660032437887
  swing_mm: 30.842878792057483
- kind: translation
  direction_deg: 264.876
  chromosome:
  - 2c89cb5d4fb8ce2b7c8603a7fc9d3c
  dx_mm: -2.0888381139302714
  dy_mm: -23.29553125582298
  yaw_deg: 1.1322200610519393
  fitness: 14.877230467334563
  from_initial:
    dx_mm: 12.247843717934035
    dy_mm: -22.591517723193594
    yaw_deg: 0.651449251621696
  swing_mm: 20.61207046034761
- kind: translation
  direction_deg: 259.412
  chromosome:
  - 87b1e283cda9f0aa8603e121f66f96
  dx_mm: -3.2711976277243733
  dy_mm: -17.499510123462372
  yaw_deg: 3.8249389447363433
  fitness: 8.566646342610454
  from_initial:
    dx_mm: -4.244391576710102
    dy_mm: -21.456789938286164
    yaw_deg: 2.7014954969103324
  swing_mm: 15.997415635358722
- kind: translation
  direction_deg: 253.529
  chromosome:
  - 7931016a394f0b150d7d2a59f99d47
  dx_mm: -2.630567489565455
  dy_mm: -8.897084896389764
  yaw_deg: -2.7617172039947397
  fitness: 42.20739501096721
  from_initial:
    dx_mm: 8.761378410624962
    dy_mm: -3.830562177048775
    yaw_deg: -2.5973206411875123
  swing_mm: 39.275074630258075
- kind: translation
  direction_deg: 251.951
  chromosome:
  - e94d76958d6d169a21d8425b5b587e
  dx_mm: -2.1315317020423414
  dy_mm: -6.540948397719216
  yaw_deg: 2.7740775988799404
  fitness: 5.760778821499392
  from_initial:
    dx_mm: -2.1410199127670864
    dy_mm: -6.5455587703475215
    yaw_deg: 2.2656931446070043
  swing_mm: 5.596812690376245
- kind: translation
  direction_deg: 236.863
  chromosome:
  - 5d6f96cc2d5b560398ecad3e2c79ca
  dx_mm: -3.3632482771501806
  dy_mm: -5.151907297422063
  yaw_deg: -2.8185207941126373
  fitness: 4.5375056857446605
  from_initial:
    dx_mm: -3.778270912463218
    dy_mm: -5.626613484986416
    yaw_deg: -1.922677558059553
  swing_mm: 4.4603276707915285
- kind: translation
  direction_deg: 228.828
  chromosome:
  - 5d6f96cc2d5b460398ecad3e2c79ca
  dx_mm: -3.3266300930593875
  dy_mm: -3.803762024419327
  yaw_deg: -2.619827843672936
  fitness: 4.578495519050964
  from_initial:
    dx_mm: -4.377274493689022
    dy_mm: -4.213628085405966
    yaw_deg: -1.6377194796388395
  swing_mm: 4.526359037299594
- kind: translation
  direction_deg: 130.091
  chromosome:
  - a29067d386330362b099fc5641d4a3
  dx_mm: -3.9751647714587017
  dy_mm: 4.72213153109983
  yaw_deg: 3.4445892273630725
  fitness: 9.40740583648282
  from_initial:
    dx_mm: -2.62456305529966
    dy_mm: 4.0658399428579495
    yaw_deg: 3.2299285659190353
  swing_mm: 8.67338336538217
- kind: translation
  direction_deg: 104.633
  chromosome:
  - a0aa736ab9beb4bae6fc89464aabde
  dx_mm: -2.8162413013091196
  dy_mm: 10.786540988121548
  yaw_deg: -2.029987291416977
  fitness: 9.123533375989453
  from_initial:
    dx_mm: -0.5818556583134169
    dy_mm: 11.050281074227033
    yaw_deg: -1.867551863122014
  swing_mm: 6.775001403320713
- kind: translation
  direction_deg: 103.238
  chromosome:
  - 487208d55d4a58fdf9f6e6b8e98e03
  dx_mm: -2.9720964765058553
  dy_mm: 12.633440234409573
  yaw_deg: -0.2664490349614857
  fitness: 63.39013345996251
  from_initial:
    dx_mm: 1.8796669116103208
    dy_mm: 3.6924204835346774
    yaw_deg: -1.186843458026754
  swing_mm: 58.027393956799216
- kind: translation
  direction_deg: 101.703
  chromosome:
  - 90a9736bb92eb4bee6fc89475aabce
  dx_mm: -3.2692437340756477
  dy_mm: 15.782916062962961
  yaw_deg: -2.2081178611659666
  fitness: 15.89418867684554
  from_initial:
    dx_mm: -1.2847085314121136
    dy_mm: 15.27149546325046
    yaw_deg: -2.1288338647669067
  swing_mm: 11.498989753477945
- kind: translation
  direction_deg: 98.091
  chromosome:
  - 39f263491a925424c00a7697ea8874
  dx_mm: -2.7557793356348306
  dy_mm: 19.384159495789504
  yaw_deg: -3.2174147405783824
  fitness: 35.9852831022307
  from_initial:
    dx_mm: 3.225245293571079
    dy_mm: 22.23807958588234
    yaw_deg: -2.5981108730438933
  swing_mm: 45.12207601086854
- kind: translation
  direction_deg: 269.462
  chromosome:
  - 2dfb395d6d87be2d4c880399feb537
  dx_mm: -0.2619654123996724
  dy_mm: -27.891570629372065
  yaw_deg: 0.527913944030639
  fitness: 13.299823061429656
  from_initial:
    dx_mm: 9.539358436126967
    dy_mm: -33.51498907549978
    yaw_deg: 0.40749423861111994
  swing_mm: 19.080363443721957
- kind: translation
  direction_deg: 268.785
  chromosome:
  - 7c31e382db8cf0aa9503f049de6e87
  dx_mm: -0.5453944755820229
  dy_mm: -25.72286266387398
  yaw_deg: 2.076214779101636
  fitness: 7.239167386932725
  from_initial:
    dx_mm: 4.103048757625418
    dy_mm: -22.840616883250867
    yaw_deg: 2.070127159723319
  swing_mm: 14.767719245697743
- kind: translation
  direction_deg: 267.825
  chromosome:
  - 8885b184db9cf0bb8111e11ad563f2
  dx_mm: -0.8650730911096566
  dy_mm: -22.775701867507316
  yaw_deg: 7.632857817168
  fitness: 7.432468963048963
  from_initial:
    dx_mm: 1.0572811802010922
    dy_mm: -22.970212249387668
    yaw_deg: 7.781093814337122
  swing_mm: 6.670686656400427
- kind: translation
  direction_deg: 264.086
  chromosome:
  - 0b3d40ec6b5dcb03946c1e1d22ffe2
  dx_mm: -1.8986350306206599
  dy_mm: -18.328666567609744
  yaw_deg: -2.857822743508679
  fitness: 39.56650569135487
  from_initial:
    dx_mm: 0.2665458513613339
    dy_mm: -16.363852193677243
    yaw_deg: -2.43007927688369
  swing_mm: 36.32390600822719
- kind: translation
  direction_deg: 269.526
  chromosome:
  - 85b1e383cb9df0aa8421e12af66f67
  dx_mm: -0.14422758665707758
  dy_mm: -17.421874425689644
  yaw_deg: 4.19195930047767
  fitness: 12.071160057711731
  from_initial:
    dx_mm: -1.6563097455717763
    dy_mm: -20.486206417096685
    yaw_deg: 3.593748826736865
  swing_mm: 13.186512174641942
- kind: translation
  direction_deg: 265.808
  chromosome:
  - 0f457e8c2563778a4c0a9c0eff1ef7
  dx_mm: -0.6210587298849645
  dy_mm: -8.473169216308646
  yaw_deg: -0.6313492059358401
  fitness: 13.940476015196012
  from_initial:
    dx_mm: 11.727535255313672
    dy_mm: -14.195304245626517
    yaw_deg: -0.5421673192447275
  swing_mm: 18.235891426250532
- kind: translation
  direction_deg: 259.36
  chromosome:
  - e94d76958d6d168a21d8425b5b587e
  dx_mm: -1.4273187351664247
  dy_mm: -7.597185111394985
  yaw_deg: 2.4676417463174953
  fitness: 7.9214401823348695
  from_initial:
    dx_mm: -2.7230449691207337
    dy_mm: -7.733687453936578
    yaw_deg: 2.259230283719166
  swing_mm: 6.681835512766298
- kind: translation
  direction_deg: 97.815
  chromosome:
  - fe1fe70f448d66849c7c3d97297aad
  dx_mm: -0.778377290170235
  dy_mm: 5.671106816455666
  yaw_deg: -0.01712869976321294
  fitness: 14.364400514320694
  from_initial:
    dx_mm: 1.5969119195491281
    dy_mm: 6.394704680729046
    yaw_deg: -0.2871399863918182
  swing_mm: 13.69297148290323
- kind: translation
  direction_deg: 101.871
  chromosome:
  - f370c6795854e24e04ef708d947062
  dx_mm: -1.4827037288895863
  dy_mm: 7.053535594823639
  yaw_deg: -4.877055496323527
  fitness: 6.88062550048101
  from_initial:
    dx_mm: -0.5067092721944082
    dy_mm: 6.547207244206844
    yaw_deg: -4.8767102426351645
  swing_mm: 11.594456983692153
- kind: translation
  direction_deg: 92.96
  chromosome:
  - 0476984b450a9644426f558e354421
  dx_mm: -0.7010808811501765
  dy_mm: 13.55811186369467
  yaw_deg: -0.9479720080195568
  fitness: 9.93364351198881
  from_initial:
    dx_mm: -3.882195825539527
    dy_mm: 11.441254568033735
    yaw_deg: -1.4078773144410548
  swing_mm: 9.407752065364011
- kind: translation
  direction_deg: 90.206
  chromosome:
  - 784e1d09907aec1ed60f545b7c2566
  dx_mm: -0.06289231090690262
  dy_mm: 17.48686436484184
  yaw_deg: -4.089729310657486
  fitness: 11.261106818423086
  from_initial:
    dx_mm: -0.34694925495477436
    dy_mm: 20.66830666916531
    yaw_deg: -3.9261157294273032
  swing_mm: 17.337951349778436
- kind: translation
  direction_deg: 274.461
  chromosome:
  - f0aa8403e229f46f978a394f09142a
  dx_mm: 1.0294027966882013
  dy_mm: -13.194613650585225
  yaw_deg: -5.343673725600793
  fitness: 24.63628396127646
  from_initial:
    dx_mm: 6.891977134043071
    dy_mm: -18.255717069842703
    yaw_deg: -5.417531036879064
  swing_mm: 62.28116873455083
- kind: translation
  direction_deg: 270.56
  chromosome:
  - 87b1e284cda9e0aa8603e121766f96
  dx_mm: 0.10497345032223736
  dy_mm: -10.742479397597204
  yaw_deg: 4.617553535232144
  fitness: 7.1221243300254775
  from_initial:
    dx_mm: -0.30704289985642086
    dy_mm: -10.612664341744829
    yaw_deg: 4.489307390454305
  swing_mm: 14.66858204322007
- kind: translation
  direction_deg: 281.322
  chromosome:
  - f0aa8403e229f46b9787b1e483db9c
  dx_mm: 1.650162564529426
  dy_mm: -8.242118236656573
  yaw_deg: -0.6136405728707603
  fitness: 5.525278425192589
  from_initial:
    dx_mm: 5.499686421688657
    dy_mm: -5.655043472533899
    yaw_deg: -0.30241290867860326
  swing_mm: 32.84836391275539
- kind: translation
  direction_deg: 280.69
  chromosome:
  - 5d6f96cc2d5b560398ecad3e2c780e
  dx_mm: 1.39311630900768
  dy_mm: -7.379811722825808
  yaw_deg: 0.27635568058348414
  fitness: 0.8961492095700023
  from_initial:
    dx_mm: 0.7261676183255209
    dy_mm: -6.80162503874433
    yaw_deg: -0.11364916824413376
  swing_mm: 0.8115456400434062
- kind: translation
  direction_deg: 277.656
  chromosome:
  - 5d6f96cc2d5b56029c7c3d97297aac
  dx_mm: 0.7028051946090481
  dy_mm: -5.228101160547233
  yaw_deg: -0.5173598368736549
  fitness: 7.845615664712772
  from_initial:
    dx_mm: -0.20039573967409058
    dy_mm: -3.292327551924049
    yaw_deg: -1.0072341784138557
  swing_mm: 8.163148724407588
- kind: translation
  direction_deg: 79.158
  chromosome:
  - 1dbaeb86acab9d8d5d6f9ebf149f4e
  dx_mm: 0.9708400106674082
  dy_mm: 5.069160311844084
  yaw_deg: 1.2323699714206438
  fitness: 13.72694585923601
  from_initial:
    dx_mm: -2.837910756043211
    dy_mm: 3.8596669012794314
    yaw_deg: -0.5214296331887497
  swing_mm: 17.04026124123079
- kind: translation
  direction_deg: 85.613
  chromosome:
  - ff1ef70f437e8c2562778a4c0a9c0e
  dx_mm: 0.6058360004682093
  dy_mm: 7.8969841586355045
  yaw_deg: 1.4161045350210464
  fitness: 6.849183275780383
  from_initial:
    dx_mm: 4.801920178020797
    dy_mm: 7.61461048363417
    yaw_deg: 1.6531821876079638
  swing_mm: 17.83741194830034
- kind: translation
  direction_deg: 85.993
  chromosome:
  - 0476984b450a9644426f158e364421
  dx_mm: 0.6118754773002061
  dy_mm: 8.734244701765988
  yaw_deg: -0.17111581478825133
  fitness: 7.319755567950439
  from_initial:
    dx_mm: 1.7220750284220403
    dy_mm: 10.279136216074678
    yaw_deg: 0.4211528708682903
  swing_mm: 6.625623067250972
- kind: translation
  direction_deg: 84.52
  chromosome:
  - 01ab4fc5784128a3d2b4d1a3b3c241
  - cceb4fc5784128a3d2b4d1a3b3c241
  - ccedbecc56bd77fd89afc79b8c9b7f
  dx_mm: 1.7314192612450956
  dy_mm: 18.046539828278604
  yaw_deg: -0.7506243592306436
  fitness: 21.367419076700667
  from_initial:
    dx_mm: 4.4319901438942235
    dy_mm: 18.989662861685446
    yaw_deg: -0.6387173023737013
  swing_mm: 14.65491054617207
- kind: translation
  direction_deg: 85.505
  chromosome:
  - d277360362b399fc6841d4a2929066
  dx_mm: 1.5724571161025214
  dy_mm: 20.00423056729074
  yaw_deg: -0.2595071811519064
  fitness: 11.913044409298086
  from_initial:
    dx_mm: 6.05408245263972
    dy_mm: 37.568778068366335
    yaw_deg: 2.1532481592282022
  swing_mm: 28.572570399223636
- kind: translation
  direction_deg: 87.397
  chromosome:
  - c1e2404bf98279253140ba59f99d47
  dx_mm: 1.1346010405712745
  dy_mm: 24.95249412548457
  yaw_deg: -1.467082665029385
  fitness: 16.749032550794897
  from_initial:
    dx_mm: 5.466714249425221
    dy_mm: 30.093746858310304
    yaw_deg: -1.033718029799999
  swing_mm: 44.71212534098398
- kind: translation
  direction_deg: 277.157
  chromosome:
  - d289d502d85e5fbca25249b851e0dd
  - 87bae283db8df0ab8513f129f56fa9
  dx_mm: 3.799866629250857
  dy_mm: -30.26245984114413
  yaw_deg: 3.9917518056887378
  fitness: 16.25969743319574
  from_initial:
    dx_mm: 7.644257302837519
    dy_mm: -27.20862415029185
    yaw_deg: 4.239764959016099
  swing_mm: 28.057343167106495
- kind: translation
  direction_deg: 275.786
  chromosome:
  - 2c89cb5d6fb8be2b7c8603a7fc9d3c
  dx_mm: 2.5118220848016923
  dy_mm: -24.790817680563606
  yaw_deg: 1.9440144708624203
  fitness: 14.942967302790596
  from_initial:
    dx_mm: 13.83106167256009
    dy_mm: -26.254160131054665
    yaw_deg: 1.5792501339802845
  swing_mm: 29.01406792320932
- kind: translation
  direction_deg: 278.662
  chromosome:
  - fe54b04c3dbe4b2e5cd75c2d3a87be
  - 3314b04c3dbe4b2e5cd75c2d3a87be
  - 33124173648050386488027633a942
  dx_mm: 2.8587065086872028
  dy_mm: -18.76470247576935
  yaw_deg: 0.7804894822237288
  fitness: 18.898364378280206
  from_initial:
    dx_mm: 4.431990122903766
    dy_mm: -18.989662898633856
    yaw_deg: 0.6387172942111449
  swing_mm: 13.523754069589033
- kind: translation
  direction_deg: 280.719
  chromosome:
  - 5b885467cd148bb362160796e5f9fc
  dx_mm: 2.6974565741402774
  dy_mm: -14.250566648418078
  yaw_deg: 2.538334836599035
  fitness: 19.702667892834544
  from_initial:
    dx_mm: 8.893166876393467
    dy_mm: -23.312059957165435
    yaw_deg: 2.3903198366283176
  swing_mm: 21.386792996683674
- kind: translation
  direction_deg: 285.666
  chromosome:
  - 2ce3fcd4b5e8444ff8aa916fc51efe
  - 3cc3fc6035c86447fc8e916ec55efe
  - 7d9aa0582eb2d06efcad816ec51c86
  dx_mm: 3.372381077000855
  dy_mm: -12.024674918626875
  yaw_deg: -11.188943539011126
  fitness: 39.71638473406092
  from_initial:
    dx_mm: 20.86699446121956
    dy_mm: -15.721038042073598
    yaw_deg: -11.904999368694059
  swing_mm: 42.21078093831884
- kind: translation
  direction_deg: 287.7
  chromosome:
  - 7931016a394f09150d7d24d3777a4c
  dx_mm: 3.6034993832467412
  dy_mm: -11.291339788570486
  yaw_deg: 0.17875397608444418
  fitness: 17.655289352898198
  from_initial:
    dx_mm: 3.7463296075221866
    dy_mm: -12.064975785774426
    yaw_deg: -0.03576155039248026
  swing_mm: 16.286647619731948
- kind: translation
  direction_deg: 286.99
  chromosome:
  - 7931016a394f09140d7d24d3777a4c
  dx_mm: 2.870108163673528
  dy_mm: -9.393584197148094
  yaw_deg: 0.4510544407664504
  fitness: 17.747533290445563
  from_initial:
    dx_mm: 2.58567970217902
    dy_mm: -9.825870456640537
    yaw_deg: 0.5042826988037358
  swing_mm: 16.71911171628408
- kind: translation
  direction_deg: 303.116
  chromosome:
  - 0361a18bfc5641e4a3a29167d38644
  dx_mm: 3.242519824342592
  dy_mm: -4.97107279293655
  yaw_deg: 1.5543997352181464
  fitness: 14.735731573044617
  from_initial:
    dx_mm: 4.006994951927452
    dy_mm: -5.440206523811737
    yaw_deg: 1.081340353772271
  swing_mm: 18.805352719038105
- kind: translation
  direction_deg: 64.372
  chromosome:
  - 7c2343767a3d2b9a4dfe0fd403e11a
  dx_mm: 2.645313961922895
  dy_mm: 5.514230074106814
  yaw_deg: -1.7161027909122502
  fitness: 7.2385299862975785
  from_initial:
    dx_mm: 5.156600346036441
    dy_mm: 7.193445039313553
    yaw_deg: 0.5142596527176336
  swing_mm: 6.510734317088121
- kind: translation
  direction_deg: 57.167
  chromosome:
  - 7c2343767a3d2b9a4dee0fd403e11a
  dx_mm: 3.981006743714605
  dy_mm: 6.1694333757964355
  yaw_deg: -0.6743066039940973
  fitness: 4.56032939287536
  from_initial:
    dx_mm: 4.116381116222785
    dy_mm: 6.93663845621085
    yaw_deg: 0.4378647048179064
  swing_mm: 4.2919335580539215
- kind: translation
  direction_deg: 70.692
  chromosome:
  - f0bad403e118f6ebf685c6b086cffc
  dx_mm: 3.4383997811098803
  dy_mm: 9.813944911397517
  yaw_deg: 2.5919338347088434
  fitness: 36.218229114173866
  from_initial:
    dx_mm: -11.612055506638114
    dy_mm: 0.5946167149214296
    yaw_deg: 1.1247574633994566
  swing_mm: 43.160525941945785
- kind: translation
  direction_deg: 75.145
  chromosome:
  - 149a25d341495b597ded5d27956d0f
  dx_mm: 3.340834562862548
  dy_mm: 12.595985429228467
  yaw_deg: -1.0059363925055136
  fitness: 13.318630037213216
  from_initial:
    dx_mm: 4.289264223538681
    dy_mm: 12.53597721849729
    yaw_deg: -1.2369543244656989
  swing_mm: 12.479997560099296
- kind: translation
  direction_deg: 75.329
  chromosome:
  - 231c70e0f3d4cff66258c56d9bd56e
  dx_mm: 3.8700585508443703
  dy_mm: 14.782253759654807
  yaw_deg: 0.040348226440773016
  fitness: 6.292157085756797
  from_initial:
    dx_mm: 7.8323500340812275
    dy_mm: 14.439721015016495
    yaw_deg: -0.19137141708419084
  swing_mm: 6.320249387834929
- kind: translation
  direction_deg: 82.037
  chromosome:
  - c376362362b289fc5741d4a3a29168
  dx_mm: 2.315937429966083
  dy_mm: 16.55649579502358
  yaw_deg: -2.307691907528522
  fitness: 13.27061921388098
  from_initial:
    dx_mm: 8.443608392440394
    dy_mm: 21.594362841290092
    yaw_deg: -1.5286115817613348
  swing_mm: 23.32950393436578
- kind: translation
  direction_deg: 82.865
  chromosome:
  - c1e2404bf98179253140ba59f99d47
  dx_mm: 3.483414343355757
  dy_mm: 27.828946342059275
  yaw_deg: -1.3263771289999287
  fitness: 19.04424992578446
  from_initial:
    dx_mm: 23.198268302479736
    dy_mm: 38.26906223958056
    yaw_deg: 1.591409005709062
  swing_mm: 46.65244632047937
- kind: translation
  direction_deg: 279.591
  chromosome:
  - 33db32bea7eee838e0c3965d5eab51
  - f26b3e97b0fd5f8027001080ce9fbd
  dx_mm: 5.259223729834235
  dy_mm: -31.124795298276307
  yaw_deg: 1.7051285772721543
  fitness: 32.87959429231584
  from_initial:
    dx_mm: 20.89415216438721
    dy_mm: -49.66875071900882
    yaw_deg: -2.0664498711130164
  swing_mm: 29.585972677845632
- kind: translation
  direction_deg: 287.199
  chromosome:
  - 467eeb2387d3e5f7566cdad082cd60
  dx_mm: 4.41369439873224
  dy_mm: -14.259656293284166
  yaw_deg: 4.663695440111642
  fitness: 14.464987874536892
  from_initial:
    dx_mm: 14.062447028432466
    dy_mm: -10.999547367744062
    yaw_deg: 5.463630464139672
  swing_mm: 54.52539870017993
- kind: translation
  direction_deg: 297.071
  chromosome:
  - f45f6e1a08a9dc780cbb81147d329f
  dx_mm: 5.143967764541702
  dy_mm: -10.06485629444909
  yaw_deg: 1.3857078089051253
  fitness: 10.359167958331692
  from_initial:
    dx_mm: 9.726179513854948
    dy_mm: -3.494078251652663
    yaw_deg: 2.1865679392788073
  swing_mm: 39.85373875316086
- kind: translation
  direction_deg: 300.953
  chromosome:
  - f0aa9503f149f65e8787b1e283db8c
  dx_mm: 5.402686665383717
  dy_mm: -9.008331456338109
  yaw_deg: -1.246732455773729
  fitness: 10.863859166743143
  from_initial:
    dx_mm: 9.359465241565017
    dy_mm: -9.01102731554915
    yaw_deg: -1.4769753667415118
  swing_mm: 32.94527849071758
- kind: translation
  direction_deg: 307.701
  chromosome:
  - 160792e5f9bb5b885667cd058bb762
  dx_mm: 4.802284040827185
  dy_mm: -6.213155521533537
  yaw_deg: -0.1789284506292994
  fitness: 14.571694509034948
  from_initial:
    dx_mm: 7.021209715383315
    dy_mm: -6.578879066717976
    yaw_deg: -0.6713808702991693
  swing_mm: 15.67469602988174
- kind: translation
  direction_deg: 315.633
  chromosome:
  - a4664c6f64d3b574311385c87c25b7
  dx_mm: 5.930107113508748
  dy_mm: -5.800408611988395
  yaw_deg: 0.5070512780458122
  fitness: 5.431062778610327
  from_initial:
    dx_mm: 4.387534066082852
    dy_mm: -4.920925305036501
    yaw_deg: 0.5545755408642863
  swing_mm: 4.879718466470932
- kind: translation
  direction_deg: 324.422
  chromosome:
  - 099068bc1ed60f55fc7b3453684e1c
  dx_mm: 4.980395743664118
  dy_mm: -3.562712189534398
  yaw_deg: -0.489335172476974
  fitness: 4.567963063750087
  from_initial:
    dx_mm: 4.837406604492826
    dy_mm: -4.521525398112863
    yaw_deg: -0.6612546163138682
  swing_mm: 6.922362350446047
- kind: translation
  direction_deg: 345.83
  chromosome:
  - fd5d27956d7d367a44dc61686b589d
  dx_mm: 5.20536729621441
  dy_mm: -1.3142396952268887
  yaw_deg: 0.6485481685005483
  fitness: 6.298303333574861
  from_initial:
    dx_mm: 4.485328838487369
    dy_mm: -1.4460024752014262
    yaw_deg: 0.43287385105756593
  swing_mm: 11.952876861030868
- kind: translation
  direction_deg: 16.678
  chromosome:
  - 003cd0b7509e4aa32896e9cabb6452
  dx_mm: 4.867943727674609
  dy_mm: 1.4584609195557927
  yaw_deg: 0.3884707289083481
  fitness: 6.3841068920755575
  from_initial:
    dx_mm: 1.3943329949262286
    dy_mm: 0.7970888409095616
    yaw_deg: 0.333099971304534
  swing_mm: 27.81386423326852
- kind: translation
  direction_deg: 42.34
  chromosome:
  - 7c2353777a3d2b9a4dfe0fd403e11a
  dx_mm: 5.954855617215385
  dy_mm: 5.42616706820149
  yaw_deg: -0.716213996790737
  fitness: 6.115246562993906
  from_initial:
    dx_mm: 5.743423424121171
    dy_mm: 6.41839595418451
    yaw_deg: 0.5357297909413263
  swing_mm: 4.741424756726065
- kind: translation
  direction_deg: 52.156
  chromosome:
  - 83db9df0ab7503f129f56e87879735
  - 108f721fb2ea86a7ab0c8f387b8f9f
  dx_mm: 4.69159303444134
  dy_mm: 6.0388724185631
  yaw_deg: 8.272393474234786
  fitness: 17.182344802438674
  from_initial:
    dx_mm: 5.055910888967555
    dy_mm: 6.611609228278436
    yaw_deg: 8.684315059541083
  swing_mm: 25.97690137099126
- kind: translation
  direction_deg: 65.18
  chromosome:
  - 6cdad082cd60467eeb2387d3e5e756
  dx_mm: 5.379937236205009
  dy_mm: 11.632386727003048
  yaw_deg: -0.007543192593453152
  fitness: 4.32498226014768
  from_initial:
    dx_mm: 8.363378819136564
    dy_mm: 8.236880157198605
    yaw_deg: -0.0795792072553306
  swing_mm: 36.027093316726294
- kind: translation
  direction_deg: 73.151
  chromosome:
  - b981147d329f93252f1a08a9dc782c
  dx_mm: 4.141997910689154
  dy_mm: 13.67634939350059
  yaw_deg: -4.5559166450416555
  fitness: 14.802770065319788
  from_initial:
    dx_mm: 14.062446998154316
    dy_mm: 10.999547257130756
    yaw_deg: -5.463630475724183
  swing_mm: 55.733068252753355
- kind: translation
  direction_deg: 74.575
  chromosome:
  - 230c70e0f3c4cff66258c56d9bd56c
  dx_mm: 4.207606545172521
  dy_mm: 15.25010187887483
  yaw_deg: -0.18101835571945768
  fitness: 6.067997055088625
  from_initial:
    dx_mm: 7.617798484520889
    dy_mm: 15.04658584097282
    yaw_deg: -0.4314531473281219
  swing_mm: 5.652204749019902
- kind: translation
  direction_deg: 76.833
  chromosome:
  - 231c70e0f3d4cff66258c76d9bd56e
  dx_mm: 4.184366762598421
  dy_mm: 17.886193414699108
  yaw_deg: -1.252483363581427
  fitness: 7.787441177212726
  from_initial:
    dx_mm: 8.761864392561796
    dy_mm: 16.777538231933995
    yaw_deg: -0.9047622317138558
  swing_mm: 6.4704726392344085
- kind: translation
  direction_deg: 77.392
  chromosome:
  - 4b45189536416f556db504130366d8
  dx_mm: 4.415868929176749
  dy_mm: 19.74304496927016
  yaw_deg: -3.5593977219645083
  fitness: 27.235073424929574
  from_initial:
    dx_mm: 3.984107358389298
    dy_mm: 20.971888455404606
    yaw_deg: -3.793439202173843
  swing_mm: 25.456558061801662
- kind: translation
  direction_deg: 80.161
  chromosome:
  - a477a91a0603e9f86d74489d9832fa
  dx_mm: 4.998758838067861
  dy_mm: 28.823364148449276
  yaw_deg: -4.460458304363591
  fitness: 13.25204258213644
  from_initial:
    dx_mm: 12.903973740943517
    dy_mm: 29.64411233393321
    yaw_deg: -5.024960213026625
  swing_mm: 14.46504115168187
- kind: translation
  direction_deg: 284.697
  chromosome:
  - 3a7f3f453f9e8aa31f3a1bd6c34e89
  - 3a5f3b051f9e8aa33f97d6b6c34e82
  - 3a3559061b8f8ae237a7d2f7c30ddc
  dx_mm: 7.28523769748938
  dy_mm: -27.77622906412588
  yaw_deg: 6.201760685970586
  fitness: 16.00761137122211
  from_initial:
    dx_mm: 11.885834218003081
    dy_mm: -22.437450803545918
    yaw_deg: 7.68418045785024
  swing_mm: 13.574217332997838
- kind: translation
  direction_deg: 288.209
  chromosome:
  - 3a7e3f453f9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a833f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 7.655570282378828
  dy_mm: -23.271645353715748
  yaw_deg: 5.2442896763921905
  fitness: 18.17436854439243
  from_initial:
    dx_mm: 14.608432563785398
    dy_mm: -29.761387167903194
    yaw_deg: 4.118056112876119
  swing_mm: 18.062287523885228
- kind: translation
  direction_deg: 305.209
  chromosome:
  - 080199fcad3f2c3bd07d6da7be2b8d
  dx_mm: 7.054394791215884
  dy_mm: -9.996815491869175
  yaw_deg: 1.4582881935304637
  fitness: 19.330801249949534
  from_initial:
    dx_mm: 10.565397934063249
    dy_mm: -12.217294118689368
    yaw_deg: 0.7385973485989715
  swing_mm: 16.194094695978436
- kind: translation
  direction_deg: 316.769
  chromosome:
  - 170712e5f9fb5b877677cd058bb762
  dx_mm: 7.2922593039240065
  dy_mm: -6.855264525848379
  yaw_deg: -2.3607202425060985
  fitness: 14.73754823326992
  from_initial:
    dx_mm: 15.372005993467852
    dy_mm: -12.794825686503572
    yaw_deg: -5.00916615295751
  swing_mm: 14.055907644039229
- kind: translation
  direction_deg: 326.126
  chromosome:
  - a3664c6d64d3b574311385c87c25b7
  dx_mm: 6.588639791183528
  dy_mm: -4.422994793385105
  yaw_deg: 0.849851529807044
  fitness: 5.227671190209939
  from_initial:
    dx_mm: 5.809795876613426
    dy_mm: -4.340684247950109
    yaw_deg: 0.8934027980607022
  swing_mm: 5.447529954459526
- kind: translation
  direction_deg: 332.948
  chromosome:
  - 099068bc1ede0f14fc7b3453684e1c
  dx_mm: 6.9049853309464595
  dy_mm: -3.526217063748202
  yaw_deg: -0.9134601062775909
  fitness: 4.917092282844734
  from_initial:
    dx_mm: 6.293479958290205
    dy_mm: -3.631635501780304
    yaw_deg: -1.069299992209176
  swing_mm: 7.234668088173807
- kind: translation
  direction_deg: 9.17
  chromosome:
  - 1dcaef86ac2a1c9d1d6b9e9f109f32
  dx_mm: 7.4667757644075134
  dy_mm: 1.2053756609012445
  yaw_deg: 4.92380100028776
  fitness: 7.003560407108219
  from_initial:
    dx_mm: 4.439638212133812
    dy_mm: 0.14824227341909219
    yaw_deg: 4.42379089848185
  swing_mm: 16.621169787481787
- kind: translation
  direction_deg: 23.212
  chromosome:
  - 1dbaeb86ac2b1d8d5d6b9ebf149f4e
  dx_mm: 7.139995790454744
  dy_mm: 3.0619082377438156
  yaw_deg: 2.645816234866693
  fitness: 4.553629035093443
  from_initial:
    dx_mm: 6.101178910911874
    dy_mm: 2.0133341980896544
    yaw_deg: 2.257398365566488
  swing_mm: 7.598310085772207
- kind: translation
  direction_deg: 37.062
  chromosome:
  - 7953d0e25511ef608d946160e362a2
  dx_mm: 7.1207333262018055
  dy_mm: 5.378019339938454
  yaw_deg: -4.195093224605284
  fitness: 3.988487171804161
  from_initial:
    dx_mm: 6.713343317298088
    dy_mm: 5.738293738495056
    yaw_deg: -4.222965658233147
  swing_mm: 4.681504265608683
- kind: translation
  direction_deg: 43.713
  chromosome:
  - d8425b5b587ee94d76957d6d168a02
  dx_mm: 6.737027762232483
  dy_mm: 6.441068739810818
  yaw_deg: -1.004237967139279
  fitness: 8.77189048327355
  from_initial:
    dx_mm: 5.281822222825864
    dy_mm: 7.246656159930336
    yaw_deg: -0.9278370887137661
  swing_mm: 8.20864963516958
- kind: translation
  direction_deg: 64.877
  chromosome:
  - a0aa736ab35afe1fe71e9a21c9625b
  dx_mm: 7.706405863670306
  dy_mm: 16.433924603897314
  yaw_deg: -3.986857239840657
  fitness: 10.150651861817023
  from_initial:
    dx_mm: 8.849057488536301
    dy_mm: 16.38719328872393
    yaw_deg: -4.400751742176402
  swing_mm: 12.5080050955782
- kind: translation
  direction_deg: 72.234
  chromosome:
  - 2345189536416f556db504134366d8
  dx_mm: 6.188645311962301
  dy_mm: 19.314691469785423
  yaw_deg: -4.358652037456942
  fitness: 18.926397129103567
  from_initial:
    dx_mm: 5.739091431614327
    dy_mm: 19.74239057452832
    yaw_deg: -4.266114398607943
  swing_mm: 20.065161838774902
- kind: translation
  direction_deg: 69.312
  chromosome:
  - 41d4a3a29059c386390352c089f836
  - 879f30c9eb866baa262ac8920c338a
  dx_mm: 7.640530521088998
  dy_mm: 20.23258561318236
  yaw_deg: -2.5181421478584913
  fitness: 41.89187580326288
  from_initial:
    dx_mm: 14.580637244833058
    dy_mm: 25.0384005745747
    yaw_deg: -2.6463301417344383
  swing_mm: 41.47745436009694
- kind: translation
  direction_deg: 301.622
  chromosome:
  - 0f456f4d2107794f520ab27dfe1ee2
  dx_mm: 9.639449713118674
  dy_mm: -15.655432314271494
  yaw_deg: 1.0622395064770889
  fitness: 36.44700113959585
  from_initial:
    dx_mm: 15.190717543989699
    dy_mm: -32.923804812133525
    yaw_deg: -2.5243958375140187
  swing_mm: 40.75704169521599
- kind: translation
  direction_deg: 308.508
  chromosome:
  - 3af63f5a1d4ca8a7952a19d6c35e82
  - 72efbf5b1d578aa715a75fadc14ec4
  dx_mm: 9.323146133696273
  dy_mm: -11.71734320679069
  yaw_deg: 8.58616010937293
  fitness: 6.631127326834408
  from_initial:
    dx_mm: 7.296399838112347
    dy_mm: -13.298843983068858
    yaw_deg: 8.626658447525948
  swing_mm: 4.876497388282645
- kind: translation
  direction_deg: 312.406
  chromosome:
  - dccccd5b9ca2b7fb16931c51ae07f9
  dx_mm: 8.927714974798292
  dy_mm: -9.774925295765142
  yaw_deg: 1.4704472709391039
  fitness: 10.391232867811453
  from_initial:
    dx_mm: 11.592565786529619
    dy_mm: -10.890426037423502
    yaw_deg: 1.282518385919785
  swing_mm: 8.668197001595226
- kind: translation
  direction_deg: 327.447
  chromosome:
  - 3af63f5a5d4caae7a52a19d6c35e82
  - 32efbf5a1c578aa715a75fa9c14ec4
  dx_mm: 8.107338592776589
  dy_mm: -5.175569113284157
  yaw_deg: 8.50644836752782
  fitness: 10.762830329700687
  from_initial:
    dx_mm: 9.126033729708698
    dy_mm: -8.023874626477186
    yaw_deg: 10.221546185853432
  swing_mm: 7.151831898970317
- kind: translation
  direction_deg: 342.986
  chromosome:
  - 3af63f5a1d4caca7952a1d56c35e82
  - 72efbb5b1d578a2715a65fadc14ec4
  dx_mm: 9.222633094896615
  dy_mm: -2.8220841396460044
  yaw_deg: 2.148018618511342
  fitness: 6.0078005888782515
  from_initial:
    dx_mm: 8.63501157347745
    dy_mm: -3.864548036439373
    yaw_deg: 2.308017625041479
  swing_mm: 4.637634880863757
- kind: translation
  direction_deg: 351.177
  chromosome:
  - 0b9168fc16d60f557b7c2463784e1e
  dx_mm: 9.539953276930017
  dy_mm: -1.4807582920315272
  yaw_deg: -2.1231957688929204
  fitness: 5.573576981836027
  from_initial:
    dx_mm: 9.581524086575168
    dy_mm: -1.4284138394673964
    yaw_deg: -2.5131238045047737
  swing_mm: 5.9025902403262664
- kind: translation
  direction_deg: 23.044
  chromosome:
  - 09906888b9e281cb8df09a8303e149
  dx_mm: 9.112236032436591
  dy_mm: 3.87611142076869
  yaw_deg: 3.772939625555315
  fitness: 10.492273541021754
  from_initial:
    dx_mm: 9.217587245649424
    dy_mm: 2.7964249836041906
    yaw_deg: 3.3430223132273906
  swing_mm: 11.703924747465738
- kind: translation
  direction_deg: 26.959
  chromosome:
  - 7953d4e24511ef608d946160e362a2
  dx_mm: 9.890860402309606
  dy_mm: 5.030786200192901
  yaw_deg: -5.891838468391707
  fitness: 4.265856867853335
  from_initial:
    dx_mm: 8.485975949045558
    dy_mm: 5.162023539781046
    yaw_deg: -5.9973742623498145
  swing_mm: 4.413594079047268
- kind: translation
  direction_deg: 43.43
  chromosome:
  - 77fc6641d2b3a29278d204c6014ac8
  dx_mm: 9.208181441969623
  dy_mm: 8.717004308377222
  yaw_deg: 3.549683163112121
  fitness: 19.90342861073321
  from_initial:
    dx_mm: 13.049281962102594
    dy_mm: 8.86222621733364
    yaw_deg: 3.963713128617909
  swing_mm: 18.044630030828475
- kind: translation
  direction_deg: 52.02
  chromosome:
  - 161a25d751595b587ded5d27956c0f
  dx_mm: 8.522399824645944
  dy_mm: 10.916153530128643
  yaw_deg: 3.4983194025027275
  fitness: 4.059838396950702
  from_initial:
    dx_mm: 5.074305546010247
    dy_mm: 9.67039831049997
    yaw_deg: 2.933904895698141
  swing_mm: 4.185555149803997
- kind: translation
  direction_deg: 56.104
  chromosome:
  - 149a25d741595b587ded5d27956d0f
  dx_mm: 9.098130018469881
  dy_mm: 13.541548181227562
  yaw_deg: 2.69101035874285
  fitness: 4.036995495816101
  from_initial:
    dx_mm: 5.617021276730465
    dy_mm: 11.946402353962434
    yaw_deg: 2.6283335878045846
  swing_mm: 3.7530879381425746
- kind: translation
  direction_deg: 69.997
  chromosome:
  - c34e823b4f3b460f968aa7152a1bd6
  - c34e801a6f3a421f8f8ab25db75ff9
  - c3abcb3a6c2f461e9f109f721dbaef
  dx_mm: 8.236453839197766
  dy_mm: 22.626226410216532
  yaw_deg: 10.615290165246865
  fitness: 49.34278534224326
  from_initial:
    dx_mm: 17.27994937649712
    dy_mm: 23.965255994132605
    yaw_deg: 11.82897181431699
  swing_mm: 47.961746545771156
- kind: translation
  direction_deg: 321.115
  chromosome:
  - 3af63f5a1d4caaa7952a19d6c35e82
  - 32efbf5a1d578aa715a75fadc14ec4
  dx_mm: 11.89186930621033
  dy_mm: -9.59025010241228
  yaw_deg: 8.675789231713633
  fitness: 7.197135786179528
  from_initial:
    dx_mm: 9.759216394063682
    dy_mm: -11.44205931274789
    yaw_deg: 9.028069611773754
  swing_mm: 7.330586529254341
- kind: translation
  direction_deg: 324.861
  chromosome:
  - 080199fcad3f2c3bd07d6da77e2b8d
  dx_mm: 10.620557069817849
  dy_mm: -7.4751886730037675
  yaw_deg: -0.19388599752012042
  fitness: 4.215072786103819
  from_initial:
    dx_mm: 11.938633545882755
    dy_mm: -8.826801380820473
    yaw_deg: -0.3333576751127332
  swing_mm: 5.924823388142408
- kind: translation
  direction_deg: 340.478
  chromosome:
  - 099068fc1ed60f55fc7b3453684e1c
  dx_mm: 11.972176013097807
  dy_mm: -4.244809105830798
  yaw_deg: -2.883235411666612
  fitness: 5.415612710761122
  from_initial:
    dx_mm: 9.96905708509628
    dy_mm: -4.192290176548496
    yaw_deg: -2.92088369712043
  swing_mm: 5.617337144360055
- kind: translation
  direction_deg: 351.045
  chromosome:
  - 3af63f5a1d4caca7952a1dd6c35e82
  - 72efbf5b1d578a2715a65fadc14ec4
  dx_mm: 10.302976077725539
  dy_mm: -1.623450242941967
  yaw_deg: -0.5676089091593635
  fitness: 4.96409899871707
  from_initial:
    dx_mm: 9.592032301598007
    dy_mm: -1.176267340269153
    yaw_deg: -0.643968386232995
  swing_mm: 4.820582795677772
- kind: translation
  direction_deg: 10.531
  chromosome:
  - b46f7788b1e293cb8df09a8303e141
  dx_mm: 10.395480633486317
  dy_mm: 1.9324341213739635
  yaw_deg: 1.96040712365187
  fitness: 4.905035759386306
  from_initial:
    dx_mm: 10.454074533610456
    dy_mm: 1.6322558314516524
    yaw_deg: 2.2460070323899983
  swing_mm: 5.891590146688965
- kind: translation
  direction_deg: 17.759
  chromosome:
  - b66f7788b5e283cb8df09a8303e149
  dx_mm: 11.59242295705964
  dy_mm: 3.712675692306515
  yaw_deg: 2.7303348412709365
  fitness: 3.8437689934928763
  from_initial:
    dx_mm: 10.114673976191314
    dy_mm: 2.735268253481766
    yaw_deg: 2.297122206750403
  swing_mm: 3.704668867958059
- kind: translation
  direction_deg: 26.422
  chromosome:
  - 99c3bffa709b2ea16464f4a2f068f4
  - cf5f239049d72d57aca6ecbf378821
  dx_mm: 11.990854473426138
  dy_mm: 5.958071485660935
  yaw_deg: 0.7594274923771582
  fitness: 25.87490821104604
  from_initial:
    dx_mm: 16.71046282023454
    dy_mm: 7.2243346049721895
    yaw_deg: -0.31692520796950135
  swing_mm: 27.00872739711781
- kind: translation
  direction_deg: 39.617
  chromosome:
  - d841675b588fed5c45957d7e157a23
  dx_mm: 10.130666876873095
  dy_mm: 8.385903524563382
  yaw_deg: -0.6965489465685455
  fitness: 10.86574019740539
  from_initial:
    dx_mm: 11.393900558500887
    dy_mm: 5.895212257820087
    yaw_deg: 0.9768610595634877
  swing_mm: 10.393095217171318
- kind: translation
  direction_deg: 50.105
  chromosome:
  - f0aa9001e13df54d828690adb2def8
  dx_mm: 10.27991433006909
  dy_mm: 12.297028681486289
  yaw_deg: 0.023592529620178104
  fitness: 39.84318082523528
  from_initial:
    dx_mm: 23.684921919015025
    dy_mm: 28.314906109439228
    yaw_deg: 3.561463684676056
  swing_mm: 42.01650669244815
- kind: translation
  direction_deg: 62.313
  chromosome:
  - 4b45189536416f556db54413036698
  dx_mm: 11.087912677299823
  dy_mm: 21.130730102224312
  yaw_deg: -0.9281408389781931
  fitness: 5.31144004428332
  from_initial:
    dx_mm: 13.156181626620656
    dy_mm: 22.408677346928595
    yaw_deg: -0.5673616564089923
  swing_mm: 4.865379938794659
- kind: translation
  direction_deg: 306.293
  chromosome:
  - 5b588efe3d17956d7d086b26d84159
  dx_mm: 13.552370311381813
  dy_mm: -18.454183750045566
  yaw_deg: 0.28892909336229583
  fitness: 14.135307090222648
  from_initial:
    dx_mm: 10.863581700107849
    dy_mm: -18.286593211980858
    yaw_deg: 0.24495649699141936
  swing_mm: 11.778177143433672
- kind: translation
  direction_deg: 332.782
  chromosome:
  - 19906cfc1ed60f55ec7334524c4e1c
  dx_mm: 13.654330820086862
  dy_mm: -7.022744547509808
  yaw_deg: -3.718586633420643
  fitness: 19.987355615729754
  from_initial:
    dx_mm: 10.129543112014863
    dy_mm: -5.602012645033774
    yaw_deg: -4.160865357702173
  swing_mm: 18.681632209814293
- kind: translation
  direction_deg: 346.465
  chromosome:
  - 099068fc1ed60f14fc7b3453684e1c
  dx_mm: 13.321478504438016
  dy_mm: -3.206924707366572
  yaw_deg: -3.6178419200115877
  fitness: 3.5875536311441425
  from_initial:
    dx_mm: 12.967407741240585
    dy_mm: -3.9411095037709476
    yaw_deg: -4.161706139836086
  swing_mm: 9.275400512399727
- kind: translation
  direction_deg: 359.163
  chromosome:
  - f54f8787b1e283c99df0aa8402e329
  dx_mm: 12.552392952401796
  dy_mm: -0.18328466349348077
  yaw_deg: 3.540994877687753
  fitness: 3.8280593206364184
  from_initial:
    dx_mm: 13.402865696155105
    dy_mm: -1.082070341612935
    yaw_deg: 4.045032573114062
  swing_mm: 12.373068864951954
- kind: translation
  direction_deg: 3.881
  chromosome:
  - 0b916afc1ed60d557b7c1463784e1e
  dx_mm: 12.523513678354114
  dy_mm: 0.8495310966403387
  yaw_deg: -3.4964547162166664
  fitness: 8.648442812572851
  from_initial:
    dx_mm: 11.433319156603352
    dy_mm: 0.8813124022230476
    yaw_deg: -3.8608354894772594
  swing_mm: 10.042319171028876
- kind: translation
  direction_deg: 13.767
  chromosome:
  - b66f7788b1e283cb8df09a8303e149
  dx_mm: 12.125936410355202
  dy_mm: 2.9711170825219764
  yaw_deg: 2.7010298737729386
  fitness: 6.033536090470081
  from_initial:
    dx_mm: 10.686197143383522
    dy_mm: 3.0926687917347544
    yaw_deg: 2.798478760293826
  swing_mm: 8.974312082334567
- kind: translation
  direction_deg: 29.443
  chromosome:
  - 742444876a3f0da44bfe1f14032698
  dx_mm: 12.419720004066761
  dy_mm: 7.010555736454562
  yaw_deg: -3.7735219122832118
  fitness: 12.398211338797022
  from_initial:
    dx_mm: 8.479920178482441
    dy_mm: 6.473091082149567
    yaw_deg: -3.9923902456030165
  swing_mm: 8.671454870375435
- kind: translation
  direction_deg: 33.535
  chromosome:
  - 8b71519e1bea5ecc826b9e93762444
  - 2dad73981dfaceeccc798e9731f344
  dx_mm: 13.140190425181732
  dy_mm: 8.708911598229145
  yaw_deg: -4.164517309122045
  fitness: 14.07652360585906
  from_initial:
    dx_mm: 11.668933856958617
    dy_mm: 9.359707832363746
    yaw_deg: -4.437412134307922
  swing_mm: 16.132219678786708
- kind: translation
  direction_deg: 56.011
  chromosome:
  - 4b4d179536406f557eb54414036498
  dx_mm: 13.280251036471626
  dy_mm: 19.697213563460387
  yaw_deg: -0.976340454365614
  fitness: 6.870858691533943
  from_initial:
    dx_mm: 18.1059584679188
    dy_mm: 21.625518528309648
    yaw_deg: -0.6941070274268237
  swing_mm: 6.556069657700571
- kind: translation
  direction_deg: 58.436
  chromosome:
  - 4b45189536406f557eb54414036698
  dx_mm: 12.75121239695785
  dy_mm: 20.75623741844944
  yaw_deg: -0.9732248705231281
  fitness: 5.927944816493291
  from_initial:
    dx_mm: 14.73387755293397
    dy_mm: 22.61925399359237
    yaw_deg: -0.619812879646568
  swing_mm: 4.875976021126286
- kind: translation
  direction_deg: 352.359
  chromosome:
  - 0f9168fc1cd60f557b7d256378461e
  dx_mm: 15.798088697884303
  dy_mm: -2.119292218545707
  yaw_deg: -5.153815105281529
  fitness: 4.85672328192249
  from_initial:
    dx_mm: 13.505519276008584
    dy_mm: -0.9041937148256125
    yaw_deg: -4.922304506314737
  swing_mm: 8.128706783444953
- kind: translation
  direction_deg: 353.032
  chromosome:
  - d4ea0a9d47e610f1dfd57926919072
  - cbe0c4fcd2a600fac1d579240fb072
  - 3087bdbbbf650a4f518820ae449ca3
  dx_mm: 14.982164295414062
  dy_mm: -1.8311973951494918
  yaw_deg: -7.1146490264043205
  fitness: 10.462506024111228
  from_initial:
    dx_mm: 11.137725349682745
    dy_mm: -0.5668148660984714
    yaw_deg: -6.554829899992232
  swing_mm: 23.516803614919763
- kind: translation
  direction_deg: 3.51
  chromosome:
  - f6ef8288b1e283cd84f0aa9103e14a
  dx_mm: 14.101569756379702
  dy_mm: 0.8649217353375096
  yaw_deg: 4.087193521335365
  fitness: 8.655675133569282
  from_initial:
    dx_mm: 16.09606577119761
    dy_mm: -0.47983607406760576
    yaw_deg: 5.305995756831505
  swing_mm: 10.1479746028263
- kind: translation
  direction_deg: 9.007
  chromosome:
  - 1dbaeb86ac2b1d8d5d6b9e9f109f72
  dx_mm: 14.870628529673471
  dy_mm: 2.3571925199586934
  yaw_deg: 6.565711301503028
  fitness: 4.3000441946857
  from_initial:
    dx_mm: 12.486250019364945
    dy_mm: 2.697684642549309
    yaw_deg: 6.643078685815473
  swing_mm: 14.201373004875645
- kind: translation
  direction_deg: 15.166
  chromosome:
  - 2b15f56e6f8d2a86d9ef0e2062b819
  - 341f3bf04f8d2a86dbff053e032d59
  - cf7842bb635c77df51f5b0ae44409a
  dx_mm: 15.659338096778118
  dy_mm: 4.244561402126922
  yaw_deg: 7.617948485027524
  fitness: 9.987203347857614
  from_initial:
    dx_mm: 11.506799381511684
    dy_mm: 0.8899818138062087
    yaw_deg: 6.74009959710724
  swing_mm: 24.60246953330457
- kind: translation
  direction_deg: 25.248
  chromosome:
  - f65e878731e17ccb9cf0ab8503f21a
  dx_mm: 15.230456415199702
  dy_mm: 7.182420839986399
  yaw_deg: 6.578706356689405
  fitness: 31.34076474168045
  from_initial:
    dx_mm: 15.91139632715127
    dy_mm: 12.08970242326644
    yaw_deg: 7.589727693900642
  swing_mm: 27.75421955651568
- kind: translation
  direction_deg: 34.978
  chromosome:
  - fc1fd30d55536a20c17b2e320082ff
  dx_mm: 15.015915067177431
  dy_mm: 10.505573472510523
  yaw_deg: 4.083436526939314
  fitness: 19.66024083682564
  from_initial:
    dx_mm: 20.47533259359097
    dy_mm: 11.01038813285459
    yaw_deg: 4.180764119796397
  swing_mm: 17.861701279095783
- kind: translation
  direction_deg: 52.501
  chromosome:
  - 94a77027bea6e985db6a928202a3d8
  dx_mm: 14.14364058241004
  dy_mm: 18.43288030609334
  yaw_deg: -1.291226070850879
  fitness: 12.068877144175245
  from_initial:
    dx_mm: 10.763825499115132
    dy_mm: 18.599106691494438
    yaw_deg: -1.2724235906248584
  swing_mm: 11.726215553250926
- kind: translation
  direction_deg: 331.761
  chromosome:
  - 0dfa9d2aa701b33d822596a771280c
  - 297aade0a601b13da226949c7c3d9f
  dx_mm: 16.748871750141475
  dy_mm: -8.995175600338856
  yaw_deg: 8.959759632015498
  fitness: 34.45012478553945
  from_initial:
    dx_mm: 17.52643291316959
    dy_mm: -2.0111713331195586
    yaw_deg: 10.001570905147299
  swing_mm: 34.884497466990695
- kind: translation
  direction_deg: 359.859
  chromosome:
  - 712a0cadd3ad2ea266633d82259610
  - 7c3d97297aade0a601b13da226949c
  dx_mm: 16.197498972027773
  dy_mm: -0.039977279978596125
  yaw_deg: -3.58923759530391
  fitness: 30.12437747674251
  from_initial:
    dx_mm: 17.239284470413953
    dy_mm: -2.8682159863437695
    yaw_deg: -4.634833371126634
  swing_mm: 25.886698270798103
- kind: translation
  direction_deg: 2.22
  chromosome:
  - f65e8787b1e184cb9cf0ab8503f21a
  dx_mm: 16.92870663797948
  dy_mm: 0.6562638416218498
  yaw_deg: 4.577423000237461
  fitness: 8.321236607777331
  from_initial:
    dx_mm: 16.137710279639652
    dy_mm: -0.14473748412270926
    yaw_deg: 4.669792531132166
  swing_mm: 9.820758909139913
- kind: translation
  direction_deg: 10.693
  chromosome:
  - f56f8787b1e283c89df0aa8402e129
  dx_mm: 16.85980566925838
  dy_mm: 3.1837076135788904
  yaw_deg: 5.118800305495357
  fitness: 2.587235887858462
  from_initial:
    dx_mm: 16.733848081150423
    dy_mm: 1.5998679563576395
    yaw_deg: 5.475865548078114
  swing_mm: 8.22849147985512
- kind: translation
  direction_deg: 18.346
  chromosome:
  - ed1ec60f45797c1258c3842f035340
  dx_mm: 17.48812192142563
  dy_mm: 5.799207681860347
  yaw_deg: 3.4468093514612406
  fitness: 20.74638652142662
  from_initial:
    dx_mm: 24.228694784821652
    dy_mm: 8.113784031115008
    yaw_deg: 4.434373722877096
  swing_mm: 20.596352304206256
- kind: translation
  direction_deg: 321.089
  chromosome:
  - 5dc10d76920764096f107d7f480b48
  - 5dd90d54969568096dc617ff480b6a
  dx_mm: 18.950268021035
  dy_mm: -15.297146075998695
  yaw_deg: 10.164027119694245
  fitness: 24.283663931684444
  from_initial:
    dx_mm: 24.847119786796792
    dy_mm: -11.97165993353191
    yaw_deg: 9.895244310598855
  swing_mm: 21.22314618737039
- kind: translation
  direction_deg: 331.657
  chromosome:
  - 080119fcad3fac3bd07d6da7be2b8d
  dx_mm: 19.358827124650325
  dy_mm: -10.442401817721734
  yaw_deg: -1.1944678009128302
  fitness: 13.861128431778123
  from_initial:
    dx_mm: 20.471994964689184
    dy_mm: -14.303496406841827
    yaw_deg: -2.2912313708921697
  swing_mm: 14.010903297022528
- kind: translation
  direction_deg: 338.834
  chromosome:
  - 19170bf9f86d744aac981fb8a67fa9
  dx_mm: 18.367578414393822
  dy_mm: -7.111610754521854
  yaw_deg: -6.379813215736938
  fitness: 11.833766528062085
  from_initial:
    dx_mm: 18.486369986164743
    dy_mm: -9.347183957951172
    yaw_deg: -6.865206468376831
  swing_mm: 10.969237424693583
- kind: translation
  direction_deg: 346.578
  chromosome:
  - 19906cfc1ed60f55fc7b34524c4e1c
  dx_mm: 19.21584616360453
  dy_mm: -4.585797198856034
  yaw_deg: -4.372684750756203
  fitness: 6.978395698153643
  from_initial:
    dx_mm: 12.514649920901984
    dy_mm: -3.772863864408094
    yaw_deg: -3.817747435909191
  swing_mm: 6.681348399124342
- kind: translation
  direction_deg: 348.662
  chromosome:
  - 8bdcf34c87cba3fad43b0060c08e21
  - 16eadc63dc44837ad489bc71d60792
  - 16e8ce63dc44655662899ce9d60792
  dx_mm: 19.8077290366233
  dy_mm: -3.9717321048646363
  yaw_deg: -6.063141212154063
  fitness: 25.270646531590486
  from_initial:
    dx_mm: 22.76825487737414
    dy_mm: -5.725333214354111
    yaw_deg: -5.988172638583782
  swing_mm: 22.421467161075654
- kind: translation
  direction_deg: 359.308
  chromosome:
  - 0b9168fc1ed60f557b7c2463784e1e
  dx_mm: 19.714236747662234
  dy_mm: -0.23796771834909078
  yaw_deg: -5.10096761588053
  fitness: 5.377543231943714
  from_initial:
    dx_mm: 18.494757131230294
    dy_mm: 0.5005267734043131
    yaw_deg: -5.416282596154853
  swing_mm: 4.505233711852212
- kind: translation
  direction_deg: 6.353
  chromosome:
  - f56f8787b1e283c99df0aa8402e129
  dx_mm: 18.61794073427482
  dy_mm: 2.0729291072165927
  yaw_deg: 5.012811459918554
  fitness: 4.039645865468188
  from_initial:
    dx_mm: 15.977293751056491
    dy_mm: 0.3232040988409475
    yaw_deg: 4.757708980468469
  swing_mm: 8.946248497391148
- kind: translation
  direction_deg: 44.287
  chromosome:
  - e32278e11bc4db7e0a38c76511c18e
  dx_mm: 19.64521799652556
  dy_mm: 19.16224727686027
  yaw_deg: 1.1089902486479226
  fitness: 18.372777553987767
  from_initial:
    dx_mm: 13.117255775093748
    dy_mm: 16.454412955056185
    yaw_deg: 0.9187695638919711
  swing_mm: 13.53481870940905
- kind: translation
  direction_deg: 340.653
  chromosome:
  - 0352c0d9fc5641d4a2a29058d38634
  dx_mm: 21.970392022950087
  dy_mm: -7.714375391625769
  yaw_deg: -7.103432204789009
  fitness: 28.751051800165165
  from_initial:
    dx_mm: 8.423579405022299
    dy_mm: -7.6091713641898195
    yaw_deg: -1.191390099996184
  swing_mm: 19.39955916763412
- kind: translation
  direction_deg: 5.358
  chromosome:
  - f66f8288b1e283cd8cf0aa9303e11a
  dx_mm: 21.27947951812473
  dy_mm: 1.9959303716709467
  yaw_deg: 6.749365509011916
  fitness: 4.138528412423948
  from_initial:
    dx_mm: 20.026069523241492
    dy_mm: 0.8054070427385966
    yaw_deg: 6.5523790563916116
  swing_mm: 6.508537262515651
- kind: translation
  direction_deg: 332.736
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86770c31333367e205
  dx_mm: 22.203081540129716
  dy_mm: -11.442288341493526
  yaw_deg: 0.6783377906103305
  fitness: 13.131797403502162
  from_initial:
    dx_mm: 13.749514266987102
    dy_mm: -6.714446671794493
    yaw_deg: 1.4543778103342249
  swing_mm: 10.440186496515755
- kind: translation
  direction_deg: 7.058
  chromosome:
  - f66f8288b1e283cd8cf0ab9303e11a
  dx_mm: 22.29830676404461
  dy_mm: 2.7608504273173082
  yaw_deg: 7.058410682333241
  fitness: 5.896021285297499
  from_initial:
    dx_mm: 19.987246627610364
    dy_mm: 0.7306286432992792
    yaw_deg: 6.653663055500703
  swing_mm: 8.084154677902841
- kind: translation
  direction_deg: 11.054
  chromosome:
  - f563e18885b784db9cf1bb8101e118
  dx_mm: 22.713089569962595
  dy_mm: 4.437131337171112
  yaw_deg: 6.710113823281116
  fitness: 9.395282417114771
  from_initial:
    dx_mm: 20.324438290994898
    dy_mm: 4.229867198695914
    yaw_deg: 6.847832771626336
  swing_mm: 8.36629622964775
- kind: translation
  direction_deg: 25.843
  chromosome:
  - a4a77027bea2e985db6a9a8202a2d8
  dx_mm: 23.440183976954202
  dy_mm: 11.353387397732142
  yaw_deg: 1.5656981694862255
  fitness: 21.96802975612075
  from_initial:
    dx_mm: 20.190270104168867
    dy_mm: 10.227629484983968
    yaw_deg: 1.889823052647551
  swing_mm: 20.551838766530555
- kind: translation
  direction_deg: 326.802
  chromosome:
  - 748eae8b9bbb94616ca1337d61e415
  - d2428cce0dbb86771c31333367e205
  dx_mm: 24.46754108807523
  dy_mm: -16.009909515345942
  yaw_deg: -1.104126447323225
  fitness: 10.610566946143152
  from_initial:
    dx_mm: 23.290689688893153
    dy_mm: -15.076321260914941
    yaw_deg: -0.830069393386948
  swing_mm: 8.17915537934273
- kind: translation
  direction_deg: 332.514
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86771c31333367e205
  dx_mm: 25.522443022113904
  dy_mm: -13.278420030513143
  yaw_deg: 1.2558429735416725
  fitness: 10.51787849004759
  from_initial:
    dx_mm: 18.449674674770616
    dy_mm: -9.564292089756073
    yaw_deg: 1.6725748700900251
  swing_mm: 8.174175828688263
- kind: translation
  direction_deg: 337.828
  chromosome:
  - 0352c0f7fc6641d4a3a29058c3842f
  dx_mm: 24.508089814565132
  dy_mm: -9.987777599928322
  yaw_deg: -5.2126420383023255
  fitness: 20.160770789026095
  from_initial:
    dx_mm: 25.439458258274378
    dy_mm: -9.850341750978787
    yaw_deg: -5.280159061511004
  swing_mm: 17.853377018319474
- kind: translation
  direction_deg: 342.094
  chromosome:
  - 19170bf9f86d764bac981fb8a67fa9
  dx_mm: 24.391168925284056
  dy_mm: -7.881036292308109
  yaw_deg: -6.736639708424407
  fitness: 14.36067736380354
  from_initial:
    dx_mm: 28.635235748099777
    dy_mm: -10.440535031207752
    yaw_deg: -7.6719469846392805
  swing_mm: 12.99845531633232
- kind: translation
  direction_deg: 40.226
  chromosome:
  - 8b7151de1bea5ecc826b8e93762444
  - 2dad73981dfaceeccc798e9731f344
  dx_mm: 25.45757705204156
  dy_mm: 21.533420461126504
  yaw_deg: -3.821243568225822
  fitness: 27.56846895368085
  from_initial:
    dx_mm: 27.7979218886494
    dy_mm: 13.849105529761292
    yaw_deg: -4.0802877898861505
  swing_mm: 24.437439824574557
- kind: translation
  direction_deg: 44.953
  chromosome:
  - c49a0a3cf235d8a469755de0a0e07d
  - c588c43cf23068a529755de0b9e07c
  dx_mm: 24.19268010423791
  dy_mm: 24.15316363043026
  yaw_deg: -1.6226823430946389
  fitness: 7.093204033532573
  from_initial:
    dx_mm: 17.363947252385625
    dy_mm: 20.882697852932044
    yaw_deg: -2.3512993564998443
  swing_mm: 3.7974963499631946
- kind: translation
  direction_deg: 38.879
  chromosome:
  - c5800c3cf234c5c429755de038e063
  - c580083cf23058bc09755d44b8e463
  dx_mm: 26.251828906589655
  dy_mm: 21.166709269725633
  yaw_deg: 3.799634653597275
  fitness: 9.051936946104252
  from_initial:
    dx_mm: 17.43674768589205
    dy_mm: 21.81491242215027
    yaw_deg: 3.4878255929237816
  swing_mm: 7.2211434861266355
- kind: translation
  direction_deg: 54.102
  chromosome:
  - 28abd2b4c1a392b20301ab4fc5f841
  - 77fd09afc71b8d9b77ccecbecc749c
  dx_mm: 26.63120321608302
  dy_mm: 36.792148889901114
  yaw_deg: 3.4634434050232303
  fitness: 23.810797650782597
  from_initial:
    dx_mm: 26.8535361508184
    dy_mm: 38.42625465136548
    yaw_deg: 2.6271049548821463
  swing_mm: 42.716869243697694
- kind: translation
  direction_deg: 331.848
  chromosome:
  - 8b9cf34c87cba3fad43b0060c08e21
  - 16eace63dc4483fad489bc71d60792
  - 16eace63dc44655662899ce9d60792
  dx_mm: 28.571027370888153
  dy_mm: -15.28895551646812
  yaw_deg: -2.880001015556766
  fitness: 23.78303232729493
  from_initial:
    dx_mm: 25.288646207702424
    dy_mm: -5.905955318084638
    yaw_deg: -4.3206448418824595
  swing_mm: 17.38674946717139
- kind: translation
  direction_deg: 8.325
  chromosome:
  - d157c07885c183dbbbf0bb7200e028
  dx_mm: 29.584265928881134
  dy_mm: 4.329028594482263
  yaw_deg: 8.238164158610608
  fitness: 6.017105704100512
  from_initial:
    dx_mm: 29.421025680034585
    dy_mm: 2.24038151554554
    yaw_deg: 9.180995043956354
  swing_mm: 4.655671293576991
- kind: translation
  direction_deg: 12.195
  chromosome:
  - 1dbaef86aa6a1adf9d6b9ebf008f72
  dx_mm: 28.024641277855324
  dy_mm: 6.056594298982461
  yaw_deg: 7.421334220588711
  fitness: 6.168369838323889
  from_initial:
    dx_mm: 26.263767189884327
    dy_mm: 4.647278042809577
    yaw_deg: 7.780026161361573
  swing_mm: 9.59016691243992
- kind: translation
  direction_deg: 7.463
  chromosome:
  - f563f18885b384db9cf0bb8101e118
  dx_mm: 31.957466236527864
  dy_mm: 4.186093165916498
  yaw_deg: 9.001366006470061
  fitness: 9.857753934972028
  from_initial:
    dx_mm: 25.783237080233548
    dy_mm: 4.089643829249128
    yaw_deg: 8.84763862683985
  swing_mm: 6.855866257162606
- kind: translation
  direction_deg: 345.131
  chromosome:
  - 1a0601e9f86d74489d9832fba473bd
  dx_mm: 33.96559150431169
  dy_mm: -9.017743899478756
  yaw_deg: -8.544694055066696
  fitness: 10.028078786663416
  from_initial:
    dx_mm: 30.50439157474054
    dy_mm: -7.29568747889556
    yaw_deg: -8.586801850383766
  swing_mm: 7.668215866655755
- kind: translation
  direction_deg: 352.043
  chromosome:
  - 1b9a1dfe2fe70f448d7c2453777a4c
  dx_mm: 33.27151336592266
  dy_mm: -4.650714869233841
  yaw_deg: -7.995444414737802
  fitness: 5.745101016046693
  from_initial:
    dx_mm: 28.655360024932556
    dy_mm: -3.399749812996134
    yaw_deg: -8.195660180037043
  swing_mm: 3.3960996143074245
- kind: translation
  direction_deg: 356.275
  chromosome:
  - b70b0d785a43427f2ca5c7b274c20a
  - 6b99a6b4dac1ed81074aa9f590bb30
  dx_mm: 33.08361646287667
  dy_mm: -2.153667987959843
  yaw_deg: 3.946036219181211
  fitness: 18.693179357477742
  from_initial:
    dx_mm: 36.17022196085256
    dy_mm: -2.1908922763442615
    yaw_deg: 4.177956023502701
  swing_mm: 24.24844176496446
- kind: translation
  direction_deg: 7.693
  chromosome:
  - f6ebe585c6b086cffef0bad403e11a
  dx_mm: 32.709847223302354
  dy_mm: 4.41869997663503
  yaw_deg: 6.930436668456821
  fitness: 12.627957037211532
  from_initial:
    dx_mm: 32.23757949457574
    dy_mm: 3.879663277280226
    yaw_deg: 7.274873906004734
  swing_mm: 12.631211493748367
- kind: translation
  direction_deg: 15.135
  chromosome:
  - e5f9fc5b885667ed058bb762160792
  dx_mm: 33.67536159057609
  dy_mm: 9.108425987965298
  yaw_deg: 7.09959317590589
  fitness: 11.044734715180212
  from_initial:
    dx_mm: 31.98813481833701
    dy_mm: 8.59954311287718
    yaw_deg: 7.250323636717984
  swing_mm: 11.031316867199074
- kind: translation
  direction_deg: 48.978
  chromosome:
  - c49a1a3cf235d8a469755de0a0e07d
  - c588c43cf23028a529755de0b9e07c
  dx_mm: 33.36530043341007
  dy_mm: 38.352171370943466
  yaw_deg: -0.8521133160149612
  fitness: 8.634003897083543
  from_initial:
    dx_mm: 26.27196842876741
    dy_mm: 37.96087151159536
    yaw_deg: -0.7158768441306201
  swing_mm: 4.923009971232793
- kind: translation
  direction_deg: 340.108
  chromosome:
  - 3ce2b6e4d53b744cfd98b5ffc598c8
  - 3ce15038a769755dc0b8e47fc598c8
  dx_mm: 35.32026796067922
  dy_mm: -12.779920462083918
  yaw_deg: -8.29858594794123
  fitness: 15.024122012736335
  from_initial:
    dx_mm: 32.00627729361888
    dy_mm: -12.653269149265704
    yaw_deg: -8.204442100189288
  swing_mm: 18.799757615862145
- kind: translation
  direction_deg: 341.053
  chromosome:
  - b4d1a393c64103ab47c5784128bbd2
  - afc79b8d9b7fcce5bccc50bd77bd89
  dx_mm: 34.045957535515015
  dy_mm: -11.6877660490232
  yaw_deg: 2.557429139248767
  fitness: 33.863326616535254
  from_initial:
    dx_mm: 40.9432564251234
    dy_mm: -15.004372056679466
    yaw_deg: 2.206137107494216
  swing_mm: 30.059245081456453
- kind: translation
  direction_deg: 345.672
  chromosome:
  - 1a0601e9f86d74489d9832fba473b9
  dx_mm: 34.019068172699704
  dy_mm: -8.688981573363645
  yaw_deg: -8.545423512215823
  fitness: 9.597980919235512
  from_initial:
    dx_mm: 30.848747452966435
    dy_mm: -6.744556227831023
    yaw_deg: -8.571262659710605
  swing_mm: 7.493718046929805
- kind: translation
  direction_deg: 2.95
  chromosome:
  - b70b8c785a43427f2ca5c7b374c20a
  - 6b9da6b4dac1ed89074aa9f590bb30
  dx_mm: 34.645624052546374
  dy_mm: 1.7856663563016462
  yaw_deg: 4.335975072506321
  fitness: 18.318548888703468
  from_initial:
    dx_mm: 41.90881225749584
    dy_mm: -0.8464367158815799
    yaw_deg: 4.118138995326235
  swing_mm: 23.66725885089126
- kind: translation
  direction_deg: 4.787
  chromosome:
  - 6c1e1d22dee20b1d40ec6b5ccb0394
  dx_mm: 35.306817584702245
  dy_mm: 2.956444687463904
  yaw_deg: -1.827708279190564
  fitness: 9.009935796053657
  from_initial:
    dx_mm: 37.46891688389422
    dy_mm: 0.8318061843787536
    yaw_deg: -2.2404895267834726
  swing_mm: 37.44606195769615
- kind: rotation
  rotation: cw
  chromosome:
  - 5d6f96cc2d5b560398ccad3e2c79c8
  dx_mm: -2.206946308913939
  dy_mm: -1.3571254725451958
  yaw_deg: -2.1650487269879903
  fitness: 5.597284341612097
  from_initial:
    dx_mm: -1.8527967034149129
    dy_mm: -0.8507343607591713
    yaw_deg: -1.8707873039564777
  swing_mm: 2.8166514286866633
- kind: rotation
  rotation: cw
  chromosome:
  - d222d5c6b83d643ccad7b259b15c85
  dx_mm: 1.574236127587988
  dy_mm: 0.8579445895295905
  yaw_deg: -1.047664512943648
  fitness: 4.60918632947552
  from_initial:
    dx_mm: 1.113737071410517
    dy_mm: 0.4841570269329607
    yaw_deg: -1.0222895393432836
  swing_mm: 2.64914061954552
- kind: rotation
  rotation: ccw
  chromosome:
  - 2ddd2a4ea37a284da69bc3353947c2
  dx_mm: 1.7393742386616378
  dy_mm: -0.5258924016396833
  yaw_deg: 1.120980767223378
  fitness: 4.602350688265933
  from_initial:
    dx_mm: 1.1137370749902546
    dy_mm: -0.4841570434367266
    yaw_deg: 1.0222895539650072
  swing_mm: 2.6491406226482814
- kind: rotation
  rotation: ccw
  chromosome:
  - a29067d386330362b099dc6641d4a3
  dx_mm: -3.9132772096639865
  dy_mm: 1.2353103716438107
  yaw_deg: 3.029796440902063
  fitness: 14.128130593113612
  from_initial:
    dx_mm: -2.4806767586965837
    dy_mm: 2.5491955019570365
    yaw_deg: 3.1562989186102315
  swing_mm: 9.093299863494678
- kind: rotation
  rotation: ccw
  chromosome:
  - 849b98f8bb8101e118e562f18884b1
  dx_mm: -0.06733876211017076
  dy_mm: -2.3403551798625495
  yaw_deg: 5.864336150777351
  fitness: 13.861393237558765
  from_initial:
    dx_mm: 2.2001286476312276
    dy_mm: -2.656203211502968
    yaw_deg: 6.709145531105812
  swing_mm: 10.46149249005687
- kind: rotation
  rotation: ccw
  chromosome:
  - d909fe7ec9f81fd5346b6e3e769735
  - 108f721db2fb86a7ab0c8f387b8f9f
  dx_mm: 4.662469926324372
  dy_mm: -1.4198641518999116
  yaw_deg: 6.617112954636147
  fitness: 20.60504288637961
  from_initial:
    dx_mm: 4.3338404223880485
    dy_mm: -0.6861515512986247
    yaw_deg: 6.643716614670685
  swing_mm: 14.208873677637682
