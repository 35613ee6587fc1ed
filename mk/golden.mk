# golden.mk - golden scenes: golden/NAME.scene with its expected summary and hash in
# golden/NAME.expected (golden/README.md; verify/golden.sh does the work).
#   make golden-check      the quick set named in golden/QUICK (CI): run each scene through the
#                          CLI and compare; on a mismatch print the actual output and the diff
#   make golden-check-all  every golden/*.scene
#   make golden-update     regenerate every golden/NAME.expected, then show `git diff --stat`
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
