# crossover.spec - the t_d = 1 cross-over in S2 with and without slip (claim slip_crossover; the
# paper: 0.06-0.065 with slip, 0.065-0.07 without) and the peel-to-crack transition as S2 grows
# at small t_d (claim phase_transition_s2): S2 in steps of 0.005 (26 runs).
L = 20
H = 8
S1 = 0.1
stop = first
td = 1
vth = 1e-4, inf
S2 = 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05, 0.055, 0.06, 0.065, 0.07, 0.075, 0.08
