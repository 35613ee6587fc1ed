# l80_rules - crack counts at L = 80 against the two rules the lead combination depends on:
# one break per timestep or break-and-relax until stable, and slip (V_th = 1e-4) or none.
# Everything else as golden/paper_L80_H*.scene. Run: see docs/calibration.md.
L = 80
S1 = 0.1
S2 = 0.5
td = 1
criterion = stagnation
slip_rule = gate
slip_ky = 1
H = 4, 8
breaks = one, until_stable
vth = 1e-4, inf
