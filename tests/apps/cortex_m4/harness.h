/* The harness's output (startup.c: ARM semihosting). */
#ifndef KINEGEN_CORTEX_M4_HARNESS_H
#define KINEGEN_CORTEX_M4_HARNESS_H
void kg_print(const char* text);
#endif
