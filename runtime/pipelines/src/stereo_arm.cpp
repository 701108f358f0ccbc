#include "kinegen/pipelines/stereo_arm.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace kinegen::pipelines {

namespace kv = kinegen::vision;

std::vector<kv::View> rig_views(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps, const kv::StereoRig& rig) {
  if (!rig.has_tool_from_left) {
    throw std::invalid_argument("the camera file has no tool_from_left (the camera mount): run hand-eye calibration first");
  }
  const Eigen::Isometry3d left = robot.fk_errors(q, eps) * rig.tool_from_left;
  return {kv::View{rig.left, left}, kv::View{rig.right, left * rig.right_from_left.inverse()}};
}

LocatedPoints locate_points(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& eps, const kv::StereoRig& rig,
                            const cv::Mat& left, const cv::Mat& right) {
  kv::MatchOptions options;
  options.model = kv::MatchModel::Epipolar;
  options.first_camera = rig.left;
  options.second_camera = rig.right;
  options.second_from_first = rig.right_from_left;
  const auto result = kv::match_images(left, right, options);
  LocatedPoints out;
  out.views = rig_views(robot, q, eps, rig);
  out.sigma = std::max(0.1, result.rms_error_px);
  for (const auto& m : result.inliers) {
    const auto t = kv::triangulate(out.views, {m.first_px, m.second_px}, out.sigma);
    if (!t.valid) continue;
    out.pixels.push_back(m.first_px);
    out.points.push_back(t);
  }
  return out;
}

namespace {

// "name = value outside [lower, upper];" for each joint of q outside its limits.
std::string joints_outside(const ChainModel& model, const Eigen::VectorXd& q) {
  std::string detail;
  for (int i = 0; i < model.dof(); ++i) {
    if (q(i) < model.joints[i].lower || q(i) > model.joints[i].upper) {
      detail += fmt::format(" {} = {:.4f} outside [{:.4f}, {:.4f}];", model.joints[i].name, q(i), model.joints[i].lower,
                            model.joints[i].upper);
    }
  }
  return detail;
}

}  // namespace

ReachResult reach_pixel(const Robot& robot, const Eigen::VectorXd& eps, const Eigen::VectorXd& current,
                        const std::vector<Eigen::Vector2d>& pixels, const std::vector<Eigen::Vector3d>& points,
                        const Eigen::Vector2d& pick, const kv::View& view, const ReachOptions& options) {
  ReachResult out;
  out.surface = kv::surface_point_at_pixel(pixels, points, pick, view, options.radius_px, &out.refusal);
  if (!out.surface) return out;
  // By default the tool approaches along the line of sight (the camera sees the
  // point from there, so the way is clear); a surface normal from a handful of
  // points is too noisy to steer the wrist by.
  out.approach = options.approach ? options.approach->normalized()
                                  : Eigen::Vector3d((out.surface->point - view.world_from_camera.translation()).normalized());
  out.target = target_from_point(out.surface->point, out.approach, 0);
  IkOptions ik;
  ik.current = current;
  const IkResult nominal = solve_ik(robot, out.target, ik);
  const std::string unit = to_string(robot.model().length_unit);
  if (!nominal.reachable) {
    out.refusal = fmt::format("unreachable: {:.3g} {} outside the workspace", nominal.distance_outside, unit);
    return out;
  }
  out.ik = eps.isZero(0) ? nominal : refine_for_errors(robot, eps, out.target, nominal, ik);
  const int chosen = choose_solution(robot.model(), out.ik, current);
  if (chosen < 0 || !out.ik.solutions[chosen].within_limits) {
    const std::string detail =
        out.ik.solutions.empty() ? std::string() : joints_outside(robot.model(), out.ik.solutions[std::max(chosen, 0)].q);
    out.refusal =
        fmt::format("outside joint limits: none of the {} IK solutions is within them (e.g.{})", out.ik.solutions.size(), detail);
    return out;
  }
  out.chosen = chosen;
  return out;
}

}  // namespace kinegen::pipelines
