source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.817457459439288
  max_error_deg: 1.2297337800823063
  rounds: 9
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d2198733f9e1b0937ce3b10b87800
  dx_mm: 20.254580606978855
  dy_mm: 0.029271921302657544
  yaw_deg: 0.08715554121958974
  fitness: 0.8116695921177636
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 20.047796146477676
    dy_mm: 0.14253189498788105
    yaw_deg: 0.16477981212820259
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9787b1e383cbacf0aa83
  dx_mm: 14.468104708021686
  dy_mm: 14.159190099021306
  yaw_deg: 2.4731366413544684
  fitness: 1.0329621798100705
  rank: 3
  run: direction_045
  from_initial:
    dx_mm: 14.116526258426038
    dy_mm: 14.279860441182516
    yaw_deg: 2.4134836211607125
- kind: translation
  direction_deg: 90.0
  chromosome:
  - c1e3295bc8937d251642b963fb3cb6
  dx_mm: 0.058880449642747815
  dy_mm: 19.29618339628197
  yaw_deg: 1.7431495087672033
  fitness: 0.9210530299070997
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: -0.01730312614445856
    dy_mm: 19.90674342117496
    yaw_deg: 1.5334885708043309
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567bb55443
  dx_mm: -13.99396772974719
  dy_mm: 13.301342829686615
  yaw_deg: -0.6260295737239012
  fitness: 1.1853327504085387
  rank: 0
  run: direction_135
  from_initial:
    dx_mm: -13.999354111837304
    dy_mm: 14.137884087188816
    yaw_deg: -0.6714501958509433
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 7a5578f96a2f8ce5512ae01e088585
  dx_mm: -19.479333819890904
  dy_mm: 0.2671803896421593
  yaw_deg: 0.02871246341002999
  fitness: 0.9256521509717403
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -19.88835027126691
    dy_mm: 0.06483715920053289
    yaw_deg: -0.009159177524864552
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89544aabbb80a9a56ad97fb4b7f5
  dx_mm: -14.209139996609107
  dy_mm: -13.661284825545202
  yaw_deg: 0.0743171138089427
  fitness: 0.8812476183082203
  rank: 0
  run: direction_225
  from_initial:
    dx_mm: -14.125821252541902
    dy_mm: -14.11171144292087
    yaw_deg: -0.014291576514518218
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 3e1bd604c259bd469c82ebf8a4366a
  dx_mm: -0.19404164588460826
  dy_mm: -19.774129728109905
  yaw_deg: -1.4267887526284793
  fitness: 0.9239152536785655
  rank: 5
  run: direction_270
  from_initial:
    dx_mm: -0.036894092955042465
    dy_mm: -20.09557468654038
    yaw_deg: -1.1193133382647678
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f547a7c2462784e1d099178
  dx_mm: 14.974140365524017
  dy_mm: -14.397557676810191
  yaw_deg: -2.2336057795828377
  fitness: 0.9403680655731894
  rank: 0
  run: direction_315
  from_initial:
    dx_mm: 14.173656431421504
    dy_mm: -14.098842464847666
    yaw_deg: -2.3582195350799435
- kind: rotation
  rotation: cw
  chromosome:
  - 9373ca8b73d3bc8f6b46c4339ae4ae
  - a472dc6b64c19e9e6b6987109bd5cf
  - a472ce6b64b29e9f6c6787009be6ad
  dx_mm: -0.8819687894486782
  dy_mm: -0.16326929230583254
  yaw_deg: -11.02684080282344
  fitness: 7.536880003702404
  rank: 0
  run: chained/rotation_cw
  from_initial:
    dx_mm: 0.04694143784223423
    dy_mm: -0.8686383910348844
    yaw_deg: -11.097343962183366
- kind: rotation
  rotation: ccw
  chromosome:
  - 6c8c35651b51b93bdf337093748c3d
  - 5b8c33642a309678ef606193949b3d
  - 5b8d236419429689ff625095949a4c
  dx_mm: 0.26397904317853793
  dy_mm: 0.15894198862709297
  yaw_deg: 10.818004304469818
  fitness: 7.032363668589985
  rank: 0
  run: chained/stage2/rotation_ccw
  from_initial:
    dx_mm: 0.010855774363426897
    dy_mm: 0.03818894132973144
    yaw_deg: 10.953748725808667
