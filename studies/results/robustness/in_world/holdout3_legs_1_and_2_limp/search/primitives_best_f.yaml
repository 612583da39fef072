source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 8d119fb346dd191697a81d47980816
  dx_mm: 1.6916018182066475
  dy_mm: -0.4146098934468851
  yaw_deg: 0.5390371031215779
  fitness: 19.82863159832816
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03f13af47f8887c0b483cd9df09a72
  dx_mm: 6.035135371983097
  dy_mm: 11.57143796466751
  yaw_deg: 6.549639482969091
  fitness: 13.56116881971532
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 1a4041583dc215fed857f71a62a7e5
  dx_mm: -5.170811616975305
  dy_mm: 13.274533381934058
  yaw_deg: -0.6855026049009897
  fitness: 16.88355524682519
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0177c94a57099537715f566db45340
  dx_mm: -10.42534454098545
  dy_mm: 12.663416685644151
  yaw_deg: 1.438843236017014
  fitness: 8.801623926851057
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a3386f76a3f8ae5412ae02e18a3b1
  dx_mm: -1.7582661568392646
  dy_mm: 1.2853321607697026
  yaw_deg: -0.4514750558272707
  fitness: 21.525021303864268
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89654a8e9e8099956bdb8bb4b8d7
  dx_mm: -13.731301555395197
  dy_mm: -10.512353166003278
  yaw_deg: 2.337213458951853
  fitness: 24.25745484595582
  rank: 0
  run: direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - d4efbf8d6b28a817f6e90157c7c324
  dx_mm: 5.80148647827872
  dy_mm: -13.708043291361673
  yaw_deg: -1.1011844517943628
  fitness: 15.466981915571523
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc1ee60f278a7d4556784e1d099159
  dx_mm: -7.381145740699859
  dy_mm: 1.8732707544201985
  yaw_deg: 1.2705765076089792
  fitness: 31.98024716420531
  rank: 0
  run: direction_315
