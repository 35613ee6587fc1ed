# quick/phase.spec - make paper-quick: four S2 and the quick table's t_d (32 runs).
S2 = 0.02, 0.1, 0.2, 0.5
td = 1, 10, 30, 80
