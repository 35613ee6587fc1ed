# check_counts - the paper scheme itself (solver = paper) on a sample of the counts preset's cells
# (k = 0.8, ftol = 1e-7): S2 = 0.06, the row that decides the table, at
# t_d = 1, 20, 35, with and without slip; compared with s5_full_counts (solver flow,
# flow_m = 10) on outcome, t_crack, t_peel, t_hcrack, breaks, pieces and the crack counts.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
solver = paper
k = 0.8
ftol = 1e-7
vth = 1e-4, inf
S2 = 0.06
td = 1, 20, 35
