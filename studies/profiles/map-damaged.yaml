# A map of moves for a damaged robot (with --world studies/worlds/damage_classes.yaml NAME):
# the committed map's robot and plays, seeded with 240 of its cells (its turns, then steps
# spread over the plane) simulated again on the damaged robot, then 160 of MAP-Elites.
#   bsdrake map --profile map-damaged --world studies/worlds/damage_classes.yaml leg0_limp --from studies/results/map --out DIR --workers 2
robot:
  leg_bumpers: true
fitness:
  plays: 2
  played_after: [[7d126fc334cd3a0899c96c87b90823]]
map:
  cell_mm: 2.0
  max_seeds: 240
  batch: 16
  simulations: 160
