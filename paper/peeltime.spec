# peeltime.spec - the peeling and crack times against S2 (Fig. 4; claims peel_time_rises,
# peel_time_fit, peel_time_order, crack_time_flat): t_d = 1 and 80, S2 = 0.02..0.2 in steps of
# 0.01, the preset's slip, outcome and times at the first completion (38 runs). t_p is fitted as
# A + B S2 + C S2^2 over the runs that peel first (or peel and crack in the same timestep).
L = 20
H = 8
S1 = 0.1
stop = first
td = 1, 80
S2 = 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09, 0.1, 0.11, 0.12, 0.13, 0.14, 0.15, 0.16, 0.17, 0.18, 0.19, 0.2
