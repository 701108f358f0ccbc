#include "point_commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>

#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/cross_validation.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/cross_validation.hpp"
#include "arguments.hpp"
#include "sensor_frame_commands.hpp"

namespace kinegen::cli {

std::vector<KnownDistance> parse_distances(const std::vector<std::string>& texts) {
  std::vector<KnownDistance> out;
  for (const std::string& t : texts) {
    out.push_back(usage_errors([&] { return parse_known_distance(t); }, "--distance "));
  }
  return out;
}

namespace {

// The rows in the world frame, each measured at its identified point (for the report).
Measurements at_identified_points(const PointContacts& contacts, const PointCalibration& c) {
  Measurements m;
  m.q = contacts.q;
  for (int p : contacts.point) m.position.push_back(c.points[p].position);
  return m;
}

CalibrationOptions point_options(const Robot& robot, const PointInputs& in) {
  CalibrationOptions options;
  options.terms = in.terms;
  options.prior = in.prior;
  use_parameters(in.parameters, robot.model(), CalibrationKind::FixedPoints, Measurement::Position, options);
  return options;
}

PointCalibration solve(const Robot& robot, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                       const PointInputs& in) {
  return usage_errors(
      [&] {
        check_distances(contacts, distances, "--distance ");
        return calibrate_with_fixed_points(robot, contacts, distances, point_options(robot, in));
      },
      contacts.path + ": ");
}

}  // namespace

int calibrate_at_fixed_points(const Robot& robot, const PointInputs& in, const std::string& out, const std::string& report,
                              bool as_json) {
  const ChainModel& model = robot.model();
  const std::vector<KnownDistance> distances = parse_distances(in.distances);
  const PointContacts contacts = read_point_contacts(in.points, model);
  check_writable({out});
  const PointCalibration c = solve(robot, contacts, distances, in);
  const PointEvaluation after = evaluate_points(robot, c.arm.errors, contacts, distances, c.arm.joint_terms);
  std::optional<SessionCrossValidation> cv;
  if (in.cross_validate) cv = usage_errors([&] { return cross_validate_placements(robot, contacts, distances, point_options(robot, in)); }, "--");
  // Checked to reproduce the fit on the contacts before anything is written.
  const std::string text = out.empty() ? "" : calibrated_file_text(robot, c.arm, contacts.q, out,
      fmt::format("{} contacts at {} fixed points ({}), spread RMS {:.4g} -> {:.4g} {}", contacts.size(), contacts.names.size(),
                  in.points, c.arm.rms_before, c.arm.rms_after, to_string(model.length_unit)));
  if (!report.empty()) {
    std::vector<std::string> notes = {
        fmt::format("no instrument: {} contacts at {} fixed points of unknown position; each row's 'measured' position is its "
                    "identified point, so the nominal errors are against those points",
                    contacts.size(), contacts.names.size()),
        fmt::format("spread of the predicted tool points (RMS distance from each point's mean): nominal {:.4g}, calibrated {:.4g} {}",
                    c.arm.rms_before, after.spread_rms, to_string(model.length_unit))};
    const std::string prior = report::prior_text(c.arm);
    if (!prior.empty()) notes.push_back(prior.substr(2, prior.size() - 3));
    for (const DistanceError& d : after.distances) {
      notes.push_back(fmt::format("known distance {}-{}: {:.6g} {} expected, {:.6g} calibrated", d.a, d.b, d.expected,
                                  to_string(model.length_unit), d.measured));
    }
    notes.insert(notes.end(), c.arm.warnings.begin(), c.arm.warnings.end());
    if (cv) notes.insert(notes.end(), cv->warnings.begin(), cv->warnings.end());
    const Measurements world = at_identified_points(contacts, c);
    for (const std::string& missing : report::write_calibration_report(report, robot, world, c.arm, {in.points, "lm, fixed points", nullptr, "",
                                                                                                     notes, 1e-4, cv ? &*cv : nullptr})) {
      std::cerr << "warning: report: " << missing << "\n";
    }
  }
  if (!out.empty()) write_file_atomically(out, text);
  report::CalibrationSummary s = report::fixed_points_summary(model, contacts, distances.size(), c, after);
  report::set_output(s, "calibrated_robot", out);
  report::set_output(s, "report", report);
  if (cv) report::add_cross_validation(s, *cv);
  if (as_json) {
    std::cout << report::calibration_json(s).dump(2) << "\n";
  } else {
    for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
    std::cout << report::calibration_text(s);
  }
  return 0;
}

int validate_at_fixed_points(const Robot& nominal, const Robot& calibrated, const PointInputs& in, bool as_json) {
  const ChainModel& model = nominal.model();
  const std::vector<KnownDistance> distances = parse_distances(in.distances);
  const PointContacts contacts = read_point_contacts(in.points, model);
  usage_errors([&] { check_distances(contacts, distances, "--distance "); }, "");
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  const PointEvaluation a = evaluate_points(nominal, zero, contacts, distances);
  const PointEvaluation b = evaluate_points(calibrated, zero, contacts, distances);  // load_robot applied its errors and terms
  if (as_json) {
    std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"contacts", contacts.size()},
                      {"nominal", report::point_evaluation_json(a)}, {"calibrated", report::point_evaluation_json(b)}}
                     .dump(2)
              << "\n";
    return 0;
  }
  const char* unit = to_string(model.length_unit);
  std::cout << fmt::format("{}: {} contacts at {} fixed points ({})\n", model.name, contacts.size(), contacts.names.size(), unit);
  std::cout << fmt::format("  {:<24} {:>6} {:>12} {:>12}\n", "spread (RMS)", "rows", "nominal", "calibrated");
  for (std::size_t p = 0; p < a.points.size(); ++p) {
    std::cout << fmt::format("  {:<24} {:>6} {:>12.4g} {:>12.4g}\n", a.points[p].name, a.points[p].count, a.points[p].spread_rms,
                             b.points[p].spread_rms);
  }
  for (std::size_t d = 0; d < a.distances.size(); ++d) {
    std::cout << fmt::format("  distance {}-{} (expected {:.6g}): error {:+.4g} -> {:+.4g}\n", a.distances[d].a, a.distances[d].b,
                             a.distances[d].expected, a.distances[d].error, b.distances[d].error);
  }
  std::cout << fmt::format("all rows: spread RMS {:.4g} -> {:.4g} {}\n", a.spread_rms, b.spread_rms, unit);
  return 0;
}

int plan_fixed_point_poses(const Robot& robot, const std::vector<std::string>& points, int count, std::uint64_t seed,
                           const std::string& out, bool as_json) {
  const ChainModel& model = robot.model();
  std::vector<NamedPoint> targets;
  for (const std::string& text : points) {
    targets.push_back(usage_errors([&] { return parse_named_point(text); }, "--point "));
  }
  check_writable({out});
  const std::vector<std::vector<Eigen::VectorXd>> planned = usage_errors(
      [&] { return plan_point_poses(model, targets, count, seed); }, "", "", {{"points", "--point"}, {"count", "--count"}});
  PointContacts plan;
  for (std::size_t p = 0; p < planned.size(); ++p) {
    plan.names.push_back(targets[p].name);
    for (const auto& q : planned[p]) plan.q.push_back(q), plan.point.push_back(static_cast<int>(p)), plan.line.push_back(0);
  }
  write_point_contacts(out, model, plan);
  if (as_json) {
    std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"points", plan.names}, {"per_point", count},
                      {"out", out}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("{}: {} configurations at each of {} fixed points (D-optimal with the points unknown) -> {}\n",
                             model.name, count, targets.size(), out);
  }
  return 0;
}

}  // namespace kinegen::cli
