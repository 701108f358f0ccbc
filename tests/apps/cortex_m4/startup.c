/* A bare Cortex-M4F program for QEMU's mps2-an386 board (tests/apps/test_cli_c_target.cpp,
   CTarget.CortexM4FloatRunsUnderQemu): the vector table, a reset handler that turns the FPU on
   and clears .bss, and ARM semihosting for the output and the exit code. */
#include "harness.h"

extern unsigned long __bss_start__, __bss_end__, __stack_top;
int main(void);

/* ARM semihosting: operation `op` with argument `arg` (BKPT 0xAB on M-profile). */
static long semihost(long op, const void* arg) {
  register long r0 __asm__("r0") = op;
  register const void* r1 __asm__("r1") = arg;
  __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void kg_print(const char* text) { semihost(0x04, text); /* SYS_WRITE0 */ }

static void kg_exit(int code) {
  /* SYS_EXIT_EXTENDED: ADP_Stopped_ApplicationExit and the exit code. */
  const unsigned long block[2] = {0x20026UL, (unsigned long)code};
  semihost(0x20, block); /* SYS_EXIT_EXTENDED */
  for (;;) {
  }
}

void reset_handler(void) {
  unsigned long* p;
  /* CP10 and CP11 full access: the FPU, before any floating-point instruction. */
  *(volatile unsigned long*)0xE000ED88UL |= 0xFUL << 20;
  __asm__ volatile("dsb\n\tisb");
  for (p = &__bss_start__; p < &__bss_end__; ++p) *p = 0;
  kg_exit(main());
}

static void fault_handler(void) {
  kg_print("fault\n");
  kg_exit(99);
}

__attribute__((section(".vectors"), used)) static void (*const vectors[16])(void) = {
    (void (*)(void))(&__stack_top), reset_handler, fault_handler, fault_handler, fault_handler, fault_handler, fault_handler};
