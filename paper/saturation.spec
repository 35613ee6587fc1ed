# saturation.spec - beyond S2 = 0.5 the crack pattern no longer changes (claim phase_saturation):
# the dried film at t_d = 1 for S2 = 0.5 .. 5. The same pattern means the same final state hash
# (every spring's state and every position) and the same crack counts.
L = 20
H = 8
S1 = 0.1
stop = dried
td = 1
S2 = 0.5, 0.75, 1, 2, 5
