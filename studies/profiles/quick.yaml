# A small GA for the README's main job and CI: the paper's operators and
# mutation rates, with a population and generation count that run in a few
# minutes, and more selection pressure (smaller C, one elite) so that so few
# generations still make progress.
fitness:
  n_min: 1
  n_max: 6
ga:
  population: 16
  generations: 6
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit
  resize_probability: 0.05
  fitness_offset: 60.0
  min_weight: 1.0e-06
  elitism: 1
library:                      # a short search for a chaining library (the main job's time)
  candidates: 10
  max_swaps: 6
