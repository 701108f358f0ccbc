// A rendered campaign of `kinegen calibrate --images`: the seed's stereo rig
// on a TA-40 with hidden errors sees a fixed 9x6 board (20 mm squares) 900 mm
// in front of the camera at a working pose; the camera file holds the
// calibrated cameras and a design mount off the true one; the tool point
// touches corners 0, 8 and 45 twice each (0.05 mm of play). Shared by
// CliArmCameras (40 poses planned by `plan-poses`) and the bad-input
// catalogue (%armcam/: 12 poses planned by plan_camera_poses).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <vector>

#include "kinegen/calibration/camera_arm.hpp"
#include "kinegen/calibration/campaign.hpp"
#include "kinegen/codegen/linalg.hpp"
#include "kinegen/codegen/so3.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"
#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/sim/scene.hpp"

namespace test_support {

inline Eigen::Isometry3d turned_pose(const Eigen::Vector3d& w, const Eigen::Vector3d& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = kinegen::so3::exp(w);
  T.translation() = t;
  return T;
}

struct ArmCameraCampaign {
  std::unique_ptr<kinegen::Robot> robot = kinegen::load_robot("ta40");
  std::mt19937_64 rng{21};  // the truth, then the touches; the tests go on drawing from it
  Eigen::VectorXd truth;
  kinegen::vision::StereoRig rig = kinegen::sim::seed_rig(960), file;  // the true rig; what the camera file says
  Eigen::Isometry3d board_true = Eigen::Isometry3d::Identity();
  kinegen::CameraViews design;  // to plan on: the design mount, the board's pose from the nominal arm
  Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 40, 20, -50, 0, 70, 0).finished() * M_PI / 180;

  ArmCameraCampaign() {
    const kinegen::ChainModel& model = robot->model();
    truth = kinegen::draw_errors(model, 1.0, 0.15 * M_PI / 180, rng);
    file = rig;
    file.tool_from_left = rig.tool_from_left * turned_pose({0.004, -0.003, 0.002}, {2, -3, 1.5});
    const Eigen::Isometry3d ahead = turned_pose({0, 0, 0.2}, {-80, -50, 900});
    board_true = robot->fk_errors(q0, truth) * rig.tool_from_left * ahead;
    design.cameras = kinegen::pipelines::rig_cameras(rig);
    design.target = kinegen::sim::chessboard_corners(9, 6, 20);
    design.tool_from_camera = file.tool_from_left;
    design.world_from_target = robot->fk_errors(q0, Eigen::VectorXd::Zero(truth.size())) * file.tool_from_left * ahead;
  }

  // images/leftNNN.png and rightNNN.png at each planned pose (the true arm and mount).
  void render(const std::filesystem::path& dir, const std::vector<Eigen::VectorXd>& plan) const {
    kinegen::sim::Scene scene;
    scene.planes.push_back(kinegen::sim::chessboard(9, 6, 20, board_true));
    kinegen::sim::RenderOptions look;
    look.supersampling = 2;
    look.noise_sigma = 1.5;
    std::filesystem::create_directories(dir / "images");
    for (std::size_t k = 0; k < plan.size(); ++k) {
      const Eigen::Isometry3d left = robot->fk_errors(plan[k], truth) * rig.tool_from_left;
      look.seed = k + 1;
      char name[32];
      std::snprintf(name, sizeof name, "%03zu.png", k);
      cv::imwrite((dir / "images" / ("left" + std::string(name))).string(),
                  kinegen::sim::render(scene, rig.left, left, look).image);
      cv::imwrite((dir / "images" / ("right" + std::string(name))).string(),
                  kinegen::sim::render(scene, rig.right, left * rig.right_from_left.inverse(), look).image);
    }
  }

  // The tool point on corners 0, 8 and 45, twice each from random starts (0.05 mm of play): q1..q6,corner.
  void write_touches(const std::filesystem::path& path) {
    const kinegen::ChainModel& model = robot->model();
    std::ofstream touches(path);
    touches << kinegen::joint_header(model) << ",corner\n";
    std::normal_distribution<double> play(0, 0.05 / std::sqrt(3.0));
    for (int corner : {0, 8, 45}) {
      for (int found = 0, tries = 0; found < 2 && tries < 4000; ++tries) {
        const Eigen::Vector3d goal = board_true * design.target[corner] + Eigen::Vector3d(play(rng), play(rng), play(rng));
        Eigen::VectorXd q = kinegen::random_configuration(model, rng);
        for (int i = 0; i < 60; ++i) {
          q += kinegen::linalg::min_norm_solve(kinegen::numeric::jacobian(model, q).topRows(3),
                                               goal - robot->fk_errors(q, truth).translation());
        }
        bool ok = (goal - robot->fk_errors(q, truth).translation()).norm() < 1e-6;
        for (int j = 0; j < 6; ++j) ok = ok && q[j] >= model.joints[j].lower && q[j] <= model.joints[j].upper;
        if (!ok) continue;
        for (int j = 0; j < 6; ++j) touches << kinegen::number_text(q[j]) << ",";
        touches << corner << "\n";
        ++found;
      }
    }
  }
};

}  // namespace test_support
