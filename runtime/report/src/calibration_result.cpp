#include "kinegen/report/calibration_result.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "kinegen/core/error_model.hpp"
#include "kinegen/core/chain_model.hpp"
#include "kinegen/identification/parameter_levels.hpp"
#include "kinegen/report/calibration_report.hpp"
#include "kinegen/report/camera_report.hpp"

namespace kinegen::report {

namespace {

using json = nlohmann::ordered_json;

bool held_by_prior(const CalibrationResult& r, const std::string& name) {
  return std::find(r.held_by_prior.begin(), r.held_by_prior.end(), name) != r.held_by_prior.end();
}

std::string unit_of(const CalibrationSummary& s, int k) { return is_rotation_parameter(k) ? "rad" : s.length_unit; }

json units_json(const CalibrationSummary& s) {
  json units = {{"length", s.length_unit}, {"angle", "rad"}};
  if (s.pixels) units["pixels"] = "px";
  return units;
}

// The identified parameters, those held, and those eliminated with their rules.
void add_parameters(const CalibrationSummary& s, json& j) {
  const CalibrationResult& r = *s.result;
  json parameters = json::array(), held = json::array(), eliminated = json::array();
  for (int k : r.identifiability.kept) {
    const std::string name = error_parameter_name(k);
    json p = {{"name", name},          {"frame", error_frame(k)}, {"estimate", r.errors[k]},
              {"stddev", r.stddev[k]}, {"unit", unit_of(s, k)},   {"held_by_prior", held_by_prior(r, name)}};
    if (s.describe_frame) p["in_tree"] = s.describe_frame(error_frame(k));
    parameters.push_back(p);
    if (held_by_prior(r, name)) {
      held.push_back({{"name", name},
                      {"rule", "prior"},
                      {"explanation", "the relevance prior holds it at nominal: the data determine it less than 5 %"}});
    }
  }
  for (const ErrorParameter& p : r.identifiability.parameters) {
    if (p.kept) continue;
    json e = {{"name", p.name}, {"frame", p.frame}, {"rule", p.rule}, {"explanation", p.explanation}, {"absorbed", p.absorption}};
    if (s.describe_frame) e["in_tree"] = s.describe_frame(p.frame);
    eliminated.push_back(e);
  }
  json poorly = json::array();
  for (const PoorlyObservable& p : r.poorly_observable)
    poorly.push_back({{"name", p.name}, {"variance_inflation", p.variance_inflation}});
  j["identifiable"] = r.identifiability.kept.size();
  j["parameters"] = parameters;
  j["held"] = held;
  j["eliminated"] = eliminated;
  j["poorly_observable"] = poorly;
  // The level or list identified (calibrate --parameters, --fix) and what it holds of the full model at its start values.
  json unreached = json::array();
  for (int c : r.choice.unreached) unreached.push_back(error_parameter_name(c));
  j["parameter_level"] = {
      {"level", r.choice.level}, {"identifiable_in_full", r.choice.identifiable_in_full}, {"held_at_start", unreached}};
}

json mounts_json(const CalibrationSummary& s) {
  json out = json::array();
  for (const IdentifiedMount& m : s.mounts) {
    json j = {{"kind", m.kind}, {"name", m.name}, {"parent", m.parent}};
    j.update(pose_json(m.pose, m.stddev));
    if (m.rows > 0) j["rows"] = m.rows;
    if (m.rms_after >= 0) j["rms_after"] = m.rms_after;
    out.push_back(j);
  }
  return out;
}

json points_json(const CalibrationSummary& s) {
  json out = json::array();
  for (const IdentifiedPoint& p : s.points) {
    json j = {{"name", p.name},
              {"parent", p.parent},
              {"rows", p.rows},
              {"position", {p.position.x(), p.position.y(), p.position.z()}},
              {"stddev", {p.stddev.x(), p.stddev.y(), p.stddev.z()}}};
    if (p.spread_rms >= 0) j["spread_rms"] = p.spread_rms;
    if (p.rms_before >= 0) j["rms_before"] = p.rms_before;
    if (p.rms_after >= 0) j["rms_after"] = p.rms_after;
    if (p.estimated_sigma > 0) j["estimated_sigma"] = p.estimated_sigma;
    out.push_back(j);
  }
  return out;
}

json termination_json(const CalibrationSummary& s) {
  const CalibrationResult& r = *s.result;
  return {{"method", to_string(s.method)}, {"loss", to_string(s.loss)},  {"status", to_string(r.termination)},
          {"converged", r.converged()},    {"iterations", r.iterations}, {"message", r.termination_message}};
}

std::string parameter_lines(const CalibrationSummary& s) {
  const CalibrationResult& r = *s.result;
  std::string out;
  auto described = [&](int frame) { return s.describe_frame ? " " + s.describe_frame(frame) : std::string(); };
  for (int k : r.identifiability.kept) {
    const std::string name = error_parameter_name(k);
    if (held_by_prior(r, name)) {
      out += fmt::format("  {:<8} held at nominal by the prior (the data determine it less than 5 %){}\n", name,
                         described(error_frame(k)));
    } else {
      out += fmt::format("  {:<8} {:>14.6g} +- {:<11.3g} {}{}\n", name, r.errors[k], r.stddev[k], unit_of(s, k),
                         described(error_frame(k)));
    }
  }
  // The eliminated ones, one line per rule (the JSON gives each one's explanation).
  std::vector<std::string> rules;
  for (const ErrorParameter& p : r.identifiability.parameters) {
    if (!p.kept && std::find(rules.begin(), rules.end(), p.rule) == rules.end()) rules.push_back(p.rule);
  }
  for (const std::string& rule : rules) {
    std::string names;
    for (const ErrorParameter& p : r.identifiability.parameters) {
      if (!p.kept && p.rule == rule) names += (names.empty() ? "" : ", ") + p.name;
    }
    out += fmt::format("  not identifiable ({}): {}\n", rule, names);
  }
  return out;
}

std::string mount_lines(const CalibrationSummary& s) {
  std::string out;
  for (const IdentifiedMount& m : s.mounts) {
    const Eigen::Vector3d t = m.pose.translation(), r = rpy_of(m.pose.linear());
    out += fmt::format("  {} {} in {}", m.kind == "sensor-frame" ? "sensor frame" : m.kind + " mount", m.name, m.parent);
    if (m.rows > 0) out += fmt::format(" ({} rows)", m.rows);
    out += fmt::format(": xyz ({:.6g}, {:.6g}, {:.6g}) +- ({:.2g}, {:.2g}, {:.2g}) {}, rpy ({:.6f}, {:.6f}, {:.6f}) rad", t.x(),
                       t.y(), t.z(), m.stddev[3], m.stddev[4], m.stddev[5], s.length_unit, r.x(), r.y(), r.z());
    if (m.rms_after >= 0) out += fmt::format(", residual RMS {:.4g} {}", m.rms_after, s.residual_unit);
    out += "\n";
  }
  for (const IdentifiedPoint& p : s.points) {
    out += fmt::format("  point {} ({} rows): ({:.6g}, {:.6g}, {:.6g}) +- ({:.2g}, {:.2g}, {:.2g}) {}", p.name, p.rows,
                       p.position.x(), p.position.y(), p.position.z(), p.stddev.x(), p.stddev.y(), p.stddev.z(), s.length_unit);
    if (p.parent != "world") out += " on the " + p.parent;
    if (p.spread_rms >= 0) out += fmt::format(", spread {:.4g} {}", p.spread_rms, s.length_unit);
    if (p.rms_after >= 0) {
      out += fmt::format(", residual RMS {}{:.4g} {}", p.rms_before >= 0 ? fmt::format("{:.4g} -> ", p.rms_before) : "",
                         p.rms_after, s.residual_unit);
    }
    if (p.estimated_sigma > 0) out += fmt::format(", weighted by its level {:.4g} {}", p.estimated_sigma, s.length_unit);
    out += "\n";
  }
  return out;
}

// The files written, in words.
std::string output_lines(const CalibrationSummary& s) {
  std::string out;
  for (const auto& [key, path] : s.outputs) {
    if (path.empty()) continue;
    if (key == "calibrated_robot") out += "calibrated robot written to " + path + "\n";
    if (key == "report") out += "report written to " + path + "/report.html\n";
    if (key == "cameras") out += "camera mount written to " + path + "\n";
    if (key == "sensor_frames") out += "sensor frames written to " + path + "\n";
    if (key == "tool_points") out += "tool points written to " + path + "\n";
  }
  return out;
}

}  // namespace

CalibrationSummary summary_of(const ChainModel& model, CalibrationKind mode, const CalibrationResult& result) {
  CalibrationSummary s;
  s.result = &result;
  s.robot = model.name;
  s.mode = mode;
  s.length_unit = to_string(model.length_unit);
  s.residual = "position residual RMS";
  s.residual_unit = s.length_unit;
  s.rms_before = result.rms_before;
  s.rms_after = result.rms_after;
  s.warnings = result.warnings;
  return s;
}

void set_output(CalibrationSummary& s, const std::string& key, const std::string& path) {
  for (auto& [k, p] : s.outputs) {
    if (k == key) {
      p = path;
      return;
    }
  }
  s.outputs.emplace_back(key, path);
}

json calibration_json(const CalibrationSummary& s) {
  const CalibrationResult& r = *s.result;
  json j = {{"schema", kCalibrationSchema},
            {"schema_version", kCalibrationSchemaVersion},
            {"robot", s.robot},
            {"mode", to_string(s.mode)},
            {"units", units_json(s)},
            {"measurement", s.measurement},
            {"measurements", s.measurements},
            {"sources", s.sources}};
  add_parameters(s, j);
  j["joint_terms"] = joint_terms_json(r);
  j["prior"] = prior_json(r);
  j["pose_weights"] = s.weights_per_point ? json{{"mode", "estimated"}, {"per_point", true}} : pose_weights_json(r);
  j["mounts"] = mounts_json(s);
  j["points"] = points_json(s);
  j["residuals"] = {
      {"what", s.residual}, {"unit", s.residual_unit}, {"rms_before", s.rms_before}, {"rms_after", s.rms_after}, {"sigma", r.sigma}};
  j["termination"] = termination_json(s);
  json outputs = json::object();
  for (const auto& [key, path] : s.outputs) outputs[key] = path;
  j["outputs"] = outputs;
  j["notes"] = s.notes;
  j["warnings"] = s.warnings;
  for (const auto& [key, section] : s.sections) j[key] = section;
  return j;
}

std::string calibration_text(const CalibrationSummary& s) {
  const CalibrationResult& r = *s.result;
  std::string out = s.header + parameter_lines(s) + mount_lines(s) + s.details_text;
  out += joint_terms_text(r) + pose_weights_text(r, s.length_unit) + prior_text(r);
  if (const std::string choice = choice_summary(r.choice, r.identifiability); !choice.empty()) out += choice + "\n";
  const std::string status = r.converged() ? "" : std::string(", ") + to_string(r.termination);
  out += fmt::format("{} {:.4g} -> {:.4g} {} ({}{} iterations{}); noise estimate {:.3g}\n", s.residual, s.rms_before, s.rms_after,
                     s.residual_unit, s.residual_note.empty() ? "" : s.residual_note + "; ", r.iterations, status, r.sigma);
  return out + output_lines(s);
}

std::string joint_terms_text(const CalibrationResult& r) {
  std::string text;
  for (const auto& c : r.term_selection) {
    text += fmt::format("  terms {:<22} cross-validated RMS {:.4g}{}\n", c.name, c.cv_rms, c.chosen ? "  (kept)" : "");
  }
  auto lines = [&](const char* name, const Eigen::VectorXd& v, const Eigen::VectorXd& sd) {
    for (int i = 0; i < v.size(); ++i) {
      if (sd.size() && sd[i] > 0) text += fmt::format("  {}_{:<5} {:>14.6g} +- {:.3g}\n", name, i + 1, v[i], sd[i]);
    }
  };
  lines("compliance", r.joint_terms.compliance, r.joint_terms_stddev.compliance);
  lines("sine", r.joint_terms.sine, r.joint_terms_stddev.sine);
  lines("cosine", r.joint_terms.cosine, r.joint_terms_stddev.cosine);
  // One line per reason: the terms it left out.
  for (std::size_t i = 0; i < r.terms_eliminated.size(); ++i) {
    const TermElimination& e = r.terms_eliminated[i];
    bool first = true;
    for (std::size_t j = 0; j < i && first; ++j) first = r.terms_eliminated[j].rule != e.rule;
    if (!first) continue;
    std::string names;
    for (const TermElimination& o : r.terms_eliminated) {
      if (o.rule != e.rule) continue;
      names += (names.empty() ? "" : ", ") + o.name;
      if (o.rule == "undetermined") names += fmt::format(" ({:.3g} +- {:.3g})", o.estimate, o.stddev);
    }
    text += fmt::format("  terms left out ({}: {}): {}\n", e.rule, e.explanation, names);
  }
  return text;
}

std::string pose_weights_text(const CalibrationResult& r, const std::string& length_unit) {
  if (r.estimated_position_sigma <= 0) return "";
  return fmt::format("  pose rows weighted by their residual levels: position {:.4g} {}, rotation {:.4g} rad per coordinate\n",
                     r.estimated_position_sigma, length_unit, r.estimated_rotation_sigma);
}

json prior_json(const CalibrationResult& r) {
  if (r.prior == Prior::None) return {{"kind", to_string(r.prior)}};
  return {{"kind", to_string(r.prior)},
          {"parameters", r.prior_parameters},
          {"effective_parameters", r.effective_parameters},
          {"held_at_nominal", r.held_by_prior}};
}

std::string prior_text(const CalibrationResult& r) {
  if (r.prior == Prior::None) return "";
  std::string held;
  for (const std::string& n : r.held_by_prior) held += (held.empty() ? "" : ", ") + n;
  return fmt::format("  relevance prior: the data determine {:.1f} of the {} parameters; held at nominal: {}\n",
                     r.effective_parameters, r.prior_parameters, held.empty() ? "none" : held);
}

}  // namespace kinegen::report
