# phase.spec - the phase diagram (Fig. 2; claims phase_regions, phase_transition_td): S2 from
# 0.02 to 0.5 against t_d from 1 to 80, with slip and without, outcome at the first completion.
# The diagram joins these rows with those of table.spec (S2 = 0.04..0.07) at the t_d listed
# here, and crossover.spec's at t_d = 1 (176 runs here).
L = 20
H = 8
S1 = 0.1
stop = first
vth = 1e-4, inf
S2 = 0.02, 0.03, 0.08, 0.1, 0.15, 0.2, 0.3, 0.5
td = 1, 2, 5, 10, 20, 30, 40, 50, 60, 70, 80
