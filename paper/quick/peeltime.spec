# quick/peeltime.spec - make paper-quick: S2 in steps of 0.02 and the cross-over's neighbours.
S2 = 0.02, 0.03, 0.04, 0.05, 0.06, 0.08, 0.12, 0.16, 0.2
