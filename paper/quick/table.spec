# quick/table.spec - make paper-quick: the slip table on t_d = 1, 10, 30, 80 (32 runs).
td = 1, 10, 30, 80
