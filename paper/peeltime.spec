# peeltime.spec - the peeling and crack times against S2 (Fig. 4; claims peel_time_rises,
# peel_time_fit, peel_time_order, crack_time_flat): t_d = 1 and 80, the preset's slip, outcome and
# times at the first completion; S2 in steps of 0.0025 up to 0.045 (the runs that peel first lie
# below the cross-over, about 0.04-0.045 with the lead), then up to 0.2 for the crack time (42
# runs). t_p is fitted as A + B S2 + C S2^2 over the runs that peel first (or peel and crack in
# the same timestep).
L = 20
H = 8
S1 = 0.1
stop = first
td = 1, 80
S2 = 0.02, 0.0225, 0.025, 0.0275, 0.03, 0.0325, 0.035, 0.0375, 0.04, 0.0425, 0.045, 0.05, 0.06, 0.07, 0.08, 0.1, 0.12, 0.14, 0.16, 0.18, 0.2
