/* Teensy 4.0 (i.MX RT1062) for the link stand-in: 2 MB QSPI flash at 0x60000000 of which 1984 KB hold
   the program (the rest keeps the EEPROM emulation and the restore image); 512 KB DTCM at 0x20000000
   for data. The chip's other 512 KB (OCRAM at 0x20200000) and the ITCM code copy that Teensyduino
   uses are not modelled: the code runs from flash here.
   As in Teensyduino's imxrt1062.ld, plain const data (.rodata) is copied to RAM at start-up, so it
   takes flash and RAM; only PROGMEM data (.progmem) stays in flash alone. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x60000000, LENGTH = 1984K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 512K
}
ENTRY(Reset_Handler)

SECTIONS
{
  .text :
  {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.progmem .progmem.*)
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx :
  {
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
  } > FLASH

  _sidata = LOADADDR(.data);
  .data :
  {
    . = ALIGN(4);
    _sdata = .;
    *(.rodata .rodata.*)
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  _estack = ORIGIN(RAM) + LENGTH(RAM);
  end = _ebss;
}
