source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 45->90
  - 180->90
  - 270->90
  max_error_mm: 4.616469219475921
  max_error_deg: 0.9477495382219288
  rounds: 1
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 82ec6046d7e864c5b8e5f7673bb922
  dx_mm: 12.913701843802013
  dy_mm: 4.3451467512208435
  yaw_deg: 1.659112625474603
  fitness: 12.66015824880255
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 12.921082647528369
    dy_mm: 4.350993638330684
    yaw_deg: 1.657955703846163
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e229f66f9787b1e283cbacf0aa83
  dx_mm: 14.200136750506278
  dy_mm: 14.048916057356454
  yaw_deg: 2.5100684986847375
  fitness: 1.4706486677356898
  rank: 0
  run: direction_045
  from_initial:
    dx_mm: 13.778782827567145
    dy_mm: 13.86760400919339
    yaw_deg: 2.7060304982474754
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 2a3051483ccc15eec657e70a6295e7
  dx_mm: -1.3930889992935622
  dy_mm: 21.000310129574103
  yaw_deg: 0.47945370881150606
  fitness: 4.309364622269614
  rank: 0
  run: direction_090
  from_initial:
    dx_mm: -0.6427324944443418
    dy_mm: 18.000214563545516
    yaw_deg: 0.7591957391343365
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376ba4b47089536737f656cb55350
  dx_mm: -13.50341400541791
  dy_mm: 14.300684463449663
  yaw_deg: -0.8093480906065994
  fitness: 1.8887108768222967
  rank: 0
  run: direction_135
  from_initial:
    dx_mm: -13.648185906703654
    dy_mm: 13.726138223553624
    yaw_deg: -0.6066859344991845
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 85a968d77d5cc50ed2730abe2693d0
  dx_mm: -15.238198344925078
  dy_mm: 1.739579795672547
  yaw_deg: -0.08782983386813711
  fitness: 11.942095719263824
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -15.240319128642382
    dy_mm: 1.738027229236824
    yaw_deg: -0.08823317118930904
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e5dfbf8d6a38bb18f6ea1138b7c544
  dx_mm: 0.5019916921368874
  dy_mm: -19.296457031019813
  yaw_deg: -0.32636176920865057
  fitness: 3.999065964210156
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: 0.24106194797718108
    dy_mm: -19.335614083490878
    yaw_deg: -0.24333041884656875
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fc1ec50f557c7c3363784e3b099067
  dx_mm: 14.051518107532429
  dy_mm: -13.778364699269503
  yaw_deg: -3.7408372138667705
  fitness: 1.6809859845056634
  rank: 0
  run: direction_315
  from_initial:
    dx_mm: 14.540064424787266
    dy_mm: -14.373517422610607
    yaw_deg: -3.456219791904061
