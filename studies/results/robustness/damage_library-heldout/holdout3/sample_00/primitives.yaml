source: 'studies/results/robustness/primitives.yaml chosen again in world
  sample_00 by the repeated moves there (studies/experiments/damage_library.py): an upper bound,
  the robot is told its damage'
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7e22bfb346dd1b0898cb4d47b90937
  dx_mm: 20.062398556847306
  dy_mm: 1.4180045951451044
  yaw_deg: -1.1227461094627182
  run: 'evolved with leg 0 limp: 0 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 483ee414edc357f71d5295e6194071
  dx_mm: 19.13311495938831
  dy_mm: 12.089446240790934
  yaw_deg: -1.3656337959765203
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 7a5586f96b4e9ce6412ae01b0785a4
  dx_mm: 3.2197678600087105
  dy_mm: 19.366184830513532
  yaw_deg: -1.8502525761983442
  run: 'evolved with leg 0 limp: 180 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 135.0
  chromosome:
  - e4f7674cb92281dd4046f6c834b2b8
  dx_mm: -15.397441240544275
  dy_mm: 12.939582632202164
  yaw_deg: 1.1227754014027946
  run: 'evolved with leg 0 limp: 0 turned 2 legs'
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 59adcc80a9a36ad88fb4b9e8fc6844
  dx_mm: -22.12457085810332
  dy_mm: -4.4518640607141915
  yaw_deg: -0.6868180753887244
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 225.0
  chromosome:
  - ec60ae2ebc296272a4e13ae16d2bbb
  dx_mm: -9.440817784236524
  dy_mm: -12.361147563196415
  yaw_deg: -0.7183982417348813
  fitness: 1.364054972564562
  run: 90 turned 2 legs
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 7f565ca652330397bb4b4617952770
  dx_mm: -2.6541763285079236
  dy_mm: -17.177489001501634
  yaw_deg: -0.054360469446268156
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 9527707f565ca652330397bb4b4617
  dx_mm: 15.28238240250481
  dy_mm: -16.606129688905874
  yaw_deg: 0.6868147776131213
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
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
  dx_mm: 8.782684324828903
  dy_mm: 2.062990674372469
  yaw_deg: -0.6025966241698872
  fitness: 0.7581190690192778
  rank: 0
  run: ../../beyond/no-lunge/direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9687b1e283cda8f0aa86
  dx_mm: 6.493960023197397
  dy_mm: 8.763877285353349
  yaw_deg: 2.439716688704184
  fitness: 1.0539299348502509
  rank: 0
  run: ../../beyond/direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.31049819921302524
  dy_mm: 14.441167533402423
  yaw_deg: -0.9877183295137195
  fitness: 1.364054972564562
  rank: 0
  run: ../../trials/hybrid/seed_3/direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567ab55442
  dx_mm: -4.572659640719234
  dy_mm: 9.517689917629273
  yaw_deg: -0.14530332053444073
  fitness: 1.2873426124112188
  rank: 0
  run: ../../beyond/direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928102a2e6a4a77127bea5e985db
  dx_mm: -11.365064295793161
  dy_mm: -2.3098673910839906
  yaw_deg: -2.192008200769832
  fitness: 1.6244796944550695
  rank: 0
  run: ../../beyond/no-lunge/hybrid/direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89634aabbc80a9a46ad97fb4b7f5
  dx_mm: -8.704207340431875
  dy_mm: -11.597609208009397
  yaw_deg: 0.2694783813586088
  fitness: 1.1677202918528817
  rank: 0
  run: ../../beyond/direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 0.37208233631662946
  dy_mm: -15.549552291945892
  yaw_deg: 0.7183980627946471
  fitness: 1.3640549618170654
  rank: 0
  run: ../../beyond/no-lunge/direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f54797c2462784d1d0a9076
  dx_mm: -0.26645263066617136
  dy_mm: -0.2550831672233922
  yaw_deg: 0.18477035577705803
  fitness: 0.9678487958599022
  rank: 0
  run: ../../beyond/direction_315
- kind: translation
  direction_deg: 72.52
  chromosome:
  - b908237d126fc334cd3a0899c96c87
  dx_mm: 1.6756545021840785
  dy_mm: 12.824927732734562
  yaw_deg: -1.5515150894586673
  fitness: 0.7581190690192778
  run: 0 turned 1 legs
- kind: translation
  direction_deg: 144.52
  chromosome:
  - c96c87b908237d126fc334cd3a0899
  dx_mm: -14.920724661850203
  dy_mm: 9.113616814081734
  yaw_deg: 0.15208313570944254
  fitness: 0.7581190690192778
  run: 0 turned 2 legs
- kind: translation
  direction_deg: 216.52
  chromosome:
  - 3a0899c96c87b908237d126fc334cd
  dx_mm: -12.446917055704034
  dy_mm: -9.354400043341514
  yaw_deg: -0.28381191596575917
  fitness: 0.7581190690192778
  run: 0 turned 3 legs
- kind: translation
  direction_deg: 288.52
  chromosome:
  - c334cd3a0899c96c87b908237d126f
  dx_mm: 7.8497246704960295
  dy_mm: -9.242753623945223
  yaw_deg: -0.5211720030932591
  fitness: 0.7581190690192778
  run: 0 turned 4 legs
- kind: translation
  direction_deg: 359.48
  chromosome:
  - 82ed9046f7dc369378c5f7663ccb32
  dx_mm: 17.427969518241667
  dy_mm: -1.3971110111362566
  yaw_deg: -0.1520831644535751
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 0 legs
- kind: translation
  direction_deg: 71.48
  chromosome:
  - 3ccb3282ed9046f7dc369378c5f766
  dx_mm: 6.182670437999702
  dy_mm: 11.360509475392327
  yaw_deg: 1.5515151064585848
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 1 legs
- kind: translation
  direction_deg: 143.48
  chromosome:
  - c5f7663ccb3282ed9046f7dc369378
  dx_mm: -5.892745370454651
  dy_mm: 6.8313268299527365
  yaw_deg: 0.6025966301583259
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 2 legs
- kind: translation
  direction_deg: 215.48
  chromosome:
  - 369378c5f7663ccb3282ed9046f7dc
  dx_mm: -11.783314913283764
  dy_mm: -2.8635923654016393
  yaw_deg: 0.5211720036200882
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 3 legs
- kind: translation
  direction_deg: 287.48
  chromosome:
  - 46f7dc369378c5f7663ccb3282ed90
  dx_mm: 4.571389071264248
  dy_mm: -14.883982854379415
  yaw_deg: 0.28381191962024116
  fitness: 0.7581190690192778
  run: 0 mirrored, turned 4 legs
- kind: translation
  direction_deg: 114.15
  chromosome:
  - f0aa8603e129f66f9687b1e283cda8
  dx_mm: -0.7765257679695643
  dy_mm: -4.154629717987744
  yaw_deg: -0.07869463899142601
  fitness: 1.0539299348502509
  run: 45 turned 1 legs
- kind: translation
  direction_deg: 186.15
  chromosome:
  - 83cda8f0aa8603e129f66f9687b1e2
  dx_mm: -0.2072038416095508
  dy_mm: 1.9468621148294862
  yaw_deg: -0.5204386703779428
  fitness: 1.0539299348502509
  run: 45 turned 2 legs
- kind: translation
  direction_deg: 258.15
  chromosome:
  - 87b1e283cda8f0aa8603e129f66f96
  dx_mm: -4.651645254111244
  dy_mm: -8.881339860143218
  yaw_deg: 0.9600076088770623
  fitness: 1.0539299348502509
  run: 45 turned 3 legs
- kind: translation
  direction_deg: 330.15
  chromosome:
  - f66f9687b1e283cda8f0aa8603e129
  dx_mm: 10.37099584335544
  dy_mm: -5.6242167197220105
  yaw_deg: 2.633902072972749
  fitness: 1.0539299348502509
  run: 45 turned 4 legs
- kind: translation
  direction_deg: 317.85
  chromosome:
  - fc1ed60f55797c3257784e1d099069
  dx_mm: 1.3119439978614111
  dy_mm: 1.4532712755492758
  yaw_deg: 0.5204457122056652
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 0 legs
- kind: translation
  direction_deg: 29.85
  chromosome:
  - 099069fc1ed60f55797c3257784e1d
  dx_mm: -1.8138134073826384
  dy_mm: -3.817601382400113
  yaw_deg: 0.07869507611819322
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 1 legs
- kind: translation
  direction_deg: 101.85
  chromosome:
  - 784e1d099069fc1ed60f55797c3257
  dx_mm: -0.10244166970359476
  dy_mm: 10.907163710950979
  yaw_deg: -2.439718983015042
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 2 legs
- kind: translation
  direction_deg: 173.85
  chromosome:
  - 7c3257784e1d099069fc1ed60f5579
  dx_mm: -11.696179507260235
  dy_mm: 1.5457749699644365
  yaw_deg: -2.6338910769313997
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 3 legs
- kind: translation
  direction_deg: 245.85
  chromosome:
  - 0f55797c3257784e1d099069fc1ed6
  dx_mm: -1.457059406409605
  dy_mm: -9.919296634688731
  yaw_deg: -0.9600299012935439
  fitness: 1.0539299348502509
  run: 45 mirrored, turned 4 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -11.70893850725177
  dy_mm: 2.7311068001544028
  yaw_deg: -0.15156681754171325
  fitness: 1.364054972564562
  run: 90 turned 1 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 6.6676108887711925
  dy_mm: -12.27552101353863
  yaw_deg: -0.07178774197556291
  fitness: 1.364054972564562
  run: 90 turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 12.202826203518502
  dy_mm: 5.27399186767647
  yaw_deg: -1.1403690772167268
  fitness: 1.364054972564562
  run: 90 turned 4 legs
- kind: translation
  direction_deg: 267.35
  chromosome:
  - 9d8d5bd143d6139f5192d4441ec51e
  dx_mm: 0.37208233631662946
  dy_mm: -15.549552291945892
  yaw_deg: 0.7183980627946471
  fitness: 1.364054972564562
  run: 90 mirrored, turned 0 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 11.07803454491705
  dy_mm: -4.672829593744477
  yaw_deg: 0.1515668350685645
  fitness: 1.364054972564562
  run: 90 mirrored, turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 8.23359260360673
  dy_mm: 11.874308168434554
  yaw_deg: 0.9861930969809106
  fitness: 1.364054972564562
  run: 90 mirrored, turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.772334565164258
  dy_mm: 11.439393192282427
  yaw_deg: 1.1403656973140728
  fitness: 1.364054972564562
  run: 90 mirrored, turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -12.610016208062504
  dy_mm: -6.012553864290481
  yaw_deg: 0.07160706178577782
  fitness: 1.364054972564562
  run: 90 mirrored, turned 4 legs
- kind: translation
  direction_deg: 207.91
  chromosome:
  - b554420376bc4b470a9526707f567a
  dx_mm: -9.327873770394309
  dy_mm: -1.1586014434135259
  yaw_deg: 0.664100434378602
  fitness: 1.2873426124112188
  run: 135 turned 1 legs
- kind: translation
  direction_deg: 279.91
  chromosome:
  - 7f567ab554420376bc4b470a952670
  dx_mm: -1.7408682371225983
  dy_mm: -14.814873649870083
  yaw_deg: 0.2185431909908881
  fitness: 1.2873426124112188
  run: 135 turned 2 legs
- kind: translation
  direction_deg: 351.91
  chromosome:
  - 9526707f567ab554420376bc4b470a
  dx_mm: 12.014732880686505
  dy_mm: -16.115248031353033
  yaw_deg: 0.9422270404497874
  fitness: 1.2873426124112188
  run: 135 turned 3 legs
- kind: translation
  direction_deg: 63.91
  chromosome:
  - 4b470a9526707f567ab554420376bc
  dx_mm: 13.740153741416353
  dy_mm: 13.362167656681306
  yaw_deg: -0.0908065136323699
  fitness: 1.2873426124112188
  run: 135 turned 4 legs
- kind: translation
  direction_deg: 224.09
  chromosome:
  - fc89434aabbd80a9856ad98fb4b8f5
  dx_mm: -7.300396795823294
  dy_mm: -13.008530490214778
  yaw_deg: -0.21838334388242175
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 0 legs
- kind: translation
  direction_deg: 296.09
  chromosome:
  - b4b8f5fc89434aabbd80a9856ad98f
  dx_mm: 6.877925890397796
  dy_mm: -6.435643167333606
  yaw_deg: -0.6584109396330804
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 1 legs
- kind: translation
  direction_deg: 8.09
  chromosome:
  - 6ad98fb4b8f5fc89434aabbd80a985
  dx_mm: 9.293717049718085
  dy_mm: 5.012230929826714
  yaw_deg: 0.14530331325688062
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 2 legs
- kind: translation
  direction_deg: 80.09
  chromosome:
  - 80a9856ad98fb4b8f5fc89434aabbd
  dx_mm: -3.2619328003393466
  dy_mm: 18.886480444076938
  yaw_deg: 0.09080650379532888
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 3 legs
- kind: translation
  direction_deg: 152.09
  chromosome:
  - 4aabbd80a9856ad98fb4b8f5fc8943
  dx_mm: -19.19241910085144
  dy_mm: -5.975423457100376
  yaw_deg: -0.9422284529881109
  fitness: 1.2873426124112188
  run: 135 mirrored, turned 4 legs
- kind: translation
  direction_deg: 251.71
  chromosome:
  - e985db6a928102a2e6a4a77127bea5
  dx_mm: -1.1506214778983685
  dy_mm: -8.068408204323411
  yaw_deg: -1.3330302046978435
  fitness: 1.6244796944550695
  run: 180 turned 1 legs
- kind: translation
  direction_deg: 323.71
  chromosome:
  - 27bea5e985db6a928102a2e6a4a771
  dx_mm: 6.929802620983172
  dy_mm: -7.0375072777772205
  yaw_deg: -0.2765443965244796
  fitness: 1.6244796944550695
  run: 180 turned 2 legs
- kind: translation
  direction_deg: 35.71
  chromosome:
  - a4a77127bea5e985db6a928102a2e6
  dx_mm: 8.948456679238205
  dy_mm: 10.10459300276781
  yaw_deg: -1.209698633869361
  fitness: 1.6244796944550695
  run: 180 turned 3 legs
- kind: translation
  direction_deg: 107.71
  chromosome:
  - 02a2e6a4a77127bea5e985db6a9281
  dx_mm: -7.866504791603724
  dy_mm: 12.855622088090588
  yaw_deg: -1.399067697229756
  fitness: 1.6244796944550695
  run: 180 turned 4 legs
- kind: translation
  direction_deg: 180.29
  chromosome:
  - 956d7e167a24d8415a5b588efd5d19
  dx_mm: -9.742871162894676
  dy_mm: -1.6202271548441396
  yaw_deg: 0.2765444102452308
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 0 legs
- kind: translation
  direction_deg: 252.29
  chromosome:
  - fd5d19956d7e167a24d8415a5b588e
  dx_mm: -3.8116194286331835
  dy_mm: -7.203797457419007
  yaw_deg: 1.3330302415519717
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 1 legs
- kind: translation
  direction_deg: 324.29
  chromosome:
  - 5b588efd5d19956d7e167a24d8415a
  dx_mm: 7.826239025980492
  dy_mm: -8.546923438928161
  yaw_deg: 2.19500474814528
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 2 legs
- kind: translation
  direction_deg: 36.29
  chromosome:
  - d8415a5b588efd5d19956d7e167a24
  dx_mm: 13.92031091654752
  dy_mm: 5.776594106238314
  yaw_deg: 1.3990705064730324
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 3 legs
- kind: translation
  direction_deg: 108.29
  chromosome:
  - 167a24d8415a5b588efd5d19956d7e
  dx_mm: -1.2993327149451712
  dy_mm: 13.43464080755869
  yaw_deg: 1.2098993460237972
  fitness: 1.6244796944550695
  run: 180 mirrored, turned 4 legs
- kind: translation
  direction_deg: 296.46
  chromosome:
  - b4b7f5fc89634aabbc80a9a46ad97f
  dx_mm: 5.873423530739487
  dy_mm: -9.100844572534402
  yaw_deg: -0.48907124116686057
  fitness: 1.1677202918528817
  run: 225 turned 1 legs
- kind: translation
  direction_deg: 8.46
  chromosome:
  - 6ad97fb4b7f5fc89634aabbc80a9a4
  dx_mm: 10.663106037342448
  dy_mm: 5.6434096392241395
  yaw_deg: 0.3154988551505178
  fitness: 1.1677202918528817
  run: 225 turned 2 legs
- kind: translation
  direction_deg: 80.46
  chromosome:
  - 80a9a46ad97fb4b7f5fc89634aabbc
  dx_mm: -2.6438568444755135
  dy_mm: 17.440955784981746
  yaw_deg: 0.22534907246682018
  fitness: 1.1677202918528817
  run: 225 turned 3 legs
- kind: translation
  direction_deg: 152.46
  chromosome:
  - 4aabbc80a9a46ad97fb4b7f5fc8963
  dx_mm: -18.799957415893374
  dy_mm: -4.398103033317671
  yaw_deg: -1.5564452733683893
  fitness: 1.1677202918528817
  run: 225 turned 4 legs
- kind: translation
  direction_deg: 135.54
  chromosome:
  - 03769c4b480a9526807f565bb55443
  dx_mm: -5.309520978980464
  dy_mm: 10.833230869362378
  yaw_deg: -0.31549877341057675
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 0 legs
- kind: translation
  direction_deg: 207.54
  chromosome:
  - b5544303769c4b480a9526807f565b
  dx_mm: -10.10401641035476
  dy_mm: -3.910352455211018
  yaw_deg: 0.4892352750168827
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 1 legs
- kind: translation
  direction_deg: 279.54
  chromosome:
  - 7f565bb5544303769c4b480a952680
  dx_mm: 0.22494441651770847
  dy_mm: -14.498872546839797
  yaw_deg: -0.2694752017230373
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 2 legs
- kind: translation
  direction_deg: 351.54
  chromosome:
  - 9526807f565bb5544303769c4b480a
  dx_mm: 12.62433074079734
  dy_mm: -14.608528498598023
  yaw_deg: 1.556446508006141
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 3 legs
- kind: translation
  direction_deg: 63.54
  chromosome:
  - 4b480a9526807f565bb5544303769c
  dx_mm: 12.390449962522991
  dy_mm: 12.556002593160827
  yaw_deg: -0.22534012596370923
  fitness: 1.1677202918528817
  run: 225 mirrored, turned 4 legs
- kind: translation
  direction_deg: 339.35
  chromosome:
  - 1ec51e9d8d5bd143d6139f5192d444
  dx_mm: 11.07803454491705
  dy_mm: -4.672829593744477
  yaw_deg: 0.1515668350685645
  fitness: 1.3640549618170654
  run: 270 turned 1 legs
- kind: translation
  direction_deg: 51.35
  chromosome:
  - 92d4441ec51e9d8d5bd143d6139f51
  dx_mm: 8.23359260360673
  dy_mm: 11.874308168434554
  yaw_deg: 0.9861930969809106
  fitness: 1.3640549618170654
  run: 270 turned 2 legs
- kind: translation
  direction_deg: 123.35
  chromosome:
  - 139f5192d4441ec51e9d8d5bd143d6
  dx_mm: -6.772334565164258
  dy_mm: 11.439393192282427
  yaw_deg: 1.1403656973140728
  fitness: 1.3640549618170654
  run: 270 turned 3 legs
- kind: translation
  direction_deg: 195.35
  chromosome:
  - d143d6139f5192d4441ec51e9d8d5b
  dx_mm: -12.610016208062504
  dy_mm: -6.012553864290481
  yaw_deg: 0.07160706178577782
  fitness: 1.3640549618170654
  run: 270 turned 4 legs
- kind: translation
  direction_deg: 92.65
  chromosome:
  - 6272a4e13ae16d2bbbec60ae2ebc29
  dx_mm: 0.31049819921302524
  dy_mm: 14.441167533402423
  yaw_deg: -0.9877183295137195
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 0 legs
- kind: translation
  direction_deg: 164.65
  chromosome:
  - 2ebc296272a4e13ae16d2bbbec60ae
  dx_mm: -11.70893850725177
  dy_mm: 2.7311068001544028
  yaw_deg: -0.15156681754171325
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 1 legs
- kind: translation
  direction_deg: 308.65
  chromosome:
  - 6d2bbbec60ae2ebc296272a4e13ae1
  dx_mm: 6.6676108887711925
  dy_mm: -12.27552101353863
  yaw_deg: -0.07178774197556291
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 3 legs
- kind: translation
  direction_deg: 20.65
  chromosome:
  - e13ae16d2bbbec60ae2ebc296272a4
  dx_mm: 12.202826203518502
  dy_mm: 5.27399186767647
  yaw_deg: -1.1403690772167268
  fitness: 1.3640549618170654
  run: 270 mirrored, turned 4 legs
- kind: translation
  direction_deg: 28.04
  chromosome:
  - 0a9076fc0ed60f54797c2462784d1d
  dx_mm: 0.16218545249547717
  dy_mm: -8.986101461667786
  yaw_deg: -0.7305870627908511
  fitness: 0.9678487958599022
  run: 315 turned 1 legs
- kind: translation
  direction_deg: 100.04
  chromosome:
  - 784d1d0a9076fc0ed60f54797c2462
  dx_mm: 0.05404389978513399
  dy_mm: 12.037646028825996
  yaw_deg: -2.720367541421009
  fitness: 0.9678487958599022
  run: 315 turned 2 legs
- kind: translation
  direction_deg: 172.04
  chromosome:
  - 7c2462784d1d0a9076fc0ed60f5479
  dx_mm: -12.671931141382558
  dy_mm: 2.751876392229586
  yaw_deg: -3.106300808813285
  fitness: 0.9678487958599022
  run: 315 turned 3 legs
- kind: translation
  direction_deg: 244.04
  chromosome:
  - 0f54797c2462784d1d0a9076fc0ed6
  dx_mm: -2.524512422093748
  dy_mm: -8.321080610969016
  yaw_deg: -1.3824688703243975
  fitness: 0.9678487958599022
  run: 315 turned 4 legs
- kind: translation
  direction_deg: 43.96
  chromosome:
  - 03f129f56f8987b2e283db9df0ab86
  dx_mm: 7.031828317009854
  dy_mm: 9.770426126229227
  yaw_deg: 2.720367604269538
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 0 legs
- kind: translation
  direction_deg: 115.96
  chromosome:
  - f0ab8603f129f56f8987b2e283db9d
  dx_mm: -5.4131090360392555
  dy_mm: -7.1745790390471385
  yaw_deg: 0.73058728016294
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 1 legs
- kind: translation
  direction_deg: 187.96
  chromosome:
  - 83db9df0ab8603f129f56f8987b2e2
  dx_mm: 0.06522380835959796
  dy_mm: -0.3630174624149165
  yaw_deg: -0.1846863513782523
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 2 legs
- kind: translation
  direction_deg: 259.96
  chromosome:
  - 87b2e283db9df0ab8603f129f56f89
  dx_mm: -2.8486349785063645
  dy_mm: -8.215766815966171
  yaw_deg: 1.3824689080558852
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 3 legs
- kind: translation
  direction_deg: 331.96
  chromosome:
  - f56f8987b2e283db9df0ab8603f129
  dx_mm: 11.869312312283338
  dy_mm: -5.2220590013282155
  yaw_deg: 3.1062995236553856
  fitness: 0.9678487958599022
  run: 315 mirrored, turned 4 legs
- kind: translation
  direction_deg: 354.43
  chromosome:
  - 81dd4046f6c834b2b8e4f7674cb922
  dx_mm: 13.453691687361651
  dy_mm: 1.2692135268098845
  yaw_deg: -1.4757025596021203
  run: 'evolved with leg 0 limp: 0'
- kind: translation
  direction_deg: 50.89
  chromosome:
  - 02e038f55f769890c383dbbbf0ab83
  dx_mm: 5.323707325410886
  dy_mm: 16.08702927278589
  yaw_deg: 4.745404036839727
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 90.8
  chromosome:
  - 194071483ee414edc357f71d5295e6
  dx_mm: -10.928878663546405
  dy_mm: 21.453418651282398
  yaw_deg: 0.9658052765798643
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 116.65
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -4.025922602000859
  dy_mm: 8.59030024815641
  yaw_deg: -1.433043376491986
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 186.63
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: 2.0457769622583872
  dy_mm: 14.474632656073332
  yaw_deg: -0.6024098997635678
  run: 'evolved with leg 0 limp: 180'
- kind: translation
  direction_deg: 66.43
  chromosome:
  - 4cb92281dd4046f6c834b2b8e4f767
  dx_mm: 4.590968842410673
  dy_mm: 13.00000630349977
  yaw_deg: 0.5377424640134016
  run: 'evolved with leg 0 limp: 0 turned 1 legs'
- kind: translation
  direction_deg: 210.43
  chromosome:
  - 34b2b8e4f7674cb92281dd4046f6c8
  dx_mm: -14.50321129906401
  dy_mm: -4.994112385904483
  yaw_deg: -0.42684530151692146
  run: 'evolved with leg 0 limp: 0 turned 3 legs'
- kind: translation
  direction_deg: 282.43
  chromosome:
  - 46f6c834b2b8e4f7674cb92281dd40
  dx_mm: 11.422116198252654
  dy_mm: -6.103897936787942
  yaw_deg: -0.40036141256795343
  run: 'evolved with leg 0 limp: 0 turned 4 legs'
- kind: translation
  direction_deg: 77.57
  chromosome:
  - b909377e22bfb346dd1b0898cb4d47
  dx_mm: 3.9270401788211604
  dy_mm: 13.215729742628614
  yaw_deg: -0.5377424520060943
  run: 'evolved with leg 0 limp: 0 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 149.57
  chromosome:
  - cb4d47b909377e22bfb346dd1b0898
  dx_mm: -10.138240200196535
  dy_mm: 8.934696858339805
  yaw_deg: 1.475702553794017
  run: 'evolved with leg 0 limp: 0 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 221.57
  chromosome:
  - 1b0898cb4d47b909377e22bfb346dd
  dx_mm: -12.828467328853984
  dy_mm: 1.7755942328680487
  yaw_deg: 0.400361417603179
  run: 'evolved with leg 0 limp: 0 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 293.57
  chromosome:
  - b346dd1b0898cb4d47b909377e22bf
  dx_mm: 8.797878804288835
  dy_mm: -12.565095559689155
  yaw_deg: 0.4268453141002473
  run: 'evolved with leg 0 limp: 0 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 122.79
  chromosome:
  - f0ab8302e038f55f769890c383dbbb
  dx_mm: -3.7139740267884207
  dy_mm: -5.15317172099778
  yaw_deg: 1.1052501446133551
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 194.88
  chromosome:
  - 83dbbbf0ab8302e038f55f769890c3
  dx_mm: -3.1287643517805113
  dy_mm: -1.6305877517296936
  yaw_deg: 0.20747801066471788
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 266.86
  chromosome:
  - 9890c383dbbbf0ab8302e038f55f76
  dx_mm: -0.2361395056738098
  dy_mm: -12.02078161121707
  yaw_deg: 0.5742718480567346
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 338.9
  chromosome:
  - f55f769890c383dbbbf0ab8302e038
  dx_mm: 14.302479453080522
  dy_mm: -5.026982515568189
  yaw_deg: 3.950739462062374
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 309.19
  chromosome:
  - fd1fc70f547c7c2444676f3c0aa089
  dx_mm: 1.5727853432449854
  dy_mm: -3.158210691267757
  yaw_deg: -0.2074775424169811
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 21.11
  chromosome:
  - 0aa089fd1fc70f547c7c2444676f3c
  dx_mm: -0.024250391599324295
  dy_mm: -6.351970681396397
  yaw_deg: -1.105254122624346
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 93.24
  chromosome:
  - 676f3c0aa089fd1fc70f547c7c2444
  dx_mm: 5.148682481443155
  dy_mm: 16.14382884596514
  yaw_deg: -4.745402164763197
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 165.12
  chromosome:
  - 7c2444676f3c0aa089fd1fc70f547c
  dx_mm: -14.526722410231972
  dy_mm: 4.341103713640235
  yaw_deg: -3.950844792604614
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 237.2
  chromosome:
  - 0f547c7c2444676f3c0aa089fd1fc7
  dx_mm: -6.87462227226741
  dy_mm: -9.86385871282928
  yaw_deg: -0.5742823090354274
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 162.8
  chromosome:
  - 5295e6194071483ee414edc357f71d
  dx_mm: -6.526340746997293
  dy_mm: 0.14733674358295376
  yaw_deg: 0.5020367396654917
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 234.8
  chromosome:
  - 57f71d5295e6194071483ee414edc3
  dx_mm: -5.7014526882466035
  dy_mm: -20.815557251253203
  yaw_deg: 0.9656224231785444
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 306.8
  chromosome:
  - 14edc357f71d5295e6194071483ee4
  dx_mm: 12.207615564362486
  dy_mm: -14.286727225259167
  yaw_deg: 1.3751499774814293
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 269.2
  chromosome:
  - e6bf8ead6a19a808e2eb123cb7c11b
  dx_mm: -7.622505435994299
  dy_mm: -20.191369349864413
  yaw_deg: -0.9656224360521961
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 341.2
  chromosome:
  - b7c11be6bf8ead6a19a808e2eb123c
  dx_mm: 5.366522955386515
  dy_mm: -3.7168890315233236
  yaw_deg: -0.5020367429168555
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 53.2
  chromosome:
  - eb123cb7c11be6bf8ead6a19a808e2
  dx_mm: 21.451651624266567
  dy_mm: 10.932346577330662
  yaw_deg: -0.9658052965418162
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 125.2
  chromosome:
  - a808e2eb123cb7c11be6bf8ead6a19
  dx_mm: -8.37301682735469
  dy_mm: 21.026730159880195
  yaw_deg: 1.3656337848035123
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 197.2
  chromosome:
  - ad6a19a808e2eb123cb7c11be6bf8e
  dx_mm: -18.273696018114876
  dy_mm: -4.382748786178009
  yaw_deg: -1.37514998542504
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 188.65
  chromosome:
  - a652330397bb4b46179527707f565c
  dx_mm: -12.109391944639611
  dy_mm: -1.8602853692420762
  yaw_deg: -0.28601198280700324
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 44.65
  chromosome:
  - 4b46179527707f565ca652330397bb
  dx_mm: 10.109327681037328
  dy_mm: 11.277113963615772
  yaw_deg: -0.07965556719708267
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 243.34
  chromosome:
  - fc684459adcc80a9a36ad88fb4b9e8
  dx_mm: -7.94941520026446
  dy_mm: -15.4569292619241
  yaw_deg: 0.05435255605284822
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 315.35
  chromosome:
  - b4b9e8fc684459adcc80a9a36ad88f
  dx_mm: 8.677882655558147
  dy_mm: -8.61440422137725
  yaw_deg: 0.2903730989426269
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 27.34
  chromosome:
  - 6ad88fb4b9e8fc684459adcc80a9a3
  dx_mm: 8.3062658035428
  dy_mm: 4.583356199454382
  yaw_deg: 1.4330483056517072
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 99.34
  chromosome:
  - 80a9a36ad88fb4b9e8fc684459adcc
  dx_mm: -1.5500952582038456
  dy_mm: 15.065445926219606
  yaw_deg: 0.07964840242940165
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 258.63
  chromosome:
  - 0694b185aa79f87a5bd51fe46319be
  dx_mm: 3.256795037406245
  dy_mm: 0.7989340587801683
  yaw_deg: 1.1318945500398767
  run: 'evolved with leg 0 limp: 180 turned 1 legs'
- kind: translation
  direction_deg: 330.63
  chromosome:
  - 6319be0694b185aa79f87a5bd51fe4
  dx_mm: 8.778310862131834
  dy_mm: 17.560103592917713
  yaw_deg: 1.8502522772344405
  run: 'evolved with leg 0 limp: 180 turned 2 legs'
- kind: translation
  direction_deg: 42.64
  chromosome:
  - d51fe46319be0694b185aa79f87a5b
  dx_mm: -1.83605897068656
  dy_mm: -1.8589915936863428
  yaw_deg: 0.3817974344492471
  run: 'evolved with leg 0 limp: 180 turned 3 legs'
- kind: translation
  direction_deg: 114.63
  chromosome:
  - f87a5bd51fe46319be0694b185aa79
  dx_mm: -0.3999495903150716
  dy_mm: -0.941914487739818
  yaw_deg: 0.6661685398988918
  run: 'evolved with leg 0 limp: 180 turned 4 legs'
- kind: translation
  direction_deg: 245.37
  chromosome:
  - 0785a47a5586f96b4e9ce6412ae01b
  dx_mm: -2.171264834801039
  dy_mm: 2.562668704598267
  yaw_deg: -1.1330525428578198
  run: 'evolved with leg 0 limp: 180 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 317.36
  chromosome:
  - 2ae01b0785a47a5586f96b4e9ce641
  dx_mm: 6.862922824759823
  dy_mm: 12.91942015934751
  yaw_deg: 0.603533564688419
  run: 'evolved with leg 0 limp: 180 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 29.37
  chromosome:
  - 9ce6412ae01b0785a47a5586f96b4e
  dx_mm: -0.23008709047727566
  dy_mm: -0.9971022942879839
  yaw_deg: -0.6661634171906345
  run: 'evolved with leg 0 limp: 180 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 101.37
  chromosome:
  - f96b4e9ce6412ae01b0785a47a5586
  dx_mm: 0.39271503366100596
  dy_mm: -2.583164027297235
  yaw_deg: -0.38179744137666516
  run: 'evolved with leg 0 limp: 180 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 54.26
  chromosome:
  - 4b05189528727d565ea652430398bb
  dx_mm: 7.410649149990764
  dy_mm: 13.29614281552201
  yaw_deg: 1.7974100032540088
  run: 'evolved with leg 0 limp: 45'
- kind: translation
  direction_deg: 99.22
  chromosome:
  - 158a04e8616a5b69affd6c1a956d7f
  dx_mm: -4.108890299349479
  dy_mm: 15.098447257438968
  yaw_deg: 0.9728986693297563
  run: 'evolved with leg 0 limp: 90'
- kind: translation
  direction_deg: 155.29
  chromosome:
  - 2ebc28417194e12bd06b2bbbec62bf
  dx_mm: -13.253798709372846
  dy_mm: -0.32155761137581285
  yaw_deg: -0.4164071474179776
  run: 'evolved with leg 0 limp: 135'
- kind: translation
  direction_deg: 126.26
  chromosome:
  - 0398bb4b05189528727d565ea65243
  dx_mm: -6.854846358201025
  dy_mm: 10.341944447373265
  yaw_deg: -0.9601743926657527
  run: 'evolved with leg 0 limp: 45 turned 1 legs'
- kind: translation
  direction_deg: 198.26
  chromosome:
  - a652430398bb4b05189528727d565e
  dx_mm: -4.454532860873439
  dy_mm: -2.288712755452086
  yaw_deg: 0.8800876076598255
  run: 'evolved with leg 0 limp: 45 turned 2 legs'
- kind: translation
  direction_deg: 270.26
  chromosome:
  - 7d565ea652430398bb4b0518952872
  dx_mm: 2.8038352187024342
  dy_mm: -15.03846088874198
  yaw_deg: 1.0910939849495358
  run: 'evolved with leg 0 limp: 45 turned 3 legs'
- kind: translation
  direction_deg: 342.26
  chromosome:
  - 9528727d565ea652430398bb4b0518
  dx_mm: 13.178226434385506
  dy_mm: -7.978430704207499
  yaw_deg: 1.6680734428334214
  run: 'evolved with leg 0 limp: 45 turned 4 legs'
- kind: translation
  direction_deg: 305.74
  chromosome:
  - b4fae7fc674459adbc82a9a16ad78d
  dx_mm: 2.2454703816951076
  dy_mm: -4.447020492268013
  yaw_deg: -0.8757052413610404
  run: 'evolved with leg 0 limp: 45 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 17.74
  chromosome:
  - 6ad78db4fae7fc674459adbc82a9a1
  dx_mm: 11.624822426000707
  dy_mm: 4.338055380668356
  yaw_deg: 0.960176996706921
  run: 'evolved with leg 0 limp: 45 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 89.74
  chromosome:
  - 82a9a16ad78db4fae7fc674459adbc
  dx_mm: 1.8199349346168594
  dy_mm: 15.112674832000685
  yaw_deg: -1.7974084796598895
  run: 'evolved with leg 0 limp: 45 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 161.74
  chromosome:
  - 59adbc82a9a16ad78db4fae7fc6744
  dx_mm: -15.350982872361989
  dy_mm: 1.291240669431355
  yaw_deg: -1.668074856741893
  run: 'evolved with leg 0 limp: 45 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 233.74
  chromosome:
  - fc674459adbc82a9a16ad78db4fae7
  dx_mm: -11.107707754768462
  dy_mm: -10.51826695331012
  yaw_deg: -1.0910977543766376
  run: 'evolved with leg 0 limp: 45 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 171.23
  chromosome:
  - 956d7f158a04e8616a5b69affd6c1a
  dx_mm: -12.05714491788894
  dy_mm: -4.3944679771776105
  yaw_deg: -0.46532986599340165
  run: 'evolved with leg 0 limp: 90 turned 1 legs'
- kind: translation
  direction_deg: 243.23
  chromosome:
  - fd6c1a956d7f158a04e8616a5b69af
  dx_mm: -4.3796791711868135
  dy_mm: -11.791688826570635
  yaw_deg: 0.8688179072892633
  run: 'evolved with leg 0 limp: 90 turned 2 legs'
- kind: translation
  direction_deg: 315.23
  chromosome:
  - 5b69affd6c1a956d7f158a04e8616a
  dx_mm: 6.334505477329579
  dy_mm: -3.8646503643846684
  yaw_deg: 4.042038454817426
  run: 'evolved with leg 0 limp: 90 turned 3 legs'
- kind: translation
  direction_deg: 27.23
  chromosome:
  - e8616a5b69affd6c1a956d7f158a04
  dx_mm: 13.885467636033084
  dy_mm: 6.265433521658413
  yaw_deg: -0.15695897664929612
  run: 'evolved with leg 0 limp: 90 turned 4 legs'
- kind: translation
  direction_deg: 260.78
  chromosome:
  - ea75fb6a92800293e5a49650179e95
  dx_mm: -3.3877460594895235
  dy_mm: -12.11398742250476
  yaw_deg: -0.8688178514681104
  run: 'evolved with leg 0 limp: 90 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 332.78
  chromosome:
  - 179e95ea75fb6a92800293e5a49650
  dx_mm: 7.171431662229082
  dy_mm: -10.642211296394532
  yaw_deg: 0.4653298791012025
  run: 'evolved with leg 0 limp: 90 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 44.77
  chromosome:
  - a49650179e95ea75fb6a92800293e5
  dx_mm: 12.198770611052586
  dy_mm: 9.799688866287749
  yaw_deg: -0.9728726120609715
  run: 'evolved with leg 0 limp: 90 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 116.77
  chromosome:
  - 0293e5a49650179e95ea75fb6a9280
  dx_mm: -7.55068980729263
  dy_mm: 13.230417899205019
  yaw_deg: 0.1570887034582555
  run: 'evolved with leg 0 limp: 90 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 188.77
  chromosome:
  - 6a92800293e5a49650179e95ea75fb
  dx_mm: -7.396317424930024
  dy_mm: 0.5967476643911283
  yaw_deg: -4.042045455216369
  run: 'evolved with leg 0 limp: 90 mirrored, turned 4 legs'
- kind: translation
  direction_deg: 227.29
  chromosome:
  - ec62bf2ebc28417194e12bd06b2bbb
  dx_mm: -4.301141524174935
  dy_mm: -11.587865438400547
  yaw_deg: -0.7010319378824683
  run: 'evolved with leg 0 limp: 135 turned 1 legs'
- kind: translation
  direction_deg: 299.29
  chromosome:
  - 6b2bbbec62bf2ebc28417194e12bd0
  dx_mm: 6.562771085058378
  dy_mm: -13.203650442476928
  yaw_deg: 1.5508077741432604
  run: 'evolved with leg 0 limp: 135 turned 2 legs'
- kind: translation
  direction_deg: 11.29
  chromosome:
  - e12bd06b2bbbec62bf2ebc28417194
  dx_mm: 14.588767263558886
  dy_mm: 1.378218700149183
  yaw_deg: 0.815735182558065
  run: 'evolved with leg 0 limp: 135 turned 3 legs'
- kind: translation
  direction_deg: 83.29
  chromosome:
  - 417194e12bd06b2bbbec62bf2ebc28
  dx_mm: -0.1561172023295349
  dy_mm: 16.38244481388203
  yaw_deg: 1.7354765829123733
  run: 'evolved with leg 0 limp: 135 turned 4 legs'
- kind: translation
  direction_deg: 204.71
  chromosome:
  - d143d7139d4094d4441ed42fbe8e6b
  dx_mm: -13.070304379286625
  dy_mm: -6.824477536785109
  yaw_deg: -1.550807782330152
  run: 'evolved with leg 0 limp: 135 mirrored, turned 0 legs'
- kind: translation
  direction_deg: 276.71
  chromosome:
  - be8e6bd143d7139d4094d4441ed42f
  dx_mm: -3.329275263454573
  dy_mm: -11.904445155557958
  yaw_deg: 0.70020506726712
  run: 'evolved with leg 0 limp: 135 mirrored, turned 1 legs'
- kind: translation
  direction_deg: 348.71
  chromosome:
  - 1ed42fbe8e6bd143d7139d4094d444
  dx_mm: 10.533541522010513
  dy_mm: -8.050533035668916
  yaw_deg: 0.41640716578129744
  run: 'evolved with leg 0 limp: 135 mirrored, turned 2 legs'
- kind: translation
  direction_deg: 60.71
  chromosome:
  - 94d4441ed42fbe8e6bd143d7139d40
  dx_mm: 9.755660921171692
  dy_mm: 13.161912941205333
  yaw_deg: -1.7354766091410592
  run: 'evolved with leg 0 limp: 135 mirrored, turned 3 legs'
- kind: translation
  direction_deg: 132.71
  chromosome:
  - 139d4094d4441ed42fbe8e6bd143d7
  dx_mm: -10.992464024073612
  dy_mm: 9.690064628256415
  yaw_deg: -0.8157351628021391
  run: 'evolved with leg 0 limp: 135 mirrored, turned 4 legs'
