#include "kinegen/pipelines/arm_cameras.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

#include "camera_checks.hpp"
#include "kinegen/io/point_file.hpp"
#include "kinegen/vision/image_file.hpp"

namespace kinegen::pipelines {

namespace kv = kinegen::vision;

namespace {

// A camera of the rig as a projection of points in the left camera's frame.
ViewCamera view_camera(const kv::Camera& camera, const Eigen::Isometry3d& from_left) {
  CameraProjection project = [camera, from_left](const Eigen::Vector3d& p_left) {
    const Eigen::Vector3d p = from_left * p_left;
    if (p.z() <= 0) return Eigen::Vector2d(Eigen::Vector2d::Constant(NAN));
    return kv::project(camera, p);
  };
  return {project, static_cast<double>(camera.size.width), static_cast<double>(camera.size.height)};
}

}  // namespace

std::vector<ArmCameraPose> board_poses(const std::vector<Eigen::VectorXd>& qs, const std::vector<std::string>& left,
                                       const std::vector<std::string>& right, const kv::StereoRig& rig, const kv::Board& board) {
  std::vector<ArmCameraPose> poses;
  for (std::size_t k = 0; k < qs.size(); ++k) {
    ArmCameraPose p{qs[k], kv::find_board(kv::read_image(left[k], &rig.left), board), std::nullopt};
    if (!right.empty()) p.right = kv::find_board(kv::read_image(right[k], &rig.right), board);
    poses.push_back(p);
  }
  return poses;
}

std::vector<ArmImages> read_arm_images(const std::vector<Eigen::VectorXd>& qs, const std::vector<std::string>& left,
                                       const std::vector<std::string>& right, const kv::StereoRig& rig) {
  auto grey = [](const cv::Mat& image) {
    cv::Mat g;
    if (image.channels() == 1) return image;
    cv::cvtColor(image, g, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    return g;
  };
  std::vector<ArmImages> poses;
  for (std::size_t k = 0; k < qs.size(); ++k) {
    poses.push_back({qs[k], grey(kv::read_image(left[k], &rig.left)), grey(kv::read_image(right[k], &rig.right))});
  }
  return poses;
}

std::vector<TargetTouch> read_board_touches(const std::string& path, const ChainModel& model, const kv::Board& board) {
  if (path.empty()) return {};
  std::vector<TargetTouch> out;
  for (const CornerTouch& t : read_corner_touches(path, model, board.inner_cols * board.inner_rows))
    out.push_back({t.q, t.corner});
  return out;
}

HandEyeViews hand_eye_views(const Robot& robot, const Eigen::VectorXd& eps, const std::vector<Eigen::VectorXd>& qs,
                            const std::vector<std::string>& images, const kv::Camera& camera, const kv::Board& board) {
  HandEyeViews views;
  for (std::size_t i = 0; i < images.size() && i < qs.size(); ++i) {
    const auto found = kv::find_board(kv::read_image(images[i], &camera), board);
    views.found.push_back(found.has_value());
    if (!found) continue;
    views.tools.push_back(robot.fk_errors(qs[i], eps));
    views.corners.push_back(*found);
  }
  return views;
}

std::vector<ViewCamera> rig_cameras(const kv::StereoRig& rig) {
  return {view_camera(rig.left, Eigen::Isometry3d::Identity()), view_camera(rig.right, rig.right_from_left)};
}

namespace {

TargetView view_of(const Eigen::VectorXd& q, int camera, const std::vector<Eigen::Vector2d>& corners) {
  TargetView v{q, camera, {}, corners};
  for (std::size_t i = 0; i < corners.size(); ++i) v.points.push_back(static_cast<int>(i));
  return v;
}

}  // namespace

std::string board_scale_problem(const ChainModel& model, const kv::Camera& left, const kv::Board& board,
                                const std::vector<std::vector<Eigen::Vector2d>>& corners) {
  std::vector<double> distance;
  for (const auto& c : corners) distance.push_back(kv::camera_from_board(left, board, c).translation().norm());
  if (distance.empty()) return "";
  std::nth_element(distance.begin(), distance.begin() + distance.size() / 2, distance.end());
  const double d = distance[distance.size() / 2], reach = model.reach(), ratio = d / reach;
  if (ratio >= 1e-2 && ratio <= 1e2) return "";
  const char* unit = to_string(model.length_unit);
  const bool small = ratio < 1e-2;  // e.g. metres on a mm arm
  return fmt::format(
      "square: a {} {} square puts the board {:.3g} {} from the left camera (the median of {} views), {:.2g} of the "
      "arm's reach ({:.4g} {}): the square size is in the robot file's length unit ({}); {} would be {} {}",
      board.square, unit, d, unit, corners.size(), ratio, reach, unit, unit,
      small ? "given in m on a mm arm, it" : "given in mm on a m arm, it", small ? board.square * 1000 : board.square / 1000, unit);
}

CameraViews camera_views(const Robot& robot, const kv::StereoRig& rig, const kv::Board& board,
                         const std::vector<ArmCameraPose>& poses, std::vector<std::size_t>* missing) {
  CameraViews views;
  views.cameras = rig_cameras(rig);
  views.target = board.corners();
  std::vector<Eigen::Isometry3d> tools;
  std::vector<std::vector<Eigen::Vector2d>> corners;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(robot.model().dof()));
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!poses[k].left) {
      if (missing) missing->push_back(k);
      continue;
    }
    views.views.push_back(view_of(poses[k].q, 0, *poses[k].left));
    if (poses[k].right) views.views.push_back(view_of(poses[k].q, 1, *poses[k].right));
    tools.push_back(robot.fk_errors(poses[k].q, zero));
    corners.push_back(*poses[k].left);
  }
  if (const std::string problem = board_scale_problem(robot.model(), rig.left, board, corners); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  // Hand-eye on the nominal arm starts the mount and the board.
  const kv::HandEyeResult start = kv::calibrate_hand_eye(rig.left, board, tools, corners);
  views.tool_from_camera = start.tool_from_camera;
  views.world_from_target = start.base_from_board;
  return views;
}

namespace {

// The touches' play in the robot's length unit (0.05 mm unless given).
double touch_play(const ChainModel& model, const CameraNoise& noise) {
  return noise.touch_play > 0 ? noise.touch_play : 0.05e-3 / metres_per_unit(model.length_unit);
}

}  // namespace

ArmCameraResult calibrate_arm_from_cameras(const Robot& robot, const kv::StereoRig& rig, const kv::Board& board,
                                           const std::vector<ArmCameraPose>& poses, const std::vector<TargetTouch>& touches,
                                           const CalibrationOptions& options, int minimum_poses, const CameraNoise& noise) {
  ArmCameraResult out;
  std::size_t seen = 0;
  for (const ArmCameraPose& p : poses) seen += p.left.has_value();
  if (static_cast<int>(seen) < minimum_poses) {
    throw std::invalid_argument(
        fmt::format("the board was found at {} of {} arm poses, fewer than the {} needed", seen, poses.size(), minimum_poses));
  }
  const bool stereo = std::any_of(poses.begin(), poses.end(), [](const ArmCameraPose& p) { return p.right.has_value(); });
  if (stereo) detail::check_rig_scale(robot.model(), rig);
  detail::check_distinct_stereo_corners(rig, board, poses, noise.pixel_sigma);
  CameraViews views = camera_views(robot, rig, board, poses, &out.board_missing);
  views.touches = touches;
  views.pixel_sigma = noise.pixel_sigma;
  views.touch_sigma = touch_play(robot.model(), noise);
  for (const TargetTouch& t : touches) {
    if (t.point < 0 || t.point >= static_cast<int>(views.target.size())) {
      throw std::invalid_argument(fmt::format("a touch names board corner {}; the {}x{} board has corners 0 to {}", t.point,
                                              board.inner_cols, board.inner_rows, views.target.size() - 1));
    }
  }
  out.views = views.views.size();
  out.calibration = calibrate_with_cameras(robot, views, options);
  if (out.calibration.fit_check.far_outside) {
    throw std::invalid_argument("the fit is far outside its noise model: " + out.calibration.fit_check.why +
                                ". Likely cause: " + detail::likely_cause(robot, rig, board, poses, views, options));
  }
  return out;
}

LoopCameraResult calibrate_loop_from_cameras(const TreeModel& tree, const TreeChain& ab, const kv::StereoRig& rig,
                                             const kv::Board& board, const std::vector<ArmCameraPose>& poses,
                                             const CalibrationOptions& options, int minimum_poses) {
  LoopCameraResult out;
  out.reversed = reversed_loop(tree, ab);
  std::vector<ArmCameraPose> reversed = poses;
  for (ArmCameraPose& p : reversed) p.q = joints_in(ab, out.reversed, p.q);
  const auto robot = numeric_robot(out.reversed.chain);
  ArmCameraResult r = calibrate_arm_from_cameras(*robot, rig, board, reversed, {}, options, minimum_poses);
  out.loop = loop_from_cameras(tree, ab, out.reversed, r.calibration);
  out.board_missing = std::move(r.board_missing);
  out.views = r.views;
  return out;
}

}  // namespace kinegen::pipelines
