#include "report_parts.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <fstream>

#include "kinegen/core/error_model.hpp"
#include "kinegen/identification/parameter_levels.hpp"
#include "kinegen/report/plot.hpp"
#include "kinegen/view/page.hpp"

namespace kinegen::report::parts {

// The correlation matrix of the kept parameters from the covariance.
Eigen::MatrixXd correlation(const Eigen::MatrixXd& covariance) {
  const Eigen::VectorXd d = covariance.diagonal().cwiseSqrt().cwiseMax(1e-300);
  return d.cwiseInverse().asDiagonal() * covariance * d.cwiseInverse().asDiagonal();
}

json parameters_json(const Robot& robot, const CalibrationResult& r, const Eigen::MatrixXd& corr) {
  json kept = json::array(), eliminated = json::array();
  const std::string unit = to_string(robot.model().length_unit);
  for (int k : r.identifiability.kept) {
    kept.push_back({{"name", error_parameter_name(k)},
                    {"estimate", r.errors[k]},
                    {"stddev", r.stddev[k]},
                    {"unit", is_rotation_parameter(k) ? "rad" : unit}});
  }
  for (const ErrorParameter& p : r.identifiability.parameters) {
    if (!p.kept)
      eliminated.push_back({{"name", p.name}, {"rule", p.rule}, {"explanation", p.explanation}, {"absorbed", p.absorption}});
  }
  json matrix = json::array();
  for (int i = 0; i < corr.rows(); ++i) {
    json row = json::array();
    for (int j = 0; j < corr.cols(); ++j) row.push_back(corr(i, j));
    matrix.push_back(row);
  }
  // The level or list the calibration identified (calibrate --parameters, --fix) and what it held.
  json held = json::array();
  for (int c : r.choice.unreached) held.push_back(error_parameter_name(c));
  return {{"identified", kept},      {"eliminated", eliminated}, {"correlation", matrix},
          {"level", r.choice.level}, {"held_at_start", held},    {"choice", choice_summary(r.choice, r.identifiability)}};
}

std::string html_terms(const json& terms, const std::string& unit) {
  if (terms["cross_validation"].empty() && terms["compliance"].empty() && terms["sine"].empty() && terms["cosine"].empty())
    return "";
  std::string html = "<h2>Non-geometric joint terms</h2>";
  if (!terms["cross_validation"].empty()) {
    html += "<table><tr><th>terms</th><th>cross-validated RMS (" + unit + ")</th><th></th></tr>";
    for (const auto& c : terms["cross_validation"]) {
      html += fmt::format("<tr><td style='text-align:left'>{}</td><td>{:.4g}</td><td>{}</td></tr>", c["terms"].get<std::string>(),
                          c["cv_rms"].get<double>(), c["chosen"].get<bool>() ? "kept" : "");
    }
    html += "</table>";
  }
  for (const char* name : {"compliance", "sine", "cosine"}) {
    if (terms[name].empty()) continue;
    html += fmt::format("<p>{} per joint: {}</p>", name, fmt::join(terms[name].get<std::vector<double>>(), ", "));
  }
  return html;
}

// A loop's parameters also say what their frame is in the tree ("in_tree") and which ones the prior held.
std::string html_parameters(const json& identified, const json& eliminated, const std::string& choice) {
  const bool tree = !identified.empty() && identified[0].contains("in_tree");
  const bool truth = !identified.empty() && identified[0].contains("true");  // a simulation's hidden errors (the demo)
  const std::string in_tree = tree ? "<th style='text-align:left'>what it is in the tree</th>" : "";
  std::string html = "<h2>Identified parameters</h2>" + (choice.empty() ? "" : "<p>" + html_escape(choice) + "</p>") +
                     "<table><tr><th>parameter</th>" + in_tree + "<th>estimate</th>" + (truth ? "<th>true</th>" : "") +
                     "<th>std. dev.</th><th>unit</th></tr>";
  auto frame = [&](const json& p) {
    return tree ? "<td style='text-align:left'>" + html_escape(p["in_tree"].get<std::string>()) + "</td>" : "";
  };
  for (const auto& p : identified) {
    const bool held = p.value("held_by_prior", false);
    const std::string true_value = truth ? fmt::format("<td>{:.6g}</td>", p["true"].get<double>()) : "";
    html += fmt::format("<tr><td style='text-align:left'>{}</td>{}<td>{:.6g}</td>{}<td>{}</td><td>{}</td></tr>",
                        p["name"].get<std::string>(), frame(p), p["estimate"].get<double>(), true_value,
                        held ? "held at nominal by the prior" : fmt::format("{:.3g}", p["stddev"].get<double>()),
                        p["unit"].get<std::string>());
  }
  html += "</table><h2>Why the other parameters are not identified</h2><table><tr><th>parameter</th>" + in_tree +
          "<th>rule</th><th style='text-align:left'>explanation</th></tr>";
  for (const auto& p : eliminated) {
    html += fmt::format("<tr><td style='text-align:left'>{}</td>{}<td>{}</td><td style='text-align:left'>{} {}</td></tr>",
                        p["name"].get<std::string>(), frame(p), p["rule"].get<std::string>(),
                        html_escape(p["explanation"].get<std::string>()), html_escape(p["absorbed"].get<std::string>()));
  }
  return html + "</table>";
}

void write_correlation_data(const fs::path& dir, const Eigen::MatrixXd& corr) {
  std::ofstream c(dir / "correlation.dat");
  for (int r = 0; r < corr.rows(); ++r) {
    for (int col = 0; col < corr.cols(); ++col) c << (col ? " " : "") << corr(r, col);
    c << "\n";
  }
}

bool draw_correlation(const fs::path& dir, const std::vector<int>& kept) {
  std::string tics;
  for (std::size_t i = 0; i < kept.size(); ++i)
    tics += fmt::format("{}\"{}\" {}", i ? ", " : "", error_parameter_name(kept[i]), i);
  const std::string matrix = fmt::format(
      "set title 'Correlation of the identified parameters'\nset palette defined (-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')\n"
      "set cbrange [-1:1]\nset size ratio -1\nset xtics ({}) rotate by 90 font ',8'\nset ytics ({}) font ',8'\n"
      "set yrange [] reverse\nunset key\nplot '{}' matrix with image\n",
      tics, tics, "correlation.dat");
  return gnuplot_png(dir, "correlation", matrix, 820, 760);
}

bool draw_per_posture(const fs::path& dir, const std::string& name, const std::string& title, const std::string& unit,
                      const std::vector<std::vector<double>>& series, const std::vector<std::string>& labels,
                      const std::string& xlabel) {
  std::ofstream data(dir / (name + ".dat"));
  const std::size_t n = series.empty() ? 0 : series[0].size();
  for (std::size_t k = 0; k < n; ++k) {
    data << k + 1;
    for (const std::vector<double>& m : series) data << " " << m[k];
    data << "\n";
  }
  data.close();
  std::string plot =
      fmt::format("set title '{}'\nset xlabel '{}'\nset ylabel '{}'\nset grid\nset yrange [0:*]\n", title, xlabel, unit);
  const double count = static_cast<double>(series.size()), width = 0.8 / count;
  plot += n > 120 ? "plot " : fmt::format("set style fill solid 0.6\nset boxwidth {:.3f}\nplot ", width);
  for (std::size_t m = 0; m < series.size(); ++m) {
    const double offset = (static_cast<double>(m) - (count - 1) / 2) * 1.04 * width;
    plot += fmt::format("{}'{}.dat' using {}:{} with {} title '{}'", m ? ", " : "", name,
                        n > 120 ? "1" : fmt::format("($1{:+.3f})", offset), m + 2, n > 120 ? "points pt 7 ps 0.4" : "boxes",
                        labels[m]);
  }
  return gnuplot_png(dir, name, plot + "\n");
}

std::string html_head(const std::string& title) {
  return "<!doctype html><html><head><meta charset='utf-8'><title>" + html_escape(title) +
         "</title><style>"
         "body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}img{max-width:100%;border:1px "
         "solid #ccc}table{border-collapse:collapse;font-size:90%}td,th{border:1px solid #ccc;padding:2px 6px;"
         "text-align:right}th{background:#eee}h2{border-bottom:2px solid #468;margin-top:1.6em}</style></head><body>";
}

std::string html_prior_and_solve(const json& j, const std::string& rows, const std::vector<std::string>& notes) {
  std::string html;
  const json& prior = j["prior"];
  if (prior["kind"] != "none") {
    html +=
        fmt::format(" Relevance prior: the {} determine {:.1f} of the {} parameters; {} held at nominal.", rows,
                    prior["effective_parameters"].get<double>(), prior["parameters"].get<int>(), prior["held_at_nominal"].size());
  }
  html += fmt::format(" The solve: {} after {} iterations.</p>", j["termination"]["status"].get<std::string>(),
                      j["termination"]["iterations"].get<int>());
  if (!notes.empty()) {
    html += "<ul>";
    for (const auto& n : notes) html += "<li>" + html_escape(n) + "</li>";
    html += "</ul>";
  }
  return html;
}

std::string html_view(const std::string& what) {
  return "<h2>The arm in 3D</h2><p>" + html_escape(what) +
         "; drag to turn, the sliders move the joints "
         "(<a href='view.html'>full page</a>).</p>"
         "<iframe src='view.html' title='kinegen view' style='width:100%;height:640px;border:1px solid #ccc'></iframe>";
}

void finish_report(StagedDirectory& staged, json& j, const std::vector<std::string>& notes,
                   const std::function<std::string()>& view_page, const std::function<std::string(const json&)>& html) {
  const fs::path dir(staged.path());
  if (view::page_available()) {
    write_file_atomically((dir / "view.html").string(), view_page());
    j["view"] = "view.html";
  }
  j["notes"] = notes;
  write_file_atomically((dir / "report.json").string(), j.dump(2) + "\n");
  write_file_atomically((dir / "report.html").string(), html(j));
  staged.commit();
}

}  // namespace kinegen::report::parts
