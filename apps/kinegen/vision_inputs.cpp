#include "vision_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>
#include <stdexcept>

#include "arguments.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/core/limits.hpp"

namespace kinegen::cli {

namespace kv = kinegen::vision;

void match_images(const std::string& images, const std::string& right_images, const std::string& poses, std::size_t count,
                  std::vector<std::string>& left, std::vector<std::string>& right) {
  left = sorted_glob(images);
  right = right_images.empty() ? std::vector<std::string>{} : sorted_glob(right_images);
  if (left.size() != count) {
    throw UsageError(fmt::format("--images matches {} files but {} has {} configurations: one per image, in sorted file order",
                                 left.size(), poses, count));
  }
  if (!right_images.empty() && right.size() != left.size()) {
    throw UsageError(fmt::format("--right-images matches {} files, --images {}: one right image per left one", right.size(), left.size()));
  }
}

std::vector<pipelines::ArmCameraPose> board_poses(const std::vector<Eigen::VectorXd>& qs, const std::vector<std::string>& left,
                                                  const std::vector<std::string>& right, const kv::StereoRig& rig, const kv::Board& board) {
  std::vector<pipelines::ArmCameraPose> poses;
  for (std::size_t k = 0; k < qs.size(); ++k) {
    pipelines::ArmCameraPose p{qs[k], kv::find_board(read_image(left[k], &rig.left), board), std::nullopt};
    if (!right.empty()) p.right = kv::find_board(read_image(right[k], &rig.right), board);
    poses.push_back(p);
  }
  return poses;
}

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

cv::Mat read_image(const std::string& path, const vision::Camera* camera) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::invalid_argument(fmt::format("{}: no such image", path));
  if (const std::string problem = input_file_problem(path, "image file"); !problem.empty()) {
    throw std::invalid_argument(fmt::format("{}: {}", path, problem));
  }
  if (std::filesystem::file_size(path, ec) > limits::kMaxImageFileBytes) {
    throw std::invalid_argument(fmt::format("{}: larger than {} MiB, the limit for an image file", path, limits::kMaxImageFileBytes >> 20));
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
    throw std::invalid_argument(fmt::format("{}: {}x{} pixels is too small to find features in (at least 16x16)", path,
                                            image.cols, image.rows));
  }
  if (camera) vision::check_image_size(*camera, image, path);
  return image;
}

vision::StereoRig read_rig(const std::string& path, const ChainModel& model) {
  return vision::in_length_unit(vision::read_camera_file(path), to_string(model.length_unit));
}

}  // namespace kinegen::cli
