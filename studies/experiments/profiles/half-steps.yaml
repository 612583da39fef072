# Ours, a trial not kept (studies/results/robustness/tuning/README.md, "Half
# steps"): 1 cm primitives beside the 2 cm ones, for a shorter step where a
# 2 cm one would land near the corridor's edge.  The goal is 10 mm instead
# of 20; the candidates are the committed runs' records re-scored for it
# over `leg_bumpers`, and the library caps the swing at 10 mm:
#   bsdrake rescore --profile leg_bumpers --config studies/experiments/profiles/half-steps.yaml --direction D \
#     --runs <every run folder outside robustness/> --top 200 --out OUT/rescored/direction_DDD
#   bsdrake library --profile leg_bumpers --config studies/experiments/profiles/half-steps.yaml --runs OUT/rescored/direction_* --out OUT/library
fitness:
  target_distance_mm: 10.0
library:
  candidates: 30
  max_swaps: 60
  max_swing_mm: 10.0
