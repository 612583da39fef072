# The paper's Table 1 (section 3.4): P_C 0.80, P_M 0.005, N_min 1, N_max 6,
# POP_SIZE 55, MAX_GEN 400.  The robot and plant are the default scenario.
fitness:
  n_min: 1
  n_max: 6
ga:
  population: 55
  generations: 400
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit          # P_M per bit (the paper does not say; see README)
  resize_probability: 0.005   # per chromosome
  fitness_offset: 100.0       # C in F' = C - F (the paper gives no value)
  min_weight: 1.0e-06
  elitism: 0                  # the paper has none
