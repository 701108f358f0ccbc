#include "vision_inputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <vector>
#include <opencv2/core/utility.hpp>
#include <regex>
#include <stdexcept>

#include "arguments.hpp"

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
    throw UsageError(
        fmt::format("--right-images matches {} files, --images {}: one right image per left one", right.size(), left.size()));
  }
}

std::vector<std::string> boards_missing(const std::vector<pipelines::ArmCameraPose>& poses,
                                        const std::vector<std::string>& images, const std::string& board) {
  std::vector<std::string> missing;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!poses[k].left) missing.push_back(images[k]);
  }
  if (missing.size() == poses.size()) {
    throw UsageError(
        fmt::format("the {} board (inner corners) was found in none of the {} images: is --board right?", board, poses.size()));
  }
  return missing;
}

kv::Board parse_board(const std::string& board_text, double square) {
  static const std::regex shape("([0-9]{1,3})x([0-9]{1,3})");
  std::smatch m;
  kv::Board board;
  if (!std::regex_match(board_text, m, shape)) {
    throw UsageError(fmt::format("--board: '{}' is not COLSxROWS (inner corners, e.g. 9x6)", board_text));
  }
  board.inner_cols = std::stoi(m[1]);
  board.inner_rows = std::stoi(m[2]);
  if (board.inner_cols < 2 || board.inner_rows < 2) {
    throw UsageError(fmt::format("--board: '{}' is not COLSxROWS with at least 2x2 inner corners", board_text));
  }
  if (!(square > 0) || !std::isfinite(square)) throw UsageError("--square must be a positive number");
  board.square = square;
  return board;
}

vision::StereoRig read_rig(const std::string& path, const ChainModel& model) {
  return vision::in_length_unit(vision::read_camera_file(path), to_string(model.length_unit));
}

void write_camera_mount(vision::StereoRig rig, const Eigen::Isometry3d& tool_from_left, const std::string& cameras,
                        const std::string& out) {
  const std::string file_unit = vision::read_camera_file(cameras).length_unit;
  rig.has_tool_from_left = true;
  rig.tool_from_left = tool_from_left;
  vision::write_camera_file(out, vision::in_length_unit(rig, file_unit));
}

}  // namespace kinegen::cli
