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
  step_cells: 255
  good_step_cells: 15
  turn_cells: 4
  qd_score: 4364.465
  commit: f4e765d
  command: bsdrake map --out studies/results/robustness/trial/maps/leg0_base_limp
    --workers 2 --profile map-damaged --world studies/worlds/damage_classes.yaml leg0_base_limp
    --from studies/results/map
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - f56f8787b1e283c99df0aa8402e129
  dx_mm: 18.283966707885355
  dy_mm: 2.237277290358132
  yaw_deg: 4.938461752833546
  fitness: 3.59051150232011
  from_initial:
    dx_mm: 18.120824492908525
    dy_mm: 1.9099491304434388
    yaw_deg: 4.919906241727961
  swing_mm: 6.009605242703119
- kind: translation
  direction_deg: 45.0
  chromosome:
  - a4977027bea6e985db6a928202a2d8
  dx_mm: 12.349095622875895
  dy_mm: 15.82295116627654
  yaw_deg: -1.5226091929311358
  fitness: 10.019996571340284
  from_initial:
    dx_mm: 12.32726266329488
    dy_mm: 15.860380656967433
    yaw_deg: -1.5612735112810638
  swing_mm: 9.802358496966994
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 784e1d099071ec1ed60f545b7c2566
  dx_mm: -2.8977826062979912
  dy_mm: 19.308727789936263
  yaw_deg: -4.066166693377007
  fitness: 2.4139768029757533
  from_initial:
    dx_mm: -3.147252053224846
    dy_mm: 19.251511009976607
    yaw_deg: -3.9681921496557755
  swing_mm: 13.398419868133573
- kind: translation
  direction_deg: 135.0
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161c588823cf33061fe79755d64
  dx_mm: -14.92169582024751
  dy_mm: 11.684091558107689
  yaw_deg: -1.5521060488635667
  fitness: 10.862086053627195
  from_initial:
    dx_mm: -14.56784205275256
    dy_mm: 12.081948109140571
    yaw_deg: -1.9078556247443201
  swing_mm: 9.032307643430183
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7c3562784e1c09907aec1ed60f547b
  dx_mm: -19.712372060536573
  dy_mm: 1.7838704988511678
  yaw_deg: -2.1049718283253753
  fitness: 2.22968856319918
  from_initial:
    dx_mm: -18.770787865059948
    dy_mm: 0.7549625465704
    yaw_deg: -2.3330262175617524
  swing_mm: 2.9187434817422275
- kind: translation
  direction_deg: 225.0
  chromosome:
  - 0f136fdc92790eebe513f965b4698f
  - 84db9cf0bb9101e118e564f18885f1
  dx_mm: -16.390677253194568
  dy_mm: -12.586945820395915
  yaw_deg: 6.528543460555701
  fitness: 27.84539200406493
  from_initial:
    dx_mm: -10.06371951995101
    dy_mm: -12.817192479877999
    yaw_deg: 7.494110271603771
  swing_mm: 26.36418258735698
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 85b1e383cb9df0aa8421e12af66f67
  dx_mm: -1.0128551176448792
  dy_mm: -17.215440382281223
  yaw_deg: 3.9854789445539573
  fitness: 3.0362368108387807
  from_initial:
    dx_mm: -0.8963852388647084
    dy_mm: -17.608307403727558
    yaw_deg: 3.802091530535141
  swing_mm: 8.98631655343709
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 3af63f5a194caaa7952a19d6c35e82
  - 32ebbf5a1d578aa715a75fadc14ec4
  dx_mm: 13.422603385671334
  dy_mm: -13.411329809166535
  yaw_deg: 8.620234580067166
  fitness: 6.236661265465852
  from_initial:
    dx_mm: 11.927883372136748
    dy_mm: -13.876303532420613
    yaw_deg: 7.769309255918584
  swing_mm: 2.8745518730606276
- kind: rotation
  rotation: ccw
  chromosome:
  - 83db9df0ab7503f129f56e87879735
  - 108f721fb2ea86a7ab0c8f387b8f9f
  dx_mm: -1.9658534830981484
  dy_mm: 1.0675240514642268
  yaw_deg: 5.85397908518289
  fitness: 29.195295717305868
  from_initial:
    dx_mm: -2.060000109204746
    dy_mm: 11.548431201392463
    yaw_deg: 9.191338926712797
  swing_mm: 24.88858783293346
- kind: rotation
  rotation: cw
  chromosome:
  - 0f448d8c2454f40cd60f55597d3256
  dx_mm: 1.9589029833783467
  dy_mm: 2.0342794659413346
  yaw_deg: -0.015529354994533257
  fitness: 12.309744700675779
  from_initial:
    dx_mm: 1.1217437902780891
    dy_mm: 1.9335619276179938
    yaw_deg: 0.03423708355411314
  swing_mm: 9.12562456481725
repertoire:
- kind: translation
  direction_deg: 190.926
  chromosome:
  - 67cc45a9b4a3160792e6e8fc59c856
  dx_mm: -37.70922944115274
  dy_mm: -7.2795581751112834
  yaw_deg: 4.465833076800238
  fitness: 5.874935847613112
  from_initial:
    dx_mm: -37.992685858181225
    dy_mm: -6.585759617146661
    yaw_deg: 4.361281796570689
  swing_mm: 5.574848512718881
- kind: translation
  direction_deg: 172.541
  chromosome:
  - 7931017a394f09140bfc1ee70f452b
  dx_mm: -37.83747375871157
  dy_mm: 4.9541181944246375
  yaw_deg: -6.34658127383261
  fitness: 6.484861950120206
  from_initial:
    dx_mm: -38.538486819472034
    dy_mm: 5.599553024394832
    yaw_deg: -6.143863796254734
  swing_mm: 6.210058566654811
- kind: translation
  direction_deg: 153.38
  chromosome:
  - 8aa31b393bd6c30debba7ff5471ab0
  - 8aa31fa77bd6c30dcf3a25d5571f80
  dx_mm: -36.05898510272024
  dy_mm: 18.073002648339134
  yaw_deg: 1.0714266876429004
  fitness: 19.926928515113794
  from_initial:
    dx_mm: -35.08056580436654
    dy_mm: 23.189560795305056
    yaw_deg: -0.6211649321382368
  swing_mm: 17.069831215244356
- kind: translation
  direction_deg: 196.377
  chromosome:
  - 5b473cd0b74d9e13632ad6270936ce
  - 9bc81cbd92d9e8c93b5eaef4796726
  dx_mm: -34.149413822581344
  dy_mm: -10.036095865753474
  yaw_deg: 4.854896037219333
  fitness: 22.892445432286674
  from_initial:
    dx_mm: -33.57833447221637
    dy_mm: -8.920009324249518
    yaw_deg: 5.3500243573855215
  swing_mm: 33.38253750631552
- kind: translation
  direction_deg: 189.698
  chromosome:
  - 7d6fa5bd2b9c080199f9ad3f2c3bd0
  dx_mm: -35.07303663166484
  dy_mm: -5.993741296010541
  yaw_deg: 1.3629693054960126
  fitness: 7.829432124687473
  from_initial:
    dx_mm: -36.428689265978484
    dy_mm: -6.470205347246525
    yaw_deg: 1.1883254206032767
  swing_mm: 11.723415913525905
- kind: translation
  direction_deg: 169.799
  chromosome:
  - 742444876a2f0d244bfe1fd71f447d
  dx_mm: -34.47010486471178
  dy_mm: 6.202783771228494
  yaw_deg: -5.713551616006869
  fitness: 10.292771637734063
  from_initial:
    dx_mm: -33.26121076164719
    dy_mm: 6.315354135154638
    yaw_deg: -6.2515612670060845
  swing_mm: 11.946838220169838
- kind: translation
  direction_deg: 135.617
  chromosome:
  - a7389410099d1f4c2bdce38e642a91
  dx_mm: -35.915308386847684
  dy_mm: 35.150499887859254
  yaw_deg: -4.426643464325859
  fitness: 20.633266914429704
  from_initial:
    dx_mm: -40.40212463400296
    dy_mm: 49.24862646104656
    yaw_deg: -0.9283641491196949
  swing_mm: 18.85875124888239
- kind: translation
  direction_deg: 198.555
  chromosome:
  - 5b473cd0f74d9e13632bd6270936ce
  - 9bc81cbd92d9e8c93b5eaef4796726
  dx_mm: -32.7397544547503
  dy_mm: -10.989266630616946
  yaw_deg: 3.259031614212539
  fitness: 17.288664835283523
  from_initial:
    dx_mm: -32.70447573796563
    dy_mm: -11.195172523468255
    yaw_deg: 3.3565123007375472
  swing_mm: 31.633511075552512
- kind: translation
  direction_deg: 183.365
  chromosome:
  - 7d6ba7be2b8c080199fcad3f3e3bd0
  dx_mm: -33.72218565100002
  dy_mm: -1.9828403877345229
  yaw_deg: 4.375474930007513
  fitness: 8.334597427367962
  from_initial:
    dx_mm: -34.40366729964192
    dy_mm: -1.941094587683316
    yaw_deg: 4.430768763381328
  swing_mm: 7.813421332283695
- kind: translation
  direction_deg: 169.429
  chromosome:
  - 742444876a3f0d244bfe1fd71f447d
  dx_mm: -33.06637210664448
  dy_mm: 6.1710962037369175
  yaw_deg: -6.151797049923255
  fitness: 9.791015140277045
  from_initial:
    dx_mm: -34.07604198194902
    dy_mm: 6.790335302988511
    yaw_deg: -5.899312315720342
  swing_mm: 11.94695792981503
- kind: translation
  direction_deg: 160.479
  chromosome:
  - 742444876a3f0da44bfe1fd71f447d
  dx_mm: -32.63282103975883
  dy_mm: 11.569586959616549
  yaw_deg: -5.756068750254679
  fitness: 4.111958173147029
  from_initial:
    dx_mm: -32.596968452637974
    dy_mm: 12.436213263161846
    yaw_deg: -5.788761542358373
  swing_mm: 11.050764936563354
- kind: translation
  direction_deg: 171.024
  chromosome:
  - 7b2444778a2c0ca16afe1fd70f448e
  dx_mm: -30.106298417765508
  dy_mm: 4.75561728202348
  yaw_deg: -4.674568823562593
  fitness: 6.2093180405258215
  from_initial:
    dx_mm: -29.286497190410913
    dy_mm: 5.2293119176298415
    yaw_deg: -4.72461248746366
  swing_mm: 5.746755197752675
- kind: translation
  direction_deg: 153.158
  chromosome:
  - a29178d200c6814ac87ffc6641d2b3
  dx_mm: -31.26823768537896
  dy_mm: 15.823458511523764
  yaw_deg: -9.994240538090363
  fitness: 17.166635319612393
  from_initial:
    dx_mm: -34.52043929221002
    dy_mm: 11.628636830537774
    yaw_deg: -8.410101884919754
  swing_mm: 13.473695191395496
- kind: translation
  direction_deg: 192.821
  chromosome:
  - 83ddbbf0bb7201e028f36ac37885c1
  dx_mm: -28.553242188766006
  dy_mm: -6.497885283177234
  yaw_deg: 6.133341620266876
  fitness: 5.85882161412666
  from_initial:
    dx_mm: -28.027828374586182
    dy_mm: -7.01656802317232
    yaw_deg: 6.345090045538721
  swing_mm: 7.206878899156984
- kind: translation
  direction_deg: 186.551
  chromosome:
  - 83db8ef0aa84037221f46fb783a0e1
  dx_mm: -29.800012195815974
  dy_mm: -3.422017506317176
  yaw_deg: -2.490296035780015
  fitness: 7.293914568623484
  from_initial:
    dx_mm: -31.936159471419256
    dy_mm: -3.5266730004732936
    yaw_deg: -1.9058125388570601
  swing_mm: 6.166819811599694
- kind: translation
  direction_deg: 173.835
  chromosome:
  - c568412c83d2b4d1a3b3c24101ab4d
  - ccd4bc77fd49afc71b8d9b6fcce4be
  dx_mm: -28.563205389988745
  dy_mm: 3.0852666379418987
  yaw_deg: -0.36976644176426654
  fitness: 35.472932183760804
  from_initial:
    dx_mm: -26.24064297886715
    dy_mm: 1.26046559764242
    yaw_deg: -0.6857786726794677
  swing_mm: 33.3881901890129
- kind: translation
  direction_deg: 170.425
  chromosome:
  - a4b8c3f6c931d529d861ed9c2e48b2
  - 6437e38698d9a1510b173684436d26
  dx_mm: -29.714266171163857
  dy_mm: 5.012515451740511
  yaw_deg: -1.6011933873058635
  fitness: 21.858947053099932
  from_initial:
    dx_mm: -29.7306190689444
    dy_mm: 5.3644475408961245
    yaw_deg: -1.7561009714308
  swing_mm: 32.69618463023863
- kind: translation
  direction_deg: 210.261
  chromosome:
  - cf7d32abaac12062ce0cf1b6bbee65
  dx_mm: -26.080817902565222
  dy_mm: -15.216399077226814
  yaw_deg: 6.436065830565724
  fitness: 41.167185433829424
  from_initial:
    dx_mm: -27.570099417286738
    dy_mm: -18.355288194231807
    yaw_deg: 5.5463851655110155
  swing_mm: 39.47013446199336
- kind: translation
  direction_deg: 202.476
  chromosome:
  - 73dbacf0ab7201e018d365b28885c1
  dx_mm: -26.617348497662455
  dy_mm: -11.012414175399268
  yaw_deg: 6.46066594058818
  fitness: 2.4528571684276934
  from_initial:
    dx_mm: -26.05760023993206
    dy_mm: -10.477614957963441
    yaw_deg: 6.408365676423155
  swing_mm: 2.135223249311791
- kind: translation
  direction_deg: 193.802
  chromosome:
  - 84db9cf0bb8101e118e563f18885b1
  dx_mm: -27.12691776823049
  dy_mm: -6.664001351683173
  yaw_deg: 5.37823310512128
  fitness: 4.018147576676616
  from_initial:
    dx_mm: -26.68941257353827
    dy_mm: -6.743566877068109
    yaw_deg: 5.556737192434776
  swing_mm: 3.658268694254135
- kind: translation
  direction_deg: 191.221
  chromosome:
  - 83ddbbf0bb7201e028f36ac37785c1
  dx_mm: -27.99653295488318
  dy_mm: -5.553902460745529
  yaw_deg: 4.473753871863808
  fitness: 6.4178417273119335
  from_initial:
    dx_mm: -27.745904639361374
    dy_mm: -5.983526756785346
    yaw_deg: 4.898526268693149
  swing_mm: 8.14206832457449
- kind: translation
  direction_deg: 181.51
  chromosome:
  - acb8c3f6c931d529d761ed9c2e48b2
  - 6437e38698d9a1550b173684436d26
  dx_mm: -27.174803728057846
  dy_mm: -0.7163868071330244
  yaw_deg: -1.1983077228991794
  fitness: 25.860747574476797
  from_initial:
    dx_mm: -27.668929074279372
    dy_mm: -0.8810155082261829
    yaw_deg: -1.3039357538610845
  swing_mm: 37.84658764052802
- kind: translation
  direction_deg: 167.526
  chromosome:
  - 302b9b7f09af7fb3f4d822c0d41f06
  - 9885a7134f80b7048372e01ea954c3
  - 65eb0bbd2c6a7603a9fcad3c1c8ac9
  dx_mm: -26.306878797771006
  dy_mm: 5.819668276156349
  yaw_deg: 8.3283888101616
  fitness: 22.142864392545277
  from_initial:
    dx_mm: -8.471830325879548
    dy_mm: 7.854989718098495
    yaw_deg: 5.5508845467073415
  swing_mm: 16.517681364847927
- kind: translation
  direction_deg: 157.985
  chromosome:
  - 7b246377694c0a9c0eee3ee70f447e
  dx_mm: -26.980845333463634
  dy_mm: 10.908929643745203
  yaw_deg: -6.822833219781209
  fitness: 3.602750998566089
  from_initial:
    dx_mm: -26.538393945451293
    dy_mm: 10.711021210814076
    yaw_deg: -6.95013364734146
  swing_mm: 3.214315640030009
- kind: translation
  direction_deg: 200.32
  chromosome:
  - 83dcadf0bb7601e018d475b28885c2
  dx_mm: -24.739729952010677
  dy_mm: -9.161432488059127
  yaw_deg: 5.542746315298794
  fitness: 2.882959036464572
  from_initial:
    dx_mm: -24.35478947478712
    dy_mm: -9.194845706552075
    yaw_deg: 5.4949560607966745
  swing_mm: 4.293579682134464
- kind: translation
  direction_deg: 185.707
  chromosome:
  - a29278d204c6114ac877fc6241d2b1
  dx_mm: -24.779641162259487
  dy_mm: -2.476606627777789
  yaw_deg: 0.4343242526542258
  fitness: 7.179049109005997
  from_initial:
    dx_mm: -25.0362869006614
    dy_mm: -2.6008594076130755
    yaw_deg: 0.05081007295623687
  swing_mm: 14.897294277813103
- kind: translation
  direction_deg: 174.357
  chromosome:
  - 7b2444778a2c0ca16afe1f970f448e
  dx_mm: -25.526410808007288
  dy_mm: 2.5223442804933214
  yaw_deg: -3.7981360570893
  fitness: 8.886994858640612
  from_initial:
    dx_mm: -28.18691655752018
    dy_mm: 2.4472628377085575
    yaw_deg: -3.3841704266668797
  swing_mm: 7.104448451053549
- kind: translation
  direction_deg: 162.05
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161e588823cf33060f479755de0
  dx_mm: -24.578836893696543
  dy_mm: 7.962432647891676
  yaw_deg: -4.401206618139849
  fitness: 11.746209542141122
  from_initial:
    dx_mm: -24.497767008023207
    dy_mm: 7.892891697091137
    yaw_deg: -4.616726507059647
  swing_mm: 10.477911572715064
- kind: translation
  direction_deg: 162.022
  chromosome:
  - 742444876a3f0da44bee1fd71f647d
  dx_mm: -25.617528048538553
  dy_mm: 8.31276264052173
  yaw_deg: -2.933871108804987
  fitness: 4.899063711511428
  from_initial:
    dx_mm: -26.330227581129414
    dy_mm: 8.860718871780968
    yaw_deg: -2.8728232908555476
  swing_mm: 7.148839020183359
- kind: translation
  direction_deg: 129.311
  chromosome:
  - a5c7b374c20ab74b0d785a43427f2d
  - 4aa9f590bb306b99a6b4dac1ed8907
  dx_mm: -24.006667691384138
  dy_mm: 29.318901244799846
  yaw_deg: 9.59678997883061
  fitness: 26.820597023376767
  from_initial:
    dx_mm: -25.450199954818217
    dy_mm: 26.367676609301277
    yaw_deg: 8.89756147747894
  swing_mm: 23.774968495686302
- kind: translation
  direction_deg: 178.073
  chromosome:
  - 83cc9bf0a98202f14af66d9777b1c3
  dx_mm: -23.184575357548567
  dy_mm: 0.779992196734651
  yaw_deg: 2.3964026995616075
  fitness: 6.309790917326205
  from_initial:
    dx_mm: -21.982804836599648
    dy_mm: 1.3086595434705388
    yaw_deg: 1.9891980463091001
  swing_mm: 7.714471645759432
- kind: translation
  direction_deg: 166.905
  chromosome:
  - 7931017a394f091409f81ed70f456b
  dx_mm: -23.97332802973439
  dy_mm: 5.576663466515162
  yaw_deg: -5.475655061261789
  fitness: 5.9183510308421505
  from_initial:
    dx_mm: -23.387561282805105
    dy_mm: 5.685160417711172
    yaw_deg: -5.449842711888799
  swing_mm: 6.673552041189996
- kind: translation
  direction_deg: 159.98
  chromosome:
  - 7c2353777a3d2b9a4dfe0fe70f448d
  dx_mm: -22.802205808395833
  dy_mm: 8.308474399018607
  yaw_deg: -4.623616683399673
  fitness: 2.343264225181175
  from_initial:
    dx_mm: -22.177185606517266
    dy_mm: 8.263339126735652
    yaw_deg: -4.701061725007982
  swing_mm: 4.056443516428987
- kind: translation
  direction_deg: 208.039
  chromosome:
  - 5d6e98be1b5c6403a9fc9e5e2c79bb
  dx_mm: -20.4862224774144
  dy_mm: -10.91067662528981
  yaw_deg: -2.124712642960631
  fitness: 13.845014938399267
  from_initial:
    dx_mm: -38.4236664243446
    dy_mm: -0.13608305627546383
    yaw_deg: 6.920148328974791
  swing_mm: 14.196824863897913
- kind: translation
  direction_deg: 203.322
  chromosome:
  - 7d6ba7be2b8c0801997cad3f3e3bd0
  dx_mm: -20.782726435518505
  dy_mm: -8.959834689553897
  yaw_deg: 6.624512553661827
  fitness: 5.892736032645796
  from_initial:
    dx_mm: -22.519002282579635
    dy_mm: -9.229001408592692
    yaw_deg: 7.2501295481886165
  swing_mm: 6.247877516257554
- kind: translation
  direction_deg: 181.172
  chromosome:
  - 7b244077aa2c0ca16efe1f970f448e
  dx_mm: -21.096367605369636
  dy_mm: -0.4315502671090692
  yaw_deg: -2.2129170355601637
  fitness: 7.950612585944247
  from_initial:
    dx_mm: -18.777176386866298
    dy_mm: 0.010290187177100745
    yaw_deg: -3.045340935246701
  swing_mm: 10.55558300909343
- kind: translation
  direction_deg: 177.333
  chromosome:
  - 83dbacf0aa9503e149f66e8787b1e6
  dx_mm: -20.608802717164977
  dy_mm: 0.9600170338928438
  yaw_deg: 2.081364378493456
  fitness: 3.9329737458656595
  from_initial:
    dx_mm: -20.311827101360848
    dy_mm: 1.418550257008759
    yaw_deg: 1.9550122428474204
  swing_mm: 4.527189620956698
- kind: translation
  direction_deg: 148.034
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161c588823cf33061f679755d64
  dx_mm: -21.96923345449536
  dy_mm: 13.709647393944081
  yaw_deg: -4.560609790779146
  fitness: 11.523503415821676
  from_initial:
    dx_mm: -21.376013938933124
    dy_mm: 14.004947312217112
    yaw_deg: -4.799874912239041
  swing_mm: 9.725211959762051
- kind: translation
  direction_deg: 200.079
  chromosome:
  - 849b98f0bb8101e118e563f18884b1
  dx_mm: -18.630505158181187
  dy_mm: -6.810103303911978
  yaw_deg: 6.612605345425388
  fitness: 3.8199419754724766
  from_initial:
    dx_mm: -18.341549877690476
    dy_mm: -6.694387759653752
    yaw_deg: 6.5960939073570835
  swing_mm: 3.806253902889539
- kind: translation
  direction_deg: 174.829
  chromosome:
  - 7c3562784e1c09907aec1ed60f547b
  dx_mm: -19.712372060536573
  dy_mm: 1.7838704988511678
  yaw_deg: -2.1049718283253753
  fitness: 2.22968856319918
  from_initial:
    dx_mm: -18.770787865059948
    dy_mm: 0.7549625465704
    yaw_deg: -2.3330262175617524
  swing_mm: 2.9187434817422275
- kind: translation
  direction_deg: 169.217
  chromosome:
  - 4aabcea0a9726ab9b1b4bae6fc8956
  dx_mm: -19.417669016838342
  dy_mm: 3.6982039527305703
  yaw_deg: -1.3678080100224284
  fitness: 8.193444030821375
  from_initial:
    dx_mm: -18.87484502433251
    dy_mm: 2.42636153949281
    yaw_deg: -1.7533683986377084
  swing_mm: 7.750738416073373
- kind: translation
  direction_deg: 166.875
  chromosome:
  - 4aabcea0aa726ab9b9b4bae6fc8956
  dx_mm: -19.643341137874266
  dy_mm: 4.580267284522683
  yaw_deg: -0.960202566025548
  fitness: 9.573512822751818
  from_initial:
    dx_mm: -19.255050955537108
    dy_mm: 2.8918088941259077
    yaw_deg: -1.522866605161192
  swing_mm: 9.224429683818222
- kind: translation
  direction_deg: 159.75
  chromosome:
  - d8425b5b7d4c0a9c0eee1ee70f447e
  dx_mm: -19.841143584508323
  dy_mm: 7.319737552258623
  yaw_deg: -4.137769766887995
  fitness: 5.351196530920671
  from_initial:
    dx_mm: -17.52683308165966
    dy_mm: 7.556503026511637
    yaw_deg: -5.141999182301338
  swing_mm: 11.55792998431101
- kind: translation
  direction_deg: 155.769
  chromosome:
  - 7b2463777d4c0a9c0eee1ee70f447e
  dx_mm: -18.206468843551306
  dy_mm: 8.194202145224011
  yaw_deg: -5.080720521386782
  fitness: 3.6730778788749032
  from_initial:
    dx_mm: -17.275909569676536
    dy_mm: 8.499966350504957
    yaw_deg: -5.526071090109712
  swing_mm: 8.224942725097257
- kind: translation
  direction_deg: 217.522
  chromosome:
  - 0f136fdc92790eebe513f965b4698f
  - 84db9cf0bb9101e118e564f18885f1
  dx_mm: -16.390677253194568
  dy_mm: -12.586945820395915
  yaw_deg: 6.528543460555701
  fitness: 27.84539200406493
  from_initial:
    dx_mm: -10.06371951995101
    dy_mm: -12.817192479877999
    yaw_deg: 7.494110271603771
  swing_mm: 26.36418258735698
- kind: translation
  direction_deg: 212.441
  chromosome:
  - f65e8790b74dbe13612ad6270936ce
  - 9bc81cbd92d9e8c93b5eaef47967a6
  dx_mm: -16.311635758946768
  dy_mm: -10.368103928373671
  yaw_deg: 5.415062811298199
  fitness: 19.43379402935785
  from_initial:
    dx_mm: -16.91317931204027
    dy_mm: -9.723374877060381
    yaw_deg: 5.42698194718041
  swing_mm: 32.68090870821048
- kind: translation
  direction_deg: 181.385
  chromosome:
  - 2c89cb5d6f4c029c0cee3ee70f447e
  dx_mm: -16.461683209049347
  dy_mm: -0.39796980819779115
  yaw_deg: -2.5194530122136523
  fitness: 4.0922837067868665
  from_initial:
    dx_mm: -18.0774276833372
    dy_mm: -0.3844779733340355
    yaw_deg: -2.400420755670031
  swing_mm: 13.510152869803312
- kind: translation
  direction_deg: 173.543
  chromosome:
  - 6c3562684e9c09907aec1ed70f547b
  dx_mm: -16.15855026948379
  dy_mm: 1.8286450013090887
  yaw_deg: -3.8710847549299956
  fitness: 3.835948756903485
  from_initial:
    dx_mm: -15.363389605281899
    dy_mm: 1.1375232878923194
    yaw_deg: -4.320056982453935
  swing_mm: 5.7313518074357255
- kind: translation
  direction_deg: 161.781
  chromosome:
  - 98605b5b7d4e0a9c0eee1ee70f447e
  dx_mm: -16.437194019864638
  dy_mm: 5.4103761695057235
  yaw_deg: -3.770776309809203
  fitness: 6.3884761420817835
  from_initial:
    dx_mm: -14.165623469333632
    dy_mm: 5.482003319035767
    yaw_deg: -4.818359160274383
  swing_mm: 13.9820346156598
- kind: translation
  direction_deg: 156.786
  chromosome:
  - d8425b5b7d4c0a9c0eee1ee70f4476
  dx_mm: -16.561944573947407
  dy_mm: 7.103096662967221
  yaw_deg: -4.988752346199707
  fitness: 4.425067815164294
  from_initial:
    dx_mm: -15.810059522133647
    dy_mm: 7.966038861348002
    yaw_deg: -4.904151159417275
  swing_mm: 11.793906560069782
- kind: translation
  direction_deg: 154.207
  chromosome:
  - a28157d386460361a19bfc5641e4e3
  dx_mm: -17.548084153148523
  dy_mm: 8.480258726819486
  yaw_deg: 4.7744838218637815
  fitness: 10.113139958881733
  from_initial:
    dx_mm: -46.8378890351817
    dy_mm: 0.8751930290840598
    yaw_deg: -3.3086704563530027
  swing_mm: 10.15459569323027
- kind: translation
  direction_deg: 242.926
  chromosome:
  - 2aa701b33d822596a871280c0dfa9d
  - e0a601b13da226949c7c3d97297aad
  dx_mm: -15.392338372346671
  dy_mm: -30.113526811126754
  yaw_deg: 3.459142999213058
  fitness: 15.901457409577532
  from_initial:
    dx_mm: -15.092256868215756
    dy_mm: -30.40256674383876
    yaw_deg: 3.3909444852576485
  swing_mm: 19.74104014229879
- kind: translation
  direction_deg: 207.665
  chromosome:
  - 5d6f96cc2d5b560398ecad3e2c79ca
  dx_mm: -14.148218762942232
  dy_mm: -7.417039733162282
  yaw_deg: -2.8070814903776315
  fitness: 8.237664638546466
  from_initial:
    dx_mm: -13.217930055722753
    dy_mm: -6.476225170809375
    yaw_deg: -3.2662575946983425
  swing_mm: 7.61550345309786
- kind: translation
  direction_deg: 197.032
  chromosome:
  - 84db9cf0bb8104e118e563f18885b1
  dx_mm: -15.10916824557552
  dy_mm: -4.628675974496869
  yaw_deg: 2.473080184816384
  fitness: 3.5514801651158088
  from_initial:
    dx_mm: -14.74315728599059
    dy_mm: -4.435004268784794
    yaw_deg: 2.5820030472718623
  swing_mm: 5.005777396923776
- kind: translation
  direction_deg: 186.679
  chromosome:
  - 83db9cf0aa8403f221f46fb783a0e1
  dx_mm: -15.339267479988521
  dy_mm: -1.7961459576677452
  yaw_deg: -0.6054656600837741
  fitness: 2.4081306301540826
  from_initial:
    dx_mm: -15.439307403163312
    dy_mm: -1.6039209562964225
    yaw_deg: -0.6536028082716777
  swing_mm: 12.472306765112656
- kind: translation
  direction_deg: 174.59
  chromosome:
  - 7c3562684e9c09907aec1ed60f547b
  dx_mm: -15.722751020275114
  dy_mm: 1.4888723928505634
  yaw_deg: -3.5992191027378535
  fitness: 3.6928030251427533
  from_initial:
    dx_mm: -15.969133670154273
    dy_mm: 1.309588333629575
    yaw_deg: -3.5592115605593317
  swing_mm: 5.698287614975969
- kind: translation
  direction_deg: 163.254
  chromosome:
  - 98605b5b7d6e0a9b0eee1ee70f447e
  dx_mm: -14.080088533941812
  dy_mm: 4.236452314720536
  yaw_deg: -3.67739946949554
  fitness: 6.5474792453485815
  from_initial:
    dx_mm: -13.977929730035472
    dy_mm: 4.556692356426715
    yaw_deg: -3.9466168840518474
  swing_mm: 15.78294416218902
- kind: translation
  direction_deg: 153.366
  chromosome:
  - 4aebcea0a9826ab9b1b4bae6fc8956
  dx_mm: -15.770661415133155
  dy_mm: 7.909119486371764
  yaw_deg: -1.006233342875404
  fitness: 10.104427694698288
  from_initial:
    dx_mm: -17.34862451777727
    dy_mm: 7.831851823396598
    yaw_deg: -1.0728005481028717
  swing_mm: 8.68721097198957
- kind: translation
  direction_deg: 149.434
  chromosome:
  - 742440876a3f0da44bfe1fd71f4b6a
  dx_mm: -14.123926270456423
  dy_mm: 8.341682823053862
  yaw_deg: -1.0412382180105086
  fitness: 7.138520549629462
  from_initial:
    dx_mm: -14.127933081785978
    dy_mm: 8.67796647839872
    yaw_deg: -1.1060548890075306
  swing_mm: 9.214612466125416
- kind: translation
  direction_deg: 141.938
  chromosome:
  - fae043c580413cf17dc5e429755ce6
  - ebe161c588823cf33061fe79755d64
  dx_mm: -14.92169582024751
  dy_mm: 11.684091558107689
  yaw_deg: -1.5521060488635667
  fitness: 10.862086053627195
  from_initial:
    dx_mm: -14.56784205275256
    dy_mm: 12.081948109140571
    yaw_deg: -1.9078556247443201
  swing_mm: 9.032307643430183
- kind: translation
  direction_deg: 207.948
  chromosome:
  - e3c3d3646ce18aae69c6901b2f81fc
  - 53f50be56ce18aba5bc6a2102f810b
  dx_mm: -12.58935144615634
  dy_mm: -6.679112148941286
  yaw_deg: 8.210830431815129
  fitness: 19.682257769536466
  from_initial:
    dx_mm: -12.055754788320344
    dy_mm: -4.468706570936448
    yaw_deg: 8.06311817301634
  swing_mm: 19.666321220904972
- kind: translation
  direction_deg: 204.104
  chromosome:
  - 6d6e99bd2c6a7603a9fcad3c1c8ac9
  dx_mm: -12.748915811167006
  dy_mm: -5.704015503475913
  yaw_deg: -2.603186853458309
  fitness: 9.584842315990175
  from_initial:
    dx_mm: -14.201296443854096
    dy_mm: -5.901556740248259
    yaw_deg: -3.05428951943913
  swing_mm: 9.059873686164662
- kind: translation
  direction_deg: 189.897
  chromosome:
  - 5264905038e48802b633ab42fe5241
  dx_mm: -12.818537822931866
  dy_mm: -2.2365000706644134
  yaw_deg: -0.45060172408718024
  fitness: 29.308077906200587
  from_initial:
    dx_mm: -12.678281150208004
    dy_mm: -4.02749883016221
    yaw_deg: -1.0333191303185962
  swing_mm: 34.388757682795564
- kind: translation
  direction_deg: 158.271
  chromosome:
  - 7b2463577d4c0a9c0eee1ee74f447e
  dx_mm: -12.458781780367048
  dy_mm: 4.965329234315075
  yaw_deg: 0.5834097294470215
  fitness: 22.357796332313793
  from_initial:
    dx_mm: -10.68183119413294
    dy_mm: 5.375663991620387
    yaw_deg: 0.6222001961027448
  swing_mm: 36.06842566896391
- kind: translation
  direction_deg: 126.941
  chromosome:
  - 28829a1a94fb10d61d2b10108c3dfd
  - f0aa9503f149f65e8787b1e2a3db8c
  dx_mm: -13.382814091531436
  dy_mm: 17.797653561443116
  yaw_deg: 1.8456663698499014
  fitness: 67.40680095152378
  from_initial:
    dx_mm: -13.953646709518274
    dy_mm: 20.8796024254669
    yaw_deg: 2.304689979006046
  swing_mm: 66.07671101859523
- kind: translation
  direction_deg: 246.302
  chromosome:
  - 0aa701b33d822596a871680c0dfa9d
  - e0a601b93da626949c7c3d97297aad
  dx_mm: -11.866047883006406
  dy_mm: -27.0346205359984
  yaw_deg: 2.9460501640129597
  fitness: 21.760050907530836
  from_initial:
    dx_mm: -12.732758184374461
    dy_mm: -26.913716440128923
    yaw_deg: 3.240439919026871
  swing_mm: 20.40311311973332
- kind: translation
  direction_deg: 225.139
  chromosome:
  - 302b9b7f09af7fb3f4d822c0d41f06
  - 9085a7134b80b7048370e01ea944c3
  - 65eb0ba1f88c29fa3bab20fc693126
  dx_mm: -11.037322293532092
  dy_mm: -11.090995165420694
  yaw_deg: 3.3536828972258714
  fitness: 25.424792338756465
  from_initial:
    dx_mm: -8.021882631432783
    dy_mm: -1.5563838240021906
    yaw_deg: 4.847548680671913
  swing_mm: 23.137802570089704
- kind: translation
  direction_deg: 180.774
  chromosome:
  - 9e7b87a48d3345ad5066f19981d116
  - 980db45106a03b8faad1fde13a389c
  dx_mm: -11.247255046237344
  dy_mm: -0.15186327416502332
  yaw_deg: -7.6915379164173885
  fitness: 26.93799339341567
  from_initial:
    dx_mm: -8.812182104834907
    dy_mm: 8.835122060577591
    yaw_deg: -4.374488177587127
  swing_mm: 24.844015777980566
- kind: translation
  direction_deg: 174.808
  chromosome:
  - 956d6d168a2dd8425b5b585de94d76
  dx_mm: -11.593135528484993
  dy_mm: 1.0534647674472093
  yaw_deg: 1.2792431635795594
  fitness: 3.108154566851029
  from_initial:
    dx_mm: -11.914781017703618
    dy_mm: 1.2669140830882126
    yaw_deg: 1.219272731463748
  swing_mm: 2.7262192234434
- kind: translation
  direction_deg: 165.915
  chromosome:
  - 83dbacf0aa9503e1c9f66e8787b1e6
  dx_mm: -11.128004302603486
  dy_mm: 2.791979970514544
  yaw_deg: 0.08795299346464419
  fitness: 9.101690980552162
  from_initial:
    dx_mm: -10.517244025987159
    dy_mm: 2.088287001950166
    yaw_deg: 0.17384069931751683
  swing_mm: 8.2442819707147
- kind: translation
  direction_deg: 138.847
  chromosome:
  - f371c6795854e24503ef708d947060
  dx_mm: -11.566120834663696
  dy_mm: 10.108692354567983
  yaw_deg: -7.103314246217215
  fitness: 5.382199048279681
  from_initial:
    dx_mm: -11.244665107273056
    dy_mm: 9.427250982875401
    yaw_deg: -6.89117266332951
  swing_mm: 7.015078869334417
- kind: translation
  direction_deg: 248.267
  chromosome:
  - 33db32bea7eee838e0c3965d5eab51
  - f26b3e97b0fd5f8027001080ce9fbd
  dx_mm: -9.85039052575701
  dy_mm: -24.711214529777234
  yaw_deg: 3.980056009226564
  fitness: 31.491892493049214
  from_initial:
    dx_mm: -12.787780155963537
    dy_mm: -39.99939204603095
    yaw_deg: -1.8496851620792047
  swing_mm: 33.45143621156008
- kind: translation
  direction_deg: 246.817
  chromosome:
  - 87b1e283cda9f0aa8603e129f66f96
  dx_mm: -8.261182792497745
  dy_mm: -19.290609511648164
  yaw_deg: 3.165537409016983
  fitness: 8.000057059873802
  from_initial:
    dx_mm: -8.291271307104838
    dy_mm: -20.492535924428033
    yaw_deg: 3.175793497712879
  swing_mm: 12.47348671180044
- kind: translation
  direction_deg: 236.225
  chromosome:
  - 86b0adb2def8f0aa9001e27dfe1ee2
  dx_mm: -8.710178005682007
  dy_mm: -13.023160141824542
  yaw_deg: 3.8227923497722895
  fitness: 22.65178138885626
  from_initial:
    dx_mm: -9.846203378881496
    dy_mm: -15.643773990689374
    yaw_deg: 1.3041157299628263
  swing_mm: 27.314379018123084
- kind: translation
  direction_deg: 215.883
  chromosome:
  - fc60ae2ebc29627294e13ae56d2bbd
  dx_mm: -8.07892447124132
  dy_mm: -5.844533209512981
  yaw_deg: 1.7742224468545302
  fitness: 6.971791597248651
  from_initial:
    dx_mm: -8.24005373951871
    dy_mm: -5.762542580961574
    yaw_deg: 1.8540444016530846
  swing_mm: 10.166114382039124
- kind: translation
  direction_deg: 198.635
  chromosome:
  - 84db9cf0bb8105e118e563f18885b1
  dx_mm: -9.788618323454973
  dy_mm: -3.3008118345438446
  yaw_deg: 1.7553436550490273
  fitness: 3.7648419641892885
  from_initial:
    dx_mm: -9.476839783372833
    dy_mm: -3.2772765396749346
    yaw_deg: 1.8880340878756672
  swing_mm: 6.26500937082102
- kind: translation
  direction_deg: 185.434
  chromosome:
  - 0f448d8c2454877a3e2c9b3efe0797
  dx_mm: -8.232111635541187
  dy_mm: -0.7831500410164675
  yaw_deg: -1.179685133999023
  fitness: 13.476203472679577
  from_initial:
    dx_mm: -9.300012875428685
    dy_mm: -2.1409293818810435
    yaw_deg: -1.9096986406710752
  swing_mm: 13.381773581134206
- kind: translation
  direction_deg: 157.02
  chromosome:
  - be2b5c7603a9fc9d6e2c79ca5d6f99
  dx_mm: -8.939116415547655
  dy_mm: 3.790802132822242
  yaw_deg: -0.5878401929413706
  fitness: 12.024058218252721
  from_initial:
    dx_mm: -9.121040412265243
    dy_mm: 3.862411685438713
    yaw_deg: -0.766303187084354
  swing_mm: 11.95123907109587
- kind: translation
  direction_deg: 153.253
  chromosome:
  - 497efac84f4b2a42ea3e82ab148573
  - 5c9c4c3cdeda3842ea9083ab40e66f
  dx_mm: -8.608101237308098
  dy_mm: 4.338245428017001
  yaw_deg: -12.837530485154243
  fitness: 10.961579696339289
  from_initial:
    dx_mm: -12.88914200688971
    dy_mm: 8.548424196955253
    yaw_deg: -12.265529125781574
  swing_mm: 31.420282718606835
- kind: translation
  direction_deg: 147.585
  chromosome:
  - 2c89cb5d6f4c02940aee7ee74f447e
  dx_mm: -9.977996896355313
  dy_mm: 6.335974752967651
  yaw_deg: 0.16525696639289772
  fitness: 25.25207684280156
  from_initial:
    dx_mm: -9.7481186853838
    dy_mm: 7.304975578142375
    yaw_deg: 0.6747177678147671
  swing_mm: 28.547961736047405
- kind: translation
  direction_deg: 133.21
  chromosome:
  - f370c6795854e24d04ef708d947060
  dx_mm: -9.194550805708912
  dy_mm: 9.78778002021118
  yaw_deg: -4.995898075054743
  fitness: 8.534602325545995
  from_initial:
    dx_mm: -10.650685680049273
    dy_mm: 9.638463615723568
    yaw_deg: -5.722642366529336
  swing_mm: 8.085438174870067
- kind: translation
  direction_deg: 125.196
  chromosome:
  - 7a2f9b12927ffc1ee50f556b5c2183
  dx_mm: -9.808044068480843
  dy_mm: 13.905900683411419
  yaw_deg: 0.20082416167647427
  fitness: 19.35091246693228
  from_initial:
    dx_mm: -9.766752974079596
    dy_mm: 14.682422361153488
    yaw_deg: -0.3763134966299039
  swing_mm: 21.026715227085027
- kind: translation
  direction_deg: 117.461
  chromosome:
  - 784e1d099071ec1ed60f545b7a2576
  dx_mm: -9.276382365397872
  dy_mm: 17.849709530641793
  yaw_deg: -1.4862225940525318
  fitness: 11.018367611007458
  from_initial:
    dx_mm: -9.401321499468013
    dy_mm: 17.926970680608793
    yaw_deg: -1.5755845856005772
  swing_mm: 13.554674992992723
- kind: translation
  direction_deg: 256.252
  chromosome:
  - 748eae8ddbbb146018d365b28885c1
  - fa0e2d24d1c39c487abf8ba891403b
  dx_mm: -7.057745782542788
  dy_mm: -28.846898657000995
  yaw_deg: 0.3495614933509906
  fitness: 17.36103468370042
  from_initial:
    dx_mm: -7.023147537793919
    dy_mm: -31.378823338810335
    yaw_deg: -0.009639816235307313
  swing_mm: 19.97843524399509
- kind: translation
  direction_deg: 250.393
  chromosome:
  - 87b1e283cb9df0ab8301e119f66e87
  dx_mm: -7.3181601413932125
  dy_mm: -20.543928753920817
  yaw_deg: 6.455121520046876
  fitness: 8.993130828346528
  from_initial:
    dx_mm: -6.430772003693591
    dy_mm: -20.7382352232748
    yaw_deg: 6.829349746655627
  swing_mm: 12.921908984661576
- kind: translation
  direction_deg: 248.081
  chromosome:
  - 87b1e183dbdcf0aa8403e129f46e97
  dx_mm: -7.010142267831576
  dy_mm: -17.42190872830161
  yaw_deg: 3.167699331788582
  fitness: 8.435075481567539
  from_initial:
    dx_mm: -6.896440563707594
    dy_mm: -17.44842117159529
    yaw_deg: 3.449685176321078
  swing_mm: 12.972567331381743
- kind: translation
  direction_deg: 237.404
  chromosome:
  - fe54b05274c05038c48802f633ab42
  dx_mm: -6.6242481118287975
  dy_mm: -10.359742540814382
  yaw_deg: 0.9799970792780183
  fitness: 33.68844095600885
  from_initial:
    dx_mm: -5.281327697686099
    dy_mm: -17.02395092537652
    yaw_deg: -1.157164657816903
  swing_mm: 32.75196592236413
- kind: translation
  direction_deg: 236.06
  chromosome:
  - 564b5c9833baa637a9191703e9f86d
  dx_mm: -6.526400108956274
  dy_mm: -9.697681909242455
  yaw_deg: -2.8353557721988754
  fitness: 7.38844679350718
  from_initial:
    dx_mm: -6.6278555102932
    dy_mm: -26.97932684221017
    yaw_deg: -4.931748361439128
  swing_mm: 19.012000688365255
- kind: translation
  direction_deg: 219.042
  chromosome:
  - 574d5c9913b2a637a9191703e9f86d
  dx_mm: -6.999689831744174
  dy_mm: -5.676648964036174
  yaw_deg: -3.4708784428623884
  fitness: 14.792198535604244
  from_initial:
    dx_mm: -5.490969607472703
    dy_mm: -21.60680502909993
    yaw_deg: -5.651443991462071
  swing_mm: 24.952795295035862
- kind: translation
  direction_deg: 209.585
  chromosome:
  - fe418a2eab49647294f03bc16d3bbb
  dx_mm: -6.771008449314342
  dy_mm: -3.844079202907538
  yaw_deg: 0.9864231476162248
  fitness: 4.336488518667283
  from_initial:
    dx_mm: -6.9978801819650185
    dy_mm: -3.781950086201801
    yaw_deg: 0.9314049366987961
  swing_mm: 16.561197448224394
- kind: translation
  direction_deg: 182.465
  chromosome:
  - 7c2462784d0c0a9168fc0ed60f578a
  dx_mm: -7.192603641810553
  dy_mm: -0.30959271219385254
  yaw_deg: 0.3033065195952783
  fitness: 4.032657105613183
  from_initial:
    dx_mm: -5.2207565271482
    dy_mm: -0.30774280644425356
    yaw_deg: 0.5340095350810417
  swing_mm: 4.340212821960189
- kind: translation
  direction_deg: 170.991
  chromosome:
  - be2b5c7603a8dc9d4d3c89c95d6e97
  dx_mm: -7.046579937289045
  dy_mm: 1.1171766685642608
  yaw_deg: 0.6250375244247377
  fitness: 17.986646871913706
  from_initial:
    dx_mm: -7.24181214472496
    dy_mm: 1.9131312611340765
    yaw_deg: 0.7124219757793162
  swing_mm: 17.443141523377008
- kind: translation
  direction_deg: 162.492
  chromosome:
  - be295c7603a9fc9d6e2c79ca5c6f99
  dx_mm: -7.501373926502074
  dy_mm: 2.366344270304181
  yaw_deg: -1.1895486935460546
  fitness: 11.678185798273383
  from_initial:
    dx_mm: -7.653531896205494
    dy_mm: 2.5234710529401427
    yaw_deg: -1.301215040880457
  swing_mm: 11.643763564027426
- kind: translation
  direction_deg: 117.839
  chromosome:
  - 7a2f9b12917ffc1ee50f556b5c2183
  dx_mm: -7.826627391226204
  dy_mm: 14.819875880577754
  yaw_deg: -0.0026928095393663892
  fitness: 16.67748151449176
  from_initial:
    dx_mm: -8.024207918489033
    dy_mm: 15.325593801083548
    yaw_deg: -0.49494498230753126
  swing_mm: 20.77826519138294
- kind: translation
  direction_deg: 108.389
  chromosome:
  - 784e1d099069fc0ed60f55597c3256
  dx_mm: -7.006338544171864
  dy_mm: 21.075743208185635
  yaw_deg: -3.9201681931737085
  fitness: 5.5313861879052295
  from_initial:
    dx_mm: -7.159796296179366
    dy_mm: 23.290433780295107
    yaw_deg: -3.641570169796416
  swing_mm: 12.215313665686242
- kind: translation
  direction_deg: 101.816
  chromosome:
  - 07c48d7c3453f77a3c1b8a4dfe1fef
  - 82455c053cece3fe9da9b271cee448
  dx_mm: -7.697288642615623
  dy_mm: 36.792219761582885
  yaw_deg: 0.49999920167123413
  fitness: 32.6032451962705
  from_initial:
    dx_mm: -9.198664245432333
    dy_mm: 36.006621679443725
    yaw_deg: -0.4682948548510359
  swing_mm: 39.76700050457182
- kind: translation
  direction_deg: 257.866
  chromosome:
  - 8885b184db9cf0bb8111e11af563f2
  dx_mm: -5.333454382239841
  dy_mm: -24.806950031296033
  yaw_deg: 5.924247765126496
  fitness: 4.860905991962983
  from_initial:
    dx_mm: -4.66437364393266
    dy_mm: -24.965856706013806
    yaw_deg: 6.007333979719377
  swing_mm: 5.2049380498959446
- kind: translation
  direction_deg: 254.147
  chromosome:
  - 7c31e382da8cf0aa9503f049f66e87
  dx_mm: -5.462856642227775
  dy_mm: -19.237251713705714
  yaw_deg: 2.9773324053198316
  fitness: 2.962418502047826
  from_initial:
    dx_mm: -5.626882024572561
    dy_mm: -19.75447546416559
    yaw_deg: 2.4531220131597644
  swing_mm: 14.527459929562282
- kind: translation
  direction_deg: 242.618
  chromosome:
  - 85c6b086cffef0bad403e118f6ebf5
  dx_mm: -5.507815608785445
  dy_mm: -10.63365998653843
  yaw_deg: 4.492269810547473
  fitness: 23.07174818072069
  from_initial:
    dx_mm: -10.534803344465697
    dy_mm: -20.14476527979371
    yaw_deg: 1.3297343219675648
  swing_mm: 30.82539882538944
- kind: translation
  direction_deg: 231.632
  chromosome:
  - 839bacf0aa9503e1c9f66e86082877
  dx_mm: -5.025833300713944
  dy_mm: -6.348213594012969
  yaw_deg: -1.849878788225658
  fitness: 12.432330251275495
  from_initial:
    dx_mm: -6.565117870863785
    dy_mm: -7.917879974445685
    yaw_deg: -2.0478990008325937
  swing_mm: 10.531922164799886
- kind: translation
  direction_deg: 231.836
  chromosome:
  - 564b5cb833baa637a9191713e9f86d
  dx_mm: -4.607704806560345
  dy_mm: -5.862835216399327
  yaw_deg: -2.5370703542546185
  fitness: 12.78687412354727
  from_initial:
    dx_mm: -8.276378148375509
    dy_mm: -19.64098273521808
    yaw_deg: -4.943178174353398
  swing_mm: 19.943280570517953
- kind: translation
  direction_deg: 219.549
  chromosome:
  - fe418a2eab49647294f03bc16d3b67
  dx_mm: -4.719021528209639
  dy_mm: -3.8967981771048468
  yaw_deg: 1.1274933955704445
  fitness: 7.477755581446728
  from_initial:
    dx_mm: -4.770818634047467
    dy_mm: -3.670690664628264
    yaw_deg: 1.1981260205271276
  swing_mm: 15.40401094093934
- kind: translation
  direction_deg: 144.884
  chromosome:
  - 784e1d099073ec1e560f545b7a2576
  dx_mm: -4.287953642480863
  dy_mm: 3.0154298309113754
  yaw_deg: -0.36199577019788753
  fitness: 18.62220694244436
  from_initial:
    dx_mm: -5.948720995667753
    dy_mm: 3.7286367109733787
    yaw_deg: -0.16988059976698958
  swing_mm: 16.89113744975398
- kind: translation
  direction_deg: 144.895
  chromosome:
  - 7ca462785d0c4a9168fc0ed60f578a
  dx_mm: -5.775084631134704
  dy_mm: 4.059506430935157
  yaw_deg: -1.5784865540164104
  fitness: 4.444956829543235
  from_initial:
    dx_mm: -6.094556768835038
    dy_mm: 4.466449601419208
    yaw_deg: -1.3773708321798592
  swing_mm: 4.1422102767862246
- kind: translation
  direction_deg: 120.272
  chromosome:
  - ea4a82c52bc51f8ea07306e2082877
  dx_mm: -4.551416346042097
  dy_mm: 7.797470620327465
  yaw_deg: 0.17668335919862674
  fitness: 27.018619382261107
  from_initial:
    dx_mm: -5.009910922731853
    dy_mm: 7.833560377366203
    yaw_deg: 0.24335355916156023
  swing_mm: 31.66918194265292
- kind: translation
  direction_deg: 98.922
  chromosome:
  - 39f263491a925424c00a7697ea8874
  dx_mm: -4.128242512385002
  dy_mm: 26.295619514937517
  yaw_deg: -1.4971087483423067
  fitness: 30.154738118109965
  from_initial:
    dx_mm: -6.092143595342653
    dy_mm: 21.228517434589158
    yaw_deg: -2.699858718097477
  swing_mm: 36.29008788188638
- kind: translation
  direction_deg: 263.085
  chromosome:
  - 8c85b184db9cf0bb8111e11af463f2
  dx_mm: -3.3831753112368737
  dy_mm: -27.895071808878207
  yaw_deg: 6.142796273836513
  fitness: 6.873260500382382
  from_initial:
    dx_mm: -2.73378142782816
    dy_mm: -27.731296942761144
    yaw_deg: 6.35494039663298
  swing_mm: 6.256800622969073
- kind: translation
  direction_deg: 261.466
  chromosome:
  - 8885b184db9cf0bb8111e11af463f2
  dx_mm: -3.835310439015866
  dy_mm: -25.56028486311679
  yaw_deg: 6.296954647061792
  fitness: 4.404290704379462
  from_initial:
    dx_mm: -3.1825665916313537
    dy_mm: -25.632923126522115
    yaw_deg: 6.478226389671015
  swing_mm: 4.1004561433973565
- kind: translation
  direction_deg: 258.32
  chromosome:
  - 5b885467cd148bb362160796e5f9fc
  dx_mm: -3.670064069780527
  dy_mm: -17.75387248795289
  yaw_deg: 1.5003111005565994
  fitness: 13.352169035753283
  from_initial:
    dx_mm: -10.209673810634648
    dy_mm: -25.869655105936037
    yaw_deg: -2.265260039563899
  swing_mm: 14.837361936667568
- kind: translation
  direction_deg: 250.853
  chromosome:
  - 7c31e3825a8df0aa9503f049f66e87
  dx_mm: -3.9711790028440888
  dy_mm: -11.437587806593363
  yaw_deg: 1.4962525181104676
  fitness: 6.8899832844412465
  from_initial:
    dx_mm: -4.026477025263114
    dy_mm: -11.640707532235373
    yaw_deg: 1.0588938094649298
  swing_mm: 25.353767648580394
- kind: translation
  direction_deg: 245.509
  chromosome:
  - 059670f6a398aea99da073c438d804
  dx_mm: -3.245525981077651
  dy_mm: -7.12474126596762
  yaw_deg: 1.4072210061524526
  fitness: 35.95189632233624
  from_initial:
    dx_mm: -6.819183823504134
    dy_mm: -9.026395800912535
    yaw_deg: 2.6448692672428042
  swing_mm: 33.45430621658743
- kind: translation
  direction_deg: 124.122
  chromosome:
  - 0376984b450a9644426f558eb55421
  dx_mm: -2.842309461455875
  dy_mm: 4.194608487830077
  yaw_deg: -2.298309673162932
  fitness: 14.659172238092445
  from_initial:
    dx_mm: -1.9525676695222771
    dy_mm: 3.9247499449495344
    yaw_deg: -2.1062193356496213
  swing_mm: 16.223563616448498
- kind: translation
  direction_deg: 111.919
  chromosome:
  - 159a25d74159db687ded5d27956d0f
  dx_mm: -2.655197997542814
  dy_mm: 6.598613377862812
  yaw_deg: -2.8235698367478346
  fitness: 13.838286822306513
  from_initial:
    dx_mm: -3.1808694171151615
    dy_mm: 5.558826361038911
    yaw_deg: -2.9056229681222074
  swing_mm: 31.235629971421627
- kind: translation
  direction_deg: 104.918
  chromosome:
  - 883e3c099268dd0cb50f557d7c3364
  dx_mm: -2.682326616488396
  dy_mm: 10.068061014066654
  yaw_deg: -0.7643998476767055
  fitness: 1.574400627879125
  from_initial:
    dx_mm: -2.725482153225003
    dy_mm: 9.236432143436916
    yaw_deg: -0.8891304820715906
  swing_mm: 12.009065671248338
- kind: translation
  direction_deg: 97.998
  chromosome:
  - 90a9736bb92eb4bee6fc89475aabce
  dx_mm: -2.0784582511010226
  dy_mm: 14.793015447081375
  yaw_deg: -2.041743576022
  fitness: 5.444845953666487
  from_initial:
    dx_mm: -2.439260497026491
    dy_mm: 14.41116257910153
    yaw_deg: -2.1910301662230185
  swing_mm: 5.123710834608155
- kind: translation
  direction_deg: 98.535
  chromosome:
  - 784e1d099071ec1ed60f545b7c2566
  dx_mm: -2.8977826062979912
  dy_mm: 19.308727789936263
  yaw_deg: -4.066166693377007
  fitness: 2.4139768029757533
  from_initial:
    dx_mm: -3.147252053224846
    dy_mm: 19.251511009976607
    yaw_deg: -3.9681921496557755
  swing_mm: 13.398419868133573
- kind: translation
  direction_deg: 96.332
  chromosome:
  - a477b91a0603e9f86d74489d9832fa
  dx_mm: -3.133888469451616
  dy_mm: 28.242922317721053
  yaw_deg: -3.5947053598227034
  fitness: 12.259547424254292
  from_initial:
    dx_mm: -8.456213087800656
    dy_mm: 40.52197530512631
    yaw_deg: -0.5818602040790316
  swing_mm: 11.97607884323048
- kind: translation
  direction_deg: 266.633
  chromosome:
  - 85b1e383cb9df0aa8421e12af66f67
  dx_mm: -1.0128551176448792
  dy_mm: -17.215440382281223
  yaw_deg: 3.9854789445539573
  fitness: 3.0362368108387807
  from_initial:
    dx_mm: -0.8963852388647084
    dy_mm: -17.608307403727558
    yaw_deg: 3.802091530535141
  swing_mm: 8.98631655343709
- kind: translation
  direction_deg: 269.775
  chromosome:
  - fe54b04c3dbe4b2e5cd75c2d3a87be
  - 3314b04c3dbe4b2e5cd75c2d3a87be
  - 33124173648050386488027633a942
  dx_mm: -0.05646529532315364
  dy_mm: -14.38423932233226
  yaw_deg: 1.1958295199545583
  fitness: 20.607227016358483
  from_initial:
    dx_mm: -2.601472518257834
    dy_mm: -14.786022905076472
    yaw_deg: 1.451920394066584
  swing_mm: 17.63169725835684
- kind: translation
  direction_deg: 267.893
  chromosome:
  - 235f008bf32e2b2ad7d34d5a7a6735
  - 451bc08aa23fc75a96c31ea93a6717
  dx_mm: -0.42610627083594466
  dy_mm: -11.58269757929673
  yaw_deg: 12.071236264859216
  fitness: 19.04612366394379
  from_initial:
    dx_mm: -1.63623259844979
    dy_mm: -12.361926725390648
    yaw_deg: 11.657634592376006
  swing_mm: 17.11944692316292
- kind: translation
  direction_deg: 263.207
  chromosome:
  - e94d76958d6d168a21d8425b5b587e
  dx_mm: -0.9379176773990698
  dy_mm: -7.874296342024035
  yaw_deg: 2.4786732354209784
  fitness: 6.360110926296626
  from_initial:
    dx_mm: -0.86137030727826
    dy_mm: -7.921231917740867
    yaw_deg: 2.151807560875714
  swing_mm: 5.960160405331895
- kind: translation
  direction_deg: 255.138
  chromosome:
  - 091c67fa698fc727fb1f8c3a735642
  dx_mm: -1.3261018162875065
  dy_mm: -4.9971040495916
  yaw_deg: -3.0360841523405355
  fitness: 34.96315257146626
  from_initial:
    dx_mm: -1.8508880713248412
    dy_mm: -4.865712676051446
    yaw_deg: -3.2637257671130104
  swing_mm: 34.71395354554502
- kind: translation
  direction_deg: 90.204
  chromosome:
  - 487208d55d4a58fdf9f6e6b8e98e03
  dx_mm: -0.033806094704423195
  dy_mm: 9.511725187751665
  yaw_deg: -0.22916951912895436
  fitness: 54.786433506087135
  from_initial:
    dx_mm: 1.0022357921923633
    dy_mm: 6.960744802852385
    yaw_deg: -0.6582990814599557
  swing_mm: 52.167450268244025
- kind: translation
  direction_deg: 94.328
  chromosome:
  - f374c6795754e24d04ef748d947060
  dx_mm: -0.782899734094836
  dy_mm: 10.34389456725063
  yaw_deg: -3.2365734824681063
  fitness: 12.110640608130122
  from_initial:
    dx_mm: 3.0350321247414738
    dy_mm: 8.636566576179574
    yaw_deg: -1.5658007368930877
  swing_mm: 11.255966127122198
- kind: translation
  direction_deg: 93.241
  chromosome:
  - c1e2404bf98179253140ba59f99d47
  dx_mm: -1.3421152003145118
  dy_mm: 23.698312490996322
  yaw_deg: -1.342579389721744
  fitness: 14.220745558357816
  from_initial:
    dx_mm: -2.5787189382299016
    dy_mm: 17.53039152558909
    yaw_deg: -2.910523316130738
  swing_mm: 35.674203621407365
- kind: translation
  direction_deg: 91.556
  chromosome:
  - c376362362b289fc5741d4a3a29168
  dx_mm: -0.8254403986811083
  dy_mm: 30.392250922145127
  yaw_deg: -0.1616081721512053
  fitness: 8.928929723698129
  from_initial:
    dx_mm: -3.046141275025325
    dy_mm: 31.51650111783068
    yaw_deg: 0.586059016808752
  swing_mm: 18.590297973937314
- kind: translation
  direction_deg: 270.46
  chromosome:
  - 2dfb395d6d87be2d4c880399feb537
  dx_mm: 0.26956908202002305
  dy_mm: -33.61094705555925
  yaw_deg: 1.7453478076883209
  fitness: 16.28342395437308
  from_initial:
    dx_mm: -3.690029569449022
    dy_mm: -50.05225667506392
    yaw_deg: -2.041263233166085
  swing_mm: 21.80506624916069
- kind: translation
  direction_deg: 271.283
  chromosome:
  - 8885b184db9cf0bb8111e11ad563f2
  dx_mm: 0.4603202936129076
  dy_mm: -20.54758375078294
  yaw_deg: 7.818463062010984
  fitness: 4.504430078234182
  from_initial:
    dx_mm: 1.1332498544010945
    dy_mm: -20.826612636352856
    yaw_deg: 7.843373083167453
  swing_mm: 4.223228815144307
- kind: translation
  direction_deg: 275.55
  chromosome:
  - 8885b184db9cf0bf8111e11ad563f2
  dx_mm: 1.7819418827658247
  dy_mm: -18.338912930740527
  yaw_deg: 7.395136952047011
  fitness: 6.169457942570354
  from_initial:
    dx_mm: 1.7289227161329936
    dy_mm: -18.27479585611864
    yaw_deg: 7.256805388542479
  swing_mm: 5.5982136761549555
- kind: translation
  direction_deg: 275.395
  chromosome:
  - 080199fcad3f2c3bd07d6da7be2b8d
  dx_mm: 1.3262638158897038
  dy_mm: -14.042766144146213
  yaw_deg: 1.1025393472113745
  fitness: 13.142891480732361
  from_initial:
    dx_mm: 7.90333390268843
    dy_mm: 2.94746779330683
    yaw_deg: 4.139556947441405
  swing_mm: 22.846021831658845
- kind: translation
  direction_deg: 273.319
  chromosome:
  - 080199fcad3f2c3bd07d6fa7be2b8c
  dx_mm: 0.7871492644700175
  dy_mm: -13.573823809792094
  yaw_deg: 1.7065670342532797
  fitness: 13.631421098603857
  from_initial:
    dx_mm: 8.84277577516768
    dy_mm: 4.939877255865872
    yaw_deg: 4.313507874055401
  swing_mm: 25.392720839025742
- kind: translation
  direction_deg: 274.464
  chromosome:
  - f08a8403d129f66f8787a1e283cb9c
  dx_mm: 0.6508159272193892
  dy_mm: -8.33676329468037
  yaw_deg: -0.3868308646348917
  fitness: 3.512524543321798
  from_initial:
    dx_mm: -1.6669691611808153
    dy_mm: 3.627076815846842
    yaw_deg: 2.5077544257677538
  swing_mm: 12.67981257108775
- kind: translation
  direction_deg: 275.437
  chromosome:
  - f08a8403d129f66f8787b1e283cb9c
  dx_mm: 0.5896279141720202
  dy_mm: -6.195113093435449
  yaw_deg: -0.4557836976020855
  fitness: 3.756603131499499
  from_initial:
    dx_mm: -0.5719831803341275
    dy_mm: 2.940891025726894
    yaw_deg: 1.1890199552752918
  swing_mm: 15.635304229012139
- kind: translation
  direction_deg: 74.687
  chromosome:
  - 0f557b7c2463784e1e0b9068fc1dd6
  dx_mm: 1.6424241839463254
  dy_mm: 5.998279633477324
  yaw_deg: 0.7688570487302264
  fitness: 3.012546634449598
  from_initial:
    dx_mm: 0.3949269729078925
    dy_mm: 1.9154521657387664
    yaw_deg: -0.7847400130503241
  swing_mm: 20.23848691411441
- kind: translation
  direction_deg: 77.169
  chromosome:
  - fd0ee50f547a7c3462694e1e09a178
  dx_mm: 1.6258442536081072
  dy_mm: 7.1384567912970205
  yaw_deg: 1.5722035468265898
  fitness: 5.586251056320956
  from_initial:
    dx_mm: 0.902924101469219
    dy_mm: 6.711884712954365
    yaw_deg: 1.6225588528810189
  swing_mm: 11.002818318657665
- kind: translation
  direction_deg: 79.134
  chromosome:
  - 0f5d7c7c3472774e1d099088ec1eb6
  dx_mm: 1.7125854210775207
  dy_mm: 8.921767028521339
  yaw_deg: 0.9013958330406175
  fitness: 3.3677188827534077
  from_initial:
    dx_mm: 1.964304561254421
    dy_mm: 10.60366445053225
    yaw_deg: 1.1671419992029648
  swing_mm: 22.25989848329236
- kind: translation
  direction_deg: 81.107
  chromosome:
  - f0aa9001e13df54d828690adb2def8
  dx_mm: 1.642626670576632
  dy_mm: 10.498442997263552
  yaw_deg: 0.35100025473465823
  fitness: 9.960945725447496
  from_initial:
    dx_mm: 1.7936534386999063
    dy_mm: 37.09684765003567
    yaw_deg: 4.354951762919538
  swing_mm: 23.091675735987767
- kind: translation
  direction_deg: 88.307
  chromosome:
  - 0f557c7c3453684e1c099068fc1ed6
  dx_mm: 0.38968526147977867
  dy_mm: 13.183176777922103
  yaw_deg: 0.8755633961871631
  fitness: 9.275852314606245
  from_initial:
    dx_mm: -1.0977748037552015
    dy_mm: 3.3227312875654973
    yaw_deg: -1.4357425533563175
  swing_mm: 25.107490168861137
- kind: translation
  direction_deg: 89.981
  chromosome:
  - 01ab4fc5784128a3d2b4d1a3b3c241
  - cceb4fc5784128a3d2b4d1a3b3c241
  - ccedbecc56bd77fd89afc79b8c9b7f
  dx_mm: 0.004848782480393554
  dy_mm: 14.299602242152005
  yaw_deg: -0.9316083299827125
  fitness: 20.70317182405335
  from_initial:
    dx_mm: -2.6014725206522855
    dy_mm: 14.786022887494825
    yaw_deg: -1.4519203992136622
  swing_mm: 17.669141635754432
- kind: translation
  direction_deg: 87.917
  chromosome:
  - d277360362b399fc6841d5a2929026
  dx_mm: 0.8875560134537335
  dy_mm: 24.404927266517625
  yaw_deg: 2.168291633024776
  fitness: 8.03946209579323
  from_initial:
    dx_mm: -3.193067585098301
    dy_mm: 35.58974621926264
    yaw_deg: 4.699899282960724
  swing_mm: 31.44836428270215
- kind: translation
  direction_deg: 89.192
  chromosome:
  - d277360362b399fc6841d5a2929066
  dx_mm: 0.398726226913824
  dy_mm: 28.281145388307742
  yaw_deg: 2.429094986193591
  fitness: 8.796704060045794
  from_initial:
    dx_mm: -4.5108546444463915
    dy_mm: 39.304335563590236
    yaw_deg: 4.874097196470259
  swing_mm: 26.10549510458219
- kind: translation
  direction_deg: 87.918
  chromosome:
  - d277360362b399fc6841d4a2929066
  dx_mm: 1.1109717500197411
  dy_mm: 30.55774535666187
  yaw_deg: 1.6197898088934493
  fitness: 9.239446506671444
  from_initial:
    dx_mm: 0.6689967741482207
    dy_mm: 44.48510561195387
    yaw_deg: 2.4541170053785666
  swing_mm: 27.554148580827363
- kind: translation
  direction_deg: 275.925
  chromosome:
  - 2c89cb5d6fb8be3b7c8603a7fc9d3c
  dx_mm: 3.870746632485213
  dy_mm: -37.29798506676121
  yaw_deg: 2.36280333752363
  fitness: 11.83214482569327
  from_initial:
    dx_mm: -0.3160190966878186
    dy_mm: -42.842863879416925
    yaw_deg: 0.7929714057372612
  swing_mm: 23.821593685724757
- kind: translation
  direction_deg: 279.27
  chromosome:
  - 467eeb2387d3e5f7566cdad082cd60
  dx_mm: 2.4745164666040846
  dy_mm: -15.16070293287437
  yaw_deg: 5.025961398553258
  fitness: 9.297143656795203
  from_initial:
    dx_mm: 1.4430142190394202
    dy_mm: -14.07700173387831
    yaw_deg: 5.385557573058326
  swing_mm: 53.35303045676075
- kind: translation
  direction_deg: 283.16
  chromosome:
  - f0ab8503f10af65e8788b1e184cb9f
  dx_mm: 2.504208332641851
  dy_mm: -10.710575670849224
  yaw_deg: -1.080920239081573
  fitness: 2.798948001506301
  from_initial:
    dx_mm: 0.20227054873699388
    dy_mm: 0.2933674185626607
    yaw_deg: 1.0755897642068417
  swing_mm: 20.159064924199562
- kind: translation
  direction_deg: 285.957
  chromosome:
  - f0ab8503f11af65e8788b1e184cb9f
  dx_mm: 2.4759081996750343
  dy_mm: -8.659160205963115
  yaw_deg: -0.656356858826805
  fitness: 2.9669435333800926
  from_initial:
    dx_mm: 1.6983794264650525
    dy_mm: -3.2060260836301775
    yaw_deg: 0.6897617644186844
  swing_mm: 21.326040828964857
- kind: translation
  direction_deg: 292.857
  chromosome:
  - f0ab8503f11af65f8788b1e184cb9f
  dx_mm: 3.0920096910137045
  dy_mm: -7.335264215915394
  yaw_deg: -0.7468083371616083
  fitness: 4.666398474024238
  from_initial:
    dx_mm: 1.708895671790309
    dy_mm: -0.6821613544548425
    yaw_deg: 0.8701481107952609
  swing_mm: 22.359400843196536
- kind: translation
  direction_deg: 66.257
  chromosome:
  - fd1ed60f557b7c3462784e1d0b9078
  dx_mm: 2.363301603120574
  dy_mm: 5.372904642117296
  yaw_deg: 1.3194852737216678
  fitness: 8.028674580810577
  from_initial:
    dx_mm: 1.6112529029265237
    dy_mm: 5.1267671594756665
    yaw_deg: 1.2049184014955208
  swing_mm: 11.347895569757927
- kind: translation
  direction_deg: 62.122
  chromosome:
  - fc1ed60f557c7c3453684e1c099068
  dx_mm: 3.47228428172639
  dy_mm: 6.563964012027246
  yaw_deg: 1.567509925862224
  fitness: 4.677614004586804
  from_initial:
    dx_mm: 2.879585298608064
    dy_mm: 6.201076609566839
    yaw_deg: 1.506389505239288
  swing_mm: 8.999386182066267
- kind: translation
  direction_deg: 67.277
  chromosome:
  - 6cfad082cd60467eeb2387d3e5f756
  dx_mm: 3.7764693992622433
  dy_mm: 9.017704078093638
  yaw_deg: -1.1588458805683994
  fitness: 4.432255615326894
  from_initial:
    dx_mm: 2.4642984373083308
    dy_mm: 3.507642940422232
    yaw_deg: -2.4372887996166437
  swing_mm: 28.77005014662563
- kind: translation
  direction_deg: 80.174
  chromosome:
  - b981147d329f93252f1a08a9dc782c
  dx_mm: 2.55394314911498
  dy_mm: 14.74563940069543
  yaw_deg: -4.913437213854877
  fitness: 9.839753883613078
  from_initial:
    dx_mm: 1.4430141908728185
    dy_mm: 14.077001668358148
    yaw_deg: -5.3855575794986965
  swing_mm: 53.35303053726126
- kind: translation
  direction_deg: 83.043
  chromosome:
  - d4b31c118da28c45e821398b6e84a0
  - 7ca4362362b289fc5741d4a7a29168
  dx_mm: 3.4225716527591157
  dy_mm: 28.049290797167686
  yaw_deg: -5.515872990510213
  fitness: 11.826990680764622
  from_initial:
    dx_mm: 4.558495656503566
    dy_mm: 30.525093256468825
    yaw_deg: -4.908259370341506
  swing_mm: 19.272163649414583
- kind: translation
  direction_deg: 276.883
  chromosome:
  - 2c89cb5d6fb8be2b7c8603a7fc9d3c
  dx_mm: 4.1297280388504785
  dy_mm: -34.21190526796479
  yaw_deg: 1.1408103323512595
  fitness: 10.981029099969604
  from_initial:
    dx_mm: -1.471516048511817
    dy_mm: -39.71659271576569
    yaw_deg: -0.6968678488869366
  swing_mm: 28.047799803441567
- kind: translation
  direction_deg: 277.968
  chromosome:
  - d289d502d85e5fbca25249b851e0dd
  - 87bae283db8df0ab8513f129f56fa9
  dx_mm: 4.639188226828466
  dy_mm: -33.144409363897694
  yaw_deg: 5.205221989777498
  fitness: 20.562223766518848
  from_initial:
    dx_mm: 3.405076852789613
    dy_mm: -37.21660940878879
    yaw_deg: 4.747474975723823
  swing_mm: 26.810301197987002
- kind: translation
  direction_deg: 280.176
  chromosome:
  - 2c89cb5d6ff8be2b7c8603a7fc9d3c
  dx_mm: 5.209713740850645
  dy_mm: -29.024489211131435
  yaw_deg: 1.2154082136665578
  fitness: 12.583898930281244
  from_initial:
    dx_mm: 0.01879267599880697
    dy_mm: -34.30170879738153
    yaw_deg: -0.7774812082367378
  swing_mm: 33.41782550464268
- kind: translation
  direction_deg: 281.164
  chromosome:
  - 3a7f3f453f9e8aa31f3a1bd6c34e89
  - 3a7f3b051f9e8aa33f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 4.906140157030849
  dy_mm: -24.86039569984144
  yaw_deg: 5.6567262576738
  fitness: 17.253245741662862
  from_initial:
    dx_mm: 4.865372624237425
    dy_mm: -26.230625711985905
    yaw_deg: 5.357601181216282
  swing_mm: 14.018124157275539
- kind: translation
  direction_deg: 284.933
  chromosome:
  - 0b9168fc1ed64fbb9311e11afc63f2
  dx_mm: 5.431567179314466
  dy_mm: -20.365846344149958
  yaw_deg: 8.64720617796438
  fitness: 13.389109927153452
  from_initial:
    dx_mm: 5.465678616122756
    dy_mm: -16.44299815295116
    yaw_deg: 7.0665263915088055
  swing_mm: 41.80069969728147
- kind: translation
  direction_deg: 293.288
  chromosome:
  - f0aa9503f149f65e8787b1e283db8c
  dx_mm: 4.406332831172904
  dy_mm: -10.237486974429178
  yaw_deg: -0.8127113052971924
  fitness: 4.289315311609339
  from_initial:
    dx_mm: 3.562324700606642
    dy_mm: -9.18933129964717
    yaw_deg: -0.6555423529242104
  swing_mm: 16.603860121513186
- kind: translation
  direction_deg: 302.412
  chromosome:
  - f0ba7201e018f465828885c383dcac
  dx_mm: 5.334847686460957
  dy_mm: -8.402337113349684
  yaw_deg: -3.5841279535251225
  fitness: 11.448030037853593
  from_initial:
    dx_mm: -3.664643703266479
    dy_mm: 17.052768371435974
    yaw_deg: 3.6378885312574427
  swing_mm: 18.080908906030196
- kind: translation
  direction_deg: 307.641
  chromosome:
  - 73dbacf0aed60d556b6c2463784e1e
  dx_mm: 5.7078413694673635
  dy_mm: -7.400857887259734
  yaw_deg: -0.8804166945581353
  fitness: 3.0441110881607782
  from_initial:
    dx_mm: 4.881527711881094
    dy_mm: -8.379878284729052
    yaw_deg: -1.2233781874907719
  swing_mm: 2.6911806553051583
- kind: translation
  direction_deg: 308.965
  chromosome:
  - 03f15af66f8897b1e283cb8df0aa84
  dx_mm: 4.543129036773099
  dy_mm: -5.6173804728039975
  yaw_deg: -1.4702654488605473
  fitness: 6.440011787847886
  from_initial:
    dx_mm: 3.851001427833919
    dy_mm: -5.245555273700183
    yaw_deg: -1.4806099705733036
  swing_mm: 9.16559182028077
- kind: translation
  direction_deg: 62.787
  chromosome:
  - f0aa9001e13df5498286b0adb2def8
  dx_mm: 5.993569445458724
  dy_mm: 11.655954714297243
  yaw_deg: -1.0690789618429837
  fitness: 21.062434366147887
  from_initial:
    dx_mm: 5.13690399569431
    dy_mm: 30.109454844735872
    yaw_deg: 1.6560546609070734
  swing_mm: 25.778279427380845
- kind: translation
  direction_deg: 67.836
  chromosome:
  - fd1abd0f167d7c3364883e3c099268
  - 63315e38dfdc550bfd1dea4ef0daea
  dx_mm: 5.15398281325445
  dy_mm: 12.652318311447669
  yaw_deg: 2.823319188171106
  fitness: 24.314149051695168
  from_initial:
    dx_mm: 9.273685528757309
    dy_mm: 12.748622257803962
    yaw_deg: 1.467865091829994
  swing_mm: 28.78370256443459
- kind: translation
  direction_deg: 73.602
  chromosome:
  - be2b5c76039b8d9a77ececbec8749c
  dx_mm: 4.716968889245118
  dy_mm: 16.029091500149967
  yaw_deg: 6.467623244826804
  fitness: 38.6526021241239
  from_initial:
    dx_mm: -0.879059274119814
    dy_mm: 16.379380481812873
    yaw_deg: 6.566600667178021
  swing_mm: 38.329150712597865
- kind: translation
  direction_deg: 76.595
  chromosome:
  - 0f448d8c2454fc0ed60f55597c3256
  dx_mm: 4.338592878479439
  dy_mm: 18.204750233201253
  yaw_deg: -7.125980635321897
  fitness: 10.664512748439247
  from_initial:
    dx_mm: 3.3856929717316597
    dy_mm: 19.012364541003457
    yaw_deg: -7.273683984141815
  swing_mm: 9.964198158184034
- kind: translation
  direction_deg: 77.579
  chromosome:
  - 0f448d8c2454fd0ed60f55497c3256
  dx_mm: 4.78994645048769
  dy_mm: 21.747186534804648
  yaw_deg: -7.820620920568496
  fitness: 10.145182429277082
  from_initial:
    dx_mm: 3.609327443927295
    dy_mm: 21.83698542129329
    yaw_deg: -7.788148468600982
  swing_mm: 9.42374245365452
- kind: translation
  direction_deg: 286.615
  chromosome:
  - 3a7e3f453f9e8aa31f3a1bd6c34e88
  - 3a7f3b051f9e8a833f97d6b6c34e82
  - 3a3559461b8f8ae237a7d2f7c30ddc
  dx_mm: 6.414206416807718
  dy_mm: -21.494790189813834
  yaw_deg: 6.357444490847308
  fitness: 16.50836947668816
  from_initial:
    dx_mm: 6.231952376486295
    dy_mm: -21.771284839179373
    yaw_deg: 6.0286436527915255
  swing_mm: 13.774482604379315
- kind: translation
  direction_deg: 335.16
  chromosome:
  - 160792e5f9eb5b885667cd058bf762
  dx_mm: 7.625699699222697
  dy_mm: -3.5300821546637713
  yaw_deg: -0.2587423833583354
  fitness: 29.166119284781505
  from_initial:
    dx_mm: 7.142255228570524
    dy_mm: -0.09033015609663231
    yaw_deg: 0.014978821672048821
  swing_mm: 31.990854409148646
- kind: translation
  direction_deg: 353.152
  chromosome:
  - 7953d4e24691ef208d946160e372a2
  dx_mm: 6.75991255305534
  dy_mm: -0.811823896045432
  yaw_deg: -1.8500948778225577
  fitness: 2.798326407470877
  from_initial:
    dx_mm: 6.300754203130514
    dy_mm: -0.8207325377299634
    yaw_deg: -1.9239318386574693
  swing_mm: 3.9595009299801496
- kind: translation
  direction_deg: 12.804
  chromosome:
  - f563e08885b784db9cf1ab8141e118
  dx_mm: 7.872627888681233
  dy_mm: 1.7891401126971824
  yaw_deg: 1.9692113350185352
  fitness: 6.421213211607376
  from_initial:
    dx_mm: 8.036821872813443
    dy_mm: 1.4671489617595659
    yaw_deg: 2.0534820784157217
  swing_mm: 7.175353150221302
- kind: translation
  direction_deg: 23.867
  chromosome:
  - 98425b5b587ee94d76957d6d568a0d
  dx_mm: 7.744490547424423
  dy_mm: 3.4266076478175465
  yaw_deg: 0.07108972887555254
  fitness: 10.94853812493813
  from_initial:
    dx_mm: 7.627652219922337
    dy_mm: 3.139500711506446
    yaw_deg: 0.3039631729202288
  swing_mm: 11.057078619294316
- kind: translation
  direction_deg: 45.86
  chromosome:
  - 77fc7641d4a3b29087d3863f0352c0
  dx_mm: 6.850105470974032
  dy_mm: 7.058826138721043
  yaw_deg: -0.4558328404488863
  fitness: 25.587681482550245
  from_initial:
    dx_mm: 7.439528966383032
    dy_mm: -3.9867009912687297
    yaw_deg: -2.6537843342632184
  swing_mm: 32.51655380321224
- kind: translation
  direction_deg: 53.602
  chromosome:
  - f6a398aea99da071c438d8040596f0
  dx_mm: 6.040650381588881
  dy_mm: 8.193971452484073
  yaw_deg: 0.7037066172785381
  fitness: 23.62983669148805
  from_initial:
    dx_mm: 4.957467295177922
    dy_mm: 7.806781518056631
    yaw_deg: 0.6971536990158947
  swing_mm: 23.242424328874932
- kind: translation
  direction_deg: 59.293
  chromosome:
  - 149a25d741595b587ded5d27956d0f
  dx_mm: 7.3991606069360065
  dy_mm: 12.45806141051699
  yaw_deg: 2.084721377496954
  fitness: 3.141321986584721
  from_initial:
    dx_mm: 6.8315930341759
    dy_mm: 12.201889803692795
    yaw_deg: 1.712723045983454
  swing_mm: 2.6451275474164277
- kind: translation
  direction_deg: 67.379
  chromosome:
  - 948c65a6244bf8931d592b1d657343
  - f0ab8503f11af65e8787a1e184cb9c
  dx_mm: 6.833218962754978
  dy_mm: 16.398544154218534
  yaw_deg: 4.262716220939205
  fitness: 22.625319131581403
  from_initial:
    dx_mm: 4.943973022237034
    dy_mm: 31.475920323342525
    yaw_deg: 7.955117983333164
  swing_mm: 20.964942258642534
- kind: translation
  direction_deg: 294.904
  chromosome:
  - dcccbd5c9ca2b7fb16931e51ae07fa
  dx_mm: 9.352535128833505
  dy_mm: -20.144508000380604
  yaw_deg: 2.821570810120019
  fitness: 7.720363164458533
  from_initial:
    dx_mm: 8.517791380567981
    dy_mm: -19.304594240162356
    yaw_deg: 2.3249138023466576
  swing_mm: 7.948643918057194
- kind: translation
  direction_deg: 335.959
  chromosome:
  - a4664c6f64d3b574311385c87c25b7
  dx_mm: 9.414252404678411
  dy_mm: -4.19953711631455
  yaw_deg: 0.5981551717831812
  fitness: 6.577055794073244
  from_initial:
    dx_mm: 8.884821061444262
    dy_mm: -3.5381737234981228
    yaw_deg: 0.6368060733749915
  swing_mm: 6.374537529953199
- kind: translation
  direction_deg: 338.072
  chromosome:
  - a3664c6d74d3b570311385c87c25b7
  dx_mm: 9.157639625406908
  dy_mm: -3.6865124347815668
  yaw_deg: 0.7216066160588133
  fitness: 9.560587575229484
  from_initial:
    dx_mm: 8.101583929479354
    dy_mm: -3.2283711393578414
    yaw_deg: 0.8385023130112601
  swing_mm: 10.353057541265207
- kind: translation
  direction_deg: 356.369
  chromosome:
  - 4542af76ab96cc0ac32465902505f2
  dx_mm: 8.279223912929977
  dy_mm: -0.5254364480640642
  yaw_deg: -1.493842992969853
  fitness: 19.158248899174573
  from_initial:
    dx_mm: 8.559437274818897
    dy_mm: -0.3093778107064133
    yaw_deg: -1.4235595623484851
  swing_mm: 44.85334384282657
- kind: translation
  direction_deg: 14.824
  chromosome:
  - f56b8787b1e283c99df09a8402e929
  dx_mm: 9.612389108232762
  dy_mm: 2.544067693411578
  yaw_deg: 2.329435834401072
  fitness: 2.269827100414714
  from_initial:
    dx_mm: 11.024049639009846
    dy_mm: 2.673587230109027
    yaw_deg: 2.805454528987403
  swing_mm: 4.308277721351255
- kind: translation
  direction_deg: 28.253
  chromosome:
  - 7953d4e26511ef608d946160e372a2
  dx_mm: 8.073684571777502
  dy_mm: 4.3387071204859495
  yaw_deg: -3.473267659127842
  fitness: 5.140782101882406
  from_initial:
    dx_mm: 7.68911813362111
    dy_mm: 4.379483891365019
    yaw_deg: -3.5816711896320905
  swing_mm: 5.114373028724961
- kind: translation
  direction_deg: 39.217
  chromosome:
  - d8425b5b587ee94d76957d6d168a02
  dx_mm: 9.019241782136984
  dy_mm: 7.360339801503127
  yaw_deg: -0.547050955935954
  fitness: 6.340406171593947
  from_initial:
    dx_mm: 8.952431026152494
    dy_mm: 7.8336659024009645
    yaw_deg: -0.4336357399058851
  swing_mm: 5.925226140403231
- kind: translation
  direction_deg: 60.814
  chromosome:
  - a0aa736ab35afe1fe71e9a21c9625b
  dx_mm: 9.13444005573876
  dy_mm: 16.3537425526856
  yaw_deg: -4.360578234605802
  fitness: 6.692858047718206
  from_initial:
    dx_mm: 8.709500965594247
    dy_mm: 15.828308048244057
    yaw_deg: -4.015114025582006
  swing_mm: 10.420666535265179
- kind: translation
  direction_deg: 63.143
  chromosome:
  - 4b45189536406f557eb54414036698
  dx_mm: 9.69088536347614
  dy_mm: 19.137480492833507
  yaw_deg: -0.9812205579574496
  fitness: 4.2772069028402235
  from_initial:
    dx_mm: 10.0820595668438
    dy_mm: 19.479126964435135
    yaw_deg: -0.7805128029472671
  swing_mm: 4.008807662610125
- kind: translation
  direction_deg: 298.279
  chromosome:
  - dcccbd5c9ca2b7fb16931c51ae07f9
  dx_mm: 11.47074380654267
  dy_mm: -21.321986923721767
  yaw_deg: 2.999496243914382
  fitness: 7.942822628488052
  from_initial:
    dx_mm: 10.265441633683032
    dy_mm: -20.677679982387595
    yaw_deg: 2.6652561341956953
  swing_mm: 7.955197086597889
- kind: translation
  direction_deg: 303.049
  chromosome:
  - 27d7b6395ae59a757ad04bef2b7071
  - 742444876a3f0da729741de4b9e05c
  dx_mm: 10.804052908623142
  dy_mm: -16.605731077308356
  yaw_deg: -2.768353180174941
  fitness: 23.83743518761111
  from_initial:
    dx_mm: 10.98716330622486
    dy_mm: -23.67992395501674
    yaw_deg: -4.2962270650806715
  swing_mm: 23.949755688775582
- kind: translation
  direction_deg: 303.872
  chromosome:
  - dccccd5b9ca2b7fb16931c51ae07f9
  dx_mm: 10.71430408835639
  dy_mm: -15.961707068724788
  yaw_deg: 1.9418153046261053
  fitness: 6.6524303172082835
  from_initial:
    dx_mm: 8.856867881178232
    dy_mm: -14.877606481931574
    yaw_deg: 1.1643620646507185
  swing_mm: 7.556177401639339
- kind: translation
  direction_deg: 314.11
  chromosome:
  - 3af63f5a1d4caaa7952a19d6c35e82
  - 32efbf5a1d578aa715a75fadc14ec4
  dx_mm: 11.717204524466561
  dy_mm: -12.086996767123061
  yaw_deg: 9.433371893990312
  fitness: 3.9443087313790177
  from_initial:
    dx_mm: 12.073113070408393
    dy_mm: -13.862655615295704
    yaw_deg: 9.092714345062566
  swing_mm: 2.7269974655601823
- kind: translation
  direction_deg: 339.164
  chromosome:
  - a3664c6d64d3b574311385c87c25b7
  dx_mm: 11.206500534241025
  dy_mm: -4.264961108557527
  yaw_deg: 0.7588537370166998
  fitness: 8.125084736122828
  from_initial:
    dx_mm: 10.392520240963593
    dy_mm: -3.843196213432866
    yaw_deg: 0.9322141477427707
  swing_mm: 7.97299969496388
- kind: translation
  direction_deg: 346.315
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f72
  dx_mm: 11.827190889606712
  dy_mm: -2.879951795043189
  yaw_deg: 4.656400593478368
  fitness: 5.130810764077505
  from_initial:
    dx_mm: 10.563669495440244
    dy_mm: -0.7066267619532769
    yaw_deg: 5.774426607803816
  swing_mm: 7.929014605556995
- kind: translation
  direction_deg: 6.782
  chromosome:
  - d157c07885c103dbbbf0bb7200e028
  dx_mm: 10.937128396787449
  dy_mm: 1.3007285968509577
  yaw_deg: 1.7512741436243726
  fitness: 7.749189878581375
  from_initial:
    dx_mm: 15.804506735358514
    dy_mm: 2.2185400483554245
    yaw_deg: 2.4457395496900682
  swing_mm: 12.15042718552758
- kind: translation
  direction_deg: 26.886
  chromosome:
  - 7953d4e24511ef608d946160e362a2
  dx_mm: 10.343385106206608
  dy_mm: 5.244300043153302
  yaw_deg: -5.773085583688456
  fitness: 4.538233150122651
  from_initial:
    dx_mm: 9.258511663705875
    dy_mm: 5.1693326033716565
    yaw_deg: -6.0093660629370556
  swing_mm: 4.35704170748338
- kind: translation
  direction_deg: 27.67
  chromosome:
  - 7953d4e24511ef608d946160e372a2
  dx_mm: 11.718641445218484
  dy_mm: 6.144678081836935
  yaw_deg: -6.442390330839124
  fitness: 4.282866402021711
  from_initial:
    dx_mm: 10.422950574007588
    dy_mm: 5.996847292007239
    yaw_deg: -6.685373786445058
  swing_mm: 4.427305177026408
- kind: translation
  direction_deg: 46.1
  chromosome:
  - 7b246377694c0a9c0eee3ee7bf447e
  dx_mm: 10.46760994579379
  dy_mm: 10.87738284680367
  yaw_deg: 2.0542972233583123
  fitness: 44.160273999898905
  from_initial:
    dx_mm: 9.857691027725373
    dy_mm: 11.567337381998609
    yaw_deg: 2.0817178496091944
  swing_mm: 79.47032530593194
- kind: translation
  direction_deg: 308.211
  chromosome:
  - 5b588efe3d17956d7d086b26d84159
  dx_mm: 13.002702808471959
  dy_mm: -16.517253735945484
  yaw_deg: 0.41834193488543503
  fitness: 10.291288559202087
  from_initial:
    dx_mm: 12.219824776430848
    dy_mm: -16.475461131625924
    yaw_deg: 0.4606755300932925
  swing_mm: 9.725478556207895
- kind: translation
  direction_deg: 315.024
  chromosome:
  - 3af63f5a194caaa7952a19d6c35e82
  - 32ebbf5a1d578aa715a75fadc14ec4
  dx_mm: 13.422603385671334
  dy_mm: -13.411329809166535
  yaw_deg: 8.620234580067166
  fitness: 6.236661265465852
  from_initial:
    dx_mm: 11.927883372136748
    dy_mm: -13.876303532420613
    yaw_deg: 7.769309255918584
  swing_mm: 2.8745518730606276
- kind: translation
  direction_deg: 328.319
  chromosome:
  - 3af63f5a5d4caae7a52a19d6c35e82
  - 32efbf5a1c578aa715a75fa9c14ec4
  dx_mm: 12.4756167515026
  dy_mm: -7.699246065182056
  yaw_deg: 9.335939172433772
  fitness: 6.034714874941298
  from_initial:
    dx_mm: 13.405906911557775
    dy_mm: -10.251163150147145
    yaw_deg: 9.501763362821132
  swing_mm: 4.423981111282032
- kind: translation
  direction_deg: 349.006
  chromosome:
  - 564bcb5d4f98be3b7d8603a7fc9d3c
  - f7ee6edefa861330c65c11288eecb4
  dx_mm: 13.3025477187507
  dy_mm: -2.5844271407307806
  yaw_deg: 3.214880848565386
  fitness: 57.83971475582379
  from_initial:
    dx_mm: 7.439649029570652
    dy_mm: 14.60388267268438
    yaw_deg: 6.326188674845812
  swing_mm: 45.99407313649758
- kind: translation
  direction_deg: 52.03
  chromosome:
  - a4977027bea6e985db6a928202a2d8
  dx_mm: 12.349095622875895
  dy_mm: 15.82295116627654
  yaw_deg: -1.5226091929311358
  fitness: 10.019996571340284
  from_initial:
    dx_mm: 12.32726266329488
    dy_mm: 15.860380656967433
    yaw_deg: -1.5612735112810638
  swing_mm: 9.802358496966994
- kind: translation
  direction_deg: 53.579
  chromosome:
  - a4a77027bea6e985db6a928202a2d8
  dx_mm: 12.340403966080418
  dy_mm: 16.725159737866825
  yaw_deg: -1.544927651719653
  fitness: 9.707500797985075
  from_initial:
    dx_mm: 12.3227088311588
    dy_mm: 16.650448001034853
    yaw_deg: -1.5278744755647733
  swing_mm: 9.985323464107513
- kind: translation
  direction_deg: 65.975
  chromosome:
  - c34e823b4f3b460f968aa7152a1bd6
  - c34e801a6f3a421f8f8ab25db75ff9
  - c3abcb3a6c2f461e9f109f721dbaef
  dx_mm: 13.909937547001887
  dy_mm: 31.206044709129323
  yaw_deg: 14.893923463669672
  fitness: 41.63250370200093
  from_initial:
    dx_mm: 13.519911581124756
    dy_mm: 31.855730344133104
    yaw_deg: 14.259129736576385
  swing_mm: 39.64731963483368
- kind: translation
  direction_deg: 297.197
  chromosome:
  - 3a7f3f45379e8aa31f3a1bd6c34e89
  - 3242ccce0dbb86771c31333367e205
  dx_mm: 14.8473001455144
  dy_mm: -28.893990632702145
  yaw_deg: 9.588077138911704
  fitness: 20.742445561526672
  from_initial:
    dx_mm: 15.550773870353892
    dy_mm: -27.6213436850608
    yaw_deg: 9.673193043972152
  swing_mm: 19.13002160541923
- kind: translation
  direction_deg: 330.925
  chromosome:
  - b7c323c5dfbf9d6a16a818f5ea113a
  dx_mm: 15.2691131098408
  dy_mm: -8.489836183416475
  yaw_deg: -1.1066645852442591
  fitness: 6.8400139770938315
  from_initial:
    dx_mm: 13.06972452855177
    dy_mm: -8.905707321714903
    yaw_deg: -1.3624576065994707
  swing_mm: 11.954338890307662
- kind: translation
  direction_deg: 335.941
  chromosome:
  - 170712e5f9fb5b877677cd058bb762
  dx_mm: 14.18645407405855
  dy_mm: -6.333662389076615
  yaw_deg: -2.568369429514428
  fitness: 18.295930654344556
  from_initial:
    dx_mm: 13.279269227380132
    dy_mm: -8.789176296840875
    yaw_deg: -3.2977991850948167
  swing_mm: 17.81179197888776
- kind: translation
  direction_deg: 339.019
  chromosome:
  - 099168fc1ed60f55fe7b3457684e1c
  dx_mm: 14.330332215453172
  dy_mm: -5.495477752438383
  yaw_deg: -3.331166977734526
  fitness: 2.066954019725619
  from_initial:
    dx_mm: 13.516796551197936
    dy_mm: -5.099961818319378
    yaw_deg: -3.7629387453443512
  swing_mm: 4.797872177889245
- kind: translation
  direction_deg: 344.841
  chromosome:
  - 1dbaef86ac2b1c9d5d6b9e9f109f32
  dx_mm: 14.16065029399083
  dy_mm: -3.8365639517720433
  yaw_deg: 4.935824295016987
  fitness: 4.286743882917935
  from_initial:
    dx_mm: 13.476674682859308
    dy_mm: -0.5036232757903518
    yaw_deg: 6.5508973983152785
  swing_mm: 7.88278362537751
- kind: translation
  direction_deg: 354.272
  chromosome:
  - 1dbaeb86ac2b1d8d5d6b9e9f109f72
  dx_mm: 14.07999333465618
  dy_mm: -1.41222373820047
  yaw_deg: 5.4309357017825945
  fitness: 4.3107794246207005
  from_initial:
    dx_mm: 13.732025274657687
    dy_mm: 0.42109509419475366
    yaw_deg: 6.235928077335834
  swing_mm: 7.825025740483988
- kind: translation
  direction_deg: 14.675
  chromosome:
  - 2b15f56e6f8d2a86d9ef0e2062b819
  - 341f3bf04f8d2a86dbff053e032d59
  - cf7842bb635c77df51f5b0ae44409a
  dx_mm: 14.285725306349565
  dy_mm: 3.7411503506120374
  yaw_deg: 7.92352968349946
  fitness: 12.90991359309751
  from_initial:
    dx_mm: 9.266143920284488
    dy_mm: 1.2588986543913567
    yaw_deg: 7.3844511646768005
  swing_mm: 25.468544778988537
- kind: translation
  direction_deg: 17.47
  chromosome:
  - f6ef8787a1e683c99df0a28402e129
  dx_mm: 14.724006278167789
  dy_mm: 4.634084242571693
  yaw_deg: 1.954440783480063
  fitness: 2.659346157390735
  from_initial:
    dx_mm: 13.605794387041279
    dy_mm: 4.892436484352513
    yaw_deg: 1.9880745526810422
  swing_mm: 3.6593669123891464
- kind: translation
  direction_deg: 25.088
  chromosome:
  - d841675b588fed5c45957d7e157a23
  dx_mm: 15.081620822393386
  dy_mm: 7.060845427806099
  yaw_deg: 0.5598362527145934
  fitness: 9.274289592094341
  from_initial:
    dx_mm: 15.860516331298452
    dy_mm: 6.550992878074601
    yaw_deg: 1.094263343662783
  swing_mm: 7.85423984991634
- kind: translation
  direction_deg: 338.009
  chromosome:
  - 099068fc1ed60f55fc793453684e2c
  dx_mm: 17.295969066951717
  dy_mm: -6.984846608087734
  yaw_deg: -4.0828802382862595
  fitness: 4.996805679872504
  from_initial:
    dx_mm: 16.341430914626955
    dy_mm: -5.876456117983157
    yaw_deg: -4.451872554369478
  swing_mm: 6.868029829201102
- kind: translation
  direction_deg: 341.231
  chromosome:
  - 099068fc1ed70f55fc7b3453684e1c
  dx_mm: 16.91375570144838
  dy_mm: -5.747559735231999
  yaw_deg: -3.6364832962639353
  fitness: 2.472103802641309
  from_initial:
    dx_mm: 16.36068605130717
    dy_mm: -5.090904210339565
    yaw_deg: -3.978480195285694
  swing_mm: 5.4306857370190365
- kind: translation
  direction_deg: 353.749
  chromosome:
  - 0b9168fc1ef60e557b7c2463784e1e
  dx_mm: 17.446053397715463
  dy_mm: -1.9109667878097105
  yaw_deg: -4.336579316607861
  fitness: 5.4735327812568935
  from_initial:
    dx_mm: 17.24933677214055
    dy_mm: -1.7771536676897561
    yaw_deg: -4.729541834217456
  swing_mm: 5.552300025466968
- kind: translation
  direction_deg: 5.261
  chromosome:
  - f65e8787b1e184cb9cf0ab8503f21a
  dx_mm: 17.400247114920234
  dy_mm: 1.6021306014440793
  yaw_deg: 4.43133666581009
  fitness: 6.839695840901337
  from_initial:
    dx_mm: 17.011890123788667
    dy_mm: 1.2729206693177146
    yaw_deg: 4.408519305222398
  swing_mm: 6.914831526875206
- kind: translation
  direction_deg: 7.092
  chromosome:
  - 99c3bffa709b2ea16464f4a2f068f4
  - cf5f239049d72d57aca6ecbf378821
  dx_mm: 16.226998057200692
  dy_mm: 2.01886083538622
  yaw_deg: -0.39347858577456407
  fitness: 27.263589956670856
  from_initial:
    dx_mm: 17.395909657191613
    dy_mm: 2.9926402257758915
    yaw_deg: 0.16441844952865592
  swing_mm: 25.592439406096503
- kind: translation
  direction_deg: 17.787
  chromosome:
  - f6ef8787a1e283c99df0aa8402e129
  dx_mm: 17.01440082438311
  dy_mm: 5.458378913588017
  yaw_deg: 3.8776355988255617
  fitness: 4.280838541496891
  from_initial:
    dx_mm: 16.21725962770833
    dy_mm: 5.584215181872623
    yaw_deg: 3.7544116873933504
  swing_mm: 6.564604499443771
- kind: translation
  direction_deg: 47.806
  chromosome:
  - 4b05189536406f557eb54514035804
  dx_mm: 16.18681431109807
  dy_mm: 17.8555100796849
  yaw_deg: -0.32329846996001305
  fitness: 6.305164296601268
  from_initial:
    dx_mm: 16.68776000273606
    dy_mm: 17.92013772168494
    yaw_deg: -0.06593143557959497
  swing_mm: 6.17167921437973
- kind: translation
  direction_deg: 319.732
  chromosome:
  - 2ce3fcd4b5e8444ff8aa916fc51efe
  - 3cc3fc6035c86447fc8e916ec55efe
  - 7d9aa0582eb2d06efcad816ec51c86
  dx_mm: 19.84515352216969
  dy_mm: -16.810895381510395
  yaw_deg: -13.795861420504625
  fitness: 17.63125957746035
  from_initial:
    dx_mm: 16.472832106041952
    dy_mm: -15.68767270656364
    yaw_deg: -13.410519412695672
  swing_mm: 22.570189726871874
- kind: translation
  direction_deg: 336.43
  chromosome:
  - bfc323c5dfbd9d6a16a818f5ea113a
  dx_mm: 18.19238259957424
  dy_mm: -7.936586099781863
  yaw_deg: -1.0314271392838819
  fitness: 9.080142296914314
  from_initial:
    dx_mm: 16.56012379400441
    dy_mm: -7.9446861573851635
    yaw_deg: -1.1896117481938508
  swing_mm: 13.776835166100295
- kind: translation
  direction_deg: 352.621
  chromosome:
  - 09a078fc0ee50f547a7b3462784e1e
  dx_mm: 19.512944408978562
  dy_mm: -2.5269778422236535
  yaw_deg: -4.6142451034050165
  fitness: 7.682393907613704
  from_initial:
    dx_mm: 18.304064646725177
    dy_mm: -2.0586305529175033
    yaw_deg: -4.721748046643258
  swing_mm: 7.895240181107496
- kind: translation
  direction_deg: 356.869
  chromosome:
  - 0b9168fc1ed60f557b7c2463784e1e
  dx_mm: 19.881350789419333
  dy_mm: -1.0875795971080642
  yaw_deg: -4.914320935777797
  fitness: 5.4511203887537985
  from_initial:
    dx_mm: 18.725411019602152
    dy_mm: -0.8129331326983928
    yaw_deg: -5.162039947481985
  swing_mm: 5.0511001606768895
- kind: translation
  direction_deg: 6.976
  chromosome:
  - f56f8787b1e283c99df0aa8402e129
  dx_mm: 18.283966707885355
  dy_mm: 2.237277290358132
  yaw_deg: 4.938461752833546
  fitness: 3.59051150232011
  from_initial:
    dx_mm: 18.120824492908525
    dy_mm: 1.9099491304434388
    yaw_deg: 4.919906241727961
  swing_mm: 6.009605242703119
- kind: translation
  direction_deg: 15.043
  chromosome:
  - ed1ec60f45797c1258c3842f035340
  dx_mm: 19.11588124754723
  dy_mm: 5.137587146502282
  yaw_deg: 3.707277531699045
  fitness: 23.163433795773063
  from_initial:
    dx_mm: 18.73784397879161
    dy_mm: 7.211437572389619
    yaw_deg: 4.362266862599823
  swing_mm: 20.275846589017878
- kind: translation
  direction_deg: 338.551
  chromosome:
  - 19178bf9f86d864bac991fbaa67fa9
  dx_mm: 21.941089179414476
  dy_mm: -8.620202394473349
  yaw_deg: -6.9444693543087705
  fitness: 12.920784994960874
  from_initial:
    dx_mm: 21.457303331828587
    dy_mm: -11.061724755975883
    yaw_deg: -7.542681633191675
  swing_mm: 10.868267767446348
- kind: translation
  direction_deg: 14.013
  chromosome:
  - f563e18885b784db9cf1bb8101e118
  dx_mm: 21.958251187850056
  dy_mm: 5.4799595204841705
  yaw_deg: 7.010087594571347
  fitness: 7.763851406520597
  from_initial:
    dx_mm: 21.639073317717443
    dy_mm: 3.8054039364813375
    yaw_deg: 6.940207877164559
  swing_mm: 7.001868365686546
- kind: translation
  direction_deg: 39.1
  chromosome:
  - c49a0a3cf235d8a469755de0a0e07d
  - c588c43cf23068a529755de0b9e07c
  dx_mm: 21.70607981270964
  dy_mm: 17.639899669322453
  yaw_deg: -2.842358436552712
  fitness: 5.420351193446594
  from_initial:
    dx_mm: 22.201005651249428
    dy_mm: 18.10665453417143
    yaw_deg: -2.829075551417136
  swing_mm: 3.969864507988652
- kind: translation
  direction_deg: 41.686
  chromosome:
  - c49a0a3cf237d8a429755de0a0e27d
  - c5a8c43cf23068a529755de0b9e07c
  dx_mm: 20.617029776326923
  dy_mm: 18.359948282842005
  yaw_deg: -3.0756739352686067
  fitness: 3.7378022317908157
  from_initial:
    dx_mm: 20.90190133516744
    dy_mm: 18.830322739794834
    yaw_deg: -3.1609587964230608
  swing_mm: 2.462176935653435
- kind: translation
  direction_deg: 321.107
  chromosome:
  - 5dc10d76920764096f107d7f480b48
  - 5dd90d54969568096dc617ff480b6a
  dx_mm: 23.729152648741316
  dy_mm: -19.142218321637394
  yaw_deg: 7.896745151546405
  fitness: 13.914373462327742
  from_initial:
    dx_mm: 27.067176250477015
    dy_mm: -36.892161136605885
    yaw_deg: 3.2440439044623477
  swing_mm: 9.991135368897528
- kind: translation
  direction_deg: 343.421
  chromosome:
  - 19170bf9f86d764bac981fb8a67fa9
  dx_mm: 23.783655047604846
  dy_mm: -7.080689213979773
  yaw_deg: -6.042551366154941
  fitness: 19.224965605571587
  from_initial:
    dx_mm: 25.128432124492267
    dy_mm: -12.433845815353823
    yaw_deg: -7.5793630264249146
  swing_mm: 14.407890385506459
- kind: translation
  direction_deg: 350.687
  chromosome:
  - 0b9168fc1ed60f556b6c2463784e1e
  dx_mm: 23.055633366611595
  dy_mm: -3.7808242536528747
  yaw_deg: -5.6360772543541575
  fitness: 8.764759901160835
  from_initial:
    dx_mm: 22.525405444168292
    dy_mm: -3.832710664589184
    yaw_deg: -5.986449401324495
  swing_mm: 8.583350713075768
- kind: translation
  direction_deg: 354.846
  chromosome:
  - 3af63f5b5d4caae7a50802f433ab42
  dx_mm: 22.05709826022232
  dy_mm: -1.9894381161522183
  yaw_deg: 0.5513494458188406
  fitness: 6.094611056952967
  from_initial:
    dx_mm: 20.90309667120607
    dy_mm: -1.5174380359175932
    yaw_deg: 0.712491871319035
  swing_mm: 25.370310772388525
- kind: translation
  direction_deg: 7.316
  chromosome:
  - f66f8288b1e283cd8cf0aa9303e11a
  dx_mm: 23.50774084037622
  dy_mm: 3.0181969069961463
  yaw_deg: 7.272345695642419
  fitness: 4.19548625524138
  from_initial:
    dx_mm: 22.378095168930475
    dy_mm: 2.7607156827405577
    yaw_deg: 6.998795934446941
  swing_mm: 5.673826753571789
- kind: translation
  direction_deg: 36.966
  chromosome:
  - c49a0a3cf235d89469755de0a0e07d
  - c588c43cf21068a529755de2b8e07c
  dx_mm: 22.01499201254971
  dy_mm: 16.568903152217096
  yaw_deg: -3.416713080261671
  fitness: 4.369636267746725
  from_initial:
    dx_mm: 22.421661954276896
    dy_mm: 17.353541204586172
    yaw_deg: -3.3751810109509575
  swing_mm: 2.8632289382254297
- kind: translation
  direction_deg: 340.533
  chromosome:
  - 19178bf9f86d864bac981fbaa67fa9
  dx_mm: 24.764087571840335
  dy_mm: -8.75353397438073
  yaw_deg: -7.374328777374253
  fitness: 14.650147098869784
  from_initial:
    dx_mm: 23.369595463484302
    dy_mm: -11.20281196798055
    yaw_deg: -7.956702216363285
  swing_mm: 12.715455395526444
- kind: translation
  direction_deg: 345.24
  chromosome:
  - d41f06302b9b4f09af7fb3f4d822c0
  - ab91d37846d8966fa0c730763383e2
  - ac95d37947f9b577241e613768d1e3
  dx_mm: 24.9604987544858
  dy_mm: -6.5763176412833095
  yaw_deg: -10.348501042863045
  fitness: 37.670080670671574
  from_initial:
    dx_mm: 20.962649145733547
    dy_mm: 13.739431533069302
    yaw_deg: -4.296405061892137
  swing_mm: 37.66963354315485
- kind: translation
  direction_deg: 346.545
  chromosome:
  - 099068fe1ec60f55fc713453684e2c
  dx_mm: 24.07345410043812
  dy_mm: -5.7594617366420735
  yaw_deg: -4.608169346939366
  fitness: 17.310755273664842
  from_initial:
    dx_mm: 24.626659230501325
    dy_mm: -4.966106500072355
    yaw_deg: -5.218876253059733
  swing_mm: 16.50094914535597
- kind: translation
  direction_deg: 11.835
  chromosome:
  - 2be0f927dd3f804c0bb0f650cfd464
  - 546e2ccc7c1d38cf8969905f87b927
  - 536a2c972e1ce19ec84a88db86b806
  dx_mm: 24.461307614920383
  dy_mm: 5.126044536413175
  yaw_deg: 10.181999995002542
  fitness: 39.111213572611604
  from_initial:
    dx_mm: 20.962650239701837
    dy_mm: -13.73942230673227
    yaw_deg: 4.296408208635389
  swing_mm: 37.05352994765414
- kind: translation
  direction_deg: 21.198
  chromosome:
  - 44b9547c2a645639e283db9df576ee
  - ebe321e788803cf33060f473754e2c
  dx_mm: 24.84309994646604
  dy_mm: 9.635029753515573
  yaw_deg: -3.2001742965716513
  fitness: 19.779797396513654
  from_initial:
    dx_mm: 25.00838975555279
    dy_mm: 10.502534534140565
    yaw_deg: -3.2056843800004975
  swing_mm: 30.99373932099094
- kind: translation
  direction_deg: 42.634
  chromosome:
  - 8b71519e1bea5ecc826b9e93762444
  - 2dad73981dfaceeccc798e9731f344
  dx_mm: 24.52266520819809
  dy_mm: 22.576284660627987
  yaw_deg: -1.4464882562287433
  fitness: 15.918047085385945
  from_initial:
    dx_mm: 22.50440759344135
    dy_mm: 18.92574806554189
    yaw_deg: -1.0425758148946442
  swing_mm: 14.451573353102658
- kind: translation
  direction_deg: 320.608
  chromosome:
  - 748eae89dbbb94616ca1337d61e415
  - d2528cce0cbb86771c31333367e205
  dx_mm: 27.023676480244703
  dy_mm: -22.191484453043444
  yaw_deg: -0.009152761258876763
  fitness: 16.413455749931344
  from_initial:
    dx_mm: 23.91710776657816
    dy_mm: -22.0977341911395
    yaw_deg: 0.45673624619772185
  swing_mm: 13.820316070003788
- kind: translation
  direction_deg: 15.852
  chromosome:
  - f65e8787b1e286cb9cf0ab8503d21a
  dx_mm: 26.605034568235858
  dy_mm: 7.554495206602113
  yaw_deg: 7.617246552602933
  fitness: 12.225286754345284
  from_initial:
    dx_mm: 26.108528832553976
    dy_mm: 6.142732377316301
    yaw_deg: 7.4045479878219895
  swing_mm: 11.926125803898271
- kind: translation
  direction_deg: 326.253
  chromosome:
  - 748eae8b9bbb94616ca1337d61e415
  - d2428cce0dbb86771c31333367e205
  dx_mm: 28.520298943028134
  dy_mm: -19.054718146111057
  yaw_deg: -1.623215523621443
  fitness: 9.934676636372709
  from_initial:
    dx_mm: 27.652341043076213
    dy_mm: -20.33461556703487
    yaw_deg: -2.036363080332066
  swing_mm: 9.028314537316696
- kind: translation
  direction_deg: 330.667
  chromosome:
  - 8b9cf34c87cba3fad43b0060c08e21
  - 16eace63dc4483fad489bc71d60792
  - 16eace63dc44655662899ce9d60792
  dx_mm: 29.359109607120878
  dy_mm: -16.49751520044583
  yaw_deg: -0.8777475704630315
  fitness: 24.25826516426316
  from_initial:
    dx_mm: 30.840395246308265
    dy_mm: -21.53937649034639
    yaw_deg: -0.9862429316097461
  swing_mm: 17.4944073789239
- kind: translation
  direction_deg: 344.24
  chromosome:
  - 1a0601e9f86d74489d9832fba473b9
  dx_mm: 29.88803129346605
  dy_mm: -8.43466380206766
  yaw_deg: -8.274562396768822
  fitness: 9.20729198379735
  from_initial:
    dx_mm: 27.938112279082475
    dy_mm: -7.362151377284196
    yaw_deg: -8.246868092238477
  swing_mm: 8.367224866607074
- kind: translation
  direction_deg: 349.325
  chromosome:
  - 0352c0f7fc6641d4a3a29058c3842f
  dx_mm: 29.743520728171283
  dy_mm: -5.60684066421959
  yaw_deg: -5.6337531896391875
  fitness: 17.52168904904292
  from_initial:
    dx_mm: 28.04281502245729
    dy_mm: -7.060452572565561
    yaw_deg: -5.232772911977759
  swing_mm: 16.651995459066153
- kind: translation
  direction_deg: 352.525
  chromosome:
  - b6e56dc60d9c15778bf58968abdb3f
  dx_mm: 28.00901249997537
  dy_mm: -3.6749198008857262
  yaw_deg: 2.123973956682117
  fitness: 19.216211065178385
  from_initial:
    dx_mm: 25.98223426628813
    dy_mm: -0.193196305381511
    yaw_deg: 3.7094311701522207
  swing_mm: 39.77308885207693
- kind: translation
  direction_deg: 9.553
  chromosome:
  - d157c07885c183dbbbf0bb7200e028
  dx_mm: 28.019752859502926
  dy_mm: 4.715776490419358
  yaw_deg: 8.519078415683246
  fitness: 5.143251763193627
  from_initial:
    dx_mm: 31.27852903710583
    dy_mm: 1.5698510006063686
    yaw_deg: 9.272125942538052
  swing_mm: 4.189601705576873
- kind: translation
  direction_deg: 12.008
  chromosome:
  - f563f18885b384db9cf0bb8101e118
  dx_mm: 28.599245878704664
  dy_mm: 6.083365734298293
  yaw_deg: 9.1980526786393
  fitness: 7.459446437318872
  from_initial:
    dx_mm: 26.558597496110934
    dy_mm: 3.8260660524240637
    yaw_deg: 8.676673798133155
  swing_mm: 6.356808509652819
- kind: translation
  direction_deg: 345.638
  chromosome:
  - 3a0601e9f86d74489d1872fba47399
  dx_mm: 30.07501312714917
  dy_mm: -7.700871980961196
  yaw_deg: -2.515706562267399
  fitness: 21.746631372999328
  from_initial:
    dx_mm: 29.499941574647398
    dy_mm: -7.270467032754598
    yaw_deg: -2.859050164740377
  swing_mm: 21.51643817863243
- kind: translation
  direction_deg: 352.165
  chromosome:
  - 1b9a1dfe2fe70f448d7c2453777a4c
  dx_mm: 31.086213707324408
  dy_mm: -4.2773546553585895
  yaw_deg: -8.035377540295244
  fitness: 4.268455352963943
  from_initial:
    dx_mm: 25.81175940768437
    dy_mm: -4.076065430894563
    yaw_deg: -7.235814088860641
  swing_mm: 3.8860255846062346
- kind: translation
  direction_deg: 357.622
  chromosome:
  - 1dbaef86aa6a1adf9d6b9ebf008f72
  dx_mm: 30.876931719129914
  dy_mm: -1.2822335209026239
  yaw_deg: 6.342960208278702
  fitness: 6.259839921230433
  from_initial:
    dx_mm: 29.803828547360954
    dy_mm: 1.9034835660209288
    yaw_deg: 8.04256519152116
  swing_mm: 4.830910529106173
- kind: translation
  direction_deg: 6.642
  chromosome:
  - f6ebe585c6b086cffef0bad403e11a
  dx_mm: 31.624748392113812
  dy_mm: 3.6828439618977464
  yaw_deg: 7.656441164915567
  fitness: 14.556668643408313
  from_initial:
    dx_mm: 30.2791173978998
    dy_mm: 3.44268110873076
    yaw_deg: 7.62927144401411
  swing_mm: 13.696278151081579
- kind: translation
  direction_deg: 14.201
  chromosome:
  - e5f9fc5b885667ed058bb762160792
  dx_mm: 31.319042267624646
  dy_mm: 7.925527438766759
  yaw_deg: 7.3407455895320055
  fitness: 12.650164069980473
  from_initial:
    dx_mm: 29.951686865480895
    dy_mm: 7.039008488260523
    yaw_deg: 7.02911629412588
  swing_mm: 12.140145753384692
- kind: translation
  direction_deg: 17.902
  chromosome:
  - 1511c6cbc040a6fcecb199c1297194
  - 3af63f581d4caaa79df0aa8402e1a9
  dx_mm: 30.393677557748276
  dy_mm: 9.8181992608378
  yaw_deg: 4.35118359639403
  fitness: 35.901936559951736
  from_initial:
    dx_mm: 36.258717542275896
    dy_mm: 7.019356172903651
    yaw_deg: -2.324964419027535
  swing_mm: 36.27142387441994
- kind: translation
  direction_deg: 46.904
  chromosome:
  - e32278e11bc4db7e0a38c76511c18e
  dx_mm: 30.591805560882694
  dy_mm: 32.695134383004685
  yaw_deg: 1.8669715489112104
  fitness: 32.588630528438046
  from_initial:
    dx_mm: 29.652060189005173
    dy_mm: 30.676403357798105
    yaw_deg: 1.8232260162148344
  swing_mm: 31.342279344314612
- kind: translation
  direction_deg: 48.973
  chromosome:
  - 28abd2b4c1a392b20301ab4fc5f841
  - 77fd09afc71b8d9b77ccecbecc749c
  dx_mm: 30.952648608601315
  dy_mm: 35.57287032332984
  yaw_deg: 2.862732440720536
  fitness: 27.294160075736638
  from_initial:
    dx_mm: 30.37030236466542
    dy_mm: 37.105899457621746
    yaw_deg: 2.837302358593379
  swing_mm: 39.85508591573422
- kind: translation
  direction_deg: 12.854
  chromosome:
  - 44b9547c2a645639e283db9df574e6
  - ebe321e788823cf33060f473755de0
  dx_mm: 33.57637439176854
  dy_mm: 7.661669447524137
  yaw_deg: -2.102084808806694
  fitness: 16.442735276637386
  from_initial:
    dx_mm: 33.82940656265878
    dy_mm: 8.497502731697411
    yaw_deg: -2.1192822260794717
  swing_mm: 26.1557084810066
- kind: translation
  direction_deg: 37.216
  chromosome:
  - c5800c3cf234c5c429755de038e063
  - c580083cf23058bc09755d44b8e463
  dx_mm: 32.76961326731035
  dy_mm: 24.8876554943946
  yaw_deg: 4.681585553701408
  fitness: 11.992621781344733
  from_initial:
    dx_mm: 32.69992955874258
    dy_mm: 25.396704232921728
    yaw_deg: 4.515338740785802
  swing_mm: 10.427595941789324
- kind: translation
  direction_deg: 333.421
  chromosome:
  - 3ce2b6e4d53b744cfd98b5ffc598c8
  - 3ce15038a769755dc0b8e47fc598c8
  dx_mm: 34.7064731656056
  dy_mm: -17.36390850026082
  yaw_deg: -9.002963688128776
  fitness: 15.01009395034299
  from_initial:
    dx_mm: 33.38102107354926
    dy_mm: -16.294546611179058
    yaw_deg: -9.013029939430352
  swing_mm: 17.09551306445717
- kind: translation
  direction_deg: 345.015
  chromosome:
  - 0dfa9d2aa701b33d822596a771280c
  - 297aade0a601b13da226949c7c3d9f
  dx_mm: 35.911815903659296
  dy_mm: -9.612170861917024
  yaw_deg: 3.7600095681367063
  fitness: 26.710632041321283
  from_initial:
    dx_mm: 38.86581168712135
    dy_mm: -39.765163377787566
    yaw_deg: -4.65168301970927
  swing_mm: 24.490514311903556
- kind: translation
  direction_deg: 48.635
  chromosome:
  - 0b9168b4c1a392b00301ab4fc5f841
  - 77fd19afc71b8d9b77ccecbecc749c
  dx_mm: 34.9977695321608
  dy_mm: 39.74657358800769
  yaw_deg: 3.8346046497566055
  fitness: 22.942286433955694
  from_initial:
    dx_mm: 35.40601025743949
    dy_mm: 45.049852625594234
    yaw_deg: 3.2640391558768456
  swing_mm: 46.17944859833868
- kind: rotation
  rotation: cw
  chromosome:
  - 0f448d8c2454f40cd60f55597d3256
  dx_mm: 1.9589029833783467
  dy_mm: 2.0342794659413346
  yaw_deg: -0.015529354994533257
  fitness: 12.309744700675779
  from_initial:
    dx_mm: 1.1217437902780891
    dy_mm: 1.9335619276179938
    yaw_deg: 0.03423708355411314
  swing_mm: 9.12562456481725
- kind: rotation
  rotation: ccw
  chromosome:
  - fd5d27956d7d367a44dc61685b589d
  dx_mm: 2.0713358803727218
  dy_mm: -0.8387608852256803
  yaw_deg: 0.1540650081449016
  fitness: 11.007246260972861
  from_initial:
    dx_mm: 1.873971619789803
    dy_mm: -0.8234523190755515
    yaw_deg: 0.1643328085498656
  swing_mm: 8.87264260897502
- kind: rotation
  rotation: ccw
  chromosome:
  - 07448d7c3453f77a3c1b9a4dfe1fef
  dx_mm: 3.1733708032343366
  dy_mm: 3.5855199818199424
  yaw_deg: 2.0134277347880545
  fitness: 15.923452102719224
  from_initial:
    dx_mm: 4.218462864033694
    dy_mm: -10.736687785029018
    yaw_deg: -2.789137992315608
  swing_mm: 11.30643515792526
- kind: rotation
  rotation: ccw
  chromosome:
  - 83db9df0ab7503f129f56e87879735
  - 108f721fb2ea86a7ab0c8f387b8f9f
  dx_mm: -1.9658534830981484
  dy_mm: 1.0675240514642268
  yaw_deg: 5.85397908518289
  fitness: 29.195295717305868
  from_initial:
    dx_mm: -2.060000109204746
    dy_mm: 11.548431201392463
    yaw_deg: 9.191338926712797
  swing_mm: 24.88858783293346
