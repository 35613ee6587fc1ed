# slip_table_grid_flow - golden/sweeps/slip_table.spec (72 runs) with solver flow, flow_m = 100:
# L = 20, H = 8, S1 = 0.1, S2 = 0.04..0.07, slip (V_th = 1e-4) against no slip, t_d on a coarse
# grid (the paper sweeps t_d = 1..80; this coarse grid has 72 runs), stop
# at the first completion. Model: the same calibration lead as golden/paper_L80_H*.scene
# (stagnation, break-and-relax until stable, gate rule, slip_ky = 1).
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 2, 5, 10, 20, 30, 40, 60, 80
solver = flow
flow_m = 100
