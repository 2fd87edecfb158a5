/* Teensy 3.2 (MK20DX256) for the link stand-in: 256 KB flash at 0, 64 KB RAM at 0x1FFF8000. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x1FFF8000, LENGTH = 64K
}
INCLUDE sections.ld
