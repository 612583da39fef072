# Trials study: the paper profile (C = 100 mm, no elitism), cut to 100 generations.
fitness:
  n_min: 1
  n_max: 6
ga:
  population: 55
  generations: 100
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit
  resize_probability: 0.005
  min_weight: 1.0e-06
  fitness_offset: 100.0       # the paper profile's C
