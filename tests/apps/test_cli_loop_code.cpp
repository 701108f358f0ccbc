// Generated code for a tree's loop, from the command line: generate --loop
// writes the loop's code (link B in link A's frame through the tree, its error
// Jacobian) with its provenance, check --loop holds it to the numeric
// reference (the compiled-in loop here; any other loop built as a user's
// project builds it, kinegen_add_robot's LOOP A B), a loop calibration of the
// compiled-in loop runs on its code, and bad loops get exit 2 with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using test_support::kinegen;
using test_support::temp_dir;

const std::string kTrees = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/";
const std::string kTree = kTrees + "mobile_manipulator.urdf";
const std::string kLoop = " --loop camera_optical_frame:right_board";
const std::string kName = "mobile_manipulator_camera_optical_frame_to_right_board";

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CliLoopCode, GenerateWritesTheLoopsCodeWithItsProvenance) {
  const fs::path dir = temp_dir("generate");
  const auto r = kinegen("generate " + kTree + kLoop + " --out " + (dir / "out").string() + " --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], kName);
  const auto& robot = j["manifest_content"]["robot"];
  EXPECT_EQ(robot["dof"], 9);
  EXPECT_EQ(robot["chain"], nlohmann::json({{"base", "camera_optical_frame"}, {"tip", "right_board"}, {"loop", true}}));
  EXPECT_EQ(robot["joints"][0]["name"], "head_2_joint");  // A's side first, up to the common ancestor
  EXPECT_EQ(robot["joints"][2]["name"], "right_arm_1_joint");
  const std::string header = text_of(dir / "out" / kName / (kName + ".hpp"));
  EXPECT_NE(
      header.find("// Robot:  URDF robot 'mobile_manipulator', loop camera_optical_frame -> right_board: camera_optical_frame "
                  "up to torso_lift_link (head_2_joint, head_1_joint), down to right_board"),
      std::string::npos);
  EXPECT_NE(header.find("// Loop:   link right_board in link camera_optical_frame's frame"), std::string::npos);
  EXPECT_NE(header.find("static constexpr bool kLoop = true;"), std::string::npos);
  EXPECT_NE(header.find("error_jacobian_pose(const JointVector<Scalar>& q)"), std::string::npos);
  // The C target too, through the same derivation.
  const auto c = kinegen("generate " + kTree + kLoop + " --target c --out " + (dir / "c").string());
  ASSERT_EQ(c.code, 0) << c.out;
  EXPECT_NE(text_of(dir / "c" / kName / (kName + ".h")).find("// Loop:   link right_board"), std::string::npos);
}

TEST(CliLoopCode, BadLoopsAreRefusedWithNothingWritten) {
  const fs::path dir = temp_dir("bad");
  const fs::path out = dir / "out";
  const std::string to = " --out " + out.string();
  for (const auto& [command, expected] :
       {std::pair{"generate " + kTree + " --loop camera_optical_frame:no_such_link" + to,
                  "link 'no_such_link': no link of that name"},
        std::pair{"generate " + kTree + " --loop camera_link:camera_optical_frame" + to,
                  "no moving joint on the way between them"},
        std::pair{"generate " + kTree + kLoop + " --base torso_lift_link" + to, "--loop names the way itself"},
        std::pair{"generate " + std::string(KINEGEN_SOURCE_DIR) + "/robots/ta40.yaml" + kLoop + to,
                  "this file is not a .urdf file"},
        std::pair{"check " + kTree + " --loop no_such_link:right_board", "link 'no_such_link': no link of that name"},
        std::pair{"check " + kTree + " --loop camera_link:camera_optical_frame", "no moving joint on the way between them"}}) {
    SCOPED_TRACE(command);
    const auto r = kinegen(command);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(CliLoopCode, CheckHoldsTheCompiledInLoopToTheNumericReference) {
  const auto r = kinegen("check " + kTree + kLoop + " --samples 200 --seed 2 --json", false);
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["robot"], kName);
  EXPECT_TRUE(j["pass"].get<bool>());
  for (const char* f : {"fk", "jacobian", "frames", "error_jacobian"}) {
    ASSERT_TRUE(j["functions"].contains(f)) << f;
    EXPECT_LE(j["functions"][f]["max_rel_length"].get<double>(), 1e-12) << f;
    EXPECT_LE(j["functions"][f]["max_abs_unitless"].get<double>(), 1e-12) << f;
  }
  // Compiled in (the main group's loop): nothing is built.
  const auto text = kinegen("check " + kTree + kLoop + " --samples 50");
  EXPECT_EQ(text.out.find("generating and compiling"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("\npass (tolerance"), std::string::npos) << text.out;
}

// A loop this build did not compile in: check generates and builds it as a user's project does
// (find_package(kinegen), kinegen_add_robot(... LOOP A B)) and holds it to the numeric reference.
TEST(CliLoopCode, CheckBuildsAnyOtherLoopAsAUsersProjectDoes) {
  const auto r = kinegen("check " + kTrees + "dual_arm_torso.urdf --loop left_tool:right_tool --samples 100");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("generating and compiling"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(loop left_tool:right_tool)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("dual_arm_torso_left_tool_to_right_tool: generated vs numeric reference"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\npass (tolerance"), std::string::npos) << r.out;
}

}  // namespace
