# paper_table - the table preset's whole slip cross-over table (scenes/paper_table.scene: the
# calibration lead of golden/paper_L80_H*.scene with the force scale k = 0.375): L = 20, H = 8,
# S1 = 0.1, S2 = 0.04..0.07, slip (V_th = 1e-4) against no slip, every t_d from 1 to 80 (640 runs),
# stop at the first completion, solver flow, flow_m = 10 (the paper scheme's history:
# docs/calibration/search/check_table.spec). clayfilm score: 613 of 640 cells (95.8%).
# Regenerate: make golden-sweeps-update SWEEPS=paper_table (about 25 min on one busy core).
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
solver = flow
flow_m = 10
k = 0.375
ftol = 1e-7
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1..80
