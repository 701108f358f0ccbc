#include "kinegen/identification/model_report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "kinegen/identification/camera_identifiability.hpp"
#include "kinegen/identification/lost_parameters.hpp"
#include "kinegen/identification/point_identifiability.hpp"

namespace kinegen {

namespace {

using json = nlohmann::ordered_json;

json combination_json(const IdentifiabilityReport& report, const std::vector<std::pair<int, double>>& terms) {
  json out = json::array();
  for (const auto& [j, c] : terms) out.push_back({{"parameter", report.parameters[j].name}, {"coefficient", c}});
  return out;
}

json parameters_json(const IdentifiabilityReport& report, const std::optional<ModelLoop>& loop) {
  json parameters = json::array();
  for (const auto& p : report.parameters) {
    json entry = {{"name", p.name}, {"frame", p.frame}, {"kept", p.kept}};
    if (!p.kept) {
      entry["rule"] = p.rule;
      entry["explanation"] = p.explanation;
      entry["absorbed_by"] = combination_json(report, p.absorbed_by);
      entry["in_kept"] = combination_json(report, p.in_kept);
    }
    if (loop) entry["in_tree"] = describe_gap(loop->tree, loop->loop, p.frame);
    parameters.push_back(entry);
  }
  return parameters;
}

// The kind of measurement, in the text's words.
std::string kind_text(ModelMeasurement m) {
  switch (m) {
    case ModelMeasurement::Points: return "fixed-point (unknown positions, one known distance)";
    case ModelMeasurement::Cameras: return "camera (board and mount unknown, tool touches on the board)";
    case ModelMeasurement::Features: return "camera (natural features of unknown position seen by a stereo pair, mount unknown)";
    default: return to_string(m);
  }
}

// How many parameters are identifiable, and from what.
std::string count_text(const ModelReport& r) {
  const IdentifiabilityReport& report = r.report;
  const std::size_t total = report.parameters.size();
  if (r.measurement == ModelMeasurement::Cameras || r.measurement == ModelMeasurement::Features) {
    return fmt::format("{} of {} parameters are identifiable from camera views{}\n", report.kept.size(), total,
                       r.measurement == ModelMeasurement::Cameras
                           ? " and touches"
                           : " of natural features (the features absorb E_0 as a board's pose does; one camera would also "
                             "lose the scale)");
  }
  if (r.measurement == ModelMeasurement::Points) {
    return fmt::format(
        "{} of {} parameters are identifiable from contacts at fixed points ({} configurations held at 2 sampled "
        "points, their positions unknown); condition number of the kept columns with the points projected out "
        "{:.4g}\n",
        report.kept.size(), total, report.configurations, report.condition_number);
  }
  return fmt::format(
      "{} of {} parameters are identifiable (numeric rank of the full error Jacobian over {} random "
      "configurations: {}); condition number of the scaled kept columns {:.4g}\n",
      report.kept.size(), total, report.configurations, report.full_rank, report.condition_number);
}

}  // namespace

const char* to_string(ModelMeasurement measurement) { return word_of(kModelMeasurementWords, measurement); }
std::optional<ModelMeasurement> model_measurement_from_string(const std::string& word) {
  return value_of(kModelMeasurementWords, word);
}

ModelReport analyze_model(const ChainModel& model, ModelMeasurement measurement) {
  ModelReport r;
  r.measurement = measurement;
  switch (measurement) {
    case ModelMeasurement::Points:  // two fixed points of unknown position, a known distance between them
      r.report = analyze_point_identifiability(model, sample_point_layout(model, 2, 20, {{0, 1}}));
      r.lost = lost_without_distance(model, r.report);
      break;
    case ModelMeasurement::Cameras:
      r.report = analyze_camera_identifiability(model, true);
      r.lost = lost_without_touches(model, r.report);
      break;
    case ModelMeasurement::Features:  // a board's analysis without touches
      r.report = analyze_camera_identifiability(model, false);
      break;
    default:
      r.report = analyze_identifiability(model, measurement == ModelMeasurement::Pose ? Measurement::Pose : Measurement::Position);
  }
  return r;
}

std::string model_report_json(const ChainModel& model, const ModelReport& r, const std::optional<ModelLoop>& loop) {
  const IdentifiabilityReport& report = r.report;
  const Eigen::VectorXd& s = report.singular_values;
  json out = {{"robot", model.name},
              {"measurement", to_string(r.measurement)},
              {"units", {{"length", to_string(model.length_unit)}, {"angle", "rad"}}},
              {"parameters_total", report.parameters.size()},
              {"identifiable", report.kept.size()},
              {"full_rank", report.full_rank},
              {"configurations", report.configurations},
              {"singular_values", std::vector<double>(s.data(), s.data() + s.size())},
              {"condition_number", report.condition_number},
              {"parameters", parameters_json(report, loop)}};
  if (loop) out["loop"] = {{"way", describe_way(loop->tree, loop->loop)}, {"not_seen", unseen_by_loop(loop->tree, loop->loop)}};
  if (r.measurement == ModelMeasurement::Points) out["lost_without_distance"] = r.lost;
  if (r.measurement == ModelMeasurement::Cameras) out["lost_without_touches"] = r.lost;
  return out.dump(2) + "\n";
}

std::string model_report_text(const ChainModel& model, const ModelReport& r, const std::optional<ModelLoop>& loop) {
  std::string text =
      fmt::format("{}: error model with {} parameters (E0 after the base, E1..E{} after each link), {} measurements\n",
                  model.name, r.report.parameters.size(), model.dof(), kind_text(r.measurement));
  for (const auto& p : r.report.parameters) {
    text += p.kept ? fmt::format("  {:<8} kept\n", p.name)
                   : fmt::format("  {:<8} eliminated ({}): {}\n", p.name, p.rule, p.explanation);
  }
  text += count_text(r);
  for (const std::string& l : r.lost) {
    text += fmt::format("{}, also not identifiable: {}\n",
                        r.measurement == ModelMeasurement::Points ? "without a known distance" : "without touches", l);
  }
  if (loop) text += loop_summary(loop->tree, loop->loop);
  return text;
}

}  // namespace kinegen
