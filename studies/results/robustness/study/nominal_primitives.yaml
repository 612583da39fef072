source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.252645104731217
  max_error_deg: 0.7642523644529453
  rounds: 4
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d2198733f9e1b0937ce3b10b87800
  dx_mm: 20.254580606978855
  dy_mm: 0.030104369146178454
  yaw_deg: 0.087194433152553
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
  dx_mm: 14.4898860384043
  dy_mm: 14.153467881484364
  yaw_deg: 2.4791212495512642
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
  dx_mm: 0.058592549675923075
  dy_mm: 19.292078599394067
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
  dx_mm: -13.993335417465504
  dy_mm: 13.293308486139896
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
  dx_mm: -19.489409437846355
  dy_mm: 0.27143801871099626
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
  dx_mm: -14.208828671381319
  dy_mm: -13.660098536210981
  yaw_deg: 0.07571049991880546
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
  - 3e1bd604c259bd469b82ebf9a4366a
  dx_mm: -0.14671383621997086
  dy_mm: -19.853623505558378
  yaw_deg: -1.4529015606633626
  fitness: 0.8330775371221499
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: -0.015921614778155322
    dy_mm: -20.034690253133473
    yaw_deg: -1.159524846894424
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc0ed60f547a7c2462784e1d099178
  dx_mm: 15.056032229462947
  dy_mm: -14.397557676810191
  yaw_deg: -2.2328977544057613
  fitness: 0.9403680655731894
  rank: 0
  run: direction_315
  from_initial:
    dx_mm: 14.173656431421504
    dy_mm: -14.098842464847666
    yaw_deg: -2.3582195350799435
