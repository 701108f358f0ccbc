// Image files read for the vision algorithms, checked against the limits
// (docs/limits.md) before they are decoded.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "kinegen/vision/camera.hpp"
#include "kinegen/vision/camera_calibration.hpp"

namespace kinegen::vision {

// A colour image of at least 16x16 pixels: a regular file within the byte limit,
// a PNG or JPEG header within the pixel limits (checked before decoding), then
// decoded within them, and of the size `camera` was calibrated for when one is
// given. std::invalid_argument naming the file and the cause otherwise.
cv::Mat read_image(const std::string& path, const Camera* camera = nullptr);

// The board in each image pair of a stereo calibration (calibrate_stereo's
// input): the corners found in the left and the right image of each pair (none
// where find_board finds no board), and the images' sizes. Every pair must
// have the first pair's sizes (std::invalid_argument naming the file otherwise).
struct StereoBoardViews {
  std::vector<std::optional<std::vector<Eigen::Vector2d>>> left, right;
  cv::Size left_size, right_size;
};
StereoBoardViews find_board_pairs(const Board& board, const std::vector<std::string>& left_files,
                                  const std::vector<std::string>& right_files);

}  // namespace kinegen::vision
