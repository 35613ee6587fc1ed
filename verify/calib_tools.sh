#!/bin/sh
# calib_tools.sh - the calibration's figure tools (bench/calib_front.c, bench/calib_probmap.c,
# make calib-figures) on inputs made here whose answers are worked out by hand in the comments:
# which points are on the Pareto front, where the front's staircase runs, how a perturbed
# table's cells tally against the paper, how tall each bar is. Bad input must fail and leave
# the figure written before as it was. `make check` runs it (mk/calib.mk).
# Usage: verify/calib_tools.sh BUILD_DIR   (BUILD_DIR holds calib_front and calib_probmap)
set -u
b=${1:-build}
dir=$b/test-tmp/calib
rm -rf "$dir"; mkdir -p "$dir"
pass=0; fail=0
ok() { echo "ok   calib/$1"; pass=$((pass + 1)); }
bad() { echo "FAIL calib/$1: $2"; fail=$((fail + 1)); }
has() { grep -qF -- "$2" "$1"; }

# The front. Grid of 640 cells: B (500/640, error 0) and A (600/640, error 10) are on it, C
# (550/640, error 12) is dominated by A; grid of 128 cells: E alone (100/128, error 3), on its
# own front although B is as good in share (78.125%) and better in error: grids do not compare.
# Axes: max error 12, so x = 70 + 530 e / 13; the lowest share 0.78125 rounds down to 0.75, so
# y = 470 - 440 (s - 0.75) / 0.25. B: (70.0, 415.0); A: (477.7, 140.0); C (559.2, 277.5); D
# (477.7, 167.5); E (192.3, 415.0). The staircase runs B, across at B's height to A's error, then up to A.
cat > "$dir/front.csv" <<'EOF'
# name,agree,cells,count_error
A,600,640,10
C,550,640,12
D,590,640,10
B,500,640,0
E,100,128,3
EOF
cat > "$dir/front.want" <<'EOF'
| on the front | reading | table of | cells as the paper's | count error |
|---|---|---|---|---|
| 1 | B | 640 cells | 500 (78.1%) | 0 |
| 2 | A | 640 cells | 600 (93.8%) | 10 |
| 3 | E | 128 cells | 100 (78.1%) | 3 |
EOF
if "$b/calib_front" "$dir/front.csv" "$dir/front.svg" > "$dir/front.md"; then
  f=$dir/front.svg
  if cmp -s "$dir/front.md" "$dir/front.want"; then ok front_table
  else bad front_table "$(diff "$dir/front.want" "$dir/front.md" | tr '\n' ' ')"; fi
  if has "$f" 'points="70.0,415.0 477.7,415.0 477.7,140.0"'; then ok front_staircase
  else bad front_staircase "no staircase B -> A at 70.0,415.0 477.7,415.0 477.7,140.0"; fi
  if has "$f" '>1: B, 500/640, error 0<' && has "$f" '>2: A, 600/640, error 10<' &&
     has "$f" '>3: E, 100/128, error 3<' && ! has "$f" ': C, ' && ! has "$f" ': D, '; then ok front_members
  else bad front_members "want B, A (grid 640) and E (grid 128) named in that order, C and D not"; fi
  if has "$f" '<circle cx="559.2" cy="277.5" r="3" fill="white"' &&
     has "$f" '<circle cx="477.7" cy="167.5" r="3" fill="white"' &&
     has "$f" '<circle cx="192.3" cy="415.0" r="4" fill="#1f77b4"'; then ok front_points
  else bad front_points "C and D rings at (559.2, 277.5), (477.7, 167.5), E filled in the second colour at (192.3, 415.0)"; fi
else bad front_run "calib_front failed on a good input"; fi
cp "$dir/front.svg" "$dir/front.before"
printf 'A,700,640,1\n' > "$dir/front_bad.csv"
if "$b/calib_front" "$dir/front_bad.csv" "$dir/front.svg" > /dev/null 2> "$dir/err.txt"; then
  bad front_bad_input "700 of 640 cells accepted"
elif ! has "$dir/err.txt" "front_bad.csv: bad line"; then bad front_bad_input "error does not name the file"
elif ! cmp -s "$dir/front.svg" "$dir/front.before"; then bad front_bad_input "the old figure was changed"
else ok front_bad_input; fi

# The probability map: three tables over the cells (slip, S2 0.05) and (no slip, S2 0.05) at
# t_d = 1, 2, 3, rows in any order; the third writes S2 one ulp above 0.05 (the same cell) and
# has a failed run. Paper: slip p x x (x: crack or both), no slip p p (nothing at t_d = 3).
#   slip t_d 1: p p p          unanimous p, the paper's
#   slip t_d 2: c b c          majority c, mixed; the paper's x is among them
#   slip t_d 3: b b b          unanimous b, the paper's x
#   no slip t_d 1: p p E       majority p, mixed; the paper's p is among them
#   no slip t_d 2: c c c       unanimous c, not the paper's p
#   no slip t_d 3: c c c       unanimous c, the paper silent
# So: cells 6, unanimous 4, mixed 2; unanimous and the paper's 2, not 1, mixed with 2. The bar
# of slip t_d 2 (x = 120 + 10, row 0 at y = 40, height 36): crack 2/3 = 24 on top, both 12.
h=run,vth,S2,td,status,outcome
printf '%s\n0,1e-4,0.05,2,ok,crack\n1,1e-4,0.05,1,ok,peel\n2,1e-4,0.05,3,ok,both\n3,inf,0.05,3,ok,crack\n4,inf,0.05,2,ok,crack\n5,inf,0.05,1,ok,peel\n' "$h" > "$dir/t1.csv"
printf '%s\n0,inf,0.05,1,ok,peel\n1,inf,0.05,2,ok,crack\n2,inf,0.05,3,ok,crack\n3,1e-4,0.05,1,ok,peel\n4,1e-4,0.05,2,ok,both\n5,1e-4,0.05,3,ok,both\n' "$h" > "$dir/t2.csv"
printf '%s\n0,1e-4,0.05000000000000001,1,ok,peel\n1,1e-4,0.05000000000000001,2,ok,crack\n2,1e-4,0.05000000000000001,3,ok,both\n3,inf,0.05,1,failed,none\n4,inf,0.05,2,ok,crack\n5,inf,0.05,3,ok,crack\n' "$h" > "$dir/t3.csv"
printf 'vth=1e-4 S2=0.05 | pxx |\nvth=inf S2=0.05 | pp |\n' > "$dir/paper.phase"
cat > "$dir/map.want" <<'EOF'
vth=1e-4 S2=0.05 | pcb |
                 |  ^  |
vth=inf S2=0.05 | pcc |
                | ^   |
cells 6, unanimous 4, mixed 2; unanimous and the paper's 2, unanimous and not the paper's 1, mixed with the paper's among the outcomes 2
EOF
if "$b/calib_probmap" "$dir/map.svg" --paper "$dir/paper.phase" "$dir/t1.csv" "$dir/t2.csv" "$dir/t3.csv" > "$dir/map.txt"; then
  if cmp -s "$dir/map.txt" "$dir/map.want"; then ok probmap_text
  else bad probmap_text "$(diff "$dir/map.want" "$dir/map.txt" | tr '\n' ' ')"; fi
  if has "$dir/map.svg" '<rect x="130.0" y="40.00" width="9.0" height="24.00" fill="#d62728"/>' &&
     has "$dir/map.svg" '<rect x="130.0" y="64.00" width="9.0" height="12.00" fill="#9467bd"/>'; then
    ok probmap_bars
  else bad probmap_bars "slip t_d 2: crack 24 high at y 40, both 12 high at y 64"; fi
else bad probmap_run "calib_probmap failed on a good input"; fi
cp "$dir/map.svg" "$dir/map.before"
printf 'run,S2,td,status,outcome\n0,0.05,1,ok,peel\n' > "$dir/novth.csv"
if "$b/calib_probmap" "$dir/map.svg" "$dir/novth.csv" > /dev/null 2> "$dir/err.txt"; then
  bad probmap_bad_input "a table without vth accepted"
elif ! has "$dir/err.txt" "novth.csv: header lacks vth"; then bad probmap_bad_input "error does not name the file"
elif ! cmp -s "$dir/map.svg" "$dir/map.before"; then bad probmap_bad_input "the old figure was changed"
else ok probmap_bad_input; fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
