# The paper profile (Table 1) with windowed roulette selection: C in
# F' = C - F is each generation's worst finite F instead of a constant.
# The paper gives no C; with F mostly 5-60 mm, C = 100 leaves the best
# individual only about twice the average's share.
fitness:
  n_min: 1
  n_max: 6
ga:
  population: 55
  generations: 400
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit
  resize_probability: 0.005
  fitness_offset: 100.0       # unused with windowing
  windowing: true
  min_weight: 1.0e-06
  elitism: 0                  # as in the paper
