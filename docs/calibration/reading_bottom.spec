# reading_bottom - untried reading 4 (docs/model.md, open choice 33): slip on the sample's bottom
# row instead of the substrate nodes (slip_site = bottom; the substrate is fixed, row 1 obeys the
# gate rule in x), on the coarse slip-table grid of issue 5. Only vth = 1e-4: with vth = inf the
# reading is the no-slip column of golden/sweeps/slip_table.phase and of the other readings.
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
slip_site = bottom
vth = 1e-4
S2 = 0.04, 0.05, 0.06, 0.07
td = 1, 5, 20, 40, 80
