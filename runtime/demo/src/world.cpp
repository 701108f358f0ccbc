// The demo's hidden world: the arm's true errors, the real rig and its
// mount, the designed ones an uncalibrated pipeline assumes, and the site.
#include <fmt/format.h>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/registry/registry.hpp"
#include "stages.hpp"

namespace kinegen::demo {

namespace {

// The rig as designed (what an uncalibrated pipeline assumes): ideal lenses,
// exact 20 mm baseline, the bracket's drawing dimensions.
vision::StereoRig design_rig(int width) {
  vision::StereoRig rig = sim::seed_rig(width);
  for (vision::Camera* c : {&rig.left, &rig.right}) {
    c->fx = c->fy = 100.0 / 36.0 * width;
    c->cx = (c->size.width - 1) / 2.0;
    c->cy = (c->size.height - 1) / 2.0;
    c->distortion.setZero();
  }
  rig.right_from_left = Eigen::Isometry3d::Identity();
  rig.right_from_left.translation() = Eigen::Vector3d(-20, 0, 0);
  // The bracket as drawn: square to the tool, and a few millimetres from where
  // it was actually mounted.
  rig.tool_from_left.linear().setIdentity();
  rig.tool_from_left.translation() += Eigen::Vector3d(3, -2, 4);
  return rig;
}

}  // namespace

Eigen::Isometry3d World::true_tool(const Eigen::VectorXd& q) const {
  return robot->fk_errors(effective_joints(model(), sag_true, q), eps_true);
}

Eigen::Isometry3d World::true_left_pose(const Eigen::VectorXd& q) const { return true_tool(q) * rig_true.tool_from_left; }

std::optional<Eigen::VectorXd> World::joints_for_camera(const Eigen::Isometry3d& camera) const {
  IkOptions ik;
  ik.current = q_work;
  const IkResult r = solve_ik(*robot, camera * rig_design.tool_from_left.inverse(), ik);
  if (!r.reachable) return std::nullopt;
  const int k = choose_solution(model(), r, q_work);
  if (k < 0 || !r.solutions[k].within_limits) return std::nullopt;
  return r.solutions[k].q;
}

World make_world(const DemoOptions& o, std::mt19937_64& rng) {
  World w;
  w.robot = load_robot(o.robot);
  const ChainModel& model = w.model();
  if (model.dof() != 6 || to_string(model.length_unit) != std::string("mm")) {
    throw std::invalid_argument(
        fmt::format("the demo's scene is built for a 6-joint arm in millimetres (the TA-40); '{}' is not", model.name));
  }
  w.eps_true = draw_errors(model, 1.0, 0.25 * kDeg, rng);  // machining and assembly errors
  // A hydraulic arm sags under its own weight and its tools': about 1 mrad at the
  // shoulder at full reach (rad per unit lumped mass and mm of lever), twice that at the elbow.
  w.sag_true.compliance = Eigen::VectorXd::Constant(6, 2e-7);
  w.sag_true.compliance[2] = 4e-7;
  w.rig_true = sim::seed_rig(o.image_width);
  w.rig_design = design_rig(o.image_width);
  w.q_work.resize(6);
  w.q_work << 30 * kDeg, 70 * kDeg, -90 * kDeg, 0, 110 * kDeg, 90 * kDeg;
  // The work site: the panel 1 m ahead of the (true) left camera at the work pose, upright.
  w.camera_work = w.true_left_pose(w.q_work);
  w.world_from_site = sim::site_ahead(w.camera_work, 1000);
  w.site = sim::subsea_site(w.world_from_site, o.seed);
  w.look.supersampling = o.supersampling;
  w.look.noise_sigma = 1.5;
  w.look.haze_per_unit = 2.5e-4;
  w.look.light = 0.9;
  return w;
}

void Run::finish(const std::string& name, const std::string& label, const Stopwatch& watch, const std::string& figure) {
  stages.push_back({name, watch.seconds(), figure});
  progress(fmt::format("[{}/6] {:<22}{:5.1f} s  {}", stages.size(), label, stages.back().seconds, figure));
}

json pose_json(const Eigen::Isometry3d& p) {
  json r = json::array(), t = json::array();
  for (int i = 0; i < 3; ++i) {
    json row = json::array();
    for (int j = 0; j < 3; ++j) row.push_back(p.linear()(i, j));
    r.push_back(row);
    t.push_back(p.translation()(i));
  }
  return {{"rotation", r}, {"translation", t}};
}

json vec_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

double pose_angle_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() / kDeg;
}

}  // namespace kinegen::demo
