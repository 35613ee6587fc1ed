# repro.mk - "bit-reproducible everywhere" (verify/repro.sh does the work; docs/porting.md has
# the measured table). Every build goes through this Makefile with its own B, CC, OPT, CFLAGS,
# LDFLAGS, so it gets the same strict flags as the normal build.
#   make repro        full matrix: gcc/clang -O0/-O2/-O3 (+x86-64-v3), i686 SSE2, aarch64,
#                     armhf under qemu-user, plus non-conforming builds shown to differ,
#                     and s390x, ppc64le, riscv64, mips under qemu-user, the checkpoint test
#                     between each big-endian build and x86-64
#   make repro-quick  CI subset on scenes/small.scene (gcc -O0/-O3, clang -O2, i686-sse2,
#                     aarch64 and s390x under qemu, aarch64 with -ffp-contract=fast, the
#                     s390x checkpoint test)
#   make repro-build  CI: build the CLI and cftest in every configuration, run nothing
#   make repro-list   the build matrix
# REPRO_SCENES="a.scene b.scene" overrides the scenes, REPRO_BUILDS="gcc-O0 armhf-O2" the builds.
.PHONY: repro repro-quick repro-build repro-list

repro:
	+MAKE="$(MAKE)" bash verify/repro.sh

repro-quick:
	+MAKE="$(MAKE)" bash verify/repro.sh --quick

repro-build:
	+MAKE="$(MAKE)" bash verify/repro.sh --build-only

repro-list:
	@bash verify/repro.sh --list
