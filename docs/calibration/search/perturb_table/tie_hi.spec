# perturb_table/tie_hi - tie_tol 1e-6 (the point k = 0.375, ftol = 1e-7; docs/calibration/search/README.md).
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
solver = flow
flow_m = 100
k = 0.375
ftol = 1e-7
tie_tol = 1e-6
vth = 1e-4, inf
S2 = 0.05, 0.06
td = 1..80
