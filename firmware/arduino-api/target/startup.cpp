// Minimal Cortex-M start-up for the link stand-in: vector table, reset handler that copies .data,
// clears .bss, runs the static constructors and then setup() once and loop() forever (with yield()
// between, as Teensyduino's main does). Clocks, watchdog, USB and the Teensy's flash configuration
// field are not set up: this image is for measuring, not for flashing.
#include <errno.h>
#include <stdint.h>
#include <sys/stat.h>

#include "Arduino.h"

extern "C" {
extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
extern void (*__preinit_array_start[])(void);
extern void (*__preinit_array_end[])(void);
extern void (*__init_array_start[])(void);
extern void (*__init_array_end[])(void);

[[noreturn]] void Reset_Handler(void);
void Default_Handler(void);

[[noreturn]] void Reset_Handler(void) {
  for (uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  for (void (**f)(void) = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();
  setup();
  for (;;) {
    loop();
    yield();
  }
}

void Default_Handler(void) {
  for (;;) {
  }
}

// Initial stack pointer, reset, then NMI ... SysTick (the 14 system exceptions): enough for linking.
__attribute__((section(".vectors"), used)) void* const vectorTable[16] = {
    &_estack,        reinterpret_cast<void*>(Reset_Handler), reinterpret_cast<void*>(Default_Handler),
    reinterpret_cast<void*>(Default_Handler), reinterpret_cast<void*>(Default_Handler),
    reinterpret_cast<void*>(Default_Handler), reinterpret_cast<void*>(Default_Handler), nullptr, nullptr,
    nullptr, nullptr, reinterpret_cast<void*>(Default_Handler), reinterpret_cast<void*>(Default_Handler),
    nullptr, reinterpret_cast<void*>(Default_Handler), reinterpret_cast<void*>(Default_Handler)};

// The C library's system calls. The project uses no heap and no files, so these only fail.
void* _sbrk(int) {
  errno = ENOMEM;
  return reinterpret_cast<void*>(-1);
}
int _write(int, const char*, int) { return -1; }
int _read(int, char*, int) { return -1; }
int _close(int) { return -1; }
int _lseek(int, int, int) { return -1; }
int _fstat(int, struct stat*) { return -1; }
int _isatty(int) { return 0; }
int _getpid(void) { return 1; }
int _kill(int, int) { return -1; }
[[noreturn]] void _exit(int) {
  for (;;) {
  }
}
void __cxa_pure_virtual(void) {
  for (;;) {
  }
}
}
