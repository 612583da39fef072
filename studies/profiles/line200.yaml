# Fig. 6: the GA evolving one sequence for the whole 20 cm line (target
# 200 mm at 0 deg), the "specially evolved" robot the paper compares with
# chained primitives.  N_max is longer so that a sequence can cover 20 cm.
fitness:
  target_distance_mm: 200.0
  n_min: 1
  n_max: 24
ga:
  population: 40
  generations: 60
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit
  resize_probability: 0.2
  fitness_offset: 400.0
  min_weight: 1.0e-06
  elitism: 1
