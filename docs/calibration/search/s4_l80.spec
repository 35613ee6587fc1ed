# s4_l80 - stage 4: the L = 80 films (S2 = 0.5, t_d = 1, slip and not) at the k and ftol of
# s4_table, run to the dried state, flow_m = 100.
L = 80
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
solver = flow
flow_m = 100
S2 = 0.5
td = 1
k = 0.45, 0.5, 0.6, 0.7, 0.8
ftol = 2.5e-8, 5e-8, 1e-7
vth = 1e-4, inf
H = 4, 8, 12
