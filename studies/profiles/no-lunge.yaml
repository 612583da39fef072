# Ours, beyond the paper (docs/ga.md): on top of `local-steady`, a swing
# beyond 10 mm costs its full length (weight 1), for the directions whose
# steady search still lunged (0 and 180 deg, 22-31 mm), in 1,000 more
# simulations:
#   bsdrake evolve --profile local-steady --profile no-lunge --direction 0 --from ... --out ...
fitness:
  swing_weight: 1.0
local_search:
  budget: 1000
