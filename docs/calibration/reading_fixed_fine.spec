# reading_fixed_fine - reading 2 (fixed_updates = 30000) on t_d between the coarse points, at
# the S2 where reading_fixed.spec switches with t_d (0.05, 0.06).
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
fixed_updates = 30000
vth = 1e-4, inf
S2 = 0.05, 0.06
td = 2, 10, 30, 60
