/* mps2_an386.ld - memory map of the MPS2 board with the AN386 image (Cortex-M4), as qemu's
 * mps2-an386 models it: 4 MiB of SSRAM at 0x00000000 that the vector table and the code live in
 * (the flash of a real part), 4 MiB at 0x20000000 for data, bss and the stack. The stack is a
 * fixed region after bss so that its size is part of the RAM figure and its high-water mark can
 * be measured (startup.c paints it). */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(cm4_reset)
STACK_BYTES = 8K;

SECTIONS
{
    .vectors : { KEEP(*(.vectors)) } > FLASH
    .text : {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH
    .ARM.exidx : { *(.ARM.exidx .ARM.exidx.*) } > FLASH

    .data : {
        . = ALIGN(4);
        cm4_data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        cm4_data_end = .;
    } > RAM AT > FLASH
    cm4_data_load = LOADADDR(.data);

    .bss (NOLOAD) : {
        . = ALIGN(4);
        cm4_bss_start = .;
        *(.bss .bss.*)
        *(COMMON)
        . = ALIGN(4);
        cm4_bss_end = .;
    } > RAM

    .stack (NOLOAD) : {
        . = ALIGN(8);
        cm4_stack_limit = .;
        . += STACK_BYTES;
        cm4_stack_top = .;
    } > RAM
}
