source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 0->90
  - 0->180
  - 0->225
  - 0->270
  - 0->315
  - 45->90
  - 45->225
  - 45->270
  - 45->315
  - 90->90
  - 90->180
  - 90->270
  - 90->315
  - 135->45
  - 135->90
  - 135->180
  - 135->225
  - 135->270
  - 135->315
  - 180->45
  - 180->90
  - 180->180
  - 180->225
  - 180->270
  - 180->315
  - 225->45
  - 225->90
  - 225->135
  - 225->180
  - 225->225
  - 225->315
  - 270->90
  - 270->135
  - 270->180
  - 270->225
  - 270->270
  - 270->315
  - 315->90
  - 315->135
  - 315->180
  - 315->225
  - 315->270
  - 315->315
  max_error_mm: 13.122093597901642
  max_error_deg: 4.235354856651237
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 8d119fb346dd191697a81d47980816
  dx_mm: 2.2960059809341695
  dy_mm: -0.037523218242208396
  yaw_deg: 0.5598069111722452
  fitness: 19.82863159832816
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 1.6916018182066475
    dy_mm: -0.4146098934468851
    yaw_deg: 0.5390371031215779
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03f13af46f8887c0b483cd9df09a72
  dx_mm: 5.463833116222858
  dy_mm: 10.988244783093318
  yaw_deg: 6.5024940269805205
  fitness: 13.56116881971532
  rank: 0
  run: direction_045
  from_initial:
    dx_mm: 6.035135371983097
    dy_mm: 11.57143796466751
    yaw_deg: 6.549639482969091
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 1a4041583cc215fed857f71a62a7e5
  dx_mm: -4.822837979785172
  dy_mm: 10.254025347518041
  yaw_deg: -0.4446456731219975
  fitness: 16.88355524682519
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: -5.170811616975305
    dy_mm: 13.274533381934058
    yaw_deg: -0.6855026049009897
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0177c94a57099537715f566db45340
  dx_mm: -11.994367875021517
  dy_mm: 11.386951916115633
  yaw_deg: 1.3106489834190718
  fitness: 8.801623926851057
  rank: 0
  run: direction_135
  from_initial:
    dx_mm: -10.42534454098545
    dy_mm: 12.663416685644151
    yaw_deg: 1.438843236017014
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a3386f76a3f8ae5412ae02e18a3b1
  dx_mm: -1.1909928481752492
  dy_mm: 1.0132260750832576
  yaw_deg: -0.35362082734119316
  fitness: 21.525021303864268
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -1.7582661568392646
    dy_mm: 1.2853321607697026
    yaw_deg: -0.4514750558272707
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89654a8e9e8099956bdb8bb4b8d7
  dx_mm: -10.528522693903582
  dy_mm: -5.84550800992673
  yaw_deg: 2.1801861250027748
  fitness: 24.25745484595582
  rank: 0
  run: direction_225
  from_initial:
    dx_mm: -13.731301555395197
    dy_mm: -10.512353166003278
    yaw_deg: 2.337213458951853
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4efbf8d6b28a807f6e90157c7c324
  dx_mm: -2.157535501399759
  dy_mm: -5.89280634430721
  yaw_deg: 0.0049100210200121175
  fitness: 15.466981915571523
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: 5.80148647827872
    dy_mm: -13.708043291361673
    yaw_deg: -1.1011844517943628
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc1ee60f278a7d4556784e1d099159
  dx_mm: 3.6522053439759325
  dy_mm: 1.982755817731104
  yaw_deg: -0.1902079049822108
  fitness: 31.98024716420531
  rank: 0
  run: direction_315
  from_initial:
    dx_mm: -7.381145740699859
    dy_mm: 1.8732707544201985
    yaw_deg: 1.2705765076089792
