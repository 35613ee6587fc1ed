# quick/peeltime.spec - make paper-quick: five S2 in the peel region, three beyond (16 runs).
S2 = 0.02, 0.025, 0.03, 0.035, 0.04, 0.06, 0.12, 0.2
