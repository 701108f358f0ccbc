// Bad robot files: each gives a RobotFileError naming the file, line, column and key.
#include <gtest/gtest.h>

#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"

namespace {

const char* kValid = R"(name: arm
description: test
units: {length: mm, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 100, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: prismatic, a: 0, d: 10, alpha: 0, theta: 0, limits: [0, 200]}
)";

struct BadCase {
  const char* label;
  std::string text;
  int line;            // expected 1-based line (0: don't care)
  std::string key;     // expected key path
  std::string reason;  // expected fragment of the message
};

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test fixture: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

TEST(RobotFile, ValidFileParses) {
  const auto model = kinegen::parse_robot_text(kValid, "arm.yaml");
  EXPECT_EQ(model.name, "arm");
  EXPECT_EQ(model.dof(), 2);
  EXPECT_EQ(model.length_unit, kinegen::LengthUnit::Millimetre);
  EXPECT_NEAR(model.joints[0].upper, M_PI / 2, 1e-15);  // degrees converted
  EXPECT_EQ(model.joints[1].upper, 200);                // prismatic limits stay in mm
  EXPECT_EQ(model.joints[1].offset, 10);                // the prismatic variable adds to d
  EXPECT_EQ(model.joints[0].source_line, 6);
}

TEST(RobotFile, BadInputNamesFileLineAndKey) {
  const std::vector<BadCase> cases = {
      {"malformed YAML", replace(kValid, "limits: [-90, 90]}", "limits: [-90, 90"), 0, "", "malformed YAML"},
      {"unknown top-level key", std::string(kValid) + "colour: red\n", 8, "colour", "unknown key"},
      {"unknown joint key", replace(kValid, "theta: 0, limits: [-90", "theta: 0, offset: 3, limits: [-90"), 6, "joints[0].offset",
       "unknown key"},
      {"missing name", replace(kValid, "name: arm\n", ""), 1, "name", "missing required key"},
      {"missing joint key", replace(kValid, "a: 100, ", ""), 6, "joints[0].a", "missing required key"},
      {"wrong type", replace(kValid, "a: 100", "a: long"), 6, "joints[0].a", "expected a number, got 'long'"},
      {"NaN", replace(kValid, "d: 10", "d: .nan"), 7, "joints[1].d", "must be finite"},
      {"infinity", replace(kValid, "alpha: 90", "alpha: .inf"), 6, "joints[0].alpha", "must be finite"},
      {"bad unit", replace(kValid, "length: mm", "length: inch"), 3, "units.length", "must be 'mm' or 'm'"},
      {"bad convention", replace(kValid, "standard_dh", "dh"), 4, "convention", "must be 'standard_dh'"},
      {"bad joint type", replace(kValid, "type: prismatic", "type: spherical"), 7, "joints[1].type",
       "must be 'revolute' or 'prismatic'"},
      {"zero joints",
       replace(replace(kValid, "  - {type: revolute, a: 100, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}\n", ""),
               "  - {type: prismatic, a: 0, d: 10, alpha: 0, theta: 0, limits: [0, 200]}\n", "  []\n"),
       6, "joints", "at least one joint"},
      {"min > max", replace(kValid, "[-90, 90]", "[90, -90]"), 6, "joints[0].limits", "min is greater than max"},
      {"limits not a pair", replace(kValid, "[-90, 90]", "[-90, 0, 90]"), 6, "joints[0].limits", "expected [min, max]"},
      {"joints not a list", std::string(kValid).substr(0, std::string(kValid).find("joints:")) + "joints: 3\n", 5, "joints",
       "expected a list of joints"},
      {"bad name", replace(kValid, "name: arm", "name: My Arm"), 1, "name", "lower-case identifier"},
      {"tool xyz too short", std::string(kValid) + "tool: {xyz: [0, 1]}\n", 8, "tool.xyz", "list of 3 numbers"},
      {"empty file", "", 1, "", "empty"},
  };
  for (const BadCase& c : cases) {
    try {
      kinegen::parse_robot_text(c.text, "robots/arm.yaml");
      ADD_FAILURE() << c.label << ": no error";
    } catch (const kinegen::RobotFileError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), "robots/arm.yaml") << c.label;
      EXPECT_EQ(what.rfind("robots/arm.yaml:", 0), 0u) << c.label << ": " << what;
      if (c.line) {
        EXPECT_EQ(e.line(), c.line) << c.label << ": " << what;
      }
      EXPECT_GT(e.column(), 0) << c.label << ": " << what;
      EXPECT_EQ(e.key(), c.key) << c.label << ": " << what;
      EXPECT_NE(what.find(c.reason), std::string::npos) << c.label << ": " << what;
    }
  }
}

TEST(RobotFile, MissingFileIsAClearError) {
  try {
    kinegen::load_robot_file("/nonexistent/robot.yaml");
    FAIL();
  } catch (const kinegen::RobotFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace

namespace {

// A calibrated file names the nominal arm its errors were identified on: its
// nominal_hash is the nominal model's geometry_hash, kept by a recalibration,
// and nominal_mismatch says what differs for another arm.
TEST(RobotFile, CalibratedFileNamesItsNominalArm) {
  const kinegen::ChainModel nominal = kinegen::parse_robot_text(kValid, "arm.yaml");
  EXPECT_EQ(nominal.nominal_hash, kinegen::geometry_hash(nominal));
  Eigen::VectorXd eps = Eigen::VectorXd::Zero(18);
  eps[0] = 0.3;
  eps[16] = 0.01;
  const std::string text = kinegen::calibrated_robot_text(nominal, eps, "test");
  EXPECT_NE(text.find("nominal_hash: " + nominal.nominal_hash), std::string::npos) << text;
  const kinegen::ChainModel calibrated = kinegen::parse_robot_text(text, "cal.yaml");
  EXPECT_EQ(calibrated.nominal_hash, nominal.nominal_hash);
  EXPECT_NE(kinegen::geometry_hash(calibrated), nominal.nominal_hash);  // its own geometry is the calibrated one
  EXPECT_EQ(kinegen::nominal_mismatch(nominal, calibrated), "");
  // Calibrated again: the same nominal arm, one nominal_hash line.
  const std::string again = kinegen::calibrated_robot_text(calibrated, eps, "again");
  EXPECT_EQ(kinegen::parse_robot_text(again, "cal2.yaml").nominal_hash, nominal.nominal_hash);
  EXPECT_EQ(again.find("nominal_hash:"), again.rfind("nominal_hash:")) << again;
  // Another arm of the same name and shape.
  const kinegen::ChainModel longer = kinegen::parse_robot_text(replace(kValid, "a: 100", "a: 101"), "arm.yaml");
  EXPECT_NE(kinegen::nominal_mismatch(longer, calibrated).find("its DH row 1 is a 100"), std::string::npos)
      << kinegen::nominal_mismatch(longer, calibrated);
  const kinegen::ChainModel tool =
      kinegen::parse_robot_text(replace(kValid, "joints:", "tool: {xyz: [0, 0, 5], rpy: [0, 0, 0]}\njoints:"), "arm.yaml");
  EXPECT_EQ(kinegen::nominal_mismatch(tool, calibrated), "its tool transform differs");
}

}  // namespace

TEST(RobotFile, UrdfPathsAreKnownByTheirSuffixInAnyCase) {
  EXPECT_TRUE(kinegen::is_urdf_path("arm.urdf"));
  EXPECT_TRUE(kinegen::is_urdf_path("dir/ARM.URDF"));
  EXPECT_TRUE(kinegen::is_urdf_path(".Urdf"));
  EXPECT_FALSE(kinegen::is_urdf_path("arm.urdf.yaml"));
  EXPECT_FALSE(kinegen::is_urdf_path("urdf"));
  EXPECT_FALSE(kinegen::is_urdf_path("arm.yaml"));
}
