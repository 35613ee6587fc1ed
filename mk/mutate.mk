# mutate.mk - mutation testing of src/core (verify/mutate/mutate.sh, generator mutgen.c): each
# single-token mutant is built by swapping its objects into a worker's own build under
# $(MUTATE_DIR) and run against the quick goldens and quick tests that execute its line
# (verify/mutate/covmap.sh, the coverage map), each alone, cheapest first; the report lists the
# survivors and ends with "killed: N%" (with its 95% interval while only a sample has run).
# Results are kept per mutant, and so is the map: a rerun resumes.
#   make mutate           every mutant, in the seeded order (hours on 2 cores: run it niced)
#   make mutate-sample    the first MUTATE_SAMPLE (40) of that order: the CI stage
#   make mutate-report    the report of what has run, without running anything
#   make mutate-sanitize  the survivors again, built as `make sanitize` builds (ASan + UBSan):
#                         which of them the sanitizers stop (results in $(MUTATE_DIR)/san)
#   make mutate-list      every mutant id and its change
# MUTATE_JOBS=N runs N workers; MUTATE_SEED picks the order; MUTATE_TIMEOUT_FACTOR (3) sets the
# limit of a stage relative to its unmutated time; MUTATE_MAP (auto) 1 or 0 uses the coverage map
# always or never (auto: when more than 16 mutants are to run, or the map is made).
.PHONY: mutate mutate-sample mutate-report mutate-sanitize mutate-list
MUTATE_JOBS   ?= 1
MUTATE_SEED   ?= clayfilm
MUTATE_SAMPLE ?= 40
MUTATE_DIR    ?= $(B)/mutate
export MUTATE_MAP

mutate:
	MUTATE_DIR=$(MUTATE_DIR) sh verify/mutate/mutate.sh -j $(MUTATE_JOBS) -s $(MUTATE_SEED)

mutate-sample:
	MUTATE_DIR=$(MUTATE_DIR) sh verify/mutate/mutate.sh -j $(MUTATE_JOBS) -s $(MUTATE_SEED) -n $(MUTATE_SAMPLE)

mutate-report:
	MUTATE_DIR=$(MUTATE_DIR) sh verify/mutate/mutate.sh --report -s $(MUTATE_SEED)

# the sanitizers' build and options are make sanitize's (mk/quality.mk)
mutate-sanitize:
	MUTATE_DIR=$(MUTATE_DIR) MUTATE_SAN_OPT="$(ASAN_OPT)" MUTATE_SAN_CFLAGS="$(ASAN_FLAGS)" \
		ASAN_OPTIONS=$(ASAN_OPTS) UBSAN_OPTIONS=$(UBSAN_OPTS) \
		sh verify/mutate/mutate.sh --sanitize-survivors -j $(MUTATE_JOBS) -s $(MUTATE_SEED)

mutate-list:
	@MUTATE_DIR=$(MUTATE_DIR) sh verify/mutate/mutate.sh --list
