// Correspondence as the seed describes it (sections 4.8.1-4.8.3): SIFT
// keypoints, nearest-neighbour matching with Lowe's ratio test, a Hough
// transform over each match's similarity transform (Lowe 2004, section 7.3),
// then RANSAC verification with the geometric model that fits the case.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinegen/vision/camera.hpp"

namespace kinegen::vision {

// Raised for inputs correspondence cannot work with (empty image, no
// features, too few matches); what() says which and why.
class VisionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Features {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // CV_32F, one SIFT descriptor per row
};

// SIFT (cv::SIFT, Lowe's parameters). `max_features` 0 keeps all.
Features detect_sift(const cv::Mat& image, int max_features = 0);

struct HoughOptions {
  double orientation_bin_deg = 30;      // Lowe: 30 degrees
  double scale_bin_factor = 2;          // Lowe: a factor of 2
  double location_bin_fraction = 0.25;  // Lowe: 0.25 of the (model) image size times the predicted scale
  int min_votes = 3;                    // clusters of at least 3
};

enum class MatchModel { Epipolar, Fundamental, Homography, Affine };
const char* to_string(MatchModel model);
std::optional<MatchModel> match_model_from_string(const std::string& word);  // nothing for another word

struct MatchOptions {
  double ratio = 0.8;  // Lowe's ratio test
  HoughOptions hough;
  MatchModel model = MatchModel::Fundamental;
  // Inlier threshold (pixels): distance to the epipolar line (epipolar,
  // fundamental) or transfer error (homography, affine).
  double threshold_px = 1.5;
  int min_inliers = 8;
  // Epipolar model: the two calibrated cameras and the second camera's pose
  // relative to the first (x2 = second_from_first x1).
  std::optional<Camera> first_camera, second_camera;
  std::optional<Eigen::Isometry3d> second_from_first;
};

struct PointMatch {
  int first, second;  // keypoint indices
  Eigen::Vector2d first_px, second_px;
};

struct MatchResult {
  std::size_t keypoints_first = 0, keypoints_second = 0;
  std::size_t tentative = 0;  // after the ratio test
  std::size_t clustered = 0;  // in Hough clusters of at least min_votes
  std::size_t clusters = 0;
  MatchModel model = MatchModel::Fundamental;
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Zero();  // F, E-derived F, H, or [A; 0 0 1]
  std::vector<PointMatch> inliers;
  double rms_error_px = 0;  // of the inliers under the model
};

// Ratio-test matches of two feature sets (brute force, L2) that are also
// mutual nearest neighbours.
std::vector<cv::DMatch> ratio_matches(const Features& first, const Features& second, double ratio);

// Hough clustering: returns, for each cluster with at least min_votes matches,
// the indices into `matches`. Each match votes for the 2 nearest bins in each
// of the 4 dimensions (16 bins).
std::vector<std::vector<int>> hough_clusters(const std::vector<cv::KeyPoint>& first, const std::vector<cv::KeyPoint>& second,
                                             const std::vector<cv::DMatch>& matches, cv::Size first_size,
                                             const HoughOptions& options);

// The whole chain on precomputed features. Throws VisionError when fewer than
// min_inliers survive.
MatchResult match_features(const Features& first, const Features& second, cv::Size first_size, const MatchOptions& options);
// From images (detects SIFT first). Throws VisionError on empty images or too few features.
MatchResult match_images(const cv::Mat& first, const cv::Mat& second, const MatchOptions& options);

// Both images side by side with numbered match lines (the seed's Figure 34).
cv::Mat draw_matches(const cv::Mat& first, const cv::Mat& second, const std::vector<PointMatch>& matches, int max_lines = 60);
// Keypoints with scale and orientation (the seed's Figure 33).
cv::Mat draw_keypoints(const cv::Mat& image, const std::vector<cv::KeyPoint>& keypoints);

// Fundamental matrix of two calibrated cameras (pixels of the undistorted images).
Eigen::Matrix3d fundamental_from_pose(const Camera& first, const Camera& second, const Eigen::Isometry3d& second_from_first);

}  // namespace kinegen::vision
