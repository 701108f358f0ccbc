// The vision commands' answers as JSON and text (pipelines/vision_results.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "kinegen/pipelines/vision_results.hpp"

namespace {

using namespace kinegen;

TEST(VisionResults, MatchSaysItsCountsAndMatrix) {
  vision::MatchResult r;
  r.keypoints_first = 120;
  r.keypoints_second = 110;
  r.tentative = 40;
  r.clustered = 30;
  r.clusters = 2;
  r.model = vision::MatchModel::Homography;
  r.matrix = Eigen::Matrix3d::Identity();
  r.inliers.assign(3, vision::PointMatch{0, 0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()});
  r.inliers[1].first_px = {10, 20};
  r.rms_error_px = 0.5;
  const auto j = nlohmann::json::parse(pipelines::match_json(r));
  EXPECT_EQ(j["model"], "homography");
  EXPECT_EQ(j["inliers"], 3);
  EXPECT_EQ(j["matches"][1]["first"][1], 20);
  EXPECT_EQ(j["matrix"][1][1], 1);
  const std::string text = pipelines::match_text(r);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "keypoints 120 / 110, tentative 40, in Hough clusters 30 (2 clusters), 3 inliers (homography model, RMS 0.500 px)");
}

TEST(VisionResults, LocatedPointsAndAReachRefusal) {
  pipelines::LocatedPoints located;
  located.pixels = {{100, 50}};
  vision::TriangulatedPoint t;
  t.point = {1, 2, 3};
  t.covariance = Eigen::Matrix3d::Identity() * 4e-6;
  located.points = {t};
  located.sigma = 0.25;
  const auto j = nlohmann::json::parse(pipelines::located_points_json(located, "m"));
  EXPECT_EQ(j["units"]["length"], "m");
  EXPECT_DOUBLE_EQ(j["points"][0]["sigma"][2].get<double>(), 2e-3);
  EXPECT_NE(pipelines::located_points_text(located, "m").find("1 points in the base frame (m), 1-sigma from 0.25 px"),
            std::string::npos);
  pipelines::ReachResult reach;
  reach.refusal = "no depth at the pixel";
  EXPECT_EQ(pipelines::reach_text(reach, "m"), "cannot reach: no depth at the pixel\n");
  const auto refused = nlohmann::json::parse(pipelines::reach_json(reach, "m"));
  EXPECT_FALSE(refused["reachable"].get<bool>());
  EXPECT_EQ(refused["reason"], "no depth at the pixel");
}

TEST(VisionResults, TheBoardViewDesignIsTheRigOnItsMountSeeingTheBoard) {
  vision::StereoRig rig;
  rig.right_from_left.translation() = Eigen::Vector3d(-0.1, 0, 0);
  const vision::Board board{9, 6, 0.02};
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity(), at = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(0, 0, 0.05);
  at.translation() = Eigen::Vector3d(1, 0, 0);
  const CameraViews design = pipelines::board_view_design(rig, board, mount, at);
  EXPECT_EQ(design.cameras.size(), 2u);
  EXPECT_EQ(design.target.size(), 54u);
  EXPECT_TRUE(design.tool_from_camera.isApprox(mount));
  EXPECT_TRUE(design.world_from_target.isApprox(at));
}

}  // namespace
