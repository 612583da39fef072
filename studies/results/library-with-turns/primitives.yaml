source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.1560363080205542
  max_error_deg: 1.3503848807362233
  rounds: 30
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 1e7fbe4953cf182ce3be71e0a7c6c8
  dx_mm: 19.120529598796878
  dy_mm: 1.309955182946851
  yaw_deg: 1.7065762109960554
  fitness: 3.1564213064605546
  rank: 0
  run: ../table2-paper/direction_000
  from_initial:
    dx_mm: 19.556982849182013
    dy_mm: 1.404560876770541
    yaw_deg: 1.6041699196082928
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 80f5af79e267c6eb59a4b6e553343b
  dx_mm: 12.166914091000212
  dy_mm: 14.395811276228137
  yaw_deg: -3.395797251738654
  fitness: 6.2887621900914255
  rank: 2
  run: ../table2-paper/direction_045
  from_initial:
    dx_mm: 12.263530999117833
    dy_mm: 14.752692725967643
    yaw_deg: -3.207657773418247
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 94b4a61ba1a1ef1e4c855a162dbbdc
  dx_mm: -1.9918396076047278
  dy_mm: 19.1569319873255
  yaw_deg: -1.2129979346447686
  fitness: 7.19082250392004
  rank: 2
  run: ../table2-paper/direction_090
  from_initial:
    dx_mm: -1.7665601143006158
    dy_mm: 20.87777880113827
    yaw_deg: -1.6916777346182772
- kind: translation
  direction_deg: 135.0
  chromosome:
  - b7f906139551ae0dda6ad4cd3d87d2
  dx_mm: -14.310721076434085
  dy_mm: 13.230350997815712
  yaw_deg: 5.600174252290921
  fitness: 8.642310951845582
  rank: 11
  run: ../table2-paper/direction_135
  from_initial:
    dx_mm: -14.605410246345917
    dy_mm: 13.373256563951312
    yaw_deg: 5.60772265476747
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 4dc29e10e716362e2b7f81436b2dd1
  dx_mm: -22.055348777359505
  dy_mm: 2.5360028243336794
  yaw_deg: 4.368707838622921
  fitness: 7.1758613179932045
  rank: 2
  run: ../table2-paper/direction_180
  from_initial:
    dx_mm: -20.80062287527739
    dy_mm: 2.359182948520729
    yaw_deg: 4.4974426705425685
- kind: translation
  direction_deg: 225.0
  chromosome:
  - dc0fa584c5b3b170d42aedd19b96cd
  dx_mm: -14.874900117150316
  dy_mm: -13.435074942123485
  yaw_deg: 0.217213997143053
  fitness: 4.83640280962725
  rank: 0
  run: ../table2-paper/direction_225
  from_initial:
    dx_mm: -14.472684150969148
    dy_mm: -12.813617749103177
    yaw_deg: -0.10198209966817622
- kind: translation
  direction_deg: 270.0
  chromosome:
  - f8b62cb7a2caad6556210ef2b7b49c
  dx_mm: -0.5493730450028486
  dy_mm: -21.547259700576436
  yaw_deg: 0.6627552026362857
  fitness: 5.208601956375267
  rank: 7
  run: ../table2-paper/direction_270
  from_initial:
    dx_mm: -0.27463782957730615
    dy_mm: -21.121756530195185
    yaw_deg: 0.7987434924853238
- kind: translation
  direction_deg: 315.0
  chromosome:
  - a5e79efc6601b618df32c19288800d
  dx_mm: 12.97742891661225
  dy_mm: -16.290747534120193
  yaw_deg: 2.0915197028744092
  fitness: 6.6211986197332955
  rank: 3
  run: ../table2-paper/direction_315
  from_initial:
    dx_mm: 12.935583390940263
    dy_mm: -16.022240281553152
    yaw_deg: 2.2016139538053543
- kind: rotation
  rotation: ccw
  chromosome:
  - 2dfb3d4ea266283d959ca6103938b1
  dx_mm: -1.3544409115113711
  dy_mm: -0.38785266830750353
  yaw_deg: 3.5608268692875162
  fitness: 16.837055208984694
  rank: 0
  run: ../rotations-rescored/rotation_ccw
  from_initial:
    dx_mm: -1.448745314420606
    dy_mm: -0.2858117236093602
    yaw_deg: 3.685678300405897
- kind: rotation
  rotation: cw
  chromosome:
  - 4c6ae382da96386a8b5fa3d04b0a52
  - 68627e861a9d386a0c7f83504a61c6
  dx_mm: 3.696447001355242
  dy_mm: -1.5508401479279799
  yaw_deg: -5.837141447926454
  fitness: 18.892054366316582
  rank: 2
  run: ../rotations-rescored/rotation_cw
  from_initial:
    dx_mm: 3.7453822289294965
    dy_mm: -1.7649840213039036
    yaw_deg: -5.943347237359897
