# Ours, a trial (studies/results/robustness/tuning/README.md, "Servos weak
# everywhere"): every servo weak, at 62% of its effort (1.86 N m, under the
# ~1.9 N m that dragging a straight leg across the floor at mu 0.8 needs),
# and a short local search on that robot from the no-lunge search's
# records, for a damage map of a robot whose servos stall under load: its
# primitives must leave the robot at HOME to be played again (fitness.plays
# 2).  All legs alike keep the robot's symmetry, so 0-180 deg give all 8
# directions:
#   bsdrake table2 --profile local-steady --profile no-lunge --profile leg_bumpers \
#     --config studies/experiments/profiles/weak-servos-search.yaml --from studies/results/beyond/steady \
#     --directions 0 45 90 135 180 --out studies/results/robustness/weak_servos/search --workers 2
faults:
  - {leg: 0, module: all, mode: weak, effort_scale: 0.62}
  - {leg: 1, module: all, mode: weak, effort_scale: 0.62}
  - {leg: 2, module: all, mode: weak, effort_scale: 0.62}
  - {leg: 3, module: all, mode: weak, effort_scale: 0.62}
  - {leg: 4, module: all, mode: weak, effort_scale: 0.62}
fitness:
  plays: 2
local_search:
  budget: 200
  starts: 6
library:
  candidates: 1
  max_swaps: 0
