# Ours, beyond the paper (docs/ga.md): local search from earlier runs' best
# records, minimising the paper's F.
#   bsdrake table2 --profile local --from DIR ... --out OUT   (each goal from its runs in DIR)
#   bsdrake evolve --profile local --direction DEG --from RUN_DIR ... --out OUT
rotation:
  target_deg: 11.0            # aim a little past the 10 degrees a turn must reach
ga:
  search: local
local_search:
  budget: 1500                # simulations per goal, the starting points included
  batch: 8                    # candidates simulated together each round
  starts: 12                  # the best records of each --from run ...
  mirror: true                # ... and of the mirrored goal's, mirrored (270 from 90, ccw from cw)
  patience: 32                # neighbours without improvement before a kick
  max_modules: 4              # a kick moves up to 4 modules of a state ...
  max_step: 2                 # ... by up to 2 levels
  state_move_probability: 0.1
