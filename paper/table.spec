# table.spec - the paper's slip table (claim slip_table): L = 20, H = 8, S1 = 0.1, S2 = 0.04..0.07,
# slip (vth = 1e-4) against none, every t_d from 1 to 80, outcome at the first completion (640
# runs). Scored cell by cell with the rule of `clayfilm score` (docs/reproduction.md). Its rows
# also fill the S2 = 0.04..0.07 rows of the phase diagram (phase.spec).
L = 20
H = 8
S1 = 0.1
stop = first
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1..80
