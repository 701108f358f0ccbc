// kinegen-vision: the vision commands of the kinegen CLI, run by `kinegen` (main.cpp).
#include "cli.hpp"

int main(int argc, char** argv) { return kinegen::cli::cli_main(argc, argv, {kinegen::cli::add_vision_commands}); }
