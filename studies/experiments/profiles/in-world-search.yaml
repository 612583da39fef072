# Ours, a bound (docs/results.md, "What the held-out failures would need"):
# the short local search of `weak-servos-search` and `limp-leg0-search`
# without their faults, run in one world of a worlds file with --world,
# so that each direction's primitive is searched in the very physics and
# damage it is to walk in.  Its primitives must leave the robot at HOME to
# be played again (fitness.plays 2):
#   bsdrake table2 --profile local-steady --profile no-lunge --profile leg_bumpers \
#     --config studies/experiments/profiles/in-world-search.yaml --world studies/worlds/holdout3.yaml sample_02 \
#     --from studies/results/beyond/steady --out OUT --workers 2
fitness:
  plays: 2
local_search:
  budget: 200
  starts: 6
library:
  candidates: 1
  max_swaps: 0
