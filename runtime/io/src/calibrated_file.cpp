#include "kinegen/io/calibrated_file.hpp"

#include "calibrated_read_back.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "kinegen/core/error_model.hpp"
#include "kinegen/io/measurement_file.hpp"
#include "kinegen/io/robot_file.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/kinematics/numeric_reference.hpp"

namespace kinegen {

namespace {

bool is_kinegen_comment(const std::string& line) {
  return line.rfind("# Calibrated by kinegen", 0) == 0 || line.rfind("# The nominal arm these errors were identified on", 0) == 0 ||
         line.rfind("# Identified error parameters (translations in", 0) == 0 ||
         line.rfind("# Non-geometric joint terms (kinegen calibrate --terms)", 0) == 0 ||
         line.rfind("# The registration (kinegen calibrate)", 0) == 0;
}

// `text` (a robot file that parsed) without its top-level `errors` section and
// the comment kinegen writes above one, found by the YAML positions of the
// top-level keys (so a section written by hand or a changed comment goes too).
// With `emit`, or for a document in flow style on shared lines, the document
// as yaml-cpp read it is emitted again instead (comments are lost).
std::string without_errors(const std::string& text, bool emit) {
  const YAML::Node root = YAML::Load(text);
  std::vector<int> key_lines, section_lines;
  for (const auto& entry : root) {
    key_lines.push_back(entry.first.Mark().line);
    const std::string& key = entry.first.Scalar();
    if (key == "errors" || key == "joint_terms" || key == "nominal_hash" || key == "registration") {
      section_lines.push_back(entry.first.Mark().line);
    }
  }
  std::sort(key_lines.begin(), key_lines.end());
  if (emit || std::adjacent_find(key_lines.begin(), key_lines.end()) != key_lines.end()) {
    YAML::Node copy = YAML::Clone(root);
    copy.remove("errors");
    copy.remove("joint_terms");
    copy.remove("nominal_hash");
    copy.remove("registration");
    YAML::Emitter out;
    out << copy;
    return std::string(out.c_str()) + "\n";
  }
  // Each section runs from its key's line to the next top-level key (or the end).
  std::vector<std::pair<int, int>> removed;
  for (int start : section_lines) {
    const auto next = std::upper_bound(key_lines.begin(), key_lines.end(), start);
    removed.emplace_back(start, next == key_lines.end() ? std::numeric_limits<int>::max() : *next);
  }
  std::istringstream in(text);
  std::string kept;
  int number = 0;
  for (std::string line; std::getline(in, line); ++number) {
    const bool in_section =
        std::any_of(removed.begin(), removed.end(), [&](const auto& r) { return number >= r.first && number < r.second; });
    if (!in_section && !is_kinegen_comment(line)) kept += line + "\n";
  }
  while (kept.size() >= 2 && kept[kept.size() - 1] == '\n' && kept[kept.size() - 2] == '\n') kept.pop_back();
  return kept;
}

std::string list(const Eigen::VectorXd& v) {
  std::string text;
  for (int i = 0; i < v.size(); ++i) text += (i ? ", " : "") + number_text(v[i]);
  return "[" + text + "]";
}

std::string terms_section(const JointTerms& t) {
  if (t.empty()) return "";
  std::string text =
      "# Non-geometric joint terms (kinegen calibrate --terms): the joint moves to q + compliance tau(q) + sine sin(q) + cosine "
      "cos(q).\njoint_terms:\n";
  if (t.compliance.size()) text += "  compliance: " + list(t.compliance) + "\n";
  if (t.sine.size()) text += "  sine: " + list(t.sine) + "\n";
  if (t.cosine.size()) text += "  cosine: " + list(t.cosine) + "\n";
  return text;
}

// A section of error parameters by name in the file's units (0 ones left out).
std::string error_lines(const ChainModel& model, const Eigen::VectorXd& errors) {
  const double to_file = model.file_angle_unit == AngleUnit::Degree ? 180.0 / M_PI : 1.0;
  std::string text;
  for (int i = 0; i < errors.size(); ++i) {
    if (errors[i] == 0) continue;
    text += "  " + error_parameter_name(i) + ": " + number_text(errors[i] * (is_rotation_parameter(i) ? to_file : 1.0)) + "\n";
  }
  return text;
}

std::string registration_section(const ChainModel& model, const Eigen::VectorXd& registration) {
  if (registration.size() == 0) return "";
  return "# The registration (kinegen calibrate): the nominal joints with the base and tool alone fitted on the same training "
         "data, validate's registration row (not part of this arm).\nregistration:" +
         std::string(registration.isZero(0) ? " {}\n" : "\n") + error_lines(model, registration);
}

std::string with_errors(const ChainModel& model, const ChainModel& total, const Eigen::VectorXd& registration,
                        const std::string& comment, bool emit) {
  std::string text = without_errors(model.source_text, emit);
  if (!text.empty() && text.back() != '\n') text += "\n";
  text += "\n# Calibrated by kinegen: " + comment +
          "\n# The nominal arm these errors were identified on (kinegen refuses them for another).\nnominal_hash: " +
          nominal_hash_of(model) + "\n# Identified error parameters (translations in " + to_string(model.length_unit) +
          ", rotations in " + to_string(model.file_angle_unit) + ").\nerrors:\n";
  text += error_lines(model, total.errors);
  return text + terms_section(total.joint_terms) + registration_section(model, registration);
}

// Whether `text` reads back as `total`: the same errors, and the same arm.
bool reads_back_as(const std::string& text, const ChainModel& total) {
  try {
    const ChainModel reread = parse_robot_text(text, total.source_path.empty() ? "calibrated.yaml" : total.source_path);
    return reread.errors.size() == total.errors.size() && calibrated_detail::same_calibrated_arm(reread, total);
  } catch (const FileError&) {
    return false;
  }
}

}  // namespace

bool calibrated_detail::same_calibrated_arm(const ChainModel& reread, const ChainModel& total) {
  const int n = total.dof();
  if (reread.dof() != n || joint_term_coefficients(reread.joint_terms, n) != joint_term_coefficients(total.joint_terms, n))
    return false;
  const auto a = with_joint_terms(numeric_robot(reread), reread.joint_terms);
  const auto b = with_joint_terms(numeric_robot(total), total.joint_terms);
  std::vector<Eigen::VectorXd> qs = {Eigen::VectorXd::Zero(n), total.lower_limits(), total.upper_limits()};
  std::mt19937_64 rng(1);
  for (int k = 0; k < 20; ++k) qs.push_back(random_configuration(total, rng));
  const double tolerance = 1e-9 * std::max(1.0, total.reach());
  for (const Eigen::VectorXd& q : qs) {
    const Eigen::Matrix4d d = a->fk(q).matrix() - b->fk(q).matrix();
    if (!(d.cwiseAbs().maxCoeff() <= tolerance)) return false;
  }
  return true;
}

std::string calibrated_robot_text(const ChainModel& model, const Eigen::VectorXd& errors, const std::string& comment) {
  return calibrated_robot_text(model, errors, {}, comment);
}

std::string calibrated_robot_text(const ChainModel& model, const Eigen::VectorXd& errors, const JointTerms& new_terms,
                                  const std::string& comment, const Eigen::VectorXd& registration) {
  // Identified on top of the file's own terms (load_robot applies them): the file gets their sum.
  const JointTerms terms = joint_terms_sum(model.joint_terms, new_terms, model.dof());
  if (!errors.allFinite() || !joint_term_coefficients(terms, model.dof()).allFinite()) {
    throw std::logic_error("kinegen: the identified errors or joint terms of '" + model.name +
                           "' are not finite numbers: no calibrated file");
  }
  if (model.urdf_loop) return calibrated_loop_urdf_text(model, errors, terms, comment);
  if (!model.urdf_tip.empty()) return calibrated_urdf_text(model, errors, terms, comment, registration);
  ChainModel total = model;
  apply_errors(total, errors);
  total.joint_terms = terms;
  Eigen::VectorXd registered_errors;           // a start's own registration is not this calibration's
  if (registration.size() == errors.size()) {  // on top of the start's own errors, as `errors` are: their composition
    ChainModel registered = model;
    apply_errors(registered, registration);
    registered_errors = registered.errors;
  }
  // The source text with its comments, unless yaml-cpp reads that edit
  // differently (a hand-edited file with unusual layout): then the document as
  // it was read, emitted again.
  std::string text = with_errors(model, total, registered_errors, comment, false);
  if (reads_back_as(text, total)) return text;
  text = with_errors(model, total, registered_errors, comment, true);
  if (!reads_back_as(text, total)) {
    throw std::logic_error("kinegen: the calibrated file for '" + model.name + "' does not read back as the calibrated arm");
  }
  return text;
}

}  // namespace kinegen
