// The natural-features pipeline's refusals (pipelines::calibrate_arm_from_features):
// what cannot be solved is said before any work. The campaign itself (the TA-40 with
// hidden errors seeing the rendered subsea work site, judged on held-out camera
// motions) runs through the command line in tests/apps/test_cli_arm_features.cpp,
// which calls the same pipeline.
#include <gtest/gtest.h>

#include "kinegen/pipelines/arm_cameras.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/sim/scene.hpp"

namespace {

using namespace kinegen;
TEST(ArmFeatures, RefusesWhatCannotBeSolved) {
  const auto robot = load_robot("ta40");
  vision::StereoRig rig = sim::seed_rig(960);
  const cv::Mat grey(640, 960, CV_8UC3, cv::Scalar(90, 90, 90)), darker(640, 960, CV_8UC3, cv::Scalar(60, 60, 60));
  std::vector<pipelines::ArmImages> poses(12, {Eigen::VectorXd::Zero(6), grey, grey});
  try {  // the same image for both cameras (whatever it shows)
    pipelines::calibrate_arm_from_features(*robot, rig, poses, {});
    ADD_FAILURE() << "identical left and right images accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the right images look identical to the left ones: at 12 of 12 poses"), std::string::npos)
        << e.what();
  }
  for (auto& p : poses) p.right = darker;
  try {
    pipelines::calibrate_arm_from_features(*robot, rig, poses, {});
    ADD_FAILURE() << "a blank scene accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the first pose's left image has 0 SIFT keypoints"), std::string::npos) << e.what();
  }
  poses[3].right = cv::Mat();
  EXPECT_THROW(pipelines::calibrate_arm_from_features(*robot, rig, poses, {}), std::invalid_argument);
  poses[3].right = darker;
  rig.right_from_left.translation() *= 1e3;  // a camera file in mm that says m
  try {
    pipelines::calibrate_arm_from_features(*robot, rig, poses, {});
    ADD_FAILURE() << "a baseline longer than the arm's reach accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("look 1000 times too large for the unit it states"), std::string::npos) << e.what();
  }
  rig.has_tool_from_left = false;
  EXPECT_THROW(pipelines::calibrate_arm_from_features(*robot, rig, poses, {}), std::invalid_argument);
}

}  // namespace
