# Ours, beyond the paper (docs/ga.md): the hybrid search.  An elitist GA
# (the paper's operators and rates, C = 30, 2 elites, 40 individuals for 50
# generations: at most 2,000 simulations), then local search from its best
# until the run has spent 5,500 simulations in all, what the paper's GA
# spends in 100 generations of 55.  Both minimise F plus the in-step swing
# beyond 10 mm.
fitness:
  n_min: 1
  n_max: 6
  swing_weight: 0.25
  swing_free_mm: 10.0
ga:
  search: hybrid
  population: 40
  generations: 50
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit
  resize_probability: 0.005
  fitness_offset: 30.0
  min_weight: 1.0e-06
  elitism: 2
local_search:
  budget: 5500
  batch: 8
