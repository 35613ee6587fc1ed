# reading_rel - untried reading 1 (docs/model.md, open choice 30): criterion (b) as a relative
# change, |fmax(k) - fmax(k-1)| < ftol fmax(k-1) (criterion = stagnation_rel), on the coarse
# slip-table grid of issue 5 and otherwise the lead of golden/sweeps/slip_table.spec. ftol = 1e-5:
# 1e-7 is about as costly as criterion (a) (4.7e8 updates for one run), 1e-4 stops after a single
# update. Results: docs/calibration.md, "Untried readings".
L = 20
H = 8
S1 = 0.1
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
criterion = stagnation_rel
ftol = 1e-5
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 20, 40, 80
