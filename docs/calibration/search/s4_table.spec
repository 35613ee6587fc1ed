# s4_table - stage 4: refinement towards larger k and smaller ftol (Q = ftol / k^2 from 4e-8 to
# 5e-7, where s1 found both a good table and small count errors); otherwise as s1_table
# (flow_m = 100).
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
k = 0.45, 0.5, 0.6, 0.7, 0.8
ftol = 2.5e-8, 5e-8, 1e-7
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 10, 20, 25, 28, 30, 32, 34, 36, 40, 50, 60, 70, 75, 80
