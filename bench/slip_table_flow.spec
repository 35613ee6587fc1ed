# slip_table_flow - the whole slip table of docs/reproduction.md (640 runs: L = 20, H = 8, S1 = 0.1,
# S2 = 0.04..0.07, t_d = 1..80, slip V_th = 1e-4 against none, first completion) with solver flow
# at flow_m = 100, to time the goal of 640 runs in 10 min on 2 cores. The model is
# golden/sweeps/slip_table.spec's. Run: clayfilm sweep bench/slip_table_flow.spec --out DIR -j 2
L = 20
H = 8
S1 = 0.1
criterion = stagnation
breaks = until_stable
slip_rule = gate
slip_ky = 1
stop = first
solver = flow
flow_m = 100
vth = 1e-4, inf
S2 = 0.04, 0.05, 0.06, 0.07
td = 1..80
