# s3_l80 - stage 3: the L = 80 films' own unstated quantities (S2 = 0.1 against the 0.5 of s1
# and s4, t_d, slip) at points where table and counts trade off (k = 0.375, 0.5; ftol = 5e-8,
# 1e-7: Q = ftol / k^2 = 2e-7 to 7e-7), rules as s1_table, run to the dried state, flow_m = 100
# (a screen). Its first half only (S2 = 0.5 was dropped for time).
L = 80
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
solver = flow
flow_m = 100
S2 = 0.1
td = 1, 2, 3, 5
k = 0.375, 0.5
ftol = 5e-8, 1e-7
vth = 1e-4, inf
H = 4, 8, 12
