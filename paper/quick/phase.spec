# quick/phase.spec - make paper-quick: three S2 beyond the table's and the quick table's t_d
# (18 runs).
S2 = 0.02, 0.1, 0.5
td = 1, 20, 80
