# reading_side - untried reading 6 (docs/model.md, open choice 34): peeling judged per side of a
# crack (peel_rule = side: peeling completes when some piece that reaches row 1 is held by no
# intact adhesion spring), on the coarse slip-table grid of issue 5.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
peel_rule = side
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 20, 40, 80
