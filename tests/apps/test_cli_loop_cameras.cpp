// `kinegen calibrate ROBOT.urdf --loop A:B --images ...`, run as a user runs it,
// on images rendered by the simulator: the head camera of a mobile manipulator
// whose joint placements and mounts are off by 1 mm / 0.25 deg per frame sees
// a 9x6 board in its hand at 24 postures. The calibrated URDF, read along the
// loop, predicts the board's pose at held-out postures, and the camera file
// gets the camera's mount on its head link.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/core/tree_model.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/sim/scene.hpp"
#include "calibration_schema.hpp"
#include "process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace kinegen;
constexpr double kDeg = M_PI / 180;
const std::string kTree = std::string(KINEGEN_SOURCE_DIR) + "/tests/robots/trees/mobile_manipulator.urdf";

struct Campaign {
  TreeModel tree = load_urdf_tree(kTree);
  TreeChain ab = tree_chain(tree, "camera_optical_frame", "right_board");
  std::unique_ptr<Robot> robot = numeric_robot(ab.chain);
  std::mt19937_64 rng{23};
  Eigen::VectorXd truth = draw_errors(ab.chain, 1e-3, 0.25 * kDeg, rng);
  vision::StereoRig rig;
  Eigen::VectorXd centre;
  Campaign() {
    rig.left.size = cv::Size(640, 480);
    rig.left.fx = rig.left.fy = 560;
    rig.left.cx = 319.5, rig.left.cy = 239.5;
    rig.right = rig.left;
    rig.right_from_left.translation() = Eigen::Vector3d(-0.06, 0, 0);
    rig.length_unit = "m";
  }
  // The whole board and its margin in the image, facing the camera within 50 deg, 0.3 m away or more.
  bool sees(const Eigen::VectorXd& q) const {
    const Eigen::Isometry3d T = robot->fk_errors(q, truth);
    if (T.linear().col(2).z() < std::cos(50 * kDeg) || T.translation().z() < 0.3) return false;
    for (const Eigen::Vector3d& c : sim::chessboard_corners(13, 10, 0.025)) {
      const Eigen::Vector2d p = vision::project(rig.left, Eigen::Vector3d(T * (c - Eigen::Vector3d(0.05, 0.05, 0))));
      if (!(p.x() > 2 && p.y() > 2 && p.x() < 637 && p.y() < 477)) return false;
    }
    return true;
  }
  std::vector<Eigen::VectorXd> postures(int count) {
    while (centre.size() == 0) {
      const Eigen::VectorXd q = random_configuration(ab.chain, rng);
      if (sees(q)) centre = q;
    }
    std::vector<Eigen::VectorXd> out;
    std::normal_distribution<double> spread(0, 0.3);
    while (static_cast<int>(out.size()) < count) {
      Eigen::VectorXd q = centre;
      for (int k = 0; k < q.size(); ++k)
        q[k] = std::clamp(q[k] + spread(rng), ab.chain.joints[k].lower, ab.chain.joints[k].upper);
      if (sees(q)) out.push_back(q);
    }
    return out;
  }
};

TEST(CliLoopCameras, RenderedViewsOfABoardInTheHandCalibrateTheTreeThroughItsHeadCamera) {
  const fs::path dir = fs::path(::testing::TempDir()) / "kinegen_loop_cameras";
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  Campaign c;
  vision::write_camera_file((dir / "cameras.yaml").string(), c.rig);
  std::ofstream poses(dir / "poses.csv");
  for (int k = 0; k < c.ab.chain.dof(); ++k) poses << (k ? "," : "") << c.ab.chain.joints[k].name;
  poses << "\n";
  sim::RenderOptions look;
  look.supersampling = 2;
  look.noise_sigma = 1.5;
  const std::vector<Eigen::VectorXd> fit = c.postures(24);
  for (std::size_t k = 0; k < fit.size(); ++k) {
    for (int i = 0; i < fit[k].size(); ++i) poses << (i ? "," : "") << number_text(fit[k][i]);
    poses << "\n";
    sim::Scene scene;
    scene.planes.push_back(sim::chessboard(9, 6, 0.025, c.robot->fk_errors(fit[k], c.truth)));
    look.seed = k + 1;
    char name[32];
    std::snprintf(name, sizeof name, "view%03zu.png", k);
    cv::imwrite((dir / "images" / name).string(), sim::render(scene, c.rig.left, Eigen::Isometry3d::Identity(), look).image);
  }
  poses.close();
  const std::string d = dir.string();
  const auto r = test_support::run_process(
      std::string(KINEGEN_CLI) + " calibrate " + kTree + " --loop camera_optical_frame:right_board" + " --images '" + d +
      "/images/view*.png' --poses " + d + "/poses.csv --cameras " + d + "/cameras.yaml --cameras-out " + d +
      "/mounted.yaml --board 9x6 --square 0.025 --out " + d + "/cal.urdf --json 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string printed = r.out.substr(r.out.find('{'));
  test_support::expect_calibration_schema(printed, "calibrate --loop --images");
  const auto full = nlohmann::json::parse(printed);
  EXPECT_EQ(full["mode"], "loop");
  EXPECT_EQ(full["measurement"], "pixels");
  ASSERT_EQ(full["mounts"].size(), 2u);
  EXPECT_EQ(full["mounts"][0]["kind"], "camera");
  EXPECT_EQ(full["mounts"][0]["parent"], "head_2_link");
  EXPECT_EQ(full["mounts"][1]["parent"], "right_board");
  const auto& j = full["cameras"];
  EXPECT_EQ(j["views"], 24);
  EXPECT_EQ(j["board_not_found"].size(), 0u) << j["board_not_found"].dump();
  EXPECT_LT(j["reprojection_rms_after_px"].get<double>(), 0.3 * j["reprojection_rms_before_px"].get<double>());
  // Held out: 100 postures that see the board, the calibrated URDF read along the loop against the truth.
  const auto calibrated = numeric_robot(load_urdf_loop(d + "/cal.urdf", "camera_optical_frame", "right_board"));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(c.truth.size());
  double nominal = 0, after = 0, rotation = 0;
  for (const Eigen::VectorXd& q : c.postures(100)) {
    const Eigen::Isometry3d T = c.robot->fk_errors(q, c.truth);
    nominal += (c.robot->fk_errors(q, zero).translation() - T.translation()).squaredNorm();
    after += (calibrated->fk(q).translation() - T.translation()).squaredNorm();
    rotation += so3::log(calibrated->fk(q).linear().transpose() * T.linear()).squaredNorm();
  }
  nominal = std::sqrt(nominal / 100), after = std::sqrt(after / 100), rotation = std::sqrt(rotation / 100);
  std::printf(
      "rendered head camera, 24 views: reprojection %.3f -> %.3f px; held-out board position %.3f -> %.3f mm, rotation %.3f "
      "mrad\n",
      j["reprojection_rms_before_px"].get<double>(), j["reprojection_rms_after_px"].get<double>(), 1e3 * nominal, 1e3 * after,
      1e3 * rotation);
  EXPECT_LT(after, 0.3e-3);
  EXPECT_LT(4 * after, nominal);
  EXPECT_LT(rotation, 1e-3);
  // The camera file's mount is the camera link's in the calibrated URDF (head_2_link -> camera_optical_frame).
  const vision::StereoRig mounted = vision::read_camera_file(d + "/mounted.yaml");
  ASSERT_TRUE(mounted.has_tool_from_left);
  const TreeModel cal_tree = load_urdf_tree(d + "/cal.urdf");
  const auto links = link_poses(cal_tree, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(cal_tree.joints.size())));
  const Eigen::Isometry3d in_urdf = links[static_cast<std::size_t>(cal_tree.link("head_2_link"))].inverse() *
                                    links[static_cast<std::size_t>(cal_tree.link("camera_optical_frame"))];
  EXPECT_LT((in_urdf.translation() - mounted.tool_from_left.translation()).norm(), 1e-9);
  EXPECT_LT(so3::log(in_urdf.linear().transpose() * mounted.tool_from_left.linear()).norm(), 1e-9);
}

}  // namespace
