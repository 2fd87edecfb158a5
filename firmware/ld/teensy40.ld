/* Teensy 4.0 (i.MX RT1062) for the link stand-in: 2 MB QSPI flash at 0x60000000 of which 1984 KB hold
   the program (the rest keeps the EEPROM emulation and the restore image); 512 KB DTCM at 0x20000000
   for data. The chip's other 512 KB (OCRAM at 0x20200000) and the ITCM code copy that Teensyduino
   uses are not modelled: the code runs from flash here. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x60000000, LENGTH = 1984K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 512K
}
INCLUDE sections.ld
