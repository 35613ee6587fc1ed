# reading_fixed - untried reading 2 (docs/model.md, open choice 31): a fixed number of updates per
# relaxation (fixed_updates = 30000, the N whose t_d = 1 cross-over came nearest the paper in
# reading_fixed_td1.spec), on the coarse slip-table grid of issue 5 and otherwise the lead of
# golden/sweeps/slip_table.spec. Results: docs/calibration.md, "Untried readings".
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
fixed_updates = 30000
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 20, 40, 80
