# stress.mk - numerical stress tests (verify/stress/, findings in docs/stability.md):
#   make stress   dt sweep past the stability limit, extreme scenes, one-ulp sensitivity, long
#                 runs with energy/force statistics; each program exits 1 when a claim fails.
# Built -O3 -march=native in $(STRESS_B) (bit-identical to the portable build: the kernel
# guarantees it, docs/porting.md) and run one after the other under nice. Logs: $(STRESS_B)/*.log.
.PHONY: stress

STRESS_B    ?= $(B)/stress
STRESS_OPT  ?= -O3 -march=native
STRESS_PROG  = stress_dt stress_extremes stress_ulp stress_long
STRESS_UTIL  = verify/stress/stress_util.c src/cli/scene_file.c src/cli/text.c

$(STRESS_B)/%: verify/stress/%.c $(STRESS_UTIL) verify/stress/stress_util.h $(STRESS_B)/libclayfilm.a
	$(CC) $(ALLCFLAGS) $(STRESS_OPT) -Isrc/core -Isrc/cli -Iverify/stress $< $(STRESS_UTIL) \
		$(STRESS_B)/libclayfilm.a -o $@ $(LDLIBS)

$(STRESS_B)/libclayfilm.a: $(CORE_SRC) $(wildcard include/*.h src/core/*.h)
	+$(MAKE) --no-print-directory B=$(STRESS_B) OPT="$(STRESS_OPT)" $@

stress: $(STRESS_PROG:%=$(STRESS_B)/%)
	@rc=0; t0=$$(date +%s); \
	for p in $(STRESS_PROG); do \
		echo "== $$p (log $(STRESS_B)/$$p.log)"; s=$$(date +%s); \
		nice $(STRESS_B)/$$p golden >$(STRESS_B)/$$p.log 2>&1 || rc=1; \
		grep -E "^(stress_|  FAIL|.*critical dt)" $(STRESS_B)/$$p.log; \
		echo "   $$(( $$(date +%s) - s )) s"; \
	done; \
	echo "stress: $$(( $$(date +%s) - t0 )) s in all"; exit $$rc
