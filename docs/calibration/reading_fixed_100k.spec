# reading_fixed_100k - reading 2 on the coarse slip-table grid at N = 100000, the N whose L = 80
# crack counts came out as the paper's (9 / 7 for H = 4 / 8).
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
fixed_updates = 100000
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 20, 40, 80
