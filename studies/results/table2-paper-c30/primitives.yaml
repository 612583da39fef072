source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.5079510018248503
  max_error_deg: 0.7905721097910867
  rounds: 5
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d129da325ef1a08b9cc3e24b9091d
  dx_mm: 21.141069878021973
  dy_mm: 0.2889775193448737
  yaw_deg: -0.5428252264610641
  fitness: 1.6118068838104336
  rank: 1
  run: direction_000
  from_initial:
    dx_mm: 20.06399266093135
    dy_mm: 0.25636006825587837
    yaw_deg: -0.6457159178028442
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e11af66f8487c1e183cbbcf0aa84
  dx_mm: 15.266706867522593
  dy_mm: 14.373949531104913
  yaw_deg: 2.3625952021324075
  fitness: 1.9237221373453348
  rank: 0
  run: direction_045
  from_initial:
    dx_mm: 14.74925901012636
    dy_mm: 14.295252538509263
    yaw_deg: 2.2825423391957473
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6651dcf130ba9bc70af874f32eb3a2
  dx_mm: -1.1534854796166234
  dy_mm: 20.119345301931787
  yaw_deg: -1.6211489637019847
  fitness: 2.5536379058942105
  rank: 1
  run: seed_3/direction_090
  from_initial:
    dx_mm: -0.3807320624764968
    dy_mm: 19.63564512459372
    yaw_deg: -1.5886980509086623
- kind: translation
  direction_deg: 135.0
  chromosome:
  - b78cd79779f1882943a7042629b295
  dx_mm: -13.951934785671412
  dy_mm: 12.733256680273534
  yaw_deg: -1.3351615338229665
  fitness: 3.6408163393481128
  rank: 0
  run: direction_135
  from_initial:
    dx_mm: -14.583539838539636
    dy_mm: 13.500626133744623
    yaw_deg: -1.7410686241382325
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 85a8a8f78b7fd51fd0731abc0675d3
  dx_mm: -19.041171154560793
  dy_mm: -0.551201941598793
  yaw_deg: -0.12910764456285112
  fitness: 1.6670155893910041
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -19.84946103774119
    dy_mm: -0.8205537960505237
    yaw_deg: 0.13736435870064745
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89474aabcd90aa746ab9aeb4bae7
  dx_mm: -14.320463404140654
  dy_mm: -14.692911840323475
  yaw_deg: 0.269978926057613
  fitness: 1.810850277849977
  rank: 0
  run: direction_225
  from_initial:
    dx_mm: -14.073394469319071
    dy_mm: -14.355354116243278
    yaw_deg: 0.04724030974244239
- kind: translation
  direction_deg: 270.0
  chromosome:
  - c5e429755de0fae063c580c03cf17d
  - 78a008755deab9e074c589c53df234
  dx_mm: 0.17432181324309393
  dy_mm: -17.484125099910653
  yaw_deg: -2.3038929779849964
  fitness: 3.7019255369862956
  rank: 2
  run: direction_270
  from_initial:
    dx_mm: 0.8855011378915923
    dy_mm: -18.843702424828503
    yaw_deg: -2.182992590091127
- kind: translation
  direction_deg: 315.0
  chromosome:
  - 36cc1e4d16ae4df00306240868ab26
  dx_mm: 14.19607878043482
  dy_mm: -13.472168438878814
  yaw_deg: 3.749758462072109
  fitness: 2.6413307752917934
  rank: 0
  run: direction_315
  from_initial:
    dx_mm: 13.8878687424399
    dy_mm: -13.691807286491661
    yaw_deg: 3.763928036366765
