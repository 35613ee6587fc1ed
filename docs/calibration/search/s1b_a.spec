# s1b_a - stage 1b: the best points of s1_table again at flow_m = 10 (how far the flow_m = 100
# screen predicts the accurate solver), coarse grid; k = 0.35 and 0.375 at ftol = 1e-7.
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
k = 0.35, 0.375
ftol = 1e-7
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 10, 20, 25, 28, 30, 32, 34, 36, 40, 50, 60, 70, 75, 80
