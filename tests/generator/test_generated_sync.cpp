// The committed generated/ must be exactly what the generator emits today from
// robots/ and templates/: the build compiles it as it is, and only the target
// update-generated rewrites it. The comparison is against git's index (what
// will be committed) when the source is a git checkout, and against the files
// on disk otherwise.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "kinegen/generator/emit.hpp"
#include "kinegen/io/robot_file.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kSource = KINEGEN_SOURCE_DIR;
// The targets update-generated writes (cmake/KinegenRobots.cmake).
constexpr const char* kCommittedTargets[] = {"cpp", "c", "cpp-standalone"};

std::string committed(const std::string& relative) {
  if (fs::exists(kSource / ".git")) {
    const auto git = test_support::run_process("git -C '" + kSource.string() + "' show ':" + relative + "' 2>/dev/null");
    if (git.code == 0) return git.out;
  }
  std::ifstream in(kSource / relative, std::ios::binary);
  if (!in) return "<missing " + relative + ">";
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GeneratedSync, CommittedCodeEqualsFreshGeneration) {
  int robots = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "robots")) {
    if (entry.path().extension() != ".yaml" && entry.path().extension() != ".urdf") continue;
    ++robots;
    const std::string source_name = "robots/" + entry.path().filename().string();
    const auto model = kinegen::load_robot_file(entry.path().string());
    for (const char* target : kCommittedTargets) {
      kinegen::gen::TargetOptions options;
      options.source_file = source_name;
      for (const auto& file : kinegen::gen::generate(model, target, options).files) {
        EXPECT_TRUE(committed("generated/" + file.path) == file.content)
            << "generated/" << file.path << " differs from what the generator emits (target " << target
            << "): run `cmake --build build --target update-generated` and commit generated/";
      }
    }
  }
  EXPECT_GE(robots, 7);  // the YAML and the URDF robots
}

TEST(GeneratedSync, GenerationIsDeterministic) {
  const auto model = kinegen::load_robot_file((kSource / "robots/ta40.yaml").string());
  EXPECT_EQ(kinegen::gen::generate(model, "robots/ta40.yaml").files.front().content,
            kinegen::gen::generate(model, "robots/ta40.yaml").files.front().content);
}

TEST(GeneratedSync, HeaderNamesItsSourceAndHash) {
  const auto model = kinegen::load_robot_file((kSource / "robots/ta40.yaml").string());
  const std::string header = kinegen::gen::generate(model, "robots/ta40.yaml").content("ta40/ta40.hpp");
  EXPECT_NE(header.find("Source: robots/ta40.yaml (fnv1a64 " + kinegen::content_hash(model.source_text)), std::string::npos);
  EXPECT_NE(header.find("//   fk "), std::string::npos);
  EXPECT_NE(header.find("//   identification_matrix_position "), std::string::npos);
}

}  // namespace
