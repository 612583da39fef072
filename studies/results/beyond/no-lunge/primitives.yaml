source: 'chosen to chain (bsdrake.library.builder): every pair within 3 mm and 2 deg;
  moves measured chained'
chain:
  chains: true
  bad_pairs: []
  max_error_mm: 2.757601058478789
  max_error_deg: 1.952032026899989
  rounds: 24
primitives:
- kind: translation
  direction_deg: 0.0
  chromosome:
  - 7d128fc334cd2a0998c96d86b90823
  dx_mm: 20.107677096478
  dy_mm: 0.370723376930137
  yaw_deg: -0.5156745680724535
  fitness: 0.7149616002493581
  rank: 0
  run: direction_000
  from_initial:
    dx_mm: 19.977586595286983
    dy_mm: 0.08387220797700312
    yaw_deg: -0.7110320623242558
- kind: translation
  direction_deg: 45.0
  chromosome:
  - 03e129f66f9787b1e383cbacf0aa83
  dx_mm: 14.466150801665055
  dy_mm: 14.147632496627853
  yaw_deg: 2.471434913923231
  fitness: 1.0329621798100705
  rank: 3
  run: ../direction_045
  from_initial:
    dx_mm: 14.116526258426038
    dy_mm: 14.279860441182516
    yaw_deg: 2.4134836211607125
- kind: translation
  direction_deg: 90.0
  chromosome:
  - 6272a4e13ae46d2bbcec60ad2ebc29
  dx_mm: -0.8884857292967314
  dy_mm: 19.760500117254395
  yaw_deg: -0.291553190270078
  fitness: 1.3754017715478957
  rank: 2
  run: ../../trials/hybrid/seed_3/direction_090
  from_initial:
    dx_mm: -0.03866515646473043
    dy_mm: 20.009140145255195
    yaw_deg: -0.4985589468964891
- kind: translation
  direction_deg: 135.0
  chromosome:
  - 0376bc4b470a9526707f567bb55443
  dx_mm: -13.994102307844727
  dy_mm: 13.301374453590533
  yaw_deg: -0.6254732985546845
  fitness: 1.1853327504085387
  rank: 0
  run: ../direction_135
  from_initial:
    dx_mm: -13.999354111837304
    dy_mm: 14.137884087188816
    yaw_deg: -0.6714501958509433
- kind: translation
  direction_deg: 180.0
  chromosome:
  - 6a928202a2d8a4a77227bea6e985db
  dx_mm: -19.67821857534212
  dy_mm: -0.13144563595611486
  yaw_deg: -1.524490068913532
  fitness: 1.4897813215652065
  rank: 0
  run: hybrid/direction_180
  from_initial:
    dx_mm: -19.93150284818244
    dy_mm: -0.11862580444330387
    yaw_deg: -1.3267266457706766
- kind: translation
  direction_deg: 225.0
  chromosome:
  - fc89544aabbb80a9a56ad97fb4b7f5
  dx_mm: -14.206159808921253
  dy_mm: -13.66178379661491
  yaw_deg: 0.07608316855797209
  fitness: 0.8812476183082203
  rank: 0
  run: ../direction_225
  from_initial:
    dx_mm: -14.125821252541902
    dy_mm: -14.11171144292087
    yaw_deg: -0.014291576514518218
- kind: translation
  direction_deg: 270.0
  chromosome:
  - 9d8d6bd143d6139f5092d4421ec51c
  dx_mm: -0.7642298119926482
  dy_mm: -19.06998136594826
  yaw_deg: 0.38882482368840676
  fitness: 1.321881581248232
  rank: 0
  run: direction_270
  from_initial:
    dx_mm: -0.13709683743611115
    dy_mm: -19.919987155537402
    yaw_deg: 0.5818893688038294
- kind: translation
  direction_deg: 315.0
  chromosome:
  - fb1ec70f547a7c2462785f1b09a149
  dx_mm: 14.611218041573832
  dy_mm: -14.255507314002575
  yaw_deg: -2.6785809168141093
  fitness: 0.7921201185122749
  rank: 0
  run: ../steady/direction_315
  from_initial:
    dx_mm: 14.175664307785025
    dy_mm: -14.155203237510161
    yaw_deg: -2.445608617142299
- kind: rotation
  rotation: cw
  chromosome:
  - 9373ca8b73d3bc8f6b46c4339ae4ae
  - a472dc6b64c19e9e6b6987109bd5cf
  - a472ce6b64b29e9f6c6787009be6ad
  dx_mm: -0.7551101206093146
  dy_mm: -0.16143096128020423
  yaw_deg: -10.992257645158393
  fitness: 7.536880003702404
  rank: 0
  run: ../chained/rotation_cw
  from_initial:
    dx_mm: 0.04694143784223423
    dy_mm: -0.8686383910348844
    yaw_deg: -11.097343962183366
- kind: rotation
  rotation: ccw
  chromosome:
  - 6c8c35651b51b93bdf337093748c3d
  - 5b8c33642a309678ef616193949c3d
  - 5b8d236419429689ff625095949a4c
  dx_mm: 0.8256464078681593
  dy_mm: 0.16894341459580503
  yaw_deg: 10.809434696509026
  fitness: 7.405768506292021
  rank: 18
  run: ../chained/stage2/rotation_ccw
  from_initial:
    dx_mm: 0.4357545408739224
    dy_mm: 0.055551077536419254
    yaw_deg: 10.915524602565046
