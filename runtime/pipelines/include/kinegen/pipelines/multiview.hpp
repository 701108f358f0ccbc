// Points of a stereo pair refined over further arm poses: the pair's matched
// left keypoints are tracked into each further image by matching against the
// pair's left features with the epipolar geometry the kinematics predict, and
// every track is bundle-adjusted (camera poses fixed: they come from the arm).
// Shared by the demo and any workflow that moves the arm to see a point better.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/correspondence.hpp"
#include "kinegen/vision/triangulation.hpp"

namespace kinegen::pipelines {

// One stereo match of the pair: its left keypoint index and both pixels.
struct PairObservation {
  int left_keypoint = 0;
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero(), right_px = Eigen::Vector2d::Zero();
};

// A further image and the view it was taken from (base frame).
struct FurtherImage {
  vision::View view;
  cv::Mat image;
};

struct MultiViewPoints {
  std::vector<vision::Track> tracks;              // per pair observation: view indices (0, 1 = the pair) and pixels
  std::vector<vision::TriangulatedPoint> points;  // bundle-adjusted, covariances scaled to the residuals
  double residual_sigma = 0;                      // pixel noise the residuals show
};

// `pair` holds the views of the pair (left, right); `match` the calibrated
// epipolar matching options of the pair (its second camera and pose are
// replaced per further image). An image that sees too little to match is skipped.
MultiViewPoints refine_over_views(const std::vector<vision::View>& pair, const vision::Features& left_features,
                                  cv::Size left_size, const std::vector<PairObservation>& observations,
                                  const std::vector<FurtherImage>& further, const vision::MatchOptions& match, double pixel_sigma);

// The uncertainty every view shares and the residuals cannot show: the camera
// mount's (A_C covariance, 6 x 6) and the principal point's (a shift turns
// every ray by shift / focal, like a rotation of the camera about its x and y
// axes), added to a base-frame point's covariance at the given tool pose.
Eigen::Matrix3d shared_view_covariance(const Eigen::Isometry3d& base_from_tool, const vision::StereoRig& rig,
                                       const Eigen::Matrix<double, 6, 6>& mount, const Eigen::Vector4d& intrinsics_sigma,
                                       const Eigen::Vector3d& point);

}  // namespace kinegen::pipelines
