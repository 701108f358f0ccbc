// kinegen-gen: the build's code generator (the `kinegen generate` command
// without the rest of the CLI, so the build can run it before the CLI exists).
//   kinegen-gen ROBOT_FILE --out DIR [--source-name NAME]
#include <cstring>
#include <iostream>

#include "kinegen/generator/emit.hpp"
#include "kinegen/io/robot_file.hpp"

int main(int argc, char** argv) {
  std::string file, out = "generated", source_name;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else if (!std::strcmp(argv[i], "--source-name") && i + 1 < argc) {
      source_name = argv[++i];
    } else if (file.empty() && argv[i][0] != '-') {
      file = argv[i];
    } else {
      std::cerr << "usage: kinegen-gen ROBOT_FILE --out DIR [--source-name NAME]\n";
      return 2;
    }
  }
  if (file.empty()) {
    std::cerr << "usage: kinegen-gen ROBOT_FILE --out DIR [--source-name NAME]\n";
    return 2;
  }
  try {
    const kinegen::ChainModel model = kinegen::load_robot_file(file);
    kinegen::gen::write_generated(kinegen::gen::generate(model, source_name.empty() ? file : source_name), out);
  } catch (const kinegen::RobotFileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << file << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
