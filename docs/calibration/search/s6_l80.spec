# s6_l80 - stage 6: the L = 80 films (S2 = 0.5, t_d = 1, slip and not) at the k and ftol of
# s6_kline, run to the dried state, flow_m = 100.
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
k = 0.55, 0.65, 0.75, 0.9
ftol = 1e-7
vth = 1e-4, inf
H = 4, 8, 12
