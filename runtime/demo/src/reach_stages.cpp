// Stages 5 and 6: the operator's pixel turned into a target and IK on the
// calibrated arm (pipelines::reach_pixel), then execution on the true arm,
// beside the nominal pipeline (no calibration, the designed cameras and mount,
// stereo only).
#include <fmt/format.h>

#include <limits>

#include "kinegen/pipelines/stereo_arm.hpp"
#include "stages.hpp"

namespace kinegen::demo {

namespace {

// The operator's pick: the given pixel, or the hub of valve V-102 as the true camera sees it.
Eigen::Vector2d pick_pixel(const DemoOptions& o, const World& world, const StereoPair& pair, std::string* name) {
  *name = "operator's pixel";
  Eigen::Vector2d pick;
  if (o.pixel) {
    pick = *o.pixel;
  } else {
    const auto& hub = world.site.targets[1];  // valve V-102
    pick = vision::project(world.rig_true.left, Eigen::Vector3d(pair.true_left.inverse() * hub.world)).array().round();
    *name = hub.name;
  }
  if (pick.x() < 0 || pick.y() < 0 || pick.x() > o.image_width - 1 || pick.y() > pair.left.image.rows - 1) {
    throw std::invalid_argument(fmt::format("--pixel: ({}, {}) is outside the {}x{} left image", pick.x(), pick.y(),
                                            o.image_width, pair.left.image.rows));
  }
  return pick;
}

}  // namespace

TargetAndIk reach_target(Run& run, const World& world, const JointCalibration& joints, const StereoPair& pair,
                         const BaseFramePoints& points) {
  Stopwatch watch;
  TargetAndIk t;
  t.pick = pick_pixel(run.options, world, pair, &t.target_name);
  const auto truth = sim::ray_hit(world.site, world.rig_true.left, pair.true_left, t.pick);
  if (!truth) throw std::invalid_argument("--pixel: the picked pixel shows open water: there is nothing to reach");
  t.truth_point = *truth;
  t.truth_in_model = joints.model_from_world * t.truth_point;
  // Each point's best estimate: multi-view where its track is consistent, the
  // stereo pair's where it was seen from the work pose only.
  std::vector<Eigen::Vector3d> best;
  std::vector<Eigen::Vector2d> pixels;
  for (std::size_t p = 0; p < points.multi.size(); ++p) {
    const bool consistent = points.consistent(p);
    if (!consistent && points.tracks[p].views.size() >= 3) continue;  // the views disagree: a bad match
    best.push_back(consistent ? points.multi[p].point : points.stereo_points[p]);
    pixels.push_back(points.pixels[p]);
  }
  // Approach along the viewing direction, horizontal: the tool pushes into the panel.
  t.approach = world.world_from_site.linear().col(0);
  pipelines::ReachOptions options;
  options.approach = t.approach;
  const pipelines::ReachResult reach =
      pipelines::reach_pixel(*joints.arm, joints.eps_hat, world.q_work, pixels, best, t.pick, points.pair_views[0], options);
  if (!reach.reached()) throw std::runtime_error("the operator's target: " + reach.refusal);
  t.target_point = reach.surface->point;
  t.ik = reach.ik;
  t.chosen = reach.chosen;
  t.q_command = reach.ik.solutions[reach.chosen].q;
  run.finish("target and IK", "target and IK", watch,
             fmt::format("{} at pixel ({:.0f}, {:.0f}): {} IK solutions, chosen #{}", t.target_name, t.pick.x(), t.pick.y(),
                         t.ik.solutions.size(), t.chosen + 1));
  return t;
}

namespace {

// The nominal pipeline's point and miss; its status says why it failed, if it did.
void nominal_pipeline(const World& world, const StereoPair& pair, const TargetAndIk& t, Execution& e) {
  vision::MatchOptions match = pair.match;
  match.first_camera = world.rig_design.left;
  match.second_camera = world.rig_design.right;
  match.second_from_first = world.rig_design.right_from_left;
  match.threshold_px = 3.0;  // the design model is off by a pixel or two
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(world.eps_true.size());
  const auto views = pipelines::rig_views(*world.robot, world.q_work, zero, world.rig_design);
  std::vector<Eigen::Vector2d> px;
  std::vector<Eigen::Vector3d> pts;
  try {
    const auto pairs = vision::match_features(pair.left_features, pair.right_features, pair.left.image.size(), match);
    for (const auto& m : pairs.inliers) {
      const auto tri = vision::triangulate(views, {m.first_px, m.second_px}, 0.5);
      if (!tri.valid) continue;
      px.push_back(m.first_px);
      pts.push_back(tri.point);
    }
    pipelines::ReachOptions options;
    options.approach = t.approach;
    const auto reach = pipelines::reach_pixel(*world.robot, zero, world.q_work, px, pts, t.pick, views[0], options);
    if (reach.surface) e.nominal_point = reach.surface->point;
    if (!reach.reached()) throw std::runtime_error(reach.refusal);
    const Eigen::VectorXd& q = reach.ik.solutions[reach.chosen].q;
    e.nominal_miss = (world.true_tool(q).translation() - t.truth_point).norm();
  } catch (const std::exception& error) {
    e.nominal_status = error.what();
  }
}

}  // namespace

Execution execute(Run& run, const World& world, const StereoPair& pair, const TargetAndIk& t) {
  Stopwatch watch;
  Execution e;
  e.reached = world.true_tool(t.q_command).translation();
  e.calibrated_miss = (e.reached - t.truth_point).norm();
  e.nominal_miss = std::numeric_limits<double>::quiet_NaN();
  e.nominal_point = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  nominal_pipeline(world, pair, t, e);
  run.finish("execution on the true arm", "execution", watch,
             fmt::format("tool lands {:.2f} mm from the target (nominal pipeline: {:.1f} mm)", e.calibrated_miss, e.nominal_miss));
  run.report["work_pose_rad"] = vec_json(world.q_work);
  run.report["reach"] = {
      {"target", t.target_name},
      {"pixel", {t.pick.x(), t.pick.y()}},
      {"true_point_mm", vec_json(t.truth_point)},
      {"true_point_in_model_mm", vec_json(t.truth_in_model)},
      {"estimated_point_mm", vec_json(t.target_point)},
      {"estimate_error_mm", (t.target_point - t.truth_in_model).norm()},
      {"ik_method", to_string(t.ik.method)},
      {"ik_solutions", t.ik.solutions.size()},
      {"commanded_joints_deg", vec_json(t.q_command / kDeg)},
      {"true_tool_position_mm", vec_json(e.reached)},
      {"calibrated_miss_mm", e.calibrated_miss},
      {"nominal_pipeline",
       {{"status", e.nominal_status}, {"estimated_point_mm", vec_json(e.nominal_point)}, {"miss_mm", e.nominal_miss}}},
      {"improvement", e.nominal_miss / e.calibrated_miss}};
  return e;
}

}  // namespace kinegen::demo
