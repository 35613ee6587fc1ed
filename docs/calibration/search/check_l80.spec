# check_l80 - the paper scheme itself (solver = paper) on the counts preset's three L = 80 films
# (k = 0.8, ftol = 1e-7, S2 = 0.5, t_d = 1, slip), to the dried state; compared with the
# golden films golden/paper_counts_L80_H*.scene (solver flow, flow_m = 10).
L = 80
S1 = 0.1
S2 = 0.5
td = 1
criterion = stagnation
breaks = until_stable
vth = 1e-4
slip_rule = gate
slip_ky = 1
solver = paper
k = 0.8
ftol = 1e-7
H = 4, 8, 12
