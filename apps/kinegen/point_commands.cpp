#include "point_commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <sstream>

#include "kinegen/calibration/calibrated_output.hpp"
#include "kinegen/calibration/fixed_points.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "arguments.hpp"
#include "sensor_frame_commands.hpp"

namespace kinegen::cli {

std::vector<KnownDistance> parse_distances(const std::vector<std::string>& texts) {
  std::vector<KnownDistance> out;
  for (const std::string& t : texts) {
    try {
      out.push_back(parse_known_distance(t));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--distance ") + e.what());
    }
  }
  return out;
}

namespace {

json eliminated_json(const IdentifiabilityReport& report) {
  json out = json::array();
  for (const ErrorParameter& p : report.parameters) {
    if (!p.kept) out.push_back({{"name", p.name}, {"rule", p.rule}, {"explanation", p.explanation}});
  }
  return out;
}

bool held_by_prior(const CalibrationResult& r, const std::string& name) {
  return std::find(r.held_by_prior.begin(), r.held_by_prior.end(), name) != r.held_by_prior.end();
}

json parameters_json(const ChainModel& model, const CalibrationResult& r) {
  json out = json::array();
  for (int k : r.identifiability.kept) {
    out.push_back({{"name", error_parameter_name(k)}, {"estimate", r.errors[k]}, {"stddev", r.stddev[k]},
                   {"unit", is_rotation_parameter(k) ? "rad" : to_string(model.length_unit)}});
    if (held_by_prior(r, error_parameter_name(k))) out.back()["held_by_prior"] = true;  // its stddev is the prior's, not the data's
  }
  return out;
}

json evaluation_json(const PointEvaluation& e) {
  json points = json::object(), distances = json::array();
  for (const PointSpread& s : e.points) points[s.name] = {{"spread_rms", s.spread_rms}, {"count", s.count}};
  for (const DistanceError& d : e.distances) {
    distances.push_back({{"between", {d.a, d.b}}, {"expected", d.expected}, {"measured", d.measured}, {"error", d.error}});
  }
  return {{"points", points}, {"distances", distances}, {"spread_rms", e.spread_rms}};
}

// The rows in the world frame, each measured at its identified point (for the report).
Measurements at_identified_points(const PointContacts& contacts, const PointCalibration& c) {
  Measurements m;
  m.q = contacts.q;
  for (int p : contacts.point) m.position.push_back(c.points[p].position);
  return m;
}

// What the relevance prior did, in words (empty without one).
std::string prior_text(const CalibrationResult& r) {
  if (r.prior == Prior::None) return "";
  std::string held;
  for (const std::string& n : r.held_by_prior) held += (held.empty() ? "" : ", ") + n;
  return fmt::format("  relevance prior: the contacts determine {:.1f} of the {} parameters; held at nominal: {}\n",
                     r.effective_parameters, r.prior_parameters, held.empty() ? "none" : held);
}

json prior_json(const CalibrationResult& r) {
  if (r.prior == Prior::None) return {{"kind", to_string(r.prior)}};
  return {{"kind", to_string(r.prior)}, {"parameters", r.prior_parameters}, {"effective_parameters", r.effective_parameters},
          {"held_at_nominal", r.held_by_prior}};
}

void print(const ChainModel& model, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
           const PointCalibration& c, const PointEvaluation& after, const std::string& out) {
  const char* unit = to_string(model.length_unit);
  std::cout << fmt::format("{}: {} contacts at {} fixed points, {} known distance(s), {} identifiable parameters\n", model.name,
                           contacts.size(), contacts.names.size(), distances.size(), c.arm.identifiability.kept.size());
  for (const ErrorParameter& p : c.arm.identifiability.parameters) {
    if (!p.kept) std::cout << fmt::format("  {:<8} not identifiable ({}): {}\n", p.name, p.rule, p.explanation);
  }
  for (int k : c.arm.identifiability.kept) {
    if (held_by_prior(c.arm, error_parameter_name(k))) {
      std::cout << fmt::format("  {:<8} held at nominal by the prior (the contacts determine it less than 5 %)\n", error_parameter_name(k));
      continue;
    }
    std::cout << fmt::format("  {:<8} {:>14.6g} +- {:<11.3g} {}\n", error_parameter_name(k), c.arm.errors[k], c.arm.stddev[k],
                             is_rotation_parameter(k) ? "rad" : unit);
  }
  for (std::size_t p = 0; p < c.points.size(); ++p) {
    const FixedPointEstimate& e = c.points[p];
    std::cout << fmt::format("  point {} ({} rows): ({:.6g}, {:.6g}, {:.6g}) +- ({:.2g}, {:.2g}, {:.2g}) {}, spread {:.4g} {}\n",
                             e.name, e.rows, e.position.x(), e.position.y(), e.position.z(), e.stddev.x(), e.stddev.y(),
                             e.stddev.z(), unit, after.points[p].spread_rms, unit);
  }
  for (const DistanceError& d : after.distances) {
    std::cout << fmt::format("  distance {}-{}: {:.6g} {} (expected {:.6g}, error {:+.3g})\n", d.a, d.b, d.measured, unit,
                             d.expected, d.error);
  }
  std::cout << joint_terms_text(c.arm) << prior_text(c.arm);
  std::cout << fmt::format("spread RMS {:.4g} -> {:.4g} {} ({} iterations)\n", c.arm.rms_before, c.arm.rms_after, unit,
                           c.arm.iterations);
  for (const auto& w : c.arm.warnings) std::cerr << "warning: " << w << "\n";
  if (!out.empty()) std::cout << "calibrated robot written to " << out << "\n";
}

PointCalibration solve(const Robot& robot, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                       const PointInputs& in) {
  try {
    check_distances(contacts, distances, "--distance ");
    CalibrationOptions options;
    options.terms = in.terms;
    options.prior = in.prior;
    use_parameters(in.parameters, robot.model(), CalibrationKind::FixedPoints, Measurement::Position, options);
    return calibrate_with_fixed_points(robot, contacts, distances, options);
  } catch (const std::invalid_argument& e) {
    throw UsageError(contacts.path + ": " + e.what());
  }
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
    if (c.arm.prior != Prior::None) notes.push_back(prior_text(c.arm).substr(2, prior_text(c.arm).size() - 3));
    for (const DistanceError& d : after.distances) {
      notes.push_back(fmt::format("known distance {}-{}: {:.6g} {} expected, {:.6g} calibrated", d.a, d.b, d.expected,
                                  to_string(model.length_unit), d.measured));
    }
    notes.insert(notes.end(), c.arm.warnings.begin(), c.arm.warnings.end());
    const Measurements world = at_identified_points(contacts, c);
    for (const std::string& missing : report::write_calibration_report(report, robot, world, c.arm, {in.points, "lm, fixed points", nullptr, "", notes})) {
      std::cerr << "warning: report: " << missing << "\n";
    }
  }
  if (!out.empty()) write_file_atomically(out, text);
  if (!as_json) {
    print(model, contacts, distances, c, after, out);
    if (!report.empty()) std::cout << "report written to " << report << "/report.html\n";
    return 0;
  }
  json points = json::array();
  for (const FixedPointEstimate& e : c.points) {
    points.push_back({{"name", e.name}, {"rows", e.rows}, {"position", {e.position.x(), e.position.y(), e.position.z()}},
                      {"stddev", {e.stddev.x(), e.stddev.y(), e.stddev.z()}}});
  }
  std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"instrument", "fixed points"},
                    {"contacts", contacts.size()}, {"points", points}, {"after", evaluation_json(after)},
                    {"identifiable", c.arm.identifiability.kept.size()},
                    {"not_identifiable", eliminated_json(c.arm.identifiability)}, {"rms_before", c.arm.rms_before},
                    {"rms_after", c.arm.rms_after}, {"sigma", c.arm.sigma}, {"iterations", c.arm.iterations},
                    {"converged", c.arm.converged()}, {"parameters", parameters_json(model, c.arm)},
                    {"joint_terms", joint_terms_json(c.arm)}, {"prior", prior_json(c.arm)},
                    {"warnings", c.arm.warnings}, {"calibrated_robot", out}}
                   .dump(2)
            << "\n";
  return 0;
}

int validate_at_fixed_points(const Robot& nominal, const Robot& calibrated, const PointInputs& in, bool as_json) {
  const ChainModel& model = nominal.model();
  const std::vector<KnownDistance> distances = parse_distances(in.distances);
  const PointContacts contacts = read_point_contacts(in.points, model);
  try {
    check_distances(contacts, distances, "--distance ");
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  const PointEvaluation a = evaluate_points(nominal, zero, contacts, distances);
  const PointEvaluation b = evaluate_points(calibrated, zero, contacts, distances);  // load_robot applied its errors and terms
  if (as_json) {
    std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"contacts", contacts.size()},
                      {"nominal", evaluation_json(a)}, {"calibrated", evaluation_json(b)}}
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
    try {
      targets.push_back(parse_named_point(text));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--point ") + e.what());
    }
  }
  check_writable({out});
  std::vector<std::vector<Eigen::VectorXd>> planned;
  try {
    planned = plan_point_poses(model, targets, count, seed);
  } catch (const std::invalid_argument& e) {
    throw option_error(e, {{"points", "--point"}, {"count", "--count"}});
  }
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
