// kinegen: the command-line front end. A thin layer: every command parses its
// arguments, calls the runtime, and prints text or one JSON object.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "kinegen/check.hpp"
#include "kinegen/generator/emit.hpp"
#include "kinegen/identifiability.hpp"
#include "kinegen/robot.hpp"
#include "kinegen/robot_file.hpp"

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
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0') {
      throw UsageError(fmt::format("--q: '{}' is not a number (value {})", item, values.size() + 1));
    }
    if (!std::isfinite(v)) throw UsageError(fmt::format("--q: value {} is not finite", values.size() + 1));
    values.push_back(v);
    start = comma + 1;
  }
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

int run_generate(const std::string& file, const std::string& out_dir, bool as_json) {
  const kinegen::ChainModel model = kinegen::load_robot_file(file);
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
  for (auto* cmd : {generate, robots, fk, jacobian, check, model_cmd}) {
    cmd->add_flag("--json", as_json, "Print one JSON object");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*generate) return run_generate(file, out_dir, as_json);
    if (*robots) return run_robots(as_json);
    if (*fk) return run_fk(robot, q_text, degrees, as_json);
    if (*jacobian) return run_jacobian(robot, q_text, degrees, as_json);
    if (*check) return run_check(robot, samples, seed, as_json);
    if (*model_cmd) return run_model(robot, measure, as_json);
  } catch (const kinegen::RobotFileError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const kinegen::UnknownRobot& e) {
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
