#include "vision_inputs.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <stdexcept>

#include "kinegen/core/limits.hpp"

namespace kinegen::cli {

namespace kv = kinegen::vision;

kv::Board parse_board(const std::string& board_text, double square) {
  static const std::regex shape("([0-9]{1,3})x([0-9]{1,3})");
  std::smatch m;
  kv::Board board;
  if (!std::regex_match(board_text, m, shape)) {
    throw std::invalid_argument(fmt::format("--board: '{}' is not COLSxROWS (inner corners, e.g. 9x6)", board_text));
  }
  board.inner_cols = std::stoi(m[1]);
  board.inner_rows = std::stoi(m[2]);
  if (board.inner_cols < 2 || board.inner_rows < 2) {
    throw std::invalid_argument(fmt::format("--board: '{}' is not COLSxROWS with at least 2x2 inner corners", board_text));
  }
  if (!(square > 0) || !std::isfinite(square)) throw std::invalid_argument("--square must be a positive number");
  board.square = square;
  return board;
}

cv::Mat read_image(const std::string& path) {
  // OpenCV refuses to decode images above these sizes (read once, at the first imread).
  static const bool limited = [] {
    setenv("OPENCV_IO_MAX_IMAGE_PIXELS", std::to_string(static_cast<long long>(limits::kMaxImagePixels)).c_str(), 0);
    setenv("OPENCV_IO_MAX_IMAGE_WIDTH", std::to_string(limits::kMaxImageSide).c_str(), 0);
    setenv("OPENCV_IO_MAX_IMAGE_HEIGHT", std::to_string(limits::kMaxImageSide).c_str(), 0);
    return true;
  }();
  (void)limited;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::invalid_argument(fmt::format("{}: no such image", path));
  if (!std::filesystem::is_regular_file(path, ec)) throw std::invalid_argument(fmt::format("{}: not a regular file", path));
  if (std::filesystem::file_size(path, ec) > limits::kMaxImageFileBytes) {
    throw std::invalid_argument(fmt::format("{}: larger than {} MiB, the limit for an image file", path, limits::kMaxImageFileBytes >> 20));
  }
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) {
    throw std::invalid_argument(fmt::format("{}: not a readable image (corrupt, not an image, or above the limit of {} "
                                            "megapixels or {} pixels a side)",
                                            path, limits::kMaxImagePixels / 1e6, limits::kMaxImageSide));
  }
  if (image.cols < 16 || image.rows < 16) {
    throw std::invalid_argument(fmt::format("{}: {}x{} pixels is too small to find features in (at least 16x16)", path,
                                            image.cols, image.rows));
  }
  return image;
}

}  // namespace kinegen::cli
