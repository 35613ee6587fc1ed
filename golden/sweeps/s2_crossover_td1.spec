# s2_crossover_td1 - the t_d = 1 peel-to-crack cross-over in S2 (docs/model.md, "What the paper
# reports": the paper has it at 0.06-0.065 with slip and 0.065-0.07 without) as our model computes
# it, on the model of golden/sweeps/slip_table.spec. Expected: s2_crossover_td1.phase.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
td = 1
vth = 1e-4, inf
S2 = 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05, 0.055, 0.06, 0.065, 0.07, 0.075, 0.08
