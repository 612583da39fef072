# A small map of moves (bsdrake map) for the tests and a first look, in about
# 75 s on 2 cores: the robot with leg bumpers, cells of 4 mm, 32 seeds
# at most (one per cell of the records given with --from) and 32 search
# simulations. Each candidate is played from the initial posture, after
# itself and after the 0 deg primitive of the best controller's library
# (studies/results/robustness/primitives.yaml, made on this robot).
#   bsdrake map --profile map-quick --from studies/results/table2-quick --out runs/map-quick --workers 2
robot:
  leg_bumpers: true
fitness:
  plays: 2
  played_after: [[7d126fc334cd3a0899c96c87b90823]]
map:
  cell_mm: 4.0
  seeds_per_cell: 1
  max_seeds: 32
  batch: 8
  simulations: 32
