# Ours (docs/path-following.md, "Diagnosis and damage maps"): leg 0
# (the leg along +x) limp, and a short local search on that robot from the
# no-lunge search's records, for the damage maps' own primitives.  Leg 0
# limp is its own mirror image, so 0-180 deg give all 8 directions, and the
# robot's rotations by 1..4 legs turn them into primitives for legs 1..4 limp:
#   bsdrake table2 --profile local-steady --profile no-lunge --profile leg_bumpers \
#     --profile limp-leg0-search --from studies/results/beyond/steady \
#     --directions 0 45 90 135 180 --out studies/results/robustness/evolved/leg0_limp --workers 1
# and again from the first search's map (studies/results/robustness/leg0_limp, 45-135 deg searched again):
#   ... --from-map studies/results/robustness/evolved/damage_maps.yaml leg0_limp \
#     --out studies/results/robustness/leg0_limp
faults:
  - {leg: 0, module: all, mode: limp}
local_search:
  budget: 200
  starts: 6
library:
  candidates: 1
  max_swaps: 0
