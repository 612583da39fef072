source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: false
  bad_pairs:
  - 180->180
  max_error_mm: 3.358412182720325
  max_error_deg: 2.2192282290489347
  rounds: 1
primitives:
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0397bb4b46179527707f565ca65233
  dx_mm: -2.7944859302012017
  dy_mm: 2.880047472927818
  yaw_deg: -2.615625734781057
  fitness: 22.51734983101301
  rank: 0
  run: direction_135
  from_initial:
    dx_mm: -2.7808130165621328
    dy_mm: 2.930415549385133
    yaw_deg: -2.7417325976361133
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 85aa79f87a5bd51fe46319be0694b1
  dx_mm: -10.437115770017902
  dy_mm: -2.011690554616276
  yaw_deg: 1.3844983945680593
  fitness: 7.572648485222565
  rank: 0
  run: direction_180
  from_initial:
    dx_mm: -17.025682612056823
    dy_mm: -2.6775025721457624
    yaw_deg: 1.5369409070291482
