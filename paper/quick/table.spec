# quick/table.spec - make paper-quick: the slip table on t_d = 1, 20, 80 (24 runs).
td = 1, 20, 80
