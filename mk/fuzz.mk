# fuzz.mk - libFuzzer harnesses (fuzz/*.c): the scene reader/validator, the core's checkpoint
# restore and the CLI's checkpoint file reader, built with clang -fsanitize=fuzzer,address,
# undefined in $(FUZZ_B) (the normal build in $(B) is left alone). Needs clang with its fuzzer
# runtime (Debian: apt-get install clang libclang-rt-14-dev). Findings: docs/stability.md.
#   make fuzz        >= FUZZ_RUNS (1e6) executions of each target from the seed corpus; a crash,
#                    leak, UB or failed property stops it with the input in $(FUZZ_B)/crash-*
#   make fuzz-smoke  FUZZ_SMOKE_RUNS (20000) executions or 20/15/15 s of each target: < 60 s of
#                    fuzzing, no network (CI)
#   make fuzz-deep   a long campaign: FUZZ_DEEP_RUNS (1e7) executions of each target, or
#                    FUZZ_DEEP_SECONDS of each (run it niced; docs/stability.md has the figures)
#   make fuzz-corpus minimise what the fuzzer found (-merge=1 into a fresh directory) into
#                    fuzz/corpus/TARGET/, the kept corpus every run starts from
# The corpus grows in $(FUZZ_B)/corpus-*; the seeds are scenes/, golden/, docs/calibration/ and
# fuzz/seeds/ (hand-made hostile cases), checkpoints written by fuzz/make_checkpoint_seeds.c, and
# the kept corpora fuzz/corpus/scene, fuzz/corpus/checkpoint, fuzz/corpus/file.
.PHONY: fuzz fuzz-smoke fuzz-build fuzz-deep fuzz-corpus

FUZZ_CC         ?= clang
FUZZ_B          ?= $(B)/fuzz
FUZZ_RUNS       ?= 1000000
FUZZ_SMOKE_RUNS ?= 20000
FUZZ_DEEP_RUNS  ?= 10000000
FUZZ_DEEP_SECONDS ?= 0
FUZZ_FLAGS       = -std=c99 -g -O1 -ffp-contract=off -fno-omit-frame-pointer \
                   -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
                   -Iinclude -Isrc/core -Isrc/cli
FUZZ_OPTS        = -max_len=4096 -timeout=10 -rss_limit_mb=1024 -print_final_stats=1
FUZZ_SCENE_SRC   = fuzz/fuzz_scene.c src/cli/scene_file.c src/cli/text.c $(CORE_SRC)
FUZZ_CKPT_SRC    = fuzz/fuzz_checkpoint.c $(CORE_SRC)
FUZZ_FILE_SRC    = fuzz/fuzz_checkpoint_file.c src/cli/checkpoint.c src/cli/output.c \
                   src/cli/scene_file.c src/cli/text.c $(CORE_SRC)

fuzz-build: $(FUZZ_B)/fuzz_scene $(FUZZ_B)/fuzz_checkpoint $(FUZZ_B)/fuzz_checkpoint_file \
            $(FUZZ_B)/corpus-scene/.seeded $(FUZZ_B)/corpus-checkpoint/.seeded \
            $(FUZZ_B)/corpus-file/.seeded

$(FUZZ_B)/fuzz_scene: $(FUZZ_SCENE_SRC) $(wildcard include/*.h src/core/*.h src/cli/*.h)
	@command -v $(FUZZ_CC) >/dev/null 2>&1 || { echo "fuzz: $(FUZZ_CC) not found: apt-get install clang"; exit 1; }
	@mkdir -p $(dir $@)
	@printf 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n);\nint LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n) { (void)d; (void)n; return 0; }\n' \
		| $(FUZZ_CC) -fsanitize=fuzzer -x c - -o $(dir $@)probe 2>/dev/null || \
		{ echo "fuzz: $(FUZZ_CC) cannot link -fsanitize=fuzzer: apt-get install libclang-rt-14-dev (the compiler-rt of your clang)"; exit 1; }
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(FUZZ_SCENE_SRC) -o $@ -lm

$(FUZZ_B)/fuzz_checkpoint: $(FUZZ_CKPT_SRC) $(wildcard include/*.h src/core/*.h)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(FUZZ_CKPT_SRC) -o $@ -lm

$(FUZZ_B)/fuzz_checkpoint_file: $(FUZZ_FILE_SRC) $(wildcard include/*.h src/core/*.h src/cli/*.h)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_FLAGS) $(FUZZ_FILE_SRC) -o $@ -lm

# Seed corpora: copies, so the fuzzer's additions never land in the repository.
$(FUZZ_B)/corpus-scene/.seeded: $(wildcard scenes/*.scene golden/*.scene docs/calibration/*.spec fuzz/seeds/* fuzz/corpus/scene/*)
	@mkdir -p $(dir $@)
	cp scenes/*.scene golden/*.scene docs/calibration/*.spec fuzz/seeds/* $(dir $@)
	$(if $(wildcard fuzz/corpus/scene/*),cp fuzz/corpus/scene/* $(dir $@))
	@touch $@

$(FUZZ_B)/corpus-checkpoint/.seeded: fuzz/make_checkpoint_seeds.c fuzz/fuzz_checkpoint.c $(CORE_SRC) $(wildcard fuzz/corpus/checkpoint/*)
	@mkdir -p $(dir $@)
	$(if $(wildcard fuzz/corpus/checkpoint/*),cp fuzz/corpus/checkpoint/* $(dir $@))
	$(CC) $(STD) $(FPFLAGS) -O1 -Iinclude -Isrc/core fuzz/make_checkpoint_seeds.c fuzz/fuzz_checkpoint.c \
		$(CORE_SRC) -o $(FUZZ_B)/make_checkpoint_seeds -lm
	$(FUZZ_B)/make_checkpoint_seeds $(dir $@)
	@touch $@

# Checkpoint files of the CLI: a small scene checkpointed at its end, and one mid-run.
$(FUZZ_B)/corpus-file/.seeded: $(B)/clayfilm $(wildcard fuzz/corpus/file/*)
	@mkdir -p $(dir $@)
	$(if $(wildcard fuzz/corpus/file/*),cp fuzz/corpus/file/* $(dir $@))
	$(B)/clayfilm run scenes/small.scene --set max_steps=200 --checkpoint $(dir $@)end.ckpt >/dev/null
	$(B)/clayfilm run golden/small_peel_first.scene --checkpoint $(dir $@)peel.ckpt \
		--checkpoint-every 5 >/dev/null
	@touch $@

# -runs counts executions; both targets run one after the other (one core each would halve the
# machine for everyone else). The time each took is printed by `time`.
fuzz: fuzz-build
	cd $(FUZZ_B) && time ./fuzz_scene $(FUZZ_OPTS) -runs=$(FUZZ_RUNS) corpus-scene
	cd $(FUZZ_B) && time ./fuzz_checkpoint $(FUZZ_OPTS) -runs=$(FUZZ_RUNS) corpus-checkpoint
	cd $(FUZZ_B) && time ./fuzz_checkpoint_file $(FUZZ_OPTS) -max_len=16384 -runs=$(FUZZ_RUNS) corpus-file

fuzz-smoke: fuzz-build
	cd $(FUZZ_B) && ./fuzz_scene $(FUZZ_OPTS) -runs=$(FUZZ_SMOKE_RUNS) -max_total_time=20 corpus-scene
	cd $(FUZZ_B) && ./fuzz_checkpoint $(FUZZ_OPTS) -runs=$(FUZZ_SMOKE_RUNS) -max_total_time=15 corpus-checkpoint
	cd $(FUZZ_B) && ./fuzz_checkpoint_file $(FUZZ_OPTS) -max_len=16384 -runs=$(FUZZ_SMOKE_RUNS) -max_total_time=15 corpus-file

# The long campaign, one target after the other. A slow but finite input (cf_init of a scene that
# dries over millions of steps takes seconds under the sanitizers) is no finding: the limit per
# input is raised to 60 s so that only a hang stops it.
FUZZ_DEEP_OPTS = -max_len=4096 -timeout=60 -rss_limit_mb=1024 -print_final_stats=1 \
                 -runs=$(FUZZ_DEEP_RUNS) -max_total_time=$(FUZZ_DEEP_SECONDS)
fuzz-deep: fuzz-build
	cd $(FUZZ_B) && time ./fuzz_scene $(FUZZ_DEEP_OPTS) corpus-scene
	cd $(FUZZ_B) && time ./fuzz_checkpoint $(FUZZ_DEEP_OPTS) corpus-checkpoint
	cd $(FUZZ_B) && time ./fuzz_checkpoint_file $(FUZZ_DEEP_OPTS) -max_len=16384 corpus-file

# The smallest subset of each grown corpus that keeps its coverage, into fuzz/corpus/TARGET.
fuzz-corpus: fuzz-build
	for t in scene:scene checkpoint:checkpoint checkpoint_file:file; do \
		n=$${t%%:*}; c=$${t#*:}; \
		rm -rf $(FUZZ_B)/merged-$$c && mkdir -p $(FUZZ_B)/merged-$$c && \
		(cd $(FUZZ_B) && ./fuzz_$$n -merge=1 -max_len=16384 merged-$$c corpus-$$c) >$(FUZZ_B)/merge-$$c.log 2>&1 || \
			{ tail -5 $(FUZZ_B)/merge-$$c.log; exit 1; }; \
		rm -rf fuzz/corpus/$$c && mkdir -p fuzz/corpus/$$c && cp $(FUZZ_B)/merged-$$c/* fuzz/corpus/$$c/ && \
		echo "fuzz-corpus: fuzz/corpus/$$c: $$(ls fuzz/corpus/$$c | wc -l) files, $$(du -sk fuzz/corpus/$$c | cut -f1) KiB"; \
	done
