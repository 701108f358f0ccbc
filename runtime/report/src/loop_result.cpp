#include "kinegen/report/loop_result.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/camera_report.hpp"
#include "kinegen/report/loop_report.hpp"

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;

const char* unit_of(int k) { return is_rotation_parameter(k) ? "rad" : "m"; }

json way_json(const TreeModel& tree, const TreeChain& loop) {
  json shared = json::array();
  for (int t : loop.shared) shared.push_back(tree.joints[t].name);
  json joints = json::array();
  for (std::size_t k = 0; k < loop.joints.size(); ++k) {
    joints.push_back({{"name", tree.joints[loop.joints[k]].name}, {"traversed", loop.up[k] ? "up" : "down"}});
  }
  return {{"a", tree.links[loop.a].name}, {"b", tree.links[loop.b].name},
          {"common_ancestor", tree.links[loop.ancestor].name}, {"way", describe_way(tree, loop)},
          {"joints", joints}, {"moves_both_ends", shared}};
}

// The parameters identified on `loop` (its error frames described in the tree), and why the others are not.
json parameters_json(const TreeModel& tree, const TreeChain& loop, const CalibrationResult& r) {
  json kept = json::array(), eliminated = json::array();
  for (const ErrorParameter& p : r.identifiability.parameters) {
    const std::string what = describe_gap(tree, loop, p.frame);
    if (p.kept) {
      const bool held = std::find(r.held_by_prior.begin(), r.held_by_prior.end(), p.name) != r.held_by_prior.end();
      kept.push_back({{"name", p.name}, {"frame", what}, {"estimate", r.errors[p.index]}, {"stddev", r.stddev[p.index]},
                      {"unit", unit_of(p.index)}, {"held_by_prior", held}});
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
          {"loop", way_json(run.tree, run.loop)},
          {"measurement", "target poses"},
          {"source", run.source},
          {"poses", run.poses.size()},
          {"identifiable", r.identifiability.kept.size()},
          {"parameters", parameters_json(run.tree, run.loop, r)},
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
                                describe_way(run.tree, run.loop), run.poses.size(), r.identifiability.kept.size());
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
  out += fmt::format("target-pose RMS (position m, rotation rad) on the {} poses:\n", run.poses.size());
  for (const auto& [name, fit] : {std::pair{"nominal", &run.result.nominal}, std::pair{"registration", &run.result.registered},
                                  std::pair{"calibrated", &run.result.calibrated}}) {
    out += fmt::format("  {:<13} {:>10.4g} {:>10.4g}\n", name, fit->position_rms, fit->rotation_rms);
  }
  if (!run.out.empty()) out += "calibrated robot written to " + run.out + "\n";
  return out;
}

void check_loop_outputs(const std::string& out, const std::string& report, const LoopOutputNames& names) {
  if (!out.empty() && !is_urdf_path(out)) {
    throw std::invalid_argument(names.out + ": a loop's calibration is the whole tree's URDF: name it *.urdf, not '" + out + "'");
  }
  check_writable({out});
  if (!report.empty()) check_output_directory(report);
}

std::vector<std::string> write_loop_outputs(const LoopRun& run, const std::string& report) {
  const CalibrationResult& r = run.result.chain;
  if (!r.converged()) {
    throw std::runtime_error("the loop's Levenberg-Marquardt solve did not converge (" + r.termination_message + "); nothing written");
  }
  // The URDF is made (and checked to read back) before anything is written.
  std::string urdf;
  if (!run.out.empty()) {
    const std::string comment = fmt::format("loop {} -> {} from {} target poses in {}, position RMS {:.4g} -> {:.4g} m",
                                            run.loop.chain.urdf_base, run.loop.chain.urdf_tip, run.poses.size(), run.source,
                                            run.result.nominal.position_rms, run.result.calibrated.position_rms);
    urdf = calibrated_loop_urdf_text(run.loop.chain, r.errors, {}, comment, run.result.registration);
  }
  std::vector<std::string> missing;
  if (!report.empty()) missing = write_loop_report(report, run);
  if (!run.out.empty()) write_file_atomically(run.out, urdf);
  return missing;
}

json loop_validation_json(const TreeModel& tree, const TreeChain& loop, const LoopValidation& v) {
  return {{"robot", tree.robot_name},
          {"units", {{"length", "m"}, {"angle", "rad"}}},
          {"loop", {{"a", loop.chain.urdf_base}, {"b", loop.chain.urdf_tip}, {"way", describe_way(tree, loop)}}},
          {"poses", v.nominal.count},
          {"nominal", loop_fit_json(v.nominal)},
          {"registration", v.registration ? loop_fit_json(*v.registration) : json(nullptr)},
          {"calibrated", loop_fit_json(v.calibrated)}};
}

std::string loop_validation_text(const TreeModel& tree, const TreeChain& loop, const LoopValidation& v) {
  std::string out = fmt::format("{}: loop {}, target-pose error on {} poses\n  {:<13} {:>12} {:>12}\n", tree.robot_name,
                                describe_way(tree, loop), v.nominal.count, "", "position m", "rotation rad");
  auto row = [&](const char* name, const LoopFit& f) { out += fmt::format("  {:<13} {:>12.4g} {:>12.4g}\n", name, f.position_rms, f.rotation_rms); };
  row("nominal", v.nominal);
  if (v.registration) row("registration", *v.registration);
  row("calibrated", v.calibrated);
  if (!v.registration) out += "(no registration: the calibrated file does not store one for this loop)\n";
  return out;
}

json loop_camera_json(const LoopCameraRun& run) {
  const CameraArmCalibration& c = run.result.cameras;
  json loop = way_json(run.tree, run.loop);
  loop["identified_on"] = fmt::format("{}:{} (the board's link as the base, the camera's as the tool)", run.loop.chain.urdf_tip,
                                      run.loop.chain.urdf_base);
  json camera = pose_json(run.result.camera_on_carrier, c.tool_from_camera_stddev);
  camera["link"] = run.tree.links[run.result.carrier].name;
  json board = pose_json(c.world_from_target, c.world_from_target_stddev);
  board["link"] = run.loop.chain.urdf_tip;
  return {{"robot", run.tree.robot_name},
          {"units", {{"length", "m"}, {"angle", "rad"}, {"pixels", "px"}}},
          {"loop", loop},
          {"measurement", "pixels"},
          {"images", run.images},
          {"board", run.board},
          {"views", run.views},
          {"board_not_found", run.board_missing},
          {"identifiable", c.arm.identifiability.kept.size()},
          {"parameters", parameters_json(run.tree, run.reversed, c.arm)},
          {"reprojection_rms_before_px", c.rms_before_px},
          {"reprojection_rms_after_px", c.rms_after_px},
          {"camera_mount", camera},
          {"board_mount", board},
          {"converged", c.arm.converged()},
          {"termination", to_string(c.arm.termination)},
          {"warnings", c.arm.warnings},
          {"calibrated_robot", run.out},
          {"cameras", run.cameras}};
}

std::string loop_camera_text(const LoopCameraRun& run) {
  const CameraArmCalibration& c = run.result.cameras;
  std::string out = fmt::format("{}: loop {}\n  {} camera views of a {} board, {} identifiable parameters (fitted on the loop {} -> {})\n",
                                run.tree.robot_name, describe_way(run.tree, run.loop), run.views, run.board,
                                c.arm.identifiability.kept.size(), run.loop.chain.urdf_tip, run.loop.chain.urdf_base);
  for (const std::string& m : run.board_missing) out += "  board not found: " + m + "\n";
  for (int k : c.arm.identifiability.kept) {
    out += fmt::format("  {:<8} {:>14.6g} +- {:<11.3g} {:<3} {}\n", error_parameter_name(k), c.arm.errors[k], c.arm.stddev[k], unit_of(k),
                       describe_gap(run.tree, run.reversed, error_frame(k)));
  }
  const Eigen::Vector3d t = run.result.camera_on_carrier.translation();
  out += fmt::format("camera {} on {}: translation ({:.5f}, {:.5f}, {:.5f}) m +- ({:.2g}, {:.2g}, {:.2g})\n", run.loop.chain.urdf_base,
                     run.tree.links[run.result.carrier].name, t.x(), t.y(), t.z(), c.tool_from_camera_stddev[3],
                     c.tool_from_camera_stddev[4], c.tool_from_camera_stddev[5]);
  out += fmt::format("reprojection RMS {:.4g} -> {:.4g} px (the nominal loop with its best camera and board mounts first)\n",
                     c.rms_before_px, c.rms_after_px);
  if (!run.out.empty()) out += "calibrated robot written to " + run.out + "\n";
  return out + "camera mount written to " + run.cameras + "\n";
}

}  // namespace kinegen::report
