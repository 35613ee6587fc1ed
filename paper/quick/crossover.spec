# quick/crossover.spec - make paper-quick: S2 in steps of 0.01 (14 runs).
S2 = 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08
