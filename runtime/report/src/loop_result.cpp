#include "kinegen/report/loop_result.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/camera_report.hpp"
#include "kinegen/report/loop_report.hpp"

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;

json way_json(const TreeModel& tree, const TreeChain& loop) {
  json shared = json::array();
  for (int t : loop.shared) shared.push_back(tree.joints[t].name);
  json joints = json::array();
  for (std::size_t k = 0; k < loop.joints.size(); ++k) {
    joints.push_back({{"name", tree.joints[loop.joints[k]].name}, {"traversed", loop.up[k] ? "up" : "down"}});
  }
  return {{"a", tree.links[loop.a].name},
          {"b", tree.links[loop.b].name},
          {"common_ancestor", tree.links[loop.ancestor].name},
          {"way", describe_way(tree, loop)},
          {"joints", joints},
          {"moves_both_ends", shared}};
}

// The summary every loop mode starts from: the tree's robot, the loop's frames described in the tree.
CalibrationSummary loop_summary(const TreeModel& tree, const TreeChain& described, const CalibrationResult& r) {
  CalibrationSummary s = summary_of(described.chain, CalibrationKind::Loop, r);
  s.robot = tree.robot_name;
  s.describe_frame = [&tree, &described](int frame) { return describe_gap(tree, described, frame); };
  return s;
}

std::string loop_header(const TreeModel& tree, const TreeChain& loop) {
  return fmt::format("{}: loop {}\n", tree.robot_name, describe_way(tree, loop));
}

}  // namespace

json loop_fit_json(const LoopFit& fit) {
  return {{"position_rms", fit.position_rms}, {"rotation_rms", fit.rotation_rms}, {"count", fit.count}};
}

CalibrationSummary loop_calibration_summary(const LoopRun& run) {
  const CalibrationResult& r = run.result.chain;
  CalibrationSummary s = loop_summary(run.tree, run.loop, r);
  s.measurement = "target poses";
  s.measurements = run.poses.size();
  s.sources = {run.source};
  s.residual = "target-pose position RMS";
  s.residual_note = "the nominal loop first";
  s.warnings = run.warnings;
  set_output(s, "calibrated_robot", run.out);
  set_output(s, "report", run.report);
  json loop = way_json(run.tree, run.loop);
  loop["fit"] = {{"nominal", loop_fit_json(run.result.nominal)},
                 {"registration", loop_fit_json(run.result.registered)},
                 {"calibrated", loop_fit_json(run.result.calibrated)}};
  // The joint-offsets level's offsets identified as constant joint terms (folded into the errors, which the URDF holds).
  for (const LoopCalibration::Offset& o : run.result.offsets) {
    loop["joint_offsets"].push_back({{"joint", run.loop.chain.joints[o.joint].name}, {"value", o.value}, {"stddev", o.stddev}});
  }
  s.sections.emplace_back("loop", loop);
  s.header = loop_header(run.tree, run.loop) +
             fmt::format("  {} target poses, {} identifiable parameters", run.poses.size(), r.identifiability.kept.size());
  if (!run.loop.shared.empty()) {
    std::string shared;
    for (int t : run.loop.shared) shared += (shared.empty() ? "" : ", ") + run.tree.joints[t].name;
    s.header += fmt::format(" (not seen: {}, above {}, move both ends together)", shared, run.tree.links[run.loop.ancestor].name);
  }
  s.header += "\n";
  s.details_text = fmt::format("target-pose RMS (position m, rotation rad) on the {} poses:\n", run.poses.size());
  for (const auto& [name, fit] : {std::pair{"nominal", &run.result.nominal}, std::pair{"registration", &run.result.registered},
                                  std::pair{"calibrated", &run.result.calibrated}}) {
    s.details_text += fmt::format("  {:<13} {:>10.4g} {:>10.4g}\n", name, fit->position_rms, fit->rotation_rms);
  }
  for (const LoopCalibration::Offset& o : run.result.offsets) {
    s.details_text += fmt::format("  zero offset of {} {:.6g} +- {:.3g} (a constant joint term, folded into its frames)\n",
                                  run.loop.chain.joints[o.joint].name, o.value, o.stddev);
  }
  return s;
}

json loop_calibration_json(const LoopRun& run) { return calibration_json(loop_calibration_summary(run)); }

std::string loop_calibration_text(const LoopRun& run) { return calibration_text(loop_calibration_summary(run)); }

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
    throw std::runtime_error("the loop's Levenberg-Marquardt solve did not converge (" + r.termination_message +
                             "); nothing written");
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
  auto row = [&](const char* name, const LoopFit& f) {
    out += fmt::format("  {:<13} {:>12.4g} {:>12.4g}\n", name, f.position_rms, f.rotation_rms);
  };
  row("nominal", v.nominal);
  if (v.registration) row("registration", *v.registration);
  row("calibrated", v.calibrated);
  if (!v.registration) out += "(no registration: the calibrated file does not store one for this loop)\n";
  return out;
}

CalibrationSummary loop_camera_summary(const LoopCameraRun& run) {
  const CameraArmCalibration& c = run.result.cameras;
  CalibrationSummary s = loop_summary(run.tree, run.reversed, c.arm);
  add_camera_views(s, c, {false, run.images, run.board, run.views, run.board_missing});
  s.residual_note = "the nominal loop with its best camera and board mounts first";
  s.mounts.push_back({"camera", run.loop.chain.urdf_base, run.tree.links[run.result.carrier].name, run.result.camera_on_carrier,
                      c.tool_from_camera_stddev});
  s.mounts.push_back({"target", "board", run.loop.chain.urdf_tip, c.world_from_target, c.world_from_target_stddev});
  set_output(s, "calibrated_robot", run.out);
  set_output(s, "cameras", run.cameras);
  json loop = way_json(run.tree, run.loop);
  loop["identified_on"] = fmt::format("{}:{} (the board's link as the base, the camera's as the tool)", run.loop.chain.urdf_tip,
                                      run.loop.chain.urdf_base);
  s.sections.insert(s.sections.begin(), {"loop", loop});
  s.header = loop_header(run.tree, run.loop) +
             fmt::format("  {} camera views of a {} board, {} identifiable parameters (fitted on the loop {} -> {})\n", run.views,
                         run.board, c.arm.identifiability.kept.size(), run.loop.chain.urdf_tip, run.loop.chain.urdf_base);
  for (const std::string& m : run.board_missing) s.header += "  board not found: " + m + "\n";
  return s;
}

json loop_camera_json(const LoopCameraRun& run) { return calibration_json(loop_camera_summary(run)); }

std::string loop_camera_text(const LoopCameraRun& run) { return calibration_text(loop_camera_summary(run)); }

}  // namespace kinegen::report
