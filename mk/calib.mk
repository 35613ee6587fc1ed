# calib.mk - the figures of the calibration search (docs/calibration.md, "The joint search"):
#   make calib-figures   the Pareto front (docs/img/calib_front.svg and its table front.md, from
#                        docs/calibration/search/front.csv) and the probability map of the
#                        perturbed slip table (docs/img/calib_probmap.svg, from the perturbation
#                        results in docs/calibration/search/perturb_table/; its text form in
#                        perturb_table/probmap.txt; needs `clayfilm score` for the paper's table)
#   make calib-check     the two tools on hand-made inputs (verify/calib_tools.sh); make check
#                        and make verify run it
.PHONY: calib-figures calib-check
CALIB_DIR = docs/calibration/search
CALIB_PERTURB = $(sort $(wildcard $(CALIB_DIR)/perturb_table/*.results.csv))

# The paper's table comes from `clayfilm score` (src/cli/paper.c holds it), as phase lines.
calib-figures: $(B)/calib_front $(B)/calib_probmap $(B)/clayfilm
	$(B)/calib_front $(CALIB_DIR)/front.csv docs/img/calib_front.svg > $(CALIB_DIR)/front.md.tmp
	mv $(CALIB_DIR)/front.md.tmp $(CALIB_DIR)/front.md
	$(B)/clayfilm score --table golden/sweeps/slip_table_full.results.csv \
		--spec golden/sweeps/slip_table_full.spec \
		| awk '/ paper \|/ { print $$1, $$2, "|", $$5, "|" }' > $(B)/paper.phase
	$(B)/calib_probmap docs/img/calib_probmap.svg --paper $(B)/paper.phase $(CALIB_PERTURB) \
		> $(CALIB_DIR)/perturb_table/probmap.txt

$(B)/calib_front: $(B)/obj/bench/calib_front.o
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^

$(B)/calib_probmap: $(B)/obj/bench/calib_probmap.o
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^

calib-check: $(B)/calib_front $(B)/calib_probmap
	@sh verify/calib_tools.sh $(B)
check verify: calib-check
