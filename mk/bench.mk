# bench.mk - speed of the relaxation kernel against the machine's bound (docs/performance.md).
# Two builds, each in its own directory through this Makefile (same strict flags as the normal
# build, so build/ is left alone): portable (-O2, baseline ISA) and native (-O3 -march=native).
#   make bench          bench_diff in both builds (the kernel bit for bit against bench/relax_ref.c,
#                       the code before it, on random and pathological states), then bench_kernel
#                       in both: the sqrt+div bound, the kernel and the code before it, in ns per
#                       sample node and update (medians of BENCH_REPS), the ratio kernel/bound,
#                       and the state hash after the timed updates (a mismatch fails the target).
#                       The table at the end collects the RESULT lines of both builds.
#   make bench-hashes   cf_run end to end in both builds on the reference scenes, each hash
#                       compared with the one the code before the kernel gave (about a minute).
# BENCH_REPS=n repetitions (default 7); BENCH_NATIVE_OPT / BENCH_PORTABLE_OPT change the flags.
.PHONY: bench bench-hashes bench-build

BENCH_PORTABLE_B   ?= build/bench-portable
BENCH_PORTABLE_OPT ?= -O2
BENCH_NATIVE_B     ?= build/bench-native
BENCH_NATIVE_OPT   ?= -O3 -march=native
BENCH_REPS         ?= 7
# Objects record the headers they include (DEPFLAGS, Makefile): BENCH_DEP lists their .d files.
BENCH_DEP = $(patsubst bench/%.c,$(B)/obj/bench/%.d,$(wildcard bench/*.c)) \
	$(B)/obj/bench/bench_bound_sse2.d

bench:
	+$(MAKE) --no-print-directory B=$(BENCH_PORTABLE_B) OPT="$(BENCH_PORTABLE_OPT)" bench-build
	+$(MAKE) --no-print-directory B=$(BENCH_NATIVE_B) OPT="$(BENCH_NATIVE_OPT)" bench-build
	$(BENCH_PORTABLE_B)/bench_diff
	$(BENCH_NATIVE_B)/bench_diff
	@$(BENCH_PORTABLE_B)/bench_kernel $(BENCH_REPS) "portable $(BENCH_PORTABLE_OPT)" > $(BENCH_PORTABLE_B)/bench.log; \
		st1=$$?; cat $(BENCH_PORTABLE_B)/bench.log; \
	$(BENCH_NATIVE_B)/bench_kernel $(BENCH_REPS) "native $(BENCH_NATIVE_OPT)" > $(BENCH_NATIVE_B)/bench.log; \
		st2=$$?; cat $(BENCH_NATIVE_B)/bench.log; \
	echo; echo "ns per sample node and update (medians; CPU time on a shared machine, see the [min, max] above)"; \
	printf '%-18s| %-25s| %7s | %7s | %7s | %12s | %s\n' scene build bound kernel before kernel/bound check; \
	cat $(BENCH_PORTABLE_B)/bench.log $(BENCH_NATIVE_B)/bench.log | awk -F' [|] ' '/^RESULT /{ \
		sub(/^RESULT /, "", $$1); sub(/^bound /, "", $$3); sub(/^kernel /, "", $$4); \
		sub(/^before /, "", $$5); sub(/^ratio /, "", $$6); \
		printf "%-18s| %-25s| %7s | %7s | %7s | %12s | %s\n", $$1, substr($$2, 7), $$3, $$4, $$5, $$6, $$7 }'; \
	test $$st1 -eq 0 && test $$st2 -eq 0

# name:args:expected hash (by the code before the kernel, git aa49526)
BENCH_HASH_SCENES = \
	small:L=12,H=3:64ea3be28abc2626 \
	default:L=20,H=8:42e249feda5e3b4b \
	slip:L=20,H=8,vth=1e-4:67f2933897933dc3 \
	until_stable:L=20,H=8,breaks=until_stable:36dbff57c14bf2ff \
	slip+until_stable:L=20,H=8,vth=1e-4,breaks=until_stable:1ce36950a9c86364

bench-hashes:
	+$(MAKE) --no-print-directory B=$(BENCH_PORTABLE_B) OPT="$(BENCH_PORTABLE_OPT)" bench-build
	+$(MAKE) --no-print-directory B=$(BENCH_NATIVE_B) OPT="$(BENCH_NATIVE_OPT)" bench-build
	@fail=0; for b in $(BENCH_PORTABLE_B) $(BENCH_NATIVE_B); do for sc in $(BENCH_HASH_SCENES); do \
		name=$${sc%%:*}; rest=$${sc#*:}; args=$$(echo $${rest%%:*} | tr , ' '); want=$${rest#*:}; \
		out=$$($$b/bench_run $$args); got=$$(echo "$$out" | awk '{print $$2}'); \
		if [ "$$got" = "$$want" ]; then echo "ok   $$b $$name: $$out"; \
		else echo "FAIL $$b $$name: want $$want, $$out"; fail=1; fi; \
	done; done; exit $$fail

bench-build: $(B)/bench_kernel $(B)/bench_diff $(B)/bench_run

$(B)/bench_kernel: $(B)/obj/bench/bench_kernel.o $(B)/obj/bench/bench_bound.o \
		$(B)/obj/bench/bench_bound_sse2.o $(B)/obj/bench/relax_ref.o $(B)/libclayfilm.a
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(B)/bench_diff: $(B)/obj/bench/bench_diff.o $(B)/obj/bench/relax_ref.o $(B)/libclayfilm.a
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(B)/bench_run: $(B)/obj/bench/bench_run.o $(B)/libclayfilm.a
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(B)/obj/bench/%.o: bench/%.c $(B)/obj/bench/%.d
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(DEPFLAGS) -Isrc/core -c $< -o $@

# The same bound loop at -O3 for the baseline ISA (no -march): what 2-lane SSE2 reaches on x86-64.
$(B)/obj/bench/bench_bound_sse2.o: bench/bench_bound.c $(B)/obj/bench/bench_bound_sse2.d
	@mkdir -p $(dir $@)
	$(CC) $(STD) $(FPFLAGS) $(DEPFLAGS) -O3 $(CFLAGS) -Iinclude -Isrc/core -DBOUND_NAME=bench_bound_sse2 -c $< -o $@

# The code before the kernel, built like the core (freestanding) under other names.
$(B)/obj/bench/relax_ref.o: bench/relax_ref.c $(B)/obj/bench/relax_ref.d
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(DEPFLAGS) -ffreestanding -Isrc/core -Dcf_forces=ref_forces -Dcf_relax=ref_relax -c $< -o $@

$(BENCH_DEP):
-include $(wildcard $(BENCH_DEP))
