# golden.mk - golden scenes: golden/NAME.scene with its expected summary and hash in
# golden/NAME.expected (golden/README.md; verify/golden.sh does the work).
#   make golden-check      the quick set named in golden/QUICK (CI): run each scene through the
#                          CLI and compare; on a mismatch print the actual output, the diff
#                          and the first timestep that differs from golden/traces/NAME.trace
#                          (GOLDEN_REF=path/to/a/passing/clayfilm: also the update, node, field
#                          and ulps, by verify/where.sh)
#   make golden-check-all  every golden/*.scene
#   make golden-update     regenerate every golden/NAME.expected (and its trace), then show `git diff --stat`
#                          and `git diff golden/` for review (nothing is committed)
# GOLDEN="name1 name2" restricts any of them to those scenes.
.PHONY: golden-check golden-check-all golden-update
GOLDEN ?=

golden-check: $(B)/clayfilm
	CLAYFILM=$(B)/clayfilm GOLDEN="$(GOLDEN)" sh verify/golden.sh check --quick

golden-check-all: $(B)/clayfilm
	CLAYFILM=$(B)/clayfilm GOLDEN="$(GOLDEN)" sh verify/golden.sh check --all

golden-update: $(B)/clayfilm
	CLAYFILM=$(B)/clayfilm GOLDEN="$(GOLDEN)" sh verify/golden.sh update --all

# Sweep goldens (golden/sweeps/NAME.spec -> NAME.results.csv and NAME.phase): the slip table and
# the t_d = 1 cross-over in S2. Long (tens of minutes on 2 cores), so not in CI.
#   make golden-sweeps-check [SWEEPS="slip_table"]   run from scratch and compare
#   make golden-sweeps-update [SWEEPS=...]           regenerate, then show the diff for review
.PHONY: golden-sweeps-check golden-sweeps-update
SWEEPS ?=
golden-sweeps-check: $(B)/clayfilm
	CLAYFILM=$(B)/clayfilm sh verify/golden_sweeps.sh check $(SWEEPS)

golden-sweeps-update: $(B)/clayfilm
	CLAYFILM=$(B)/clayfilm sh verify/golden_sweeps.sh update $(SWEEPS)
