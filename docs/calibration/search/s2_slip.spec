# s2_slip - stage 2: the slip rule (gate, coulomb) and the vertical stiffness of a slipping
# substrate node (slip_ky = 1, 10) at k = 0.375, ftol = 1e-7 (the table preset); slip rows only (the
# no-slip rows do not depend on them); coarse grid, flow_m = 100 (a screen).
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
stop = first
solver = flow
flow_m = 100
ftol = 1e-7
k = 0.375
slip_rule = gate, coulomb
slip_ky = 1, 10
vth = 1e-4
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 10, 20, 25, 28, 30, 32, 34, 36, 40, 50, 60, 70, 75, 80
