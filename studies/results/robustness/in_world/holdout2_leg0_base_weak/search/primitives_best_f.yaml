source: each run's best-F chromosome; moves from the initial posture
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 82ed5146d8b934b2a8e4f7774cb922
  dx_mm: 20.57457571100505
  dy_mm: 0.802795658438738
  yaw_deg: -0.16612742540395029
  fitness: 2.295906969560924
  rank: 0
  run: direction_000
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 06f34af66e8788a1d382db8ee0ba95
  dx_mm: 11.180845458139329
  dy_mm: 10.764346447575166
  yaw_deg: 1.4014290278980732
  fitness: 20.969444184043077
  rank: 0
  run: direction_045
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 3a3040484ccc25eeb757e6086295d7
  dx_mm: 0.36996604376279874
  dy_mm: 9.007112887286358
  yaw_deg: 0.3298317944677751
  fitness: 21.730751679659967
  rank: 0
  run: direction_090
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 1577ab2b48089536907f5648a45544
  dx_mm: -11.745411978539892
  dy_mm: 10.343786708988148
  yaw_deg: 0.366648406175847
  fitness: 17.527871293501946
  rank: 0
  run: direction_135
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 859a78f87a5fd51ff4722bbf0693d1
  dx_mm: -21.625703888721088
  dy_mm: -0.2894372898873719
  yaw_deg: 0.3308075889008504
  fitness: 2.9892023864163515
  rank: 0
  run: direction_180
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc88474babbb83a9a369c97fc4a7f6
  dx_mm: -7.279124161004494
  dy_mm: -11.969679791779134
  yaw_deg: -1.1249816050482089
  fitness: 20.815713053995424
  rank: 0
  run: direction_225
- kind: translation
  direction_deg: 270.0
  chromosome:
  - e5decead6a18a818e4e90139b6c314
  dx_mm: -0.39236564485442244
  dy_mm: -11.357734070330507
  yaw_deg: 0.45575002121015123
  fitness: 20.603268887804795
  rank: 0
  run: direction_270
- kind: translation
  direction_deg: 315.0
  chromosome:
  - eb0fb71f55777c1563695e0e0a9178
  dx_mm: 11.492856910072845
  dy_mm: -10.620332394532737
  yaw_deg: -1.6730521690305853
  fitness: 19.011863568519495
  rank: 0
  run: direction_315
