# The map of moves (bsdrake map, docs/ga.md) committed in studies/results/map/:
# the robot with leg bumpers; each candidate played from the initial posture,
# after itself and after the 0 deg primitive of the best controller's library
# (studies/results/robustness/primitives.yaml, made on this robot); cells of
# 2 mm up to 40 mm; one seed per cell from every committed record (and its
# symmetric images), then MAP-Elites.
#   bsdrake map --profile map --from studies/results --out studies/results/map --workers 2
robot:
  leg_bumpers: true
fitness:
  plays: 2
  played_after: [[7d126fc334cd3a0899c96c87b90823]]
map:
  cell_mm: 2.0
  seeds_per_cell: 1
  batch: 16
  simulations: 3000
