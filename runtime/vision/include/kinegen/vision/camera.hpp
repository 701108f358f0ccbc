// Pinhole cameras with OpenCV's distortion model, the stereo rig on the end
// effector, and the camera file that stores them (docs/vision.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "kinegen/core/file_error.hpp"

namespace kinegen::vision {

// One camera: image size, intrinsics and distortion (k1, k2, p1, p2, k3), the
// model of cv::calibrateCamera. Pixels are (u, v) with (0, 0) the centre of the
// top-left pixel, as in OpenCV.
struct Camera {
  cv::Size size{0, 0};
  double fx = 0, fy = 0, cx = 0, cy = 0;
  Eigen::Matrix<double, 5, 1> distortion = Eigen::Matrix<double, 5, 1>::Zero();

  cv::Matx33d camera_matrix() const { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }
  cv::Mat distortion_mat() const;
  static Camera from_opencv(cv::Size size, const cv::Mat& camera_matrix, const cv::Mat& distortion);
};

// Projection of a point in the camera frame (z forward) to a pixel. Templated so
// Ceres Jets differentiate it.
template <typename T>
Eigen::Matrix<T, 2, 1> project(const Camera& c, const Eigen::Matrix<T, 3, 1>& p) {
  const T x = p(0) / p(2), y = p(1) / p(2);
  const T r2 = x * x + y * y;
  const auto& k = c.distortion;
  const T radial = T(1) + r2 * (T(k(0)) + r2 * (T(k(1)) + r2 * T(k(4))));
  const T xd = x * radial + T(2 * k(2)) * x * y + T(k(3)) * (r2 + T(2) * x * x);
  const T yd = y * radial + T(k(2)) * (r2 + T(2) * y * y) + T(2 * k(3)) * x * y;
  return {T(c.fx) * xd + T(c.cx), T(c.fy) * yd + T(c.cy)};
}

// Normalized undistorted coordinates (x/z, y/z) of pixels (iterative inverse of
// the distortion, converged to 1e-12).
std::vector<Eigen::Vector2d> normalized(const Camera& c, const std::vector<Eigen::Vector2d>& pixels);

// The two cameras on the end effector. right_from_left maps left-camera
// coordinates to right-camera coordinates; tool_from_left is A_C of the seed
// (the left camera in the tool frame), known only after hand-eye calibration.
struct StereoRig {
  Camera left, right;
  Eigen::Isometry3d right_from_left = Eigen::Isometry3d::Identity();
  bool has_tool_from_left = false;
  Eigen::Isometry3d tool_from_left = Eigen::Isometry3d::Identity();
  std::string length_unit = "mm";

  double baseline() const { return right_from_left.translation().norm(); }
};

// The rig with its lengths (baseline, A_C translation) in `unit` ("mm" or "m"):
// a camera file meets a robot in the robot's length unit.
StereoRig in_length_unit(StereoRig rig, const std::string& unit);

// std::invalid_argument unless `image` has the size the camera was calibrated
// for (`what` names the image, e.g. its file).
void check_image_size(const Camera& camera, const cv::Mat& image, const std::string& what);

// A camera file that cannot be used: what() reads "FILE:LINE:COLUMN: key: reason".
class CameraFileError : public FileError {
 public:
  using FileError::FileError;
};

// YAML camera file (docs/vision.md). Throws CameraFileError.
StereoRig read_camera_file(const std::string& path);
// Writes atomically (temporary file, then rename).
void write_camera_file(const std::string& path, const StereoRig& rig);

// Isometry <-> OpenCV rotation/translation.
Eigen::Isometry3d isometry_from_opencv(const cv::Mat& rotation, const cv::Mat& translation);

}  // namespace kinegen::vision
