# s2_one - stage 2: one break per timestep instead of break-and-relax, at k = 0.375,
# ftol = 1e-7 (the table preset), coarse grid, flow_m = 100 (a screen).
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = one
slip_rule = gate
slip_ky = 1
stop = first
solver = flow
flow_m = 100
ftol = 1e-7
k = 0.375
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 10, 20, 25, 28, 30, 32, 34, 36, 40, 50, 60, 70, 75, 80
