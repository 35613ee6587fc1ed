# bench_solvers.mk - solvers against the paper's scheme: time, force evaluations, endpoint error,
# break-history identity and hash (bench/bench_solvers.c), and the time/error plot with its Pareto
# front (bench/bench_pareto.c). Built -O3 -march=native in its own directory (bit-identical to
# the portable build: docs/performance.md). docs/performance.md has the results.
#   make bench-solvers          small (L=12 H=3) and L=20 H=8 golden scenes in full, the L=80 H=12
#                               golden scene for its first BENCH_SOLVERS_L80_STEPS timesteps (12;
#                               0 = the whole run, about 50 s per paper run); then criterion
#                               force: golden small_force and L=20 H=8 at dt = 0.2 (paper, flow,
#                               fire, cg, newton; about 20 s): CSV + SVG
#   make bench-solvers-golden   every golden/*.scene, paper against flow (BENCH_SOLVERS_M): is the
#                               break history the paper's? (the L=80 scenes take minutes;
#                               small_force, criterion force at dt = 0.2, takes flow_m = 6, the
#                               largest its stability bound allows)
#   make bench-solvers-force    only the criterion-force part of bench-solvers (about 1 min):
#                               CSV + SVG in $(BENCH_SOLVERS_B)/force.csv, force.svg
#   make bench-equilibrium      one equilibrium (timestep 1, criterion force) at L=20 H=8 and
#                               L=80 H=12, ftol 1e-7 and 1e-11: flow at its largest stable step,
#                               fire, cg, newton (bench_equilibrium; CSV equilibrium.csv)
#   bench_equilibrium (built by both): criterion force, where each solver lands against the
#                               paper scheme and the LAMMPS equilibria (verify/data/)
.PHONY: bench-solvers bench-solvers-golden bench-solvers-build bench-solvers-force bench-equilibrium

BENCH_SOLVERS_B       ?= build/bench-solvers
BENCH_SOLVERS_OPT     ?= -O3 -march=native
BENCH_SOLVERS_REPS    ?= 3
BENCH_SOLVERS_L80_STEPS ?= 12
BENCH_SOLVERS_M       ?= 100
BENCH_SOLVERS_CONFIGS ?= flow:1 flow:3 flow:10 flow:30 flow:100 flow:300 flow:1000 flow:5000 \
                         flow2:10 flow2:30 flow2:100 flow2:200 flow2:1000
# criterion force at dt = 0.2 (flow_m <= 6 there): flow against fire, cg and newton (issue 6)
BENCH_SOLVERS_FORCE_CONFIGS ?= flow:1 flow:3 flow:6 flow2:6 fire cg newton
BENCH_SOLVERS_CSV      = $(BENCH_SOLVERS_B)/solvers.csv
BENCH_SOLVERS_HEAD     = scene,config,flow_m,steps,median_s,first_s,evals,max_dx,max_dstrain,$\
                         history,breaks,hash,status,times

bench-solvers-build: $(B)/bench_solvers $(B)/bench_pareto $(B)/bench_equilibrium

bench-solvers:
	+$(MAKE) --no-print-directory B=$(BENCH_SOLVERS_B) OPT="$(BENCH_SOLVERS_OPT)" bench-solvers-build
	echo "$(BENCH_SOLVERS_HEAD)" > $(BENCH_SOLVERS_CSV)
	nice $(BENCH_SOLVERS_B)/bench_solvers --reps $(BENCH_SOLVERS_REPS) --csv $(BENCH_SOLVERS_CSV) \
		--name small golden/small_stagnation.scene -- $(BENCH_SOLVERS_CONFIGS)
	nice $(BENCH_SOLVERS_B)/bench_solvers --reps $(BENCH_SOLVERS_REPS) --csv $(BENCH_SOLVERS_CSV) \
		--name L20H8 golden/l20h8_dried.scene -- $(BENCH_SOLVERS_CONFIGS)
	nice $(BENCH_SOLVERS_B)/bench_solvers --reps 1 --steps $(BENCH_SOLVERS_L80_STEPS) \
		--csv $(BENCH_SOLVERS_CSV) --name L80H12_T$(BENCH_SOLVERS_L80_STEPS) \
		golden/paper_L80_H12.scene -- $(BENCH_SOLVERS_CONFIGS)
	+$(MAKE) --no-print-directory bench-solvers-force-runs BENCH_SOLVERS_FORCE_CSV=$(BENCH_SOLVERS_CSV)
	$(BENCH_SOLVERS_B)/bench_pareto $(BENCH_SOLVERS_CSV) $(BENCH_SOLVERS_B)/solvers.svg
	@echo "wrote $(BENCH_SOLVERS_CSV) and $(BENCH_SOLVERS_B)/solvers.svg"

# The criterion-force part: small_force (median of BENCH_SOLVERS_REPS) and L=20 H=8 at dt = 0.2
# (one run: the paper scheme takes about 10 s), appended to BENCH_SOLVERS_FORCE_CSV.
.PHONY: bench-solvers-force-runs
bench-solvers-force-runs:
	nice $(BENCH_SOLVERS_B)/bench_solvers --reps $(BENCH_SOLVERS_REPS) --csv $(BENCH_SOLVERS_FORCE_CSV) \
		--name small_force golden/small_force.scene -- $(BENCH_SOLVERS_FORCE_CONFIGS)
	nice $(BENCH_SOLVERS_B)/bench_solvers --reps 1 --csv $(BENCH_SOLVERS_FORCE_CSV) \
		--name L20H8_force golden/l20h8_dried.scene criterion=force dt=0.2 -- \
		$(BENCH_SOLVERS_FORCE_CONFIGS)

bench-solvers-force:
	+$(MAKE) --no-print-directory B=$(BENCH_SOLVERS_B) OPT="$(BENCH_SOLVERS_OPT)" bench-solvers-build
	echo "$(BENCH_SOLVERS_HEAD)" > $(BENCH_SOLVERS_B)/force.csv
	+$(MAKE) --no-print-directory bench-solvers-force-runs BENCH_SOLVERS_FORCE_CSV=$(BENCH_SOLVERS_B)/force.csv
	$(BENCH_SOLVERS_B)/bench_pareto $(BENCH_SOLVERS_B)/force.csv $(BENCH_SOLVERS_B)/force.svg
	@echo "wrote $(BENCH_SOLVERS_B)/force.csv and $(BENCH_SOLVERS_B)/force.svg"

BENCH_EQ_CONFIGS ?= flow:9999 fire cg newton
bench-equilibrium:
	+$(MAKE) --no-print-directory B=$(BENCH_SOLVERS_B) OPT="$(BENCH_SOLVERS_OPT)" $(BENCH_SOLVERS_B)/bench_equilibrium
	rm -f $(BENCH_SOLVERS_B)/equilibrium.csv
	for sc in "20 8" "80 12"; do for tol in 1e-7 1e-11; do \
		nice $(BENCH_SOLVERS_B)/bench_equilibrium $$sc --ftol $$tol --csv $(BENCH_SOLVERS_B)/equilibrium.csv \
			$(BENCH_EQ_CONFIGS) || exit 1; done; done

bench-solvers-golden:
	+$(MAKE) --no-print-directory B=$(BENCH_SOLVERS_B) OPT="$(BENCH_SOLVERS_OPT)" bench-solvers-build
	echo "$(BENCH_SOLVERS_HEAD)" > $(BENCH_SOLVERS_B)/golden.csv
	for f in golden/*.scene; do n=$$(basename $$f .scene); m=$(BENCH_SOLVERS_M); \
		case $$n in small_force) m=6;; esac; \
		nice $(BENCH_SOLVERS_B)/bench_solvers --reps 1 --csv $(BENCH_SOLVERS_B)/golden.csv --name $$n \
			$$f -- flow:$$m || exit 1; done
	@! grep -q ',differs,' $(BENCH_SOLVERS_B)/golden.csv || { echo "some break history differs"; exit 1; }

$(B)/bench_solvers: $(B)/obj/bench/bench_solvers.o $(B)/obj/src/cli/scene_file.o $(B)/libclayfilm.a
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(B)/bench_pareto: $(B)/obj/bench/bench_pareto.o
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(B)/obj/bench/bench_solvers.o: bench/bench_solvers.c $(B)/obj/bench/bench_solvers.d
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(DEPFLAGS) -Isrc/core -Isrc/cli -c $< -o $@

$(B)/bench_equilibrium: $(B)/obj/bench/bench_equilibrium.o $(B)/libclayfilm.a
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

# LAMMPS as a peer (issue 6 item 4): one equilibrium of timestep 1 (criterion force, substrate
# fixed) in LAMMPS (minimize cg) and in solver flow, timed in the same run (bench/bench_lammps.c).
BENCH_LAMMPS_FTOL ?= 1e-7
.PHONY: bench-lammps
bench-lammps:
	+$(MAKE) --no-print-directory B=$(BENCH_SOLVERS_B) OPT="$(BENCH_SOLVERS_OPT)" $(BENCH_SOLVERS_B)/bench_lammps
	@command -v lmp >/dev/null 2>&1 || { echo "bench-lammps: lmp not found: apt-get install lammps"; exit 1; }
	for sc in "L=20 H=8" "L=80 H=12"; do \
		nice $(BENCH_SOLVERS_B)/bench_lammps scenes/default.scene $$sc --ftol $(BENCH_LAMMPS_FTOL) \
			--dir $(BENCH_SOLVERS_B)/lammps || exit 1; done

$(B)/bench_lammps: $(B)/obj/bench/bench_lammps.o $(B)/obj/src/cli/scene_file.o $(B)/libclayfilm.a
	$(CC) $(OPT) $(CFLAGS) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(B)/obj/bench/bench_lammps.o: bench/bench_lammps.c $(B)/obj/bench/bench_lammps.d
	@mkdir -p $(dir $@)
	$(CC) $(ALLCFLAGS) $(DEPFLAGS) -Isrc/core -Isrc/cli -c $< -o $@
