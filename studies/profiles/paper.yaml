# The paper's Table 1 (section 3.4): P_C 0.80, P_M 0.005, N_min 1, N_max 6,
# POP_SIZE 55, MAX_GEN 400, no elitism.  The robot and plant are the default
# scenario.
#
# The paper gives no C in F' = C - F.  C = 30 mm is what the trials study
# chose (studies/results/trials/: 90 deg, seeds 1-3, 100 generations):
# median best F 3.25 against 9.15 with C = 100 (paper-c100.yaml, the first
# paper-scale Table 2) and 10.35 with windowing (C = each generation's
# worst finite F: a median 107-121 mm there, so no stronger than C = 100).
# Chromosomes with F >= C get the minimum weight.
fitness:
  n_min: 1
  n_max: 6
ga:
  population: 55
  generations: 400
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit          # P_M per bit (the paper does not say; see docs/ga.md)
  resize_probability: 0.005   # per chromosome
  fitness_offset: 30.0        # C in F' = C - F (the trials study's choice)
  min_weight: 1.0e-06
  elitism: 0                  # the paper has none
