# s7_ky10 - stage 7: the table preset (k = 0.375, ftol = 1e-7) with slip_ky = 10 (s2_slip: the
# slip rows' S2 = 0.06 switch moves from t_d ~ 20 to ~ 40), that row at every t_d = 1..80
# (80 cells, the one slip_ky moves on the coarse grid; the no-slip rows do not depend on slip_ky),
# flow_m = 10.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 10
stop = first
solver = flow
flow_m = 10
k = 0.375
ftol = 1e-7
vth = 1e-4
S2 = 0.06
td = 1..80
