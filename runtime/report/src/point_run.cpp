// calibrate --points (calibration_runs.hpp) and what the workflows share.
#include <fmt/format.h>

#include <optional>
#include <stdexcept>

#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/calibration_runs.hpp"
#include "kinegen/report/cross_validation.hpp"
#include "kinegen/report/loop_result.hpp"
#include "kinegen/registry/registry.hpp"
#include "run_parts.hpp"

namespace kinegen::report {

void finish(CalibrationRun& run, const CalibrationSummary& s) {
  run.json = calibration_json(s);
  run.text = calibration_text(s);
  run.notes = s.notes;
  run.warnings = s.warnings;
}

void with_read_messages(CalibrationSummary& s, const ReadMessages& read) {
  const std::vector<std::string> solve = s.warnings;
  s.notes = read.notes;
  s.warnings = read.warnings;
  s.warnings.insert(s.warnings.end(), solve.begin(), solve.end());
}

void check_parameters(const ChainModel& model, CalibrationKind kind, Measurement measurement, const CalibrationOptions& options) {
  // Only the parameters' own rules here: the others are the solve's to refuse.
  if (std::string why; !options.validate(&why, kind) && (why.rfind("parameters: ", 0) == 0 || why.rfind("fix: ", 0) == 0)) {
    throw std::invalid_argument(why);
  }
  // A loop's joint-offsets level takes every joint (an offset that is no single parameter is a constant term there).
  if (kind == CalibrationKind::Loop && options.parameters == ParameterLevel::JointOffsets) return;
  parameter_choice(model, measurement, options);
}

namespace {

// The rows in the world frame, each measured at its identified point (for the report).
Measurements at_identified_points(const PointContacts& contacts, const std::vector<FixedPointEstimate>& points) {
  Measurements m;
  m.q = contacts.q;
  for (int p : contacts.point) m.position.push_back(points[p].position);
  return m;
}

std::vector<std::string> report_notes(const ChainModel& model, const PointContacts& contacts, const PointCalibration& c,
                                      const PointEvaluation& after) {
  std::vector<std::string> notes = {
      fmt::format("no instrument: {} contacts at {} fixed points of unknown position; each row's 'measured' position is its "
                  "identified point, so the nominal errors are against those points",
                  contacts.size(), contacts.names.size()),
      fmt::format(
          "spread of the predicted tool points (RMS distance from each point's mean): nominal {:.4g}, calibrated {:.4g} {}",
          c.arm.rms_before, after.spread_rms, to_string(model.length_unit))};
  const std::string prior = prior_text(c.arm);
  if (!prior.empty()) notes.push_back(prior.substr(2, prior.size() - 3));
  for (const DistanceError& d : after.distances) {
    notes.push_back(fmt::format("known distance {}-{}: {:.6g} {} expected, {:.6g} calibrated", d.a, d.b, d.expected,
                                to_string(model.length_unit), d.measured));
  }
  notes.insert(notes.end(), c.arm.warnings.begin(), c.arm.warnings.end());
  return notes;
}

}  // namespace

CalibrationRun calibrate_fixed_points(const Robot& robot, const FixedPointCalibration& in) {
  const ChainModel& model = robot.model();
  const PointContacts contacts = read_point_contacts(in.points, model);
  check_writable({in.out});
  check_parameters(model, CalibrationKind::FixedPoints, Measurement::Position, in.options);
  PointCalibration c;
  try {
    check_distances(contacts, in.distances, in.distance_name);
    c = calibrate_with_fixed_points(robot, contacts, in.distances, in.options);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(contacts.path + ": " + e.what());
  }
  const PointEvaluation after = evaluate_points(robot, c.arm.errors, contacts, in.distances, c.arm.joint_terms);
  std::optional<SessionCrossValidation> cv;
  if (in.cross_validate) cv = cross_validate_placements(robot, contacts, in.distances, in.options);
  // Checked to reproduce the fit on the contacts before anything is written.
  const std::string text =
      in.out.empty() ? ""
                     : calibrated_file_text(robot, c.arm, contacts.q, in.out,
                                            fmt::format("{} contacts at {} fixed points ({}), spread RMS {:.4g} -> {:.4g} {}",
                                                        contacts.size(), contacts.names.size(), in.points, c.arm.rms_before,
                                                        c.arm.rms_after, to_string(model.length_unit)));
  CalibrationRun run;
  if (!in.report.empty()) {
    std::vector<std::string> notes = report_notes(model, contacts, c, after);
    if (cv) notes.insert(notes.end(), cv->warnings.begin(), cv->warnings.end());
    // The registration baseline against its own points.
    const Measurements registered =
        at_identified_points(contacts, c.registration_points.empty() ? c.points : c.registration_points);
    run.report_missing = write_calibration_report(
        in.report, robot, at_identified_points(contacts, c.points), c.arm,
        {in.points, "lm, fixed points", nullptr, "", notes, 1e-4, cv ? &*cv : nullptr, &registered, nullptr});
  }
  if (!in.out.empty()) write_file_atomically(in.out, text);
  CalibrationSummary s = fixed_points_summary(model, contacts, in.distances.size(), c, after);
  set_output(s, "calibrated_robot", in.out);
  set_output(s, "report", in.report);
  if (cv) add_cross_validation(s, *cv);
  finish(run, s);
  return run;
}

CalibrationRun calibrate_loop_poses(const LoopCalibrationRun& in) {
  check_loop_outputs(in.out, in.report);  // before the solve
  if (in.options.terms != JointTermSet::None && !in.out.empty()) {
    throw std::invalid_argument(
        "--out: a loop's joint terms are not written into the tree's URDF yet (they would be dropped); calibrate "
        "with --terms without --out: --json and --report give them");
  }
  check_parameters(in.loop.chain, CalibrationKind::Loop, Measurement::Pose, in.options);
  // The loop's generated code when this build compiled it in (its error Jacobian), else the numeric reference.
  const auto arm = robot_for(in.loop.chain);
  const LoopCalibration c = calibrate_loop(*arm, in.poses, in.options);
  const LoopRun run{in.tree, in.loop, c, in.poses, in.source, in.out, c.chain.warnings, in.report};
  CalibrationRun out;
  out.report_missing = write_loop_outputs(run, in.report);
  out.json = loop_calibration_json(run);
  out.json["backend"] = arm->backend();  // which code evaluated the loop's kinematics and error Jacobian
  out.text = loop_calibration_text(run);
  out.warnings = run.warnings;
  return out;
}

}  // namespace kinegen::report
