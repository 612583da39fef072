# Ours, beyond the paper (docs/ga.md): the hybrid search of `best` with the
# swing beyond 10 mm at full weight, run fresh where every local search from
# the committed records stayed in a lunging basin (180 deg: 26.6 mm and more):
#   bsdrake evolve --profile best --profile no-lunge-hybrid --direction 180 --seed 1 --out ...
fitness:
  swing_weight: 1.0
