// Link stand-in for Teensyduino's <avr/pgmspace.h>: PROGMEM puts data in the .progmem section,
// which the linker scripts place in flash only (on the Teensy 4, as Teensyduino's imxrt1062.ld does,
// while plain const data goes to RAM as well). The flash is memory-mapped on both Teensys, so PROGMEM
// data is read in place with ordinary pointers; pgm_read_* are plain reads.
#ifndef VRDUINO_STANDIN_AVR_PGMSPACE_H
#define VRDUINO_STANDIN_AVR_PGMSPACE_H

#include <stdint.h>

#define PROGMEM __attribute__((section(".progmem")))
#define pgm_read_byte(addr) (*(const unsigned char*)(addr))
#define pgm_read_word(addr) (*(const unsigned short*)(addr))

#endif
