source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.7170326078421976
  max_error_deg: 0.9145755484281908
  rounds: 26
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 1e7fbe4953cf182ce3be71e0a7c6c8
  dx_mm: 19.119698736766665
  dy_mm: 1.3097417310809818
  yaw_deg: 1.7065334217016281
  fitness: 3.1564213064605546
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 19.556982849182013
    dy_mm: 1.404560876770541
    yaw_deg: 1.6041699196082928
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 02710a6bf562a4649b81e7deaa07fe
  dx_mm: 16.846661026843144
  dy_mm: 12.646069289088913
  yaw_deg: 1.2817735866695772
  fitness: 7.720375642381619
  rank: 7
  run: direction_045
  from_initial:
    dx_mm: 15.681845582113096
    dy_mm: 12.795351962930935
    yaw_deg: 1.6452216007162683
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 94b4a61ba1a1ef1e4c855a162dbbdc
  dx_mm: -2.000998790733611
  dy_mm: 19.15850874943846
  yaw_deg: -1.2109388780083752
  fitness: 7.19082250392004
  rank: 2
  run: direction_090
  from_initial:
    dx_mm: -1.7665601143006158
    dy_mm: 20.87777880113827
    yaw_deg: -1.6916777346182772
- kind: translation
  direction_deg: 135.0
  chromosome:
  - b7e13ca95c69aa6dd8dcac0f7b99e7
  dx_mm: -11.132192207054263
  dy_mm: 12.235076295525015
  yaw_deg: -0.8265002830281301
  fitness: 8.493999141776252
  rank: 9
  run: direction_135
  from_initial:
    dx_mm: -10.757009139188783
    dy_mm: 10.850144898457946
    yaw_deg: -1.0980128385002461
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 4dc29e10e716362e2b7f81436b2dd1
  dx_mm: -22.09200717502186
  dy_mm: 2.571098970517751
  yaw_deg: 4.40625649118072
  fitness: 7.1758613179932045
  rank: 2
  run: direction_180
  from_initial:
    dx_mm: -20.80062287527739
    dy_mm: 2.359182948520729
    yaw_deg: 4.4974426705425685
- kind: translation
  direction_deg: 225.0
  chromosome:
  - dc0fa584c5b3b170d42aedd19b96cd
  dx_mm: -14.874900117150316
  dy_mm: -13.435539391062866
  yaw_deg: 0.2177674046012218
  fitness: 4.83640280962725
  rank: 0
  run: direction_225
  from_initial:
    dx_mm: -14.472684150969148
    dy_mm: -12.813617749103177
    yaw_deg: -0.10198209966817622
- kind: translation
  direction_deg: 270.0
  chromosome:
  - b8fa1095b4caaa6452003ad3b3d41c
  dx_mm: -0.5727617332814398
  dy_mm: -20.848807081621196
  yaw_deg: 2.1903382085576615
  fitness: 4.990581332423954
  rank: 2
  run: direction_270
  from_initial:
    dx_mm: -0.6678455935360498
    dy_mm: -21.18482766545671
    yaw_deg: 1.9695110960268356
- kind: translation
  direction_deg: 315.0
  chromosome:
  - a5e79efc6601b618df32c19288800d
  dx_mm: 12.97851743577622
  dy_mm: -16.287278454645687
  yaw_deg: 2.0980918545973326
  fitness: 6.6211986197332955
  rank: 3
  run: direction_315
  from_initial:
    dx_mm: 12.935583390940263
    dy_mm: -16.022240281553152
    yaw_deg: 2.2016139538053543
