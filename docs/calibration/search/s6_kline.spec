# s6_kline - stage 6: the paper's ftol = 1e-7 kept, k alone between the presets (k = 1, the lead,
# is golden/sweeps/slip_table_full), coarse grid, flow_m = 100 (a screen); s1/s4 hold k = 0.25-0.5,
# 0.6, 0.7, 0.8 at this ftol.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
solver = flow
flow_m = 100
k = 0.55, 0.65, 0.75, 0.9
ftol = 1e-7
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 10, 20, 25, 28, 30, 32, 34, 36, 40, 50, 60, 70, 75, 80
