# The map of moves, improved (docs/ga.md): from simulation 4,606 of the committed
# map on, three candidates in four improve a cell not good yet (F above 3 mm, at
# most 5 mm) by one or two nearest neighbours; the fourth is plain MAP-Elites.
#   bsdrake map --resume --out studies/results/map --profile map-improve --simulations N --workers 2
map:
  improve_probability: 0.75
  improve_max_fitness_mm: 5.0
  improve_from: 4606
