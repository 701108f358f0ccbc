// Triangulation with uncertainty, and the step into the robot's base frame
// (seed Eq. 4.6.2: P0 = E0 A1 ... An En A_C P_C).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/vision/camera.hpp"

namespace kinegen::vision {

// A calibrated camera at a known pose in the frame the points are wanted in.
struct View {
  Camera camera;
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
};

struct TriangulatedPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  // First-order covariance from isotropic pixel noise sigma: sigma^2 (J^T J)^-1.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double rms_reprojection_px = 0;
  bool valid = false;  // false: behind a camera, or rays (nearly) parallel
};

// Linear (DLT on undistorted normalized coordinates) then Gauss-Newton on the
// reprojection error through the full camera model. Two or more views.
TriangulatedPoint triangulate(const std::vector<View>& views, const std::vector<Eigen::Vector2d>& pixels, double pixel_sigma);

// Many points at once, with Ceres: each point's observations (view index, pixel)
// in a structure-only bundle adjustment (camera poses fixed: they come from the
// calibrated kinematics). Covariance per point as above.
struct Track {
  std::vector<int> views;
  std::vector<Eigen::Vector2d> pixels;
};
// `residual_sigma`, when given, receives the a-posteriori pixel noise
// sqrt(sum r^2 / (2 observations - 3 points)) over the points whose
// reprojection RMS is within 3 pixel_sigma: when it exceeds pixel_sigma, the
// camera poses are less accurate than the pixels, and covariances should be
// scaled by (residual_sigma / pixel_sigma)^2.
std::vector<TriangulatedPoint> bundle_adjust_points(const std::vector<View>& views, const std::vector<Track>& tracks,
                                                    double pixel_sigma, double* residual_sigma = nullptr);

// The 3D point an operator means by a pixel: the local surface of the
// triangulated points nearest to it in the image (those at the nearest one's
// depth, within 2 x radius pixels; a plane fitted by least squares, then
// without points beyond 3 x RMS), intersected with the pixel's ray. nullopt
// with the reason ("no depth there: ...") when fewer than 4 points support it.
struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing away from the camera
  int support = 0;                                    // points in the fit
  double rms = 0;                                     // their distance to the plane
};
std::optional<SurfacePoint> surface_point_at_pixel(const std::vector<Eigen::Vector2d>& pixels,
                                                   const std::vector<Eigen::Vector3d>& points, const Eigen::Vector2d& pick,
                                                   const View& view, double radius, std::string* why);

// Covariance a base-frame point inherits from the camera mount's uncertainty:
// J C J^T, where C is the covariance of A_C's (rotation vector, translation)
// and J moves the point with A_C (the tool pose held fixed).
Eigen::Matrix3d mount_covariance(const Eigen::Isometry3d& base_from_tool, const Eigen::Isometry3d& tool_from_camera,
                                 const Eigen::Matrix<double, 6, 6>& mount, const Eigen::Vector3d& point);

}  // namespace kinegen::vision
