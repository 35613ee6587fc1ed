# s5_full_counts - stage 5: the whole 640-cell slip table (t_d = 1..80) at k = 0.8, ftol = 1e-7
# (Q = ftol / k^2 = 1.6e-7), the slip-table rules, flow_m = 10 (the paper scheme's history).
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
k = 0.8
ftol = 1e-7
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1..80
