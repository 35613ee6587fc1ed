# s2_rel - stage 2: criterion (b) read as a relative change (stagnation_rel) with solver flow2
# (docs/performance.md: the paper scheme's history for this reading), for k = 0.375 and 0.8
# and ftol = 1e-5 (dimensionless here; docs/calibration.md found it the nearest), coarse grid, flow2's flow_m = 200.
L = 20
H = 8
S1 = 0.1
criterion = stagnation_rel
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
solver = flow2
flow_m = 200
k = 0.375, 0.8
ftol = 1e-5
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 10, 20, 25, 28, 30, 32, 34, 36, 40, 50, 60, 70, 75, 80
