// The baseline of the start-up benchmark (bench/cli_startup.sh): a C++ program
// that links the C++ runtime, prints one line and exits.
#include <iostream>

int main() {
  std::cout << "ok\n";
  return 0;
}
