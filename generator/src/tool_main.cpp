// kinegen-gen: the code generator as the build runs it (in this repository and,
// through kinegen_add_robot, in a user's project), without the rest of the CLI.
//   kinegen-gen ROBOT_FILE --out DIR [--base LINK --tip LINK | --loop A:B] [--source-name NAME] [--expect-name NAME]
//               [--target TARGET[,TARGET...]] [--scalar double|float] [--require-ik]
//     (--expect-name: kinegen_add_robot(... NAME) decided the output's paths at configure time;
//      a file that names another robot is refused. --target: the targets of emit.hpp, default cpp;
//      several write all their files, or none; --loop: a URDF tree's loop, link B in link A's frame through
//      their common ancestor, docs/trees.md)
//   kinegen-gen ROBOT_FILE --print-name [--base LINK --tip LINK | --loop A:B]   (prints "name StructName")
//   kinegen-gen ROBOT_FILE --print-files [--target ...] [--scalar ...] [--base LINK --tip LINK | --loop A:B]
//     (the files the targets write, relative to --out, one per line: kinegen_add_robot's outputs)
#include <cstring>
#include <iostream>
#include <sstream>

#include "kinegen/generator/emit.hpp"
#include "kinegen/io/robot_file.hpp"

namespace {

constexpr const char* kUsage =
    "usage: kinegen-gen ROBOT_FILE (--out DIR | --print-name | --print-files) [--base LINK --tip LINK | --loop A:B]\n"
    "                   [--source-name NAME]\n"
    "                   [--expect-name NAME]\n"
    "                   [--target TARGET[,TARGET...]] [--scalar double|float] [--require-ik]\n";

struct Arguments {
  std::string file, out = "generated", source_name, base, tip, loop_links, expect_name, targets = "cpp", scalar = "double";
  bool print_name = false, print_files = false, require_ik = false, loop = false;
};

bool parse(int argc, char** argv, Arguments& a) {
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--out") && value) {
      a.out = argv[++i];
    } else if (!std::strcmp(argv[i], "--source-name") && value) {
      a.source_name = argv[++i];
    } else if (!std::strcmp(argv[i], "--expect-name") && value) {
      a.expect_name = argv[++i];
    } else if (!std::strcmp(argv[i], "--base") && value) {
      a.base = argv[++i];
    } else if (!std::strcmp(argv[i], "--tip") && value) {
      a.tip = argv[++i];
    } else if (!std::strcmp(argv[i], "--loop") && value) {
      a.loop_links = argv[++i];
    } else if (!std::strcmp(argv[i], "--target") && value) {
      a.targets = argv[++i];
    } else if (!std::strcmp(argv[i], "--scalar") && value) {
      a.scalar = argv[++i];
    } else if (!std::strcmp(argv[i], "--require-ik")) {
      a.require_ik = true;
    } else if (!std::strcmp(argv[i], "--print-files")) {
      a.print_files = true;
    } else if (!std::strcmp(argv[i], "--print-name")) {
      a.print_name = true;
    } else if (a.file.empty() && argv[i][0] != '-') {
      a.file = argv[i];
    } else {
      return false;
    }
  }
  if (a.loop_links.empty()) return !a.file.empty();
  // --loop A:B: the loop's links as the chain's base and tip (not with --base/--tip).
  const std::size_t colon = a.loop_links.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == a.loop_links.size() || !a.base.empty() || !a.tip.empty())
    return false;
  a.base = a.loop_links.substr(0, colon);
  a.tip = a.loop_links.substr(colon + 1);
  a.loop = true;
  return !a.file.empty();
}

}  // namespace

int main(int argc, char** argv) {
  Arguments a;
  if (!parse(argc, argv, a)) {
    std::cerr << kUsage;
    return 2;
  }
  try {
    const kinegen::ChainModel model = kinegen::load_chain(a.file, a.base, a.tip, a.loop);
    if (a.print_name) {
      std::cout << model.name << " " << kinegen::gen::struct_name(model.name) << "\n";
      return 0;
    }
    if (!a.expect_name.empty() && model.name != a.expect_name) {
      std::cerr << "error: " << a.file << ": the file names the robot '" << model.name << "', but kinegen_add_robot(... NAME "
                << a.expect_name << ") expects '" << a.expect_name << "' (the generated header's path is <name>/<name>.hpp)\n";
      return 2;
    }
    kinegen::gen::TargetOptions options;
    options.source_file = a.source_name.empty() ? a.file : a.source_name;
    options.scalar = kinegen::gen::scalar_type_option(a.scalar);
    options.require_ik = a.require_ik;
    kinegen::gen::GeneratedFiles files;
    std::stringstream list(a.targets);
    for (std::string target; std::getline(list, target, ',');) {
      kinegen::gen::GeneratedFiles more = kinegen::gen::generate(model, target, options);
      files.name = more.name;
      for (auto& f : more.files) files.files.push_back(std::move(f));
    }
    if (a.print_files) {
      for (const auto& f : files.files) std::cout << f.path << "\n";
      return 0;
    }
    kinegen::gen::write_generated(files, a.out);
  } catch (const kinegen::FileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const kinegen::OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << a.file << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
