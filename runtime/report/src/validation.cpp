// validate's rows as JSON and text (validation.hpp), and the fixed points' spreads.
#include "kinegen/report/validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/report/calibration_modes.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/run_output.hpp"

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;

void add_row(json& j, const ValidationRow& r) {
  j["nominal"] = r.nominal;
  if (r.registration) j["registration"] = *r.registration;
  j["calibrated"] = r.calibrated;
  j["improvement_rms"] = r.nominal.rms / r.calibrated.rms;
  if (r.registration) j["improvement_rms_over_registration"] = r.registration->rms / r.calibrated.rms;
}

std::string line(const std::string& name, std::size_t rows, const ErrorStatistics& e) {
  return fmt::format("  {:<24} {:>6} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g}\n", name, rows, e.rms, e.mean, e.p95, e.max);
}

std::string lines(const std::string& prefix, const ValidationRow& r) {
  std::string out = line(prefix + "nominal", r.rows, r.nominal);
  if (r.registration) out += line(prefix + "registration", r.rows, *r.registration);
  return out + line(prefix + "calibrated", r.rows, r.calibrated);
}

}  // namespace

std::unique_ptr<Robot> registration_arm(const ChainModel& nominal, const Eigen::VectorXd& registration) {
  ChainModel arm = without_errors(nominal);
  arm.joint_terms = {};
  apply_errors(arm, registration);
  return numeric_robot(std::move(arm));
}

json validation_json(const ValidationSummary& s) {
  json j = {{"robot", s.robot}, {"units", units_json(s.length_unit)}, {s.count_key, s.all.rows}};
  if (!s.points.empty()) {
    json points = json::array();
    for (const ValidationRow& p : s.points) {
      json row = {{"columns", p.name}, {"poses", p.rows}};
      add_row(row, p);
      points.push_back(row);
    }
    j["points"] = points;
  }
  add_row(j, s.all);
  j["notes"] = s.notes;
  return j;
}

std::string validation_text(const ValidationSummary& s) {
  std::string out =
      s.header + "\n" + fmt::format("  {:<24} {:>6} {:>10} {:>10} {:>10} {:>10}\n", "", "rows", "rms", "mean", "p95", "max");
  for (std::size_t p = 0; p < s.points.size(); ++p) out += lines(fmt::format("point {} ", p + 1), s.points[p]);
  out += lines(s.points.empty() ? "" : "all ", s.all);
  if (!s.remark.empty()) out += s.remark + "\n";
  // A ratio, said the right way round (a worse calibration "increases" it).
  const double a = s.all.nominal.rms, b = s.all.calibrated.rms;
  const char* what = s.points.empty() ? "" : " of every point together";
  if (a >= b) return out + fmt::format("calibration reduces the RMS error{} {:.3g}x\n", what, b > 0 ? a / b : INFINITY);
  return out + fmt::format("calibration INCREASES the RMS error{} {:.3g}x: it does not fit these measurements\n", what,
                           b / std::max(a, 1e-300));
}

FixedPointValidation validate_contacts(const Robot& nominal, const Robot& calibrated, const Robot* registration,
                                       const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                                       const std::string& distance_name) {
  const ChainModel& model = nominal.model();
  FixedPointValidation v{model.name, to_string(model.length_unit), contacts, {}, {}};
  check_distances(v.contacts, distances, distance_name);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(error_parameter_count(model.dof()));
  v.nominal = evaluate_points(nominal, zero, v.contacts, distances);
  v.calibrated = evaluate_points(calibrated, zero, v.contacts, distances);  // the calibrated arm's errors and terms are its own
  if (registration) v.registration = evaluate_points(*registration, zero, v.contacts, distances);
  return v;
}

FixedPointValidation validate_fixed_points(const Robot& nominal, const Robot& calibrated, const std::string& points,
                                           const std::vector<KnownDistance>& distances, const std::string& distance_name) {
  const ChainModel& model = nominal.model();
  const std::optional<Eigen::VectorXd> stored = registration_of(calibrated.model());
  std::unique_ptr<Robot> arm;
  if (stored && stored->size() == error_parameter_count(model.dof())) arm = registration_arm(model, *stored);
  return validate_contacts(nominal, calibrated, arm.get(), read_point_contacts(points, model), distances, distance_name);
}

json fixed_point_validation_json(const FixedPointValidation& v) {
  json j = {{"robot", v.robot},
            {"units", units_json(v.length_unit)},
            {"contacts", v.contacts.size()},
            {"nominal", point_evaluation_json(v.nominal)}};
  if (v.registration) j["registration"] = point_evaluation_json(*v.registration);
  j["calibrated"] = point_evaluation_json(v.calibrated);
  return j;
}

std::string fixed_point_validation_text(const FixedPointValidation& v) {
  const PointEvaluation &a = v.nominal, &b = v.calibrated;
  const PointEvaluation* r = v.registration ? &*v.registration : nullptr;
  auto cell = [](double value) { return fmt::format(" {:>12.4g}", value); };
  std::string out =
      fmt::format("{}: {} contacts at {} fixed points ({})\n", v.robot, v.contacts.size(), v.contacts.names.size(), v.length_unit);
  out += fmt::format("  {:<24} {:>6} {:>12}{} {:>12}\n", "spread (RMS)", "rows", "nominal",
                     r ? fmt::format(" {:>12}", "registration") : "", "calibrated");
  for (std::size_t p = 0; p < a.points.size(); ++p) {
    out += fmt::format("  {:<24} {:>6} {:>12.4g}{} {:>12.4g}\n", a.points[p].name, a.points[p].count, a.points[p].spread_rms,
                       r ? cell(r->points[p].spread_rms) : "", b.points[p].spread_rms);
  }
  for (std::size_t d = 0; d < a.distances.size(); ++d) {
    out += fmt::format("  distance {}-{} (expected {:.6g}): error {:+.4g} -> {:+.4g}{}\n", a.distances[d].a, a.distances[d].b,
                       a.distances[d].expected, a.distances[d].error, b.distances[d].error,
                       r ? fmt::format(" (registration {:+.4g})", r->distances[d].error) : "");
  }
  out += fmt::format("all rows: spread RMS {:.4g} -> {:.4g} {}", a.spread_rms, b.spread_rms, v.length_unit);
  if (!r) return out + " (no registration row: the calibrated file stores none)\n";
  return out + fmt::format("; registration {:.4g}\n", r->spread_rms);
}

}  // namespace kinegen::report
