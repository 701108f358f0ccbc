// Fixed-point calibrations judged against the nominal arm (point_checks.hpp).
#include "point_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace kinegen::calibration_detail {

namespace {

// The nominal arm's error at two points: the RMS spread of their rows together.
double spread_of(const PointEvaluation& nominal, int a, int b) {
  const PointSpread &p = nominal.points[a], &q = nominal.points[b];
  const double n = static_cast<double>(p.count + q.count);
  return std::sqrt((p.count * p.spread_rms * p.spread_rms + q.count * q.spread_rms * q.spread_rms) / n);
}

double distance_of(const PointEvaluation& nominal, int a, int b) {
  return (nominal.points[a].mean - nominal.points[b].mean).norm();
}

// What a solve ends within on exact data (its tolerances are relative): nothing below it is worse or missed.
double numerical_floor(const ChainModel& model) { return 1e-9 * model.reach(); }

std::string distance_text(const KnownDistance& d) { return fmt::format("--distance {},{},{:g}", d.a, d.b, d.value); }

// " (1000 times: ...)" when a value is a unit's factor off what it should be.
std::string unit_hint(double given, double expected, const char* unit) {
  const double ratio = given / expected;
  if (std::abs(std::log10(ratio) - 3) < std::log10(2.0)) return fmt::format(" (1000 times: mm for a robot file in {}?)", unit);
  if (std::abs(std::log10(ratio) + 3) < std::log10(2.0)) return fmt::format(" (a thousandth: m for a robot file in {}?)", unit);
  return "";
}

}  // namespace

void check_against_nominal(const ChainModel& model, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                           const PointEvaluation& nominal) {
  const char* unit = to_string(model.length_unit);
  const double reach = model.reach();
  for (const KnownDistance& d : distances) {
    const int a = contacts.find(d.a), b = contacts.find(d.b);
    const double nominal_distance = distance_of(nominal, a, b), tolerance = kPointsFarOutside * spread_of(nominal, a, b);
    if (d.value <= 2 * reach && std::abs(d.value - nominal_distance) <= tolerance) continue;
    throw std::invalid_argument(fmt::format(
        "{}: the nominal arm puts {} and {} {:.4g} {} apart, with an error of about its spread there ({:.3g} {}): expected a "
        "distance within {:g} times that, {:.4g} to {:.4g} {}{}{}",
        distance_text(d), d.a, d.b, nominal_distance, unit, tolerance / kPointsFarOutside, unit, kPointsFarOutside,
        std::max(0.0, nominal_distance - tolerance), nominal_distance + tolerance, unit, unit_hint(d.value, nominal_distance, unit),
        d.value > 2 * reach
            ? fmt::format("; no two points the tool reaches are more than twice its reach apart ({:.4g} {})", 2 * reach, unit)
            : ""));
  }
}

namespace {

// A known distance the calibrated arm misses by more than the nominal arm, or by more than kPointsFarOutside times
// what the contacts determine it to (the fit's spread per axis over the square root of its rows at the two points).
void check_fit_distance(const ChainModel& model, const PointContacts& contacts, const DistanceError& after,
                        const PointEvaluation& nominal, const PointCalibration& fit) {
  const char* unit = to_string(model.length_unit);
  const KnownDistance d{after.a, after.b, after.expected};
  const int a = contacts.find(d.a), b = contacts.find(d.b);
  const double missed = std::abs(after.error), floor = numerical_floor(model);
  const double before = std::abs(distance_of(nominal, a, b) - d.value);
  const double precision = fit.arm.rms_after / std::sqrt(3.0) *
                           std::sqrt(1.0 / static_cast<double>(fit.points[a].rows) + 1.0 / static_cast<double>(fit.points[b].rows));
  if (missed - floor > before) {
    throw std::invalid_argument(
        fmt::format("the fit is worse than the nominal arm: the calibrated arm misses {} by {:.3g} {}, the "
                    "nominal arm by {:.3g}: do the known distances agree with each other?",
                    distance_text(d), missed, unit, before));
  }
  if (missed - floor > kPointsFarOutside * precision) {
    throw std::invalid_argument(fmt::format(
        "the contacts contradict {}: the calibrated arm misses it by {:.3g} {}, {:.0f} times what the contacts determine it to "
        "({:.3g} {}: their spread after the fit over the square root of their rows); expected at most {:g} times",
        distance_text(d), missed, unit, missed / precision, precision, unit, kPointsFarOutside));
  }
}

}  // namespace

namespace {

// A calibration identifies small errors of the nominal arm, whose effect at the contacts is nearly linear in
// them: the part beyond first order (the tool moved by the errors, less its derivative along them, by central
// differences) more than 1/kPointsFarOutside of the first-order part means errors of the arm's own size.
void check_small_errors(const Robot& robot, const PointContacts& contacts, const PointEvaluation& nominal,
                        const PointCalibration& fit) {
  const Eigen::VectorXd& eps = fit.arm.errors;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(eps.size());
  const double h = 1e-4;
  double first = 0, beyond = 0;
  for (const Eigen::VectorXd& q : contacts.q) {
    const Eigen::Vector3d linear =
        (robot.fk_errors(q, h * eps).translation() - robot.fk_errors(q, -h * eps).translation()) / (2 * h);
    first += linear.squaredNorm();
    beyond += (robot.fk_errors(q, eps).translation() - robot.fk_errors(q, zero).translation() - linear).squaredNorm();
  }
  if (!(std::sqrt(beyond) * kPointsFarOutside > std::sqrt(first))) return;
  const char* unit = to_string(robot.model().length_unit);
  const double n = static_cast<double>(std::max<std::size_t>(contacts.size(), 1));
  throw std::invalid_argument(fmt::format(
      "the robot file does not fit these contacts: its nominal arm spreads them by {:.4g} {} (RMS), and the errors that "
      "would explain it are of the arm's own size: they move the tool at the contacts by {:.4g} {} to first order and by "
      "{:.4g} {} beyond it (expected at most {:g} of the first order: a calibration's errors are small): is it this arm's "
      "robot file and chain?",
      nominal.spread_rms, unit, std::sqrt(first / n), unit, std::sqrt(beyond / n), unit, 1 / kPointsFarOutside));
}

}  // namespace

void check_point_fit(const Robot& robot, const PointContacts& contacts, const std::vector<KnownDistance>& distances,
                     const PointEvaluation& nominal, const PointCalibration& fit) {
  const ChainModel& model = robot.model();
  const char* unit = to_string(model.length_unit);
  check_small_errors(robot, contacts, nominal, fit);
  if (fit.arm.rms_after - numerical_floor(model) > nominal.spread_rms) {
    throw std::invalid_argument(
        fmt::format("the fit is worse than the nominal arm: it spreads the contacts by {:.4g} {} (RMS), the "
                    "nominal arm by {:.4g}: do the known distances belong to these points?",
                    fit.arm.rms_after, unit, nominal.spread_rms));
  }
  const PointEvaluation after = evaluate_points(robot, fit.arm.errors, contacts, distances, fit.arm.joint_terms);
  for (const DistanceError& d : after.distances) check_fit_distance(model, contacts, d, nominal, fit);
  for (std::size_t a = 0; a < after.points.size(); ++a) {
    for (std::size_t b = a + 1; b < after.points.size(); ++b) {
      const double before = distance_of(nominal, static_cast<int>(a), static_cast<int>(b));
      const double moved = distance_of(after, static_cast<int>(a), static_cast<int>(b));
      const double tolerance = kPointsFarOutside * spread_of(nominal, static_cast<int>(a), static_cast<int>(b));
      if (std::abs(moved - before) <= tolerance) continue;
      throw std::invalid_argument(fmt::format(
          "the calibrated arm puts points {} and {} {:.4g} {} apart, where the nominal arm puts them {:.4g} {} apart with an "
          "error "
          "of about {:.3g} (its spread there): expected within {:g} times that (known distances that disagree with each other "
          "rescale or fold the arm)",
          after.points[a].name, after.points[b].name, moved, unit, before, unit, tolerance / kPointsFarOutside, kPointsFarOutside));
    }
  }
}

}  // namespace kinegen::calibration_detail
