# reading_fixed_td1 - untried reading 2 (docs/model.md, open choice 31): a fixed number of updates
# per relaxation (fixed_updates = N, the criterion ignored), t_d = 1 cross-over in S2 for four N,
# on the lead of golden/sweeps/s2_crossover_td1.spec. Results: docs/calibration.md.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
fixed_updates = 3000, 10000, 30000, 100000
td = 1
vth = 1e-4, inf
S2 = 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05, 0.055, 0.06, 0.065, 0.07, 0.075, 0.08
