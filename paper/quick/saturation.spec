# quick/saturation.spec - make paper-quick: three S2.
S2 = 0.5, 1, 5
