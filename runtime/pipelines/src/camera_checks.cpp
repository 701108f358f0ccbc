// Checks of a camera campaign's inputs and the likely cause of a fit far
// outside its noise model (camera_checks.hpp).
#include "camera_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "kinegen/vision/correspondence.hpp"

namespace kinegen::pipelines::detail {

namespace kv = kinegen::vision;

namespace {

std::string vector_text(const Eigen::Vector3d& v) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", v.x(), v.y(), v.z()); }

double rms_difference(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sum / static_cast<double>(std::max<std::size_t>(a.size(), 1)));
}

// Where the rig puts the left camera's board corners in the right image (the left camera's PnP pose of the board).
std::vector<Eigen::Vector2d> right_corners_predicted(const kv::StereoRig& rig, const kv::Board& board,
                                                     const std::vector<Eigen::Vector2d>& left) {
  const Eigen::Isometry3d right_from_board = rig.right_from_left * kv::camera_from_board(rig.left, board, left);
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector3d& p : board.corners()) out.push_back(kv::project(rig.right, Eigen::Vector3d(right_from_board * p)));
  return out;
}

}  // namespace

void check_rig_scale(const ChainModel& model, const kv::StereoRig& rig) {
  const double reach = model.reach();
  if (!(rig.baseline() > reach)) return;
  const char* unit = to_string(model.length_unit);
  throw std::invalid_argument(fmt::format(
      "the camera file's baseline is {:.4g} {}, longer than the arm's reach ({:.4g} {}): a stereo pair on the tool is smaller "
      "than the arm{}",
      rig.baseline(), unit, reach, unit,
      rig.baseline() / 1e3 < reach ? "; the camera file's lengths look 1000 times too large for the unit it states (mm values "
                                     "under `length: m`?)"
                                   : ""));
}

void check_distinct_stereo_corners(const kv::StereoRig& rig, const kv::Board& board, const std::vector<ArmCameraPose>& poses,
                                   double pixel_sigma) {
  int pairs = 0, alike = 0;
  std::string shift;  // what the rig predicts instead, at the first such pose
  for (const ArmCameraPose& p : poses) {
    if (!p.left || !p.right) continue;
    ++pairs;
    if (rms_difference(*p.left, *p.right) >= pixel_sigma || alike++ > 0) continue;
    try {
      shift = fmt::format(", where the camera file's baseline of {:.4g} {} would shift them by {:.3g} px", rig.baseline(),
                          rig.length_unit, rms_difference(*p.left, right_corners_predicted(rig, board, *p.left)));
    } catch (const kv::VisionError&) {
    }
  }
  if (pairs == 0 || 2 * alike <= pairs) return;
  throw std::invalid_argument(
      fmt::format("the right images look identical to the left ones: at {} of {} poses their board corners "
                  "agree within {:.3g} px (the detector's noise){}: are the right images the right "
                  "camera's?",
                  alike, pairs, pixel_sigma, shift));
}

void check_distinct_stereo_images(const std::vector<ArmImages>& poses) {
  std::size_t alike = 0;
  for (const ArmImages& p : poses) {
    if (p.left.empty() || p.right.empty() || p.left.size() != p.right.size() || p.left.type() != p.right.type()) continue;
    const double mean = cv::norm(p.left, p.right, cv::NORM_L1) / (static_cast<double>(p.left.total()) * p.left.channels());
    alike += mean < 0.5;
  }
  if (2 * alike <= poses.size()) return;
  throw std::invalid_argument(
      fmt::format("the right images look identical to the left ones: at {} of {} poses the two images "
                  "differ by less than half a grey level on average (less than any sensor's noise): are "
                  "the right images the right camera's?",
                  alike, poses.size()));
}

namespace {

// A fit with corrected inputs, when it is within its noise model.
std::optional<CameraArmCalibration> fit_within_noise(const Robot& robot, const CameraViews& views,
                                                     const CalibrationOptions& options) {
  try {
    CameraArmCalibration c = calibrate_with_cameras(robot, views, options);
    if (!c.fit_check.far_outside) return c;
  } catch (const std::invalid_argument&) {
  }
  return std::nullopt;
}

// The right camera from the left one as the images show it: the median of every pose's two PnP poses of the board.
std::optional<Eigen::Vector3d> seen_baseline(const kv::StereoRig& rig, const kv::Board& board,
                                             const std::vector<ArmCameraPose>& poses) {
  std::vector<double> x, y, z;
  for (const ArmCameraPose& p : poses) {
    if (!p.left || !p.right) continue;
    Eigen::Isometry3d seen;
    try {
      seen = kv::camera_from_board(rig.right, board, *p.right) * kv::camera_from_board(rig.left, board, *p.left).inverse();
    } catch (const kv::VisionError&) {
      continue;  // a pose PnP cannot solve tells nothing here
    }
    x.push_back(seen.translation().x()), y.push_back(seen.translation().y()), z.push_back(seen.translation().z());
  }
  if (x.empty()) return std::nullopt;
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return Eigen::Vector3d(median(x), median(y), median(z));
}

// The camera file's lengths in another unit, or the two cameras' images swapped: a fit with the rig corrected.
std::string rig_cause(const Robot& robot, const kv::StereoRig& rig, const kv::Board& board,
                      const std::vector<ArmCameraPose>& poses, const CameraViews& views, const CalibrationOptions& options) {
  const std::optional<Eigen::Vector3d> seen = seen_baseline(rig, board, poses);
  if (!seen) return "";
  const char* unit = to_string(robot.model().length_unit);
  const Eigen::Vector3d file = rig.right_from_left.translation(), swapped = rig.right_from_left.inverse().translation();
  const double ratio = seen->norm() / file.norm();
  CameraViews corrected = views;
  kv::StereoRig fixed = rig;
  std::string cause;
  if (std::abs(std::log10(ratio)) > 1.5) {  // nearer a factor 1000 than 1
    fixed.right_from_left.translation() *= ratio < 1 ? 1e-3 : 1e3;
    cause = fmt::format(
        "the camera file's lengths look 1000 times too {} for the unit it states ({} values under `length: {}`?): "
        "its baseline is {:.4g} {}, the images show {:.4g}",
        ratio < 1 ? "large" : "small", ratio < 1 ? "mm" : "m", ratio < 1 ? "m" : "mm", file.norm(), unit, seen->norm());
  } else if ((*seen - swapped).norm() < (*seen - file).norm()) {
    fixed.left = rig.right, fixed.right = rig.left, fixed.right_from_left = rig.right_from_left.inverse();
    cause = fmt::format(
        "the left and right images look swapped: the images show the right camera at {} {} from the left one, "
        "the camera file at {}",
        vector_text(*seen), unit, vector_text(file));
  } else {
    return "";
  }
  corrected.cameras = rig_cameras(fixed);
  return fit_within_noise(robot, corrected, options) ? cause : "";
}

// The corner each touch's tool point is nearest, on a fit of the cameras alone (the touches left out).
std::optional<std::vector<int>> nearest_corners(const Robot& robot, const CameraViews& views, const CalibrationOptions& options) {
  CameraViews alone = views;
  alone.touches.clear();
  const std::optional<CameraArmCalibration> c = fit_within_noise(robot, alone, options);
  if (!c) return std::nullopt;
  std::vector<int> out;
  for (const TargetTouch& t : views.touches) {
    const Eigen::Vector3d p = c->world_from_target.inverse() * robot.fk_errors(t.q, c->arm.errors).translation();
    int best = 0;
    for (std::size_t i = 1; i < views.target.size(); ++i) {
      if ((views.target[i] - p).norm() < (views.target[best] - p).norm()) best = static_cast<int>(i);
    }
    out.push_back(best);
  }
  return out;
}

// This board's index of corner k of another numbering of its corners: counted from the other end, or
// the rows x cols board's corner k (its rows are this board's columns) under each of the four ways it lies on the grid.
int turned(int k, int cols, int rows) { return (rows - 1 - k / cols) * cols + (cols - 1 - k % cols); }  // from the other end
// The rows x cols board's corner k (its rows are this board's columns), under each of the four ways it lies on this grid.
int transposed(int k, int cols, int rows, int way) {
  const int r = k / rows, c = k % rows;  // in the other board: `rows` columns, `cols` rows
  const int row = way & 1 ? rows - 1 - c : c, col = way & 2 ? cols - 1 - r : r;
  return row * cols + col;
}

// What the touches' labels and the corners they were at say, in words.
std::string relabel_text(const std::vector<TargetTouch>& touches, const std::vector<int>& at, const vision::Board& board) {
  std::map<int, std::set<int>> seen;  // label -> corners its touches were at
  for (std::size_t k = 0; k < touches.size(); ++k) seen[touches[k].point].insert(at[k]);
  const int cols = board.inner_cols, rows = board.inner_rows;
  auto all_match = [&](auto numbering) {
    for (std::size_t k = 0; k < touches.size(); ++k) {
      if (numbering(touches[k].point) != at[k]) return false;
    }
    return true;
  };
  std::vector<std::pair<int, int>> moved;
  for (const auto& [label, corners] : seen) {
    if (corners.size() == 1 && *corners.begin() != label) moved.emplace_back(label, *corners.begin());
  }
  if (moved.size() == 2 && moved[0].first == moved[1].second && moved[1].first == moved[0].second) {
    return fmt::format(
        "touch corners {} and {} look swapped: the touches that name corner {} were at corner {}, and the other way "
        "round",
        moved[0].first, moved[0].second, moved[0].first, moved[0].second);
  }
  for (int way = 0; way < 4 && cols != rows; ++way) {
    if (all_match([&](int k) { return transposed(k, cols, rows, way); })) {
      return fmt::format(
          "the touches name the corners of a {}x{} board, where the board is given as {}x{} (inner corners, columns "
          "x rows, as the images show them)",
          rows, cols, cols, rows);
    }
  }
  if (all_match([&](int k) { return turned(k, cols, rows); })) {
    return fmt::format("the touches count the corners from the board's other end (their corner 0 is corner {})", cols * rows - 1);
  }
  std::string list;
  for (std::size_t k = 0; k < touches.size() && list.size() < 400; ++k) {
    if (touches[k].point != at[k])
      list +=
          fmt::format("{}touch {} names corner {} but was at corner {}", list.empty() ? "" : ", ", k + 1, touches[k].point, at[k]);
  }
  return "the touches name other corners than the tool was at: " + list;
}

// Touches that name other corners than the tool was at: relabelled by the nearest corner of a fit of the
// cameras alone, confirmed by a fit with the relabelled touches.
std::string touch_cause(const Robot& robot, const vision::Board& board, const CameraViews& views,
                        const CalibrationOptions& options) {
  if (views.touches.empty()) return "";
  const std::optional<std::vector<int>> at = nearest_corners(robot, views, options);
  if (!at) return "";
  CameraViews relabelled = views;
  bool changed = false;
  for (std::size_t k = 0; k < at->size(); ++k)
    changed |= relabelled.touches[k].point != (*at)[k], relabelled.touches[k].point = (*at)[k];
  if (!changed) {
    return "the cameras alone fit within their noise, and each touch is nearest the corner it names: is the touches' play "
           "larger than declared?";
  }
  return fit_within_noise(robot, relabelled, options) ? relabel_text(views.touches, *at, board) : "";
}

}  // namespace

std::string likely_cause(const Robot& robot, const kv::StereoRig& rig, const kv::Board& board,
                         const std::vector<ArmCameraPose>& poses, const CameraViews& views, const CalibrationOptions& options) {
  if (std::string cause = rig_cause(robot, rig, board, poses, views, options); !cause.empty()) return cause;
  if (std::string cause = touch_cause(robot, board, views, options); !cause.empty()) return cause;
  return "none found: check that the poses give each image's joint values in sorted file order, that the camera file is this "
         "rig's, and the board's size and square";
}

}  // namespace kinegen::pipelines::detail
