// `kinegen hand-eye` run as a user runs it, on rendered board views.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "../vision/hand_eye_views.hpp"
#include "process.hpp"
#include "kinegen/io/measurement_file.hpp"

namespace {

namespace kv = kinegen::vision;
using kinegen::testing::HandEyeViews;

TEST(CliHandEye, WritesTheMountIntoTheCameraFile) {
  // Rendered board images at arm poses, their joint values in a CSV, then `kinegen hand-eye`.
  const HandEyeViews views(9);
  const auto& robot = views.robot;
  const kv::StereoRig& truth = views.rig;
  const double deg = M_PI / 180;
  const std::string dir = testing::TempDir() + "/kinegen_hand_eye";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < views.images.size(); ++i) cv::imwrite(dir + cv::format("/view%02zu.png", i), views.images[i]);
  std::vector<Eigen::VectorXd> qs = views.q;
  kinegen::write_configurations(dir + "/poses.csv", robot->model(), qs);
  kv::StereoRig without = truth;
  without.has_tool_from_left = false;
  kv::write_camera_file(dir + "/cameras.yaml", without);
  const std::string command = std::string(KINEGEN_CLI) + " hand-eye ta40 --images '" + dir + "/view*.png' --poses " + dir +
                              "/poses.csv --cameras " + dir + "/cameras.yaml --square 20 > " + dir + "/out.txt 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const kv::StereoRig written = kv::read_camera_file(dir + "/cameras.yaml");
  ASSERT_TRUE(written.has_tool_from_left);
  const Eigen::Isometry3d error = truth.tool_from_left.inverse() * written.tool_from_left;
  EXPECT_LT(error.translation().norm(), 0.5);
  EXPECT_LT(Eigen::AngleAxisd(error.linear()).angle() / deg, 0.05);
  // The same with the camera file in metres (the robot's unit is mm): the mount
  // is found in the robot's unit and written back in the file's.
  kv::write_camera_file(dir + "/cameras_m.yaml", kv::in_length_unit(without, "m"));
  const std::string metres = std::string(KINEGEN_CLI) + " hand-eye ta40 --images '" + dir + "/view*.png' --poses " + dir +
                             "/poses.csv --cameras " + dir + "/cameras_m.yaml --square 20 > " + dir + "/out_m.txt 2>&1";
  ASSERT_EQ(std::system(metres.c_str()), 0);
  const kv::StereoRig written_m = kv::read_camera_file(dir + "/cameras_m.yaml");
  EXPECT_EQ(written_m.length_unit, "m");
  EXPECT_LT((written_m.tool_from_left.translation() * 1e3 - written.tool_from_left.translation()).norm(), 1e-6);
  EXPECT_LT((written_m.right_from_left.translation() * 1e3 - truth.right_from_left.translation()).norm(), 1e-9);
  // One configuration short: a clear error, the camera file untouched.
  qs.pop_back();
  kinegen::write_configurations(dir + "/short.csv", robot->model(), qs);
  const std::string bad = std::string(KINEGEN_CLI) + " hand-eye ta40 --images '" + dir + "/view*.png' --poses " + dir +
                          "/short.csv --cameras " + dir + "/cameras.yaml --square 20 > " + dir + "/bad.txt 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 2);
  const std::string message = test_support::text_of(dir + "/bad.txt");
  EXPECT_NE(message.find("one per image"), std::string::npos) << message;
}

}  // namespace
