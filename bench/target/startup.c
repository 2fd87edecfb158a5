/* Start-up of the bare-metal benchmark (Cortex-M4/M7 under qemu-system-arm, newlib semihosting):
 * the vector table, a reset handler that sets up RAM and calls main(), and the SysTick handler
 * that extends the 24-bit SysTick counter (see main.cpp). */
#include <stdint.h>

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
int main(void);
void exit(int status);
void initialise_monitor_handles(void); /* newlib rdimon: semihosting stdio */

volatile uint32_t g_systickWraps;

static void callConstructors(void) {
  extern void (*__init_array_start[])(void);
  extern void (*__init_array_end[])(void);
  for (void (**f)(void) = __init_array_start; f < __init_array_end; ++f) (*f)();
}

void Reset_Handler(void) {
  uint32_t* src = &_sidata;
  for (uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
#if defined(__ARM_FP)
  /* Hard-float build (Cortex-M7): enable the FPU (CP10, CP11 full access) before any float code. */
  *(volatile uint32_t*)0xE000ED88 |= (0xFu << 20);
  __asm volatile("dsb\n\tisb");
#endif
  initialise_monitor_handles();
  callConstructors();
  exit(main());
}

void Default_Handler(void) {
  for (;;) {
  }
}
void SysTick_Handler(void) { ++g_systickWraps; }

/* newlib's exit() runs __libc_fini_array, which calls _fini; nothing to do for either. */
void _init(void) {}
void _fini(void) {}

__attribute__((section(".vectors"), used)) void (*const g_vectors[16])(void) = {
    (void (*)(void))&_estack, Reset_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler,          Default_Handler, 0, 0, 0, 0, Default_Handler, Default_Handler, 0,
    Default_Handler,          SysTick_Handler};
