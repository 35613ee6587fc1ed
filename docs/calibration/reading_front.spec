# reading_front - untried reading 3 (docs/model.md, open choice 32): only the front layer shrinks
# in a timestep (dry_schedule = front: td timesteps per layer, top to bottom, then again from the
# top), on the coarse slip-table grid of issue 5 and otherwise the lead of
# golden/sweeps/slip_table.spec.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
dry_schedule = front
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 20, 40, 80
