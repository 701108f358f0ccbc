// simulate's workflow (simulation.hpp).
#include "kinegen/report/simulation.hpp"

#include <fmt/format.h>

#include <memory>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/tool_points.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/target_pose_file.hpp"
#include "kinegen/report/plan_json.hpp"

namespace kinegen::report {

std::string simulated_markers_csv(const Robot& robot, const Eigen::VectorXd& truth, const std::vector<Eigen::VectorXd>& qs,
                                  const std::vector<Eigen::Vector3d>& markers, double noise, double hidden, std::mt19937_64& rng) {
  const ChainModel& model = robot.model();
  std::string text = joint_header(model);
  for (std::size_t p = 1; p <= markers.size(); ++p) text += fmt::format(",x{0},y{0},z{0}", p);
  text += "\n";
  for (const Eigen::VectorXd& q : qs) {
    // One pose at a time, so that each row holds every point it sees.
    const std::vector<Measurements> row = simulate_tool_points(robot, truth, markers, {q}, noise, hidden, rng);
    for (int i = 0; i < model.dof(); ++i) text += (i ? "," : "") + number_text(q[i]);
    for (const Measurements& m : row) {
      if (m.size() == 0) {
        text += ",,,";
        continue;
      }
      for (int c = 0; c < 3; ++c) text += "," + number_text(m.position[0][c]);
    }
    text += "\n";
  }
  return text;
}

DrawnPostures draw_loop_postures(const LoopView& view, const TreeModel& tree, const TreeChain& loop,
                                 const std::string& configurations, int count, bool anywhere, std::mt19937_64& rng) {
  DrawnPostures out;
  if (!configurations.empty()) {
    std::size_t refused = 0;
    for (const Eigen::VectorXd& posture : read_tree_postures(configurations, tree, loop, view.rest())) {
      out.q.push_back(loop_values(loop, posture));
      refused += view.check(out.q.back()) != ViewRefusal::None;
    }
    out.view = {{"configurations", out.q.size()}, {"outside_view_limits", refused}};
    if (refused) {
      out.warnings.push_back(
          fmt::format("{} of the {} configurations are outside the view limits (simulated all the same)", refused, out.q.size()));
    }
    return out;
  }
  if (anywhere) {
    for (int k = 0; k < count; ++k) out.q.push_back(random_configuration(loop.chain, rng));
    return out;
  }
  ViewCounts counts;
  out.q = draw_seen(view, count, rng, kMaxDrawsPerCandidate * static_cast<std::size_t>(count), &counts);
  out.view = view_counts_json(counts);
  out.text = "view limits: " + counts.summary();
  return out;
}

namespace {

RunOutput said(const ChainModel& model, const CampaignSimulation& in, const Measurements& m, const DrawnPostures& drawn) {
  RunOutput run;
  run.json = {{"robot", model.name},
              {"measurements", in.out},
              {"poses", m.size()},
              {"measurement", to_string(m.kind)},
              {"noise", in.options.noise},
              {"outliers", in.options.outlier_fraction},
              {"units", units_json(to_string(model.length_unit))},
              {"truth", in.truth_out},
              {"view", drawn.view}};
  run.text = fmt::format("simulated {} {} measurements of {} (noise {} {}) -> {}\n", m.size(), to_string(m.kind), model.name,
                         in.options.noise, to_string(model.length_unit), in.out);
  if (!drawn.text.empty()) run.text += drawn.text + "\n";
  run.warnings = drawn.warnings;
  return run;
}

}  // namespace

RunOutput simulate_campaign(const Robot& robot, const CampaignSimulation& in) {
  const ChainModel& model = robot.model();
  std::mt19937_64 rng(in.seed);
  Eigen::VectorXd truth;
  std::unique_ptr<Robot> true_robot;  // a true arm whose errors are folded into its geometry (a calibrated URDF)
  if (in.true_arm) {
    truth = in.true_arm->errors.size() ? in.true_arm->errors : Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
    if (!in.true_arm->urdf_tip.empty()) true_robot = numeric_robot(*in.true_arm);
  } else {
    const double t = in.translation_error >= 0 ? in.translation_error : 5e-4 * model.reach();
    truth = draw_errors(model, t, in.rotation_error, rng);
  }
  DrawnPostures drawn;
  if (in.draw_postures) drawn = in.draw_postures(rng);
  std::vector<Eigen::VectorXd> qs = in.draw_postures ? drawn.q : in.configurations;
  for (int k = 0; !in.draw_postures && in.configurations.empty() && k < in.poses; ++k)
    qs.push_back(random_configuration(model, rng));
  SimulationOptions options = in.options;
  if (options.outlier_size < 0) options.outlier_size = 10 * std::max(options.noise, 1e-6 * model.reach());
  if (in.compliance != 0) options.terms.compliance = Eigen::VectorXd::Constant(model.dof(), in.compliance);
  if (in.true_arm && !model.urdf_loop) options.terms = in.true_arm->joint_terms;
  const Robot& arm = true_robot ? *true_robot : robot;
  const std::string markers =
      in.markers.empty() ? "" : simulated_markers_csv(arm, truth, qs, in.markers, options.noise, in.hidden, rng);
  const Measurements m = simulate_measurements(arm, truth, qs, options, rng);
  check_writable({in.out, in.truth_out});  // refuse before either file is written
  const std::string truth_note = "simulated TRUE errors (seed " + std::to_string(in.seed) + "); hidden from calibration";
  const std::string truth_text = in.truth_out.empty() ? "" : calibrated_robot_text(model, truth, options.terms, truth_note);
  if (model.urdf_loop) {
    write_target_poses(in.out, model, m);  // the format calibrate --target-poses reads
  } else if (!markers.empty()) {
    write_file_atomically(in.out, markers);
  } else {
    write_measurements(in.out, model, m);
  }
  if (!in.truth_out.empty()) write_file_atomically(in.truth_out, truth_text);
  return said(model, in, m, drawn);
}

}  // namespace kinegen::report
