// Calibrating a URDF robot writes a URDF: the identified errors folded into the
// joint origins. It parses back (kinegen, kdl_parser, urdfdom's check_urdf)
// to the calibrated arm, to 1e-9 of the reach.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <random>
#include <sstream>

#include "kdl_chain.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;

Eigen::VectorXd small_errors(const kinegen::ChainModel& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, 1);
  Eigen::VectorXd e(kinegen::error_parameter_count(model.dof()));
  for (int i = 0; i < e.size(); ++i) e[i] = n(rng) * (kinegen::is_rotation_parameter(i) ? 2e-3 : 1e-3 * model.reach());
  return e;
}

class CalibratedUrdf : public ::testing::TestWithParam<std::string> {};

TEST_P(CalibratedUrdf, ReadsBackAsTheCalibratedArm) {
  const std::string path = std::string(KINEGEN_SOURCE_DIR) + "/" + GetParam();
  const kinegen::ChainModel model = kinegen::load_robot_file(path);
  const Eigen::VectorXd eps = small_errors(model, 3);
  const std::string text = kinegen::calibrated_robot_text(model, eps, "test errors");
  ASSERT_EQ(text.rfind("<?xml", 0), 0u) << text.substr(0, 200);
  const fs::path file = fs::path(::testing::TempDir()) / ("calibrated_" + fs::path(path).filename().string());
  std::ofstream(file) << text;
  const kinegen::ChainModel back = kinegen::load_robot_file(file.string());
  ASSERT_EQ(back.dof(), model.dof());
  EXPECT_EQ(back.ik_preferences.size(), model.ik_preferences.size());
  const KDL::Chain chain = kinegen::testing::kdl_chain_from_urdf(back);
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), model.dof());
  KDL::ChainFkSolverPos_recursive kdl(chain);
  std::mt19937_64 rng(5);
  const double tolerance = 1e-9 * model.reach();
  double largest = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = kinegen::random_configuration(model, rng);
    const Eigen::Isometry3d truth = kinegen::numeric::fk_errors(model, q, eps);
    const Eigen::Isometry3d read = kinegen::numeric::fk(back, q);
    KDL::JntArray jq(model.dof());
    jq.data = q;
    KDL::Frame f;
    ASSERT_GE(kdl.JntToCart(jq, f), 0);
    for (int r = 0; r < 3; ++r) {
      largest =
          std::max({largest, std::abs(truth.translation()[r] - read.translation()[r]), std::abs(truth.translation()[r] - f.p(r))});
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(truth.linear()(r, c), f.M(r, c), 1e-9);
    }
    ASSERT_LE((truth.linear() - read.linear()).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_LE(largest, tolerance);
  // Read along the nominal chain (--base/--tip, as every command reads a
  // calibration for a robot): the same calibrated arm, E_n included when it sits
  // on a new <tip>_calibrated link, and the nominal arm it was identified on.
  const kinegen::ChainModel along = kinegen::load_urdf_file(file.string(), model.urdf_base, model.urdf_tip);
  EXPECT_EQ(along.urdf_tip, back.urdf_tip);
  EXPECT_EQ(along.nominal_hash, kinegen::geometry_hash(model));
  EXPECT_TRUE(kinegen::nominal_mismatch(model, along).empty()) << kinegen::nominal_mismatch(model, along);
  const Eigen::VectorXd q0 = kinegen::random_configuration(model, rng);
  EXPECT_LE((kinegen::numeric::fk(along, q0).matrix() - kinegen::numeric::fk_errors(model, q0, eps).matrix()).cwiseAbs().maxCoeff(),
            tolerance);
  std::printf("%s: calibrated URDF read back by kinegen and kdl_parser, largest position difference %.3g (reach %.3g)\n",
              GetParam().c_str(), largest, model.reach());
  // urdfdom's own checker, where liburdfdom-tools is installed.
  if (fs::exists("/usr/bin/check_urdf")) {
    const auto check = test_support::run_process("/usr/bin/check_urdf '" + file.string() + "' 2>&1");
    EXPECT_EQ(check.code, 0) << check.out;
    EXPECT_NE(check.out.find("Successfully Parsed XML"), std::string::npos) << check.out;
  }
}

// A calibrated URDF keeps the user's file (issue 26 item 6): visuals, collisions,
// inertials, comments, a joint outside the chain and the order stay; only the
// chain joints' <origin> elements and kinegen's own lines change.
TEST(CalibratedUrdfFile, KeepsEverythingButTheChainOrigins) {
  const std::string path = std::string(KINEGEN_SOURCE_DIR) + "/tests/io/files/ur5e_full.urdf";
  const kinegen::ChainModel model = kinegen::load_robot_file(path);
  const std::string text = kinegen::calibrated_robot_text(model, small_errors(model, 4), "test errors");
  const std::string source = test_support::text_of(path);
  // Lines with the chain joints' origins masked, kinegen's own lines left out.
  const auto masked = [&](const std::string& t) {
    std::vector<std::string> out;
    std::istringstream lines(t);
    std::string line, joint;
    while (std::getline(lines, line)) {
      if (line.find("kinegen") != std::string::npos) continue;
      const auto name = line.find("<joint name=\"");
      if (name != std::string::npos) joint = line.substr(name + 13, line.find('"', name + 13) - name - 13);
      const bool in_chain = joint.rfind("forearm_camera", 0) != 0 && !joint.empty();
      if (in_chain && line.find("<origin") != std::string::npos && line.find("<joint") == std::string::npos) {
        line = "<origin/> of " + joint;
      }
      if (line.find("</joint>") != std::string::npos) joint.clear();
      out.push_back(line);
    }
    return out;
  };
  EXPECT_EQ(masked(source), masked(text));
  // Origins that changed: the six joints' (E_0..E_5 folded in) and one fixed joint's after the last (E_6).
  int changed = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("<origin") != std::string::npos && source.find(line) == std::string::npos) ++changed;
  }
  EXPECT_EQ(changed, model.dof() + 1);
  EXPECT_NE(text.find("<origin xyz=\"0.1 0.02 0.05\" rpy=\"0 -1.2 0\"/>"), std::string::npos);  // the camera stays
  EXPECT_NE(text.find("<mesh filename=\"package://ur_description/meshes/ur5e/visual/forearm_link.dae\"/>"), std::string::npos);
}

// What the text edit must not touch (found by review): a <kinegen> element and
// a chain joint inside comments, and a transmission naming a chain joint.
TEST(CalibratedUrdfFile, CommentsAndTransmissionsAreLeftAlone) {
  std::string source = test_support::text_of(std::string(KINEGEN_SOURCE_DIR) + "/tests/io/files/ur5e_full.urdf");
  const std::string old_element = "<!-- old: <kinegen base=\"base_link\" tip=\"flange\"/> -->";
  const std::string old_joint = "<!-- <joint name=\"shoulder_pan_joint\" type=\"revolute\"><origin xyz=\"9 9 9\"/></joint> -->";
  const std::string transmission =
      "<transmission name=\"t1\"><type>transmission_interface/SimpleTransmission</type>"
      "<joint name=\"shoulder_pan_joint\"><hardwareInterface>PositionJointInterface</hardwareInterface>"
      "</joint></transmission>";
  source.insert(source.find("<robot name=\"ur5e\">") + 19, "\n  " + old_element + "\n  " + old_joint + "\n  " + transmission);
  const fs::path file = fs::path(::testing::TempDir()) / "ur5e_commented.urdf";
  std::ofstream(file) << source;
  const kinegen::ChainModel model = kinegen::load_robot_file(file.string());
  const std::string text = kinegen::calibrated_robot_text(model, small_errors(model, 5), "test errors");
  for (const std::string& kept : {old_element, old_joint, transmission}) EXPECT_NE(text.find(kept), std::string::npos) << kept;
  // One kinegen element outside the comment, and it is the file's own line edited in place.
  std::size_t elements = 0;
  for (std::size_t at = text.find("<kinegen "); at != std::string::npos; at = text.find("<kinegen ", at + 1)) ++elements;
  EXPECT_EQ(elements, 2u);
  EXPECT_NE(text.find("  <kinegen base=\"base_link\" tip=\"tool0\" nominal_hash=\""), std::string::npos) << text.substr(0, 1200);
  int changed = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("<origin") != std::string::npos && source.find(line) == std::string::npos) ++changed;
  }
  EXPECT_EQ(changed, model.dof() + 1);  // the text was edited in place (no re-printed layout)
}

INSTANTIATE_TEST_SUITE_P(Robots, CalibratedUrdf,
                         ::testing::Values("robots/ur5e.urdf", "robots/ta40_urdf.urdf", "tests/robots/abb_irb120.urdf",
                                           "tests/robots/skew_urdf.urdf", "tests/bad_input/files/good.urdf"),
                         [](const auto& info) {
                           std::string name = fs::path(info.param).stem().string();
                           for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return name;
                         });

}  // namespace
