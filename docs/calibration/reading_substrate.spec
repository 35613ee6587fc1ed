# reading_substrate - untried reading 5 (docs/model.md, open choice 35): springs within the
# substrate row (substrate_k = 1: unit springs of natural length 1 between neighbouring substrate
# nodes; they act only while the substrate slides), on the coarse slip-table grid of issue 5. Only
# vth = 1e-4: without slip the substrate is fixed and the springs do nothing.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
substrate_k = 1
vth = 1e-4
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 20, 40, 80
