/* Linker script for the code-size links: one benchmark operation as the entry point, everything it
 * does not reach dropped (--gc-sections); .text then holds its code, constants and library calls. */
SECTIONS {
  .text 0 : { *(.text*) *(.rodata*) }
  .data : { *(.data*) }
  .bss : { *(.bss*) *(COMMON) }
  /DISCARD/ : { *(.ARM.exidx*) *(.ARM.extab*) }
}
