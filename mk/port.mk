# port.mk - the core on a Cortex-M4 (bare metal, freestanding), and the workspace sizes.
#   make cortex-m4-run    firmware of our own on the emulated mps2-an386 board: a golden scene
#                         to the end, hash against the host's, instructions per node-update
#   make cortex-m4        core with arm-none-eabi-gcc, archive, link verify/port/cortex_m4_main.c,
#                         print flash/RAM figures and the workspace for L=20,H=8 and L=80,H=12
#   make workspace-bytes  the host's cf_workspace_bytes() for the same sizes
# The Cortex-M4's FPU is single precision: every double operation is libgcc's soft-double
# (correctly rounded). The workspace depends on the ABI (4-byte pointers, field alignment of
# the bare-metal EABI), so it is measured by verify/port/workspace_bytes.c built with the same
# arm-none-eabi toolchain in ARM mode (same ABI and data layout) and run under qemu-arm with
# semihosting; cortex_m4_main.c is then compiled with that exact figure as its static buffer.
.PHONY: cortex-m4 workspace-bytes

CM4_CC     ?= arm-none-eabi-gcc
CM4_B       = build/cortex-m4
CM4_ARCH    = -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
CM4_CFLAGS  = $(CM4_ARCH) $(STD) $(FPFLAGS) -ffreestanding -Os -ffunction-sections -fdata-sections \
              -fstack-usage -fcallgraph-info=su -Iinclude -Isrc/core
CM4_LDFLAGS = $(CM4_ARCH) -Os --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections
CM4_OBJ     = $(CORE_SRC:src/core/%.c=$(CM4_B)/core/%.o)
# The ABI twin that qemu-arm (user mode) can run: ARM mode, soft float, newlib + semihosting.
EABI_ARCH   = -marm -mcpu=cortex-a15 -mfloat-abi=soft
EABI_CFLAGS = $(EABI_ARCH) $(STD) $(FPFLAGS) -O2 -Iinclude -Isrc/core
EABI_OBJ    = $(CORE_SRC:src/core/%.c=$(CM4_B)/eabi/core/%.o)
PORT_SIZES  = 20 8 80 12

$(CM4_B)/core/%.o: src/core/%.c $(wildcard include/*.h src/core/*.h) mk/port.mk
	@mkdir -p $(dir $@)
	$(CM4_CC) $(CM4_CFLAGS) -c $< -o $@

$(CM4_B)/libclayfilm.a: $(CM4_OBJ)
	@rm -f $@
	arm-none-eabi-ar rcs $@ $^

$(CM4_B)/eabi/core/%.o: src/core/%.c $(wildcard include/*.h src/core/*.h) mk/port.mk
	@mkdir -p $(dir $@)
	$(CM4_CC) $(EABI_CFLAGS) -ffreestanding -c $< -o $@

$(CM4_B)/eabi/workspace_bytes: verify/port/workspace_bytes.c $(EABI_OBJ)
	$(CM4_CC) $(EABI_CFLAGS) --specs=rdimon.specs -o $@ $^ -lm

$(B)/workspace_bytes: verify/port/workspace_bytes.c $(B)/libclayfilm.a
	$(CC) $(ALLCFLAGS) -Isrc/core $(LDFLAGS) -o $@ $^ $(LDLIBS)

workspace-bytes: $(B)/workspace_bytes
	$(B)/workspace_bytes $(PORT_SIZES)

cortex-m4: $(CM4_B)/libclayfilm.a $(CM4_B)/eabi/workspace_bytes $(B)/workspace_bytes
	@sh verify/check_symbols.sh $(CM4_B)/libclayfilm.a arm-none-eabi-nm libgcc
	@CM4_CC="$(CM4_CC)" CM4_CFLAGS="$(CM4_CFLAGS)" CM4_LDFLAGS="$(CM4_LDFLAGS)" CM4_B="$(CM4_B)" \
		HOST_WS="$(B)/workspace_bytes" PORT_SIZES="$(PORT_SIZES)" bash verify/cortex_m4.sh

# The same soft-double arithmetic run to the end: the ABI twin at L=12, H=3 (scenes/small.scene's
# size, every other key at its default) under qemu-arm, against the host. Slow (minutes: every
# double operation is a libgcc call under emulation), so not part of cortex-m4 or CI.
.PHONY: cortex-m4-hash
cortex-m4-hash: $(CM4_B)/eabi/workspace_bytes $(B)/workspace_bytes
	@h1=$$($(B)/workspace_bytes --run 12 3 | sed -n 's/.*hash: //p'); \
	echo "host $$(uname -m): L=12 H=3 hash: $$h1"; \
	h2=$$(qemu-arm -cpu max $(CM4_B)/eabi/workspace_bytes --run 12 3 | sed -n 's/.*hash: //p'); \
	echo "bare-metal ARM EABI soft-double (qemu-arm): L=12 H=3 hash: $$h2"; \
	if [ -n "$$h1" ] && [ "$$h1" = "$$h2" ]; then echo "cortex-m4-hash: identical"; \
	else echo "cortex-m4-hash: DIFFERENT"; exit 1; fi

# A real bare-metal run: firmware of our own (verify/port/mps2/: startup, linker script,
# semihosting) on qemu-system-arm's mps2-an386 board (Cortex-M4), one golden scene to the end
# under -icount shift=0; its summary must be golden/NAME.expected line for line. Prints flash,
# RAM, workspace, stack high-water mark, instructions per node-update (docs/porting.md).
.PHONY: cortex-m4-run
CM4_RUN_SCENE ?= golden/small_coarse.scene
cortex-m4-run: $(CM4_B)/libclayfilm.a
	@CM4_CC="$(CM4_CC)" CM4_CFLAGS="$(CM4_CFLAGS)" CM4_ARCH="$(CM4_ARCH)" CM4_B="$(CM4_B)" \
		CM4_RUN_SCENE="$(CM4_RUN_SCENE)" bash verify/cortex_m4_run.sh
