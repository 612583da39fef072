# Ours, beyond the paper (docs/ga.md): local search from earlier runs' best
# records, with the in-step swing in what it minimises.
#   bsdrake table2 --profile local --from DIR ... --out OUT   (each goal from its runs in DIR)
#   bsdrake evolve --profile local --direction DEG --from RUN_DIR ... --out OUT
fitness:
  swing_weight: 0.25          # minimise F + 0.25 x (d_swing - 10 mm, when positive) ...
  swing_free_mm: 10.0         # ... so a step may swing 10 mm off its segment for free
rotation:
  target_deg: 11.0            # aim a little past the 10 degrees a turn must reach
ga:
  search: local
local_search:
  budget: 3000                # simulations per goal, the starting points included
  batch: 8                    # neighbours simulated together each round
  starts: 12                  # the best records of each --from run
  max_modules: 3
  max_step: 2
  state_move_probability: 0.1
