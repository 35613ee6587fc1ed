# slip_table_full - the paper's whole slip cross-over table (docs/model.md, "What the paper
# reports"): L = 20, H = 8, S1 = 0.1, S2 = 0.04..0.07, slip (V_th = 1e-4) against no slip, every
# t_d from 1 to 80 (640 runs), stop at the first completion, on the model of
# golden/sweeps/slip_table.spec (stagnation, break-and-relax until stable, gate rule, slip_ky =
# 1). It runs with solver flow, flow_m = 10: on the 72 runs of slip_table.spec that setting gives
# the paper scheme's outcome, t_crack, t_peel and break count in every run (docs/performance.md,
# "Slip table"); the paper scheme would need about 3 hours on 2 cores for the 640 runs, this about
# 6-11 minutes. Regenerate: make golden-sweeps-update SWEEPS=slip_table_full; expected:
# slip_table_full.phase.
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
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1..80
