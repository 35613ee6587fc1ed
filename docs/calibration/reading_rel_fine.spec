# reading_rel_fine - reading 1 (criterion = stagnation_rel, ftol = 1e-5) on a finer grid around
# the cross-overs that reading_rel.spec found: S2 = 0.055..0.065, t_d between the coarse points.
L = 20
H = 8
S1 = 0.1
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
criterion = stagnation_rel
ftol = 1e-5
vth = 1e-4, inf
S2 = 0.055, 0.06, 0.065
td = 2, 3, 10, 15, 30
