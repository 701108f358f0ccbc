// The JavaScript target (generated/<name>/<name>.mjs) of every compiled-in robot, and of the
// calibrated files with joint terms, equals the C++ generated code: frames T_0 .. T_n and the tool pose at 1000
// random configurations, to 1e-12 of the reach, run in Node.js (check_js_fk.mjs).
#include <gtest/gtest.h>

#include <kinegen/compiled_robots_extra.hpp>
#include <kinegen/compiled_robots_main.hpp>
#include <kinegen/compiled_robots_terms.hpp>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "generated_robot_test.hpp"
#include "kinegen/generator/emit_js.hpp"
#include "kinegen/io/robot_file.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;

template <class G>
using GeneratedJs = kinegen::testing::GeneratedRobotTest<G>;

// The calibrated files with joint terms too: their modules apply the terms (effectiveJoints).
using AllRobots = ::testing::Types<KINEGEN_ROBOT_TYPES_main, KINEGEN_ROBOT_TYPES_extra, KINEGEN_ROBOT_TYPES_terms>;
TYPED_TEST_SUITE(GeneratedJs, AllRobots);

// Column-major, as the JavaScript frames are.
template <class P>
void write_pose(std::ostream& out, const P& pose) {
  out << "[";
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      const double v = c < 3 ? (r < 3 ? pose.rotation(r, c) : 0.0) : (r < 3 ? pose.translation[r] : 1.0);
      out << (c + r ? "," : "") << v;
    }
  }
  out << "]";
}

TYPED_TEST(GeneratedJs, FramesEqualTheCppCodeInNode) {
  using G = TypeParam;
  if (test_support::run_process("node --version > /dev/null 2>&1").code != 0) GTEST_SKIP() << "Node.js is not installed";
  const std::string name(G::kName);
  // The modules the build generated beside the headers this test compiles.
  fs::path module = fs::path(KINEGEN_BINARY_DIR) / "generated" / name / (name + ".mjs");
  if (!fs::exists(module)) module = fs::path(KINEGEN_BINARY_DIR) / "generated_test" / name / (name + ".mjs");
  if (!fs::exists(module)) module = fs::path(KINEGEN_BINARY_DIR) / "generated_terms" / name / (name + ".mjs");
  ASSERT_TRUE(fs::exists(module)) << module;
  const fs::path data = fs::temp_directory_path() / ("kinegen_js_fk_" + name + "_" + std::to_string(getpid()) + ".json");
  {
    std::ofstream out(data);
    out.precision(17);
    out << "{\"dof\":" << G::kDof << ",\"reach\":" << this->reach << ",\"configurations\":[";
    const auto samples = this->samples(1000, 29);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto& q = samples[k];
      out << (k ? "," : "") << "{\"q\":[";
      for (int i = 0; i < G::kDof; ++i) out << (i ? "," : "") << q[i];
      out << "],\"frames\":[";
      for (const auto& f : G::frames(q)) {
        write_pose(out, f);
        out << ",";
      }
      write_pose(out, G::fk(q));
      out << "]}";
    }
    out << "]}";
  }
  const auto result = test_support::run_process("node " + std::string(KINEGEN_SOURCE_DIR) + "/tests/generator/check_js_fk.mjs " +
                                                module.string() + " " + data.string() + " 2>&1");
  fs::remove(data);
  EXPECT_EQ(result.code, 0) << result.out;
  std::cout << result.out;
}

}  // namespace

namespace {

// A description with line ends, U+2028/U+2029 (which end a JavaScript comment),
// script tags and quotes stays inside the module's header comment: the module
// imports and has the robot's joints (a broken-out line would be a syntax error
// or call an undefined alert()).
TEST(GeneratedJsText, HostileTextStaysText) {
  if (test_support::run_process("node --version > /dev/null 2>&1").code != 0) GTEST_SKIP() << "Node.js is not installed";
  const auto model = kinegen::load_robot_file(std::string(KINEGEN_SOURCE_DIR) + "/tests/view/files/hostile_text.yaml");
  ASSERT_NE(model.description.find('\n'), std::string::npos);
  const fs::path module = fs::temp_directory_path() / ("kinegen_hostile_" + std::to_string(getpid()) + ".mjs");
  {
    std::ofstream out(module);
    out << kinegen::gen::generate_js(model, "hostile\ntext.yaml", kinegen::gen::JsForm::Module);
  }
  const auto result = test_support::run_process("node --input-type=module -e \"import('" + module.string() +
                                                "').then((m) => console.log(m.robot.dof, m.robot.jointNames.length))\" 2>&1");
  fs::remove(module);
  EXPECT_EQ(result.code, 0) << result.out;
  EXPECT_EQ(result.out, "3 3\n");
}

}  // namespace
