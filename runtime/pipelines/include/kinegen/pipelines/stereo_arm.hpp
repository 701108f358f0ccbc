// Workflows that join the arm and its cameras, shared by the CLI (`locate`,
// `reach`) and the demo: the rig's views from the arm's kinematics, base-frame
// points of a stereo pair, and the operator's step from a picked pixel to joint
// angles on the calibrated arm.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/ik/ik.hpp"
#include "kinegen/kinematics/robot.hpp"
#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/vision/triangulation.hpp"

namespace kinegen::pipelines {

// The stereo rig's two views in the robot's base frame at joint angles q, from
// the error-model FK (eps = identified errors, or zero for the nominal model)
// and A_C (rig.tool_from_left, required: std::invalid_argument otherwise).
std::vector<vision::View> rig_views(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps,
                                    const vision::StereoRig& rig);

// Base-frame points of a stereo pair: matches (SIFT, Hough, the calibrated
// epipolar geometry) triangulated through the arm's error-model FK and A_C.
struct LocatedPoints {
  std::vector<Eigen::Vector2d> pixels;  // in the left image
  std::vector<vision::TriangulatedPoint> points;
  std::vector<vision::View> views;  // left, right
  double sigma = 0;                 // pixel noise used (px): the epipolar RMS, at least 0.1
};
LocatedPoints locate_points(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps,
                            const vision::StereoRig& rig, const cv::Mat& left, const cv::Mat& right);

// The operator's step: the surface point at a picked pixel (surface_point_at_pixel
// over base-frame points seen in `view`), a target pose approaching it, every IK
// solution, refined for the identified errors, and the chosen one (the robot
// file's preferences, nearest to `current`).
struct ReachOptions {
  std::optional<Eigen::Vector3d> approach;  // tool z at the target; default: along the line of sight
  double radius_px = 30;                    // neighbourhood of the pixel for the surface fit
};
struct ReachResult {
  std::optional<vision::SurfacePoint> surface;
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  IkResult ik;          // refined for eps (the nominal solutions when eps is zero)
  int chosen = -1;      // index into ik.solutions, within the joint limits; -1 with `refusal`
  std::string refusal;  // why it cannot: no depth there, unreachable, outside the limits
  bool reached() const { return refusal.empty(); }
};
ReachResult reach_pixel(const Robot& robot, const Eigen::VectorXd& eps, const Eigen::VectorXd& current,
                        const std::vector<Eigen::Vector2d>& pixels, const std::vector<Eigen::Vector3d>& points,
                        const Eigen::Vector2d& pick, const vision::View& view, const ReachOptions& options = {});

}  // namespace kinegen::pipelines
