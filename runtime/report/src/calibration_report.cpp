#include "kinegen/report/calibration_report.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "kinegen/calibration/iso9283.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/error_model.hpp"
#include "kinegen/kinematics/joint_terms.hpp"
#include "kinegen/report/cross_validation.hpp"
#include "kinegen/report/plot.hpp"
#include "kinegen/view/scene.hpp"
#include "report_parts.hpp"

namespace kinegen {

void to_json(nlohmann::ordered_json& j, const ErrorStatistics& s) {
  j = {{"rms", s.rms}, {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}};
}
void from_json(const nlohmann::ordered_json& j, ErrorStatistics& s) {
  s.rms = j.at("rms"), s.mean = j.at("mean"), s.p95 = j.at("p95"), s.max = j.at("max");
}

}  // namespace kinegen

namespace kinegen::report {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using namespace parts;

// Tool position error of each measurement under the nominal model and with the errors.
struct PoseErrors {
  std::vector<double> before, after;
};

PoseErrors pose_errors(const Robot& robot, const Eigen::VectorXd& eps, const JointTerms& terms, const Measurements& m) {
  PoseErrors e;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(eps.size());
  for (std::size_t k = 0; k < m.size(); ++k) {
    e.before.push_back((robot.fk_errors(m.q[k], zero).translation() - m.position[k]).norm());
    const Eigen::VectorXd q = joints_with_terms(robot, terms, m.q[k]);
    e.after.push_back((robot.fk_errors(q, eps).translation() - m.position[k]).norm());
  }
  return e;
}

void write_data(const fs::path& dir, const PoseErrors& fit, const PoseErrors* held, const Eigen::MatrixXd& corr) {
  std::ofstream poses(dir / "poses.dat");
  for (std::size_t k = 0; k < fit.before.size(); ++k) poses << k + 1 << " " << fit.before[k] << " " << fit.after[k] << "\n";
  if (held) {
    std::ofstream h(dir / "validation.dat");
    for (std::size_t k = 0; k < held->before.size(); ++k) h << k + 1 << " " << held->before[k] << " " << held->after[k] << "\n";
  }
  write_correlation_data(dir, corr);
}

// Bars per pose; points beyond 200 poses, where bars would merge. `data` is a
// file name in the report's folder (gnuplot runs there).
std::string bars(const std::string& data, const std::string& title, const std::string& unit, std::size_t poses) {
  const std::string head =
      fmt::format("set title '{}'\nset xlabel 'pose'\nset ylabel 'error ({})'\nset logscale y\nset grid\n", title, unit);
  if (poses > 200) {
    return head + fmt::format(
                      "plot '{}' using 1:2 with points pt 7 ps 0.3 title 'nominal model', '' using 1:3 with points pt 7 "
                      "ps 0.3 title 'calibrated model'\n",
                      data);
  }
  return head + fmt::format(
                    "set style fill solid 0.6\nset boxwidth 0.4\nplot '{}' using ($1-0.2):2 with boxes title 'nominal "
                    "model', '' using ($1+0.2):3 with boxes title 'calibrated model'\n",
                    data);
}

// The plots; the names of those gnuplot drew.
std::vector<std::string> draw(const fs::path& dir, const PoseErrors& fit, const PoseErrors* held, const std::vector<int>& kept,
                              const std::string& unit) {
  std::vector<std::string> drawn;
  if (gnuplot_png(dir, "poses", bars("poses.dat", "Tool position error per fitted pose", unit, fit.before.size()))) {
    drawn.push_back("poses");
  }
  if (held &&
      gnuplot_png(dir, "validation", bars("validation.dat", "Tool position error per held-out pose", unit, held->before.size()))) {
    drawn.push_back("validation");
  }
  double largest = 0;
  for (double v : fit.before) largest = std::max(largest, v);
  const double width = std::max(largest, 1e-12) / 40;
  const std::string histogram = fmt::format(
      "set title 'Error histogram (fitted poses)'\nset xlabel 'tool position error ({})'\nset ylabel 'poses'\nset grid\n"
      "set style fill solid 0.5\nw = {}\nbin(x) = w * floor(x / w) + w / 2\nset boxwidth w\n"
      "plot '{}' using (bin($2)):(1.0) smooth freq with boxes title 'nominal model', "
      "'' using (bin($3)):(1.0) smooth freq with boxes title 'calibrated model'\n",
      unit, width, "poses.dat");
  if (gnuplot_png(dir, "histogram", histogram)) drawn.push_back("histogram");
  if (draw_correlation(dir, kept)) drawn.push_back("correlation");
  return drawn;
}

json iso_json(const std::vector<RepeatedPose>& groups) {
  json out = json::array();
  for (const auto& g : groups) {
    out.push_back({{"q", std::vector<double>(g.q.data(), g.q.data() + g.q.size())},
                   {"measurements", g.rows.size()},
                   {"AP_nominal", g.accuracy_nominal},
                   {"AP_calibrated", g.accuracy_calibrated},
                   {"RP", g.repeatability}});
  }
  return out;
}

std::string stats_row(const std::string& label, const ErrorStatistics& s) {
  return fmt::format("<tr><td style='text-align:left'>{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td></tr>",
                     label, s.rms, s.mean, s.p95, s.max);
}

std::string html_iso(const std::vector<RepeatedPose>& groups, const std::string& unit) {
  std::string html = "<h2>ISO 9283 pose accuracy and repeatability</h2>";
  if (groups.empty()) {
    return html +
           "<p>No configuration was measured more than once, so ISO 9283 repeatability cannot be given. Measure "
           "the same poses several times (ISO 9283 uses 30 cycles) to have it.</p>";
  }
  html += fmt::format(
      "<p>{} configurations measured more than once (joint values within the repeat tolerance). AP: distance from the barycentre "
      "of the measured "
      "positions to the model's position (nominal and calibrated); RP: mean distance to the barycentre "
      "plus 3 standard deviations ({}).</p><table><tr><th>pose</th><th>measurements</th><th>AP nominal</th>"
      "<th>AP calibrated</th><th>RP</th></tr>",
      groups.size(), unit);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    html += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.4g}</td><td>{:.4g}</td><td>{:.4g}</td></tr>", i + 1,
                        groups[i].rows.size(), groups[i].accuracy_nominal, groups[i].accuracy_calibrated, groups[i].repeatability);
  }
  return html + "</table>";
}

std::string html_page(const Robot& robot, const CalibrationReport& info, const json& j, const std::vector<std::string>& drawn,
                      const std::vector<RepeatedPose>& iso) {
  const std::string unit = to_string(robot.model().length_unit);
  auto has = [&](const std::string& name) { return std::find(drawn.begin(), drawn.end(), name) != drawn.end(); };
  auto image = [&](const std::string& name) { return has(name) ? "<p><img src='" + name + ".png' alt='" + name + "'></p>" : ""; };
  std::string html = html_head("kinegen calibration report");
  html += fmt::format("<h1>Calibration of {}</h1><p>{} {} measurements from {}; method {}. Lengths in {}, angles in rad.</p>",
                      html_escape(robot.model().name), j["measurements"].get<int>(), j["measurement"].get<std::string>(),
                      html_escape(info.sources), html_escape(info.method), unit);
  html += "<table><tr><th></th><th>RMS</th><th>mean</th><th>p95</th><th>max</th></tr>";
  html += stats_row("fitted poses, nominal model", j["fit"]["nominal"].get<ErrorStatistics>());
  if (j["fit"].contains("registration"))
    html += stats_row("fitted poses, registration", j["fit"]["registration"].get<ErrorStatistics>());
  html += stats_row("fitted poses, calibrated model", j["fit"]["calibrated"].get<ErrorStatistics>());
  if (info.validation) {
    html += stats_row("held-out poses, nominal model", j["validation"]["nominal"].get<ErrorStatistics>());
    if (j["validation"].contains("registration")) {
      html += stats_row("held-out poses, registration", j["validation"]["registration"].get<ErrorStatistics>());
    }
    html += stats_row("held-out poses, calibrated model", j["validation"]["calibrated"].get<ErrorStatistics>());
  }
  html += fmt::format("</table><p>Estimated noise: {:.4g} {} per coordinate.", j["sigma"].get<double>(), unit);
  if (j.contains("pose_weights") && j["pose_weights"]["mode"] == "estimated") {
    html += fmt::format(
        " Rotation rows weighted against position rows by their residual levels (variance components): "
        "{:.4g} {} and {:.4g} rad per coordinate.",
        j["pose_weights"]["position_sigma"].get<double>(), unit, j["pose_weights"]["rotation_sigma"].get<double>());
  }
  html += "</p>";
  if (!info.notes.empty()) {
    html += "<ul>";
    for (const auto& n : info.notes) html += "<li>" + html_escape(n) + "</li>";
    html += "</ul>";
  }
  html += "<h2>Per-pose error</h2>" + image("poses") + image("histogram");
  if (info.validation) html += "<h2>Held-out validation: " + html_escape(info.validation_source) + "</h2>" + image("validation");
  if (j.contains("cross_validation")) html += cross_validation_html(j["cross_validation"]);
  html += html_parameters(j["parameters"]["identified"], j["parameters"]["eliminated"],
                          j["parameters"].value("choice", std::string()));
  html += html_terms(j["joint_terms"], unit);
  html += "<h2>Correlation of the identified parameters</h2>" + image("correlation");
  if (j.contains("view"))
    html += html_view(
        "The calibrated arm (blue) over the nominal one (grey), each fitted pose's measured "
        "point with its residual arrow");
  return html + html_iso(iso, unit) + "</body></html>\n";
}

}  // namespace

json joint_terms_json(const CalibrationResult& r) {
  json selection = json::array();
  for (const auto& c : r.term_selection) selection.push_back({{"terms", c.name}, {"cv_rms", c.cv_rms}, {"chosen", c.chosen}});
  auto vector = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  const JointTerms& t = r.joint_terms;
  const JointTerms& s = r.joint_terms_stddev;
  json eliminated = json::array();
  for (const TermElimination& e : r.terms_eliminated) {
    eliminated.push_back({{"name", e.name}, {"rule", e.rule}, {"explanation", e.explanation}});
    if (e.rule == "undetermined") eliminated.back()["estimate"] = e.estimate, eliminated.back()["stddev"] = e.stddev;
  }
  return {{"cross_validation", selection},
          {"eliminated", eliminated},
          {"compliance", vector(t.compliance)},
          {"compliance_stddev", vector(s.compliance)},
          {"sine", vector(t.sine)},
          {"sine_stddev", vector(s.sine)},
          {"cosine", vector(t.cosine)},
          {"cosine_stddev", vector(s.cosine)}};
}

json pose_weights_json(const CalibrationResult& r) {
  if (r.estimated_position_sigma <= 0) return {{"mode", "reach"}};
  return {{"mode", "estimated"}, {"position_sigma", r.estimated_position_sigma}, {"rotation_sigma", r.estimated_rotation_sigma}};
}

// The 3D page of the calibration (kinegen view): the calibrated arm over the nominal one, the fitted points.
std::string view_page(const Robot& robot, const Measurements& fit, const CalibrationResult& result, const CalibrationReport& info) {
  view::Scene scene = view::scene_of(robot.model());
  view::set_calibration(scene, result.errors, result.joint_terms);
  view::add_points(scene, fit, robot, info.sources);
  return view::page_html(scene);
}

std::vector<std::string> write_calibration_report(const std::string& dir_text, const Robot& robot, const Measurements& fit,
                                                  const CalibrationResult& result, const CalibrationReport& info) {
  // Every file or none: written into a stage, moved into dir_text at the end.
  StagedDirectory staged(dir_text);
  const fs::path dir(staged.path());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(result.errors.size());
  const PoseErrors fit_errors = pose_errors(robot, result.errors, result.joint_terms, fit);
  PoseErrors held_errors;
  if (info.validation) held_errors = pose_errors(robot, result.errors, result.joint_terms, *info.validation);
  const Eigen::MatrixXd corr = correlation(result.covariance);
  const std::vector<RepeatedPose> iso =
      iso9283_repeated_poses(robot, result.errors, fit, info.repeat_tolerance, result.joint_terms);
  json j = {{"robot", robot.model().name},
            {"units", {{"length", to_string(robot.model().length_unit)}, {"angle", "rad"}}},
            {"sources", info.sources},
            {"method", info.method},
            {"measurements", fit.size()},
            {"measurement", to_string(fit.kind)},
            {"sigma", result.sigma},
            {"fit",
             {{"nominal", position_errors(robot, zero, fit)},
              {"calibrated", position_errors(robot, result.errors, fit, result.joint_terms)}}}};
  if (info.validation) {
    j["validation"] = {{"source", info.validation_source},
                       {"poses", info.validation->size()},
                       {"nominal", position_errors(robot, zero, *info.validation)},
                       {"calibrated", position_errors(robot, result.errors, *info.validation, result.joint_terms)}};
  }
  // The registration baseline (the base and tool alone fitted on the training rows), where the calibration has one.
  if (result.registration.size() == zero.size()) {
    j["fit"]["registration"] = position_errors(robot, result.registration, info.registration_fit ? *info.registration_fit : fit);
    const Measurements* held = info.registration_validation ? info.registration_validation : info.validation;
    if (info.validation) j["validation"]["registration"] = position_errors(robot, result.registration, *held);
  }
  j["parameters"] = parameters_json(robot, result, corr);
  j["iso9283"] = iso_json(iso);
  if (info.cross_validation)
    j["cross_validation"] = cross_validation_json(*info.cross_validation, to_string(robot.model().length_unit));
  j["joint_terms"] = joint_terms_json(result);
  if (fit.kind == Measurement::Pose) j["pose_weights"] = pose_weights_json(result);
  j["per_pose"] = {{"nominal", fit_errors.before}, {"calibrated", fit_errors.after}};
  write_data(dir, fit_errors, info.validation ? &held_errors : nullptr, corr);
  const std::vector<std::string> drawn = draw(dir, fit_errors, info.validation ? &held_errors : nullptr,
                                              result.identifiability.kept, to_string(robot.model().length_unit));
  j["plots"] = drawn;
  // A figure gnuplot could not draw is said, in the report and to the caller.
  std::vector<std::string> missing;
  for (const char* figure : {"poses", "validation", "histogram", "correlation"}) {
    if ((info.validation || std::string(figure) != "validation") && std::find(drawn.begin(), drawn.end(), figure) == drawn.end()) {
      missing.push_back(std::string("figure '") + figure + "' was not drawn: gnuplot failed or is not installed");
    }
  }
  CalibrationReport shown = info;
  shown.notes.insert(shown.notes.end(), missing.begin(), missing.end());
  finish_report(
      staged, j, shown.notes, [&] { return view_page(robot, fit, result, info); },
      [&](const json& final) { return html_page(robot, shown, final, drawn, iso); });
  return missing;
}

}  // namespace kinegen::report
