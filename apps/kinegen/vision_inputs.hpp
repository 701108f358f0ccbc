// The vision commands' inputs: board shapes and images, checked against the
// limits (docs/limits.md) with a message naming the option or file.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "kinegen/vision/camera_calibration.hpp"

namespace kinegen::cli {

// --board COLSxROWS (inner corners) and --square (length unit); std::invalid_argument otherwise.
vision::Board parse_board(const std::string& board_text, double square);

// A colour image of at least 16x16 pixels within the size limits; std::invalid_argument otherwise.
cv::Mat read_image(const std::string& path);

}  // namespace kinegen::cli
