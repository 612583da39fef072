source: 'chosen to chain (bsdrake.library_builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 0.24074184444560273
  max_error_deg: 0.137697548121667
  rounds: 2
primitives:
- kind: translation
  direction_deg: 90.0
  chromosome:
  - c5c0bae12f6e7bdd06fea57b4c4111
  dx_mm: -0.9934787037943998
  dy_mm: 17.279473921181058
  yaw_deg: -0.661787332061809
  fitness: 7.439833675132261
  rank: 1
  run: seed_3/direction_090
  from_initial:
    dx_mm: -0.6347716807218948
    dy_mm: 16.837508509455454
    yaw_deg: -0.2136234333098702
