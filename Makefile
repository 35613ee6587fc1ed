# clayfilm build. Determinism is part of the build contract: strict C99, no FP contraction,
# never fast-math. Targets: all (default), run, check, verify, clean; more in mk/*.mk.
CC      ?= cc
OPT     ?= -O2
STD      = -std=c99 -pedantic -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes -Wvla
FPFLAGS  = -ffp-contract=off -fno-fast-math -fno-math-errno
CFLAGS  ?=
ALLCFLAGS = $(STD) $(FPFLAGS) $(OPT) $(CFLAGS) -Iinclude
LDLIBS   = -lm
B       ?= build

CORE_SRC = $(sort $(wildcard src/core/*.c))
CLI_SRC  = $(sort $(filter-out src/cli/main.c,$(wildcard src/cli/*.c)))
TEST_SRC = $(sort $(wildcard verify/*.c))
CORE_OBJ = $(CORE_SRC:%.c=$(B)/obj/%.o)
CLI_OBJ  = $(CLI_SRC:%.c=$(B)/obj/%.o)
TEST_OBJ = $(TEST_SRC:%.c=$(B)/obj/%.o)

.PHONY: all run check verify clean symbols prereq
all: prereq $(B)/clayfilm $(B)/cftest

# Say exactly which package is missing instead of failing obscurely.
prereq:
	@command -v $(firstword $(CC)) >/dev/null 2>&1 || { echo "clayfilm: compiler '$(CC)' not found: apt-get install build-essential"; exit 1; }
	@command -v nm >/dev/null 2>&1 && command -v $(AR) >/dev/null 2>&1 || { echo "clayfilm: nm/ar not found: apt-get install binutils"; exit 1; }

# Every object lists the headers it includes in a .d file beside it (-MMD -MP), so a header
# change rebuilds exactly the objects that use it. An object whose .d is missing (built before
# its dependencies were recorded) is rebuilt: the .d is a prerequisite with no recipe.
DEPFLAGS = -MMD -MP
DEP = $(CORE_OBJ:.o=.d) $(CLI_OBJ:.o=.d) $(TEST_OBJ:.o=.d) $(B)/obj/src/cli/main.d

# verify/ (and bench/) test the core white-box: they see its private header src/core/sim.h.
$(B)/obj/%.o: %.c $(B)/obj/%.d
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(DEPFLAGS) $(TEST_DEFS) -Isrc/core -Isrc/cli -c $< -o $@

# The tests write their scratch files under their own build directory (verify/runner.h), so
# that builds in different directories can run their tests at the same time.
$(TEST_OBJ): TEST_DEFS = -DCFT_TMP='"$(B)/test-tmp"'

# The CLI is a client of the library: it sees only the public header include/clayfilm.h.
$(B)/obj/src/cli/%.o: src/cli/%.c $(B)/obj/src/cli/%.d
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(DEPFLAGS) -Isrc/cli -c $< -o $@

# The core is freestanding: compile it with -ffreestanding too.
$(B)/obj/src/core/%.o: src/core/%.c $(B)/obj/src/core/%.d
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(DEPFLAGS) -ffreestanding -Isrc/core -c $< -o $@

$(DEP):
-include $(wildcard $(DEP))

$(B)/libclayfilm.a: $(CORE_OBJ)
	@rm -f $@
	$(AR) rcs $@ $^

$(B)/clayfilm: $(B)/obj/src/cli/main.o $(CLI_OBJ) $(B)/libclayfilm.a
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(B)/cftest: $(TEST_OBJ) $(CLI_OBJ) $(B)/libclayfilm.a
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# The default scene, end to end.
run: prereq $(B)/clayfilm
	$(B)/clayfilm run scenes/default.scene --out $(B)/run

# The quick suite: symbol policy of the core, then the in-house runner's quick tier.
check: prereq symbols $(B)/cftest $(B)/clayfilm
	@sh verify/check_standalone.sh
	$(B)/cftest --tier quick

# The whole harness (docs/verification.md says what each check proves).
verify: prereq symbols $(B)/cftest $(B)/clayfilm
	$(B)/cftest --tier full

# The core exports exactly the functions of include/clayfilm.h (its other names are cfi_) and
# references no allocator and no stdio; the self-test plants each violation and expects a failure.
symbols: $(B)/libclayfilm.a
	@sh verify/check_symbols.sh $(B)/libclayfilm.a
	@CC="$(CC)" AR="$(AR)" sh verify/check_symbols_selftest.sh $(B)/libclayfilm.a

clean:
	rm -rf $(B)

-include $(sort $(wildcard mk/*.mk))
