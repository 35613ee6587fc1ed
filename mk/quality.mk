# quality.mk - coverage, sanitizers, valgrind. Each uses its own build directory, built by this
# Makefile with extra flags, so the normal build in $(B) is left alone.
#   make coverage   gcc --coverage -O0 in build/cov, the COV_TIER tier (default full), lcov +
#                   genhtml into build/coverage/; fails when src/core line coverage < 95% or
#                   branch < 85% (thresholds: COV_LINE_MIN, COV_BRANCH_MIN; verify/coverage.sh),
#                   or when a branch of src/core not taken is not listed, with its reason, in
#                   docs/verification.md ("Branches of src/core not taken")
#   make sanitize   gcc ASan + UBSan (no recovery) -O1 in build/asan, the SAN_TIER tier (default
#                   full)
#   make memcheck   valgrind (errors and leaks fail) of the CLI on scenes/small.scene
#   make standalone-check  HEAD cloned into an empty directory passes the README's test command
.PHONY: coverage sanitize memcheck

COV_B        = build/cov
COV_OUT      = build/coverage
COV_LINE_MIN   ?= 95
COV_BRANCH_MIN ?= 85
COV_TIER     ?= full
SAN_TIER     ?= full
ASAN_B       = build/asan
ASAN_OPT     = -O1
ASAN_FLAGS   = -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g
ASAN_OPTS    = detect_leaks=1:abort_on_error=0:check_initialization_order=1:strict_string_checks=1
UBSAN_OPTS   = print_stacktrace=1:halt_on_error=1
MEMCHECK_SCENE ?= scenes/small.scene

coverage:
	+$(MAKE) --no-print-directory B=$(COV_B) CC=gcc OPT=-O0 CFLAGS=--coverage LDFLAGS= AR=ar \
		$(COV_B)/cftest $(COV_B)/clayfilm
	COV_LINE_MIN=$(COV_LINE_MIN) COV_BRANCH_MIN=$(COV_BRANCH_MIN) COV_TIER=$(COV_TIER) \
		sh verify/coverage.sh $(COV_B) $(COV_OUT)

sanitize:
	+$(MAKE) --no-print-directory B=$(ASAN_B) CC=gcc OPT=$(ASAN_OPT) CFLAGS="$(ASAN_FLAGS)" LDFLAGS= AR=ar \
		$(ASAN_B)/cftest $(ASAN_B)/clayfilm
	@rc=0; \
	echo "$(ASAN_B)/cftest --tier $(SAN_TIER)"; \
	ASAN_OPTIONS=$(ASAN_OPTS) UBSAN_OPTIONS=$(UBSAN_OPTS) $(ASAN_B)/cftest --tier $(SAN_TIER) || rc=1; \
	if [ -f $(MEMCHECK_SCENE) ]; then \
		echo "$(ASAN_B)/clayfilm run $(MEMCHECK_SCENE) --out $(ASAN_B)/run"; \
		if ASAN_OPTIONS=$(ASAN_OPTS) UBSAN_OPTIONS=$(UBSAN_OPTS) \
			$(ASAN_B)/clayfilm run $(MEMCHECK_SCENE) --out $(ASAN_B)/run >$(ASAN_B)/run.log 2>&1; \
		then echo "sanitize: CLI run of $(MEMCHECK_SCENE) clean"; \
		else cat $(ASAN_B)/run.log; echo "sanitize: CLI run of $(MEMCHECK_SCENE) FAILED"; rc=1; fi; \
	fi; \
	exit $$rc

memcheck: $(B)/clayfilm
	valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible \
		$(B)/clayfilm run $(MEMCHECK_SCENE) --out $(B)/memcheck

# The repository stands alone: HEAD cloned into an empty temporary directory passes the README's
# test command there (verify/standalone_clone.sh).
.PHONY: standalone-check
standalone-check:
	sh verify/standalone_clone.sh
