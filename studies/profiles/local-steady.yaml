# Ours, beyond the paper (docs/ga.md): the local search of `local`, minimising
# F plus the in-step swing beyond 10 mm, for primitives that do not lunge
# (a library to follow paths with).
fitness:
  swing_weight: 0.25          # minimise F + 0.25 x (d_swing - 10 mm, when positive)
  swing_free_mm: 10.0
ga:
  search: local
local_search:
  budget: 1500
  batch: 8
  starts: 12
  mirror: true
  patience: 32
  max_modules: 4
  max_step: 2
  state_move_probability: 0.1
