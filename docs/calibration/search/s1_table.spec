# s1_table - stage 1 of the joint search: the slip table on the coarse grid (16 t_d, 4 S2,
# slip against no slip: 128 cells) for the force scale k and the tolerance ftol, on the
# slip-table rules (stagnation, until_stable, gate, slip_ky = 1, S1 = 0.1, stop = first).
# flow_m = 100 for speed (a screen only; the chosen points are rerun at flow_m = 10).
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
k = 0.2, 0.25, 0.275, 0.3, 0.325, 0.35, 0.375, 0.4, 0.5
ftol = 5e-8, 1e-7, 2e-7
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 10, 20, 25, 28, 30, 32, 34, 36, 40, 50, 60, 70, 75, 80
