// Image files, checked before decoding (vision/image_file.hpp).
#include "kinegen/vision/image_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "kinegen/core/file_error.hpp"
#include "kinegen/core/limits.hpp"

namespace kinegen::vision {

namespace {

// Width and height from a PNG or JPEG header without decoding (OpenCV reads
// its own pixel limit once, when the library loads, so it cannot be lowered
// from here); nullopt for other formats, which only the byte limit bounds.
std::optional<std::pair<long, long>> header_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> b(1 << 16);
  in.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(b.size()));
  b.resize(static_cast<std::size_t>(in.gcount()));
  auto be16 = [&](std::size_t i) { return static_cast<long>(b[i]) << 8 | b[i + 1]; };
  if (b.size() >= 24 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') {
    return std::make_pair(be16(16) << 16 | be16(18), be16(20) << 16 | be16(22));
  }
  if (b.size() < 4 || b[0] != 0xFF || b[1] != 0xD8) return std::nullopt;
  for (std::size_t i = 2; i + 9 < b.size();) {
    if (b[i] != 0xFF) return std::nullopt;
    const unsigned char marker = b[i + 1];
    const bool frame = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (frame) return std::make_pair(be16(i + 7), be16(i + 5));
    i += 2 + static_cast<std::size_t>(be16(i + 2));
  }
  return std::nullopt;
}

}  // namespace

cv::Mat read_image(const std::string& path, const Camera* camera) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::invalid_argument(fmt::format("{}: no such image", path));
  if (const std::string problem = input_file_problem(path, "image file"); !problem.empty()) {
    throw std::invalid_argument(fmt::format("{}: {}", path, problem));
  }
  if (std::filesystem::file_size(path, ec) > limits::kMaxImageFileBytes) {
    throw std::invalid_argument(
        fmt::format("{}: larger than {} MiB, the limit for an image file", path, limits::kMaxImageFileBytes >> 20));
  }
  if (const auto size = header_size(path)) {
    const auto [width, height] = *size;
    if (width > limits::kMaxImageSide || height > limits::kMaxImageSide ||
        static_cast<double>(width) * static_cast<double>(height) > limits::kMaxImagePixels) {
      throw std::invalid_argument(fmt::format("{}: {}x{} pixels is above the limit of {} megapixels and {} pixels a side", path,
                                              width, height, limits::kMaxImagePixels / 1e6, limits::kMaxImageSide));
    }
  }
  cv::Mat image;
  try {
    image = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) {
    throw std::invalid_argument(fmt::format("{}: not a readable image (empty, corrupt or not an image)", path));
  }
  if (static_cast<double>(image.cols) * image.rows > limits::kMaxImagePixels) {
    throw std::invalid_argument(fmt::format("{}: {}x{} pixels is above the limit of {} megapixels", path, image.cols, image.rows,
                                            limits::kMaxImagePixels / 1e6));
  }
  if (image.cols < 16 || image.rows < 16) {
    throw std::invalid_argument(
        fmt::format("{}: {}x{} pixels is too small to find features in (at least 16x16)", path, image.cols, image.rows));
  }
  if (camera) check_image_size(*camera, image, path);
  return image;
}

StereoBoardViews find_board_pairs(const Board& board, const std::vector<std::string>& left_files,
                                  const std::vector<std::string>& right_files) {
  StereoBoardViews views;
  for (std::size_t i = 0; i < left_files.size() && i < right_files.size(); ++i) {
    const cv::Mat a = read_image(left_files[i]), b = read_image(right_files[i]);
    if (i > 0 && (a.size() != views.left_size || b.size() != views.right_size)) {
      throw std::invalid_argument(fmt::format("{}: image size differs from the first pair's",
                                              a.size() != views.left_size ? left_files[i] : right_files[i]));
    }
    views.left_size = a.size();
    views.right_size = b.size();
    views.left.push_back(find_board(a, board));
    views.right.push_back(find_board(b, board));
  }
  return views;
}

}  // namespace kinegen::vision
