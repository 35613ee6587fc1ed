# flow_l80_force - criterion (a): full equilibrium (max force < 1e-7) every timestep, at
# H = 4/8/12, lead combination otherwise (until_stable, gate slip 1e-4, ky 1, S1 = 0.1, S2 = 0.5,
# t_d = 1). Solver flow at its largest stable step (flow_m = 9999: Euler at the stability limit,
# which ends within 2e-8 of the paper scheme's equilibrium at L = 20, H = 8; the paper scheme needs
# about 3e8 updates per L = 80 equilibrium). Command: docs/calibration.md, "L = 80 sensitivity".
L = 80
S1 = 0.1
S2 = 0.5
td = 1
criterion = force
breaks = until_stable
vth = 1e-4
slip_rule = gate
slip_ky = 1
solver = flow
flow_m = 9999
H = 4, 8, 12
