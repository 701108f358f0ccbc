// kinegen-generate: the generate and view commands of the kinegen CLI, run by `kinegen` (main.cpp).
#include "cli.hpp"

int main(int argc, char** argv) {
  return kinegen::cli::cli_main(argc, argv, {kinegen::cli::add_generate_commands, kinegen::cli::add_view_commands});
}
