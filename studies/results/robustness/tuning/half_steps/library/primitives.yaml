source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.6746370511884088
  max_error_deg: 1.164190368847342
  rounds: 9
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - b33c2f68cee77489a39657cd734c92
  dx_mm: 9.88283983841925
  dy_mm: 0.5118188502388036
  yaw_deg: 0.014950910622945651
  fitness: 4.903981808004852
  rank: 0
  run: ../rescored/direction_000
  from_initial:
    dx_mm: 9.054896942375118
    dy_mm: -0.05006590737433587
    yaw_deg: -0.07277419586688955
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 82a5be7c2311aeb8da3ac1351eac3b
  dx_mm: 7.474757495477193
  dy_mm: 7.732338300808074
  yaw_deg: -2.475392771029343
  fitness: 3.24947749128982
  rank: 0
  run: ../rescored/direction_045
  from_initial:
    dx_mm: 7.470891183004408
    dy_mm: 7.684067462644184
    yaw_deg: -2.60485574229973
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 2a2072583cdc17fe0a57bd2b62bf55
  dx_mm: -1.9806222032280072
  dy_mm: 9.772064634138875
  yaw_deg: 0.29094712735367356
  fitness: 5.476407528876369
  rank: 8
  run: ../rescored/direction_090
  from_initial:
    dx_mm: -1.2129901602872615
    dy_mm: 8.801620491877083
    yaw_deg: 0.4301355445348367
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 97c7b294f70ab870b4afc141e13d48
  dx_mm: -7.632448050959751
  dy_mm: 6.396295470454087
  yaw_deg: 0.6842708171183896
  fitness: 4.283545345132423
  rank: 0
  run: ../rescored/direction_135
  from_initial:
    dx_mm: -6.699057520050698
    dy_mm: 6.95845782366356
    yaw_deg: 0.26969554524751405
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a829216b299a4c2d127bca4f9559f
  dx_mm: -9.882080401652132
  dy_mm: 1.1576514858195937
  yaw_deg: -0.6708092826039675
  fitness: 2.0844322372071122
  rank: 0
  run: ../rescored/direction_180
  from_initial:
    dx_mm: -10.527517389078977
    dy_mm: 0.34747631137435514
    yaw_deg: -0.44871030018701386
- kind: translation
  direction_deg: 225.0
  chromosome:
  - ec7a374a8bce909b2c5b99b383da49
  dx_mm: -6.978779401232844
  dy_mm: -7.267115086081027
  yaw_deg: -0.6092878215830102
  fitness: 1.8644502940478858
  rank: 0
  run: ../rescored/direction_225
  from_initial:
    dx_mm: -7.48406526476895
    dy_mm: -7.040787728540449
    yaw_deg: -0.8558583556474939
- kind: translation
  direction_deg: 270.0
  chromosome:
  - cd99e594c41ab51f9e2ae90496c557
  dx_mm: -0.37397159789785356
  dy_mm: -10.471872248728506
  yaw_deg: -1.7597658608888964
  fitness: 3.8540382493347725
  rank: 0
  run: ../rescored/direction_270
  from_initial:
    dx_mm: 0.15141065334866366
    dy_mm: -10.1220151110571
    yaw_deg: -2.1648241510407127
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc1ec40f657a7c3482784e1d099068
  dx_mm: 7.230296956170367
  dy_mm: -7.893011355974377
  yaw_deg: -0.9681824343094368
  fitness: 2.764613712143484
  rank: 0
  run: ../rescored/direction_315
  from_initial:
    dx_mm: 7.322278741151021
    dy_mm: -8.08628338883044
    yaw_deg: -0.8822306830646962
