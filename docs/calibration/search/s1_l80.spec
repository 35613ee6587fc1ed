# s1_l80 - stage 1 of the joint search: the L = 80 crack-count films (H = 4, 8, 12) for the
# same k and ftol as s1_table, on the calibration lead's film (S2 = 0.5, t_d = 1) with and
# without slip, run to the dried state. flow_m = 100 (a screen).
L = 80
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
solver = flow
flow_m = 100
S2 = 0.5
td = 1
k = 0.2, 0.25, 0.275, 0.3, 0.325, 0.35, 0.375, 0.4, 0.5
ftol = 5e-8, 1e-7, 2e-7
vth = 1e-4, inf
H = 4, 8, 12
