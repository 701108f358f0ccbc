// kinegen: the command-line front end. A thin layer: every command parses its
// arguments, calls the runtime, and prints text or one JSON object.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "kinegen/calibration/campaign.hpp"
#include "kinegen/calibration/planning.hpp"
#include "kinegen/calibration/solver.hpp"
#include "kinegen/io/calibrated_file.hpp"
#include "kinegen/kinematics/check.hpp"
#include "kinegen/generator/emit.hpp"
#include "kinegen/identification/identifiability.hpp"
#include "kinegen/ik/ik.hpp"
#include "kinegen/registry/registry.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/io/urdf_file.hpp"
#include "kinegen/io/dh_extraction.hpp"
#include "arguments.hpp"
#include "vision_commands.hpp"

namespace {

using json = nlohmann::ordered_json;

// Bad input: printed as "error: ..." with exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

json units_json(const kinegen::ChainModel& model) {
  return {{"length", kinegen::to_string(model.length_unit)}, {"angle", "rad"}};
}

Eigen::VectorXd parse_joints(const std::string& text, const kinegen::ChainModel& model, bool degrees) {
  const std::vector<double> values = kinegen::cli::parse_numbers(text, -1, "--q");
  if (static_cast<int>(values.size()) != model.dof()) {
    throw UsageError(fmt::format("--q: robot '{}' has {} joints, got {} values", model.name, model.dof(),
                                 values.size()));
  }
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const bool revolute = model.joints[i].type == kinegen::JointType::Revolute;
    q[i] = degrees && revolute ? values[i] * M_PI / 180.0 : values[i];
    if (q[i] < model.joints[i].lower || q[i] > model.joints[i].upper) {
      std::cerr << fmt::format("warning: joint {} ({}) = {} is outside its limits [{}, {}]\n", i + 1,
                               model.joints[i].name, q[i], model.joints[i].lower, model.joints[i].upper);
    }
  }
  return q;
}

json matrix_json(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

void print_matrix(const Eigen::MatrixXd& m, const std::string& indent = "  ") {
  for (int r = 0; r < m.rows(); ++r) {
    std::string line = indent;
    for (int c = 0; c < m.cols(); ++c) {
      const double v = std::abs(m(r, c)) < 5e-9 ? 0.0 : m(r, c);  // no "-0.00000000" for rounding noise
      line += fmt::format("{:>14.8f}", v);
    }
    std::cout << line << "\n";
  }
}

int run_fk(const std::string& robot_name, const std::string& q_text, bool degrees, bool as_json) {
  const auto robot = kinegen::load_robot(robot_name);
  const Eigen::VectorXd q = parse_joints(q_text, robot->model(), degrees);
  const Eigen::Isometry3d pose = robot->fk(q);
  if (as_json) {
    json out = {{"robot", robot->model().name},
                {"backend", robot->backend()},
                {"units", units_json(robot->model())},
                {"q", std::vector<double>(q.data(), q.data() + q.size())},
                {"rotation", matrix_json(pose.linear())},
                {"translation", {pose.translation().x(), pose.translation().y(), pose.translation().z()}}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fmt::format("{} tool pose ({} backend; lengths in {}):\n", robot->model().name, robot->backend(),
                             kinegen::to_string(robot->model().length_unit));
    print_matrix(pose.matrix().topRows(3));
  }
  return 0;
}

int run_jacobian(const std::string& robot_name, const std::string& q_text, bool degrees, bool as_json) {
  const auto robot = kinegen::load_robot(robot_name);
  const Eigen::VectorXd q = parse_joints(q_text, robot->model(), degrees);
  const Eigen::MatrixXd J = robot->jacobian(q);
  const char* length = kinegen::to_string(robot->model().length_unit);
  if (as_json) {
    json out = {{"robot", robot->model().name},
                {"backend", robot->backend()},
                {"units", units_json(robot->model())},
                {"rows", "linear velocity (length/rad or length/length) then angular velocity (rad/rad)"},
                {"q", std::vector<double>(q.data(), q.data() + q.size())},
                {"jacobian", matrix_json(J)}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fmt::format("{} geometric Jacobian in the world frame ({} backend); rows 1-3 linear [{} per joint "
                             "unit], rows 4-6 angular:\n",
                             robot->model().name, robot->backend(), length);
    print_matrix(J);
  }
  return 0;
}

int run_check(const std::string& robot_name, int samples, std::uint64_t seed, bool as_json) {
  const auto robot = kinegen::load_robot(robot_name);
  if (std::string(robot->backend()) != "generated") {
    throw UsageError(fmt::format("robot '{}' from {} is not compiled in (or its file differs from the compiled-in "
                                 "source): there is no generated code to check. Add the file to robots/ and rebuild.",
                                 robot->model().name, robot_name));
  }
  if (samples < 1) throw UsageError("--samples must be at least 1");
  const kinegen::CheckReport report = kinegen::check_against_reference(*robot, samples, seed);
  if (as_json) {
    json functions = json::object();
    for (const auto& f : report.functions) {
      functions[f.function] = {{"max_abs_length", f.max_abs_length},
                               {"max_rel_length", f.max_rel_length},
                               {"max_abs_unitless", f.max_abs_unitless},
                               {"pass", f.pass}};
    }
    json out = {{"robot", report.robot},     {"units", units_json(robot->model())},
                {"samples", report.samples}, {"seed", report.seed},
                {"reach", report.reach},     {"tolerance", report.tolerance},
                {"functions", functions},    {"pass", report.pass}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << fmt::format("{}: generated vs numeric reference, {} random configurations (seed {}), reach {:.6g} {}\n",
                             report.robot, report.samples, report.seed, report.reach,
                             kinegen::to_string(robot->model().length_unit));
    for (const auto& f : report.functions) {
      std::cout << fmt::format("  {:<17} max |d length| {:.3e} (relative {:.3e})  max |d rotation| {:.3e}  {}\n",
                               f.function, f.max_abs_length, f.max_rel_length, f.max_abs_unitless,
                               f.pass ? "ok" : "FAIL");
    }
    std::cout << (report.pass ? "pass" : "FAIL") << fmt::format(" (tolerance {:.0e}; 1e-06 for central differences)\n", report.tolerance);
  }
  return report.pass ? 0 : 1;
}

json combination_json(const kinegen::IdentifiabilityReport& report, const std::vector<std::pair<int, double>>& terms) {
  json out = json::array();
  for (const auto& [j, c] : terms) out.push_back({{"parameter", report.parameters[j].name}, {"coefficient", c}});
  return out;
}

int run_model(const std::string& robot_name, const std::string& measure, bool as_json) {
  const auto robot = kinegen::load_robot(robot_name);
  const auto& model = robot->model();
  const kinegen::Measurement m =
      measure == "pose" ? kinegen::Measurement::Pose : kinegen::Measurement::Position;
  const kinegen::IdentifiabilityReport report = kinegen::analyze_identifiability(model, m);
  const int total = static_cast<int>(report.parameters.size());
  if (as_json) {
    json parameters = json::array();
    for (const auto& p : report.parameters) {
      json entry = {{"name", p.name}, {"frame", p.frame}, {"kept", p.kept}};
      if (!p.kept) {
        entry["rule"] = p.rule;
        entry["explanation"] = p.explanation;
        entry["absorbed_by"] = combination_json(report, p.absorbed_by);
        entry["in_kept"] = combination_json(report, p.in_kept);
      }
      parameters.push_back(entry);
    }
    json out = {{"robot", model.name},
                {"measurement", kinegen::to_string(m)},
                {"units", {{"length", kinegen::to_string(model.length_unit)}, {"angle", "rad"}}},
                {"parameters_total", total},
                {"identifiable", report.kept.size()},
                {"full_rank", report.full_rank},
                {"configurations", report.configurations},
                {"singular_values", std::vector<double>(report.singular_values.data(),
                                                        report.singular_values.data() + report.singular_values.size())},
                {"condition_number", report.condition_number},
                {"parameters", parameters}};
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << fmt::format("{}: error model with {} parameters (E0 after the base, E1..E{} after each link), {} "
                           "measurements\n",
                           model.name, total, model.dof(), kinegen::to_string(m));
  for (const auto& p : report.parameters) {
    if (p.kept) {
      std::cout << fmt::format("  {:<8} kept\n", p.name);
    } else {
      std::cout << fmt::format("  {:<8} eliminated ({}): {}\n", p.name, p.rule, p.explanation);
    }
  }
  std::cout << fmt::format("{} of {} parameters are identifiable (numeric rank of the full error Jacobian over {} "
                           "random configurations: {}); condition number of the scaled kept columns {:.4g}\n",
                           report.kept.size(), total, report.configurations, report.full_rank,
                           report.condition_number);
  return 0;
}

kinegen::Measurement measurement_kind(const std::string& text) {
  return text == "pose" ? kinegen::Measurement::Pose : kinegen::Measurement::Position;
}

// The calibrated (or true) arm in `file` must be `model` plus errors.
void check_same_robot(const kinegen::ChainModel& model, const kinegen::ChainModel& other, const std::string& file) {
  bool same = other.name == model.name && other.dof() == model.dof() && other.length_unit == model.length_unit &&
              other.dh.size() == model.dh.size();
  for (std::size_t i = 0; same && i < model.dh.size(); ++i) {
    same = other.dh[i].a == model.dh[i].a && other.dh[i].d == model.dh[i].d &&
           other.dh[i].alpha == model.dh[i].alpha && other.dh[i].theta == model.dh[i].theta;
  }
  if (!same) {
    throw UsageError(fmt::format("{} describes robot '{}' ({} joints), which does not match '{}' ({} joints) with the "
                                 "same DH table and units",
                                 file, other.name, other.dof(), model.name, model.dof()));
  }
}

int run_simulate(const std::string& robot_name, int poses, double noise, double outliers, double outlier_size,
                 const std::string& measure, std::uint64_t seed, const std::string& truth_out,
                 const std::string& truth_in, const std::string& configurations, double translation_error,
                 double rotation_error_deg, const std::string& out, bool as_json) {
  const auto robot = kinegen::load_robot(robot_name);
  const auto& model = robot->model();
  if (noise < 0 || !std::isfinite(noise)) throw UsageError("--noise must be a non-negative number");
  if (outliers < 0 || outliers > 1) throw UsageError("--outliers is a fraction between 0 and 1");
  std::mt19937_64 rng(seed);
  Eigen::VectorXd truth;
  if (!truth_in.empty()) {
    const kinegen::ChainModel true_arm = kinegen::load_robot_file(truth_in);
    check_same_robot(model, true_arm, truth_in);
    truth = true_arm.errors.size() ? true_arm.errors : Eigen::VectorXd::Zero(6 * (model.dof() + 1));
  } else {
    const double t = translation_error >= 0 ? translation_error : 5e-4 * model.reach();
    truth = kinegen::draw_errors(model, t, rotation_error_deg * M_PI / 180.0, rng);
  }
  std::vector<Eigen::VectorXd> qs;
  if (!configurations.empty()) {
    qs = kinegen::read_configurations(configurations, model);
  } else {
    if (poses < 1) throw UsageError("--poses must be at least 1");
    for (int k = 0; k < poses; ++k) qs.push_back(kinegen::random_configuration(model, rng));
  }
  kinegen::SimulationOptions options;
  options.kind = measurement_kind(measure);
  options.noise = noise;
  options.outlier_fraction = outliers;
  options.outlier_size = outlier_size >= 0 ? outlier_size : 10 * std::max(noise, 1e-6 * model.reach());
  const kinegen::Measurements m = kinegen::simulate_measurements(*robot, truth, qs, options, rng);
  kinegen::write_measurements(out, model, m);
  if (!truth_out.empty()) {
    const std::string text = kinegen::calibrated_robot_text(
        model, truth, "simulated TRUE errors (seed " + std::to_string(seed) + "); hidden from calibration");
    std::ofstream(truth_out + ".tmp") << text;
    std::filesystem::rename(truth_out + ".tmp", truth_out);
  }
  if (as_json) {
    std::cout << json{{"robot", model.name}, {"measurements", out}, {"poses", m.size()},
                      {"measurement", kinegen::to_string(m.kind)}, {"noise", noise}, {"outliers", outliers},
                      {"units", units_json(model)}, {"truth", truth_out}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("simulated {} {} measurements of {} (noise {} {}) -> {}\n", m.size(),
                             kinegen::to_string(m.kind), model.name, noise, kinegen::to_string(model.length_unit), out);
  }
  return 0;
}

int run_calibrate(const std::string& robot_name, const std::string& measurements, const std::string& method,
                  const std::string& loss, const std::string& out, bool as_json) {
  const auto robot = kinegen::load_robot(robot_name);
  const auto& model = robot->model();
  std::vector<std::string> warnings;
  const kinegen::Measurements m = kinegen::read_measurements(measurements, model, &warnings);
  kinegen::CalibrationOptions options;
  options.method = method == "linear" ? kinegen::CalibrationMethod::Linear : kinegen::CalibrationMethod::LevenbergMarquardt;
  options.loss = loss == "huber" ? kinegen::RobustLoss::Huber
                                 : (loss == "cauchy" ? kinegen::RobustLoss::Cauchy : kinegen::RobustLoss::None);
  const kinegen::CalibrationResult r = kinegen::calibrate(*robot, m, options);
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  if (!out.empty()) {
    const std::string text = kinegen::calibrated_robot_text(
        model, r.errors,
        fmt::format("{} {} measurements from {}, method {}, loss {}, residual RMS {:.4g} -> {:.4g} {}", m.size(),
                    kinegen::to_string(m.kind), measurements, method, loss, r.rms_before, r.rms_after,
                    kinegen::to_string(model.length_unit)));
    std::ofstream(out + ".tmp") << text;
    std::filesystem::rename(out + ".tmp", out);
  }
  if (as_json) {
    json parameters = json::array();
    for (int k : r.identifiability.kept) {
      parameters.push_back({{"name", kinegen::error_parameter_name(k)}, {"estimate", r.errors[k]},
                            {"stddev", r.stddev[k]},
                            {"unit", k % 6 >= 3 ? "rad" : kinegen::to_string(model.length_unit)}});
    }
    std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"method", method}, {"loss", loss},
                      {"measurements", m.size()}, {"measurement", kinegen::to_string(m.kind)},
                      {"identifiable", r.identifiability.kept.size()}, {"rms_before", r.rms_before},
                      {"rms_after", r.rms_after}, {"sigma", r.sigma}, {"iterations", r.iterations},
                      {"parameters", parameters}, {"warnings", warnings}, {"calibrated_robot", out}}
                     .dump(2)
              << "\n";
  } else {
    for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
    std::cout << fmt::format("{}: {} {} measurements, {} identifiable parameters, method {} (loss {})\n", model.name,
                             m.size(), kinegen::to_string(m.kind), r.identifiability.kept.size(), method, loss);
    for (int k : r.identifiability.kept) {
      std::cout << fmt::format("  {:<8} {:>14.6g} +- {:<11.3g} {}\n", kinegen::error_parameter_name(k), r.errors[k],
                               r.stddev[k], k % 6 >= 3 ? "rad" : kinegen::to_string(model.length_unit));
    }
    std::cout << fmt::format("position residual RMS {:.4g} -> {:.4g} {} ({} iterations); noise estimate {:.3g}\n",
                             r.rms_before, r.rms_after, kinegen::to_string(model.length_unit), r.iterations, r.sigma);
    if (!out.empty()) std::cout << "calibrated robot written to " << out << "\n";
  }
  return 0;
}

json statistics_json(const kinegen::ErrorStatistics& s) {
  return {{"rms", s.rms}, {"mean", s.mean}, {"max", s.max}, {"p95", s.p95}};
}

int run_validate(const std::string& robot_name, const std::string& calibration, const std::string& measurements,
                 bool as_json) {
  const auto nominal = kinegen::load_robot(robot_name);
  const auto calibrated = kinegen::load_robot(calibration);
  check_same_robot(nominal->model(), calibrated->model(), calibration);
  const kinegen::Measurements m = kinegen::read_measurements(measurements, nominal->model(), nullptr);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6 * (nominal->model().dof() + 1));
  const kinegen::ErrorStatistics a = kinegen::position_errors(*nominal, zero, m);
  const kinegen::ErrorStatistics b = kinegen::position_errors(*calibrated, zero, m);
  const char* unit = kinegen::to_string(nominal->model().length_unit);
  if (as_json) {
    std::cout << json{{"robot", nominal->model().name}, {"units", units_json(nominal->model())}, {"poses", m.size()},
                      {"nominal", statistics_json(a)}, {"calibrated", statistics_json(b)},
                      {"improvement_rms", a.rms / b.rms}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("{}: position error on {} poses ({})\n", nominal->model().name, m.size(), unit);
    std::cout << fmt::format("  {:<11} {:>10} {:>10} {:>10} {:>10}\n", "", "rms", "mean", "p95", "max");
    std::cout << fmt::format("  {:<11} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g}\n", "nominal", a.rms, a.mean, a.p95, a.max);
    std::cout << fmt::format("  {:<11} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g}\n", "calibrated", b.rms, b.mean, b.p95,
                             b.max);
    std::cout << fmt::format("calibration reduces the RMS error {:.1f}x\n", a.rms / b.rms);
  }
  return 0;
}

int run_plan(const std::string& robot_name, int count, const std::string& measure, const std::string& criterion,
             std::uint64_t seed, const std::string& out, bool as_json) {
  const auto robot = kinegen::load_robot(robot_name);
  const auto& model = robot->model();
  if (count < 1) throw UsageError("--count must be at least 1");
  const kinegen::Measurement kind = measurement_kind(measure);
  const auto c = criterion == "O3" ? kinegen::ObservabilityIndex::O3
                                   : (criterion == "O5" ? kinegen::ObservabilityIndex::O5 : kinegen::ObservabilityIndex::O1);
  const auto plan = kinegen::plan_poses(model, kind, count, c, seed);
  kinegen::write_configurations(out, model, plan);
  const auto report = kinegen::analyze_identifiability(model, kind);
  std::mt19937_64 rng(seed + 1);
  std::vector<Eigen::VectorXd> random;
  for (int k = 0; k < count; ++k) random.push_back(kinegen::random_configuration(model, rng));
  const auto op = kinegen::observability(kinegen::scaled_identification_matrix(model, report, plan), count);
  const auto orand = kinegen::observability(kinegen::scaled_identification_matrix(model, report, random), count);
  auto index_json = [](const kinegen::ObservabilityIndices& o) {
    return json{{"O1", o.o1}, {"O2", o.o2}, {"O3", o.o3}, {"O4", o.o4}, {"O5", o.o5}};
  };
  if (as_json) {
    std::cout << json{{"robot", model.name}, {"poses", count}, {"criterion", criterion}, {"out", out},
                      {"planned", index_json(op)}, {"random", index_json(orand)}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("{}: {} poses maximizing {} for {} measurements -> {}\n", model.name, count, criterion,
                             kinegen::to_string(kind), out);
    std::cout << fmt::format("  {:<8} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "", "O1", "O2", "O3", "O4", "O5");
    std::cout << fmt::format("  {:<8} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g}\n", "planned", op.o1, op.o2,
                             op.o3, op.o4, op.o5);
    std::cout << fmt::format("  {:<8} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g} {:>11.4g}\n", "random", orand.o1,
                             orand.o2, orand.o3, orand.o4, orand.o5);
  }
  return 0;
}

int run_ik(const std::string& robot_name, const std::string& xyz, const std::string& rpy, const std::string& matrix,
           const std::string& calibration, const std::string& current, bool position_only, bool as_json) {
  const auto robot = kinegen::load_robot(robot_name);
  const auto& model = robot->model();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  if (!matrix.empty()) {
    const std::vector<double> m = kinegen::cli::parse_numbers(matrix, 12, "--matrix");
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) target.linear()(r, c) = m[4 * r + c];
      target.translation()[r] = m[4 * r + 3];
    }
    if ((target.linear().transpose() * target.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        target.linear().determinant() < 0) {
      throw UsageError("--matrix: the 3 x 3 block is not a rotation (orthonormal, determinant +1) within 1e-6");
    }
  } else {
    if (xyz.empty()) throw UsageError("give the target as --xyz x,y,z [--rpy r,p,y] or as --matrix m11,...,m34");
    const std::vector<double> p = kinegen::cli::parse_numbers(xyz, 3, "--xyz");
    std::vector<double> a = {0, 0, 0};
    if (!rpy.empty()) a = kinegen::cli::parse_numbers(rpy, 3, "--rpy");
    else if (!position_only) throw UsageError("--rpy is required unless --position-only");
    target = kinegen::xyz_rpy(Eigen::Vector3d(p[0], p[1], p[2]), Eigen::Vector3d(a[0], a[1], a[2]));
  }
  kinegen::IkOptions options;
  options.position_only = position_only;
  if (!current.empty()) options.current = parse_joints(current, model, false);
  kinegen::IkResult result = kinegen::solve_ik(*robot, target, options);
  std::string refined_for;
  if (!calibration.empty() && result.reachable) {
    const kinegen::ChainModel calibrated = kinegen::load_robot_file(calibration);
    check_same_robot(model, calibrated, calibration);
    if (calibrated.errors.size()) {
      result = kinegen::refine_for_errors(*robot, calibrated.errors, target, result, options);
      refined_for = calibration;
    }
  }
  const int chosen = kinegen::choose_solution(model, result, options.current);
  const char* unit = kinegen::to_string(model.length_unit);
  if (as_json) {
    json solutions = json::array();
    for (const auto& s : result.solutions) {
      solutions.push_back({{"q", std::vector<double>(s.q.data(), s.q.data() + s.q.size())},
                           {"position_residual", s.position_residual},
                           {"rotation_residual", s.rotation_residual},
                           {"within_limits", s.within_limits},
                           {"wrist_singular", s.wrist_singular},
                           {"shoulder_singular", s.shoulder_singular}});
    }
    std::cout << json{{"robot", model.name}, {"units", units_json(model)}, {"method", result.method},
                      {"code", result.code}, {"reachable", result.reachable}, {"distance_outside", result.distance_outside},
                      {"calibration", refined_for}, {"solutions", solutions}, {"chosen", chosen}}
                     .dump(2)
              << "\n";
  } else if (!result.reachable) {
    std::cout << fmt::format("{}: unreachable: the target lies {:.6g} {} outside the workspace\n", model.name,
                             result.distance_outside, unit);
  } else {
    std::cout << fmt::format("{}: {} solution(s) ({} IK{}{}); joint values in rad{}\n", model.name,
                             result.solutions.size(), result.method, result.code.empty() ? "" : ", " + result.code + " code",
                             refined_for.empty() ? "" : ", refined on the calibrated arm " + refined_for,
                             std::string(model.joints.size() && model.joints[2].type == kinegen::JointType::Prismatic
                                             ? fmt::format(" ({} for prismatic)", unit)
                                             : ""));
    for (std::size_t k = 0; k < result.solutions.size(); ++k) {
      const auto& s = result.solutions[k];
      std::string q;
      for (int i = 0; i < s.q.size(); ++i) q += fmt::format("{:>10.6f}", s.q[i]);
      std::cout << fmt::format("  {} {}{}  residual {:.1e} {} / {:.1e} rad{}{}{}\n",
                               static_cast<int>(k) == chosen ? "*" : " ", k + 1, q, s.position_residual, unit,
                               s.rotation_residual, s.within_limits ? "" : "  OUTSIDE LIMITS",
                               s.wrist_singular ? "  wrist singular (joint 4 kept)" : "",
                               s.shoulder_singular ? "  shoulder singular" : "");
    }
    if (chosen >= 0) std::cout << fmt::format("chosen: {} (*)\n", chosen + 1);
  }
  return result.reachable ? 0 : 1;
}

int run_generate(const std::string& file, const std::string& out_dir, const std::string& base, const std::string& tip,
                 bool as_json) {
  const bool urdf = file.size() > 5 && file.compare(file.size() - 5, 5, ".urdf") == 0;
  if (!urdf && (!base.empty() || !tip.empty())) throw UsageError("--base/--tip: only for URDF files");
  const kinegen::ChainModel model = urdf ? kinegen::load_urdf_file(file, base, tip) : kinegen::load_robot_file(file);
  const auto files = kinegen::gen::generate(model, file);
  kinegen::gen::write_generated(files, out_dir);
  const std::string dir = out_dir + "/" + model.name;
  if (as_json) {
    std::cout << json{{"robot", model.name},
                      {"header", dir + "/" + model.name + ".hpp"},
                      {"manifest", dir + "/manifest.json"},
                      {"manifest_content", json::parse(files.manifest)}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << fmt::format("generated {0}/{1}.hpp and {0}/manifest.json\n", dir, model.name);
    const json ik = json::parse(files.manifest)["inverse_kinematics"];
    if (ik["analytic"].get<bool>()) {
      std::cout << fmt::format("analytic IK: ik(), {} method, joint 3 from a {} equation of degree {}\n",
                               ik["method"].get<std::string>(), ik["joint3_equation"].get<std::string>(),
                               ik["degree"].get<int>());
    } else {
      std::cout << fmt::format("no analytic IK: {}; numeric IK (kinegen ik, kinegen::numeric_ik) applies\n",
                               ik["reason"].get<std::string>());
    }
  }
  return 0;
}

int run_robots(bool as_json) {
  json list = json::array();
  for (const std::string& name : kinegen::compiled_robot_names()) {
    const auto robot = kinegen::load_robot(name);
    const auto& m = robot->model();
    list.push_back({{"name", name}, {"dof", m.dof()}, {"source", m.source_path}, {"description", m.description},
                    {"units", units_json(m)}});
    if (!as_json) {
      std::cout << fmt::format("{:<10} {} joints  {:<8} {:<20} {}\n", name, m.dof(),
                               m.convention ? kinegen::to_string(*m.convention) : "chain", m.source_path,
                               m.description);
    }
  }
  if (as_json) std::cout << json{{"robots", list}}.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kinegen: generated, verified kinematics for serial arms"};
  app.require_subcommand(1);
  bool as_json = false;
  bool degrees = false;
  std::string robot, q_text, file, out_dir = "generated";
  int samples = 1000;
  std::uint64_t seed = 1;

  auto* generate = app.add_subcommand("generate", "Generate C++ kinematics from a robot file");
  generate->add_option("FILE", file, "Robot file (YAML)")->required();
  generate->add_option("--out", out_dir, "Output directory (files go to DIR/<name>/)");
  std::string base_link, tip_link, urdf_name;
  generate->add_option("--base", base_link, "URDF: the chain's base link");
  generate->add_option("--tip", tip_link, "URDF: the chain's tip link");
  auto* robots = app.add_subcommand("robots", "List the compiled-in robots");
  auto* fk = app.add_subcommand("fk", "Forward kinematics: tool pose in the world frame");
  auto* jacobian = app.add_subcommand("jacobian", "Geometric Jacobian of the tool point in the world frame");
  for (auto* cmd : {fk, jacobian}) {
    cmd->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
    cmd->add_option("--q", q_text, "Joint values q1,...,qn (radians; the file's length unit for prismatic)")
        ->required();
    cmd->add_flag("--deg", degrees, "Revolute joint values are in degrees");
  }
  auto* check = app.add_subcommand("check", "Compare generated code with the numeric reference");
  check->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  check->add_option("--samples", samples, "Random configurations inside the limits");
  check->add_option("--seed", seed, "Random seed");
  auto* model_cmd = app.add_subcommand("model", "Error model: which parameters a measurement can identify, and why");
  std::string measure = "position";
  model_cmd->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  model_cmd->add_option("--measure", measure, "position or pose")->check(CLI::IsMember({"position", "pose"}));
  auto* simulate = app.add_subcommand("simulate", "Simulate a measurement campaign on an arm with hidden errors");
  int poses = 100;
  double noise = 0, outliers = 0, outlier_size = -1, translation_error = -1, rotation_error = 0.15;
  std::string truth_out, truth_in, configurations, out, measurements, method = "lm", loss = "none", calibration;
  simulate->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  simulate->add_option("--poses", poses, "Number of random configurations inside the limits");
  simulate->add_option("--configurations", configurations, "CSV of configurations to use instead (q1..qn)");
  simulate->add_option("--noise", noise, "Gaussian measurement noise per coordinate (length unit)")->required();
  simulate->add_option("--outliers", outliers, "Fraction of gross outliers");
  simulate->add_option("--outlier-size", outlier_size, "Outlier size per coordinate (default 10 x noise)");
  simulate->add_option("--measure", measure, "position or pose")->check(CLI::IsMember({"position", "pose"}));
  simulate->add_option("--seed", seed, "Random seed");
  simulate->add_option("--translation-error", translation_error, "True error sigma per frame (default 5e-4 x reach)");
  simulate->add_option("--rotation-error", rotation_error, "True rotation error sigma per frame, degrees");
  auto* truth_group = simulate->add_option_group("truth");
  truth_group->add_option("--truth-out", truth_out, "Write the true arm as a robot file");
  truth_group->add_option("--truth-in", truth_in, "Use the true errors of this robot file");
  truth_group->require_option(0, 1);
  simulate->add_option("--out", out, "Measurement CSV")->required();

  auto* calibrate = app.add_subcommand("calibrate", "Identify the error parameters from measurements");
  calibrate->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  calibrate->add_option("--measurements", measurements, "Measurement CSV")->required();
  calibrate->add_option("--method", method, "linear (the seed's) or lm (Ceres)")->check(CLI::IsMember({"linear", "lm"}));
  calibrate->add_option("--loss", loss, "Robust loss for lm")->check(CLI::IsMember({"none", "huber", "cauchy"}));
  calibrate->add_option("--out", out, "Write the calibrated robot file");

  auto* validate = app.add_subcommand("validate", "Nominal vs calibrated position error on held-out measurements");
  validate->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  validate->add_option("--calibration", calibration, "Calibrated robot file")->required();
  validate->add_option("--measurements", measurements, "Held-out measurement CSV")->required();

  auto* plan = app.add_subcommand("plan-poses", "Choose calibration poses that maximize observability");
  int count = 50;
  std::string criterion = "O1";
  plan->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  plan->add_option("--count", count, "Number of poses");
  plan->add_option("--measure", measure, "position or pose")->check(CLI::IsMember({"position", "pose"}));
  plan->add_option("--criterion", criterion, "O1, O3 or O5")->check(CLI::IsMember({"O1", "O3", "O5"}));
  plan->add_option("--seed", seed, "Random seed");
  plan->add_option("--out", out, "Configuration CSV")->required();

  auto* ik = app.add_subcommand("ik", "Inverse kinematics: every solution, flags, residuals and the chosen one");
  std::string xyz, rpy, matrix, current;
  bool position_only = false;
  ik->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  ik->add_option("--xyz", xyz, "Target position x,y,z (length unit)");
  ik->add_option("--rpy", rpy, "Target orientation roll,pitch,yaw (rad; fixed axes x, y, z as in URDF)");
  ik->add_option("--matrix", matrix, "Target as the 3 x 4 [R | p], row by row");
  ik->add_option("--calibration", calibration, "Calibrated robot file: refine the solutions for the real arm");
  ik->add_option("--current", current, "Current joint values q1,...,qn (rad)");
  ik->add_flag("--position-only", position_only, "Orientation free");

  auto* demo = app.add_subcommand("demo", "The main job: the TA-40 calibrated vision pipeline on the simulated site, with a report");
  std::string pixel;
  bool quick = false;
  out = "";
  demo->add_option("ROBOT", robot, "Robot (the scene is built for the TA-40)")->required();
  demo->add_option("--out", out, "Report directory (default out/demo)");
  demo->add_option("--seed", seed, "Seed of the hidden errors, the scene and the noise");
  demo->add_option("--pixel", pixel, "Operator's pick u,v in the left image (default: valve V-102's hub)");
  demo->add_flag("--quick", quick, "Smaller run (fewer views, 2x2 anti-aliasing), as in the test suite");
  auto* cameras_cmd = app.add_subcommand("calibrate-cameras", "Stereo camera calibration from chessboard image pairs");
  std::string left_glob, right_glob, board = "9x6", unit = "mm", cameras, draw, match_model = "fundamental", left, right;
  double square = 0;
  cameras_cmd->add_option("--left", left_glob, "Left images (glob, e.g. 'left*.jpg')")->required();
  cameras_cmd->add_option("--right", right_glob, "Right images (glob), paired with the left ones in sorted order")->required();
  cameras_cmd->add_option("--board", board, "Inner corners COLSxROWS");
  cameras_cmd->add_option("--square", square, "Square size (length unit)")->required();
  cameras_cmd->add_option("--unit", unit, "Length unit of --square: mm or m")->check(CLI::IsMember({"mm", "m"}));
  cameras_cmd->add_option("--out", out, "Camera file to write")->required();
  auto* match_cmd = app.add_subcommand("match", "SIFT + Hough + RANSAC correspondence between two images");
  match_cmd->add_option("IMG1", left, "First image")->required();
  match_cmd->add_option("IMG2", right, "Second image")->required();
  match_cmd->add_option("--model", match_model, "epipolar, fundamental, homography or affine")
      ->check(CLI::IsMember({"epipolar", "fundamental", "homography", "affine"}));
  match_cmd->add_option("--cameras", cameras, "Camera file (required for epipolar; undistorts for the others)");
  match_cmd->add_option("--draw", draw, "Write the numbered match lines to this image");
  auto* locate = app.add_subcommand("locate", "3D points of a stereo pair in the robot's base frame, with uncertainty");
  locate->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  locate->add_option("--left", left, "Left image")->required();
  locate->add_option("--right", right, "Right image")->required();
  locate->add_option("--q", q_text, "Joint values at capture (rad)")->required();
  locate->add_option("--cameras", cameras, "Camera file with tool_from_left")->required();
  locate->add_option("--calibration", calibration, "Calibrated robot file (identified errors)");

  auto* reach = app.add_subcommand("reach", "The operator's step: joint angles that put the tool on a picked image point");
  reach->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  reach->add_option("--pixel", pixel, "Picked pixel u,v in the left image")->required();
  reach->add_option("--left", left, "Left image")->required();
  reach->add_option("--right", right, "Right image")->required();
  reach->add_option("--q", q_text, "Joint values at capture (rad)")->required();
  reach->add_option("--cameras", cameras, "Camera file with tool_from_left")->required();
  reach->add_option("--calibration", calibration, "Calibrated robot file (identified errors)");
  auto* hand_eye = app.add_subcommand("hand-eye", "A_C (left camera in the tool frame) from board images at several arm poses");
  std::string images, poses_file;
  hand_eye->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  hand_eye->add_option("--images", images, "Left-camera images of a fixed board (glob; sorted order)")->required();
  hand_eye->add_option("--poses", poses_file, "CSV of the joint values (q1..qn, rad) of each image, same order")->required();
  hand_eye->add_option("--cameras", cameras, "Camera file (intrinsics); A_C is written into it")->required();
  hand_eye->add_option("--board", board, "Inner corners COLSxROWS");
  hand_eye->add_option("--square", square, "Square size (length unit)")->required();
  hand_eye->add_option("--calibration", calibration, "Calibrated robot file (tool poses from the identified arm)");
  hand_eye->add_option("--out", out, "Camera file to write (default: update --cameras)");
  auto* urdf_cmd = app.add_subcommand("urdf", "Write a URDF of a robot (for viewing a DH robot in common robotics tools)");
  urdf_cmd->add_option("ROBOT", robot, "Compiled-in robot name or robot file")->required();
  urdf_cmd->add_option("--name", urdf_name, "Robot name in the URDF (default: the robot's)");
  urdf_cmd->add_option("--out", out, "File to write (default: standard output)");

  auto* dh_cmd = app.add_subcommand("dh", "The equivalent standard DH table (a robot file) of a URDF chain or any robot");
  dh_cmd->add_option("FILE", file, "URDF file, robot file or compiled-in robot")->required();
  dh_cmd->add_option("--base", base_link, "URDF: the chain's base link");
  dh_cmd->add_option("--tip", tip_link, "URDF: the chain's tip link");
  dh_cmd->add_option("--out", out, "File to write (default: standard output)");

  for (auto* cmd : {generate, robots, fk, jacobian, check, model_cmd, simulate, calibrate, validate, plan, ik, demo,
                    cameras_cmd, match_cmd, locate, reach, hand_eye}) {
    cmd->add_flag("--json", as_json, "Print one JSON object");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*generate) return run_generate(file, out_dir, base_link, tip_link, as_json);
    if (*dh_cmd) {
      const bool urdf = file.size() > 5 && file.compare(file.size() - 5, 5, ".urdf") == 0;
      const kinegen::ChainModel model = urdf ? kinegen::load_urdf_file(file, base_link, tip_link) : kinegen::load_robot(file)->model();
      std::string why;
      const auto text = kinegen::dh_robot_text(model, &why);
      if (!text) {
        std::cerr << "error: " << file << ": not DH-representable: " << why << "\n";
        return 1;
      }
      kinegen::cli::print_or_write(*text, out);
      return 0;
    }
    if (*urdf_cmd) {
      kinegen::ChainModel model = kinegen::load_robot(robot)->model();
      if (!urdf_name.empty()) model.name = urdf_name;
      const std::string text = kinegen::urdf_text(model);
      kinegen::cli::print_or_write(text, out);
      return 0;
    }
    if (*robots) return run_robots(as_json);
    if (*fk) return run_fk(robot, q_text, degrees, as_json);
    if (*jacobian) return run_jacobian(robot, q_text, degrees, as_json);
    if (*check) return run_check(robot, samples, seed, as_json);
    if (*model_cmd) return run_model(robot, measure, as_json);
    if (*simulate) {
      return run_simulate(robot, poses, noise, outliers, outlier_size, measure, seed, truth_out, truth_in,
                          configurations, translation_error, rotation_error, out, as_json);
    }
    if (*calibrate) return run_calibrate(robot, measurements, method, loss, out, as_json);
    if (*validate) return run_validate(robot, calibration, measurements, as_json);
    if (*plan) return run_plan(robot, count, measure, criterion, seed, out, as_json);
    if (*ik) return run_ik(robot, xyz, rpy, matrix, calibration, current, position_only, as_json);
    if (*demo) return kinegen::cli::run_demo(robot, out.empty() ? "out/demo" : out, seed, pixel, quick, as_json);
    if (*cameras_cmd) return kinegen::cli::run_calibrate_cameras(left_glob, right_glob, board, square, unit, out, as_json);
    if (*match_cmd) return kinegen::cli::run_match(left, right, match_model, cameras, draw, as_json);
    if (*locate) return kinegen::cli::run_locate(robot, left, right, q_text, cameras, calibration, as_json);
    if (*hand_eye) {
      return kinegen::cli::run_hand_eye(robot, images, poses_file, cameras, board, square, calibration, out, as_json);
    }
    if (*reach) return kinegen::cli::run_reach(robot, pixel, left, right, q_text, cameras, calibration, as_json);
  } catch (const kinegen::RobotFileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const kinegen::UnknownRobot& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const kinegen::MeasurementFileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
