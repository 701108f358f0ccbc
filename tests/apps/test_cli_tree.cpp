// A tree calibrated along several chains from the command line (docs/trees.md):
// a humanoid's markers on both hands and the head seen by one motion-capture
// system in its own frame (--tree-points, --format), and the two hands of a
// dual-arm torso held in turn at the same sockets (--tree-contacts). The true
// robots' joint origins are off by ~1 mm / 0.25 deg; the files are written
// here from them, calibrated, and validated on held-out rows; each --json
// follows the one schema.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "calibration_schema.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "process.hpp"
#include "tree_values.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kinegen;
const auto calibrated = test_support::calibrated_json;
using test_support::kinegen;
using test_support::temp_dir;

const std::string kTrees = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/";

// The moving joints of the tree, in its order: the files' joint columns.
std::vector<int> moving(const TreeModel& tree) {
  std::vector<int> out;
  for (std::size_t t = 0; t < tree.joints.size(); ++t) {
    if (tree.joints[t].moves()) out.push_back(static_cast<int>(t));
  }
  return out;
}

// Motion capture: `count` postures, each marker (on its link, in mm) seen in the sensor's frame with
// 0.3 mm of noise per coordinate, hidden on one row in ten.
void write_markers(const std::string& path, const TreeModel& tree, const TreeModel& truth, const std::vector<std::string>& links,
                   const std::vector<Eigen::Vector3d>& markers, int count, std::mt19937_64& rng) {
  const Eigen::Isometry3d sensor_from_world = xyz_rpy({1.5, -0.4, 0.9}, {0.1, -0.2, 2.5});
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::ofstream out(path);
  out.precision(12);
  for (int t : moving(tree)) out << tree.joints[t].name << ",";
  for (std::size_t p = 0; p < links.size(); ++p) out << "x" << p << ",y" << p << ",z" << p << (p + 1 < links.size() ? "," : "\n");
  for (int row = 0; row < count; ++row) {
    const Eigen::VectorXd v = kinegen::testing::tree_values(tree, rng);
    for (int t : moving(tree)) out << v[t] << ",";
    for (std::size_t p = 0; p < links.size(); ++p) {
      const TreeChain chain = tree_chain(truth, "pelvis", links[p]);
      const Eigen::Vector3d x =
          sensor_from_world * (numeric::fk(chain.chain, kinegen::testing::chain_values(chain, v)) * markers[p]) +
          0.3e-3 * Eigen::Vector3d(n(rng), n(rng), n(rng));
      if (u(rng) < 0.1) out << ",,";
      else out << 1e3 * x.x() << "," << 1e3 * x.y() << "," << 1e3 * x.z();
      out << (p + 1 < links.size() ? "," : "\n");
    }
  }
}

// A test tree and its true robot (every joint origin off by ~1 mm / 0.25 deg).
struct TrueTree {
  std::string robot;
  TreeModel tree;
  std::mt19937_64 rng;
  TreeModel truth;
  TrueTree(const std::string& file, std::uint64_t seed)
      : robot(kTrees + file), tree(load_urdf_tree(robot)), rng(seed), truth(kinegen::testing::true_tree(tree, rng)) {}
};

TEST(CliTree, MarkersOnThreeLinksCalibrateTheHumanoidToItsNoise) {
  const fs::path dir = temp_dir("tree_points");
  TrueTree t("humanoid_torso.urdf", 21);
  const std::vector<std::string> links = {"left_board", "right_board", "camera_link"};
  const std::vector<Eigen::Vector3d> markers = {{0.03, -0.02, 0.035}, {-0.02, 0.03, 0.04}, {0.05, 0.0, 0.06}};
  const std::string fit = (dir / "fit.csv").string(), held = (dir / "held.csv").string(), format = (dir / "mocap.yaml").string();
  write_markers(fit, t.tree, t.truth, links, markers, 60, t.rng);
  write_markers(held, t.tree, t.truth, links, markers, 100, t.rng);
  std::ofstream(format) << "position_unit: mm\npoints:\n  - {link: left_board, columns: [x0, y0, z0], name: left}\n"
                           "  - {link: right_board, columns: [x1, y1, z1], name: right}\n  - {link: camera_link, columns: [x2, "
                           "y2, z2], name: head}\n";
  const std::string cal = (dir / "calibrated.urdf").string(),
                    common = t.robot + " --base pelvis --format " + format + " --frame sensor";
  const auto j = calibrated(common + " --tree-points " + fit + " --out " + cal, "sensor-frames");
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["points"][0]["parent"], "left_board");
  for (std::size_t p = 0; p < 3;
       ++p) {  // each marker on its link within 5 mm (the placement errors of the fixed joints up to its link are part of it)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(j["points"][p]["position"][c].get<double>(), markers[p][c], 5e-3) << p;
  }
  EXPECT_EQ(j["tree"]["chains"].size(), 3u);
  EXPECT_GT(j["tree"]["shared_frames"].size(), 0u);
  // The calibrated URDF keeps every link, and stores the markers.
  const TreeModel written = load_urdf_tree(cal);
  EXPECT_EQ(written.links.size(), t.tree.links.size());
  EXPECT_EQ(link_points(written).size(), 3u);
  const auto v = kinegen("validate " + common + " --calibration " + cal + " --tree-points " + held + " --json", false);
  ASSERT_EQ(v.code, 0) << v.out;
  const auto w = nlohmann::json::parse(v.out);
  const double floor = 0.3e-3 * std::sqrt(3.0);
  std::cout << "held-out marker position RMS: nominal (registration fitted on them) " << w["nominal"]["rms"] << " m, calibrated "
            << w["calibrated"]["rms"] << " m (noise floor " << floor << " m)\n";
  EXPECT_LT(w["calibrated"]["rms"].get<double>(), 2 * floor) << v.out;
  EXPECT_GT(w["nominal"]["rms"].get<double>(), 3 * w["calibrated"]["rms"].get<double>()) << v.out;
  // The registration row: the points fitted with the nominal tree on the training rows, stored in the URDF and scored
  // on these rows without a fit on them (a nominal row fitted on them does at least as well); on the training rows
  // it is that fit's own residual, the nominal row there.
  EXPECT_EQ(registration_link_points(written).size(), 3u);
  ASSERT_TRUE(w["registration"].is_object()) << v.out;
  EXPECT_GE(w["registration"]["rms"].get<double>(), (1 - 1e-9) * w["nominal"]["rms"].get<double>()) << v.out;
  EXPECT_GT(w["registration"]["rms"].get<double>(), 3 * w["calibrated"]["rms"].get<double>()) << v.out;
  EXPECT_TRUE(w["points"][2]["registration"].is_object()) << v.out;
  const auto on_fit = kinegen("validate " + common + " --calibration " + cal + " --tree-points " + fit + " --json", false);
  ASSERT_EQ(on_fit.code, 0) << on_fit.out;
  const auto f = nlohmann::json::parse(on_fit.out);
  EXPECT_NEAR(f["registration"]["rms"].get<double>(), f["nominal"]["rms"].get<double>(), 1e-6 * f["nominal"]["rms"].get<double>());
  EXPECT_NE(kinegen("validate " + common + " --calibration " + cal + " --tree-points " + held).out.find("  registration "),
            std::string::npos);
  // In the base link's frame (no sensor frame): the world-frame mode, in the schema too.
  EXPECT_EQ(calibrated(t.robot + " --base pelvis --format " + format + " --tree-points " + fit, "instrument")["measurement"],
            "position");
}

// Contacts: each arm's true tool held at three sockets, missing its socket by 0.1 mm per coordinate (one
// least-squares step of its joints); `fit` chooses which of the planned rows go to this file.
void write_contacts(const std::string& path, const TreeModel& tree, const TreeModel& truth, bool fit, std::mt19937_64& rng) {
  const std::vector<NamedPoint> sockets = {{"a", {0.55, 0.0, 1.05}}, {"b", {0.6, 0.15, 1.2}}, {"c", {0.5, -0.15, 0.95}}};
  std::normal_distribution<double> n(0, 1);
  std::ofstream out(path);
  out.precision(15);
  for (int t : moving(tree)) out << tree.joints[t].name << ",";
  out << "point,tool\n";
  for (const std::string& tool : std::vector<std::string>{"left_tool", "right_tool"}) {
    const TreeChain chain = tree_chain(truth, "base_link", tool);
    const auto plan = plan_point_poses(chain.chain, sockets, 24, tool == "left_tool" ? 3 : 4);
    for (std::size_t p = 0; p < sockets.size(); ++p) {
      for (std::size_t k = fit ? 0 : 16; k < (fit ? 16 : plan[p].size()); ++k) {
        Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(tree.joints.size()));
        const Eigen::MatrixXd J = numeric::jacobian(chain.chain, plan[p][k]).topRows(3);
        const Eigen::VectorXd q =
            plan[p][k] + J.completeOrthogonalDecomposition().solve(Eigen::Vector3d(1e-4 * n(rng), 1e-4 * n(rng), 1e-4 * n(rng)));
        for (int i = 0; i < chain.chain.dof(); ++i) v[chain.joints[i]] = q[i];
        for (int t : moving(tree)) out << v[t] << ",";
        out << sockets[p].name << "," << tool << "\n";
      }
    }
  }
}

TEST(CliTree, TwoHandsAtSharedSocketsCalibrateBothArms) {
  const fs::path dir = temp_dir("tree_contacts");
  TrueTree t("dual_arm_torso.urdf", 8);
  const std::string fit = (dir / "fit.csv").string(), held = (dir / "held.csv").string(), cal = (dir / "calibrated.urdf").string();
  write_contacts(fit, t.tree, t.truth, true, t.rng);
  write_contacts(held, t.tree, t.truth, false, t.rng);
  const auto j = calibrated(t.robot + " --tree-contacts " + fit + " --out " + cal, "fixed-points");
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["points"][1]["parent"], "world");
  EXPECT_EQ(j["tree"]["chains"][1]["link"], "right_tool");
  const auto v = kinegen("validate " + t.robot + " --calibration " + cal + " --tree-contacts " + held + " --json", false);
  ASSERT_EQ(v.code, 0) << v.out;
  const auto w = nlohmann::json::parse(v.out);
  std::cout << "held-out contact spread RMS: nominal " << w["nominal"]["spread_rms"] << " m, calibrated "
            << w["calibrated"]["spread_rms"] << " m\n";
  const double floor = 1e-4 * std::sqrt(3.0);
  EXPECT_LT(w["calibrated"]["spread_rms"].get<double>(), 2 * floor) << v.out;
  EXPECT_GT(j["fixed_points"]["after"]["spread_rms"].get<double>(), 0.5 * floor)
      << "the fit's spread is the noise's, not collapsed";
  EXPECT_GT(w["nominal"]["spread_rms"].get<double>(), 5 * w["calibrated"]["spread_rms"].get<double>()) << v.out;
  EXPECT_EQ(load_urdf_tree(cal).links.size(), t.tree.links.size());
}

}  // namespace
