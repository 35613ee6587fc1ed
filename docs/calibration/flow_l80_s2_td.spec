# flow_l80_s2_td - crack counts at L = 80, H = 4/8/12, against S2 and t_d (not given by the paper).
# Lead combination otherwise (stagnation, until_stable, gate slip 1e-4, ky 1, S1 = 0.1,
# S2 = 0.5, t_d = 1), run with solver flow, flow_m = 10 (the paper scheme's break history on every
# golden scene; docs/performance.md). Command: docs/calibration.md, "L = 80 sensitivity".
L = 80
S1 = 0.1
criterion = stagnation
breaks = until_stable
vth = 1e-4
slip_rule = gate
slip_ky = 1
solver = flow
flow_m = 10
H = 4, 8, 12
S2 = 0.1, 0.2, 0.5
td = 1, 2, 3
