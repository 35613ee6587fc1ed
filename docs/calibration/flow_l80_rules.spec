# flow_l80_rules - one break per timestep or until stable, slip or not, at H = 4/8/12.
# Lead combination otherwise (stagnation, until_stable, gate slip 1e-4, ky 1, S1 = 0.1,
# S2 = 0.5, t_d = 1), run with solver flow, flow_m = 10 (the paper scheme's break history on every
# golden scene; docs/performance.md). Command: docs/calibration.md, "L = 80 sensitivity".
L = 80
S1 = 0.1
criterion = stagnation
slip_rule = gate
slip_ky = 1
solver = flow
flow_m = 10
S2 = 0.5
td = 1
H = 4, 8, 12
breaks = one, until_stable
vth = 1e-4, inf
