# slip_table - the paper's slip cross-over table (docs/model.md, "What the paper reports") as our
# model computes it: L = 20, H = 8, S1 = 0.1, S2 = 0.04..0.07, slip (V_th = 1e-4) against no slip,
# t_d on a coarse grid (the paper sweeps t_d = 1..80; this grid is the one an independent
# prototype used, 72 runs), stop at the first completion. Model: the same calibration lead as
# golden/paper_L80_H*.scene (stagnation, break-and-relax until stable, gate rule, slip_ky = 1).
# Regenerate: make golden-sweeps-update (docs/calibration.md); expected: slip_table.phase.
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
