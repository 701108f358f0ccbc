/* Runs the float C code of one robot on the Cortex-M4F: fk, jacobian and ik at the
   configurations of cases.h (written by the test), each value printed as the hex of its
   float's bits, then each function once more between two calls of kg_mark, whose
   addresses let the test count the instructions in QEMU's execution trace.
   Built with -DKG_HEADER, -DKG_FK, -DKG_JACOBIAN, -DKG_IK and -DKG_DOF for the robot. */
#include KG_HEADER

#include "cases.h"
#include "harness.h"

__attribute__((noinline)) void kg_mark(int which) { __asm__ volatile("" : : "r"(which) : "memory"); }

static void print_hex(unsigned long v) {
  char text[10];
  int i;
  for (i = 0; i < 8; ++i) text[i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 0xF];
  text[8] = ' ';
  text[9] = 0;
  kg_print(text);
}

static void print_floats(const char* label, int k, const float* v, int n) {
  union {
    float f;
    unsigned long u;
  } bits;
  int i;
  kg_print(label);
  print_hex((unsigned long)k);
  for (i = 0; i < n; ++i) {
    bits.u = 0;
    bits.f = v[i];
    print_hex(bits.u);
  }
  kg_print("\n");
}

static float pose[16], J[6 * KG_DOF], solutions[16][KG_DOF];

int main(void) {
  int k, count;
  for (k = 0; k < KG_CASES; ++k) {
    KG_FK(kg_cases[k], pose);
    print_floats("fk ", k, pose, 16);
    KG_JACOBIAN(kg_cases[k], J);
    print_floats("jacobian ", k, J, 6 * KG_DOF);
    count = KG_IK(pose, solutions, 16);
    kg_print("ik ");
    print_hex((unsigned long)k);
    print_hex((unsigned long)count);
    kg_print("\n");
    for (; count > 0; --count) print_floats("solution ", k, solutions[count - 1], KG_DOF);
  }
  kg_mark(1);
  KG_FK(kg_cases[0], pose);
  kg_mark(2);
  KG_JACOBIAN(kg_cases[0], J);
  kg_mark(3);
  count = KG_IK(pose, solutions, 16);
  kg_mark(4);
  kg_print("done\n");
  return count > 0 ? 0 : 1;
}
