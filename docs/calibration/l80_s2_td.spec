# l80_s2_td - crack counts at L = 80 against the two values the paper does not give for these
# runs: S2 and t_d (lead combination otherwise: stagnation, until_stable, gate slip 1e-4).
L = 80
S1 = 0.1
criterion = stagnation
breaks = until_stable
vth = 1e-4
slip_rule = gate
slip_ky = 1
H = 4
S2 = 0.1, 0.2, 0.5
td = 1, 2, 3
