# s6_x - stage 6: the t_d = 1 cross-over in S2 (S2 = 0.02..0.08 in steps of 0.005, slip and no
# slip) along the k line at the paper's ftol = 1e-7 (s4, s6), on the s1_x rules, flow_m = 10.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
solver = flow
flow_m = 10
td = 1
k = 0.45, 0.5, 0.6, 0.7, 0.8, 0.9
ftol = 1e-7
vth = 1e-4, inf
S2 = 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05, 0.055, 0.06, 0.065, 0.07, 0.075, 0.08
