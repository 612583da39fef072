# The paper profile as first run (studies/results/table2-paper/): Table 1
# (P_C 0.80, P_M 0.005, N_min 1, N_max 6, POP_SIZE 55, MAX_GEN 400, no
# elitism) with C = 100 mm in F' = C - F.  The trials study
# (studies/results/trials/) found C = 30 better; `paper` now uses it.
fitness:
  n_min: 1
  n_max: 6
ga:
  population: 55
  generations: 400
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit          # P_M per bit (the paper does not say)
  resize_probability: 0.005   # per chromosome
  fitness_offset: 100.0       # C in F' = C - F
  min_weight: 1.0e-06
  elitism: 0                  # the paper has none
