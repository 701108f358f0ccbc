#include "kinegen/report/loop_result.hpp"

#include <fmt/format.h>

#include "kinegen/core/error_model.hpp"
#include "kinegen/report/calibration_report.hpp"

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;

const char* unit_of(int k) { return is_rotation_parameter(k) ? "rad" : "m"; }

json way_json(const LoopRun& run) {
  json shared = json::array();
  for (int t : run.loop.shared) shared.push_back(run.tree.joints[t].name);
  json joints = json::array();
  for (std::size_t k = 0; k < run.loop.joints.size(); ++k) {
    joints.push_back({{"name", run.tree.joints[run.loop.joints[k]].name}, {"traversed", run.loop.up[k] ? "up" : "down"}});
  }
  return {{"a", run.tree.links[run.loop.a].name}, {"b", run.tree.links[run.loop.b].name},
          {"common_ancestor", run.tree.links[run.loop.ancestor].name}, {"way", describe_way(run.tree, run.loop)},
          {"joints", joints}, {"moves_both_ends", shared}};
}

json parameters_json(const LoopRun& run) {
  const CalibrationResult& r = run.result.chain;
  json kept = json::array(), eliminated = json::array();
  for (const ErrorParameter& p : r.identifiability.parameters) {
    const std::string what = describe_gap(run.tree, run.loop, p.frame);
    if (p.kept) {
      kept.push_back({{"name", p.name}, {"frame", what}, {"estimate", r.errors[p.index]}, {"stddev", r.stddev[p.index]},
                      {"unit", unit_of(p.index)}});
    } else {
      eliminated.push_back({{"name", p.name}, {"frame", what}, {"rule", p.rule}, {"why", p.explanation}, {"absorbed", p.absorption}});
    }
  }
  return {{"identified", kept}, {"eliminated", eliminated}};
}

json prior_json(const CalibrationResult& r) {
  if (r.prior == Prior::None) return {{"kind", "none"}};
  return {{"kind", to_string(r.prior)}, {"parameters", r.prior_parameters}, {"effective_parameters", r.effective_parameters},
          {"held_at_nominal", r.held_by_prior}};
}

}  // namespace

json loop_fit_json(const LoopFit& fit) {
  return {{"position_rms", fit.position_rms}, {"rotation_rms", fit.rotation_rms}, {"count", fit.count}};
}

json loop_calibration_json(const LoopRun& run) {
  const CalibrationResult& r = run.result.chain;
  return {{"robot", run.tree.robot_name},
          {"units", {{"length", "m"}, {"angle", "rad"}}},
          {"loop", way_json(run)},
          {"measurement", "target poses"},
          {"source", run.source},
          {"poses", run.poses},
          {"identifiable", r.identifiability.kept.size()},
          {"parameters", parameters_json(run)},
          {"prior", prior_json(r)},
          {"pose_weights", pose_weights_json(r)},
          {"fit", {{"nominal", loop_fit_json(run.result.nominal)},
                   {"registration", loop_fit_json(run.result.registered)},
                   {"calibrated", loop_fit_json(run.result.calibrated)}}},
          {"sigma", r.sigma},
          {"iterations", r.iterations},
          {"converged", r.converged()},
          {"termination", to_string(r.termination)},
          {"warnings", run.warnings},
          {"calibrated_robot", run.out}};
}

std::string loop_calibration_text(const LoopRun& run) {
  const CalibrationResult& r = run.result.chain;
  std::string out = fmt::format("{}: loop {}\n  {} target poses, {} identifiable parameters", run.tree.robot_name,
                                describe_way(run.tree, run.loop), run.poses, r.identifiability.kept.size());
  if (!run.loop.shared.empty()) {
    std::string shared;
    for (int t : run.loop.shared) shared += (shared.empty() ? "" : ", ") + run.tree.joints[t].name;
    out += fmt::format(" (not seen: {}, above {}, move both ends together)", shared, run.tree.links[run.loop.ancestor].name);
  }
  out += "\n";
  for (int k : r.identifiability.kept) {
    const bool held = std::find(r.held_by_prior.begin(), r.held_by_prior.end(), error_parameter_name(k)) != r.held_by_prior.end();
    out += held ? fmt::format("  {:<8} {:>14} {:<16} {}\n", error_parameter_name(k), "held at nominal", "by the prior",
                              describe_gap(run.tree, run.loop, error_frame(k)))
                : fmt::format("  {:<8} {:>14.6g} +- {:<11.3g} {:<3} {}\n", error_parameter_name(k), r.errors[k], r.stddev[k],
                              unit_of(k), describe_gap(run.tree, run.loop, error_frame(k)));
  }
  if (r.prior != Prior::None) {
    out += fmt::format("relevance prior: the poses determine {:.1f} of the {} parameters\n", r.effective_parameters, r.prior_parameters);
  }
  out += fmt::format("target-pose RMS (position m, rotation rad) on the {} poses:\n", run.poses);
  for (const auto& [name, fit] : {std::pair{"nominal", &run.result.nominal}, std::pair{"registration", &run.result.registered},
                                  std::pair{"calibrated", &run.result.calibrated}}) {
    out += fmt::format("  {:<13} {:>10.4g} {:>10.4g}\n", name, fit->position_rms, fit->rotation_rms);
  }
  if (!run.out.empty()) out += "calibrated robot written to " + run.out + "\n";
  return out;
}

}  // namespace kinegen::report
